// The files robots load, each read back by an independent reader and checked against the
// core's own numbers: the Crazyflie CSV split by a CSV reader's rules and its polynomials
// evaluated by their own Horner (crazyswarm's uav_trajectory.py), matching the trajectory
// table; the ROS YAML parsed by the `yaml` package; TUMFTM's race trajectory split as
// np.loadtxt(delimiter=";", comments="#") reads it, matching the retimed table.

import { parse } from "yaml";
import { describe, expect, it } from "vitest";
import { buildContour, generate, sampleRetimed, sampleTrajectory, type Contour } from "../../src/core/index.ts";
import {
  CRAZYFLIE_HEADER,
  toCrazyflieCSV,
  toRosMultiDOFYAML,
  toRosPathYAML,
  toTumRaceline,
} from "../../src/formats/index.ts";
import { horner, interpolate, NODES } from "../../src/formats/crazyflie.ts";

/** RFC 4180 fields of one line (no quotes are written, so none to undo). */
const fields = (line: string) => line.split(",");

/** crazyswarm's reader: skip the header, 33 numbers a row (duration, x^0…x^7, y…, z…, yaw…). */
function readCrazyflie(csv: string) {
  const lines = csv.trimEnd().split(/\r?\n/);
  return lines.slice(1).map((line) => {
    const row = fields(line).map(Number);
    expect(row).toHaveLength(33);
    return { duration: row[0], x: row.slice(1, 9), y: row.slice(9, 17), z: row.slice(17, 25), yaw: row.slice(25, 33) };
  });
}

/** Polynomial value and derivatives by Horner's rule, lowest power first (uav_trajectory.py's Polynomial). */
function evalPoly(p: number[], t: number, derivative = 0): number {
  let c = p;
  for (let d = 0; d < derivative; d++) c = c.slice(1).map((v, k) => (k + 1) * v);
  let x = 0;
  for (let i = c.length - 1; i >= 0; i--) x = x * t + c[i];
  return x;
}

const { contour } = generate({}, "misty-heron-42");

/** A convex loop: four via points round a circle, its heading turning smoothly. */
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
const limits = { vmax: 30, alat: 9.81, along: 3, adec: 4 };

describe("Crazyflie piecewise polynomial CSV", () => {
  it("evaluates back to the trajectory table's x, y, v and a within 1e-9 relative", () => {
    const D = 37;
    const scale = 0.01;
    const origin = { x: 400, y: 300 };
    const out = toCrazyflieCSV(contour, { duration: D, scale, origin, height: 1.5 });
    expect(out.csv.split("\n")[0]).toBe(CRAZYFLIE_HEADER);
    expect(CRAZYFLIE_HEADER.split(",")).toHaveLength(33);
    const pieces = readCrazyflie(out.csv);
    expect(pieces).toHaveLength(5);
    expect(out.files).toEqual([out.csv]);
    expect(out.note).toBeNull();
    expect(pieces.reduce((sum, p) => sum + p.duration, 0)).toBeCloseTo(D, 12);
    const table = sampleTrajectory(contour, { count: 2000, by: "time", duration: D });
    const columns = { x: table.x, y: table.y, vx: table.vx, vy: table.vy, ax: table.ax, ay: table.ay };
    const big = Object.fromEntries(
      Object.entries(columns).map(([k, c]) => [k, c.reduce((m, v) => Math.max(m, Math.abs(v)), 0) * scale]),
    );
    let worst = 0;
    for (let k = 0; k < table.count; k++) {
      const t = table.t[k];
      let i = 0;
      let start = 0;
      while (i < pieces.length - 1 && t >= start + pieces[i].duration) start += pieces[i++].duration;
      const p = pieces[i];
      const tau = t - start;
      const got = {
        x: evalPoly(p.x, tau) / scale + origin.x,
        y: evalPoly(p.y, tau) / scale + origin.y,
        vx: evalPoly(p.x, tau, 1),
        vy: evalPoly(p.y, tau, 1),
        ax: evalPoly(p.x, tau, 2),
        ay: evalPoly(p.y, tau, 2),
      };
      for (const key of ["vx", "vy", "ax", "ay"] as const) {
        worst = Math.max(worst, Math.abs(got[key] - columns[key][k] * scale) / big[key]);
      }
      worst = Math.max(
        worst,
        Math.abs(got.x - table.x[k]) / (big.x / scale),
        Math.abs(got.y - table.y[k]) / (big.y / scale),
      );
      expect(evalPoly(p.z, tau)).toBe(1.5);
      expect(evalPoly(p.yaw, tau)).toBe(0);
      expect(p.x[6]).toBe(0);
      expect(p.x[7]).toBe(0);
    }
    expect(worst).toBeLessThan(1e-9);
  });

  it("fits yaw along the tangent within the error it reports, continuous from piece to piece", () => {
    const out = toCrazyflieCSV(roundLoop(), { duration: 50, yaw: "tangent" });
    const pieces = readCrazyflie(out.csv);
    expect(out.yawError).toBeGreaterThan(0);
    expect(out.yawError).toBeLessThan(1e-3);
    // The lap ends a whole turn from where it starts: yaw is unwrapped, not folded into (−π, π].
    const lastPiece = pieces[pieces.length - 1];
    expect(evalPoly(lastPiece.yaw, lastPiece.duration) - evalPoly(pieces[0].yaw, 0)).toBeCloseTo(2 * Math.PI, 9);
    let worst = 0;
    for (const p of pieces) {
      for (let j = 0; j <= 100; j++) {
        const tau = (j / 100) * p.duration;
        const psi = Math.atan2(evalPoly(p.y, tau, 1), evalPoly(p.x, tau, 1));
        const fit = evalPoly(p.yaw, tau);
        const diff = Math.abs(Math.atan2(Math.sin(fit - psi), Math.cos(fit - psi)));
        worst = Math.max(worst, diff);
      }
    }
    expect(worst).toBeLessThanOrEqual(out.yawError * (1 + 1e-6) + 1e-12);
    for (let i = 0; i + 1 < pieces.length; i++) {
      const end = evalPoly(pieces[i].yaw, pieces[i].duration);
      expect(Math.abs(end - evalPoly(pieces[i + 1].yaw, 0))).toBeLessThan(1e-9);
    }
    // A loop with sharp turns (its heading swings by nearly π in a blink) says how far off it is.
    expect(toCrazyflieCSV(contour, { duration: 50, yaw: "tangent" }).yawError).toBeGreaterThan(0.1);
  });

  it("says when a lap has more pieces than the firmware holds, and splits it into files of at most 31", () => {
    const big = generate({ viaPointCount: 70 }, "s").contour;
    const out = toCrazyflieCSV(big, { duration: 140 });
    expect(out.pieceCount).toBe(70);
    expect(out.note).toContain("this lap has 70 pieces and a Crazyflie's trajectory memory holds about 31");
    expect(out.files).toHaveLength(3);
    const parts = out.files.map(readCrazyflie);
    expect(parts.map((p) => p.length)).toEqual([31, 31, 8]);
    expect(parts.flat()).toEqual(readCrazyflie(out.csv));
  });

  it("refuses bad options with a sentence", () => {
    expect(() => toCrazyflieCSV(contour, { duration: 0 })).toThrow(
      "duration must be a finite number of seconds above 0, got 0",
    );
    expect(() => toCrazyflieCSV(contour, { scale: -1 })).toThrow("scale must be a finite number above 0");
    expect(() => toCrazyflieCSV(contour, { yaw: "north" as "zero" })).toThrow(
      'yaw must be "zero" or "tangent", got "north"',
    );
  });
});

describe("ROS 2 YAML", () => {
  it("writes a nav_msgs/Path that YAML reads back to the retimed table's numbers", () => {
    const text = toRosPathYAML(contour, { count: 500, limits, frameId: "odom" });
    const doc = parse(text);
    const table = sampleRetimed(contour, limits, { count: 500, by: "time" });
    expect(doc.header.frame_id).toBe("odom");
    expect(doc.poses).toHaveLength(500);
    let worstYaw = 0;
    for (let k = 0; k < 500; k++) {
      const p = doc.poses[k];
      expect(p.header.frame_id).toBe("odom");
      expect(p.pose.position.x).toBe(table.x[k]);
      expect(p.pose.position.y).toBe(table.y[k]);
      expect(p.pose.position.z).toBe(0);
      const t = p.header.stamp.sec + p.header.stamp.nanosec * 1e-9;
      expect(Math.abs(t - table.t[k])).toBeLessThanOrEqual(5e-10 + 1e-15 * table.t[k]);
      expect(Number.isInteger(p.header.stamp.nanosec) && p.header.stamp.nanosec < 1e9).toBe(true);
      const o = p.pose.orientation;
      expect(o.x).toBe(0);
      expect(Math.abs(o.z * o.z + o.w * o.w - 1)).toBeLessThan(1e-15);
      const yaw = 2 * Math.atan2(o.z, o.w);
      const psi = Math.atan2(table.vy[k], table.vx[k]);
      worstYaw = Math.max(worstYaw, Math.abs(Math.atan2(Math.sin(yaw - psi), Math.cos(yaw - psi))));
    }
    expect(worstYaw).toBeLessThan(1e-12);
  });

  it("writes floats that YAML 1.1 readers take as floats too (a '.' and a signed exponent)", () => {
    const tiny = toRosPathYAML(contour, { count: 3, scale: 1e-9 });
    const numbers = tiny.match(/(?<=: )-?[0-9][^,}\n]*/g)!;
    for (const n of numbers) {
      if (/^\d+$/.test(n)) continue; // sec and nanosec are integers
      expect(n).toMatch(/^-?[0-9]+\.[0-9]*(e[-+][0-9]+)?$/);
    }
  });

  it("writes a MultiDOFJointTrajectory with velocities and accelerations, own timing in a duration", () => {
    const D = 42;
    const m = 3000;
    const text = toRosMultiDOFYAML(contour, { count: m, duration: D, height: 2, jointName: "drone" });
    const doc = parse(text);
    const table = sampleTrajectory(contour, { count: m, by: "time", duration: D });
    expect(doc.joint_names).toEqual(["drone"]);
    expect(doc.points).toHaveLength(m);
    for (let k = 0; k < m; k++) {
      const p = doc.points[k];
      expect(p.transforms[0].translation).toEqual({ x: table.x[k], y: table.y[k], z: 2 });
      expect(p.velocities[0].linear).toEqual({ x: table.vx[k], y: table.vy[k], z: 0 });
      expect(p.accelerations[0].linear).toEqual({ x: table.ax[k], y: table.ay[k], z: 0 });
      // dψ/dt = κ·v, independently: (vx·ay − vy·ax)/v².
      const v2 = table.vx[k] ** 2 + table.vy[k] ** 2;
      const rate = (table.vx[k] * table.ay[k] - table.vy[k] * table.ax[k]) / v2;
      expect(Math.abs(p.velocities[0].angular.z - rate)).toBeLessThan(1e-12 * (1 + Math.abs(rate)));
      const t = p.time_from_start.sec + p.time_from_start.nanosec * 1e-9;
      expect(Math.abs(t - table.t[k])).toBeLessThan(1e-9);
    }
    // The yaw acceleration is the yaw rate's slope in time (central differences).
    let agree = 0;
    let largest = 0;
    for (let k = 0; k < m; k++) largest = Math.max(largest, Math.abs(doc.points[k].accelerations[0].angular.z));
    for (let k = 1; k + 1 < m; k++) {
      const slope =
        (doc.points[k + 1].velocities[0].angular.z - doc.points[k - 1].velocities[0].angular.z) /
        (table.t[k + 1] - table.t[k - 1]);
      const got = doc.points[k].accelerations[0].angular.z;
      if (Math.abs(slope - got) < 1e-3 * largest) agree++;
    }
    expect(agree / m).toBeGreaterThan(0.99);
  });

  it("refuses a duration with limits, naming both", () => {
    expect(() => toRosPathYAML(contour, { count: 10, limits, duration: 5 })).toThrow(
      "duration (5) applies to the loop's own timing; a retimed lap takes the time its limits give",
    );
  });
});

describe("TUMFTM race trajectory", () => {
  it("is closed, evenly spaced in s, heading zero north, and matches the retimed table", () => {
    const m = 400;
    const text = toTumRaceline(contour, limits, { count: m });
    // np.loadtxt(delimiter=";", comments="#"): comment lines skipped, fields trimmed.
    const lines = text.trimEnd().split("\n");
    expect(lines[2]).toBe("# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2");
    const rows = lines.filter((l) => !l.startsWith("#")).map((l) => l.split(";").map((f) => Number(f.trim())));
    expect(rows).toHaveLength(m + 1);
    const table = sampleRetimed(contour, limits, { count: m, by: "length" });
    const L = contour.length;
    expect(rows[m][0]).toBe(L);
    expect(rows[m].slice(1)).toEqual(rows[0].slice(1));
    for (let k = 0; k < m; k++) {
      const [s, x, y, psi, kappa, vx, ax] = rows[k];
      expect(s).toBe(table.s[k]);
      expect(x).toBe(table.x[k]);
      expect(y).toBe(table.y[k]);
      expect(vx).toBe(table.speed[k]);
      expect(kappa).toBe(table.curvature[k]);
      expect(psi).toBeGreaterThanOrEqual(-Math.PI);
      expect(psi).toBeLessThan(Math.PI);
      // Zero is north: the direction (−sin ψ, cos ψ) is the tangent.
      expect(Math.abs(-Math.sin(psi) - table.vx[k] / table.speed[k])).toBeLessThan(1e-12);
      expect(Math.abs(Math.cos(psi) - table.vy[k] / table.speed[k])).toBeLessThan(1e-12);
      // ax constant to the next row (TUM's calc_ax_profile): v² grows by 2·ax·Δs.
      const next = rows[k + 1];
      expect(Math.abs(next[5] ** 2 - (vx ** 2 + 2 * ax * (next[0] - s)))).toBeLessThan(1e-9 * limits.vmax ** 2);
    }
  });
});

describe("the Crazyflie fit's constants", () => {
  it("are the Chebyshev–Lobatto points 0.5·(1 − cos(jπ/7)), written out so that no engine's cos changes a file", () => {
    expect(NODES).toHaveLength(8);
    NODES.forEach((x, j) =>
      expect(Math.abs(x - 0.5 * (1 - Math.cos((j * Math.PI) / 7)))).toBeLessThanOrEqual(2 ** -53),
    );
    // The interpolant reproduces a polynomial of degree 7 from its values at the nodes.
    const c = [1, -2, 0.5, 3, -1, 0.25, 2, -0.75];
    const back = interpolate(NODES.map((x) => horner(c, x)));
    back.forEach((v, k) => expect(Math.abs(v - c[k])).toBeLessThan(1e-9));
  });
});
