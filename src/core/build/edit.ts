// Editing a contour's via points by hand: the public face of rebuild.ts. A drag replaces one
// via point many times a second, so these rebuild only the segments it touches, and give what a
// full build gives, to the bit.

import { contourOf, type Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { generate, generatedOf, type Generated } from "./generate.ts";
import { checkHandViaPoints, packHandViaPoints, VIA_FIELDS } from "./handViaPoints.ts";
import { checkSeed, LIMITS, resolveParams } from "../params/params.ts";
import { checkOptionNames } from "../params/names.ts";
import { show } from "../params/show.ts";
import { movedViaPoints, rebuildContourData } from "./rebuild.ts";
import { VIA_STRIDE, viaPointAt, type ViaPoint } from "../spline/segments.ts";

/** One via point replaced: which (0 … n − 1) and by what. */
export interface ViaPointChange {
  readonly index: number;
  readonly point: ViaPoint;
}

/** How to rebuild: `reuse` takes the old contour's arrays over (it is spent afterwards). */
export interface RebuildOptions {
  /**
   * Build the new contour in the old one's arrays instead of copying them, then spend the old
   * one: its arrays are transferred, as to a worker, and every later use of it throws. Several
   * times cheaper for large n (no copy of the arc-length table, no garbage): for a drag, where
   * each step replaces the last and nothing keeps the old one. Default false.
   */
  readonly reuse?: boolean;
}

function checkOptions(options: unknown): boolean {
  if (options === undefined) return false;
  if (options === null || typeof options !== "object") {
    throw new TypeError(`options must be an object { reuse?: boolean }, got ${show(options)}`);
  }
  checkOptionNames(options, ["reuse"]);
  const reuse = (options as { reuse?: unknown }).reuse;
  if (reuse !== undefined && typeof reuse !== "boolean") {
    throw new TypeError(`options.reuse must be true or false, got ${show(reuse)}`);
  }
  return reuse === true;
}

/** The facade's via points: the old frozen objects where nothing moved, new ones where it did. */
function viaPointObjects(old: readonly ViaPoint[], via: Float64Array, moved: readonly number[]): readonly ViaPoint[] {
  // A loop, not old.slice(): slicing a frozen array of 10^4 costs seven times as much.
  const points = new Array<ViaPoint>(old.length);
  for (let i = 0; i < old.length; i++) points[i] = old[i];
  for (const i of moved) points[i] = Object.freeze(viaPointAt(via, i * VIA_STRIDE));
  return Object.freeze(points);
}

/**
 * The contour with some via points replaced, equal to the bit to buildContour of the new via
 * points (same samples, same toJSON), but built from the old one: moving via point i changes
 * segments i − 1 and i only, and only those are computed again (plus a few passes over the
 * arc-length table for L and its look-up grid).
 *
 * @param contour - a contour from buildContour, generate, contourFromData or this function
 * @param changes - { index, point } each, index 0 … n − 1 (a later change of the same index
 *   wins), point { x, y, vx, vy, ax, ay } with every |value| ≤ 1e9 as in buildContour
 * @param options - { reuse: true } builds in the old contour's arrays and spends it
 * @returns the new contour (the same one when nothing changes)
 * @throws TypeError or RangeError naming the change, the field and the allowed range
 * @example
 * const moved = replaceViaPoints(contour, [{ index: 2, point: { ...contour.viaPoints[2], x: 120 } }]);
 */
export function replaceViaPoints(
  contour: Contour,
  changes: readonly ViaPointChange[],
  options?: RebuildOptions,
): Contour {
  const data = checkContour(contour);
  const reuse = checkOptions(options);
  const n = data.count;
  if (!Array.isArray(changes)) {
    throw new TypeError(`changes must be an array of { index, point }, got ${show(changes)}`);
  }
  const via = data.viaPoints.slice();
  const limit = LIMITS.maxViaMagnitude;
  const indices: number[] = [];
  changes.forEach((change: unknown, k) => {
    if (change === null || typeof change !== "object") {
      throw new TypeError(`changes[${k}] must be an object { index, point }, got ${show(change)}`);
    }
    const { index, point } = change as { index: unknown; point: unknown };
    const range = `a whole number from 0 to ${n - 1}`;
    if (typeof index !== "number") throw new TypeError(`changes[${k}].index must be ${range}, got ${show(index)}`);
    if (!Number.isInteger(index) || index < 0 || index >= n) {
      throw new RangeError(`changes[${k}].index must be ${range}, got ${index}`);
    }
    if (point === null || typeof point !== "object") {
      throw new TypeError(`changes[${k}].point must be an object { x, y, vx, vy, ax, ay }, got ${show(point)}`);
    }
    VIA_FIELDS.forEach((key) => {
      const v = (point as Record<string, unknown>)[key];
      const name = `changes[${k}].point.${key}`;
      if (typeof v !== "number") {
        throw new TypeError(`${name} must be a number from ${-limit} to ${limit}, got ${show(v)}`);
      }
      if (!(Math.abs(v) <= limit))
        throw new RangeError(`${name} must be a number from ${-limit} to ${limit}, got ${v}`);
    });
    indices.push(index);
  });
  // Applied only once all are checked: a bad change leaves nothing half done.
  changes.forEach(({ index, point }) => VIA_FIELDS.forEach((key, f) => (via[index * VIA_STRIDE + f] = point[key])));
  const points = contour.viaPoints;
  const moved = movedViaPoints(data.viaPoints, via, indices);
  const next = rebuildContourData(data, via, moved, reuse);
  return next === data ? contour : contourOf(next, viaPointObjects(points, via, moved));
}

/**
 * `generate(previous.params, previous.seed, viaPoints)`, to the bit, built from `previous`: when
 * the count is the same, only the segments next to via points that moved are computed again
 * (see replaceViaPoints), so a drag costs a few segments, not the whole loop. A different
 * count (a point inserted or deleted) is a full build. The random points are drawn again on the
 * new loop (still uniform in its length).
 *
 * @param previous - the current result, from generate, generatedFromData or this function
 * @param viaPoints - the new via points, all of them, as generate takes them (1 to 10 000, every
 *   value finite and within ±1e6)
 * @param options - { reuse: true } builds in previous's arrays and spends previous.contour
 * @returns the new result, frozen, with edited true
 * @throws TypeError or RangeError naming the argument, the field and the allowed range
 * @example
 * const points = result.viaPoints.slice();
 * points[0] = { ...points[0], x: points[0].x + 5 };
 * result = withViaPoints(result, points); // what generate(params, seed, points) gives
 */
export function withViaPoints(
  previous: Generated,
  viaPoints: readonly ViaPoint[],
  options?: RebuildOptions,
): Generated {
  if (previous === null || typeof previous !== "object") {
    throw new TypeError(`previous must be the result of generate, got ${show(previous)}`);
  }
  const data = checkContour(previous.contour);
  const params = resolveParams(previous.params);
  const seed = checkSeed(previous.seed);
  checkHandViaPoints(viaPoints);
  const reuse = checkOptions(options);
  if (viaPoints.length !== data.count) return generate(params, seed, viaPoints);
  const via = packHandViaPoints(viaPoints);
  const points = previous.contour.viaPoints;
  const moved = movedViaPoints(data.viaPoints, via);
  const next = rebuildContourData(data, via, moved, reuse);
  if (next === data && previous.edited === true) return previous;
  const contour = next === data ? previous.contour : contourOf(next, viaPointObjects(points, via, moved));
  return generatedOf(Object.freeze({ ...params, viaPointCount: viaPoints.length }), seed, contour, true);
}
