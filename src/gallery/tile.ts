// One gallery tile: a link to the app on its loop, holding a canvas drawn once (again only if
// its bitmap was released off-screen, or the theme changed) and the seed as text. While the
// link is hovered or focused a tracing point runs round the loop on a second canvas, so the
// picture underneath is never redrawn for it.

import type { ContourParams } from "../core/index.ts";
import type { TrackKeys } from "../core/internal.ts";
import { drawStartLine, drawTrackEdges, type Theme, type Viewport } from "../render/index.ts";
import { pointAtFraction, tileTransform, type TileLine } from "./loopLine.ts";
import { appHref } from "./seeds.ts";

/** `no-track`: the seed has no valid track of the gallery's width (the format's 1 000 draws all failed). */
export type TileState = "waiting" | "computing" | "drawn" | "failed" | "no-track";

/** A 200 × 150 tile at devicePixelRatio 3 is plenty; the cap keeps 240 tiles' bitmaps small. */
const MAX_DPR = 2;
const LAP_MS = 6000;

/**
 * Adds the closed polyline of `count` x, y pairs to the path (a new path unless `fresh` is false),
 * in device pixels through the tile's transform.
 */
function tracePolyline(
  ctx: CanvasRenderingContext2D,
  xy: Float64Array,
  count: number,
  [a, d, e, f]: [number, number, number, number],
  fresh = true,
): void {
  if (fresh) ctx.beginPath();
  let px = a * xy[0] + e;
  let py = d * xy[1] + f;
  ctx.moveTo(px, py);
  const last = count - 1;
  for (let k = 1; k <= last; k++) {
    const x = a * xy[2 * k] + e;
    const y = d * xy[2 * k + 1] + f;
    // Points a fraction of a pixel apart add nothing but time (n = 10⁴ has many).
    if (k < last && Math.abs(x - px) < 0.3 && Math.abs(y - py) < 0.3) continue;
    ctx.lineTo(x, y);
    px = x;
    py = y;
  }
  ctx.closePath();
}

export class Tile {
  readonly item: HTMLLIElement;
  readonly link: HTMLAnchorElement;
  private readonly picture: HTMLSpanElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly status: HTMLSpanElement;
  private trace: HTMLCanvasElement | null = null;
  private traceFrame = 0;
  private traceStart = 0;
  private readonly point = new Float64Array(2);
  /** The device-pixel box the tracing point was last drawn in, to clear only that. */
  private readonly lastDot = new Float64Array(4);
  private viewport: Viewport | null = null;
  line: TileLine | null = null;
  state: TileState = "waiting";
  /** Within the observer's margin of the viewport. */
  near = false;
  /** In the viewport itself: computed before the tiles only near it. */
  visible = false;
  /** Who computed the line: the page or a worker (the tests read it). */
  by: "page" | "worker" | null = null;
  /** Whether the bitmap holds the current picture. */
  painted = false;

  constructor(
    readonly seed: string,
    readonly params: ContourParams,
    private readonly host: { theme(): Theme; animate(): boolean },
    readonly track: TrackKeys | null = null,
  ) {
    this.item = document.createElement("li");
    this.item.className = "tile";
    this.link = document.createElement("a");
    this.link.href = appHref(params, seed, track);
    this.link.setAttribute("aria-label", this.name());
    this.picture = document.createElement("span");
    this.picture.className = "picture";
    this.canvas = document.createElement("canvas");
    this.canvas.setAttribute("aria-hidden", "true");
    this.canvas.width = this.canvas.height = 0;
    this.status = document.createElement("span");
    this.status.className = "state";
    this.status.setAttribute("aria-hidden", "true");
    const label = document.createElement("span");
    label.className = "seed";
    label.textContent = seed;
    this.picture.append(this.canvas, this.status);
    this.link.append(this.picture, label);
    this.item.append(this.link);
    this.setState("waiting");
    const start = () => this.startTrace();
    const stop = () => {
      if (!this.link.matches(":hover") && document.activeElement !== this.link) this.stopTrace();
    };
    this.link.addEventListener("pointerenter", start);
    this.link.addEventListener("focus", start);
    this.link.addEventListener("pointerleave", stop);
    this.link.addEventListener("blur", stop);
  }

  /** The link's accessible name: what the tile shows. */
  private name(): string {
    const n = `n = ${this.params.viaPointCount}`;
    if (this.track === null) return `Loop seed ${this.seed}, ${n}`;
    const what = `Track seed ${this.seed}, ${n}, width ${this.track.width}`;
    return this.state === "no-track" ? `${what}: no valid track` : what;
  }

  /**
   * `note`: what the tile says meanwhile ("computing…" for a loop that takes a while), why it
   * failed, or for `no-track` the core's sentence (the tile says "no track", the sentence is its title).
   */
  setState(state: TileState, note = ""): void {
    const was = this.state;
    this.state = state;
    this.item.dataset.state = state;
    this.status.textContent = state === "failed" ? `could not draw: ${note}` : state === "no-track" ? "no track" : note;
    if (state === "no-track") this.link.title = note;
    if ((state === "no-track") !== (was === "no-track")) this.link.setAttribute("aria-label", this.name());
  }

  /** The tile's size in CSS pixels and its device pixel ratio (capped). */
  measure(): Viewport {
    const box = this.picture.getBoundingClientRect();
    const dpr = Math.min(MAX_DPR, Math.max(1, window.devicePixelRatio || 1));
    return { width: Math.max(1, box.width), height: Math.max(1, box.height), dpr };
  }

  /** Draws the picture from `line` (already computed). */
  paint(viewport: Viewport): void {
    const line = this.line;
    if (line === null) return;
    this.viewport = viewport;
    const theme = this.host.theme();
    const w = Math.round(viewport.width * viewport.dpr);
    const h = Math.round(viewport.height * viewport.dpr);
    const canvas = this.canvas;
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    const ctx = canvas.getContext("2d", { alpha: false });
    if (ctx === null) return;
    ctx.fillStyle = theme.background;
    ctx.fillRect(0, 0, w, h);
    const transform = tileTransform(line, viewport);
    ctx.lineJoin = "round";
    // One device pixel: canvas takes its hairline path then, several times cheaper to rasterise than
    // a wider stroke of a self-crossing path (about 1 ms a tile instead of 5, without a GPU).
    ctx.lineWidth = 1;
    const track = line.track;
    const surface = { ctx, width: w, height: h, dpr: viewport.dpr, toDevice: transform };
    // A track: the road and its edges (the renderer's, as the app draws them) under the centre line.
    if (track !== undefined) drawTrackEdges(surface, track, theme, 1 / viewport.dpr);
    tracePolyline(ctx, line.xy, line.count, transform);
    ctx.strokeStyle = track === undefined ? theme.curve : theme.curveFaint;
    ctx.stroke();
    if (track !== undefined) drawStartLine(surface, track, theme);
    const [a, d, e, f] = transform;
    const r = 2.5 * viewport.dpr;
    ctx.fillStyle = theme.randomPoint;
    ctx.beginPath();
    for (let k = 0; k < line.random.length; k += 2) {
      const x = a * line.random[k] + e;
      const y = d * line.random[k + 1] + f;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.fill();
    this.painted = true;
    this.setState("drawn");
    // Hovered or focused while it was still being computed: trace it now.
    if (this.link.matches(":hover") || document.activeElement === this.link) this.startTrace();
  }

  /** Gives the bitmap back while far off-screen; paint() draws it again from the line. */
  release(): void {
    this.stopTrace();
    if (!this.painted) return;
    this.canvas.width = this.canvas.height = 0;
    this.painted = false;
  }

  private startTrace(): void {
    if (this.traceFrame !== 0 || !this.host.animate() || this.line === null || this.viewport === null) return;
    if (this.trace === null) {
      this.trace = document.createElement("canvas");
      this.trace.className = "trace";
      this.trace.setAttribute("aria-hidden", "true");
      this.picture.append(this.trace);
    }
    const { width, height, dpr } = this.viewport;
    this.trace.width = Math.round(width * dpr);
    this.trace.height = Math.round(height * dpr);
    this.lastDot.fill(0);
    this.traceStart = performance.now();
    this.traceFrame = requestAnimationFrame((now) => this.traceStep(now));
  }

  private traceStep(now: number): void {
    const line = this.line;
    const viewport = this.viewport;
    const ctx = this.trace?.getContext("2d");
    if (line === null || viewport === null || !ctx) return void (this.traceFrame = 0);
    const [a, d, e, f] = tileTransform(line, viewport);
    const u = (((now - this.traceStart) % LAP_MS) + LAP_MS) % LAP_MS;
    pointAtFraction(line, u / LAP_MS, this.point);
    const x = a * this.point[0] + e;
    const y = d * this.point[1] + f;
    const r = 5 * viewport.dpr;
    const pad = r + 2 * viewport.dpr;
    const box = this.lastDot;
    ctx.clearRect(box[0], box[1], box[2], box[3]);
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fillStyle = this.host.theme().tracer;
    ctx.fill();
    ctx.lineWidth = 2 * viewport.dpr;
    ctx.strokeStyle = this.host.theme().background;
    ctx.stroke();
    box[0] = x - pad;
    box[1] = y - pad;
    box[2] = box[3] = 2 * pad;
    this.traceFrame = requestAnimationFrame((t) => this.traceStep(t));
  }

  stopTrace(): void {
    if (this.traceFrame !== 0) cancelAnimationFrame(this.traceFrame);
    this.traceFrame = 0;
    if (this.trace !== null) {
      this.trace.remove();
      this.trace = null;
    }
  }

  /** Whether the tracing point is running (the tests and the benchmark read it). */
  get tracing(): boolean {
    return this.traceFrame !== 0;
  }
}
