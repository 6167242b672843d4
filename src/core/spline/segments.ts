// The contour's polynomials in normalised time w = u / T ∈ [0, 1], packed in typed arrays:
// for segment i, x(w) = Σ X_k w^k with X_k = c_k T^k, and likewise y.

import { unitQuintic } from "./quintic.ts";
import { wrapModulo } from "../math/wrap.ts";

/** A via point: position, velocity and acceleration the contour has there. */
export interface ViaPoint {
  x: number;
  y: number;
  vx: number;
  vy: number;
  ax: number;
  ay: number;
}

/** 12 doubles a segment: X0…X5 then Y0…Y5. */
export const SEGMENT_STRIDE = 12;

export interface Segments {
  readonly count: number;
  readonly stepSize: number;
  readonly coef: Float64Array;
}

/** Via points packed 6 doubles a point: x, y, vx, vy, ax, ay. */
export const VIA_STRIDE = 6;

/** The via point packed at v[o … o + 5] (x, y, vx, vy, ax, ay), as a new plain object. */
export function viaPointAt(v: ArrayLike<number>, o: number): ViaPoint {
  return { x: v[o], y: v[o + 1], vx: v[o + 2], vy: v[o + 3], ax: v[o + 4], ay: v[o + 5] };
}

/** The normalised polynomials of the closed contour through the packed via points `via`. */
export function buildSegments(via: Float64Array, T: number): Segments {
  const n = via.length / VIA_STRIDE;
  const coef = new Float64Array(n * SEGMENT_STRIDE);
  for (let i = 0; i < n; i++) writeSegment(via, T, i, coef);
  return { count: n, stepSize: T, coef };
}

/** Segment i's 12 normalised coefficients into coef, from via points i and i + 1 (mod n). */
export function writeSegment(via: Float64Array, T: number, i: number, coef: Float64Array): void {
  const n = via.length / VIA_STRIDE;
  const T2 = T * T;
  const p = i * VIA_STRIDE;
  const q = ((i + 1) % n) * VIA_STRIDE;
  const o = i * SEGMENT_STRIDE;
  unitQuintic(via[p], via[p + 2] * T, via[p + 4] * T2, via[q], via[q + 2] * T, via[q + 4] * T2, coef, o);
  unitQuintic(via[p + 1], via[p + 3] * T, via[p + 5] * T2, via[q + 1], via[q + 3] * T, via[q + 5] * T2, coef, o + 6);
}

/** Value of the quintic at c[o…o+5]. */
export function quintic(c: Float64Array, o: number, w: number): number {
  return c[o] + w * (c[o + 1] + w * (c[o + 2] + w * (c[o + 3] + w * (c[o + 4] + w * c[o + 5]))));
}

/** First derivative in w of the quintic at c[o…o+5]. */
export function quinticSlope(c: Float64Array, o: number, w: number): number {
  return c[o + 1] + w * (2 * c[o + 2] + w * (3 * c[o + 3] + w * (4 * c[o + 4] + w * 5 * c[o + 5])));
}

/** Second derivative in w of the quintic at c[o…o+5]. */
export function quinticSecondDerivative(c: Float64Array, o: number, w: number): number {
  return 2 * c[o + 2] + w * (6 * c[o + 3] + w * (12 * c[o + 4] + w * 20 * c[o + 5]));
}

/** Coefficients of a coordinate's polynomial as a plain array (X_0…X_5 or Y_0…Y_5). */
export function coordinatePolynomial(s: Segments, i: number, coordinate: 0 | 1): number[] {
  const o = i * SEGMENT_STRIDE + coordinate * 6;
  return Array.from(s.coef.subarray(o, o + 6));
}

/** Splits global time t into segment and w, taking t modulo the lap (negative t too). */
export function locateTime(s: Segments, t: number, out: { segment: number; w: number }): void {
  const T = s.stepSize;
  const r = wrapModulo(t, s.count * T);
  let i = Math.floor(r / T);
  if (i >= s.count) i = s.count - 1;
  const w = (r - i * T) / T;
  out.segment = i;
  out.w = w < 0 ? 0 : w > 1 ? 1 : w;
}

/** (x, y) pairs into out at t = u·n·T for each u in fractions (u ∈ [0, 1)): the naive sample. */
export function pointsAtTimeFractions(s: Segments, fractions: Float64Array, out: Float64Array): void {
  const n = s.count;
  const coef = s.coef;
  for (let j = 0; j < fractions.length; j++) {
    const x = fractions[j] * n;
    let i = Math.floor(x);
    if (i >= n) i = n - 1;
    const w = x - i;
    const o = i * SEGMENT_STRIDE;
    out[2 * j] = quintic(coef, o, w);
    out[2 * j + 1] = quintic(coef, o + 6, w);
  }
}
