// Points on a contour: uniform in arc length (the seed document's goal), evenly spaced, and the
// naive uniform-in-t sample that shows why the seed normalises by length.

import { checkContour, type Contour } from "./contour.ts";
import { LIMITS, checkSeed, show } from "./params.ts";
import { randomPointStream } from "./random.ts";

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

function checkBatch(contour: unknown, fractions: unknown, out: unknown): asserts fractions is Float64Array {
  checkContour(contour);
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
}

/**
 * Fills out with (x, y) pairs at arc lengths u_k·L, one per uniform number u_k in [0, 1): the
 * hot loop of uniform sampling, one table look-up and three polynomials a point, no allocation.
 */
export function samplePointsAtFractions(contour: Contour, fractions: Float64Array, out: Float64Array): void {
  checkBatch(contour, fractions, out);
  contour.fillPointsAtLengthFractions(fractions, out);
}

/** The same at times u_k·n·T: the naive sample, and the floor that any sampler pays. */
export function samplePointsAtTimeFractions(contour: Contour, fractions: Float64Array, out: Float64Array): void {
  checkBatch(contour, fractions, out);
  contour.fillPointsAtTimeFractions(fractions, out);
}

function pointsAtLengths(contour: Contour, lengths: Float64Array): ContourPoint[] {
  const xy = new Float64Array(2);
  const points: ContourPoint[] = [];
  for (let k = 0; k < lengths.length; k++) {
    const t = contour.writePointAtLength(lengths[k], xy, 0);
    points.push({ x: xy[0], y: xy[1], t, s: lengths[k] });
  }
  return points;
}

/** SPEC.md's random points: u_k from the "/points" stream, at arc length s_k = u_k·L. */
export function randomPoints(contour: Contour, count: number, seed: string): ContourPoint[] {
  checkContour(contour);
  checkCount("count", count, LIMITS.maxRandPoints);
  const random = randomPointStream(checkSeed(seed));
  const lengths = new Float64Array(count);
  for (let k = 0; k < count; k++) lengths[k] = random() * contour.length;
  return pointsAtLengths(contour, lengths);
}

/**
 * The same u_k spent the naive way, at t_k = u_k·n·T: dense where the tracing point is slow.
 * Not SPEC.md's random points; the app draws it beside them for comparison.
 */
export function naiveRandomPoints(contour: Contour, count: number, seed: string): ContourPoint[] {
  checkContour(contour);
  checkCount("count", count, LIMITS.maxRandPoints);
  const random = randomPointStream(checkSeed(seed));
  const xy = new Float64Array(2);
  const points: ContourPoint[] = [];
  for (let k = 0; k < count; k++) {
    const t = random() * contour.period;
    contour.writePointAt(t, xy, 0);
    points.push({ x: xy[0], y: xy[1], t, s: contour.lengthAt(t) });
  }
  return points;
}

/** m points at s_k = k·L/m, k = 0 … m−1. */
export function evenlySpacedPoints(contour: Contour, m: number): ContourPoint[] {
  checkContour(contour);
  checkCount("m", m, 10 * LIMITS.maxRandPoints);
  const lengths = new Float64Array(m);
  for (let k = 0; k < m; k++) lengths[k] = (k * contour.length) / m;
  return pointsAtLengths(contour, lengths);
}
