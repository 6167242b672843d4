// SPEC.md's trajectory table: one lap sampled by time or by length, twelve columns, each its own
// Float64Array. Rows are filled in order by a resumable sampler, so that the exports can stream
// a table of 10^7 rows through a small buffer while sampleTrajectory fills whole columns.
// How the rows are filled, and how s is integrated by time: trajectorySampler.ts.

import type { Contour } from "./contour.ts";
import { checkContour, type ContourData } from "./contourData.ts";
import { show } from "./params.ts";
import { TrajectorySampler } from "./trajectorySampler.ts";

/** SPEC.md's trajectory columns, in order. */
export const TRAJECTORY_COLUMNS = [
  "t",
  "s",
  "x",
  "y",
  "vx",
  "vy",
  "ax",
  "ay",
  "jx",
  "jy",
  "speed",
  "curvature",
] as const;

/** One of SPEC.md's trajectory columns. */
export type TrajectoryColumn = (typeof TRAJECTORY_COLUMNS)[number];

/** How to sample a trajectory table. */
export interface TrajectoryOptions {
  /** m, the rows: 1 to 10 000 000. */
  count: number;
  /** Rows at t_k = k·n·T/m ("time") or at s_k = k·L/m ("length"), k = 0 … m − 1. */
  by: "time" | "length";
  /** D, the time one lap takes: n·T·1e-9 to n·T·1e9; default n·T, no rescaling. */
  duration?: number;
}

/**
 * SPEC.md's trajectory table as columns: row k of every column is one sample. Time, velocities,
 * accelerations and jerks are in the lap duration's time (τ = t·(D/(n·T)); with q = n·T/D,
 * v·q, a·q², j·q³); x, y, s and curvature do not depend on it.
 */
export interface Trajectory {
  /** m, the rows. */
  readonly count: number;
  readonly by: "time" | "length";
  /** D, the lap's duration in the table's time. */
  readonly duration: number;
  /** Time of each row, in [0, D). */
  readonly t: Float64Array;
  /** Arc length from t = 0, in [0, L). */
  readonly s: Float64Array;
  readonly x: Float64Array;
  readonly y: Float64Array;
  readonly vx: Float64Array;
  readonly vy: Float64Array;
  readonly ax: Float64Array;
  readonly ay: Float64Array;
  /** Jerk, the third derivative (at a via point, the next segment's). */
  readonly jx: Float64Array;
  readonly jy: Float64Array;
  /** |v|. */
  readonly speed: Float64Array;
  /** Signed curvature (positive turning left, y up); NaN where the speed is 0 (SPEC: an empty cell). */
  readonly curvature: Float64Array;
}

/** The twelve columns, as the sampler fills them. */
export type TrajectoryColumns = Record<TrajectoryColumn, Float64Array>;

export const MAX_TRAJECTORY_ROWS = 10_000_000;
/** How far a lap's duration may stray from n·T, as a factor either way. */
const DURATION_RATIO_LIMIT = 1e9;

export interface CheckedTrajectoryOptions {
  readonly count: number;
  readonly by: "time" | "length";
  readonly duration: number;
}

/** Checks the options against the contour (whose n·T is the default duration). */
export function checkTrajectoryOptions(data: ContourData, options: unknown): CheckedTrajectoryOptions {
  if (options === null || typeof options !== "object") {
    throw new TypeError(`options must be an object { count, by, duration? }, got ${show(options)}`);
  }
  const { count, by, duration } = options as Record<string, unknown>;
  const rows = `a whole number from 1 to ${MAX_TRAJECTORY_ROWS}`;
  if (typeof count !== "number") throw new TypeError(`count must be ${rows}, got ${show(count)}`);
  if (!Number.isInteger(count) || count < 1 || count > MAX_TRAJECTORY_ROWS) {
    throw new RangeError(`count must be ${rows}, got ${count}`);
  }
  if (by !== "time" && by !== "length") throw new TypeError(`by must be "time" or "length", got ${show(by)}`);
  const period = data.count * data.stepSize;
  if (duration !== undefined) {
    // Within 10^9 of n·T either way, so that q³ (jerks) and every column stay finite.
    const lo = period / DURATION_RATIO_LIMIT;
    const hi = period * DURATION_RATIO_LIMIT;
    const what = `a number of time units per lap from ${lo} to ${hi} (n·T = ${period}, times 1e-9 to 1e9)`;
    if (typeof duration !== "number") throw new TypeError(`duration must be ${what}, got ${show(duration)}`);
    if (!(duration >= lo && duration <= hi)) throw new RangeError(`duration must be ${what}, got ${duration}`);
  }
  return { count, by, duration: duration ?? period };
}

/** Allocates the twelve columns for `rows` rows. */
export function allocateColumns(rows: number): TrajectoryColumns {
  const columns = {} as TrajectoryColumns;
  for (const name of TRAJECTORY_COLUMNS) columns[name] = new Float64Array(rows);
  return columns;
}
/**
 * SPEC.md's trajectory table of one lap: m rows at t_k = k·n·T/m (by time) or at s_k = k·L/m (by
 * length), the lap's end not repeated, as twelve Float64Arrays. Each row's x, y, v, a and j are
 * those of pointAt, velocityAt, accelerationAt and jerkAt to the bit (times q, q², q³ with a
 * duration); s by time is within 1e-10 of lengthAt.
 *
 * @param contour - the contour
 * @param options - count (1 to 10 000 000 rows), by ("time" or "length"), duration (time a lap
 *   takes, > 0; default n·T)
 * @returns the columns, with the options they were sampled with
 * @throws TypeError or RangeError naming the option, the value and the allowed range
 * @example
 * const table = sampleTrajectory(contour, { count: 1000, by: "time", duration: 60 });
 * table.speed[10]; // |v| at t = 10·60/1000 s, with the lap run in a minute
 */
export function sampleTrajectory(contour: Contour, options: TrajectoryOptions): Trajectory {
  const data = checkContour(contour);
  const checked = checkTrajectoryOptions(data, options);
  const columns = allocateColumns(checked.count);
  new TrajectorySampler(data, checked).fill(columns, checked.count);
  return Object.freeze({ count: checked.count, by: checked.by, duration: checked.duration, ...columns });
}
