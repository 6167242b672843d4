// TUMFTM's race trajectory (global_racetrajectory_optimization, export_traj_race.py and its
// Readme): `s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2`, "; " between columns, comment
// lines starting "# " (theirs: a UUID, the ggv file's hash, then the header written by
// np.savetxt), rows evenly spaced in s and closed as theirs is (traj_race_cl: the first row
// again at the end, its s set to the lap's length L). Their heading convention
// (trajectory_planning_helpers' calc_head_curv_an, normalize_psi): psi = atan2(dy, dx) − π/2,
// zero pointing north (+y), in [−π, π). kappa is signed (positive turning left), vx the speed,
// and ax as their calc_ax_profile gives it: constant from a row to the next,
// (vx_{i+1}² − vx_i²) / (2·Δs), the closing row's the first's. Numbers are the shortest
// round-trip decimals (theirs are %.7f: readers take both).

import type { Contour, RetimeLimits } from "../core/index.ts";
import { tumHeading } from "./angles.ts";
import { lapRows, type Placement } from "./lap.ts";
import { shortest } from "./numbers.ts";

/** TUMFTM's header line (after "# "). */
export const TUM_HEADER = "s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2";

/**
 * The retimed lap as TUMFTM's race trajectory CSV: m rows evenly spaced in arc length and the
 * first again at s = L.
 *
 * @param contour - the contour
 * @param limits - the retiming limits (vmax required)
 * @param options - count (rows before the closing one), scale, origin
 * @returns the text
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function toTumRaceline(contour: Contour, limits: RetimeLimits, options: { count: number } & Placement): string {
  const rows = lapRows(contour, { ...options, limits, by: "length" });
  const m = rows.count;
  const lines = [
    `# quintic-loops retimed lap: ${JSON.stringify(limits)}, lap time ${shortest(rows.lapTime)} s`,
    `# ${m} rows evenly spaced in s, then the first again at s = L (closed)`,
    `# ${TUM_HEADER}`,
  ];
  const ax = new Float64Array(m);
  for (let k = 0; k < m; k++) {
    const j = (k + 1) % m;
    const ds = (j === 0 ? rows.length : rows.s[j]) - rows.s[k];
    ax[k] = ds > 0 ? (rows.speed[j] * rows.speed[j] - rows.speed[k] * rows.speed[k]) / (2 * ds) : 0;
  }
  for (let k = 0; k <= m; k++) {
    const r = k % m;
    const psi = tumHeading(rows.vx[r], rows.vy[r]);
    const kappa = rows.curvature[r] === rows.curvature[r] ? rows.curvature[r] : 0;
    const s = k === m ? rows.length : rows.s[r];
    lines.push([s, rows.x[r], rows.y[r], psi, kappa, rows.speed[r], ax[r]].map(shortest).join("; "));
  }
  return `${lines.join("\n")}\n`;
}
