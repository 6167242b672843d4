// A snapshot of the shared document: what a share link, an exported JSON and the undo history
// hold. Frozen and replaced, never mutated, so a subscriber can compare by identity and the
// history can keep snapshots as they are.

import {
  DEFAULT_PARAMS,
  type ContourParams,
  type ParamName,
  type RetimeLimits,
  type ViaPoint,
} from "../../core/index.ts";
import type { TrackKeys } from "../../core/internal.ts";

export interface LoopDocument {
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  /** Via points set by hand (the format's `via`); null: the seed's draw. */
  readonly viaPoints: readonly Readonly<ViaPoint>[] | null;
  /** The Drive limits (docs/format.md's Retiming keys, checked, as given); null: no retiming. */
  readonly retime: Readonly<RetimeLimits> | null;
  /** The track's keys (the format's `track`, `gap`, `kmax`, checked); null: not a track. */
  readonly track: Readonly<TrackKeys> | null;
}

/**
 * A snapshot. With via points, n is their count (docs/format.md: an `n` that disagrees is ignored). A
 * frozen array is a snapshot's already and is kept as it is (so identity says "unchanged"), and
 * frozen points are kept too, so an edit of one point copies references, not points.
 */
export function makeDocument(
  params: Partial<ContourParams>,
  seed: string,
  viaPoints: LoopDocument["viaPoints"] = null,
  retime: LoopDocument["retime"] = null,
  track: LoopDocument["track"] = null,
): LoopDocument {
  const via =
    viaPoints === null || Object.isFrozen(viaPoints)
      ? viaPoints
      : Object.freeze(viaPoints.map((p) => (Object.isFrozen(p) ? p : Object.freeze({ ...p }))));
  const count = via === null ? {} : { viaPointCount: via.length };
  const limits = retime === null || Object.isFrozen(retime) ? retime : Object.freeze({ ...retime });
  return Object.freeze({
    params: Object.freeze({ ...DEFAULT_PARAMS, ...params, ...count }),
    seed,
    viaPoints: via,
    retime: limits,
    track: track === null || Object.isFrozen(track) ? track : Object.freeze({ ...track }),
  });
}

/** Whether two sets of limits are the same (null: none). */
export function sameLimits(a: LoopDocument["retime"], b: LoopDocument["retime"]): boolean {
  if (a === b) return true;
  if (a === null || b === null) return false;
  return a.vmax === b.vmax && a.alat === b.alat && a.along === b.along && a.adec === b.adec && a.grip === b.grip;
}

/** Whether two snapshots describe the same loop: the same contour inputs and the same Drive limits. */
export function sameDocument(a: LoopDocument, b: LoopDocument): boolean {
  if (a === b) return true;
  if (!sameLimits(a.retime, b.retime)) return false;
  return sameContour(a, b);
}

/** Whether two tracks' keys are the same (null: not a track). */
export function sameTrack(a: LoopDocument["track"], b: LoopDocument["track"]): boolean {
  if (a === b) return true;
  if (a === null || b === null) return false;
  return a.width === b.width && a.gap === b.gap && a.kmax === b.kmax;
}

/** Whether two snapshots describe the same contour inputs (their Drive limits aside; a track is one). */
export function sameContour(a: LoopDocument, b: LoopDocument): boolean {
  if (a === b) return true;
  if (!sameTrack(a.track, b.track)) return false;
  if (a.seed !== b.seed || a.viaPoints !== b.viaPoints) return false;
  for (const key of Object.keys(a.params) as ParamName[]) if (a.params[key] !== b.params[key]) return false;
  return true;
}

/** A command's result: the next document, and what the user is told about it. */
export interface Outcome {
  readonly document: LoopDocument;
  /** Sentences for the user: what was corrected or refused. */
  readonly notes: readonly string[];
}
