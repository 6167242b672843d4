"""retime(contour, limits): the loop driven as fast as box-grip limits allow (docs/format.md's
Retiming), its lap time and phases: src/core/retime's geometry.ts, boxPasses.ts,
lateralPanels.ts, chebyshev.ts and profile.ts, with their arithmetic in their order, so the lap
time and every phase boundary are the TypeScript's doubles.

The spans (_spans.py) stay on the profile with their reader (_profile_reader.py): speed_at,
ceiling_at, time_at, length_at_time. The friction ellipse (grip="ellipse", ellipsePasses.ts's
passes and ellipseOde.ts's ODE) is _retime_ellipse.py's, in the same span layout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Optional

import numpy as np

from ._profile_reader import ProfileReader, read_profile
from ._retime_shape import INF, _bracket_root, _max0, _Shape
from ._spans import PANEL_STRIDE, SpanList, Spans, build_lateral_panels
from .contour import Contour
from .retime_limits import check_retime_limits, given_limits

__all__ = ["retime", "SpeedProfile", "Phase"]

PHASE_KINDS = ("topSpeed", "lateral", "throttle", "braking")
TOP_SPEED, LATERAL, THROTTLE, BRAKING = 0, 1, 2, 3


# -- boxPasses.ts ------------------------------------------------------------------------------
def _ceiling_at(shape: _Shape, lim: Mapping[str, Any], w: float) -> float:
    vmax2 = lim["vmax"] * lim["vmax"]
    if shape.is_stall(w):
        return 0.0
    if not (lim["alat"] < INF):
        return vmax2
    k = shape.abs_curvature(w)
    lateral = lim["alat"] / k if k != 0 else INF  # alat > 0: JavaScript's alat / 0
    return lateral if lateral < vmax2 else vmax2


def _ceiling_near(shape: _Shape, lim: Mapping[str, Any], w: float, toward: float) -> float:
    """boxPasses.ts's ceilingNear: the ceiling just inside a piece from its end w at a stall, toward its other end."""
    for f in (1e-6, 1e-4, 1e-2):
        x = w + f * (toward - w)
        if not shape.is_stall(x):
            return _ceiling_at(shape, lim, x)
    return 0.0


def _sorted_unique(values: list[float]) -> list[float]:
    s = sorted(w for w in values if 0 <= w <= 1)
    return [w for i, w in enumerate(s) if i == 0 or w > s[i - 1]]


def _breakpoints(shape: _Shape, lim: Mapping[str, Any]) -> list[float]:
    alat, along, adec, vmax = lim["alat"], lim["along"], lim["adec"], lim["vmax"]
    points = [0.0, 1.0, *shape.stalls()]
    if alat < INF:
        turns = _sorted_unique([*points, *shape.curvature_turns()])
        points += turns
        k0 = alat / (vmax * vmax)

        def f(w: float) -> float:
            return shape.abs_curvature(w) - k0

        crossings: list[float] = []
        for j in range(len(turns) - 1):
            fa = f(turns[j])
            fb = f(turns[j + 1])
            if (fa < 0) != (fb < 0) and fa != 0 and fb != 0:
                crossings.append(_bracket_root(f, turns[j], turns[j + 1], fa, fb))
        points += crossings
        if along < INF or adec < INF:
            # The ceiling's slope matters only where the ceiling is alat/|κ| (|κ| > k0): the slope
            # roots are searched only in the stretches whose middle is above k0 (a stall counts).
            cuts = _sorted_unique([*turns, *crossings])
            lateral: list[float] = []
            for j in range(len(cuts) - 1):
                if not (f(0.5 * (cuts[j] + cuts[j + 1])) <= 0):
                    lateral += (cuts[j], cuts[j + 1])
            if lateral:
                points += shape.slope_roots(alat, along, adec, lateral)
    return _sorted_unique(points)


def _box_spans(contour: Contour, lim: Mapping[str, Any]) -> Spans:
    """boxSpans: the spans, with their lateral panels; t0[count] is the lap time."""
    coef = contour.coefficients.tolist()
    n = len(coef)
    L = contour.length

    def length_at(i: int, w: float) -> float:
        return float(contour._length_at(np.array([i]), np.array([w]))[0])

    shapes = [_Shape(row) for row in coef]
    nodes: list[tuple[int, float, float, float]] = []  # segment, w, s, u
    cuts: list[list[float]] = []
    for i in range(n):
        points = _breakpoints(shapes[i], lim)
        cuts.append(points)
        for w in points:
            s = L if i == n - 1 and w == 1 else length_at(i, w)
            nodes.append((i, w, s, _ceiling_at(shapes[i], lim, w)))
    m = len(nodes)
    a2 = 2 * lim["along"]
    b2 = 2 * lim["adec"]
    IF = [INF] * m
    IB = [INF] * m
    if a2 < INF:
        g = [p[3] - a2 * p[2] for p in nodes]
        suffix = INF
        after = [0.0] * m
        for j in range(m - 1, -1, -1):
            after[j] = suffix
            suffix = min(suffix, g[j])
        prefix = INF
        for j in range(m):
            prefix = min(prefix, g[j])
            IF[j] = min(prefix, after[j] + a2 * L)
    if b2 < INF:
        h = [p[3] + b2 * p[2] for p in nodes]
        prefix = INF
        before = [0.0] * m
        for j in range(m):
            before[j] = prefix
            prefix = min(prefix, h[j])
        suffix = INF
        for j in range(m - 1, -1, -1):
            suffix = min(suffix, h[j])
            IB[j] = min(suffix, before[j] + b2 * L)

    spans = SpanList()
    lap_time = 0.0
    other_length = 0.0
    vmax, alat = lim["vmax"], lim["alat"]
    base = 0
    for i in range(n):
        shape = shapes[i]
        points = cuts[i]

        def s_of(w: float, i: int = i) -> float:
            return length_at(i, w)

        def U(w: float, shape: _Shape = shape) -> float:
            return _ceiling_at(shape, lim, w)

        for j in range(len(points) - 1):
            node = base + j
            _, pw, ps, pu = nodes[node]
            _, qw, qs, qu = nodes[node + 1]
            if not (qw > pw):
                continue
            iF = IF[node]
            iB = IB[node + 1]

            def A(s: float, iF: float = iF) -> float:
                return iF + a2 * s if a2 < INF else INF

            def B(s: float, iB: float = iB) -> float:
                return iB - b2 * s if b2 < INF else INF

            # At a stall the ceiling is 0 at one point only (its cones count, through IF and IB);
            # inside the piece it is its limit there, which on a straight stretch is not 0.
            pu_in = pu if pu > 0 else _ceiling_near(shape, lim, pw, qw)
            qu_in = qu if qu > 0 else _ceiling_near(shape, lim, qw, pw)
            inside: list[float] = []

            def cut(f: Callable[[float], float], fa: float, fb: float, pw: float = pw, qw: float = qw) -> None:
                if math.isfinite(fa) and math.isfinite(fb) and (fa < 0) != (fb < 0) and fa != 0 and fb != 0:
                    inside.append(_bracket_root(f, pw, qw, fa, fb))

            cut(lambda w: U(w) - A(s_of(w)), pu_in - A(ps), qu_in - A(qs))
            cut(lambda w: U(w) - B(s_of(w)), pu_in - B(ps), qu_in - B(qs))
            cut(lambda w: A(s_of(w)) - B(s_of(w)), A(ps) - B(ps), A(qs) - B(qs))
            ws = _sorted_unique([pw, qw, *(w for w in inside if pw < w < qw)])
            last = len(ws) - 1
            ss = [ps if k == 0 else (qs if k == last else s_of(w)) for k, w in enumerate(ws)]
            ceiling_kind = LATERAL if shape.abs_curvature(0.5 * (pw + qw)) * vmax * vmax > alat else TOP_SPEED
            us = [pu_in if k == 0 else (qu_in if k == last else U(w)) for k, w in enumerate(ws)]
            for k in range(last):
                w0, w1 = ws[k], ws[k + 1]
                s0, s1 = ss[k], ss[k + 1]
                aU = A(s0) - us[k] + (A(s1) - us[k + 1])
                bU = B(s0) - us[k] + (B(s1) - us[k + 1])
                aB = A(s0) - B(s0) + (A(s1) - B(s1))
                kind = ceiling_kind
                u0, u1 = us[k], us[k + 1]
                if aU < 0 and not (aB > 0):
                    kind = THROTTLE
                    u0, u1 = _max0(A(s0)), _max0(A(s1))
                elif bU < 0 and aB > 0:
                    kind = BRAKING
                    u0, u1 = _max0(B(s0)), _max0(B(s1))
                if kind == LATERAL:
                    before = len(spans.panels)
                    dt = build_lateral_panels(shape, alat, w0, w1, 0.0, s0, spans.panels)
                    spans.push(kind, i, w0, w1, s0, s1, u0, u1, dt, (len(spans.panels) - before) // PANEL_STRIDE)
                    lap_time += dt
                    other_length += s1 - s0
                elif kind == TOP_SPEED:
                    spans.push(kind, i, w0, w1, s0, s1, u0, u1, (s1 - s0) / vmax)
                else:
                    v = math.sqrt(u0) + math.sqrt(u1)
                    dt = (2 * (s1 - s0)) / v if v > 0 else 0.0
                    spans.push(kind, i, w0, w1, s0, s1, u0, u1, dt)
                    lap_time += dt
                    other_length += s1 - s0
        base += len(points)
    return spans.finish(lap_time + _max0(L - other_length) / vmax)


@dataclass(frozen=True)
class Phase:
    """A stretch of the lap in one phase ("throttle", "braking", "lateral", "topSpeed"), from s = from_ to s = to."""

    kind: str
    from_: float
    to: float


@dataclass(frozen=True)
class SpeedProfile:
    """What retime() gives: the limits as given, L, the lap time and the phases in order of s,
    and the readers at any s or t (profile.ts's speedAt, ceilingAt, timeAt, lengthAtTime: the
    same doubles). Each reader takes a finite number (taken modulo L or the lap time) or a numpy
    array of them (an array of the same shape back)."""

    limits: dict
    length: float
    lap_time: float
    phases: tuple
    #: The spans and their reader (_profile_reader.py); None only for a profile not made by retime().
    _reader: Optional[ProfileReader] = field(default=None, repr=False, compare=False)

    def speed_at(self, s: Any) -> Any:
        """v at arc length s."""
        return read_profile(self, "speed_at", "s", s)

    def ceiling_at(self, s: Any) -> Any:
        """The ceiling min(vmax, √(alat/|κ|)) at arc length s (0 at a stall)."""
        return read_profile(self, "ceiling_at", "s", s)

    def time_at(self, s: Any) -> Any:
        """The retimed time from s = 0 to s, in [0, lap_time) (but for the core's rounding: at
        s = 0 a lateral span's panel can give a few ulps of the lap either side of 0, as the core does)."""
        return read_profile(self, "time_at_length", "s", s)

    def length_at_time(self, t: Any) -> Any:
        """The arc length reached at retimed time t, in [0, L) (but for the core's rounding: a
        lateral span at the lap's start can give a few ulps of L below 0, as the core does)."""
        return read_profile(self, "length_at_lap_time", "t", t)


def retime(contour: Contour, limits: Mapping[str, Any]) -> SpeedProfile:
    """The loop driven as fast as the limits allow: vmax (required), alat, along, adec (default
    along), each from 1e-9 to 1e9, grip "box" (default) or "ellipse" (the friction ellipse, which
    needs alat and along: _retime_ellipse.py). Raises TypeError / ValueError with the core's
    sentences (a loop of length 0; with the ellipse, a loop that stops)."""
    if not isinstance(contour, Contour):
        raise TypeError("contour must be a contour from build_contour or generate")
    checked = check_retime_limits(limits)
    if not (contour.length > 0):
        raise ValueError(
            "this loop has length 0 (every via point is the same point at rest): it has no retimed lap; "
            "move a via point or give it a velocity"
        )
    if checked["grip"] == "ellipse":
        # Imported here: _retime_ellipse.py reuses this module's breakpoints and ceiling.
        from ._retime_ellipse import ellipse_spans

        spans = ellipse_spans(contour, checked)
    else:
        spans = _box_spans(contour, checked)
    phases: list[list[Any]] = []
    for kind, s0, s1 in zip(spans.kind, spans.s0, spans.s1):
        if not (s1 > s0):
            continue
        name = PHASE_KINDS[kind]
        if phases and phases[-1][0] == name:
            phases[-1][2] = s1
        else:
            phases.append([name, s0, s1])
    return SpeedProfile(
        limits=given_limits(checked),
        length=contour.length,
        lap_time=spans.t0[spans.count],
        phases=tuple(Phase(k, a, b) for k, a, b in phases),
        _reader=ProfileReader(contour, checked, spans),
    )
