// Arc length of the contour and its inverse, behind a narrow interface: `lengthAt` maps
// (segment, w) to s and `locate` maps s back. The table is plain typed arrays and numbers read
// by free functions, so it survives postMessage and can be rebuilt segment by segment; how its
// pieces were cut is arcLengthPieces.ts's business.
//
// Inverting s is a table look-up (a uniform grid over [0, L) points at the first piece of each
// cell) and one polynomial in s: no iteration, no allocation.

import { buildPieces } from "./arcLengthPieces.ts";
import { INVERSE_DEGREE, INVERSE_STRIDE } from "./inverseSeptic.ts";
import { horner } from "./polynomial.ts";
import { quintic, SEGMENT_STRIDE, type Segments } from "./segments.ts";
import { integrateAdaptively, SpeedIntegrand } from "./speed.ts";
import { wrapModulo } from "./wrap.ts";

/**
 * One record a piece, packed so that a look-up touches one or two cache lines:
 * [start s, 1 / length, offset of the segment's coefficients, w(σ) coefficients q0…q7].
 * q0 is w at the piece's start. A sentinel record with start = ∞ ends every scan without a
 * bounds test.
 */
export const RECORD = 3 + INVERSE_STRIDE;

export interface ArcLengthTable {
  /** L, the length of the lap. */
  readonly length: number;
  /** Pieces of segment i are firstPiece[i] … firstPiece[i + 1] − 1 (n + 1 entries). */
  readonly firstPiece: Int32Array;
  /**
   * The length of each piece. The records' starts are its compensated prefix sums; kept so
   * that replacing one segment's pieces can redo the sums without integrating the others.
   */
  readonly pieceLength: Float64Array;
  /** (pieces + 1) · RECORD numbers: the records, then the sentinel. */
  readonly records: Float64Array;
  /** Record offset of the piece holding s = c·L/cells, for c < cells = max(1, pieces). */
  readonly grid: Int32Array;
  /** The tolerance the inverse was built to (1e-10 of a first estimate of L). */
  readonly inverseTolerance: number;
  /** [lo, hi) per segment: the tolerances for which its pieces come out the same. */
  readonly toleranceRange: Float64Array;
}

export interface SegmentTime {
  segment: number;
  w: number;
}

export function buildArcLengthTable(segments: Segments): ArcLengthTable {
  const pieces = buildPieces(segments);
  const { count, firstPiece, inverse, length: pieceLength } = pieces;
  const records = new Float64Array((count + 1) * RECORD);

  // Neumaier's compensated sum keeps L accurate over 10^5 pieces.
  let sum = 0;
  let carry = 0;
  for (let i = 0; i < segments.count; i++) {
    for (let k = firstPiece[i]; k < firstPiece[i + 1]; k++) {
      const o = k * RECORD;
      records[o] = sum + carry;
      const x = pieceLength[k];
      const t = sum + x;
      carry += Math.abs(sum) >= Math.abs(x) ? sum - t + x : x - t + sum;
      sum = t;
      records[o + 1] = x > 0 ? 1 / x : 0;
      records[o + 2] = i * SEGMENT_STRIDE;
      records.set(inverse.subarray(k * INVERSE_STRIDE, (k + 1) * INVERSE_STRIDE), o + 3);
    }
  }
  const length = sum + carry;
  records[count * RECORD] = Infinity;

  const cells = Math.max(1, count);
  const grid = new Int32Array(cells);
  const scale = length > 0 ? cells / length : 0;
  for (let c = 0, k = 0; c < cells; c++) {
    const s = c / scale;
    while (k < count - 1 && records[(k + 1) * RECORD] <= s) k++;
    grid[c] = k * RECORD;
  }
  return {
    length,
    firstPiece,
    pieceLength,
    records,
    grid,
    inverseTolerance: pieces.inverseTolerance,
    toleranceRange: pieces.toleranceRange,
  };
}

/** The grid's cells per unit of length; 0 for a lap of length 0. */
function gridScale(table: ArcLengthTable): number {
  return table.length > 0 ? table.grid.length / table.length : 0;
}

/** Record offset of the piece holding s ∈ [0, L). */
function find(table: ArcLengthTable, s: number): number {
  const { grid, records } = table;
  const cells = grid.length;
  let c = Math.floor(s * gridScale(table));
  if (c >= cells) c = cells - 1;
  else if (c < 0) c = 0;
  let o = grid[c];
  while (records[o + RECORD] <= s) o += RECORD;
  return o;
}

// Scratch for lengthAt's partial piece: the core runs one call at a time, and none re-enters.
const integrand = new SpeedIntegrand();

/** Length from the start of the lap to (segment, w) of the contour whose coefficients are coef. */
export function lengthAt(table: ArcLengthTable, coef: Float64Array, segment: number, w: number): number {
  const { firstPiece, records, pieceLength } = table;
  let lo = firstPiece[segment];
  let hi = firstPiece[segment + 1] - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (records[mid * RECORD + 3] <= w) lo = mid;
    else hi = mid - 1;
  }
  const o = lo * RECORD;
  const a = records[o + 3];
  if (!(w > a) || pieceLength[lo] === 0) return records[o];
  integrand.load(coef, segment);
  return records[o] + integrateAdaptively(integrand, a, w, 0);
}

/** Writes the (segment, w) at arc length s, any real taken modulo L; (0, 0) when L = 0. */
export function locate(table: ArcLengthTable, s: number, out: SegmentTime): void {
  const L = table.length;
  if (L === 0) {
    out.segment = 0;
    out.w = 0;
    return;
  }
  const r = wrapModulo(s, L);
  const { records } = table;
  const o = find(table, r);
  const w = horner(records, o + 3, INVERSE_DEGREE, (r - records[o]) * records[o + 1]);
  out.segment = records[o + 2] / SEGMENT_STRIDE;
  out.w = w < 0 ? 0 : w > 1 ? 1 : w;
}

/** (x, y) pairs into out at s = u·L for each u in fractions (u ∈ [0, 1)), for L > 0. */
export function pointsAtLengthFractions(
  table: ArcLengthTable,
  coef: Float64Array,
  fractions: Float64Array,
  out: Float64Array,
): void {
  // The sampler's hot loop, with find() and both quintics written out.
  const { records, grid, length } = table;
  const cells = grid.length;
  const scale = gridScale(table);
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
}
