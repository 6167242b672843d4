// x(t) and y(t) over one lap, stacked: the seed's second figure, with segment boundaries and a
// cursor at the tracing point. Unshifted, every segment starts at t = 0: the seed's first
// figure. The curves are drawn once into a layer; a frame adds only the cursor.

import { createLayer, type Ctx2D, type Layer } from "./layer.ts";
import type { Scene } from "./scene.ts";
import type { Theme } from "./theme.ts";
import type { Viewport } from "./view.ts";

export interface PlotOptions {
  /** Every segment drawn from t = 0 (the seed's first figure) instead of shifted into place. */
  unshifted: boolean;
}

const LEFT = 52,
  RIGHT = 10,
  TOP = 16,
  BOTTOM = 18,
  GAP = 10;
/** Segment boundaries are marked up to this many segments. */
const MAX_BOUNDARIES = 400;

interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

function formatValue(v: number): string {
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) return v.toExponential(2);
  return String(Number(v.toPrecision(4)));
}

export class PlotPainter {
  private viewport: Viewport = { width: 300, height: 150, dpr: 1 };
  private cache: { layer: Layer; key: string; scene: Scene } | null = null;
  private readonly point = new Float64Array(2);

  constructor(readonly ctx: Ctx2D) {}

  resize(viewport: Viewport): void {
    this.viewport = viewport;
    const w = Math.max(1, Math.round(viewport.width * viewport.dpr));
    const h = Math.max(1, Math.round(viewport.height * viewport.dpr));
    if (this.ctx.canvas.width !== w) this.ctx.canvas.width = w;
    if (this.ctx.canvas.height !== h) this.ctx.canvas.height = h;
  }

  private boxes(): [Box, Box] {
    const { width, height } = this.viewport;
    const h = (height - 2 * (TOP + BOTTOM) - GAP) / 2;
    const w = width - LEFT - RIGHT;
    return [
      { x: LEFT, y: TOP, w, h },
      { x: LEFT, y: TOP + h + BOTTOM + GAP + TOP, w, h },
    ];
  }

  draw(scene: Scene, t: number, options: PlotOptions, theme: Theme): void {
    const { ctx } = this;
    const dpr = this.viewport.dpr;
    const key = `${theme.name}|${options.unshifted}|${ctx.canvas.width}x${ctx.canvas.height}`;
    if (!this.cache || this.cache.scene !== scene || this.cache.key !== key) {
      const layer = createLayer(ctx.canvas.width, ctx.canvas.height);
      this.drawCurves(layer.ctx, scene, options, theme);
      this.cache = { layer, key, scene };
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    ctx.drawImage(this.cache.layer.canvas, 0, 0);

    // Cursor: a line at the tracing point's t and a dot on each curve.
    const { period, stepSize: T, bounds } = scene.contour;
    const span = options.unshifted ? T : period;
    const local = options.unshifted ? t - Math.floor(t / T) * T : t;
    scene.contour.writePointAt(t, this.point, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const [bx, by] = this.boxes();
    const ranges: [number, number][] = [
      [bounds.minX, bounds.maxX],
      [bounds.minY, bounds.maxY],
    ];
    [bx, by].forEach((box, axis) => {
      const x = box.x + (span > 0 ? (local / span) * box.w : 0);
      const [lo, hi] = ranges[axis];
      const v = this.point[axis];
      const y = box.y + box.h - (hi > lo ? ((v - lo) / (hi - lo)) * box.h : box.h / 2);
      ctx.strokeStyle = theme.tracer;
      ctx.globalAlpha = 0.6;
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(x, box.y);
      ctx.lineTo(x, box.y + box.h);
      ctx.stroke();
      ctx.globalAlpha = 1;
      ctx.beginPath();
      ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = theme.tracer;
      ctx.fill();
    });
  }

  private drawCurves(ctx: Ctx2D, scene: Scene, options: PlotOptions, theme: Theme): void {
    const dpr = this.viewport.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const { contour } = scene;
    const { period, stepSize: T, viaPointCount: n, bounds } = contour;
    const span = options.unshifted ? T : period;
    const boxes = this.boxes();
    const ranges: [number, number][] = [
      [bounds.minX, bounds.maxX],
      [bounds.minY, bounds.maxY],
    ];
    const names = ["x(t)", "y(t)"];
    const colours = [theme.plotX, theme.plotY];
    ctx.font = "10px system-ui, sans-serif";

    boxes.forEach((box, axis) => {
      const [lo, hi] = ranges[axis];
      const sy = hi > lo ? box.h / (hi - lo) : 0;
      const mapY = (v: number) => box.y + box.h - (sy > 0 ? (v - lo) * sy : box.h / 2);
      // Frame, segment boundaries, labels.
      ctx.strokeStyle = theme.grid;
      ctx.lineWidth = 1;
      ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
      if (!options.unshifted && n > 1 && n <= MAX_BOUNDARIES) {
        ctx.beginPath();
        for (let i = 1; i < n; i++) {
          const x = Math.round(box.x + ((i * T) / period) * box.w) + 0.5;
          ctx.moveTo(x, box.y);
          ctx.lineTo(x, box.y + box.h);
        }
        ctx.setLineDash([3, 3]);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      ctx.fillStyle = theme.text;
      ctx.textBaseline = "top";
      ctx.textAlign = "right";
      ctx.fillText(formatValue(hi), box.x - 4, box.y);
      ctx.textBaseline = "bottom";
      ctx.fillText(formatValue(lo), box.x - 4, box.y + box.h);
      ctx.textAlign = "left";
      ctx.fillText(options.unshifted ? `${names[axis]}, segments from t = 0` : names[axis], box.x, box.y - 2);
      ctx.textBaseline = "top";
      ctx.fillText("0", box.x, box.y + box.h + 3);
      ctx.textAlign = "right";
      ctx.fillText(`t = ${formatValue(span)}`, box.x + box.w, box.y + box.h + 3);
      ctx.textAlign = "left";

      ctx.save();
      ctx.beginPath();
      ctx.rect(box.x, box.y - 2, box.w, box.h + 4);
      ctx.clip();
      ctx.lineWidth = 1.25;
      ctx.lineJoin = "round";
      if (options.unshifted) this.unshiftedCurves(ctx, scene, axis, box, mapY, theme);
      else this.envelope(ctx, scene, axis, box, mapY, colours[axis]);
      ctx.restore();
    });
  }

  /** The lap's curve as, per pixel column, first → min → max → last: exact for dense data. */
  private envelope(
    ctx: Ctx2D,
    scene: Scene,
    axis: number,
    box: Box,
    mapY: (v: number) => number,
    colour: string,
  ): void {
    const b = scene.contour.bounds;
    const line = scene.polyline(Math.max(b.maxX - b.minX, b.maxY - b.minY, 1e-9) / 4000);
    const period = scene.contour.period;
    const columns = Math.max(1, Math.round(box.w * this.viewport.dpr));
    ctx.strokeStyle = colour;
    ctx.beginPath();
    let column = -1,
      first = 0,
      min = 0,
      max = 0,
      last = 0;
    const flush = () => {
      const x = box.x + ((column + 0.5) / columns) * box.w;
      ctx.lineTo(x, mapY(first));
      if (max !== min) {
        ctx.lineTo(x, mapY(min));
        ctx.lineTo(x, mapY(max));
      }
      ctx.lineTo(x, mapY(last));
    };
    for (let k = 0; k < line.count; k++) {
      const v = line.xy[2 * k + axis];
      const c = Math.min(columns - 1, Math.floor((line.t[k] / period) * columns));
      if (c !== column) {
        if (column >= 0) flush();
        column = c;
        first = min = max = last = v;
      } else {
        if (v < min) min = v;
        if (v > max) max = v;
        last = v;
      }
    }
    if (column >= 0) flush();
    ctx.stroke();
  }

  /** Segment i drawn as x_i(u), u ∈ [0, T], all from the same origin, coloured by index. */
  private unshiftedCurves(
    ctx: Ctx2D,
    scene: Scene,
    axis: number,
    box: Box,
    mapY: (v: number) => number,
    theme: Theme,
  ): void {
    const { stepSize: T, viaPointCount: n } = scene.contour;
    const samples = Math.max(8, Math.min(96, Math.floor(200_000 / n)));
    const colours = theme.segmentColours;
    const p = this.point;
    for (let c = 0; c < colours.length; c++) {
      ctx.strokeStyle = colours[c];
      ctx.beginPath();
      for (let i = c; i < n; i += colours.length) {
        for (let k = 0; k <= samples; k++) {
          const u = (k / samples) * T;
          scene.contour.writePointAt(i * T + u, p, 0);
          const x = box.x + (k / samples) * box.w;
          if (k === 0) ctx.moveTo(x, mapY(p[axis]));
          else ctx.lineTo(x, mapY(p[axis]));
        }
      }
      ctx.stroke();
    }
  }
}
