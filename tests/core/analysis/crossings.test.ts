// The self-intersection count: the grid-and-refine count against a brute-force O(N²) test of
// every pair of edges on the same polyline, against a much finer flattening, and on loops whose
// count is known by construction (crossings and touches at via points, a figure eight, a lens),
// and beside stalls and cusps, where the loop can make a loop of its own far smaller than the
// rest: against counts checked with shapely and exact rational arithmetic, and against a
// reference sampled densely in time around the stall.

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

/**
 * Crossings of a reference polyline: a flattening at 1e-7 × the loop's size, with 4 000 more
 * points either side of via point j, evenly spaced in time from 2e-5 to 0.01 of it (where a
 * stall's small loop lies), counted pair by pair through the grid by the chord rule alone.
 */
function stallReference(contour: Contour, j: number): number {
  const b = contour.bounds;
  const line = flattenContour(contour, 1e-7 * Math.max(b.maxX - b.minX, b.maxY - b.minY), 2e7);
  const P = contour.period;
  const times: number[] = [];
  for (let q = 0; q < line.count - 1; q++) times.push(line.t[q]);
  const dense = new Set<number>();
  // From 2e-5 on: nearer a cusp's tip its two branches are within rounding of each other.
  for (let q = 8; q <= 4000; q++) {
    for (const t of [j * contour.stepSize + q * 2.5e-6, j * contour.stepSize - q * 2.5e-6]) {
      const wrapped = ((t % P) + P) % P;
      dense.add(wrapped);
      times.push(wrapped);
    }
  }
  times.sort((u, v) => u - v);
  const x: number[] = [];
  const y: number[] = [];
  let at = 0;
  for (const t of times) {
    let px: number, py: number;
    if (dense.has(t)) ({ x: px, y: py } = contour.pointAt(t));
    else {
      while (line.t[at] !== t) at++;
      [px, py] = [line.xy[2 * at], line.xy[2 * at + 1]];
    }
    if (x.length > 0 && x[x.length - 1] === px && y[y.length - 1] === py) continue;
    x.push(px);
    y.push(py);
  }
  const M = x.length;
  const [xs, ys] = [Float64Array.from(x), Float64Array.from(y)];
  let count = 0;
  new EdgeGrid(xs, ys, M, new Float64Array(M)).forEachPair(null, (a, q) => {
    if (q !== a + 1 && !(a === 0 && q === M - 1) && edgesCross(xs, ys, M, a, q)) count++;
    return false;
  });
  return count;
}

describe("self-intersections beside stalls and cusps", () => {
  it("count the small loop at the near-stall of client-x5 (n = 8, T = 3): 34, not 33", () => {
    const contour = generate({ viaPointCount: 8, stepSize: 3 }, "client-x5").contour;
    expect(contourStats(contour).selfIntersections).toBe(34);
    // The crossing found by shapely at about (569.0245, 376.0688) is one of the counted pairs:
    // the two branches there meet at about 3e-3 radian, each with the speed in the hundreds of
    // its acceleration (all along the path), which the old turn bound took for turning.
    const c = polylineOf(contour);
    let found = 0;
    for (let a = 0; a < c.count; a++) {
      if (Math.abs(c.x[a] - 569.0245) > 0.01 || Math.abs(c.y[a] - 376.0688) > 0.01) continue;
      for (let q = a + 2; q < c.count; q++) {
        if (Math.abs(c.x[q] - 569.0245) > 0.01 || Math.abs(c.y[q] - 376.0688) > 0.01) continue;
        if (countsAsCrossing(c, a, q)) found++;
      }
    }
    expect(found).toBe(1);
    expect(stallReference(contour, 6)).toBe(34);
  });

  it("match the counts checked with shapely and exact arithmetic, beside stalls and cusps", () => {
    // From the dev check (docs in the crossing fix's report): via point j's velocity set to
    // about 1e-4 (a loop 1e-3 long beside it, or one 4e-6 long and 1e-8 wide) or to 0 (a cusp,
    // with a crossing 2e-5 from its tip, or none).
    const cases: [ViaPoint[], number, number, number][] = [
      [
        [
          { x: 686, y: 565, vx: -206, vy: -385, ax: 20, ay: 33 },
          { x: 583, y: 302, vx: 23, vy: 301, ax: -39, ay: -64 },
          { x: 108, y: 566, vx: -483, vy: 266, ax: -26, ay: -38 },
          { x: 433, y: 536, vx: 8.320056583404053e-5, vy: -9.276377605983844e-5, ax: 73, ay: -22 },
          { x: 547, y: 140, vx: -134, vy: -252, ax: -76, ay: 22 },
          { x: 617, y: 468, vx: 248, vy: -134, ax: -68, ay: -75 },
        ],
        10,
        3,
        20,
      ],
      [
        [
          { x: 113, y: 186, vx: -476, vy: -463, ax: 37, ay: -38 },
          { x: 496, y: 205, vx: -118, vy: 220, ax: -68, ay: -59 },
          { x: 210, y: 328, vx: 204, vy: -479, ax: 33, ay: 32 },
          { x: 127, y: 444, vx: -52, vy: -111, ax: 97, ay: 31 },
          { x: 114, y: 422, vx: -368, vy: -265, ax: 97, ay: 87 },
          { x: 672, y: 11, vx: -1.1264792560764736e-5, vy: 7.058682244626218e-5, ax: -78, ay: -67 },
        ],
        1,
        5,
        9,
      ],
      [
        [
          { x: 89, y: 338, vx: 429, vy: 189, ax: 78, ay: 38 },
          { x: 459, y: 144, vx: 464, vy: 14, ax: 97, ay: 49 },
          { x: 604, y: 421, vx: -208, vy: -81, ax: -77, ay: 29 },
          { x: 613, y: 29, vx: -451, vy: 140, ax: 72, ay: -17 },
          { x: 86, y: 243, vx: 0, vy: 194, ax: -35, ay: 65 },
          { x: 676, y: 33, vx: 0, vy: 0, ax: 5, ay: -23 },
          { x: 452, y: 546, vx: 289, vy: 349, ax: -45, ay: 13 },
          { x: 240, y: 393, vx: 348, vy: -132, ax: 71, ay: -42 },
        ],
        1,
        5,
        6,
      ],
      [
        [
          { x: 286, y: 511, vx: 0, vy: 0, ax: 48, ay: -51 },
          { x: 626, y: 439, vx: 0, vy: 0, ax: -86, ay: 67 },
          { x: 539, y: 37, vx: 0, vy: 0, ax: -44, ay: 46 },
        ],
        10,
        2,
        2,
      ],
    ];
    for (const [via, T, j, expected] of cases) {
      const contour = buildContour(via, T);
      expect(crossings(contour), `stall at via point ${j}`).toBe(expected);
      // The reference holds beside a near-stall; at an exact cusp's tip its branches are within
      // rounding of each other, and the count there was checked in exact arithmetic.
      if (via[j].vx !== 0 || via[j].vy !== 0) {
        expect(stallReference(contour, j), `stall at via point ${j}`).toBe(expected);
      }
    }
  }, 60_000);
});
