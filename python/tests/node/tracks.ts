// The JavaScript core's track answers beyond the golden file, for test_tracks.py: trackStats'
// full margins (no early stop) of drawn loops and of golden tracks at widths up to and past their
// limits, trackStart at several curvature levels, trackEdges, harder generateTrack draws (many attempts,
// early chord stops) and the sentences of draws that find no track.
import { writeFileSync } from "node:fs";
import { generate, generateTrack, trackEdges, trackStart, trackStats } from "../../../src/core/index.ts";
import { TRACK_CASES } from "../../../tests/golden/trackCases.ts";

const out = process.argv[2];
const stats: unknown[] = [];
const starts: unknown[] = [];
const edges: unknown[] = [];
// trackStats' own example: the seed's default draw (its first failing condition is the bend).
stats.push({ seed: "misty-heron-42", params: {}, options: { width: 20, gap: 10 }, stats: trackStats(generate({}, "misty-heron-42").contour, { width: 20, gap: 10 }) });
for (const seed of ["misty-heron-42", "alpha", "beta", "s1", "s2"]) {
  for (const n of [3, 5, 8]) {
    const contour = generate({ viaPointCount: n }, seed).contour;
    for (const options of [{ width: 20, gap: 10 }, { width: 1 }, { width: 0.01, kmax: 50 }]) {
      stats.push({ seed, params: { viaPointCount: n }, options, stats: trackStats(contour, options) });
    }
  }
}
for (const c of TRACK_CASES.slice(0, 31)) {
  const g = generateTrack(c.params, c.seed, c.options);
  const k = g.track.stats.maxCurvature;
  const limit = 2 / k;
  for (const f of [0.3, 0.999, 1.02]) {
    const options = { width: limit * f, gap: c.options.gap ?? 0, kmax: 1.01 * k };
    stats.push({ seed: c.seed, params: c.params, track: c.options, options, stats: trackStats(g.contour, options) });
  }
  // A wide gap: facing stretches within 2(w + g), so the chord bound is finite.
  for (const gap of [150, 400]) {
    const options = { width: 1, gap };
    stats.push({ seed: c.seed, params: c.params, track: c.options, options, stats: trackStats(g.contour, options) });
  }
  if (["alpha", "eta", "kappa", "delta"].includes(c.seed)) {
    for (const [width, count, startS] of [[c.options.width, undefined, g.track.start.s], [7, 500, 0], [0.3, 5, 1e-3]] as const) {
      const e = trackEdges(g.contour, width, count, startS);
      edges.push({ seed: c.seed, params: c.params, track: c.options, width, count: count ?? null, startS, edges: {
        count: e.count, s: Array.from(e.s), centre: Array.from(e.centre), left: Array.from(e.left), right: Array.from(e.right), curvature: Array.from(e.curvature) } });
    }
  }
  for (const f of [0, 0.1, 0.5, 1, 2]) starts.push({ seed: c.seed, params: c.params, track: c.options, k: k * f, start: trackStart(g.contour, k * f) });
}
const draws: unknown[] = [];
const hard = [
  { params: { viaPointCount: 30 }, options: { width: 20, gap: 10 } },
  { params: { viaPointCount: 40 }, options: { width: 12, gap: 4 } },
  { params: { viaPointCount: 12 }, options: { width: 90, gap: 30 } },
  { params: { viaPointCount: 6 }, options: { width: 150, gap: 100 } },
  { params: { viaPointCount: 8, stepSize: 0.5 }, options: { width: 20, kmax: 0.03 } },
  { params: { viaPointCount: 100 }, options: { width: 2 } },
];
// No track in 1 000 attempts: most often the cap, most often the bend.
const none = [
  { params: { viaPointCount: 20 }, options: { width: 1, kmax: 0.001 } },
  { params: { viaPointCount: 60 }, options: { width: 30, gap: 30 } },
];
for (const seed of ["h1", "h2", "h3"]) {
  for (const h of seed === "h1" ? [...hard, ...none] : hard) {
    try {
      const g = generateTrack(h.params, seed, h.options);
      draws.push({ seed, ...h, attempts: g.track.attempts, viaPoints: g.contour.viaPoints, start: g.track.start, stats: g.track.stats });
    } catch (e) {
      draws.push({ seed, ...h, error: (e as Error).message });
    }
  }
}
const replacer = (_: string, v: unknown) =>
  typeof v === "number" && !Number.isFinite(v) ? (Number.isNaN(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity") : v;
writeFileSync(out, JSON.stringify({ stats, starts, edges, draws }, replacer));
