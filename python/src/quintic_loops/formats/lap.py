"""One lap as the robot formats write it (src/formats/lap.ts): rows of the loop's own timing (the
trajectory table, optionally run in a lap duration D) or of its retimed lap (the retimed table),
placed in the robot's frame (an origin subtracted, then a unit scale: world units to metres), with
what the formats need besides: the longitudinal acceleration and the yaw rate dψ/dt = κ·v.
Element-wise numpy arithmetic in the TypeScript's order, so every column is its bits."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Optional

import numpy as np

from .._jsnum import show
from ..contour import Contour
from ..retimed_table import sample_retimed
from ..sampling import sample_trajectory

__all__ = ["LapRows", "check_contour", "check_placement", "lap_rows"]


def check_contour(contour: Any) -> None:
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))


def check_placement(scale: Any = None, origin: Any = None) -> tuple[float, float, float]:
    """(scale, origin x, origin y), checked: p_robot = (p − origin)·scale.

    ``scale``: robot units per world unit, > 0 (default 1); ``origin``: a dict {"x", "y"} of finite
    numbers subtracted before scaling (default (0, 0))."""
    s = 1.0 if scale is None else scale
    if not _is_number(s) or not (float(s) > 0) or not math.isfinite(float(s)):
        error = ValueError if _is_number(s) else TypeError
        raise error(f"scale must be a finite number above 0 (units of the robot per world unit), got {show(scale)}")
    if origin is None:
        return float(s), 0.0, 0.0
    ok = isinstance(origin, Mapping)
    x = origin.get("x") if ok else None
    y = origin.get("y") if ok else None
    if not (ok and _is_number(x) and _is_number(y) and math.isfinite(float(x)) and math.isfinite(float(y))):
        raise TypeError(f"origin must be a dict {{ x, y }} with finite numbers, got {show(origin)}")
    return float(s), float(x), float(y)


@dataclass(frozen=True)
class LapRows:
    """The lap's rows in the robot's frame (numpy columns, row k of each one sample).

    ``lap_time``: D, or the retimed lap time; ``length``: the lap's arc length, scaled;
    ``curvature``: signed, per scaled unit, NaN at a stall; ``a_long``: a·T̂ (0 where the speed is
    0 in the own timing); ``yaw_rate``: dψ/dt = κ·v (0 at a stall); ``yaw_acceleration``: d²ψ/dt²
    from the jerk (own timing), None for a retimed lap (its table holds no dκ/ds)."""

    count: int
    lap_time: float
    length: float
    t: np.ndarray
    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    ax: np.ndarray
    ay: np.ndarray
    speed: np.ndarray
    curvature: np.ndarray
    a_long: np.ndarray
    yaw_rate: np.ndarray
    yaw_acceleration: Optional[np.ndarray]


def lap_rows(
    contour: Contour,
    count: Any,
    *,
    by: Optional[str] = None,
    limits: Optional[Mapping[str, Any]] = None,
    duration: Any = None,
    scale: Any = None,
    origin: Any = None,
) -> LapRows:
    """The lap's rows in the robot's frame: ``count`` rows evenly in time (``by="time"``, default)
    or arc length, of the retimed lap under ``limits`` or else of the loop's own timing run in
    ``duration`` seconds (default n·T; not with limits). Raises TypeError / ValueError naming the
    value and what is allowed (the core's checks too)."""
    check_contour(contour)
    sc, ox, oy = check_placement(scale, origin)
    by = "time" if by is None else by
    retimed = limits is not None
    if retimed and duration is not None:
        raise TypeError(
            f"duration ({show(duration)}) applies to the loop's own timing; a retimed lap takes the time "
            "its limits give: drop one of them"
        )
    if retimed:
        table = sample_retimed(contour, limits, count, by)
        lap_time = float(table.lap_time)
    else:
        table = sample_trajectory(contour, count, by, duration)
        lap_time = float(table.duration)
    col = lambda name: np.asarray(table[name], dtype=np.float64)  # noqa: E731
    v = col("speed")
    kappa = col("curvature")
    vx, vy, ax, ay = col("vx"), col("vy"), col("ax"), col("ay")
    with np.errstate(divide="ignore", invalid="ignore"):
        if retimed:
            a_long = col("a_long") * sc
            yaw_acc = None
        else:
            jx, jy = col("jx"), col("jy")
            v2 = vx * vx + vy * vy
            a_long = np.where(v > 0, ((vx * ax + vy * ay) / v) * sc, 0.0)
            cross = vx * ay - vy * ax
            dot = vx * ax + vy * ay
            yaw_acc = np.where(v2 > 0, (vx * jy - vy * jx) / v2 - (2 * cross * dot) / (v2 * v2), 0.0)
        rows = LapRows(
            count=int(table.count),
            lap_time=lap_time,
            length=contour.length * sc,
            t=col("t").copy(),
            s=col("s") * sc,
            x=(col("x") - ox) * sc,
            y=(col("y") - oy) * sc,
            vx=vx * sc,
            vy=vy * sc,
            ax=ax * sc,
            ay=ay * sc,
            speed=v * sc,
            curvature=kappa / sc,
            a_long=a_long,
            yaw_rate=np.where(kappa == kappa, kappa * v, 0.0),
            yaw_acceleration=yaw_acc,
        )
    return rows
