// The retimed lap as the Crazyflie's piecewise polynomial trajectory (crazyflie.ts's format:
// `duration,x^0,…,x^7,y^0,…,y^7,z^0,…,z^7,yaw^0,…,yaw^7`, each polynomial in the piece's own
// time τ ∈ [0, duration]). The retimed position is no polynomial in time (its acceleration jumps
// where a phase ends), so it is fitted: the lap is cut where the phases change (core's profile),
// and each piece is the degree-7 polynomial through the retimed position at the 8 Chebyshev–
// Lobatto points of its time span (exact and continuous at the pieces' ends), halved until its
// error, measured against the retimed position at 64 points a piece, is within the tolerance.
// The fit's errors in position and in velocity (the polynomial's derivative against the
// retimed velocity) are reported, measured, not bounded a priori. Yaw: 0, or the tangent's
// heading fitted the same way (crazyflie.ts's convention, unwrapped along the lap).

import { retime, type Contour, type RetimeLimits } from "../core/index.ts";
import { show } from "../core/internal.ts";
import { heading, unwrapNear } from "./angles.ts";
import { CRAZYFLIE_HEADER, CRAZYFLIE_PIECES, NODES, horner, interpolate, type CrazyflieOptions } from "./crazyflie.ts";
import { checkPlacement } from "./lap.ts";
import { shortest } from "./numbers.ts";

/** How to fit the retimed lap: the Crazyflie file's options (its duration is the lap's own) and the tolerance. */
export interface RetimedCrazyflieOptions extends Omit<CrazyflieOptions, "duration"> {
  /** The largest position error a piece may have, in the robot's unit (> 0); default 1e-6 of the loop's size. */
  tolerance?: number;
}

/** The retimed Crazyflie files and what the fit achieved. */
export interface RetimedCrazyflieExport {
  csv: string;
  files: string[];
  pieceCount: number;
  /** The retimed lap time: the pieces' durations add up to it. */
  lapTime: number;
  /** The fit's largest position error (robot units), measured at 64 points a piece. */
  fitError: number;
  /** The fit's largest velocity error (robot units per second), at the same points. */
  velocityError: number;
  /** The yaw fit's largest error (radians); 0 for "zero". */
  yawError: number;
  note: string | null;
}

const CHECKS = 64;
const distance = (dx: number, dy: number) => Math.sqrt(dx * dx + dy * dy);
const MAX_PIECES = 100_000;
const MAX_DEPTH = 40;
/** The shortest piece, as a fraction of the lap time. */
const MIN_PIECE = 1e-3;

/**
 * The retimed lap (core's retime under `limits`) as fitted 7th-order Crazyflie pieces.
 *
 * @param contour - the contour
 * @param limits - as retime takes them
 * @param options - scale, origin, height, yaw ("zero" or "tangent"), maxPieces, tolerance
 * @returns the CSV, the files of at most maxPieces pieces, the lap time and the fit's errors
 * @throws TypeError or RangeError naming the value and what is allowed
 */
export function toRetimedCrazyflieCSV(
  contour: Contour,
  limits: RetimeLimits,
  options: RetimedCrazyflieOptions = {},
): RetimedCrazyflieExport {
  if (options === null || typeof options !== "object")
    throw new TypeError(`options must be an object, got ${show(options)}`);
  const { scale, ox, oy } = checkPlacement(options);
  const height = options.height ?? 1;
  if (typeof height !== "number" || !Number.isFinite(height))
    throw new TypeError(`height must be a finite number, got ${show(options.height)}`);
  const yaw = options.yaw ?? "zero";
  if (yaw !== "zero" && yaw !== "tangent")
    throw new TypeError(`yaw must be "zero" or "tangent", got ${show(options.yaw)}`);
  const maxPieces = options.maxPieces ?? CRAZYFLIE_PIECES;
  if (!Number.isInteger(maxPieces) || maxPieces < 1)
    throw new RangeError(`maxPieces must be a whole number from 1 up, got ${show(options.maxPieces)}`);
  const profile = retime(contour, limits);
  const b = contour.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY, contour.length * 1e-3) * scale;
  const tolerance = options.tolerance ?? 1e-6 * size;
  if (typeof tolerance !== "number" || !(tolerance > 0) || !Number.isFinite(tolerance)) {
    throw new RangeError(`tolerance must be a finite number above 0 (robot units), got ${show(options.tolerance)}`);
  }
  const T = profile.lapTime;
  /** The retimed state at time τ: position, velocity (robot frame), tangent heading. */
  const state = (tau: number) => {
    const s = profile.lengthAtTime(tau);
    const t = contour.tAtLength(s);
    const p = contour.pointAt(t);
    const d = contour.velocityAt(t);
    const norm = Math.sqrt(d.x * d.x + d.y * d.y);
    const v = profile.speedAt(s) * scale;
    return {
      x: (p.x - ox) * scale,
      y: (p.y - oy) * scale,
      vx: norm > 0 ? (v * d.x) / norm : 0,
      vy: norm > 0 ? (v * d.y) / norm : 0,
      dx: d.x,
      dy: d.y,
    };
  };
  // The pieces' time spans: cut where the phases change, then halved until each fits.
  // A piece shorter than MIN_PIECE of the lap is not cut out: the retimed position is read to
  // about 1e-9·L (core's arc-length inverse), and a polynomial through such values over a very
  // short time has a velocity far off; across a phase change that close, the acceleration's jump
  // costs the fit only Δa·d²/8.
  const shortest_ = MIN_PIECE * T;
  const breaks: number[] = [];
  for (const t of [0, ...profile.phases.map((p) => profile.timeAt(p.from))].sort((p, q) => p - q)) {
    if (t >= 0 && t < T - shortest_ && (breaks.length === 0 || t - breaks[breaks.length - 1] >= shortest_))
      breaks.push(t);
  }
  breaks.push(T);
  const rows: string[] = [];
  let fitError = 0,
    velocityError = 0,
    yawError = 0,
    psi = 0;
  const fitPiece = (t0: number, t1: number, depth: number): void => {
    const d = t1 - t0;
    const states = NODES.map((u) => state(t0 + u * d));
    const dk = [1];
    for (let k = 1; k <= 7; k++) dk.push(dk[k - 1] * d);
    const inTau = (a: number[]) => a.map((v, k) => v / dk[k]);
    const px = inTau(interpolate(states.map((q) => q.x)));
    const py = inTau(interpolate(states.map((q) => q.y)));
    const dpx = px.slice(1).map((v, k) => (k + 1) * v);
    const dpy = py.slice(1).map((v, k) => (k + 1) * v);
    let pos = 0,
      vel = 0;
    const checks: ReturnType<typeof state>[] = [];
    for (let j = 0; j <= CHECKS; j++) {
      const tau = (j / CHECKS) * d;
      const q = state(t0 + tau);
      checks.push(q);
      pos = Math.max(pos, distance(horner(px, tau) - q.x, horner(py, tau) - q.y));
      vel = Math.max(vel, distance(horner(dpx, tau) - q.vx, horner(dpy, tau) - q.vy));
    }
    if (pos > tolerance && depth < MAX_DEPTH && rows.length < MAX_PIECES && d > 2 * shortest_) {
      const mid = t0 + 0.5 * d;
      fitPiece(t0, mid, depth + 1);
      fitPiece(mid, t1, depth + 1);
      return;
    }
    fitError = Math.max(fitError, pos);
    velocityError = Math.max(velocityError, vel);
    let pyaw = new Array<number>(8).fill(0);
    if (yaw === "tangent") {
      const start = psi;
      const values = states.map((q) => (psi = unwrapNear(heading(q.dx, q.dy), psi)));
      pyaw = inTau(interpolate(values));
      let near = start;
      checks.forEach((q, j) => {
        near = unwrapNear(heading(q.dx, q.dy), near);
        yawError = Math.max(yawError, Math.abs(horner(pyaw, (j / CHECKS) * d) - near));
      });
    }
    rows.push([d, ...px, ...py, height, 0, 0, 0, 0, 0, 0, 0, ...pyaw].map(shortest).join(","));
  };
  for (let k = 0; k + 1 < breaks.length; k++) fitPiece(breaks[k], breaks[k + 1], 0);
  const file = (part: string[]) => `${CRAZYFLIE_HEADER}\n${part.join("\n")}\n`;
  const files: string[] = [];
  for (let k = 0; k < rows.length; k += maxPieces) files.push(file(rows.slice(k, k + maxPieces)));
  const n = rows.length;
  const note =
    n > maxPieces
      ? `this retimed lap takes ${n} pieces to fit within ${shortest(tolerance)} and a Crazyflie's trajectory memory holds about ${maxPieces} (crazyswarm#87): upload it as the ${files.length} files of at most ${maxPieces} pieces, one after another, or give a larger tolerance`
      : null;
  return { csv: file(rows), files, pieceCount: n, lapTime: T, fitError, velocityError, yawError, note };
}
