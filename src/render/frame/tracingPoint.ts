// The moving parts: the tracing point and its velocity and acceleration arrows. Arrow lengths
// are relative to the lap's mean speed and mean |acceleration|, so a glance tells fast from slow
// whatever the parameters' scale.

import type { DisplayOptions } from "../scene/options.ts";
import type { Surface } from "./layer.ts";
import type { Scene } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";

const MEAN_ARROW = 56; // CSS px for a vector of mean magnitude
const MAX_ARROW = 220;
/** How far (CSS px) from the tracing point its arrows can reach. */
export const ARROW_REACH = MAX_ARROW + 12;

function arrow(s: Surface, x: number, y: number, vx: number, vy: number, mean: number, colour: string): void {
  const m = Math.hypot(vx, vy);
  if (!(m > 0) || !(mean > 0) || !Number.isFinite(m)) return;
  const len = Math.min(MAX_ARROW, (MEAN_ARROW * m) / mean) * s.dpr;
  // Screen y points down: flip the vector's y.
  const ux = vx / m,
    uy = -vy / m;
  const ex = x + ux * len,
    ey = y + uy * len;
  const head = Math.min(9 * s.dpr, len * 0.5);
  const { ctx } = s;
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2 * s.dpr;
  ctx.lineCap = "round";
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(ex - ux * head * 0.6, ey - uy * head * 0.6);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(ex, ey);
  ctx.lineTo(ex - ux * head - uy * head * 0.45, ey - uy * head + ux * head * 0.45);
  ctx.lineTo(ex - ux * head + uy * head * 0.45, ey - uy * head - ux * head * 0.45);
  ctx.closePath();
  ctx.fill();
}

/** x, y: the tracing point in device pixels. */
export function drawTracer(
  s: Surface,
  scene: Scene,
  t: number,
  x: number,
  y: number,
  options: DisplayOptions,
  theme: Theme,
): void {
  if (options.velocity) {
    const v = scene.contour.velocityAt(t);
    arrow(s, x, y, v.x, v.y, scene.meanSpeed, theme.velocity);
  }
  if (options.acceleration) {
    const a = scene.contour.accelerationAt(t);
    arrow(s, x, y, a.x, a.y, scene.meanAcceleration, theme.acceleration);
  }
  if (!options.tracer) return;
  const { ctx, dpr } = s;
  ctx.beginPath();
  ctx.arc(x, y, 5.5 * dpr, 0, 2 * Math.PI);
  ctx.fillStyle = theme.tracer;
  ctx.fill();
  ctx.lineWidth = 2 * dpr;
  ctx.strokeStyle = theme.background;
  ctx.stroke();
}
