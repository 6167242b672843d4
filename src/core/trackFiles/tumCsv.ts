// The TUM / f1tenth centre-line CSV: the input of TUMFTM's global_racetrajectory_optimization
// (inputs/tracks/*.csv, read by np.loadtxt(comments='#', delimiter=',')) and of the f1tenth
// racetracks. The header `# x_m,y_m,w_tr_right_m,w_tr_left_m`, a second `#` line saying where the
// rows begin, then one row per Δs of arc length from the track's start pose; the loop is not closed
// by a repeated row (the optimizer closes it itself).

import { trackEdges } from "../track/edges.ts";
import type { TrackLoop } from "../track/handTrack.ts";
import { exactNumber } from "../export/exactNumber.ts";
import { checkGeneratedTrack, checkOptionNames, commentSeed, numberOption } from "./common.ts";

/** The default Δs in metres; coarser for a long track so that the file has at most DEFAULT_ROWS rows. */
export const TUM_DEFAULT_DS = 1;
export const TUM_DEFAULT_ROWS = 10_000;
/** Rows at most. */
export const TUM_MAX_ROWS = 1_000_000;

/** toTumCSV's options: the unit scale and the step between rows. */
export interface TumCSVOptions {
  /** Metres per world unit (default 1). */
  scale?: number;
  /** The step between rows along the centre line, in metres (default 1, or L/10 000 when larger). */
  ds?: number;
}

/**
 * The track's centre line for TUMFTM's optimizer and the f1tenth tools.
 * Rows: N = ⌈L/Δs⌉ (at least 3) points evenly spaced in arc length, the step L/N ≤ Δs, the first at
 * the track's start pose; x_m, y_m = the point × scale, w_tr_right_m = w_tr_left_m = w/2 × scale.
 * @param generated - the result of generateTrack
 * @param options - scale (metres per world unit, default 1), ds (metres)
 * @returns the text, ending in a newline
 * @throws TypeError or RangeError naming a bad option, its value and its range
 * @example
 * toTumCSV(generateTrack({}, "misty-heron-42", { width: 20, gap: 10 }), { scale: 0.1, ds: 0.5 });
 */
export function toTumCSV(generated: TrackLoop, options?: TumCSVOptions): string {
  const g = checkGeneratedTrack(generated, "toTumCSV");
  const o = checkOptionNames("toTumCSV", options, ["scale", "ds"]);
  const scale = numberOption("scale", o.scale, 1, 1e9, "metres per world unit");
  const length = g.contour.length * scale;
  const ds = numberOption("ds", o.ds, Math.max(TUM_DEFAULT_DS, length / TUM_DEFAULT_ROWS), 1e9, "metres");
  const rows = Math.max(3, Math.ceil(length / ds));
  if (!(rows <= TUM_MAX_ROWS)) {
    throw new RangeError(
      `ds = ${ds} m gives ${rows} rows along a track of ${exactNumber(length)} m, more than the ${TUM_MAX_ROWS} allowed: use ds ≥ ${exactNumber(length / TUM_MAX_ROWS)}`,
    );
  }
  const { track } = g;
  const edges = trackEdges(g.contour, track.width, rows, track.start.s);
  const half = exactNumber(0.5 * track.width * scale);
  const lines = [
    "# x_m,y_m,w_tr_right_m,w_tr_left_m",
    `# quintic-loops track ${commentSeed(g.seed)}: begins at the start pose (s = ${exactNumber(track.start.s)} of ${exactNumber(g.contour.length)} world units, heading ${exactNumber(track.start.dx)},${exactNumber(track.start.dy)}), ${rows} rows ${exactNumber(length / rows)} m apart, ${exactNumber(scale)} m per world unit; the last row joins the first`,
  ];
  for (let k = 0; k < rows; k++) {
    lines.push(
      `${exactNumber(edges.centre[2 * k] * scale)},${exactNumber(edges.centre[2 * k + 1] * scale)},${half},${half}`,
    );
  }
  return `${lines.join("\n")}\n`;
}
