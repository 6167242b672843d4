// The inverse of arc length on one piece: w as a septic polynomial in σ = (s − start) / length,
// a Hermite interpolant built from the speed and its first two derivatives at the piece's ends
// (so w', w'', w''' in s). Its own module because the builder checks it and the look-up
// evaluates it, and neither needs to know how it was made.

import type { SpeedIntegrand } from "./speed.ts";

/** Degree of w(σ) on a piece. */
export const INVERSE_DEGREE = 7;
/** Coefficients a piece: q0…q7. q0 is always w at the piece's start. */
export const INVERSE_STRIDE = INVERSE_DEGREE + 1;
/**
 * Largest ratio of the speeds at a piece's ends (the speed is monotone on a piece, so this bounds
 * its range). Near a stall w(s) behaves like a square root, which no polynomial follows; such
 * pieces take a straight line and are halved until short.
 */
export const SPEED_RATIO = 4;

/** An end of a piece: its w and the speed's derivatives there. */
export interface End {
  w: number;
  v: number;
  v1: number;
  v2: number;
}

/** The end at w of the segment loaded in f. */
export function endAt(f: SpeedIntegrand, w: number): End {
  f.derivatives(w);
  return { w, v: f.v, v1: f.v1, v2: f.v2 };
}

/** Below this, a power of a piece's length or speed has lost digits to underflow (2^-960 ≈ 1e-289). */
const TINY = 1e-289;

/** Whether the speed varies little enough on [a, b] for the septic to follow w(s). */
export function isSmooth(a: End, b: End): boolean {
  return Math.min(a.v, b.v) * SPEED_RATIO >= Math.max(a.v, b.v);
}

/**
 * Writes the septic q(σ) on σ ∈ [0, 1] matching value, slope, curvature and third derivative
 * (f, g, h, j) at both ends.
 */
export function unitSeptic(
  f0: number,
  g0: number,
  h0: number,
  j0: number,
  f1: number,
  g1: number,
  h1: number,
  j1: number,
  out: Float64Array,
  o: number,
): void {
  const q2 = h0 / 2;
  const q3 = j0 / 6;
  const r0 = f1 - (f0 + g0 + q2 + q3);
  const r1 = g1 - (g0 + 2 * q2 + 3 * q3);
  const r2 = h1 - (2 * q2 + 6 * q3);
  const r3 = j1 - 6 * q3;
  out[o] = f0;
  out[o + 1] = g0;
  out[o + 2] = q2;
  out[o + 3] = q3;
  out[o + 4] = 35 * r0 - 15 * r1 + 2.5 * r2 - r3 / 6;
  out[o + 5] = -84 * r0 + 39 * r1 - 7 * r2 + r3 / 2;
  out[o + 6] = 70 * r0 - 34 * r1 + 6.5 * r2 - r3 / 2;
  out[o + 7] = -20 * r0 + 10 * r1 - 2 * r2 + r3 / 6;
}

/**
 * w(σ) on a piece [a, b] of length ℓ: dw/dσ = ℓ/v, d²w/dσ² = −ℓ² v'/v³,
 * d³w/dσ³ = ℓ³ (3 v'² − v v'') / v⁵, from the speed's derivatives at the ends. Pieces whose
 * speed varies too much for that (near a stall) are short enough for a straight line.
 */
export function inverseInterpolant(a: End, b: End, ell: number, out: Float64Array, o: number): void {
  if (!(ell > 0) || !isSmooth(a, b)) {
    const d = b.w - a.w;
    unitSeptic(a.w, d, 0, 0, b.w, d, 0, 0, out, o);
    return;
  }
  const e2 = ell * ell;
  const e3 = e2 * ell;
  const va3 = a.v * a.v * a.v;
  const vb3 = b.v * b.v * b.v;
  if (!(e3 > TINY && va3 * a.v * a.v > TINY && vb3 * b.v * b.v > TINY)) {
    // So short or so slow a piece (via points set by hand: a segment that barely moves, or a
    // coordinate at 1e-68 where the other stalls) that ℓ³ or v⁵ underflows, and the terms below
    // would be 0 / 0: the same terms as ratios, which do not. Seed-drawn contours never get here.
    const ra = ell / a.v;
    const rb = ell / b.v;
    const pa = a.v1 / a.v;
    const pb = b.v1 / b.v;
    unitSeptic(
      a.w,
      ra,
      -ra * ra * pa,
      ra * ra * ra * (3 * pa * pa - a.v2 / a.v),
      b.w,
      rb,
      -rb * rb * pb,
      rb * rb * rb * (3 * pb * pb - b.v2 / b.v),
      out,
      o,
    );
    return;
  }
  unitSeptic(
    a.w,
    ell / a.v,
    (-e2 * a.v1) / va3,
    (e3 * (3 * a.v1 * a.v1 - a.v * a.v2)) / (va3 * a.v * a.v),
    b.w,
    ell / b.v,
    (-e2 * b.v1) / vb3,
    (e3 * (3 * b.v1 * b.v1 - b.v * b.v2)) / (vb3 * b.v * b.v),
    out,
    o,
  );
}
