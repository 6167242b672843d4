// Draws one frame: a scene, a view, a time and display options. Given three stacked canvases
// (curve, marks, moving parts) it redraws the curve and the marks only when what they show
// changes, the pen-mode curve grows incrementally, and a frame clears and redraws only the
// moving parts' own area: software rasterizers (no GPU) fill a 4K canvas in milliseconds,
// so a frame must not touch every pixel. A curve of very many points (n = 10 000: over half a
// million) is stroked into its layer over several frames, CURVE_POINTS_PER_FRAME at a time, so
// that no frame blocks the page; `unfinished` says when another frame is needed, and finish()
// draws the rest at once (what a PNG export should call before it reads the canvases). Given one canvas, it draws everything every frame
// (small pictures, e.g. an embedded widget). Colour-by, a track's edges and edit mode's handles
// are painter steps it is given (PainterSteps): painter.ts's ContourPainter has all of them, the
// widget adds each with its feature's code; without one, that part is drawn plain or not at all.

import type { ColourStroke, Ctx2D, LayerCanvas, PainterLayers, Surface } from "./layer.ts";
import type { EditOverlay, LiveEdit } from "./handles.ts";
import { blank, drawnFrom, sameOverlay, shows, type Frame } from "./layerState.ts";
import type { EDIT_STEPS } from "./liveEdit.ts";
import { drawSamples, drawViaBox, drawViaPoints, strokeRange } from "./marks.ts";
import { FULL_MARKS, markStyleFor, screenSpacing, type MarkStyle } from "./markStyle.ts";
import { layerOptions, type DisplayOptions } from "../scene/options.ts";
import { indexAtTime, type Scene, type ScenePolyline } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";
import { ARROW_REACH, drawTracer } from "./tracingPoint.ts";
import { drawTrail } from "./trail.ts";
import type { TRACK_STEPS } from "./trackPaint.ts";
import { emptyBox, growBox, type DeviceTransform, type DirtyBox } from "./polylinePath.ts";
import { deviceTransform, type Viewport } from "../scene/view.ts";

export type { PainterLayers } from "./layer.ts";
export type { Frame } from "./layerState.ts";

/** The parts of a frame a painter draws only when given their code (each one a constant of its module). */
export interface PainterSteps {
  /** Colour by speed or curvature (colourRuns.ts's COLOUR_STEPS); without it, the curve is plain. */
  colour?: ColourStroke;
  /** A track's edges and start line (trackPaint.ts's TRACK_STEPS); without it, the centre line only. */
  track?: typeof TRACK_STEPS;
  /** Edit mode's handles and drag (liveEdit.ts's EDIT_STEPS); without it, no handles. */
  edit?: typeof EDIT_STEPS;
}

/** Flattening tolerance in CSS pixels. */
export const TOLERANCE_PX = 0.3;
/**
 * Curve points stroked into the cached curve layer per frame, at most: about 25 ms in a
 * software rasterizer. Loops of up to about n = 1000 have fewer and are drawn in one frame.
 */
export const CURVE_POINTS_PER_FRAME = 65_536;

const CURVE_OPTIONS = layerOptions("curve");
const MARKS_OPTIONS = layerOptions("marks");

/** What the three layer steps of one frame share. */
interface FrameStep {
  readonly frame: Frame;
  readonly line: ScenePolyline;
  /** Device pixels. */
  readonly width: number;
  readonly height: number;
  readonly surface: (ctx: Ctx2D) => Surface;
  /** The polyline point at or before the tracing point, and the tracing point in device pixels. */
  readonly tracerIndex: number;
  readonly pointX: number;
  readonly pointY: number;
  readonly edit: EditOverlay | null;
  readonly live: LiveEdit | null;
}

export class LoopPainter {
  private viewport: Viewport = { width: 300, height: 150, dpr: 1 };
  private readonly layers: PainterLayers;
  private readonly single: boolean;
  private curve = blank();
  private marks = blank();
  private readonly dirty = new Float64Array(4);
  private readonly point = new Float64Array(2);
  /** The curve layer still lacks part of the curve (or, pen mode, of the trace so far). */
  private partial = false;
  private lastFrame: Frame | null = null;
  private style: MarkStyle = FULL_MARKS;
  private readonly steps: PainterSteps;

  constructor(target: Ctx2D | PainterLayers, steps: PainterSteps = {}) {
    this.steps = { ...steps };
    this.single = !("curve" in target);
    this.layers = "curve" in target ? target : { curve: target, marks: target, moving: target };
    emptyBox(this.dirty);
  }

  /** Adds painter steps (a feature's code has arrived); the next frame redraws every layer with them. */
  addSteps(steps: PainterSteps): void {
    Object.assign(this.steps, steps);
    this.invalidate();
  }

  /** Whether the painter has the step `name` (else that part of a frame is drawn plain or not at all). */
  has(name: keyof PainterSteps): boolean {
    return this.steps[name] !== undefined;
  }

  private contexts(): Ctx2D[] {
    const { curve, marks, moving } = this.layers;
    return this.single ? [curve] : [curve, marks, moving];
  }

  /** The canvases it draws on, bottom to top (one when it was given one): what a PNG composites. */
  canvases(): LayerCanvas[] {
    return this.contexts().map((ctx) => ctx.canvas);
  }

  /** How the marks layer last drew the via points and the random points (thinned when crowded). */
  get marksStyle(): MarkStyle {
    return this.style;
  }

  /** Whether the last frame left part of the curve to the next ones: draw another frame. */
  get unfinished(): boolean {
    return this.partial;
  }

  /** Draws the last frame again until the curve layer holds all of it. */
  finish(): void {
    for (let guard = 0; this.partial && this.lastFrame !== null && guard < 10_000; guard++) this.draw(this.lastFrame);
  }

  /**
   * Strokes points from..to of the curve into its layer, or (a layered painter, a long run)
   * the first CURVE_POINTS_PER_FRAME of them; returns the index it got to.
   */
  private strokeCurve(
    s: Surface,
    scene: Scene,
    line: ScenePolyline,
    from: number,
    to: number,
    options: DisplayOptions,
    theme: Theme,
  ): number {
    const end = this.single ? to : Math.min(to, from + CURVE_POINTS_PER_FRAME);
    strokeRange(s, scene, line, from, end, options, theme, theme.curve);
    return end;
  }

  /** Sizes the canvases to the viewport at device resolution. */
  resize(viewport: Viewport): void {
    this.viewport = viewport;
    const w = Math.max(1, Math.round(viewport.width * viewport.dpr));
    const h = Math.max(1, Math.round(viewport.height * viewport.dpr));
    for (const ctx of this.contexts()) {
      if (ctx.canvas.width !== w) ctx.canvas.width = w;
      if (ctx.canvas.height !== h) ctx.canvas.height = h;
    }
    this.invalidate();
  }

  getViewport(): Viewport {
    return this.viewport;
  }

  /** Forget what the layers hold: the next frame redraws all of them. */
  invalidate(): void {
    this.curve = blank();
    this.marks = blank();
    this.partial = false;
    this.dirty[0] = this.dirty[1] = -Infinity;
    this.dirty[2] = this.dirty[3] = Infinity;
  }

  /** Forces rasterization of everything drawn so far (for timing). */
  flush(): void {
    for (const ctx of this.contexts()) ctx.getImageData(0, 0, 1, 1);
  }

  /** One frame: the curve layer, then the marks, then the moving parts, each only as far as it changed. */
  draw(frame: Frame): void {
    const { view, t } = frame;
    const { dpr } = this.viewport;
    const { curve } = this.layers;
    const width = curve.canvas.width,
      height = curve.canvas.height;
    const toDevice = deviceTransform(view, this.viewport);
    const line = frame.scene.polyline(TOLERANCE_PX / view.scale);
    frame.scene.contour.writePointAt(t, this.point, 0);
    for (const ctx of this.contexts()) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.globalAlpha = 1;
    }
    // A drag in edit mode: the cached layers keep what does not move (liveEdit.ts).
    const edit = frame.edit ?? null;
    // A track's edges follow the whole loop: a drag on one redraws the layers (n ≤ 100 is cheap).
    const tracked = frame.scene.track != null;
    const editing = this.steps.edit;
    const live =
      !this.single && frame.options.mode !== "pen" && edit !== null && !tracked && editing ? edit.live : null;
    const step: FrameStep = {
      frame,
      line,
      width,
      height,
      surface: (ctx) => ({ ctx, width, height, dpr, toDevice, colour: this.steps.colour }),
      tracerIndex: indexAtTime(line, t),
      pointX: toDevice[0] * this.point[0] + toDevice[2],
      pointY: toDevice[1] * this.point[1] + toDevice[3],
      edit,
      live,
    };
    this.drawCurveLayer(step);
    this.drawMarksLayer(step);
    this.drawMovingLayer(step, toDevice);
  }

  /** The curve: whole, or (pen) grown from where the last frame stopped, or (a drag) its still part. */
  private drawCurveLayer(step: FrameStep): void {
    const { frame, line, width, height, live, tracerIndex } = step;
    const { scene, options, theme } = frame;
    const ctx = this.layers.curve;
    const pen = options.mode === "pen";
    const drawnCurve = this.curve;
    const curveValid =
      !this.single &&
      (live !== null || drawnCurve.line === line) &&
      shows(drawnCurve, frame, CURVE_OPTIONS, width, height, live);
    const s = step.surface(ctx);
    const paint = this.steps.track;
    const track = paint === undefined ? null : (scene.track ?? null);
    const paintBackground = () => {
      ctx.fillStyle = theme.background;
      ctx.fillRect(0, 0, width, height);
      if (track !== null) paint?.edges(s, track, theme, options.lineWidth);
    };
    // drawnTo: how far the layer holds the curve (all of it but for a large loop's first frames).
    const wanted = pen ? tracerIndex : line.count - 1;
    if (pen) {
      if (curveValid && tracerIndex >= drawnCurve.drawnTo) {
        if (tracerIndex > drawnCurve.drawnTo)
          drawnCurve.drawnTo = this.strokeCurve(s, scene, line, drawnCurve.drawnTo, tracerIndex, options, theme);
      } else {
        paintBackground();
        const to = this.strokeCurve(s, scene, line, 0, tracerIndex, options, theme);
        if (track !== null) paint?.startLine(s, track, theme);
        this.curve = drawnFrom(frame, width, height, line, to);
      }
    } else if (!curveValid) {
      paintBackground();
      let to = wanted;
      if (live !== null) this.steps.edit?.strokeStill(s, scene, line, live, options, theme);
      else to = this.strokeCurve(s, scene, line, 0, wanted, options, theme);
      if (track !== null) paint?.startLine(s, track, theme);
      this.curve = drawnFrom(frame, width, height, line, to, live);
    } else if (live === null && drawnCurve.drawnTo < wanted) {
      drawnCurve.drawnTo = this.strokeCurve(s, scene, line, drawnCurve.drawnTo, wanted, options, theme);
    }
    this.partial = !this.single && this.curve.drawnTo < wanted;
    this.lastFrame = frame;
  }

  /** Via-point box, via points and numbers, random points (a drag: the still ones), handles. */
  private drawMarksLayer(step: FrameStep): void {
    const { frame, width, height, live, edit } = step;
    const { scene, options, theme } = frame;
    const fresh =
      !this.single &&
      shows(this.marks, frame, MARKS_OPTIONS, width, height, live) &&
      (live !== null || sameOverlay(this.marks.edit, edit));
    if (fresh) return;
    if (!this.single) this.layers.marks.clearRect(0, 0, width, height);
    const marks = step.surface(this.layers.marks);
    const { dpr } = this.viewport;
    const style = (this.style = markStyleFor(
      screenSpacing(scene.via, marks.toDevice, width, height, dpr),
      options.randomPoints ? screenSpacing(scene.random, marks.toDevice, width, height, dpr) : Infinity,
    ));
    if (options.viaBox) drawViaBox(marks, scene, theme);
    if (live !== null) {
      if (options.viaPoints) this.steps.edit?.stillViaPoints(marks, scene, live, options, theme, style);
    } else {
      if (options.viaPoints) drawViaPoints(marks, scene, options, theme, style);
      drawSamples(marks, scene, options, theme, style);
      if (edit !== null) this.steps.edit?.handles(marks, scene, edit, theme);
    }
    this.marks = drawnFrom(frame, width, height, null, 0, live);
  }

  /** The tracing point, its arrows and trail (or the pen's last bit): cleared only where the last frame drew. */
  private drawMovingLayer(step: FrameStep, toDevice: DeviceTransform): void {
    const { frame, line, width, height, live, edit, tracerIndex, pointX, pointY } = step;
    const { scene, t, options, theme } = frame;
    const { dpr } = this.viewport;
    const ctx = this.layers.moving;
    const box: DirtyBox = this.dirty;
    if (!this.single) {
      if (box[0] === -Infinity) ctx.clearRect(0, 0, width, height);
      else if (box[0] <= box[2]) ctx.clearRect(box[0] - 2, box[1] - 2, box[2] - box[0] + 4, box[3] - box[1] + 4);
    }
    emptyBox(box);
    const moving = step.surface(ctx);
    if (live !== null && edit !== null)
      this.steps.edit?.liveParts(moving, scene, line, edit, live, options, theme, this.style, box);
    const reach = Math.max(options.lineWidth + 2, 8) * dpr;
    if (options.mode === "pen") {
      // The last bit, from the polyline to the exact tracing point.
      const lineX = toDevice[0] * line.xy[2 * tracerIndex] + toDevice[2],
        lineY = toDevice[1] * line.xy[2 * tracerIndex + 1] + toDevice[3];
      ctx.beginPath();
      ctx.moveTo(lineX, lineY);
      ctx.lineTo(pointX, pointY);
      ctx.lineWidth = options.lineWidth * dpr;
      ctx.lineCap = "round";
      const colour = this.steps.colour;
      ctx.strokeStyle =
        options.colourBy !== "none" && colour !== undefined
          ? colour.at(scene, line, options.colourBy, tracerIndex)
          : options.colourSegments
            ? theme.segmentColours[Math.floor(t / scene.contour.stepSize) % theme.segmentColours.length]
            : theme.curve;
      ctx.stroke();
      growBox(box, lineX, lineY, reach);
    } else {
      drawTrail(moving, scene, line, t, pointX, pointY, options, theme, box);
    }
    growBox(box, pointX, pointY, options.velocity || options.acceleration ? ARROW_REACH * dpr : reach);
    drawTracer(moving, scene, t, pointX, pointY, options, theme);
    if (box[0] <= box[2]) {
      box[0] -= reach;
      box[1] -= reach;
      box[2] += reach;
      box[3] += reach;
    }
  }
}
