// Batches of look-ups by arc length: (x, y) at s = u·L for many u at once. A large batch on a
// large table is visited bucket by bucket of the look-up grid, so that each bucket's records and
// coefficients stay in cache; the arithmetic is table.ts's single look-up, to the bit.

import { quintic } from "../spline/segments.ts";
import { coefOffsetOf, gridScale, RECORD, type ArcLengthTable } from "./table.ts";

/**
 * A table larger than this many numbers (2 MB) is past the caches: random look-ups would miss
 * on every record (and in the page tables), so a large batch is visited in order of s instead.
 */
const CACHED_RECORDS = 1 << 18;
/** Grid cells a bucket: a bucket's records (about 90 kB) and their segments' coefficients stay in cache. */
const BUCKET_SHIFT = 10;
/** A batch of fewer than one sample for this many pieces, or than MIN_BATCH, is looked up directly. */
const BUCKET_DENSITY = 16;
const MIN_BATCH = 4096;

// Scratch for the sorted visit (12 bytes a sample of the largest batch yet): the core runs one
// call at a time, and none re-enters.
let order = new Int32Array(0);
let sortedS = new Float64Array(0);

/** (x, y) pairs into out at s = u·L for each u in fractions (u ∈ [0, 1)), for L > 0. */
export function pointsAtLengthFractions(
  table: ArcLengthTable,
  coef: Float64Array,
  fractions: Float64Array,
  out: Float64Array,
): void {
  if (visitsInOrderOfLength(table, fractions.length)) pointsInOrderOfLength(table, coef, fractions, out);
  else pointsAtLengthFractionsDirect(table, coef, fractions, out);
}

/** Whether pointsAtLengthFractions sorts a batch of `count` samples on this table by s first. */
export function visitsInOrderOfLength(table: ArcLengthTable, count: number): boolean {
  return table.records.length > CACHED_RECORDS && count >= MIN_BATCH && count * BUCKET_DENSITY >= table.grid.length;
}

/**
 * pointsAtLengthFractions by buckets of s: the samples counted and sorted into buckets of the
 * grid (a counting sort, stable), then evaluated bucket by bucket, so that the records a bucket
 * reads are fetched once for all its samples. Each sample's arithmetic is the direct loop's,
 * so the points are the same to the bit.
 */
function pointsInOrderOfLength(
  table: ArcLengthTable,
  coef: Float64Array,
  fractions: Float64Array,
  out: Float64Array,
): void {
  const { records, grid, length } = table;
  const N = fractions.length;
  const cells = grid.length;
  const scale = gridScale(table);
  const buckets = (cells >> BUCKET_SHIFT) + 1;
  const start = new Int32Array(buckets + 1);
  for (let j = 0; j < N; j++) {
    let c = Math.floor(fractions[j] * length * scale);
    if (c >= cells) c = cells - 1;
    start[(c >> BUCKET_SHIFT) + 1]++;
  }
  for (let b = 0; b < buckets; b++) start[b + 1] += start[b];
  if (order.length < N) {
    order = new Int32Array(N);
    sortedS = new Float64Array(N);
  }
  const rank = order;
  const at = sortedS;
  for (let j = 0; j < N; j++) {
    const s = fractions[j] * length;
    let c = Math.floor(s * scale);
    if (c >= cells) c = cells - 1;
    const q = start[c >> BUCKET_SHIFT]++;
    rank[q] = j;
    at[q] = s;
  }
  for (let q = 0; q < N; q++) {
    const s = at[q];
    const j = rank[q];
    let c = Math.floor(s * scale);
    if (c >= cells) c = cells - 1;
    let o = grid[c];
    while (records[o + RECORD] <= s) o += RECORD;
    const x = (s - records[o]) * records[o + 1];
    let w = records[o + 10];
    for (let k = o + 9; k >= o + 3; k--) w = w * x + records[k];
    w = w < 0 ? 0 : w > 1 ? 1 : w;
    const so = coefOffsetOf(records, o);
    out[2 * j] = quintic(coef, so, w);
    out[2 * j + 1] = quintic(coef, so + 6, w);
  }
}

/** pointsAtLengthFractions in the batch's order: the hot loop, with find() and both quintics written out. */
export function pointsAtLengthFractionsDirect(
  table: ArcLengthTable,
  coef: Float64Array,
  fractions: Float64Array,
  out: Float64Array,
): void {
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
    const so = coefOffsetOf(records, o);
    out[2 * j] = quintic(coef, so, w);
    out[2 * j + 1] = quintic(coef, so + 6, w);
  }
}
