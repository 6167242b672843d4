// planMorph without rotation (the app's morph): via point i goes to the target's via point i, so
// every frame keeps the source's time origin and a tracing point's t runs on without a jump.

import { describe, expect, it } from "vitest";
import { drawViaPoints } from "../../../src/core/index.ts";
import { planMorph } from "../../../src/core/internal.ts";

describe("planMorph with rotate: false", () => {
  it("pairs via point i with via point i and maps time to itself when the counts agree", () => {
    const a = drawViaPoints({ viaPointCount: 9 }, "from");
    const b = drawViaPoints({ viaPointCount: 9 }, "to");
    const rotated = planMorph(a, b, 10);
    const plain = planMorph(a, b, 10, { rotate: false });
    expect(rotated.shift).not.toBe(0); // these two would be rotated
    expect(plain.shift).toBe(0);
    expect(plain.from).toEqual(a);
    expect(plain.to).toEqual(b);
    for (const t of [0, 12.5, 47, 89.999]) {
      expect(plain.fromTime(t)).toBe(t);
      expect(plain.toTime(t)).toBe(t);
    }
  });
});
