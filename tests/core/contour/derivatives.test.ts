// jerkAt and curvatureAt (with velocityAt and accelerationAt) against exact rational arithmetic,
// and against loops whose curvature is known by hand.

import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { buildContour, generate, type Contour, type ViaPoint } from "../../../src/core/index.ts";
import { params, seed } from "../../support/arbitraries.ts";
import {
  add,
  exactCoefficients,
  fromDouble,
  mul,
  polynomialDerivative,
  rational,
  sub,
  toNumber,
  type Rational,
} from "../../support/rational.ts";

/** Segment and w of t as locateTime finds them (for t in [0, n·T)). */
function locate(contour: Contour, t: number): { i: number; w: number } {
  const T = contour.stepSize;
  let i = Math.floor(t / T);
  if (i >= contour.viaPointCount) i = contour.viaPointCount - 1;
  const w = (t - i * T) / T;
  return { i, w: w < 0 ? 0 : w > 1 ? 1 : w };
}

/** Exact c0…c5 of segment i, axis x or y, in local time u. */
function exactSegment(contour: Contour, i: number, axis: "x" | "y"): Rational[] {
  const v = contour.viaPoints;
  const a = v[i];
  const b = v[(i + 1) % v.length];
  const [p, vel, acc] = axis === "x" ? (["x", "vx", "ax"] as const) : (["y", "vy", "ay"] as const);
  return exactCoefficients(a[p], a[vel], a[acc], b[p], b[vel], b[acc], contour.stepSize);
}

/** The size of the terms the r-th derivative of segment i is made of: Σ|p| + T Σ|v| + T² Σ|a|, over T^r. */
function scale(contour: Contour, i: number, r: number): number {
  const v = contour.viaPoints;
  const T = contour.stepSize;
  let m = 0;
  for (const p of [v[i], v[(i + 1) % v.length]]) {
    m +=
      Math.abs(p.x) + Math.abs(p.y) + T * (Math.abs(p.vx) + Math.abs(p.vy)) + T * T * (Math.abs(p.ax) + Math.abs(p.ay));
  }
  return m / T ** r;
}

describe("velocityAt, accelerationAt, jerkAt, curvatureAt against exact arithmetic", () => {
  it("agree with the exact derivatives of the exact polynomials at random t, to 1e-12 of their terms", () => {
    fc.assert(
      fc.property(params(6), seed, fc.double({ min: 0, max: 1, noNaN: true, maxExcluded: true }), (p, s, u) => {
        const { contour } = generate(p, s);
        const t = u * contour.period;
        const { i, w } = locate(contour, t);
        const local = mul(fromDouble(w), fromDouble(contour.stepSize)); // the u the code evaluates at
        const cx = exactSegment(contour, i, "x");
        const cy = exactSegment(contour, i, "y");
        const got = [contour.velocityAt(t), contour.accelerationAt(t), contour.jerkAt(t)];
        got.forEach((g, r) => {
          const tolerance = 1e-12 * 120 * scale(contour, i, r + 1);
          expect(Math.abs(g.x - toNumber(polynomialDerivative(cx, local, r + 1)))).toBeLessThanOrEqual(tolerance);
          expect(Math.abs(g.y - toNumber(polynomialDerivative(cy, local, r + 1)))).toBeLessThanOrEqual(tolerance);
        });
        // κ = C / S^(3/2) with C and S exact: the computed one within the rounding of its terms.
        const [dx, dy, ddx, ddy] = [
          polynomialDerivative(cx, local, 1),
          polynomialDerivative(cy, local, 1),
          polynomialDerivative(cx, local, 2),
          polynomialDerivative(cy, local, 2),
        ];
        const k = contour.curvatureAt(t);
        // The reference in doubles from derivatives scaled by a power of two λ to about 1: near a
        // stall S^2.5 would underflow to 0 (and 0/0 is NaN). κ = λ·Cλ / Sλ^1.5, exactly.
        const e = -Math.floor(Math.log2(Math.max(Math.abs(toNumber(dx)), Math.abs(toNumber(dy)), 2 ** -1000)));
        const lambda = e >= 0 ? rational(2n ** BigInt(e)) : rational(1n, 2n ** BigInt(-e));
        const [sx, sy, sxx, syy] = [dx, dy, ddx, ddy].map((d) => mul(d, lambda));
        const Cs = toNumber(sub(mul(sx, syy), mul(sy, sxx)));
        const Ss = toNumber(add(mul(sx, sx), mul(sy, sy)));
        const l = 2 ** e;
        // The code works in w = u/T, where |P'|³ is (|v|·T)³; below 1e-290 it gives null
        // (derivatives.ts) rather than a quotient that could overflow. Its |v| is the one checked
        // above, within √2·δv of the exact speed: where that band straddles the threshold, either
        // answer is right; where δv is not small against the speed, κ is ill-conditioned (any
        // finite value is within rounding) and only finiteness is asked.
        const speed = Math.sqrt(Ss) / l;
        const dv = Math.SQRT2 * 1e-12 * 120 * scale(contour, i, 1);
        const T = contour.stepSize;
        const cube = (v: number) => (Math.max(0, v) * T) ** 3;
        if (cube(speed + dv) < 1e-290 * (1 - 1e-9)) {
          expect(k).toBeNull();
          return;
        }
        if (cube(speed - dv) <= 1e-290 * (1 + 1e-9) && k === null) return;
        expect(k).not.toBeNull();
        if (speed <= 1000 * dv) {
          expect(Number.isFinite(k)).toBe(true);
          return;
        }
        const reference = (l * Cs) / Ss ** 1.5;
        const terms = (Math.abs(toNumber(sx)) + Math.abs(toNumber(sy))) * scale(contour, i, 2) * 4;
        const slack =
          1e-11 * ((terms * l * l) / Ss ** 1.5 + (Math.abs(Cs) * scale(contour, i, 1) ** 2 * l ** 3) / Ss ** 2.5);
        expect(Math.abs(k! - reference)).toBeLessThanOrEqual(slack + 1e-15 * Math.abs(reference));
      }),
      {
        numRuns: 150,
        // Starting from a stall (no velocity at the via point): S ~ (a·t)² is ~1e-190 here.
        examples: [
          [
            {
              viaPointCount: 1,
              randPointCount: 0,
              stepSize: 1000,
              minX: 0,
              maxX: 0,
              minY: 0,
              maxY: 0,
              velThresh: 0,
              accThresh: 200,
            },
            "stall",
            1e-100,
          ],
        ],
      },
    );
  });

  it("gives jerk 6·c3 (SPEC's formula, exactly rounded) at the start of each segment", () => {
    const { contour } = generate({ viaPointCount: 6, stepSize: 2.5 }, "jerk-at-via");
    for (let i = 0; i < 6; i++) {
      const j = contour.jerkAt(i * 2.5);
      const c3x = toNumber(mul(exactSegment(contour, i, "x")[3], fromDouble(6)));
      const c3y = toNumber(mul(exactSegment(contour, i, "y")[3], fromDouble(6)));
      expect(j.x).toBeCloseTo(c3x, 9);
      expect(j.y).toBeCloseTo(c3y, 9);
    }
  });
});

describe("curvature known by hand", () => {
  // Four via points on a circle of radius R, moving along it at speed V with the centripetal
  // acceleration V²/R: at each via point x'y'' − y'x'' = V·V²/R and |v|³ = V³, so κ = 1/R.
  const R = 100;
  const V = 50;
  const A = (V * V) / R;
  const circle: ViaPoint[] = [0, 1, 2, 3].map((q) => {
    const [c, s] = [
      [1, 0],
      [0, 1],
      [-1, 0],
      [0, -1],
    ][q];
    return { x: R * c, y: R * s, vx: -V * s, vy: V * c, ax: -A * c, ay: -A * s };
  });
  const T = (Math.PI * R) / (2 * V); // a quarter turn at speed V
  const contour = buildContour(circle, T);

  it("is 1/R at every via point, counter-clockwise positive", () => {
    for (let i = 0; i < 4; i++) expect(contour.curvatureAt(i * T)).toBeCloseTo(1 / R, 14);
    const mirrored = buildContour(
      circle.map((p) => ({ ...p, y: -p.y, vy: -p.vy, ay: -p.ay })),
      T,
    );
    for (let i = 0; i < 4; i++) expect(mirrored.curvatureAt(i * T)).toBeCloseTo(-1 / R, 14);
  });

  it("stays near 1/R between them, and does not depend on T's scale of time", () => {
    for (let u = 0; u < 1; u += 0.01) expect(contour.curvatureAt(u * contour.period)! * R).toBeCloseTo(1, 1);
    // Running the same path twice as fast: same curvature (to rounding), twice the speed.
    const fast = buildContour(
      circle.map((p) => ({ ...p, vx: 2 * p.vx, vy: 2 * p.vy, ax: 4 * p.ax, ay: 4 * p.ay })),
      T / 2,
    );
    for (let u = 0; u < 1; u += 0.05) {
      expect(fast.curvatureAt(u * fast.period)).toBeCloseTo(contour.curvatureAt(u * contour.period)!, 12);
    }
  });

  it("is null where the speed is 0 (a via point at rest), and the loop's own value elsewhere", () => {
    const stall = buildContour(
      [
        { x: 0, y: 0, vx: 0, vy: 0, ax: 10, ay: 0 },
        { x: 100, y: 50, vx: 0, vy: 20, ax: 0, ay: 0 },
      ],
      5,
    );
    expect(stall.curvatureAt(0)).toBeNull();
    expect(stall.curvatureAt(5)).toBeCloseTo(0, 15); // at via point 1 a = 0, so x'y'' − y'x'' = 0
    expect(typeof stall.curvatureAt(2.5)).toBe("number");
    expect(() => stall.curvatureAt(NaN)).toThrow(/t must be a finite number, got NaN/);
    expect(() => stall.jerkAt("1" as never)).toThrow(TypeError);
  });

  it("is exactly 0 on a straight loop, and its jerk and acceleration are SPEC's", () => {
    // n = 1 with v ∥ a: the loop runs along a line and back.
    const line = buildContour([{ x: 1, y: 2, vx: 30, vy: 40, ax: 0, ay: 0 }], 4);
    for (let u = 0.01; u < 1; u += 0.07) {
      const k = line.curvatureAt(u * 4);
      if (k !== null) expect(Math.abs(k)).toBeLessThan(1e-12);
    }
    const c3 = exactCoefficients(1, 30, 0, 1, 30, 0, 4)[3]; // −10·30/16 for x
    expect(line.jerkAt(0).x).toBeCloseTo(toNumber(mul(c3, fromDouble(6))), 10);
    expect(line.jerkAt(0).y).toBeCloseTo((line.jerkAt(0).x * 4) / 3, 10);
  });
});
