"""How many times the loop crosses itself: src/core/analysis/crossings.ts and edgeGrid.ts, ported
with their arithmetic in their order (the count is a property of the polyline's doubles, and the
polyline is the TypeScript's to the bit). crossings.ts's header gives the rule and why it is the
curve's count."""

from __future__ import annotations

import math
from typing import Any, Optional

import numpy as np

from ._edge_grid import EdgeGrid
from ._polyline import (
    Polyline,
    cut_edges,
    edge_errors,
    edge_errors_after_cut,
    edge_turns,
    edge_turns_after_cut,
    edges_cross,
    flatten_loop,
)

__all__ = ["count_self_crossings", "MAX_CROSSINGS"]

INITIAL_TOLERANCE = 1e-4
FLOOR_SLACKS = 4
SHORTEST = 256
MAX_CROSSINGS = 100_000
MAX_ROUNDS = 16
ROOT_REACH = 1.5


class _C:
    __slots__ = ("count", "x", "y", "error", "turn")

    def __init__(self, count: int, x: list[float], y: list[float], error: list[float], turn: list[float]) -> None:
        self.count, self.x, self.y, self.error, self.turn = count, x, y, error, turn


class _Round:
    __slots__ = ("c", "slack", "floor", "marked", "found")

    def __init__(self, c: _C, slack: float, found: list[int]) -> None:
        self.c = c
        self.slack = slack
        self.floor = FLOOR_SLACKS * slack
        self.marked = bytearray(c.count)
        self.found = found


def _transversal(c: _C, a: int, b: int) -> bool:
    x, y, M, turn = c.x, c.y, c.count, c.turn
    a1 = a + 1 if a + 1 < M else 0
    b1 = b + 1 if b + 1 < M else 0
    ux = x[a1] - x[a]
    uy = y[a1] - y[a]
    vx = x[b1] - x[b]
    vy = y[b1] - y[b]
    la = math.sqrt(ux * ux + uy * uy)
    lb = math.sqrt(vx * vx + vy * vy)
    return abs(ux * vy - uy * vx) / (la * lb) > turn[a] + turn[b]


def _point_to_segment(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    dx = bx - ax
    dy = by - ay
    len2 = dx * dx + dy * dy
    u = ((px - ax) * dx + (py - ay) * dy) / len2 if len2 > 0 else 0.0
    u = 0.0 if u < 0 else (1.0 if u > 1 else u)
    ex = px - (ax + u * dx)
    ey = py - (ay + u * dy)
    return math.sqrt(ex * ex + ey * ey)


def _cuttable(r: _Round, k: int) -> bool:
    if not (r.c.error[k] > r.floor):
        return False
    x, y, M = r.c.x, r.c.y, r.c.count
    k1 = k + 1 if k + 1 < M else 0
    dx = x[k1] - x[k]
    dy = y[k1] - y[k]
    return dx * dx + dy * dy > SHORTEST * SHORTEST * r.slack * r.slack


def _test_pair(r: _Round, a: int, b: int) -> None:
    c = r.c
    x, y, M, error = c.x, c.y, c.count, c.error
    if b == a + 1 or (a == 0 and b == M - 1):
        return
    a1 = a + 1 if a + 1 < M else 0
    b1 = b + 1 if b + 1 < M else 0
    ax, ay, bx, by = x[a], y[a], x[a1], y[a1]
    cx, cy, dx, dy = x[b], y[b], x[b1], y[b1]
    near = error[a] + error[b] + 2 * r.slack
    if (
        min(ax, bx) - near > max(cx, dx)
        or min(cx, dx) - near > max(ax, bx)
        or min(ay, by) - near > max(cy, dy)
        or min(cy, dy) - near > max(ay, by)
    ):
        return
    crosses = edges_cross(x, y, M, a, b)
    counts = crosses and _transversal(c, a, b)
    if counts:
        r.found.append(a * M + b)
    if not crosses:
        distance = min(
            _point_to_segment(ax, ay, cx, cy, dx, dy),
            _point_to_segment(bx, by, cx, cy, dx, dy),
            _point_to_segment(cx, cy, ax, ay, bx, by),
            _point_to_segment(dx, dy, ax, ay, bx, by),
        )
        if distance > near:
            return
    elif counts:
        la = math.sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay))
        lb = math.sqrt((dx - cx) * (dx - cx) + (dy - cy) * (dy - cy))
        if (
            abs((dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)) > near * lb
            and abs((dx - cx) * (by - cy) - (dy - cy) * (bx - cx)) > near * lb
            and abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) > near * la
            and abs((bx - ax) * (dy - ay) - (by - ay) * (dx - ax)) > near * la
        ):
            return
    if _cuttable(r, a):
        r.marked[a] = 1
    if _cuttable(r, b):
        r.marked[b] = 1


def _first_round(r: _Round) -> tuple[list[int], list[int]]:
    x, y, M, error = r.c.x, r.c.y, r.c.count, r.c.error
    reach = [ROOT_REACH * e + r.slack for e in error]
    pairs: list[int] = []
    degree = [0] * (M + 1)
    grid = EdgeGrid(x, y, M, reach)
    stop = False
    for a in range(M):
        a1 = a + 1 if a + 1 < M else 0
        for b in grid.partners_of(a, None):
            # Boxes apart by the root reach are apart by testPair's narrower one too: such a pair
            # is neither tested nor kept (as crossings.ts).
            near = ROOT_REACH * (error[a] + error[b]) + 2 * r.slack
            b1 = b + 1 if b + 1 < M else 0
            if (
                min(x[a], x[a1]) - near > max(x[b], x[b1])
                or min(x[b], x[b1]) - near > max(x[a], x[a1])
                or min(y[a], y[a1]) - near > max(y[b], y[b1])
                or min(y[b], y[b1]) - near > max(y[a], y[a1])
            ):
                continue
            _test_pair(r, a, b)
            if len(r.found) > MAX_CROSSINGS or len(pairs) > 16 * MAX_CROSSINGS:
                stop = True
                break
            pairs += (a, b)
            degree[a + 1] += 1
            degree[b + 1] += 1
        if stop:
            break
    for k in range(M):
        degree[k + 1] += degree[k]
    partner = [0] * degree[M]
    fill = degree[:M]
    for q in range(0, len(pairs), 2):
        partner[fill[pairs[q]]] = pairs[q + 1]
        fill[pairs[q]] += 1
        partner[fill[pairs[q + 1]]] = pairs[q]
        fill[pairs[q + 1]] += 1
    return degree, partner


class _Boxes:
    """Each edge's box and error as arrays, to pass over many partners at once: testPair's first
    test (boxes apart by more than near = error[a] + error[b] + 2·slack), with the same doubles,
    symmetric in a and b, so a pair it rejects is one testPair would have returned from."""

    def __init__(self, r: _Round) -> None:
        x = np.array(r.c.x)
        y = np.array(r.c.y)
        x1 = np.roll(x, -1)
        y1 = np.roll(y, -1)
        self.min_x, self.max_x = np.minimum(x, x1), np.maximum(x, x1)
        self.min_y, self.max_y = np.minimum(y, y1), np.maximum(y, y1)
        self.error = np.array(r.c.error)
        self.two_slack = 2 * r.slack

    def close_to(self, a: int, partners: list[int]) -> list[int]:
        """The partners whose boxes are not apart from a's (in their order)."""
        b = np.array(partners, dtype=np.intp)
        near = (self.error[a] + self.error[b]) + self.two_slack
        apart = (
            (self.min_x[a] - near > self.max_x[b])
            | (self.min_x[b] - near > self.max_x[a])
            | (self.min_y[a] - near > self.max_y[b])
            | (self.min_y[b] - near > self.max_y[a])
        )
        return b[~apart].tolist()


#: Partners of one edge above which the box test runs on arrays first.
MANY_PARTNERS = 24


def _grid_round(r: _Round, fresh: bytearray) -> None:
    x, y, M, error = r.c.x, r.c.y, r.c.count, r.c.error
    grid = EdgeGrid(x, y, M, [e + r.slack for e in error])
    boxes: Optional[_Boxes] = None
    for a in range(M):
        if fresh[a] == 0:
            continue
        partners = grid.partners_of(a, fresh)
        if len(partners) > MANY_PARTNERS:
            boxes = boxes or _Boxes(r)
            partners = boxes.close_to(a, partners)
        for b in partners:
            if a < b:
                _test_pair(r, a, b)
            else:
                _test_pair(r, b, a)
            if len(r.found) > MAX_CROSSINGS:
                return


def _later_round(r: _Round, p: Polyline, fresh: bytearray, roots: tuple[list[int], list[int]], root_count: int) -> None:
    start, partner = roots
    M = p.count
    first = [M] * (root_count + 1)
    for k in range(M - 1, -1, -1):
        first[p.root[k]] = k
    for q in range(root_count - 1, -1, -1):
        if first[q] > first[q + 1]:
            first[q] = first[q + 1]
    x, y, error = r.c.x, r.c.y, r.c.error
    min_x = [math.inf] * root_count
    max_x = [-math.inf] * root_count
    min_y = [math.inf] * root_count
    max_y = [-math.inf] * root_count
    widest = [0.0] * root_count
    for g in range(M):
        q = p.root[g]
        g1 = g + 1 if g + 1 < M else 0
        min_x[q] = min(min_x[q], x[g], x[g1])
        max_x[q] = max(max_x[q], x[g], x[g1])
        min_y[q] = min(min_y[q], y[g], y[g1])
        max_y[q] = max(max_y[q], y[g], y[g1])
        widest[q] = max(widest[q], error[g])
    boxes: Optional[_Boxes] = None
    for f in range(M):
        if fresh[f] == 0:
            continue
        root = p.root[f]
        f1 = f + 1 if f + 1 < M else 0
        f_min_x, f_max_x = min(x[f], x[f1]), max(x[f], x[f1])
        f_min_y, f_max_y = min(y[f], y[f1]), max(y[f], y[f1])
        before = root - 1 if root > 0 else root_count - 1
        after = root + 1 if root + 1 < root_count else 0
        last = start[root + 1]
        for j in range(start[root] - 3, last):
            if j < start[root]:
                which = j - start[root] + 3
                if which == 2 and root_count <= 2:
                    continue
                q = root if which == 0 else (before if which == 1 else after)
            else:
                q = partner[j]
                if q == root or q == before or q == (root + 1) % root_count:
                    continue
            near = error[f] + widest[q] + 2 * r.slack
            if f_min_x - near > max_x[q] or min_x[q] - near > f_max_x or f_min_y - near > max_y[q] or min_y[q] - near > f_max_y:
                continue
            group: Any = range(first[q], first[q + 1])
            if len(group) > MANY_PARTNERS:
                boxes = boxes or _Boxes(r)
                group = boxes.close_to(f, list(group))
            for g in group:
                if g == f or (fresh[g] == 1 and g < f):
                    continue
                if f < g:
                    _test_pair(r, f, g)
                else:
                    _test_pair(r, g, f)


def count_self_crossings(coef: list[list[float]], bounds: dict[str, float]) -> Optional[int]:
    """crossings.ts's countSelfCrossings for the contour with these normalised coefficients
    (n rows of X0…X5, Y0…Y5) and exact box: the count, or None past MAX_CROSSINGS."""
    size = max(bounds["max_x"] - bounds["min_x"], bounds["max_y"] - bounds["min_y"])
    p = flatten_loop(coef, INITIAL_TOLERANCE * size)
    root_count = p.count
    budget = 4 * p.count + 1024
    slack = 0.0
    for k in range(p.count):
        slack = max(slack, abs(p.x[k]), abs(p.y[k]))
    slack *= 1e-12
    fresh: Optional[bytearray] = None
    roots: Optional[tuple[list[int], list[int]]] = None
    pairs: list[int] = []
    error = edge_errors(coef, p)
    turn = edge_turns(coef, p)
    rnd = 0
    while True:
        c = _C(p.count, p.x, p.y, error, turn)
        if not (size > 0) or p.count < 4:
            return 0
        r = _Round(c, slack, pairs)
        if roots is None or fresh is None:
            roots = _first_round(r)
        elif sum(fresh) > p.count / 8:
            _grid_round(r, fresh)
        else:
            _later_round(r, p, fresh, roots, root_count)
        if len(pairs) > MAX_CROSSINGS or len(roots[1]) > 32 * MAX_CROSSINGS:
            return None
        if 1 not in r.marked or rnd >= MAX_ROUNDS or p.count > budget:
            return len(pairs)
        M = p.count
        cut = cut_edges(coef, p, r.marked)
        N = cut.polyline.count
        renumber = [-1] * M
        for k in range(N):
            if cut.fresh[k] == 0 and cut.origin[k] >= 0:
                renumber[cut.origin[k]] = k
        kept: list[int] = []
        for pair in pairs:
            a = renumber[pair // M]
            q = renumber[pair % M]
            if a >= 0 and q >= 0:
                kept.append(a * N + q if a < q else q * N + a)
        pairs = kept
        error = edge_errors_after_cut(coef, cut, error)
        turn = edge_turns_after_cut(coef, cut, turn)
        p = cut.polyline
        fresh = bytearray(cut.fresh)
        rnd += 1
