// The Crazyflie's piecewise polynomial trajectory: the CSV that crazyswarm's uav_trajectory.py
// reads (np.loadtxt, one header line skipped, 33 columns) and the firmware's upload_trajectory
// takes: `duration,x^0,…,x^7,y^0,…,y^7,z^0,…,z^7,yaw^0,…,yaw^7`, one row a piece, each
// polynomial in the piece's own time τ ∈ [0, duration], lowest power first.
//
// The pieces are the loop's own segments: segment i's quintic x(u) = Σ c_k·u^k (u ∈ [0, T]), run
// in a lap duration D (each piece D/n, q = n·T/D, u = q·τ) and a unit scale σ about an origin o:
// x^0 = σ·(c_0 − o_x), x^k = σ·c_k·q^k (q^k by k − 1 products: a few units in the last place),
// x^6 = x^7 = 0; z a constant height. Yaw is 0, or along the tangent: ψ = atan2(ẏ, ẋ), unwrapped
// along the lap (it ends 2π·(turns) from where it starts), fitted in each piece by the degree-7
// polynomial through ψ at the 8 Chebyshev–Lobatto points of the piece (so the fit is exact and
// continuous at the pieces' ends); its error is measured against atan2 at 256 points a piece
// and reported (yawError), not bounded a priori (a stall, where the tangent turns in no time,
// makes it large, and the report says so).
//
// The firmware's trajectory memory holds about 31 pieces of this size (crazyswarm#87): a lap of
// more pieces is also written as files of at most `maxPieces` pieces, uploaded one after another.

import type { Contour } from "../core/index.ts";
import { show } from "../core/internal.ts";
import { heading, unwrapNear } from "./angles.ts";
import { checkPlacement, type Placement } from "./lap.ts";
import { shortest } from "./numbers.ts";

/** How to write the Crazyflie file. */
export interface CrazyflieOptions extends Placement {
  /** D, the lap's duration in seconds (> 0); default n·T. */
  duration?: number;
  /** z, the constant height (default 1, in the robot's unit). */
  height?: number;
  /** "zero" (default) or "tangent": yaw along the direction of travel, fitted. */
  yaw?: "zero" | "tangent";
  /** Pieces a file holds at most (default 31, the firmware's memory). */
  maxPieces?: number;
}

/** The Crazyflie files of a lap. */
export interface CrazyflieExport {
  /** The whole lap, one file. */
  csv: string;
  /** The lap in files of at most maxPieces pieces (one file when it fits). */
  files: string[];
  pieceCount: number;
  /** The yaw fit's largest error against atan2 (radians, measured at 256 points a piece); 0 for "zero". */
  yawError: number;
  /** When the lap has more pieces than a file holds, what to do; null otherwise. */
  note: string | null;
}

const AXES = ["x", "y", "z", "yaw"];
/** The header line: `duration,x^0,…,yaw^7`, as crazyswarm's example files (figure8_smooth.csv) have it. */
export const CRAZYFLIE_HEADER = [
  "duration",
  ...AXES.flatMap((a) => [0, 1, 2, 3, 4, 5, 6, 7].map((k) => `${a}^${k}`)),
].join(",");
export const CRAZYFLIE_PIECES = 31;

/**
 * The 8 Chebyshev–Lobatto points of [0, 1], 0.5·(1 − cos(jπ/7)), written out: Math.cos need not
 * round alike in every engine, and every fitted piece depends on these bits.
 */
export const NODES: readonly number[] = Object.freeze([
  0, 0.04951556604879043, 0.1882550990706332, 0.3887395330218428, 0.6112604669781572, 0.8117449009293667,
  0.9504844339512095, 1,
]);

/** NODES[j]^k by repeated products (`**` is not correctly rounded in V8, nor alike across engines). */
const VANDERMONDE: readonly (readonly number[])[] = NODES.map((x) => {
  const row = [1];
  for (let k = 1; k < 8; k++) row.push(row[k - 1] * x);
  return row;
});

/** The monomial coefficients on [0, 1] of the degree-7 polynomial through (NODES[j], values[j]). */
export function interpolate(values: number[]): number[] {
  // Vandermonde by Gaussian elimination with partial pivoting (8×8, condition ~1e4 on [0, 1]).
  const A = VANDERMONDE.map((row, j) => [...row, values[j]]);
  for (let c = 0; c < 8; c++) {
    let p = c;
    for (let r = c + 1; r < 8; r++) if (Math.abs(A[r][c]) > Math.abs(A[p][c])) p = r;
    [A[c], A[p]] = [A[p], A[c]];
    for (let r = c + 1; r < 8; r++) {
      const f = A[r][c] / A[c][c];
      for (let k = c; k <= 8; k++) A[r][k] -= f * A[c][k];
    }
  }
  const a = new Array<number>(8).fill(0);
  for (let r = 7; r >= 0; r--) {
    let sum = A[r][8];
    for (let k = r + 1; k < 8; k++) sum -= A[r][k] * a[k];
    a[r] = sum / A[r][r];
  }
  return a;
}

export function horner(c: readonly number[], x: number): number {
  let v = 0;
  for (let k = c.length - 1; k >= 0; k--) v = v * x + c[k];
  return v;
}

function checkOptions(contour: Contour, o: CrazyflieOptions) {
  if (o === null || typeof o !== "object") throw new TypeError(`options must be an object, got ${show(o)}`);
  const D = o.duration ?? contour.period;
  if (typeof D !== "number" || !(D > 0) || !Number.isFinite(D)) {
    throw new RangeError(`duration must be a finite number of seconds above 0, got ${show(o.duration)}`);
  }
  const height = o.height ?? 1;
  if (typeof height !== "number" || !Number.isFinite(height)) {
    throw new TypeError(`height must be a finite number, got ${show(o.height)}`);
  }
  const yaw = o.yaw ?? "zero";
  if (yaw !== "zero" && yaw !== "tangent") throw new TypeError(`yaw must be "zero" or "tangent", got ${show(o.yaw)}`);
  const maxPieces = o.maxPieces ?? CRAZYFLIE_PIECES;
  if (!Number.isInteger(maxPieces) || maxPieces < 1) {
    throw new RangeError(`maxPieces must be a whole number from 1 up, got ${show(o.maxPieces)}`);
  }
  return { D, height, yaw, maxPieces, ...checkPlacement(o) };
}

/**
 * The loop as the Crazyflie's piecewise polynomial trajectory (crazyswarm's uav_trajectory.py
 * format): one piece a segment, the loop's own quintics rescaled to the lap duration and scale.
 *
 * @param contour - the contour
 * @param options - duration (s), scale, origin, height, yaw ("zero" or "tangent"), maxPieces
 * @returns the CSV, the files of at most maxPieces pieces, the yaw fit's error and the note
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function toCrazyflieCSV(contour: Contour, options: CrazyflieOptions = {}): CrazyflieExport {
  const { D, height, yaw, maxPieces, scale, ox, oy } = checkOptions(contour, options);
  const n = contour.viaPointCount;
  const d = D / n;
  const q = contour.period / D;
  const qk = [1];
  for (let k = 1; k <= 5; k++) qk.push(qk[k - 1] * q);
  const dk = [1];
  for (let k = 1; k <= 7; k++) dk.push(dk[k - 1] * d);
  const rows: string[] = [];
  let yawError = 0;
  let last = 0;
  for (let i = 0; i < n; i++) {
    const c = contour.segmentCoefficients(i);
    const px = c.x.map((v, k) => (k === 0 ? (v - ox) * scale : v * qk[k] * scale));
    const py = c.y.map((v, k) => (k === 0 ? (v - oy) * scale : v * qk[k] * scale));
    px.push(0, 0);
    py.push(0, 0);
    let pyaw = new Array<number>(8).fill(0);
    if (yaw === "tangent") {
      const dx = px.slice(1).map((v, k) => (k + 1) * v);
      const dy = py.slice(1).map((v, k) => (k + 1) * v);
      const psiAt = (tau: number, near: number) => unwrapNear(heading(horner(dx, tau), horner(dy, tau)), near);
      const values: number[] = [];
      for (const x of NODES) {
        last = psiAt(x * d, last);
        values.push(last);
      }
      const a = interpolate(values);
      pyaw = a.map((v, k) => v / dk[k]);
      let near = values[0];
      for (let j = 0; j <= 256; j++) {
        const tau = (j / 256) * d;
        near = psiAt(tau, near);
        yawError = Math.max(yawError, Math.abs(horner(pyaw, tau) - near));
      }
    }
    const pz = [height, 0, 0, 0, 0, 0, 0, 0];
    rows.push([d, ...px, ...py, ...pz, ...pyaw].map(shortest).join(","));
  }
  const file = (part: string[]) => `${CRAZYFLIE_HEADER}\n${part.join("\n")}\n`;
  const files: string[] = [];
  for (let k = 0; k < rows.length; k += maxPieces) files.push(file(rows.slice(k, k + maxPieces)));
  const note =
    n > maxPieces
      ? `this lap has ${n} pieces and a Crazyflie's trajectory memory holds about ${maxPieces} (crazyswarm#87): upload it as the ${files.length} files of at most ${maxPieces} pieces, one after another, or use fewer via points`
      : null;
  return { csv: file(rows), files, pieceCount: n, yawError, note };
}
