// The element's picture: three stacked canvases drawn by render's painter (a frame repaints only
// the moving point's area), the view fitted to the loop clear of the legend and the dock, and the
// sentence shown instead of a loop when there is none to show (no valid track: nothing half-drawn).
// The painter is render's LoopPainter: colour-by's and a track's steps come with their features' code.

import {
  LoopPainter,
  findLayerContexts,
  fitView,
  type ColourBy,
  type Frame,
  type Scene,
  type View,
  type Viewport,
} from "../render/index.ts";
import type { WidgetDisplay } from "./attributes.ts";
import { COLOUR, TRACK, type Loader } from "./lazy.ts";
import { LEGEND_HEIGHT, Legend } from "./legend.ts";

export class Stage {
  readonly frameEl = document.createElement("div");
  /** The top canvas: the image a screen reader meets (the others are hidden from it). */
  readonly image: HTMLCanvasElement;
  /** The sentence shown instead of a loop. */
  readonly notice = document.createElement("p");
  readonly painter: LoopPainter | null = null;
  viewport: Viewport = { width: 0, height: 0, dpr: 1 };
  view: View = { cx: 0, cy: 0, scale: 1 };
  readonly #canvases: HTMLCanvasElement[];

  constructor(warn: (message: string) => void) {
    this.frameEl.className = "frame";
    const canvas = () => this.frameEl.appendChild(document.createElement("canvas"));
    const curve = canvas(),
      marks = canvas(),
      moving = (this.image = canvas());
    curve.setAttribute("aria-hidden", "true");
    marks.setAttribute("aria-hidden", "true");
    this.#canvases = [curve, marks, moving];
    this.notice.className = "notice";
    this.notice.setAttribute("part", "notice");
    this.notice.hidden = true;
    const layers = findLayerContexts(curve, marks, moving);
    if (layers !== null) this.painter = new LoopPainter(layers);
    else warn("this browser gives no 2D canvas context; nothing will be drawn");
  }

  /** Sizes the canvases to the element's box; false when nothing changed (or nothing can be drawn). */
  resize(width: number, height: number, dpr: number): boolean {
    const was = this.viewport;
    if (this.painter === null || (was.width === width && was.height === height && was.dpr === dpr)) return false;
    this.viewport = { width, height, dpr };
    this.painter.resize(this.viewport);
    return true;
  }

  /** Fits `scene` to the frame, clear of the legend above and the controls below; places the legend. */
  fit(scene: Scene, legend: Legend, display: WidgetDisplay | undefined): void {
    const { width, height } = this.viewport;
    const by = display?.colourBy ?? "none";
    legend.show(scene.contour, by, width, height);
    // Keep the loop clear of the bottom bar and link when there is room to spare.
    const bottom = height >= 160 && (display?.controls || display?.appLink) ? 30 : 0;
    const top = Legend.fits(by, width, height) ? LEGEND_HEIGHT : 0;
    this.view = fitView(scene.contour.bounds, this.viewport, 0.05, { top, right: 0, bottom, left: 0 });
  }

  /** The sentence instead of a loop (blank layers), or (null) the loop again. */
  say(sentence: string | null): void {
    this.notice.textContent = sentence ?? "";
    this.notice.hidden = sentence === null;
    if (sentence === null) return;
    for (const c of this.#canvases) c.getContext("2d")?.clearRect(0, 0, c.width, c.height);
    this.painter?.invalidate();
  }

  /** Whether the painter can draw a frame coloured `by` now; else colour-by's code loads and `then` follows. */
  canPaint(by: ColourBy, load: Loader, then: () => void): boolean {
    const { painter } = this;
    if (painter === null) return false;
    if (by === "none" || painter.has("colour")) return true;
    load(COLOUR, (code) => {
      if (!painter.has("colour")) painter.addSteps(code.PAINT_STEPS);
      then();
    });
    return false;
  }

  draw(frame: Omit<Frame, "view">): void {
    const { painter } = this;
    if (painter === null) return;
    // A track's scene exists only once the track's code is in (loopSource.ts): its edges come with it.
    const track = TRACK.module;
    if (frame.scene.track != null && track !== null && !painter.has("track")) painter.addSteps(track.PAINT_STEPS);
    painter.draw({ ...frame, view: this.view });
  }
}
