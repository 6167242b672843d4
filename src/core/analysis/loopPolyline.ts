// The closed polyline that crossings.ts counts on: vertices on the contour, each with the
// segment and w it sits at, so that any edge can be cut again where the count needs it finer.
// Each edge also remembers its root, the edge of the first flattening it was cut from: a root's
// descendants stay within its tube and contiguous, so the pairs found among roots once bound the
// pairs of every later round.

import type { ContourData } from "../contour/contourData.ts";
import { secondDerivativeBound } from "../sampling/flatten.ts";
import { quintic, SEGMENT_STRIDE } from "../spline/segments.ts";

/** Halvings of one segment's w for the first flattening. */
const MAX_DEPTH = 48;
const MAX_VERTICES = 4_000_000;
/** Pieces a marked edge is cut into: errors fall 16-fold a round. */
const PIECES = 4;

/** A closed polyline on the contour; edge k runs from vertex k to vertex k + 1 (mod count). */
export interface LoopPolyline {
  count: number;
  segment: Int32Array;
  w: Float64Array;
  x: Float64Array;
  y: Float64Array;
  /** The first flattening's edge that edge k was cut from. */
  root: Int32Array;
}

function emptyPolyline(capacity: number): LoopPolyline {
  return {
    count: 0,
    segment: new Int32Array(capacity),
    w: new Float64Array(capacity),
    x: new Float64Array(capacity),
    y: new Float64Array(capacity),
    root: new Int32Array(capacity),
  };
}

/** Appends a vertex, growing the arrays; skips one equal to the last (no edge of length 0). */
function push(p: LoopPolyline, segment: number, w: number, x: number, y: number, root: number): LoopPolyline {
  if (p.count > 0 && p.x[p.count - 1] === x && p.y[p.count - 1] === y) return p;
  if (p.count === p.x.length) {
    if (p.count >= MAX_VERTICES) throw new RangeError("the self-intersection count needs too many points");
    const bigger = emptyPolyline(2 * p.count);
    bigger.segment.set(p.segment);
    bigger.w.set(p.w);
    bigger.x.set(p.x);
    bigger.y.set(p.y);
    bigger.root.set(p.root);
    bigger.count = p.count;
    p = bigger;
  }
  const k = p.count++;
  p.segment[k] = segment;
  p.w[k] = w;
  p.x[k] = x;
  p.y[k] = y;
  p.root[k] = root;
  return p;
}

/** Drops a last vertex equal to the first (the closing edge would have length 0). */
function close(p: LoopPolyline): LoopPolyline {
  while (p.count > 1 && p.x[p.count - 1] === p.x[0] && p.y[p.count - 1] === p.y[0]) p.count--;
  return p;
}

/** The end w of edge k (its start is vertex k's w): the next vertex's, or 1 if that starts a segment. */
function endW(p: LoopPolyline, k: number): number {
  const next = k + 1 < p.count ? k + 1 : 0;
  return p.segment[next] === p.segment[k] && p.w[next] > p.w[k] ? p.w[next] : 1;
}

/** Chord error bound of the arc over [a, b] of segment i: flatten.ts's h²·max|P''|/8. */
function chordError(coef: Float64Array, i: number, a: number, b: number): number {
  const o = i * SEGMENT_STRIDE;
  const h = b - a;
  const m = 0.5 * (a + b);
  const bx = secondDerivativeBound(coef, o, m, 0.5 * h);
  const by = secondDerivativeBound(coef, o + 6, m, 0.5 * h);
  return (h * h * Math.sqrt(bx * bx + by * by)) / 8;
}

// Scratch for chordTurn: the quintic's coefficients across and along a chord.
const turnScratch = new Float64Array(12);

/**
 * A bound on how far a vertex of segment i can be from the curve: Horner's rule in w ∈ [0, 1]
 * errs by at most about 10 ulps of Σ|c_k| (Higham's γ_2n), taken four times over.
 */
function vertexRounding(coef: Float64Array, o: number): number {
  let sum = 0;
  for (let j = 0; j < 6; j++) sum += Math.abs(coef[o + j]) + Math.abs(coef[o + 6 + j]);
  return 4e-15 * sum;
}

/**
 * A bound on |sin| of the angle between the tangent of the arc over [a, b] of segment i and its
 * computed chord (dx, dy), whose ends are within δ (vertexRounding) of the curve's. With u the
 * chord's direction, f = (P − P(a))·u⊥ and g = (P − P(a))·u: f' vanishes somewhere up to 2δ/h
 * and g' reaches (l − 2δ)/h, each moving by at most h·max|f''|, h·max|g''| over the edge, so
 * |sin| ≤ (2δ + h²·max|f''|) / (l − 2δ − h²·max|g''|). The components of P'' across and along
 * the chord count separately because near a stall the acceleration runs along the path and is
 * large against the speed: |P''| as a whole (what the chord error uses) then promises a turn
 * hundreds of times the real one, and a crossing at a small angle beside a near-stall was left
 * unsettled and dropped. The 2δ term keeps a stretch the loop runs along twice from crossing by
 * rounding. Infinity when the arc may turn back.
 */
function chordTurn(coef: Float64Array, i: number, a: number, b: number, dx: number, dy: number): number {
  const o = i * SEGMENT_STRIDE;
  const l = Math.sqrt(dx * dx + dy * dy);
  if (!(l > 0)) return Infinity;
  const ux = dx / l;
  const uy = dy / l;
  const c = turnScratch;
  for (let j = 2; j < 6; j++) {
    c[j] = coef[o + j] * uy - coef[o + 6 + j] * ux;
    c[6 + j] = coef[o + j] * ux + coef[o + 6 + j] * uy;
  }
  const h = b - a;
  const m = 0.5 * (a + b);
  // The rounding of the two combinations above: far below 1e-14 of the axes' own bounds.
  const pad = 1e-14 * (secondDerivativeBound(coef, o, m, 0.5 * h) + secondDerivativeBound(coef, o + 6, m, 0.5 * h));
  const across = h * h * (secondDerivativeBound(c, 0, m, 0.5 * h) + pad);
  const along = h * h * (secondDerivativeBound(c, 6, m, 0.5 * h) + pad);
  const delta = vertexRounding(coef, o);
  const room = l - 2 * delta - along;
  return room > 0 ? (2 * delta + across) / room : Infinity;
}

/**
 * Each edge's turn bound (chordTurn), its chord taken from the polyline's own vertices: the
 * same numbers whenever it is asked, as it reads only the edge's segment, ends and vertices.
 */
export function edgeTurn(data: ContourData, p: LoopPolyline, k: number): number {
  const k1 = k + 1 < p.count ? k + 1 : 0;
  return chordTurn(data.coef, p.segment[k], p.w[k], endW(p, k), p.x[k1] - p.x[k], p.y[k1] - p.y[k]);
}

/**
 * The turn bounds that a cut leaves known: an edge the cut left as it was (as
 * edgeErrorsAfterCut keeps its error) keeps its bound from before, NaN (not known yet: edgeTurn
 * gives it when asked) for the others.
 */
export function edgeTurnsAfterCut(cut: Cut, before: Float64Array): Float64Array {
  const p = cut.polyline;
  const { origin } = cut;
  const M = p.count;
  const previous = before.length;
  const turn = new Float64Array(M);
  for (let k = 0; k < M; k++) {
    const o = origin[k];
    const next = origin[k + 1 < M ? k + 1 : 0];
    turn[k] = o >= 0 && next === (o + 1 < previous ? o + 1 : 0) ? before[o] : NaN;
  }
  return turn;
}

/**
 * Each edge's chord error bound after a cut: an edge that the cut left as it was (its ends the
 * same two vertices, as those after a cut edge are, though fresh for the vertex rule) keeps its
 * bound from before, the others get theirs computed.
 */
export function edgeErrorsAfterCut(data: ContourData, cut: Cut, before: Float64Array): Float64Array {
  const p = cut.polyline;
  const { origin } = cut;
  const M = p.count;
  const previous = before.length;
  const error = new Float64Array(M);
  for (let k = 0; k < M; k++) {
    const o = origin[k];
    const next = origin[k + 1 < M ? k + 1 : 0];
    if (o >= 0 && next === (o + 1 < previous ? o + 1 : 0)) error[k] = before[o];
    else error[k] = chordError(data.coef, p.segment[k], p.w[k], endW(p, k));
  }
  return error;
}

/**
 * The loop flattened to `tolerance`: each segment from its via point (exactly: two branches
 * through one via point share that vertex) through the points where halving stops. Each edge is
 * its own root. With it, each edge's chord error bound: the halving has it in hand where it
 * stops (the same call on the same w), so only an edge that a skipped vertex merged has it
 * computed again.
 */
export function flattenLoopWithErrors(
  data: ContourData,
  tolerance: number,
): { polyline: LoopPolyline; error: Float64Array } {
  const { coef, count: n } = data;
  let p = emptyPolyline(1024);
  // The bound of the halving's interval that starts at vertex k, and where that interval ends.
  let leafError = new Float64Array(1024);
  let leafEnd = new Float64Array(1024).fill(NaN);
  // Halving depth first, left half first, without recursion: the right halves wait on a stack.
  const ends = new Float64Array(MAX_DEPTH + 1);
  const depths = new Int32Array(MAX_DEPTH + 1);
  for (let i = 0; i < n; i++) {
    const o = i * SEGMENT_STRIDE;
    p = push(p, i, 0, coef[o], coef[o + 6], p.count);
    let a = 0;
    let b = 1;
    let depth = 0;
    let waiting = 0;
    for (;;) {
      const error = chordError(coef, i, a, b);
      if (error <= tolerance || depth >= MAX_DEPTH) {
        const last = p.count - 1;
        if (leafEnd.length < p.x.length) {
          const e2 = new Float64Array(p.x.length);
          e2.set(leafError);
          leafError = e2;
          const w2 = new Float64Array(p.x.length).fill(NaN);
          w2.set(leafEnd);
          leafEnd = w2;
        }
        if (p.segment[last] === i && p.w[last] === a) {
          leafError[last] = error;
          leafEnd[last] = b;
        }
        if (b < 1) p = push(p, i, b, quintic(coef, o, b), quintic(coef, o + 6, b), p.count);
        if (waiting === 0) break;
        waiting--;
        a = b;
        b = ends[waiting];
        depth = depths[waiting];
      } else {
        ends[waiting] = b;
        depths[waiting] = depth + 1;
        waiting++;
        b = 0.5 * (a + b);
        depth++;
      }
    }
  }
  const polyline = close(p);
  const error = new Float64Array(polyline.count);
  for (let k = 0; k < polyline.count; k++) {
    const end = endW(polyline, k);
    error[k] = leafEnd[k] === end ? leafError[k] : chordError(coef, polyline.segment[k], polyline.w[k], end);
  }
  return { polyline, error };
}

/** A polyline after a cut: which edges are new or must be looked at again, and where the others were. */
export interface Cut {
  readonly polyline: LoopPolyline;
  /**
   * 1 for the new edges, and for the edge after each cut one: its start's predecessor changed,
   * and the vertex rule looks back.
   */
  readonly fresh: Uint8Array;
  /** Each edge's index before the cut (meaningful where fresh is 0). */
  readonly origin: Int32Array;
}

/** The polyline with every marked edge cut into PIECES equal steps of w. */
export function cutEdges(data: ContourData, p: LoopPolyline, marked: Uint8Array): Cut {
  let cuts = 0;
  for (let k = 0; k < p.count; k++) cuts += marked[k];
  // Room for every vertex: the arrays never grow.
  const q = emptyPolyline(p.count + (PIECES - 1) * cuts + 64);
  const origin = new Int32Array(q.x.length);
  const fresh = new Uint8Array(q.x.length);
  const coef = data.coef;
  const { segment: qs, w: qw, x: qx, y: qy, root: qr } = q;
  let m = 0;
  for (let k = 0; k < p.count; k++) {
    const i = p.segment[k];
    const root = p.root[k];
    const vx = p.x[k];
    const vy = p.y[k];
    const mk = marked[k];
    // push's rule: a vertex equal to the last is skipped (no edge of length 0).
    if (!(m > 0 && qx[m - 1] === vx && qy[m - 1] === vy)) {
      qs[m] = i;
      qw[m] = p.w[k];
      qx[m] = vx;
      qy[m] = vy;
      qr[m] = root;
      origin[m] = k;
      fresh[m] = mk === 1 || (k > 0 && marked[k - 1] === 1) ? 1 : 0;
      m++;
    }
    if (mk === 0) continue;
    const a = p.w[k];
    const step = (endW(p, k) - a) / PIECES;
    const o = i * SEGMENT_STRIDE;
    for (let j = 1; j < PIECES; j++) {
      const w = a + j * step;
      if (!(w > a && w < 1)) break;
      const wx = quintic(coef, o, w);
      const wy = quintic(coef, o + 6, w);
      if (m > 0 && qx[m - 1] === wx && qy[m - 1] === wy) continue;
      qs[m] = i;
      qw[m] = w;
      qx[m] = wx;
      qy[m] = wy;
      qr[m] = root;
      origin[m] = -1;
      fresh[m] = 1;
      m++;
    }
  }
  q.count = m;
  close(q);
  if (q.count > 0 && marked[p.count - 1] === 1) fresh[0] = 1; // edge 0 follows the closing edge
  return { polyline: q, fresh: fresh.subarray(0, q.count), origin: origin.subarray(0, q.count) };
}
