// How many times the loop crosses itself, counted on a polyline refined until its crossings are
// the curve's.
//
// What counts, on the polyline: vertices P_0 … P_{M−1} (no two consecutive ones equal), edges
// e_k = P_k → P_{k+1 mod M}; edges that share a vertex in the cycle are never compared. Two
// others meet either properly (each has its ends strictly on both sides of the other's line:
// one crossing) or at a contact, a vertex lying on the other edge or on another vertex, which
// happens at via points (two via points at one place, or one on another segment). A contact is
// owned by the pair of edges that start there, so it is decided once, by the order of the
// directions around it: it is a crossing if the other branch's two neighbouring points lie on
// either side of this branch's path through it, and a touch (not counted) if on one side or
// along it. Every orientation is exact (predicates.ts): the count is a property of the
// polyline's doubles, the same in every engine. A proper crossing also has to be transversal
// (below): a loop running along itself (a stretch retraced) has chords that cross by rounding.
//
// Why it is the curve's count: each edge's arc lies within e_k = h²·max|P''|/8 of its chord (the
// flattening bound), so chords farther apart than e_a + e_b hold disjoint arcs. A close pair is
// settled when its chords cross with every endpoint more than e_a + e_b from the other chord's
// line, and are transversal, |sin θ| > τ_a + τ_b, τ a bound on |sin| of the angle between an
// arc's tangents and its chord (loopPolyline.ts's chordTurn, from the parts of P'' across and
// along the chord, so that a near-stall's acceleration along the path does not count as turning):
// then each arc runs from one side of the other's tube to the other, so the arcs meet, and arcs
// with disjoint cones of tangents meet at most once, as the chords do. Every other close pair is
// unsettled: its edges are cut in four (errors fall 16-fold) and looked at again, until settled
// or below FLOOR_TOLERANCE. Near-tangent crossings (down to about 1e-3 radian) and near misses
// settle in a few rounds; what cannot (an exact tangency, a crossing within rounding of a
// vertex, a cusp's two branches) is decided by the rule above on the polyline at the floor.
//
// Cost: the first round finds the close pairs of the first flattening with a uniform grid
// (edgeGrid.ts), with tubes 1.5 times as wide; they are remembered, and a later round with few
// new edges tests each only against the descendants of its root's partners (descendants stay
// within 1.25 times their root's tube), passing over a partner whose descendants' box is apart
// from it; one with many goes through a new grid (each edge's cells found once, kept). Expected
// O(N + K) a round for N edges and K close pairs, as a flattened loop's edges are spread out. An
// edge's turn bound is found the first time a crossing pair needs it (pairTest.ts), as many
// edges are in none (at n = 100, 8 000 bounds instead of 17 200).

import type { ContourData } from "../contour/contourData.ts";
import { EdgeGrid } from "./edgeGrid.ts";
import {
  cutEdges,
  edgeErrorsAfterCut,
  edgeTurn,
  edgeTurnsAfterCut,
  flattenLoopWithErrors,
  type LoopPolyline,
} from "./loopPolyline.ts";
import { edgesCross } from "./edgeRule.ts";
import { boxesApart, sine, testPair, type CrossingPolyline, type Round } from "./pairTest.ts";

export { edgesCross, type CrossingPolyline };

/** First flattening, relative to the loop's size: coarse, as close pairs are refined anyway. */
const INITIAL_TOLERANCE = 1e-4;
/**
 * Unsettled edges are cut until their error bound is below this many times the rounding slack
 * of the vertices (refine's `slack`, 1e-12 of the largest coordinate): below it the tubes are
 * the slack's, and cutting further changes nothing. A floor well above rounding (it was 1e-9 of
 * the loop's size) leaves whole features unseen: beside a near-stall the loop can make a loop of
 * its own 4e-6 long and 1e-8 wide (measured, at speed 7e-5), and two branches crossing at a small
 * angle there stay within each other's tubes.
 */
const FLOOR_SLACKS = 4;
/** Beyond this many the loop is a scribble: counting stops (and the pairs list stays small). */
export const MAX_CROSSINGS = 100_000;
/** A safety net: the floor ends refinement within 6 rounds. */
const MAX_ROUNDS = 16;
/** Root pairs are found with tubes this much wider, so that they hold every descendant pair. */
const ROOT_REACH = 1.5;

/** |sin θ| of edges a and b above what their arcs can turn away from their chords. */
function transversal(c: CrossingPolyline, a: number, b: number): boolean {
  return sine(c, a, b) > c.turn[a] + c.turn[b];
}

/**
 * Whether edges a and b (not sharing a vertex) count as a crossing: their chords cross by the
 * rule in the header, and they are transversal. The count is this over all such pairs.
 */
export function countsAsCrossing(c: CrossingPolyline, a: number, b: number): boolean {
  return edgesCross(c.x, c.y, c.count, a, b) && transversal(c, a, b);
}

/** Roots that came within ROOT_REACH tubes of each other, as adjacency lists (compressed rows). */
interface RootPairs {
  readonly start: Int32Array;
  readonly partner: Int32Array;
}

/** The first round: every pair of the first flattening through the grid; returns the root pairs. */
function firstRound(r: Round): RootPairs {
  const { x, y, count: M, error } = r.c;
  const reach = error.map((e) => ROOT_REACH * e + r.slack);
  let pairs = new Int32Array(4 * M + 64); // a, b, a, b, …
  let filled = 0;
  const degree = new Int32Array(M + 1);
  const grid = new EdgeGrid(x, y, M, reach);
  search: for (let a = 0; a < M; a++) {
    const count = grid.partnersOf(a, null);
    const partners = grid.partners;
    const a1 = a + 1 < M ? a + 1 : 0;
    const minXa = Math.min(x[a], x[a1]),
      maxXa = Math.max(x[a], x[a1]),
      minYa = Math.min(y[a], y[a1]),
      maxYa = Math.max(y[a], y[a1]),
      ea = error[a];
    for (let q = 0; q < count; q++) {
      const b = partners[q]; // above a
      // Boxes apart by the root reach are apart by testPair's narrower one too (the same sum,
      // widened, and rounding is monotone): such a pair is neither tested nor kept.
      const near = ROOT_REACH * (ea + error[b]) + 2 * r.slack;
      const b1 = b + 1 < M ? b + 1 : 0;
      if (
        minXa - near > Math.max(x[b], x[b1]) ||
        Math.min(x[b], x[b1]) - near > maxXa ||
        minYa - near > Math.max(y[b], y[b1]) ||
        Math.min(y[b], y[b1]) - near > maxYa
      ) {
        continue;
      }
      if (!boxesApart(r, minXa, maxXa, minYa, maxYa, ea, b)) testPair(r, a, b);
      if (r.found.length > MAX_CROSSINGS || filled > 16 * MAX_CROSSINGS) break search;
      if (filled === pairs.length) {
        const bigger = new Int32Array(2 * filled);
        bigger.set(pairs);
        pairs = bigger;
      }
      pairs[filled++] = a;
      pairs[filled++] = b;
      degree[a + 1]++;
      degree[b + 1]++;
    }
  }
  for (let k = 0; k < M; k++) degree[k + 1] += degree[k];
  const partner = new Int32Array(degree[M]);
  const fill = degree.slice(0, M);
  for (let q = 0; q < filled; q += 2) {
    partner[fill[pairs[q]]++] = pairs[q + 1];
    partner[fill[pairs[q + 1]]++] = pairs[q];
  }
  return { start: degree, partner };
}

/** A later round with many fresh edges: through a new grid, as the first. */
function gridRound(r: Round, fresh: Uint8Array): void {
  const { x, y, count: M, error } = r.c;
  const reach = error.map((e) => e + r.slack);
  const grid = new EdgeGrid(x, y, M, reach);
  for (let a = 0; a < M; a++) {
    if (fresh[a] === 0) continue;
    const count = grid.partnersOf(a, fresh);
    const partners = grid.partners;
    const a1 = a + 1 < M ? a + 1 : 0;
    const minXa = Math.min(x[a], x[a1]),
      maxXa = Math.max(x[a], x[a1]),
      minYa = Math.min(y[a], y[a1]),
      maxYa = Math.max(y[a], y[a1]),
      ea = error[a];
    for (let q = 0; q < count; q++) {
      const b = partners[q];
      if (boxesApart(r, minXa, maxXa, minYa, maxYa, ea, b)) continue;
      if (a < b) testPair(r, a, b);
      else testPair(r, b, a);
      if (r.found.length > MAX_CROSSINGS) return;
    }
  }
}

function countOnes(flags: Uint8Array): number {
  let ones = 0;
  for (let k = 0; k < flags.length; k++) ones += flags[k];
  return ones;
}

/**
 * A later round: each fresh edge against the edges descended from its root, its root's
 * neighbours (a root's arc may hold a small loop) and its root's partners.
 */
function laterRound(r: Round, p: LoopPolyline, fresh: Uint8Array, roots: RootPairs, rootCount: number): void {
  const M = p.count;
  // Descendants of root q are edges first[q] … first[q + 1] − 1 (contiguous, in order).
  const first = new Int32Array(rootCount + 1).fill(M);
  for (let k = M - 1; k >= 0; k--) first[p.root[k]] = k;
  for (let q = rootCount - 1; q >= 0; q--) if (first[q] > first[q + 1]) first[q] = first[q + 1];
  // Each root's descendants' box and largest error: a fresh edge whose tube's box is apart from
  // it, widened by that error, is apart from every descendant's (testPair's first test, with
  // rounding monotone), so they are passed over together.
  const { x, y, error } = r.c;
  const minX = new Float64Array(rootCount).fill(Infinity);
  const maxX = new Float64Array(rootCount).fill(-Infinity);
  const minY = new Float64Array(rootCount).fill(Infinity);
  const maxY = new Float64Array(rootCount).fill(-Infinity);
  const widest = new Float64Array(rootCount);
  for (let g = 0; g < M; g++) {
    const q = p.root[g];
    const g1 = g + 1 < M ? g + 1 : 0;
    minX[q] = Math.min(minX[q], x[g], x[g1]);
    maxX[q] = Math.max(maxX[q], x[g], x[g1]);
    minY[q] = Math.min(minY[q], y[g], y[g1]);
    maxY[q] = Math.max(maxY[q], y[g], y[g1]);
    widest[q] = Math.max(widest[q], error[g]);
  }
  for (let f = 0; f < M; f++) {
    if (fresh[f] === 0) continue;
    const root = p.root[f];
    const f1 = f + 1 < M ? f + 1 : 0;
    const fMinX = Math.min(x[f], x[f1]),
      fMaxX = Math.max(x[f], x[f1]),
      fMinY = Math.min(y[f], y[f1]),
      fMaxY = Math.max(y[f], y[f1]);
    const before = root > 0 ? root - 1 : rootCount - 1;
    const after = root + 1 < rootCount ? root + 1 : 0;
    // The root itself, then its neighbours, then its partners (the neighbours once only).
    const last = roots.start[root + 1];
    for (let j = roots.start[root] - 3; j < last; j++) {
      let q: number;
      if (j < roots.start[root]) {
        const which = j - roots.start[root] + 3;
        if (which === 2 && rootCount <= 2) continue;
        q = which === 0 ? root : which === 1 ? before : after;
      } else {
        q = roots.partner[j];
        if (q === root || q === before || q === (root + 1) % rootCount) continue;
      }
      const near = error[f] + widest[q] + 2 * r.slack;
      if (fMinX - near > maxX[q] || minX[q] - near > fMaxX || fMinY - near > maxY[q] || minY[q] - near > fMaxY) {
        continue;
      }
      for (let g = first[q], end = first[q + 1]; g < end; g++) {
        if (g === f || (fresh[g] === 1 && g < f)) continue; // a fresh pair is tested from its lower edge
        if (boxesApart(r, fMinX, fMaxX, fMinY, fMaxY, error[f], g)) continue;
        if (f < g) testPair(r, f, g);
        else testPair(r, g, f);
      }
    }
  }
}

/** The count, on `polyline` (its turn bounds NaN where no test needed them) made on `loop`. */
interface Refined {
  readonly polyline: CrossingPolyline;
  readonly loop: LoopPolyline;
  readonly crossings: number | null;
}

function refine(data: ContourData): Refined {
  const b = data.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  const first = flattenLoopWithErrors(data, INITIAL_TOLERANCE * size);
  let p = first.polyline;
  const rootCount = p.count;
  // A stretch the loop runs along twice never settles: stop cutting when it would only grow.
  // The budget is sized for INITIAL_TOLERANCE: from a much coarser first flattening it stops
  // refinement early and miscounts (measured: 6518 or 6506 crossings instead of 6526).
  const budget = 4 * p.count + 1024;
  let slack = 0;
  for (let k = 0; k < p.count; k++) slack = Math.max(slack, Math.abs(p.x[k]), Math.abs(p.y[k]));
  slack *= 1e-12; // rounding in the distances stays far below this
  let fresh: Uint8Array | null = null;
  let roots: RootPairs | null = null;
  // Crossing pairs (a·M + b) between edges no round has cut since.
  let pairs: number[] = [];
  let error = first.error;
  let turn: Float64Array = new Float64Array(p.count).fill(NaN);
  for (let round = 0; ; round++) {
    const c = { count: p.count, x: p.x, y: p.y, error, turn };
    if (!(size > 0) || p.count < 4) return { polyline: c, loop: p, crossings: 0 };
    const r: Round = { c, data, p, slack, floor: FLOOR_SLACKS * slack, marked: new Uint8Array(p.count), found: pairs };
    if (roots === null || fresh === null) roots = firstRound(r);
    else if (countOnes(fresh) > p.count / 8) gridRound(r, fresh);
    else laterRound(r, p, fresh, roots, rootCount);
    if (pairs.length > MAX_CROSSINGS || roots.partner.length > 32 * MAX_CROSSINGS)
      return { polyline: c, loop: p, crossings: null };
    if (r.marked.indexOf(1) < 0 || round >= MAX_ROUNDS || p.count > budget)
      return { polyline: c, loop: p, crossings: pairs.length };
    const M = p.count;
    const cut = cutEdges(data, p, r.marked);
    const N = cut.polyline.count;
    // Keep the crossings between edges that stay as they are, renumbered.
    const renumber = new Int32Array(M).fill(-1);
    for (let k = 0; k < N; k++) if (cut.fresh[k] === 0 && cut.origin[k] >= 0) renumber[cut.origin[k]] = k;
    const kept: number[] = [];
    for (const pair of pairs) {
      const a = renumber[Math.floor(pair / M)];
      const q = renumber[pair % M];
      if (a >= 0 && q >= 0) kept.push(a < q ? a * N + q : q * N + a);
    }
    pairs = kept;
    error = edgeErrorsAfterCut(data, cut, error);
    turn = edgeTurnsAfterCut(cut, turn);
    p = cut.polyline;
    fresh = cut.fresh;
  }
}

/** The polyline the count is made on: refined until every close pair of edges is settled. */
export function crossingPolyline(data: ContourData): CrossingPolyline {
  const { polyline, loop } = refine(data);
  const turn = polyline.turn;
  for (let k = 0; k < polyline.count; k++) if (turn[k] !== turn[k]) turn[k] = edgeTurn(data, loop, k);
  return polyline;
}

/**
 * The number of self-intersections of the loop (the rule in the header); 0 for a loop of length
 * 0; null when there are more than MAX_CROSSINGS.
 */
export function countSelfCrossings(data: ContourData): number | null {
  return refine(data).crossings;
}
