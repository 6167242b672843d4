// A gallery tile's loop (src/gallery/loopLine.ts): the core's contour flattened finely enough for
// the tile, its random points, and the tracing point walked along it in time.

import { describe, expect, it } from "vitest";
import { DEFAULT_PARAMS, generate, generateTrack } from "../../src/core/index.ts";
import {
  MAX_TILE_RANDOM_POINTS,
  NoTrackError,
  pointAtFraction,
  tileLine,
  tileTransform,
} from "../../src/gallery/loopLine.ts";

const VIEWPORT = { width: 200, height: 150, dpr: 2 };

describe("tileLine", () => {
  it("is the seed's loop: closed, in time order, inside the tile, with its random points", () => {
    const params = { ...DEFAULT_PARAMS, randPointCount: 7 };
    const line = tileLine(params, "misty-heron-42", VIEWPORT);
    const { contour, randomPoints } = generate(params, "misty-heron-42");
    expect(line.period).toBe(contour.period);
    expect(line.count).toBeGreaterThan(50);
    expect([line.xy[0], line.xy[1]]).toEqual([line.xy[2 * line.count - 2], line.xy[2 * line.count - 1]]);
    for (let k = 1; k < line.count; k++) expect(line.t[k]).toBeGreaterThan(line.t[k - 1]);
    const p = contour.pointAt(line.t[17]);
    expect(line.xy[34]).toBeCloseTo(p.x, 9);
    expect([...line.random]).toEqual(randomPoints.flatMap((r) => [r.x, r.y]));
    const [a, d, e, f] = tileTransform(line, VIEWPORT);
    for (let k = 0; k < line.count; k++) {
      const x = a * line.xy[2 * k] + e;
      const y = d * line.xy[2 * k + 1] + f;
      expect(x >= 0 && x <= 400 && y >= 0 && y <= 300).toBe(true);
    }
  });

  it("caps the random points a tile shows, and copes with a loop of length 0", () => {
    const many = tileLine({ ...DEFAULT_PARAMS, randPointCount: 5000 }, "dots", VIEWPORT);
    expect(many.random.length).toBe(2 * MAX_TILE_RANDOM_POINTS);
    const still = tileLine(
      { ...DEFAULT_PARAMS, minX: 3, maxX: 3, minY: 4, maxY: 4, velThresh: 0, accThresh: 0 },
      "s",
      VIEWPORT,
    );
    const out = new Float64Array(2);
    pointAtFraction(still, 0.3, out);
    expect([...out]).toEqual([3, 4]);
  });
});

describe("pointAtFraction", () => {
  it("starts at the loop's start and follows the curve in time", () => {
    const line = tileLine(DEFAULT_PARAMS, "misty-heron-42", VIEWPORT);
    const { contour } = generate(DEFAULT_PARAMS, "misty-heron-42");
    const out = new Float64Array(2);
    pointAtFraction(line, 0, out);
    expect([...out]).toEqual([line.xy[0], line.xy[1]]);
    const size = Math.max(contour.bounds.maxX - contour.bounds.minX, contour.bounds.maxY - contour.bounds.minY);
    for (const u of [0.1, 0.37, 0.5, 0.99]) {
      pointAtFraction(line, u, out);
      const p = contour.pointAt(u * contour.period);
      // Within the flattening tolerance: well under a tile pixel.
      expect(Math.hypot(out[0] - p.x, out[1] - p.y)).toBeLessThan(size / 400);
    }
  });
});

describe("tileLine of a track", () => {
  it("is the seed's track (generateTrack): its centre line, edges w/2 either side, its start pose, framed whole", () => {
    const params = { ...DEFAULT_PARAMS, viaPointCount: 6 };
    const options = { width: 20, gap: 10 };
    const line = tileLine(params, "misty-heron-42", VIEWPORT, options);
    const { contour, track } = generateTrack(params, "misty-heron-42", options);
    expect(line.period).toBe(contour.period);
    expect(line.track!.start).toEqual(track.start);
    expect(line.track!.width).toBe(20);
    // The frame holds both edges: the loop's box grown by w/2.
    expect(line.bounds).toEqual({
      minX: contour.bounds.minX - 10,
      minY: contour.bounds.minY - 10,
      maxX: contour.bounds.maxX + 10,
      maxY: contour.bounds.maxY + 10,
    });
    const { left, right, centre, count } = line.track!.edges;
    expect(count).toBeGreaterThanOrEqual(256);
    for (let k = 0; k < count; k++) {
      const dl = Math.hypot(left[2 * k] - centre[2 * k], left[2 * k + 1] - centre[2 * k + 1]);
      const dr = Math.hypot(right[2 * k] - centre[2 * k], right[2 * k + 1] - centre[2 * k + 1]);
      expect(dl).toBeCloseTo(10, 9);
      expect(dr).toBeCloseTo(10, 9);
    }
  });

  it("throws NoTrackError with the core's sentence when the seed has no valid track", () => {
    const params = { ...DEFAULT_PARAMS, viaPointCount: 3 };
    expect(() => tileLine(params, "misty-heron-42", VIEWPORT, { width: 1, gap: 0, kmax: 1e-6 })).toThrow(NoTrackError);
    expect(() => tileLine(params, "misty-heron-42", VIEWPORT, { width: 1, gap: 0, kmax: 1e-6 })).toThrow(
      /^no valid track for seed "misty-heron-42" in 1000 attempts: /,
    );
  });
});
