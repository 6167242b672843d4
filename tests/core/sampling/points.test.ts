import { describe, expect, it } from "vitest";
import {
  evenlySpacedPoints,
  generate,
  naiveRandomPoints,
  randomPoints,
  samplePointsAtFractions,
} from "../../../src/core/index.ts";

/** Kolmogorov–Smirnov statistic of values in [0, 1) against the uniform distribution. */
function ksStatistic(values: number[]): number {
  const sorted = Float64Array.from(values).sort();
  const n = sorted.length;
  let d = 0;
  for (let i = 0; i < n; i++) d = Math.max(d, (i + 1) / n - sorted[i], sorted[i] - i / n);
  return d;
}

/** Critical value at significance α for large n: sqrt(−ln(α/2) / 2) / sqrt(n). */
const ksCritical = (n: number, alpha: number) => Math.sqrt(-Math.log(alpha / 2) / 2) / Math.sqrt(n);

describe("random points", () => {
  const g = generate({ viaPointCount: 5, randPointCount: 100_000 }, "uniformity");
  const c = g.contour;
  const critical = ksCritical(100_000, 0.001);

  it("are uniform in arc length: 10^5 points pass Kolmogorov–Smirnov at α = 0.001", () => {
    // positions measured independently of how they were drawn: lengthAt of each point's t
    const positions = g.randomPoints.map((p) => c.lengthAt(p.t) / c.length);
    expect(ksStatistic(positions)).toBeLessThan(critical);
  });

  it("lie on the contour at the t and s they report", () => {
    for (const p of g.randomPoints.slice(0, 500)) {
      const q = c.pointAt(p.t);
      expect(Math.abs(q.x - p.x) + Math.abs(q.y - p.y)).toBeLessThan(1e-9 * 1e4);
      expect(Math.abs(c.lengthAt(p.t) - p.s)).toBeLessThanOrEqual(1e-9 * c.length);
    }
  });

  it("while the naive sample uniform in t fails the same test (so the test has power)", () => {
    const naive = naiveRandomPoints(c, 100_000, "uniformity");
    expect(ksStatistic(naive.map((p) => p.s / c.length))).toBeGreaterThan(critical);
    // and the naive sample is uniform in t, which is all it promises
    expect(ksStatistic(naive.map((p) => p.t / c.period))).toBeLessThan(critical);
  });

  it("keep the earlier points when the count grows (SPEC.md's second stream)", () => {
    const few = randomPoints(c, 3, "uniformity");
    expect(g.randomPoints.slice(0, 3)).toEqual(few);
    expect(randomPoints(c, 3, "other")).not.toEqual(few);
  });

  it("reject bad counts and seeds with the allowed range", () => {
    expect(() => randomPoints(c, -1, "s")).toThrow(/count must be a whole number from 0 to 100000, got -1/);
    expect(() => randomPoints(c, 2.5, "s")).toThrow(RangeError);
    expect(() => randomPoints(c, 2, "")).toThrow(/seed must be 1 to 64 characters long, got 0/);
    expect(() => evenlySpacedPoints(c, NaN)).toThrow(/m must be a whole number/);
    expect(() => randomPoints(null as never, 1, "s")).toThrow(
      /contour must be a contour from buildContour or generate/,
    );
    expect(() => samplePointsAtFractions(c, new Float64Array([1]), new Float64Array(2))).toThrow(
      /fractions\[0\] must be in \[0, 1\), got 1/,
    );
  });
});

describe("evenlySpacedPoints", () => {
  it("places m points at s = k·L/m, each on the curve", () => {
    const c = generate({ viaPointCount: 6, stepSize: 25 }, "even").contour;
    const points = evenlySpacedPoints(c, 400);
    expect(points).toHaveLength(400);
    points.forEach((p, k) => {
      expect(p.s).toBe((k * c.length) / 400);
      expect(Math.abs(c.lengthAt(p.t) - p.s)).toBeLessThanOrEqual(1e-9 * c.length);
    });
  });

  it("fills a buffer without allocating per point, the same points as pointAtLength", () => {
    const c = generate({}, "buffer").contour;
    const fractions = Float64Array.from({ length: 64 }, (_, k) => k / 64);
    const out = new Float64Array(128);
    samplePointsAtFractions(c, fractions, out);
    for (let k = 0; k < 64; k++)
      expect([out[2 * k], out[2 * k + 1]]).toEqual(Object.values(c.pointAtLength(fractions[k] * c.length)));
  });
});
