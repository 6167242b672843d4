// The rule that decides, exactly, whether two edges of a closed polyline cross (crossings.ts's
// header explains it): proper crossings by orientations, contacts at vertices by the order of
// the directions around them. Every orientation is exact (predicates.ts).

import { orientation } from "../math/predicates.ts";

/** The side of the path q → v → r that point p is on: +1 left, −1 right, 0 along it (near v). */
function sideOfPath(x: Float64Array, y: Float64Array, q: number, v: number, r: number, p: number): number {
  const before = orientation(x[q], y[q], x[v], y[v], x[p], y[p]);
  const after = orientation(x[v], y[v], x[r], y[r], x[p], y[p]);
  if (before === 0 || after === 0) return 0;
  const turn = orientation(x[q], y[q], x[v], y[v], x[r], y[r]);
  // Left of a left turn is inside both half-planes; left of a right turn, inside either.
  if (turn > 0) return before > 0 && after > 0 ? 1 : -1;
  if (turn < 0) return before > 0 || after > 0 ? 1 : -1;
  return before;
}

/** Whether p, on the line of the segment a → b, lies strictly between its ends. */
function between(x: Float64Array, y: Float64Array, a: number, b: number, p: number): boolean {
  const along = Math.abs(x[b] - x[a]) >= Math.abs(y[b] - y[a]) ? x : y;
  return (along[p] - along[a]) * (along[p] - along[b]) < 0;
}

/**
 * Whether edges i and j (not sharing a vertex) of the closed polyline x, y of M vertices cross
 * by the rule in the header, properly or at a contact that their starts own: exact, and the same
 * for (i, j) and (j, i).
 */
export function edgesCross(x: Float64Array, y: Float64Array, M: number, i: number, j: number): boolean {
  const i0 = i > 0 ? i - 1 : M - 1;
  const i1 = i + 1 < M ? i + 1 : 0;
  const j0 = j > 0 ? j - 1 : M - 1;
  const j1 = j + 1 < M ? j + 1 : 0;
  // Contacts: a shared start, or one's start inside the other (their ends belong to later pairs).
  if (x[i] === x[j] && y[i] === y[j]) {
    return sideOfPath(x, y, i0, i, i1, j0) * sideOfPath(x, y, i0, i, i1, j1) < 0;
  }
  // A start inside the other edge lies on its line: c and a, needed below anyway, come first.
  const c = orientation(x[j], y[j], x[j1], y[j1], x[i], y[i]);
  if (c === 0 && between(x, y, j, j1, i)) {
    return sideOfPath(x, y, i0, i, i1, j) * sideOfPath(x, y, i0, i, i1, j1) < 0;
  }
  const a = orientation(x[i], y[i], x[i1], y[i1], x[j], y[j]);
  if (a === 0 && between(x, y, i, i1, j)) {
    return sideOfPath(x, y, j0, j, j1, i) * sideOfPath(x, y, j0, j, j1, i1) < 0;
  }
  if (a === 0 || c === 0) return false;
  const b = orientation(x[i], y[i], x[i1], y[i1], x[j1], y[j1]);
  if (b === 0 || a === b) return false;
  const d = orientation(x[j], y[j], x[j1], y[j1], x[i1], y[i1]);
  return d !== 0 && c !== d;
}
