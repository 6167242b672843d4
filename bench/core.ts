// Core benchmarks: `npm run bench`. Prints a table and writes bench/results/core.json.
// Times are medians of repeated runs in one process, after a warm-up, on whatever machine runs it.
// With OLD_TREE set to a checkout of another tree (node_modules linked in), the single-call
// figure measures that tree's core beside this one, alternately in this process (singleCall.ts).

import seedrandom from "seedrandom";
import {
  buildContour,
  contourStats,
  drawViaPoints,
  generate,
  replaceViaPoints,
  samplePointsAtFractions,
  samplePointsAtTimeFractions,
  sampleTrajectory,
  toTrajectoryCSV,
  type Contour,
} from "../src/core/index.ts";
import { arcLengthPieceCount } from "../src/core/internal.ts";
import { seedAlgorithm, seedBuild, seedSample } from "./seedAlgorithm.ts";
import { writeResults } from "./results.ts";
import { printSingleCallFigures, singleCallFigures } from "./singleCall.ts";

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

// --- trajectory table, stats, table export ------------------------------------------------
/** sampleTrajectory's ns per row (all twelve columns) against one naive pointAt, 10^6 rows. */
function trajectoryFigures(contour: Contour) {
  const count = 1_000_000;
  const u = fractions(count, "bench");
  const out = new Float64Array(2 * count);
  const naive = time(() => samplePointsAtTimeFractions(contour, u, out), 3, 300);
  const byTime = time(() => sampleTrajectory(contour, { count, by: "time" }), 3, 300);
  const byLength = time(() => sampleTrajectory(contour, { count, by: "length" }), 3, 300);
  const ns = (ms: number) => (ms * 1e6) / count;
  return {
    naiveNsPerPoint: ns(naive),
    byTimeNsPerRow: ns(byTime),
    byLengthNsPerRow: ns(byLength),
    byTimeRatio: byTime / naive,
    byLengthRatio: byLength / naive,
  };
}

function statsFigures(viaPointCount: number) {
  const contour = generate({ viaPointCount }, "stats").contour;
  let crossings: number | null = 0;
  const ms = time(() => (crossings = contourStats(contour).selfIntersections), viaPointCount > 1000 ? 1 : 5, 300);
  return { viaPointCount, ms, selfIntersections: crossings };
}

function tableExportFigures() {
  const { contour } = generate({}, "export");
  let bytes = 0;
  const ms = time(() => (bytes = toTrajectoryCSV(contour, { count: 1_000_000, by: "time" }).length), 1, 0);
  return { rows: 1_000_000, ms, megabytes: bytes / 1e6 };
}

// --- one via point moved: incremental rebuild against a full build ------------------------
/** A drag step: via point 0 (the wrap's segment too) moved, copying, and building in place. */
function rebuildFigures(viaPointCount: number) {
  const { contour } = generate({ viaPointCount }, "rebuild");
  const via = contour.viaPoints;
  const T = contour.stepSize;
  let step = 0;
  const moved = () => ({ index: 0, point: { ...via[0], x: via[0].x + (++step % 7) } });
  const full = time(() => {
    const points = via.slice();
    points[0] = moved().point;
    buildContour(points, T);
  });
  const copying = time(() => replaceViaPoints(contour, [moved()]));
  let current = buildContour(via, T);
  const inPlace = time(() => (current = replaceViaPoints(current, [moved()], { reuse: true })), 20, 300);
  return { viaPointCount, fullMs: full, copyingMs: copying, inPlaceMs: inPlace, speedup: full / inPlace };
}

// First, while this tree's core is as fresh as the old one's: the other figures would leave
// their type feedback in the functions the single calls share with them, in this tree only.
const singleCall = await singleCallFigures(process.env.OLD_TREE);

const results = {
  machine: { node: process.version, platform: process.platform, arch: process.arch },
  singleCall,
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
  trajectory: [5, 100, 10_000].map((n) => ({
    viaPointCount: n,
    ...trajectoryFigures(generate({ viaPointCount: n }, "sampling").contour),
  })),
  stats: [5, 100, 10_000].map(statsFigures),
  trajectoryCSV: tableExportFigures(),
  rebuild: [10, 10_000].map(rebuildFigures),
};

const f = (v: number, d = 2) => v.toFixed(d);
printSingleCallFigures(results.singleCall);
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

console.log("One via point moved: full build vs replaceViaPoints (target at n = 10 000: ≥ 50× and < 1 ms)");
console.table(
  results.rebuild.map((r) => ({
    n: r.viaPointCount,
    "full build ms": f(r.fullMs, 3),
    "rebuild ms (copying)": f(r.copyingMs, 3),
    "rebuild ms (reuse)": f(r.inPlaceMs, 3),
    "full / reuse": f(r.speedup, 0),
  })),
);
console.log("sampleTrajectory, all twelve columns, vs one evaluation at a random t (10^6 rows; target ≤ 3×)");
console.table(
  results.trajectory.map((r) => ({
    n: r.viaPointCount,
    "naive ns/pt": f(r.naiveNsPerPoint),
    "by time ns/row": f(r.byTimeNsPerRow),
    "by length ns/row": f(r.byLengthNsPerRow),
    "ratio (time)": f(r.byTimeRatio),
    "ratio (length)": f(r.byLengthRatio),
  })),
);
console.log("contourStats: extremes and self-intersections (defaults, T = 10; target ≤ 5 ms at n = 100)");
console.table(
  results.stats.map((r) => ({
    n: r.viaPointCount,
    ms: f(r.ms),
    "self-intersections": r.selfIntersections ?? "> 100 000",
  })),
);
console.log("toTrajectoryCSV, 10^6 rows by time (target < 1 s)");
console.table([
  { rows: results.trajectoryCSV.rows, ms: f(results.trajectoryCSV.ms, 0), MB: f(results.trajectoryCSV.megabytes, 1) },
]);

writeResults("core", results);
console.log("wrote bench/results/core.json");
