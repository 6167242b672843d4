// Fixtures for python/tests/test_formats.py: the robot formats (src/formats) of many loops, as the
// TypeScript writes them, into python/tests/data/formats.json (committed; rerun after a change to
// src/formats or the core's tables):
//   npx tsx python/tests/node/formats.ts
// - nodes / vandermonde: crazyflie.ts's Chebyshev–Lobatto points (written out there) and their
//   powers by repeated products, the rows of its interpolation;
// - crazyflie, rosPath, rosMultiDOF: loops of many seeds and parameters (1 to 100 via points, T from
//   0.001 to 10 000, stalls at via points), scales and origins, yaw zero and tangent, own timing
//   and retimed (box grip, stalls included);
// - atan2, sincos: Math.atan2 at inputs of every magnitude and the special values, Math.sin and
//   Math.cos up to 2^19·π/2 (the package's are fdlibm's, as V8's);
// - errors: the sentences of bad options (numbers as num() writes them);
// - tum, crazyflieRetimed: retimed laps (box grip) of the same kind of loops.
// The Crazyflie exports keep their CSV and the number of files, not the files (the CSV's rows cut
// in runs of maxPieces).

import { writeFileSync } from "node:fs";
import { generate, type RetimeLimits } from "../../../src/core/index.ts";
import {
  toCrazyflieCSV,
  toRetimedCrazyflieCSV,
  toRosMultiDOFYAML,
  toRosPathYAML,
  toTumRaceline,
  type CrazyflieOptions,
  type RetimedCrazyflieOptions,
  type RosOptions,
} from "../../../src/formats/index.ts";
import { NODES } from "../../../src/formats/crazyflie.ts";

type Params = Record<string, number>;
interface Loop {
  seed: string;
  params: Params;
}

const loops: Loop[] = [
  { seed: "misty-heron-42", params: {} },
  { seed: "seven", params: { viaPointCount: 7, stepSize: 12.5 } },
  { seed: "stall-v", params: { viaPointCount: 6, velThresh: 0 } },
  { seed: "stall-a", params: { viaPointCount: 5, velThresh: 0, accThresh: 0 } },
  { seed: "tiny-T", params: { viaPointCount: 3, stepSize: 0.001 } },
  { seed: "huge-T", params: { viaPointCount: 20, stepSize: 10000, velThresh: 2000 } },
  { seed: "forty", params: { viaPointCount: 40, accThresh: 1000 } },
  { seed: "one", params: { viaPointCount: 1 } },
  { seed: "two", params: { viaPointCount: 2, velThresh: 50 } },
  { seed: "hundred", params: { viaPointCount: 100, velThresh: 2000 } },
  { seed: "far-box", params: { viaPointCount: 9, minX: -1e6, maxX: -999000, minY: 2e5, maxY: 2.01e5 } },
  { seed: "🦜 emoji", params: { viaPointCount: 11, stepSize: 3 } },
];
const loop = (i: number) => loops[i];
const contourOf = (l: Loop) => generate(l.params, l.seed).contour;

const crazyflieCases: [number, CrazyflieOptions][] = [
  [0, {}],
  [0, { yaw: "tangent" }],
  [1, { duration: 60, scale: 0.01, origin: { x: 400, y: 300 }, height: 1.5, yaw: "tangent" }],
  [2, { yaw: "tangent" }],
  [3, { yaw: "tangent", duration: 7 }],
  [4, { yaw: "tangent", duration: 2 }],
  [5, { yaw: "tangent", scale: 2.5, height: -0.25 }],
  [6, { yaw: "tangent" }],
  [6, { maxPieces: 5, scale: 0.001, origin: { x: -3.5, y: 1e3 } }],
  [7, { yaw: "tangent" }],
  [8, { yaw: "tangent", duration: 0.1 }],
  [9, { yaw: "tangent", maxPieces: 31, duration: 100 }],
  [10, { yaw: "tangent", origin: { x: -999500, y: 200500 }, scale: 0.5 }],
  [11, { yaw: "zero", duration: 1e-3, height: 0 }],
];

const box = (vmax: number, alat?: number, along?: number, adec?: number): RetimeLimits => ({
  vmax,
  ...(alat !== undefined ? { alat } : {}),
  ...(along !== undefined ? { along } : {}),
  ...(adec !== undefined ? { adec } : {}),
});

const rosCases: [number, RosOptions][] = [
  [0, { count: 12 }],
  [0, { count: 25, by: "length", frameId: "odom", height: 2 }],
  [1, { count: 14, duration: 60, scale: 0.01, origin: { x: 400, y: 300 }, jointName: "drone_1" }],
  [2, { count: 18 }], // rows at the via points: stalls keep the previous heading
  [3, { count: 20, by: "length" }],
  [4, { count: 9, duration: 1e4 }],
  [5, { count: 40, scale: 1e-3 }],
  [6, { count: 30, by: "length", origin: { x: 1, y: -2 } }],
  [9, { count: 50 }],
  [11, { count: 22, frameId: "wörld/ünïcode" }],
  [0, { count: 15, limits: box(200, 500, 100, 150) }],
  [0, { count: 16, by: "length", limits: box(50), scale: 0.1 }],
  [2, { count: 24, limits: box(300, 800, 200) }],
  [3, { count: 20, by: "length", limits: box(100, 300, 50, 80), origin: { x: 500, y: 500 } }],
  [1, { count: 10, limits: { vmax: 1000, alat: 2000, grip: "box" } }],
];

const retimedCases: [number, RetimeLimits, { count: number; scale?: number; origin?: { x: number; y: number } }][] = [
  [0, box(200, 500, 100, 150), { count: 20 }],
  [0, box(60, 9.81, 3, 6), { count: 30, scale: 0.05 }],
  [1, box(500, 1000), { count: 25, origin: { x: 400, y: 300 } }],
  [2, box(300, 800, 200), { count: 24 }],
  [3, box(100, 300, 50, 80), { count: 15, scale: 2 }],
  [4, box(0.5, 2), { count: 12 }],
  [5, box(5000, 1e5, 2000, 3000), { count: 40 }],
  [6, box(400, 2000, 500), { count: 60 }],
  [8, box(100), { count: 10 }],
  [7, box(1000, 5000, 1000, 1000), { count: 50, scale: 0.01 }],
  [10, box(500, 2000, 300), { count: 21, origin: { x: -999500, y: 200500 } }],
  [11, box(30, 100, 10, 20), { count: 33 }],
];

const retimedCrazyflieCases: [number, RetimeLimits, RetimedCrazyflieOptions][] = [
  [0, box(200, 500, 100, 150), {}],
  [0, box(60, 9.81, 3, 6), { tolerance: 1e-3, yaw: "tangent" }],
  [1, box(500, 1000), { scale: 0.01, origin: { x: 400, y: 300 }, height: 1.2, yaw: "tangent" }],
  [2, box(300, 800, 200), { yaw: "tangent" }],
  [3, box(100, 300, 50, 80), { maxPieces: 8 }],
  [4, box(0.5, 2), { yaw: "tangent" }],
  [5, box(5000, 1e5, 2000, 3000), { tolerance: 1e6 }],
  [8, box(100), {}],
  [11, box(30, 100, 10, 20), { yaw: "tangent", tolerance: 1e-2 }],
  [10, box(500, 2000, 300), { tolerance: 1e-3, maxPieces: 31, origin: { x: -999500, y: 200500 }, yaw: "tangent" }],
  [7, box(1000, 5000, 1000, 1000), { scale: 0.01 }],
];

/** An export without its files (they are the CSV's rows cut in runs of maxPieces: the test cuts them). */
function withoutFiles<T extends { files: string[] }>(e: T): Omit<T, "files"> & { fileCount: number } {
  const { files, ...rest } = e;
  return { ...rest, fileCount: files.length };
}

const crazyflie = crazyflieCases.map(([i, options]) => ({
  ...loop(i),
  options,
  ...withoutFiles(toCrazyflieCSV(contourOf(loop(i)), options)),
}));
const rosPath = rosCases.map(([i, options]) => ({ ...loop(i), options, text: toRosPathYAML(contourOf(loop(i)), options) }));
const rosMultiDOF = rosCases.map(([i, options]) => ({
  ...loop(i),
  options,
  text: toRosMultiDOFYAML(contourOf(loop(i)), options),
}));
const tum = retimedCases.map(([i, limits, options]) => ({
  ...loop(i),
  limits,
  options,
  text: toTumRaceline(contourOf(loop(i)), limits, options),
}));
const crazyflieRetimed = retimedCrazyflieCases.map(([i, limits, options]) => ({
  ...loop(i),
  limits,
  options,
  ...withoutFiles(toRetimedCrazyflieCSV(contourOf(loop(i)), limits, options)),
}));

// crazyflie.ts's rows: powers by repeated products (its `**`-free Vandermonde).
const vandermonde = NODES.map((x) => {
  const row = [1];
  for (let k = 1; k < 8; k++) row.push(row[k - 1] * x);
  return row;
});

/** A double as JSON holds it: −0, ±Infinity and NaN as strings. */
const num = (v: number) =>
  Number.isNaN(v) ? "NaN" : Object.is(v, -0) ? "-0" : v === Infinity ? "Infinity" : v === -Infinity ? "-Infinity" : v;
// Math.atan2 at inputs of every magnitude and sign, x = 1 (fdlibm's atan path), and the special values.
let state = 0x2545f491;
const uniform = () => {
  state ^= state << 13;
  state ^= state >>> 17;
  state ^= state << 5;
  return (state >>> 0) / 2 ** 32;
};
const wide = () => (uniform() - 0.5) * 2 * 10 ** (Math.floor(uniform() * 48) - 24);
const atan2: (number | string)[][] = [];
for (let i = 0; i < 2000; i++) {
  const y = i % 7 === 0 ? uniform() - 0.5 : wide();
  const x = i % 5 === 0 ? 1 : i % 11 === 0 ? -wide() * 1e-30 : wide();
  atan2.push([y, x, Math.atan2(y, x)].map(num));
}
// Math.sin and Math.cos (the yaw quaternions) at angles of every size up to 2^19·π/2.
const sincos: (number | string)[][] = [];
for (let i = 0; i < 2000; i++) {
  const x = i % 3 === 0 ? (uniform() - 0.5) * 100 : i % 3 === 1 ? wide() % 8e5 : (uniform() - 0.5) * 1.6e6;
  sincos.push([x, Math.sin(x), Math.cos(x)].map(num));
}
const specials = [0, -0, 1, -1, 0.5, Infinity, -Infinity, 5e-324, -1e-320, 1e300, 2 ** 66, -(2 ** 70), NaN];
for (const y of specials) for (const x of specials) atan2.push([y, x, Math.atan2(y, x)].map(num));

/** The sentence a bad option gets (the Python names it in snake_case). */
function refusal(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    return (e as Error).message;
  }
  throw new Error("expected a refusal");
}
const c0 = contourOf(loop(0));
const errors = [
  ...[0, -1, NaN, Infinity].map((scale) => ({ fn: "crazyflie", options: { scale }, message: refusal(() => toCrazyflieCSV(c0, { scale })) })),
  ...[0, -2, Infinity].map((duration) => ({ fn: "crazyflie", options: { duration }, message: refusal(() => toCrazyflieCSV(c0, { duration })) })),
  ...[NaN, Infinity].map((height) => ({ fn: "crazyflie", options: { height }, message: refusal(() => toCrazyflieCSV(c0, { height })) })),
  ...["north", ""].map((yaw) => ({ fn: "crazyflie", options: { yaw }, message: refusal(() => toCrazyflieCSV(c0, { yaw: yaw as "zero" })) })),
  ...[0, 2.5, -3].map((maxPieces) => ({ fn: "crazyflie", options: { maxPieces }, message: refusal(() => toCrazyflieCSV(c0, { maxPieces })) })),
  ...[0, 2.5, 1e8].map((count) => ({ fn: "rosPath", options: { count }, message: refusal(() => toRosPathYAML(c0, { count })) })),
  { fn: "rosPath", options: { count: 5, by: "space" }, message: refusal(() => toRosPathYAML(c0, { count: 5, by: "space" as "time" })) },
  { fn: "rosPath", options: { count: 5, duration: 5, limits: { vmax: 3 } }, message: refusal(() => toRosPathYAML(c0, { count: 5, duration: 5, limits: { vmax: 3 } })) },
  { fn: "rosPath", options: { count: 5, limits: { vmax: 0 } }, message: refusal(() => toRosPathYAML(c0, { count: 5, limits: { vmax: 0 } })) },
  { fn: "rosPath", options: { count: 5, duration: -1 }, message: refusal(() => toRosPathYAML(c0, { count: 5, duration: -1 })) },
  { fn: "rosPath", options: { count: 5, frameId: "" }, message: refusal(() => toRosPathYAML(c0, { count: 5, frameId: "" })) },
  { fn: "rosMultiDOF", options: { count: 5, jointName: "" }, message: refusal(() => toRosMultiDOFYAML(c0, { count: 5, jointName: "" })) },
  { fn: "rosMultiDOF", options: { count: 5, height: Infinity }, message: refusal(() => toRosMultiDOFYAML(c0, { count: 5, height: Infinity })) },
  { fn: "tum", limits: { vmax: -1 }, options: { count: 5 }, message: refusal(() => toTumRaceline(c0, { vmax: -1 }, { count: 5 })) },
  { fn: "tum", limits: { vmax: 5 }, options: { count: 0 }, message: refusal(() => toTumRaceline(c0, { vmax: 5 }, { count: 0 })) },
  { fn: "tum", limits: { vmax: 5 }, options: { count: 5, scale: -1 }, message: refusal(() => toTumRaceline(c0, { vmax: 5 }, { count: 5, scale: -1 })) },
  ...[0, -1, NaN].map((tolerance) => ({
    fn: "crazyflieRetimed",
    limits: { vmax: 50 },
    options: { tolerance },
    message: refusal(() => toRetimedCrazyflieCSV(c0, { vmax: 50 }, { tolerance })),
  })),
  { fn: "crazyflieRetimed", limits: { vmax: 50 }, options: { maxPieces: 0 }, message: refusal(() => toRetimedCrazyflieCSV(c0, { vmax: 50 }, { maxPieces: 0 })) },
].map((e) => ({ ...e, options: Object.fromEntries(Object.entries(e.options).map(([k, v]) => [k, typeof v === "number" ? num(v) : v])) }));
const out = new URL("../data/formats.json", import.meta.url);
writeFileSync(
  out,
  `${JSON.stringify({ nodes: NODES, vandermonde, atan2, sincos, errors, crazyflie, rosPath, rosMultiDOF, tum, crazyflieRetimed }, null, 1)}\n`,
);
