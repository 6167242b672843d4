"""Reading a retimed lap's spans (_spans.py) at an arc length or at a retimed time: the speed, the
time, the length, and where on the curve (segment, w) that is. src/core/retime/profileReader.ts
and the reading half of profile.ts (speedAt, ceilingAt, timeAt, lengthAtTime), line for line in
plain Python floats, so every answer is the TypeScript's double.

The reader is stateful as the TypeScript's is (place() and length_at_time() leave the place in
``segment``, ``w`` and ``s``): the table's sampler passes a span index it already holds, so rows
in order cost no search. The arc-length look-up (table.ts's locate) is done here on the
contour's table as Python scalars: numpy's per-call cost is far above the look-up's own.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from ._ellipse_ode import NODE_STRIDE, node_at, node_value
from ._jsnum import show
from ._retime_shape import EPSILON, INF, _bracket_root, _max0
from ._row_geometry import curvature_at_segment, lateral_rate_at
from ._spans import BRAKING, LATERAL, PANEL_STRIDE, THROTTLE, TOP_SPEED, Spans, panel_integral, span_at, span_at_time

__all__ = ["ProfileReader", "read_profile", "wrap_modulo"]


def wrap_modulo(value: float, period: float) -> float:
    """wrap.ts's wrapModulo: value modulo period into [0, period); 0 if not finite (as a double:
    Math.floor(−0) is −0, which Python's int floor would lose)."""
    if not (period > 0) or not math.isfinite(value):
        return 0.0
    q = value / period
    f = float(math.floor(q)) if q != 0 else q
    r = value - f * period
    if r < 0:
        r += period
    return r if r >= 0 and r < period else 0.0


def _clamp01(x: float) -> float:
    """Math.min(1, Math.max(0, x)), NaN kept."""
    if x != x:
        return x
    return 1.0 if x > 1 else (0.0 if not (x > 0) else x)


class ProfileReader:
    """profileReader.ts's ProfileReader over one contour, its checked limits and its spans."""

    def __init__(self, contour: Any, limits: Mapping[str, Any], spans: Spans) -> None:
        self.contour = contour
        self.limits = limits
        self.spans = spans
        self.ellipse = limits["grip"] == "ellipse"
        self.coef: list[list[float]] = contour.coefficients.tolist()
        self.count = len(self.coef)
        table = contour._table
        self.L = float(table.length)
        self.cells = int(table.grid.shape[0])
        self.grid: list[int] = [int(v) for v in table.grid.tolist()]
        self.starts: list[float] = table.starts.tolist()
        self.inv_length: list[float] = table.inv_length.tolist()
        self.piece_segment: list[int] = [int(v) for v in table.segment.tolist()]
        self.inverse: list[list[float]] = table.inverse.tolist()
        #: Set by place() and length_at_time(): where on the curve; by length_at_time(): the arc length.
        self.segment = 0
        self.w = 0.0
        self.s = 0.0

    # -- table.ts's locate, as scalars -------------------------------------------------------
    def locate(self, s: float) -> None:
        """(segment, w) at arc length s (any real, taken modulo L) into self.segment, self.w."""
        L = self.L
        if L == 0:
            self.segment = 0
            self.w = 0.0
            return
        r = s if (s > 0 and s < L) else wrap_modulo(s, L)
        cells = self.cells
        c = math.floor(r * (cells / L))
        if c >= cells:
            c = cells - 1
        elif c < 0:
            c = 0
        k = self.grid[c]
        starts = self.starts
        while starts[k + 1] <= r:
            k += 1
        x = (r - starts[k]) * self.inv_length[k]
        q = self.inverse[k]
        w = q[7]
        for j in range(6, -1, -1):
            w = w * x + q[j]
        self.segment = self.piece_segment[k]
        self.w = 0.0 if w < 0 else (1.0 if w > 1 else w)

    def length_at(self, segment: int, w: float) -> float:
        """table.ts's lengthAt: the length from the start of the lap to (segment, w)."""
        return float(self.contour._length_at(np.array([segment]), np.array([w]))[0])

    # -- profileReader.ts --------------------------------------------------------------------
    def _has_nodes(self, k: int) -> bool:
        kind = self.spans.kind[k]
        return self.ellipse and (kind == THROTTLE or kind == BRAKING)

    def node_value_at(self, k: int, w: float, which: int) -> float:
        """u (which = 1) or the time from the span's start (which = 3) at w of node span k."""
        spans = self.spans
        panels = spans.panels
        return node_value(panels, node_at(panels, spans.first_panel[k], spans.panel_count[k], w), w, which)

    def place(self, k: int, s: float) -> None:
        """(segment, w) at arc length s in span k: the table's inverse, kept inside the span."""
        spans = self.spans
        self.locate(s)
        segment = spans.segment[k]
        if self.segment != segment:
            # s at the span's very end or start, rounded into the next segment: the span's own end.
            self.w = spans.w0[k] if s <= 0.5 * (spans.s0[k] + spans.s1[k]) else spans.w1[k]
            self.segment = segment
        if self.w < spans.w0[k]:
            self.w = spans.w0[k]
        elif self.w > spans.w1[k]:
            self.w = spans.w1[k]

    def squared_speed(self, k: int, s: float) -> float:
        """u = v² at arc length s of span k, at the place place() found."""
        spans = self.spans
        limits = self.limits
        kind = spans.kind[k]
        vmax2 = limits["vmax"] * limits["vmax"]
        if kind == TOP_SPEED:
            # A stall on a straight stretch (|κ| = 0 either side, the tangent reversing): v = 0 there.
            c = curvature_at_segment(self.coef[self.segment], self.w)
            return vmax2 if c == c else 0.0
        if self._has_nodes(k):
            u = self.node_value_at(k, self.w, 1)
        elif kind == LATERAL:
            c = curvature_at_segment(self.coef[self.segment], self.w)
            u = (limits["alat"] / abs(c) if c != 0 else INF) if c == c else 0.0
        elif kind == THROTTLE:
            u = spans.u0[k] + 2 * limits["along"] * (s - spans.s0[k])
        else:
            # profileReader.ts: at a stall a braking span starts at (without an along limit), v = 0.
            if s == spans.s0[k] and not (limits["along"] < INF):
                c = curvature_at_segment(self.coef[self.segment], self.w)
                if c != c:
                    return 0.0
            u = spans.u0[k] - 2 * limits["adec"] * (s - spans.s0[k])
        return 0.0 if u < 0 else (vmax2 if u > vmax2 else u)

    def panel_at_w(self, k: int, w: float) -> int:
        """The panel of lateral span k holding w."""
        panels = self.spans.panels
        o = self.spans.first_panel[k]
        end = o + self.spans.panel_count[k] * PANEL_STRIDE
        while o + PANEL_STRIDE < end and panels[o + PANEL_STRIDE] <= w:
            o += PANEL_STRIDE
        return o

    def time_at(self, k: int, s: float, v: float) -> float:
        """Retimed time at arc length s of span k (place() called), given its speed v there."""
        spans = self.spans
        kind = spans.kind[k]
        ds = s - spans.s0[k]
        if kind == TOP_SPEED:
            return spans.t0[k] + ds / self.limits["vmax"]
        if self._has_nodes(k):
            return spans.t0[k] + self.node_value_at(k, self.w, 3)
        if kind == LATERAL:
            o = self.panel_at_w(k, self.w)
            return spans.t0[k] + spans.panels[o + 2] + _max0(panel_integral(spans.panels, o, self.w, 0))
        total = math.sqrt(spans.u0[k]) + v
        return spans.t0[k] + ((2 * ds) / total if total > 0 else 0.0)

    def length_at_time(self, k: int, t: float) -> float:
        """Arc length at retimed time t of span k into self.s, the place into (segment, w); returns v."""
        spans = self.spans
        limits = self.limits
        kind = spans.kind[k]
        dt = t - spans.t0[k]
        s0 = spans.s0[k]
        if kind == LATERAL:
            return self._lateral_at_time(k, dt)
        if self._has_nodes(k):
            return self._nodes_at_time(k, dt)
        if kind == TOP_SPEED:
            v = limits["vmax"]
            s = s0 + v * dt
        elif kind == THROTTLE:
            v0 = math.sqrt(spans.u0[k])
            v = v0 + limits["along"] * dt
            s = s0 + 0.5 * (v0 + v) * dt
        else:
            v0 = math.sqrt(spans.u0[k])
            v = _max0(v0 - limits["adec"] * dt)
            s = s0 + 0.5 * (v0 + v) * dt
        if s > spans.s1[k]:
            s = spans.s1[k]
        self.s = s
        self.place(k, s)
        # At a stall a braking span starts at (no along limit), v = 0, as squared_speed says.
        if kind == BRAKING and s == s0 and not (limits["along"] < INF):
            return math.sqrt(self.squared_speed(k, s))
        return v

    def _nodes_at_time(self, k: int, dt: float) -> float:
        """length_at_time on a span with nodes: the node interval by time, then its cubic's root."""
        spans = self.spans
        panels = spans.panels
        o = spans.first_panel[k]
        lo = 0
        hi = spans.panel_count[k] - 2
        while lo < hi:
            mid = (lo + hi + 1) >> 1
            if panels[o + mid * NODE_STRIDE + 3] <= dt:
                lo = mid
            else:
                hi = mid - 1
        p = o + lo * NODE_STRIDE
        a = panels[p]
        b = panels[p + NODE_STRIDE]

        def f(w: float) -> float:
            return node_value(panels, p, w, 3) - dt

        fa = f(a)
        fb = f(b)
        w = a if fa >= 0 else (b if fb <= 0 else _bracket_root(f, a, b, fa, fb))
        segment = spans.segment[k]
        self.segment = segment
        self.w = w
        last = segment == self.count - 1 and w == 1
        s = self.L if last else self.length_at(segment, w)
        self.s = spans.s0[k] if s < spans.s0[k] else (spans.s1[k] if s > spans.s1[k] else s)
        return math.sqrt(self.squared_speed(k, self.s))

    def _lateral_at_time(self, k: int, dt: float) -> float:
        """length_at_time on a lateral span: Newton on the panel's time, kept in its bracket."""
        spans = self.spans
        panels = spans.panels
        o = spans.first_panel[k]
        end = o + spans.panel_count[k] * PANEL_STRIDE
        while o + PANEL_STRIDE < end and panels[o + PANEL_STRIDE + 2] <= dt:
            o += PANEL_STRIDE
        segment = spans.segment[k]
        c = self.coef[segment]
        alat = self.limits["alat"]
        a = panels[o]
        b = panels[o + 1]
        target = dt - panels[o + 2]
        total = panel_integral(panels, o, b, 0)
        w = a + (b - a) * _clamp01(target / total) if total > 0 else a
        for _ in range(60):
            f = panel_integral(panels, o, w, 0) - target
            if f == 0:
                break
            if f < 0:
                a = w
            else:
                b = w
            rate = lateral_rate_at(c, w, alat)
            nxt = w - f / rate if rate > 0 else 0.5 * (a + b)
            if not (nxt > a and nxt < b):
                nxt = 0.5 * (a + b)
            if abs(nxt - w) <= 2 * EPSILON * max(1e-300, abs(w)) or not (b > a):
                w = nxt
                break
            w = nxt
        self.segment = segment
        self.w = w
        s = panels[o + 3] + panel_integral(panels, o, w, 1)
        self.s = spans.s0[k] if s < spans.s0[k] else (spans.s1[k] if s > spans.s1[k] else s)
        return math.sqrt(self.squared_speed(k, self.s))

    # -- profile.ts's readers, on a checked finite s or t -----------------------------------
    def speed_at(self, s: float) -> float:
        r = wrap_modulo(s, self.L)
        k = span_at(self.spans, r)
        self.place(k, r)
        return math.sqrt(self.squared_speed(k, r))

    def ceiling_at(self, s: float) -> float:
        self.locate(s)
        c = curvature_at_segment(self.coef[self.segment], self.w)
        if c != c:
            return 0.0
        alat = self.limits["alat"]
        lateral = math.sqrt(alat / abs(c)) if c != 0 else INF
        vmax = self.limits["vmax"]
        return lateral if lateral < vmax else vmax

    def time_at_length(self, s: float) -> float:
        r = wrap_modulo(s, self.L)
        k = span_at(self.spans, r)
        self.place(k, r)
        t = self.time_at(k, r, math.sqrt(self.squared_speed(k, r)))
        return t if t < self.spans.t0[self.spans.count] else 0.0

    def length_at_lap_time(self, t: float) -> float:
        lap = self.spans.t0[self.spans.count]
        r = wrap_modulo(t, lap)
        self.length_at_time(span_at_time(self.spans, r), r)
        return self.s if self.s < self.L else 0.0


def read_profile(profile: Any, method: str, name: str, value: Any) -> Any:
    """A SpeedProfile reader at a number or at each element of an array (a loop: the reader is
    scalar, so each element is the TypeScript's double). Raises TypeError for a value that is not
    a number and ValueError for one that is not finite, naming it (profile.ts's checkFinite)."""
    from .contour import _check_real

    reader = profile._reader
    if reader is None:
        raise TypeError(f"profile must be a speed profile from retime, got {show(profile)}")
    arr, scalar = _check_real(name, value)
    fn = getattr(reader, method)
    if scalar:
        return fn(float(arr[0]))
    flat = arr.reshape(-1).tolist()
    return np.array([fn(v) for v in flat], dtype=np.float64).reshape(arr.shape)
