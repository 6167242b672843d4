"""The track rule's via points (src/core/track/drawTrack.ts) and the sampled bend refusal
(bendCheck.ts), with the TypeScript core's operations in its order, so the bits are the same."""

from __future__ import annotations

import math
from typing import Callable, Mapping, Optional

import numpy as np

from .contour import _js_max, _js_min, _second, _slope
from ._quintic import build_coefficients

__all__ = ["TRACK_MARGIN", "draw_track_via_points", "periodic_spline_slopes", "sampled_bend_fails"]

#: the format's relative margin: anything closer to failing counts as failing.
TRACK_MARGIN = 1e-6
SLOT_JITTER = 0.6
MIN_RADIUS = 0.2
FEATURES = 10
SWEEPS = 40
SAMPLES = 16
SLACK = 1e-9


def _square_point(p: float) -> tuple[float, float]:
    side = math.floor(p)
    f = 2 * (p - side) - 1
    if side == 0:
        return 1.0, f
    if side == 1:
        return -f, 1.0
    if side == 2:
        return -1.0, -f
    return f, -1.0


def periodic_spline_slopes(p: list[float], T: float) -> list[float]:
    """drawTrack.ts's periodicSplineSlopes: SWEEPS Gauss–Seidel sweeps in index order."""
    n = len(p)
    rhs = [0.0] * n
    m = [0.0] * n
    for i in range(n):
        rhs[i] = (3 * (p[(i + 1) % n] - p[(i + n - 1) % n])) / T
        m[i] = rhs[i] / 6
    for _ in range(SWEEPS):
        for i in range(n):
            m[i] = (rhs[i] - m[(i + n - 1) % n] - m[(i + 1) % n]) / 4
    return m


def draw_track_via_points(p: Mapping[str, float], margin: float, random: Callable[[], float]) -> np.ndarray:
    """One attempt's via points as an (n, 6) array x, y, vx, vy, ax, ay (drawTrackViaPoints)."""
    n = int(p["via_point_count"])
    T = float(p["step_size"])
    cx = 0.5 * (p["min_x"] + p["max_x"])
    cy = 0.5 * (p["min_y"] + p["max_y"])
    rx = 0.5 * (p["max_x"] - p["min_x"]) - margin
    ry = 0.5 * (p["max_y"] - p["min_y"]) - margin
    offset = random()
    u = [0.0] * n
    v = [0.0] * n
    radius = [0.0] * n
    for i in range(n):
        slot = i + 0.5 + SLOT_JITTER * (random() - 0.5)
        q = (4 * (slot + offset)) / n
        if q >= 4:
            q -= 4
        u[i], v[i] = _square_point(q)
        radius[i] = 1 - (1 - MIN_RADIUS) * random()
    x = [0.0] * n
    y = [0.0] * n
    x0, x1, y0, y1 = math.inf, -math.inf, math.inf, -math.inf
    h = n // FEATURES
    for i in range(n):
        r = 0.0
        for j in range(-h - 1, h + 2):
            weight = 1 if (j == -h - 1 or j == h + 1) else 4
            r += weight * radius[(i + j + n) % n]
        r /= 8 * h + 6
        x[i] = r * u[i]
        y[i] = r * v[i]
        x0 = _js_min(x0, x[i])
        x1 = _js_max(x1, x[i])
        y0 = _js_min(y0, y[i])
        y1 = _js_max(y1, y[i])
    sx = (2 * rx) / (x1 - x0)
    sy = (2 * ry) / (y1 - y0)
    for i in range(n):
        x[i] = cx - rx + sx * (x[i] - x0)
        y[i] = cy - ry + sy * (y[i] - y0)
    mx = periodic_spline_slopes(x, T)
    my = periodic_spline_slopes(y, T)
    out = np.empty((n, 6))
    for i in range(n):
        b = (i + 1) % n
        out[i, 0] = x[i]
        out[i, 1] = y[i]
        out[i, 2] = mx[i]
        out[i, 3] = my[i]
        out[i, 4] = (6 * (x[b] - x[i])) / (T * T) - (4 * mx[i] + 2 * mx[b]) / T
        out[i, 5] = (6 * (y[b] - y[i])) / (T * T) - (4 * my[i] + 2 * my[b]) / T
    return out


def sampled_bend_fails(via: np.ndarray, T: float, width: float, kmax: Optional[float]) -> Optional[str]:
    """bendCheck.ts: "curvature" or "kmax" when a sample of |κ| proves that condition fails."""
    coef = build_coefficients(via, T)
    n = coef.shape[0]
    w = (np.arange(SAMPLES, dtype=np.float64) + 0.5) / SAMPLES
    c = np.repeat(coef, SAMPLES, axis=0)
    ww = np.tile(w, n)
    dx = _slope(c[:, 0:6], ww)
    dy = _slope(c[:, 6:12], ww)
    ddx = _second(c[:, 0:6], ww)
    ddy = _second(c[:, 6:12], ww)
    with np.errstate(all="ignore"):
        s2 = dx * dx + dy * dy
        cube = s2 * np.sqrt(s2)
        kappa = np.abs(np.where(cube > 1e-290, (dx * ddy - dy * ddx) / cube, np.nan))
    kappa = kappa[kappa > 0]  # NaN (a stall) is left to the exact test, as in the core
    k = float(kappa.max()) if kappa.size else 0.0
    if 1 - (k * width) / 2 < TRACK_MARGIN - SLACK:
        return "curvature"
    if kmax is not None and 1 - k / kmax < TRACK_MARGIN - SLACK:
        return "kmax"
    return None
