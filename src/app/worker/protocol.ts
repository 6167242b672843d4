// What the page and the generator worker say to each other: a numbered request for one loop,
// and a reply with the same number carrying the result as transferable data, with the loop's
// polylines flattened for drawing (or the error's message). The page keeps the numbers; the
// worker only echoes them.

import type { ContourParams, GeneratedData, TrackInfo, Trajectory, ViaPoint } from "../../core/index.ts";
import type { TrackKeys } from "../../core/internal.ts";

export interface GenerateRequest {
  readonly id: number;
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  readonly viaPoints: readonly Readonly<ViaPoint>[] | null;
  /** A track's keys: without via points, the loop is generateTrack's (the format's track draw). */
  readonly track?: TrackKeys | null;
}

/** A polyline of the loop flattened in the worker (render/scene.ts's scenePolyline). */
export interface PolylineData {
  readonly tolerance: number;
  readonly count: number;
  readonly xy: Float64Array;
  readonly t: Float64Array;
  readonly segmentStart: Int32Array;
}

export type GenerateReply =
  | {
      readonly id: number;
      readonly ok: true;
      readonly data: GeneratedData;
      /** The scene's polylines, flattened here too (a large loop's slowest step after generating). */
      readonly polylines: readonly PolylineData[];
      /** The analysis plots' table (render/analysisSeries.ts), sampled here too. */
      readonly analysis: Trajectory | null;
      /** generateTrack's `track` object (attempts, start, margins), when the loop is a drawn track. */
      readonly track?: TrackInfo | null;
    }
  | { readonly id: number; readonly ok: false; readonly message: string }
  /** A track's draw under way: the attempt it has reached (at most every PROGRESS_MS). */
  | { readonly id: number; readonly progress: number };

/** How often a track's draw reports its attempt. */
export const PROGRESS_MS = 100;
