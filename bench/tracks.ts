// Track benchmarks (issue 17), `npm run bench:tracks`: on the default bounds with w = 20, g = 10,
// the share of first attempts that are valid for n = 4 … 12, the attempts' median and the wall
// time per valid track (median, p99); then the acceptance rate (valid first attempts) over a grid
// of n × w. Seeds are "bench-0" … in order, so a run repeats exactly.

import { writeFileSync, mkdirSync } from "node:fs";
import { generateTrack } from "../src/core/index.ts";

const quantile = (v: number[], q: number) =>
  [...v].sort((a, b) => a - b)[Math.min(v.length - 1, Math.floor(q * v.length))];

function run(n: number, width: number, gap: number, seeds: number) {
  const attempts: number[] = [];
  const ms: number[] = [];
  let failed = 0;
  for (let k = 0; k < seeds; k++) {
    const t0 = performance.now();
    try {
      attempts.push(generateTrack({ viaPointCount: n }, `bench-${k}`, { width, gap }).track.attempts);
      ms.push(performance.now() - t0);
    } catch {
      failed++;
    }
  }
  const first = attempts.filter((a) => a === 1).length;
  return { first: first / seeds, attempts, ms, failed };
}

// Warm the JIT on a few tracks first.
run(8, 20, 10, 10);

const SEEDS = Number(process.env.TRACK_SEEDS ?? 100);
const target: Record<string, Record<string, string | number>> = {};
const allAttempts: number[] = [];
const allMs: number[] = [];
for (let n = 4; n <= 12; n++) {
  const r = run(n, 20, 10, SEEDS);
  allAttempts.push(...r.attempts);
  allMs.push(...r.ms);
  target[`n = ${n}`] = {
    "first attempt valid": `${(100 * r.first).toFixed(0)}%`,
    "median attempts": quantile(r.attempts, 0.5),
    "median ms": +quantile(r.ms, 0.5).toFixed(2),
    "p99 ms": +quantile(r.ms, 0.99).toFixed(2),
    "no track": r.failed,
  };
}
console.log(
  `w = 20, g = 10, default bounds, ${SEEDS} seeds per n (targets: ≥ 50% first attempts valid, median ≤ 2 attempts, ≤ 5 ms median, ≤ 50 ms p99)`,
);
console.table(target);
const overall = {
  "median attempts": quantile(allAttempts, 0.5),
  "median ms": +quantile(allMs, 0.5).toFixed(2),
  "p99 ms": +quantile(allMs, 0.99).toFixed(2),
};
console.table({ "n = 4 … 12": overall });

const GRID_SEEDS = Math.max(10, Math.floor(SEEDS / 4));
const grid: Record<string, Record<string, string>> = {};
for (const n of [3, 4, 6, 8, 12, 20, 40]) {
  const row: Record<string, string> = {};
  for (const w of [5, 20, 50, 100]) {
    const r = run(n, w, 10, GRID_SEEDS);
    const median = r.attempts.length > 0 ? String(quantile(r.attempts, 0.5)) : "no track";
    row[`w = ${w}`] = `${(100 * r.first).toFixed(0)}% (${median})`;
  }
  grid[`n = ${n}`] = row;
}
console.log(`valid first attempts (median attempts), g = 10, ${GRID_SEEDS} seeds per cell`);
console.table(grid);

// The failure path: 1 000 attempts and the sentence, at n = 100 (target ≤ 10 s).
const failing: Record<string, Record<string, number | string>> = {};
for (const [n, w, g] of [
  [100, 20, 10],
  [100, 100, 100],
  [40, 200, 200],
  [100, 5, 300],
]) {
  const t0 = performance.now();
  let outcome = "track";
  try {
    generateTrack({ viaPointCount: n }, "bench-hopeless", { width: w, gap: g });
  } catch {
    outcome = "no track (sentence)";
  }
  failing[`n = ${n}, w = ${w}, g = ${g}`] = { outcome, ms: +(performance.now() - t0).toFixed(0) };
}
console.log("the failure path (≤ 10 s at n = 100)");
console.table(failing);

mkdirSync("bench/results", { recursive: true });
writeFileSync(
  "bench/results/tracks.json",
  JSON.stringify({ seeds: SEEDS, target, overall, grid, failing }, null, 2) + "\n",
);
