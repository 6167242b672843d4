import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { buildContour, generate, type Contour, type ViaPoint } from "../../../src/core/index.ts";
import { arcLengthPieceCount } from "../../../src/core/internal.ts";
import { params, seed, stepSize } from "../../support/arbitraries.ts";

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

function gaussLegendre10(c: Contour, a: number, b: number): number {
  const mid = 0.5 * (a + b);
  const half = 0.5 * (b - a);
  let sum = 0;
  for (let j = 0; j < GL.x.length; j++) sum += GL.w[j] * speedAt(c, mid + half * GL.x[j]);
  return half * sum;
}

/**
 * Where |P'| may have a kink or a sharp dip: zeros of either velocity component and local
 * minima of the speed, found on a grid that is uniform (1024 a segment) and, near each via
 * point, geometric (T·2^-k), since a stall next to a via point can be a millionth of T wide.
 * Bisection and ternary search then pin each down. Independent of the core's root finding.
 */
function speedMinima(c: Contour, t0: number, t1: number): number[] {
  const grid = new Set<number>();
  const T = c.stepSize;
  for (let k = 0; k <= 1024 * c.viaPointCount; k++) grid.add(t0 + ((t1 - t0) * k) / (1024 * c.viaPointCount));
  for (let i = 0; i <= c.viaPointCount; i++) {
    for (let k = 1; k <= 45; k++)
      for (const t of [i * T - T * 2 ** -k, i * T + T * 2 ** -k]) if (t > t0 && t < t1) grid.add(t);
  }
  const ts = [...grid].sort((a, b) => a - b);
  const speeds = ts.map((t) => speedAt(c, t));
  const peak = Math.max(...speeds);
  const found: number[] = [];
  const bisect = (lo: number, hi: number, f: (t: number) => number) => {
    const sign = Math.sign(f(lo));
    for (let it = 0; it < 200 && hi - lo > 1e-16 * Math.max(1, Math.abs(hi)); it++) {
      const m = 0.5 * (lo + hi);
      if (Math.sign(f(m)) === sign) lo = m;
      else hi = m;
    }
    return 0.5 * (lo + hi);
  };
  for (let k = 0; k + 1 < ts.length; k++) {
    for (const axis of ["x", "y"] as const) {
      const f = (t: number) => c.velocityAt(t)[axis];
      const a = f(ts[k]);
      const b = f(ts[k + 1]);
      if (a !== 0 && b !== 0 && Math.sign(a) !== Math.sign(b)) found.push(bisect(ts[k], ts[k + 1], f));
    }
  }
  for (let k = 1; k + 1 < ts.length; k++) {
    // a real dip, not rounding noise on a flat stretch
    const floor = speeds[k] + 1e-9 * peak;
    if (!(floor < speeds[k - 1] && floor < speeds[k + 1])) continue;
    let lo = ts[k - 1];
    let hi = ts[k + 1];
    for (let it = 0; it < 200 && hi - lo > 1e-15 * Math.max(1, Math.abs(hi)); it++) {
      const m1 = lo + (hi - lo) / 3;
      const m2 = hi - (hi - lo) / 3;
      if (speedAt(c, m1) <= speedAt(c, m2)) hi = m2;
      else lo = m1;
    }
    found.push(0.5 * (lo + hi));
  }
  return found;
}

/**
 * ∫ |P'| over [t0, t1]: split at the speed's minima and the via points, then 10-point Gauss–Legendre on panels
 * halved until each agrees with its halves to 1e-14 of the whole.
 */
function convergedLength(c: Contour, t0: number, t1: number): number {
  const whole = Math.max(Number.MIN_VALUE, Math.abs(gaussLegendre10(c, t0, t1)));
  const refine = (a: number, b: number, value: number, depth: number): number => {
    const m = 0.5 * (a + b);
    const left = gaussLegendre10(c, a, m);
    const right = gaussLegendre10(c, m, b);
    if (Math.abs(left + right - value) <= 1e-14 * whole || depth > 40) return left + right;
    return refine(a, m, left, depth + 1) + refine(m, b, right, depth + 1);
  };
  // and at the via points, where the third derivative jumps
  const joints = Array.from({ length: c.viaPointCount + 1 }, (_, i) => i * c.stepSize).filter((t) => t > t0 && t < t1);
  const stops = [t0, ...speedMinima(c, t0, t1), ...joints, t1].sort((a, b) => a - b);
  let sum = 0;
  for (let k = 0; k + 1 < stops.length; k++) {
    const panels = 8;
    const h = (stops[k + 1] - stops[k]) / panels;
    for (let j = 0; j < panels; j++) {
      const a = stops[k] + j * h;
      const b = j === panels - 1 ? stops[k + 1] : a + h;
      sum += refine(a, b, gaussLegendre10(c, a, b), 0);
    }
  }
  return sum;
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
    // x(u) − x(0), by Horner without the constant term: a loop that moves 1e-7 about x = 1 would
    // otherwise lose its digits to x(0)'s rounding, and the reference would be the inexact side.
    const X = (u: number) => x.reduceRight((acc, ck, k) => (k === 0 ? acc * u : acc * u + ck), 0);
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
      fc.record({
        x: fc.integer({ min: -800, max: 800 }),
        vx: fc.integer({ min: -500, max: 500 }),
        ax: fc.integer({ min: -100, max: 100 }),
      }),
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
      // The example: a loop 1e-6 long about x = 1, where the old reference lost digits to x(0).
      { numRuns: 120, examples: [[[{ x: 1, vx: 0, ax: 1 }], 0.0025576275089789135]] },
    );
  });

  it("matches an independent fine quadrature to 1e-10, for the whole lap and for lengthAt", () => {
    fc.assert(
      // t from 1e-9 of a lap up (below, subnormal t rounds coarsely) to just short of a lap (t = nT wraps to 0)
      fc.property(params(4), seed, fc.double({ min: 1e-9, max: 1, maxExcluded: true, noNaN: true }), (p, s, f) => {
        const c = generate(p, s).contour;
        const reference = convergedLength(c, 0, c.period);
        expect(relative(c.length, reference)).toBeLessThanOrEqual(1e-10);
        const t = f * c.period;
        const partial = convergedLength(c, 0, t);
        if (partial > 0) expect(relative(c.lengthAt(t), partial)).toBeLessThanOrEqual(1e-10);
      }),
      { numRuns: 40 },
    );
  });

  it("makes lengthAt monotone in t", () => {
    fc.assert(
      fc.property(
        params(5),
        seed,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (p, s, f, g) => {
          const c = generate(p, s).contour;
          const [a, b] = [f, g].sort((x, y) => x - y).map((v) => v * c.period * (1 - 1e-12));
          expect(c.lengthAt(a)).toBeLessThanOrEqual(c.lengthAt(b));
        },
      ),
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
        if (L === 0) {
          expect(c.tAtLength(target)).toBe(0);
          return;
        }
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
    expect(arcLengthPieceCount(large)).toBeLessThan(2 * arcLengthPieceCount(small));
  });
});
