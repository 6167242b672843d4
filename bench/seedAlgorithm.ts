// A faithful TypeScript port of the seed document's algorithm, the baseline for `npm run bench`:
// 100 samples per unit of time (N·T·100 in all), chord lengths summed, and for each random point
// a linear walk down the chord list until the random length falls below zero.

import type { ViaPoint } from "../src/core/index.ts";

export interface SeedTable {
  xs: Float64Array;
  ys: Float64Array;
  tDist: Float64Array;
  dist: number;
}

function coefficients(p0: number, v0: number, a0: number, p1: number, v1: number, a1: number, T: number): number[] {
  return [
    p0,
    v0,
    a0 / 2,
    (20 * (p1 - p0) - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T ** 2) / (2 * T ** 3),
    (30 * (p0 - p1) + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T ** 2) / (2 * T ** 4),
    (12 * (p1 - p0) - 6 * (v1 + v0) * T - (a0 - a1) * T ** 2) / (2 * T ** 5),
  ];
}

export function seedBuild(via: readonly ViaPoint[], T: number): SeedTable {
  const n = via.length;
  const perSegment = Math.round(T * 100);
  const total = n * perSegment;
  const xs = new Float64Array(total);
  const ys = new Float64Array(total);
  const tDist = new Float64Array(total);
  let dist = 0;
  let k = 0;
  for (let i = 0; i < n; i++) {
    const p = via[i];
    const q = via[(i + 1) % n];
    const a = coefficients(p.x, p.vx, p.ax, q.x, q.vx, q.ax, T);
    const b = coefficients(p.y, p.vy, p.ay, q.y, q.vy, q.ay, T);
    for (let j = 0; j < perSegment; j++, k++) {
      const t = (j * T) / perSegment;
      xs[k] = a[0] + a[1] * t + a[2] * t ** 2 + a[3] * t ** 3 + a[4] * t ** 4 + a[5] * t ** 5;
      ys[k] = b[0] + b[1] * t + b[2] * t ** 2 + b[3] * t ** 3 + b[4] * t ** 4 + b[5] * t ** 5;
      if (k > 0) {
        const d = Math.sqrt((xs[k] - xs[k - 1]) ** 2 + (ys[k] - ys[k - 1]) ** 2);
        tDist[k] = d;
        dist += d;
      }
    }
  }
  return { xs, ys, tDist, dist };
}

export function seedSample(table: SeedTable, points: number, random: () => number): Float64Array {
  const out = new Float64Array(2 * points);
  for (let p = 0; p < points; p++) {
    let rDist = random() * table.dist;
    let k = 0;
    while (k < table.tDist.length - 1) {
      rDist -= table.tDist[k];
      if (rDist < 0) break;
      k++;
    }
    out[2 * p] = table.xs[k];
    out[2 * p + 1] = table.ys[k];
  }
  return out;
}

export function seedAlgorithm(via: readonly ViaPoint[], T: number, points: number, random: () => number): Float64Array {
  return seedSample(seedBuild(via, T), points, random);
}
