// Checking contour data that arrived from elsewhere (a worker, a cache) before trusting it: its
// shape, every array's kind and length, every number finite, every index in range. One pass
// over the arrays, nothing recomputed: rehydrating stays far cheaper than building.

import { RECORD } from "../arcLength/table.ts";
import { checkStepSize } from "./contour.ts";
import { freezeData, isFloat64Array, isInt32Array, type ContourData } from "./contourData.ts";
import { LIMITS } from "../params/params.ts";
import { show } from "../params/show.ts";
import { SEGMENT_STRIDE, VIA_STRIDE } from "../spline/segments.ts";

function describe(value: unknown): string {
  if (ArrayBuffer.isView(value)) {
    const tag = Object.prototype.toString.call(value).slice(8, -1);
    return `a ${tag} of ${(value as unknown as ArrayLike<number>).length}`;
  }
  return show(value);
}

function checkObject(name: string, value: unknown, what: string): Record<string, unknown> {
  if (value === null || typeof value !== "object" || Array.isArray(value)) {
    throw new TypeError(`${name} must be ${what}, got ${show(value)}`);
  }
  return value as Record<string, unknown>;
}

function checkArray<A extends Float64Array | Int32Array>(
  name: string,
  value: unknown,
  kind: "Float64Array" | "Int32Array",
  length: number,
): A {
  const expected = `a ${kind} of ${length} numbers`;
  if (!(kind === "Float64Array" ? isFloat64Array(value) : isInt32Array(value))) {
    throw new TypeError(`${name} must be ${expected}, got ${describe(value)}`);
  }
  const array = value as A;
  if (array.length !== length) {
    const why = array.length === 0 ? " (its buffer was transferred or is empty)" : "";
    throw new RangeError(`${name} must be ${expected}, got ${array.length}${why}`);
  }
  return array;
}

function checkNumber(name: string, value: unknown, min: number, range = `a finite number of at least ${min}`): number {
  if (typeof value !== "number") throw new TypeError(`${name} must be ${range}, got ${show(value)}`);
  if (!(value >= min && value <= Number.MAX_VALUE)) throw new RangeError(`${name} must be ${range}, got ${value}`);
  return value;
}

/** Each of a[from…to − 1] a number of magnitude at most limit (finite, by default). */
function checkEntries(name: string, a: Float64Array, from: number, to: number, limit = Number.MAX_VALUE): void {
  for (let k = from; k < to; k++) {
    if (!(Math.abs(a[k]) <= limit)) {
      const range = limit === Number.MAX_VALUE ? "a finite number" : `a number from ${-limit} to ${limit}`;
      throw new RangeError(`${name}[${k}] must be ${range}, got ${a[k]}`);
    }
  }
}

/**
 * The data, frozen, if it is a contour's complete data as contourTransfer gives it; otherwise a
 * TypeError (wrong kind) or RangeError (wrong size or value) naming the field, e.g.
 * "data.arcLength.records must be a Float64Array of 1100 numbers, got 0".
 */
export function checkContourData(value: unknown, name = "data"): ContourData {
  const d = checkObject(name, value, "contour data from contourTransfer");
  const count = d.count;
  const countRange = `a whole number from 1 to ${LIMITS.maxViaPoints}`;
  if (typeof count !== "number") throw new TypeError(`${name}.count must be ${countRange}, got ${show(count)}`);
  if (!Number.isInteger(count) || count < 1 || count > LIMITS.maxViaPoints) {
    throw new RangeError(`${name}.count must be ${countRange}, got ${count}`);
  }
  const stepSize = checkStepSize(d.stepSize, `${name}.stepSize`);
  const viaPoints = checkArray<Float64Array>(`${name}.viaPoints`, d.viaPoints, "Float64Array", VIA_STRIDE * count);
  checkEntries(`${name}.viaPoints`, viaPoints, 0, viaPoints.length, LIMITS.maxViaMagnitude);
  const coef = checkArray<Float64Array>(`${name}.coef`, d.coef, "Float64Array", SEGMENT_STRIDE * count);
  checkEntries(`${name}.coef`, coef, 0, coef.length);

  const b = checkObject(`${name}.bounds`, d.bounds, "a box { minX, minY, maxX, maxY }");
  const minX = checkNumber(`${name}.bounds.minX`, b.minX, -Number.MAX_VALUE, "a finite number");
  const minY = checkNumber(`${name}.bounds.minY`, b.minY, -Number.MAX_VALUE, "a finite number");
  const maxX = checkNumber(`${name}.bounds.maxX`, b.maxX, minX, `a finite number of at least minX = ${minX}`);
  const maxY = checkNumber(`${name}.bounds.maxY`, b.maxY, minY, `a finite number of at least minY = ${minY}`);

  const at = `${name}.arcLength`;
  const t = checkObject(at, d.arcLength, "an arc-length table");
  const length = checkNumber(`${at}.length`, t.length, 0);
  const firstPiece = checkArray<Int32Array>(`${at}.firstPiece`, t.firstPiece, "Int32Array", count + 1);
  // Every segment has one piece at least, in order: the look-ups index by these.
  if (firstPiece[0] !== 0) throw new RangeError(`${at}.firstPiece[0] must be 0, got ${firstPiece[0]}`);
  for (let i = 1; i <= count; i++) {
    if (!(firstPiece[i] > firstPiece[i - 1])) {
      throw new RangeError(
        `${at}.firstPiece[${i}] must exceed firstPiece[${i - 1}] = ${firstPiece[i - 1]}, got ${firstPiece[i]}`,
      );
    }
  }
  const pieces = firstPiece[count];
  const pieceLength = checkArray<Float64Array>(`${at}.pieceLength`, t.pieceLength, "Float64Array", pieces);
  checkEntries(`${at}.pieceLength`, pieceLength, 0, pieces);
  const records = checkArray<Float64Array>(`${at}.records`, t.records, "Float64Array", (pieces + 1) * RECORD);
  checkEntries(`${at}.records`, records, 0, pieces * RECORD);
  if (records[pieces * RECORD] !== Infinity) {
    throw new RangeError(
      `${at}.records[${pieces * RECORD}] must be Infinity (the sentinel), got ${records[pieces * RECORD]}`,
    );
  }
  for (let i = 0; i < count; i++) {
    for (let k = firstPiece[i]; k < firstPiece[i + 1]; k++) {
      const o = k * RECORD + 2;
      if (records[o] !== i * SEGMENT_STRIDE) {
        throw new RangeError(
          `${at}.records[${o}] must be ${i * SEGMENT_STRIDE} (segment ${i}'s offset), got ${records[o]}`,
        );
      }
    }
  }
  const grid = checkArray<Int32Array>(`${at}.grid`, t.grid, "Int32Array", Math.max(1, pieces));
  for (let c = 0; c < grid.length; c++) {
    if (!(grid[c] >= 0 && grid[c] < pieces * RECORD && grid[c] % RECORD === 0)) {
      throw new RangeError(
        `${at}.grid[${c}] must be a record offset (a multiple of ${RECORD} below ${pieces * RECORD}), got ${grid[c]}`,
      );
    }
  }
  const inverseTolerance = checkNumber(`${at}.inverseTolerance`, t.inverseTolerance, 0);
  const toleranceRange = checkArray<Float64Array>(`${at}.toleranceRange`, t.toleranceRange, "Float64Array", 2 * count);
  for (let i = 0; i < count; i++) {
    const lo = toleranceRange[2 * i];
    const hi = toleranceRange[2 * i + 1];
    if (!(lo >= 0 && lo <= inverseTolerance && inverseTolerance < hi)) {
      throw new RangeError(
        `${at}.toleranceRange[${2 * i}…${2 * i + 1}] must hold ${name}.arcLength.inverseTolerance = ${inverseTolerance} in [lo, hi), got [${lo}, ${hi})`,
      );
    }
  }
  return freezeData({
    count,
    stepSize,
    viaPoints,
    coef,
    bounds: { minX, minY, maxX, maxY },
    arcLength: { length, firstPiece, pieceLength, records, grid, inverseTolerance, toleranceRange },
  });
}
