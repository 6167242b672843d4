// docs/format.md's retimed table: one retimed lap sampled evenly in retimed time or in arc length, with
// the columns t, s, x, y, vx, vy, ax, ay, speed, curvature, a_long, a_lat (a = a_long·T̂ +
// a_lat·N̂, N̂ the left normal). Rows are filled in order by a resumable sampler, like the
// trajectory table's, so that the exports stream it in blocks; rows in order walk the spans
// without a search.

import type { Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { show } from "../params/show.ts";
import type { RetimeLimits } from "./limits.ts";
import { retime, type SpeedProfile } from "./profile.ts";
import { profileReader } from "./record.ts";
import type { ProfileReader } from "./profileReader.ts";
import { RowGeometry } from "./rowGeometry.ts";
import { BRAKING, LATERAL, THROTTLE } from "./spans.ts";

/** docs/format.md's retimed columns, in order. */
export const RETIMED_COLUMNS = /* @__PURE__ */ Object.freeze([
  "t",
  "s",
  "x",
  "y",
  "vx",
  "vy",
  "ax",
  "ay",
  "speed",
  "curvature",
  "a_long",
  "a_lat",
] as const);
/** One of docs/format.md's retimed columns. */
export type RetimedColumn = (typeof RETIMED_COLUMNS)[number];
export type RetimedColumns = Record<RetimedColumn, Float64Array>;

/** How to sample a retimed table. */
export interface RetimedOptions {
  /** m, the rows: 1 to 10 000 000. */
  count: number;
  /** Rows at t_k = k·lapTime/m ("time") or at s_k = k·L/m ("length"). */
  by: "time" | "length";
}

/** A retimed lap as columns; curvature and a_lat are NaN at a stall (empty cells in a file). */
export interface RetimedTable extends RetimedColumns {
  readonly count: number;
  readonly by: "time" | "length";
  readonly lapTime: number;
}

const MAX_ROWS = 10_000_000;

export function checkRetimedOptions(options: unknown): RetimedOptions {
  if (options === null || typeof options !== "object") {
    throw new TypeError(`options must be an object { count, by }, got ${show(options)}`);
  }
  const { count, by } = options as Record<string, unknown>;
  const rows = `a whole number from 1 to ${MAX_ROWS}`;
  if (typeof count !== "number") throw new TypeError(`count must be ${rows}, got ${show(count)}`);
  if (!Number.isInteger(count) || count < 1 || count > MAX_ROWS)
    throw new RangeError(`count must be ${rows}, got ${count}`);
  if (by !== "time" && by !== "length") throw new TypeError(`by must be "time" or "length", got ${show(by)}`);
  return { count, by };
}

export function allocateRetimedColumns(rows: number): RetimedColumns {
  const columns = {} as RetimedColumns;
  for (const name of RETIMED_COLUMNS) columns[name] = new Float64Array(rows);
  return columns;
}

/** Fills a retimed table's rows in order, a batch at a time. */
export class RetimedSampler {
  row = 0;
  private span = 0;
  private readonly reader: ProfileReader;
  private readonly g = new RowGeometry();

  constructor(
    readonly profile: SpeedProfile,
    readonly options: RetimedOptions,
  ) {
    this.reader = profileReader(profile);
  }

  /** Rows row … row + rows − 1 into columns[·][0 … rows − 1]. */
  fill(columns: RetimedColumns, rows: number): void {
    const { reader, g, options } = this;
    const { spans, limits, data } = reader;
    const lap = this.profile.lapTime;
    const L = this.profile.length;
    const m = options.count;
    const last = spans.count - 1;
    for (let j = 0; j < rows; j++) {
      const k = this.row + j;
      let s: number;
      let v: number;
      let t: number;
      if (options.by === "time") {
        t = (k * lap) / m;
        while (this.span < last && spans.t0[this.span + 1] <= t) this.span++;
        v = reader.lengthAtTime(this.span, t);
        s = reader.s;
      } else {
        s = (k * L) / m;
        while (this.span < last && spans.s0[this.span + 1] <= s) this.span++;
        reader.place(this.span, s);
        v = Math.sqrt(reader.squaredSpeed(this.span, s));
        t = reader.timeAt(this.span, s, v);
      }
      const kind = spans.kind[this.span];
      g.at(data.coef, reader.at.segment, reader.at.w);
      // The friction ellipse at full grip: what the lateral part leaves of the limit.
      const grip = reader.ellipse && g.curvature === g.curvature ? (v * v * g.curvature) / limits.alat : 0;
      const share = reader.ellipse ? Math.sqrt(Math.max(0, 1 - grip * grip)) : 1;
      const aLong =
        kind === THROTTLE
          ? limits.along * share
          : kind === BRAKING
            ? -limits.adec * share
            : kind === LATERAL
              ? limits.alat * g.lateralSlope
              : 0;
      const aLat = g.stall ? NaN : v * v * g.curvature;
      // The left normal N̂ = (−T̂y, T̂x); at a stall only a_long acts.
      const lat = g.stall ? 0 : aLat;
      columns.t[j] = t;
      columns.s[j] = s;
      columns.x[j] = g.x;
      columns.y[j] = g.y;
      columns.vx[j] = v * g.tx;
      columns.vy[j] = v * g.ty;
      columns.ax[j] = aLong * g.tx - lat * g.ty;
      columns.ay[j] = aLong * g.ty + lat * g.tx;
      columns.speed[j] = v;
      columns.curvature[j] = g.curvature;
      columns.a_long[j] = aLong;
      columns.a_lat[j] = aLat;
    }
    this.row += rows;
  }
}

/**
 * docs/format.md's retimed table of a loop: m rows evenly spaced in retimed time (or in arc length) of
 * the lap driven as fast as the limits allow, twelve Float64Arrays.
 *
 * @param contour - the contour
 * @param limits - as retime takes them
 * @param options - count (1 to 10 000 000 rows), by ("time" or "length")
 * @returns the columns, with the lap time
 * @throws TypeError or RangeError naming the value and what is allowed
 * @example
 * const table = sampleRetimed(contour, { vmax: 30, alat: 9.81, along: 3 }, { count: 1000, by: "time" });
 * table.speed[500]; // v half way through the retimed lap
 */
export function sampleRetimed(contour: Contour, limits: RetimeLimits, options: RetimedOptions): RetimedTable {
  checkContour(contour);
  const checked = checkRetimedOptions(options);
  const profile = retime(contour, limits);
  return sampleProfile(profile, checked);
}

/** sampleRetimed from a profile already computed. */
export function sampleProfile(profile: SpeedProfile, options: RetimedOptions): RetimedTable {
  const checked = checkRetimedOptions(options);
  const columns = allocateRetimedColumns(checked.count);
  new RetimedSampler(profile, checked).fill(columns, checked.count);
  return Object.freeze({ count: checked.count, by: checked.by, lapTime: profile.lapTime, ...columns });
}
