// What tracks-v1.json keeps of a track: the draw's outcome to the bit (attempts, via points, the
// start pose, the certified extremes) and the random points, so the points' stream is held too.
import type { GeneratedTrack } from "../../src/core/index.ts";

export function trackRecord(g: GeneratedTrack) {
  const { attempts, start, stats } = g.track;
  return {
    attempts,
    viaPoints: g.contour.viaPoints,
    randomPoints: g.randomPoints,
    start,
    maxCurvature: stats.maxCurvature,
    shortestChord: stats.shortestChord === Infinity ? "Infinity" : stats.shortestChord,
  };
}
