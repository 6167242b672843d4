// How the tracing point moves: one lap takes `lapSeconds / speed` seconds either way. Paced by t
// it shows the curve's real, uneven speed; paced by arc length it glides at constant speed;
// retimed, it moves as a vehicle driving the loop at its limits would (core's retime profile:
// the retimed lap's time scaled to the same LAP_SECONDS / speed).

import type { Contour, SpeedProfile } from "../../core/index.ts";
import { wrapModulo } from "../../core/internal.ts";

/**
 * How the tracing point moves: at the loop's own pace in t ("time"), at constant speed along it
 * ("length"), or at the pace of a retimed lap ("retimed": needs a speed profile, else as "time").
 */
export type Pacing = "time" | "length" | "retimed";

export const LAP_SECONDS = 12;

/** Laps per LAP_SECONDS: the one range the app's slider and the widget's attribute share. */
export const SPEED_RANGE = { min: 0.05, max: 8, default: 1 } as const;

/** The t reached `dt` seconds after t; `profile`: the retimed lap that "retimed" pacing follows. */
export function advanceTime(
  contour: Contour,
  t: number,
  dt: number,
  speed: number,
  pacing: Pacing,
  profile: SpeedProfile | null = null,
): number {
  const fraction = (dt * speed) / LAP_SECONDS;
  if (!Number.isFinite(fraction) || fraction === 0) return t;
  if (pacing === "retimed" && profile !== null && contour.length > 0 && profile.length === contour.length) {
    const tau = profile.timeAt(contour.lengthAt(t)) + fraction * profile.lapTime;
    return contour.tAtLength(profile.lengthAtTime(tau));
  }
  if (pacing === "length" && contour.length > 0) {
    return contour.tAtLength(contour.lengthAt(t) + fraction * contour.length);
  }
  return wrapTime(t + fraction * contour.period, contour.period);
}

/** t modulo one lap, into [0, period). */
export function wrapTime(t: number, period: number): number {
  return wrapModulo(t, period);
}
