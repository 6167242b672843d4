// retime() with the friction ellipse (grip=ellipse): checked against a brute force on a grid of
// 10^6 points (Heun's method on du/ds = ±2a·√(1 − (u|κ|/alat)²), cut by the ceiling, agreeing
// within its own grid error, measured by halving the grid), against the box profile where the
// ellipse cannot bind (alat far above any v²|κ|: the box's closed forms), and every row of the
// retimed table inside the ellipse, its a_long the slope of its speed in time.

import { describe, expect, it } from "vitest";
import { generate, retime, sampleRetimed, type Contour } from "../../../src/core/index.ts";

interface Limits {
  vmax: number;
  alat: number;
  along: number;
  adec: number;
}

/** The ellipse profile's lap time by brute force on m points evenly spaced in s. */
function bruteLapTime(contour: Contour, lim: Limits, m: number): number {
  const L = contour.length;
  const ds = L / m;
  const U = new Float64Array(m);
  const K = new Float64Array(m);
  for (let k = 0; k < m; k++) {
    const c = contour.curvatureAt(contour.tAtLength(k * ds));
    K[k] = c === null ? Infinity : Math.abs(c);
    U[k] = c === null ? 0 : Math.min(lim.vmax * lim.vmax, lim.alat / Math.abs(c));
  }
  const slope = (u: number, k: number, a: number) => {
    const x = (u * K[k]) / lim.alat;
    return 2 * a * Math.sqrt(Math.max(0, 1 - x * x));
  };
  // Both passes start at the ceiling's least grid value, which no pass lowers, and go once round.
  let k0 = 0;
  for (let k = 1; k < m; k++) if (U[k] < U[k0]) k0 = k;
  const pass = (a: number, step: 1 | -1) => {
    const u = Float64Array.from(U);
    for (let q = 1; q <= m; q++) {
      const k = (((k0 + step * q) % m) + m) % m;
      const p = (((k0 + step * (q - 1)) % m) + m) % m;
      const predicted = Math.min(U[k], u[p] + ds * slope(u[p], p, a));
      u[k] = Math.min(U[k], u[p] + 0.5 * ds * (slope(u[p], p, a) + slope(predicted, k, a)));
    }
    return u;
  };
  const F = pass(lim.along, 1);
  const B = pass(lim.adec, -1);
  let t = 0;
  for (let k = 0; k < m; k++) {
    const j = (k + 1) % m;
    t += (2 * ds) / (Math.sqrt(Math.min(F[k], B[k])) + Math.sqrt(Math.min(F[j], B[j])));
  }
  return t;
}

describe("retime with grip=ellipse", () => {
  const { contour } = generate({}, "misty-heron-42");
  const limits = { vmax: 30, alat: 9.81, along: 3, adec: 4 };

  // At the kinks where a pass meets the ceiling the brute force is first order (its error about
  // halves with the grid), so its grid error at 10^6 points is about its change from 5·10^5.
  it.each([
    { vmax: 30, alat: 9.81, along: 3, adec: 3 },
    { vmax: 300, alat: 98.1, along: 50, adec: 80 },
  ])("agrees with a brute force on 10^6 points within its grid error (%o)", (lim) => {
    const exact = retime(contour, { ...lim, grip: "ellipse" }).lapTime;
    const fine = bruteLapTime(contour, lim, 1_000_000);
    const coarse = bruteLapTime(contour, lim, 500_000);
    expect(Math.abs(exact - fine)).toBeLessThanOrEqual(1.5 * Math.abs(fine - coarse));
    expect(Math.abs(exact - fine) / exact).toBeLessThan(1e-5);
  });

  it("is the box profile where the ellipse cannot bind (alat far above every v²|κ|)", () => {
    for (const seed of ["a", "misty-heron-42"]) {
      const c = generate({}, seed).contour;
      const lim = { vmax: 30, alat: 1e9, along: 3, adec: 5 };
      const box = retime(c, lim);
      const ellipse = retime(c, { ...lim, grip: "ellipse" });
      expect(Math.abs(ellipse.lapTime - box.lapTime) / box.lapTime).toBeLessThan(1e-9);
      for (let k = 0; k < 200; k++) {
        const s = (k * c.length) / 200;
        expect(Math.abs(ellipse.speedAt(s) - box.speedAt(s))).toBeLessThan(1e-7 * lim.vmax);
      }
    }
  });

  it("is never faster than box grip, and touches the ceiling at each apex it leaves", () => {
    const box = retime(contour, limits);
    const p = retime(contour, { ...limits, grip: "ellipse" });
    expect(p.lapTime).toBeGreaterThan(box.lapTime);
    for (let k = 0; k < 2000; k++) {
      const s = (k * p.length) / 2000;
      expect(p.speedAt(s)).toBeLessThanOrEqual(box.speedAt(s) * (1 + 1e-9));
      expect(p.speedAt(s)).toBeLessThanOrEqual(p.ceilingAt(s) * (1 + 1e-12));
    }
    const kinds = p.phases.map((q) => q.kind);
    expect(new Set(kinds)).toEqual(new Set(["topSpeed", "braking", "throttle"]));
    let apexes = 0;
    for (let j = 0; j < p.phases.length; j++) {
      const before = p.phases[(j + p.phases.length - 1) % p.phases.length];
      if (p.phases[j].kind !== "throttle" || before.kind !== "braking") continue;
      const s = p.phases[j].from;
      expect(Math.abs(p.speedAt(s) - p.ceilingAt(s)) / p.ceilingAt(s)).toBeLessThan(1e-9);
      apexes++;
    }
    expect(apexes).toBeGreaterThan(2);
  });

  it("is periodic and continuous: time runs with length and back", () => {
    const p = retime(contour, { ...limits, grip: "ellipse" });
    expect(p.speedAt(p.length * (1 - 1e-13))).toBeCloseTo(p.speedAt(0), 6);
    let previous = -1;
    let previousV = p.speedAt(0);
    for (let k = 0; k < 5000; k++) {
      const s = (k * p.length) / 5000;
      const t = p.timeAt(s);
      expect(t).toBeGreaterThan(previous);
      previous = t;
      const v = p.speedAt(s);
      // No jump: |Δu| ≤ 2·max(along, adec)·Δs between neighbours.
      expect(Math.abs(v * v - previousV * previousV)).toBeLessThanOrEqual(2 * 4 * (p.length / 5000) * (1 + 1e-6));
      previousV = v;
      expect(Math.abs(p.lengthAtTime(t) - s)).toBeLessThan(1e-9 * p.length);
    }
  });

  it("every row of the retimed table is inside the friction ellipse within 1e-6, a_long the slope of speed", () => {
    const lim = { vmax: 300, alat: 98.1, along: 50, adec: 80, grip: "ellipse" as const };
    for (const by of ["time", "length"] as const) {
      const table = sampleRetimed(contour, lim, { count: 100_000, by });
      let worst = 0;
      let split = 0;
      for (let k = 0; k < table.count; k++) {
        const a = table.a_long[k] >= 0 ? lim.along : lim.adec;
        const grip = (table.a_long[k] / a) ** 2 + (table.a_lat[k] / lim.alat) ** 2;
        worst = Math.max(worst, grip - 1, table.speed[k] / lim.vmax - 1);
        const a2 = table.ax[k] ** 2 + table.ay[k] ** 2;
        split = Math.max(split, Math.abs(a2 - table.a_long[k] ** 2 - table.a_lat[k] ** 2) / (1 + a2));
      }
      expect(worst).toBeLessThanOrEqual(1e-6);
      expect(split).toBeLessThan(1e-9);
      if (by === "time") {
        // a_long = dv/dt: central differences of the rows' speed, away from the phases' switches.
        let agree = 0;
        for (let k = 1; k + 1 < table.count; k++) {
          const slope = (table.speed[k + 1] - table.speed[k - 1]) / (table.t[k + 1] - table.t[k - 1]);
          if (Math.abs(slope - table.a_long[k]) < 1e-4 * lim.adec) agree++;
        }
        expect(agree / table.count).toBeGreaterThan(0.99);
      }
    }
  });
});
