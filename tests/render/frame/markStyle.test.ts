// Marks thinned where they are denser than the pixels can show, full where they are few.

import { describe, expect, it } from "vitest";
import { FULL_MARKS, markStyleFor, screenSpacing } from "../../../src/render/frame/markStyle.ts";

/** `count` points on a grid `step` apart, in world units = device px (identity transform). */
function grid(count: number, step: number): Float64Array {
  const side = Math.ceil(Math.sqrt(count));
  const xy = new Float64Array(2 * count);
  for (let k = 0; k < count; k++) {
    xy[2 * k] = (k % side) * step;
    xy[2 * k + 1] = Math.floor(k / side) * step;
  }
  return xy;
}

const IDENTITY = [1, 1, 0, 0] as [number, number, number, number];

describe("screenSpacing", () => {
  it("is the typical distance between the marks in view, in CSS px", () => {
    expect(screenSpacing(grid(10_000, 5), IDENTITY, 2000, 2000, 1)).toBeCloseTo(5, 0);
    expect(screenSpacing(grid(10_000, 5), IDENTITY, 2000, 2000, 2)).toBeCloseTo(2.5, 0);
  });

  it("counts only the marks inside the canvas, and few marks are never crowded", () => {
    expect(screenSpacing(grid(10_000, 5), IDENTITY, 20, 20, 1)).toBe(Infinity); // 5 × 5 of them in view
    expect(screenSpacing(grid(50, 1), IDENTITY, 100, 100, 1)).toBe(Infinity);
  });
});

describe("markStyleFor", () => {
  it("draws sparse marks in full", () => {
    expect(markStyleFor(Infinity, Infinity)).toBe(FULL_MARKS);
    expect(markStyleFor(30, 12)).toBe(FULL_MARKS);
  });

  it("drops the numbers, then shrinks the rings, then makes crowded marks translucent", () => {
    const labelsOff = markStyleFor(20, Infinity);
    expect(labelsOff).toMatchObject({ labels: false, viaRadius: 4, viaRings: true, viaAlpha: 1, dotAlpha: 1 });
    const small = markStyleFor(10, Infinity);
    expect(small.viaRadius).toBe(2.5);
    expect(small.viaRings).toBe(false);
    expect(small.viaAlpha).toBe(1);
    const crowded = markStyleFor(5, 2);
    expect(crowded.viaAlpha).toBeLessThan(1);
    expect(crowded.dotAlpha).toBeLessThan(1);
    expect(crowded.dotRadius).toBeLessThan(FULL_MARKS.dotRadius);
  });
});
