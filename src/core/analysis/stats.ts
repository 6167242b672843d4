// The figures of a contour that a controller or a plotter asks for first: its extremes of speed,
// acceleration, jerk and curvature, each with where it happens, found from the polynomials
// themselves. On each segment an extreme of |f| for f = P', P'', P''' lies at an end or where
// d|f|²/dw = 2 f·f' vanishes, and one of |κ| where (κ²)' does: with C = x'y'' − y'x'' and
// S = x'² + y'², (C²/S³)' = C·S²·(2C'S − 3CS')/S⁶, so at the roots of 2C'S − 3CS' (degree 14),
// besides those of C (κ = 0) and of S (no curvature). The roots come from polynomial.ts's
// bracketing solver, each to a few ulps, and an extreme's value is stationary there: its error
// is the square of the root's, far below 1e-9.

import type { Box } from "../spline/bounds.ts";
import type { Contour } from "../contour/contour.ts";
import { checkContour, type ContourData } from "../contour/contourData.ts";
import { countSelfCrossings } from "./crossings.ts";
import { lengthAtTime } from "../contour/evaluate.ts";
import { horner, rootsInInterval } from "../math/polynomial.ts";
import { SEGMENT_STRIDE } from "../spline/segments.ts";

/** An extreme of a quantity along the contour and where it happens. */
export interface Extreme {
  /** The extreme value. */
  readonly value: number;
  /** Global time where it happens, in [0, n·T) (the first such place found, segment by segment). */
  readonly t: number;
  /** Arc length from t = 0 to there, in [0, L). */
  readonly s: number;
}

/** What contourStats reports. */
export interface ContourStats {
  /** L, the length of one lap. */
  readonly length: number;
  /** n·T, the time of one lap. */
  readonly period: number;
  /** The exact bounding box of the curve. */
  readonly bounds: Box;
  /** Largest |v|, in world units per unit of time. */
  readonly maxSpeed: Extreme;
  /** Smallest |v| (0 at a stall: a via point with velocity 0, a cusp). */
  readonly minSpeed: Extreme;
  /** Largest |a|. */
  readonly maxAcceleration: Extreme;
  /** Largest |j|; at a via point, where jerk jumps, the larger side's. */
  readonly maxJerk: Extreme;
  /**
   * Largest |curvature|: Infinity if the speed is exactly 0 somewhere (a via point at rest:
   * curvature grows without bound towards it), at minSpeed's place. A near-stall has its own
   * large finite value; a loop that only runs along a line has 0.
   */
  readonly maxCurvature: Extreme;
  /** Smallest radius of curvature, 1 / maxCurvature: 0 at a stall, Infinity on a straight loop. */
  readonly minRadius: Extreme;
  /**
   * Points where the loop crosses itself, each counted once (crossings.ts defines it exactly:
   * touches and stretches run along twice do not count, a crossing at a via point counts once);
   * null for a scribble with more than 100 000 of them, where counting stops.
   */
  readonly selfIntersections: number | null;
}

/** Tracks one quantity's extreme over candidate places (segment, w). */
class Tracker {
  value: number;
  segment = 0;
  w = 0;
  constructor(private readonly largest: boolean) {
    this.value = largest ? -Infinity : Infinity;
  }
  offer(value: number, segment: number, w: number): void {
    if (this.largest ? value > this.value : value < this.value) {
      this.value = value;
      this.segment = segment;
      this.w = w;
    }
  }
}

// Scratch polynomials, lowest degree first, each of its exact length (rootsInInterval reads the
// length): built with the same products and sums, in the same order, as polynomial.ts's
// multiply and add (each coefficient from 0, terms by ascending index), so every bit is theirs,
// without the arrays those allocate a segment.
const p1x = new Float64Array(5);
const p1y = new Float64Array(5);
const p2x = new Float64Array(4);
const p2y = new Float64Array(4);
const p3x = new Float64Array(3);
const p3y = new Float64Array(3);
const p4x = new Float64Array(2);
const p4y = new Float64Array(2);
const slope1 = new Float64Array(8);
const slope2 = new Float64Array(6);
const slope3 = new Float64Array(4);
const cross = new Float64Array(8);
const crossSlope = new Float64Array(7);
const square = new Float64Array(9);
const squareSlope = new Float64Array(8);
const turning = new Float64Array(15);
const termA = new Float64Array(15);
const termB = new Float64Array(15);
/** termA's and termB's first k numbers, for each length k a product here has. */
const viewsA = [4, 6, 8, 9].map((k) => termA.subarray(0, k));
const viewsB = [4, 6, 8, 9].map((k) => termB.subarray(0, k));
const LENGTHS = [4, 6, 8, 9];
const termsA = (k: number) => viewsA[LENGTHS.indexOf(k)];
const termsB = (k: number) => viewsB[LENGTHS.indexOf(k)];

/** out = the derivative of c (out.length = c.length − 1). */
function derive(c: Float64Array, out: Float64Array): Float64Array {
  for (let k = 1; k < c.length; k++) out[k - 1] = k * c[k];
  return out;
}

/** out = a · b, as polynomial.ts's multiply (out.length = a.length + b.length − 1). */
function product(a: Float64Array, b: Float64Array, out: Float64Array): Float64Array {
  out.fill(0);
  for (let i = 0; i < a.length; i++) for (let j = 0; j < b.length; j++) out[i + j] += a[i] * b[j];
  return out;
}

/** out = ka·a + kb·b termwise, as add(a.map(ka·c), b.map(kb·c)) (equal lengths; ka = 1 leaves a as it is). */
function combine(a: Float64Array, ka: number, b: Float64Array, kb: number, out: Float64Array): Float64Array {
  for (let k = 0; k < out.length; k++) {
    let v = 0;
    v += ka === 1 ? a[k] : ka * a[k];
    v += kb === 1 ? b[k] : kb * b[k];
    out[k] = v;
  }
  return out;
}

/** f·f' of a vector polynomial (fx, fy), with f' = (dx, dy): half the derivative of |f|². */
function halfSquareSlope(
  fx: Float64Array,
  fy: Float64Array,
  dx: Float64Array,
  dy: Float64Array,
  out: Float64Array,
): Float64Array {
  product(fx, dx, termsA(out.length));
  product(fy, dy, termsB(out.length));
  return combine(termA, 1, termB, 1, out);
}

/** Candidates in w: both ends and the roots of p inside. */
function candidates(p: Float64Array): number[] {
  const roots = rootsInInterval(p, 0, 1);
  roots.unshift(0, 1);
  return roots;
}

function norm(px: Float64Array, py: Float64Array, w: number): number {
  const x = horner(px, 0, px.length - 1, w);
  const y = horner(py, 0, py.length - 1, w);
  return Math.sqrt(x * x + y * y);
}

function where(data: ContourData, tracker: Tracker, value: number): Extreme {
  const T = data.stepSize;
  const period = data.count * T;
  let t = tracker.segment * T + tracker.w * T;
  if (!(t < period)) t = 0; // the end of the last segment is the start of the lap
  return Object.freeze({ value, t, s: lengthAtTime(data, t) });
}

/** p1… p4 = the first to fourth derivatives in w of segment i. */
function loadSegment(data: ContourData, i: number): void {
  const coef = data.coef;
  const o = i * SEGMENT_STRIDE;
  for (let k = 1; k < 6; k++) {
    p1x[k - 1] = k * coef[o + k];
    p1y[k - 1] = k * coef[o + 6 + k];
  }
  derive(p1x, p2x);
  derive(p1y, p2y);
  derive(p2x, p3x);
  derive(p2y, p3y);
  derive(p3x, p4x);
  derive(p3y, p4y);
}

/** |κ| at w of the loaded segment, in w; −Infinity where the speed is 0 (no candidate there). */
function curvatureAt(w: number): number {
  const dx = horner(p1x, 0, 4, w);
  const dy = horner(p1y, 0, 4, w);
  const s2 = dx * dx + dy * dy;
  if (!(s2 > 0)) return -Infinity;
  return Math.abs(dx * horner(p2y, 0, 3, w) - dy * horner(p2x, 0, 3, w)) / (s2 * Math.sqrt(s2));
}

/** Per segment, curvatureBound's answers (grown as needed). */
let curvatureBounds = new Float64Array(0);

/**
 * Above every |κ| that curvatureAt gives on the loaded segment, from its largest and smallest
 * |P'| and largest |P''| (each the largest or smallest over its candidates, which hold the
 * extremes): |x'y'' − y'x''| ≤ |P'|·|P''|, so |κ| ≤ max|P'|·max|P''| / min|P'|³. Each of the
 * three is moved by far more than the rounding of its evaluation (Horner's rule errs by about
 * 10 ulps of Σ|c_k|, the roots by a few ulps where the value is stationary), and the quotient
 * widened by 1e-6; Infinity when the slowest speed is within that of 0.
 */
function curvatureBound(fastest: number, slowest: number, sharpest: number): number {
  let speedSlack = 0;
  let accelerationSlack = 0;
  for (let k = 0; k < 5; k++) speedSlack += Math.abs(p1x[k]) + Math.abs(p1y[k]);
  for (let k = 0; k < 4; k++) accelerationSlack += Math.abs(p2x[k]) + Math.abs(p2y[k]);
  speedSlack *= 1e-13;
  accelerationSlack *= 1e-13;
  const low = slowest * (1 - 1e-9) - speedSlack;
  if (!(low > 0)) return Infinity;
  const high = (fastest * (1 + 1e-9) + speedSlack) * (sharpest * (1 + 1e-9) + accelerationSlack);
  return (high / (low * low * low)) * (1 + 1e-6);
}

/**
 * The contour's length, period and box; its extremes of speed, acceleration, jerk and curvature,
 * each with its time t and arc length s, exact to about 1e-12 (from the roots of the
 * polynomials' derivatives, not a scan); and how many times it crosses itself.
 *
 * @param contour - the contour
 * @returns the figures, frozen
 * @example
 * const stats = contourStats(generate({}, "misty-heron-42").contour);
 * stats.minRadius.value; // the tightest turn's radius, at t = stats.minRadius.t
 * stats.selfIntersections; // e.g. 3
 */
export function contourStats(contour: Contour): ContourStats {
  const data = checkContour(contour);
  const T = data.stepSize;
  const maxSpeed = new Tracker(true);
  const minSpeed = new Tracker(false);
  const maxAcceleration = new Tracker(true);
  const maxJerk = new Tracker(true);
  const maxCurvature = new Tracker(true);
  const n = data.count;
  // First pass: speed, acceleration and jerk, and for |κ| the values at the speed's stops (the
  // largest of them, `reached`, is a candidate of the extreme) and each segment's bound.
  const bound = curvatureBounds.length >= n ? curvatureBounds : (curvatureBounds = new Float64Array(n));
  let reached = -Infinity;
  for (let i = 0; i < n; i++) {
    loadSegment(data, i);
    const speedStops = candidates(halfSquareSlope(p1x, p1y, p2x, p2y, slope1));
    let fastest = 0;
    let slowest = Infinity;
    for (const w of speedStops) {
      const raw = norm(p1x, p1y, w);
      const v = raw / T;
      maxSpeed.offer(v, i, w);
      minSpeed.offer(v, i, w);
      fastest = Math.max(fastest, raw);
      slowest = Math.min(slowest, raw);
      reached = Math.max(reached, curvatureAt(w));
    }
    let sharpest = 0;
    for (const w of candidates(halfSquareSlope(p2x, p2y, p3x, p3y, slope2))) {
      const raw = norm(p2x, p2y, w);
      maxAcceleration.offer(raw / (T * T), i, w);
      sharpest = Math.max(sharpest, raw);
    }
    for (const w of candidates(halfSquareSlope(p3x, p3y, p4x, p4y, slope3)))
      maxJerk.offer(norm(p3x, p3y, w) / (T * T * T), i, w);
    bound[i] = curvatureBound(fastest, slowest, sharpest);
  }
  // Second pass, at a stall not needed: |κ| segment by segment, in the same order, on those
  // segments whose bound reaches `reached` (the others' candidates all lie below the extreme,
  // which is at least `reached`, so they never hold it, nor its first place).
  if (minSpeed.value > 0) {
    for (let i = 0; i < n; i++) {
      if (bound[i] < reached) continue;
      loadSegment(data, i);
      const speedStops = candidates(halfSquareSlope(p1x, p1y, p2x, p2y, slope1));
      // |κ|, in w (it does not depend on the time scale): at 2C'S − 3CS' = 0, and at the speed's
      // stops too, near which a sharp turn's peak sits when the speed nearly vanishes.
      const C = combine(product(p1x, p2y, termsA(8)), 1, product(p1y, p2x, termsB(8)), -1, cross);
      const S = combine(product(p1x, p1x, termsA(9)), 1, product(p1y, p1y, termsB(9)), 1, square);
      const R = combine(
        product(derive(C, crossSlope), S, termA),
        2,
        product(C, derive(S, squareSlope), termB),
        -3,
        turning,
      );
      for (const w of candidates(R)) maxCurvature.offer(curvatureAt(w), i, w);
      for (const w of speedStops) maxCurvature.offer(curvatureAt(w), i, w);
    }
  }
  const stall = !(minSpeed.value > 0);
  const curvature = stall ? where(data, minSpeed, Infinity) : where(data, maxCurvature, maxCurvature.value);
  return Object.freeze({
    length: data.arcLength.length,
    period: data.count * T,
    bounds: Object.freeze({ ...data.bounds }),
    maxSpeed: where(data, maxSpeed, maxSpeed.value),
    minSpeed: where(data, minSpeed, minSpeed.value),
    maxAcceleration: where(data, maxAcceleration, maxAcceleration.value),
    maxJerk: where(data, maxJerk, maxJerk.value),
    maxCurvature: curvature,
    minRadius: Object.freeze({ value: 1 / curvature.value, t: curvature.t, s: curvature.s }),
    selfIntersections: countSelfCrossings(data),
  });
}
