// The integrand of arc length: the speed |P'(w)| of one segment, its derivatives, and its
// integral by the 15-point Gauss–Kronrod rule. Both the piece builder and lengthAt integrate
// it, so it lives apart from either; nothing here knows about pieces or tables.

import {
  GAUSS_WEIGHTS as GAUSS_W,
  KRONROD_NODES as KRONROD_X,
  KRONROD_WEIGHTS as KRONROD_W,
} from "../math/quadrature.ts";
import { SEGMENT_STRIDE } from "../spline/segments.ts";

// Local copies: a module namespace read in the innermost loop costs more than the arithmetic.
const KRONROD_NODES = Float64Array.from(KRONROD_X);
const KRONROD_WEIGHTS = Float64Array.from(KRONROD_W);
const GAUSS_WEIGHTS = Float64Array.from(GAUSS_W);

/**
 * Kronrod–Gauss disagreement allowed on a piece, relative to the piece's own length: then every
 * partial sum, and so lengthAt, is accurate relative to its value, however short (docs/format.md: 1e-10).
 */
export const QUADRATURE_TOLERANCE = 1e-10;
/** Halvings of [0, 1] before w runs out of bits (52): no refinement goes deeper. */
export const MAX_DEPTH = 52;

const TWO_32 = 4294967296;
const TINY = 1 / (TWO_32 * TWO_32);
/** 2^960: a scale above it would leave 1 / scale below the normal doubles. */
const MAX_SCALE = (() => {
  let s = 1;
  for (let k = 0; k < 30; k++) s *= TWO_32;
  return s;
})();

/**
 * The power of two that brings segment i's slope coefficients, when all are below 2^-64, up
 * to about 2^-32 (1 otherwise). A segment that barely moves (via points typed in by hand, such
 * as 1e-70) has speeds whose squares and fifth powers underflow: the inverse's terms then turn
 * to NaN and the refinement would halve without end. Scaled by a power of two, the same
 * computation is exact to the bit in other units. Seed-drawn contours (whole numbers, T ≥ 0.001)
 * never come near 2^-64, so their output does not change.
 */
export function arcScale(c: Float64Array, i: number): number {
  const o = i * SEGMENT_STRIDE;
  let m = 0;
  for (let k = 1; k < 6; k++) m = Math.max(m, Math.abs(c[o + k]), Math.abs(c[o + 6 + k]));
  if (!(m > 0 && m < TINY)) return 1;
  let scale = 1;
  while (m * scale < 1 / TWO_32 && scale < MAX_SCALE) scale *= TWO_32;
  return scale;
}

/**
 * The speed of one segment and its integral. Reads the segment's coefficients into fields once,
 * so that the quadrature's inner loop touches no arrays and allocates nothing; one instance is
 * reused for every segment (load() switches it).
 */
export class SpeedIntegrand {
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
  // k (|X_k| + |Y_k|) for k = 1…5: the size of the terms that make up the speed.
  private m0 = 0;
  private m1 = 0;
  private m2 = 0;
  private m3 = 0;
  private m4 = 0;
  /** Set by integrate(): the Kronrod value and |Kronrod − Gauss|. */
  value = 0;
  error = 0;
  /** Set by derivatives(): |P'|, d|P'|/dw, d²|P'|/dw². */
  v = 0;
  v1 = 0;
  v2 = 0;

  /**
   * Loads segment i of c, its slope coefficients times `scale` (a power of two, arcScale's):
   * then every value, error, noise and derivative is `scale` times the segment's own.
   */
  load(c: Float64Array, i: number, scale = 1): void {
    const o = i * SEGMENT_STRIDE;
    this.x1 = c[o + 1] * scale;
    this.x2 = c[o + 2] * scale;
    this.x3 = c[o + 3] * scale;
    this.x4 = c[o + 4] * scale;
    this.x5 = c[o + 5] * scale;
    this.y1 = c[o + 7] * scale;
    this.y2 = c[o + 8] * scale;
    this.y3 = c[o + 9] * scale;
    this.y4 = c[o + 10] * scale;
    this.y5 = c[o + 11] * scale;
    this.m0 = 1 * (Math.abs(this.x1) + Math.abs(this.y1));
    this.m1 = 2 * (Math.abs(this.x2) + Math.abs(this.y2));
    this.m2 = 3 * (Math.abs(this.x3) + Math.abs(this.y3));
    this.m3 = 4 * (Math.abs(this.x4) + Math.abs(this.y4));
    this.m4 = 5 * (Math.abs(this.x5) + Math.abs(this.y5));
  }

  // Not Math.hypot: its rounding differs between engines, and lengths must agree to the bit.
  speed(w: number): number {
    const dx = this.x1 + w * (2 * this.x2 + w * (3 * this.x3 + w * (4 * this.x4 + w * 5 * this.x5)));
    const dy = this.y1 + w * (2 * this.y2 + w * (3 * this.y3 + w * (4 * this.y4 + w * 5 * this.y5)));
    return Math.sqrt(dx * dx + dy * dy);
  }

  /**
   * Rounding noise in ∫_a^b |P'|: below it, halving a piece gains nothing, since the terms of
   * the speed cancel where it is small. They grow with w, so their size at b bounds them.
   */
  noise(a: number, b: number): number {
    const m = (((this.m4 * b + this.m3) * b + this.m2) * b + this.m1) * b + this.m0;
    return 256 * Number.EPSILON * (b - a) * m;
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

/**
 * ∫_a^b |P'| of the loaded segment to QUADRATURE_TOLERANCE of its own value. A piece is resolved
 * relative to its whole length; a short stretch at its start, where the speed may turn at a
 * finer scale, is not.
 */
export function integrateAdaptively(f: SpeedIntegrand, a: number, b: number, depth: number): number {
  f.integrate(a, b);
  const m = 0.5 * (a + b);
  if (
    f.error <= 0.1 * QUADRATURE_TOLERANCE * f.value ||
    f.error <= f.noise(a, b) ||
    depth >= MAX_DEPTH ||
    !(m > a && m < b)
  )
    return f.value;
  return integrateAdaptively(f, a, m, depth + 1) + integrateAdaptively(f, m, b, depth + 1);
}
