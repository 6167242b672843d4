// The friction ellipse's retimed laps from the JavaScript core, for python/tests/test_retime_ellipse.py
// (committed; rerun after a change to src/core/retime's ellipse passes):
//   npx tsx python/tests/node/retimeEllipse.ts
// writes python/tests/data/retime-ellipse.json:
// - cases: loops (seeds and params across their ranges, via points given) × ellipse limits (alat,
//   along, adec equal and different, tiny and huge, vmax binding and not): the lap time, the
//   phases, the box lap time for the same limits, and a SHA-256 of the whole span list (every
//   span's kind, segment, w0, w1, s0, s1, u0, u1, t0, first panel and count, then the lap time and
//   every panel's and node's numbers, as little-endian doubles) so that the Python port's spans
//   and nodes are checked to the bit, not only what the profile shows;
// - refused: what the core throws (its class and sentence) for ellipse limits without alat or
//   along, for a loop of length 0, and for loops that stop (via points at rest).

import { createHash } from "node:crypto";
import { writeFileSync } from "node:fs";
import { buildContour, generate, retime, type Contour } from "../../../src/core/index.ts";
import { checkContour } from "../../../src/core/contour/contourData.ts";
import { checkRetimeLimits, type RetimeLimits } from "../../../src/core/retime/limits.ts";
import { buildSpans } from "../../../src/core/retime/profile.ts";

type Via = { x: number; y: number; vx: number; vy: number; ax: number; ay: number };
type Loop = { seed: string; params: Record<string, number> } | { via: Via[]; stepSize: number };

const contourOf = (loop: Loop): Contour =>
  "via" in loop ? buildContour(loop.via, loop.stepSize) : generate(loop.params, loop.seed).contour;

/** The span list's numbers in one stream of doubles, hashed. */
function spansHash(contour: Contour, limits: RetimeLimits): { count: number; panels: number; sha256: string } {
  const spans = buildSpans(checkContour(contour), checkRetimeLimits(limits));
  const values: number[] = [spans.count];
  for (let k = 0; k < spans.count; k++) {
    values.push(spans.kind[k], spans.segment[k], spans.w0[k], spans.w1[k], spans.s0[k], spans.s1[k]);
    values.push(spans.u0[k], spans.u1[k], spans.t0[k], spans.firstPanel[k], spans.panelCount[k]);
  }
  values.push(spans.t0[spans.count]);
  for (const v of spans.panels) values.push(v);
  const bytes = new Uint8Array(Float64Array.from(values).buffer);
  return { count: spans.count, panels: spans.panels.length, sha256: createHash("sha256").update(bytes).digest("hex") };
}

const moving: Loop[] = [
  { seed: "misty-heron-42", params: {} },
  { seed: "alpha", params: { viaPointCount: 9 } },
  { seed: "big", params: { stepSize: 1000, viaPointCount: 3 } },
  { seed: "tiny", params: { stepSize: 0.001, viaPointCount: 5 } },
  { seed: "knots", params: { viaPointCount: 16, accThresh: 1000 } },
  { seed: "wide", params: { viaPointCount: 6, minX: -10000, maxX: 10000, minY: 0, maxY: 5, velThresh: 2000 } },
  {
    via: [
      { x: 0, y: 0, vx: 10, vy: 0, ax: 0, ay: 1 },
      { x: 100.5, y: 20, vx: 0, vy: 10, ax: -1, ay: 0 },
      { x: 40, y: 80, vx: -10, vy: -5, ax: 0, ay: 0.25 },
    ],
    stepSize: 1,
  },
];
const ellipseLimits: RetimeLimits[] = [
  // adec defaults to along (equal)
  { vmax: 30, alat: 9.81, along: 3, grip: "ellipse" },
  { vmax: 30, alat: 9.81, along: 3, adec: 5, grip: "ellipse" },
  // vmax above every ceiling that matters (not binding) and far below (binding everywhere but the tight turns)
  { vmax: 300, alat: 9.81, along: 2, adec: 8, grip: "ellipse" },
  { vmax: 5, alat: 20, along: 4, adec: 8, grip: "ellipse" },
  { vmax: 50, alat: 20, along: 20, adec: 20, grip: "ellipse" },
  { vmax: 1e9, alat: 1e9, along: 1e9, adec: 1e9, grip: "ellipse" },
  { vmax: 1, alat: 1e-9, along: 1e-9, grip: "ellipse" },
];

const cases = moving.flatMap((loop) =>
  ellipseLimits.map((limits) => {
    const contour = contourOf(loop);
    const profile = retime(contour, limits);
    const box = retime(contour, { ...limits, grip: "box" });
    return {
      loop,
      limits,
      lapTime: profile.lapTime,
      boxLapTime: box.lapTime,
      phases: profile.phases.map((p) => [p.kind, p.from, p.to]),
      spans: spansHash(contour, limits),
    };
  }),
);

const refusal = (loop: Loop, limits: unknown) => {
  try {
    retime(contourOf(loop), limits as RetimeLimits);
  } catch (e) {
    const error = e as Error;
    return { loop, limits, error: error.name, message: error.message };
  }
  throw new Error(`expected a refusal for ${JSON.stringify({ loop, limits })}`);
};
const atRest = (x: number, y: number): Via => ({ x, y, vx: 0, vy: 0, ax: 0, ay: 0 });
const ellipse = { vmax: 30, alat: 9.81, along: 3, grip: "ellipse" };
const refused = [
  refusal(moving[0], { vmax: 30, along: 3, grip: "ellipse" }),
  refusal(moving[0], { vmax: 30, alat: 9.81, grip: "ellipse" }),
  refusal(moving[0], { vmax: 30, grip: "ellipse" }),
  refusal(moving[0], { vmax: 30, alat: 9.81, adec: 3, grip: "ellipse" }),
  refusal({ via: [atRest(1, 1)], stepSize: 1 }, ellipse),
  refusal({ via: [atRest(5, -2), atRest(5, -2)], stepSize: 3 }, ellipse),
  // Loops that stop: every via point at rest (velThresh 0), and one at rest among moving ones.
  refusal({ seed: "slow", params: { velThresh: 0 } }, ellipse),
  refusal({ seed: "a", params: { velThresh: 0, viaPointCount: 12 } }, { ...ellipse, adec: 5 }),
  refusal({ seed: "slow", params: { velThresh: 0, accThresh: 0 } }, ellipse),
  refusal(
    {
      via: [
        { x: 0, y: 0, vx: 10, vy: 0, ax: 0, ay: 1 },
        atRest(100, 20),
        { x: 40, y: 80, vx: -10, vy: -5, ax: 0, ay: 0.25 },
      ],
      stepSize: 2.5,
    },
    ellipse,
  ),
];

writeFileSync(
  new URL("../data/retime-ellipse.json", import.meta.url),
  `${JSON.stringify({ cases, refused }, null, 1)}\n`,
);
const slower = cases.filter((c) => c.lapTime >= c.boxLapTime).length;
console.log(`wrote ${cases.length} ellipse laps (${slower} no faster than the box's) and ${refused.length} refusals`);
for (const c of cases) {
  if (c.lapTime < c.boxLapTime) console.log(`ellipse faster than box: ${JSON.stringify(c.loop)} ${JSON.stringify(c.limits)} ${c.lapTime} < ${c.boxLapTime}`);
}
