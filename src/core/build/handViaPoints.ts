// Via points set by hand (docs/format.md's edited contours, the `via` key): what generate, toQuery and
// withViaPoints accept instead of the seed's draw, checked like every other argument.

import { LIMITS } from "../params/params.ts";
import { show } from "../params/show.ts";
import { VIA_STRIDE, type ViaPoint } from "../spline/segments.ts";

/** A via point's fields in docs/format.md's order: the order of a `via` tuple and of the packed data. */
export const VIA_FIELDS = ["x", "y", "vx", "vy", "ax", "ay"] as const;
export type ViaField = (typeof VIA_FIELDS)[number];

/**
 * The point with every value a number within ±LIMITS.maxViaValue, and a sentence for each value
 * that had to change: what an editor does with a typed value where a library call would throw.
 */
export function clampViaPoint(point: Readonly<ViaPoint>, label: string): { point: ViaPoint; notes: string[] } {
  const out = { ...point };
  const notes: string[] = [];
  const limit = LIMITS.maxViaValue;
  for (const field of VIA_FIELDS) {
    const v = (point as unknown as Record<string, unknown>)[field];
    if (typeof v !== "number" || Number.isNaN(v)) {
      out[field] = 0;
      notes.push(`${label}.${field} must be a number from ${-limit} to ${limit}; using 0`);
    } else if (Math.abs(v) > limit) {
      out[field] = Math.sign(v) * limit;
      notes.push(`${label}.${field} = ${v} is out of range; using ${out[field]} (allowed: ${-limit} to ${limit})`);
    }
  }
  return { point: out, notes };
}

/**
 * Throws a TypeError or RangeError naming the via point, its field, the value and the allowed
 * range unless `value` holds 1 to `maxCount` via points of finite numbers within ±1e6.
 * `limitNote` says where a lower count limit comes from.
 */
export function checkHandViaPoints(
  value: unknown,
  name = "viaPoints",
  maxCount: number = LIMITS.maxViaPoints,
  limitNote = "",
): asserts value is readonly ViaPoint[] {
  if (!Array.isArray(value)) {
    throw new TypeError(
      `${name} must be an array of 1 to ${maxCount} via points { x, y, vx, vy, ax, ay }, got ${show(value)}`,
    );
  }
  if (value.length < 1 || value.length > maxCount) {
    throw new RangeError(`${name} must hold 1 to ${maxCount} via points${limitNote}, got ${value.length}`);
  }
  const limit = LIMITS.maxViaValue;
  for (let i = 0; i < value.length; i++) {
    const p: unknown = value[i];
    if (p === null || typeof p !== "object") {
      throw new TypeError(`${name}[${i}] must be an object { x, y, vx, vy, ax, ay }, got ${show(p)}`);
    }
    for (const key of VIA_FIELDS) {
      const v = (p as Record<string, unknown>)[key];
      if (typeof v !== "number")
        throw new TypeError(`${name}[${i}].${key} must be a number from ${-limit} to ${limit}, got ${show(v)}`);
      if (!(v >= -limit && v <= limit))
        throw new RangeError(`${name}[${i}].${key} must be a number from ${-limit} to ${limit}, got ${v}`);
    }
  }
}

/**
 * The checked points packed as the contour holds them, −0 read as 0: the same contour, and a
 * JSON export cannot write −0, so a file read back would otherwise differ in its query.
 */
export function packHandViaPoints(points: readonly ViaPoint[]): Float64Array {
  const packed = new Float64Array(points.length * VIA_STRIDE);
  for (let i = 0; i < points.length; i++) {
    const p = points[i];
    const o = i * VIA_STRIDE;
    // x + 0 is x for every double but −0, which it makes +0.
    packed[o] = p.x + 0;
    packed[o + 1] = p.y + 0;
    packed[o + 2] = p.vx + 0;
    packed[o + 3] = p.vy + 0;
    packed[o + 4] = p.ax + 0;
    packed[o + 5] = p.ay + 0;
  }
  return packed;
}
