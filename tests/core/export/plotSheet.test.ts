// A plot sheet (issue 20): 12 loops on one page, each in its own cell and its own Inkscape layer
// named by its seed, each path the single plotter page's for that cell (same seam), moved into
// place; the metadata holds every loop's link and the sheet's plot time.

import { describe, expect, it } from "vitest";
import { fromFile, generate, toJSON, toPlotSheet, toSVG } from "../../../src/core/index.ts";

const loops = Array.from({ length: 12 }, (_, i) => generate({ viaPointCount: 4 + (i % 3) }, `sheet-${i}`));

describe("toPlotSheet", () => {
  it("puts 12 loops in 12 layers named by their seeds, each inside its cell on the page", () => {
    const sheet = toPlotSheet(loops, { size: "A4", orientation: "landscape", margin: 10, gutter: 5, columns: 4 });
    expect(sheet).toMatch(/<svg [^>]*width="297mm" height="210mm" viewBox="0 0 297 210">/);
    const layers = [
      ...sheet.matchAll(/<g inkscape:groupmode="layer" inkscape:label="([^"]*)" id="(layer\d+)">\n<path d="([^"]*)"/g),
    ];
    expect(layers.map((m) => m[1])).toEqual(loops.map((g) => g.seed));
    expect(new Set(layers.map((m) => m[2])).size).toBe(12);
    // 4 columns, 3 rows: cells of (277 − 15)/4 × (190 − 10)/3 mm.
    const cellW = (277 - 15) / 4;
    const cellH = (190 - 10) / 3;
    layers.forEach((m, i) => {
      const xs = [...m[3].matchAll(/[ML](-?[\d.]+) (-?[\d.]+)/g)].map((p) => [Number(p[1]), Number(p[2])]);
      const x0 = 10 + (i % 4) * (cellW + 5);
      const y0 = 10 + Math.floor(i / 4) * (cellH + 5);
      for (const [x, y] of xs) {
        expect(x).toBeGreaterThanOrEqual(x0 - 1e-3);
        expect(x).toBeLessThanOrEqual(x0 + cellW + 1e-3);
        expect(y).toBeGreaterThanOrEqual(y0 - 1e-3);
        expect(y).toBeLessThanOrEqual(y0 + cellH + 1e-3);
      }
      // The single page's path at the cell's size, seam and all, moved by the cell's corner.
      const single = toSVG(loops[i].contour, { size: { width: cellW, height: cellH, unit: "mm" }, margin: 0, seam: 0 });
      const first = /<path d="M(-?[\d.]+) (-?[\d.]+)/.exec(single)!;
      expect(xs[0][0]).toBeCloseTo(Number(first[1]) + x0, 3);
      expect(xs[0][1]).toBeCloseTo(Number(first[2]) + y0, 3);
    });
    expect([...sheet.matchAll(/<ql:link>/g)]).toHaveLength(12);
    expect(sheet).toMatch(/<ql:plot pen-down-mm="[\d.]+" pen-up-mm="[\d.]+" seconds="[\d.]+"/);
    // fromFile reads the sheet as its first loop.
    const read = fromFile(sheet);
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(toJSON(loops[0]));
  });

  it("refuses cells too small, bad columns and no loops, naming the value", () => {
    expect(() => toPlotSheet([])).toThrow(/loops must be 1 to 400 results of generate/);
    expect(() => toPlotSheet(loops, { columns: 13 })).toThrow(
      /columns must be a whole number from 1 to 12 \(the loops\), got 13/,
    );
    expect(() => toPlotSheet(loops, { size: "A5", margin: 73, gutter: 5 })).toThrow(
      /leave cells of .* mm: use a larger page/,
    );
    expect(() => toPlotSheet(loops, { gutter: -1 })).toThrow(/gutter must be a number of mm from 0, got -1/);
    expect(toPlotSheet([loops[0]], { size: { width: 500, height: 100, unit: "mm" } })).toContain('id="layer1"');
  });
});
