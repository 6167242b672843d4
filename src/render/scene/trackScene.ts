// A track prepared for drawing: its two edges sampled evenly in arc length (core's trackEdges),
// the start/finish pose, and which stretches of the edges fail the format's conditions, for the
// painter's error colour. Local conditions are judged at each sample (|κ|·w/2 past 1 − 1e-6, a
// stall, |κ| past kmax); a crossing or a too-short chord (and a failure no sample shows) marks
// the whole of both edges. Used by the app, the widget and the gallery alike.

import {
  TRACK_MARGIN,
  trackEdges,
  trackStart,
  trackStats,
  type Contour,
  type Generated,
  type GeneratedTrack,
  type TrackEdges,
  type TrackOptions,
  type TrackStart,
  type TrackStats,
} from "../../core/index.ts";

export interface SceneTrack {
  readonly width: number;
  readonly gap: number;
  readonly kmax: number | null;
  readonly edges: TrackEdges;
  /** The start/finish pose (null on a loop of length 0). */
  readonly start: TrackStart | null;
  readonly stats: TrackStats;
  /** 1 at each edge sample where a local condition fails. */
  readonly failing: Uint8Array;
  /** The whole of both edges fails (a crossing, a short chord, or a failure between samples). */
  readonly whole: boolean;
  /** Draws taken (absent when the via points were set by hand: validity is reported, not enforced). */
  readonly attempts?: number;
}

/** The generated loop's own track when it is one (generateTrack's result), or undefined. */
function ownTrack(generated: Generated): GeneratedTrack["track"] | undefined {
  return (generated as Partial<GeneratedTrack>).track;
}

/**
 * `generated` as a track of `options`: its edges, start pose and failing stretches. A result of
 * generateTrack brings its stats, start and attempts; any other loop (hand-set via points) is
 * judged here with trackStats and given a start by the same rule (core's trackStart).
 * @param count - edge samples (default: core's trackEdges default, one per w/4 of length)
 */
export function prepareTrack(generated: Generated, options: TrackOptions, count?: number): SceneTrack {
  const own = ownTrack(generated);
  const contour = generated.contour;
  const stats = own?.stats ?? trackStats(contour, options);
  const start = own?.start ?? startOf(contour, stats);
  const width = options.width;
  const edges = trackEdges(contour, width, count, 0);
  const failing = new Uint8Array(edges.count);
  const kmax = options.kmax ?? null;
  const limit = 1 - TRACK_MARGIN;
  let any = false;
  for (let k = 0; k < edges.count; k++) {
    const c = Math.abs(edges.curvature[k]);
    const bad = !(c * width * 0.5 <= limit) || (kmax !== null && !(c <= kmax * limit));
    if (bad) {
      failing[k] = 1;
      any = true;
    }
  }
  // Any condition may fail, not just the first trackStats names: a crossing marks everything.
  // (A chord not measured, null, is judged by the conditions before it.)
  const crossing = !(stats.simple >= TRACK_MARGIN) || (stats.chord !== null && !(stats.chord >= TRACK_MARGIN));
  const whole = crossing || (stats.fails !== null && !any);
  const out: SceneTrack = {
    width,
    gap: options.gap ?? 0,
    kmax,
    edges,
    start,
    stats,
    failing,
    whole,
    ...(own !== undefined ? { attempts: own.attempts } : {}),
  };
  return Object.freeze(out);
}

function startOf(contour: Contour, stats: TrackStats): TrackStart | null {
  if (!(contour.length > 0)) return null;
  try {
    return trackStart(contour, Number.isFinite(stats.maxCurvature) ? stats.maxCurvature : 0);
  } catch {
    return null;
  }
}
