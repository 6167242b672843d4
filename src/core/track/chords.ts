// The shortest double-normal chord of a loop (a chord perpendicular to the curve at both ends),
// with a lower bound that proves no shorter one was missed. In arc length s, t, a double normal
// is a common zero of f1 = (P(s) − P(t))·T(s) and f2 = (P(s) − P(t))·T(t). A grid of h × h
// cells covers every pair; on a cell, with d the chord at its corner, |∂f1/∂s| ≤ 1 + κmax·(d + 2h)
// and |∂f1/∂t| ≤ 1 (|P'| = |T| = 1), and likewise for f2, so f1 or f2 cannot vanish on the cell
// when its corner value exceeds (2 + κmax·(d + 2h))·h, and no chord on it is shorter than d − 2h.
// A cell neither ruled out nor long enough is cut in four, down to MAX_DEPTH; what is left bounds
// the shortest chord from below. Pairs whose arc between them is shorter than π/(2κmax) are no
// double normals: a chord lies in the cone of its arc's tangents, which turn by less than π/2.

import type { ContourData } from "../contour/contourData.ts";
import { timeAtLength, writePointAt, writeVelocityAt } from "../contour/evaluate.ts";

/** Cuts of an undecided cell, each halving it: h/256 at the bottom. */
const MAX_DEPTH = 8;
const HALF_PI = 1.5707963267948966;

/** What shortestDoubleNormal finds. */
export interface ChordBound {
  /** A lower bound on every double-normal chord (Infinity when there is none to bound). */
  readonly bound: number;
  /** Where the bound is reached: the pair of arc lengths of the undecided cell that set it. */
  readonly s: number;
  readonly t: number;
}

const point = new Float64Array(4);

/** x, y, tx, ty at arc length s into out[4k…]. */
function sampleAt(data: ContourData, s: number, out: Float64Array, k: number): void {
  const t = timeAtLength(data, s);
  writePointAt(data, t, point, 0);
  writeVelocityAt(data, t, point, 2);
  const len = Math.sqrt(point[2] * point[2] + point[3] * point[3]);
  out[4 * k] = point[0];
  out[4 * k + 1] = point[1];
  out[4 * k + 2] = point[2] / len;
  out[4 * k + 3] = point[3] / len;
}

/**
 * The lower bound on the loop's double-normal chords, decided only as far as `target`: a cell
 * whose chords all exceed it is not cut further (its bound is reported as at least target).
 * @param data - a loop whose speed never vanishes
 * @param kmax - a bound on |κ| over the loop
 * @param h - the grid's step in arc length
 * @param stopBelow - stop as soon as the bound is below this (the verdict is then known)
 */
export function shortestDoubleNormal(
  data: ContourData,
  kmax: number,
  h: number,
  target: number,
  stopBelow = -Infinity,
): ChordBound {
  const L = data.arcLength.length;
  const N = Math.max(16, Math.ceil(L / h));
  const step = L / N;
  const grid = new Float64Array(4 * N);
  for (let k = 0; k < N; k++) sampleAt(data, k * step, grid, k);
  const separation = kmax > 0 ? HALF_PI / kmax : Infinity;
  let best: ChordBound = { bound: Infinity, s: 0, t: 0 };
  // One scratch block per depth: a cell's four new samples, reused by its siblings' subtrees.
  const scratch = Array.from({ length: MAX_DEPTH }, () => new Float64Array(16));
  // The cell [s, s + size] × [t, t + size] with its corner's samples at a[4ia…], b[4ib…].
  const decide = (
    s: number,
    t: number,
    size: number,
    a: Float64Array,
    ia: number,
    b: Float64Array,
    ib: number,
    depth: number,
  ): void => {
    // Every pair of the cell closer along the loop than the separation: no double normal there.
    const apart = t - s;
    if (apart + size < separation || apart - size > L - separation) return;
    const dx = a[4 * ia] - b[4 * ib];
    const dy = a[4 * ia + 1] - b[4 * ib + 1];
    const d = Math.sqrt(dx * dx + dy * dy);
    if (d - 2 * size > target) return;
    const f1 = dx * a[4 * ia + 2] + dy * a[4 * ia + 3];
    const f2 = dx * b[4 * ib + 2] + dy * b[4 * ib + 3];
    const reach = (2 + kmax * (d + 2 * size)) * size * (1 + 1e-9) + 1e-12 * L;
    if (Math.abs(f1) > reach || Math.abs(f2) > reach) return;
    if (best.bound < stopBelow) return;
    if (depth >= MAX_DEPTH) {
      const low = Math.max(0, d - 2 * size);
      if (low < best.bound) best = { bound: low, s, t };
      return;
    }
    const half = 0.5 * size;
    const here = scratch[depth];
    sampleAt(data, s, here, 0);
    sampleAt(data, s + half, here, 1);
    sampleAt(data, t, here, 2);
    sampleAt(data, t + half, here, 3);
    for (let p = 0; p < 2; p++) {
      for (let q = 0; q < 2; q++) decide(s + p * half, t + q * half, half, here, p, here, 2 + q, depth + 1);
    }
  };
  for (let i = 0; i < N; i++) {
    for (let j = i + 1; j < N; j++) {
      const gap = Math.min(j - i, N - (j - i)) * step;
      if (gap + step < separation) continue;
      decide(i * step, j * step, step, grid, i, grid, j, 0);
      if (best.bound < stopBelow) return best;
    }
  }
  return best;
}
