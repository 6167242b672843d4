"""One segment's curvature polynomials and the lateral spans' Chebyshev pieces (src/core/retime's
geometry.ts, chebyshev.ts and lateralPanels.ts), for retime.py and _spans.py (which builds the
panels): the TypeScript's arithmetic in its order."""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from ._poly import add_list as _add
from ._poly import derivative_list as _der
from ._poly import horner_list as _horner
from ._poly import multiply_list as _mul
from ._poly import scalar_roots

INF = math.inf
EPSILON = 2.0**-52


# -- polynomial.ts's list forms --------------------------------------------------------------


def _max0(x: float) -> float:
    """Math.max(0, x)."""
    return x if x > 0 or x != x else 0.0


# -- geometry.ts -------------------------------------------------------------------------------
class _Shape:
    """One segment's curvature polynomials in w (geometry.ts's SegmentShape)."""

    def __init__(self, row: list[float]) -> None:
        self.x1 = _der(row[0:6])
        self.y1 = _der(row[6:12])
        self.x2 = _der(self.x1)
        self.y2 = _der(self.y1)
        self.C = _add(_mul(self.x1, self.y2), [-c for c in _mul(self.y1, self.x2)])
        self.S = _add(_mul(self.x1, self.x1), _mul(self.y1, self.y1))
        self.Q = _add([1.5 * c for c in _mul(_der(self.S), self.C)], [-c for c in _mul(self.S, _der(self.C))])
        m = 0.0
        for c in self.S:
            m = max(m, abs(c))
        self.s_scale = m

    def cross(self, w: float) -> float:
        return _horner(self.x1, 4, w) * _horner(self.y2, 3, w) - _horner(self.y1, 4, w) * _horner(self.x2, 3, w)

    def speed_squared(self, w: float) -> float:
        dx = _horner(self.x1, 4, w)
        dy = _horner(self.y1, 4, w)
        return dx * dx + dy * dy

    def is_stall(self, w: float) -> bool:
        return not (self.speed_squared(w) > 1e-24 * self.s_scale)

    def abs_curvature(self, w: float) -> float:
        S = self.speed_squared(w)
        if self.is_stall(w):
            return INF
        return abs(self.cross(w)) / (S * math.sqrt(S))

    def stalls(self) -> list[float]:
        if self.s_scale == 0:
            return [0.0, 1.0]
        return [w for w in [0.0, 1.0, *scalar_roots(_der(self.S), 0.0, 1.0)] if self.is_stall(w)]

    def slope_roots(self, alat: float, along: float, adec: float, intervals: tuple | list = (0.0, 1.0)) -> list[float]:
        """Roots of alat·Q − k·C² for k = ±2·along, ±2·adec, strictly inside each [lo, hi] pair of ``intervals``."""
        C2 = _mul(self.C, self.C)
        ks: dict[float, None] = {}
        if along < INF:
            ks[2 * along] = None
            ks[-2 * along] = None
        if adec < INF:
            ks[2 * adec] = None
            ks[-2 * adec] = None
        Q = [alat * c for c in self.Q]
        out: list[float] = []
        for k in ks:
            p = _add(Q, [-k * c for c in C2])
            for j in range(0, len(intervals) - 1, 2):
                out += scalar_roots(p, intervals[j], intervals[j + 1])
        return out

    def curvature_turns(self) -> list[float]:
        return [*scalar_roots(self.Q, 0.0, 1.0), *scalar_roots(self.C, 0.0, 1.0)]


def _bracket_root(f: Callable[[float], float], a: float, b: float, fa: float, fb: float) -> float:
    """geometry.ts's bracketRoot: Illinois regula falsi on a sign change."""
    if fa == 0:
        return a
    if fb == 0:
        return b
    side = 0
    for _ in range(100):
        with np.errstate(all="ignore"):
            c = float(np.float64(a * fb - b * fa) / np.float64(fb - fa))
        if not (c > a and c < b):
            c = 0.5 * (a + b)
        if not (c > a and c < b):
            return c
        fc = f(c)
        if fc == 0:
            return c
        if (fc < 0) == (fa < 0):
            a = c
            fa = fc
            if side == -1:
                fb *= 0.5
            side = -1
        else:
            b = c
            fb = fc
            if side == 1:
                fa *= 0.5
            side = 1
        if b - a <= 4 * EPSILON * max(abs(a), abs(b), 1e-300):
            break
    return a if fa == 0 else (a if abs(fa) < abs(fb) else b)


# -- chebyshev.ts and lateralPanels.ts ---------------------------------------------------------
N = 16
COS = [
    1, 0.9807852804032304, 0.9238795325112867, 0.8314696123025452, 0.7071067811865476, 0.5555702330196023,
    0.38268343236508984, 0.19509032201612833, 0, -0.1950903220161282, -0.3826834323650897, -0.555570233019602,
    -0.7071067811865475, -0.8314696123025453, -0.9238795325112867, -0.9807852804032304, -1, -0.9807852804032304,
    -0.9238795325112868, -0.8314696123025455, -0.7071067811865477, -0.5555702330196022, -0.38268343236509034,
    -0.19509032201612866, 0, 0.1950903220161283, 0.38268343236509, 0.5555702330196018, 0.7071067811865474,
    0.8314696123025452, 0.9238795325112865, 0.9807852804032303,
]
COS = [float(c) for c in COS]


def _cheb_node(a: float, b: float, k: int) -> float:
    if k == 0:
        return b
    if k == N:
        return a
    return 0.5 * (a + b) + 0.5 * (b - a) * COS[k]


def _cheb_coefficients(values: list[float]) -> list[float]:
    out = [0.0] * (N + 1)
    for j in range(N + 1):
        total = 0.5 * (values[0] + (values[N] if j % 2 == 0 else -values[N]))
        for k in range(1, N):
            total += values[k] * COS[(j * k) % (2 * N)]
        out[j] = ((1 if j == 0 or j == N else 2) / N) * total
    return out


def _cheb_tail(c: list[float]) -> float:
    largest = 0.0
    for v in c:
        largest = max(largest, abs(v))
    tail = abs(c[N]) + abs(c[N - 1])
    return tail / largest if largest > 0 else 0.0


def _lateral_rate(shape: _Shape, alat: float, w: float) -> float:
    S = shape.speed_squared(w)
    if shape.is_stall(w):
        return 0.0
    return math.sqrt(abs(shape.cross(w)) / (alat * math.sqrt(S)))


#: A span's panels at most; a tail within NOISE_FACTOR times the samples' rounding bound is noise.
MAX_PANELS = 4096
NOISE_FACTOR = 4


def _js_max(a: float, b: float) -> float:
    """Math.max(a, b): NaN when either is NaN."""
    if a != a or b != b:
        return math.nan
    return a if a >= b else b


def _rate_noise(shape: _Shape, abs_: tuple[list[float], list[float], list[float], list[float]], w: float) -> float:
    """lateralPanels.ts's rateNoise: a bound on the relative rounding error of the lateral rate at w."""
    ax1 = _horner(abs_[0], 4, w)
    ay1 = _horner(abs_[1], 4, w)
    ax2 = _horner(abs_[2], 3, w)
    ay2 = _horner(abs_[3], 3, w)
    S = shape.speed_squared(w)
    C = abs(shape.cross(w))
    dS = 8 * EPSILON * 2 * (ax1 * ax1 + ay1 * ay1)
    dC = 8 * EPSILON * 2 * (ax1 * ay2 + ay1 * ax2)
    s_noise = dS / S  # S > 0: w is not a stall
    c_noise = dC / C if C > 0 else INF
    return _js_max(0.5 * c_noise + 0.25 * s_noise, 0.5 * s_noise)
