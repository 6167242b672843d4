// The Drive limits in the document (issue 18): one command sets them whole, a bad set is refused
// whole with the sentence, every other edit keeps them, undo takes them back, and the share
// link carries them.

import { describe, expect, it } from "vitest";
import { parseQuery } from "../../../src/core/index.ts";
import { applyCommand, DocumentStore, makeDocument, sameContour, sameDocument } from "../../../src/app/store/index.ts";
import { queryOf } from "../../../src/app/files/url.ts";

const start = () => makeDocument({ viaPointCount: 5 }, "drive-doc");

describe("setRetime", () => {
  it("sets checked limits as given, and null clears them", () => {
    const { document, notes } = applyCommand(start(), {
      type: "setRetime",
      limits: { vmax: 30, alat: 9.81, along: 3, adec: 3 },
    });
    expect(notes).toEqual([]);
    // adec equal to along is the default: kept as given, without it (as a link writes it).
    expect(document.retime).toEqual({ vmax: 30, alat: 9.81, along: 3 });
    expect(Object.isFrozen(document.retime)).toBe(true);
    expect(sameContour(document, start())).toBe(true);
    expect(sameDocument(document, start())).toBe(false);
    const cleared = applyCommand(document, { type: "setRetime", limits: null }).document;
    expect(cleared.retime).toBeNull();
  });

  it("refuses a bad set whole, with the sentence naming the value and what is allowed", () => {
    const doc = applyCommand(start(), { type: "setRetime", limits: { vmax: 30, alat: 9.81 } }).document;
    for (const [limits, words] of [
      [{ vmax: 0 }, "vmax (top speed) must be a number from 1e-9 to 1000000000, got 0"],
      [{ vmax: 30, alat: -1 }, "alat (lateral acceleration limit) must be a number from 1e-9 to 1000000000, got -1"],
      [{ vmax: Number.NaN }, "got NaN"],
      [{ vmax: 30, alat: 9.81, grip: "ellipse" }, "grip=ellipse needs both alat and along"],
    ] as const) {
      const out = applyCommand(doc, { type: "setRetime", limits: limits as never });
      expect(out.document).toBe(doc);
      expect(out.notes).toHaveLength(1);
      expect(out.notes[0]).toContain(words);
      expect(out.notes[0]).toContain("the Drive limits stay as they were");
    }
  });

  it("survives every other edit, and undo takes it back", () => {
    const store = new DocumentStore(start());
    store.dispatch({ type: "setRetime", limits: { vmax: 12, along: 2, alat: 4, grip: "ellipse" } });
    store.dispatch({ type: "setParam", name: "stepSize", value: 7 });
    store.dispatch({ type: "setSeed", seed: "another-one" });
    store.dispatch({ type: "setViaPoint", index: 0, point: { x: 1, y: 2, vx: 3, vy: 4, ax: 0, ay: 0 } });
    store.dispatch({ type: "deleteViaPoint", index: 1 });
    store.dispatch({ type: "resetToSeed" });
    expect(store.document.retime).toEqual({ vmax: 12, along: 2, alat: 4, grip: "ellipse" });
    for (let k = 0; k < 5; k++) store.undo();
    expect(store.document.retime).toEqual({ vmax: 12, along: 2, alat: 4, grip: "ellipse" });
    store.undo();
    expect(store.document.retime).toBeNull();
  });

  it("is in the share link, and the link reads back to the same limits", () => {
    const doc = applyCommand(start(), {
      type: "setRetime",
      limits: { vmax: 30, alat: 9.81, along: 3, adec: 5, grip: "ellipse" },
    }).document;
    const query = queryOf(doc);
    expect(query).toContain("vmax=30&alat=9.81&along=3&adec=5&grip=ellipse");
    const parsed = parseQuery(query);
    expect(parsed.problems).toEqual([]);
    expect(parsed.retime).toEqual(doc.retime);
    expect(queryOf(start())).not.toContain("vmax");
  });
});
