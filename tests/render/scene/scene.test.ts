// src/render/scene/scene.ts: the binary search from a time to a polyline point, and the prepared scene.

import { describe, expect, it } from "vitest";
import { generate, type Polyline } from "../../../src/core/index.ts";
import { indexAtTime, prepareScene } from "../../../src/render/index.ts";

function line(times: number[]): Polyline {
  return { count: times.length, t: Float64Array.from(times), xy: new Float64Array(2 * times.length) };
}

describe("indexAtTime", () => {
  const l = line([0, 1, 2.5, 4, 10]);

  it("is the last point with t ≤ time", () => {
    expect(indexAtTime(l, 0)).toBe(0);
    expect(indexAtTime(l, 0.999)).toBe(0);
    expect(indexAtTime(l, 1)).toBe(1);
    expect(indexAtTime(l, 2.4)).toBe(1);
    expect(indexAtTime(l, 2.5)).toBe(2);
    expect(indexAtTime(l, 9.99)).toBe(3);
  });

  it("gives the first point before the start and the last at or after the end", () => {
    expect(indexAtTime(l, -5)).toBe(0);
    expect(indexAtTime(l, 10)).toBe(4);
    expect(indexAtTime(l, 1e9)).toBe(4);
  });

  it("agrees with a linear scan on every point and between points of a real polyline", () => {
    const scene = prepareScene(generate({ viaPointCount: 7 }, "scene-search-1"));
    const p = scene.polyline(0.5);
    const scan = (time: number) => {
      let last = 0;
      for (let k = 0; k < p.count; k++) if (p.t[k] <= time) last = k;
      return last;
    };
    for (let k = 0; k < p.count; k++) {
      expect(indexAtTime(p, p.t[k])).toBe(scan(p.t[k]));
      if (k + 1 < p.count) expect(indexAtTime(p, (p.t[k] + p.t[k + 1]) / 2)).toBe(scan((p.t[k] + p.t[k + 1]) / 2));
    }
  });

  it("handles a polyline of two points", () => {
    const two = line([0, 1]);
    expect(indexAtTime(two, 0.5)).toBe(0);
    expect(indexAtTime(two, 1)).toBe(1);
  });
});

describe("prepareScene", () => {
  it("marks where each segment starts on the polyline and reuses polylines within a factor of two", () => {
    const scene = prepareScene(generate({ viaPointCount: 4, stepSize: 2 }, "scene-segments-2"));
    const p = scene.polyline(0.3);
    expect(scene.polyline(0.3 * 1.2)).toBe(p);
    const { segmentStart } = p;
    expect(segmentStart.length).toBe(5);
    expect(segmentStart[0]).toBe(0);
    expect(segmentStart[4]).toBe(p.count - 1);
    for (let i = 1; i < 4; i++) {
      expect(p.t[segmentStart[i]]).toBeGreaterThanOrEqual(i * 2);
      expect(p.t[segmentStart[i] - 1]).toBeLessThan(i * 2);
    }
    expect(scene.via.length).toBe(8);
    expect(scene.meanSpeed).toBeCloseTo(scene.contour.length / scene.contour.period, 12);
  });
});
