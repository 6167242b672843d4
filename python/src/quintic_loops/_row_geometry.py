"""What a retimed row needs of the curve at (segment, w): src/core/retime/rowGeometry.ts, with
segments.ts's and derivatives.ts's Horner forms written out in their order, so that the point,
the unit tangent, the signed curvature and the lateral limit's slope are the TypeScript's doubles.

A segment is its row of the contour's coefficients as a list of 12 floats (X0…X5, Y0…Y5).
"""

from __future__ import annotations

import math
from typing import Sequence

__all__ = ["RowGeometry", "lateral_rate_at", "curvature_at_segment"]

NAN = math.nan


def _quintic(c: Sequence[float], o: int, w: float) -> float:
    return c[o] + w * (c[o + 1] + w * (c[o + 2] + w * (c[o + 3] + w * (c[o + 4] + w * c[o + 5]))))


def _slope(c: Sequence[float], o: int, w: float) -> float:
    return c[o + 1] + w * (2 * c[o + 2] + w * (3 * c[o + 3] + w * (4 * c[o + 4] + w * 5 * c[o + 5])))


def _second(c: Sequence[float], o: int, w: float) -> float:
    return 2 * c[o + 2] + w * (6 * c[o + 3] + w * (12 * c[o + 4] + w * 20 * c[o + 5]))


def _third(c: Sequence[float], o: int, w: float) -> float:
    return 6 * c[o + 3] + w * (24 * c[o + 4] + w * 60 * c[o + 5])


def _js_divide(a: float, b: float) -> float:
    """a / b as JavaScript divides (±∞ or NaN for b = 0), for a product that underflows."""
    if b != 0:
        return a / b
    if a != a or a == 0:
        return NAN
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def curvature_at_segment(c: Sequence[float], w: float) -> float:
    """derivatives.ts's curvatureAtSegment: signed curvature at w of the segment c; NaN at a stall."""
    dx = _slope(c, 0, w)
    dy = _slope(c, 6, w)
    ddx = _second(c, 0, w)
    ddy = _second(c, 6, w)
    s2 = dx * dx + dy * dy
    cube = s2 * math.sqrt(s2)
    return (dx * ddy - dy * ddx) / cube if cube > 1e-290 else NAN


def lateral_rate_at(c: Sequence[float], w: float, alat: float) -> float:
    """dt/dw on the lateral limit alat at w: √(|C| / (alat·|P'|)); 0 at a stall."""
    dx = _slope(c, 0, w)
    dy = _slope(c, 6, w)
    C = dx * _second(c, 6, w) - dy * _second(c, 0, w)
    S = dx * dx + dy * dy
    return math.sqrt(abs(C) / (alat * math.sqrt(S))) if S > 0 else 0.0


class RowGeometry:
    """Filled by at(): the row's point, unit tangent (at a stall, the direction the curve leaves
    it: P''/|P''|), signed curvature (NaN at a stall) and ½·d(alat/|κ|)/ds per unit of alat."""

    __slots__ = ("x", "y", "tx", "ty", "curvature", "lateral_slope", "stall")

    def __init__(self) -> None:
        self.x = 0.0
        self.y = 0.0
        self.tx = 1.0
        self.ty = 0.0
        self.curvature = NAN
        self.lateral_slope = 0.0
        self.stall = False

    def at(self, c: Sequence[float], w: float) -> None:
        self.x = _quintic(c, 0, w)
        self.y = _quintic(c, 6, w)
        dx = _slope(c, 0, w)
        dy = _slope(c, 6, w)
        ddx = _second(c, 0, w)
        ddy = _second(c, 6, w)
        S = dx * dx + dy * dy
        scale = abs(ddx) + abs(ddy) + abs(c[1]) + abs(c[7])
        if not (S > 1e-24 * scale * scale):
            m = math.sqrt(ddx * ddx + ddy * ddy)
            self.tx = ddx / m if m > 0 else 1.0
            self.ty = ddy / m if m > 0 else 0.0
            self.curvature = NAN
            self.lateral_slope = 0.0
            self.stall = True
            return
        speed = math.sqrt(S)
        self.stall = False
        self.tx = dx / speed
        self.ty = dy / speed
        C = dx * ddy - dy * ddx
        self.curvature = _js_divide(C, S * speed)
        # ½·dU/ds = ½·alat·sgn(C)·Q/C² with Q = 1.5·S'·C − S·C' (geometry.ts), per unit of alat.
        dS = 2 * (dx * ddx + dy * ddy)
        dC = dx * _third(c, 6, w) - dy * _third(c, 0, w)
        self.lateral_slope = _js_divide(1.5 * dS * C - S * dC, 2 * C * abs(C)) if C != 0 else 0.0
