"""The periodic maximal speed profile with the friction ellipse (grip="ellipse"): src/core/retime's
ellipsePasses.ts (and profile.ts's refusal of a loop that stops), line for line, so that the lap
time, every span and every node are the TypeScript's doubles.

In u = v², a forward pass at full throttle du/ds = 2·along·√(1 − (u|κ|/alat)²) and a backward one
at full braking (adec), each cut by the ceiling U = min(vmax², alat/|κ|), and the profile their
minimum. The loop is cut at boxPasses.ts's breakpoints (retime.py's _breakpoints without the
cones), between which U is monotone; each pass starts at U's global minimum, which no pass can
lower, and goes once round (_ellipse_ode.py integrates it). The crossings (pass meets U, forward
meets backward) are roots found to the last bits by _bracket_root.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from ._ellipse_ode import NODE_STRIDE, EllipseField, StepResult, node_at, node_value, step, step_error
from ._jsnum import show
from ._retime_shape import INF, _bracket_root, _js_max, _max0, _Shape
from ._spans import BRAKING, LATERAL, PANEL_STRIDE, THROTTLE, TOP_SPEED, SpanList, Spans, build_lateral_panels
from .contour import Contour
from .retime import _breakpoints, _ceiling_at, _sorted_unique

__all__ = ["ellipse_spans", "first_stall"]


def _js_min(a: float, b: float) -> float:
    """Math.min(a, b): NaN when either is NaN."""
    if a != a or b != b:
        return math.nan
    return a if a <= b else b


class _Piece:
    """A stretch of one pass in one segment: on the ceiling, or integrated (nodes ascending in w)."""

    __slots__ = ("ode", "w0", "w1", "nodes")

    def __init__(self, ode: bool, w0: float, w1: float, nodes: list[float]) -> None:
        self.ode = ode
        self.w0 = w0
        self.w1 = w1
        self.nodes = nodes


class _Interval:
    __slots__ = ("segment", "w0", "w1", "u0", "u1")

    def __init__(self, segment: int, w0: float, w1: float, u0: float, u1: float) -> None:
        self.segment = segment
        self.w0 = w0
        self.w1 = w1
        self.u0 = u0
        self.u1 = u1


def _add_ceiling(pieces: list[_Piece], w0: float, w1: float) -> None:
    if not (w1 > w0):
        return
    last = pieces[-1] if pieces else None
    if last is not None and not last.ode and (last.w1 == w0 or last.w0 == w1):
        last.w0 = _js_min(last.w0, w0)
        last.w1 = _js_max(last.w1, w1)
    else:
        pieces.append(_Piece(False, w0, w1, []))


def _add_ode(pieces: list[_Piece], nodes: list[float], direction: int) -> None:
    """An integrated piece from nodes in the pass's order (reversed for the backward pass)."""
    count = len(nodes) // NODE_STRIDE
    if count < 2:
        return
    ordered = nodes
    if direction == -1:
        ordered = []
        for j in range(count - 1, -1, -1):
            ordered += nodes[j * NODE_STRIDE : (j + 1) * NODE_STRIDE]
    pieces.append(_Piece(True, ordered[0], ordered[len(ordered) - NODE_STRIDE], ordered))


def _run_pass(
    shapes: list[_Shape], intervals: list[_Interval], k0: int, lim: Mapping[str, Any], direction: int
) -> list[list[_Piece]]:
    """One pass round the loop from the start of interval k0: its pieces, per segment, in order of w."""
    pieces: list[list[_Piece]] = [[] for _ in shapes]
    field = EllipseField(shapes[0], lim["along"] if direction == 1 else lim["adec"], lim["alat"], direction)
    K = len(intervals)
    r = StepResult()
    ode = True
    u = math.nan
    T = 0.0
    h = 0.0
    for q in range(K):
        iv = intervals[(k0 + q) % K if direction == 1 else (k0 - 1 - q + 2 * K) % K]
        shape = shapes[iv.segment]
        field.shape = shape
        w_start = iv.w0 if direction == 1 else iv.w1
        w_end = iv.w1 if direction == 1 else iv.w0
        u_start = iv.u0 if direction == 1 else iv.u1
        u_end = iv.u1 if direction == 1 else iv.u0
        if q == 0:
            u = u_start
        # Rising by more than rounding: an end on U = vmax² found as a root may sit a hair below it.
        rising = u_end - u_start > 1e-12 * u_end
        if not ode and not rising:
            _add_ceiling(pieces[iv.segment], iv.w0, iv.w1)
            continue
        if not ode:
            ode = True
            u = u_start
        span = w_end - w_start
        if not (abs(h) > 0) or abs(h) > abs(span):
            h = 0.125 * span
        h = direction * abs(h)
        nodes: list[float] = []
        field.eval(w_start, u)
        nodes += (w_start, u, field.du, T, field.dt)
        w = w_start
        crossed = math.nan
        guard = 0
        while w != w_end and guard < 100_000:
            guard += 1
            last = abs(w_end - w) <= abs(h)
            hh = w_end - w if last else h
            step(field, w, u, hh, r)
            err = step_error(r, u)
            if err > 1 and abs(hh) > 1e-12 * abs(span):
                h = hh * _js_max(0.1, 0.9 / math.sqrt(math.sqrt(err)))
                continue
            w1 = w_end if last else w + hh
            u1 = r.u
            dT = r.dt
            cap = _ceiling_at(shape, lim, w1)
            if u1 > cap:
                if rising:
                    u1 = cap
                else:

                    def g(x: float, w: float = w, u: float = u, shape: _Shape = shape) -> float:
                        step(field, w, u, x - w, r)
                        return r.u - _ceiling_at(shape, lim, x)

                    g0 = u - _ceiling_at(shape, lim, w)
                    g1 = u1 - cap
                    crossed = _bracket_root(g, w, w1, g0, g1) if direction == 1 else _bracket_root(g, w1, w, g1, g0)
                    step(field, w, u, crossed - w, r)
                    w1 = crossed
                    u1 = _js_min(r.u, _ceiling_at(shape, lim, crossed))
                    dT = r.dt
            if w1 != w:
                w = w1
                u = u1 if u1 > 0 else 0.0
                T += dT
                field.eval(w, u)
                nodes += (w, u, field.du, T, field.dt)
            if not last:
                h = hh * _js_min(4, 0.9 / math.sqrt(math.sqrt(err)) if err > 0 else 4)
            if crossed == crossed:
                break
        # ellipsePasses.ts: steps that ran out short of the interval's end are refused.
        if w != w_end and crossed != crossed:
            raise ValueError(
                f"grip=ellipse could not integrate this loop's lap (segment {iv.segment}, w = {show(w)}: the steps "
                "became too small where along far exceeds what the curve's ceiling allows): use grip=box, or a smaller along"
            )
        _add_ode(pieces[iv.segment], nodes, direction)
        if crossed == crossed:
            ode = False
            if direction == 1:
                _add_ceiling(pieces[iv.segment], crossed, iv.w1)
            else:
                _add_ceiling(pieces[iv.segment], iv.w0, crossed)
    for pl in pieces:
        pl.sort(key=lambda p: p.w0)  # stable, as Array.prototype.sort
    return pieces


def _piece_at(pieces: list[_Piece], w: float) -> _Piece:
    """The piece of a sorted list holding w (the first whose end is at or past it)."""
    for p in pieces:
        if w <= p.w1:
            return p
    return pieces[-1]


def _piece_value(p: _Piece, shape: _Shape, lim: Mapping[str, Any], w: float) -> float:
    if not p.ode:
        return _ceiling_at(shape, lim, w)
    count = len(p.nodes) // NODE_STRIDE
    return node_value(p.nodes, node_at(p.nodes, 0, count, w), w, 1)


def _segment_spans(
    list_: SpanList,
    contour: Contour,
    i: int,
    shape: _Shape,
    F: list[_Piece],
    B: list[_Piece],
    lim: Mapping[str, Any],
    lap_time: float,
    other_length: float,
) -> tuple[float, float]:
    """Segment i's spans into list_, from the passes' pieces: lap_time and other_length (the time
    and the length of the spans not at top speed) summed on, span by span as the TypeScript does."""
    n = len(contour.coefficients)
    L = contour.length
    vmax, alat = lim["vmax"], lim["alat"]

    def fv(w: float) -> float:
        return _piece_value(_piece_at(F, w), shape, lim, w)

    def bv(w: float) -> float:
        return _piece_value(_piece_at(B, w), shape, lim, w)

    marks = [0.0, 1.0]
    for p in [*F, *B]:
        marks += (p.w0, p.w1)
        marks += p.nodes[0::NODE_STRIDE]
    ws = _sorted_unique(marks)

    def diff(w: float) -> float:
        return fv(w) - bv(w)

    cuts: list[float] = []
    da = diff(ws[0])
    for j in range(len(ws) - 1):
        db = diff(ws[j + 1])
        if (da < 0) != (db < 0) and da != 0 and db != 0:
            cuts.append(_bracket_root(diff, ws[j], ws[j + 1], da, db))
        da = db
    every = _sorted_unique([*ws, *cuts])

    def s_of(w: float) -> float:
        if i == n - 1 and w == 1:
            return L
        return float(contour._length_at(np.array([i]), np.array([w]))[0])

    def pick(a: float, b: float) -> tuple[bool, _Piece]:
        m = 0.5 * (a + b)
        forward_lower = fv(m) <= bv(m)
        return forward_lower, _piece_at(F if forward_lower else B, m)

    # Elementary intervals grouped into spans: same side (forward or backward) and same piece.
    j = 0
    while j + 1 < len(every):
        first = pick(every[j], every[j + 1])
        e = j + 1
        while e + 1 < len(every):
            nxt = pick(every[e], every[e + 1])
            if nxt[0] != first[0] or nxt[1] is not first[1]:
                break
            e += 1
        wa = every[j]
        wb = every[e]
        j = e
        sa = s_of(wa)
        sb = s_of(wb)
        piece = first[1]
        if not piece.ode:
            u0 = _ceiling_at(shape, lim, wa)
            u1 = _ceiling_at(shape, lim, wb)
            lateral = shape.abs_curvature(0.5 * (wa + wb)) * vmax * vmax > alat
            if lateral:
                before = len(list_.panels)
                dt = build_lateral_panels(shape, alat, wa, wb, 0.0, sa, list_.panels)
                list_.push(LATERAL, i, wa, wb, sa, sb, u0, u1, dt, (len(list_.panels) - before) // PANEL_STRIDE)
                lap_time += dt
                other_length += sb - sa
            else:
                list_.push(TOP_SPEED, i, wa, wb, sa, sb, u0, u1, (sb - sa) / vmax)
            continue
        # The piece's nodes inside (wa, wb), with the ends interpolated; times from wa.
        nodes = piece.nodes
        count = len(nodes) // NODE_STRIDE
        start_node = _end_node(nodes, count, wa)
        end_node = _end_node(nodes, count, wb)
        t0 = start_node[3]
        out = list_.panels
        before = len(out)
        out += (start_node[0], start_node[1], start_node[2], start_node[3] - t0, start_node[4])
        for o in range(0, len(nodes), NODE_STRIDE):
            if nodes[o] > wa and nodes[o] < wb:
                out += (nodes[o], nodes[o + 1], nodes[o + 2], nodes[o + 3] - t0, nodes[o + 4])
        out += (end_node[0], end_node[1], end_node[2], end_node[3] - t0, end_node[4])
        dt = end_node[3] - t0
        kind = THROTTLE if first[0] else BRAKING
        list_.push(kind, i, wa, wb, sa, sb, start_node[1], end_node[1], dt, (len(out) - before) // NODE_STRIDE, NODE_STRIDE)
        lap_time += dt
        other_length += sb - sa
    return lap_time, other_length


def _end_node(nodes: list[float], count: int, w: float) -> list[float]:
    """A node at w between two of a piece's: the Hermite cubic's values and derivatives there (so
    the end's node continues it)."""
    p = node_at(nodes, 0, count, w)
    q = p + NODE_STRIDE
    h = nodes[q] - nodes[p]
    x = (w - nodes[p]) / h if h != 0 else 0.0

    def d_hermite(which: int) -> float:
        f0 = nodes[p + which]
        d0 = nodes[p + which + 1]
        f1 = nodes[q + which]
        d1 = nodes[q + which + 1]
        if h == 0:
            return d0
        return ((6 * x * x - 6 * x) * (f0 - f1)) / h + (3 * x * x - 4 * x + 1) * d0 + (3 * x * x - 2 * x) * d1

    return [w, node_value(nodes, p, w, 1), d_hermite(1), node_value(nodes, p, w, 3), d_hermite(3)]


def first_stall(contour: Contour) -> float | None:
    """profile.ts's firstStall: the time of the loop's first stall (speed 0), or None when it never stops."""
    for i, row in enumerate(contour.coefficients.tolist()):
        stalls = _Shape(row).stalls()
        if stalls:
            return (i + min(stalls)) * contour.step_size
    return None


def ellipse_spans(contour: Contour, lim: Mapping[str, Any]) -> Spans:
    """ellipseSpans (after profile.ts's refusal of a loop that stops): the ellipse profile as spans
    in the TypeScript's layout (throttle and braking spans carry nodes, lateral ones panels);
    spans.t0[spans.count] is the lap time. ``lim``: check_retime_limits's dict, grip="ellipse",
    on a loop of length > 0."""
    stall = first_stall(contour)
    # The ellipse's passes are not yet right where the loop stops (a cusp): the core refuses.
    if stall is not None:
        raise ValueError(
            f"grip=ellipse cannot retime a loop that stops (its speed is 0 at t = {show(stall)}): "
            "use grip=box, or give the via points a velocity"
        )
    coef = contour.coefficients.tolist()
    n = len(coef)
    L = contour.length
    shapes: list[_Shape] = []
    intervals: list[_Interval] = []
    no_cones = {**lim, "along": INF, "adec": INF}
    k0 = 0
    for i in range(n):
        shape = _Shape(coef[i])
        shapes.append(shape)
        points = _breakpoints(shape, no_cones)
        for j in range(len(points) - 1):
            u0 = _ceiling_at(shape, lim, points[j])
            if not intervals or u0 < intervals[k0].u0:
                k0 = len(intervals)
            intervals.append(_Interval(i, points[j], points[j + 1], u0, _ceiling_at(shape, lim, points[j + 1])))
    forward = _run_pass(shapes, intervals, k0, lim, 1)
    backward = _run_pass(shapes, intervals, k0, lim, -1)

    list_ = SpanList()
    lap_time = 0.0
    other_length = 0.0
    for i in range(n):
        lap_time, other_length = _segment_spans(
            list_, contour, i, shapes[i], forward[i], backward[i], lim, lap_time, other_length
        )
    return list_.finish(lap_time + _max0(L - other_length) / lim["vmax"])

