import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { selectKth } from "../../../src/render/plots/select.ts";

describe("selectKth", () => {
  it("gives what a sort puts at k, for any doubles, duplicates and infinities included", () => {
    // −0 and 0 are one value to a comparison (a sort alone orders them); magnitudes have no −0.
    const value = fc
      .oneof(
        fc.double({ noNaN: true }),
        fc.integer({ min: -3, max: 3 }).map((v) => v * 1.5),
        fc.constantFrom(0, Infinity, -Infinity),
      )
      .map((v) => (v === 0 ? 0 : v));
    fc.assert(
      fc.property(fc.array(value, { minLength: 1, maxLength: 300 }), fc.nat(), (values, pick) => {
        const k = pick % values.length;
        const sorted = Float64Array.from(values).sort();
        const a = Float64Array.from(values);
        expect(selectKth(a, k)).toBe(sorted[k]);
        // A permutation of what it was given, split about k.
        expect(Float64Array.from(a).sort()).toEqual(sorted);
        for (let i = 0; i < k; i++) expect(a[i] <= a[k]).toBe(true);
        for (let i = k + 1; i < a.length; i++) expect(a[i] >= a[k]).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });

  it("stays right on sorted, reversed and constant runs of 10^5", () => {
    const n = 100_000;
    const up = Float64Array.from({ length: n }, (_, i) => i);
    const down = Float64Array.from({ length: n }, (_, i) => n - i);
    const flat = new Float64Array(n).fill(2);
    expect(selectKth(up, 99_000)).toBe(99_000);
    expect(selectKth(down, 0)).toBe(1);
    expect(selectKth(flat, 12_345)).toBe(2);
  });
});
