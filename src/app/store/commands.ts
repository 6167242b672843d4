// Commands on the shared document (snapshot.ts). Commands are plain data; `applyCommand` is the
// one place that turns one into the next snapshot, validating on the way, so every caller
// (panel, keys, links, files, the edit mode) gets the same rules and the same sentences.

import {
  ORDERED_PAIRS,
  PARAM_SPEC,
  correctParam,
  seedProblem,
  type ContourParams,
  type ParamName,
  type RetimeLimits,
  type ViaPoint,
} from "../../core/index.ts";
import { checkRetimeLimits, givenLimits, truncateSeed } from "../../core/internal.ts";
import { makeDocument, type LoopDocument, type Outcome } from "./document.ts";
import { deleteViaPoint, insertViaPoint, setViaPoint } from "./viaEdits.ts";
import { setTrack, setTrackOption, trackRefusal } from "./trackEdits.ts";
import type { TrackKeys, TrackOption } from "../../core/internal.ts";

export type Command =
  /** `value` as typed: the reducer corrects it. Mid-typing (not finished) a crossed pair is not applied. */
  | { readonly type: "setParam"; readonly name: ParamName; readonly value: unknown }
  | { readonly type: "setSeed"; readonly seed: string }
  /** Via point `index` (of the document's via points, or the seed's draw) becomes `point`. */
  | { readonly type: "setViaPoint"; readonly index: number; readonly point: Readonly<ViaPoint> }
  /** A new via point at `index` (0 … n): the ones from there on move up by one. */
  | { readonly type: "insertViaPoint"; readonly index: number; readonly point: Readonly<ViaPoint> }
  | { readonly type: "deleteViaPoint"; readonly index: number }
  /** Drops the hand edits: the seed's draw again. */
  | { readonly type: "resetToSeed" }
  /** The Drive limits (null: the loop keeps its own timing): checked whole, refused whole with the sentence. */
  | { readonly type: "setRetime"; readonly limits: RetimeLimits | null }
  /** The track on (its keys) or off (null): refused whole, with the sentence, when it cannot be. */
  | { readonly type: "setTrack"; readonly track: TrackKeys | null }
  /** One track key as typed (kmax null: no cap); a value that cannot be is refused with the sentence. */
  | { readonly type: "setTrackOption"; readonly option: TrackOption; readonly value: unknown }
  /** A whole document at once (a link opened, a file loaded): trusted to be valid already. */
  | { readonly type: "replace"; readonly document: LoopDocument };

/**
 * The next snapshot, or the same object when nothing changes. Never throws. `finished` false:
 * a step of a change under way (typing, dragging).
 */
export function applyCommand(doc: LoopDocument, command: Command, finished = true): Outcome {
  switch (command.type) {
    case "setParam":
      return setParam(doc, command.name, command.value, finished);
    case "setSeed":
      return setSeed(doc, command.seed);
    case "replace":
      return { document: command.document, notes: [] };
    case "setRetime":
      return setRetime(doc, command.limits);
    case "setTrack":
      return setTrack(doc, command.track);
    case "setTrackOption":
      return setTrackOption(doc, command.option, command.value, finished);
    case "setViaPoint":
      return setViaPoint(doc, command.index, command.point);
    case "insertViaPoint":
      return insertViaPoint(doc, command.index, command.point);
    case "deleteViaPoint":
      return deleteViaPoint(doc, command.index);
    case "resetToSeed":
      return {
        document: doc.viaPoints === null ? doc : makeDocument(doc.params, doc.seed, null, doc.retime, doc.track),
        notes: [],
      };
  }
}

function setParam(doc: LoopDocument, name: ParamName, input: unknown, finished: boolean): Outcome {
  const spec = PARAM_SPEC[name];
  const corrected = correctParam(name, input);
  const notes = corrected.problem === undefined ? [] : [`${spec.seedName}: ${corrected.problem}`];
  const value = corrected.value;
  const params = doc.params;
  if (params[name] === value) return { document: doc, notes };
  const crossed = ORDERED_PAIRS.filter(
    ([lo, hi]) => (lo === name ? value : params[lo]) > (hi === name ? value : params[hi]),
  );
  // Typing "1200" passes through "1": moving the partner bound then would lose its value for
  // good. Keep the document as it is until the typing ends and the order can be enforced.
  if (!finished && crossed.length > 0) return { document: doc, notes };
  const next: ContourParams = { ...params, [name]: value };
  // A track that could not be drawn after the change: refused (silently while typing).
  const refusal = trackRefusal(doc, next, doc.viaPoints !== null && name !== "viaPointCount");
  if (refusal !== null) {
    return {
      document: doc,
      notes: finished ? [...notes, `${spec.seedName}: ${refusal}; keeping ${params[name]}`] : notes,
    };
  }
  if (name === "viaPointCount" && doc.viaPoints !== null) {
    // A count typed over hand-set via points asks for the seed's draw of that many.
    if (finished) notes.push("VIA_POINT_COUNT changed: the hand edits are dropped (Undo brings them back)");
    return { document: makeDocument(next, doc.seed, null, doc.retime, doc.track), notes };
  }
  for (const [lo, hi] of crossed) {
    // Keep the pair ordered by moving the partner, never the value just typed.
    const other = name === lo ? hi : lo;
    next[other] = value;
    notes.push(
      `${PARAM_SPEC[other].seedName} moved to ${value} so that ${PARAM_SPEC[lo].seedName} ≤ ${PARAM_SPEC[hi].seedName}`,
    );
  }
  return { document: makeDocument(next, doc.seed, doc.viaPoints, doc.retime, doc.track), notes };
}

function setSeed(doc: LoopDocument, input: string): Outcome {
  // Untrimmed, as a share link and the widget take it: " x" is the loop of ?seed=%20x.
  const text = typeof input === "string" ? input : "";
  if (text.length === 0)
    return { document: doc, notes: [`The seed cannot be empty; keeping ${JSON.stringify(doc.seed)}`] };
  const cut = truncateSeed(text);
  const problem = seedProblem(cut.seed);
  if (problem !== null) return { document: doc, notes: [`${problem}; keeping ${JSON.stringify(doc.seed)}`] };
  const notes = cut.problem === undefined ? [] : [cut.problem];
  if (cut.seed === doc.seed) return { document: doc, notes };
  // A new seed is a new loop: via points edited on the old one do not carry over.
  return { document: makeDocument(doc.params, cut.seed, null, doc.retime, doc.track), notes };
}

function setRetime(doc: LoopDocument, limits: RetimeLimits | null): Outcome {
  if (limits === null) {
    return {
      document: doc.retime === null ? doc : makeDocument(doc.params, doc.seed, doc.viaPoints, null, doc.track),
      notes: [],
    };
  }
  try {
    const given = givenLimits(checkRetimeLimits(limits));
    return { document: makeDocument(doc.params, doc.seed, doc.viaPoints, given, doc.track), notes: [] };
  } catch (error) {
    // Refused whole: the limits in use stay.
    return { document: doc, notes: [`${(error as Error).message}; the Drive limits stay as they were`] };
  }
}
