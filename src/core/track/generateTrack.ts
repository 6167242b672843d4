// generateTrack: the format's draw for tracks. Attempt after attempt from the seed's one via-point
// stream (drawTrack.ts's rule), the first that passes every condition of trackStats with the format's
// margin is kept; at most MAX_ATTEMPTS, then a sentence naming the condition that failed most.

import { buildContour, type Contour } from "../contour/contour.ts";
import { checkContour, packViaPoints } from "../contour/contourData.ts";
import { buildSegments } from "../spline/segments.ts";
import { sampledBendFails } from "./bendCheck.ts";
import { curvatureAtTime } from "../contour/derivatives.ts";
import { timeAtLength, writePointAt, writeVelocityAt } from "../contour/evaluate.ts";
import { generatedOf, type Generated } from "../build/generate.ts";
import { checkSeed, resolveParams, type ContourParams } from "../params/params.ts";
import { viaPointStream } from "../params/random.ts";
import { show } from "../params/show.ts";
import { drawTrackViaPoints } from "./drawTrack.ts";
import { checkTrackOptions, MAX_ATTEMPTS, TRACK_VIA_POINTS, type TrackOptions } from "./keys.ts";
import { measureTrack, type TrackCondition, type TrackStats } from "./trackStats.ts";

/** The start's stretch: the longest with |κ| at most this fraction of the loop's largest. */
export const STRAIGHT_FRACTION = 0.25;
/** Samples of the loop, evenly in arc length, for finding that stretch. */
const START_SAMPLES = 1024;

/** The start/finish pose: a point and its heading as a unit vector. */
export interface TrackStart {
  readonly t: number;
  readonly s: number;
  readonly x: number;
  readonly y: number;
  readonly dx: number;
  readonly dy: number;
}

/** the format's `track` object. */
export interface TrackInfo {
  readonly width: number;
  readonly gap: number;
  readonly kmax?: number;
  readonly attempts: number;
  readonly start: TrackStart;
  readonly stats: TrackStats;
}

/** What generateTrack returns: a Generated loop and its `track` object. */
export interface GeneratedTrack extends Generated {
  readonly track: TrackInfo;
}

const WORDS: Record<TrackCondition, string> = {
  speed: "the speed came to 0",
  curvature: "a bend was tighter than half the width",
  kmax: "a bend was tighter than kmax allows",
  simple: "the centre line crossed itself",
  chord: "facing stretches came within the width plus the gap",
};

/**
 * The start/finish pose: the middle of the longest stretch (1 024 samples evenly in arc length)
 * with |κ| ≤ STRAIGHT_FRACTION of the largest, its heading as a unit vector (s = 0 if none).
 * @param contour - the centre line
 * @param maxCurvature - the loop's largest |κ| (contourStats' or trackStats')
 * @returns the pose { t, s, x, y, dx, dy }, frozen
 */
export function trackStart(contour: Contour, maxCurvature: number): TrackStart {
  const data = checkContour(contour);
  const L = data.arcLength.length;
  const straight = new Uint8Array(START_SAMPLES);
  for (let k = 0; k < START_SAMPLES; k++) {
    const t = timeAtLength(data, (k * L) / START_SAMPLES);
    straight[k] = Math.abs(curvatureAtTime(data, t)) <= STRAIGHT_FRACTION * maxCurvature ? 1 : 0;
  }
  let bestStart = 0;
  let bestLength = 0;
  // Runs around the loop: start counting after a curved sample so that no run is cut at k = 0.
  const first = straight.indexOf(0);
  if (first >= 0) {
    let run = 0;
    for (let q = 1; q <= START_SAMPLES; q++) {
      const k = (first + q) % START_SAMPLES;
      if (straight[k] === 1) {
        run++;
        if (run > bestLength) [bestLength, bestStart] = [run, (k - run + 1 + START_SAMPLES) % START_SAMPLES];
      } else run = 0;
    }
  }
  const middle = (bestStart + Math.floor(bestLength / 2)) % START_SAMPLES;
  const s = (middle * L) / START_SAMPLES;
  const t = timeAtLength(data, s);
  const out = new Float64Array(4);
  writePointAt(data, t, out, 0);
  writeVelocityAt(data, t, out, 2);
  const len = Math.sqrt(out[2] * out[2] + out[3] * out[3]);
  return Object.freeze({ t, s, x: out[0], y: out[1], dx: out[2] / len, dy: out[3] / len });
}

/** The refusals before any attempt: n's range, and a width that cannot fit in the bounds. */
function checkTrackParams(p: ContourParams, width: number, gap: number): void {
  const n = p.viaPointCount;
  if (n < TRACK_VIA_POINTS.min || n > TRACK_VIA_POINTS.max)
    throw new RangeError(`a track needs viaPointCount from 3 to 100, got ${show(n)}`);
  const side = Math.min(p.maxX - p.minX, p.maxY - p.minY);
  if (!(width + gap < side)) {
    throw new RangeError(
      `a track of width ${show(width)} and gap ${show(gap)} cannot fit: width + gap must be less than the smaller side of the bounds, ${show(side)}`,
    );
  }
}

/**
 * A track: the first of at most 1 000 draws of the format's track rule (docs/tracks.md) from the seed's
 * via-point stream that is a valid track of width w with gap g (and |κ| ≤ kmax when given), with
 * the format's 1e-6 margin. Random points keep their own stream, as for any loop.
 * @param params - any subset of the parameters; n from 3 to 100
 * @param seed - 1 to 64 characters
 * @param options - { width: 0 < w ≤ 100 000, gap: 0 ≤ g ≤ 100 000 (default 0), kmax: 0 < kmax ≤ 1e6 (optional) }
 * @param onAttempt - called with 1, 2, … as each attempt begins (a progress report; optional)
 * @returns the Generated with its `track`: width, gap, kmax, attempts, start pose and margins
 * @throws TypeError or RangeError on a bad value, before any attempt; RangeError with the format's sentence when no attempt is valid
 * @example
 * const { contour, track } = generateTrack({ viaPointCount: 8 }, "misty-heron-42", { width: 20, gap: 10 });
 * track.attempts; // draws taken, e.g. 2
 */
export function generateTrack(
  params: Partial<ContourParams>,
  seed: string,
  options: TrackOptions,
  onAttempt?: (attempt: number) => void,
): GeneratedTrack {
  const { width, gap, kmax } = checkTrackOptions(options);
  const p = Object.freeze(resolveParams(params));
  checkSeed(seed);
  checkTrackParams(p, width, gap);
  const stream = viaPointStream(seed);
  const failures: Record<TrackCondition, number> = { speed: 0, curvature: 0, kmax: 0, simple: 0, chord: 0 };
  const keys = kmax === null ? { width, gap } : { width, gap, kmax };
  if (onAttempt !== undefined && typeof onAttempt !== "function")
    throw new TypeError(`onAttempt must be a function or absent, got ${show(onAttempt)}`);
  for (let attempt = 1; attempt <= MAX_ATTEMPTS; attempt++) {
    onAttempt?.(attempt);
    const points = drawTrackViaPoints(p, 0.5 * (width + gap), stream);
    const bend = sampledBendFails(buildSegments(packViaPoints(points), p.stepSize), width, kmax);
    if (bend !== null) {
      failures[bend]++;
      continue;
    }
    const contour = buildContour(points, p.stepSize);
    const stats = measureTrack(contour, { width, gap, kmax }, true);
    if (stats.fails !== null) {
      failures[stats.fails]++;
      continue;
    }
    const generated = generatedOf(p, seed, contour, false);
    const track: TrackInfo = Object.freeze({
      ...keys,
      attempts: attempt,
      start: trackStart(contour, stats.maxCurvature),
      stats,
    });
    return Object.freeze({ ...generated, track });
  }
  const [worst, times] = (Object.entries(failures) as [TrackCondition, number][]).reduce((a, b) =>
    b[1] > a[1] ? b : a,
  );
  throw new RangeError(
    `no valid track for seed ${show(seed)} in ${MAX_ATTEMPTS} attempts: most often (${times} times) ${WORDS[worst]}; try a smaller width or gap, larger bounds or fewer via points`,
  );
}
