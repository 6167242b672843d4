// Rebuilding a contour after some of its via points moved, bit for bit what a full build gives.
// Via point j is an end of segments j − 1 and j only, so only their coefficients, first pass,
// pieces and boxes are computed again. Two things are of the whole lap and are redone for it,
// cheaply: the inverse's tolerance (a plain sum of every segment's first-pass parts, in order,
// kept per part in the rebuild cache), and the compensated prefix sums, L and the grid (every
// later piece's start moves). A segment whose toleranceRange does not hold the new tolerance
// would be cut differently by a full build, so it is cut again too.
//
// What is left costs O(pieces) either way, and at 10^4 segments (2·10^5 pieces, a 19 MB record
// table) copying the table is most of it. So a rebuild may instead take the old data's buffers
// over (`reuse`): they are transferred, as to a worker, so the old contour is spent (every use
// of it says so) rather than silently changed, and the table is patched where it lies.

import { buildGrid, claimStarts, RECORD, sumStarts, writeRecords } from "../arcLength/table.ts";
import { firstPass, inverseToleranceOf, PieceBuffer, refineSegment, type FirstPass } from "../arcLength/pieces.ts";
import { segmentBoxes, unionOfBoxes } from "../spline/bounds.ts";
import {
  freezeData,
  keepRebuildCache,
  rebuildCacheOf,
  type ContourData,
  type RebuildCache,
} from "../contour/contourData.ts";
import { VIA_STRIDE, writeSegment, type Segments } from "../spline/segments.ts";
import { SpeedIntegrand } from "../arcLength/speed.ts";

/** The cache of `data`, or, for data that arrived from another thread without one, made now. */
function cacheOf(data: ContourData): RebuildCache {
  const kept = rebuildCacheOf(data);
  if (kept !== undefined) return kept;
  const n = data.count;
  const f = new SpeedIntegrand();
  const firstPart = new Int32Array(n + 1);
  const values: number[] = [];
  for (let i = 0; i < n; i++) {
    for (const v of firstPass(data, i, f).lengths) values.push(v);
    firstPart[i + 1] = values.length;
  }
  const sumState = new Float64Array(2 * n);
  sumStarts(null, data.arcLength.pieceLength, data.arcLength.firstPiece, n, 0, sumState);
  const cache = {
    firstPart,
    partValue: Float64Array.from(values),
    boxes: segmentBoxes(data, new Float64Array(4 * n)),
    sumState,
  };
  keepRebuildCache(data, cache);
  return cache;
}

/** Stretches of segments between the special ones (sorted, distinct), and the special ones, in order. */
function inRuns(
  n: number,
  special: readonly number[],
  run: (from: number, to: number) => void,
  one: (i: number) => void,
): void {
  let from = 0;
  for (const i of special) {
    if (i > from) run(from, i);
    one(i);
    from = i + 1;
  }
  if (from < n) run(from, n);
}

/** The first-pass parts with the touched segments' replaced, in the cache's layout. */
function spliceParts(cache: RebuildCache, n: number, touched: readonly number[], passes: Map<number, FirstPass>) {
  const old = cache.firstPart;
  const firstPart = new Int32Array(n + 1);
  inRuns(
    n,
    touched,
    (from, to) => {
      for (let i = from; i < to; i++) firstPart[i + 1] = firstPart[i] + (old[i + 1] - old[i]);
    },
    (i) => (firstPart[i + 1] = firstPart[i] + passes.get(i)!.lengths.length),
  );
  const partValue = new Float64Array(firstPart[n]);
  inRuns(
    n,
    touched,
    (from, to) => partValue.set(cache.partValue.subarray(old[from], old[to]), firstPart[from]),
    (i) => partValue.set(passes.get(i)!.lengths, firstPart[i]),
  );
  return { firstPart, partValue };
}

/** The arrays a rebuild writes: the old ones (reuse) or copies. */
interface Own {
  coef: Float64Array;
  toleranceRange: Float64Array;
  boxes: Float64Array;
  sumState: Float64Array;
  /** The old table's arrays, over their whole buffers when reused (room to grow into). */
  pieceLength: Float64Array;
  records: Float64Array;
  grid: Int32Array | null;
  inPlace: boolean;
}

type Typed = Float64Array | Int32Array;

/**
 * Takes the buffers of data and its cache over, as a transfer to a worker would: data's arrays
 * are left empty, so the old contour refuses every use. Null when a buffer cannot move (shared).
 */
function takeOver(data: ContourData, cache: RebuildCache): Own | null {
  const t = data.arcLength;
  const arrays: Typed[] = [
    data.viaPoints,
    data.coef,
    t.firstPiece,
    t.pieceLength,
    t.records,
    t.grid,
    t.toleranceRange,
    cache.boxes,
    cache.sumState,
  ];
  const buffers = [...new Set(arrays.map((a) => a.buffer))];
  if (buffers.length !== arrays.length || buffers.some((b) => !(b instanceof ArrayBuffer))) return null;
  // Where each view lies, read before the transfer empties them.
  const at = arrays.map((a) => [a.byteOffset, a.length] as const);
  const moved = structuredClone(buffers, { transfer: buffers as ArrayBuffer[] }) as ArrayBuffer[];
  const exact = (k: number) => new Float64Array(moved[k], at[k][0], at[k][1]);
  return {
    coef: exact(1),
    toleranceRange: exact(6),
    boxes: exact(7),
    sumState: exact(8),
    // The table's arrays over their whole buffers: room that an earlier growth left.
    pieceLength: new Float64Array(moved[3], at[3][0]),
    records: new Float64Array(moved[4], at[4][0]),
    grid: new Int32Array(moved[5], at[5][0]),
    inPlace: true,
  };
}

function copies(data: ContourData, cache: RebuildCache): Own {
  return {
    coef: data.coef.slice(),
    toleranceRange: data.arcLength.toleranceRange.slice(),
    boxes: cache.boxes.slice(),
    sumState: cache.sumState.slice(),
    pieceLength: data.arcLength.pieceLength,
    records: data.arcLength.records,
    grid: null,
    inPlace: false,
  };
}

/** Room for `length` pieces after `length` grew past `room`: a little more, so a drag grows in place. */
const grown = (length: number) => length + (length >> 4) + 64;

/**
 * Moves each stretch of untouched pieces from its old first piece to its new one, within one
 * array (`stride` numbers a piece). Leftward moves first, in order, then rightward ones from the
 * last: no move then overwrites a stretch that has yet to move.
 */
function shiftRuns(array: Float64Array, stride: number, runs: readonly (readonly [number, number, number])[]): void {
  for (const [from, to, length] of runs) {
    if (to < from) array.copyWithin(to * stride, from * stride, (from + length) * stride);
  }
  for (let q = runs.length - 1; q >= 0; q--) {
    const [from, to, length] = runs[q];
    if (to > from) array.copyWithin(to * stride, from * stride, (from + length) * stride);
  }
}

/**
 * The data of the contour through `via` (packed and checked, as many points as data's), where
 * only the via points at `moved` differ from data's: equal, bit for bit, to buildContourData(via,
 * data.stepSize), at the cost of the touched segments plus a few passes over the table. With
 * `reuse`, data's buffers become the result's and data is spent.
 */
export function rebuildContourData(
  data: ContourData,
  via: Float64Array,
  moved: readonly number[],
  reuse = false,
): ContourData {
  const n = data.count;
  const T = data.stepSize;
  const touched = [...new Set(moved.flatMap((j) => [(j + n - 1) % n, j]))].sort((a, b) => a - b);
  if (touched.length === 0) return data;
  const cache = cacheOf(data);
  const oldFirst = data.arcLength.firstPiece.slice();
  const oldCount = oldFirst[n];
  const own = (reuse && takeOver(data, cache)) || copies(data, cache);

  const coef = own.coef;
  for (const i of touched) writeSegment(via, T, i, coef);
  const segments: Segments = { count: n, stepSize: T, coef };
  const f = new SpeedIntegrand();
  const passes = new Map<number, FirstPass>();
  for (const i of touched) passes.set(i, firstPass(segments, i, f));
  const { firstPart, partValue } = spliceParts(cache, n, touched, passes);
  const tolerance = inverseToleranceOf(partValue);

  // Cut again: the touched segments, and any other whose decisions the new tolerance would flip.
  const range = own.toleranceRange;
  const redo: number[] = [];
  for (let i = 0, t = 0; i < n; i++) {
    if (touched[t] === i) {
      redo.push(i);
      t++;
    } else if (!(range[2 * i] <= tolerance && tolerance < range[2 * i + 1])) {
      redo.push(i);
      passes.set(i, firstPass(segments, i, f));
    }
  }
  const buffer = new PieceBuffer();
  /** Where each redone segment's pieces are in the buffer: from, count. */
  const cut = new Map<number, readonly [number, number]>();
  for (const i of redo) {
    const from = buffer.count;
    refineSegment(segments, i, passes.get(i)!, tolerance, f, buffer, range);
    cut.set(i, [from, buffer.count - from]);
  }

  const firstPiece = new Int32Array(n + 1);
  const runs: [number, number, number][] = [];
  inRuns(
    n,
    redo,
    (from, to) => {
      for (let i = from; i < to; i++) firstPiece[i + 1] = firstPiece[i] + (oldFirst[i + 1] - oldFirst[i]);
      runs.push([oldFirst[from], firstPiece[from], oldFirst[to] - oldFirst[from]]);
    },
    (i) => (firstPiece[i + 1] = firstPiece[i] + cut.get(i)![1]),
  );
  const count = firstPiece[n];
  let pieceLength: Float64Array;
  let records: Float64Array;
  if (
    own.inPlace &&
    own.records.length >= (Math.max(count, oldCount) + 1) * RECORD &&
    own.pieceLength.length >= count
  ) {
    pieceLength = own.pieceLength;
    records = own.records;
    shiftRuns(pieceLength, 1, runs);
    shiftRuns(records, RECORD, runs);
  } else {
    const room = own.inPlace ? grown(count) : count;
    pieceLength = new Float64Array(room);
    records = new Float64Array((room + 1) * RECORD);
    for (const [from, to, length] of runs) {
      pieceLength.set(own.pieceLength.subarray(from, from + length), to);
      records.set(own.records.subarray(from * RECORD, (from + length) * RECORD), to * RECORD);
    }
  }
  for (const [i, [from, pieces]] of cut) {
    pieceLength.set(buffer.length.subarray(from, from + pieces), firstPiece[i]);
    writeRecords(records, firstPiece[i], buffer.length, buffer.inverse, from, pieces, i);
  }
  pieceLength = pieceLength.subarray(0, count);
  records = records.subarray(0, (count + 1) * RECORD);
  // The sentinel as a full build leaves it: start ∞, the rest 0 (a reused table had a piece there).
  records.fill(0, count * RECORD, (count + 1) * RECORD);
  records[count * RECORD] = Infinity;
  // Starts before the first segment cut again are as they were (same pieces, same sums).
  const sumState = own.sumState;
  const length = sumStarts(records, pieceLength, firstPiece, n, redo[0], sumState, data);
  const cells = Math.max(1, count);
  const grid =
    own.grid === null
      ? undefined
      : (own.grid.length >= cells ? own.grid : new Int32Array(grown(cells))).subarray(0, cells);

  const boxes = own.boxes;
  for (const i of touched) segmentBoxes(segments, boxes, i, i + 1);
  const next = freezeData({
    count: n,
    stepSize: T,
    viaPoints: via,
    coef,
    bounds: unionOfBoxes(boxes),
    arcLength: {
      length,
      firstPiece,
      pieceLength,
      records,
      grid: buildGrid(count, length, grid),
      inverseTolerance: tolerance,
      toleranceRange: range,
    },
  });
  claimStarts(next);
  return keepRebuildCache(next, { firstPart, partValue, boxes, sumState });
}

/** Indices of the via points whose six numbers differ (as bits: −0 is not 0) between a and b. */
export function movedViaPoints(a: Float64Array, b: Float64Array, candidates?: Iterable<number>): number[] {
  const moved: number[] = [];
  const differs = (i: number) => {
    for (let k = i * VIA_STRIDE; k < (i + 1) * VIA_STRIDE; k++) if (!Object.is(a[k], b[k])) return true;
    return false;
  };
  if (candidates !== undefined) {
    for (const i of [...new Set(candidates)].sort((x, y) => x - y)) if (differs(i)) moved.push(i);
    return moved;
  }
  for (let i = 0; i < a.length / VIA_STRIDE; i++) if (differs(i)) moved.push(i);
  return moved;
}
