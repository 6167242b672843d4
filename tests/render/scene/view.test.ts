// The camera math in src/render/scene/view.ts: fitting a box, zooming about the cursor, panning.

import { describe, expect, it } from "vitest";
import { deviceTransform, fitView, panBy, zoomAt, type View, type Viewport } from "../../../src/render/index.ts";

const viewport: Viewport = { width: 800, height: 600, dpr: 1 };

/** Screen point (CSS px) of world point (x, y). */
function toScreen(view: View, vp: Viewport, x: number, y: number): [number, number] {
  return [vp.width / 2 + (x - view.cx) * view.scale, vp.height / 2 - (y - view.cy) * view.scale];
}

/** World point under screen point (sx, sy). */
function toWorld(view: View, vp: Viewport, sx: number, sy: number): [number, number] {
  return [view.cx + (sx - vp.width / 2) / view.scale, view.cy - (sy - vp.height / 2) / view.scale];
}

describe("fitView", () => {
  it("centres the box and fits its binding side, margin included, exactly", () => {
    const box = { minX: 100, maxX: 500, minY: -50, maxY: 150 }; // 400 × 200: width binds in 800 × 600
    const view = fitView(box, viewport, 0.1);
    expect(view.cx).toBe(300);
    expect(view.cy).toBe(50);
    expect(view.scale).toBeCloseTo(800 / (400 * 1.2), 12);
    const [left] = toScreen(view, viewport, box.minX, 0);
    const [right] = toScreen(view, viewport, box.maxX, 0);
    expect(left).toBeCloseTo(800 * (0.1 / 1.2), 9); // the margin is a fraction of the box
    expect(right).toBeCloseTo(800 - 800 * (0.1 / 1.2), 9);
  });

  it("lets the height bind when the box is tall, and keeps it inside", () => {
    const box = { minX: 0, maxX: 10, minY: 0, maxY: 100 };
    const view = fitView(box, viewport, 0.05);
    expect(view.scale).toBeCloseTo(600 / (100 * 1.1), 12);
    const [, top] = toScreen(view, viewport, 0, box.maxY);
    const [, bottom] = toScreen(view, viewport, 0, box.minY);
    expect(top).toBeGreaterThan(0);
    expect(bottom).toBeLessThan(600);
    expect((top + bottom) / 2).toBeCloseTo(300, 9);
  });

  it("centres the box in the area the insets leave free", () => {
    const box = { minX: -1, maxX: 1, minY: -1, maxY: 1 };
    const insets = { top: 48, right: 300, bottom: 20, left: 40 };
    const view = fitView(box, viewport, 0.05, insets);
    const freeWidth = 800 - 40 - 300,
      freeHeight = 600 - 48 - 20;
    expect(view.scale).toBeCloseTo(Math.min(freeWidth, freeHeight) / (2 * 1.1), 9);
    const [sx, sy] = toScreen(view, viewport, 0, 0);
    expect(sx).toBeCloseTo(40 + freeWidth / 2, 9);
    expect(sy).toBeCloseTo(48 + freeHeight / 2, 9);
  });

  it("gives a single point a square of one world unit, centred", () => {
    const view = fitView({ minX: 7, maxX: 7, minY: -3, maxY: -3 }, viewport, 0.05);
    expect(view).toEqual({ cx: 7, cy: -3, scale: 600 / 1.1 });
  });

  it("gives a horizontal line a height of a tenth of its length, and a finite scale", () => {
    const view = fitView({ minX: 0, maxX: 1000, minY: 5, maxY: 5 }, viewport, 0);
    expect(view.scale).toBeCloseTo(Math.min(800 / 1000, 600 / 100), 12);
    expect(view.cy).toBe(5);
  });

  it("keeps the scale finite and positive for boxes far too big or small, and for a viewport of no size", () => {
    for (const size of [1e300, 1e-300]) {
      const view = fitView({ minX: 0, maxX: size, minY: 0, maxY: size }, viewport);
      expect(Number.isFinite(view.scale) && view.scale > 0).toBe(true);
    }
    expect(fitView({ minX: 0, maxX: 1e300, minY: 0, maxY: 1 }, viewport).scale).toBe(1e-12);
    expect(fitView({ minX: 0, maxX: 1e-300, minY: 0, maxY: 1e-300 }, viewport).scale).toBe(1e12);
    const none = fitView({ minX: 0, maxX: 1, minY: 0, maxY: 1 }, { width: 0, height: 0, dpr: 1 });
    expect(none.scale).toBeGreaterThan(0);
  });
});

describe("zoomAt", () => {
  const view: View = { cx: 120, cy: -40, scale: 2.5 };

  it("keeps the world point under the cursor where it was", () => {
    for (const [sx, sy] of [
      [0, 0],
      [400, 300],
      [777, 13],
    ]) {
      for (const factor of [1.1, 0.5, 8]) {
        const before = toWorld(view, viewport, sx, sy);
        const zoomed = zoomAt(view, viewport, factor, sx, sy);
        expect(zoomed.scale).toBeCloseTo(view.scale * factor, 12);
        const after = toWorld(zoomed, viewport, sx, sy);
        expect(after[0]).toBeCloseTo(before[0], 9);
        expect(after[1]).toBeCloseTo(before[1], 9);
      }
    }
  });

  it("clamps the scale to [1e-12, 1e12]", () => {
    expect(zoomAt(view, viewport, 1e20, 10, 10).scale).toBe(1e12);
    expect(zoomAt(view, viewport, 1e-20, 10, 10).scale).toBe(1e-12);
  });
});

describe("panBy", () => {
  it("moves every world point by the drag, in screen pixels, scale unchanged", () => {
    const view: View = { cx: 3, cy: 4, scale: 0.75 };
    const moved = panBy(view, 30, -12);
    expect(moved.scale).toBe(view.scale);
    const [x0, y0] = toScreen(view, viewport, 10, 20);
    const [x1, y1] = toScreen(moved, viewport, 10, 20);
    expect(x1 - x0).toBeCloseTo(30, 9);
    expect(y1 - y0).toBeCloseTo(-12, 9);
  });
});

describe("deviceTransform", () => {
  it("is the screen mapping times the device pixel ratio, y flipped", () => {
    const view: View = { cx: 10, cy: 20, scale: 3 };
    const vp: Viewport = { width: 200, height: 100, dpr: 2 };
    const [a, d, e, f] = deviceTransform(view, vp);
    const [sx, sy] = toScreen(view, vp, 15, 18);
    expect(a * 15 + e).toBeCloseTo(2 * sx, 9);
    expect(d * 18 + f).toBeCloseTo(2 * sy, 9);
    expect(d).toBeLessThan(0);
  });
});
