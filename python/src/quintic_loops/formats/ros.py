"""ROS 2 messages as YAML (src/formats/ros.ts), for ``ros2 topic pub <topic> <type> "$(cat f.yaml)"``,
RViz and launch files: a nav_msgs/msg/Path (a PoseStamped a row: the point, its heading as a yaw
quaternion, its time as the stamp) and a trajectory_msgs/msg/MultiDOFJointTrajectory (one joint:
a Transform, a Twist of velocity and a Twist of acceleration a point, time_from_start). Of the
loop's own timing or its retimed lap (lap.py). Floats are written so that YAML 1.1 (PyYAML, which
ros2 topic uses) and YAML 1.2 readers both read them as floats, back to the same double. The
heading at a stall (speed 0) is the previous row's. The quaternions' z and w come from sin and cos
(angles.py): within rounding of the TypeScript's; every other number is its bits."""

from __future__ import annotations

from typing import Any, Mapping, Optional

import numpy as np

from .._jsnum import js_string, json_quote, show
from ..contour import Contour
from .angles import heading, unwrap_near, yaw_quaternion
from .lap import LapRows, lap_rows
from .numbers import ros_time, yaml_float as f

__all__ = ["row_headings", "to_ros_path_yaml", "to_ros_multidof_yaml"]


def row_headings(rows: LapRows) -> np.ndarray:
    """The headings of the rows, unwrapped along the lap (a stall keeps the previous one)."""
    out = np.zeros(rows.count)
    last = 0.0
    vx, vy = rows.vx.tolist(), rows.vy.tolist()
    for k in range(rows.count):
        if vx[k] != 0 or vy[k] != 0:
            last = unwrap_near(heading(vx[k], vy[k]), last)
        out[k] = last
    return out


def _stamp(t: float, indent: str) -> str:
    sec, nanosec = ros_time(t)
    return f"{indent}sec: {js_string(sec)}\n{indent}nanosec: {js_string(nanosec)}"


def _check_ros(frame_id: Any, height: Any, joint_name: Any) -> tuple[str, float, str]:
    frame = "map" if frame_id is None else frame_id
    if not isinstance(frame, str) or frame == "":
        raise TypeError(f"frame_id must be a non-empty string, got {show(frame_id)}")
    h = 0.0 if height is None else height
    if isinstance(h, bool) or not isinstance(h, (int, float, np.integer, np.floating)) or not np.isfinite(h):
        raise TypeError(f"height must be a finite number, got {show(height)}")
    joint = "base_link" if joint_name is None else joint_name
    if not isinstance(joint, str) or joint == "":
        raise TypeError(f"joint_name must be a non-empty string, got {show(joint_name)}")
    return json_quote(frame), float(h), json_quote(joint)


def to_ros_path_yaml(
    contour: Contour,
    count: Any,
    *,
    by: Optional[str] = None,
    limits: Optional[Mapping[str, Any]] = None,
    duration: Any = None,
    scale: Any = None,
    origin: Any = None,
    frame_id: Optional[str] = None,
    height: Any = None,
    joint_name: Optional[str] = None,
) -> str:
    """The lap as a nav_msgs/msg/Path in YAML: the header, then one PoseStamped a row (stamp = the
    row's time, position, the yaw quaternion of the heading). ``count``, ``by``, ``limits``
    (retimed) or ``duration`` (own timing), ``scale``, ``origin`` as lap_rows takes them;
    ``frame_id`` (default "map"), ``height`` (z, default 0). Raises TypeError / ValueError naming
    the value and what is allowed."""
    rows = lap_rows(contour, count, by=by, limits=limits, duration=duration, scale=scale, origin=origin)
    frame, z, _ = _check_ros(frame_id, height, joint_name)
    psi = row_headings(rows).tolist()
    t, x, y = rows.t.tolist(), rows.x.tolist(), rows.y.tolist()
    fz = f(z)
    out = ["header:", "  stamp:", _stamp(0, "    "), f"  frame_id: {frame}", "poses:"]
    for k in range(rows.count):
        ox, oy, oz, ow = yaw_quaternion(psi[k])
        out += [
            "  - header:",
            "      stamp:",
            _stamp(t[k], "        "),
            f"      frame_id: {frame}",
            "    pose:",
            f"      position: {{x: {f(x[k])}, y: {f(y[k])}, z: {fz}}}",
            f"      orientation: {{x: {f(ox)}, y: {f(oy)}, z: {f(oz)}, w: {f(ow)}}}",
        ]
    return "\n".join(out) + "\n"


def to_ros_multidof_yaml(
    contour: Contour,
    count: Any,
    *,
    by: Optional[str] = None,
    limits: Optional[Mapping[str, Any]] = None,
    duration: Any = None,
    scale: Any = None,
    origin: Any = None,
    frame_id: Optional[str] = None,
    height: Any = None,
    joint_name: Optional[str] = None,
) -> str:
    """The lap as a trajectory_msgs/msg/MultiDOFJointTrajectory in YAML: one joint (``joint_name``,
    default "base_link"); a point a row with its transform (position, yaw quaternion), velocity
    (linear; angular z = dψ/dt = κ·v), acceleration (linear; angular z = d²ψ/dt² in the own timing,
    0 for a retimed lap, whose table holds no dκ/ds) and time_from_start. Options as
    to_ros_path_yaml."""
    rows = lap_rows(contour, count, by=by, limits=limits, duration=duration, scale=scale, origin=origin)
    frame, z, joint = _check_ros(frame_id, height, joint_name)
    psi = row_headings(rows).tolist()
    t, x, y = rows.t.tolist(), rows.x.tolist(), rows.y.tolist()
    vx, vy, ax, ay = rows.vx.tolist(), rows.vy.tolist(), rows.ax.tolist(), rows.ay.tolist()
    rate = rows.yaw_rate.tolist()
    acc = [0.0] * rows.count if rows.yaw_acceleration is None else rows.yaw_acceleration.tolist()
    fz = f(z)
    zero = f(0)
    out = ["header:", "  stamp:", _stamp(0, "    "), f"  frame_id: {frame}", f"joint_names: [{joint}]", "points:"]
    for k in range(rows.count):
        ox, oy, oz, ow = yaw_quaternion(psi[k])
        out += [
            "  - transforms:",
            f"      - translation: {{x: {f(x[k])}, y: {f(y[k])}, z: {fz}}}",
            f"        rotation: {{x: {f(ox)}, y: {f(oy)}, z: {f(oz)}, w: {f(ow)}}}",
            "    velocities:",
            f"      - linear: {{x: {f(vx[k])}, y: {f(vy[k])}, z: {zero}}}",
            f"        angular: {{x: {zero}, y: {zero}, z: {f(rate[k])}}}",
            "    accelerations:",
            f"      - linear: {{x: {f(ax[k])}, y: {f(ay[k])}, z: {zero}}}",
            f"        angular: {{x: {zero}, y: {zero}, z: {f(acc[k])}}}",
            "    time_from_start:",
            _stamp(t[k], "      "),
        ]
    return "\n".join(out) + "\n"
