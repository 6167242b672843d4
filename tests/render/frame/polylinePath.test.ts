import { describe, expect, it } from "vitest";
import { PixelSet, traceDots } from "../../../src/render/frame/polylinePath.ts";

/** Counts what traceDots adds to a path. */
function recorder() {
  const rects: number[][] = [];
  const ctx = {
    rect: (x: number, y: number, w: number, h: number) => rects.push([x, y, w, h]),
    moveTo: () => {},
    arc: () => {},
  } as unknown as CanvasRenderingContext2D;
  return { ctx, rects };
}

describe("PixelSet", () => {
  it("takes each device pixel once until reset, and never refuses a point outside its grid", () => {
    const set = new PixelSet();
    set.reset(4, 3);
    expect(set.take(1.2, 2.9)).toBe(true);
    expect(set.take(1.9, 2.0)).toBe(false); // the same pixel
    expect(set.take(2.0, 2.0)).toBe(true);
    expect(set.take(-0.5, 1)).toBe(true);
    expect(set.take(-0.5, 1)).toBe(true);
    expect(set.take(4, 0)).toBe(true);
    expect(set.take(Number.NaN, 0)).toBe(true);
    set.reset(4, 3);
    expect(set.take(1.5, 2.5)).toBe(true);
  });

  it("starts empty after every reset, past the 255 stamps of a pixel and across sizes", () => {
    const set = new PixelSet();
    for (let round = 0; round < 600; round++) {
      set.reset(round % 7 === 0 ? 5 : 3, 3);
      expect(set.take(2.5, 2.5)).toBe(true);
      expect(set.take(2.5, 2.5)).toBe(false);
    }
  });
});

describe("traceDots with distinct pixels", () => {
  it("adds one square per device pixel that holds a centre, and every dot without the set", () => {
    // 1000 points in four pixels, and one off to the side.
    const xy = new Float64Array(2002);
    for (let k = 0; k < 1000; k++) {
      xy[2 * k] = 10 + (k % 2) + 0.001 * (k % 400);
      xy[2 * k + 1] = 20 + ((k >> 1) % 2) + 0.5;
    }
    xy.set([30.5, 5.5], 2000);
    const identity = [1, 1, 0, 0] as const;
    const all = recorder();
    traceDots(all.ctx, xy, identity, 64, 64, 1.25, false);
    expect(all.rects).toHaveLength(1001);
    const distinct = recorder();
    traceDots(distinct.ctx, xy, identity, 64, 64, 1.25, false, new PixelSet());
    expect(distinct.rects).toHaveLength(5);
    expect(distinct.rects.map(([x, y]) => [Math.floor(x + 1.25), Math.floor(y + 1.25)]).sort()).toEqual(
      [
        [10, 20],
        [10, 21],
        [11, 20],
        [11, 21],
        [30, 5],
      ].sort(),
    );
  });
});
