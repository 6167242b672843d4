// The via-point rule for tracks (docs/tracks.md): a star-shaped loop around the bounds' centre,
// its via points in angle order, their radii smoothed over the neighbours, their velocities and
// accelerations those of the periodic cubic spline through them (so the quintics trace that
// spline: the least-bending C² curve through the points). Only + − × ÷ √ and floor, so
// every engine draws the same bits; the angles are never angles: a direction is a point walked
// along the unit square's perimeter (monotone in angle), then normalised.

import type { ContourParams } from "../params/params.ts";
import type { Random } from "../params/random.ts";
import type { ViaPoint } from "../spline/segments.ts";

/** How far each via point's slot may move off its even spacing, as a fraction of a slot. */
const SLOT_JITTER = 0.6;
/** The smallest radius drawn, as a fraction of the half-size of the bounds (inside the margin). */
const MIN_RADIUS = 0.2;
/** Past this many via points, each radius is averaged over n/FEATURES neighbours either side. */
const FEATURES = 10;

/** The point at perimeter position p ∈ [0, 4) of the square [−1, 1]², counter-clockwise from (1, −1)…(1, 1). */
function squarePoint(p: number): [number, number] {
  const side = Math.floor(p);
  const f = 2 * (p - side) - 1; // −1 … 1 along the side
  if (side === 0) return [1, f];
  if (side === 1) return [-f, 1];
  if (side === 2) return [-1, -f];
  return [f, -1];
}

/**
 * One attempt's via points, drawn from `random` in this order: the turn's starting slot offset
 * (one number), then per via point i its slot jitter and its radius (two numbers each).
 * @param p - the resolved parameters (n, T and the bounds are used)
 * @param margin - (w + g)/2: the via points keep this far inside the bounds
 */
export function drawTrackViaPoints(p: ContourParams, margin: number, random: Random): ViaPoint[] {
  const n = p.viaPointCount;
  const T = p.stepSize;
  const cx = 0.5 * (p.minX + p.maxX);
  const cy = 0.5 * (p.minY + p.maxY);
  const rx = 0.5 * (p.maxX - p.minX) - margin;
  const ry = 0.5 * (p.maxY - p.minY) - margin;
  const offset = random();
  const u = new Float64Array(n);
  const v = new Float64Array(n);
  const radius = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const slot = i + 0.5 + SLOT_JITTER * (random() - 0.5);
    let q = (4 * (slot + offset)) / n;
    if (q >= 4) q -= 4;
    [u[i], v[i]] = squarePoint(q);
    radius[i] = 1 - (1 - MIN_RADIUS) * random();
  }
  const x = new Float64Array(n);
  const y = new Float64Array(n);
  let x0 = Infinity;
  let x1 = -Infinity;
  let y0 = Infinity;
  let y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    // Radii lightly smoothed with the neighbours (1, 4, 1)/6 (a deep lone dip is a hairpin), and
    // past FEATURES via points averaged over a window as wide as n/FEATURES either side, so that
    // n adds small features on a few large ones instead of a zigzag.
    const h = Math.floor(n / FEATURES);
    let r = 0;
    for (let j = -h - 1; j <= h + 1; j++) {
      const weight = j === -h - 1 || j === h + 1 ? 1 : 4;
      r += weight * radius[(i + j + n) % n];
    }
    r /= 8 * h + 6;
    x[i] = r * u[i];
    y[i] = r * v[i];
    x0 = Math.min(x0, x[i]);
    x1 = Math.max(x1, x[i]);
    y0 = Math.min(y0, y[i]);
    y1 = Math.max(y1, y[i]);
  }
  // Stretched so that the via points span the bounds less the margin: the track fills them.
  const sx = (2 * rx) / (x1 - x0);
  const sy = (2 * ry) / (y1 - y0);
  for (let i = 0; i < n; i++) {
    x[i] = cx - rx + sx * (x[i] - x0);
    y[i] = cy - ry + sy * (y[i] - y0);
  }
  const mx = periodicSplineSlopes(x, T);
  const my = periodicSplineSlopes(y, T);
  const points: ViaPoint[] = [];
  for (let i = 0; i < n; i++) {
    const b = (i + 1) % n;
    // The cubic's second derivative at the start of its span: 6(P₁ − P₀)/T² − (4m₀ + 2m₁)/T.
    points.push({
      x: x[i],
      y: y[i],
      vx: mx[i],
      vy: my[i],
      ax: (6 * (x[b] - x[i])) / (T * T) - (4 * mx[i] + 2 * mx[b]) / T,
      ay: (6 * (y[b] - y[i])) / (T * T) - (4 * my[i] + 2 * my[b]) / T,
    });
  }
  return points;
}

/** Gauss–Seidel sweeps: each shrinks the error at least fourfold, so 40 reach rounding. */
const SWEEPS = 40;

/**
 * The slopes of the periodic cubic spline through p at uniform time steps T (the C² curve of least
 * bending through them): m[i−1] + 4m[i] + m[i+1] = 3(p[i+1] − p[i−1])/T, solved from m = rhs/6 by
 * SWEEPS Gauss–Seidel sweeps in index order, so that every implementation gets the same bits.
 */
export function periodicSplineSlopes(p: Float64Array, T: number): Float64Array {
  const n = p.length;
  const rhs = new Float64Array(n);
  const m = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    rhs[i] = (3 * (p[(i + 1) % n] - p[(i + n - 1) % n])) / T;
    m[i] = rhs[i] / 6;
  }
  for (let sweep = 0; sweep < SWEEPS; sweep++) {
    for (let i = 0; i < n; i++) m[i] = (rhs[i] - m[(i + n - 1) % n] - m[(i + 1) % n]) / 4;
  }
  return m;
}
