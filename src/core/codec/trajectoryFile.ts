// The app's own trajectory table (toTrajectoryJSON's `{ formatVersion, seed, params, columns,
// rows }`) read as the loop it was sampled from. It names the seed and the parameters but holds
// no via points, so it stands for the seed's own loop only: that loop is generated again and the
// table's rows are compared with it, position at arc length s (neither is rescaled by the lap
// duration). A loop edited by hand differs from the seed's somewhere, and from there on every
// row's s or position differs too (s is measured from t = 0), so the last row checked is the last.

import { generate } from "../build/generate.ts";
import type { Contour } from "../contour/contour.ts";
import type { ContourParams } from "../params/params.ts";
import { TRAJECTORY_COLUMNS } from "../sampling/trajectoryColumns.ts";

/** Rows compared with the regenerated loop: all of a short table, evenly spread (and the last) beyond. */
const CHECKED_ROWS = 4096;
/**
 * Agreement asked of a row: the arc-length inverse is good to about 1e-10·L (README), so 1e-8 of
 * the length, and 1e-7 of the loop's size for short loops: far above rounding, far below an edit.
 */
const LENGTH_TOLERANCE = 1e-8;
const SIZE_TOLERANCE = 1e-7;

/** The sentence an edited loop's table gets: it cannot say which via points were moved. */
export const EDITED_TABLE =
  "this is a trajectory table of an edited loop: open its JSON export (Export JSON) to get the loop back";

/** Whether the parsed root looks like a trajectory table (it has the table's columns and rows). */
export function isTrajectoryTable(root: Record<string, unknown>): boolean {
  return !Object.hasOwn(root, "format") && Object.hasOwn(root, "columns") && Object.hasOwn(root, "rows");
}

/**
 * Why the table's rows cannot be the seed's own loop for these parameters, or null when every
 * row checked lies on it. Never throws on what the file holds.
 */
export function trajectoryTableProblem(
  root: Record<string, unknown>,
  params: ContourParams,
  seed: string,
): string | null {
  const columns = root.columns;
  const expected = TRAJECTORY_COLUMNS as readonly string[];
  if (!Array.isArray(columns) || columns.length !== expected.length || columns.some((c, i) => c !== expected[i])) {
    return `the trajectory table's columns must be ${expected.join(", ")}`;
  }
  const rows = root.rows;
  if (!Array.isArray(rows) || rows.length === 0) return "the trajectory table has no rows";
  const S = expected.indexOf("s"),
    X = expected.indexOf("x"),
    Y = expected.indexOf("y");
  const { contour } = generate({ ...params, randPointCount: 0 }, seed);
  const box = contour.bounds;
  const size = Math.max(box.maxX - box.minX, box.maxY - box.minY, 1);
  const tolerance = LENGTH_TOLERANCE * contour.length + SIZE_TOLERANCE * size;
  const at = new Float64Array(2);
  const stride = Math.max(1, Math.floor(rows.length / CHECKED_ROWS));
  for (let k = 0; k < rows.length; k += stride) {
    const problem = rowProblem(rows, k, contour, S, X, Y, at, tolerance);
    if (problem !== null) return problem;
  }
  const last = rows.length - 1;
  return last % stride === 0 ? null : rowProblem(rows, last, contour, S, X, Y, at, tolerance);
}

function rowProblem(
  rows: unknown[],
  k: number,
  contour: Contour,
  S: number,
  X: number,
  Y: number,
  at: Float64Array,
  tolerance: number,
): string | null {
  const row = rows[k];
  if (!Array.isArray(row) || row.length !== TRAJECTORY_COLUMNS.length) {
    return `the trajectory table's row ${k} must hold ${TRAJECTORY_COLUMNS.length} numbers`;
  }
  const s = row[S],
    x = row[X],
    y = row[Y];
  if (typeof s !== "number" || typeof x !== "number" || typeof y !== "number") {
    return `the trajectory table's row ${k} must hold numbers for s, x and y`;
  }
  if (!(s >= 0 && s <= contour.length + tolerance)) return EDITED_TABLE;
  contour.writePointAtLength(s, at, 0);
  const off = Math.abs(at[0] - x) + Math.abs(at[1] - y);
  return off <= tolerance ? null : EDITED_TABLE;
}
