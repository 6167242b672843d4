// Edit mode: which via point is selected, the handle scales for the view, and the edit actions
// (insert, delete, re-randomise, reset) as commands to the document store. Selection is a view
// setting, not part of the document: undo is for the loop, not for what was clicked.

import type { ViaPoint } from "../../core/index.ts";
import { handleScales, type EditOverlay, type LiveEdit, type Scene, type View } from "../../render/index.ts";
import { curveViaPoint } from "../../core/internal.ts";
import type { ViewSettings } from "../store/viewSettings.ts";
import { randomViaPoint, viaPointsOf, type DocumentStore } from "../store/index.ts";
import type { Settings } from "../store/settings.ts";
import { deviceWords } from "../page/device.ts";

export interface EditHost {
  readonly store: DocumentStore;
  readonly settings: Settings<ViewSettings>;
  /** The loop on screen. */
  scene(): Scene;
  view(): View;
  message(text: string): void;
}

export class EditMode {
  private overlayCache: EditOverlay | null = null;
  /** Scales held while a handle is dragged: the handle must stay under the pointer. */
  private heldScales: { velocityScale: number; accelerationScale: number } | null = null;
  /** The drag under way: the painter keeps what does not move in its cached layers. */
  private live: LiveEdit | null = null;
  private drags = 0;

  constructor(private readonly host: EditHost) {}

  get active(): boolean {
    return this.host.settings.current.editing;
  }

  get selected(): number | null {
    return this.host.settings.current.selected;
  }

  toggle(): void {
    const editing = !this.active;
    this.host.settings.update({ editing });
    this.host.message(editing ? deviceWords().editMode : "Edit mode off");
  }

  select(index: number | null): void {
    this.host.settings.update({ selected: index });
  }

  /** The selection stays on a via point that exists (after a delete or an undo). */
  clampSelection(count: number): void {
    const i = this.selected;
    if (i !== null && i >= count) this.select(count > 0 ? count - 1 : null);
  }

  /** What the painter shows of the edit: null outside edit mode. Same object while nothing changes. */
  overlay(): EditOverlay | null {
    if (!this.active) return (this.overlayCache = null);
    const scales = this.heldScales ?? handleScales(this.host.scene(), this.host.view().scale);
    const selected = this.selected;
    const c = this.overlayCache;
    if (
      c === null ||
      c.selected !== selected ||
      c.velocityScale !== scales.velocityScale ||
      c.accelerationScale !== scales.accelerationScale ||
      c.live !== this.live
    ) {
      this.overlayCache = { selected, ...scales, live: this.live };
    }
    return this.overlayCache;
  }

  /** A drag of via point `index` starts: the handle scales hold still until it ends. */
  beginDrag(index: number): void {
    const o = this.overlay();
    this.heldScales = o === null ? null : { velocityScale: o.velocityScale, accelerationScale: o.accelerationScale };
    this.live = { id: ++this.drags, index };
  }

  endDrag(): void {
    this.heldScales = null;
    this.live = null;
  }

  /** Via point `index` becomes `point`; `finished` false while a drag goes on. */
  setPoint(index: number, point: ViaPoint, finished: boolean): void {
    this.say(this.host.store.dispatch({ type: "setViaPoint", index, point }, finished));
  }

  /** A via point where the curve is at time t, with the curve's own velocity and acceleration. */
  insertAt(t: number): void {
    const { contour } = this.host.scene();
    const index = (Math.floor(t / contour.stepSize) % contour.viaPointCount) + 1;
    const point = curveViaPoint(contour, t);
    const before = this.host.store.document;
    this.say(this.host.store.dispatch({ type: "insertViaPoint", index, point }));
    if (this.host.store.document !== before) this.select(index);
  }

  deleteSelected(): void {
    const i = this.needSelection();
    if (i === null) return;
    const before = this.host.store.document;
    this.say(this.host.store.dispatch({ type: "deleteViaPoint", index: i }));
    if (this.host.store.document !== before) this.clampSelection(viaPointsOf(this.host.store.document).length);
  }

  rerandomiseSelected(): void {
    const i = this.needSelection();
    if (i === null) return;
    this.setPoint(i, randomViaPoint(this.host.store.document, Math.random), true);
  }

  resetToSeed(): void {
    if (this.host.store.document.viaPoints === null) return this.host.message("No hand edits to drop");
    this.host.store.dispatch({ type: "resetToSeed" });
  }

  private needSelection(): number | null {
    const i = this.selected;
    if (!this.active || i === null) {
      this.host.message("Select a via point first: press E for edit mode, then click one");
      return null;
    }
    return i;
  }

  private say(notes: readonly string[]): void {
    for (const note of notes) this.host.message(note);
  }
}
