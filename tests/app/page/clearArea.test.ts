import { describe, expect, it } from "vitest";
import {
  boxAspect,
  clearRects,
  insetsOf,
  largestClearRect,
  roomy,
  type Rect,
} from "../../../src/app/page/clearArea.ts";

const rect = (left: number, top: number, right: number, bottom: number): Rect => ({ left, top, right, bottom });
const laptop = { width: 1366, height: 768, dpr: 1 };
/** The wide layout at 1366 × 768: status line, panel (right, full height), plots and their toggle. */
const LAPTOP_COVERS = [
  rect(10, 8, 1036, 30),
  rect(1066, 0, 1366, 768),
  rect(10, 349, 470, 718),
  rect(10, 726, 80, 758),
];

describe("clearRects and largestClearRect", () => {
  it("finds the rectangle above the plots and the one beside them, each clear of every cover by the gap", () => {
    const rects = clearRects(laptop, LAPTOP_COVERS, 8);
    expect(rects).toContainEqual(rect(0, 38, 1058, 341));
    expect(rects).toContainEqual(rect(478, 38, 1058, 768));
    for (const r of rects)
      for (const c of LAPTOP_COVERS)
        expect(r.right <= c.left - 8 || r.left >= c.right + 8 || r.bottom <= c.top - 8 || r.top >= c.bottom + 8).toBe(
          true,
        );
  });

  it("picks the one that shows the loop largest: beside the plots for a round loop, above them for a flat one", () => {
    const rects = clearRects(laptop, LAPTOP_COVERS, 8);
    expect(largestClearRect(rects, 1)).toEqual(rect(478, 38, 1058, 768));
    expect(largestClearRect(rects, 5)).toEqual(rect(0, 38, 1058, 341));
  });

  it("is the whole viewport without covers, and nothing when a cover takes it all", () => {
    expect(clearRects(laptop, [])).toEqual([rect(0, 0, 1366, 768)]);
    expect(largestClearRect(clearRects(laptop, [rect(-5, -5, 2000, 900)]), 1)).toBeNull();
  });

  it("finds the largest clear rectangle a brute force over a grid finds", () => {
    let seed = 7;
    const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) * 0.999;
    const size = 16;
    for (let trial = 0; trial < 100; trial++) {
      const covers = Array.from({ length: 1 + Math.floor(random() * 5) }, () => {
        const left = Math.floor(random() * size),
          top = Math.floor(random() * size);
        return rect(left, top, left + 1 + Math.floor(random() * 8), top + 1 + Math.floor(random() * 8));
      });
      const free = (x: number, y: number) =>
        !covers.some((c) => x >= c.left && x < c.right && y >= c.top && y < c.bottom);
      // Blocked cells counted over every prefix, so that any rectangle is checked at once.
      const blocked = Array.from({ length: size + 1 }, () => new Array<number>(size + 1).fill(0));
      for (let y = 0; y < size; y++)
        for (let x = 0; x < size; x++)
          blocked[y + 1][x + 1] = (free(x, y) ? 0 : 1) + blocked[y][x + 1] + blocked[y + 1][x] - blocked[y][x];
      const clear = (r: Rect) =>
        blocked[r.bottom][r.right] - blocked[r.top][r.right] - blocked[r.bottom][r.left] + blocked[r.top][r.left] === 0;
      let brute = 0;
      for (let left = 0; left < size; left++)
        for (let top = 0; top < size; top++)
          for (let right = left + 1; right <= size; right++)
            for (let bottom = top + 1; bottom <= size; bottom++)
              if (clear(rect(left, top, right, bottom))) brute = Math.max(brute, (right - left) * (bottom - top));
      const rects = clearRects({ width: size, height: size, dpr: 1 }, covers, 0);
      expect(Math.max(0, ...rects.map((r) => (r.right - r.left) * (r.bottom - r.top)))).toBe(brute);
      expect(rects.filter((r) => !clear(r))).toEqual([]);
    }
  });
});

describe("roomy", () => {
  it("asks for a clear rectangle of a third of the window each way", () => {
    const small = { width: 720, height: 560, dpr: 1 };
    // Panel and plots open at 720 × 560: the strip above the plots is too low.
    const open = [rect(10, 8, 390, 30), rect(420, 0, 720, 560), rect(10, 229, 390, 512), rect(10, 518, 80, 550)];
    expect(roomy(clearRects(small, open), small)).toBe(false);
    expect(roomy(clearRects(small, [open[0], open[1], open[3]]), small)).toBe(true);
  });
});

describe("insetsOf and boxAspect", () => {
  it("turns a rectangle into the insets that leave it, and nothing into no insets", () => {
    expect(insetsOf(laptop, rect(478, 38, 1058, 768))).toEqual({ top: 38, right: 308, bottom: 0, left: 478 });
    expect(insetsOf(laptop, null)).toEqual({ top: 0, right: 0, bottom: 0, left: 0 });
  });

  it("gives a point or a line fitView's proportions, never zero or infinite", () => {
    expect(boxAspect(200, 100)).toBe(2);
    expect(boxAspect(0, 0)).toBe(1);
    expect(boxAspect(100, 0)).toBe(10);
    expect(boxAspect(0, 100)).toBe(0.1);
  });
});
