import seedrandom from "seedrandom";
import { describe, expect, it } from "vitest";
import {
  DEFAULT_PARAMS,
  LIMITS,
  PARAM_SPECS,
  drawViaPoints,
  generate,
  randomSeedWord,
  resolveParams,
} from "../../../src/core/index.ts";

describe("parameters", () => {
  it("default to the seed document's constants", () => {
    expect(DEFAULT_PARAMS).toEqual({
      viaPointCount: 5,
      randPointCount: 2,
      stepSize: 10,
      minX: 0,
      maxX: 800,
      minY: 0,
      maxY: 600,
      velThresh: 500,
      accThresh: 100,
    });
    expect(PARAM_SPECS.map((s) => s.seedName)).toEqual([
      "VIA_POINT_COUNT",
      "RAND_POINT_COUNT",
      "STEP_SIZE",
      "MIN_X_POS",
      "MAX_X_POS",
      "MIN_Y_POS",
      "MAX_Y_POS",
      "VEL_THRESH",
      "ACC_THRESH",
    ]);
  });

  it("fill in defaults, refuse unknown fields, and name what is wrong", () => {
    expect(resolveParams({ viaPointCount: 3 })).toEqual({ ...DEFAULT_PARAMS, viaPointCount: 3 });
    expect(() => resolveParams({ viaPointCount: 3, colour: "red" } as never)).toThrow(
      /^unknown parameter colour \(parameters: viaPointCount, randPointCount, stepSize, minX, maxX, minY, maxY, velThresh, accThresh\)$/,
    );
    expect(() => resolveParams({ viaPointCount: 0 })).toThrow(
      /viaPointCount must be a whole number from 1 to 10000, got 0/,
    );
    expect(() => resolveParams({ viaPointCount: 2.5 })).toThrow(/not whole/);
    expect(() => resolveParams({ stepSize: -1 })).toThrow(RangeError);
    expect(() => resolveParams({ stepSize: Infinity })).toThrow(
      /stepSize must be a number from 0.001 to 10000, got Infinity/,
    );
    expect(() => resolveParams({ randPointCount: "2" as never })).toThrow(TypeError);
    expect(() => resolveParams({ minX: 10, maxX: 5 })).toThrow(/minX must not exceed maxX, got minX = 10 and maxX = 5/);
    expect(() => resolveParams(null as never)).toThrow(TypeError);
    expect(() => resolveParams({ velThresh: LIMITS.maxThreshold + 1 })).toThrow(
      /velThresh must be a whole number from 0 to 100000/,
    );
  });

  it("draw via points in SPEC.md's order from the seed's stream", () => {
    const via = drawViaPoints(
      { viaPointCount: 2, minX: 0, maxX: 9, minY: 0, maxY: 9, velThresh: 9, accThresh: 9 },
      "order",
    );
    for (const p of via) {
      for (const v of [p.x, p.y]) expect(v >= 0 && v <= 9 && Number.isInteger(v)).toBe(true);
      for (const v of [p.vx, p.vy, p.ax, p.ay]) expect(v >= -9 && v <= 9 && Number.isInteger(v)).toBe(true);
    }
    expect(() => drawViaPoints({}, 42 as never)).toThrow(/seed must be a string of 1 to 64 characters, got 42/);
    expect(() => generate({}, "x".repeat(65))).toThrow(/seed must be 1 to 64 characters long, got 65/);
  });

  it("honour the inclusive integer ranges at their ends", () => {
    const via = drawViaPoints(
      { viaPointCount: 400, minX: -1, maxX: 1, minY: 3, maxY: 3, velThresh: 1, accThresh: 0 },
      "ends",
    );
    expect(new Set(via.map((p) => p.x))).toEqual(new Set([-1, 0, 1]));
    expect(new Set(via.map((p) => p.y))).toEqual(new Set([3]));
    expect(new Set(via.map((p) => p.vx))).toEqual(new Set([-1, 0, 1]));
    expect(via.every((p) => Object.is(p.ax, 0))).toBe(true);
  });

  it("follow SPEC.md's streams exactly, checked against seedrandom itself", () => {
    const p = {
      viaPointCount: 4,
      randPointCount: 6,
      minX: -50,
      maxX: 70,
      minY: 10,
      maxY: 20,
      velThresh: 9,
      accThresh: 3,
    };
    const rng = seedrandom("spec-order");
    const int = (lo: number, hi: number) => lo + Math.floor(rng() * (hi - lo + 1));
    const expected = Array.from({ length: 4 }, () => {
      const x = int(-50, 70),
        y = int(10, 20),
        vx = int(-9, 9),
        vy = int(-9, 9),
        ax = int(-3, 3),
        ay = int(-3, 3);
      return { x, y, vx, vy, ax, ay };
    });
    const g = generate(p, "spec-order");
    expect(g.viaPoints).toEqual(expected);
    const points = seedrandom("spec-order/points");
    g.randomPoints.forEach((q) => expect(q.s).toBe(points() * g.contour.length));
  });

  it("reject seeds that no link can carry, and bad random sources", () => {
    expect(() => generate({}, "a\ud800b")).toThrow(/well-formed/);
    expect(() => generate({}, "😀")).not.toThrow();
    expect(() => randomSeedWord(() => 1)).toThrow(/random\(\) must return a number in \[0, 1\), got 1/);
    expect(() => randomSeedWord(null as never)).toThrow(TypeError);
    expect(randomSeedWord(() => 0.5)).toMatch(/^[a-z]+-[a-z]+-\d\d$/);
  });

  it("draw a seed word from Math.random when given no source", () => {
    const words = new Set(Array.from({ length: 40 }, () => randomSeedWord()));
    for (const word of words) expect(word).toMatch(/^[a-z]+-[a-z]+-\d\d$/);
    // 144 000 words: 40 draws from Math.random are not all one word.
    expect(words.size).toBeGreaterThan(1);
    const calls: number[] = [];
    const original = Math.random;
    Math.random = () => (calls.push(0), 0.25);
    try {
      expect(randomSeedWord()).toBe(randomSeedWord(() => 0.25));
    } finally {
      Math.random = original;
    }
    expect(calls).toHaveLength(3);
  });
});
