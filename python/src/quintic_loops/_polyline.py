"""The refinable polyline the crossing count is made on (src/core/analysis/loopPolyline.ts) and
the exact rule for two of its edges (edgeRule.ts, predicates.ts): the TypeScript's arithmetic in
its order, so the vertices, error bounds and turn bounds are its doubles."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

__all__ = ["Polyline", "Cut", "flatten_loop", "cut_edges", "edge_errors", "edge_turns", "edges_cross", "orientation"]

MAX_DEPTH = 48
MAX_VERTICES = 4_000_000
PIECES = 4
EPSILON = 2.0**-52
#: Shewchuk's ccwerrboundA, as predicates.ts writes it.
ERROR_BOUND = (3 + 16 * EPSILON) * EPSILON * 0.5


@dataclass
class Polyline:
    """Vertex k: segment, w, x, y and its edge's root (edge k runs from vertex k to k + 1 mod count)."""

    segment: list[int] = field(default_factory=list)
    w: list[float] = field(default_factory=list)
    x: list[float] = field(default_factory=list)
    y: list[float] = field(default_factory=list)
    root: list[int] = field(default_factory=list)

    @property
    def count(self) -> int:
        return len(self.x)

    def push(self, segment: int, w: float, x: float, y: float, root: int) -> bool:
        """Appends a vertex unless it equals the last; returns whether it did."""
        if self.x and self.x[-1] == x and self.y[-1] == y:
            return False
        if len(self.x) >= MAX_VERTICES:
            raise ValueError("the self-intersection count needs too many points")
        self.segment.append(segment)
        self.w.append(w)
        self.x.append(x)
        self.y.append(y)
        self.root.append(root)
        return True

    def close(self) -> None:
        while len(self.x) > 1 and self.x[-1] == self.x[0] and self.y[-1] == self.y[0]:
            for a in (self.segment, self.w, self.x, self.y, self.root):
                a.pop()


def second_derivative_bound(c: list[float], o: int, m: float, r: float) -> float:
    """flatten.ts's secondDerivativeBound: a bound on |d²/dw²| of the quintic c[o…] over [m − r, m + r]."""
    c2, c3, c4, c5 = c[o + 2], c[o + 3], c[o + 4], c[o + 5]
    d2 = 2 * c2 + m * (6 * c3 + m * (12 * c4 + m * 20 * c5))
    d3 = 6 * c3 + m * (24 * c4 + m * 60 * c5)
    d4 = 24 * c4 + m * 120 * c5
    d5 = 120 * c5
    return abs(d2) + r * (abs(d3) + r * (abs(d4) / 2 + r * (abs(d5) / 6)))


def _quintic(c: list[float], o: int, w: float) -> float:
    return c[o] + w * (c[o + 1] + w * (c[o + 2] + w * (c[o + 3] + w * (c[o + 4] + w * c[o + 5]))))


def _end_w(p: Polyline, k: int) -> float:
    nxt = k + 1 if k + 1 < p.count else 0
    return p.w[nxt] if p.segment[nxt] == p.segment[k] and p.w[nxt] > p.w[k] else 1.0


def _chord_error(row: list[float], a: float, b: float) -> float:
    h = b - a
    m = 0.5 * (a + b)
    bx = second_derivative_bound(row, 0, m, 0.5 * h)
    by = second_derivative_bound(row, 6, m, 0.5 * h)
    return (h * h * math.sqrt(bx * bx + by * by)) / 8


def _vertex_rounding(row: list[float]) -> float:
    total = 0.0
    for j in range(6):
        total += abs(row[j]) + abs(row[6 + j])
    return 4e-15 * total


def _chord_turn(row: list[float], a: float, b: float, dx: float, dy: float) -> float:
    l = math.sqrt(dx * dx + dy * dy)  # noqa: E741
    if not (l > 0):
        return math.inf
    ux = dx / l
    uy = dy / l
    c = [0.0] * 12
    for j in range(2, 6):
        c[j] = row[j] * uy - row[6 + j] * ux
        c[6 + j] = row[j] * ux + row[6 + j] * uy
    h = b - a
    m = 0.5 * (a + b)
    pad = 1e-14 * (second_derivative_bound(row, 0, m, 0.5 * h) + second_derivative_bound(row, 6, m, 0.5 * h))
    across = h * h * (second_derivative_bound(c, 0, m, 0.5 * h) + pad)
    along = h * h * (second_derivative_bound(c, 6, m, 0.5 * h) + pad)
    delta = _vertex_rounding(row)
    room = l - 2 * delta - along
    return (2 * delta + across) / room if room > 0 else math.inf


def _edge_turn(coef: list[list[float]], p: Polyline, k: int) -> float:
    k1 = k + 1 if k + 1 < p.count else 0
    return _chord_turn(coef[p.segment[k]], p.w[k], _end_w(p, k), p.x[k1] - p.x[k], p.y[k1] - p.y[k])


def edge_turns(coef: list[list[float]], p: Polyline) -> list[float]:
    return [_edge_turn(coef, p, k) for k in range(p.count)]


def edge_errors(coef: list[list[float]], p: Polyline) -> list[float]:
    return [_chord_error(coef[p.segment[k]], p.w[k], _end_w(p, k)) for k in range(p.count)]


def _kept(cut: "Cut", before: list[float], fresh_value) -> list[float]:  # type: ignore[no-untyped-def]
    p, fresh, origin = cut.polyline, cut.fresh, cut.origin
    M = p.count
    previous = len(before)
    out = [0.0] * M
    for k in range(M):
        o = origin[k]
        nxt = origin[k + 1 if k + 1 < M else 0]
        if fresh[k] == 0 and o >= 0 and nxt == (o + 1 if o + 1 < previous else 0):
            out[k] = before[o]
        else:
            out[k] = fresh_value(k)
    return out


def edge_errors_after_cut(coef: list[list[float]], cut: "Cut", before: list[float]) -> list[float]:
    p = cut.polyline
    return _kept(cut, before, lambda k: _chord_error(coef[p.segment[k]], p.w[k], _end_w(p, k)))


def edge_turns_after_cut(coef: list[list[float]], cut: "Cut", before: list[float]) -> list[float]:
    p = cut.polyline
    return _kept(cut, before, lambda k: _edge_turn(coef, p, k))


def flatten_loop(coef: list[list[float]], tolerance: float) -> Polyline:
    """loopPolyline.ts's flattenLoop: halving depth first, left half first; each edge its own root."""
    p = Polyline()
    for i, row in enumerate(coef):
        p.push(i, 0.0, row[0], row[6], p.count)
        a, b, depth = 0.0, 1.0, 0
        stack: list[tuple[float, int]] = []
        while True:
            if _chord_error(row, a, b) <= tolerance or depth >= MAX_DEPTH:
                if b < 1:
                    p.push(i, b, _quintic(row, 0, b), _quintic(row, 6, b), p.count)
                if not stack:
                    break
                a = b
                b, depth = stack.pop()
            else:
                stack.append((b, depth + 1))
                b = 0.5 * (a + b)
                depth += 1
    p.close()
    return p


@dataclass
class Cut:
    polyline: Polyline
    fresh: list[int]
    origin: list[int]


def cut_edges(coef: list[list[float]], p: Polyline, marked: bytearray) -> Cut:
    """loopPolyline.ts's cutEdges: every marked edge cut into PIECES equal steps of w."""
    q = Polyline()
    origin: list[int] = []
    fresh: list[int] = []
    for k in range(p.count):
        i = p.segment[k]
        root = p.root[k]
        if q.push(i, p.w[k], p.x[k], p.y[k], root):
            origin.append(k)
            fresh.append(1 if marked[k] == 1 or (k > 0 and marked[k - 1] == 1) else 0)
        if marked[k] == 0:
            continue
        a = p.w[k]
        step = (_end_w(p, k) - a) / PIECES
        row = coef[i]
        for j in range(1, PIECES):
            w = a + j * step
            if not (w > a and w < 1):
                break
            if q.push(i, w, _quintic(row, 0, w), _quintic(row, 6, w), root):
                origin.append(-1)
                fresh.append(1)
    q.close()
    del origin[q.count :], fresh[q.count :]
    if q.count > 0 and marked[p.count - 1] == 1:
        fresh[0] = 1
    return Cut(q, fresh, origin)


# -- the exact rule --------------------------------------------------------------------------


def orientation(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:
    """predicates.ts's orientation: +1 if c is left of a → b, −1 right, 0 on it, exactly (the
    filter's doubles first; past it the determinant's exact sign, which is unique)."""
    left = (bx - ax) * (cy - ay)
    right = (by - ay) * (cx - ax)
    det = left - right
    bound = ERROR_BOUND * (abs(left) + abs(right))
    if det > bound:
        return 1
    if -det > bound:
        return -1
    F = Fraction
    e = (F(bx) - F(ax)) * (F(cy) - F(ay)) - (F(by) - F(ay)) * (F(cx) - F(ax))
    return 0 if e == 0 else (1 if e > 0 else -1)


def _side_of_path(x: list[float], y: list[float], q: int, v: int, r: int, p: int) -> int:
    before = orientation(x[q], y[q], x[v], y[v], x[p], y[p])
    after = orientation(x[v], y[v], x[r], y[r], x[p], y[p])
    if before == 0 or after == 0:
        return 0
    turn = orientation(x[q], y[q], x[v], y[v], x[r], y[r])
    if turn > 0:
        return 1 if before > 0 and after > 0 else -1
    if turn < 0:
        return 1 if before > 0 or after > 0 else -1
    return before


def _between(x: list[float], y: list[float], a: int, b: int, p: int) -> bool:
    along = x if abs(x[b] - x[a]) >= abs(y[b] - y[a]) else y
    return (along[p] - along[a]) * (along[p] - along[b]) < 0


def edges_cross(x: list[float], y: list[float], M: int, i: int, j: int) -> bool:
    """edgeRule.ts's edgesCross: edges i and j (sharing no vertex) cross, properly or at a contact their starts own."""
    i0 = i - 1 if i > 0 else M - 1
    i1 = i + 1 if i + 1 < M else 0
    j0 = j - 1 if j > 0 else M - 1
    j1 = j + 1 if j + 1 < M else 0
    if x[i] == x[j] and y[i] == y[j]:
        return _side_of_path(x, y, i0, i, i1, j0) * _side_of_path(x, y, i0, i, i1, j1) < 0
    c = orientation(x[j], y[j], x[j1], y[j1], x[i], y[i])
    if c == 0 and _between(x, y, j, j1, i):
        return _side_of_path(x, y, i0, i, i1, j) * _side_of_path(x, y, i0, i, i1, j1) < 0
    a = orientation(x[i], y[i], x[i1], y[i1], x[j], y[j])
    if a == 0 and _between(x, y, i, i1, j):
        return _side_of_path(x, y, j0, j, j1, i) * _side_of_path(x, y, j0, j, j1, i1) < 0
    if a == 0 or c == 0:
        return False
    b = orientation(x[i], y[i], x[i1], y[i1], x[j1], y[j1])
    if b == 0 or a == b:
        return False
    d = orientation(x[j], y[j], x[j1], y[j1], x[i1], y[i1])
    return d != 0 and c != d
