// CLI throughput: `npm run bench:cli` (builds lib/ first). Runs the built command,
// `quintic-loops batch` at the default parameters into a JSON Lines file, with 1 and 2 worker
// threads, and reports loops per minute per core and the speed-up from 1 to 2 workers.
// Wall time of the whole process (start-up included), best of a few runs; prints a table and
// writes bench/results/cli.json. Targets (issue 10): ≥ 20 000 loops/min/core, and 2 workers
// within 20% of twice 1 worker's rate.

import { execFileSync } from "node:child_process";
import { mkdtempSync, rmSync, statSync } from "node:fs";
import { availableParallelism, cpus, loadavg, tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { writeResults } from "./results.ts";

const ROOT = resolve(import.meta.dirname, "..");
const CLI = join(ROOT, "lib/cli.js");
const COUNT = Number(process.env.BENCH_CLI_COUNT ?? 12_000);
const RUNS = Number(process.env.BENCH_CLI_RUNS ?? 3);
const FORMATS = ["jsonl", "csv"] as const;

interface Figure {
  format: string;
  jobs: number;
  count: number;
  seconds: number;
  loopsPerSecond: number;
  loopsPerMinute: number;
  loopsPerMinutePerCore: number;
  bytes: number;
}

const dir = mkdtempSync(join(tmpdir(), "quintic-bench-cli-"));

function once(format: string, jobs: number): { seconds: number; bytes: number } {
  const out = join(dir, `out.${format}`);
  const t0 = performance.now();
  execFileSync(
    process.execPath,
    [CLI, "batch", "-c", String(COUNT), "-f", format, "-o", out, "-j", String(jobs), "-q"],
    {
      stdio: "inherit",
    },
  );
  const seconds = (performance.now() - t0) / 1000;
  const bytes = statSync(out).size;
  rmSync(out);
  return { seconds, bytes };
}

function measure(format: string, jobs: number): Figure {
  const runs = Array.from({ length: RUNS }, () => once(format, jobs));
  const best = runs.reduce((a, b) => (b.seconds < a.seconds ? b : a));
  const perSecond = COUNT / best.seconds;
  return {
    format,
    jobs,
    count: COUNT,
    seconds: best.seconds,
    loopsPerSecond: perSecond,
    loopsPerMinute: 60 * perSecond,
    loopsPerMinutePerCore: (60 * perSecond) / jobs,
    bytes: best.bytes,
  };
}

const loadBefore = loadavg();
const figures: Figure[] = [];
for (const format of FORMATS) for (const jobs of [1, 2]) figures.push(measure(format, jobs));
const loadAfter = loadavg();
rmSync(dir, { recursive: true, force: true });

const fmt = (n: number) => Math.round(n).toLocaleString("en-US");
console.log(`quintic-loops batch, defaults, ${fmt(COUNT)} loops, best of ${RUNS} (wall time, start-up included)`);
console.log(`machine: ${availableParallelism()} cores (${cpus()[0]?.model ?? "?"}), load ${loadBefore[0].toFixed(2)}`);
console.log("format  jobs  seconds   loops/s   loops/min   loops/min/core");
for (const f of figures) {
  console.log(
    `${f.format.padEnd(6)}  ${String(f.jobs).padStart(4)}  ${f.seconds.toFixed(2).padStart(7)}  ${fmt(f.loopsPerSecond).padStart(8)}  ${fmt(f.loopsPerMinute).padStart(10)}  ${fmt(f.loopsPerMinutePerCore).padStart(15)}`,
  );
}
const speedUps = FORMATS.map((format) => {
  const [one, two] = [1, 2].map((jobs) => figures.find((f) => f.format === format && f.jobs === jobs) as Figure);
  const speedUp = two.loopsPerSecond / one.loopsPerSecond;
  return { format, speedUp, efficiency: speedUp / 2 };
});
for (const s of speedUps) {
  console.log(
    `${s.format}: speed-up 1 → 2 workers ${s.speedUp.toFixed(2)}× (${(100 * s.efficiency).toFixed(0)}% of linear)`,
  );
}
const jsonl1 = figures.find((f) => f.format === "jsonl" && f.jobs === 1) as Figure;
const jsonlSpeedUp = speedUps[0];
const targets = {
  loopsPerMinutePerCore: {
    target: 20_000,
    measured: jsonl1.loopsPerMinutePerCore,
    met: jsonl1.loopsPerMinutePerCore >= 20_000,
  },
  speedUp1to2: { target: 1.6, measured: jsonlSpeedUp.speedUp, met: jsonlSpeedUp.speedUp >= 1.6 },
};
console.log(
  `targets: ≥ 20,000 loops/min/core ${targets.loopsPerMinutePerCore.met ? "met" : "NOT met"}; speed-up ≥ 1.6× ${targets.speedUp1to2.met ? "met" : "NOT met"}`,
);
if (loadBefore[0] > 0.5 * availableParallelism()) {
  console.log(
    `note: the machine was busy (load ${loadBefore[0].toFixed(2)} → ${loadAfter[0].toFixed(2)}); figures are low bounds`,
  );
}

const results = {
  machine: { node: process.version, platform: process.platform, arch: process.arch, cores: availableParallelism() },
  loadAverage: { before: loadBefore[0], after: loadAfter[0] },
  command: `quintic-loops batch -c ${COUNT} -f <format> -o <file> -j <jobs> -q`,
  runs: RUNS,
  figures,
  speedUps,
  targets,
};
writeResults("cli", results);
