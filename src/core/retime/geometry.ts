// One segment's shape as the retiming needs it, all in normalised time w (curvature does not
// depend on the time scale): P' and P'', the cross product C = x'y'' − y'x'' and the squared
// speed S = x'² + y'² (so κ = C / S^{3/2}), and Q = 1.5·S'·C − S·C', whose sign is the sign of
// the ceiling's slope: with U = alat/|κ| = alat·S^{3/2}/|C|, dU/ds = alat·sgn(C)·Q / C², a
// polynomial ratio (no square root), so where that slope equals a cone's, 2·a, is a root of the
// polynomial sgn(C)·alat·Q ∓ 2a·C² (degree ≤ 14), found exactly by polynomial.ts's solver.

import { add, derivative, horner, multiply, rootsInInterval } from "../math/polynomial.ts";
import { coordinatePolynomial, type Segments } from "../spline/segments.ts";

/** A segment's polynomials in w, lowest degree first. */
export class SegmentShape {
  x1: number[] = [];
  y1: number[] = [];
  x2: number[] = [];
  y2: number[] = [];
  C: number[] = [];
  S: number[] = [];
  Q: number[] = [];
  /** |S| coefficients' largest: the scale against which a stall's S ≈ 0 is judged. */
  sScale = 0;

  load(segments: Segments, i: number): void {
    this.x1 = derivative(coordinatePolynomial(segments, i, 0));
    this.y1 = derivative(coordinatePolynomial(segments, i, 1));
    this.x2 = derivative(this.x1);
    this.y2 = derivative(this.y1);
    this.C = add(
      multiply(this.x1, this.y2),
      multiply(this.y1, this.x2).map((c) => -c),
    );
    this.S = add(multiply(this.x1, this.x1), multiply(this.y1, this.y1));
    this.Q = add(
      multiply(derivative(this.S), this.C).map((c) => 1.5 * c),
      multiply(this.S, derivative(this.C)).map((c) => -c),
    );
    this.sScale = this.S.reduce((m, c) => Math.max(m, Math.abs(c)), 0);
  }

  // Values from P' and P'' themselves, not from the expanded C and S, whose large terms cancel
  // (the expanded forms are for the roots only).
  cross(w: number): number {
    const { x1, y1, x2, y2 } = this;
    return horner(x1, 0, 4, w) * horner(y2, 0, 3, w) - horner(y1, 0, 4, w) * horner(x2, 0, 3, w);
  }

  speedSquared(w: number): number {
    const dx = horner(this.x1, 0, 4, w);
    const dy = horner(this.y1, 0, 4, w);
    return dx * dx + dy * dy;
  }

  /** A stall: the speed is 0 (to 1e-12 of the segment's scale), where the tangent may reverse. */
  isStall(w: number): boolean {
    return !(this.speedSquared(w) > 1e-24 * this.sScale);
  }

  /** |κ| at w (Infinity at a stall). */
  absCurvature(w: number): number {
    const S = this.speedSquared(w);
    if (this.isStall(w)) return Infinity;
    return Math.abs(this.cross(w)) / (S * Math.sqrt(S));
  }

  /** The stalls in [0, 1]: the ends and the turns of S where S vanishes. */
  stalls(): number[] {
    if (this.sScale === 0) return [0, 1];
    return [0, 1, ...rootsInInterval(derivative(this.S), 0, 1)].filter((w) => this.isStall(w));
  }

  /**
   * Where the ceiling's slope is +2·along or −2·adec: the roots in (0, 1) of sgn(C)·alat·Q ∓ 2a·C²,
   * that is of alat·Q − k·C² for k = ±2·along and k = ±2·adec (the sign of C folded into k's).
   * With adec = along these are two polynomials, not four. `intervals`: [lo, hi] pairs, one
   * after the other, that the roots are searched in (strictly inside each); default (0, 1).
   */
  slopeRoots(alat: number, along: number, adec: number, intervals: readonly number[] = [0, 1]): number[] {
    const C2 = multiply(this.C, this.C);
    const ks = new Set<number>();
    if (along < Infinity) ks.add(2 * along).add(-2 * along);
    if (adec < Infinity) ks.add(2 * adec).add(-2 * adec);
    const Q = this.Q.map((c) => alat * c);
    const out: number[] = [];
    for (const k of ks) {
      const p = add(
        Q,
        C2.map((c) => -k * c),
      );
      for (let j = 0; j + 1 < intervals.length; j += 2) out.push(...rootsInInterval(p, intervals[j], intervals[j + 1]));
    }
    return out;
  }

  /** Where |κ| turns (Q = 0) or vanishes (C = 0): |κ| is monotone between them. */
  curvatureTurns(): number[] {
    return [...rootsInInterval(this.Q, 0, 1), ...rootsInInterval(this.C, 0, 1)];
  }
}

/**
 * The root in [a, b] of f, monotone there with f(a), f(b) of opposite signs (or one zero), by
 * the Illinois method (regula falsi that halves the stale end's weight): a few evaluations,
 * never leaving the bracket, to the last bits of w.
 */
export function bracketRoot(f: (w: number) => number, a: number, b: number, fa: number, fb: number): number {
  if (fa === 0) return a;
  if (fb === 0) return b;
  let side = 0;
  for (let i = 0; i < 100; i++) {
    let c = (a * fb - b * fa) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if (!(c > a && c < b)) return c;
    const fc = f(c);
    if (fc === 0) return c;
    if (fc < 0 === fa < 0) {
      a = c;
      fa = fc;
      if (side === -1) fb *= 0.5;
      side = -1;
    } else {
      b = c;
      fb = fc;
      if (side === 1) fa *= 0.5;
      side = 1;
    }
    if (b - a <= 4 * Number.EPSILON * Math.max(Math.abs(a), Math.abs(b), 1e-300)) break;
  }
  return fa === 0 ? a : Math.abs(fa) < Math.abs(fb) ? a : b;
}
