// docs/format.md's retimed table as CSV and as JSON, written a block of rows at a time as the
// trajectory table is (trajectoryTable.ts): a block sampled into small columns, its numbers
// written as ASCII bytes by writeShortest, one string a block. Empty curvature and a_lat cells
// (a stall) are empty in the CSV and null in the JSON.

import type { Contour } from "../contour/contour.ts";
import type { Generated } from "../build/generate.ts";
import { checkContour } from "../contour/contourData.ts";
import type { RetimeLimits } from "../retime/limits.ts";
import { retime, type SpeedProfile } from "../retime/profile.ts";
import { retimeRecord } from "../retime/record.ts";
import {
  allocateRetimedColumns,
  checkRetimedOptions,
  RETIMED_COLUMNS,
  RetimedSampler,
  type RetimedOptions,
} from "../retime/retimedTable.ts";
import { rowBytes, writeRows } from "./trajectoryTable.ts";

const BLOCK_ROWS = 4096;
const COLUMN_COUNT = RETIMED_COLUMNS.length;

/** The retimed CSV's header line. */
export const RETIMED_CSV_HEADER = RETIMED_COLUMNS.join(",");

function* blocks(profile: SpeedProfile, options: RetimedOptions, json: boolean): Generator<string> {
  const columns = allocateRetimedColumns(Math.min(BLOCK_ROWS, options.count));
  const list = RETIMED_COLUMNS.map((name) => columns[name]);
  const sampler = new RetimedSampler(profile, options);
  const bytes = rowBytes(columns.t.length, COLUMN_COUNT);
  const decoder = new TextDecoder();
  while (sampler.row < options.count) {
    const first = sampler.row;
    const rows = Math.min(columns.t.length, options.count - first);
    sampler.fill(columns, rows);
    const pos = writeRows(list, rows, json, options.count - 1 - first, bytes);
    yield decoder.decode(bytes.subarray(0, pos));
  }
}

/**
 * The retimed table (docs/format.md) as CSV, a block of rows at a time (see trajectoryCSVChunks).
 * The arguments are checked, and the profile computed, at the call.
 *
 * @param contour - the contour
 * @param limits - as retime takes them
 * @param options - count (1 to 10 000 000), by ("time" or "length")
 * @returns the header line, then one string a block
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function retimedCSVChunks(
  contour: Contour,
  limits: RetimeLimits,
  options: RetimedOptions,
): IterableIterator<string> {
  const checked = checkRetimedOptions(options);
  const profile = retime(contour, limits);
  return (function* () {
    yield `${RETIMED_CSV_HEADER}\n`;
    yield* blocks(profile, checked, false);
  })();
}

/**
 * The retimed table as CSV: header `t,s,x,y,vx,vy,ax,ay,speed,curvature,a_long,a_lat`, one
 * line a row, shortest round-trip decimals, curvature and a_lat empty at a stall.
 *
 * @param contour - the contour
 * @param limits - vmax (required), alat, along, adec, grip
 * @param options - count, by
 * @returns the text, ending in a newline
 * @throws TypeError or RangeError naming the value and what is allowed
 * @example
 * const csv = toRetimedCSV(contour, { vmax: 30, alat: 9.81 }, { count: 1000, by: "time" });
 */
export function toRetimedCSV(contour: Contour, limits: RetimeLimits, options: RetimedOptions): string {
  return [...retimedCSVChunks(contour, limits, options)].join("");
}

/**
 * The retimed table as JSON: `{ "formatVersion", "seed", "params", "retime": { the limits
 * given, "lapTime" }, "columns", "rows" }`, null for empty cells.
 *
 * @param result - the result of generate
 * @param limits - as retime takes them
 * @param options - count, by
 * @returns the document, one row a line
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function toRetimedJSON(result: Generated, limits: RetimeLimits, options: RetimedOptions): string {
  if (result === null || typeof result !== "object" || typeof result.seed !== "string") {
    throw new TypeError("result must be the result of generate(params, seed)");
  }
  checkContour(result.contour);
  const checked = checkRetimedOptions(options);
  const profile = retime(result.contour, limits);
  const head = [
    "{",
    `  "formatVersion": ${JSON.stringify(result.formatVersion)},`,
    `  "seed": ${JSON.stringify(result.seed)},`,
    `  "params": ${JSON.stringify(result.params)},`,
    `  "retime": ${JSON.stringify(retimeRecord(profile))},`,
    `  "columns": ${JSON.stringify(RETIMED_COLUMNS)},`,
    `  "rows": [`,
  ];
  return [`${head.join("\n")}\n`, ...blocks(profile, checked, true), "  ]\n}\n"].join("");
}
