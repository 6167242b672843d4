"""The seed document's coefficient formulas (src/core/spline/quintic.ts), in the same order.

- ``quintic_coefficients``: c0…c5 in local time u ∈ [0, T], each within one rounding of exact;
- ``unit_quintics``: the same Hermite interpolants on w ∈ [0, 1] in plain doubles, for evaluation,
  for every segment at once (numpy's elementwise + − × ÷ are IEEE's, as JavaScript's).
"""

from __future__ import annotations

import math

import numpy as np

from ._exact import divide_double_double, scale_terms, sum_expansion, to_double_double, two_product, two_sum
from ._jsnum import js_string, show
from .params import LIMITS

__all__ = ["quintic_coefficients", "build_coefficients", "SEGMENT_STRIDE", "VIA_STRIDE", "VIA_FIELDS"]

SEGMENT_STRIDE = 12
VIA_STRIDE = 6
VIA_FIELDS = ("x", "y", "vx", "vy", "ax", "ay")


def _numerator_terms(
    alpha: float, beta1: float, beta0: float, gamma0: float, gamma1: float,
    p0: float, v0: float, a0: float, p1: float, v1: float, a1: float, T: float, T2: tuple[float, float],
) -> list[float]:
    hi, lo = two_sum(p1, -p0)
    dp = [lo, hi]
    vel = sum_expansion(scale_terms([v1], beta1) + scale_terms([v0], beta0))
    acc = sum_expansion(scale_terms([a0], gamma0) + scale_terms([a1], gamma1))
    return scale_terms(dp, alpha) + scale_terms(vel, T) + scale_terms(acc, T2[0]) + scale_terms(acc, T2[1])


def _power_double_double(T: float, k: int) -> tuple[float, float]:
    hi = 1.0
    lo = 0.0
    for _ in range(k):
        h, l1 = two_product(hi, T)
        l2 = l1 + lo * T
        hi, lo = two_sum(h, l2)
    return hi, lo


def _ratio(terms: list[float], T: float, k: int) -> float:
    nh, nl = to_double_double(sum_expansion(terms))
    if nh == 0:
        return 0.0
    dh, dl = _power_double_double(T, k)
    return divide_double_double(nh, nl, 2 * dh, 2 * dl)


def _check_finite(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise TypeError(f"{name} must be a finite number, got {show(value)}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be a finite number, got {js_string(v)}")
    return v


def quintic_coefficients(p0: float, v0: float, a0: float, p1: float, v1: float, a1: float, T: float) -> list[float]:
    """[c0, …, c5] of the quintic from (p0, v0, a0) at u = 0 to (p1, v1, a1) at u = T."""
    args = {"p0": p0, "v0": v0, "a0": a0, "p1": p1, "v1": v1, "a1": a1}
    vals = {}
    for name, value in args.items():
        v = _check_finite(name, value)
        if abs(v) > LIMITS.max_via_magnitude:
            m = js_string(LIMITS.max_via_magnitude)
            raise ValueError(f"{name} must be a number from -{m} to {m}, got {js_string(v)}")
        vals[name] = v
    T = _check_finite("T", T)
    if T < LIMITS.min_step_size or T > LIMITS.max_step_size:
        raise ValueError(
            f"T must be a number from {js_string(LIMITS.min_step_size)} to {js_string(LIMITS.max_step_size)}, "
            f"got {js_string(T)}"
        )
    return _coefficients(vals["p0"], vals["v0"], vals["a0"], vals["p1"], vals["v1"], vals["a1"], T, two_product(T, T))


def _coefficients(
    p0: float, v0: float, a0: float, p1: float, v1: float, a1: float, T: float, T2: tuple[float, float]
) -> list[float]:
    c3 = _ratio(_numerator_terms(20, -8, -12, -3, 1, p0, v0, a0, p1, v1, a1, T, T2), T, 3)
    c4 = _ratio(_numerator_terms(-30, 14, 16, 3, -2, p0, v0, a0, p1, v1, a1, T, T2), T, 4)
    c5 = _ratio(_numerator_terms(12, -6, -6, -1, 1, p0, v0, a0, p1, v1, a1, T, T2), T, 5)
    return [p0, v0, a0 / 2, c3, c4, c5]


def segment_coefficients(via: np.ndarray, T: float, i: int) -> tuple[list[float], list[float]]:
    """Segment i's c0…c5 for x and y from the packed via points (n × 6)."""
    n = via.shape[0]
    p = via[i].tolist()
    q = via[(i + 1) % n].tolist()
    T2 = two_product(T, T)
    x = _coefficients(p[0], p[2], p[4], q[0], q[2], q[4], T, T2)
    y = _coefficients(p[1], p[3], p[5], q[1], q[3], q[5], T, T2)
    return x, y


def _unit_quintic(f0, g0, h0, f1, g1, h1):  # type: ignore[no-untyped-def]
    d = f1 - f0
    c3 = ((10 * d - 6 * g0) - 4 * g1) - (3 * h0 - h1) / 2
    c4 = ((-15 * d + 8 * g0) + 7 * g1) + (3 * h0 - 2 * h1) / 2
    c5 = ((6 * d - 3 * g0) - 3 * g1) - (h0 - h1) / 2
    return f0, g0, h0 / 2, c3, c4, c5


def build_coefficients(via: np.ndarray, T: float) -> np.ndarray:
    """The normalised polynomials of the closed contour: n × 12 (X0…X5, Y0…Y5 in w = u/T)."""
    n = via.shape[0]
    T2 = T * T
    nxt = np.roll(via, -1, axis=0) if n > 1 else via
    coef = np.empty((n, SEGMENT_STRIDE), dtype=np.float64)
    for axis in (0, 1):
        f0 = via[:, axis]
        g0 = via[:, axis + 2] * T
        h0 = via[:, axis + 4] * T2
        f1 = nxt[:, axis]
        g1 = nxt[:, axis + 2] * T
        h1 = nxt[:, axis + 4] * T2
        parts = _unit_quintic(f0, g0, h0, f1, g1, h1)
        for k in range(6):
            coef[:, axis * 6 + k] = parts[k]
    return coef
