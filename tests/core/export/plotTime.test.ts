// Plot time (issue 20): the pen-down length a plotter page's metadata states is the length of the
// path as written, measured here as vpype measures a path (the sum of its segments, Z included)
// from the SVG's own text; the pen-up travel is home to the start and back; the estimate is the
// trapezoid of each move at the AxiDraw's default speeds.

import { describe, expect, it } from "vitest";
import { AXIDRAW_DEFAULTS, fileMetadata, generate, plotTime, toSVG } from "../../../src/core/index.ts";

/** vpype-style: every subpath's M/L points, Z closing it, summed segment by segment. */
function pathLength(d: string): { length: number; start: [number, number] } {
  const commands = [...d.matchAll(/([MLZ])\s*(?:(-?[\d.]+)[ ,](-?[\d.]+))?/g)];
  let length = 0;
  let start: [number, number] = [0, 0];
  let at: [number, number] = [0, 0];
  for (const [, c, x, y] of commands) {
    const p: [number, number] = c === "Z" ? start : [Number(x), Number(y)];
    if (c === "M") start = p;
    else length += Math.hypot(p[0] - at[0], p[1] - at[1]);
    at = p;
  }
  return { length, start: [Number(commands[0][2]), Number(commands[0][3])] };
}

function plotAttributes(svg: string): Record<string, string> {
  const tag = /<ql:plot ([^>]*)\/>/.exec(svg)![1];
  return Object.fromEntries([...tag.matchAll(/([\w-]+)="([^"]*)"/g)].map((m) => [m[1], m[2]]));
}

describe("plot time", () => {
  it("states the written path's own length (vpype-style), the pen-up travel home and back, and the time", () => {
    for (const [seed, seam] of [
      ["plotted-1", 0],
      ["plotted-2", 123.4],
    ] as const) {
      const g = generate({ viaPointCount: 7 }, seed);
      const svg = toSVG(g.contour, {
        size: "A4",
        orientation: "landscape",
        margin: 15,
        seam,
        metadata: fileMetadata(g),
      });
      const d = /<path d="([^"]*)"/.exec(svg)![1];
      const { length, start } = pathLength(d);
      const stated = plotAttributes(svg);
      expect(Math.abs(Number(stated["pen-down-mm"]) - length)).toBeLessThan(5e-4 + 1e-9 * length);
      expect(Math.abs(Number(stated["pen-up-mm"]) - 2 * Math.hypot(...start))).toBeLessThan(5e-4);
      const v = AXIDRAW_DEFAULTS;
      const travel = Math.hypot(...start);
      const expected =
        length / v.penDownSpeed +
        v.penDownSpeed / v.acceleration +
        2 * (travel / v.penUpSpeed + v.penUpSpeed / v.acceleration);
      expect(Math.abs(Number(stated.seconds) - expected)).toBeLessThan(0.05 + 1e-9);
      expect(stated.speeds).toBe("AxiDraw defaults: pen down 50.2 mm/s, pen up 150.6 mm/s, 1016 mm/s²");
      // Without metadata the page is as it always was: no plot element.
      expect(toSVG(g.contour, { size: "A4", seam })).not.toContain("ql:plot");
    }
  });

  it("times each move as a trapezoid, or a triangle when too short to reach its speed", () => {
    const speeds = { penDownSpeed: 10, penUpSpeed: 20, acceleration: 100 };
    // Home → (3, 4): 5 mm up (v²/a = 4 ≤ 5: trapezoid); 30 mm down; (33, 4) → home: √1105 mm up.
    const t = plotTime([[3, 4, 33, 4]], speeds);
    expect(t.penDown).toBe(30);
    expect(t.penUp).toBeCloseTo(5 + Math.sqrt(33 * 33 + 16), 12);
    const up = (d: number) => d / 20 + 20 / 100;
    expect(t.seconds).toBeCloseTo(up(5) + (30 / 10 + 10 / 100) + up(Math.sqrt(1105)), 12);
    // Out 0.25 mm and back, 0.5 mm down with v²/a = 1: a triangle, 2√(d/a); no pen-up travel.
    expect(plotTime([[0, 0, 0.25, 0, 0, 0]], speeds)).toEqual({
      penDown: 0.5,
      penUp: 0,
      seconds: 2 * Math.sqrt(0.5 / 100),
    });
    expect(plotTime([], speeds)).toEqual({ penDown: 0, penUp: 0, seconds: 0 });
    expect(() => plotTime([[0, 0]], { ...speeds, acceleration: 0 })).toThrow(
      /acceleration must be a positive finite number, got 0/,
    );
  });
});
