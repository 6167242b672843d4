// A recording's plan: one lap of frames, sizes, timestamps, GIF delays, the lap's t values
// (as the animation's own clock would reach them) and the WebM Duration patch.

import { describe, expect, it } from "vitest";
import { generate, retime } from "../../../src/core/index.ts";
import { advanceTime, lapTimes } from "../../../src/render/index.ts";
import { lapPalette } from "../../../src/render/record/gif.ts";
import {
  framePlan,
  frameTimestamp,
  gifDelay,
  GIF_MAX_FRAMES,
  GIF_MAX_SIDE,
  lapSeconds,
  recordViewport,
} from "../../../src/render/record/plan.ts";

const screen = { width: 901, height: 641, dpr: 2 };

describe("record plan", () => {
  it("a lap is LAP_SECONDS / speed, count frames at the rate, the repeat of frame 0 left out", () => {
    expect(lapSeconds(1)).toBe(12);
    expect(lapSeconds(8)).toBe(1.5);
    const plan = framePlan(1.5, 30, "webm");
    expect(plan).toEqual({ count: 45, seconds: 1.5, frameSeconds: 1.5 / 45, fps: 30 });
    expect(frameTimestamp(plan, 0)).toBe(0);
    expect(frameTimestamp(plan, plan.count)).toBe(1_500_000);
    expect(framePlan(12, 60, "mp4").count).toBe(720);
  });

  it("a GIF keeps to 30 fps and GIF_MAX_FRAMES, and its delays add up to the lap", () => {
    expect(framePlan(1.5, 60, "gif").count).toBe(45);
    const slow = framePlan(240, 30, "gif");
    expect(slow.count).toBe(GIF_MAX_FRAMES);
    for (const plan of [framePlan(1.5, 30, "gif"), framePlan(12.34, 60, "gif"), slow]) {
      let total = 0;
      for (let k = 0; k < plan.count; k++) {
        const d = gifDelay(plan, k);
        expect(d % 10).toBe(0);
        expect(d).toBeGreaterThanOrEqual(20);
        total += d;
      }
      expect(total).toBe(Math.round(plan.seconds * 100) * 10);
    }
  });

  it("sizes: presets at their pixels, the view at the screen's, even sides, GIFs within 640 px", () => {
    const px = (v: { width: number; height: number; dpr: number }) => [
      Math.round(v.width * v.dpr),
      Math.round(v.height * v.dpr),
    ];
    expect(px(recordViewport("720p", screen, "webm"))).toEqual([1280, 720]);
    expect(px(recordViewport("1080p", screen, "mp4"))).toEqual([1920, 1080]);
    expect(recordViewport("1080p", screen, "mp4").dpr).toBe(1.5);
    expect(px(recordViewport("square", screen, "webm"))).toEqual([1080, 1080]);
    expect(px(recordViewport("view", screen, "webm"))).toEqual([1802, 1282]);
    expect(px(recordViewport("view", { width: 451, height: 321, dpr: 1 }, "webm"))).toEqual([450, 320]);
    const gif = px(recordViewport("1080p", screen, "gif"));
    expect(gif).toEqual([GIF_MAX_SIDE, 360]);
    // The view's CSS size stays (the on-screen view fits it); only its pixels shrink.
    const view = recordViewport("view", screen, "gif");
    expect(Math.abs(view.width - screen.width)).toBeLessThan(2);
  });

  it("lapTimes: t = 0 first, evenly spaced in t, or where the arc-length clock gets to", () => {
    const contour = generate({ viaPointCount: 6 }, "record-plan-1").contour;
    const byT = lapTimes(contour, "time", 40);
    expect(byT[0]).toBe(0);
    expect(byT[10]).toBeCloseTo(contour.period / 4, 12);
    const count = 30;
    const byS = lapTimes(contour, "length", count);
    let t = 0;
    for (let k = 0; k < count; k++) {
      expect(byS[k]).toBeCloseTo(t, 6);
      t = advanceTime(contour, t, 12 / count, 1, "length");
    }
    // A whole lap later: back at t = 0 (or a hair under the period), where frame `count` would be.
    expect(Math.min(t, contour.period - t)).toBeCloseTo(0, 6);
  });

  it("lapTimes retimed: the frames are where the retimed clock gets to, as the animation moves", () => {
    const contour = generate({ viaPointCount: 6 }, "record-plan-1").contour;
    const profile = retime(contour, { vmax: 40, alat: 3, along: 2 });
    const count = 30;
    const frames = lapTimes(contour, "retimed", count, profile);
    let t = 0;
    for (let k = 0; k < count; k++) {
      expect(frames[k]).toBeCloseTo(t, 6);
      t = advanceTime(contour, t, 12 / count, 1, "retimed", profile);
    }
    // Not the loop's own pacing: a vehicle at its limits spends its time elsewhere.
    const byT = lapTimes(contour, "time", count);
    expect(Math.max(...frames.map((f, k) => Math.abs(f - byT[k])))).toBeGreaterThan(0.01 * contour.period);
    // Another loop's profile (or none) paces by t, as advanceTime does.
    const other = retime(generate({}, "other").contour, { vmax: 5 });
    expect(lapTimes(contour, "retimed", count, other)).toEqual(byT);
    expect(lapTimes(contour, "retimed", count)).toEqual(byT);
  });

  it("the GIF palette holds the theme's colours exactly, at most 256 in all", () => {
    const sample = new Uint8ClampedArray(4 * 1000);
    for (let i = 0; i < 1000; i++) sample.set([i % 256, (7 * i) % 256, (13 * i) % 256, 255], 4 * i);
    const palette = lapPalette(["#fbfbf8", "#1d4ed8", "rgba(1, 2, 3, 0.5)", "#1d4ed8"], sample);
    expect(palette.slice(0, 2)).toEqual([
      [0xfb, 0xfb, 0xf8],
      [0x1d, 0x4e, 0xd8],
    ]);
    expect(palette.length).toBeLessThanOrEqual(256);
    expect(lapPalette([], undefined).length).toBe(2);
  });
});
