import { describe, expect, it } from "vitest";
import { GAUSS_WEIGHTS, KRONROD_NODES, KRONROD_WEIGHTS } from "../../../src/core/math/quadrature.ts";
import { rootsInInterval } from "../../../src/core/math/polynomial.ts";

/** ∫_{-1}^{1} x^k by the rule's symmetric nodes. */
function rule(k: number, nodes: number[], weights: number[]): number {
  let sum = 0;
  nodes.forEach((x, j) => (sum += weights[j] * (x === 0 ? (k === 0 ? 1 : 0) : x ** k + (-x) ** k)));
  return sum;
}
const exact = (k: number) => (k % 2 === 1 ? 0 : 2 / (k + 1));

describe("Gauss–Kronrod constants", () => {
  it("integrate x^k exactly up to degree 22 (Kronrod) and 13 (Gauss)", () => {
    const gaussNodes = [KRONROD_NODES[1], KRONROD_NODES[3], KRONROD_NODES[5], KRONROD_NODES[7]];
    for (let k = 0; k <= 22; k++) expect(rule(k, KRONROD_NODES, KRONROD_WEIGHTS)).toBeCloseTo(exact(k), 14);
    for (let k = 0; k <= 13; k++) expect(rule(k, gaussNodes, GAUSS_WEIGHTS)).toBeCloseTo(exact(k), 14);
    expect(Math.abs(rule(24, KRONROD_NODES, KRONROD_WEIGHTS) - exact(24))).toBeGreaterThan(1e-12);
  });
});

describe("rootsInInterval", () => {
  it("finds every root, however close together", () => {
    // (x − 0.3)(x − 0.3 − 1e-7)(x − 0.8)
    const a = 0.3,
      b = 0.3 + 1e-7,
      c = 0.8;
    const poly = [-a * b * c, a * b + a * c + b * c, -(a + b + c), 1];
    const roots = rootsInInterval(poly, 0, 1);
    expect(roots).toHaveLength(3);
    // a pair 1e-7 apart is ill-conditioned in the rounded coefficients themselves: ~1e-9
    roots.forEach((r, k) => expect(Math.abs(r - [a, b, c][k])).toBeLessThan(5e-9));
    expect(roots[0]).toBeLessThan(roots[1]);
  });

  it("returns nothing for constants and roots outside the interval", () => {
    expect(rootsInInterval([3], 0, 1)).toEqual([]);
    expect(rootsInInterval([0, 0, 0], 0, 1)).toEqual([]);
    expect(rootsInInterval([-4, 0, 1], 0, 1)).toEqual([]);
    expect(rootsInInterval([-0.25, 0, 1], 0, 1)).toEqual([0.5]);
  });
});
