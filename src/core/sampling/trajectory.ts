// docs/format.md's trajectory table: one lap sampled by time or by length, twelve columns, each its own
// Float64Array. Rows are filled in order by a resumable sampler, so that the exports can stream
// a table of 10^7 rows through a small buffer while sampleTrajectory fills whole columns.
// How the rows are filled, and how s is integrated by time: trajectorySampler.ts; the columns and
// the options' checks: trajectoryColumns.ts.

import type { Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { allocateColumns, checkTrajectoryOptions, type TrajectoryOptions } from "./trajectoryColumns.ts";
import { TrajectorySampler } from "./trajectorySampler.ts";

export { TRAJECTORY_COLUMNS, type TrajectoryColumn, type TrajectoryOptions } from "./trajectoryColumns.ts";

/**
 * docs/format.md's trajectory table as columns: row k of every column is one sample. Time, velocities,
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
  /** Signed curvature (positive turning left, y up); NaN where the speed is 0 (docs/format.md: an empty cell). */
  readonly curvature: Float64Array;
}

/**
 * docs/format.md's trajectory table of one lap: m rows at t_k = k·n·T/m (by time) or at s_k = k·L/m (by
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
