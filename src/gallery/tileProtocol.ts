// Messages between the gallery page and its tile worker.

import type { ContourParams } from "../core/index.ts";
import type { TrackKeys } from "../core/internal.ts";
import type { Viewport } from "../render/index.ts";
import type { TileLine } from "./loopLine.ts";

export interface TileRequest {
  id: number;
  params: ContourParams;
  seed: string;
  viewport: Viewport;
  /** A track's keys, or null for the seed's loop. */
  track: TrackKeys | null;
}

/** `noTrack`: the seed has no valid track (`message` is the core's sentence). */
export type TileReply =
  { id: number; ok: true; line: TileLine } | { id: number; ok: false; message: string; noTrack: boolean };

/** What a worker posts first, once its module has loaded: from then on it takes first-page tiles. */
export interface TileWorkerReady {
  ready: true;
}
