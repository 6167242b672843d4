// The contour's samplers as free functions over its data: by time (segment and w from t) and by
// length (through the arc-length table). The Contour facade, the batch samplers and anything
// holding only a ContourData (a worker, a rehydrated result) share them. No argument checks
// here: callers check once, so that batches pay nothing per point.

import { pointsAtLengthFractions } from "../arcLength/batch.ts";
import { lengthAt, locate, pointAtArcLength, type SegmentTime } from "../arcLength/table.ts";
import type { ContourData } from "./contourData.ts";
import { locateTime, quintic, quinticSecondDerivative, quinticSlope, SEGMENT_STRIDE } from "../spline/segments.ts";

/**
 * The scratch (segment, w) as an object of its own class: a literal { segment, w } shares its
 * hidden class with every other such literal in the realm (another copy of this library, or
 * anyone's), and one of them storing a double segment would turn this one's field into a boxed
 * double, slowing every sampler that uses it.
 */
class SegmentTimeScratch implements SegmentTime {
  segment = 0;
  w = 0;
}

// Scratch: the core runs one call at a time, and none of these re-enters another.
const at: SegmentTime = new SegmentTimeScratch();

/** x, y at global time t (any real, taken modulo the lap) into out[offset], out[offset + 1]. */
export function writePointAt(data: ContourData, t: number, out: Float64Array | number[], offset: number): void {
  locateTime(data, t, at);
  const o = at.segment * SEGMENT_STRIDE;
  out[offset] = quintic(data.coef, o, at.w);
  out[offset + 1] = quintic(data.coef, o + 6, at.w);
}

/** dx/dt, dy/dt at t into out[offset], out[offset + 1]. */
export function writeVelocityAt(data: ContourData, t: number, out: Float64Array | number[], offset: number): void {
  locateTime(data, t, at);
  const o = at.segment * SEGMENT_STRIDE;
  const k = 1 / data.stepSize;
  out[offset] = quinticSlope(data.coef, o, at.w) * k;
  out[offset + 1] = quinticSlope(data.coef, o + 6, at.w) * k;
}

/** d²x/dt², d²y/dt² at t into out[offset], out[offset + 1]. */
export function writeAccelerationAt(data: ContourData, t: number, out: Float64Array | number[], offset: number): void {
  locateTime(data, t, at);
  const o = at.segment * SEGMENT_STRIDE;
  const k = 1 / (data.stepSize * data.stepSize);
  out[offset] = quinticSecondDerivative(data.coef, o, at.w) * k;
  out[offset + 1] = quinticSecondDerivative(data.coef, o + 6, at.w) * k;
}

/** Arc length from t = 0 to t. */
export function lengthAtTime(data: ContourData, t: number): number {
  locateTime(data, t, at);
  return lengthAt(data.arcLength, data.coef, at.segment, at.w);
}

/** Global time of (segment, w), kept below the lap's end where rounding would reach it. */
function timeOf(data: ContourData, located: SegmentTime): number {
  const T = data.stepSize;
  const period = data.count * T;
  const t = located.segment * T + located.w * T;
  return t < period ? t : period * (1 - Number.EPSILON);
}

/** The t in [0, n·T) at arc length s (any real, taken modulo L). */
export function timeAtLength(data: ContourData, s: number): number {
  locate(data.arcLength, s, at);
  return timeOf(data, at);
}

/** x, y at arc length s into out[offset], out[offset + 1]; returns the point's t. */
export function writePointAtLength(data: ContourData, s: number, out: Float64Array | number[], offset: number): number {
  locate(data.arcLength, s, at);
  const o = at.segment * SEGMENT_STRIDE;
  out[offset] = quintic(data.coef, o, at.w);
  out[offset + 1] = quintic(data.coef, o + 6, at.w);
  return timeOf(data, at);
}

/** The point at arc length s as a new { x, y } (what Contour.pointAtLength returns). */
export function pointAtLength(data: ContourData, s: number): { x: number; y: number } {
  return pointAtArcLength(data.arcLength, data.coef, s);
}

/** (x, y) pairs into out at s = u·L for each u in fractions (u ∈ [0, 1)). */
export function fillPointsAtLengthFractions(data: ContourData, fractions: Float64Array, out: Float64Array): void {
  if (data.arcLength.length === 0) {
    for (let j = 0; j < fractions.length; j++) writePointAt(data, 0, out, 2 * j);
  } else pointsAtLengthFractions(data.arcLength, data.coef, fractions, out);
}
