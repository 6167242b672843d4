// One lap as the robot formats write it: rows of the loop's own timing (the trajectory table,
// optionally run in a lap duration D) or of its retimed lap (the retimed table), placed in the
// robot's frame (an origin subtracted, then a unit scale: world units to metres), with what the
// formats need besides: the longitudinal acceleration and the yaw rate dψ/dt = κ·v.

import { sampleRetimed, sampleTrajectory, type Contour, type RetimeLimits } from "../core/index.ts";
import { show } from "../core/internal.ts";

/** Where the loop sits in the robot's frame: p_robot = (p − origin)·scale. */
export interface Placement {
  /** Metres (or the robot's unit) per world unit, > 0; default 1. */
  scale?: number;
  /** Subtracted from x and y before scaling; default (0, 0). */
  origin?: { x: number; y: number };
}

/** Which lap, and how many rows. */
export interface LapOptions extends Placement {
  /** Rows, 1 to 10 000 000. */
  count: number;
  /** Rows evenly in time (default) or in arc length. */
  by?: "time" | "length";
  /** The retimed lap under these limits; absent: the loop's own timing. */
  limits?: RetimeLimits;
  /** The loop's own timing run in this lap duration (seconds, > 0); default n·T. Not with limits. */
  duration?: number;
}

/** The lap's rows in the robot's frame. */
export interface LapRows {
  readonly count: number;
  /** The lap's time: D, or the retimed lap time. */
  readonly lapTime: number;
  /** The arc length of the whole lap, scaled. */
  readonly length: number;
  readonly t: Float64Array;
  readonly s: Float64Array;
  readonly x: Float64Array;
  readonly y: Float64Array;
  readonly vx: Float64Array;
  readonly vy: Float64Array;
  readonly ax: Float64Array;
  readonly ay: Float64Array;
  readonly speed: Float64Array;
  /** Signed curvature, per scaled unit; NaN at a stall. */
  readonly curvature: Float64Array;
  /** a·T̂ (0 where the speed is 0 in the own timing). */
  readonly aLong: Float64Array;
  /** dψ/dt = κ·v (0 at a stall). */
  readonly yawRate: Float64Array;
  /** d²ψ/dt² from the jerk (own timing); null for a retimed lap (its tables hold no dκ/ds). */
  readonly yawAcceleration: Float64Array | null;
}

export function checkPlacement(p: Placement): { scale: number; ox: number; oy: number } {
  const scale = p.scale ?? 1;
  if (typeof scale !== "number" || !(scale > 0) || !Number.isFinite(scale)) {
    throw new RangeError(
      `scale must be a finite number above 0 (units of the robot per world unit), got ${show(scale)}`,
    );
  }
  const origin = p.origin ?? { x: 0, y: 0 };
  if (origin === null || typeof origin !== "object" || !Number.isFinite(origin.x) || !Number.isFinite(origin.y)) {
    throw new TypeError(`origin must be { x, y } with finite numbers, got ${show(origin)}`);
  }
  return { scale, ox: origin.x, oy: origin.y };
}

/**
 * The lap's rows in the robot's frame.
 * @throws TypeError or RangeError naming the value and what is allowed (the core's checks too)
 */
export function lapRows(contour: Contour, options: LapOptions): LapRows {
  if (options === null || typeof options !== "object") {
    throw new TypeError(
      `options must be an object { count, by?, limits?, duration?, scale?, origin? }, got ${show(options)}`,
    );
  }
  const { scale, ox, oy } = checkPlacement(options);
  const by = options.by ?? "time";
  const count = options.count;
  const retimed = options.limits !== undefined;
  if (retimed && options.duration !== undefined) {
    throw new TypeError(
      `duration (${show(options.duration)}) applies to the loop's own timing; a retimed lap takes the time its limits give: drop one of them`,
    );
  }
  const table = retimed
    ? sampleRetimed(contour, options.limits as RetimeLimits, { count, by })
    : sampleTrajectory(contour, {
        count,
        by,
        ...(options.duration !== undefined ? { duration: options.duration } : {}),
      });
  const m = table.count;
  const col = () => new Float64Array(m);
  const out = {
    count: m,
    lapTime: "lapTime" in table ? table.lapTime : table.duration,
    length: contour.length * scale,
    t: Float64Array.from(table.t),
    s: col(),
    x: col(),
    y: col(),
    vx: col(),
    vy: col(),
    ax: col(),
    ay: col(),
    speed: col(),
    curvature: col(),
    aLong: col(),
    yawRate: col(),
    yawAcceleration: retimed ? null : col(),
  };
  for (let k = 0; k < m; k++) {
    const v = table.speed[k];
    const kappa = table.curvature[k];
    out.s[k] = table.s[k] * scale;
    out.x[k] = (table.x[k] - ox) * scale;
    out.y[k] = (table.y[k] - oy) * scale;
    out.vx[k] = table.vx[k] * scale;
    out.vy[k] = table.vy[k] * scale;
    out.ax[k] = table.ax[k] * scale;
    out.ay[k] = table.ay[k] * scale;
    out.speed[k] = v * scale;
    out.curvature[k] = kappa / scale;
    out.yawRate[k] = kappa === kappa ? kappa * v : 0;
    if ("a_long" in table) out.aLong[k] = table.a_long[k] * scale;
    else {
      const { vx, vy, ax, ay, jx, jy } = table;
      const v2 = vx[k] * vx[k] + vy[k] * vy[k];
      out.aLong[k] = v > 0 ? ((vx[k] * ax[k] + vy[k] * ay[k]) / v) * scale : 0;
      const cross = vx[k] * ay[k] - vy[k] * ax[k];
      const dot = vx[k] * ax[k] + vy[k] * ay[k];
      out.yawAcceleration![k] = v2 > 0 ? (vx[k] * jy[k] - vy[k] * jx[k]) / v2 - (2 * cross * dot) / (v2 * v2) : 0;
    }
  }
  return out;
}
