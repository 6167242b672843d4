// Where the loop on screen comes from: the document, generated into a contour and its random
// points, then prepared for drawing. A hand edit that keeps the count and the parameters rebuilds
// only the segments next to the via points that moved (core's withViaPoints, bit-identical to a
// full build), so a drag at n = 10 000 costs a few segments, not the loop.

import { generate, withViaPoints, type Generated, type ParamName } from "../core/index.ts";
import { prepareScene, type Scene } from "../render/index.ts";
import type { LoopDocument } from "./store/index.ts";

/** Whether `next` differs from `previous` in its via points only. */
function onlyViaPointsMoved(previous: LoopDocument, next: LoopDocument): boolean {
  if (next.viaPoints === null || previous.seed !== next.seed) return false;
  return (Object.keys(next.params) as ParamName[]).every(
    (name) => name === "viaPointCount" || next.params[name] === previous.params[name],
  );
}

export class LoopSource {
  private doc: LoopDocument;
  private result: Generated;
  private prepared: Scene;

  constructor(doc: LoopDocument) {
    this.doc = doc;
    this.result = generate(doc.params, doc.seed, doc.viaPoints);
    this.prepared = prepareScene(this.result);
  }

  get generated(): Generated {
    return this.result;
  }

  get scene(): Scene {
    return this.prepared;
  }

  /** The loop of `doc`; returns false when it is the one already shown. */
  update(doc: LoopDocument): boolean {
    if (doc === this.doc) return false;
    const previous = this.doc;
    this.doc = doc;
    if (onlyViaPointsMoved(previous, doc)) {
      this.result = withViaPoints(this.result, doc.viaPoints!);
      this.prepared = prepareScene(this.result, this.prepared);
    } else {
      this.result = generate(doc.params, doc.seed, doc.viaPoints);
      this.prepared = prepareScene(this.result);
    }
    return true;
  }
}
