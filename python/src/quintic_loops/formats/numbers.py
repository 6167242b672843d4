"""Numbers as each reader wants them (src/formats/numbers.ts): the shortest decimal that reads back
to the same double (JavaScript's ``String``), and for YAML a form that YAML 1.1 readers (PyYAML,
which ``ros2 topic pub`` uses) also take as a float: a "." in the mantissa and a signed exponent
("1.0e-7"). A ROS time as whole seconds and nanoseconds, rounded as JavaScript's ``Math.round``."""

from __future__ import annotations

import math

from .._jsnum import js_string

__all__ = ["shortest", "yaml_float", "ros_time", "js_round"]


def shortest(v: float) -> str:
    """The shortest round-trip decimal, as ``String(v)`` writes it; −0 is "-0" (String gives "0")."""
    v = float(v)
    if v == 0 and math.copysign(1.0, v) < 0:
        return "-0"
    return js_string(v)


def yaml_float(v: float) -> str:
    """A YAML float that YAML 1.1 and 1.2 readers both read back to the same double."""
    v = float(v)
    if v != v:
        return ".nan"
    if v == math.inf:
        return ".inf"
    if v == -math.inf:
        return "-.inf"
    s = shortest(v)
    e = s.find("e")
    mantissa = s if e == -1 else s[:e]
    m = mantissa if "." in mantissa else f"{mantissa}.0"
    if e == -1:
        return m
    exponent = s[e + 1 :]
    return f"{m}e{exponent if exponent.startswith(('-', '+')) else '+' + exponent}"


def js_round(x: float) -> float:
    """JavaScript's ``Math.round``: the nearest whole number, halves toward +∞, −0 kept (not
    Python's ``round``, which rounds halves to even). Exact: x − floor(x) is exact for a double."""
    x = float(x)
    if not math.isfinite(x):
        return x
    r = float(math.floor(x))
    if x - r >= 0.5:
        r += 1.0
    if r == 0 and (x < 0 or math.copysign(1.0, x) < 0):
        return -0.0
    return r


def ros_time(t: float) -> tuple[float, float]:
    """A ROS time (builtin_interfaces/Time or Duration) of t ≥ 0 seconds: (sec, nanosec), both
    whole numbers held as floats, as the TypeScript computes them."""
    t = float(t)
    sec = float(math.floor(t))
    nanosec = js_round((t - sec) * 1e9)
    if nanosec >= 1e9:
        sec += 1
        nanosec -= 1e9
    return sec, nanosec
