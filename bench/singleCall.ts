// One call at a time: contour.pointAtLength(s) against contour.pointAt(t), each call returning
// its { x, y }, on the default loop (n = 5). Part of `npm run bench` (bench/core.ts); on its own,
// `npx tsx bench/singleCall.ts`. With OLD_TREE set to a checkout of another tree (its
// node_modules linked in), that tree's core is loaded into the same process and the two are
// measured alternately, run by run, so that both see the same machine at the same moments.
// They share the realm, though: object literals of one shape share a hidden class across the two
// copies, so one tree's stores can change how the other's fields are held (one reason the
// samplers' scratch in evaluate.ts is an object of its own class).

import { execFileSync } from "node:child_process";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import seedrandom from "seedrandom";
import * as current from "../src/core/index.ts";

type Core = typeof current;
type Contour = current.Contour;
/** One timed pass: every input once, the sum of the coordinates (so that nothing is elided). */
type Pass = (contour: Contour, inputs: Float64Array) => number;

const CALLS = 200_000;
const RUNS = 7;
const WARM_UPS = 5;
const SHORT_WARM_UPS = 400;
const SHORT_PASS = 500;
const SEED = "sampling";

/**
 * A pass of its own for each tree and method, compiled from its own source text (the tree's name
 * in it, or the engine's cache of compiled sources would hand back one function for both): a
 * shared loop would see both trees' contour classes and call through a polymorphic site, and its
 * speed would depend on the order the trees ran in.
 */
function makePass(tree: string, method: "pointAt" | "pointAtLength"): Pass {
  return new Function(
    "contour",
    "inputs",
    `// ${JSON.stringify(tree)}
    let sum = 0;
    for (let i = 0; i < inputs.length; i++) {
      const p = contour.${method}(inputs[i]);
      sum += p.x + p.y;
    }
    return sum;`,
  ) as Pass;
}

/** A pass's wall-clock and CPU times in ms (CPU time leaves out what other processes took). */
interface Timing {
  wall: number;
  cpu: number;
}

interface Subject {
  name: string;
  contour: Contour;
  naive: Pass;
  uniform: Pass;
  times: Float64Array;
  lengths: Float64Array;
  naiveMs: Timing[];
  uniformMs: Timing[];
}

function subject(name: string, core: Core, fractions: Float64Array): Subject {
  const { contour } = core.generate({}, SEED);
  return {
    name,
    contour,
    naive: makePass(name, "pointAt"),
    uniform: makePass(name, "pointAtLength"),
    times: fractions.map((u) => u * contour.period),
    lengths: fractions.map((u) => u * contour.length),
    naiveMs: [],
    uniformMs: [],
  };
}

let sink = 0;

const cpuNow = () => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};

function timed(pass: Pass, contour: Contour, inputs: Float64Array): Timing {
  const c0 = cpuNow();
  const t0 = performance.now();
  sink += pass(contour, inputs);
  const t1 = performance.now();
  return { wall: t1 - t0, cpu: cpuNow() - c0 };
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** One tree's figures: medians of the runs, in ns per call. */
export interface TreeFigures {
  pointAtNsPerCall: number;
  pointAtLengthNsPerCall: number;
  /** median pointAtLength time / median pointAt time (wall clock): the figure */
  ratio: number;
  /** the median of the runs' own ratios, for comparison */
  medianOfRunRatios: number;
  /** the same from CPU time, which a busy machine disturbs less */
  cpu: { pointAtNsPerCall: number; pointAtLengthNsPerCall: number; ratio: number };
}

export interface SingleCallFigures {
  viaPointCount: number;
  seed: string;
  calls: number;
  runs: number;
  current: TreeFigures;
  /** The tree at OLD_TREE, measured in the same runs; null without OLD_TREE. */
  old: (TreeFigures & { path: string; commit: string | null }) | null;
}

/** The commit checked out at `path`, if it is the top of a git work tree. */
function commitAt(path: string): string | null {
  try {
    const git = (...args: string[]) => execFileSync("git", ["-C", path, ...args], { encoding: "utf8" }).trim();
    return git("rev-parse", "--show-toplevel") === resolve(path) ? git("rev-parse", "HEAD") : null;
  } catch {
    return null;
  }
}

function figuresOf(s: Subject): TreeFigures {
  const ns = (ms: number) => (ms * 1e6) / CALLS;
  const naive = median(s.naiveMs.map((t) => t.wall));
  const uniform = median(s.uniformMs.map((t) => t.wall));
  const naiveCpu = median(s.naiveMs.map((t) => t.cpu));
  const uniformCpu = median(s.uniformMs.map((t) => t.cpu));
  return {
    pointAtNsPerCall: ns(naive),
    pointAtLengthNsPerCall: ns(uniform),
    ratio: uniform / naive,
    medianOfRunRatios: median(s.uniformMs.map((u, k) => u.wall / s.naiveMs[k].wall)),
    cpu: { pointAtNsPerCall: ns(naiveCpu), pointAtLengthNsPerCall: ns(uniformCpu), ratio: uniformCpu / naiveCpu },
  };
}

/**
 * The figures for this tree and, when `oldTree` is the path of another checkout, for that tree
 * measured in the same runs: 200 000 random inputs (s uniform in [0, L), t in [0, n·T), from the
 * same fractions), 7 runs alternating the trees and the methods' order, medians.
 */
export async function singleCallFigures(oldTree?: string): Promise<SingleCallFigures> {
  const random = seedrandom("single-call");
  const fractions = Float64Array.from({ length: CALLS }, () => random());
  const subjects = [subject("current", current, fractions)];
  const old = oldTree !== undefined && oldTree !== "" ? resolve(oldTree) : null;
  if (old !== null) {
    const url = pathToFileURL(resolve(old, "src/core/index.ts")).href;
    subjects.push(subject(`old ${old}`, (await import(url)) as Core, fractions));
  }
  // Warm-up in short passes first, so that each pass is compiled whole, with type feedback from
  // every line of it: warmed by long passes only, a pass runs the code compiled on the fly inside
  // its first loop (on-stack replacement), which comes out better or worse from one process to
  // the next (pointAtLength by 15 ns a call, either way).
  for (let k = 0; k < SHORT_WARM_UPS; k++) {
    for (const s of subjects) {
      sink += s.naive(s.contour, s.times.subarray(0, SHORT_PASS));
      sink += s.uniform(s.contour, s.lengths.subarray(0, SHORT_PASS));
    }
  }
  for (let k = 0; k < WARM_UPS; k++) {
    for (const s of subjects) {
      timed(s.naive, s.contour, s.times);
      timed(s.uniform, s.contour, s.lengths);
    }
  }
  for (let run = 0; run < RUNS; run++) {
    const order = run % 2 === 0 ? subjects : [...subjects].reverse();
    for (const s of order) {
      if (run % 4 < 2) {
        s.naiveMs.push(timed(s.naive, s.contour, s.times));
        s.uniformMs.push(timed(s.uniform, s.contour, s.lengths));
      } else {
        s.uniformMs.push(timed(s.uniform, s.contour, s.lengths));
        s.naiveMs.push(timed(s.naive, s.contour, s.times));
      }
    }
  }
  if (!Number.isFinite(sink)) throw new Error("the passes' sum is not finite");
  return {
    viaPointCount: subjects[0].contour.viaPointCount,
    seed: SEED,
    calls: CALLS,
    runs: RUNS,
    current: figuresOf(subjects[0]),
    old: old === null ? null : { path: old, commit: commitAt(old), ...figuresOf(subjects[1]) },
  };
}

export function printSingleCallFigures(figures: SingleCallFigures): void {
  const { current: now, old } = figures;
  console.log(
    `\nOne pointAtLength(s) per call vs one pointAt(t) per call (n = ${figures.viaPointCount}, ${figures.calls} random inputs, median of ${figures.runs}; target ≤ 1.5×)`,
  );
  const row = (tree: string, r: TreeFigures) => ({
    tree,
    "pointAt ns/call": r.pointAtNsPerCall.toFixed(2),
    "pointAtLength ns/call": r.pointAtLengthNsPerCall.toFixed(2),
    ratio: r.ratio.toFixed(3),
    "median of run ratios": r.medianOfRunRatios.toFixed(3),
    "CPU ns/call (pointAt, pointAtLength)": `${r.cpu.pointAtNsPerCall.toFixed(2)}, ${r.cpu.pointAtLengthNsPerCall.toFixed(2)}`,
    "CPU ratio": r.cpu.ratio.toFixed(3),
  });
  console.table([
    row("this tree", now),
    ...(old === null ? [] : [row(`old: ${old.commit?.slice(0, 7) ?? old.path}`, old)]),
  ]);
  if (old === null) console.log("(OLD_TREE=<checkout of another tree> measures it beside this one)");
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? "").href) {
  printSingleCallFigures(await singleCallFigures(process.env.OLD_TREE));
}
