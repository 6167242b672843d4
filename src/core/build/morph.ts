// Morphing one loop into another: the via points of the first move to those of the second, and
// every frame between is the closed C² loop through the interpolated via points (buildContour
// makes it, so nothing here can break continuity). Two loops of different n are first given the
// same count by inserting via points on the smaller one's own curve.

import { arc4 } from "../params/arc4.ts";
import { checkHandViaPoints, packHandViaPoints, VIA_FIELDS } from "./handViaPoints.ts";
import { LIMITS } from "../params/params.ts";
import { show } from "../params/show.ts";
import { randomSeedWord } from "../params/random.ts";
import {
  buildSegments,
  locateTime,
  quintic,
  quinticSecondDerivative,
  quinticSlope,
  SEGMENT_STRIDE,
  type Segments,
  type ViaPoint,
} from "../spline/segments.ts";

function checkStepSize(stepSize: unknown): number {
  const { minStepSize: lo, maxStepSize: hi } = LIMITS;
  if (typeof stepSize !== "number")
    throw new TypeError(`stepSize must be a number from ${lo} to ${hi}, got ${show(stepSize)}`);
  if (!(stepSize >= lo && stepSize <= hi))
    throw new RangeError(`stepSize must be a number from ${lo} to ${hi}, got ${stepSize}`);
  return stepSize;
}

function clampValue(v: number): number {
  const limit = LIMITS.maxViaValue;
  return v > limit ? limit : v < -limit ? -limit : v + 0;
}

/**
 * The via point the curve itself is at on `segment` at normalised time w ∈ [0, 1]: its position,
 * velocity and acceleration, as contour.pointAt, velocityAt and accelerationAt give them (the
 * same arithmetic, so the same bits). Not clamped: the curve may run faster between via points
 * than docs/format.md's ±1e6 allows at them.
 */
export function viaPointOnSegments(s: Segments, segment: number, w: number): ViaPoint {
  const c = s.coef;
  const o = segment * SEGMENT_STRIDE;
  const k = 1 / s.stepSize;
  const k2 = 1 / (s.stepSize * s.stepSize);
  return {
    x: quintic(c, o, w),
    y: quintic(c, o + 6, w),
    vx: quinticSlope(c, o, w) * k,
    vy: quinticSlope(c, o + 6, w) * k,
    ax: quinticSecondDerivative(c, o, w) * k2,
    ay: quinticSecondDerivative(c, o + 6, w) * k2,
  };
}

/** The via point on the curve at global time t (edit mode's "insert here"). */
export function viaPointAtTime(s: Segments, t: number): ViaPoint {
  const at = { segment: 0, w: 0 };
  locateTime(s, t, at);
  return viaPointOnSegments(s, at.segment, at.w);
}

/** p traversed `r` times as fast: velocity times r, acceleration times r², clamped to ±1e6. */
function scaled(p: ViaPoint, r: number): ViaPoint {
  const r2 = r * r;
  return {
    x: clampValue(p.x),
    y: clampValue(p.y),
    vx: clampValue(p.vx * r),
    vy: clampValue(p.vy * r),
    ax: clampValue(p.ax * r2),
    ay: clampValue(p.ay * r2),
  };
}

/** How many via points segment i of n gains when `extra` are spread as evenly as whole numbers allow. */
function gained(i: number, n: number, extra: number): number {
  return Math.floor(((i + 1) * extra) / n) - Math.floor((i * extra) / n);
}

/**
 * `count` via points on the loop through `viaPoints`: the originals, in order, with new ones
 * inserted on the loop's own curve (its position there, as edit mode's double-click inserts
 * one), spread evenly: segment i gains k_i = ⌊(i+1)m/n⌋ − ⌊im/n⌋ of the m = count − n new points,
 * at equal steps of its time. Each piece now takes a whole T where it took T / (k_i + 1), so the
 * velocities are scaled by 1 / (k_i + 1) and the accelerations by its square (at an original via
 * point, by the mean of its two segments' factors). When every segment gains alike (m a multiple
 * of n) each piece is the old segment's piece re-timed, exactly (a quintic is fixed by its end
 * values): the same curve, to rounding. Otherwise the curve bends near where k_i changes, by up to
 * about a quarter of the loop's size (measured). Values are clamped to ±1e6, as docs/format.md's via key allows.
 *
 * @param viaPoints - 1 to 10 000 via points { x, y, vx, vy, ax, ay }, every value finite and within ±1e6
 * @param count - a whole number from viaPoints.length to 10 000
 * @param stepSize - T, the loop's time per segment (0.001 to 10 000): the curve's velocities depend on it
 * @returns `count` new via points (the same values, not the same objects, when count is n)
 * @throws TypeError or RangeError naming the argument, the value and the allowed range
 * @example
 * const five = subdivideViaPoints(drawViaPoints({ viaPointCount: 3 }, "a"), 5, 10);
 */
export function subdivideViaPoints(viaPoints: readonly ViaPoint[], count: number, stepSize: number): ViaPoint[] {
  checkHandViaPoints(viaPoints);
  const T = checkStepSize(stepSize);
  const n = viaPoints.length;
  const max = LIMITS.maxViaPoints;
  const range = `a whole number from ${n} to ${max}`;
  if (typeof count !== "number") throw new TypeError(`count must be ${range}, got ${show(count)}`);
  if (!Number.isInteger(count) || count < n || count > max)
    throw new RangeError(`count must be ${range}, got ${count}`);
  const extra = count - n;
  const segments = buildSegments(packHandViaPoints(viaPoints), T);
  const out: ViaPoint[] = [];
  for (let i = 0; i < n; i++) {
    const k = gained(i, n, extra);
    // Piece durations relative to before: 1 / (k + 1) inside segment i; at the via point, the
    // mean of the two segments' (exactly 1 / (k + 1) when they gain alike).
    const before = gained((i + n - 1) % n, n, extra);
    out.push(scaled(viaPoints[i], 2 / (before + k + 2)));
    for (let j = 1; j <= k; j++) out.push(scaled(viaPointOnSegments(segments, i, j / (k + 1)), 1 / (k + 1)));
  }
  return out;
}

/**
 * Where global time t of the loop through n via points falls on the loop subdivideViaPoints
 * makes of it with `count` points: the same point of the same original segment, each piece of
 * it now T long. Used to keep a tracing point in place when the subdivided loop takes over.
 */
export function subdividedTime(t: number, n: number, count: number, stepSize: number): number {
  const period = n * stepSize;
  const r = ((t % period) + period) % period;
  const i = Math.min(n - 1, Math.floor(r / stepSize));
  const w = Math.min(1, Math.max(0, (r - i * stepSize) / stepSize));
  const extra = count - n;
  const k = gained(i, n, extra);
  const start = i + Math.floor((i * extra) / n);
  const x = w * (k + 1);
  const piece = Math.min(k, Math.floor(x));
  return (start + piece + (x - piece)) * stepSize;
}

/** The inverse of subdividedTime: time t on the subdivided loop as time on the original. */
export function originalTime(t: number, n: number, count: number, stepSize: number): number {
  const period = count * stepSize;
  const r = ((t % period) + period) % period;
  const extra = count - n;
  const j = Math.min(count - 1, Math.floor(r / stepSize));
  // The original segment holding piece j: the last i whose first piece is at or before j.
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (mid + Math.floor((mid * extra) / n) <= j) lo = mid;
    else hi = mid - 1;
  }
  const i = lo;
  const k = gained(i, n, extra);
  const piece = j - (i + Math.floor((i * extra) / n));
  const local = (r - j * stepSize) / stepSize;
  return (i + (piece + local) / (k + 1)) * stepSize;
}

function checkFraction(u: unknown): number {
  if (typeof u !== "number") throw new TypeError(`u must be a number from 0 to 1, got ${show(u)}`);
  if (!(u >= 0 && u <= 1)) throw new RangeError(`u must be a number from 0 to 1, got ${u}`);
  return u;
}

/** a + u(b − a), kept between a and b (so within ±1e6 whatever the rounding). */
function lerp(a: number, b: number, u: number): number {
  const v = a + u * (b - a);
  const lo = a < b ? a : b;
  const hi = a < b ? b : a;
  return v < lo ? lo : v > hi ? hi : v;
}

/**
 * The via points a fraction u of the way from `a` to `b`, each of the six values moving in a
 * straight line: u = 0 gives a's values and u = 1 b's, bit for bit; between, every value lies
 * between a's and b's. buildContour of the result is the morph's frame, C² like any loop.
 * Two sets of different counts: subdivideViaPoints the smaller one first.
 *
 * @param a - 1 to 10 000 via points { x, y, vx, vy, ax, ay }, every value finite and within ±1e6
 * @param b - as many via points as a, likewise
 * @param u - a number from 0 to 1 (an easing is the caller's: see smootherstep)
 * @returns new via points, as many as a
 * @throws TypeError or RangeError naming the argument, the value and the allowed range
 * @example
 * const half = interpolateViaPoints(from.viaPoints, to.viaPoints, 0.5);
 * const frame = buildContour(half, from.params.stepSize);
 */
export function interpolateViaPoints(a: readonly ViaPoint[], b: readonly ViaPoint[], u: number): ViaPoint[] {
  checkHandViaPoints(a, "a");
  checkHandViaPoints(b, "b");
  if (b.length !== a.length) {
    throw new RangeError(
      `b must hold as many via points as a (${a.length}), got ${b.length}; subdivideViaPoints gives the smaller set more`,
    );
  }
  const f = checkFraction(u);
  const out = new Array<ViaPoint>(a.length);
  for (let i = 0; i < a.length; i++) {
    const p = a[i];
    const q = b[i];
    if (f === 0) out[i] = { x: p.x, y: p.y, vx: p.vx, vy: p.vy, ax: p.ax, ay: p.ay };
    else if (f === 1) out[i] = { x: q.x, y: q.y, vx: q.vx, vy: q.vy, ax: q.ax, ay: q.ay };
    else {
      const point = {} as ViaPoint;
      for (const key of VIA_FIELDS) point[key] = lerp(p[key], q[key], f);
      out[i] = point;
    }
  }
  return out;
}

/**
 * Smootherstep 6u⁵ − 15u⁴ + 10u³: 0 at 0, 1 at 1, with zero first and second derivatives at
 * both ends, so a morph eased by it starts and stops without a jump in speed or acceleration.
 */
export function smootherstep(u: number): number {
  if (!(u > 0)) return 0;
  if (u >= 1) return 1;
  const s = u * u * u * (u * (u * 6 - 15) + 10);
  return s < 1 ? s : 1; // just below u = 1 the rounding can pass 1
}

/** Via points whose distances bestCyclicShift sums for each shift: beyond, a stride of them. */
const SHIFT_SAMPLES = 256;

/**
 * The cyclic shift s for which a's via point (i + s) mod n lies nearest b's via point i, summed
 * over i as squared distances of position (the smallest s on a tie): a morph between them then
 * moves each point the least and the loop does not twist. Exact up to 256 via points; above, the
 * sum runs over every ⌈n/256⌉-th i (an estimate, enough to tell a twist), so the cost stays
 * about 256·n (20 ms at n = 10 000 instead of 0.7 s). a and b of the same count.
 */
export function bestCyclicShift(a: readonly ViaPoint[], b: readonly ViaPoint[]): number {
  const n = a.length;
  if (b.length !== n) throw new RangeError(`b must hold as many via points as a (${n}), got ${b.length}`);
  const stride = Math.ceil(n / SHIFT_SAMPLES);
  let best = 0;
  let bestCost = Infinity;
  for (let s = 0; s < n; s++) {
    let cost = 0;
    for (let i = 0; i < n && cost < bestCost; i += stride) {
      const p = a[(i + s) % n];
      const q = b[i];
      const dx = p.x - q.x;
      const dy = p.y - q.y;
      cost += dx * dx + dy * dy;
    }
    if (cost < bestCost) {
      bestCost = cost;
      best = s;
    }
  }
  return best;
}

/** Via points (i + s) mod n, for i = 0 … n − 1: the same loop, started s via points later. */
export function rotateViaPoints<P>(points: readonly P[], s: number): P[] {
  const n = points.length;
  const out = new Array<P>(n);
  for (let i = 0; i < n; i++) out[i] = points[(i + s) % n];
  return out;
}

/** A morph made ready: the two via sets it moves between, and how time on the loops maps to it. */
export interface MorphPlan {
  /** Where the morph starts: a, subdivided to the common count, rotated by `shift`. */
  readonly from: readonly ViaPoint[];
  /** Where it ends: b, subdivided to the common count (exactly b's values when it has that count). */
  readonly to: readonly ViaPoint[];
  /** Via points of `from` a rotation of (subdivided) a by. */
  readonly shift: number;
  /** Time t on a's loop as time on the morph's first frame (the same point). */
  fromTime(t: number): number;
  /** Time t on the morph's last frame as time on b's loop (the same point, or near it). */
  toTime(t: number): number;
}

function gcd(a: number, b: number): number {
  return b === 0 ? a : gcd(b, a % b);
}

/**
 * The count both sets are subdivided to: their least common multiple when it is within the n
 * limit, so that every segment of each gains alike and keeps its shape (see subdivideViaPoints);
 * otherwise the larger count, and the smaller set's curve moves a little.
 */
export function commonCount(na: number, nb: number): number {
  const lcm = (na / gcd(na, nb)) * nb;
  return lcm <= LIMITS.maxViaPoints ? lcm : Math.max(na, nb);
}

/**
 * Everything a morph from a's loop to b's needs: equal counts (commonCount, subdivideViaPoints),
 * a rotated so that no point travels round the loop (bestCyclicShift), and the time maps for the
 * tracing point. b is never rotated: the last frame is b's own loop, bit for bit, when b's count
 * is the common count (equal counts, or a's divides b's); otherwise it is b's curve with more
 * via points (the same shape, to rounding, when the common count is a multiple of b's).
 * `rotate: false` pairs a's via point i with b's (shift 0): every frame then keeps a's time
 * origin, so a tracing point's t runs on without a jump from a's loop to b's (the app's morph,
 * whose t is on screen), at the cost of longer travel for the points.
 */
export function planMorph(
  a: readonly ViaPoint[],
  b: readonly ViaPoint[],
  stepSize: number,
  { rotate = true }: { rotate?: boolean } = {},
): MorphPlan {
  checkHandViaPoints(a, "a");
  checkHandViaPoints(b, "b");
  const T = checkStepSize(stepSize);
  const na = a.length;
  const nb = b.length;
  const count = commonCount(na, nb);
  const subA = na < count ? subdivideViaPoints(a, count, T) : a.slice();
  const to = nb < count ? subdivideViaPoints(b, count, T) : b.slice();
  const shift = rotate ? bestCyclicShift(subA, to) : 0;
  const period = count * T;
  return {
    from: rotateViaPoints(subA, shift),
    to,
    shift,
    fromTime: (t) => {
      const sub = na < count ? subdividedTime(t, na, count, T) : t;
      return (((sub - shift * T) % period) + period) % period;
    },
    toTime: (t) => (nb < count ? originalTime(t, nb, count, T) : t),
  };
}

/**
 * The k-th seed of a cycle of morphs that starts at `seed` (k ≥ 1): a readable word drawn from
 * format v1's generator seeded with `${seed}/morph/${k}` (seedrandom's ARC4), so the same widget
 * shows the same sequence everywhere.
 */
export function morphSeedAt(seed: string, k: number): string {
  return randomSeedWord(arc4(`${seed}/morph/${k}`));
}
