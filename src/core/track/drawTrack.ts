// The via-point rule for tracks (docs/tracks.md): a star-shaped loop around the bounds' centre,
// its via points in angle order, their radii smoothed over the neighbours, their velocities and
// accelerations those of a closed Catmull–Rom curve through them. Only + − × ÷ √ and floor, so
// every engine draws the same bits; the angles are never angles: a direction is a point walked
// along the unit square's perimeter (monotone in angle), then normalised.

import type { ContourParams } from "../params/params.ts";
import type { Random } from "../params/random.ts";
import type { ViaPoint } from "../spline/segments.ts";

/** How far each via point's slot may move off its even spacing, as a fraction of a slot. */
const SLOT_JITTER = 0.6;
/** The smallest radius drawn, as a fraction of the half-size of the bounds (inside the margin). */
const MIN_RADIUS = 0.45;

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
    const [dx, dy] = squarePoint(q);
    const len = Math.sqrt(dx * dx + dy * dy);
    u[i] = dx / len;
    v[i] = dy / len;
    radius[i] = MIN_RADIUS + (1 - MIN_RADIUS) * random();
  }
  const x = new Float64Array(n);
  const y = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    // Radii smoothed with the neighbours (1, 2, 1)/4: a dip between two far points is a hairpin.
    const r = 0.25 * (radius[(i + n - 1) % n] + 2 * radius[i] + radius[(i + 1) % n]);
    x[i] = cx + rx * r * u[i];
    y[i] = cy + ry * r * v[i];
  }
  const points: ViaPoint[] = [];
  for (let i = 0; i < n; i++) {
    const a = (i + n - 1) % n;
    const b = (i + 1) % n;
    points.push({
      x: x[i],
      y: y[i],
      vx: (x[b] - x[a]) / (2 * T),
      vy: (y[b] - y[a]) / (2 * T),
      ax: (x[b] - 2 * x[i] + x[a]) / (T * T),
      ay: (y[b] - 2 * y[i] + y[a]) / (T * T),
    });
  }
  return points;
}
