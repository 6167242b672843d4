// The JavaScript core's Export JSON of tracks and of retimed loops, for test_file_json.py: the
// `track` and `retime` objects and the link keys they add, byte for byte. One JSON line a case.
import { writeFileSync } from "node:fs";
import { generate, generateTrack, retime, toJSON, type RetimeLimits } from "../../../src/core/index.ts";
import { TRACK_CASES } from "../../../tests/golden/trackCases.ts";

const out = process.argv[2];
const lines: string[] = [];
for (const c of TRACK_CASES.slice(0, 12)) {
  lines.push(JSON.stringify({ kind: "track", seed: c.seed, params: c.params, options: c.options, json: toJSON(generateTrack(c.params, c.seed, c.options)) }));
}
const limits: RetimeLimits[] = [
  { vmax: 30 },
  { vmax: 30, alat: 9.81 },
  { vmax: 12.5, alat: 3, along: 2 },
  { vmax: 1e9, alat: 1e-9, along: 4, adec: 6 },
  { vmax: 8, along: 2, adec: 2 },
];
for (const [i, seed] of ["misty-heron-42", "drive-1", "ü-seed", "0", "stall"].entries()) {
  const params = { viaPointCount: 3 + 2 * i, stepSize: [1, 10, 0.5, 1000, 7][i] };
  const g = generate(params, seed);
  for (const l of limits) {
    lines.push(JSON.stringify({ kind: "retime", seed, params, limits: l, json: toJSON(g, { retime: retime(g.contour, l) }) }));
  }
}
// A retimed track: both objects, the track's first.
const t = generateTrack({ viaPointCount: 8 }, "alpha", { width: 20, gap: 10, kmax: 0.5 });
lines.push(JSON.stringify({ kind: "both", seed: "alpha", params: { viaPointCount: 8 }, options: { width: 20, gap: 10, kmax: 0.5 }, limits: { vmax: 30, alat: 9.81 }, json: toJSON(t, { retime: retime(t.contour, { vmax: 30, alat: 9.81 }) }) }));
writeFileSync(out, `${lines.join("\n")}\n`);
