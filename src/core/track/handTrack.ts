// A track whose via points were set by hand (an edit of a drawn track): the loop as it is, with
// the format's track object its files carry (its keys, its start pose, trackStats' verdict) and
// no attempts, since no draw was taken. Validity is reported, never enforced (docs/format.md):
// a hand-set track that breaks a condition is still written, with the condition in its stats.

import type { Generated } from "../build/generate.ts";
import { checkContour } from "../contour/contourData.ts";
import { show } from "../params/show.ts";
import { trackStart, type TrackInfo } from "./generateTrack.ts";
import { checkTrackOptions, type TrackOptions } from "./keys.ts";
import { measureTrack } from "./trackStats.ts";

/**
 * A loop with the format's track object: generateTrack's (with its attempts) or handTrack's (via
 * points set by hand: no attempts, no draw was taken). What the track files are written from.
 */
export interface TrackLoop extends Generated {
  readonly track: Omit<TrackInfo, "attempts"> & { readonly attempts?: number };
}

/**
 * `result` (a loop whose via points were set by hand) as a track of these keys, for its files.
 * @param result - the result of generate with via points (result.edited)
 * @param options - the track's keys: width, gap (default 0), kmax (optional)
 * @returns the loop with its `track` (no attempts)
 * @throws TypeError or RangeError naming the value; RangeError for a loop of length 0 (no start)
 * @example
 * const edited = generate({}, "s", via);
 * toJSON(handTrack(edited, { width: 20, gap: 10 })); // its "track" object, without "attempts"
 */
export function handTrack(result: Generated, options: TrackOptions): TrackLoop {
  if (result === null || typeof result !== "object" || typeof result.seed !== "string") {
    throw new TypeError(`handTrack expects the result of generate(params, seed, viaPoints), got ${show(result)}`);
  }
  checkContour(result.contour);
  const { contour } = result;
  const { width, gap, kmax } = checkTrackOptions(options);
  if (!(contour.length > 0)) {
    throw new RangeError("a loop of length 0 has no track: move a via point or give it a velocity");
  }
  const stats = measureTrack(contour, { width, gap, kmax }, false);
  const start = trackStart(contour, Number.isFinite(stats.maxCurvature) ? stats.maxCurvature : 0);
  const keys = kmax === null ? { width, gap } : { width, gap, kmax };
  const track = Object.freeze({ ...keys, start, stats });
  return Object.freeze({ ...result, track });
}
