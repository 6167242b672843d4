// Retiming benchmarks (issue 18), run by `npm run bench` after bench/core.ts: retime() on the
// default loop and on n = 1000, and 10^6 retimed rows against 10^6 trajectory rows. Medians of
// wall time after a warm-up, and the process's CPU time per run beside them (the machine may be
// shared).

import { generate, retime, sampleRetimed, sampleTrajectory } from "../src/core/index.ts";

const limits = { vmax: 30, alat: 9.81, along: 3, adec: 5 };

function time(run: () => void, runs: number): { wallMs: number; cpuMs: number } {
  run();
  const walls: number[] = [];
  const cpus: number[] = [];
  for (let r = 0; r < runs; r++) {
    const c0 = process.cpuUsage();
    const t0 = performance.now();
    run();
    walls.push(performance.now() - t0);
    const c = process.cpuUsage(c0);
    cpus.push((c.user + c.system) / 1000);
  }
  const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  return { wallMs: median(walls), cpuMs: median(cpus) };
}

const small = generate({}, "bench").contour;
const large = generate({ viaPointCount: 1000 }, "bench").contour;
const rows = 1_000_000;
const figures = {
  defaultLoop: time(() => retime(small, limits), 20),
  n1000: time(() => retime(large, limits), 3),
  retimedRows: time(() => sampleRetimed(small, limits, { count: rows, by: "time" }), 3),
  trajectoryRows: time(() => sampleTrajectory(small, { count: rows, by: "time" }), 3),
};
const ratio = figures.retimedRows.wallMs / figures.trajectoryRows.wallMs;
console.table({
  "retime, default loop (≤ 5 ms)": figures.defaultLoop,
  "retime, n = 1000 (≤ 200 ms)": figures.n1000,
  "10^6 retimed rows": figures.retimedRows,
  "10^6 trajectory rows": figures.trajectoryRows,
});
console.log(`retimed rows / trajectory rows: ${ratio.toFixed(2)} (≤ 3)`);
