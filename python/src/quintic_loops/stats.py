"""contour_stats: a contour's figures (src/core/analysis/stats.ts), its extremes of speed,
acceleration, jerk and curvature with where they happen, found from the polynomials' roots, and
how many times the loop crosses itself (crossings.ts, ported in _crossings.py: the same count)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ._crossings import count_self_crossings
from ._poly import add_list as _add
from ._poly import derivative_list as _der
from ._poly import horner_list as _horner
from ._poly import multiply_list as _mul
from ._poly import scalar_roots
from .contour import Contour

__all__ = ["Extreme", "ContourStats", "contour_stats"]


@dataclass(frozen=True)
class Extreme:
    value: float
    t: float
    s: float


@dataclass(frozen=True)
class ContourStats:
    length: float
    period: float
    bounds: dict
    max_speed: Extreme
    min_speed: Extreme
    max_acceleration: Extreme
    max_jerk: Extreme
    max_curvature: Extreme
    min_radius: Extreme
    #: Points where the loop crosses itself, each counted once (crossings.ts's rule: touches and
    #: stretches run along twice do not count); None past 100 000, where counting stops.
    self_intersections: Optional[int] = None


class _Tracker:
    __slots__ = ("largest", "value", "segment", "w")

    def __init__(self, largest: bool) -> None:
        self.largest = largest
        self.value = -math.inf if largest else math.inf
        self.segment = 0
        self.w = 0.0

    def offer(self, value: float, segment: int, w: float) -> None:
        if (value > self.value) if self.largest else (value < self.value):
            self.value = value
            self.segment = segment
            self.w = w


def _half_square_slope(fx: list[float], fy: list[float]) -> list[float]:
    return _add(_mul(fx, _der(fx)), _mul(fy, _der(fy)))


def _candidates(p: list[float]) -> list[float]:
    return [0.0, 1.0, *scalar_roots(p, 0.0, 1.0)]


def _norm(px: list[float], py: list[float], w: float) -> float:
    x = _horner(px, len(px) - 1, w)
    y = _horner(py, len(py) - 1, w)
    return math.sqrt(x * x + y * y)


def contour_stats(contour: Contour, *, count_crossings: bool = True) -> ContourStats:
    """The contour's length, period and box, its extremes of speed, acceleration, jerk and
    curvature, each with its time t and arc length s, and its self-crossing count (as the core's
    contourStats). ``count_crossings=False`` leaves ``self_intersections`` None and skips its cost
    (milliseconds a loop, seconds for a scribble of 25 000 crossings)."""
    if not isinstance(contour, Contour):
        raise TypeError("contour must be a contour from build_contour or generate")
    T = contour.step_size
    coef = contour.coefficients.tolist()
    max_speed, min_speed = _Tracker(True), _Tracker(False)
    max_acc, max_jerk, max_curv = _Tracker(True), _Tracker(True), _Tracker(True)
    for i, row in enumerate(coef):
        x1 = _der(row[0:6])
        y1 = _der(row[6:12])
        x2, y2 = _der(x1), _der(y1)
        x3, y3 = _der(x2), _der(y2)
        speed_stops = _candidates(_half_square_slope(x1, y1))
        for w in speed_stops:
            v = _norm(x1, y1, w) / T
            max_speed.offer(v, i, w)
            min_speed.offer(v, i, w)
        for w in _candidates(_half_square_slope(x2, y2)):
            max_acc.offer(_norm(x2, y2, w) / (T * T), i, w)
        for w in _candidates(_half_square_slope(x3, y3)):
            max_jerk.offer(_norm(x3, y3, w) / ((T * T) * T), i, w)
        C = _add(_mul(x1, y2), [-c for c in _mul(y1, x2)])
        S = _add(_mul(x1, x1), _mul(y1, y1))
        R = _add([2 * c for c in _mul(_der(C), S)], [-3 * c for c in _mul(C, _der(S))])
        for w in [*_candidates(R), *speed_stops]:
            dx = _horner(x1, 4, w)
            dy = _horner(y1, 4, w)
            s2 = dx * dx + dy * dy
            if not (s2 > 0):
                continue
            k = abs(dx * _horner(y2, 3, w) - dy * _horner(x2, 3, w)) / (s2 * math.sqrt(s2))
            max_curv.offer(k, i, w)

    period = contour.period

    def where(tr: _Tracker, value: float) -> Extreme:
        t = tr.segment * T + tr.w * T
        if not (t < period):
            t = 0.0
        return Extreme(value=value, t=t, s=float(contour.length_at(t)))

    stall = not (min_speed.value > 0)
    curvature = where(min_speed, math.inf) if stall else where(max_curv, max_curv.value)
    radius = 0.0 if curvature.value == math.inf else (math.inf if curvature.value == 0 else 1 / curvature.value)
    return ContourStats(
        length=contour.length,
        period=period,
        bounds=contour.bounds,
        max_speed=where(max_speed, max_speed.value),
        min_speed=where(min_speed, min_speed.value),
        max_acceleration=where(max_acc, max_acc.value),
        max_jerk=where(max_jerk, max_jerk.value),
        max_curvature=curvature,
        min_radius=Extreme(value=radius, t=curvature.t, s=curvature.s),
        self_intersections=count_self_crossings(coef, contour.bounds) if count_crossings else None,
    )


def _as_row(stats: ContourStats) -> dict[str, float]:
    return {
        "max_speed": stats.max_speed.value,
        "min_speed": stats.min_speed.value,
        "max_acceleration": stats.max_acceleration.value,
        "max_jerk": stats.max_jerk.value,
        "max_curvature": stats.max_curvature.value,
        "min_radius": stats.min_radius.value,
    }


_ = np  # numpy is the package's one dependency; stats needs only floats
