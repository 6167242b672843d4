// contourStats' extremes: against a fine independent scan, against closed forms, and at stalls.

import { describe, expect, it } from "vitest";
import { buildContour, contourStats, generate, type Contour } from "../../../src/core/index.ts";
import { checkContour } from "../../../src/core/contour/contourData.ts";
import { add, derivative, horner, multiply, rootsInInterval } from "../../../src/core/math/polynomial.ts";

type Quantity = "maxSpeed" | "minSpeed" | "maxAcceleration" | "maxJerk" | "maxCurvature";

function measure(contour: Contour, name: Quantity, t: number): number {
  if (name === "maxCurvature") return Math.abs(contour.curvatureAt(t) ?? 0);
  const v =
    name === "maxAcceleration"
      ? contour.accelerationAt(t)
      : name === "maxJerk"
        ? contour.jerkAt(t)
        : contour.velocityAt(t);
  return Math.hypot(v.x, v.y);
}

/**
 * The extreme by scanning: `per` samples a segment (its end seen from inside too, as jerk jumps
 * at a via point), then as many again within a step either side of the best.
 */
function scan(contour: Contour, name: Quantity, per: number): number {
  const T = contour.stepSize;
  const better = (a: number, b: number) => (name === "minSpeed" ? a < b : a > b);
  let best = name === "minSpeed" ? Infinity : -Infinity;
  let where = 0;
  const h = T / per;
  for (let i = 0; i < contour.viaPointCount; i++) {
    for (let j = 0; j <= per; j++) {
      const t = j < per ? (i + j / per) * T : (i + 1) * T * (1 - 1e-15);
      const value = measure(contour, name, t);
      if (better(value, best)) [best, where] = [value, t];
    }
  }
  for (let j = -per; j <= per; j++) {
    const t = Math.min(Math.max(where + (j / per) * h, 0), contour.period * (1 - 1e-16));
    const value = measure(contour, name, t);
    if (better(value, best)) best = value;
  }
  return best;
}

describe("contourStats", () => {
  it("finds the extremes a fine scan finds, never below them and no higher than the scan's resolution", () => {
    for (const [n, T, s] of [
      [5, 10, "a"],
      [3, 1, "b"],
      [1, 10, "c"],
      [2, 0.05, "d"],
      [8, 300, "e"],
    ] as const) {
      const contour = generate({ viaPointCount: n, stepSize: T }, `stats-${s}`).contour;
      const stats = contourStats(contour);
      for (const name of ["maxSpeed", "maxAcceleration", "maxJerk", "maxCurvature"] as const) {
        const fine = scan(contour, name, 5000);
        expect(stats[name].value).toBeGreaterThanOrEqual(fine * (1 - 1e-12));
        expect(stats[name].value).toBeLessThanOrEqual(fine * (1 + 1e-7));
      }
      const slowest = scan(contour, "minSpeed", 5000);
      expect(stats.minSpeed.value).toBeLessThanOrEqual(slowest * (1 + 1e-12));
      expect(stats.minSpeed.value).toBeGreaterThanOrEqual(slowest * (1 - 1e-7) - 1e-9 * stats.maxSpeed.value);
      // Each "where" is where the value is.
      const v = contour.velocityAt(stats.maxSpeed.t);
      expect(Math.hypot(v.x, v.y)).toBeCloseTo(stats.maxSpeed.value, 6);
      const k = contour.curvatureAt(stats.maxCurvature.t)!;
      expect(Math.abs(k) / stats.maxCurvature.value).toBeCloseTo(1, 9);
      expect(stats.minRadius.value).toBe(1 / stats.maxCurvature.value);
      expect(stats.maxSpeed.s).toBe(contour.lengthAt(stats.maxSpeed.t));
      expect(stats.length).toBe(contour.length);
      expect(stats.period).toBe(contour.period);
      expect(stats.bounds).toEqual(contour.bounds);
    }
  });

  it("matches the closed form of a loop along a line and back (n = 1, v ∥ x, a = 0)", () => {
    // x(u) = V·T·(w − 10w³ + 15w⁴ − 6w⁵), w = u/T: speed V·|1 − 30w²(1 − w)²|, |a| = 60(V/T)·|w(1 − w)(1 − 2w)|,
    // |j| = 60(V/T²)·|1 − 6w + 6w²|; the speed is 0 where w(1 − w) = 1/√30.
    const V = 30;
    const T = 4;
    const contour = buildContour([{ x: 0, y: 0, vx: V, vy: 0, ax: 0, ay: 0 }], T);
    const stats = contourStats(contour);
    expect(stats.maxSpeed.value / V).toBeCloseTo(1, 12);
    expect(stats.maxSpeed.t).toBe(0);
    expect(stats.maxAcceleration.value / ((10 / Math.sqrt(3)) * (V / T))).toBeCloseTo(1, 12);
    const w3 = (3 - Math.sqrt(3)) / 6;
    const ta = stats.maxAcceleration.t / T;
    expect(Math.min(Math.abs(ta - w3), Math.abs(ta - (1 - w3)))).toBeLessThan(1e-7);
    expect(stats.maxJerk.value / (60 * (V / (T * T)))).toBeCloseTo(1, 12);
    const stop = (1 - Math.sqrt(1 - 4 / Math.sqrt(30))) / 2;
    expect(stats.minSpeed.value).toBeLessThan(1e-9 * V);
    const ts = stats.minSpeed.t / T;
    expect(Math.min(Math.abs(ts - stop), Math.abs(ts - (1 - stop)))).toBeLessThan(1e-9);
    // A straight loop has no curvature: radius without bound.
    expect(stats.maxCurvature.value).toBe(0);
    expect(stats.minRadius.value).toBe(Infinity);
    expect(stats.selfIntersections).toBe(0);
  });

  it("reports a stall (a via point at rest): speed 0, curvature without bound, radius 0", () => {
    const { contour, viaPoints } = generate({ viaPointCount: 4, velThresh: 0 }, "stalls");
    const stats = contourStats(contour);
    expect(stats.minSpeed.value).toBe(0);
    expect(stats.maxCurvature.value).toBe(Infinity);
    expect(stats.minRadius.value).toBe(0);
    expect(stats.maxCurvature.t).toBe(stats.minSpeed.t);
    expect(stats.minSpeed.t % contour.stepSize).toBe(0);
    expect(viaPoints.length).toBe(4);
  });

  it("describes a contour of length 0 without NaN", () => {
    const still = generate({ minX: 5, maxX: 5, minY: 7, maxY: 7, velThresh: 0, accThresh: 0 }, "still").contour;
    const stats = contourStats(still);
    expect(JSON.stringify(stats)).not.toMatch(/NaN/);
    expect([stats.length, stats.maxSpeed.value, stats.maxJerk.value, stats.selfIntersections]).toEqual([0, 0, 0, 0]);
    expect(() => contourStats({} as never)).toThrow(TypeError);
  });

  it("finds the curvature extreme that solving every segment's degree-14 turning points finds, to the bit", () => {
    // contourStats solves only the segments whose bound can reach the extreme; this solves all,
    // with polynomial.ts's own products and sums (the same operations, in the same order).
    const scale = (c: number[], k: number) => c.map((v) => k * v);
    let checked = 0;
    for (let s = 0; s < 120; s++) {
      const params = [{}, { velThresh: 1, accThresh: 1 }, { stepSize: 0.05 }, { velThresh: 3 }][s % 4];
      const contour = generate({ viaPointCount: [3, 10, 30][s % 3], ...params }, `kappa-${s}`).contour;
      const stats = contourStats(contour);
      if (stats.minSpeed.value === 0) continue; // a stall: curvature without bound
      const coef = Array.from(checkContour(contour).coef); // 12 a segment: x's 6, then y's
      let best = -Infinity;
      let where = 0;
      for (let i = 0; i < contour.viaPointCount; i++) {
        const x1 = derivative(coef.slice(12 * i, 12 * i + 6));
        const y1 = derivative(coef.slice(12 * i + 6, 12 * i + 12));
        const [x2, y2] = [derivative(x1), derivative(y1)];
        const C = add(multiply(x1, y2), scale(multiply(y1, x2), -1));
        const S = add(multiply(x1, x1), multiply(y1, y1));
        const R = add(scale(multiply(derivative(C), S), 2), scale(multiply(C, derivative(S)), -3));
        const stops = rootsInInterval(add(multiply(x1, x2), multiply(y1, y2)), 0, 1);
        for (const w of [0, 1, ...rootsInInterval(R, 0, 1), 0, 1, ...stops]) {
          const [dx, dy] = [horner(x1, 0, 4, w), horner(y1, 0, 4, w)];
          const s2 = dx * dx + dy * dy;
          if (!(s2 > 0)) continue;
          const k = Math.abs(dx * horner(y2, 0, 3, w) - dy * horner(x2, 0, 3, w)) / (s2 * Math.sqrt(s2));
          if (k > best) [best, where] = [k, i * contour.stepSize + w * contour.stepSize];
        }
      }
      expect(stats.maxCurvature.value).toBe(best);
      expect(stats.maxCurvature.t).toBe(where < contour.period ? where : 0);
      checked++;
    }
    expect(checked).toBeGreaterThan(80);
  });
});
