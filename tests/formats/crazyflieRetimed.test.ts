// The retimed lap as fitted 7th-order Crazyflie pieces (src/formats/crazyflieRetimed.ts): the
// file read back as crazyswarm's uav_trajectory.py reads it (a header, 33 numbers a row) and its
// polynomials evaluated by their own Horner, against the core's retimed table: the durations add
// up to the lap time, every row's position is within the fit's tolerance, its velocity close to
// the retimed velocity, and the pieces join.

import { describe, expect, it } from "vitest";
import { generate, retime, sampleRetimed } from "../../src/core/index.ts";
import { CRAZYFLIE_HEADER, toRetimedCrazyflieCSV } from "../../src/formats/index.ts";

function readCrazyflie(csv: string) {
  const lines = csv.trimEnd().split(/\r?\n/);
  expect(lines[0]).toBe(CRAZYFLIE_HEADER);
  return lines.slice(1).map((line) => {
    const row = line.split(",").map(Number);
    expect(row).toHaveLength(33);
    return { duration: row[0], x: row.slice(1, 9), y: row.slice(9, 17), z: row.slice(17, 25), yaw: row.slice(25, 33) };
  });
}

function evalPoly(p: number[], t: number, derivative = 0): number {
  let c = p;
  for (let d = 0; d < derivative; d++) c = c.slice(1).map((v, k) => (k + 1) * v);
  let x = 0;
  for (let i = c.length - 1; i >= 0; i--) x = x * t + c[i];
  return x;
}

const { contour } = generate({}, "misty-heron-42");
const limits = { vmax: 60, alat: 9.81, along: 3, adec: 6 };

describe("toRetimedCrazyflieCSV", () => {
  const tolerance = 1e-3;
  const out = toRetimedCrazyflieCSV(contour, limits, { tolerance, maxPieces: 1_000_000 });
  const pieces = readCrazyflie(out.csv);
  const table = sampleRetimed(contour, limits, { count: 20_000, by: "time" });

  it("adds its pieces' durations up to the retimed lap time", () => {
    expect(pieces).toHaveLength(out.pieceCount);
    expect(out.lapTime).toBe(retime(contour, limits).lapTime);
    const total = pieces.reduce((sum, p) => sum + p.duration, 0);
    expect(Math.abs(total - out.lapTime)).toBeLessThan(1e-12 * out.lapTime);
  });

  it("puts every row of the retimed table within the tolerance, its velocity close", () => {
    expect(out.fitError).toBeLessThanOrEqual(tolerance);
    const starts = [0];
    for (const p of pieces) starts.push(starts[starts.length - 1] + p.duration);
    let k = 0,
      position = 0,
      velocity = 0;
    for (let r = 0; r < table.count; r++) {
      const t = table.t[r];
      while (k < pieces.length - 1 && starts[k + 1] <= t) k++;
      const tau = t - starts[k];
      const p = pieces[k];
      position = Math.max(position, Math.hypot(evalPoly(p.x, tau) - table.x[r], evalPoly(p.y, tau) - table.y[r]));
      velocity = Math.max(
        velocity,
        Math.hypot(evalPoly(p.x, tau, 1) - table.vx[r], evalPoly(p.y, tau, 1) - table.vy[r]),
      );
      expect(evalPoly(p.z, tau)).toBe(1);
    }
    // Between the 64 points a piece where the error is measured it may grow a little, not twice.
    expect(position).toBeLessThan(2 * tolerance);
    expect(velocity).toBeLessThan(1e-3 * limits.vmax);
    expect(out.velocityError).toBeLessThan(1e-3 * limits.vmax);
  });

  it("joins its pieces: each ends where the next begins", () => {
    for (let k = 0; k + 1 < pieces.length; k++) {
      const a = pieces[k],
        b = pieces[k + 1];
      expect(Math.abs(evalPoly(a.x, a.duration) - evalPoly(b.x, 0))).toBeLessThan(1e-9 * 2000);
      expect(Math.abs(evalPoly(a.y, a.duration) - evalPoly(b.y, 0))).toBeLessThan(1e-9 * 2000);
    }
  });

  it("splits a lap longer than the firmware holds into files, and says so; refuses a bad tolerance", () => {
    const small = toRetimedCrazyflieCSV(contour, limits, { tolerance, maxPieces: 31 });
    expect(small.files.length).toBe(Math.ceil(small.pieceCount / 31));
    if (small.pieceCount > 31) expect(small.note).toContain("crazyswarm#87");
    expect(() => toRetimedCrazyflieCSV(contour, limits, { tolerance: 0 })).toThrow(
      "tolerance must be a finite number above 0 (robot units), got 0",
    );
    expect(() => toRetimedCrazyflieCSV(contour, { vmax: 0 })).toThrow("vmax (top speed) must be a number");
  });

  it("fits the tangent's heading too, with its error", () => {
    const tangent = toRetimedCrazyflieCSV(contour, limits, { tolerance, yaw: "tangent" });
    expect(tangent.yawError).toBeGreaterThan(0);
    expect(tangent.yawError).toBeLessThan(0.05);
    console.log("retimed crazyflie", {
      pieces: out.pieceCount,
      fitError: out.fitError,
      velocityError: out.velocityError,
      yawError: tangent.yawError,
    });
  });
});
