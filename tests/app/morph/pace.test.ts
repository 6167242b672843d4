// A large loop's morph frames are spaced so that the page keeps over 30 frames a second.

import { describe, expect, it } from "vitest";
import { FramePace, framesOwed } from "../../../src/app/morph/pace.ts";

/** Runs `frames` animation frames; a new morph frame costs `cost` ms whenever the pace allows it. */
function simulate(cost: number, frames: number): { fps: number; shown: number } {
  const pace = new FramePace();
  let now = 0,
    shown = 0,
    heavy = false;
  for (let k = 0; k < frames; k++) {
    now += heavy ? cost : 1000 / 60;
    heavy = pace.tick(now);
    if (heavy) {
      pace.shown();
      shown++;
    }
  }
  return { fps: (frames * 1000) / now, shown };
}

describe("FramePace", () => {
  it("lets cheap frames pass after a dear one, so that the average stays above 30 frames a second", () => {
    for (const cost of [20, 60, 150, 600]) {
      const { fps, shown } = simulate(cost, 600);
      expect(fps, `cost ${cost} ms`).toBeGreaterThan(30);
      expect(shown).toBeGreaterThan(0);
    }
  });

  it("shows a frame at every animation frame when frames are cheap, and starts afresh on reset", () => {
    expect(simulate(10, 100).shown).toBe(100);
    const pace = new FramePace();
    pace.tick(0);
    pace.shown();
    expect(pace.tick(300)).toBe(false);
    pace.reset();
    expect(pace.tick(316)).toBe(true);
  });

  it("owes as many frames as the average needs", () => {
    expect(framesOwed(16.7, 1000 / 60)).toBe(0);
    expect(framesOwed(60, 1000 / 60)).toBe(3);
    expect(framesOwed(60, 40)).toBe(1); // a display slower than the target: every other frame
  });
});
