// Cutting the lap into pieces on which arc length and its inverse are polynomials: the one
// expensive step of building a contour. Each segment's pieces come out contiguous and in order
// of w, with firstPiece[i] marking where segment i's start, so a table can be assembled (or,
// later, patched) segment by segment.
//
// How: each segment's normalised time w ∈ [0, 1] is cut first at the critical points of the
// squared speed S(w) = x'(w)² + y'(w)², so that no piece holds a speed minimum in its interior:
// where the speed dips to zero (a cusp) |P'| has a kink, which quadrature rules converge on
// badly, but on either side of it the integrand is smooth. Then by bisection, until on every
// piece (a) the 15-point Kronrod rule agrees with the 7-point Gauss rule and (b) the septic of
// inverseSeptic.ts reproduces s at σ = ¼, ½, ¾. Pieces too close to a stall for that take a
// straight line and are halved until short. The normalised polynomials have the same shape
// whatever the step size T, so nothing here costs more as T grows.
//
// A note for rebuilding only the segments an edit touches: (a) depends on the segment alone,
// but (b) compares with inverseTolerance = INVERSE_TOLERANCE · (a first-pass estimate of L), a
// number of the whole lap. So toleranceRange records, per segment, the interval [lo, hi) of
// tolerances for which every one of its decisions (value > tolerance, miss > tolerance) comes
// out the same: a segment whose interval holds the new tolerance keeps its pieces to the bit.
// The estimate itself is a plain sum over every segment's first-pass parts in order, so a
// bit-identical rebuild must also redo (or have kept) the other segments' first-pass values.

import { add, derivative, horner, multiply, rootsInInterval } from "../math/polynomial.ts";
import {
  endAt,
  INVERSE_DEGREE,
  INVERSE_STRIDE,
  inverseInterpolant,
  isSmooth,
  unitSeptic,
  type End,
} from "./inverseSeptic.ts";
import { coordinatePolynomial, SEGMENT_STRIDE, type Segments } from "../spline/segments.ts";
import { arcScale, MAX_DEPTH, QUADRATURE_TOLERANCE, SpeedIntegrand } from "./speed.ts";

/** Error of the inverse at σ = ¼, ½, ¾ of a piece, in s, relative to L (docs/format.md promises 1e-9). */
const INVERSE_TOLERANCE = 1e-10;
// A lap shorter than about 1e-298 (via points typed as subnormals) would get a tolerance that
// underflows to 0, which no piece can meet: every piece would halve to MAX_DEPTH. Lengths that
// small are multiples of 5e-324 anyway, so no error below the smallest normal double can show.
const MIN_INVERSE_TOLERANCE = 2.2250738585072014e-308; // 2^-1022, the smallest normal double

/** The pieces of a lap, in segment order. */
export interface Pieces {
  readonly count: number;
  /** Pieces of segment i are firstPiece[i] … firstPiece[i + 1] − 1; firstPiece[n] = count. */
  readonly firstPiece: Int32Array;
  /** Length of each piece (exact-size array). */
  readonly length: Float64Array;
  /** w(σ) of each piece, INVERSE_STRIDE coefficients a piece (may be longer than needed). */
  readonly inverse: Float64Array;
  /** The tolerance the inverse was held to, in units of length. */
  readonly inverseTolerance: number;
  /** lo, hi per segment: its pieces are the same for every tolerance in [lo, hi). */
  readonly toleranceRange: Float64Array;
  /** First-pass parts of segment i are firstPart[i] … firstPart[i + 1] − 1 (n + 1 entries). */
  readonly firstPart: Int32Array;
  /** The first-pass Kronrod value of each part, in order: their sum sets the tolerance. */
  readonly partValue: Float64Array;
}

/** One segment's first pass: where it is cut, and the Kronrod value and error of each part. */
export interface FirstPass {
  readonly stops: number[];
  /** The integrand's scale (speed.ts's arcScale): values and errors are in its units. */
  readonly scale: number;
  readonly values: number[];
  readonly errors: number[];
  /** The parts' lengths in the contour's own units (values / scale): what the tolerance sums. */
  readonly lengths: number[];
}

/** Growable columns of the piece table while it is being built. */
export class PieceBuffer {
  count = 0;
  length = new Float64Array(64);
  inverse = new Float64Array(64 * INVERSE_STRIDE);

  push(length: number): number {
    if (this.count === this.length.length) {
      const size = 2 * this.count;
      const bigger = new Float64Array(size);
      bigger.set(this.length);
      this.length = bigger;
      const biggerInverse = new Float64Array(size * INVERSE_STRIDE);
      biggerInverse.set(this.inverse);
      this.inverse = biggerInverse;
    }
    const k = this.count++;
    this.length[k] = length;
    return k;
  }
}

/** Speed minima and maxima inside (0, 1): the roots of S'(w) / 2 = x' x'' + y' y''. */
function speedCriticalPoints(segments: Segments, i: number, scale: number): number[] {
  const dx = derivative(coordinatePolynomial(segments, i, 0)).map((c) => c * scale);
  const dy = derivative(coordinatePolynomial(segments, i, 1)).map((c) => c * scale);
  return rootsInInterval(add(multiply(dx, derivative(dx)), multiply(dy, derivative(dy))), 0, 1);
}

function isStill(segments: Segments, i: number): boolean {
  const o = i * SEGMENT_STRIDE;
  for (let k = 1; k < 6; k++) if (segments.coef[o + k] !== 0 || segments.coef[o + 6 + k] !== 0) return false;
  return true;
}

/**
 * Halves one segment's parts into pieces. A class, not closures in buildPieces: its methods
 * are made once, not once a segment, which at 10^4 segments costs more than it sounds.
 */
class Refiner {
  /** [lo, hi): every comparison with the tolerance narrows it to the tolerances that decide alike. */
  lo = 0;
  hi = Infinity;

  constructor(
    private readonly f: SpeedIntegrand,
    private readonly pieces: PieceBuffer,
    private readonly tolerance: number,
    /** From the integrand's units back to the contour's (1 / its scale). */
    private readonly unscale: number,
  ) {}

  /** x > tolerance, recording the comparison. */
  private exceeds(x: number): boolean {
    if (x > this.tolerance) {
      if (x < this.hi) this.hi = x;
      return true;
    }
    if (x > this.lo) this.lo = x;
    return false;
  }

  /** x <= tolerance, recording it: written out so that a NaN compares as false both ways. */
  private within(x: number): boolean {
    if (x <= this.tolerance) {
      if (x > this.lo) this.lo = x;
      return true;
    }
    if (x < this.hi) this.hi = x;
    return false;
  }

  refine(a: End, b: End, value: number, error: number, depth: number): void {
    const { f, pieces } = this;
    const m = 0.5 * (a.w + b.w);
    const deeper = depth < MAX_DEPTH && m > a.w && m < b.w;
    // Below the noise bound the Kronrod–Gauss difference is rounding in the speed itself.
    const unresolved = error > QUADRATURE_TOLERANCE * value && error > f.noise(a.w, b.w);
    if (deeper && (unresolved || (!isSmooth(a, b) && this.exceeds(value)))) {
      this.split(a, b, m, depth);
      return;
    }
    const k = pieces.push(value * this.unscale);
    const o = k * INVERSE_STRIDE;
    inverseInterpolant(a, b, value, pieces.inverse, o);
    if (!deeper || !(value > 0)) return;
    // The error in s at σ = 1/4, 1/2, 3/4: one point could sit on a sign change of the error.
    let miss = 0;
    let wPrevious = a.w;
    let sPrevious = 0;
    for (let q = 1; q <= 3 && this.within(miss); q++) {
      const w = horner(pieces.inverse, o, INVERSE_DEGREE, 0.25 * q);
      if (!(w >= wPrevious && w < b.w)) {
        miss = Infinity;
        break;
      }
      f.integrate(wPrevious, w);
      sPrevious += f.value;
      wPrevious = w;
      miss = Math.abs(sPrevious - 0.25 * q * value);
    }
    if (!this.exceeds(miss)) return;
    if (this.within(value)) {
      // A piece shorter than the tolerance: any w in [a, b] is within it of the s asked for, so a
      // straight line serves. Where the speed is rounding noise (beside a stall at a via point
      // set by hand, 10^5 times the lap's scale) the septic is never monotone, however short.
      const d = b.w - a.w;
      unitSeptic(a.w, d, 0, 0, b.w, d, 0, 0, pieces.inverse, o);
      return;
    }
    pieces.count--;
    this.split(a, b, m, depth);
  }

  private split(a: End, b: End, m: number, depth: number): void {
    const f = this.f;
    const mid = endAt(f, m);
    f.integrate(a.w, m);
    const lv = f.value,
      le = f.error;
    f.integrate(m, b.w);
    const rv = f.value,
      re = f.error;
    this.refine(a, mid, lv, le, depth + 1);
    this.refine(mid, b, rv, re, depth + 1);
  }
}

/** Cuts segment i at its speed's critical points, one Kronrod rule a part (f is loaded with it). */
export function firstPass(segments: Segments, i: number, f: SpeedIntegrand): FirstPass {
  const scale = arcScale(segments.coef, i);
  const stops = isStill(segments, i) ? [] : [0, ...speedCriticalPoints(segments, i, scale), 1];
  f.load(segments.coef, i, scale);
  const values: number[] = [];
  const errors: number[] = [];
  const lengths: number[] = [];
  for (let k = 0; k + 1 < stops.length; k++) {
    f.integrate(stops[k], stops[k + 1]);
    values.push(f.value);
    errors.push(f.error);
    lengths.push(f.value / scale);
  }
  return { stops, scale, values, errors, lengths };
}

/**
 * The inverse's tolerance from every part's first-pass value, summed plainly in order (segment
 * by segment, part by part): the order is part of the bits, so a rebuild sums the same way.
 */
export function inverseToleranceOf(partValue: Float64Array): number {
  let total = 0;
  for (let k = 0; k < partValue.length; k++) total += partValue[k];
  return Math.max(INVERSE_TOLERANCE * total, MIN_INVERSE_TOLERANCE);
}

/**
 * Appends segment i's pieces, held to `tolerance`, to `pieces`, and writes the tolerances that
 * decide alike, [lo, hi), at range[2i], range[2i + 1].
 */
export function refineSegment(
  segments: Segments,
  i: number,
  pass: FirstPass,
  tolerance: number,
  f: SpeedIntegrand,
  pieces: PieceBuffer,
  range: Float64Array,
): void {
  const { stops, scale, values, errors } = pass;
  // In the integrand's units throughout (a power of two: every comparison comes out the same).
  const refiner = new Refiner(f, pieces, tolerance * scale, 1 / scale);
  if (stops.length === 0) {
    const k = pieces.push(0);
    unitSeptic(0, 0, 0, 0, 0, 0, 0, 0, pieces.inverse, k * INVERSE_STRIDE);
  } else {
    f.load(segments.coef, i, scale);
    let a = endAt(f, stops[0]);
    for (let k = 0; k + 1 < stops.length; k++) {
      const b = endAt(f, stops[k + 1]);
      refiner.refine(a, b, values[k], errors[k], 0);
      a = b;
    }
  }
  range[2 * i] = refiner.lo / scale;
  range[2 * i + 1] = refiner.hi / scale;
}

export function buildPieces(segments: Segments): Pieces {
  const n = segments.count;
  const f = new SpeedIntegrand();
  const pieces = new PieceBuffer();
  const firstPiece = new Int32Array(n + 1);
  const toleranceRange = new Float64Array(2 * n);

  // First pass: cut each segment at its speed's critical points, one Kronrod rule per part.
  // Their sum estimates L, which sets the inverse's tolerance.
  const passes: FirstPass[] = [];
  const firstPart = new Int32Array(n + 1);
  for (let i = 0; i < n; i++) {
    const pass = firstPass(segments, i, f);
    passes.push(pass);
    firstPart[i + 1] = firstPart[i] + pass.lengths.length;
  }
  const partValue = new Float64Array(firstPart[n]);
  passes.forEach((pass, i) => partValue.set(pass.lengths, firstPart[i]));
  const tolerance = inverseToleranceOf(partValue);

  for (let i = 0; i < n; i++) {
    firstPiece[i] = pieces.count;
    refineSegment(segments, i, passes[i], tolerance, f, pieces, toleranceRange);
  }
  firstPiece[n] = pieces.count;
  return {
    count: pieces.count,
    firstPiece,
    length: pieces.length.slice(0, pieces.count),
    inverse: pieces.inverse,
    inverseTolerance: tolerance,
    toleranceRange,
    firstPart,
    partValue,
  };
}
