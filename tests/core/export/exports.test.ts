import { describe, expect, it } from "vitest";
import {
  evenlySpacedPoints,
  flattenContour,
  generate,
  toCSV,
  toJSON,
  toSVG,
  type Contour,
} from "../../../src/core/index.ts";

/** Distance from p to the segment [a, b]. */
function toSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const u = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(px - (ax + u * dx), py - (ay + u * dy));
}

/** Worst distance from the true curve, sampled between each pair of polyline points, to its chord. */
function worstDeviation(contour: Contour, xy: ArrayLike<number>, t: ArrayLike<number>, count: number): number {
  let worst = 0;
  for (let k = 0; k + 1 < count; k++) {
    for (let j = 1; j < 8; j++) {
      const p = contour.pointAt(t[k] + ((t[k + 1] - t[k]) * j) / 8);
      worst = Math.max(worst, toSegment(p.x, p.y, xy[2 * k], xy[2 * k + 1], xy[2 * k + 2], xy[2 * k + 3]));
    }
  }
  return worst;
}

describe("flattenContour", () => {
  it("stays within the tolerance of the true curve, at small and large step sizes", () => {
    for (const [stepSize, tolerance] of [
      [10, 0.05],
      [0.2, 0.05],
      [300, 5],
    ] as const) {
      const c = generate({ viaPointCount: 6, stepSize }, `flat-${stepSize}`).contour;
      const line = flattenContour(c, tolerance);
      expect(worstDeviation(c, line.xy, line.t, line.count)).toBeLessThanOrEqual(tolerance);
      expect(line.t[0]).toBe(0);
      expect(line.t[line.count - 1]).toBeCloseTo(c.period, 9);
    }
  });

  it("is adaptive: far fewer points than a uniform split with the same worst bound", () => {
    const c = generate({ viaPointCount: 5 }, "adaptive").contour;
    const line = flattenContour(c, 0.05);
    expect(line.count).toBeLessThan(4000);
    expect(line.count).toBeGreaterThan(50);
  });

  it("refuses a tolerance that is not a positive number", () => {
    const c = generate({}, "x").contour;
    expect(() => flattenContour(c, 0)).toThrow(/tolerance must be a positive number of world units, got 0/);
    expect(() => flattenContour(c, NaN)).toThrow(RangeError);
    expect(() => flattenContour(c, "1" as never)).toThrow(TypeError);
    expect(() => flattenContour(null as never, 1)).toThrow(
      /contour must be a contour from buildContour or generate, got null/,
    );
    expect(() => flattenContour(c, 1, NaN)).toThrow(/maxPoints/);
  });
});

describe("toSVG", () => {
  const g = generate({ viaPointCount: 5, randPointCount: 7 }, "svg");
  const svg = toSVG(g.contour, { showViaPoints: true, randomPoints: g.randomPoints });

  it("is a standalone SVG document with the path, via points and random points", () => {
    expect(svg.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg"')).toBe(
      true,
    );
    expect(svg.trimEnd().endsWith("</svg>")).toBe(true);
    expect(svg.match(/<circle /g)).toHaveLength(5 + 7);
    expect(svg).toMatch(/<path d="M[-\d.]+ [-\d.]+L/);
  });

  it("draws a path within 0.05 world units of the true curve (y flipped for SVG)", () => {
    const d = svg.match(/<path d="([^"]+)"/)![1];
    const numbers = d.replace(/[MLZ]/g, " ").trim().split(/\s+/).map(Number);
    const xy = numbers.map((v, k) => (k % 2 === 1 ? -v : v));
    const line = flattenContour(g.contour, 0.05 - 0.5e-3 * Math.SQRT2);
    expect(xy.length).toBe(2 * line.count);
    expect(worstDeviation(g.contour, xy, line.t, line.count)).toBeLessThanOrEqual(0.05);
  });

  it("draws a contour of length zero as its point in a one-unit picture", () => {
    const still = generate({ minX: 5, maxX: 5, minY: 7, maxY: 7, velThresh: 0, accThresh: 0 }, "still");
    const doc = toSVG(still.contour, { showViaPoints: true, randomPoints: still.randomPoints });
    const viewBox = doc
      .match(/viewBox="([^"]+)"/)![1]
      .split(" ")
      .map(Number);
    expect(viewBox[2]).toBeGreaterThan(0);
    expect(viewBox[3]).toBeGreaterThan(0);
    expect(doc).not.toMatch(/NaN|r="0"/);
  });

  it("checks its options", () => {
    expect(() => toSVG(g.contour, null as never)).toThrow(/options must be an object/);
    expect(() => toSVG(g.contour, { width: "100" as never })).toThrow(TypeError);
    expect(() => toSVG(g.contour, { randomPoints: [{ x: NaN, y: 0, t: 0, s: 0 }] })).toThrow(
      /randomPoints\[0\] must have finite numbers/,
    );
    expect(() => toSVG(g.contour, { tolerance: -1 })).toThrow(/tolerance must be a number of world units above/);
    expect(() => toSVG(g.contour, { stroke: '"><script>' })).toThrow(/stroke must be a CSS colour/);
    expect(() => toSVG({} as never)).toThrow(TypeError);
  });
});

describe("toJSON", () => {
  it("holds the format version, seed, params, via points, coefficients, length and random points", () => {
    const g = generate({ viaPointCount: 3, randPointCount: 2 }, "json");
    const doc = JSON.parse(toJSON(g));
    expect(doc).toMatchObject({
      format: "quintic-loops",
      formatVersion: 1,
      seed: "json",
      query: "seed=json&n=3",
      params: g.params,
    });
    expect(doc.viaPoints).toEqual(g.viaPoints);
    expect(doc.segments).toHaveLength(3);
    expect(doc.segments[1]).toEqual(g.contour.segmentCoefficients(1));
    expect(doc.length).toBe(g.contour.length);
    expect(doc.randomPoints).toEqual(g.randomPoints);
    expect(() => toJSON({} as never)).toThrow(/toJSON expects the result of generate/);
  });
});

describe("toCSV", () => {
  it("writes x,y,t,s rows that read back to the same numbers", () => {
    const g = generate({ randPointCount: 20 }, "csv");
    const csv = toCSV(g.randomPoints);
    const [header, ...rows] = csv.trimEnd().split("\n");
    expect(header).toBe("x,y,t,s");
    expect(rows.map((r) => r.split(",").map(Number))).toEqual(g.randomPoints.map((p) => [p.x, p.y, p.t, p.s]));
    expect(toCSV(evenlySpacedPoints(g.contour, 3)).split("\n")).toHaveLength(5);
  });

  it("rejects what is not a list of points", () => {
    expect(() => toCSV("x" as never)).toThrow(TypeError);
    expect(() => toCSV([{ x: 1, y: NaN, t: 0, s: 0 }])).toThrow(/points\[0\] must have finite numbers x, y, t and s/);
  });
});
