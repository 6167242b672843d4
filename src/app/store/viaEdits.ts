// The edit commands on via points: replace, insert, delete. A document without hand edits
// starts from the seed's draw, so the first edit turns the drawn points into edited ones.
// Values are checked as the format's `via` key checks them: finite, magnitude at most 1e6 (clamped,
// with a sentence); counts stay within 1 … LIMITS.maxViaPoints.

import { LIMITS, drawViaPoints, type ViaPoint } from "../../core/index.ts";
import { VIA_FIELDS, clampViaPoint, drawViaPoint } from "../../core/internal.ts";
import { makeDocument, type LoopDocument, type Outcome } from "./document.ts";
import { trackViaPoints } from "./trackEdits.ts";

/** The via points a document shows: its own, or its track's draw, or the seed's draw. */
export function viaPointsOf(doc: LoopDocument): readonly Readonly<ViaPoint>[] {
  return doc.viaPoints ?? trackViaPoints(doc) ?? drawViaPoints(doc.params, doc.seed);
}

function badIndex(doc: LoopDocument, index: number, count: number): Outcome | null {
  if (Number.isInteger(index) && index >= 0 && index < count) return null;
  return { document: doc, notes: [`via point ${index} does not exist (there are ${count})`] };
}

function samePoint(a: Readonly<ViaPoint>, b: Readonly<ViaPoint>): boolean {
  return VIA_FIELDS.every((f) => Object.is(a[f], b[f]));
}

export function setViaPoint(doc: LoopDocument, index: number, point: Readonly<ViaPoint>): Outcome {
  const via = viaPointsOf(doc);
  const bad = badIndex(doc, index, via.length);
  if (bad) return bad;
  const checked = clampViaPoint(point, `via point ${index}`);
  if (doc.viaPoints !== null && samePoint(via[index], checked.point)) return { document: doc, notes: checked.notes };
  const next = via.slice();
  next[index] = checked.point;
  return { document: makeDocument(doc.params, doc.seed, next, doc.retime, doc.track), notes: checked.notes };
}

export function insertViaPoint(doc: LoopDocument, index: number, point: Readonly<ViaPoint>): Outcome {
  const via = viaPointsOf(doc);
  if (via.length >= LIMITS.maxViaPoints) {
    return { document: doc, notes: [`a loop holds at most ${LIMITS.maxViaPoints} via points`] };
  }
  const bad = badIndex(doc, index, via.length + 1);
  if (bad) return bad;
  const checked = clampViaPoint(point, "the new via point");
  const next = via.slice();
  next.splice(index, 0, checked.point);
  return { document: makeDocument(doc.params, doc.seed, next, doc.retime, doc.track), notes: checked.notes };
}

export function deleteViaPoint(doc: LoopDocument, index: number): Outcome {
  const via = viaPointsOf(doc);
  if (via.length <= 1) return { document: doc, notes: ["a loop keeps at least one via point"] };
  const bad = badIndex(doc, index, via.length);
  if (bad) return bad;
  const next = via.slice();
  next.splice(index, 1);
  return { document: makeDocument(doc.params, doc.seed, next, doc.retime, doc.track), notes: [] };
}

/** A fresh via point from the document's ranges, as the seed draws them (whole numbers). */
export function randomViaPoint(doc: LoopDocument, random: () => number): ViaPoint {
  return drawViaPoint(doc.params, random);
}
