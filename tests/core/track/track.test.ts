// Tracks: the draw keeps the first valid attempt, every kept track passes each condition with
// SPEC's margin against independent checks (a fine scan of curvature, a brute-force search of
// double-normal chords), the chord bound refuses what it must, and bad input is refused first.

import { describe, expect, it } from "vitest";
import { buildContour, generateTrack, trackStats, type Contour, type ViaPoint } from "../../../src/core/index.ts";

/** The shortest double normal by brute force: every pair of 1 500 points by arc length, its two tangents within 0.02 rad of perpendicular. */
function bruteDoubleNormal(contour: Contour, minSeparation: number): number {
  const N = 1500;
  const L = contour.length;
  const pts = Array.from({ length: N }, (_, k) => {
    const t = contour.tAtLength((k * L) / N);
    const p = contour.pointAt(t);
    const v = contour.velocityAt(t);
    const len = Math.hypot(v.x, v.y);
    return [p.x, p.y, v.x / len, v.y / len];
  });
  let best = Infinity;
  for (let i = 0; i < N; i++) {
    for (let j = i + 1; j < N; j++) {
      if (Math.min(j - i, N - j + i) * (L / N) < minSeparation) continue;
      const dx = pts[i][0] - pts[j][0];
      const dy = pts[i][1] - pts[j][1];
      const d = Math.hypot(dx, dy);
      if (Math.abs(dx * pts[i][2] + dy * pts[i][3]) < 0.02 * d && Math.abs(dx * pts[j][2] + dy * pts[j][3]) < 0.02 * d)
        best = Math.min(best, d);
    }
  }
  return best;
}

describe("generateTrack", () => {
  it("keeps a track that passes every condition, the same for the same seed", () => {
    for (const [n, width, gap] of [
      [4, 20, 10],
      [8, 20, 10],
      [12, 10, 0],
      [6, 40, 30],
    ]) {
      const g = generateTrack({ viaPointCount: n }, `track-${n}`, { width, gap });
      const again = generateTrack({ viaPointCount: n }, `track-${n}`, { width, gap });
      expect(again.contour.viaPoints).toEqual(g.contour.viaPoints);
      expect(g.track.attempts).toBeGreaterThanOrEqual(1);
      const stats = trackStats(g.contour, { width, gap });
      expect(stats.fails).toBeNull();
      // Independent: the largest |κ| of a fine scan stays within what was certified.
      for (let k = 0; k < 4000; k++) {
        const kappa = g.contour.curvatureAt((k * g.contour.period) / 4000);
        expect(Math.abs(kappa ?? Infinity) * (width / 2)).toBeLessThan(1);
      }
      expect(bruteDoubleNormal(g.contour, width)).toBeGreaterThan(width + gap);
      const { start } = g.track;
      expect(Math.hypot(start.dx, start.dy)).toBeCloseTo(1, 12);
      expect(g.contour.pointAt(start.t)).toEqual({ x: start.x, y: start.y });
    }
  });

  it("finds a short double normal that a brute-force search finds, and fails the chord condition there", () => {
    const g = generateTrack({ viaPointCount: 6 }, "narrow", { width: 20 });
    const brute = bruteDoubleNormal(g.contour, 20);
    const stats = trackStats(g.contour, { width: 20, gap: brute - 10 });
    expect(stats.fails).toBe("chord");
    expect(stats.shortestChord).toBeLessThanOrEqual(brute * (1 + 1e-3));
    expect(stats.shortestChord).toBeGreaterThan(brute * 0.98);
    expect(trackStats(g.contour, { width: 20, gap: brute * 0.9 - 20 }).fails).toBeNull();
  });

  it("reports a crossing loop, a stall and a tight bend by name", () => {
    const eight: ViaPoint[] = [
      { x: 0, y: 0, vx: 100, vy: 100, ax: 0, ay: 0 },
      { x: 100, y: 0, vx: 0, vy: -100, ax: -50, ay: 0 },
      { x: 0, y: 0, vx: -100, vy: 100, ax: 0, ay: 0 },
      { x: -100, y: 0, vx: 0, vy: -100, ax: 50, ay: 0 },
    ];
    const s = trackStats(buildContour(eight, 2), { width: 0.001 });
    expect(s.fails).toBe("simple");
    expect(s.simple).toBe(-1);
    const still = buildContour(
      [
        { x: 0, y: 0, vx: 0, vy: 0, ax: 50, ay: 0 },
        { x: 100, y: 100, vx: 0, vy: 0, ax: 0, ay: 50 },
      ],
      2,
    );
    expect(trackStats(still, { width: 1 }).fails).toBe("speed");
    const g = generateTrack({ viaPointCount: 5 }, "bend", { width: 10 });
    const k = g.track.stats.maxCurvature;
    expect(trackStats(g.contour, { width: 2 / k }).fails).toBe("curvature");
    expect(trackStats(g.contour, { width: 10, kmax: k }).fails).toBe("kmax");
    expect(trackStats(g.contour, { width: 10, kmax: k * 1.01 }).fails).toBeNull();
  });

  it("refuses bad input before any attempt, with the value and its range", () => {
    expect(() => generateTrack({}, "s", { width: 0 })).toThrow(/track width must be 0 < width ≤ 100000, got 0/);
    expect(() => generateTrack({}, "s", { width: Number.NaN })).toThrow(/track width must be a number.*got NaN/);
    expect(() => generateTrack({}, "s", { width: 10, gap: -1 })).toThrow(/track gap must be 0 ≤ gap ≤ 100000, got -1/);
    expect(() => generateTrack({}, "s", { width: 10, kmax: 0 })).toThrow(
      /track kmax must be 0 < kmax ≤ 1000000, got 0/,
    );
    expect(() => generateTrack({ viaPointCount: 2 }, "s", { width: 10 })).toThrow(/viaPointCount from 3 to 100, got 2/);
    expect(() => generateTrack({ viaPointCount: 101 }, "s", { width: 10 })).toThrow(
      /viaPointCount from 3 to 100, got 101/,
    );
    expect(() => generateTrack({ maxY: 30 }, "s", { width: 20, gap: 10 })).toThrow(
      /width \+ gap must be less than the smaller side of the bounds, 30/,
    );
  });

  it("says why when no attempt of 1 000 is valid", () => {
    expect(() => generateTrack({ viaPointCount: 40 }, "hopeless", { width: 200, gap: 200 })).toThrow(
      /no valid track for seed "hopeless" in 1000 attempts: most often \(\d+ times\) .*; try a smaller width or gap, larger bounds or fewer via points/,
    );
  }, 120_000);
});
