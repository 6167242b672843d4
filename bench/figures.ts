// The figures' and the trajectory table's costs (issue 21): contourStats at n = 5, 100 and 1 000
// (defaults, T = 10; target ≤ 5 ms at n = 100) and toTrajectoryCSV of 10^6 rows (target ≤ 1 s).
// `npm run bench:figures`. Each figure is the median wall time and the least CPU time (user +
// system, process.cpuUsage) over the runs: on a loaded machine the CPU time is the steadier one.
// With OLD_TREE set to a checkout of another tree, that tree's core and this one's are measured
// in child processes taken in turn, old then new, ROUNDS times (separate processes, as one
// process's first-loaded copy runs measurably faster than a second, identical one), and the
// answers are checked to be the same.

import { execFileSync } from "node:child_process";
import { resolve } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import type * as CoreModule from "../src/core/index.ts";

type Core = typeof CoreModule;

interface Figure {
  readonly name: string;
  readonly wallMs: number;
  readonly cpuMs: number;
  /** What the call returned (crossings, bytes), to check the trees agree. */
  readonly answer: number | null;
}

function measure(name: string, run: () => number | null, runs: number): Figure {
  let answer = run(); // warm-up
  const walls: number[] = [];
  const cpus: number[] = [];
  for (let r = 0; r < runs; r++) {
    const c0 = process.cpuUsage();
    const t0 = performance.now();
    answer = run();
    const t1 = performance.now();
    const c = process.cpuUsage(c0);
    walls.push(t1 - t0);
    cpus.push((c.user + c.system) / 1000);
  }
  walls.sort((a, b) => a - b);
  return { name, wallMs: walls[walls.length >> 1], cpuMs: Math.min(...cpus), answer };
}

async function figuresOf(coreIndex: string): Promise<Figure[]> {
  const core = (await import(pathToFileURL(coreIndex).href)) as Core;
  const figures: Figure[] = [];
  for (const [n, runs] of [
    [5, 200],
    [100, 30],
    [1000, 5],
  ] as const) {
    const contour = core.generate({ viaPointCount: n }, "stats").contour;
    figures.push(measure(`contourStats n=${n}`, () => core.contourStats(contour).selfIntersections, runs));
  }
  const loop = core.generate({}, "export");
  figures.push(
    measure("toTrajectoryCSV 10^6 rows", () => core.toTrajectoryCSV(loop, { count: 1_000_000, by: "time" }).length, 5),
  );
  return figures;
}

const here = fileURLToPath(import.meta.url);
const child = process.argv.indexOf("--child");
if (child >= 0) {
  process.stdout.write(JSON.stringify(await figuresOf(process.argv[child + 1])));
} else {
  const current = resolve(here, "../../src/core/index.ts");
  const old = process.env.OLD_TREE;
  const trees = old ? { old: resolve(old, "src/core/index.ts"), new: current } : { new: current };
  const rounds = old ? Number(process.env.ROUNDS ?? 3) : 1;
  const table: Record<string, Record<string, string>> = {};
  const answers = new Map<string, number | null>();
  const best = new Map<string, Figure>();
  for (let round = 0; round < rounds; round++) {
    for (const [tree, index] of Object.entries(trees)) {
      const out = execFileSync(process.execPath, [...process.execArgv, here, "--child", index], {
        encoding: "utf8",
        maxBuffer: 1 << 24,
      });
      for (const f of JSON.parse(out) as Figure[]) {
        const key = `${f.name} (${tree})`;
        if (answers.has(f.name) && answers.get(f.name) !== f.answer)
          throw new Error(`${f.name}: the trees disagree (${answers.get(f.name)} and ${f.answer})`);
        answers.set(f.name, f.answer);
        const b = best.get(key);
        // Per tree, the round with the least CPU time (the least disturbed one).
        if (!b || f.cpuMs < b.cpuMs) best.set(key, f);
      }
    }
  }
  for (const [key, f] of best) {
    table[key] = {
      "wall ms (median)": f.wallMs.toFixed(2),
      "cpu ms (least)": f.cpuMs.toFixed(2),
      answer: String(f.answer),
    };
  }
  console.log(`contourStats (defaults, T = 10; target ≤ 5 ms at n = 100) and toTrajectoryCSV (target ≤ 1 s)`);
  console.table(table);
}
