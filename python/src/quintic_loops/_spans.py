"""The retimed lap as spans of arc length (src/core/retime/spans.ts), and the lateral spans'
Chebyshev panels (lateralPanels.ts, chebyshev.ts's antiderivative and Clenshaw sum): what
retime() keeps so that the profile's reader (_profile_reader.py) and the retimed table can answer
at any s or t with the TypeScript's doubles.

Each span lies inside one segment and has one kind: at top speed (u = vmax²), at the lateral
limit (u = alat/|κ|), full throttle (u = u0 + 2·along·(s − s0)) or braking
(u = u0 − 2·adec·(s − s0)), u = v². A lateral span's panels are PANEL_STRIDE numbers each: w0,
w1, t0 (from the span's start), s0, then the antiderivative coefficients of dt/dw and of ds/dw
(18 each). The friction ellipse's throttle and braking spans carry nodes instead
(_ellipse_ode.py's NODE_STRIDE numbers each), pushed with ``stride=NODE_STRIDE``.

The numbers are Python floats in lists (not numpy), because they are read one at a time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ._retime_shape import (
    MAX_PANELS,
    N,
    NOISE_FACTOR,
    _cheb_coefficients,
    _cheb_node,
    _cheb_tail,
    _js_max,
    _lateral_rate,
    _rate_noise,
    _Shape,
)

__all__ = [
    "TOP_SPEED",
    "LATERAL",
    "THROTTLE",
    "BRAKING",
    "PANEL_STRIDE",
    "Spans",
    "SpanList",
    "span_at",
    "span_at_time",
    "build_lateral_panels",
    "panel_integral",
    "cheb_value",
]

TOP_SPEED, LATERAL, THROTTLE, BRAKING = 0, 1, 2, 3
#: Numbers a panel: w0, w1, t0, s0, then the time's and the length's antiderivatives (18 each).
PANEL_STRIDE = 4 + 36


@dataclass(frozen=True)
class Spans:
    """spans.ts's Spans: the spans in order of s round the lap; t0 has count + 1 entries, the last the lap time."""

    count: int
    kind: list[int]
    segment: list[int]
    w0: list[float]
    w1: list[float]
    s0: list[float]
    s1: list[float]
    u0: list[float]
    u1: list[float]
    t0: list[float]
    first_panel: list[int]
    panel_count: list[int]
    panels: list[float]


class SpanList:
    """spans.ts's SpanList: grows while the spans are found, then finish() makes a Spans."""

    def __init__(self) -> None:
        self.kind: list[int] = []
        self.segment: list[int] = []
        self.w0: list[float] = []
        self.w1: list[float] = []
        self.s0: list[float] = []
        self.s1: list[float] = []
        self.u0: list[float] = []
        self.u1: list[float] = []
        self.duration: list[float] = []
        self.first_panel: list[int] = []
        self.panel_count: list[int] = []
        self.panels: list[float] = []

    @property
    def count(self) -> int:
        return len(self.kind)

    def push(
        self,
        kind: int,
        segment: int,
        w0: float,
        w1: float,
        s0: float,
        s1: float,
        u0: float,
        u1: float,
        duration: float,
        panels: int = 0,
        stride: int = PANEL_STRIDE,
    ) -> None:
        """Adds a span, or extends the last one when it continues it (same kind and segment; not a
        lateral one, whose panels are its own, nor one with nodes): the TypeScript's merge, so the
        spans (and the sums of their durations) are the same."""
        last = len(self.kind) - 1
        if (
            last >= 0
            and kind != LATERAL
            and panels == 0
            and self.panel_count[last] == 0
            and self.kind[last] == kind
            and self.segment[last] == segment
            and self.w1[last] == w0
        ):
            self.w1[last] = w1
            self.s1[last] = s1
            self.u1[last] = u1
            self.duration[last] += duration
            return
        self.duration.append(duration)
        self.first_panel.append(len(self.panels) - panels * stride if panels > 0 else -1)
        self.panel_count.append(panels)
        self.kind.append(kind)
        self.segment.append(segment)
        self.w0.append(w0)
        self.w1.append(w1)
        self.s0.append(s0)
        self.s1.append(s1)
        self.u0.append(u0)
        self.u1.append(u1)

    def finish(self, lap_time: float) -> Spans:
        """The spans, their start times summed in order; the last span ends at lap_time."""
        count = len(self.kind)
        t0 = [0.0] * (count + 1)
        t = 0.0
        for k in range(count):
            t0[k] = t
            t += self.duration[k]
        t0[count] = lap_time
        return Spans(
            count=count,
            kind=list(self.kind),
            segment=list(self.segment),
            w0=list(self.w0),
            w1=list(self.w1),
            s0=list(self.s0),
            s1=list(self.s1),
            u0=list(self.u0),
            u1=list(self.u1),
            t0=t0,
            first_panel=list(self.first_panel),
            panel_count=list(self.panel_count),
            panels=[float(v) for v in self.panels],
        )


def span_at(spans: Spans, s: float) -> int:
    """The span holding s (the last whose s0 ≤ s), by bisection."""
    return _last_at_most(spans.s0, spans.count, s)


def span_at_time(spans: Spans, t: float) -> int:
    """The span holding retimed time t (the last whose t0 ≤ t)."""
    return _last_at_most(spans.t0, spans.count, t)


def _last_at_most(values, count: int, x: float) -> int:  # type: ignore[no-untyped-def]
    """spans.ts's lastAtMost: the last of values[0 … count − 1] (ascending) that is ≤ x (0 if none)."""
    lo = 0
    hi = count - 1
    while lo < hi:
        mid = (lo + hi + 1) >> 1
        if values[mid] <= x:
            lo = mid
        else:
            hi = mid - 1
    return lo


# -- chebyshev.ts ------------------------------------------------------------------------------
def _cheb_integral_into(c: list[float], half_width: float, out: list[float], p: int) -> float:
    """chebIntegral: the antiderivative's C_0 … C_17 (zero at x = −1) into out[p …]; the whole integral."""
    at_minus_one = 0.0
    at_one = 0.0
    for j in range(1, N + 2):
        before = c[j - 1] * (2 if j == 1 else 1)
        after = c[j + 1] if j + 1 <= N else 0.0
        C = (half_width * (before - after)) / (2 * j)
        out[p + j] = C
        at_minus_one += C if j % 2 == 0 else -C
        at_one += C
    out[p] = -at_minus_one
    return at_one - at_minus_one


def cheb_value(c: list[float], o: int, degree: int, x: float) -> float:
    """chebValue: Σ c_j T_j(x) for j = 0 … degree, by Clenshaw's recurrence."""
    b1 = 0.0
    b2 = 0.0
    x2 = 2 * x
    for j in range(degree, 0, -1):
        b = c[o + j] + x2 * b1 - b2
        b2 = b1
        b1 = b
    return c[o] + x * b1 - b2


# -- lateralPanels.ts --------------------------------------------------------------------------
def build_lateral_panels(shape: _Shape, alat: float, w0: float, w1: float, t0: float, s0: float, panels: list[float]) -> float:
    """buildLateralPanels: appends the panels of [w0, w1] to ``panels`` (times from t0, lengths
    from s0), each halved until its series' tails are resolved; returns the time the span takes.
    """
    t = t0
    s = s0
    abs_ = tuple([abs(v) for v in c] for c in (shape.x1, shape.y1, shape.x2, shape.y2))
    first = len(panels)
    stack: list[tuple[float, float, int]] = [(w0, w1, 0)]
    into = [0.0] * 36
    while stack:
        a, b, depth = stack.pop()
        noise = 0.0
        stalled = True
        t_values = [0.0] * (N + 1)
        s_values = [0.0] * (N + 1)
        for k in range(N + 1):
            w = _cheb_node(a, b, k)
            t_values[k] = _lateral_rate(shape, alat, w)
            S = shape.speed_squared(w)
            s_values[k] = math.sqrt(S) if S > 0 else 0.0
            if not shape.is_stall(w):
                noise = _js_max(noise, _rate_noise(shape, abs_, w))
                stalled = False
        t_series = _cheb_coefficients(t_values)
        s_series = _cheb_coefficients(s_values)
        m = 0.5 * (a + b)
        tail = _js_max(_cheb_tail(t_series), _cheb_tail(s_series))
        at_stall = shape.is_stall(a) or shape.is_stall(b)
        resolved = (
            stalled
            or tail <= 1e-12
            or (depth >= 10 and tail <= 1e-9)
            or (b - a <= 6e-8 * (w1 - w0) if at_stall else tail <= NOISE_FACTOR * noise)
        )
        room = (len(panels) - first) // PANEL_STRIDE + len(stack) + 2 <= MAX_PANELS
        if depth < 40 and m > a and m < b and not resolved and room:
            # Right half first on the stack, so the left comes off first: panels stay in order of w.
            stack.append((m, b, depth + 1))
            stack.append((a, m, depth + 1))
            continue
        dt = _cheb_integral_into(t_series, 0.5 * (b - a), into, 0)
        ds = _cheb_integral_into(s_series, 0.5 * (b - a), into, 18)
        panels.extend((a, b, t, s))
        panels.extend(into)
        t += dt
        s += ds
    return t - t0


def panel_integral(panels: list[float], o: int, w: float, which: int) -> float:
    """panelIntegral: the panel's time (which = 0) or length (which = 1) from its start to w ∈ [w0, w1]."""
    a = panels[o]
    b = panels[o + 1]
    x = (2 * w - a - b) / (b - a) if b > a else -1.0
    return cheb_value(panels, o + 4 + 18 * which, N + 1, -1.0 if x < -1 else (1.0 if x > 1 else x))
