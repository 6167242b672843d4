// What the panel's buttons and the keys do: the app's actions, apart from the composition root
// (app.ts) that builds the pieces and the frame loop. Each action goes through the one change
// path of what it touches (a command to the document store, a patch to the view settings, the
// playback), so the picture follows by the same reactions whichever control was used.

import { randomSeedWord } from "../core/index.ts";
import type { Playback } from "../render/index.ts";
import type { Toast } from "../ui/notice.ts";
import { showNotice } from "../ui/notice.ts";
import type { EditMode } from "./edit/editMode.ts";
import type { ExportActions } from "./files/exportActions.ts";
import { openExport, pickFile } from "./files/openFile.ts";
import { copyEmbed, copyLink, unlinkableReason } from "./files/share.ts";
import type { UrlWriter } from "./files/url.ts";
import { LinkState } from "./files/linkState.ts";
import type { MorphController } from "./morph/morph.ts";
import type { Drive } from "./drive/drive.ts";
import { updateGalleryLink } from "./page/galleryLink.ts";
import type { Panel, PanelHost } from "./panel/panel.ts";
import type { RecordActions } from "./record/actions.ts";
import type { Stage } from "./stage/stage.ts";
import type { DocumentStore } from "./store/index.ts";
import type { Settings } from "./store/settings.ts";
import type { ViewSettings } from "./store/viewSettings.ts";

/** What the actions act on: the app's pieces, as app.ts builds them. */
export interface ActionContext {
  readonly store: DocumentStore;
  readonly settings: Settings<ViewSettings>;
  readonly playback: Playback;
  readonly exports: ExportActions;
  readonly record: RecordActions;
  readonly edit: EditMode;
  readonly morphs: MorphController;
  readonly drive: Drive;
  readonly stage: Stage;
  readonly url: UrlWriter;
  /** The status line: where the "Not in the link" marker goes (files/linkState.ts). */
  readonly status?: HTMLElement;
  readonly toast: Toast;
  readonly notice: HTMLElement;
  readonly help: HTMLElement;
  /** The panel, once it is built (a phone builds it when its drawer first opens). */
  panel(): Panel | null;
  /** The contour shown: its period n·T and step T. */
  shown(): { readonly period: number; readonly stepSize: number };
  requestDraw(): void;
}

export class AppActions implements PanelHost {
  readonly store: DocumentStore;
  readonly settings: Settings<ViewSettings>;
  readonly playback: Playback;
  readonly exports: ExportActions;
  readonly record: RecordActions;
  readonly edit: EditMode;
  readonly morphs: MorphController;
  readonly drive: Drive;
  /** The document could not be a link last time it changed (said once until it can again). */
  private unlinkable = false;
  private readonly linkState: LinkState;

  constructor(private readonly c: ActionContext) {
    ({
      store: this.store,
      settings: this.settings,
      playback: this.playback,
      exports: this.exports,
      record: this.record,
      edit: this.edit,
      morphs: this.morphs,
      drive: this.drive,
    } = c);
    this.linkState = new LinkState(
      c.status,
      () => unlinkableReason(this.store.document),
      (text) => this.message(text),
    );
  }

  /** Lets go of the page (the marker, the question before leaving). */
  dispose(): void {
    this.linkState.dispose();
  }

  newSeed(): void {
    this.store.dispatch({ type: "setSeed", seed: randomSeedWord(Math.random) });
  }

  morph(): void {
    let seed: string;
    do seed = randomSeedWord(Math.random);
    while (seed === this.store.document.seed); // the end must change the document
    this.morphs.start(seed);
  }

  undo(): void {
    if (!this.store.undo()) this.message("Nothing to undo");
  }

  redo(): void {
    if (!this.store.redo()) this.message("Nothing to redo");
  }

  togglePlay(): void {
    this.playback.toggle();
    this.c.panel()?.syncPlaying();
    this.c.requestDraw();
  }

  scrub(t: number): void {
    if (this.playback.playing) this.togglePlay(); // scrubbing means looking: hold the point still
    this.playback.seek(t);
    this.c.requestDraw();
  }

  /** ← / →: a twentieth of a segment, or a whole one with Shift; stepping pauses. */
  step(direction: -1 | 1, big: boolean): void {
    if (this.playback.playing) this.togglePlay();
    const T = this.c.shown().stepSize;
    this.playback.seek(this.playback.t + direction * (big ? T : T / 20));
    this.c.panel()?.updateTime();
    this.c.requestDraw();
  }

  fit(): void {
    this.c.stage.reset();
  }

  period(): number {
    return this.c.shown().period;
  }

  toggleHelp(show = this.c.help.hidden): void {
    this.c.help.hidden = !show;
  }

  openJSON(): void {
    pickFile().then((file) => file && this.openFile(file));
  }

  /** The state of an exported JSON, whole, or a notice and nothing changed. */
  async openFile(file: File): Promise<void> {
    const doc = await openExport(file, (heading, problems) => showNotice(this.c.notice, heading, problems));
    if (doc === null) return;
    this.store.dispatch({ type: "replace", document: doc.document });
    // When it is no link, saying so matters more than that it opened (writeUrl said it first).
    const reason = unlinkableReason(this.store.document);
    if (!doc.corrected) this.message(reason === null ? `Opened ${file.name}` : `Opened ${file.name}. ${reason}`);
  }

  copyLink(): void {
    this.writeUrl();
    this.c.url.flush();
    copyLink(this.store.document, (text) => this.message(text));
  }

  embed(): void {
    copyEmbed(this.store.document, (text) => this.message(text));
  }

  message(text: string): void {
    this.c.toast.show(text);
  }

  /** The address bar follows the document, when it fits in a link; says once when it does not. */
  writeUrl(): void {
    const linkable = this.c.url.schedule(this.store.document);
    updateGalleryLink(this.store.document.params);
    if (!linkable && !this.unlinkable) this.message(unlinkableReason(this.store.document) ?? "");
    this.unlinkable = !linkable;
    this.linkState.set(linkable);
  }
}
