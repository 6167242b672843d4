// The readers keep their documented ranges to the last bit: timeAt in [0, lapTime), lengthAtTime
// in [0, L), a table's first row at s = 0 and t = 0, and v = 0 at a stall. Cases the Python
// port's fixtures found (the lateral panels' antiderivative rounds to ±1e-14 at a panel's start;
// without an along limit the speed leaves a stall at once).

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

  it("give v = 0 at a stall without an along limit, where the speed leaves at once (seed a: once 11.0)", () => {
    const { contour } = generate({ velThresh: 0, viaPointCount: 5 }, "a");
    const limits = { vmax: 230, adec: 0.151 };
    const profile = retime(contour, limits);
    for (let i = 0; i < 5; i++) {
      const s = contour.lengthAt(i * contour.stepSize);
      expect(profile.ceilingAt(s)).toBe(0);
      expect(profile.speedAt(s)).toBe(0);
    }
    // Beside it, the speed it leaves at, as before.
    expect(profile.speedAt(1e-9 * contour.length)).toBeGreaterThan(10);
    for (const by of ["time", "length"] as const) {
      const table = sampleRetimed(contour, limits, { count: 10, by });
      expect(table.speed[0]).toBe(0);
      expect(table.curvature[0]).toBeNaN();
    }
  });
});

describe("the friction ellipse where its steps cannot reach", () => {
  it("refuses the lap with the sentence instead of a wrong one (once 1.48e15 s against a box lap of 16 604 s)", () => {
    const { contour } = generate({ viaPointCount: 5 }, "p6-0.63061420302805");
    const limits = {
      vmax: 0.6905597979342069,
      alat: 0.007537280587843892,
      along: 577.0588287733996,
      adec: 0.006259194541378333,
    };
    expect(() => retime(contour, { ...limits, grip: "ellipse" })).toThrow(
      /grip=ellipse could not integrate this loop's lap \(segment \d+, w = .*\): use grip=box, or a smaller along/,
    );
    expect(retime(contour, limits).lapTime).toBeCloseTo(16603.8, 0);
  });
});
