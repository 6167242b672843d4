// Edit handles: the selected via point's velocity and acceleration drawn as arrows whose tips
// can be dragged. An arrow's length is the vector times a scale (time units for velocity, time²
// for acceleration), picked per view from a 1-2-5 series so that a typical vector spans about
// HANDLE_PX; the scale is printed beside it, so a drag reads as numbers, not as a guess.

import type { ViaPoint } from "../../core/index.ts";
import type { Surface } from "./layer.ts";
import type { Scene } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";

/** A drag under way: `id` is new for each drag, so layers cached for one are not taken for another. */
export interface LiveEdit {
  readonly id: number;
  /** The via point being dragged. */
  readonly index: number;
}

/** What the marks layer shows of an edit. */
export interface EditOverlay {
  /** Index of the selected via point, or null. */
  readonly selected: number | null;
  /** World units of arrow per unit of velocity (a time). */
  readonly velocityScale: number;
  /** World units of arrow per unit of acceleration (a time squared). */
  readonly accelerationScale: number;
  /** A drag under way, or null. */
  readonly live: LiveEdit | null;
}

/** CSS px that a vector of typical size spans. */
const HANDLE_PX = 70;
/** CSS px around a handle that still grabs it. */
export const HANDLE_GRAB_PX = 10;

/** The nearest 1, 2 or 5 × 10^k to `value` (> 0) from below, so that labels stay short. */
export function niceScale(value: number): number {
  if (!(value > 0) || !Number.isFinite(value)) return 1;
  let power = 1;
  while (power * 10 <= value) power *= 10;
  while (power > value) power /= 10;
  const m = value / power;
  return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * power;
}

/** Arrow scales for this view: typical speed and |acceleration| of the loop span about HANDLE_PX. */
export function handleScales(
  scene: Scene,
  pixelsPerUnit: number,
): { velocityScale: number; accelerationScale: number } {
  const world = HANDLE_PX / pixelsPerUnit;
  return {
    velocityScale: niceScale(world / Math.max(scene.meanSpeed, 1e-12)),
    accelerationScale: niceScale(world / Math.max(scene.meanAcceleration, 1e-12)),
  };
}

/** World positions of the selected point's two handle tips. */
export function handleTips(
  point: Readonly<ViaPoint>,
  overlay: EditOverlay,
): { velocity: { x: number; y: number }; acceleration: { x: number; y: number } } {
  return {
    velocity: { x: point.x + point.vx * overlay.velocityScale, y: point.y + point.vy * overlay.velocityScale },
    acceleration: {
      x: point.x + point.ax * overlay.accelerationScale,
      y: point.y + point.ay * overlay.accelerationScale,
    },
  };
}

function formatScale(v: number): string {
  return v >= 1e4 || v < 1e-3 ? v.toExponential(0) : String(v);
}

function handleArrow(s: Surface, x0: number, y0: number, x1: number, y1: number, colour: string, label: string): void {
  const { ctx, dpr } = s;
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2 * dpr;
  ctx.setLineDash([5 * dpr, 3 * dpr]);
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.setLineDash([]);
  // The grab point: a square, unlike the round via points.
  const r = 5 * dpr;
  ctx.fillRect(x1 - r, y1 - r, 2 * r, 2 * r);
  ctx.font = `${11 * dpr}px system-ui, sans-serif`;
  ctx.textBaseline = "middle";
  ctx.fillText(label, x1 + 9 * dpr, y1);
}

/** The selected via point ringed, with its velocity and acceleration handles. */
export function drawHandles(s: Surface, scene: Scene, overlay: EditOverlay, theme: Theme): void {
  const i = overlay.selected;
  if (i === null || i < 0 || i >= scene.contour.viaPointCount) return;
  const point = scene.contour.viaPoints[i];
  const [a, d, e, f] = s.toDevice;
  const px = a * point.x + e,
    py = d * point.y + f;
  const tips = handleTips(point, overlay);
  const { ctx, dpr } = s;
  handleArrow(
    s,
    px,
    py,
    a * tips.velocity.x + e,
    d * tips.velocity.y + f,
    theme.velocity,
    `v × ${formatScale(overlay.velocityScale)}`,
  );
  handleArrow(
    s,
    px,
    py,
    a * tips.acceleration.x + e,
    d * tips.acceleration.y + f,
    theme.acceleration,
    `a × ${formatScale(overlay.accelerationScale)}`,
  );
  ctx.beginPath();
  ctx.arc(px, py, 8 * dpr, 0, 2 * Math.PI);
  ctx.strokeStyle = theme.tracer;
  ctx.lineWidth = 2.5 * dpr;
  ctx.stroke();
}
