import { describe, expect, it } from "vitest";
import { buildContour, drawViaPoints, flattenContour, generate } from "../../../src/core/index.ts";
import { changedSegments, reflatten } from "../../../src/render/scene/reflatten.ts";
import { prepareScene } from "../../../src/render/scene/scene.ts";

describe("reflatten: an edited loop's polyline from the one before", () => {
  it("equals a fresh flattenContour to the bit, for edits anywhere, the wrap included", () => {
    for (const [n, seed] of [
      [1, "a"],
      [2, "b"],
      [5, "c"],
      [40, "d"],
    ] as const) {
      const via = drawViaPoints({ viaPointCount: n }, seed);
      const T = 3.5;
      const before = buildContour(via, T);
      for (const index of new Set([0, Math.floor(n / 2), n - 1])) {
        const edited = via.slice();
        edited[index] = { ...via[index], x: via[index].x + 37.25, vy: via[index].vy - 11 };
        const after = buildContour(edited, T);
        const tolerance = 0.7;
        const scene = prepareScene(generate({ viaPointCount: n, stepSize: T }, seed, via));
        const base = scene.polyline(tolerance);
        const changed = changedSegments(before, after)!;
        expect([...changed].filter(Boolean).length).toBe(Math.min(n, 2));
        const rebuilt = reflatten(base, after, base.tolerance, changed, 1e7)!;
        const fresh = flattenContour(after, base.tolerance);
        expect(rebuilt.count).toBe(fresh.count);
        expect(Buffer.from(rebuilt.xy.buffer, rebuilt.xy.byteOffset, 16 * rebuilt.count)).toEqual(
          Buffer.from(fresh.xy.buffer, fresh.xy.byteOffset, 16 * fresh.count),
        );
        expect(Array.from(rebuilt.t)).toEqual(Array.from(fresh.t));
      }
    }
  });

  it("is what a scene prepared from the one before gives", () => {
    const via = drawViaPoints({ viaPointCount: 12 }, "scene");
    const first = prepareScene(generate({ viaPointCount: 12 }, "scene", via));
    const line = first.polyline(0.5);
    const edited = via.slice();
    edited[3] = { ...via[3], y: via[3].y - 80 };
    const next = prepareScene(generate({ viaPointCount: 12 }, "scene", edited), first);
    const fresh = flattenContour(next.contour, line.tolerance);
    expect(Array.from(next.polyline(0.5).xy)).toEqual(Array.from(fresh.xy));
  });

  it("refuses contours of another count or step", () => {
    const a = buildContour(drawViaPoints({ viaPointCount: 4 }, "x"), 2);
    expect(changedSegments(a, buildContour(drawViaPoints({ viaPointCount: 5 }, "x"), 2))).toBeNull();
    expect(changedSegments(a, buildContour(drawViaPoints({ viaPointCount: 4 }, "x"), 3))).toBeNull();
  });
});
