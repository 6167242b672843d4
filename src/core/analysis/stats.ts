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
import { add, derivative, horner, multiply, rootsInInterval } from "../math/polynomial.ts";
import { coordinatePolynomial } from "../spline/segments.ts";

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

/** f·f' of a vector polynomial (fx, fy): half the derivative of |f|². */
function halfSquareSlope(fx: number[], fy: number[]): number[] {
  return add(multiply(fx, derivative(fx)), multiply(fy, derivative(fy)));
}

/** Candidates in w: both ends and the roots of p inside. */
function candidates(p: number[]): number[] {
  return [0, 1, ...rootsInInterval(p, 0, 1)];
}

function norm(px: number[], py: number[], w: number): number {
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
  for (let i = 0; i < data.count; i++) {
    const x1 = derivative(coordinatePolynomial(data, i, 0));
    const y1 = derivative(coordinatePolynomial(data, i, 1));
    const x2 = derivative(x1);
    const y2 = derivative(y1);
    const x3 = derivative(x2);
    const y3 = derivative(y2);
    const speedStops = candidates(halfSquareSlope(x1, y1));
    for (const w of speedStops) {
      const v = norm(x1, y1, w) / T;
      maxSpeed.offer(v, i, w);
      minSpeed.offer(v, i, w);
    }
    for (const w of candidates(halfSquareSlope(x2, y2))) maxAcceleration.offer(norm(x2, y2, w) / (T * T), i, w);
    for (const w of candidates(halfSquareSlope(x3, y3))) maxJerk.offer(norm(x3, y3, w) / (T * T * T), i, w);
    // |κ|, in w (it does not depend on the time scale): at 2C'S − 3CS' = 0, and at the speed's
    // stops too, near which a sharp turn's peak sits when the speed nearly vanishes.
    const C = add(
      multiply(x1, y2),
      multiply(y1, x2).map((c) => -c),
    );
    const S = add(multiply(x1, x1), multiply(y1, y1));
    const R = add(
      multiply(derivative(C), S).map((c) => 2 * c),
      multiply(C, derivative(S)).map((c) => -3 * c),
    );
    for (const w of [...candidates(R), ...speedStops]) {
      const dx = horner(x1, 0, 4, w);
      const dy = horner(y1, 0, 4, w);
      const s2 = dx * dx + dy * dy;
      if (!(s2 > 0)) continue;
      const k = Math.abs(dx * horner(y2, 0, 3, w) - dy * horner(x2, 0, 3, w)) / (s2 * Math.sqrt(s2));
      maxCurvature.offer(k, i, w);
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
