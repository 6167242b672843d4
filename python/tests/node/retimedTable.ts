// The retimed lap's readers and table from the JavaScript core, for python/tests/test_retimed_table.py,
// written into python/tests/data/retimed-table.json (committed; rerun after a change to the core's
// retiming or its table):
//   npx tsx python/tests/node/retimedTable.ts
// For each case (a loop and limits, box grip with stalls included, with and without alat, along,
// adec, and the friction ellipse on the loops that never stop):
// speedAt, ceilingAt and timeAt at a few dozen arc lengths (wrapped, negative, past L, at the
// phases' ends), lengthAtTime at a few dozen times, and the retimed CSV (by time and by length)
// and JSON as SHA-256 and length, with the CSV's first rows in full; and the sentences of bad
// options and limits.

import { createHash } from "node:crypto";
import { writeFileSync } from "node:fs";
import {
  generate,
  retime,
  sampleRetimed,
  toRetimedCSV,
  toRetimedJSON,
  type RetimedOptions,
  type RetimeLimits,
} from "../../../src/core/index.ts";

const root = new URL("../../../", import.meta.url);
const sha = (text: string) => createHash("sha256").update(text, "utf8").digest("hex");

interface Loop {
  seed: string;
  params: Record<string, number>;
}

// The box-grip loops of fixtures.ts's retime.json, with the stalling ones, and a few more across
// the parameters' ranges (many via points, a tiny and a huge step, a narrow box).
const loops: Loop[] = [
  { seed: "misty-heron-42", params: {} },
  { seed: "alpha", params: { viaPointCount: 9 } },
  { seed: "slow", params: { velThresh: 0 } },
  { seed: "big", params: { stepSize: 1000, viaPointCount: 3 } },
  { seed: "wide", params: { minX: -900000, maxX: 900000, minY: -5, maxY: 5, velThresh: 90000, accThresh: 3 } },
  { seed: "a", params: { velThresh: 0, viaPointCount: 12 } },
  { seed: "slow", params: { accThresh: 0 } },
  { seed: "slow", params: { velThresh: 0, accThresh: 0 } },
  { seed: "many", params: { viaPointCount: 40, randPointCount: 200 } },
  { seed: "tiny", params: { stepSize: 0.001, viaPointCount: 4 } },
  { seed: "narrow", params: { minX: -1, maxX: 1, minY: -1, maxY: 1, velThresh: 1, accThresh: 1 } },
  { seed: "🦊 fox", params: { viaPointCount: 6, stepSize: 3 } },
];

// Limits as multiples of a loop's own scale (its length over its own lap time, and that squared
// over its length), so that each case holds every phase whatever the loop's size.
const limitSets: ((v: number, a: number) => RetimeLimits)[] = [
  (v) => ({ vmax: v }),
  (v, a) => ({ vmax: 3 * v, alat: a }),
  (v, a) => ({ vmax: v, alat: a, along: 0.3 * a }),
  (v, a) => ({ vmax: 2 * v, alat: 2 * a, along: 0.4 * a, adec: 0.8 * a }),
  (v, a) => ({ vmax: 1e9, alat: a, adec: 0.2 * a }),
  (v) => ({ vmax: 0.5 * v, along: 1e-9 }),
  (v, a) => ({ vmax: v, along: 0.5 * a }),
];

/** A round number near x (two significant digits, within 1e-8 … 1e8), so the limits read as given. */
const round2 = (x: number) => Number(Math.min(1e8, Math.max(1e-8, x)).toPrecision(2));

const cases = [];
for (const [index, loop] of loops.entries()) {
  const result = generate(loop.params, loop.seed);
  const contour = result.contour;
  const L = contour.length;
  const own = L / (contour.viaPointCount * contour.stepSize);
  const v = round2(own);
  const a = round2((20 * own * own) / L);
  // The first four loops take every limit set; the stalling loops and the extra ones three; the
  // loops that never stop ("narrow" does, at t = 30) one friction ellipse too (the ellipse refuses
  // a loop that stops).
  const sets = index < 4 ? [...limitSets] : [limitSets[1], limitSets[3], limitSets[4]];
  if (loop.params.velThresh !== 0 && loop.params.accThresh !== 0 && loop.seed !== "narrow") {
    sets.push((v, a) => ({ vmax: v, alat: a, along: 0.3 * a, adec: 0.5 * a, grip: "ellipse" }));
  }
  for (const make of sets) {
    const limits = make(v, a);
    const profile = retime(contour, limits);
    const T = profile.lapTime;
    const s: number[] = [0, L, -L / 3, 2.5 * L, 1e-300, L * (1 - 2 ** -52), -1e-9 * L];
    for (let i = 0; i < 24; i++) s.push(((i + 0.37) * L) / 24);
    for (const p of profile.phases.slice(0, 6)) s.push(p.from, p.to, 0.5 * (p.from + p.to));
    const t: number[] = [0, T, -T / 7, 3.25 * T, 1e-300, T * (1 - 2 ** -52)];
    for (let i = 0; i < 24; i++) t.push(((i + 0.61) * T) / 24);
    for (const x of s.slice(7, 19)) t.push(profile.timeAt(x));
    const count = 257;
    const csvTime = toRetimedCSV(contour, limits, { count, by: "time" });
    const csvLength = toRetimedCSV(contour, limits, { count, by: "length" });
    const json = toRetimedJSON(result, limits, { count: 33, by: "time" });
    cases.push({
      seed: loop.seed,
      params: loop.params,
      limits,
      lapTime: T,
      length: L,
      phases: profile.phases.length,
      s,
      speedAt: s.map((x) => profile.speedAt(x)),
      ceilingAt: s.map((x) => profile.ceilingAt(x)),
      timeAt: s.map((x) => profile.timeAt(x)),
      t,
      lengthAtTime: t.map((x) => profile.lengthAtTime(x)),
      count,
      csv: {
        time: { sha256: sha(csvTime), length: csvTime.length, head: csvTime.split("\n").slice(0, 6) },
        length: { sha256: sha(csvLength), length: csvLength.length, head: csvLength.split("\n").slice(0, 6) },
      },
      json: { count: 33, by: "time", sha256: sha(json), length: json.length },
    });
  }
}

// The sentences of sampleRetimed's bad options (and bad limits: options are checked first).
const plain = generate({ viaPointCount: 4 }, "errors").contour;
const bad: [unknown, unknown, unknown][] = [
  [0, "time", { vmax: 3 }],
  [-4, "length", { vmax: 3 }],
  [1.5, "time", { vmax: 3 }],
  [10_000_001, "time", { vmax: 3 }],
  [1e300, "time", { vmax: 3 }],
  ["5", "time", { vmax: 3 }],
  [null, "time", { vmax: 3 }],
  [true, "time", { vmax: 3 }],
  [[5], "time", { vmax: 3 }],
  [5, "speed", { vmax: 3 }],
  [5, null, { vmax: 3 }],
  [5, 3, { vmax: 3 }],
  [5, "Time", { vmax: 3 }],
  [0, "speed", { alat: 3 }],
  [5, "time", { alat: 3 }],
  [5, "time", { vmax: 0 }],
  [5, "time", { vmax: 3, along: -1 }],
  [5, "time", { vmax: 3, grip: "tyre" }],
];
const errors = bad.map(([count, by, limits]) => {
  try {
    sampleRetimed(plain, limits as RetimeLimits, { count, by } as unknown as RetimedOptions);
    return { count, by, limits, error: null };
  } catch (e) {
    return { count, by, limits, error: (e as Error).name, message: (e as Error).message };
  }
});

writeFileSync(
  new URL("python/tests/data/retimed-table.json", root),
  `${JSON.stringify({ cases, errors }, null, 1)}\n`,
);
console.log(`wrote ${cases.length} retimed cases and ${errors.length} bad options`);
