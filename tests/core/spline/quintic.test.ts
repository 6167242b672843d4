import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { LIMITS, quinticCoefficients } from "../../../src/core/index.ts";
import { exactCoefficients, rational, withinRelative } from "../../support/rational.ts";

const TOLERANCE = rational(1n, 10n ** 12n); // SPEC.md: relative error ≤ 1e-12

function expectExact(args: [number, number, number, number, number, number, number]) {
  const got = quinticCoefficients(...args);
  const exact = exactCoefficients(...args);
  got.forEach((c, k) => {
    if (!withinRelative(c, exact[k], TOLERANCE)) {
      throw new Error(`c${k} = ${c} for ${args.join(", ")} is off the exact value ${exact[k].n}/${exact[k].d}`);
    }
  });
  return got;
}

describe("quinticCoefficients", () => {
  it("reproduces the seed document's worked example (its figures are hand-rounded)", () => {
    // t_f = 10, x = [276, 50, 273], ẋ = [22, 173, −366], ẍ = [−59, −52, 58]
    const a = expectExact([276, 22, -59, 50, 173, -52, 10]);
    const b = expectExact([50, 173, -52, 273, -366, 58, 10]);
    const c = expectExact([273, -366, 58, 276, 22, -59, 10]);
    // the document's rounded figures, to the digits it prints
    expect(a).toEqual([276, 22, -29.5, -4.25, 1.361, expect.closeTo(-0.06856, 5)]);
    expect(b).toEqual([50, 173, -26, 17.19, -2.8725, expect.closeTo(0.12628, 5)]);
    expect(c).toEqual([273, -366, 29, 9.46, -1.3185, expect.closeTo(0.04488, 5)]);
  });

  it("stays within 1e-12 of exact arithmetic over the parameter ranges", () => {
    const coordinate = fc.integer({ min: -LIMITS.maxCoordinate, max: LIMITS.maxCoordinate });
    const threshold = fc.integer({ min: -LIMITS.maxThreshold, max: LIMITS.maxThreshold });
    const step = fc.double({ min: LIMITS.minStepSize, max: LIMITS.maxStepSize, noNaN: true });
    fc.assert(
      fc.property(
        coordinate,
        threshold,
        threshold,
        coordinate,
        threshold,
        threshold,
        step,
        (p0, v0, a0, p1, v1, a1, T) => {
          expectExact([p0, v0, a0, p1, v1, a1, T]);
        },
      ),
      { numRuns: 400 },
    );
  });

  it("stays exact where the numerator's terms cancel", () => {
    // 12Δp − 6(v1 + v0)T − (a0 − a1)T² with Δp = 1, v0 + v1 = 200, T = 0.01: 12 − 12.000…
    expectExact([0, 100, 0, 1, 100, 0, 0.01]);
    expectExact([0, 0, 0, 0, 0, 0, 7.3]);
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 1000 }),
        fc.double({ min: 0.001, max: 100, noNaN: true }),
        fc.integer({ min: -5, max: 5 }),
        (k, T, nudge) => {
          // choose p1 so that the c5 numerator nearly vanishes
          const v = k;
          const p1 = Math.round(v * T) + nudge;
          expectExact([0, v, 0, p1, v, 0, T]);
        },
      ),
      { numRuns: 300 },
    );
  });

  it("rejects bad arguments with the name, the value and the range", () => {
    expect(() => quinticCoefficients(NaN, 0, 0, 0, 0, 0, 10)).toThrow(/p0 must be a finite number, got NaN/);
    expect(() => quinticCoefficients(0, 0, 0, 0, Infinity, 0, 10)).toThrow(RangeError);
    expect(() => quinticCoefficients(0, 0, 0, 0, 0, 0, 0)).toThrow(/T must be a number from 0.001 to 10000, got 0/);
    expect(() => quinticCoefficients(0, 0, 0, 0, 0, 0, -1)).toThrow(RangeError);
    expect(() => quinticCoefficients(0, "1" as unknown as number, 0, 0, 0, 0, 1)).toThrow(TypeError);
    expect(() => quinticCoefficients(1e308, 0, 0, -1e308, 0, 0, 1)).toThrow(
      /p0 must be a number from -1000000000 to 1000000000, got 1e\+308/,
    );
  });
});
