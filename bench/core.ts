// Core benchmarks: `npm run bench`. Prints a table and writes bench/results/core.json.
// Times are medians of repeated runs in one process, after a warm-up, on whatever machine runs it.

import { mkdirSync, writeFileSync } from "node:fs";
import seedrandom from "seedrandom";
import {
  buildContour,
  drawViaPoints,
  generate,
  samplePointsAtFractions,
  samplePointsAtTimeFractions,
  type Contour,
} from "../src/core/index.ts";
import { arcLengthPieceCount } from "../src/core/internal.ts";
import { seedAlgorithm, seedBuild, seedSample } from "./seedAlgorithm.ts";

const now = () => performance.now();

function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/** Median wall time in ms of `run`, repeated until `minMs` has passed (at least `minRuns`). */
function time(run: () => void, minRuns = 5, minMs = 300): number {
  run();
  const times: number[] = [];
  const start = now();
  while (times.length < minRuns || now() - start < minMs) {
    const t0 = now();
    run();
    times.push(now() - t0);
  }
  return median(times);
}

const fractions = (count: number, seed: string) => {
  const random = seedrandom(seed);
  return Float64Array.from({ length: count }, () => random());
};

// --- sampling throughput -----------------------------------------------------------------
function samplingFigures(contour: Contour) {
  const count = 1_000_000;
  const u = fractions(count, "bench");
  const out = new Float64Array(2 * count);
  const naive = time(() => samplePointsAtTimeFractions(contour, u, out));
  const uniform = time(() => samplePointsAtFractions(contour, u, out));
  return { naiveNsPerPoint: (naive * 1e6) / count, uniformNsPerPoint: (uniform * 1e6) / count, ratio: uniform / naive };
}

// --- accuracy ------------------------------------------------------------------------------
function worstInverseError(contour: Contour, samples = 100_000) {
  const u = fractions(samples, "accuracy");
  let worst = 0;
  for (const f of u) {
    const s = f * contour.length;
    worst = Math.max(worst, Math.abs(contour.lengthAt(contour.tAtLength(s)) - s) / contour.length);
  }
  return worst;
}

// --- against the seed document's algorithm --------------------------------------------------
function versusSeed(stepSize: number, points: number) {
  const params = { stepSize, randPointCount: points };
  const via = drawViaPoints(params, "versus");
  const seedMs = time(() => seedAlgorithm(via, stepSize, points, seedrandom("versus/points")), 3, 200);
  const oursMs = time(() => generate(params, "versus"), 5, 300);
  const contour = buildContour(via, stepSize);
  const u = fractions(points, "versus/points");
  const out = new Float64Array(2 * points);
  const oursSampleMs = time(() => samplePointsAtFractions(contour, u, out), 20, 200);
  const table = seedBuild(via, stepSize);
  const seedSampleMs = time(() => seedSample(table, points, seedrandom("versus/points")), 3, 200);
  return {
    stepSize,
    points,
    seedMs,
    oursMs,
    speedup: seedMs / oursMs,
    seedSampleMs,
    oursSampleMs,
    samplingSpeedup: seedSampleMs / oursSampleMs,
  };
}

// --- build time --------------------------------------------------------------------------------
function buildFigures(viaPointCount: number, stepSize: number, seeds: number) {
  const vias = Array.from({ length: seeds }, (_, k) => drawViaPoints({ viaPointCount, stepSize }, `build-${k}`));
  let pieces = 0;
  const ms = time(
    () => {
      pieces = 0;
      for (const via of vias) pieces += arcLengthPieceCount(buildContour(via, stepSize));
    },
    3,
    300,
  );
  return { viaPointCount, stepSize, msPerContour: ms / seeds, piecesPerSegment: pieces / (seeds * viaPointCount) };
}

const results = {
  machine: { node: process.version, platform: process.platform, arch: process.arch },
  sampling: [5, 100, 10_000].map((n) => ({
    viaPointCount: n,
    ...samplingFigures(generate({ viaPointCount: n }, "sampling").contour),
  })),
  versusSeed: [versusSeed(10, 1000), versusSeed(1000, 1000)],
  buildByStepSize: [0.5, 10, 1000, 10_000].map((T) => buildFigures(5, T, 200)),
  buildByViaPoints: [5, 100, 10_000].map((n) => buildFigures(n, 10, n === 10_000 ? 1 : n === 100 ? 10 : 200)),
  accuracy: [0.5, 10, 1000].map((T) => ({
    stepSize: T,
    worstRelativeError: worstInverseError(generate({ stepSize: T }, "accuracy").contour),
  })),
};

const f = (v: number, d = 2) => v.toFixed(d);
console.log("\nUniform-by-arc-length sampling vs one evaluation at a random t (same process, 10^6 points)");
console.table(
  results.sampling.map((r) => ({
    n: r.viaPointCount,
    "naive ns/pt": f(r.naiveNsPerPoint),
    "uniform ns/pt": f(r.uniformNsPerPoint),
    ratio: f(r.ratio),
  })),
);
console.log("Against the seed document's algorithm (100 samples per time unit, linear scan per point), n = 5");
console.table(
  results.versusSeed.map((r) => ({
    T: r.stepSize,
    points: r.points,
    "seed ms": f(r.seedMs),
    "ours ms (generate)": f(r.oursMs, 3),
    "speed-up": f(r.speedup, 0),
    "seed sampling ms": f(r.seedSampleMs),
    "ours sampling ms": f(r.oursSampleMs, 4),
    "sampling speed-up": f(r.samplingSpeedup, 0),
  })),
);
console.log("Contour build time against STEP_SIZE (n = 5, mean of 200 seeds)");
console.table(
  results.buildByStepSize.map((r) => ({
    T: r.stepSize,
    ms: f(r.msPerContour, 3),
    "pieces/segment": f(r.piecesPerSegment, 1),
  })),
);
console.log("Contour build time against VIA_POINT_COUNT (T = 10)");
console.table(
  results.buildByViaPoints.map((r) => ({
    n: r.viaPointCount,
    ms: f(r.msPerContour, 2),
    "pieces/segment": f(r.piecesPerSegment, 1),
  })),
);
console.log("Worst |lengthAt(tAtLength(s)) − s| / L over 10^5 samples");
console.table(
  results.accuracy.map((r) => ({ T: r.stepSize, "worst error / L": r.worstRelativeError.toExponential(2) })),
);

mkdirSync(new URL("./results/", import.meta.url), { recursive: true });
writeFileSync(new URL("./results/core.json", import.meta.url), `${JSON.stringify(results, null, 2)}\n`);
console.log("wrote bench/results/core.json");
