import { describe, expect, it } from "vitest";
import { DEFAULT_PARAMS, LIMITS } from "../../../src/core/index.ts";
import { applyCommand, DocumentStore, makeDocument, type Change } from "../../../src/app/store/index.ts";
import { History } from "../../../src/app/store/history.ts";
import { Settings } from "../../../src/app/store/settings.ts";

const start = () => makeDocument({}, "alpha");

describe("applyCommand: the min/max ordering rule", () => {
  it("moves the partner bound, never the value just typed, once typing ends", () => {
    const { document, notes } = applyCommand(start(), { type: "setParam", name: "maxX", value: -5 }, true);
    expect(document.params.maxX).toBe(-5);
    expect(document.params.minX).toBe(-5);
    expect(notes).toEqual(["MIN_X_POS moved to -5 so that MIN_X_POS ≤ MAX_X_POS"]);
  });

  it("moves maxY up when minY passes it", () => {
    const { document, notes } = applyCommand(start(), { type: "setParam", name: "minY", value: 900 }, true);
    expect([document.params.minY, document.params.maxY]).toEqual([900, 900]);
    expect(notes[0]).toContain("MAX_Y_POS moved to 900");
  });

  it("applies nothing mid-typing while a pair is crossed (typing 1200 passes through 1)", () => {
    const doc = makeDocument({ minX: 7 }, "alpha");
    const mid = applyCommand(doc, { type: "setParam", name: "maxX", value: 1 }, false);
    expect(mid.document).toBe(doc);
    const done = applyCommand(mid.document, { type: "setParam", name: "maxX", value: 1200 }, false);
    expect(done.document.params).toMatchObject({ minX: 7, maxX: 1200 });
  });

  it("leaves an ordered pair alone", () => {
    const { document, notes } = applyCommand(start(), { type: "setParam", name: "minX", value: 800 }, true);
    expect(document.params).toMatchObject({ minX: 800, maxX: 800 });
    expect(notes).toEqual([]);
  });
});

describe("applyCommand: corrections", () => {
  it("corrects a value out of range to the nearest allowed, with a sentence naming it", () => {
    const { document, notes } = applyCommand(start(), { type: "setParam", name: "viaPointCount", value: 0 });
    expect(document.params.viaPointCount).toBe(1);
    expect(notes).toHaveLength(1);
    expect(notes[0]).toMatch(/^VIA_POINT_COUNT: /);
  });

  it("never lets NaN or a string into the document", () => {
    for (const value of [Number.NaN, "abc", Infinity, null, undefined, {}]) {
      const { document, notes } = applyCommand(start(), { type: "setParam", name: "stepSize", value });
      expect(Number.isFinite(document.params.stepSize)).toBe(true);
      expect(document.params.stepSize).toBeGreaterThanOrEqual(LIMITS.minStepSize);
      expect(notes.length).toBeGreaterThan(0);
    }
  });

  it("returns the same snapshot when nothing changes", () => {
    const doc = start();
    expect(applyCommand(doc, { type: "setParam", name: "viaPointCount", value: 5 }, true).document).toBe(doc);
    expect(applyCommand(doc, { type: "setSeed", seed: "alpha" }).document).toBe(doc);
  });

  it("freezes snapshots", () => {
    const doc = applyCommand(start(), { type: "setParam", name: "viaPointCount", value: 9 }, true).document;
    expect(Object.isFrozen(doc)).toBe(true);
    expect(Object.isFrozen(doc.params)).toBe(true);
  });
});

describe("applyCommand: seeds", () => {
  it("refuses an empty seed and keeps the old one", () => {
    const doc = start();
    const { document, notes } = applyCommand(doc, { type: "setSeed", seed: "" });
    expect(document).toBe(doc);
    expect(notes).toEqual(['The seed cannot be empty; keeping "alpha"']);
  });

  it("cuts a long seed to its first 64 code points (the URL reader's rule)", () => {
    const long = "😀".repeat(70);
    const { document, notes } = applyCommand(start(), { type: "setSeed", seed: long });
    expect([...document.seed]).toHaveLength(LIMITS.maxSeedLength);
    expect(notes).toEqual(["seed is longer than 64 characters; using its first 64"]);
  });

  it("refuses half a surrogate pair", () => {
    const doc = start();
    const { document, notes } = applyCommand(doc, { type: "setSeed", seed: "ab\ud800" });
    expect(document).toBe(doc);
    expect(notes[0]).toContain("surrogate");
  });

  it("keeps blanks: ' x' is the loop of ?seed=%20x", () => {
    expect(applyCommand(start(), { type: "setSeed", seed: " x" }).document.seed).toBe(" x");
  });

  it("drops hand-set via points with a new seed", () => {
    const via = [{ x: 1, y: 2, vx: 0, vy: 0, ax: 0, ay: 0 }];
    const doc = makeDocument({}, "alpha", via);
    expect(applyCommand(doc, { type: "setSeed", seed: "bravo" }).document.viaPoints).toBeNull();
  });
});

describe("DocumentStore", () => {
  const setN = (store: DocumentStore, value: number, finished = true) =>
    store.dispatch({ type: "setParam", name: "viaPointCount", value }, finished);

  it("makes one history entry per finished change, however many steps it took", () => {
    const store = new DocumentStore(start());
    setN(store, 1, false);
    setN(store, 12, false);
    setN(store, 123, true);
    expect(store.document.params.viaPointCount).toBe(123);
    expect(store.undo()).toBe(true);
    expect(store.document.params.viaPointCount).toBe(DEFAULT_PARAMS.viaPointCount);
    expect(store.undo()).toBe(false);
    expect(store.redo()).toBe(true);
    expect(store.document.params.viaPointCount).toBe(123);
    expect(store.redo()).toBe(false);
  });

  it("undo returns the very snapshot from before (so exports give the same bytes)", () => {
    const first = start();
    const store = new DocumentStore(first);
    store.dispatch({ type: "setSeed", seed: "bravo" });
    setN(store, 7);
    store.undo();
    store.undo();
    expect(store.document).toBe(first);
  });

  it("drops a change under way on undo", () => {
    const first = start();
    const store = new DocumentStore(first);
    setN(store, 42, false);
    expect(store.canUndo).toBe(true);
    store.undo();
    expect(store.document).toBe(first);
    expect(store.canUndo).toBe(false);
  });

  it("records nothing when typing ends where it started", () => {
    const store = new DocumentStore(start());
    setN(store, 8, false);
    setN(store, 5, true);
    expect(store.canUndo).toBe(false);
  });

  it("forgets the redo branch after a new change", () => {
    const store = new DocumentStore(start());
    setN(store, 6);
    store.undo();
    setN(store, 7);
    expect(store.canRedo).toBe(false);
  });

  it("tells subscribers each step, whether it is finished, and why", () => {
    const store = new DocumentStore(start());
    const seen: [number, boolean, string][] = [];
    const stop = store.subscribe((c: Change) => seen.push([c.document.params.viaPointCount, c.finished, c.cause]));
    setN(store, 1, false);
    setN(store, 15, false);
    setN(store, 15, true);
    store.undo();
    store.redo();
    stop();
    setN(store, 3);
    expect(seen).toEqual([
      [1, false, "edit"],
      [15, false, "edit"],
      [15, true, "edit"],
      [5, true, "undo"],
      [15, true, "redo"],
    ]);
  });

  it("announces a refused finished change too, so fields can show the value in use", () => {
    const store = new DocumentStore(start());
    let calls = 0;
    store.subscribe(() => calls++);
    const notes = store.dispatch({ type: "setSeed", seed: "" });
    expect(notes).toHaveLength(1);
    expect(calls).toBe(1);
    expect(store.canUndo).toBe(false);
  });

  it("keeps at most its limit of history entries", () => {
    const store = new DocumentStore(start(), 3);
    for (const n of [6, 7, 8, 9, 10]) setN(store, n);
    let undone = 0;
    while (store.undo()) undone++;
    expect(undone).toBe(3);
    expect(store.document.params.viaPointCount).toBe(7);
  });
});

describe("edit commands", () => {
  const via = (x: number) => ({ x, y: 2, vx: 3, vy: 4, ax: 5, ay: 6 });

  it("the first edit turns the seed's draw into hand-set via points, changing only that one", () => {
    const doc = start();
    const { document } = applyCommand(doc, { type: "setViaPoint", index: 2, point: via(7) });
    expect(document.viaPoints).toHaveLength(5);
    expect(document.viaPoints![2]).toEqual(via(7));
    const drawn = applyCommand(doc, { type: "resetToSeed" }).document;
    expect(drawn).toBe(doc);
    const back = applyCommand(document, { type: "resetToSeed" }).document;
    expect(back.viaPoints).toBeNull();
  });

  it("inserts and deletes, keeping n equal to the count, never below one", () => {
    let doc = makeDocument({}, "alpha", [via(1)]);
    doc = applyCommand(doc, { type: "insertViaPoint", index: 1, point: via(9) }).document;
    expect(doc.viaPoints!.map((p) => p.x)).toEqual([1, 9]);
    expect(doc.params.viaPointCount).toBe(2);
    doc = applyCommand(doc, { type: "deleteViaPoint", index: 0 }).document;
    expect(doc.viaPoints!.map((p) => p.x)).toEqual([9]);
    const last = applyCommand(doc, { type: "deleteViaPoint", index: 0 });
    expect(last.document).toBe(doc);
    expect(last.notes).toEqual(["a loop keeps at least one via point"]);
  });

  it("clamps values beyond SPEC's 1e6 and refuses a missing index, with sentences", () => {
    const doc = makeDocument({}, "alpha", [via(1), via(2)]);
    const clamped = applyCommand(doc, { type: "setViaPoint", index: 0, point: { ...via(1), vx: -3e6 } });
    expect(clamped.document.viaPoints![0].vx).toBe(-1_000_000);
    expect(clamped.notes[0]).toContain("out of range");
    const missing = applyCommand(doc, { type: "setViaPoint", index: 5, point: via(1) });
    expect(missing.document).toBe(doc);
    expect(missing.notes[0]).toContain("does not exist");
  });

  it("keeps hand edits through other parameter changes, and drops them for a new n", () => {
    const doc = makeDocument({}, "alpha", [via(1), via(2)]);
    const T = applyCommand(doc, { type: "setParam", name: "stepSize", value: 3 }).document;
    expect(T.viaPoints).toBe(doc.viaPoints);
    const n = applyCommand(doc, { type: "setParam", name: "viaPointCount", value: 4 });
    expect(n.document.viaPoints).toBeNull();
    expect(n.document.params.viaPointCount).toBe(4);
    expect(n.notes[0]).toContain("hand edits are dropped");
  });

  it("typing r away and back over hand edits leaves no undo step", () => {
    const store = new DocumentStore(makeDocument({}, "alpha", [via(1), via(2)]));
    store.dispatch({ type: "setParam", name: "randPointCount", value: 50 }, false);
    store.dispatch({ type: "setParam", name: "randPointCount", value: 2 }, true);
    expect(store.canUndo).toBe(false);
  });
});

describe("History", () => {
  it("undoes and redoes in order", () => {
    const h = new History<string>();
    h.record("a");
    h.record("b");
    expect(h.undo("c")).toBe("b");
    expect(h.undo("b")).toBe("a");
    expect(h.undo("a")).toBeNull();
    expect(h.redo("a")).toBe("b");
    expect(h.redo("b")).toBe("c");
    expect(h.redo("c")).toBeNull();
  });
});

describe("Settings", () => {
  it("replaces frozen snapshots and tells subscribers only of real changes", () => {
    const settings = new Settings({ a: 1, b: "x" });
    const seen: number[] = [];
    settings.subscribe((next, previous) => seen.push(next.a - previous.a));
    const before = settings.current;
    settings.update({ a: 1 });
    expect(settings.current).toBe(before);
    settings.update({ a: 3 });
    expect(seen).toEqual([2]);
    expect(Object.isFrozen(settings.current)).toBe(true);
    expect(before.a).toBe(1);
  });
});
