// The track in the document (issue 17): turning it on or off and setting its keys are commands
// that refuse, with the sentence and nothing changed, what cannot be drawn (SPEC: bad values, n
// outside 3 … 100, a width that cannot fit); a parameter change that would make the track
// impossible is refused too; every other edit keeps the track; the link carries it; a first edit
// of a drawn track starts from the track's via points.

import { describe, expect, it } from "vitest";
import { generateTrack, parseQuery } from "../../../src/core/index.ts";
import { applyCommand, DocumentStore, makeDocument, sameContour, viaPointsOf } from "../../../src/app/store/index.ts";
import { queryOf } from "../../../src/app/files/url.ts";

const start = () => makeDocument({ viaPointCount: 8 }, "track-doc");
const on = () => applyCommand(start(), { type: "setTrack", track: { width: 20, gap: 10 } }).document;

describe("setTrack and setTrackOption", () => {
  it("turns the track on with checked keys, and off", () => {
    const doc = on();
    expect(doc.track).toEqual({ width: 20, gap: 10 });
    expect(Object.isFrozen(doc.track)).toBe(true);
    expect(sameContour(doc, start())).toBe(false);
    expect(applyCommand(doc, { type: "setTrack", track: null }).document.track).toBeNull();
  });

  it("refuses a track that cannot be, with the sentence, changing nothing", () => {
    const few = makeDocument({ viaPointCount: 2 }, "s");
    expect(applyCommand(few, { type: "setTrack", track: { width: 20, gap: 0 } })).toEqual({
      document: few,
      notes: ["a track needs n from 3 to 100, got n=2; the track stays as it was"],
    });
    const wide = applyCommand(start(), { type: "setTrack", track: { width: 600, gap: 0 } });
    expect(wide.document.track).toBeNull();
    expect(wide.notes[0]).toContain("cannot fit: width + gap must be less than the smaller side of the bounds, 600");
    const bad = applyCommand(start(), { type: "setTrack", track: { width: -1, gap: 0 } });
    expect(bad.document.track).toBeNull();
    expect(bad.notes).toEqual(["track width must be 0 < width ≤ 100000, got -1; the track stays as it was"]);
  });

  it("sets one key as typed; a bad one is refused naming the value and the range", () => {
    const doc = on();
    const wider = applyCommand(doc, { type: "setTrackOption", option: "width", value: "30" });
    expect(wider).toEqual({ document: expect.objectContaining({ track: { width: 30, gap: 10 } }), notes: [] });
    const zero = applyCommand(doc, { type: "setTrackOption", option: "width", value: "0" });
    expect(zero.document).toBe(doc);
    expect(zero.notes).toEqual(["Track width: track=0 is out of range (allowed: 0 < track ≤ 100000); keeping 20"]);
    // Mid-typing, a refusal is silent.
    expect(applyCommand(doc, { type: "setTrackOption", option: "width", value: "x" }, false)).toEqual({
      document: doc,
      notes: [],
    });
    const capped = applyCommand(doc, { type: "setTrackOption", option: "kmax", value: 0.05 }).document;
    expect(capped.track).toEqual({ width: 20, gap: 10, kmax: 0.05 });
    expect(applyCommand(capped, { type: "setTrackOption", option: "kmax", value: null }).document.track).toEqual({
      width: 20,
      gap: 10,
    });
    expect(applyCommand(doc, { type: "setTrackOption", option: "gap", value: 590 }).notes[0]).toContain("cannot fit");
  });

  it("refuses a parameter that would make the track impossible, and keeps it through other edits", () => {
    const doc = on();
    const many = applyCommand(doc, { type: "setParam", name: "viaPointCount", value: 101 });
    expect(many.document).toBe(doc);
    expect(many.notes).toEqual([
      "VIA_POINT_COUNT: a track needs n from 3 to 100, got n=101; turn the track off first or change the track; keeping 8",
    ]);
    // While typing "120" passes through "1": refused silently, judged when the typing ends.
    expect(applyCommand(doc, { type: "setParam", name: "viaPointCount", value: 1 }, false)).toEqual({
      document: doc,
      notes: [],
    });
    expect(applyCommand(doc, { type: "setParam", name: "maxY", value: 25 }).notes[0]).toContain("cannot fit");
    expect(applyCommand(doc, { type: "setParam", name: "viaPointCount", value: 12 }).document.track).toEqual(doc.track);
    expect(applyCommand(doc, { type: "setSeed", seed: "other" }).document.track).toEqual(doc.track);
    expect(applyCommand(doc, { type: "setRetime", limits: { vmax: 30 } }).document.track).toEqual(doc.track);
  });

  it("starts a drawn track's first edit from its own via points, and keeps the track", () => {
    const doc = on();
    const drawn = generateTrack({ viaPointCount: 8 }, "track-doc", { width: 20, gap: 10 }).contour.viaPoints;
    expect(viaPointsOf(doc)).toEqual(drawn);
    const moved = { ...drawn[3], x: drawn[3].x + 5 };
    const edited = applyCommand(doc, { type: "setViaPoint", index: 3, point: moved }).document;
    expect(edited.track).toEqual(doc.track);
    expect(edited.viaPoints!.filter((_, i) => i !== 3)).toEqual(drawn.filter((_, i) => i !== 3));
  });

  it("is one history entry, undone; the link carries it and reads back", () => {
    const store = new DocumentStore(start());
    store.dispatch({ type: "setTrack", track: { width: 20, gap: 10, kmax: 0.05 } });
    expect(queryOf(store.document)).toBe("seed=track-doc&n=8&track=20&gap=10&kmax=0.05");
    expect(parseQuery(queryOf(store.document)).track).toEqual(store.document.track);
    store.undo();
    expect(store.document.track).toBeNull();
  });
});
