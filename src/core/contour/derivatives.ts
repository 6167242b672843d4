// The third derivative (jerk) and the signed curvature, beside evaluate.ts's position, velocity
// and acceleration, and by the same rules: located by locateTime, evaluated by Horner's rule in
// normalised time w = u/T, rescaled to global time by powers of 1/T.

import type { ContourData } from "./contourData.ts";
import {
  locateTime,
  quinticSecondDerivative,
  quinticSlope,
  SEGMENT_STRIDE,
  type Segments,
} from "../spline/segments.ts";

/** Third derivative in w of the quintic at c[o…o+5]. */
export function quinticThirdDerivative(c: Float64Array, o: number, w: number): number {
  return 6 * c[o + 3] + w * (24 * c[o + 4] + w * 60 * c[o + 5]);
}

/**
 * Signed curvature (x'y'' − y'x'') / |P'|³ from the first two derivatives in any one time scale
 * (it does not depend on which: the powers of the scale cancel). NaN where the speed is 0, where
 * curvature has no value, and where |P'|³ is below 1e-290 (a speed below 1e-96, never a real one
 * of a loop in range), so that the quotient cannot overflow.
 */
export function curvatureOf(dx: number, dy: number, ddx: number, ddy: number): number {
  const s2 = dx * dx + dy * dy;
  const cube = s2 * Math.sqrt(s2);
  return cube > 1e-290 ? (dx * ddy - dy * ddx) / cube : NaN;
}

// Scratch: the core runs one call at a time, and none of these re-enters another.
const at = { segment: 0, w: 0 };

/** d³x/dt³, d³y/dt³ at t (any real, taken modulo the lap) into out[offset], out[offset + 1]. */
export function writeJerkAt(data: ContourData, t: number, out: Float64Array | number[], offset: number): void {
  locateTime(data, t, at);
  const o = at.segment * SEGMENT_STRIDE;
  const T = data.stepSize;
  const k = 1 / (T * T * T);
  out[offset] = quinticThirdDerivative(data.coef, o, at.w) * k;
  out[offset + 1] = quinticThirdDerivative(data.coef, o + 6, at.w) * k;
}

/** Signed curvature at (segment, w): computed in w, so exactly the same whatever T or a lap duration. */
export function curvatureAtSegment(s: Segments, segment: number, w: number): number {
  const c = s.coef;
  const o = segment * SEGMENT_STRIDE;
  return curvatureOf(
    quinticSlope(c, o, w),
    quinticSlope(c, o + 6, w),
    quinticSecondDerivative(c, o, w),
    quinticSecondDerivative(c, o + 6, w),
  );
}

/** Signed curvature at t (any real, taken modulo the lap); NaN where the speed is 0. */
export function curvatureAtTime(data: ContourData, t: number): number {
  locateTime(data, t, at);
  return curvatureAtSegment(data, at.segment, at.w);
}
