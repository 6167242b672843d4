"""generate(params, seed, via_points=None): SPEC.md's via points, contour and random points."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping, Optional

import numpy as np

from ._arc4 import SeedRandom
from ._jsnum import show
from ._quintic import VIA_FIELDS
from .contour import Contour, _check_via_points
from .params import LIMITS, check_seed, resolve_params

__all__ = ["FORMAT_VERSION", "Generated", "generate", "draw_via_points", "random_points", "evenly_spaced_points"]

#: The generator format this release writes and reads (SPEC.md's ``fv``).
FORMAT_VERSION = 1


def via_point_stream(seed: str) -> SeedRandom:
    return SeedRandom(seed)


def random_point_stream(seed: str) -> SeedRandom:
    return SeedRandom(f"{seed}/points")


def _draw_array(p: Mapping[str, float], seed: str) -> np.ndarray:
    rng = via_point_stream(seed)
    n = int(p["via_point_count"])
    ranges = [
        (p["min_x"], p["max_x"]),
        (p["min_y"], p["max_y"]),
        (-p["vel_thresh"], p["vel_thresh"]),
        (-p["vel_thresh"], p["vel_thresh"]),
        (-p["acc_thresh"], p["acc_thresh"]),
        (-p["acc_thresh"], p["acc_thresh"]),
    ]
    spans = [(int(lo), float(int(hi) - int(lo) + 1)) for lo, hi in ranges]
    out = np.empty((n, 6))
    floor = math.floor
    for i in range(n):
        row = out[i]
        for k in range(6):
            lo, span = spans[k]
            # lo + Math.floor(rng() * (hi - lo + 1)), as SPEC.md draws it
            row[k] = lo + floor(rng() * span)
    return out + 0.0


def draw_via_points(params: Optional[Mapping[str, Any]], seed: str) -> list[dict[str, float]]:
    """SPEC.md's via points from the seed: per point x, y, vx, vy, ax, ay, from one stream."""
    p = resolve_params(params)
    return [dict(zip(VIA_FIELDS, row)) for row in _draw_array(p, check_seed(seed)).tolist()]


@dataclass(frozen=True)
class Generated:
    """Everything one seed and one set of parameters mean."""

    params: Mapping[str, float]
    seed: str
    contour: Contour
    random_points: np.ndarray = field(repr=False)
    """(r, 4): x, y, t, s of each random point, in the order drawn."""
    edited: bool = False
    format_version: int = FORMAT_VERSION

    @property
    def via_points(self) -> list[dict[str, float]]:
        return self.contour.via_points

    def random_point_dicts(self) -> list[dict[str, float]]:
        return [dict(zip(("x", "y", "t", "s"), row)) for row in self.random_points.tolist()]


def _check_count(name: str, count: Any, maximum: int) -> int:
    if isinstance(count, bool) or not isinstance(count, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a whole number from 0 to {maximum}, got {show(count)}")
    v = float(count)
    if not (v == math.floor(v) and 0 <= v <= maximum) if math.isfinite(v) else True:
        raise ValueError(f"{name} must be a whole number from 0 to {maximum}, got {show(count)}")
    return int(v)


def random_points(contour: Contour, count: int, seed: str) -> np.ndarray:
    """SPEC.md's random points: u_k from the "/points" stream at s_k = u_k·L; (count, 4) x, y, t, s."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    count = _check_count("count", count, LIMITS.max_rand_points)
    rng = random_point_stream(check_seed(seed))
    L = contour.length
    lengths = np.array([rng() * L for _ in range(count)], dtype=np.float64)
    return _points_at(contour, lengths)


def _points_at(contour: Contour, lengths: np.ndarray) -> np.ndarray:
    out = np.empty((lengths.shape[0], 4))
    if lengths.shape[0]:
        xy, t = contour.points_and_times_at_lengths(lengths)
        out[:, 0:2] = xy
        out[:, 2] = t
        out[:, 3] = lengths
    return out


def evenly_spaced_points(contour: Contour, m: int) -> np.ndarray:
    """m points at s_k = k·L/m, k = 0 … m−1; (m, 4) x, y, t, s."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    m = _check_count("m", m, 10 * LIMITS.max_rand_points)
    L = contour.length
    lengths = (np.arange(m, dtype=np.float64) * L) / m if m else np.empty(0)
    return _points_at(contour, lengths)


def generate(params: Optional[Mapping[str, Any]] = None, seed: str = "", via_points: Any = None) -> Generated:
    """Everything SPEC.md derives from parameters and a seed: the via points, the contour and the
    random points, the JavaScript core's to the bit.

    ``params``: a dict of any of the nine parameters (``via_point_count``, ``rand_point_count``,
    ``step_size``, ``min_x``, ``max_x``, ``min_y``, ``max_y``, ``vel_thresh``, ``acc_thresh``) or
    None for the defaults. ``via_points``: None (the seed's draw) or 1 to 10 000 via points set by
    hand (dicts {x, y, vx, vy, ax, ay}, or an (n, 6) array), each value within ±1e6; then
    ``via_point_count`` is their count and the seed still draws the random points.
    """
    p = resolve_params(params)
    if via_points is None:
        seed = check_seed(seed)
        via = _draw_array(p, seed)
        edited = False
    else:
        seed = check_seed(seed)
        via = _check_via_points(via_points, "via_points", LIMITS.max_via_points, LIMITS.max_via_value)
        p = {**p, "via_point_count": int(via.shape[0])}
        edited = True
    contour = Contour(via, p["step_size"])
    points = random_points(contour, int(p["rand_point_count"]), seed)
    points.setflags(write=False)
    return Generated(params=dict(p), seed=seed, contour=contour, random_points=points, edited=edited)
