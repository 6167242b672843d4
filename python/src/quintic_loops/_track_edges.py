"""A track's two edges (src/core/track/edges.ts): the centre line offset by ±w/2 along its left
normal, sampled evenly in arc length from a chosen start, with the core's operations in order."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

from ._jsnum import js_string
from .contour import Contour, _quintic, _slope

__all__ = ["TrackEdges", "track_edges"]


@dataclass(frozen=True)
class TrackEdges:
    """The sampled edges; ``left`` is on the left of the direction of travel."""

    count: int
    #: arc length of each sample from the start (0 … L, not including L)
    s: np.ndarray
    #: (count, 2) each
    centre: np.ndarray
    left: np.ndarray
    right: np.ndarray
    #: signed curvature of the centre line at each sample (NaN where the speed is 0)
    curvature: np.ndarray


def _number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer, np.floating))


def _text(value: Any) -> str:
    return js_string(float(value)) if _number(value) else str(value)


def track_edges(contour: Contour, width: Any, count: Optional[Any] = None, start_s: float = 0) -> TrackEdges:
    """The centre line and its edges at ``count`` points evenly in arc length from ``start_s``
    (default count: one per w/4 of length, 256 … 20 000)."""
    if not isinstance(contour, Contour):
        raise TypeError("contour must be a contour from build_contour or generate")
    L = contour.length
    if not _number(width) or not (float(width) > 0) or not math.isfinite(float(width)):
        sentence = f"track width must be a number above 0, got {_text(width)}"
        raise (ValueError(sentence) if _number(width) else TypeError(sentence))
    width = float(width)
    N = min(20_000, max(256, math.ceil((4 * L) / width))) if count is None else count
    if not _number(N) or not math.isfinite(float(N)) or float(N) != math.floor(float(N)) or N < 3:
        sentence = f"edge samples must be an integer of at least 3, got {_text(N)}"
        raise (ValueError(sentence) if _number(N) else TypeError(sentence))
    N = int(N)
    half = 0.5 * width
    k = np.arange(N, dtype=np.float64)
    s = (k * L) / N
    at = float(start_s) + s
    at = np.where(at >= L, at - L, at)
    seg, w = contour._locate(at)
    t = contour._time_of(seg, w)
    seg, w = contour._locate_time(t)
    c = contour.coefficients[seg]
    x = _quintic(c[:, 0:6], w)
    y = _quintic(c[:, 6:12], w)
    inv = 1 / contour.step_size
    vx = _slope(c[:, 0:6], w) * inv
    vy = _slope(c[:, 6:12], w) * inv
    with np.errstate(all="ignore"):
        length = np.sqrt(vx * vx + vy * vy)
        moving = length > 0
        nx = np.where(moving, -vy / length, 0.0)
        ny = np.where(moving, vx / length, 0.0)
        curvature = np.where(moving, contour._curvature(seg, w), np.nan)
    centre = np.stack([x, y], axis=-1)
    left = np.stack([x + half * nx, y + half * ny], axis=-1)
    right = np.stack([x - half * nx, y - half * ny], axis=-1)
    for a in (s, centre, left, right, curvature):
        a.setflags(write=False)
    return TrackEdges(count=N, s=s, centre=centre, left=left, right=right, curvature=curvature)
