import { describe, expect, it } from "vitest";
import { stageInsets } from "../src/app/layout.ts";
import { wheelZoomFactor } from "../src/app/pointer/panZoom.ts";

const viewport = { width: 1280, height: 800, dpr: 1 };

describe("stageInsets", () => {
  it("keeps the loop clear of a panel docked right and the plots docked left", () => {
    const insets = stageInsets(viewport, { left: 980, right: 1280, width: 300 }, { left: 0, right: 340, width: 340 });
    expect(insets).toEqual({ top: 48, right: 308, bottom: 0, left: 348 });
  });

  it("ignores a panel that is not on the right half and hidden plots", () => {
    expect(stageInsets(viewport, { left: 10, right: 310, width: 300 }, null)).toEqual({
      top: 48,
      right: 0,
      bottom: 0,
      left: 0,
    });
  });

  it("lets the loop use the whole width when the panels would leave it under 45%", () => {
    const narrow = { width: 600, height: 800, dpr: 1 };
    const insets = stageInsets(narrow, { left: 320, right: 600, width: 280 }, { left: 0, right: 340, width: 340 });
    expect([insets.left, insets.right]).toEqual([0, 0]);
  });
});

describe("wheelZoomFactor", () => {
  it("zooms in on scrolling up, out on scrolling down, and pinches faster", () => {
    expect(wheelZoomFactor(-100, 0, false)).toBeGreaterThan(1);
    expect(wheelZoomFactor(100, 0, false)).toBeLessThan(1);
    expect(wheelZoomFactor(100, 0, false) * wheelZoomFactor(-100, 0, false)).toBeCloseTo(1, 12);
    expect(wheelZoomFactor(-10, 0, true)).toBeGreaterThan(wheelZoomFactor(-10, 0, false));
    expect(wheelZoomFactor(-1, 1, false)).toBeCloseTo(wheelZoomFactor(-16, 0, false), 12);
  });
});
