// A polyline within a given distance of the contour, for drawing and for SVG. Each segment is
// split until the chord error bound h²/8 · max|P''| holds on every piece, with max|P''| bounded
// from the Taylor expansion of the cubic P'' at the piece's centre, so the bound is rigorous and
// pieces stay long where the curve is straight.

import type { Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { show } from "../params/show.ts";
import { quintic, SEGMENT_STRIDE } from "../spline/segments.ts";

/** A closed polyline with the time of each of its points. */
export interface Polyline {
  /** x0, y0, x1, y1, … ; the last point repeats the first (the loop is closed). */
  readonly xy: Float64Array;
  /** Global time of each point, ascending from 0 to n·T. */
  readonly t: Float64Array;
  readonly count: number;
}

const MAX_DEPTH = 40;

/** Bound on |d²/dw² of the quintic at c[o…]| over [m − r, m + r]. */
export function secondDerivativeBound(c: Float64Array, o: number, m: number, r: number): number {
  const c2 = c[o + 2],
    c3 = c[o + 3],
    c4 = c[o + 4],
    c5 = c[o + 5];
  const d2 = 2 * c2 + m * (6 * c3 + m * (12 * c4 + m * 20 * c5));
  const d3 = 6 * c3 + m * (24 * c4 + m * 60 * c5);
  const d4 = 24 * c4 + m * 120 * c5;
  const d5 = 120 * c5;
  return Math.abs(d2) + r * (Math.abs(d3) + r * (Math.abs(d4) / 2 + r * (Math.abs(d5) / 6)));
}

/**
 * Segment i's points for w in (0, 1], in order: its start is the previous segment's end (or the
 * loop's first point), so the points of a segment depend on that segment alone and a caller can
 * rebuild the polyline of an edited loop segment by segment.
 */
export function emitSegment(
  coef: Float64Array,
  i: number,
  T: number,
  tolerance: number,
  push: (x: number, y: number, t: number) => void,
): void {
  const o = i * SEGMENT_STRIDE;
  const limit = 8 * tolerance;
  const emitUpTo = (a: number, b: number, depth: number): void => {
    const h = b - a;
    const m = 0.5 * (a + b);
    const bx = secondDerivativeBound(coef, o, m, 0.5 * h);
    const by = secondDerivativeBound(coef, o + 6, m, 0.5 * h);
    if (h * h * Math.sqrt(bx * bx + by * by) <= limit || depth >= MAX_DEPTH) {
      push(quintic(coef, o, b), quintic(coef, o + 6, b), (i + b) * T);
      return;
    }
    emitUpTo(a, m, depth + 1);
    emitUpTo(m, b, depth + 1);
  };
  emitUpTo(0, 1, 0);
}

/**
 * The contour as a closed polyline no farther than `tolerance` (world units) from it, with
 * long chords where it is straight.
 *
 * @param contour - the contour
 * @param tolerance - the largest distance from the curve, in world units (> 0)
 * @param maxPoints - refuse (RangeError) rather than return more points than this
 * @returns the polyline, its last point the first
 * @example
 * const line = flattenContour(contour, 0.5 / pixelsPerUnit); // within half a pixel
 * ctx.moveTo(line.xy[0], line.xy[1]);
 * for (let k = 1; k < line.count; k++) ctx.lineTo(line.xy[2 * k], line.xy[2 * k + 1]);
 */
export function flattenContour(contour: Contour, tolerance: number, maxPoints = 4_000_000): Polyline {
  const { coef, count: n, stepSize: T } = checkContour(contour);
  if (typeof tolerance !== "number")
    throw new TypeError(`tolerance must be a positive number of world units, got ${show(tolerance)}`);
  if (!(tolerance > 0) || !Number.isFinite(tolerance)) {
    throw new RangeError(`tolerance must be a positive number of world units, got ${show(tolerance)}`);
  }
  if (typeof maxPoints !== "number" || !Number.isInteger(maxPoints) || maxPoints < 2) {
    throw new RangeError(`maxPoints must be a whole number of at least 2, got ${show(maxPoints)}`);
  }
  let xy = new Float64Array(1024);
  let ts = new Float64Array(512);
  let count = 0;
  const push = (x: number, y: number, t: number) => {
    if (count >= maxPoints) {
      throw new RangeError(
        `the contour needs more than ${maxPoints} points at tolerance ${tolerance}; use a larger tolerance`,
      );
    }
    if (count === ts.length) {
      const bigger = new Float64Array(2 * xy.length);
      bigger.set(xy);
      xy = bigger;
      const biggerT = new Float64Array(2 * ts.length);
      biggerT.set(ts);
      ts = biggerT;
    }
    xy[2 * count] = x;
    xy[2 * count + 1] = y;
    ts[count] = t;
    count++;
  };
  for (let i = 0; i < n; i++) {
    if (i === 0) push(quintic(coef, 0, 0), quintic(coef, 6, 0), 0);
    emitSegment(coef, i, T, tolerance, push);
  }
  return { xy: xy.subarray(0, 2 * count), t: ts.subarray(0, count), count };
}
