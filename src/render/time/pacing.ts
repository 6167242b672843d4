// How the tracing point moves: one lap takes `lapSeconds / speed` seconds either way. Paced by t
// it shows the curve's real, uneven speed; paced by arc length it glides at constant speed.

import type { Contour } from "../../core/index.ts";
import { wrapModulo } from "../../core/internal.ts";

/** How the tracing point moves: at the loop's own pace in t ("time"), or at constant speed along it ("length"). */
export type Pacing = "time" | "length";

export const LAP_SECONDS = 12;

/** Laps per LAP_SECONDS: the one range the app's slider and the widget's attribute share. */
export const SPEED_RANGE = { min: 0.05, max: 8, default: 1 } as const;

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
  return wrapModulo(t, period);
}
