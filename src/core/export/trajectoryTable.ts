// docs/format.md's trajectory table as CSV and as JSON, written a block of rows at a time: a block is
// sampled into small columns, its numbers written as ASCII bytes (writeShortest: String(v)'s
// digits without a string per number), and the bytes decoded into one string per block. So a
// table of 10^7 rows streams through a few MB, and the whole-string forms are those blocks
// joined. An empty curvature (speed 0) is an empty CSV cell and a JSON null.

import type { Contour } from "../contour/contour.ts";
import { checkContour, type ContourData } from "../contour/contourData.ts";
import type { Generated } from "../build/generate.ts";
import {
  allocateColumns,
  checkTrajectoryOptions,
  TRAJECTORY_COLUMNS,
  type CheckedTrajectoryOptions,
  type TrajectoryOptions,
} from "../sampling/trajectoryColumns.ts";
import { TrajectorySampler } from "../sampling/trajectorySampler.ts";
import { show } from "../params/show.ts";
import { MAX_NUMBER_BYTES, writeShortest } from "./shortestDecimal.ts";

/** Rows a block: its columns and bytes stay in cache, and a string is one block's text. */
const BLOCK_ROWS = 4096;
const COLUMN_COUNT = TRAJECTORY_COLUMNS.length;

// The rows of a block, written as bytes, for this table and the retimed one: the numbers by the
// shortest-decimal writer, commas between, and for JSON each row an indented array with a comma
// after all but the table's last. A NaN cell (no value: a stall's curvature) is empty in CSV,
// null in JSON. One loop on both tables' hot path, with no allocation a row.
const COMMA = 44;
const NEWLINE = 10;

/** Bytes that `rows` rows of `columns` numbers can take: each number, its comma, "    [", "],\n", or null. */
export function rowBytes(rows: number, columns: number): Uint8Array {
  return new Uint8Array(rows * (columns * (MAX_NUMBER_BYTES + 5) + 8));
}

/**
 * Writes rows 0 … rows − 1 of the columns into `bytes` from 0; returns the end.
 * @param last - the index in this block of the table's last row (no comma after it in JSON), or −1
 */
export function writeRows(
  list: readonly Float64Array[],
  rows: number,
  json: boolean,
  last: number,
  bytes: Uint8Array,
): number {
  const columns = list.length;
  let pos = 0;
  for (let j = 0; j < rows; j++) {
    if (json) {
      for (let b = 0; b < 4; b++) bytes[pos++] = 32;
      bytes[pos++] = 91; // [
    }
    for (let c = 0; c < columns; c++) {
      const v = list[c][j];
      if (v === v) pos = writeShortest(v, bytes, pos);
      else if (json) {
        bytes[pos++] = 110; // null
        bytes[pos++] = 117;
        bytes[pos++] = 108;
        bytes[pos++] = 108;
      }
      if (c < columns - 1) bytes[pos++] = COMMA;
    }
    if (json) {
      bytes[pos++] = 93; // ]
      if (j !== last) bytes[pos++] = COMMA;
    }
    bytes[pos++] = NEWLINE;
  }
  return pos;
}

/** The CSV's header line (docs/format.md's columns, in order). */
export const TRAJECTORY_CSV_HEADER = TRAJECTORY_COLUMNS.join(",");

type Style = "csv" | "json";

function* blocks(data: ContourData, options: CheckedTrajectoryOptions, style: Style): Generator<string> {
  const columns = allocateColumns(Math.min(BLOCK_ROWS, options.count));
  const list = TRAJECTORY_COLUMNS.map((name) => columns[name]);
  const sampler = new TrajectorySampler(data, options);
  const bytes = rowBytes(columns.t.length, COLUMN_COUNT);
  const decoder = new TextDecoder();
  const json = style === "json";
  while (sampler.row < options.count) {
    const first = sampler.row;
    const rows = Math.min(columns.t.length, options.count - first);
    sampler.fill(columns, rows);
    const pos = writeRows(list, rows, json, options.count - 1 - first, bytes);
    yield decoder.decode(bytes.subarray(0, pos));
  }
}

function* csvChunks(data: ContourData, options: CheckedTrajectoryOptions): Generator<string> {
  yield `${TRAJECTORY_CSV_HEADER}\n`;
  yield* blocks(data, options, "csv");
}

function* jsonChunks(result: Generated, options: CheckedTrajectoryOptions): Generator<string> {
  const head = [
    "{",
    `  "formatVersion": ${JSON.stringify(result.formatVersion)},`,
    `  "seed": ${JSON.stringify(result.seed)},`,
    `  "params": ${JSON.stringify(result.params)},`,
    `  "columns": ${JSON.stringify(TRAJECTORY_COLUMNS)},`,
    `  "rows": [`,
  ];
  yield `${head.join("\n")}\n`;
  yield* blocks(checkContour(result.contour), options, "json");
  yield "  ]\n}\n";
}

/**
 * The contour of a Generated result, or (deprecated through 0.x) a contour given as it is: the
 * CSV needs nothing else, but every table export takes a Generated, as the JSON must.
 */
function contourOfTable(source: unknown): ContourData {
  const r = source as Partial<Generated> | null;
  if (r !== null && typeof r === "object" && "contour" in r && typeof r.seed === "string")
    return checkContour(r.contour);
  try {
    return checkContour(source);
  } catch {
    throw new TypeError(
      `result must be the result of generate(params, seed) (or, deprecated, a contour), got ${show(source)}`,
    );
  }
}

function checkGenerated(result: unknown): Generated {
  const r = result as Generated | null;
  if (r === null || typeof r !== "object" || typeof r.seed !== "string" || typeof r.params !== "object") {
    throw new TypeError("result must be the result of generate(params, seed)");
  }
  try {
    checkContour(r.contour);
  } catch {
    throw new TypeError("result must be the result of generate(params, seed)");
  }
  return r;
}

/**
 * The trajectory table (docs/format.md) as CSV, a piece at a time: the header line, then one
 * string for each block of rows. For tables too long for one string (engines cap a string near
 * 2^29 characters, about 2·10^6 rows here): `new Blob([...chunks])` in a browser, a stream in
 * Node. The arguments are checked at the call, not at the first chunk.
 *
 * @param result - the result of generate (its contour), as toTrajectoryJSON takes it. A Contour
 *   is still accepted through 0.x, but deprecated: pass the Generated result.
 * @param options - count, by and duration, as sampleTrajectory takes them
 * @returns the chunks in order; joined, they are toTrajectoryCSV's text
 * @throws TypeError or RangeError naming the option, the value and the allowed range
 * @example
 * const loop = generate({}, "misty-heron-42");
 * const file = new Blob([...trajectoryCSVChunks(loop, { count: 5e6, by: "time" })], { type: "text/csv" });
 */
export function trajectoryCSVChunks(result: Generated | Contour, options: TrajectoryOptions): IterableIterator<string> {
  const data = contourOfTable(result);
  return csvChunks(data, checkTrajectoryOptions(data, options));
}

/**
 * The trajectory table (docs/format.md) as CSV: the header
 * `t,s,x,y,vx,vy,ax,ay,jx,jy,speed,curvature`, one line a row, each number the shortest decimal
 * that reads back to the same double, the curvature cell empty where the speed is 0.
 *
 * @param result - the result of generate (its contour), as toTrajectoryJSON takes it. A Contour
 *   is still accepted through 0.x, but deprecated: pass the Generated result.
 * @param options - count (1 to 10 000 000 rows), by ("time" or "length"), duration (a lap's time,
 *   default n·T)
 * @returns the text, ending in a newline
 * @throws TypeError or RangeError naming the option, the value and the allowed range
 * @example
 * const loop = generate({}, "misty-heron-42");
 * const csv = toTrajectoryCSV(loop, { count: 1000, by: "length" }); // evenly spaced by arc length
 */
export function toTrajectoryCSV(result: Generated | Contour, options: TrajectoryOptions): string {
  return [...trajectoryCSVChunks(result, options)].join("");
}

/**
 * The trajectory table as JSON, a piece at a time (see trajectoryCSVChunks).
 *
 * @param result - the result of generate (its contour, seed, params and format version)
 * @param options - count, by and duration, as sampleTrajectory takes them
 * @returns the chunks in order; joined, they are toTrajectoryJSON's text
 * @throws TypeError or RangeError naming the option, the value and the allowed range
 */
export function trajectoryJSONChunks(result: Generated, options: TrajectoryOptions): IterableIterator<string> {
  const checked = checkGenerated(result);
  return jsonChunks(checked, checkTrajectoryOptions(checkContour(checked.contour), options));
}

/**
 * The trajectory table (docs/format.md) as JSON: `{ "formatVersion", "seed", "params", "columns",
 * "rows" }`, one array of twelve numbers a row in the columns' order, null for an empty curvature
 * (speed 0). Numbers as in the CSV, so both read back to the same doubles.
 *
 * @param result - the result of generate (its contour, seed, params and format version)
 * @param options - count (1 to 10 000 000 rows), by ("time" or "length"), duration (a lap's time,
 *   default n·T)
 * @returns the document, one row a line, ending in a newline
 * @throws TypeError or RangeError naming the option, the value and the allowed range
 * @example
 * const doc = JSON.parse(toTrajectoryJSON(generate({}, "misty-heron-42"), { count: 100, by: "time" }));
 * doc.rows[0][doc.columns.indexOf("speed")]; // |v| at t = 0
 */
export function toTrajectoryJSON(result: Generated, options: TrajectoryOptions): string {
  return [...trajectoryJSONChunks(result, options)].join("");
}
