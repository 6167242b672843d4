"""The friction ellipse's passes as an ODE in a segment's normalised time w: src/core/retime's
ellipseOde.ts, line for line, so that every node is the TypeScript's doubles.

With u = v², a_long = ½·du/ds and a_lat = u·κ, the ellipse (a_long/a)² + (u·κ/alat)² ≤ 1 bounds
du/ds by 2a·√(1 − (u|κ|/alat)²), so a pass at full grip follows du/dw = ±2a·|P'|·√(1 − (u|κ|/alat)²),
and its time dT/dw = |P'|/√u. Integrated by the Dormand–Prince 5(4) pair with step control (1e-11
of u and of each step's time), each accepted step a node (w, u, du/dw, T, dT/dw), read back between
nodes by cubic Hermite interpolation. _retime_ellipse.py walks the passes round the loop; the
profile's reader reads the nodes with node_at and node_value.
"""

from __future__ import annotations

import math
from typing import Sequence

from ._poly import horner_list as _horner
from ._retime_shape import _js_max, _Shape

__all__ = ["NODE_STRIDE", "EllipseField", "StepResult", "step", "step_error", "hermite", "node_at", "node_value"]

#: Numbers a node: w, u, du/dw, T, dT/dw.
NODE_STRIDE = 5

RTOL = 1e-11


class EllipseField:
    """One pass's field: a > 0 the acceleration (forward) or braking (backward) limit; direction
    +1 forward (u grows with w), −1 backward (u grows as w falls). eval() sets du (signed by the
    direction) and dt (dT/dw), as the TypeScript's object does, so the stepper allocates nothing."""

    __slots__ = ("shape", "a", "alat", "direction", "du", "dt")

    def __init__(self, shape: _Shape, a: float, alat: float, direction: int) -> None:
        self.shape = shape
        self.a = a
        self.alat = alat
        self.direction = direction
        self.du = 0.0
        self.dt = 0.0

    def eval(self, w: float, u: float) -> None:
        shape = self.shape
        S = shape.speed_squared(w)
        if shape.is_stall(w):
            # At a stall |P'| ~ |P''|·δ and u ~ a·|P''|·δ²: dT/dw tends to √(|P''|/a).
            self.du = 0.0
            self.dt = self._stall_rate(w)
            return
        speed = math.sqrt(S)
        k = abs(shape.cross(w)) / (S * speed)
        x = (u * k) / self.alat
        r = 1 - x * x
        self.du = self.direction * 2 * self.a * speed * (math.sqrt(r) if r > 0 else 0.0)
        self.dt = speed / math.sqrt(u) if u > 0 else self._stall_rate(w)

    def _stall_rate(self, w: float) -> float:
        ddx = _horner(self.shape.x2, 3, w)
        ddy = _horner(self.shape.y2, 3, w)
        return math.sqrt(math.sqrt(ddx * ddx + ddy * ddy) / self.a)


# Dormand–Prince 5(4): nodes, the stages' weights, the fifth-order weights and the error's.
C = [0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0]
A: list[list[float]] = [
    [],
    [1 / 5],
    [3 / 40, 9 / 40],
    [44 / 45, -(56 / 15), 32 / 9],
    [19372 / 6561, -(25360 / 2187), 64448 / 6561, -(212 / 729)],
    [9017 / 3168, -(355 / 33), 46732 / 5247, 49 / 176, -(5103 / 18656)],
    [35 / 384, 0.0, 500 / 1113, 125 / 192, -(2187 / 6784), 11 / 84],
]
B = [35 / 384, 0.0, 500 / 1113, 125 / 192, -(2187 / 6784), 11 / 84, 0.0]
E = [71 / 57600, 0.0, -(71 / 16695), 71 / 1920, -(17253 / 339200), 22 / 525, -(1 / 40)]

_ku = [0.0] * 7
_kt = [0.0] * 7


class StepResult:
    """One step's result, filled by step(): the new u, the time taken, the errors."""

    __slots__ = ("u", "dt", "err_u", "err_t")

    def __init__(self) -> None:
        self.u = 0.0
        self.dt = 0.0
        self.err_u = 0.0
        self.err_t = 0.0


def step(field: EllipseField, w: float, u: float, h: float, out: StepResult) -> None:
    """One Dormand–Prince step of signed size h from (w, u), into out."""
    ku = _ku
    kt = _kt
    for i in range(7):
        ui = u
        Ai = A[i]
        for j in range(i):
            ui += h * Ai[j] * ku[j]
        field.eval(w + C[i] * h, ui)
        ku[i] = field.du
        kt[i] = field.dt
    du = 0.0
    dT = 0.0
    eu = 0.0
    et = 0.0
    for i in range(7):
        du += B[i] * ku[i]
        dT += B[i] * kt[i]
        eu += E[i] * ku[i]
        et += E[i] * kt[i]
    out.u = u + h * du
    out.dt = h * dT
    out.err_u = abs(h * eu)
    out.err_t = abs(h * et)


def step_error(r: StepResult, u: float) -> float:
    """How far a step's error is from what is allowed (≤ 1: accept)."""
    eu = r.err_u / (RTOL * _js_max(abs(u), abs(r.u)) + 1e-300)
    et = r.err_t / (RTOL * abs(r.dt) + 1e-300)
    return _js_max(eu, et)


def hermite(w0: float, w1: float, f0: float, d0: float, f1: float, d1: float, w: float) -> float:
    """Cubic Hermite on [w0, w1] through (f0, d0) and (f1, d1), at w."""
    h = w1 - w0
    if not (h != 0):
        return f0
    x = (w - w0) / h
    x2 = x * x
    x3 = x2 * x
    return (2 * x3 - 3 * x2 + 1) * f0 + (x3 - 2 * x2 + x) * h * d0 + (-2 * x3 + 3 * x2) * f1 + (x3 - x2) * h * d1


def node_at(nodes: Sequence[float], o: int, count: int, w: float) -> int:
    """The node interval of w among count nodes at offset o (ascending w): the left node's offset."""
    lo = 0
    hi = count - 2
    if hi < 0:
        return o
    while lo < hi:
        mid = (lo + hi + 1) >> 1
        if nodes[o + mid * NODE_STRIDE] <= w:
            lo = mid
        else:
            hi = mid - 1
    return o + lo * NODE_STRIDE


def node_value(nodes: Sequence[float], p: int, w: float, which: int) -> float:
    """u (which = 1) or T (which = 3) at w between the node at offset p and the next."""
    q = p + NODE_STRIDE
    return hermite(nodes[p], nodes[q], nodes[p + which], nodes[p + which + 1], nodes[q + which], nodes[q + which + 1], w)
