// The readers keep their documented ranges to the last bit: timeAt in [0, lapTime), lengthAtTime
// in [0, L), a table's first row at s = 0 and t = 0. Two cases the Python port's fixtures found
// (the lateral panels' antiderivative rounds to ±1e-14 at a panel's start).

import { describe, expect, it } from "vitest";
import { generate, retime, sampleRetimed } from "../../../src/core/index.ts";

describe("the retimed lap's readers at the lap's start", () => {
  it("give s ≥ 0 in a by-time table's first row (default loop, vmax 300, alat 9.81: once −2.6e-14)", () => {
    const { contour } = generate({}, "misty-heron-42");
    const table = sampleRetimed(contour, { vmax: 300, alat: 9.81 }, { count: 50, by: "time" });
    expect(table.s[0]).toBe(0);
    for (let i = 0; i < 50; i++) expect(table.s[i]).toBeGreaterThanOrEqual(0);
    const profile = retime(contour, { vmax: 300, alat: 9.81 });
    for (const t of [0, 1e-300, 1e-12, profile.lapTime * (1 - 2 ** -52)]) {
      const s = profile.lengthAtTime(t);
      expect(s >= 0 && s < contour.length).toBe(true);
    }
  });

  it("give timeAt(0) = 0, never a hair below (seed slow: once −2.8e-17)", () => {
    const { contour } = generate({ viaPointCount: 3 }, "slow");
    const profile = retime(contour, { vmax: 286.74378636243443, alat: 2.1664499160251056, along: 12.038709311246485 });
    expect(profile.timeAt(0)).toBe(0);
    const table = sampleRetimed(contour, profile.limits, { count: 20, by: "length" });
    expect(table.t[0]).toBe(0);
    for (let i = 0; i < 20; i++) expect(table.t[i]).toBeGreaterThanOrEqual(0);
  });
});
