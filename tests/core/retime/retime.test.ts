// retime(): checked against what cannot be cheated — a brute-force forward–backward pass on a
// grid of 10^6 points (agreeing within its own grid error, measured by halving the grid), the
// closed forms (only vmax: L/vmax; only alat: ∮ √(|κ|/alat) ds by an independent quadrature),
// and every limit on every row of the retimed table.

import { describe, expect, it } from "vitest";
import { buildContour, generate, retime, sampleRetimed, toRetimedCSV, type Contour } from "../../../src/core/index.ts";

/** The lap time of the box profile by brute force on m points evenly spaced in s. */
function bruteLapTime(contour: Contour, lim: { vmax: number; alat: number; along: number; adec: number }, m: number) {
  const L = contour.length;
  const ds = L / m;
  const u = new Float64Array(m);
  for (let k = 0; k < m; k++) {
    const k2 = contour.curvatureAt(contour.tAtLength(k * ds));
    const lateral = k2 === null ? 0 : lim.alat / Math.abs(k2);
    u[k] = Math.min(lim.vmax * lim.vmax, lateral);
  }
  // Forward twice round (periodic), then backward twice round.
  for (let pass = 0; pass < 2; pass++)
    for (let k = 0; k < m; k++) {
      const prev = u[(k + m - 1) % m] + 2 * lim.along * ds;
      if (prev < u[k]) u[k] = prev;
    }
  for (let pass = 0; pass < 2; pass++)
    for (let k = m - 1; k >= 0; k--) {
      const next = u[(k + 1) % m] + 2 * lim.adec * ds;
      if (next < u[k]) u[k] = next;
    }
  let t = 0;
  for (let k = 0; k < m; k++) t += (2 * ds) / (Math.sqrt(u[k]) + Math.sqrt(u[(k + 1) % m]));
  return t;
}

/** A convex loop: four via points round a circle (|κ| > 0 everywhere). */
function roundLoop(): Contour {
  const r = 100;
  const w = (2 * Math.PI) / 40;
  const at = (a: number) => ({
    x: r * Math.cos(a),
    y: r * Math.sin(a),
    vx: -r * w * Math.sin(a),
    vy: r * w * Math.cos(a),
    ax: -r * w * w * Math.cos(a) * 1.3,
    ay: -r * w * w * Math.sin(a) * 0.7,
  });
  return buildContour(
    [0, 1, 2, 3].map((i) => at((i * Math.PI) / 2)),
    10,
  );
}

describe("retime", () => {
  const { contour } = generate({}, "misty-heron-42");
  const limits = { vmax: 300, alat: 98.1, along: 3, adec: 10 };

  // The brute force converges to second order here (its error falls about fourfold a halving of
  // the grid), so its grid error at 10^6 points is about a third of its change from 5·10^5.
  it.each([
    { vmax: 30, alat: 9.81, along: 3, adec: 3 },
    { vmax: 300, alat: 98.1, along: 1e9, adec: 1e9 },
  ])("agrees with a brute force on 10^6 points within its grid error (%o)", (lim) => {
    const exact = retime(contour, lim).lapTime;
    const fine = bruteLapTime(contour, lim, 1_000_000);
    const coarse = bruteLapTime(contour, lim, 500_000);
    const gridError = Math.abs(fine - coarse) / 3;
    expect(Math.abs(exact - fine)).toBeLessThanOrEqual(1.5 * gridError);
    expect(Math.abs(exact - fine) / exact).toBeLessThan(1e-5);
  });

  it("with only vmax, takes L / vmax exactly", () => {
    for (const seed of ["a", "b", "misty-heron-42"]) {
      const c = generate({ viaPointCount: 7 }, seed).contour;
      const p = retime(c, { vmax: 30 });
      expect(p.lapTime).toBe(c.length / 30);
      expect(p.phases).toEqual([{ kind: "topSpeed", from: 0, to: expect.any(Number) }]);
      expect(p.speedAt(c.length / 3)).toBe(30);
    }
  });

  it("with vmax above every √(alat/|κ|) and no along, takes ∮ √(|κ|/alat) ds", () => {
    const c = roundLoop();
    const alat = 9.81;
    // Independent: Simpson's rule on 2·10^5 intervals of t, from the facade's velocity and curvature.
    const m = 200_000;
    const h = c.period / m;
    let sum = 0;
    for (let k = 0; k <= m; k++) {
      const t = k * h;
      const v = c.velocityAt(t);
      const f = Math.sqrt(Math.abs(c.curvatureAt(t)!) / alat) * Math.sqrt(v.x * v.x + v.y * v.y);
      sum += f * (k === 0 || k === m ? 1 : k % 2 === 1 ? 4 : 2);
    }
    const expected = (sum * h) / 3;
    const p = retime(c, { vmax: 1e9, alat });
    expect(Math.abs(p.lapTime - expected) / expected).toBeLessThan(1e-9);
    expect(p.phases.every((q) => q.kind === "lateral")).toBe(true);
  });

  it("is periodic and continuous: v at the lap's end is v at its start, time runs with length", () => {
    const p = retime(contour, limits);
    expect(p.speedAt(p.length * (1 - 1e-12))).toBeCloseTo(p.speedAt(0), 6);
    let previous = -1;
    for (let k = 0; k < 1000; k++) {
      const s = (k * p.length) / 1000;
      const t = p.timeAt(s);
      expect(t).toBeGreaterThan(previous);
      previous = t;
      expect(p.speedAt(s)).toBeLessThanOrEqual(p.ceilingAt(s) * (1 + 1e-12));
      expect(Math.abs(p.lengthAtTime(t) - s)).toBeLessThan(1e-6 * p.length);
    }
    const kinds = new Set(p.phases.map((q) => q.kind));
    expect([...kinds].sort()).toEqual(["braking", "lateral", "throttle"]);
    const slower = new Set(retime(contour, { vmax: 30, alat: 9.81, along: 3 }).phases.map((q) => q.kind));
    expect([...slower].sort()).toEqual(["braking", "lateral", "throttle", "topSpeed"]);
  });

  it("every row of the retimed table respects every limit within 1e-6", () => {
    for (const by of ["time", "length"] as const) {
      const table = sampleRetimed(contour, limits, { count: 100_000, by });
      let worst = 0;
      let split = 0;
      let backwards = 0;
      for (let k = 0; k < table.count; k++) {
        worst = Math.max(
          worst,
          table.speed[k] / limits.vmax - 1,
          Math.abs(table.a_lat[k]) / limits.alat - 1,
          table.a_long[k] / limits.along - 1,
          -table.a_long[k] / limits.adec - 1,
        );
        // a = a_long·T̂ + a_lat·N̂: its size is the two parts'.
        const a2 = table.ax[k] ** 2 + table.ay[k] ** 2;
        split = Math.max(split, Math.abs(a2 - table.a_long[k] ** 2 - table.a_lat[k] ** 2) / (1 + a2));
        if (k > 0 && !(table.t[k] > table.t[k - 1])) backwards++;
      }
      expect(worst).toBeLessThanOrEqual(1e-6);
      expect(split).toBeLessThan(1e-9);
      expect(backwards).toBe(0);
      // Rows by time: the speed is the slope of s in t (central differences, away from jumps of a).
      if (by === "time") {
        let agree = 0;
        for (let k = 1; k + 1 < table.count; k++) {
          const slope = (table.s[k + 1] - table.s[k - 1]) / (table.t[k + 1] - table.t[k - 1]);
          if (Math.abs(slope - table.speed[k]) < 1e-6 * limits.vmax) agree++;
        }
        expect(agree / table.count).toBeGreaterThan(0.99);
      }
    }
  });

  it("writes the CSV with SPEC's header and one row a line", () => {
    const csv = toRetimedCSV(contour, limits, { count: 10, by: "length" });
    const lines = csv.trimEnd().split("\n");
    expect(lines[0]).toBe("t,s,x,y,vx,vy,ax,ay,speed,curvature,a_long,a_lat");
    expect(lines).toHaveLength(11);
    expect(lines[1].split(",").map(Number)[1]).toBe(0);
  });

  it("refuses bad limits with a sentence naming the value and what is allowed", () => {
    expect(() => retime(contour, { vmax: 0 })).toThrow(
      "vmax (top speed) must be a number from 1e-9 to 1000000000, got 0",
    );
    expect(() => retime(contour, { vmax: NaN })).toThrow("got NaN");
    expect(() => retime(contour, { vmax: 10, alat: -1 })).toThrow("alat (lateral acceleration limit) must be");
    expect(() => retime(contour, { vmax: 10, alat: 2e9 })).toThrow(RangeError);
    expect(() => retime(contour, { vmax: 10, alat: 9.81, grip: "ellipse" })).toThrow(
      "grip=ellipse needs both alat and along (the ellipse's axes); along missing",
    );
    expect(() => retime(contour, { vmax: 10, grip: "round" as "box" })).toThrow('grip must be "box" or "ellipse"');
    expect(() => retime(contour, {} as { vmax: number })).toThrow("limits.vmax (top speed) is required");
  });

  it("says a loop of length 0 has no retimed lap", () => {
    const still = buildContour([{ x: 5, y: 5, vx: 0, vy: 0, ax: 0, ay: 0 }], 1);
    expect(() => retime(still, { vmax: 10 })).toThrow("this loop has length 0");
  });
});
