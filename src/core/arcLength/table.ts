// Arc length of the contour and its inverse, behind a narrow interface: `lengthAt` maps
// (segment, w) to s and `locate` maps s back. The table is plain typed arrays and numbers read
// by free functions, so it survives postMessage and can be rebuilt segment by segment; how its
// pieces were cut is arcLengthPieces.ts's business.
//
// Inverting s is a table look-up (a uniform grid over [0, L) points at the first piece of each
// cell) and one polynomial in s: no iteration, no allocation.

import { buildPieces } from "./pieces.ts";
import { INVERSE_STRIDE } from "./inverseSeptic.ts";
import { quintic, SEGMENT_STRIDE, type Segments } from "../spline/segments.ts";
import { arcScale, integrateAdaptively, SpeedIntegrand } from "./speed.ts";
import { wrapModulo } from "../math/wrap.ts";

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

/** A table and what a rebuild needs to patch it: the pieces' first pass and where the sums stood. */
export interface BuiltTable {
  readonly table: ArcLengthTable;
  readonly firstPart: Int32Array;
  readonly partValue: Float64Array;
  /** The compensated sum's (sum, carry) at each segment's first piece (2n). */
  readonly sumState: Float64Array;
}

export function buildArcLengthTable(segments: Segments): BuiltTable {
  const pieces = buildPieces(segments);
  const { count, firstPiece, inverse, length: pieceLength } = pieces;
  const n = segments.count;
  const records = new Float64Array((count + 1) * RECORD);
  for (let i = 0; i < n; i++) {
    const from = firstPiece[i];
    writeRecords(records, from, pieceLength, inverse, from, firstPiece[i + 1] - from, i);
  }
  records[count * RECORD] = Infinity;
  const sumState = new Float64Array(2 * n);
  const length = sumStarts(records, pieceLength, firstPiece, n, 0, sumState);
  return {
    table: {
      length,
      firstPiece,
      pieceLength,
      records,
      grid: buildGrid(count, length),
      inverseTolerance: pieces.inverseTolerance,
      toleranceRange: pieces.toleranceRange,
    },
    firstPart: pieces.firstPart,
    partValue: pieces.partValue,
    sumState,
  };
}

/**
 * Writes all but the start of `count` records from piece `at` on, for segment `segment`, from
 * the lengths and inverses of pieces `from` … (their own arrays: a table's or a PieceBuffer's).
 */
export function writeRecords(
  records: Float64Array,
  at: number,
  length: Float64Array,
  inverse: Float64Array,
  from: number,
  count: number,
  segment: number,
): void {
  for (let j = 0; j < count; j++) {
    const o = (at + j) * RECORD;
    const x = length[from + j];
    records[o + 1] = x > 0 ? 1 / x : 0;
    records[o + 2] = segment * SEGMENT_STRIDE;
    records.set(inverse.subarray((from + j) * INVERSE_STRIDE, (from + j + 1) * INVERSE_STRIDE), o + 3);
  }
}

// The starts of the last table summed, contiguous, for buildGrid: scanning them strided in the
// records costs more than the sum itself at 10^5 pieces. The core runs one build at a time.
let starts = new Float64Array(1024);
/** Whose starts `starts` holds, when its owner claimed them (a drag rebuilds from the last one). */
let startsOwner: object | null = null;

/** Records that `starts` now holds the starts of `owner`'s table (just summed). */
export function claimStarts(owner: object): void {
  startsOwner = owner;
}

/**
 * The records' starts from segment `from` on, as compensated (Neumaier) prefix sums of the piece
 * lengths in order, resuming from sumState[2·from…] and recording the state at each segment's
 * first piece there. Leaves every start in `starts` (those before `from` copied from records).
 * With records null it only records the states (for a table built elsewhere). `owner`: the
 * table these records were patched from, whose starts before `from` may still be in `starts`.
 * @returns L
 */
export function sumStarts(
  records: Float64Array | null,
  pieceLength: Float64Array,
  firstPiece: Int32Array,
  n: number,
  from: number,
  sumState: Float64Array,
  owner: object | null = null,
): number {
  const count = firstPiece[n];
  if (starts.length < count) {
    const bigger = new Float64Array(Math.max(count, 2 * starts.length));
    bigger.set(starts);
    starts = bigger;
  }
  const first = firstPiece[from];
  // The pieces before `from` are the owner's, unchanged: their starts may be there already.
  const known = owner !== null && owner === startsOwner;
  startsOwner = null;
  if (records !== null && !known) for (let k = 0; k < first; k++) starts[k] = records[k * RECORD];
  // Neumaier's compensated sum keeps L accurate over 10^5 pieces.
  let sum = sumState[2 * from];
  let carry = sumState[2 * from + 1];
  for (let i = from; i < n; i++) {
    sumState[2 * i] = sum;
    sumState[2 * i + 1] = carry;
    for (let k = firstPiece[i]; k < firstPiece[i + 1]; k++) {
      const start = sum + carry;
      if (records !== null) records[k * RECORD] = start;
      starts[k] = start;
      const x = pieceLength[k];
      const t = sum + x;
      carry += Math.abs(sum) >= Math.abs(x) ? sum - t + x : x - t + sum;
      sum = t;
    }
  }
  return sum + carry;
}

/**
 * The look-up grid over the starts sumStarts left, for `count` pieces and a lap of `length`:
 * into `grid` (max(1, count) cells) when given, else a new array.
 */
export function buildGrid(
  count: number,
  length: number,
  grid: Int32Array = new Int32Array(Math.max(1, count)),
): Int32Array {
  const cells = grid.length;
  const scale = length > 0 ? cells / length : 0;
  const s0 = starts;
  const last = count - 1;
  for (let c = 0, k = 0; c < cells; c++) {
    const s = c / scale;
    while (k < last && s0[k + 1] <= s) k++;
    grid[c] = k * RECORD;
  }
  return grid;
}

/** The grid's cells per unit of length; 0 for a lap of length 0. */
export function gridScale(table: ArcLengthTable): number {
  return table.length > 0 ? table.grid.length / table.length : 0;
}

/**
 * s taken modulo L (L > 0, finite): wrapModulo's result, without its division for s already
 * inside (0, L), the usual case. The same bits: there s ≤ L − ulp(L), so s / L rounds to at most
 * 1 − 2⁻⁵³, wrapModulo's floor is 0 and it returns s − 0·L = s.
 */
function wrapLength(s: number, L: number): number {
  return s > 0 && s < L ? s : wrapModulo(s, L);
}

/**
 * RECORD as a constant of this module alone: the optimising compiler folds it into the look-ups,
 * where it reads the exported binding through its module cell (with a check that it is set) at
 * every use.
 */
const STEP = RECORD;

/** Record offset of the piece holding s ∈ [0, L), for L > 0. */
function find(table: ArcLengthTable, s: number): number {
  const { grid, records } = table;
  const cells = grid.length;
  // gridScale(table), whose test for L = 0 the callers have made already. The cell is below
  // cells + 1 < 2³¹, so | 0 keeps it whole (an integer from here on, not a double to convert).
  let c = Math.floor(s * (cells / table.length)) | 0;
  if (c >= cells) c = cells - 1;
  else if (c < 0) c = 0;
  let o = grid[c];
  while (records[o + STEP] <= s) o += STEP;
  return o;
}

/**
 * w at s on the piece whose record is at o, clamped to [0, 1]: the septic by Horner's rule
 * written out, in horner()'s order (q7 first), so that the same w comes out to the bit.
 */
function inverseAt(records: Float64Array, o: number, s: number): number {
  const x = (s - records[o]) * records[o + 1];
  let w = records[o + 10];
  w = w * x + records[o + 9];
  w = w * x + records[o + 8];
  w = w * x + records[o + 7];
  w = w * x + records[o + 6];
  w = w * x + records[o + 5];
  w = w * x + records[o + 4];
  w = w * x + records[o + 3];
  return w < 0 ? 0 : w > 1 ? 1 : w;
}

/**
 * The offset of the piece's segment in coef (segment · SEGMENT_STRIDE, stored as a double), as a
 * small integer: quintic() and the callers' scratch, shared with the samplers by time, then only
 * ever see integers there, not a double to convert on every call.
 */
export function coefOffsetOf(records: Float64Array, o: number): number {
  return records[o + 2] | 0;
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
  const scale = arcScale(coef, segment);
  integrand.load(coef, segment, scale);
  return records[o] + integrateAdaptively(integrand, a, w, 0) / scale;
}

/** Writes the (segment, w) at arc length s, any real taken modulo L; (0, 0) when L = 0. */
export function locate(table: ArcLengthTable, s: number, out: SegmentTime): void {
  const L = table.length;
  if (L === 0) {
    out.segment = 0;
    out.w = 0;
    return;
  }
  const r = wrapLength(s, L);
  const { records } = table;
  const o = find(table, r);
  out.segment = coefOffsetOf(records, o) / SEGMENT_STRIDE;
  out.w = inverseAt(records, o, r);
}

/**
 * The point at arc length s (any real, taken modulo L; the start when L = 0) of the contour
 * whose coefficients are coef, as a new { x, y }: locate and both quintics in one, with no
 * scratch written and read back and nothing else allocated. The same arithmetic as locate and
 * quintic, so the same point to the bit.
 */
export function pointAtArcLength(table: ArcLengthTable, coef: Float64Array, s: number): { x: number; y: number } {
  const L = table.length;
  if (L === 0) return { x: quintic(coef, 0, 0), y: quintic(coef, 6, 0) };
  const r = wrapLength(s, L);
  const { records } = table;
  const o = find(table, r);
  const w = inverseAt(records, o, r);
  const so = coefOffsetOf(records, o);
  return { x: quintic(coef, so, w), y: quintic(coef, so + 6, w) };
}
