// Draws one frame: a scene, a view, a time and display options. Given three stacked canvases
// (curve, marks, moving parts) it redraws the curve and the marks only when what they show
// changes, the pen-mode curve grows incrementally, and a frame clears and redraws only the
// moving parts' own area: software rasterizers (no GPU) fill a 4K canvas in milliseconds,
// so a frame must not touch every pixel. Given one canvas, it draws everything every frame
// (small pictures, e.g. an embedded widget).

import { createLayer, type Ctx2D } from "./layer.ts";
import { drawSamples, drawViaBox, drawViaPoints, strokeRange, type Surface } from "./marks.ts";
import type { DisplayOptions } from "./options.ts";
import { indexAtTime, type Scene, type ScenePolyline } from "./scene.ts";
import type { Theme } from "./theme.ts";
import { ARROW_REACH, drawTracer } from "./tracer.ts";
import { emptyBox, growBox, tracePolyline, type DeviceTransform, type DirtyBox } from "./trace.ts";
import { deviceTransform, sameView, type View, type Viewport } from "./view.ts";

export interface Frame {
  scene: Scene;
  view: View;
  /** Global time of the tracing point. */
  t: number;
  options: DisplayOptions;
  theme: Theme;
}

/** Stacked canvases of equal size, bottom to top. `curve` is opaque, the others transparent. */
export interface PainterLayers {
  curve: Ctx2D;
  marks: Ctx2D;
  moving: Ctx2D;
}

/** Flattening tolerance in CSS pixels. */
export const TOLERANCE_PX = 0.3;
const TRAIL_CHUNKS = 8;

interface LayerState {
  key: string;
  scene: Scene | null;
  view: View | null;
  line: ScenePolyline | null;
  /** Pen mode: polyline drawn up to this index. */
  drawnTo: number;
}

const blank = (): LayerState => ({ key: "", scene: null, view: null, line: null, drawnTo: 0 });

export class ContourPainter {
  private viewport: Viewport = { width: 300, height: 150, dpr: 1 };
  private readonly layers: PainterLayers;
  private readonly single: boolean;
  private curve = blank();
  private marks = blank();
  private readonly dirty = new Float64Array(4);
  private readonly point = new Float64Array(2);

  constructor(target: Ctx2D | PainterLayers) {
    this.single = !("curve" in target);
    this.layers = "curve" in target ? target : { curve: target, marks: target, moving: target };
    emptyBox(this.dirty);
  }

  private contexts(): Ctx2D[] {
    const { curve, marks, moving } = this.layers;
    return this.single ? [curve] : [curve, marks, moving];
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
    this.dirty[0] = this.dirty[1] = -Infinity;
    this.dirty[2] = this.dirty[3] = Infinity;
  }

  /** Forces rasterization of everything drawn so far (for timing). */
  flush(): void {
    for (const ctx of this.contexts()) ctx.getImageData(0, 0, 1, 1);
  }

  /** The picture as one PNG at device resolution. */
  async toPNG(): Promise<Blob> {
    const { width, height } = this.layers.curve.canvas;
    const out = createLayer(width, height);
    for (const ctx of this.contexts()) out.ctx.drawImage(ctx.canvas, 0, 0);
    const canvas = out.canvas;
    if ("convertToBlob" in canvas) return canvas.convertToBlob({ type: "image/png" });
    return new Promise((resolve, reject) =>
      canvas.toBlob((b) => (b ? resolve(b) : reject(new Error("PNG encoding failed"))), "image/png"),
    );
  }

  draw(frame: Frame): void {
    const { scene, view, t, options, theme } = frame;
    const vp = this.viewport;
    const { curve: curveCtx, marks: marksCtx, moving: movingCtx } = this.layers;
    const W = curveCtx.canvas.width,
      H = curveCtx.canvas.height;
    const tf = deviceTransform(view, vp);
    const line = scene.polyline(TOLERANCE_PX / view.scale);
    const surface = (ctx: Ctx2D): Surface => ({ ctx, width: W, height: H, dpr: vp.dpr, tf });
    const pen = options.mode === "pen";
    const tracerIndex = indexAtTime(line, t);
    scene.contour.writePointAt(t, this.point, 0);
    const px = tf[0] * this.point[0] + tf[2];
    const py = tf[1] * this.point[1] + tf[3];

    for (const ctx of this.contexts()) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.globalAlpha = 1;
    }

    // Curve: whole, or (pen) grown from where the last frame stopped.
    const curveKey = `${theme.name}|${options.mode}|${options.colourSegments}|${options.lineWidth}|${W}x${H}`;
    const c = this.curve;
    const curveValid =
      !this.single &&
      c.key === curveKey &&
      c.scene === scene &&
      c.line === line &&
      c.view !== null &&
      sameView(c.view, view);
    const paintBackground = () => {
      curveCtx.fillStyle = theme.background;
      curveCtx.fillRect(0, 0, W, H);
    };
    if (pen) {
      if (curveValid && tracerIndex >= c.drawnTo) {
        if (tracerIndex > c.drawnTo)
          strokeRange(surface(curveCtx), scene, line, c.drawnTo, tracerIndex, options, theme, theme.curve);
      } else {
        paintBackground();
        strokeRange(surface(curveCtx), scene, line, 0, tracerIndex, options, theme, theme.curve);
      }
      this.curve = { key: curveKey, scene, view, line, drawnTo: tracerIndex };
    } else if (!curveValid) {
      paintBackground();
      strokeRange(surface(curveCtx), scene, line, 0, line.count - 1, options, theme, theme.curve);
      this.curve = { key: curveKey, scene, view, line, drawnTo: 0 };
    }

    // Marks: via-point box, via points and numbers, random points.
    const marksKey = `${theme.name}|${options.viaBox}|${options.viaPoints}|${options.viaNumbers}|${options.randomPoints}|${options.naivePoints}|${W}x${H}`;
    const m = this.marks;
    if (this.single || m.key !== marksKey || m.scene !== scene || m.view === null || !sameView(m.view, view)) {
      if (!this.single) marksCtx.clearRect(0, 0, W, H);
      const s = surface(marksCtx);
      if (options.viaBox) drawViaBox(s, scene, theme);
      if (options.viaPoints) drawViaPoints(s, scene, options, theme);
      drawSamples(s, scene, options, theme);
      this.marks = { key: marksKey, scene, view, line: null, drawnTo: 0 };
    }

    // Moving parts: clear only where the last frame drew them.
    const box: DirtyBox = this.dirty;
    if (!this.single) {
      if (box[0] === -Infinity) movingCtx.clearRect(0, 0, W, H);
      else if (box[0] <= box[2]) movingCtx.clearRect(box[0] - 2, box[1] - 2, box[2] - box[0] + 4, box[3] - box[1] + 4);
    }
    emptyBox(box);
    const moving = surface(movingCtx);
    const reach = Math.max(options.lineWidth + 2, 8) * vp.dpr;
    if (pen) {
      // The last bit, from the polyline to the exact tracing point.
      const qx = tf[0] * line.xy[2 * tracerIndex] + tf[2],
        qy = tf[1] * line.xy[2 * tracerIndex + 1] + tf[3];
      movingCtx.beginPath();
      movingCtx.moveTo(qx, qy);
      movingCtx.lineTo(px, py);
      movingCtx.lineWidth = options.lineWidth * vp.dpr;
      movingCtx.lineCap = "round";
      movingCtx.strokeStyle = options.colourSegments
        ? theme.segmentColours[Math.floor(t / scene.contour.stepSize) % theme.segmentColours.length]
        : theme.curve;
      movingCtx.stroke();
      growBox(box, qx, qy, reach);
    } else {
      this.drawTrail(moving, scene, line, t, px, py, options, theme, box);
    }
    growBox(box, px, py, options.velocity || options.acceleration ? ARROW_REACH * vp.dpr : reach);
    drawTracer(moving, scene, t, px, py, options, theme);
    if (box[0] <= box[2]) {
      const pad = reach;
      box[0] -= pad;
      box[1] -= pad;
      box[2] += pad;
      box[3] += pad;
    }
  }

  /** The last stretch of the lap behind the tracing point, fading with age. */
  private drawTrail(
    s: Surface,
    scene: Scene,
    line: ScenePolyline,
    t: number,
    px: number,
    py: number,
    options: DisplayOptions,
    theme: Theme,
    box: DirtyBox,
  ): void {
    const { period, stepSize } = scene.contour;
    const span = Math.min(0.25 * period, 1.5 * stepSize);
    const { ctx } = s;
    const tf: DeviceTransform = s.tf;
    ctx.lineWidth = (options.lineWidth + 1.5) * s.dpr;
    ctx.lineCap = "round";
    ctx.lineJoin = "round";
    ctx.strokeStyle = theme.trail;
    const current = indexAtTime(line, t);
    for (let j = TRAIL_CHUNKS - 1; j >= 0; j--) {
      ctx.globalAlpha = 0.9 * (1 - j / TRAIL_CHUNKS);
      ctx.beginPath();
      let a = t - (span * (j + 1)) / TRAIL_CHUNKS;
      const b = t - (span * j) / TRAIL_CHUNKS;
      if (a < 0) {
        // Just after t = 0 the older chunks lie at the end of the lap: a chunk wholly there
        // stops at its own end (else it overdraws newer ones and adds a piece at t = 0).
        const whole = j > 0 && b <= 0;
        const to = whole ? Math.min(line.count - 1, indexAtTime(line, b + period) + 1) : line.count - 1;
        tracePolyline(ctx, line.xy, indexAtTime(line, a + period), to, tf, s.width, s.height, box);
        if (whole) {
          ctx.stroke();
          continue;
        }
        a = 0;
      }
      const from = indexAtTime(line, a);
      if (j === 0) {
        tracePolyline(ctx, line.xy, from, current, tf, s.width, s.height, box);
        if (current === from) ctx.moveTo(tf[0] * line.xy[2 * from] + tf[2], tf[1] * line.xy[2 * from + 1] + tf[3]);
        ctx.lineTo(px, py);
      } else {
        tracePolyline(
          ctx,
          line.xy,
          from,
          Math.min(line.count - 1, indexAtTime(line, b) + 1),
          tf,
          s.width,
          s.height,
          box,
        );
      }
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }
}
