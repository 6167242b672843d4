// Points on a contour: uniform in arc length (docs/format.md's random points), evenly spaced, and the
// naive uniform-in-t sample that shows why the seed normalises by length.

import type { Contour } from "../contour/contour.ts";
import { checkContour, type ContourData } from "../contour/contourData.ts";
import { fillPointsAtLengthFractions, lengthAtTime, writePointAt, writePointAtLength } from "../contour/evaluate.ts";
import { LIMITS, checkSeed } from "../params/params.ts";
import { show } from "../params/show.ts";
import { randomPointStream } from "../params/random.ts";
import { pointsAtTimeFractions } from "../spline/segments.ts";

/** A point on a contour with where it lies in time and in length. */
export interface ContourPoint {
  x: number;
  y: number;
  /** Global time of the point, in [0, n·T). */
  t: number;
  /** Arc length from the start of the lap, in [0, L). */
  s: number;
}

function checkCount(name: string, count: unknown, max: number): number {
  if (typeof count !== "number")
    throw new TypeError(`${name} must be a whole number from 0 to ${max}, got ${show(count)}`);
  if (!Number.isInteger(count) || count < 0 || count > max) {
    throw new RangeError(`${name} must be a whole number from 0 to ${max}, got ${count}`);
  }
  return count;
}

function checkBatch(contour: unknown, fractions: unknown, out: unknown): ContourData {
  const data = checkContour(contour);
  if (!(fractions instanceof Float64Array) || !(out instanceof Float64Array)) {
    throw new TypeError("fractions and out must be Float64Arrays");
  }
  if (out.length < 2 * fractions.length) {
    throw new RangeError(`out must hold 2 numbers a point: ${2 * fractions.length} or more, got ${out.length}`);
  }
  for (let k = 0; k < fractions.length; k++) {
    if (!(fractions[k] >= 0 && fractions[k] < 1))
      throw new RangeError(`fractions[${k}] must be in [0, 1), got ${fractions[k]}`);
  }
  return data;
}

/**
 * Fills out with (x, y) pairs at arc lengths u_k·L, one per uniform number u_k in [0, 1): the
 * hot loop of uniform sampling, one table look-up and three polynomials a point, no allocation.
 *
 * @param contour - the contour
 * @param fractions - u_k, each in [0, 1)
 * @param out - 2 numbers a point or more: x_k at out[2k], y_k at out[2k + 1]
 * @returns nothing; out holds the points
 * @example
 * const u = Float64Array.from({ length: 1e5 }, Math.random);
 * const xy = new Float64Array(2 * u.length);
 * samplePointsAtFractions(contour, u, xy); // uniform in arc length
 */
export function samplePointsAtFractions(contour: Contour, fractions: Float64Array, out: Float64Array): void {
  fillPointsAtLengthFractions(checkBatch(contour, fractions, out), fractions, out);
}

/**
 * The same at times u_k·n·T: the naive sample, and the floor that any sampler pays.
 *
 * @param contour - the contour
 * @param fractions - u_k, each in [0, 1)
 * @param out - 2 numbers a point or more: x_k at out[2k], y_k at out[2k + 1]
 * @returns nothing; out holds the points
 * @example
 * samplePointsAtTimeFractions(contour, u, xy); // dense where the contour is slow
 */
export function samplePointsAtTimeFractions(contour: Contour, fractions: Float64Array, out: Float64Array): void {
  pointsAtTimeFractions(checkBatch(contour, fractions, out), fractions, out);
}

function pointsAtLengths(data: ContourData, lengths: Float64Array): ContourPoint[] {
  const xy = new Float64Array(2);
  const points: ContourPoint[] = [];
  for (let k = 0; k < lengths.length; k++) {
    const t = writePointAtLength(data, lengths[k], xy, 0);
    points.push({ x: xy[0], y: xy[1], t, s: lengths[k] });
  }
  return points;
}

/**
 * docs/format.md's random points: u_k from the "/points" stream, at arc length s_k = u_k·L.
 *
 * @param contour - the contour
 * @param count - how many, 0 to 100 000 (raising it keeps the earlier points)
 * @param seed - the seed (its "/points" stream is used)
 * @returns the points, in the order drawn
 * @example
 * const points = randomPoints(contour, 10, "misty-heron-42"); // generate's randomPoints
 */
export function randomPoints(contour: Contour, count: number, seed: string): ContourPoint[] {
  const data = checkContour(contour);
  checkCount("count", count, LIMITS.maxRandPoints);
  const random = randomPointStream(checkSeed(seed));
  const lengths = new Float64Array(count);
  for (let k = 0; k < count; k++) lengths[k] = random() * data.arcLength.length;
  return pointsAtLengths(data, lengths);
}

/**
 * The same u_k spent the naive way, at t_k = u_k·n·T: dense where the tracing point is slow.
 * Not docs/format.md's random points; the app draws it beside them for comparison.
 *
 * @param contour - the contour
 * @param count - how many, 0 to 100 000
 * @param seed - the seed (its "/points" stream is used)
 * @returns the points, in the order drawn
 */
export function naiveRandomPoints(contour: Contour, count: number, seed: string): ContourPoint[] {
  const data = checkContour(contour);
  checkCount("count", count, LIMITS.maxRandPoints);
  const random = randomPointStream(checkSeed(seed));
  const period = data.count * data.stepSize;
  const xy = new Float64Array(2);
  const points: ContourPoint[] = [];
  for (let k = 0; k < count; k++) {
    const t = random() * period;
    writePointAt(data, t, xy, 0);
    points.push({ x: xy[0], y: xy[1], t, s: lengthAtTime(data, t) });
  }
  return points;
}

/**
 * m points at s_k = k·L/m, k = 0 … m−1: evenly spaced along the contour.
 *
 * @param contour - the contour
 * @param m - how many, 0 to 1 000 000
 * @returns the points, from the start of the lap
 * @example
 * toCSV(evenlySpacedPoints(contour, 1000)); // a table of 1000 equidistant points
 */
export function evenlySpacedPoints(contour: Contour, m: number): ContourPoint[] {
  const data = checkContour(contour);
  checkCount("m", m, 10 * LIMITS.maxRandPoints);
  const lengths = new Float64Array(m);
  for (let k = 0; k < m; k++) lengths[k] = (k * data.arcLength.length) / m;
  return pointsAtLengths(data, lengths);
}
