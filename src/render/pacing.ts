// How the tracing point moves: one lap takes `lapSeconds / speed` seconds either way. Paced by t
// it shows the curve's real, uneven speed; paced by arc length it glides at constant speed.

import type { Contour } from "../core/index.ts";

export type Pacing = "time" | "length";

export const LAP_SECONDS = 12;

/** The t reached `dt` seconds after t. */
export function advanceTime(contour: Contour, t: number, dt: number, speed: number, pacing: Pacing): number {
  const fraction = (dt * speed) / LAP_SECONDS;
  if (!Number.isFinite(fraction) || fraction === 0) return t;
  if (pacing === "length" && contour.length > 0) {
    return contour.tAtLength(contour.lengthAt(t) + fraction * contour.length);
  }
  return wrapTime(t + fraction * contour.period, contour.period);
}

/** t modulo one lap, into [0, period). */
export function wrapTime(t: number, period: number): number {
  if (!(period > 0) || !Number.isFinite(t)) return 0;
  const r = t - Math.floor(t / period) * period;
  return r < period ? r : 0;
}
