import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { buildContour, drawViaPoints, generate } from "../../../src/core/index.ts";
import { params, seed } from "../../support/arbitraries.ts";
import { expectC2, scales } from "../../support/contourChecks.ts";

describe("buildContour", () => {
  it("is closed and C² at every via point, the wrap included (SPEC.md tolerances)", () => {
    fc.assert(
      fc.property(params(), seed, (p, s) => {
        expectC2(generate(p, s).contour);
      }),
      { numRuns: 150 },
    );
  });

  it("passes through each via point with its velocity and acceleration", () => {
    fc.assert(
      fc.property(params(), seed, (p, s) => {
        const g = generate(p, s);
        const { size, speed, acc } = scales(g.contour);
        g.viaPoints.forEach((v, i) => {
          const t = i * p.stepSize;
          const at = g.contour.pointAt(t);
          const vel = g.contour.velocityAt(t);
          const a = g.contour.accelerationAt(t);
          expect(Math.abs(at.x - v.x) + Math.abs(at.y - v.y)).toBeLessThanOrEqual(2e-9 * size);
          expect(Math.abs(vel.x - v.vx) + Math.abs(vel.y - v.vy)).toBeLessThanOrEqual(2e-9 * speed);
          expect(Math.abs(a.x - v.ax) + Math.abs(a.y - v.ay)).toBeLessThanOrEqual(2e-9 * acc);
        });
      }),
      { numRuns: 100 },
    );
  });

  it("agrees with the published coefficients c0…c5 in local time", () => {
    fc.assert(
      fc.property(params(4), seed, fc.double({ min: 0, max: 1, noNaN: true }), (p, s, w) => {
        const c = generate(p, s).contour;
        const { size } = scales(c);
        for (let i = 0; i < c.viaPointCount; i++) {
          const { x, y } = c.segmentCoefficients(i);
          const u = w * p.stepSize;
          const ex = x.reduceRight((acc, ck) => acc * u + ck, 0);
          const ey = y.reduceRight((acc, ck) => acc * u + ck, 0);
          const at = c.pointAt(i * p.stepSize + u);
          expect(Math.abs(at.x - ex) + Math.abs(at.y - ey)).toBeLessThanOrEqual(1e-9 * Math.max(size, 1));
        }
      }),
      { numRuns: 60 },
    );
  });

  it("takes any real t modulo the lap, negative t too", () => {
    const c = generate({}, "wrap").contour;
    const a = c.pointAt(3.7);
    for (const t of [3.7 + c.period, 3.7 - c.period, 3.7 + 1000 * c.period]) {
      const b = c.pointAt(t);
      expect(b.x).toBeCloseTo(a.x, 6);
      expect(b.y).toBeCloseTo(a.y, 6);
    }
    expect(c.pointAt(-1e-300)).toEqual(c.pointAt(0));
  });

  it("stays finite and on the curve for huge and negative t", () => {
    fc.assert(
      fc.property(params(7), seed, fc.double({ min: -1e17, max: 1e17, noNaN: true }), (p, s, t) => {
        const c = generate(p, s).contour;
        const at = c.pointAt(t);
        const size = Math.max(c.bounds.maxX - c.bounds.minX, c.bounds.maxY - c.bounds.minY);
        expect(at.x).toBeGreaterThanOrEqual(c.bounds.minX - 1e-9 * size);
        expect(at.x).toBeLessThanOrEqual(c.bounds.maxX + 1e-9 * size);
        expect(at.y).toBeGreaterThanOrEqual(c.bounds.minY - 1e-9 * size);
        expect(at.y).toBeLessThanOrEqual(c.bounds.maxY + 1e-9 * size);
        expect(Number.isFinite(c.velocityAt(t).x + c.accelerationAt(t).y + c.lengthAt(t))).toBe(true);
        const back = c.tAtLength(t);
        expect(back >= 0 && back < c.period).toBe(true);
      }),
      { numRuns: 300 },
    );
    // the case that once fell through: t/P rounds so that t − floor(t/P)·P < 0
    const c = generate({ viaPointCount: 7, stepSize: 0.3 }, "huge-t").contour;
    expect(Number.isFinite(c.pointAt(932636452869888.9).x)).toBe(true);
  });

  it("keeps the first via points when the count grows (SPEC.md draw order)", () => {
    const few = drawViaPoints({ viaPointCount: 3 }, "grow");
    const many = drawViaPoints({ viaPointCount: 9 }, "grow");
    expect(many.slice(0, 3)).toEqual(few);
  });

  it("computes a bounding box that holds every point and is touched", () => {
    const c = generate({ viaPointCount: 7, stepSize: 40 }, "box").contour;
    let minX = Infinity,
      maxX = -Infinity,
      minY = Infinity,
      maxY = -Infinity;
    for (let k = 0; k <= 20000; k++) {
      const p = c.pointAt((k / 20000) * c.period);
      minX = Math.min(minX, p.x);
      maxX = Math.max(maxX, p.x);
      minY = Math.min(minY, p.y);
      maxY = Math.max(maxY, p.y);
    }
    const tol = 1e-9 * (maxX - minX);
    expect(c.bounds.minX).toBeLessThanOrEqual(minX + tol);
    expect(c.bounds.maxX).toBeGreaterThanOrEqual(maxX - tol);
    expect(c.bounds.minY).toBeLessThanOrEqual(minY + tol);
    expect(c.bounds.maxY).toBeGreaterThanOrEqual(maxY - tol);
    // and no looser than the sampling error of 20 001 points
    expect(minX - c.bounds.minX).toBeLessThan(1e-3 * (maxX - minX));
    expect(c.bounds.maxY - maxY).toBeLessThan(1e-3 * (maxY - minY));
  });

  it("accepts a contour of length zero: every sample is its point", () => {
    const g = generate(
      { minX: 5, maxX: 5, minY: -2, maxY: -2, velThresh: 0, accThresh: 0, randPointCount: 4 },
      "still",
    );
    const c = g.contour;
    expect(c.length).toBe(0);
    expect(c.pointAtLength(123)).toEqual({ x: 5, y: -2 });
    expect(c.tAtLength(7)).toBe(0);
    expect(c.lengthAt(13.2)).toBe(0);
    expect(g.randomPoints).toHaveLength(4);
    for (const p of g.randomPoints) expect([p.x, p.y]).toEqual([5, -2]);
  });

  it("rejects bad arguments with the name, the value and the allowed range", () => {
    const ok = { x: 0, y: 0, vx: 1, vy: 0, ax: 0, ay: 0 };
    expect(() => buildContour([], 10)).toThrow(/viaPoints must hold 1 to 10000 via points, got 0/);
    expect(() => buildContour("x" as never, 10)).toThrow(TypeError);
    expect(() => buildContour([ok], 0)).toThrow(/stepSize must be a number from 0.001 to 10000, got 0/);
    expect(() => buildContour([ok], NaN)).toThrow(/stepSize .* got NaN/);
    expect(() => buildContour([ok, { ...ok, vy: NaN }], 1)).toThrow(/viaPoints\[1\]\.vy .* got NaN/);
    expect(() => buildContour([{ ...ok, ax: "1" as never }], 1)).toThrow(TypeError);
    expect(() => buildContour([{ ...ok, x: 1e300 }], 1)).toThrow(
      /viaPoints\[0\]\.x must be a number from -1000000000 to 1000000000/,
    );
    const c = buildContour([ok, { ...ok, x: 10 }], 2);
    expect(() => c.pointAt(NaN)).toThrow(/t must be a finite number, got NaN/);
    expect(() => c.tAtLength(Infinity)).toThrow(/s must be a finite number, got Infinity/);
    expect(() => c.segmentCoefficients(2)).toThrow(/segment index must be a whole number from 0 to 1, got 2/);
  });

  it("ignores unknown fields of via points and copies them", () => {
    const pts = [
      { x: 0, y: 0, vx: 3, vy: 1, ax: 0, ay: 0, colour: "red" },
      { x: 4, y: 1, vx: 0, vy: 2, ax: 1, ay: 0 },
    ];
    const c = buildContour(pts, 1);
    pts[0].x = 99;
    expect(c.viaPoints[0]).toEqual({ x: 0, y: 0, vx: 3, vy: 1, ax: 0, ay: 0 });
  });
});
