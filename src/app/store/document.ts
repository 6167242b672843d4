// The shared document: what a share link, an exported JSON and the undo history hold. Snapshots
// are frozen and replaced, never mutated, so a subscriber can compare by identity and the history
// can keep them as they are. Commands are plain data; `applyCommand` is the one place that turns
// one into the next snapshot, validating on the way, so every caller (panel, keys, URL, the
// coming edit mode) gets the same rules and the same sentences.

import {
  DEFAULT_PARAMS,
  ORDERED_PAIRS,
  PARAM_SPEC,
  correctParam,
  seedProblem,
  type ContourParams,
  type ParamName,
  type ViaPoint,
} from "../../core/index.ts";
import { truncateSeed } from "../../core/internal.ts";

export interface LoopDocument {
  readonly params: Readonly<ContourParams>;
  readonly seed: string;
  /** Via points set by hand (SPEC's `via`); null: the seed's draw. */
  readonly viaPoints: readonly Readonly<ViaPoint>[] | null;
}

export type Command =
  /** `value` as typed: the reducer corrects it. Mid-typing (`finished` false) a crossed pair is not applied. */
  | { readonly type: "setParam"; readonly name: ParamName; readonly value: unknown; readonly finished: boolean }
  | { readonly type: "setSeed"; readonly seed: string }
  /** A whole document at once (a link opened, a file loaded): trusted to be valid already. */
  | { readonly type: "replace"; readonly document: LoopDocument };

export interface Outcome {
  readonly document: LoopDocument;
  /** Sentences for the user: what was corrected or refused. */
  readonly notes: readonly string[];
}

export function makeDocument(
  params: Partial<ContourParams>,
  seed: string,
  viaPoints: LoopDocument["viaPoints"] = null,
): LoopDocument {
  return Object.freeze({
    params: Object.freeze({ ...DEFAULT_PARAMS, ...params }),
    seed,
    viaPoints: viaPoints === null ? null : Object.freeze(viaPoints.map((p) => Object.freeze({ ...p }))),
  });
}

/** The next snapshot, or the same object when nothing changes. Never throws. */
export function applyCommand(doc: LoopDocument, command: Command): Outcome {
  switch (command.type) {
    case "setParam":
      return setParam(doc, command.name, command.value, command.finished);
    case "setSeed":
      return setSeed(doc, command.seed);
    case "replace":
      return { document: command.document, notes: [] };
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
  for (const [lo, hi] of crossed) {
    // Keep the pair ordered by moving the partner, never the value just typed.
    const other = name === lo ? hi : lo;
    next[other] = value;
    notes.push(
      `${PARAM_SPEC[other].seedName} moved to ${value} so that ${PARAM_SPEC[lo].seedName} ≤ ${PARAM_SPEC[hi].seedName}`,
    );
  }
  return { document: makeDocument(next, doc.seed, doc.viaPoints), notes };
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
  return { document: makeDocument(doc.params, cut.seed, null), notes };
}

/** Whether two snapshots describe the same contour inputs. */
export function sameDocument(a: LoopDocument, b: LoopDocument): boolean {
  if (a === b) return true;
  if (a.seed !== b.seed || a.viaPoints !== b.viaPoints) return false;
  for (const key of Object.keys(a.params) as ParamName[]) if (a.params[key] !== b.params[key]) return false;
  return true;
}
