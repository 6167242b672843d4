// The trajectory table's shape: its columns, its options and their checks. Apart from the table
// (trajectory.ts) and its sampler (trajectorySampler.ts), which both use it.

import type { ContourData } from "../contour/contourData.ts";
import { checkOptionNames } from "../params/names.ts";
import { show } from "../params/show.ts";

/** docs/format.md's trajectory columns, in order (frozen). */
export const TRAJECTORY_COLUMNS = /* @__PURE__ */ Object.freeze([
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
] as const);

/** One of docs/format.md's trajectory columns. */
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

/** Every option's name: a key not here is refused (names.ts), since it would be ignored. */
const OPTION_NAMES = Object.keys({ count: true, by: true, duration: true } satisfies Record<
  keyof TrajectoryOptions,
  true
>);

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
  checkOptionNames(options, OPTION_NAMES);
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
