// The retimed pace, loaded with the first retiming limits (../lazy.ts): core's retime profile of
// the loop shown, which render's Playback follows with pacing "retimed". Never throws: a loop the
// limits cannot retime (one of length 0) is the core's sentence, and the loop's own pace.

import { retime, type Contour, type RetimeLimits, type SpeedProfile } from "../../core/index.ts";

/** The speed profile of `contour` under `limits`, or null with the sentence why there is none. */
export function retimedPace(
  contour: Contour,
  limits: RetimeLimits,
): { readonly profile: SpeedProfile; readonly problem: null } | { readonly profile: null; readonly problem: string } {
  try {
    return { profile: retime(contour, limits), problem: null };
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    return { profile: null, problem: `${why}; pacing by the loop's own time` };
  }
}
