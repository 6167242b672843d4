// Arc length of the contour and its inverse, behind a narrow interface: `lengthAt` maps
// (segment, w) to s and `locate` maps s back. The rest of the core never sees how.
//
// How: each segment's normalised time w ∈ [0, 1] is cut into pieces. First at the critical
// points of the squared speed S(w) = x'(w)² + y'(w)², so that no piece holds a speed minimum in
// its interior: where the speed dips to zero (a cusp) |P'| has a kink, which quadrature rules
// converge on badly, but on either side of it the integrand is smooth. Then by bisection, until
// on every piece (a) the 15-point Kronrod rule agrees with the 7-point Gauss rule and (b) a
// septic Hermite interpolant of w as a function of s, built from the speed and its first two
// derivatives at the piece's ends (so w', w'', w''' in s), reproduces s at σ = ¼, ½, ¾. Pieces
// too close to a stall for that take a straight line and are halved until short. The normalised polynomials
// have the same shape whatever the step size T, so nothing here costs more as T grows.
//
// Inverting s is then a table look-up (a uniform grid over [0, L) points at the first piece of
// each cell) and one polynomial in s: no iteration, no allocation.

import { add, derivative, horner, multiply, rootsInInterval } from "./polynomial.ts";
import { GAUSS_WEIGHTS as GAUSS_W, KRONROD_NODES as KRONROD_X, KRONROD_WEIGHTS as KRONROD_W } from "./quadrature.ts";
import { coordinatePolynomial, quintic, SEGMENT_STRIDE, type Segments } from "./segments.ts";

// Local copies: a module namespace read in the innermost loop costs more than the arithmetic.
const KRONROD_NODES = Float64Array.from(KRONROD_X);
const KRONROD_WEIGHTS = Float64Array.from(KRONROD_W);
const GAUSS_WEIGHTS = Float64Array.from(GAUSS_W);

/**
 * Kronrod–Gauss disagreement allowed on a piece, relative to the piece's own length: then every
 * partial sum, and so lengthAt, is accurate relative to its value, however short (SPEC: 1e-10).
 */
const QUADRATURE_TOLERANCE = 1e-10;
/** Error of the inverse at σ = ¼, ½, ¾ of a piece, in s, relative to L (SPEC.md promises 1e-9). */
const INVERSE_TOLERANCE = 1e-10;
/**
 * Largest ratio of the speeds at a piece's ends (the speed is monotone on a piece, so this bounds
 * its range). Near a stall w(s) behaves like a square root, which no polynomial follows; such
 * pieces are halved until this holds, or until they are shorter than the tolerance.
 */
const SPEED_RATIO = 4;
const MAX_DEPTH = 52;
/** Coefficients of w(σ) a piece, σ = (s − start) / length ∈ [0, 1]. */
const INVERSE_DEGREE = 7;
const INVERSE_STRIDE = INVERSE_DEGREE + 1;

export interface SegmentTime {
  segment: number;
  w: number;
}

export interface ArcLengthMap {
  /** Total length L of the lap. */
  readonly length: number;
  /** Number of pieces the lap was cut into (a measure of the table's size). */
  readonly pieceCount: number;
  /** Length from the start of the lap to (segment, w). */
  lengthAt(segment: number, w: number): number;
  /** Writes the (segment, w) at arc length s, for s in [0, L). */
  locate(s: number, out: SegmentTime): void;
  /** (x, y) pairs into out at s = u·L for each u in fractions (u ∈ [0, 1)). */
  pointsAtFractions(fractions: Float64Array, out: Float64Array): void;
}

/**
 * The speed |P'(w)| of one segment and its integral. Reads the segment's coefficients into
 * fields once, so that the quadrature's inner loop touches no arrays and allocates nothing.
 */
class SpeedIntegrand {
  private x1 = 0;
  private x2 = 0;
  private x3 = 0;
  private x4 = 0;
  private x5 = 0;
  private y1 = 0;
  private y2 = 0;
  private y3 = 0;
  private y4 = 0;
  private y5 = 0;
  /** Set by integrate(): the Kronrod value and |Kronrod − Gauss|. */
  value = 0;
  error = 0;
  /** Set by derivatives(): |P'|, d|P'|/dw, d²|P'|/dw². */
  v = 0;
  v1 = 0;
  v2 = 0;

  load(c: Float64Array, i: number): void {
    const o = i * SEGMENT_STRIDE;
    this.x1 = c[o + 1];
    this.x2 = c[o + 2];
    this.x3 = c[o + 3];
    this.x4 = c[o + 4];
    this.x5 = c[o + 5];
    this.y1 = c[o + 7];
    this.y2 = c[o + 8];
    this.y3 = c[o + 9];
    this.y4 = c[o + 10];
    this.y5 = c[o + 11];
  }

  // Not Math.hypot: its rounding differs between engines, and lengths must agree to the bit.
  speed(w: number): number {
    const dx = this.x1 + w * (2 * this.x2 + w * (3 * this.x3 + w * (4 * this.x4 + w * 5 * this.x5)));
    const dy = this.y1 + w * (2 * this.y2 + w * (3 * this.y3 + w * (4 * this.y4 + w * 5 * this.y5)));
    return Math.sqrt(dx * dx + dy * dy);
  }

  integrate(a: number, b: number): void {
    const half = 0.5 * (b - a);
    const mid = 0.5 * (a + b);
    const fc = this.speed(mid);
    let kronrod = fc * KRONROD_WEIGHTS[7];
    let gauss = fc * GAUSS_WEIGHTS[3];
    for (let j = 0; j < 7; j++) {
      const dx = half * KRONROD_NODES[j];
      const sum = this.speed(mid - dx) + this.speed(mid + dx);
      kronrod += KRONROD_WEIGHTS[j] * sum;
      if ((j & 1) === 1) gauss += GAUSS_WEIGHTS[j >> 1] * sum;
    }
    this.value = kronrod * half;
    this.error = Math.abs((kronrod - gauss) * half);
  }

  derivatives(w: number): void {
    const d1x = this.x1 + w * (2 * this.x2 + w * (3 * this.x3 + w * (4 * this.x4 + w * 5 * this.x5)));
    const d1y = this.y1 + w * (2 * this.y2 + w * (3 * this.y3 + w * (4 * this.y4 + w * 5 * this.y5)));
    const d2x = 2 * this.x2 + w * (6 * this.x3 + w * (12 * this.x4 + w * 20 * this.x5));
    const d2y = 2 * this.y2 + w * (6 * this.y3 + w * (12 * this.y4 + w * 20 * this.y5));
    const d3x = 6 * this.x3 + w * (24 * this.x4 + w * 60 * this.x5);
    const d3y = 6 * this.y3 + w * (24 * this.y4 + w * 60 * this.y5);
    const v = Math.sqrt(d1x * d1x + d1y * d1y);
    const v1 = (d1x * d2x + d1y * d2y) / v;
    this.v = v;
    this.v1 = v1;
    this.v2 = (d2x * d2x + d2y * d2y + d1x * d3x + d1y * d3y - v1 * v1) / v;
  }
}

/** An end of a piece: its w and the speed's derivatives there. */
interface End {
  w: number;
  v: number;
  v1: number;
  v2: number;
}

function endAt(f: SpeedIntegrand, w: number): End {
  f.derivatives(w);
  return { w, v: f.v, v1: f.v1, v2: f.v2 };
}

/**
 * Writes the septic q(σ) on σ ∈ [0, 1] matching value, slope, curvature and third derivative
 * (f, g, h, j) at both ends.
 */
function unitSeptic(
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
function inverseInterpolant(a: End, b: End, ell: number, out: Float64Array, o: number): void {
  if (!(ell > 0) || !(Math.min(a.v, b.v) * SPEED_RATIO >= Math.max(a.v, b.v))) {
    const d = b.w - a.w;
    unitSeptic(a.w, d, 0, 0, b.w, d, 0, 0, out, o);
    return;
  }
  const e2 = ell * ell;
  const e3 = e2 * ell;
  const va3 = a.v * a.v * a.v;
  const vb3 = b.v * b.v * b.v;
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

/** Speed minima and maxima inside (0, 1): the roots of S'(w) / 2 = x' x'' + y' y''. */
function speedCriticalPoints(segments: Segments, i: number): number[] {
  const dx = derivative(coordinatePolynomial(segments, i, 0));
  const dy = derivative(coordinatePolynomial(segments, i, 1));
  return rootsInInterval(add(multiply(dx, derivative(dx)), multiply(dy, derivative(dy))), 0, 1);
}

/**
 * Σ k (|X_k| + |Y_k|) w^(k−1) for segment i, as coefficients: the size of the terms that make up
 * the speed at w, and so (times a few ε) the rounding noise in evaluating it.
 */
function termMagnitudes(segments: Segments, i: number): Float64Array {
  const o = i * SEGMENT_STRIDE;
  const m = new Float64Array(5);
  for (let k = 1; k < 6; k++) m[k - 1] = k * (Math.abs(segments.coef[o + k]) + Math.abs(segments.coef[o + 6 + k]));
  return m;
}

/** Rounding noise in ∫_a^b |P'| for segment i: below it, halving a piece gains nothing. */
function noiseBound(segments: Segments, i: number): (a: number, b: number) => number {
  const magnitudes = termMagnitudes(segments, i);
  return (a, b) => 256 * Number.EPSILON * (b - a) * horner(magnitudes, 0, 4, b);
}

/**
 * ∫_a^b |P'| to QUADRATURE_TOLERANCE of its own value. A piece is resolved relative to its
 * whole length; a short stretch at its start, where the speed may turn at a finer scale, is not.
 */
function integrateAdaptively(
  f: SpeedIntegrand,
  a: number,
  b: number,
  noise: (a: number, b: number) => number,
  depth: number,
): number {
  f.integrate(a, b);
  const m = 0.5 * (a + b);
  if (
    f.error <= 0.1 * QUADRATURE_TOLERANCE * f.value ||
    f.error <= noise(a, b) ||
    depth >= MAX_DEPTH ||
    !(m > a && m < b)
  )
    return f.value;
  return integrateAdaptively(f, a, m, noise, depth + 1) + integrateAdaptively(f, m, b, noise, depth + 1);
}

function isStill(segments: Segments, i: number): boolean {
  const o = i * SEGMENT_STRIDE;
  for (let k = 1; k < 6; k++) if (segments.coef[o + k] !== 0 || segments.coef[o + 6 + k] !== 0) return false;
  return true;
}

/** Growable columns of the piece table while it is being built. */
class PieceBuffer {
  count = 0;
  w0 = new Float64Array(64);
  length = new Float64Array(64);
  segment = new Int32Array(64);
  inverse = new Float64Array(64 * INVERSE_STRIDE);

  push(segment: number, w0: number, length: number): number {
    if (this.count === this.w0.length) {
      const grow = <A extends Float64Array | Int32Array>(a: A, size: number): A => {
        const b = new (a.constructor as new (n: number) => A)(size);
        b.set(a);
        return b;
      };
      const size = 2 * this.count;
      this.w0 = grow(this.w0, size);
      this.length = grow(this.length, size);
      this.segment = grow(this.segment, size);
      this.inverse = grow(this.inverse, size * INVERSE_STRIDE);
    }
    const k = this.count++;
    this.w0[k] = w0;
    this.length[k] = length;
    this.segment[k] = segment;
    return k;
  }
}

function buildPieces(segments: Segments): PieceBuffer {
  const f = new SpeedIntegrand();
  const pieces = new PieceBuffer();

  // First pass: cut each segment at its speed's critical points, one Kronrod rule per part.
  // Their sum estimates L, which sets the inverse's tolerance.
  const stopsOf: number[][] = [];
  const partsOf: { value: number; error: number }[][] = [];
  let total = 0;
  for (let i = 0; i < segments.count; i++) {
    const stops = isStill(segments, i) ? [] : [0, ...speedCriticalPoints(segments, i), 1];
    f.load(segments.coef, i);
    const parts = [];
    for (let k = 0; k + 1 < stops.length; k++) {
      f.integrate(stops[k], stops[k + 1]);
      parts.push({ value: f.value, error: f.error });
      total += f.value;
    }
    stopsOf.push(stops);
    partsOf.push(parts);
  }
  const inverseTolerance = INVERSE_TOLERANCE * total;

  for (let i = 0; i < segments.count; i++) {
    const stops = stopsOf[i];
    const parts = partsOf[i];
    if (stops.length === 0) {
      const k = pieces.push(i, 0, 0);
      unitSeptic(0, 0, 0, 0, 0, 0, 0, 0, pieces.inverse, k * INVERSE_STRIDE);
      continue;
    }
    f.load(segments.coef, i);
    // Below this the Kronrod–Gauss difference is rounding noise in the speed itself (its terms
    // cancel where it is small), which no halving removes. The terms grow with w, so their size
    // at the piece's right end bounds them on the piece.
    const noise = noiseBound(segments, i);

    const refine = (a: End, b: End, value: number, error: number, depth: number): void => {
      const m = 0.5 * (a.w + b.w);
      const deeper = depth < MAX_DEPTH && m > a.w && m < b.w;
      const smooth = Math.min(a.v, b.v) * SPEED_RATIO >= Math.max(a.v, b.v);
      const unresolved = error > QUADRATURE_TOLERANCE * value && error > noise(a.w, b.w);
      if (deeper && (unresolved || (!smooth && value > inverseTolerance))) {
        split(a, b, m, depth);
        return;
      }
      const k = pieces.push(i, a.w, value);
      const o = k * INVERSE_STRIDE;
      inverseInterpolant(a, b, value, pieces.inverse, o);
      if (!deeper || !(value > 0)) return;
      // The error in s at σ = 1/4, 1/2, 3/4: one point could sit on a sign change of the error.
      let miss = 0;
      let wPrevious = a.w;
      let sPrevious = 0;
      for (let q = 1; q <= 3 && miss <= inverseTolerance; q++) {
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
      if (miss > inverseTolerance) {
        pieces.count--;
        split(a, b, m, depth);
      }
    };
    const split = (a: End, b: End, m: number, depth: number): void => {
      const mid = endAt(f, m);
      f.integrate(a.w, m);
      const lv = f.value,
        le = f.error;
      f.integrate(m, b.w);
      const rv = f.value,
        re = f.error;
      refine(a, mid, lv, le, depth + 1);
      refine(mid, b, rv, re, depth + 1);
    };

    let a = endAt(f, stops[0]);
    for (let k = 0; k + 1 < stops.length; k++) {
      const b = endAt(f, stops[k + 1]);
      refine(a, b, parts[k].value, parts[k].error, 0);
      a = b;
    }
  }
  return pieces;
}

/**
 * The look-up table, one record a piece, packed so that a look-up touches one or two cache
 * lines: [start s, 1 / length, offset of the segment's coefficients, w(σ) coefficients q0…q7].
 * A sentinel record with start = ∞ ends every scan without a bounds test.
 */
const RECORD = 3 + INVERSE_STRIDE;

export function buildArcLengthMap(segments: Segments): ArcLengthMap {
  const pieces = buildPieces(segments);
  const count = pieces.count;
  const { w0, segment: pieceSegment, inverse, length: pieceLength } = pieces;
  const start = new Float64Array(count + 1);
  const records = new Float64Array((count + 1) * RECORD);
  const firstOfSegment = new Int32Array(segments.count + 1);

  // Neumaier's compensated sum keeps L accurate over 10^5 pieces.
  let sum = 0;
  let carry = 0;
  for (let k = 0; k < count; k++) {
    start[k] = sum + carry;
    const x = pieceLength[k];
    const t = sum + x;
    carry += Math.abs(sum) >= Math.abs(x) ? sum - t + x : x - t + sum;
    sum = t;
    const o = k * RECORD;
    records[o] = start[k];
    records[o + 1] = x > 0 ? 1 / x : 0;
    records[o + 2] = pieceSegment[k] * SEGMENT_STRIDE;
    records.set(inverse.subarray(k * INVERSE_STRIDE, (k + 1) * INVERSE_STRIDE), o + 3);
  }
  const length = sum + carry;
  start[count] = length;
  records[count * RECORD] = Infinity;
  for (let k = count - 1; k >= 0; k--) firstOfSegment[pieceSegment[k]] = k;
  firstOfSegment[segments.count] = count;

  // grid[c] is the record offset of the piece holding s = c·L/cells: a look-up scans about one.
  const cells = Math.max(1, count);
  const grid = new Int32Array(cells);
  const scale = length > 0 ? cells / length : 0;
  for (let c = 0, k = 0; c < cells; c++) {
    const s = c / scale;
    while (k < count - 1 && start[k + 1] <= s) k++;
    grid[c] = k * RECORD;
  }

  /** Record offset of the piece holding s ∈ [0, L). */
  const find = (s: number): number => {
    let c = Math.floor(s * scale);
    if (c >= cells) c = cells - 1;
    else if (c < 0) c = 0;
    let o = grid[c];
    while (records[o + RECORD] <= s) o += RECORD;
    return o;
  };

  const f = new SpeedIntegrand();
  const coef = segments.coef;

  return {
    length,
    pieceCount: count,
    lengthAt(segment: number, w: number): number {
      let lo = firstOfSegment[segment];
      let hi = firstOfSegment[segment + 1] - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (w0[mid] <= w) lo = mid;
        else hi = mid - 1;
      }
      const a = w0[lo];
      if (!(w > a) || pieceLength[lo] === 0) return start[lo];
      f.load(coef, segment);
      return start[lo] + integrateAdaptively(f, a, w, noiseBound(segments, segment), 0);
    },
    locate(s: number, out: SegmentTime): void {
      const o = find(s);
      const w = horner(records, o + 3, INVERSE_DEGREE, (s - records[o]) * records[o + 1]);
      out.segment = records[o + 2] / SEGMENT_STRIDE;
      out.w = w < 0 ? 0 : w > 1 ? 1 : w;
    },
    pointsAtFractions(fractions: Float64Array, out: Float64Array): void {
      // The sampler's hot loop, with find() and both quintics written out.
      for (let j = 0; j < fractions.length; j++) {
        const s = fractions[j] * length;
        let c = Math.floor(s * scale);
        if (c >= cells) c = cells - 1;
        let o = grid[c];
        while (records[o + RECORD] <= s) o += RECORD;
        const x = (s - records[o]) * records[o + 1];
        let w = records[o + 10];
        for (let k = o + 9; k >= o + 3; k--) w = w * x + records[k];
        w = w < 0 ? 0 : w > 1 ? 1 : w;
        const so = records[o + 2];
        out[2 * j] = quintic(coef, so, w);
        out[2 * j + 1] = quintic(coef, so + 6, w);
      }
    },
  };
}
