// A plot sheet's labels (issue 20): with `labels`, each cell's seed is drawn under its loop in a
// single-stroke font, as an open-stroke path of the loop's layer, never as <text> or a filled
// outline. The sheet is read back by Python's own XML parser (an independent reader), which also
// measures every path's pen-down length from the written d, as vpype would.

import { spawnSync } from "node:child_process";
import { describe, expect, it } from "vitest";
import { generate, toPlotSheet } from "../../../src/core/index.ts";
import { hasGlyph, strokeText } from "../../../src/core/export/strokeFont.ts";

const READER = String.raw`
import json, math, re, sys
import xml.etree.ElementTree as ET
root = ET.fromstring(sys.stdin.read())
SVG = "{http://www.w3.org/2000/svg}"
INK = "{http://www.inkscape.org/namespaces/inkscape}"
def strokes(d):
    out = []
    for cmd, x, y, z in re.findall(r"([ML])(-?[\d.]+) (-?[\d.]+)(Z?)", d):
        if cmd == "M": out.append([])
        out[-1].append((float(x), float(y)))
        if z: out[-1].append(out[-1][0])
    return out
def length(d):
    return sum(math.dist(a, b) for s in strokes(d) for a, b in zip(s, s[1:]))
layers = []
for g in root.iter(SVG + "g"):
    paths = [dict(p.attrib, strokes=strokes(p.get("d")), length=length(p.get("d"))) for p in g.iter(SVG + "path")]
    layers.append({"label": g.get(INK + "label"), "paths": paths})
plot = next((e for e in root.iter() if e.tag.endswith("}plot")), None)
print(json.dumps({
    "layers": layers,
    "texts": sum(1 for e in root.iter() if e.tag in (SVG + "text", SVG + "tspan")),
    "filled": sum(1 for e in root.iter(SVG + "path") if e.get("fill") != "none"),
    "penDown": float(plot.get("pen-down-mm")),
}))
`;

interface Read {
  layers: {
    label: string;
    paths: { id?: string; d: string; fill: string; stroke: string; strokes: [number, number][][]; length: number }[];
  }[];
  texts: number;
  filled: number;
  penDown: number;
}

function read(svg: string): Read {
  const run = spawnSync("python3", ["-c", READER], { input: svg, encoding: "utf8" });
  if (run.status !== 0) throw new Error(run.stderr);
  return JSON.parse(run.stdout) as Read;
}

const seeds = ["misty-heron-42", "Coral_Reef.7", "abc-xyz-09", "WXYZ: 1/2 (ok)!", "naïve-é", "s".repeat(64)];
const loops = seeds.map((seed, i) => generate({ viaPointCount: 4 + (i % 3) }, seed));

describe("toPlotSheet's labels", () => {
  it("draws each seed under its loop as an open-stroke path of its layer: no text, no fill", () => {
    const sheet = toPlotSheet(loops, { size: "A4", orientation: "landscape", columns: 3, labels: true });
    const doc = read(sheet);
    expect(doc.texts).toBe(0);
    expect(doc.filled).toBe(0);
    expect(doc.layers.map((l) => l.label)).toEqual(seeds);
    // Cells: (277 − 10)/3 × (190 − 5)/2 mm from (10, 10), gutter 5.
    const cellW = (277 - 2 * 5) / 3;
    const cellH = (190 - 5) / 2;
    doc.layers.forEach((layer, i) => {
      expect(layer.paths).toHaveLength(2);
      const [loop, label] = layer.paths;
      expect(label.id).toBe(`label${i + 1}`);
      expect(label.d).not.toContain("Z");
      expect(label.d).toMatch(/^(?:[ML]-?[\d.]+ -?[\d.]+)+$/);
      expect(label.fill).toBe("none");
      expect(label.stroke).toBe(loop.stroke);
      // One stroke a glyph stroke (characters the font lacks drawn as "?").
      const shown = [...seeds[i]].map((c) => (hasGlyph(c) ? c : "?")).join("");
      expect(label.strokes).toHaveLength(strokeText(shown).strokes.length);
      // The label lies in its cell, below its loop (the loop's lowest point above the label's top).
      const x0 = 10 + (i % 3) * (cellW + 5);
      const y0 = 10 + Math.floor(i / 3) * (cellH + 5);
      const pts = label.strokes.flat();
      const loopBottom = Math.max(...loop.strokes.flat().map((p) => p[1]));
      for (const [x, y] of pts) {
        expect(x).toBeGreaterThanOrEqual(x0 - 1e-3);
        expect(x).toBeLessThanOrEqual(x0 + cellW + 1e-3);
        expect(y).toBeGreaterThan(loopBottom);
        expect(y).toBeLessThanOrEqual(y0 + cellH + 1e-3);
      }
    });
    // (The 64-character seed is shrunk to fit its cell rather than cut: all its strokes are there.)
    // The plot time counts the labels' strokes: pen-down is the length of every path as written.
    const total = doc.layers.flatMap((l) => l.paths).reduce((sum, p) => sum + p.length, 0);
    expect(Math.abs(doc.penDown - total)).toBeLessThan(1e-2);
  });

  it("leaves the sheet as it was without labels, and refuses a label line that cannot fit", () => {
    const plain = toPlotSheet(loops, { columns: 3 });
    expect(toPlotSheet(loops, { columns: 3, labels: false })).toBe(plain);
    expect(plain).not.toContain('id="label');
    expect(read(plain).layers.every((l) => l.paths.length === 1)).toBe(true);
    // A4 portrait, 2 rows: cells of (277 − 5)/2 = 136 mm; a cap height of 110 mm needs 110·8/6 + 1.
    expect(() => toPlotSheet(loops, { columns: 3, labels: true, labelHeight: 110 })).toThrow(
      /cells of 136 mm leave no room for a label line of 147\.667 mm: use a smaller labelHeight or fewer rows/,
    );
    expect(() => toPlotSheet(loops, { labels: true, labelHeight: -1 })).toThrow(
      /labelHeight must be a number of mm from 0, got -1/,
    );
    expect(() => toPlotSheet(loops, { labels: true, labelHeight: 0 })).toThrow(/labelHeight must be above 0 mm, got 0/);
    expect(() => toPlotSheet(loops, { labels: "yes" as unknown as boolean })).toThrow(
      /labels must be true or false, got "yes"/,
    );
  });

  it("has a glyph for every character of the gallery's seed words and the ASCII letters and digits", () => {
    for (const c of "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_. ")
      expect(hasGlyph(c)).toBe(true);
    expect(hasGlyph("é")).toBe(false);
    // a: stem and bowl; -: one bar; 1: flag-and-stem and foot.
    const { strokes, width } = strokeText("a-1");
    expect(strokes.length).toBe(5);
    for (const stroke of strokes) {
      expect(stroke.length).toBeGreaterThanOrEqual(4);
      for (let k = 0; k < stroke.length; k += 2) {
        expect(stroke[k]).toBeGreaterThanOrEqual(0);
        expect(stroke[k]).toBeLessThanOrEqual(width);
        expect(stroke[k + 1]).toBeGreaterThanOrEqual(0);
        expect(stroke[k + 1]).toBeLessThanOrEqual(8);
      }
    }
  });
});
