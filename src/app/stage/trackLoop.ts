// A document's loop as a track: whether it is drawn by the format's track rule (a track's keys and no
// via points: generateTrack, attempt after attempt, in the worker), and the scene's track (its
// edges, start/finish line and failing stretches: render's prepareTrack). A drawn track brings
// its own verdict; a track whose via points were set by hand is judged by trackStats on every
// change, a drag's steps included: validity is reported, never enforced (docs/format.md).

import type { Generated } from "../../core/index.ts";
import { prepareTrack, type SceneTrack } from "../../render/index.ts";
import type { LoopDocument } from "../store/index.ts";

/** Whether the document's loop is a track draw (generateTrack), which may take up to 1 000 attempts. */
export function isTrackDraw(doc: LoopDocument): boolean {
  return doc.track !== null && doc.viaPoints === null;
}

/** The scene's track for `doc`'s loop `generated`, or null when the document is not a track. */
export function sceneTrackOf(doc: LoopDocument, generated: Generated): SceneTrack | null {
  if (doc.track === null) return null;
  // A drawn track's own object belongs to the draw; hand-set via points are judged afresh.
  const own = doc.viaPoints === null ? generated : withoutTrack(generated);
  return prepareTrack(own, doc.track);
}

/** `generated` without a track object it no longer describes. */
export function withoutTrack(generated: Generated): Generated {
  if (!("track" in generated)) return generated;
  const rest: Partial<Generated & { track: unknown }> = { ...generated };
  delete rest.track;
  return Object.freeze(rest) as Generated;
}
