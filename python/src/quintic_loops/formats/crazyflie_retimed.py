"""The retimed lap as the Crazyflie's piecewise polynomial trajectory (src/formats/crazyflieRetimed.ts;
crazyflie.py's format: ``duration,x^0,…,x^7,y^0,…,y^7,z^0,…,z^7,yaw^0,…,yaw^7``, each polynomial in
the piece's own time τ ∈ [0, duration]). The retimed position is no polynomial in time (its
acceleration jumps where a phase ends), so it is fitted: the lap is cut where the phases change
(the profile's), and each piece is the degree-7 polynomial through the retimed position at the 8
Chebyshev–Lobatto points of its time span (exact and continuous at the pieces' ends), halved until
its error, measured against the retimed position at 64 points a piece, is within the tolerance.
The fit's errors in position and velocity are reported, measured, not bounded a priori. Yaw: 0,
or the tangent's heading fitted the same way (unwrapped along the lap).

Every number but the yaw columns and ``yaw_error`` is the TypeScript's double (the retimed
state is the core's: retime's readers, t_at_length, point_at, velocity_at; the fit is
crazyflie.py's, with V8's Vandermonde); the yaw columns agree within rounding of the angles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Optional

import numpy as np

from .._jsnum import show
from ..contour import Contour
from ..retime import retime
from .angles import heading, unwrap_near
from .crazyflie import NODES, check_height, check_max_pieces, check_yaw, crazyflie_files, horner, interpolate, js_max
from .lap import check_contour, check_placement
from .numbers import shortest

__all__ = ["RetimedCrazyflieExport", "to_retimed_crazyflie_csv"]

_CHECKS = 64
_MAX_PIECES = 100_000
_MAX_DEPTH = 40
#: The shortest piece, as a fraction of the lap time.
_MIN_PIECE = 1e-3


def _distance(dx: float, dy: float) -> float:
    return math.sqrt(dx * dx + dy * dy)


@dataclass(frozen=True)
class RetimedCrazyflieExport:
    """The retimed Crazyflie files and what the fit achieved: ``lap_time`` (the pieces' durations
    add up to it), ``fit_error`` (the largest position error, robot units, measured at 64 points a
    piece), ``velocity_error`` (robot units per second, at the same points), ``yaw_error``
    (radians; 0 for "zero"), ``note`` when the lap needs more pieces than a file holds."""

    csv: str
    files: list
    piece_count: int
    lap_time: float
    fit_error: float
    velocity_error: float
    yaw_error: float
    note: Optional[str]


def to_retimed_crazyflie_csv(
    contour: Contour,
    limits: Mapping[str, Any],
    *,
    scale: Any = None,
    origin: Any = None,
    height: Any = None,
    yaw: Optional[str] = None,
    max_pieces: Any = None,
    tolerance: Any = None,
) -> RetimedCrazyflieExport:
    """The retimed lap (retime under ``limits``) as fitted 7th-order Crazyflie pieces, placed by
    ``scale`` and ``origin``; z = ``height`` (default 1); ``yaw`` "zero" (default) or "tangent";
    files of at most ``max_pieces`` (default 31); ``tolerance``: the largest position error a
    piece may have, robot units (default 1e-6 of the loop's size). Raises TypeError / ValueError
    naming the value and what is allowed."""
    check_contour(contour)
    sc, ox, oy = check_placement(scale, origin)
    z = check_height(height, 1.0)
    yaw_kind = check_yaw(yaw)
    pieces = check_max_pieces(max_pieces)
    profile = retime(contour, limits)
    b = contour.bounds
    size = max(b["max_x"] - b["min_x"], b["max_y"] - b["min_y"], contour.length * 1e-3) * sc
    tol = 1e-6 * size if tolerance is None else tolerance
    number = isinstance(tol, (int, float)) and not isinstance(tol, bool)
    if not number or not (tol > 0) or not math.isfinite(tol):
        error = ValueError if number else TypeError
        raise error(f"tolerance must be a finite number above 0 (robot units), got {show(tolerance)}")
    tol = float(tol)
    T = profile.lap_time

    def states_at(taus: list[float]) -> list[tuple[float, float, float, float, float, float]]:
        """The retimed state at each time τ: position, velocity (robot frame), tangent direction.
        One array call a piece (the contour's and the profile's readers give each element the
        double a scalar call gives)."""
        s = profile.length_at_time(np.array(taus, dtype=np.float64))
        t = contour.t_at_length(s)
        p = contour.point_at(t)
        d = contour.velocity_at(t)
        v = (profile.speed_at(s) * sc).tolist()
        out = []
        for k, (px, py, dx, dy) in enumerate(zip(p[:, 0].tolist(), p[:, 1].tolist(), d[:, 0].tolist(), d[:, 1].tolist())):
            norm = math.sqrt(dx * dx + dy * dy)
            out.append((
                (px - ox) * sc,
                (py - oy) * sc,
                (v[k] * dx) / norm if norm > 0 else 0.0,
                (v[k] * dy) / norm if norm > 0 else 0.0,
                dx,
                dy,
            ))
        return out

    # The pieces' time spans: cut where the phases change, then halved until each fits (a piece
    # shorter than _MIN_PIECE of the lap is not cut out: crazyflieRetimed.ts says why).
    shortest_piece = _MIN_PIECE * T
    breaks: list[float] = []
    for t in sorted([0.0, *(profile.time_at(p.from_) for p in profile.phases)]):
        if t >= 0 and t < T - shortest_piece and (not breaks or t - breaks[-1] >= shortest_piece):
            breaks.append(t)
    breaks.append(T)
    rows: list[str] = []
    err = {"fit": 0.0, "velocity": 0.0, "yaw": 0.0, "psi": 0.0}

    def fit_piece(t0: float, t1: float, depth: int) -> None:
        d = t1 - t0
        states = states_at([t0 + u * d for u in NODES])
        dk = [1.0]
        for k in range(1, 8):
            dk.append(dk[k - 1] * d)

        def in_tau(a: list[float]) -> list[float]:
            return [v / dk[k] for k, v in enumerate(a)]

        px = in_tau(interpolate([q[0] for q in states]))
        py = in_tau(interpolate([q[1] for q in states]))
        dpx = [(k + 1) * v for k, v in enumerate(px[1:])]
        dpy = [(k + 1) * v for k, v in enumerate(py[1:])]
        pos = 0.0
        vel = 0.0
        taus = [(j / _CHECKS) * d for j in range(_CHECKS + 1)]
        checks = states_at([t0 + tau for tau in taus])
        for tau, q in zip(taus, checks):
            pos = js_max(pos, _distance(horner(px, tau) - q[0], horner(py, tau) - q[1]))
            vel = js_max(vel, _distance(horner(dpx, tau) - q[2], horner(dpy, tau) - q[3]))
        if pos > tol and depth < _MAX_DEPTH and len(rows) < _MAX_PIECES and d > 2 * shortest_piece:
            mid = t0 + 0.5 * d
            fit_piece(t0, mid, depth + 1)
            fit_piece(mid, t1, depth + 1)
            return
        err["fit"] = js_max(err["fit"], pos)
        err["velocity"] = js_max(err["velocity"], vel)
        pyaw = [0.0] * 8
        if yaw_kind == "tangent":
            start = err["psi"]
            values = []
            for q in states:
                err["psi"] = unwrap_near(heading(q[4], q[5]), err["psi"])
                values.append(err["psi"])
            pyaw = in_tau(interpolate(values))
            near = start
            for j, q in enumerate(checks):
                near = unwrap_near(heading(q[4], q[5]), near)
                err["yaw"] = js_max(err["yaw"], abs(horner(pyaw, (j / _CHECKS) * d) - near))
        rows.append(",".join(shortest(v) for v in [d, *px, *py, z, 0, 0, 0, 0, 0, 0, 0, *pyaw]))

    for k in range(len(breaks) - 1):
        fit_piece(breaks[k], breaks[k + 1], 0)
    csv, files = crazyflie_files(rows, pieces)
    n = len(rows)
    note = (
        f"this retimed lap takes {n} pieces to fit within {shortest(tol)} and a Crazyflie's trajectory memory "
        f"holds about {pieces} (crazyswarm#87): upload it as the {len(files)} files of at most {pieces} pieces, "
        "one after another, or give a larger tolerance"
        if n > pieces
        else None
    )
    return RetimedCrazyflieExport(
        csv=csv,
        files=files,
        piece_count=n,
        lap_time=T,
        fit_error=err["fit"],
        velocity_error=err["velocity"],
        yaw_error=err["yaw"],
        note=note,
    )
