// retime() on loops that stall (speed 0 in the loop's own time, a cusp where the tangent may
// reverse): every via point at rest (velThresh 0), a single via point at rest, accThresh 0.
// SPEC's Retiming: v = 0 at a stall, the lap time ∮ ds / v(s) finite. Checked against an
// independent integration on a fine grid in the loop's own time (the public velocityAt and
// accelerationAt, not the retiming's polynomials), agreeing within its own grid error, measured
// by refining the grid fourfold. Near a stall the grid's cells shrink as the speed does (s grows
// as the square of the time there), so the integrable singularity of 1/v is resolved.

import { describe, expect, it } from "vitest";
import { buildContour, generate, retime, type Contour, type SpeedProfile } from "../../../src/core/index.ts";

interface Limits {
  vmax: number;
  alat: number;
  along?: number;
  adec?: number;
}

/**
 * The box profile's lap time on perSegment cells a segment, evenly spaced in the loop's time:
 * s by Simpson's rule on |P'|, u = v² capped by vmax² and alat/|κ| (0 where |P'| = 0), the
 * cones by a forward and a backward pass twice round, each cell's time 2Δs/(v0 + v1).
 */
function gridLapTime(c: Contour, lim: Limits, perSegment: number): number {
  const m = c.viaPointCount * perSegment;
  const dt = c.period / m;
  const along = lim.along ?? Infinity;
  const adec = lim.adec ?? along;
  const u = new Float64Array(m + 1);
  const s = new Float64Array(m + 1);
  const speed = (t: number) => {
    const v = c.velocityAt(t);
    return Math.sqrt(v.x * v.x + v.y * v.y);
  };
  for (let j = 0; j <= m; j++) {
    const t = j * dt;
    if (j > 0) s[j] = s[j - 1] + (dt / 6) * (speed(t - dt) + 4 * speed(t - dt / 2) + speed(t));
    const v = c.velocityAt(t);
    const a = c.accelerationAt(t);
    const sp = Math.sqrt(v.x * v.x + v.y * v.y);
    const cross = Math.abs(v.x * a.y - v.y * a.x);
    const lateral = sp === 0 ? 0 : cross === 0 ? Infinity : (lim.alat * sp * sp * sp) / cross;
    u[j] = Math.min(lim.vmax * lim.vmax, lateral);
  }
  u[0] = u[m] = Math.min(u[0], u[m]);
  for (let pass = 0; pass < 2 && along < Infinity; pass++) {
    for (let j = 1; j <= m; j++) u[j] = Math.min(u[j], u[j - 1] + 2 * along * (s[j] - s[j - 1]));
    u[0] = u[m];
  }
  for (let pass = 0; pass < 2 && adec < Infinity; pass++) {
    for (let j = m - 1; j >= 0; j--) u[j] = Math.min(u[j], u[j + 1] + 2 * adec * (s[j + 1] - s[j]));
    u[m] = u[0];
  }
  let T = 0;
  for (let j = 0; j < m; j++) T += (2 * (s[j + 1] - s[j])) / (Math.sqrt(u[j]) + Math.sqrt(u[j + 1]));
  return T;
}

/** The lap time agrees with the grid's within the grid's own error, and v is 0 at the stalls. */
function checkProfile(c: Contour, lim: Limits, stalls: number[], perSegment = 1500): SpeedProfile {
  const p = retime(c, lim);
  expect(Number.isFinite(p.lapTime) && p.lapTime > 0).toBe(true);
  const coarse = gridLapTime(c, lim, perSegment);
  const fine = gridLapTime(c, lim, 4 * perSegment);
  expect(Math.abs(p.lapTime - fine)).toBeLessThanOrEqual(1.5 * Math.abs(fine - coarse) + 1e-12 * fine);
  expect(Math.abs(p.lapTime - fine) / fine).toBeLessThan(1e-5);
  for (const i of stalls) {
    const s = c.lengthAt(i * c.stepSize);
    expect(p.speedAt(s)).toBe(0);
    expect(p.ceilingAt(s)).toBe(0);
  }
  // Phases: in order, each of positive length, covering [0, L] end to end (to rounding),
  // neighbours differing.
  expect(p.phases.length).toBeGreaterThan(0);
  expect(p.phases[0].from).toBe(0);
  expect(p.phases[p.phases.length - 1].to).toBe(p.length);
  for (let k = 0; k < p.phases.length; k++) {
    const q = p.phases[k];
    expect(["topSpeed", "lateral", "throttle", "braking"]).toContain(q.kind);
    expect(q.to).toBeGreaterThan(q.from);
    if (k > 0) {
      expect(Math.abs(q.from - p.phases[k - 1].to)).toBeLessThanOrEqual(1e-12 * p.length);
      expect(q.kind).not.toBe(p.phases[k - 1].kind);
    }
  }
  // Time runs with length and the profile is finite everywhere.
  let previous = -1;
  for (let k = 0; k < 500; k++) {
    const s = (k * p.length) / 500;
    const t = p.timeAt(s);
    expect(t).toBeGreaterThan(previous);
    previous = t;
    expect(Number.isFinite(p.speedAt(s))).toBe(true);
  }
  return p;
}

const allStalls = (c: Contour) => Array.from({ length: c.viaPointCount }, (_, i) => i);

describe("retime at stalls", () => {
  it("every via point at rest (velThresh 0), only vmax and alat: returns a finite lap", () => {
    const c = generate({ velThresh: 0 }, "slow").contour;
    checkProfile(c, { vmax: 300, alat: 9.81 }, allStalls(c));
  });

  it.each([
    ["slow", 3],
    ["a", 12],
    ["misty-heron-42", 25],
    ["b", 50],
  ] as const)("velThresh 0, seed %s, n = %i, with and without along/adec", (seed, n) => {
    const c = generate({ velThresh: 0, viaPointCount: n }, seed).contour;
    const perSegment = n >= 25 ? 1000 : 1500;
    checkProfile(c, { vmax: 300, alat: 9.81 }, allStalls(c), perSegment);
    checkProfile(c, { vmax: 30, alat: 9.81, along: 3, adec: 5 }, allStalls(c), perSegment);
  });

  it("accThresh 0, and velThresh and accThresh both 0", () => {
    for (const params of [{ accThresh: 0 }, { velThresh: 0, accThresh: 0 }]) {
      const c = generate(params, "slow").contour;
      const stalls = allStalls(c).filter((i) => c.curvatureAt(i * c.stepSize) === null);
      checkProfile(c, { vmax: 300, alat: 9.81 }, stalls);
      checkProfile(c, { vmax: 30, alat: 9.81, along: 3 }, stalls);
    }
  });

  it("a single via point at rest", () => {
    const r = 100;
    const w = (2 * Math.PI) / 40;
    const at = (a: number, still: boolean) => ({
      x: r * Math.cos(a),
      y: r * Math.sin(a),
      vx: still ? 0 : -r * w * Math.sin(a),
      vy: still ? 0 : r * w * Math.cos(a),
      ax: -r * w * w * Math.cos(a),
      ay: -r * w * w * Math.sin(a),
    });
    const c = buildContour(
      [0, 1, 2, 3].map((i) => at((i * Math.PI) / 2, i === 1)),
      10,
    );
    expect(c.curvatureAt(c.stepSize)).toBeNull();
    checkProfile(c, { vmax: 300, alat: 9.81 }, [1]);
    checkProfile(c, { vmax: 30, alat: 9.81, along: 3, adec: 5 }, [1]);
  });
});

describe("the friction ellipse beside a stall", () => {
  it("is refused with a sentence naming the stall's time and what to do, not a wrong lap", () => {
    const stalled = generate({ velThresh: 0 }, "slow").contour;
    expect(() => retime(stalled, { vmax: 300, alat: 9.81, along: 3, grip: "ellipse" })).toThrow(
      /^grip=ellipse cannot retime a loop that stops \(its speed is 0 at t = 0\): use grip=box, or give the via points a velocity$/,
    );
    // A loop that never stops keeps the ellipse.
    const moving = generate({}, "misty-heron-42").contour;
    expect(retime(moving, { vmax: 30, alat: 9.81, along: 3, grip: "ellipse" }).lapTime).toBeGreaterThan(0);
  });
});
