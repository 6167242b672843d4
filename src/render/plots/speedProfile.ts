// A retimed lap's speed profile v(s) (core's retime): the speed against arc length over one lap,
// coloured by phase (full throttle, braking, at the lateral limit, at top speed), under its
// ceiling min(vmax, √(alat/|κ|)) drawn dashed, with a cursor at the tracing point's s. The
// curves are sampled once per profile, theme and size into a layer; a frame adds only the cursor.

import type { PhaseKind, SpeedProfile } from "../../core/index.ts";
import { createLayer, type Ctx2D, type Layer } from "../frame/layer.ts";
import type { Theme } from "../colour/theme.ts";
import type { Viewport } from "../scene/view.ts";
import { formatAxisValue } from "./plots.ts";

/** The phases' colours, by theme, and their names in the legend. */
export const PHASE_COLOURS: Readonly<Record<Theme["name"], Readonly<Record<PhaseKind, string>>>> = Object.freeze({
  light: Object.freeze({ throttle: "#059669", braking: "#dc2626", lateral: "#d97706", topSpeed: "#1d4ed8" }),
  dark: Object.freeze({ throttle: "#34d399", braking: "#f87171", lateral: "#fbbf24", topSpeed: "#7aa2ff" }),
});
export const PHASE_NAMES: Readonly<Record<PhaseKind, string>> = Object.freeze({
  throttle: "throttle",
  braking: "braking",
  lateral: "lateral limit",
  topSpeed: "top speed",
});
const PHASE_ORDER: readonly PhaseKind[] = ["throttle", "braking", "lateral", "topSpeed"];

const LEFT = 40,
  RIGHT = 8,
  TOP = 16,
  BOTTOM = 44;

/** The plot's samples: s, v, the ceiling and the phase at each, evenly spaced in s over [0, L]. */
export interface ProfileSamples {
  readonly count: number;
  readonly s: Float64Array;
  readonly v: Float64Array;
  readonly ceiling: Float64Array;
  readonly phase: readonly PhaseKind[];
  /** The top of the plot: vmax. */
  readonly top: number;
}

/** `count` samples of `profile` evenly in s from 0 to L (count ≥ 2). */
export function speedProfileSamples(profile: SpeedProfile, count: number): ProfileSamples {
  const n = Math.max(2, Math.floor(count));
  const L = profile.length;
  const s = new Float64Array(n),
    v = new Float64Array(n),
    ceiling = new Float64Array(n);
  const phase: PhaseKind[] = [];
  const phases = profile.phases;
  let p = 0;
  for (let k = 0; k < n; k++) {
    // The last sample is s = L itself, read as the lap's end (the profile is periodic: v(L) = v(0)).
    const at = k === n - 1 ? L : (k / (n - 1)) * L;
    s[k] = at;
    const read = at < L ? at : 0;
    v[k] = profile.speedAt(read);
    ceiling[k] = profile.ceilingAt(read);
    while (p < phases.length - 1 && phases[p].to <= at) p++;
    phase.push(phases.length > 0 ? phases[p].kind : "topSpeed");
  }
  return { count: n, s, v, ceiling, phase, top: profile.limits.vmax };
}

interface Cache {
  layer: Layer;
  profile: SpeedProfile;
  theme: Theme;
  width: number;
  height: number;
}

export class SpeedProfilePainter {
  private viewport: Viewport = { width: 280, height: 150, dpr: 1 };
  private cache: Cache | null = null;

  constructor(readonly ctx: Ctx2D) {}

  resize(viewport: Viewport): void {
    this.viewport = viewport;
    const w = Math.max(1, Math.round(viewport.width * viewport.dpr));
    const h = Math.max(1, Math.round(viewport.height * viewport.dpr));
    if (this.ctx.canvas.width !== w) this.ctx.canvas.width = w;
    if (this.ctx.canvas.height !== h) this.ctx.canvas.height = h;
  }

  /** The plot of `profile` (null: an empty frame) with the cursor at arc length `s`. */
  draw(profile: SpeedProfile | null, s: number, theme: Theme): void {
    const { ctx } = this;
    const { width, height } = ctx.canvas;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, width, height);
    if (profile === null) return;
    let cache = this.cache;
    if (
      cache === null ||
      cache.profile !== profile ||
      cache.theme !== theme ||
      cache.width !== width ||
      cache.height !== height
    ) {
      const layer =
        cache !== null && cache.width === width && cache.height === height ? cache.layer : createLayer(width, height);
      layer.ctx.setTransform(1, 0, 0, 1, 0, 0);
      layer.ctx.clearRect(0, 0, width, height);
      this.drawCurves(layer.ctx, profile, theme);
      cache = this.cache = { layer, profile, theme, width, height };
    }
    ctx.drawImage(cache.layer.canvas, 0, 0);
    const { dpr } = this.viewport;
    const rect = this.rect();
    const L = profile.length;
    const r = L > 0 ? s - Math.floor(s / L) * L : 0;
    const x = rect.x + (L > 0 ? (r / L) * rect.w : 0);
    const v = profile.speedAt(r);
    const y = rect.y + rect.h - (v / (1.05 * profile.limits.vmax)) * rect.h;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.strokeStyle = theme.tracer;
    ctx.globalAlpha = 0.6;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x, rect.y);
    ctx.lineTo(x, rect.y + rect.h);
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = theme.tracer;
    ctx.beginPath();
    ctx.arc(x, y, 3, 0, 2 * Math.PI);
    ctx.fill();
  }

  private rect(): { x: number; y: number; w: number; h: number } {
    const { width, height } = this.viewport;
    return { x: LEFT, y: TOP, w: Math.max(1, width - LEFT - RIGHT), h: Math.max(1, height - TOP - BOTTOM) };
  }

  private drawCurves(ctx: Ctx2D, profile: SpeedProfile, theme: Theme): void {
    const { dpr } = this.viewport;
    const rect = this.rect();
    const data = speedProfileSamples(profile, Math.ceil(rect.w * dpr) + 1);
    const hi = 1.05 * data.top;
    const L = profile.length;
    const X = (s: number) => rect.x + (L > 0 ? (s / L) * rect.w : 0);
    const Y = (v: number) => rect.y + rect.h - (Math.min(v, hi) / hi) * rect.h;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.font = "11px system-ui, sans-serif";
    ctx.strokeStyle = theme.grid;
    ctx.lineWidth = 1;
    ctx.strokeRect(rect.x, rect.y, rect.w, rect.h);
    ctx.fillStyle = theme.text;
    ctx.textBaseline = "alphabetic";
    ctx.textAlign = "left";
    ctx.fillText("v(s), retimed", rect.x, rect.y - 4);
    ctx.textAlign = "right";
    ctx.fillText(formatAxisValue(data.top), rect.x - 4, Y(data.top) + 4);
    ctx.fillText("0", rect.x - 4, rect.y + rect.h);
    ctx.textAlign = "left";
    ctx.fillText("s = 0", rect.x, rect.y + rect.h + 12);
    ctx.textAlign = "right";
    ctx.fillText(`L = ${formatAxisValue(L)}`, rect.x + rect.w, rect.y + rect.h + 12);

    // The ceiling, dashed.
    ctx.save();
    ctx.setLineDash([3, 3]);
    ctx.strokeStyle = theme.text;
    ctx.globalAlpha = 0.7;
    ctx.beginPath();
    for (let k = 0; k < data.count; k++) {
      if (k === 0) ctx.moveTo(X(data.s[k]), Y(data.ceiling[k]));
      else ctx.lineTo(X(data.s[k]), Y(data.ceiling[k]));
    }
    ctx.stroke();
    ctx.restore();

    // v(s): one stroke a run of one phase.
    const colours = PHASE_COLOURS[theme.name];
    ctx.lineWidth = 2;
    ctx.lineJoin = "round";
    for (let k = 0; k < data.count - 1;) {
      const kind = data.phase[k];
      let end = k + 1;
      while (end < data.count - 1 && data.phase[end] === kind) end++;
      ctx.strokeStyle = colours[kind];
      ctx.beginPath();
      ctx.moveTo(X(data.s[k]), Y(data.v[k]));
      for (let j = k + 1; j <= end; j++) ctx.lineTo(X(data.s[j]), Y(data.v[j]));
      ctx.stroke();
      k = end;
    }

    // The legend: the phases that occur.
    const present = PHASE_ORDER.filter((kind) => profile.phases.some((p) => p.kind === kind));
    ctx.textAlign = "left";
    // One line, or two when the names do not fit across (a narrow panel).
    let x = rect.x;
    let y = rect.y + rect.h + 25;
    for (const kind of present) {
      const width = 13 + ctx.measureText(PHASE_NAMES[kind]).width;
      if (x > rect.x && x + width > rect.x + rect.w) {
        x = rect.x;
        y += 13;
      }
      ctx.fillStyle = colours[kind];
      ctx.fillRect(x, y - 7, 10, 3);
      ctx.fillStyle = theme.text;
      ctx.fillText(PHASE_NAMES[kind], x + 13, y);
      x += width + 10;
    }
  }
}
