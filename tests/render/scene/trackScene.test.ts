// A track prepared for drawing: a generated track brings its stats, start and attempts, and no
// edge sample fails; a loop judged here (hand-set via points) gets trackStats' verdict, with the
// failing samples where |κ|·w/2 passes 1 and the whole edge on a crossing.

import { describe, expect, it } from "vitest";
import { generate, generateTrack, trackStats } from "../../../src/core/index.ts";
import { prepareTrack } from "../../../src/render/index.ts";

describe("prepareTrack", () => {
  it("keeps a generated track's verdict, start and attempts, with no failing stretch", () => {
    const g = generateTrack({ viaPointCount: 8 }, "misty-heron-42", { width: 20, gap: 10 });
    const t = prepareTrack(g, { width: 20, gap: 10 });
    expect(t.attempts).toBe(g.track.attempts);
    expect(t.start).toEqual(g.track.start);
    expect(t.stats).toBe(g.track.stats);
    expect(t.whole).toBe(false);
    expect(t.failing.every((f) => f === 0)).toBe(true);
    expect(t.edges.count).toBe(t.failing.length);
  });

  it("marks the samples whose bend is tighter than half the width, and only those", () => {
    const g = generateTrack({ viaPointCount: 8 }, "misty-heron-42", { width: 20, gap: 10 });
    const edited = generate(g.params, g.seed, g.contour.viaPoints);
    const k = g.track.stats.maxCurvature;
    const width = 1.5 / k; // the tightest bend now has |κ|·w/2 = 0.75 …
    const wide = 3 / k; // … and here 1.5: it fails
    expect(prepareTrack(edited, { width }).failing.some((f) => f === 1)).toBe(false);
    const t = prepareTrack(edited, { width: wide });
    expect(t.attempts).toBeUndefined();
    expect(t.stats.fails).toBe(trackStats(edited.contour, { width: wide }).fails);
    const marked = [...t.failing.keys()].filter((i) => t.failing[i] === 1);
    expect(marked.length).toBeGreaterThan(0);
    for (const i of marked) expect(Math.abs(t.edges.curvature[i]) * wide * 0.5).toBeGreaterThan(1 - 1e-6);
    expect(t.start).not.toBeNull();
  });

  it("marks both whole edges on a loop that crosses itself", () => {
    const g = generate({}, "misty-heron-42");
    const t = prepareTrack(g, { width: 1 });
    expect(t.stats.fails).not.toBeNull();
    expect(t.stats.simple).toBeLessThan(0);
    expect(t.whole).toBe(true);
  });
});
