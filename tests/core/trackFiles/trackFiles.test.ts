// The files track tools read, read back by independent readers: the TUM CSV by numpy's loadtxt as
// TUMFTM's import_track.py calls it (and Python's csv module), the map's PNG by ffmpeg (pixels) and
// node's zlib (the stream), its YAML by the `yaml` package, the SVG's paths by a regex. The map is
// checked against the centre line itself: one free ring holding every centre-line point and nothing
// farther than w/2 plus a pixel from it.

import { execFileSync } from "node:child_process";
import { existsSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { inflateSync } from "node:zlib";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { parse as parseYAML } from "yaml";
import {
  generate,
  generateTrack,
  MAX_MAP_PIXELS,
  parseQuery,
  toJSON,
  toRosMap,
  toTrackJSON,
  toTrackSVG,
  toTumCSV,
  type Generated,
  type GeneratedTrack,
} from "../../../src/core/index.ts";
import { encodeGreyPNG } from "../../../src/core/trackFiles/png.ts";

const PYTHON = "python/.venv/bin/python";
let dir = "";
let track: GeneratedTrack;
let tight: GeneratedTrack;

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), "quintic-trackfiles-"));
  track = generateTrack({ viaPointCount: 8 }, "misty-heron-42", { width: 20, gap: 10 });
  tight = generateTrack({ viaPointCount: 12 }, "tight-bends-3", { width: 30, gap: 5, kmax: 0.05 });
}, 60_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

/** The centre line sampled densely in arc length: [x, y] pairs. */
function centreLine(g: GeneratedTrack, count: number): number[][] {
  return Array.from({ length: count }, (_, k) => {
    const p = g.contour.pointAt(g.contour.tAtLength((k * g.contour.length) / count));
    return [p.x, p.y];
  });
}

/** Distance from (x, y) to the segments k of a closed polyline (all of them by default). */
function distanceToPolyline(line: number[][], x: number, y: number, segments?: readonly number[]): number {
  let best = Infinity;
  const n = segments?.length ?? line.length;
  for (let q = 0; q < n; q++) {
    const k = segments === undefined ? q : segments[q];
    const [ax, ay] = line[k];
    const [bx, by] = line[(k + 1) % line.length];
    const dx = bx - ax;
    const dy = by - ay;
    const u = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)));
    best = Math.min(best, Math.hypot(ax + u * dx - x, ay + u * dy - y));
  }
  return best;
}

/** The distance to a closed polyline for points within `reach` of it (Infinity farther): a bucket grid of cell `reach`. */
function nearDistance(line: number[][], reach: number): (x: number, y: number) => number {
  const cells = new Map<string, number[]>();
  line.forEach(([ax, ay], k) => {
    const [bx, by] = line[(k + 1) % line.length];
    for (
      let i = Math.floor((Math.min(ax, bx) - reach) / reach);
      i <= Math.floor((Math.max(ax, bx) + reach) / reach);
      i++
    ) {
      for (
        let j = Math.floor((Math.min(ay, by) - reach) / reach);
        j <= Math.floor((Math.max(ay, by) + reach) / reach);
        j++
      ) {
        const key = `${i},${j}`;
        if (!cells.has(key)) cells.set(key, []);
        cells.get(key)!.push(k);
      }
    }
  });
  return (x, y) => {
    const list = cells.get(`${Math.floor(x / reach)},${Math.floor(y / reach)}`);
    return list === undefined ? Infinity : distanceToPolyline(line, x, y, list);
  };
}

describe("toTumCSV", () => {
  it("is read by numpy.loadtxt as TUMFTM reads its tracks: rows Δs apart from the start pose, widths w/2 × scale", () => {
    const scale = 0.1;
    const ds = 0.5;
    const text = toTumCSV(track, { scale, ds });
    expect(text.split("\n")[0]).toBe("# x_m,y_m,w_tr_right_m,w_tr_left_m");
    const file = join(dir, "centre.csv");
    writeFileSync(file, text);
    const script = [
      "import csv, json, sys, numpy as np",
      "a = np.loadtxt(sys.argv[1], comments='#', delimiter=',')",
      "rows = [r for r in csv.reader(open(sys.argv[1])) if not r[0].startswith('#')]",
      "print(json.dumps({'shape': list(a.shape), 'np': a.tolist(), 'csv': [[float(v) for v in r] for r in rows]}))",
    ].join("\n");
    const out = JSON.parse(execFileSync(PYTHON, ["-c", script, file], { encoding: "utf8", maxBuffer: 1 << 26 }));
    const L = track.contour.length * scale;
    const rows = Math.ceil(L / ds);
    expect(out.shape).toEqual([rows, 4]);
    expect(out.csv).toEqual(out.np);
    const a: number[][] = out.np;
    const start = track.track.start;
    expect(a[0][0]).toBeCloseTo(start.x * scale, 12);
    expect(a[0][1]).toBeCloseTo(start.y * scale, 12);
    for (const r of a) {
      expect(r[2]).toBe(0.5 * 20 * scale);
      expect(r[3]).toBe(0.5 * 20 * scale);
    }
    // Each row on the centre line, consecutive rows one step apart: a chord, at most the arc and
    // shorter by at most step³κ²/24, each row's s within docs/format.md's 1e-9·L of its place (the
    // accuracy of tAtLength); the last row not repeating the first.
    const step = L / rows;
    const kappa = track.track.stats.maxCurvature / scale;
    const placed = 2e-9 * L;
    for (let k = 0; k < rows; k++) {
      const [x0, y0] = a[k];
      const [x1, y1] = a[(k + 1) % rows];
      const chord = Math.hypot(x1 - x0, y1 - y0);
      expect(chord).toBeLessThanOrEqual(step + placed);
      expect(chord).toBeGreaterThanOrEqual(step - (step ** 3 * kappa ** 2) / 24 - placed);
    }
    expect(step).toBeLessThanOrEqual(ds);
    const line = centreLine(track, 4000).map(([x, y]) => [x * scale, y * scale]);
    for (let k = 0; k < rows; k += 37) expect(distanceToPolyline(line, a[k][0], a[k][1])).toBeLessThan(1e-3);
  }, 30_000);

  it("takes 1 m steps by default and says where it begins; refuses bad options in a sentence", () => {
    const text = toTumCSV(track);
    const lines = text.trimEnd().split("\n");
    expect(lines.length - 2).toBe(Math.ceil(track.contour.length));
    expect(lines[1]).toMatch(/begins at the start pose/);
    expect(() => toTumCSV(track, { ds: 0 })).toThrow(/ds must be 0 < ds ≤ 1000000000 \(metres\), got 0/);
    expect(() => toTumCSV(track, { scale: Number.NaN })).toThrow(/scale must be a number.*got NaN/);
    expect(() => toTumCSV(track, { ds: 1e-9 })).toThrow(/more than the 1000000 allowed: use ds ≥/);
    expect(() => toTumCSV(track, { step: 1 } as never)).toThrow(/no option "step" \(allowed: scale, ds\)/);
    expect(() => toTumCSV(generate({}, "misty-heron-42") as never)).toThrow(/expects the result of generateTrack/);
  });
});

/** The map's pixels through ffmpeg, and its size through ffprobe. */
function decodePNG(png: Uint8Array, name: string): { width: number; height: number; pixels: Uint8Array } {
  const file = join(dir, name);
  writeFileSync(file, png);
  const probe = execFileSync(
    "ffprobe",
    ["-v", "error", "-select_streams", "v:0", "-show_entries", "stream=width,height,pix_fmt", "-of", "json", file],
    { encoding: "utf8" },
  );
  const stream = JSON.parse(probe).streams[0];
  expect(stream.pix_fmt).toBe("gray");
  const pixels = execFileSync("ffmpeg", ["-v", "error", "-i", file, "-f", "rawvideo", "-pix_fmt", "gray", "-"], {
    maxBuffer: 1 << 28,
  });
  return { width: stream.width, height: stream.height, pixels: new Uint8Array(pixels) };
}

/** Connected components (4-neighbours) of the pixels where `inside` holds. */
function components(width: number, height: number, inside: (i: number) => boolean): number {
  const seen = new Uint8Array(width * height);
  let count = 0;
  const stack: number[] = [];
  for (let i0 = 0; i0 < width * height; i0++) {
    if (seen[i0] || !inside(i0)) continue;
    count++;
    seen[i0] = 1;
    stack.push(i0);
    while (stack.length > 0) {
      const i = stack.pop()!;
      const x = i % width;
      const near = [x > 0 ? i - 1 : -1, x < width - 1 ? i + 1 : -1, i - width, i + width];
      for (const j of near) {
        if (j < 0 || j >= width * height || seen[j] || !inside(j)) continue;
        seen[j] = 1;
        stack.push(j);
      }
    }
  }
  return count;
}

describe("toRosMap", () => {
  for (const [name, scale, resolution] of [
    ["the default track at 0.5 m/pixel", 0.25, 0.5],
    ["a tight track with kmax at 1 m/pixel", 1, 1],
  ] as const) {
    it(`${name}: one free ring holding the centre line, nothing beyond the edges, origin mapping world to pixels`, () => {
      const g = name.startsWith("a tight") ? tight : track;
      const { png, yaml } = toRosMap(g, { scale, resolution, image: "ring.png" });
      const meta = parseYAML(yaml);
      expect(Object.keys(meta).sort()).toEqual(
        ["free_thresh", "image", "mode", "negate", "occupied_thresh", "origin", "resolution"].sort(),
      );
      expect(meta).toMatchObject({ image: "ring.png", resolution, negate: 0, mode: "trinary" });
      expect(meta.occupied_thresh).toBe(0.65);
      expect(meta.free_thresh).toBe(0.196);
      const [ox, oy, yaw] = meta.origin as number[];
      expect(yaw).toBe(0);
      const { width, height, pixels } = decodePNG(png, `${name.length}.png`);
      expect(new Set(pixels)).toEqual(new Set([0, 254]));
      // nav2_map_server's reading: p = (255 − value)/255, free below 0.196, occupied above 0.65.
      const free = (i: number) => (255 - pixels[i]) / 255 < meta.free_thresh;
      expect(components(width, height, free)).toBe(1);
      expect(components(width, height, (i) => !free(i))).toBe(2); // outside, and the hole
      const pixelOf = (x: number, y: number) => {
        const c = Math.floor((x * scale - ox) / resolution);
        const r = height - 1 - Math.floor((y * scale - oy) / resolution);
        expect(c >= 0 && c < width && r >= 0 && r < height).toBe(true);
        return r * width + c;
      };
      const line = centreLine(g, 3000);
      expect(line.filter(([x, y]) => !free(pixelOf(x, y)))).toEqual([]);
      // Every free pixel's centre within w/2 + a pixel of the centre line; every pixel whose centre
      // is more than a pixel inside the edges is free.
      const w = g.track.width;
      const pixel = resolution / scale; // in world units
      const distance = nearDistance(centreLine(g, 1500), w);
      const wrong: string[] = [];
      for (let i = 0; i < width * height; i += 1) {
        const cx = (ox + ((i % width) + 0.5) * resolution) / scale;
        const cy = (oy + (height - Math.floor(i / width) - 0.5) * resolution) / scale;
        const d = distance(cx, cy);
        if (free(i) ? d > w / 2 + pixel : d < w / 2 - pixel)
          wrong.push(`pixel ${i}, ${free(i) ? "free" : "occupied"} at ${d}`);
      }
      expect(wrong).toEqual([]);
      // The zlib stream inflates (node's zlib) to the rows ffmpeg decoded, each behind filter byte 0.
      const idat = png.subarray(41, 41 + new DataView(png.buffer, png.byteOffset).getUint32(33));
      const raw = inflateSync(idat);
      expect(raw.length).toBe((width + 1) * height);
      for (let r = 0; r < height; r++) {
        expect(raw[r * (width + 1)]).toBe(0);
        expect(
          Buffer.from(raw.subarray(r * (width + 1) + 1, (r + 1) * (width + 1))).equals(
            Buffer.from(pixels.subarray(r * width, (r + 1) * width)),
          ),
        ).toBe(true);
      }
    }, 120_000);
  }

  it("picks a resolution that keeps the image at most 4000 pixels a side, and refuses what cannot be a map", () => {
    const { png, yaml } = toRosMap(track);
    const meta = parseYAML(yaml);
    const series = [0.05, 0.1, 0.2, 0.5, 1, 2, 5];
    const at = series.indexOf(meta.resolution);
    expect(at).toBeGreaterThan(0);
    const view = new DataView(png.buffer, png.byteOffset);
    const side = Math.max(view.getUint32(16), view.getUint32(20));
    expect(side).toBeLessThanOrEqual(4000);
    // The next finer step would have been over 4000 pixels a side.
    expect((side - 2) * (meta.resolution / series[at - 1])).toBeGreaterThan(4000);
    expect(meta.image).toBe("map.png");
    expect(() => toRosMap(track, { resolution: 11 })).toThrow(
      /the track is 1\.818 pixels wide at resolution 11 m\/pixel, fewer than 2: use a resolution of at most 10/,
    );
    expect(() => toRosMap(track, { resolution: 0.01 })).toThrow(
      new RegExp(`pixels at resolution 0\\.01 m/pixel, more than the ${MAX_MAP_PIXELS} allowed`),
    );
    expect(() => toRosMap(track, { border: -1 })).toThrow(/border must be 0 ≤ border/);
    expect(() => toRosMap(track, { image: "a\nb.png" })).toThrow(/image must be a file name/);
  });
});

describe("the comment lines", () => {
  it("keep a seed with characters YAML 1.1 takes for line breaks on one line (PyYAML, as f1tenth_gym reads its maps)", () => {
    const g = generateTrack({ viaPointCount: 5 }, "a\u2028b\u0085c", { width: 20 });
    const { yaml } = toRosMap(g, { resolution: 1 });
    const file = join(dir, "seed.yaml");
    writeFileSync(file, yaml);
    const script = "import json, sys, yaml; print(json.dumps(yaml.safe_load(open(sys.argv[1], encoding='utf-8'))))";
    const read = JSON.parse(execFileSync(PYTHON, ["-c", script, file], { encoding: "utf8" }));
    expect(read).toEqual(parseYAML(yaml));
    expect(read.origin).toHaveLength(3);
    expect(yaml.split("\n")[0]).toContain('"a\\u2028b\\u0085c"');
    const csv = toTumCSV(g).split("\n");
    expect(csv[1]).toMatch(/^# quintic-loops track "a\\u2028b\\u0085c": begins at the start pose/);
  });
});

describe("encodeGreyPNG", () => {
  it("writes runs of every length around the deflate limits that zlib and ffmpeg read back", () => {
    const width = 700;
    const height = 3;
    const pixels = new Uint8Array(width * height);
    let at = 0;
    let value = 0;
    for (const run of [1, 2, 3, 4, 257, 258, 259, 260, 261, 262, 516, 517, 1, 7, 0]) {
      pixels.fill(value, at, Math.min(pixels.length, at + run));
      at += run;
      value = (value + 97) % 256;
    }
    for (; at < pixels.length; at++) pixels[at] = (at * 31) % 256;
    const png = encodeGreyPNG(width, height, pixels);
    const decoded = decodePNG(png, "runs.png");
    expect([decoded.width, decoded.height]).toEqual([width, height]);
    expect(Buffer.from(decoded.pixels).equals(Buffer.from(pixels))).toBe(true);
  });
});

describe("toTrackSVG", () => {
  it("draws both edges as closed paths w/2 either side of the centre line, at 1 world unit a mm by default", () => {
    const svg = toTrackSVG(track);
    const paths = [...svg.matchAll(/<path id="(left|right)-edge" d="([^"]*)"/g)];
    expect(paths.map((p) => p[1])).toEqual(["left", "right"]);
    const width = Number(/ width="([\d.]+)mm"/.exec(svg)![1]);
    const height = Number(/ height="([\d.]+)mm"/.exec(svg)![1]);
    const b = track.contour.bounds;
    const w = track.track.width;
    expect(width).toBeCloseTo(b.maxX - b.minX + w + 20, 1);
    expect(height).toBeCloseTo(b.maxY - b.minY + w + 20, 1);
    const line = centreLine(track, 4000);
    // Page mm → world: the path's box is the edges' box, 10 mm in from the page's sides.
    for (const [, , d] of paths) {
      expect(d.startsWith("M")).toBe(true);
      expect(d.endsWith("Z")).toBe(true);
      expect(d.match(/M/g)!.length).toBe(1);
      const pts = [...d.matchAll(/[ML](-?[\d.]+) (-?[\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);
      const minX = Math.min(...pts.map((p) => p[0]));
      const maxY = Math.max(...pts.map((p) => p[1]));
      expect(minX).toBeGreaterThanOrEqual(10 - 0.01);
      expect(maxY).toBeLessThanOrEqual(height - 10 + 0.01);
      for (let k = 0; k < pts.length; k += 11) {
        // World point: x = b.minX − w/2 + (mm − 10) (the box of the edges is that of the centre line ± w/2 to within a sample).
        const x = pts[k][0] - 10 + (b.minX - w / 2);
        const y = b.maxY + w / 2 - (pts[k][1] - 10);
        expect(Math.abs(distanceToPolyline(line, x, y) - w / 2)).toBeLessThan(0.05);
      }
    }
  }, 30_000);

  it("fills a page when asked and refuses a scale that does not fit", () => {
    const svg = toTrackSVG(track, { size: "A4", orientation: "landscape", fit: true });
    expect(svg).toContain('width="297mm" height="210mm"');
    expect(() => toTrackSVG(track, { size: "A4", scale: 0.5 })).toThrow(/more than the 190 × 277 mm inside the margin/);
    expect(() => toTrackSVG(track, { fit: true })).toThrow(/fit needs a page size/);
    expect(() => toTrackSVG(track, { scale: -1 })).toThrow(/scale must be 0 < scale/);
    // Half the short side as margin leaves 0 mm (it once gave "Infinity world units per mm").
    expect(() => toTrackSVG(track, { size: "A4", fit: true, margin: 105 })).toThrow(
      "margin 105 mm leaves no room on the page",
    );
  });
});

describe("toTrackJSON", () => {
  it("is the loop's JSON with the track object last and the track keys in its link; a loop without a track is unchanged", () => {
    const text = toTrackJSON(track);
    const doc = JSON.parse(text);
    const { track: object, ...rest } = doc;
    // toJSON of a track is this document; the same loop without its track writes what it always did.
    expect(text).toBe(toJSON(track));
    const loop = JSON.parse(toJSON({ ...track, track: undefined } as Generated));
    expect(loop.track).toBeUndefined();
    expect({ ...rest, query: loop.query }).toEqual(loop);
    expect(Object.keys(rest)).toEqual(Object.keys(loop));
    expect(rest.query).toBe(`${loop.query}&track=20&gap=10`);
    const read = parseQuery(rest.query);
    expect(read.problems).toEqual([]);
    expect(read.track).toEqual({ width: 20, gap: 10 });
    expect(Object.keys(doc).at(-1)).toBe("track");
    expect(Object.keys(object)).toEqual(["width", "gap", "attempts", "start"]);
    expect(object).toEqual({ width: 20, gap: 10, attempts: track.track.attempts, start: { ...track.track.start } });
    expect(Object.keys(object.start)).toEqual(["t", "s", "x", "y", "dx", "dy"]);
    expect(Object.keys(JSON.parse(toTrackJSON(tight)).track)).toEqual(["width", "gap", "kmax", "attempts", "start"]);
    expect(JSON.parse(toTrackJSON(tight)).track.kmax).toBe(0.05);
    expect(text).toBe(`${JSON.stringify({ ...rest, track: object }, null, 2)}\n`);
    expect(existsSync(dir)).toBe(true);
  });
});
