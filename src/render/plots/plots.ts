// Quantities over one lap, stacked, one plot per series: x(t) and y(t) are the seed's second
// figure, with segment boundaries and a cursor at the tracing point. Unshifted, every segment
// starts at t = 0: the seed's first figure. A series is a label, a colour, a range, its value
// at t and dense samples, so another quantity (speed, curvature) is one more entry. The curves
// are drawn once into a layer; a frame adds only the cursor.

import { createLayer, type Ctx2D, type Layer } from "../frame/layer.ts";
import { plotTolerance, type Scene } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";
import type { Viewport } from "../scene/view.ts";

export interface PlotOptions {
  /** Every segment drawn from t = 0 (the seed's first figure) instead of shifted into place. */
  unshifted: boolean;
  /** The horizontal axis: time (the default) or arc length, for series whose samples carry s. */
  against?: "t" | "s";
}

/** Values sampled densely over one lap: value k is data[offset + k·stride], at time t[k]. */
export interface SeriesSamples {
  readonly count: number;
  readonly t: Float64Array;
  readonly data: Float64Array;
  readonly offset: number;
  readonly stride: number;
  /** Arc length at each sample, rising: needed to plot against s. */
  readonly s?: Float64Array;
}

/** One plot of the stack. */
export interface PlotSeries {
  /** Printed above the plot, e.g. "x(t)". */
  readonly label: string;
  colour(theme: Theme): string;
  /** The values the plot's height spans (lo = hi: a flat line in the middle). */
  range(scene: Scene): { lo: number; hi: number };
  /** The value at global time t: the cursor's dot and the unshifted segments. No allocation. */
  valueAt(scene: Scene, t: number): number;
  /** Dense samples over the lap, drawn as a per-pixel-column envelope (so exact for any density). */
  samples(scene: Scene): SeriesSamples;
}

const scratch = new Float64Array(2);

function coordinateSeries(axis: 0 | 1, label: string, colour: (theme: Theme) => string): PlotSeries {
  return {
    label,
    colour,
    range(scene) {
      const b = scene.contour.bounds;
      return axis === 0 ? { lo: b.minX, hi: b.maxX } : { lo: b.minY, hi: b.maxY };
    },
    valueAt(scene, t) {
      scene.contour.writePointAt(t, scratch, 0);
      return scratch[axis];
    },
    samples(scene) {
      // Far finer than a pixel column of any plot: the envelope is then the curve's own.
      const line = scene.polyline(plotTolerance(scene.contour));
      return { count: line.count, t: line.t, data: line.xy, offset: axis, stride: 2 };
    },
  };
}

/** x(t) above y(t). */
export const POSITION_SERIES: readonly PlotSeries[] = Object.freeze([
  coordinateSeries(0, "x(t)", (theme) => theme.plotX),
  coordinateSeries(1, "y(t)", (theme) => theme.plotY),
]);

const LEFT = 52,
  RIGHT = 10,
  TOP = 16,
  BOTTOM = 18,
  GAP = 10;
/** Segment boundaries are marked up to this many segments. */
const MAX_BOUNDARIES = 400;

/** A plot's frame in CSS pixels. */
interface PlotRect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** The plots stacked top to bottom in the viewport, each with room for its labels. */
function stack(viewport: Viewport, count: number): PlotRect[] {
  const { width, height } = viewport;
  const h = (height - count * (TOP + BOTTOM) - (count - 1) * GAP) / count;
  const w = width - LEFT - RIGHT;
  const rects: PlotRect[] = [];
  let y = TOP;
  for (let k = 0; k < count; k++) {
    rects.push({ x: LEFT, y, w, h });
    y = y + h + BOTTOM + GAP + TOP;
  }
  return rects;
}

/** Where the cursor sits across a plot, 0 … 1, for the tracing point at t. */
function horizontalFraction(scene: Scene, t: number, options: PlotOptions): number {
  const { period, stepSize: T, length: L } = scene.contour;
  if (options.unshifted) return T > 0 ? (t - Math.floor(t / T) * T) / T : 0;
  if (options.against === "s") return L > 0 ? scene.contour.lengthAt(t) / L : 0;
  return period > 0 ? t / period : 0;
}

/** An axis label's number: 4 significant digits, exponent form beyond 1e5 and below 1e-3. */
export function formatAxisValue(v: number): string {
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) return v.toExponential(2);
  return String(Number(v.toPrecision(4)));
}

interface PlotCache {
  layer: Layer;
  scene: Scene;
  theme: Theme;
  options: PlotOptions;
  width: number;
  height: number;
  /** lo, hi of each series, as drawn. */
  ranges: Float64Array;
}

function sameOptions(a: PlotOptions, b: PlotOptions): boolean {
  for (const name in b) if (a[name as keyof PlotOptions] !== b[name as keyof PlotOptions]) return false;
  return true;
}

export class PlotPainter {
  private viewport: Viewport = { width: 300, height: 150, dpr: 1 };
  private rects: PlotRect[];
  private cache: PlotCache | null = null;

  constructor(
    readonly ctx: Ctx2D,
    readonly series: readonly PlotSeries[] = POSITION_SERIES,
  ) {
    this.rects = stack(this.viewport, series.length);
  }

  resize(viewport: Viewport): void {
    this.viewport = viewport;
    this.rects = stack(viewport, this.series.length);
    const w = Math.max(1, Math.round(viewport.width * viewport.dpr));
    const h = Math.max(1, Math.round(viewport.height * viewport.dpr));
    if (this.ctx.canvas.width !== w) this.ctx.canvas.width = w;
    if (this.ctx.canvas.height !== h) this.ctx.canvas.height = h;
  }

  draw(scene: Scene, t: number, options: PlotOptions, theme: Theme): void {
    const { ctx } = this;
    const dpr = this.viewport.dpr;
    const { width, height } = ctx.canvas;
    let cache = this.cache;
    if (
      cache === null ||
      cache.scene !== scene ||
      cache.theme !== theme ||
      cache.width !== width ||
      cache.height !== height ||
      !sameOptions(cache.options, options)
    ) {
      // The same bitmap again when the size allows: a new canvas and context cost more than clearing.
      const reuse = cache !== null && cache.width === width && cache.height === height;
      const layer = reuse ? cache!.layer : createLayer(width, height);
      if (reuse) {
        layer.ctx.setTransform(1, 0, 0, 1, 0, 0);
        layer.ctx.clearRect(0, 0, width, height);
      }
      const ranges = new Float64Array(2 * this.series.length);
      this.series.forEach((series, k) => {
        const { lo, hi } = series.range(scene);
        ranges[2 * k] = lo;
        ranges[2 * k + 1] = hi;
      });
      this.drawCurves(layer.ctx, scene, options, theme, ranges);
      cache = this.cache = { layer, scene, theme, options: { ...options }, width, height, ranges };
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, width, height);
    ctx.drawImage(cache.layer.canvas, 0, 0);

    // Cursor: a line at the tracing point's t and a dot on each curve.
    const fraction = horizontalFraction(scene, t, options);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    for (let k = 0; k < this.series.length; k++) {
      const rect = this.rects[k];
      const x = rect.x + fraction * rect.w;
      const lo = cache.ranges[2 * k],
        hi = cache.ranges[2 * k + 1];
      const v = this.series[k].valueAt(scene, t);
      const y = rect.y + rect.h - (hi > lo ? ((v - lo) / (hi - lo)) * rect.h : rect.h / 2);
      ctx.strokeStyle = theme.tracer;
      ctx.globalAlpha = 0.6;
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(x, rect.y);
      ctx.lineTo(x, rect.y + rect.h);
      ctx.stroke();
      ctx.globalAlpha = 1;
      // A quantity with no value here (curvature where the point stalls) gets no dot.
      if (!Number.isFinite(y)) continue;
      ctx.beginPath();
      ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = theme.tracer;
      ctx.fill();
    }
  }

  private drawCurves(ctx: Ctx2D, scene: Scene, options: PlotOptions, theme: Theme, ranges: Float64Array): void {
    const dpr = this.viewport.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const { period, stepSize: T, viaPointCount: n, length: L } = scene.contour;
    const bySpace = options.against === "s" && !options.unshifted;
    const span = options.unshifted ? T : bySpace ? L : period;
    ctx.font = "10px system-ui, sans-serif";

    this.series.forEach((series, k) => {
      const rect = this.rects[k];
      const lo = ranges[2 * k],
        hi = ranges[2 * k + 1];
      const sy = hi > lo ? rect.h / (hi - lo) : 0;
      const mapY = (v: number) => rect.y + rect.h - (sy > 0 ? (v - lo) * sy : rect.h / 2);
      // Frame, segment boundaries, labels.
      ctx.strokeStyle = theme.grid;
      ctx.lineWidth = 1;
      ctx.strokeRect(rect.x + 0.5, rect.y + 0.5, rect.w, rect.h);
      if (!options.unshifted && n > 1 && n <= MAX_BOUNDARIES) {
        ctx.beginPath();
        for (let i = 1; i < n; i++) {
          const at = bySpace ? (L > 0 ? scene.contour.lengthAt(i * T) / L : 0) : (i * T) / period;
          const x = Math.round(rect.x + at * rect.w) + 0.5;
          ctx.moveTo(x, rect.y);
          ctx.lineTo(x, rect.y + rect.h);
        }
        ctx.setLineDash([3, 3]);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      ctx.fillStyle = theme.text;
      ctx.textBaseline = "top";
      ctx.textAlign = "right";
      ctx.fillText(formatAxisValue(hi), rect.x - 4, rect.y);
      ctx.textBaseline = "bottom";
      ctx.fillText(formatAxisValue(lo), rect.x - 4, rect.y + rect.h);
      ctx.textAlign = "left";
      ctx.fillText(options.unshifted ? `${series.label}, segments from t = 0` : series.label, rect.x, rect.y - 2);
      ctx.textBaseline = "top";
      ctx.fillText("0", rect.x, rect.y + rect.h + 3);
      ctx.textAlign = "right";
      ctx.fillText(`${bySpace ? "s" : "t"} = ${formatAxisValue(span)}`, rect.x + rect.w, rect.y + rect.h + 3);
      ctx.textAlign = "left";

      ctx.save();
      ctx.beginPath();
      ctx.rect(rect.x, rect.y - 2, rect.w, rect.h + 4);
      ctx.clip();
      ctx.lineWidth = 1.25;
      ctx.lineJoin = "round";
      if (options.unshifted) this.unshiftedCurves(ctx, scene, series, rect, mapY, theme);
      else this.envelope(ctx, scene, series, rect, mapY, theme, bySpace);
      ctx.restore();
    });
  }

  /**
   * The lap's values as, per pixel column, first → min → max → last: exact for dense data. The
   * line joins the columns' first and last values; each column's min…max span is a filled bar
   * of the line's width. Stroking the spans as one zigzag path looks the same but costs a
   * software rasterizer ten times more (a drag redraws the plots every frame).
   */
  private envelope(
    ctx: Ctx2D,
    scene: Scene,
    series: PlotSeries,
    rect: PlotRect,
    mapY: (v: number) => number,
    theme: Theme,
    bySpace: boolean,
  ): void {
    const samples = series.samples(scene);
    const { count, data, offset, stride } = samples;
    // Against s the columns come from the samples' arc lengths, else from their times.
    const along = bySpace && samples.s !== undefined ? samples.s : samples.t;
    const span = bySpace && samples.s !== undefined ? scene.contour.length : scene.contour.period;
    const columns = Math.max(1, Math.round(rect.w * this.viewport.dpr));
    const colour = series.colour(theme);
    const width = ctx.lineWidth;
    ctx.strokeStyle = colour;
    ctx.fillStyle = colour;
    ctx.beginPath();
    let column = -1,
      first = 0,
      min = 0,
      max = 0,
      last = 0;
    const flush = () => {
      const x = rect.x + ((column + 0.5) / columns) * rect.w;
      ctx.lineTo(x, mapY(first));
      ctx.lineTo(x, mapY(last));
      if (max !== min) {
        const top = mapY(max);
        ctx.fillRect(x - width / 2, top, width, mapY(min) - top);
      }
    };
    for (let k = 0; k < count; k++) {
      const v = data[offset + k * stride];
      // No value (curvature at a stall): the line breaks there rather than reading NaN.
      if (Number.isNaN(v)) continue;
      const c = span > 0 ? Math.min(columns - 1, Math.floor((along[k] / span) * columns)) : 0;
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

  /** Segment i drawn over its own u ∈ [0, T], all from the same origin, coloured by index. */
  private unshiftedCurves(
    ctx: Ctx2D,
    scene: Scene,
    series: PlotSeries,
    rect: PlotRect,
    mapY: (v: number) => number,
    theme: Theme,
  ): void {
    const { stepSize: T, viaPointCount: n } = scene.contour;
    const samples = Math.max(8, Math.min(96, Math.floor(200_000 / n)));
    const colours = theme.segmentColours;
    for (let c = 0; c < colours.length; c++) {
      ctx.strokeStyle = colours[c];
      ctx.beginPath();
      for (let i = c; i < n; i += colours.length) {
        for (let k = 0; k <= samples; k++) {
          const u = (k / samples) * T;
          const v = series.valueAt(scene, i * T + u);
          const x = rect.x + (k / samples) * rect.w;
          if (k === 0) ctx.moveTo(x, mapY(v));
          else ctx.lineTo(x, mapY(v));
        }
      }
      ctx.stroke();
    }
  }
}
