// The closed contour: via points joined by quintic segments, with arc length both ways.
// A thin facade over segments.ts (the polynomials) and arcLength.ts (the length map).

import { buildArcLengthMap, type ArcLengthMap, type SegmentTime } from "./arcLength.ts";
import { LIMITS, show } from "./params.ts";
import { wrapModulo } from "./wrap.ts";
import { rootsInInterval, derivative } from "./polynomial.ts";
import { quinticCoefficients, type Sextuple } from "./quintic.ts";
import {
  buildSegments,
  coordinatePolynomial,
  locateTime,
  pointsAtTimeFractions,
  quintic,
  quinticCurvature,
  quinticSlope,
  SEGMENT_STRIDE,
  type Segments,
  type ViaPoint,
} from "./segments.ts";

export type { ViaPoint } from "./segments.ts";

export interface Vec2 {
  x: number;
  y: number;
}

export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export interface SegmentCoefficients {
  x: Sextuple;
  y: Sextuple;
}

export interface Contour {
  readonly viaPoints: readonly ViaPoint[];
  readonly viaPointCount: number;
  readonly stepSize: number;
  /** n·T: one lap of global time. */
  readonly period: number;
  /** L, the length of one lap. */
  readonly length: number;
  /** Bounding box of the curve itself (it leaves the via points' box). */
  readonly bounds: Box;
  /** c0…c5 of segment i in local time u ∈ [0, T], as SPEC.md defines them. */
  segmentCoefficients(i: number): SegmentCoefficients;
  pointAt(t: number): Vec2;
  velocityAt(t: number): Vec2;
  accelerationAt(t: number): Vec2;
  lengthAt(t: number): number;
  tAtLength(s: number): number;
  pointAtLength(s: number): Vec2;
  /** pointAt without allocation: writes x, y at out[offset], out[offset + 1]. */
  writePointAt(t: number, out: Float64Array | number[], offset: number): void;
  /** pointAtLength without allocation; returns the t of the point. */
  writePointAtLength(s: number, out: Float64Array | number[], offset: number): number;
  /** @internal Batch form of pointAtLength for samplers: s = u·L for each u in [0, 1). */
  fillPointsAtLengthFractions(fractions: Float64Array, out: Float64Array): void;
  /** @internal Batch form of pointAt: t = u·n·T for each u in [0, 1). */
  fillPointsAtTimeFractions(fractions: Float64Array, out: Float64Array): void;
  /** @internal The normalised polynomials, for the core's own flattener. */
  readonly segments: Segments;
  /** @internal Size of the arc-length table. */
  readonly arcLengthPieces: number;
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

/** For functions that take a contour: it must come from buildContour or generate. */
export function checkContour(contour: unknown): asserts contour is Contour {
  if (!(contour instanceof QuinticContour)) {
    throw new TypeError(`contour must be a contour from buildContour or generate, got ${show(contour)}`);
  }
}

export function checkStepSize(stepSize: unknown): number {
  const range = `a number from ${LIMITS.minStepSize} to ${LIMITS.maxStepSize}`;
  if (typeof stepSize !== "number") throw new TypeError(`stepSize must be ${range}, got ${show(stepSize)}`);
  if (!(stepSize >= LIMITS.minStepSize && stepSize <= LIMITS.maxStepSize)) {
    throw new RangeError(`stepSize must be ${range}, got ${stepSize}`);
  }
  return stepSize;
}

function checkReal(name: string, value: unknown): number {
  if (typeof value !== "number") throw new TypeError(`${name} must be a finite number, got ${show(value)}`);
  if (!Number.isFinite(value)) throw new RangeError(`${name} must be a finite number, got ${value}`);
  return value;
}

/** Exact bounding box: each coordinate's extremes lie at segment ends or where its slope is 0. */
function curveBounds(segments: Segments): Box {
  const box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let i = 0; i < segments.count; i++) {
    for (const axis of [0, 1] as const) {
      const poly = coordinatePolynomial(segments, i, axis);
      for (const w of [0, ...rootsInInterval(derivative(poly), 0, 1)]) {
        const v = quintic(segments.coef, i * SEGMENT_STRIDE + axis * 6, w);
        if (axis === 0) {
          box.minX = Math.min(box.minX, v);
          box.maxX = Math.max(box.maxX, v);
        } else {
          box.minY = Math.min(box.minY, v);
          box.maxY = Math.max(box.maxY, v);
        }
      }
    }
  }
  return box;
}

class QuinticContour implements Contour {
  readonly viaPointCount: number;
  readonly period: number;
  readonly length: number;
  readonly bounds: Box;
  readonly segments: Segments;
  private readonly map: ArcLengthMap;
  private readonly at: SegmentTime = { segment: 0, w: 0 };
  private readonly xy = [0, 0];
  private coefficientCache: (SegmentCoefficients | undefined)[] = [];

  constructor(
    readonly viaPoints: readonly ViaPoint[],
    readonly stepSize: number,
  ) {
    this.viaPointCount = viaPoints.length;
    this.period = viaPoints.length * stepSize;
    this.segments = buildSegments(viaPoints, stepSize);
    this.map = buildArcLengthMap(this.segments);
    this.length = this.map.length;
    this.bounds = curveBounds(this.segments);
  }

  fillPointsAtLengthFractions(fractions: Float64Array, out: Float64Array): void {
    if (this.length === 0) {
      for (let j = 0; j < fractions.length; j++) this.writePointAt(0, out, 2 * j);
    } else this.map.pointsAtFractions(fractions, out);
  }

  fillPointsAtTimeFractions(fractions: Float64Array, out: Float64Array): void {
    pointsAtTimeFractions(this.segments, fractions, out);
  }

  get arcLengthPieces(): number {
    return this.map.pieceCount;
  }

  segmentCoefficients(i: number): SegmentCoefficients {
    if (!Number.isInteger(i) || i < 0 || i >= this.viaPointCount) {
      throw new RangeError(`segment index must be a whole number from 0 to ${this.viaPointCount - 1}, got ${show(i)}`);
    }
    let c = this.coefficientCache[i];
    if (c === undefined) {
      const p = this.viaPoints[i];
      const q = this.viaPoints[(i + 1) % this.viaPointCount];
      const T = this.stepSize;
      c = {
        x: quinticCoefficients(p.x, p.vx, p.ax, q.x, q.vx, q.ax, T),
        y: quinticCoefficients(p.y, p.vy, p.ay, q.y, q.vy, q.ay, T),
      };
      this.coefficientCache[i] = c;
    }
    return { x: [...c.x] as Sextuple, y: [...c.y] as Sextuple };
  }

  writePointAt(t: number, out: Float64Array | number[], offset: number): void {
    locateTime(this.segments, checkReal("t", t), this.at);
    const o = this.at.segment * SEGMENT_STRIDE;
    out[offset] = quintic(this.segments.coef, o, this.at.w);
    out[offset + 1] = quintic(this.segments.coef, o + 6, this.at.w);
  }

  pointAt(t: number): Vec2 {
    this.writePointAt(t, this.xy, 0);
    return { x: this.xy[0], y: this.xy[1] };
  }

  velocityAt(t: number): Vec2 {
    locateTime(this.segments, checkReal("t", t), this.at);
    const o = this.at.segment * SEGMENT_STRIDE;
    const k = 1 / this.stepSize;
    return {
      x: quinticSlope(this.segments.coef, o, this.at.w) * k,
      y: quinticSlope(this.segments.coef, o + 6, this.at.w) * k,
    };
  }

  accelerationAt(t: number): Vec2 {
    locateTime(this.segments, checkReal("t", t), this.at);
    const o = this.at.segment * SEGMENT_STRIDE;
    const k = 1 / (this.stepSize * this.stepSize);
    return {
      x: quinticCurvature(this.segments.coef, o, this.at.w) * k,
      y: quinticCurvature(this.segments.coef, o + 6, this.at.w) * k,
    };
  }

  lengthAt(t: number): number {
    locateTime(this.segments, checkReal("t", t), this.at);
    return this.map.lengthAt(this.at.segment, this.at.w);
  }

  /** s modulo L into [0, L), then (segment, w) in this.at. */
  private locateLength(s: number): void {
    const L = this.length;
    if (L === 0) {
      this.at.segment = 0;
      this.at.w = 0;
      return;
    }
    this.map.locate(wrapModulo(s, L), this.at);
  }

  private timeOfLocated(): number {
    const t = this.at.segment * this.stepSize + this.at.w * this.stepSize;
    return t < this.period ? t : this.period * (1 - Number.EPSILON);
  }

  tAtLength(s: number): number {
    this.locateLength(checkReal("s", s));
    return this.timeOfLocated();
  }

  writePointAtLength(s: number, out: Float64Array | number[], offset: number): number {
    this.locateLength(checkReal("s", s));
    const o = this.at.segment * SEGMENT_STRIDE;
    out[offset] = quintic(this.segments.coef, o, this.at.w);
    out[offset + 1] = quintic(this.segments.coef, o + 6, this.at.w);
    return this.timeOfLocated();
  }

  pointAtLength(s: number): Vec2 {
    this.writePointAtLength(s, this.xy, 0);
    return { x: this.xy[0], y: this.xy[1] };
  }
}

/** The closed contour through `viaPoints`, each segment taking `stepSize` units of time. */
export function buildContour(viaPoints: readonly ViaPoint[], stepSize: number): Contour {
  checkViaPoints(viaPoints);
  checkStepSize(stepSize);
  const copy = viaPoints.map(({ x, y, vx, vy, ax, ay }) => Object.freeze({ x, y, vx, vy, ax, ay }));
  return new QuinticContour(Object.freeze(copy), stepSize);
}
