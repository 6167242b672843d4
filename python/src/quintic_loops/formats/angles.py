"""Headings as angles (src/formats/angles.ts), the one place the formats use atan2, sin and cos:
correct to rounding, not promised bit-identical across languages (JavaScript's Math.atan2/sin/cos
are not required to be correctly rounded; Python's math module uses the platform's libm): the
formats' angles agree with the TypeScript's within 1e-12 rad, every other number bit for bit.
atan2, sin and cos are V8's own (fdlibm's, ported in _fdlibm.py), so the angles are Node's bits
where Node's V8 uses fdlibm (checked against Node in the tests); within an ulp of the correctly
rounded value in any case."""

from __future__ import annotations

import math

from ._fdlibm import atan2, cos, sin
from .numbers import js_round

__all__ = ["heading", "yaw_quaternion", "unwrap_near", "tum_heading"]

_TWO_PI = 2 * math.pi


def heading(dx: float, dy: float) -> float:
    """The heading atan2(dy, dx) of a direction, in (−π, π]: 0 along +x, turning left positive."""
    return atan2(dy, dx)


def yaw_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """The quaternion (x, y, z, w) of a rotation by yaw about +z: (0, 0, sin(yaw/2), cos(yaw/2))."""
    return (0.0, 0.0, sin(0.5 * yaw), cos(0.5 * yaw))


def unwrap_near(a: float, near: float) -> float:
    """The angle a − 2πk nearest to ``near`` (to unwrap a heading along a lap); k rounded as
    JavaScript's Math.round, the products in the TypeScript's order (turns·2, then ·π)."""
    turns = js_round((near - a) / _TWO_PI)
    return a + turns * 2 * math.pi


def tum_heading(dx: float, dy: float) -> float:
    """TUMFTM's heading convention (trajectory_planning_helpers' calc_head_curv_an and
    normalize_psi): psi = atan2(dy, dx) − π/2, zero pointing north (+y), in [−π, π)."""
    psi = atan2(dy, dx) - 0.5 * math.pi
    if psi >= math.pi:
        psi -= _TWO_PI
    elif psi < -math.pi:
        psi += _TWO_PI
    return psi
