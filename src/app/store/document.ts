// A snapshot of the shared document: what a share link, an exported JSON and the undo history
// hold. Frozen and replaced, never mutated, so a subscriber can compare by identity and the
// history can keep snapshots as they are.

import { DEFAULT_PARAMS, type ContourParams, type ParamName, type ViaPoint } from "../../core/index.ts";

export interface LoopDocument {
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  /** Via points set by hand (the format's `via`); null: the seed's draw. */
  readonly viaPoints: readonly Readonly<ViaPoint>[] | null;
}

/**
 * A snapshot. With via points, n is their count (SPEC: an `n` that disagrees is ignored). A
 * frozen array is a snapshot's already and is kept as it is (so identity says "unchanged"), and
 * frozen points are kept too, so an edit of one point copies references, not points.
 */
export function makeDocument(
  params: Partial<ContourParams>,
  seed: string,
  viaPoints: LoopDocument["viaPoints"] = null,
): LoopDocument {
  const via =
    viaPoints === null || Object.isFrozen(viaPoints)
      ? viaPoints
      : Object.freeze(viaPoints.map((p) => (Object.isFrozen(p) ? p : Object.freeze({ ...p }))));
  const count = via === null ? {} : { viaPointCount: via.length };
  return Object.freeze({ params: Object.freeze({ ...DEFAULT_PARAMS, ...params, ...count }), seed, viaPoints: via });
}

/** Whether two snapshots describe the same contour inputs. */
export function sameDocument(a: LoopDocument, b: LoopDocument): boolean {
  if (a === b) return true;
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
