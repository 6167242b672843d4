// Tracks in the app, wired: the Track folder (trackFields.ts) placed after the Contour folder, the
// draw's progress, Cancel and failure (trackWatch.ts), the readout's words (trackWords.ts) and the
// track files (trackExports.ts). The loop itself comes from stage/loopSource.ts like any other:
// a track's keys in the document make it generateTrack's draw, in the worker.

import type GUI from "lil-gui";
import type { Generated } from "../../core/index.ts";
import type { SceneTrack } from "../../render/index.ts";
import type { Scene } from "../../render/index.ts";
import type { LoopSource } from "../stage/loopSource.ts";
import type { DocumentStore } from "../store/index.ts";
import { asGeneratedTrack, exportTrackFile, type TrackFile } from "./trackExports.ts";
import { TrackFields } from "./trackFields.ts";
import { TrackWatch } from "./trackWatch.ts";
import { trackReadout } from "./trackWords.ts";

/** Checks for a draw starting, a loop arriving and the verdict this often while a track is about. */
const POLL_MS = 150;

export class TrackControls {
  readonly watch: TrackWatch;
  private fields: TrackFields | null = null;
  private readonly words: HTMLSpanElement;
  private readonly unsubscribe: () => void;
  private poll: ReturnType<typeof setInterval> | null = null;
  private seen: Scene | null = null;
  private said = "";

  constructor(
    private readonly store: DocumentStore,
    private readonly loop: LoopSource,
    status: HTMLElement | undefined,
    private readonly toast: { show(text: string): void },
    disposers: (() => void)[],
  ) {
    this.watch = new TrackWatch({
      store,
      drawing: () => loop.drawingTrack,
      attempt: () => loop.trackAttempt,
      abort: () => loop.abort(),
      shown: () => loop.shownDocument,
      message: (text) => toast.show(text),
      status,
      changed: () => this.show(),
    });
    // The readout's track part: beside the readout in the status line.
    this.words = document.createElement("span");
    this.words.className = "track-readout";
    this.words.hidden = true;
    const readout = status?.querySelector("#readout");
    if (readout) readout.after(this.words);
    else status?.append(this.words);
    this.unsubscribe = store.subscribe(() => this.follow(true));
    disposers.push(() => this.dispose());
    this.follow();
  }

  /** The loop on screen's track, or null. */
  get shown(): SceneTrack | null {
    return this.loop.scene.track ?? null;
  }

  /** The readout's words: the verdict, attempts and margins of the track shown, or "". */
  readout(): string {
    if (this.store.document.track === null && this.watch.problem === null) return "";
    return trackReadout(this.shown);
  }

  /** The Track folder's words. */
  verdict(): string {
    const problem = this.watch.problem;
    const words = trackReadout(this.shown);
    if (problem !== null) return words === "" ? problem : `${problem}. Shown: ${words}`;
    if (this.store.document.track === null) return "Off: turn it on to draw the loop as a track of width w.";
    return words === "" ? "Drawing the track…" : words;
  }

  /** The Track folder in `gui`, right after its first folder (the Contour's). */
  attach(gui: GUI): void {
    const folder = gui.addFolder("Track").close();
    folder.domElement.classList.add("track-folder");
    const first = gui.folders[0];
    if (first !== undefined && first !== folder) first.domElement.after(folder.domElement);
    this.fields = new TrackFields(folder, {
      store: this.store,
      message: (text) => this.toast.show(text),
      verdict: () => this.verdict(),
      cancel: () => {
        if (!this.watch.cancel()) this.toast.show("No track is being drawn");
      },
      save: (file) => this.save(file),
    });
  }

  /** `generated` as its files describe it: with its track object when it is the track on screen. */
  fileLoop(generated: Generated): Generated {
    return asGeneratedTrack(generated, this.shown) ?? generated;
  }

  save(file: TrackFile): void {
    const generated: Generated = this.loop.generated;
    const track = asGeneratedTrack(generated, this.shown);
    if (track === null) {
      this.toast.show("The loop on screen is not a track: turn Track on in the Track folder first");
      return;
    }
    const problem = exportTrackFile(file, track);
    if (problem !== null) this.toast.show(problem);
  }

  dispose(): void {
    this.unsubscribe();
    if (this.poll !== null) clearInterval(this.poll);
    this.poll = null;
    this.watch.dispose();
    this.words.remove();
  }

  /** Watches while a track is in the document or on screen, or a loop is being made. */
  private follow(force = false): void {
    this.tick(force);
    if (this.poll === null) this.poll = setInterval(() => this.tick(), POLL_MS);
  }

  private tick(force = false): void {
    const scene = this.loop.scene;
    if (this.loop.drawingTrack) this.watch.started();
    if (scene !== this.seen) {
      this.seen = scene;
      if (scene.track != null) this.watch.arrived();
    }
    this.show(force);
    const about = this.store.document.track !== null || this.shown !== null || this.loop.pending;
    if (!about && this.poll !== null) {
      clearInterval(this.poll);
      this.poll = null;
    }
  }

  /** The readout's part and the folder follow the loop shown. */
  private show(force = true): void {
    const text = this.readout();
    const line = text === "" ? "" : `· ${text}`;
    if (this.words.textContent !== line) this.words.textContent = line;
    this.words.hidden = text === "";
    const verdict = this.verdict();
    if (force || verdict !== this.said) this.fields?.refresh();
    this.said = verdict;
  }
}
