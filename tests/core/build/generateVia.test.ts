// generate with via points set by hand (SPEC.md's edited contours): they replace the seed's
// draw, n is their count, the seed still draws the random points, and the exports carry them.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  buildContour,
  drawViaPoints,
  generate,
  generatedFromData,
  generatedTransfer,
  randomPoints,
  toJSON,
  type ViaPoint,
} from "../../../src/core/index.ts";
import { params, seed } from "../../support/arbitraries.ts";
import { modestViaPoint, sameBits } from "../../support/viaArbitraries.ts";

const point = (x: number, y = 0, vx = 0, vy = 0, ax = 0, ay = 0): ViaPoint => ({ x, y, vx, vy, ax, ay });

describe("generate(params, seed, viaPoints)", () => {
  it("builds the contour through exactly those points, n their count, random points from seed + /points", () => {
    fc.assert(
      fc.property(params(6), seed, fc.array(modestViaPoint, { minLength: 1, maxLength: 6 }), (p, s, via) => {
        const g = generate(p, s, via);
        expect(g.edited).toBe(true);
        expect(g.params).toEqual({ ...p, viaPointCount: via.length });
        // The same numbers, −0 read as 0.
        const plus = via.map((q) => ({
          x: q.x + 0,
          y: q.y + 0,
          vx: q.vx + 0,
          vy: q.vy + 0,
          ax: q.ax + 0,
          ay: q.ay + 0,
        }));
        expect(sameBits(g.viaPoints, plus)).toBe(true);
        const contour = buildContour(via, p.stepSize);
        expect(g.contour.length).toBe(contour.length);
        expect(g.randomPoints).toEqual(randomPoints(contour, p.randPointCount, s));
      }),
      { numRuns: 60 },
    );
  });

  it("gives the seed's contour, to the byte, when handed the seed's own draw (only the query differs)", () => {
    const p = { viaPointCount: 6, randPointCount: 9 };
    const drawn = generate(p, "misty-heron-42");
    const handed = generate(p, "misty-heron-42", drawViaPoints(p, "misty-heron-42"));
    const strip = (text: string) => text.replace(/\n {2}"query": .*\n( {2}"edited": true,\n)?/, "\n");
    expect(strip(toJSON(handed))).toBe(strip(toJSON(drawn)));
    expect(toJSON(handed)).toContain('"edited": true,');
    expect(toJSON(drawn)).not.toContain('"edited"');
  });

  it("is unchanged without via points (null or absent)", () => {
    const p = { viaPointCount: 4, stepSize: 2.5 };
    expect(toJSON(generate(p, "s", null))).toBe(toJSON(generate(p, "s")));
    expect(toJSON(generate(p, "s", undefined))).toBe(toJSON(generate(p, "s")));
    expect(generate(p, "s").edited).toBe(false);
  });

  it("takes −0 as 0 (the same contour; a JSON file cannot write −0)", () => {
    const g = generate({}, "s", [point(-0, -0, 1, 0, 0, 0), point(5)]);
    expect(Object.is(g.viaPoints[0].x, 0)).toBe(true);
    expect(Object.is(g.contour.viaPoints[0].y, 0)).toBe(true);
  });

  it("refuses bad via points with a message naming the point, the field and the range", () => {
    const bad: [unknown, ErrorConstructor, RegExp][] = [
      ["7", TypeError, /^viaPoints must be an array of 1 to 10000 via points \{ x, y, vx, vy, ax, ay \}, got "7"$/],
      [{}, TypeError, /viaPoints must be an array/],
      [[], RangeError, /^viaPoints must hold 1 to 10000 via points, got 0$/],
      [Array(10_001).fill(point(0)), RangeError, /^viaPoints must hold 1 to 10000 via points, got 10001$/],
      [[null], TypeError, /^viaPoints\[0\] must be an object \{ x, y, vx, vy, ax, ay \}, got null$/],
      [
        [point(0), { ...point(0), vx: "3" }],
        TypeError,
        /^viaPoints\[1\]\.vx must be a number from -1000000 to 1000000, got "3"$/,
      ],
      [[{ x: 1, y: 2 }], TypeError, /^viaPoints\[0\]\.vx must be a number .*, got undefined$/],
      [[point(NaN)], RangeError, /^viaPoints\[0\]\.x must be a number from -1000000 to 1000000, got NaN$/],
      [[point(0, Infinity)], RangeError, /^viaPoints\[0\]\.y .* got Infinity$/],
      [[point(0, 0, 0, 0, 0, -1000000.0000001)], RangeError, /^viaPoints\[0\]\.ay .* got -1000000\.0000001$/],
    ];
    for (const [via, kind, message] of bad) {
      expect(() => generate({}, "s", via as ViaPoint[])).toThrow(kind);
      expect(() => generate({}, "s", via as ViaPoint[])).toThrow(message);
    }
    expect(() => generate({}, "s", [point(1e6, -1e6, 1e6, -1e6, 1e6, -1e6)])).not.toThrow();
    // The other arguments are still checked first, as without via points.
    expect(() => generate({ stepSize: 0 }, "s", [point(0)])).toThrow(/stepSize/);
    expect(() => generate({}, "", [point(0)])).toThrow(/seed/);
  });
});

describe("the exports of an edited contour", () => {
  it("carry the edit: the query holds via, and the file says edited", () => {
    const g = generate({ stepSize: 3 }, "s", [point(0, 0, 10, 0, 0, 1), point(100, 50, 0, -10, 0.5, 0)]);
    const json = JSON.parse(toJSON(g));
    expect(json.query).toBe("seed=s&n=2&T=3&via=0,0,10,0,0,1;100,50,0,-10,0.5,0");
    expect(json.edited).toBe(true);
    expect(Object.keys(json).slice(0, 6)).toEqual(["format", "formatVersion", "seed", "query", "edited", "params"]);
    expect(json.viaPoints).toEqual(g.viaPoints);
  });

  it("write query null beyond the 1 000 via points a link holds", () => {
    const via = drawViaPoints({ viaPointCount: 1001 }, "many");
    const json = JSON.parse(toJSON(generate({}, "many", via)));
    expect(json.query).toBeNull();
    expect(json.edited).toBe(true);
    expect(json.viaPoints).toHaveLength(1001);
    expect(JSON.parse(toJSON(generate({}, "many", via.slice(0, 1000)))).query).toMatch(/^seed=many&n=1000&via=/);
  });

  it("survive a Worker boundary: generatedFromData keeps edited, and toJSON's bytes", () => {
    const g = generate({}, "s", [point(1, 2, 3, 4, 5, 6), point(-1, 7, 0, 0, 0, 0)]);
    const back = generatedFromData(structuredClone(generatedTransfer(g).data));
    expect(back.edited).toBe(true);
    expect(toJSON(back)).toBe(toJSON(g));
    const plain = generate({}, "s");
    expect(generatedFromData(structuredClone(generatedTransfer(plain).data)).edited).toBe(false);
    const data = structuredClone(generatedTransfer(g).data);
    expect(() => generatedFromData({ ...data, edited: "yes" as never })).toThrow(
      /data\.edited must be true, false or absent/,
    );
  });
});
