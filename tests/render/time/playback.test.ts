// src/render/time/playback.ts: the tracing point's clock, as the app, the widget and a recorder drive it.

import { describe, expect, it } from "vitest";
import { generate } from "../../../src/core/index.ts";
import { LAP_SECONDS, MAX_FRAME_STEP, Playback, advanceTime } from "../../../src/render/index.ts";

const loop = generate({ viaPointCount: 5 }, "playback-loop-1").contour;
const bigger = generate({ viaPointCount: 9, stepSize: 4 }, "playback-loop-2").contour;

function playing(): Playback {
  const playback = new Playback(true);
  playback.rebase(loop);
  return playback;
}

describe("Playback", () => {
  it("starts at t = 0, paused unless told to play, at the default speed, paced by time", () => {
    const p = new Playback();
    expect([p.t, p.playing, p.speed, p.pacing, p.contour]).toEqual([0, false, 1, "time", null]);
    expect(new Playback(true).playing).toBe(true);
    p.seek(3);
    p.step(1);
    expect(p.t).toBe(0); // no contour: nothing to move along
  });

  it("tick: the first frame does not move; then real time, at most MAX_FRAME_STEP a frame", () => {
    const p = playing();
    expect(p.tick(1000)).toBe(0);
    const after16 = p.tick(1016);
    expect(after16).toBe(advanceTime(loop, 0, 0.016, 1, "time"));
    const stalled = p.tick(1016 + 5000); // a stalled tab: one capped step, no jump
    expect(stalled).toBe(advanceTime(loop, after16, MAX_FRAME_STEP, 1, "time"));
    expect(p.tick(1016 + 5000)).toBe(stalled); // same timestamp: dt = 0
    expect(p.tick(900)).toBe(stalled); // a clock that goes back does not move the point backwards
  });

  it("tick while paused holds the point, and resuming does not jump", () => {
    const p = playing();
    p.tick(0);
    const t = p.tick(50);
    p.pause();
    expect(p.tick(80)).toBe(t);
    expect(p.tick(5000)).toBe(t);
    p.play();
    expect(p.tick(9000)).toBe(t); // first frame after play: dt = 0
    expect(p.tick(9020)).toBe(advanceTime(loop, t, 0.02, 1, "time"));
  });

  it("play and pause restart the clock; playing again while playing does not", () => {
    const p = playing();
    p.tick(0);
    p.play(); // already playing
    const t = p.tick(40);
    expect(t).toBe(advanceTime(loop, 0, 0.04, 1, "time"));
    expect(p.toggle()).toBe(false);
    expect(p.toggle()).toBe(true);
    expect(p.tick(80)).toBe(t);
  });

  it("resetClock: after frames stopped (off screen), the next tick resumes without a jump", () => {
    const p = playing();
    p.tick(0);
    const t = p.tick(30);
    p.resetClock();
    expect(p.tick(60_000)).toBe(t);
    expect(p.playing).toBe(true);
  });

  it("step advances exactly dt, uncapped, with the speed and pacing set, playing or not", () => {
    const p = new Playback();
    p.rebase(loop);
    p.speed = 2.5;
    p.pacing = "length";
    let expected = 0;
    for (let k = 0; k < 90; k++) {
      expected = advanceTime(loop, expected, 1 / 30, 2.5, "length");
      expect(p.step(1 / 30)).toBe(expected);
    }
    p.step(3); // a recorder's big step is not clamped like a frame's
    expect(p.t).toBe(advanceTime(loop, expected, 3, 2.5, "length"));
    const lap = new Playback();
    lap.rebase(loop);
    lap.step(LAP_SECONDS / 4);
    expect(lap.t).toBeCloseTo(loop.period / 4, 9);
  });

  it("rebase keeps the phase of the lap when the contour changes", () => {
    const p = new Playback();
    p.rebase(loop);
    p.seek(loop.period * 0.3);
    p.rebase(bigger);
    expect(p.contour).toBe(bigger);
    expect(p.t).toBeCloseTo(bigger.period * 0.3, 9);
    p.rebase(loop);
    expect(p.t).toBeCloseTo(loop.period * 0.3, 9);
  });

  it("seek takes any t modulo the lap", () => {
    const p = new Playback();
    p.rebase(loop);
    p.seek(loop.period * 2.25);
    expect(p.t).toBeCloseTo(loop.period * 0.25, 9);
    p.seek(-loop.period * 0.25);
    expect(p.t).toBeCloseTo(loop.period * 0.75, 9);
  });
});
