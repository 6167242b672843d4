// The tracks of tests/golden/tracks-v1.json as the JavaScript core draws them, for shapely's
// independent check of their bands (test_track_bands.py): the centre line sampled densely and
// evenly in arc length, its width and gap, and what trackStats certified; plus each track again
// at a width just past its certified shortest chord or bend, where trackStats says it fails.
import { writeFileSync } from "node:fs";
import { generateTrack, trackEdges, trackStats } from "../../../src/core/index.ts";
import { TRACK_CASES } from "../../../tests/golden/trackCases.ts";

const out = process.argv[2];
const records = TRACK_CASES.map((c) => {
  const g = generateTrack(c.params, c.seed, c.options);
  const { width } = c.options;
  const gap = c.options.gap ?? 0;
  const edges = trackEdges(g.contour, width, 4000);
  const stats = g.track.stats;
  // Too wide: a width at which facing stretches or the tightest bend no longer fit.
  const bendLimit = 2 / stats.maxCurvature;
  const chordLimit = stats.shortestChord === null || stats.shortestChord === Infinity ? Infinity : stats.shortestChord;
  const tooWide = Math.min(bendLimit, chordLimit) * 1.02;
  return {
    seed: c.seed,
    width,
    gap,
    length: g.contour.length,
    centre: Array.from(edges.centre),
    tooWide,
    tooWideFails: trackStats(g.contour, { width: tooWide }).fails,
  };
});
writeFileSync(out, JSON.stringify(records));
