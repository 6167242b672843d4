// docs/format.md's three validity conditions of a track, each as a margin: how far it is from failing,
// relative, so that a condition holds when its margin is at least MARGIN (1e-6). Simplicity is
// the exact crossing count (analysis/crossings.ts) being 0; a touch is a double normal of length
// 0, so the chord condition refuses it. The curvature is contourStats' exact extreme.

import type { Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { contourStats } from "../analysis/stats.ts";
import { shortestDoubleNormal } from "./chords.ts";
import { checkTrackOptions, TRACK_MARGIN, type TrackOptions } from "./keys.ts";

/** The conditions, in the order they are reported. */
export type TrackCondition = "speed" | "curvature" | "kmax" | "simple" | "chord";

/** What trackStats reports: each condition's margin (≥ 1e-6 passes), and the first that fails. */
export interface TrackStats {
  /** min |v| over the largest |v|: 0 at a stall. */
  readonly speed: number;
  /** 1 − max|κ|·w/2. */
  readonly curvature: number;
  /** 1 − max|κ|/kmax (Infinity without kmax). */
  readonly kmax: number;
  /** 1 when the loop does not cross itself, −(the number of crossings) otherwise. */
  readonly simple: number;
  /** (shortest double normal, as bounded from below)/(w + g) − 1; null when not measured: the
   * proof needs the speed and curvature conditions to hold. */
  readonly chord: number | null;
  /** The largest |κ| (Infinity at a stall). */
  readonly maxCurvature: number;
  /** The proven lower bound on every double-normal chord (Infinity when none is shorter than 2(w + g)). */
  readonly shortestChord: number | null;
  /** The first condition whose margin is below 1e-6, or null for a valid track. */
  readonly fails: TrackCondition | null;
}

/**
 * How far the contour is from each of the format's track conditions at width w, gap g and cap kmax.
 * @param contour - any contour
 * @param options - { width, gap (default 0), kmax (optional) }
 * @returns the margins, frozen; `fails` names the first condition below 1e-6, or null
 * @throws TypeError or RangeError naming a bad option, its value and its range
 * @example
 * const stats = trackStats(generate({}, "misty-heron-42").contour, { width: 20, gap: 10 });
 * stats.fails; // "simple": the seed's own draw crosses itself
 */
export function trackStats(contour: Contour, options: TrackOptions): TrackStats {
  return measureTrack(contour, checkTrackOptions(options), false);
}

/**
 * trackStats on checked options. With `decide`, the chord search is skipped once an earlier
 * condition fails and stops at the first chord proven too short: the verdict is the same, only
 * the margins it did not need are left unmeasured (null).
 */
export function measureTrack(
  contour: Contour,
  options: { width: number; gap: number; kmax: number | null },
  decide: boolean,
): TrackStats {
  const { width, gap, kmax } = options;
  const data = checkContour(contour);
  const stats = contourStats(contour);
  const speed = stats.maxSpeed.value > 0 ? stats.minSpeed.value / stats.maxSpeed.value : 0;
  const k = stats.minSpeed.value > 0 ? stats.maxCurvature.value : Infinity;
  const curvature = 1 - (k * width) / 2;
  const capped = kmax === null ? Infinity : 1 - k / kmax;
  const crossings = stats.selfIntersections;
  const simple = crossings === 0 ? 1 : -(crossings ?? Infinity);
  const threshold = (width + gap) * (1 + TRACK_MARGIN);
  const target = 2 * (width + gap);
  let shortestChord: number | null = null;
  // The chord proof needs a speed that never vanishes and a bound on |κ|; a verdict needs it only
  // when everything before it holds.
  const before = speed >= TRACK_MARGIN && curvature >= TRACK_MARGIN;
  if (before && (!decide || (capped >= TRACK_MARGIN && simple >= TRACK_MARGIN))) {
    // Cells about w + g long, 64 to 2 048 of them along the loop: the refinement does the rest, so
    // a tiny width does not make the grid's pair loop quadratic in L/w.
    const cells = Math.min(2048, Math.max(64, Math.ceil(stats.length / (width + gap))));
    const stopBelow = decide ? threshold : -Infinity;
    shortestChord = shortestDoubleNormal(data, k, stats.length / cells, target, stopBelow).bound;
  }
  const chord = shortestChord === null ? null : Math.min(shortestChord, target) / (width + gap) - 1;
  const margins: [TrackCondition, number | null][] = [
    ["speed", speed],
    ["curvature", curvature],
    ["kmax", capped],
    ["simple", simple],
    ["chord", chord],
  ];
  const failing = margins.find(([, m]) => m !== null && !(m >= TRACK_MARGIN));
  const fails = failing !== undefined ? failing[0] : chord === null ? "chord" : null;
  return Object.freeze({
    speed,
    curvature,
    kmax: capped,
    simple,
    chord,
    maxCurvature: k,
    shortestChord: shortestChord === null ? null : shortestChord >= target ? Infinity : shortestChord,
    fails,
  });
}
