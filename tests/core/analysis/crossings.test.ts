// The self-intersection count: the grid-and-refine count against a brute-force O(N²) test of
// every pair of edges on the same polyline, against a much finer flattening, and on loops whose
// count is known by construction (crossings and touches at via points, a figure eight, a lens).

import { describe, expect, it } from "vitest";
import {
  buildContour,
  contourStats,
  drawViaPoints,
  generate,
  flattenContour,
  type Contour,
  type ViaPoint,
} from "../../../src/core/index.ts";
import { checkContour } from "../../../src/core/contour/contourData.ts";
import {
  countSelfCrossings,
  countsAsCrossing,
  crossingPolyline,
  edgesCross,
  type CrossingPolyline,
} from "../../../src/core/analysis/crossings.ts";
import { EdgeGrid } from "../../../src/core/analysis/edgeGrid.ts";

/** Every pair of edges not sharing a vertex, one by one (a box test first, to keep it quick). */
function bruteForce(c: CrossingPolyline): number {
  const { x, y, count: M } = c;
  let count = 0;
  for (let a = 0; a < M; a++) {
    const a1 = (a + 1) % M;
    const [minX, maxX, minY, maxY] = [
      Math.min(x[a], x[a1]),
      Math.max(x[a], x[a1]),
      Math.min(y[a], y[a1]),
      Math.max(y[a], y[a1]),
    ];
    for (let b = a + 2; b < M; b++) {
      if (a === 0 && b === M - 1) continue;
      const b1 = (b + 1) % M;
      if (Math.max(x[b], x[b1]) < minX || Math.min(x[b], x[b1]) > maxX) continue;
      if (Math.max(y[b], y[b1]) < minY || Math.min(y[b], y[b1]) > maxY) continue;
      if (countsAsCrossing(c, a, b)) count++;
    }
  }
  return count;
}

const LOOPS = Number(process.env.CROSSING_LOOPS ?? 500);
const crossings = (contour: Contour) => countSelfCrossings(checkContour(contour));
const polylineOf = (contour: Contour) => crossingPolyline(checkContour(contour));

/** Crossings of a plain flattening at `relative` × the loop's size, pair by pair through the grid. */
function referenceCount(contour: Contour, relative: number): number {
  const b = contour.bounds;
  const line = flattenContour(contour, relative * Math.max(b.maxX - b.minX, b.maxY - b.minY), 2e7);
  const M = line.count - 1; // the last point repeats the first
  const x = Float64Array.from({ length: M }, (_, q) => line.xy[2 * q]);
  const y = Float64Array.from({ length: M }, (_, q) => line.xy[2 * q + 1]);
  let count = 0;
  new EdgeGrid(x, y, M, new Float64Array(M)).forEachPair(null, (a, q) => {
    if (q !== a + 1 && !(a === 0 && q === M - 1) && edgesCross(x, y, M, a, q)) count++;
    return false;
  });
  return count;
}

/** The loop's via points with via point j moved onto via point i: a crossing (or touch) at a joint. */
function jointLoop(k: number): Contour {
  const n = 3 + (k % 5);
  const via = drawViaPoints({ viaPointCount: n, velThresh: 300 }, `joint-${k}`).map((p) => ({ ...p }));
  const j = 1 + (k % (n - 1));
  via[j].x = via[0].x;
  via[j].y = via[0].y;
  return buildContour(via, 10);
}

describe("self-intersections", () => {
  it("match a brute-force test of every pair on the same polyline, for 500 loops", () => {
    for (let k = 0; k < LOOPS; k++) {
      let contour: Contour;
      if (k % 5 === 4) contour = jointLoop(k);
      else {
        const n = 1 + (k % 7);
        contour = generate(
          {
            viaPointCount: n,
            stepSize: [10, 1, 0.2, 50][k % 4],
            velThresh: [500, 0, 40, 500, 2000][k % 5],
            accThresh: [100, 0, 100, 500][(k >> 2) % 4],
          },
          `crossings-${k}`,
        ).contour;
      }
      const c = polylineOf(contour);
      expect(crossings(contour), `loop ${k}`).toBe(bruteForce(c));
    }
  }, 120_000);

  it("match a flattening 1000 times finer, counted pair by pair", () => {
    for (let k = 0; k < 30; k++) {
      const contour = generate({ viaPointCount: 2 + (k % 5) }, `reference-${k}`).contour;
      expect(crossings(contour), `loop ${k}`).toBe(referenceCount(contour, 1e-7));
    }
  });

  it("are 0 for a simple loop and 1 for a figure eight crossing at a via point", () => {
    const circle = [0, 1, 2, 3].map((q) => {
      const [c, s] = [Math.round(Math.cos((q * Math.PI) / 2)), Math.round(Math.sin((q * Math.PI) / 2))];
      return { x: 100 * c, y: 100 * s, vx: -100 * s, vy: 100 * c, ax: -100 * c, ay: -100 * s };
    });
    expect(crossings(buildContour(circle, Math.PI / 2))).toBe(0);
    const eight: ViaPoint[] = [
      { x: 0, y: 0, vx: 100, vy: 100, ax: 0, ay: 0 },
      { x: 100, y: 0, vx: 0, vy: -100, ax: -50, ay: 0 },
      { x: 0, y: 0, vx: -100, vy: 100, ax: 0, ay: 0 },
      { x: -100, y: 0, vx: 0, vy: -100, ax: 50, ay: 0 },
    ];
    const contour = buildContour(eight, 2);
    expect(crossings(contour)).toBe(1);
    expect(contourStats(contour).selfIntersections).toBe(1);
  });

  it("count a crossing at a via point once: as when the via point is moved a little off it", () => {
    for (let k = 0; k < 40; k++) {
      const exact = jointLoop(k);
      const b = exact.bounds;
      const nudge = 1e-6 * Math.max(b.maxX - b.minX, b.maxY - b.minY);
      const via = exact.viaPoints.map((p) => ({ ...p }));
      const j = 1 + (k % (via.length - 1));
      via[j].x += nudge;
      via[j].y += 0.5 * nudge;
      expect(crossings(exact), `loop ${k}`).toBe(crossings(buildContour(via, exact.stepSize)));
      expect(crossings(exact), `loop ${k}`).toBe(bruteForce(polylineOf(exact)));
    }
  });

  it("resolve near-tangent crossings at a via point as a flattening 1000 times finer does", () => {
    // Two loops through A = (0, 0) at velocity (V, 0), tilted against each other by a small angle.
    const R = 50;
    const V = 100;
    const Ac = (V * V) / R;
    const circles = (tilt: number): ViaPoint[] => [
      { x: 0, y: 0, vx: V, vy: 0, ax: 0, ay: Ac },
      { x: R, y: R, vx: 0, vy: V, ax: -Ac, ay: 0 },
      { x: 0, y: 2 * R, vx: -V, vy: 0, ax: 0, ay: -Ac },
      { x: -R, y: R, vx: 0, vy: -V, ax: Ac, ay: 0 },
      { x: 0, y: 0, vx: V, vy: tilt * V, ax: 0, ay: -Ac },
      { x: R, y: -R, vx: 0, vy: -V, ax: -Ac, ay: 0 },
      { x: 0, y: -2 * R, vx: -V, vy: 0, ax: 0, ay: Ac },
      { x: -R, y: -R, vx: 0, vy: V, ax: Ac, ay: 0 },
    ];
    for (const tilt of [0.05, 0.01, -0.01, 0.003]) {
      const contour = buildContour(circles(tilt), (Math.PI * R) / (2 * V));
      expect(crossings(contour), `tilt ${tilt}`).toBe(referenceCount(contour, 1e-8));
    }
  });

  it("do not count a loop running along a line and back, or a contour of length 0", () => {
    expect(crossings(generate({ viaPointCount: 1, velThresh: 0 }, "line").contour)).toBe(0);
    const still = generate({ minX: 5, maxX: 5, minY: 7, maxY: 7, velThresh: 0, accThresh: 0 }, "still").contour;
    expect(crossings(still)).toBe(0);
  });
});
