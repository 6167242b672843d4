// The track's commands (the format's Tracks): turning it on or off, and one of its keys (width, gap,
// κ max) set as typed. Each value is checked by the core's link rules (trackQuery.ts), and a
// track that cannot be drawn (n outside 3 … 100, a width that cannot fit the bounds) is refused
// before anything changes, with the sentence; so is a parameter change that would make the
// track impossible. Nothing half-applied: the document stays as it was.

import { generateTrack, type ContourParams, type ViaPoint } from "../../core/index.ts";
import {
  correctTrackOption,
  trackFitProblem,
  trackKeys,
  type TrackKeys,
  type TrackOption,
} from "../../core/internal.ts";
import { makeDocument, type LoopDocument, type Outcome } from "./document.ts";

const LABEL: Record<TrackOption, string> = { width: "Track width", gap: "Track gap", kmax: "Track κ max" };

/** The track on (with these keys) or off (null). */
export function setTrack(doc: LoopDocument, keys: TrackKeys | null): Outcome {
  if (keys === null) {
    return {
      document: doc.track === null ? doc : makeDocument(doc.params, doc.seed, doc.viaPoints, doc.retime, null),
      notes: [],
    };
  }
  let track: TrackKeys;
  try {
    track = trackKeys(keys);
  } catch (error) {
    return { document: doc, notes: [`${(error as Error).message}; the track stays as it was`] };
  }
  const problem = trackFitProblem(doc.params, track, doc.viaPoints !== null);
  if (problem !== null) return { document: doc, notes: [`${problem}; the track stays as it was`] };
  return { document: makeDocument(doc.params, doc.seed, doc.viaPoints, doc.retime, track), notes: [] };
}

/**
 * One key of the track as typed (kmax null: no cap). Off, the value waits in the panel; on, it
 * is checked and the track is redrawn. `finished` false (mid-typing): a refusal is silent.
 */
export function setTrackOption(doc: LoopDocument, option: TrackOption, input: unknown, finished: boolean): Outcome {
  if (doc.track === null) return { document: doc, notes: [] };
  let value: number | undefined;
  if (!(option === "kmax" && input === null)) {
    const read = correctTrackOption(option, input);
    if (read.value === null) {
      const kept = option === "kmax" ? (doc.track.kmax ?? "no cap") : doc.track[option];
      return { document: doc, notes: finished ? [`${LABEL[option]}: ${read.problem}; keeping ${kept}`] : [] };
    }
    value = read.value;
  }
  if (doc.track[option] === value) return { document: doc, notes: [] };
  const next: { width: number; gap: number; kmax?: number } = { ...doc.track, [option]: value };
  if (value === undefined) delete next.kmax;
  const outcome = setTrack(doc, next);
  return finished ? outcome : { document: outcome.document, notes: [] };
}

/**
 * Why a parameter change is refused on a track (n or bounds it cannot be drawn in), as a sentence
 * for `label`, or null. With via points set by hand the track is only judged, never refused.
 */
export function trackRefusal(doc: LoopDocument, next: Readonly<ContourParams>, viaAfter: boolean): string | null {
  if (doc.track === null) return null;
  const problem = trackFitProblem(next, doc.track, viaAfter);
  return problem === null ? null : `${problem}; turn the track off first or change the track`;
}

/** The via points of each track drawn so far, by document (the draw ran in the worker). */
const drawn = new WeakMap<LoopDocument, readonly Readonly<ViaPoint>[]>();

/** The loop source's drawn track for `doc`: its via points are what a first edit starts from. */
export function rememberTrackDraw(doc: LoopDocument, viaPoints: readonly Readonly<ViaPoint>[]): void {
  if (doc.track !== null && doc.viaPoints === null) drawn.set(doc, viaPoints);
}

/**
 * The via points a track's draw gave `doc` (generateTrack's, not the seed's ordinary draw), or
 * null when `doc` is not a track's draw or has none.
 */
export function trackViaPoints(doc: LoopDocument): readonly Readonly<ViaPoint>[] | null {
  if (doc.track === null || doc.viaPoints !== null) return null;
  const known = drawn.get(doc);
  if (known !== undefined) return known;
  try {
    const via = generateTrack(doc.params, doc.seed, doc.track).contour.viaPoints;
    drawn.set(doc, via);
    return via;
  } catch {
    return null;
  }
}
