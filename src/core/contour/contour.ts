// The closed contour: via points joined by quintic segments, with arc length both ways. The
// object is a facade over one ContourData (contourData.ts) and the free functions over it
// (evaluate.ts); it holds nothing that the data does not, besides a cache of exact coefficients.

import {
  CONTOUR_DATA,
  buildContourData,
  checkContour,
  packViaPoints,
  unpackViaPoints,
  type ContourData,
} from "./contourData.ts";
import type { Box } from "../spline/bounds.ts";
import { curvatureAtTime, writeJerkAt } from "./derivatives.ts";
import {
  lengthAtTime,
  pointAtLength,
  timeAtLength,
  writeAccelerationAt,
  writePointAt,
  writePointAtLength,
  writeVelocityAt,
} from "./evaluate.ts";
import { LIMITS } from "../params/params.ts";
import { show } from "../params/show.ts";
import { quinticCoefficients, type Sextuple } from "../spline/quintic.ts";
import { VIA_STRIDE, type ViaPoint } from "../spline/segments.ts";

export type { ViaPoint } from "../spline/segments.ts";
export type { Box } from "../spline/bounds.ts";

/** A point or a vector in world units (y up). */
export interface Vec2 {
  x: number;
  y: number;
}

/** c0…c5 of one segment's x(u) and y(u), u ∈ [0, T] its local time (docs/format.md's Segments). */
export interface SegmentCoefficients {
  x: Sextuple;
  y: Sextuple;
}

/**
 * A closed contour: n quintic segments through n via points, each taking T units of time, one
 * lap of global time t ∈ [0, n·T) and of arc length s ∈ [0, L). Any real t or s is taken modulo
 * the lap. Built by {@link buildContour} or {@link generate}, or rehydrated by
 * {@link contourFromData}; immutable.
 *
 * @example
 * const { contour } = generate({ viaPointCount: 7 }, "misty-heron-42");
 * const half = contour.pointAtLength(contour.length / 2); // half way round, by length
 * const t = contour.tAtLength(contour.length / 2); // when the tracing point gets there
 */
export interface Contour {
  /** The via points, in order (frozen copies). */
  readonly viaPoints: readonly ViaPoint[];
  /** n: via points, and segments. */
  readonly viaPointCount: number;
  /** T: time from one via point to the next. */
  readonly stepSize: number;
  /** n·T: one lap of global time. */
  readonly period: number;
  /** L, the length of one lap. */
  readonly length: number;
  /** Bounding box of the curve itself (it leaves the via points' box). */
  readonly bounds: Box;
  /**
   * c0…c5 of segment i in local time u ∈ [0, T], as docs/format.md defines them.
   * @param i - the segment, 0 … n − 1 (from via point i to via point i + 1 mod n)
   * @returns fresh arrays, each coefficient within one rounding of the exact value
   */
  segmentCoefficients(i: number): SegmentCoefficients;
  /**
   * @param t - global time, any finite number (taken modulo n·T)
   * @returns the point at time t
   */
  pointAt(t: number): Vec2;
  /**
   * @param t - global time, any finite number (taken modulo n·T)
   * @returns the velocity dP/dt at time t
   */
  velocityAt(t: number): Vec2;
  /**
   * @param t - global time, any finite number (taken modulo n·T)
   * @returns the acceleration d²P/dt² at time t
   */
  accelerationAt(t: number): Vec2;
  /**
   * @param t - global time, any finite number (taken modulo n·T)
   * @returns the jerk d³P/dt³ at time t (at a via point, the next segment's: jerk jumps there)
   */
  jerkAt(t: number): Vec2;
  /**
   * Signed curvature (x'y'' − y'x'') / |P'|³: positive where the contour turns left (y up), the
   * reciprocal of the radius of the osculating circle. It does not depend on T or on how fast
   * the lap is run.
   * @param t - global time, any finite number (taken modulo n·T)
   * @returns the curvature at time t, or null where the speed is 0 (a stall: no tangent, so no
   *   curvature; the format's trajectory table leaves that cell empty)
   */
  curvatureAt(t: number): number | null;
  /**
   * @param t - global time, any finite number (taken modulo n·T)
   * @returns the arc length from t = 0 to t, in [0, L]
   */
  lengthAt(t: number): number;
  /**
   * The inverse of lengthAt.
   * @param s - arc length, any finite number (taken modulo L)
   * @returns the t in [0, n·T) at which the contour has come s along
   */
  tAtLength(s: number): number;
  /**
   * @param s - arc length, any finite number (taken modulo L)
   * @returns the point s along the contour from its start
   */
  pointAtLength(s: number): Vec2;
  /**
   * pointAt without allocation: writes x, y at out[offset], out[offset + 1].
   * @param t - global time, any finite number
   * @param out - where to write
   * @param offset - index of x in out
   * @returns nothing; out holds the point
   */
  writePointAt(t: number, out: Float64Array | number[], offset: number): void;
  /**
   * pointAtLength without allocation: writes x, y at out[offset], out[offset + 1].
   * @param s - arc length, any finite number
   * @param out - where to write
   * @param offset - index of x in out
   * @returns the t of the point
   */
  writePointAtLength(s: number, out: Float64Array | number[], offset: number): number;
}

function checkViaPoints(viaPoints: unknown): asserts viaPoints is readonly ViaPoint[] {
  if (!Array.isArray(viaPoints))
    throw new TypeError(`viaPoints must be an array of via points, got ${show(viaPoints)}`);
  if (viaPoints.length < 1 || viaPoints.length > LIMITS.maxViaPoints) {
    throw new RangeError(`viaPoints must hold 1 to ${LIMITS.maxViaPoints} via points, got ${viaPoints.length}`);
  }
  const limit = LIMITS.maxViaMagnitude;
  viaPoints.forEach((p: unknown, i) => {
    if (p === null || typeof p !== "object")
      throw new TypeError(`viaPoints[${i}] must be an object { x, y, vx, vy, ax, ay }, got ${show(p)}`);
    for (const key of ["x", "y", "vx", "vy", "ax", "ay"] as const) {
      const v = (p as Record<string, unknown>)[key];
      if (typeof v !== "number")
        throw new TypeError(`viaPoints[${i}].${key} must be a number from ${-limit} to ${limit}, got ${show(v)}`);
      if (!(Math.abs(v) <= limit))
        throw new RangeError(`viaPoints[${i}].${key} must be a number from ${-limit} to ${limit}, got ${v}`);
    }
  });
}

export function checkStepSize(stepSize: unknown, name = "stepSize"): number {
  const range = `a number from ${LIMITS.minStepSize} to ${LIMITS.maxStepSize}`;
  if (typeof stepSize !== "number") throw new TypeError(`${name} must be ${range}, got ${show(stepSize)}`);
  if (!(stepSize >= LIMITS.minStepSize && stepSize <= LIMITS.maxStepSize)) {
    throw new RangeError(`${name} must be ${range}, got ${stepSize}`);
  }
  return stepSize;
}

function checkReal(name: string, value: unknown): number {
  if (typeof value !== "number") throw new TypeError(`${name} must be a finite number, got ${show(value)}`);
  if (!Number.isFinite(value)) throw new RangeError(`${name} must be a finite number, got ${value}`);
  return value;
}

const xy = [0, 0];

class QuinticContour implements Contour {
  // Own, but not enumerable or writable: a spread or Object.assign copy is not a contour.
  declare readonly [CONTOUR_DATA]: ContourData;
  /** The via points as frozen objects, made once: read through the getter. */
  readonly #viaPoints: readonly ViaPoint[];
  // Derived on demand from the via points (exact arithmetic is slow), so not part of the data.
  private coefficientCache: (SegmentCoefficients | undefined)[] = [];

  constructor(data: ContourData, viaPoints?: readonly ViaPoint[]) {
    Object.defineProperty(this, CONTOUR_DATA, { value: data });
    this.#viaPoints = viaPoints ?? unpackViaPoints(data.viaPoints);
    // Nothing may be added or replaced: toJSON, toSVG and every sampler read the same contour.
    Object.freeze(this);
  }

  // The readable fields are getters over the (frozen) data, with no setter: assigning one throws
  // in strict code and changes nothing, so a file can never state a length the contour lacks.
  get viaPoints(): readonly ViaPoint[] {
    return this.#viaPoints;
  }

  get viaPointCount(): number {
    return this[CONTOUR_DATA].count;
  }

  get stepSize(): number {
    return this[CONTOUR_DATA].stepSize;
  }

  get period(): number {
    const data = this[CONTOUR_DATA];
    return data.count * data.stepSize;
  }

  get length(): number {
    return this[CONTOUR_DATA].arcLength.length;
  }

  get bounds(): Box {
    return this[CONTOUR_DATA].bounds;
  }

  /** The data, unless its buffers were transferred away (then every read would be NaN). */
  private data(): ContourData {
    const data = this[CONTOUR_DATA];
    if (data.coef.length === 0) checkContour(this);
    return data;
  }

  segmentCoefficients(i: number): SegmentCoefficients {
    if (!Number.isInteger(i) || i < 0 || i >= this.viaPointCount) {
      throw new RangeError(`segment index must be a whole number from 0 to ${this.viaPointCount - 1}, got ${show(i)}`);
    }
    let c = this.coefficientCache[i];
    if (c === undefined) {
      const v = this.data().viaPoints;
      const p = i * VIA_STRIDE;
      const q = ((i + 1) % this.viaPointCount) * VIA_STRIDE;
      const T = this.stepSize;
      c = {
        x: quinticCoefficients(v[p], v[p + 2], v[p + 4], v[q], v[q + 2], v[q + 4], T),
        y: quinticCoefficients(v[p + 1], v[p + 3], v[p + 5], v[q + 1], v[q + 3], v[q + 5], T),
      };
      this.coefficientCache[i] = c;
    }
    return { x: [...c.x] as Sextuple, y: [...c.y] as Sextuple };
  }

  writePointAt(t: number, out: Float64Array | number[], offset: number): void {
    writePointAt(this.data(), checkReal("t", t), out, offset);
  }

  pointAt(t: number): Vec2 {
    writePointAt(this.data(), checkReal("t", t), xy, 0);
    return { x: xy[0], y: xy[1] };
  }

  velocityAt(t: number): Vec2 {
    writeVelocityAt(this.data(), checkReal("t", t), xy, 0);
    return { x: xy[0], y: xy[1] };
  }

  accelerationAt(t: number): Vec2 {
    writeAccelerationAt(this.data(), checkReal("t", t), xy, 0);
    return { x: xy[0], y: xy[1] };
  }

  jerkAt(t: number): Vec2 {
    writeJerkAt(this.data(), checkReal("t", t), xy, 0);
    return { x: xy[0], y: xy[1] };
  }

  curvatureAt(t: number): number | null {
    const k = curvatureAtTime(this.data(), checkReal("t", t));
    return Number.isNaN(k) ? null : k;
  }

  lengthAt(t: number): number {
    return lengthAtTime(this.data(), checkReal("t", t));
  }

  tAtLength(s: number): number {
    return timeAtLength(this.data(), checkReal("s", s));
  }

  writePointAtLength(s: number, out: Float64Array | number[], offset: number): number {
    return writePointAtLength(this.data(), checkReal("s", s), out, offset);
  }

  pointAtLength(s: number): Vec2 {
    return pointAtLength(this.data(), checkReal("s", s));
  }
}

/**
 * The facade over data that is already complete and checked; `viaPoints`, when given, are its
 * via points as frozen objects already (a rebuild passes the unchanged ones on).
 */
export function contourOf(data: ContourData, viaPoints?: readonly ViaPoint[]): Contour {
  return new QuinticContour(data, viaPoints);
}

/**
 * The closed contour through `viaPoints`, each segment taking `stepSize` units of time
 * (docs/format.md's Segments; the last segment wraps to the first, C² everywhere).
 *
 * @param viaPoints - 1 to 10 000 points { x, y, vx, vy, ax, ay }, each |value| ≤ 1e9 (copied;
 *   other fields are ignored)
 * @param stepSize - T, from 0.001 to 10 000
 * @returns the contour, with its arc-length table built
 * @throws TypeError or RangeError naming the via point, the field and the allowed range
 * @example
 * const contour = buildContour(
 *   [
 *     { x: 0, y: 0, vx: 50, vy: 0, ax: 0, ay: 10 },
 *     { x: 100, y: 80, vx: 0, vy: -40, ax: -5, ay: 0 },
 *   ],
 *   10,
 * );
 * contour.period; // 20
 */
export function buildContour(viaPoints: readonly ViaPoint[], stepSize: number): Contour {
  checkViaPoints(viaPoints);
  checkStepSize(stepSize);
  return contourOf(buildContourData(packViaPoints(viaPoints), stepSize));
}
