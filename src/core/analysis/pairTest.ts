// One pair of edges of the polyline that crossings.ts counts on, tested (the header there says
// why): whether it counts as a crossing, and whether it is settled or its edges are to be cut.

import type { ContourData } from "../contour/contourData.ts";
import { edgesCross } from "./edgeRule.ts";
import { edgeTurn, type LoopPolyline } from "./loopPolyline.ts";

/** Nor is an edge cut once shorter than this many slacks (see cuttable). */
const SHORTEST = 256;

/** The polyline the count is made on, with each edge's chord error bound and turn bound. */
export interface CrossingPolyline {
  readonly count: number;
  readonly x: Float64Array;
  readonly y: Float64Array;
  readonly error: Float64Array;
  /** A bound on |sin| of the angle between the arc's tangents and its chord (loopPolyline.ts). */
  readonly turn: Float64Array;
}

/** |sin θ| of the angle between the chords of edges a and b. */
export function sine(c: CrossingPolyline, a: number, b: number): number {
  const { x, y, count: M } = c;
  const a1 = a + 1 < M ? a + 1 : 0;
  const b1 = b + 1 < M ? b + 1 : 0;
  const ux = x[a1] - x[a],
    uy = y[a1] - y[a],
    vx = x[b1] - x[b],
    vy = y[b1] - y[b];
  const la = Math.sqrt(ux * ux + uy * uy);
  const lb = Math.sqrt(vx * vx + vy * vy);
  return Math.abs(ux * vy - uy * vx) / (la * lb);
}

/** The squared distance from (px, py) to the segment a → b. */
function pointToSegment2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let u = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  u = u < 0 ? 0 : u > 1 ? 1 : u;
  const ex = px - (ax + u * dx);
  const ey = py - (ay + u * dy);
  return ex * ex + ey * ey;
}

/** What a round works on and records. */
export interface Round {
  readonly c: CrossingPolyline;
  /** c's turn bounds are found when first needed (NaN until then), from these. */
  readonly data: ContourData;
  readonly p: LoopPolyline;
  readonly slack: number;
  readonly floor: number;
  /** Edges of unsettled pairs, to cut (those above the floor). */
  readonly marked: Uint8Array;
  /** Crossing pairs, as a·M + b. */
  readonly found: number[];
}

/**
 * Whether an unsettled edge is cut again: while its error is above the floor and it is long
 * against the slack (its turn bound holds 2·slack/length: a shorter edge could no longer be
 * transversal to anything, and a crossing found on its parent would be lost).
 */
function cuttable(r: Round, k: number): boolean {
  if (!(r.c.error[k] > r.floor)) return false;
  const { x, y, count: M } = r.c;
  const k1 = k + 1 < M ? k + 1 : 0;
  const dx = x[k1] - x[k];
  const dy = y[k1] - y[k];
  return dx * dx + dy * dy > SHORTEST * SHORTEST * r.slack * r.slack;
}

/** Edge k's turn bound, found now if not yet known. */
function turnOf(r: Round, k: number): number {
  const turn = r.c.turn;
  let t = turn[k];
  if (t !== t) t = turn[k] = edgeTurn(r.data, r.p, k);
  return t;
}

/**
 * testPair's first test from one side: whether edge b's box is apart from the box
 * [minX, maxX] × [minY, maxY] of the other edge, whose error is e, by the tubes' reach (the
 * same sums as there, in either order, so the same answer).
 */
export function boxesApart(
  r: Round,
  minX: number,
  maxX: number,
  minY: number,
  maxY: number,
  e: number,
  b: number,
): boolean {
  const { x, y, count: M, error } = r.c;
  const b1 = b + 1 < M ? b + 1 : 0;
  const cx = x[b],
    dx = x[b1],
    cy = y[b],
    dy = y[b1];
  const near = e + error[b] + 2 * r.slack;
  return (
    minX - near > Math.max(cx, dx) ||
    Math.min(cx, dx) - near > maxX ||
    minY - near > Math.max(cy, dy) ||
    Math.min(cy, dy) - near > maxY
  );
}

/** Tests one pair a < b: records it if it counts, marks its edges if it is unsettled. */
export function testPair(r: Round, a: number, b: number): void {
  const { x, y, count: M, error } = r.c;
  if (b === a + 1 || (a === 0 && b === M - 1)) return;
  const a1 = a + 1 < M ? a + 1 : 0;
  const b1 = b + 1 < M ? b + 1 : 0;
  const ax = x[a],
    ay = y[a],
    bx = x[a1],
    by = y[a1];
  const cx = x[b],
    cy = y[b],
    dx = x[b1],
    dy = y[b1];
  const near = error[a] + error[b] + 2 * r.slack;
  // Tubes whose boxes are apart cannot meet: most pairs end here.
  if (
    Math.min(ax, bx) - near > Math.max(cx, dx) ||
    Math.min(cx, dx) - near > Math.max(ax, bx) ||
    Math.min(ay, by) - near > Math.max(cy, dy) ||
    Math.min(cy, dy) - near > Math.max(ay, by)
  ) {
    return;
  }
  const crosses = edgesCross(x, y, M, a, b);
  const counts = crosses && sine(r.c, a, b) > turnOf(r, a) + turnOf(r, b);
  if (counts) r.found.push(a * M + b);
  if (!crosses) {
    // The least of the four distances: the root of the least square, as √ is monotone.
    const distance = Math.sqrt(
      Math.min(
        pointToSegment2(ax, ay, cx, cy, dx, dy),
        pointToSegment2(bx, by, cx, cy, dx, dy),
        pointToSegment2(cx, cy, ax, ay, bx, by),
        pointToSegment2(dx, dy, ax, ay, bx, by),
      ),
    );
    if (distance > near) return;
  } else if (counts) {
    // Settled when every endpoint is clear of the other's tube.
    const la = Math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
    const lb = Math.sqrt((dx - cx) * (dx - cx) + (dy - cy) * (dy - cy));
    if (
      Math.abs((dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)) > near * lb &&
      Math.abs((dx - cx) * (by - cy) - (dy - cy) * (bx - cx)) > near * lb &&
      Math.abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) > near * la &&
      Math.abs((bx - ax) * (dy - ay) - (by - ay) * (dx - ax)) > near * la
    ) {
      return;
    }
  }
  if (cuttable(r, a)) r.marked[a] = 1;
  if (cuttable(r, b)) r.marked[b] = 1;
}
