// All of a contour's state as one plain object of typed arrays and numbers. Plain, so that it
// survives structuredClone and postMessage (its buffers can be transferred, not copied) and so
// that every sampler is a free function over it; the Contour object is only a facade.
//
// A contour object carries its data under a registered symbol, not a private field: then a
// contour from another realm or another copy of this library is recognised by its shape. The
// symbol's name carries the layout's version, so a copy with another layout is refused, not
// misread.

import { buildArcLengthTable, claimStarts, type ArcLengthTable } from "../arcLength/table.ts";
import { segmentBoxes, unionOfBoxes, type Box } from "../spline/bounds.ts";
import { show } from "../params/show.ts";
import {
  buildSegments,
  SEGMENT_STRIDE,
  VIA_STRIDE,
  viaPointAt,
  type Segments,
  type ViaPoint,
} from "../spline/segments.ts";

/**
 * All of a contour's state as plain data: typed arrays, numbers and a box. What contourTransfer
 * gives and contourFromData takes; read it through those (its layout belongs to the core).
 */
export interface ContourData extends Segments {
  /** n: via points, and segments. */
  readonly count: number;
  /** T: time from one via point to the next. */
  readonly stepSize: number;
  /** 6 numbers a via point: x, y, vx, vy, ax, ay (6n). */
  readonly viaPoints: Float64Array;
  /** The normalised polynomials, 12 numbers a segment: X0…X5, Y0…Y5 in w = u/T (12n). */
  readonly coef: Float64Array;
  /** The exact bounding box of the curve. */
  readonly bounds: Box;
  /** The arc-length map, one contiguous run of pieces a segment. */
  readonly arcLength: ArcLengthTable;
}

export const CONTOUR_DATA: unique symbol = Symbol.for("quintic-loops/contour-data/v1");

/**
 * What rebuilding a few segments needs beyond the data (rebuild.ts): each segment's first-pass
 * values, box and place in the compensated sum. Kept beside the data, not in it, so that the
 * layout that crosses threads stays as it is; a contour that arrived without it gets it anew.
 */
export interface RebuildCache {
  /** First-pass parts of segment i are firstPart[i] … firstPart[i + 1] − 1. */
  readonly firstPart: Int32Array;
  readonly partValue: Float64Array;
  /** minX, minY, maxX, maxY of each segment. */
  readonly boxes: Float64Array;
  /** The compensated sum's (sum, carry) at each segment's first piece. */
  readonly sumState: Float64Array;
}

const rebuildCaches = new WeakMap<ContourData, RebuildCache>();

export function rebuildCacheOf(data: ContourData): RebuildCache | undefined {
  return rebuildCaches.get(data);
}

export function keepRebuildCache(data: ContourData, cache: RebuildCache): ContourData {
  rebuildCaches.set(data, cache);
  return data;
}

/** Computes everything about the contour through the packed via points (already checked). */
export function buildContourData(viaPoints: Float64Array, stepSize: number): ContourData {
  const segments = buildSegments(viaPoints, stepSize);
  const boxes = segmentBoxes(segments, new Float64Array(4 * segments.count));
  const { table, firstPart, partValue, sumState } = buildArcLengthTable(segments);
  const data = freezeData({
    count: segments.count,
    stepSize,
    viaPoints,
    coef: segments.coef,
    bounds: unionOfBoxes(boxes),
    arcLength: table,
  });
  claimStarts(data);
  return keepRebuildCache(data, { firstPart, partValue, boxes, sumState });
}

/** Freezes the object and its records (typed arrays cannot be frozen; they are left as they are). */
export function freezeData(data: ContourData): ContourData {
  Object.freeze(data.bounds);
  Object.freeze(data.arcLength);
  return Object.freeze(data);
}

export function packViaPoints(viaPoints: readonly ViaPoint[]): Float64Array {
  const packed = new Float64Array(viaPoints.length * VIA_STRIDE);
  viaPoints.forEach((p, i) => {
    const o = i * VIA_STRIDE;
    packed[o] = p.x;
    packed[o + 1] = p.y;
    packed[o + 2] = p.vx;
    packed[o + 3] = p.vy;
    packed[o + 4] = p.ax;
    packed[o + 5] = p.ay;
  });
  return packed;
}

/** The via points as frozen objects, as Contour.viaPoints shows them. */
export function unpackViaPoints(v: Float64Array): readonly ViaPoint[] {
  const points: ViaPoint[] = [];
  for (let o = 0; o < v.length; o += VIA_STRIDE) {
    points.push(Object.freeze(viaPointAt(v, o)));
  }
  return Object.freeze(points);
}

// By their tags, which hold across realms (instanceof does not).
export const isFloat64Array = (value: unknown): value is Float64Array =>
  Object.prototype.toString.call(value) === "[object Float64Array]";
export const isInt32Array = (value: unknown): value is Int32Array =>
  Object.prototype.toString.call(value) === "[object Int32Array]";

/**
 * For functions that take a contour: its data, if it has a contour's shape. O(1): a sampler
 * calls it on every batch. contourFromData checks data in full.
 */
export function checkContour(contour: unknown): ContourData {
  const data =
    contour !== null && typeof contour === "object"
      ? (contour as { [CONTOUR_DATA]?: unknown })[CONTOUR_DATA]
      : undefined;
  const d = data as Partial<ContourData> | undefined;
  if (
    d === undefined ||
    d === null ||
    typeof d !== "object" ||
    typeof d.count !== "number" ||
    !isFloat64Array(d.coef) ||
    !isFloat64Array(d.viaPoints) ||
    d.arcLength === null ||
    typeof d.arcLength !== "object" ||
    !isFloat64Array(d.arcLength.records)
  ) {
    throw new TypeError(`contour must be a contour from buildContour or generate, got ${show(contour)}`);
  }
  if (d.count > 0 && d.coef.length === 0) {
    throw new TypeError(
      "contour's arrays were transferred to another thread (contourTransfer): rehydrate them there with contourFromData; or they went to the contour that replaced it (replaceViaPoints or withViaPoints with reuse): use that one",
    );
  }
  if (d.coef.length !== d.count * SEGMENT_STRIDE) {
    throw new TypeError(`contour must be a contour from buildContour or generate, got ${show(contour)}`);
  }
  return d as ContourData;
}

/** Every buffer behind the data, once each: the list to transfer with it. */
export function contourBuffers(data: ContourData): ArrayBuffer[] {
  const { viaPoints, coef, arcLength: t } = data;
  const buffers = new Set<ArrayBuffer>();
  for (const array of [viaPoints, coef, t.firstPiece, t.pieceLength, t.records, t.grid, t.toleranceRange]) {
    // A SharedArrayBuffer is shared, not transferred (and a transfer list refuses it).
    if (Object.prototype.toString.call(array.buffer) === "[object ArrayBuffer]")
      buffers.add(array.buffer as ArrayBuffer);
  }
  return [...buffers];
}
