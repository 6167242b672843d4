// src/render/time/pacing.ts: how far the tracing point moves in dt seconds, by time or by length.

import { describe, expect, it } from "vitest";
import { generate, retime } from "../../../src/core/index.ts";
import { LAP_SECONDS, advanceTime, wrapTime } from "../../../src/render/index.ts";

const { contour } = generate({ viaPointCount: 6, stepSize: 3 }, "pacing-loop-5");
const { period, length } = contour;

/** Arc length from a to b going forward, in [0, L). */
const forward = (a: number, b: number) => wrapTime(contour.lengthAt(b) - contour.lengthAt(a), length);

describe("advanceTime", () => {
  it("by time: moves t by dt · speed / LAP_SECONDS of a lap", () => {
    const t = 4.25;
    expect(advanceTime(contour, t, 0.5, 1, "time")).toBeCloseTo(t + (0.5 / LAP_SECONDS) * period, 12);
    expect(advanceTime(contour, t, 0.5, 3, "time")).toBeCloseTo(t + ((0.5 * 3) / LAP_SECONDS) * period, 12);
  });

  it("by length: covers the same arc length in every step, wherever the point is", () => {
    const dt = 1 / 60;
    const expected = ((dt * 2) / LAP_SECONDS) * length;
    let t = 0;
    for (let k = 0; k < 400; k++) {
      const next = advanceTime(contour, t, dt, 2, "length");
      // SPEC.md: lengthAt(tAtLength(s)) is within 1e-9·L of s, at each end of the step.
      expect(Math.abs(forward(t, next) - expected)).toBeLessThan(2e-9 * length);
      t = next;
    }
  });

  it("a whole lap's worth of seconds comes back to the same place, either way", () => {
    for (const pacing of ["time", "length"] as const) {
      const t = 7.5;
      const back = advanceTime(contour, t, LAP_SECONDS / 1.5, 1.5, pacing);
      const gap = Math.min(Math.abs(back - t), period - Math.abs(back - t));
      expect(gap).toBeLessThan(1e-9 * period);
    }
  });

  it("wraps into [0, period), forwards and backwards", () => {
    for (const pacing of ["time", "length"] as const) {
      for (const dt of [5, 11.9, 40, -3]) {
        const t = advanceTime(contour, period * 0.9, dt, 1, pacing);
        expect(t).toBeGreaterThanOrEqual(0);
        expect(t).toBeLessThan(period);
      }
    }
  });

  it("dt = 0 (and a non-finite dt) leave t exactly as it was", () => {
    for (const pacing of ["time", "length"] as const) {
      expect(advanceTime(contour, 3.14159, 0, 1, pacing)).toBe(3.14159);
      expect(advanceTime(contour, 3.14159, NaN, 1, pacing)).toBe(3.14159);
      expect(advanceTime(contour, 3.14159, 1, Infinity, pacing)).toBe(3.14159);
    }
  });

  it("by length on a loop of length 0 moves by time (there is no length to share out)", () => {
    const still = generate(
      { viaPointCount: 3, minX: 5, maxX: 5, minY: 5, maxY: 5, velThresh: 0, accThresh: 0 },
      "pacing-still-1",
    ).contour;
    expect(still.length).toBe(0);
    expect(advanceTime(still, 0, 1, 1, "length")).toBeCloseTo(still.period / LAP_SECONDS, 12);
  });
});

describe("wrapTime", () => {
  it("takes t modulo the lap into [0, period)", () => {
    expect(wrapTime(12, 10)).toBeCloseTo(2, 12);
    expect(wrapTime(-1, 10)).toBeCloseTo(9, 12);
    expect(wrapTime(10, 10)).toBe(0);
    expect(wrapTime(0, 10)).toBe(0);
  });
});

describe("advanceTime, retimed", () => {
  const profile = retime(contour, { vmax: 2, alat: 0.5, along: 0.3 });
  /** Retimed time from s = 0 to the point at t. */
  const tau = (t: number) => profile.timeAt(contour.lengthAt(t));

  it("moves the point by dt · speed / LAP_SECONDS of the retimed lap's time, wherever it is", () => {
    const dt = 1 / 60;
    const expected = ((dt * 1.5) / LAP_SECONDS) * profile.lapTime;
    let t = 0.3;
    for (let k = 0; k < 300; k++) {
      const next = advanceTime(contour, t, dt, 1.5, "retimed", profile);
      const step = wrapTime(tau(next) - tau(t), profile.lapTime);
      expect(Math.abs(step - expected)).toBeLessThan(1e-6 * profile.lapTime);
      t = next;
    }
  });

  it("goes slow where the retimed speed is low and fast where it is high", () => {
    // Equal retimed-time steps cover arc length in proportion to the retimed speed (to first
    // order: a step of Δτ ≈ 0.024 s at |a| ≤ 0.5 and v ≈ 1 is off by at most a few 1e-3).
    const dt = 1e-4;
    let slow = Infinity,
      fast = 0;
    for (let k = 0; k < 50; k++) {
      const t = (k / 50) * period;
      const ds = forward(t, advanceTime(contour, t, dt, 1, "retimed", profile));
      const v = profile.speedAt(contour.lengthAt(t));
      const expected = v * (dt / LAP_SECONDS) * profile.lapTime;
      expect(Math.abs(ds - expected)).toBeLessThan(1e-2 * expected + 2e-9 * length);
      slow = Math.min(slow, ds);
      fast = Math.max(fast, ds);
    }
    expect(fast).toBeGreaterThan(1.5 * slow);
  });

  it("without a profile (or one of another loop) it moves as by time", () => {
    const t = 4.25;
    expect(advanceTime(contour, t, 0.5, 1, "retimed")).toBe(advanceTime(contour, t, 0.5, 1, "time"));
    const other = retime(generate({ viaPointCount: 4 }, "another-loop").contour, { vmax: 1 });
    expect(advanceTime(contour, t, 0.5, 1, "retimed", other)).toBe(advanceTime(contour, t, 0.5, 1, "time"));
  });
});
