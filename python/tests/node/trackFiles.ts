// The JavaScript core's track files, for test_track_files.py: toTumCSV, toTrackSVG and toRosMap of
// every golden track case (tests/golden/trackCases.ts) with the default options, of some with
// scale, ds, page, pen and map options, and of hand-set tracks (handTrack: an edited golden track,
// one with a cap, one that breaks a condition); and the sentences of bad options. Writes
// <dir>/track-files.json and each map's PNG as <dir>/map-<k>.png (the bytes as the core wrote them).
import { writeFileSync } from "node:fs";
import { join } from "node:path";
import {
  generate,
  generateTrack,
  handTrack,
  toRosMap,
  toTrackJSON,
  toTrackSVG,
  toTumCSV,
  type TrackLoop,
  type ViaPoint,
} from "../../../src/core/index.ts";
import { TRACK_CASES } from "../../../tests/golden/trackCases.ts";

const dir = process.argv[2];
type Options = Record<string, unknown>;
const files: unknown[] = [];
const maps: unknown[] = [];
const errors: unknown[] = [];
let mapCount = 0;

/** How the Python side makes the same loop again. */
type Source =
  | { kind: "case"; seed: string; params: Options; options: Options }
  | { kind: "hand"; seed: string; params: Options; via: readonly ViaPoint[]; width: number; gap?: number; kmax?: number };

function write(source: Source, g: TrackLoop, csv: Options[], svg: Options[], ros: Options[]): void {
  files.push({
    source,
    json: toTrackJSON(g),
    csv: csv.map((options) => ({ options, text: toTumCSV(g, options) })),
    svg: svg.map((options) => ({ options, text: toTrackSVG(g, options) })),
  });
  for (const options of ros) {
    const { png, yaml } = toRosMap(g, options);
    const file = `map-${mapCount++}.png`;
    writeFileSync(join(dir, file), png);
    maps.push({ source, options, yaml, file });
  }
}

const CSV_OPTIONS: Options[] = [{ scale: 0.1, ds: 0.5 }, { scale: 0.05 }, { ds: 3 }, { scale: 2.5, ds: 7 }, { ds: 0.2 }];
const SVG_OPTIONS: Options[] = [
  { scale: 4, size: "A3", orientation: "landscape" },
  { size: "A4", fit: true },
  { size: { width: 11, height: 17, unit: "in" }, fit: true, margin: 0, orientation: "landscape" },
  { scale: 0.5, strokeWidth: 1, tolerance: 0.1, stroke: "#ff0000", layer: "Cut <&> 'here' \"now\"" },
  { size: "Letter", orientation: "portrait", scale: 6.5 },
  { margin: 0, tolerance: 0.002 },
  { size: { width: 500, height: 400, unit: "mm" }, scale: 3, stroke: "rgb(10, 20, 30)" },
];
const ROS_OPTIONS: Options[] = [
  { scale: 0.1 },
  { scale: 0.05, resolution: 0.05, border: 0 },
  { resolution: 2, border: 10, image: "track ü \"q\".png" },
  { scale: 0.3, resolution: 0.13 },
];

TRACK_CASES.forEach((c, index) => {
  const g = generateTrack(c.params, c.seed, c.options);
  const extra = [0, 6, 12, 18, 20, 30].includes(index);
  write({ kind: "case", seed: c.seed, params: c.params, options: { ...c.options } }, g, extra ? [{}, ...CSV_OPTIONS] : [{}], extra ? [{}, ...SVG_OPTIONS] : [{}], extra ? [{}, ...ROS_OPTIONS] : [{}]);
});

// A seed with characters YAML 1.1 takes for line breaks: escaped in the comment lines.
{
  const c = { seed: "a\u2028b\u0085c \u{1F3CE} \"q\"", params: { viaPointCount: 8 }, options: { width: 20, gap: 10 } };
  write({ kind: "case", ...c }, generateTrack(c.params, c.seed, c.options), [{}], [{}], [{ scale: 0.1 }]);
}

// Hand-set tracks: a golden track with one via point moved, the same with a cap, and the seed's own
// draw (it crosses itself: still written, the failure in its stats).
const base = generateTrack({ viaPointCount: 8 }, "misty-heron-42", { width: 20, gap: 10 });
const via = base.contour.viaPoints.map((p, k) => (k === 2 ? { ...p, x: p.x + 7.5, vy: p.vy * 1.1 } : p));
const hands: Source[] = [
  { kind: "hand", seed: "misty-heron-42", params: { viaPointCount: 8 }, via, width: 20, gap: 10 },
  { kind: "hand", seed: "misty-heron-42", params: { viaPointCount: 8 }, via, width: 12, kmax: 0.05 },
  { kind: "hand", seed: "alpha", params: {}, via: generate({}, "alpha").contour.viaPoints, width: 20 },
];
for (const h of hands) {
  if (h.kind !== "hand") continue;
  const options = h.kmax === undefined ? { width: h.width, gap: h.gap } : { width: h.width, gap: h.gap, kmax: h.kmax };
  const g = handTrack(generate(h.params, h.seed, h.via), options);
  write(h, g, [{}, { scale: 0.1, ds: 0.25 }], [{}, { size: "A4", fit: true, stroke: "rgb(1,\ufeff2,3)" }], [{}, { scale: 0.1 }]);
}

const BAD: [string, Options][] = [
  ["csv", { scale: 0 }],
  ["csv", { scale: -1 }],
  ["csv", { scale: 2e9 }],
  ["csv", { scale: "2" }],
  ["csv", { ds: 0 }],
  ["csv", { ds: 1e-9 }],
  ["csv", { ds: 1e10 }],
  ["svg", { margin: -1 }],
  ["svg", { margin: 1001 }],
  ["svg", { strokeWidth: 0 }],
  ["svg", { strokeWidth: "thin" }],
  ["svg", { tolerance: 0.001 }],
  ["svg", { tolerance: 20 }],
  ["svg", { fit: "yes" }],
  ["svg", { fit: true, scale: 2 }],
  ["svg", { fit: true }],
  ["svg", { orientation: "landscape" }],
  ["svg", { layer: "" }],
  ["svg", { layer: "x".repeat(101) }],
  ["svg", { stroke: "red;x" }],
  ["svg", { stroke: "black\n" }],
  ["svg", { stroke: "rgb(1,\u00852,3)" }],
  ["svg", { stroke: "rgb(1,\u001c2,3)" }],
  ["svg", { size: "B5" }],
  ["svg", { size: 5 }],
  ["svg", { size: { width: 10, height: 10, unit: "cm" } }],
  ["svg", { size: { width: 0, height: 10, unit: "mm" } }],
  ["svg", { size: { width: 10, height: "10", unit: "in" } }],
  ["svg", { size: { width: 10, height: 400, unit: "in" } }],
  ["svg", { size: "A4", orientation: "sideways" }],
  ["svg", { size: "A5", scale: 0.1 }],
  ["svg", { size: "A4", fit: true, margin: 200 }],
  ["svg", { size: "A4", fit: true, margin: 105 }],
  ["svg", { scale: 0 }],
  ["ros", { scale: 0 }],
  ["ros", { resolution: 1e-7 }],
  ["ros", { resolution: 2e6 }],
  ["ros", { resolution: 100 }],
  ["ros", { resolution: 0.001 }],
  ["ros", { border: -1 }],
  ["ros", { image: "" }],
  ["ros", { image: "a\nb.png" }],
  ["ros", { image: "a\u2028b.png" }],
  ["ros", { image: "a\u0085b.png" }],
  ["ros", { image: "x".repeat(256) }],
  ["ros", { image: 5 }],
];
const writers = { csv: toTumCSV, svg: toTrackSVG, ros: toRosMap } as Record<string, (g: TrackLoop, o: Options) => unknown>;
for (const [writer, options] of BAD) {
  try {
    writers[writer](base, options);
    throw new Error(`${writer} ${JSON.stringify(options)} was accepted`);
  } catch (e) {
    const err = e as Error;
    if (err.message.endsWith("was accepted")) throw err;
    errors.push({ writer, options, name: err.name, message: err.message });
  }
}
// A loop of length 0 (every via point at one spot, at rest) has no start pose.
const still = Array.from({ length: 3 }, () => ({ x: 5, y: 5, vx: 0, vy: 0, ax: 0, ay: 0 }));
const refused = (() => {
  try {
    handTrack(generate({}, "still", still), { width: 20 });
  } catch (e) {
    return e as Error;
  }
  throw new Error("a loop of length 0 was accepted");
})();
errors.push({ writer: "hand", via: still, name: refused.name, message: refused.message });
writeFileSync(join(dir, "track-files.json"), JSON.stringify({ files, maps, errors }));
