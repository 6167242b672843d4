// A `track` attribute's loop, loaded with the first track (../lazy.ts): the format's draw for tracks
// (core's generateTrack: the first valid of at most 1 000 attempts) or, with `via`, those via
// points judged as a track (validity reported, not enforced), prepared for drawing by render's
// prepareTrack (the edges and the start/finish line the painter draws over the centre line).
// Never throws: no valid track is the core's sentence, and nothing to draw.

import { generate, generateTrack, type ContourParams, type Generated, type ViaPoint } from "../../core/index.ts";
import type { TrackKeys } from "../../core/internal.ts";
import { prepareTrack, type SceneTrack } from "../../render/scene/trackScene.ts";
import { TRACK_STEPS } from "../../render/frame/trackPaint.ts";

/** The painter's track step (its edges and start line), which the stage adds with the first track. */
export const PAINT_STEPS = { track: TRACK_STEPS } as const;

/** The track to show and what to say about it; `generated` null: no track, `problem` says why. */
export type TrackLoop =
  | { readonly generated: Generated; readonly track: SceneTrack; readonly problem: string | null }
  | { readonly generated: null; readonly track: null; readonly problem: string };

/** What a track needs of the widget's configuration (attributes.ts's WidgetConfig has it). */
export interface TrackConfig {
  readonly params: ContourParams;
  readonly seed: string;
  readonly viaPoints: readonly ViaPoint[] | null;
  readonly track: TrackKeys;
}

/** The loop of a track configuration, or the sentence why there is none. */
export function trackLoop(config: TrackConfig): TrackLoop {
  const { params, seed, viaPoints, track: keys } = config;
  try {
    const generated = viaPoints === null ? generateTrack(params, seed, keys) : generate(params, seed, viaPoints);
    const track = prepareTrack(generated, keys);
    const fails = track.stats.fails;
    const problem =
      viaPoints !== null && fails !== null
        ? `the via points are not a valid track of width ${keys.width} (${fails} fails); drawn as they are, the edges in the error colour`
        : null;
    return { generated, track, problem };
  } catch (error) {
    return { generated: null, track: null, problem: error instanceof Error ? error.message : String(error) };
  }
}
