"""TUMFTM's race trajectory (src/formats/tumRaceline.ts; global_racetrajectory_optimization's
export_traj_race.py and its Readme): ``s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2``, "; "
between columns, comment lines starting "# ", rows evenly spaced in s and closed as theirs is (the
first row again at the end, its s set to the lap's length L). Their heading convention
(trajectory_planning_helpers' calc_head_curv_an, normalize_psi): psi = atan2(dy, dx) − π/2, zero
pointing north (+y), in [−π, π). kappa is signed (positive turning left), vx the speed, and ax as
their calc_ax_profile gives it: constant from a row to the next, (vx_{i+1}² − vx_i²) / (2·Δs), the
closing row's the first's. Numbers are the shortest round-trip decimals (theirs are %.7f: readers
take both); psi within rounding of the TypeScript's, every other number its bits."""

from __future__ import annotations

from typing import Any, Mapping

from .._jsnum import js_stringify
from ..contour import Contour
from .angles import tum_heading
from .lap import lap_rows
from .numbers import shortest

__all__ = ["TUM_HEADER", "to_tum_raceline"]

#: TUMFTM's header line (after "# ").
TUM_HEADER = "s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2"


def to_tum_raceline(
    contour: Contour, limits: Mapping[str, Any], count: Any, *, scale: Any = None, origin: Any = None
) -> str:
    """The retimed lap (``limits`` as retime takes them, vmax required) as TUMFTM's race trajectory
    CSV: ``count`` rows evenly spaced in arc length and the first again at s = L, placed by
    ``scale`` and ``origin``. Raises TypeError / ValueError naming the value and what is allowed."""
    rows = lap_rows(contour, count, by="length", limits=limits, scale=scale, origin=origin)
    m = rows.count
    s, x, y = rows.s.tolist(), rows.x.tolist(), rows.y.tolist()
    vx, vy, speed, curvature = rows.vx.tolist(), rows.vy.tolist(), rows.speed.tolist(), rows.curvature.tolist()
    lines = [
        f"# quintic-loops retimed lap: {js_stringify(dict(limits))}, lap time {shortest(rows.lap_time)} s",
        f"# {m} rows evenly spaced in s, then the first again at s = L (closed)",
        f"# {TUM_HEADER}",
    ]
    ax = [0.0] * m
    for k in range(m):
        j = (k + 1) % m
        ds = (rows.length if j == 0 else s[j]) - s[k]
        ax[k] = (speed[j] * speed[j] - speed[k] * speed[k]) / (2 * ds) if ds > 0 else 0.0
    for k in range(m + 1):
        r = k % m
        psi = tum_heading(vx[r], vy[r])
        kappa = curvature[r] if curvature[r] == curvature[r] else 0.0
        sk = rows.length if k == m else s[r]
        lines.append("; ".join(shortest(v) for v in (sk, x[r], y[r], psi, kappa, speed[r], ax[r])))
    return "\n".join(lines) + "\n"
