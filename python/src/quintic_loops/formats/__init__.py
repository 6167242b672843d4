"""formats: the files robots load, above the core (src/formats in the TypeScript).

The Crazyflie's piecewise polynomial CSV (``crazyflie``, the format crazyswarm's uav_trajectory.py
reads and the firmware's upload_trajectory takes; the retimed lap as fitted 7th-order pieces with
their measured error, ``crazyflie_retimed``), ROS 2 nav_msgs/Path and
trajectory_msgs/MultiDOFJointTrajectory as YAML (``ros``), and TUMFTM's race trajectory
``s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2`` (``tum_raceline``), of a loop's own timing
or its retimed lap (``lap``); headings, quaternions and the numbers as each reader wants them
(``angles``, ``numbers``). One module per TypeScript module, the same checks and sentences.

Headings need atan2, sin and cos, which are not bit-identical across languages (JavaScript's are
not required to be correctly rounded): the angles (headings, yaw, the quaternions' components, the
fitted yaw polynomials) agree with the TypeScript's within 1e-12 rad; every other number and line
is the TypeScript's, byte for byte. May import: the package's core modules (contour, sampling,
retime, retimed_table, _jsnum), never the CLI or the data sets.
"""

from __future__ import annotations

from .crazyflie import CRAZYFLIE_HEADER, CRAZYFLIE_PIECES, CrazyflieExport, to_crazyflie_csv
from .crazyflie_retimed import RetimedCrazyflieExport, to_retimed_crazyflie_csv
from .lap import LapRows, lap_rows
from .ros import to_ros_multidof_yaml, to_ros_path_yaml
from .tum_raceline import TUM_HEADER, to_tum_raceline

__all__ = [
    "CRAZYFLIE_HEADER",
    "CRAZYFLIE_PIECES",
    "TUM_HEADER",
    "CrazyflieExport",
    "LapRows",
    "RetimedCrazyflieExport",
    "lap_rows",
    "to_crazyflie_csv",
    "to_retimed_crazyflie_csv",
    "to_ros_multidof_yaml",
    "to_ros_path_yaml",
    "to_tum_raceline",
]
