// A track's verdict in words, for the readout and the Track folder: the attempts a draw took and
// each margin (how far each docs/format.md condition is from failing; at least 1e-6 passes), or the
// condition that fails. Never NaN: an unmeasured margin (the chord, when the conditions before it
// fail) is left out.

import type { TrackCondition, TrackStats } from "../../core/index.ts";
import type { SceneTrack } from "../../render/index.ts";

const NAMES: Record<TrackCondition, string> = {
  speed: "speed",
  curvature: "curvature (a bend tighter than half the width)",
  kmax: "κ max",
  simple: "crossing",
  chord: "chord (facing stretches within w + g)",
};

const short = (v: number) => (Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3));

/** The margins that were measured, as "curvature 0.412, chord 0.870". */
export function marginWords(stats: TrackStats, kmax: number | null): string {
  const parts = [`curvature ${short(stats.curvature)}`];
  if (kmax !== null) parts.push(`κ max ${short(stats.kmax)}`);
  if (stats.chord !== null) parts.push(`chord ${short(stats.chord)}`);
  if (stats.simple < 0) parts.push(`${-stats.simple} crossing${stats.simple === -1 ? "" : "s"}`);
  return parts.join(", ");
}

/** The readout's part for a track: "track ✓ 2 attempts · margins curvature 0.412, chord 0.870". */
export function trackReadout(track: SceneTrack | null | undefined): string {
  if (track === null || track === undefined) return "";
  const { stats } = track;
  const how = track.attempts === undefined ? "edited" : `${track.attempts} attempt${track.attempts === 1 ? "" : "s"}`;
  const verdict = stats.fails === null ? "valid" : `fails: ${NAMES[stats.fails]}`;
  return `track ${verdict} · ${how} · margins ${marginWords(stats, track.kmax)}`;
}
