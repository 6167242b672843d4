import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { buildContour, generate, type Contour, type ViaPoint } from "../src/core/index.ts";
import { params, seed, stepSize } from "./support/arbitraries.ts";

/** n-point Gauss–Legendre nodes and weights by Newton on P_n: a rule independent of the core's. */
function gaussLegendre(n: number): { x: number[]; w: number[] } {
  const x: number[] = [];
  const w: number[] = [];
  for (let i = 1; i <= n; i++) {
    let z = Math.cos((Math.PI * (i - 0.25)) / (n + 0.5));
    let dp = 1;
    for (let it = 0; it < 100; it++) {
      let p0 = 1;
      let p1 = z;
      for (let k = 2; k <= n; k++) [p0, p1] = [p1, ((2 * k - 1) * z * p1 - (k - 1) * p0) / k];
      dp = (n * (z * p1 - p0)) / (z * z - 1);
      const step = p1 / dp;
      z -= step;
      if (Math.abs(step) < 1e-16) break;
    }
    x.push(z);
    w.push(2 / ((1 - z * z) * dp * dp));
  }
  return { x, w };
}
const GL = gaussLegendre(10);

function speedAt(c: Contour, t: number): number {
  const v = c.velocityAt(t);
  return Math.sqrt(v.x * v.x + v.y * v.y);
}

/** ∫ |P'| over [t0, t1] by composite 10-point Gauss–Legendre on `panels` equal panels. */
function referenceLength(c: Contour, t0: number, t1: number, panels: number): number {
  let sum = 0;
  const h = (t1 - t0) / panels;
  for (let k = 0; k < panels; k++) {
    const mid = t0 + (k + 0.5) * h;
    let panel = 0;
    for (let j = 0; j < GL.x.length; j++) panel += GL.w[j] * speedAt(c, mid + 0.5 * h * GL.x[j]);
    sum += 0.5 * h * panel;
  }
  return sum;
}

/**
 * The reference refined until two panel counts agree to 1e-13: near-cusps (speed dips to 1e-4
 * of its peak) need far more panels than smooth stretches, and an unconverged reference would
 * blame the core for its own error.
 */
function convergedLength(c: Contour, t0: number, t1: number, panels: number): number {
  let coarse = referenceLength(c, t0, t1, panels);
  for (let k = 0; k < 5; k++) {
    panels *= 4;
    const fine = referenceLength(c, t0, t1, panels);
    if (Math.abs(fine - coarse) <= 1e-13 * Math.abs(fine)) return fine;
    coarse = fine;
  }
  return coarse;
}

/**
 * Exact length of a contour that moves along the x axis only: the total variation of x, summed
 * over the pieces between turning points (found here by a dense sign scan and bisection on the
 * published coefficients, independent of the core). Every turning point is a cusp of |P'|: the
 * hardest case for quadrature.
 */
function exactLengthOnAxis(c: Contour): number {
  let total = 0;
  const T = c.stepSize;
  const scan = 4096;
  for (let i = 0; i < c.viaPointCount; i++) {
    const { x } = c.segmentCoefficients(i);
    const X = (u: number) => x.reduceRight((acc, ck) => acc * u + ck, 0);
    const V = (u: number) => x.reduceRight((acc, ck, k) => (k === 0 ? acc : acc * u + k * ck), 0);
    const turns: number[] = [];
    for (let k = 1; k <= scan; k++) {
      let lo = ((k - 1) / scan) * T;
      let hi = (k / scan) * T;
      const vlo = V(lo);
      const vhi = V(hi);
      if (vhi === 0 && k < scan) turns.push(hi);
      if (vlo === 0 || vhi === 0 || Math.sign(vlo) === Math.sign(vhi)) continue;
      for (let it = 0; it < 200 && hi - lo > 1e-15 * T; it++) {
        const m = 0.5 * (lo + hi);
        if (Math.sign(V(m)) === Math.sign(vlo)) lo = m;
        else hi = m;
      }
      turns.push(0.5 * (lo + hi));
    }
    let previous = X(0);
    for (const u of [...turns, T]) {
      const here = X(u);
      total += Math.abs(here - previous);
      previous = here;
    }
  }
  return total;
}

const relative = (a: number, b: number) => Math.abs(a - b) / Math.max(Math.abs(b), Number.MIN_VALUE);

describe("arc length", () => {
  it("is exact on contours along an axis, where every turning point is a cusp", () => {
    const axisContour = fc.array(
      fc.record({ x: fc.integer({ min: -800, max: 800 }), vx: fc.integer({ min: -500, max: 500 }), ax: fc.integer({ min: -100, max: 100 }) }),
      { minLength: 1, maxLength: 6 },
    );
    fc.assert(
      fc.property(axisContour, stepSize, (pts, T) => {
        const via: ViaPoint[] = pts.map((p) => ({ ...p, y: 0, vy: 0, ay: 0 }));
        const c = buildContour(via, T);
        const exact = exactLengthOnAxis(c);
        if (exact === 0) expect(c.length).toBe(0);
        else expect(relative(c.length, exact)).toBeLessThanOrEqual(1e-10);
      }),
      { numRuns: 120 },
    );
  });

  it("matches an independent fine quadrature to 1e-10, for the whole lap and for lengthAt", () => {
    fc.assert(
      // t from 1e-9 of a lap up: below, t's own rounding (subnormal at 1e-308) dominates
      fc.property(params(4), seed, fc.double({ min: 1e-9, max: 1, noNaN: true }), (p, s, f) => {
        const c = generate(p, s).contour;
        const reference = convergedLength(c, 0, c.period, 500 * c.viaPointCount);
        expect(relative(c.length, reference)).toBeLessThanOrEqual(1e-10);
        const t = f * c.period;
        const partial = convergedLength(c, 0, t, Math.max(1, Math.ceil(500 * c.viaPointCount * f)));
        if (partial > 0) expect(relative(c.lengthAt(t), partial)).toBeLessThanOrEqual(1e-10);
      }),
      { numRuns: 40 },
    );
  });

  it("makes lengthAt monotone in t", () => {
    fc.assert(
      fc.property(params(5), seed, fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), (p, s, f, g) => {
        const c = generate(p, s).contour;
        const [a, b] = [f, g].sort((x, y) => x - y).map((v) => v * c.period * (1 - 1e-12));
        expect(c.lengthAt(a)).toBeLessThanOrEqual(c.lengthAt(b));
      }),
      { numRuns: 200 },
    );
    const c = generate({ viaPointCount: 20 }, "monotone").contour;
    let previous = -1;
    for (let k = 0; k < 20000; k++) {
      const here = c.lengthAt((k / 20000) * c.period);
      expect(here).toBeGreaterThanOrEqual(previous);
      previous = here;
    }
  });

  it("inverts: lengthAt(tAtLength(s)) is within 1e-9·L of s (taken modulo L)", () => {
    fc.assert(
      fc.property(params(6), seed, fc.double({ min: -3, max: 3, noNaN: true }), (p, s, f) => {
        const c = generate(p, s).contour;
        const L = c.length;
        const target = f * L;
        const t = c.tAtLength(target);
        expect(t).toBeGreaterThanOrEqual(0);
        expect(t).toBeLessThan(c.period);
        const wrapped = target - Math.floor(target / L) * L;
        const diff = Math.abs(c.lengthAt(t) - wrapped);
        expect(Math.min(diff, L - diff)).toBeLessThanOrEqual(1e-9 * L);
      }),
      { numRuns: 300 },
    );
  });

  it("puts pointAtLength on the curve at tAtLength", () => {
    const c = generate({ viaPointCount: 9, stepSize: 3 }, "on-curve").contour;
    const size = c.bounds.maxX - c.bounds.minX;
    for (let k = 0; k < 50; k++) {
      const s = (k / 50) * c.length;
      const a = c.pointAtLength(s);
      const b = c.pointAt(c.tAtLength(s)); // t rounds once more on the way
      expect(Math.abs(a.x - b.x) + Math.abs(a.y - b.y)).toBeLessThanOrEqual(1e-12 * size);
    }
  });

  it("costs the same table size whatever the step size (no samples per unit of time)", () => {
    const small = generate({ viaPointCount: 200, stepSize: 10 }, "cost").contour;
    const large = generate({ viaPointCount: 200, stepSize: 10_000 }, "cost").contour;
    expect(large.arcLengthPieces).toBeLessThan(2 * small.arcLengthPieces);
  });
});
