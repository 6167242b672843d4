import { describe, expect, it } from "vitest";
import { wheelZoomFactor } from "../../../src/app/pointer/panZoom.ts";
import { DoubleTap } from "../../../src/app/pointer/tools.ts";

describe("wheelZoomFactor", () => {
  it("zooms in on scrolling up, out on scrolling down, and pinches faster", () => {
    expect(wheelZoomFactor(-100, 0, false)).toBeGreaterThan(1);
    expect(wheelZoomFactor(100, 0, false)).toBeLessThan(1);
    expect(wheelZoomFactor(100, 0, false) * wheelZoomFactor(-100, 0, false)).toBeCloseTo(1, 12);
    expect(wheelZoomFactor(-10, 0, true)).toBeGreaterThan(wheelZoomFactor(-10, 0, false));
    expect(wheelZoomFactor(-1, 1, false)).toBeCloseTo(wheelZoomFactor(-16, 0, false), 12);
  });
});

describe("DoubleTap", () => {
  const at = (x: number, y: number, time: number) => ({ x, y, time });
  it("tells two quick taps in one place", () => {
    const taps = new DoubleTap();
    taps.pointerDown(1, at(100, 100, 0));
    expect(taps.pointerUp(1, at(101, 100, 80))).toBe(false);
    taps.pointerDown(2, at(104, 102, 200));
    expect(taps.pointerUp(2, at(104, 102, 260))).toBe(true);
    // A third tap starts over.
    taps.pointerDown(3, at(104, 102, 330));
    expect(taps.pointerUp(3, at(104, 102, 380))).toBe(false);
  });
  it("is not fooled by slow taps, drags, taps far apart, pinches or cancels", () => {
    const slow = new DoubleTap();
    slow.pointerDown(1, at(0, 0, 0));
    slow.pointerUp(1, at(0, 0, 50));
    slow.pointerDown(2, at(0, 0, 600));
    expect(slow.pointerUp(2, at(0, 0, 650))).toBe(false);

    const drag = new DoubleTap();
    drag.pointerDown(1, at(0, 0, 0));
    drag.pointerUp(1, at(0, 0, 50));
    drag.pointerDown(2, at(0, 0, 100));
    expect(drag.pointerUp(2, at(40, 0, 150))).toBe(false);

    const far = new DoubleTap();
    far.pointerDown(1, at(0, 0, 0));
    far.pointerUp(1, at(0, 0, 50));
    far.pointerDown(2, at(100, 0, 100));
    expect(far.pointerUp(2, at(100, 0, 150))).toBe(false);

    const pinch = new DoubleTap();
    pinch.pointerDown(1, at(0, 0, 0));
    pinch.pointerDown(2, at(50, 0, 10));
    expect(pinch.pointerUp(1, at(0, 0, 60))).toBe(false);
    expect(pinch.pointerUp(2, at(50, 0, 70))).toBe(false);
    pinch.pointerDown(3, at(50, 0, 120));
    expect(pinch.pointerUp(3, at(50, 0, 160))).toBe(false);

    const cancel = new DoubleTap();
    cancel.pointerDown(1, at(0, 0, 0));
    cancel.pointerUp(1, at(0, 0, 50));
    cancel.pointerDown(2, at(0, 0, 100));
    expect(cancel.pointerUp(2, at(0, 0, 150), true)).toBe(false);
  });
});
