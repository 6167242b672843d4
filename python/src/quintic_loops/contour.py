"""The closed contour: n quintic segments through n via points, with arc length both ways.

Every sampler takes a number or a numpy array (any shape) and is vectorised: an array in gives
arrays out, computed element by element with the TypeScript core's operations in its order, so a
point is the JavaScript core's point to the bit.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Union

import numpy as np

from ._batch import LengthSampler
from ._arclength import ArcTable, Speed, SegmentTerms, arc_scales, build_table, ADAPTIVE_LIMIT, MAX_DEPTH
from ._jsnum import js_string, show
from ._poly import derivative, roots_in_interval
from ._quintic import VIA_FIELDS, build_coefficients, segment_coefficients
from .params import LIMITS

__all__ = ["Contour", "build_contour"]

ArrayLike = Union[float, int, np.ndarray, list, tuple]
EPSILON = 2.0**-52


def _js_min(a: float, b: float) -> float:
    if a != a or b != b:
        return math.nan
    if a == b == 0:
        return a if math.copysign(1, a) < 0 else b
    return a if a < b else b


def _js_max(a: float, b: float) -> float:
    if a != a or b != b:
        return math.nan
    if a == b == 0:
        return a if math.copysign(1, a) > 0 else b
    return a if a > b else b


def _quintic(c: np.ndarray, w: np.ndarray) -> np.ndarray:
    """c0 + w(c1 + w(c2 + w(c3 + w(c4 + w c5)))) with c (K, 6) or (6,) and w (K,)."""
    return c[..., 0] + w * (c[..., 1] + w * (c[..., 2] + w * (c[..., 3] + w * (c[..., 4] + w * c[..., 5]))))


def _slope(c: np.ndarray, w: np.ndarray) -> np.ndarray:
    return c[..., 1] + w * (2 * c[..., 2] + w * (3 * c[..., 3] + w * (4 * c[..., 4] + (w * 5) * c[..., 5])))


def _second(c: np.ndarray, w: np.ndarray) -> np.ndarray:
    return 2 * c[..., 2] + w * (6 * c[..., 3] + w * (12 * c[..., 4] + (w * 20) * c[..., 5]))


def _third(c: np.ndarray, w: np.ndarray) -> np.ndarray:
    return 6 * c[..., 3] + w * (24 * c[..., 4] + (w * 60) * c[..., 5])


def wrap_modulo(value: np.ndarray, period: float) -> np.ndarray:
    """wrap.ts's wrapModulo, elementwise: value modulo period into [0, period); 0 if not finite."""
    if not (period > 0):
        return np.zeros_like(value)
    with np.errstate(all="ignore"):
        r = value - np.floor(value / period) * period
        r = np.where(r < 0, r + period, r)
        ok = (r >= 0) & (r < period) & np.isfinite(value)
    return np.where(ok, r, 0.0)


def _segment_boxes(coef: np.ndarray) -> np.ndarray:
    """bounds.ts's segmentBoxes: (n, 4) minX, minY, maxX, maxY. Each coordinate's extremes lie at
    w = 0 or where its slope is 0 (the values are never −0 or NaN, so the order of the min and
    max does not matter)."""
    n = coef.shape[0]
    polys = np.concatenate([coef[:, 0:6], coef[:, 6:12]], axis=0)  # x of every segment, then y
    roots = roots_in_interval(derivative(polys), 0.0, 1.0)
    width = 1 + max((r.shape[0] for r in roots), default=0)
    ws = np.full((2 * n, width), np.nan)
    ws[:, 0] = 0.0
    for k, r in enumerate(roots):
        if r.shape[0]:
            ws[k, 1 : 1 + r.shape[0]] = r
    c = polys
    vals = c[:, 0:1] + ws * (c[:, 1:2] + ws * (c[:, 2:3] + ws * (c[:, 3:4] + ws * (c[:, 4:5] + ws * c[:, 5:6]))))
    lo = np.nanmin(vals, axis=1)
    hi = np.nanmax(vals, axis=1)
    boxes = np.empty((n, 4))
    boxes[:, 0] = lo[:n]
    boxes[:, 1] = lo[n:]
    boxes[:, 2] = hi[:n]
    boxes[:, 3] = hi[n:]
    return boxes


def _union(boxes: np.ndarray) -> dict[str, float]:
    return {
        "min_x": float(boxes[:, 0].min()),
        "min_y": float(boxes[:, 1].min()),
        "max_x": float(boxes[:, 2].max()),
        "max_y": float(boxes[:, 3].max()),
    }


def _check_real(name: str, value: Any) -> tuple[np.ndarray, bool]:
    """The argument as a float64 array and whether it was a scalar; TypeError / ValueError if not finite."""
    scalar = np.ndim(value) == 0
    if scalar:
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise TypeError(f"{name} must be a finite number, got {show(value)}")
        v = float(value)
        if not math.isfinite(v):
            raise ValueError(f"{name} must be a finite number, got {js_string(v)}")
        return np.array([v]), True
    arr = np.asarray(value)
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be finite numbers, got an array of {arr.dtype}")
    arr = arr.astype(np.float64, copy=False)
    # min and max are NaN if any element is, ±∞ if any is: two reductions, no boolean array.
    if arr.size and not (math.isfinite(arr.min()) and math.isfinite(arr.max())):
        bad = arr.reshape(-1)[~np.isfinite(arr.reshape(-1))][0]
        raise ValueError(f"{name} must be finite numbers, got {js_string(float(bad))}")
    return arr, False


class Contour:
    """A closed contour (immutable): n quintic segments through n via points, each taking T.

    One lap is global time t ∈ [0, n·T) and arc length s ∈ [0, L); any real t or s is taken
    modulo the lap. Build one with :func:`quintic_loops.generate` or :func:`build_contour`.
    """

    __slots__ = ("_via", "_coef", "_T", "_table", "_bounds", "_cache", "_terms", "_inverse_cols", "_coef_cols", "_sampler", "__weakref__")

    def __init__(self, via: np.ndarray, step_size: float) -> None:
        via = np.ascontiguousarray(via, dtype=np.float64)
        via.setflags(write=False)
        self._via = via
        self._T = float(step_size)
        coef = build_coefficients(via, self._T)
        coef.setflags(write=False)
        self._coef = coef
        self._bounds = _union(_segment_boxes(coef))
        self._table: ArcTable = build_table(coef)
        for a in (self._table.starts, self._table.piece_length, self._table.inverse, self._table.grid):
            a.setflags(write=False)
        self._cache: dict[int, tuple[list[float], list[float]]] = {}
        self._terms: Optional[SegmentTerms] = None

    # -- what it is --------------------------------------------------------------------------
    @property
    def via_points(self) -> list[dict[str, float]]:
        """The via points, in order, as dicts {x, y, vx, vy, ax, ay} (fresh copies)."""
        return [dict(zip(VIA_FIELDS, row)) for row in self._via.tolist()]

    @property
    def via_array(self) -> np.ndarray:
        """The via points as a read-only (n, 6) array: x, y, vx, vy, ax, ay."""
        return self._via

    @property
    def via_point_count(self) -> int:
        return int(self._via.shape[0])

    @property
    def step_size(self) -> float:
        return self._T

    @property
    def period(self) -> float:
        """n·T: one lap of global time."""
        return self.via_point_count * self._T

    @property
    def length(self) -> float:
        """L, the length of one lap."""
        return self._table.length

    @property
    def bounds(self) -> dict[str, float]:
        """The exact bounding box of the curve: min_x, min_y, max_x, max_y."""
        return dict(self._bounds)

    @property
    def coefficients(self) -> np.ndarray:
        """The normalised polynomials, (n, 12): X0…X5, Y0…Y5 in w = u/T (read-only)."""
        return self._coef

    def segment_coefficients(self, i: int) -> dict[str, list[float]]:
        """c0…c5 of segment i in local time u ∈ [0, T] (SPEC.md), each within one rounding of exact."""
        n = self.via_point_count
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not (0 <= int(i) < n):
            raise ValueError(f"segment index must be a whole number from 0 to {n - 1}, got {show(i)}")
        i = int(i)
        c = self._cache.get(i)
        if c is None:
            c = segment_coefficients(self._via, self._T, i)
            self._cache[i] = c
        return {"x": list(c[0]), "y": list(c[1])}

    # -- by time -----------------------------------------------------------------------------
    def _locate_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = self.via_point_count
        T = self._T
        r = wrap_modulo(t, n * T)
        i = np.floor(r / T)
        i = np.where(i >= n, n - 1, i)
        w = (r - i * T) / T
        w = np.where(w < 0, 0.0, np.where(w > 1, 1.0, w))
        return i.astype(np.int64), w

    def _by_time(self, name: str, t: ArrayLike, fn: Any, k: float) -> Any:
        arr, scalar = _check_real(name, t)
        flat = arr.reshape(-1)
        seg, w = self._locate_time(flat)
        c = self._coef[seg]
        x = fn(c[:, 0:6], w) * k if k != 1 else fn(c[:, 0:6], w)
        y = fn(c[:, 6:12], w) * k if k != 1 else fn(c[:, 6:12], w)
        if scalar:
            return (float(x[0]), float(y[0]))
        return np.stack([x, y], axis=-1).reshape(arr.shape + (2,))

    def point_at(self, t: ArrayLike) -> Any:
        """(x, y) at global time t; an array of t gives an array (..., 2)."""
        return self._by_time("t", t, _quintic, 1)

    def velocity_at(self, t: ArrayLike) -> Any:
        """dP/dt at t."""
        return self._by_time("t", t, _slope, 1 / self._T)

    def acceleration_at(self, t: ArrayLike) -> Any:
        """d²P/dt² at t."""
        return self._by_time("t", t, _second, 1 / (self._T * self._T))

    def jerk_at(self, t: ArrayLike) -> Any:
        """d³P/dt³ at t (at a via point, the next segment's)."""
        T = self._T
        return self._by_time("t", t, _third, 1 / ((T * T) * T))

    def curvature_at(self, t: ArrayLike) -> Any:
        """Signed curvature at t (positive turning left); None (scalar) or NaN (array) at a stall."""
        arr, scalar = _check_real("t", t)
        seg, w = self._locate_time(arr.reshape(-1))
        k = self._curvature(seg, w)
        if scalar:
            v = float(k[0])
            return None if v != v else v
        return k.reshape(arr.shape)

    def _curvature(self, seg: np.ndarray, w: np.ndarray) -> np.ndarray:
        c = self._coef[seg]
        dx = _slope(c[:, 0:6], w)
        dy = _slope(c[:, 6:12], w)
        ddx = _second(c[:, 0:6], w)
        ddy = _second(c[:, 6:12], w)
        with np.errstate(all="ignore"):
            s2 = dx * dx + dy * dy
            cube = s2 * np.sqrt(s2)
            return np.where(cube > 1e-290, (dx * ddy - dy * ddx) / cube, np.nan)

    def length_at(self, t: ArrayLike) -> Any:
        """Arc length from t = 0 to t, in [0, L]."""
        arr, scalar = _check_real("t", t)
        seg, w = self._locate_time(arr.reshape(-1))
        out = self._length_at(seg, w)
        return float(out[0]) if scalar else out.reshape(arr.shape)

    def _integrand_terms(self) -> SegmentTerms:
        if self._terms is None:
            self._terms = SegmentTerms(self._coef, arc_scales(self._coef))
        return self._terms

    def _length_at(self, seg: np.ndarray, w: np.ndarray) -> np.ndarray:
        """table.ts's lengthAt for each (segment, w)."""
        tb = self._table
        first = tb.first_piece
        q0 = tb.inverse[:, 0]
        # The last piece of the segment whose start w is at most w (binary search, as the TypeScript).
        lo = first[seg].copy()
        hi = first[seg + 1] - 1
        while True:
            act = lo < hi
            if not act.any():
                break
            mid = (lo + hi + 1) >> 1
            le = q0[np.where(act, mid, lo)] <= w
            lo = np.where(act & le, mid, lo)
            hi = np.where(act & ~le, mid - 1, hi)
        start = tb.starts[lo]
        a = q0[lo]
        out = start.copy()
        need = np.nonzero((w > a) & (tb.piece_length[lo] != 0))[0]
        if need.size:
            terms = self._integrand_terms()
            scales = arc_scales(self._coef)
            out[need] = start[need] + _integrate_adaptively(terms, seg[need], a[need], w[need]) / scales[seg[need]]
        return out

    # -- by length ---------------------------------------------------------------------------
    def _locate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """table.ts's locate: (segment, w) at arc length s (any real, taken modulo L)."""
        tb = self._table
        L = tb.length
        if L == 0:
            return np.zeros(s.shape, dtype=np.int64), np.zeros(s.shape)
        inside = (s > 0) & (s < L)
        r = np.where(inside, s, wrap_modulo(s, L)) if not inside.all() else s
        k = self._find(r)
        w = self._inverse_at(k, r)
        return tb.segment[k], w

    def _find(self, r: np.ndarray) -> np.ndarray:
        tb = self._table
        cells = tb.grid.shape[0]
        c = np.floor(r * (cells / tb.length))
        np.minimum(c, cells - 1, out=c)
        np.maximum(c, 0, out=c)
        k = tb.grid[c.astype(np.int64)]
        starts = tb.starts
        while True:
            step = starts[k + 1] <= r
            if not step.any():
                return k
            k = k + step

    def _inverse_at(self, k: np.ndarray, r: np.ndarray) -> np.ndarray:
        tb = self._table
        q = self._inverse_columns()
        x = r - tb.starts[k]
        x *= tb.inv_length[k]
        w = q[7][k]
        for j in range(6, -1, -1):
            w *= x
            w += q[j][k]
        np.minimum(w, 1.0, out=w)
        np.maximum(w, 0.0, out=w)
        return w

    def _inverse_columns(self) -> list[np.ndarray]:
        cols = getattr(self, "_inverse_cols", None)
        if cols is None:
            cols = [np.ascontiguousarray(self._table.inverse[:, j]) for j in range(8)]
            object.__setattr__(self, "_inverse_cols", cols)
        return cols

    def _coef_columns(self) -> list[np.ndarray]:
        cols = getattr(self, "_coef_cols", None)
        if cols is None:
            cols = [np.ascontiguousarray(self._coef[:, j]) for j in range(12)]
            object.__setattr__(self, "_coef_cols", cols)
        return cols

    def _time_of(self, seg: np.ndarray, w: np.ndarray) -> np.ndarray:
        T = self._T
        period = self.via_point_count * T
        t = seg * T + w * T
        return np.where(t < period, t, period * (1 - EPSILON))

    def t_at_length(self, s: ArrayLike) -> Any:
        """The t in [0, n·T) at which the contour has come s along (s taken modulo L)."""
        arr, scalar = _check_real("s", s)
        seg, w = self._locate(arr.reshape(-1))
        t = self._time_of(seg, w)
        return float(t[0]) if scalar else t.reshape(arr.shape)

    def point_at_length(self, s: ArrayLike) -> Any:
        """(x, y) at arc length s from the start; an array of s gives an array (..., 2)."""
        arr, scalar = _check_real("s", s)
        xy = self._points_at_lengths(arr.reshape(-1))
        if scalar:
            return (float(xy[0, 0]), float(xy[0, 1]))
        return xy.reshape(arr.shape + (2,))

    def _points_at_lengths(self, s: np.ndarray) -> np.ndarray:
        if self._table.length > 0:
            sampler = getattr(self, "_sampler", None)
            if sampler is None:
                sampler = LengthSampler(self._table, self._coef)
                object.__setattr__(self, "_sampler", sampler)
            return sampler.points(s, wrap_modulo)
        seg, w = self._locate(s)
        cols = self._coef_columns()
        out = np.empty((s.shape[0], 2))
        for axis in (0, 1):
            o = 6 * axis
            # c0 + w(c1 + w(c2 + w(c3 + w(c4 + w c5)))), from the inside out
            v = cols[o + 5][seg]
            for j in range(4, -1, -1):
                v *= w
                v += cols[o + j][seg]
            out[:, axis] = v
        return out

    def points_and_times_at_lengths(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(x, y) pairs and t at each arc length (writePointAtLength, vectorised)."""
        seg, w = self._locate(np.asarray(s, dtype=np.float64))
        c = self._coef[seg]
        xy = np.empty((seg.shape[0], 2))
        xy[:, 0] = _quintic(c[:, 0:6], w)
        xy[:, 1] = _quintic(c[:, 6:12], w)
        return xy, self._time_of(seg, w)

    def __repr__(self) -> str:
        return f"Contour(n={self.via_point_count}, T={js_string(self._T)}, L={js_string(self.length)})"


def _integrate_adaptively(terms: SegmentTerms, seg: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """speed.ts's integrateAdaptively for each row: the first rule vectorised, deeper ones per row."""
    f = Speed(terms, seg)
    with np.errstate(all="ignore"):
        value, error = f.integrate(a, b)
        m = 0.5 * (a + b)
        done = (error <= ADAPTIVE_LIMIT * value) | (error <= f.noise(a, b)) | ~((m > a) & (m < b))
    out = value.copy()
    for i in np.nonzero(~done)[0].tolist():
        out[i] = _adaptive_row(terms, int(seg[i]), float(a[i]), float(m[i]), 1) + _adaptive_row(
            terms, int(seg[i]), float(m[i]), float(b[i]), 1
        )
    return out


def _adaptive_row(terms: SegmentTerms, seg: int, a: float, b: float, depth: int) -> float:
    f = Speed(terms, np.array([seg]))
    value, error = f.integrate(np.array([a]), np.array([b]))
    v = float(value[0])
    e = float(error[0])
    noise = float(f.noise(np.array([a]), np.array([b]))[0])
    m = 0.5 * (a + b)
    if e <= ADAPTIVE_LIMIT * v or e <= noise or depth >= MAX_DEPTH or not (m > a and m < b):
        return v
    return _adaptive_row(terms, seg, a, m, depth + 1) + _adaptive_row(terms, seg, m, b, depth + 1)


def build_contour(via_points: Any, step_size: float) -> Contour:
    """The closed contour through via points (a list of dicts {x, y, vx, vy, ax, ay} or an
    (n, 6) array), each segment taking ``step_size`` (0.001 to 10 000)."""
    via = _check_via_points(via_points, "via_points", LIMITS.max_via_points, LIMITS.max_via_magnitude)
    T = _check_step_size(step_size)
    return Contour(via, T)


def _check_step_size(value: Any, name: str = "step_size") -> float:
    rng = f"a number from {js_string(LIMITS.min_step_size)} to {js_string(LIMITS.max_step_size)}"
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be {rng}, got {show(value)}")
    v = float(value)
    if not (LIMITS.min_step_size <= v <= LIMITS.max_step_size):
        raise ValueError(f"{name} must be {rng}, got {js_string(v)}")
    return v


def _check_via_points(value: Any, name: str, max_count: int, limit: float, limit_note: str = "") -> np.ndarray:
    """handViaPoints.ts's checkHandViaPoints: an (n, 6) float array, or TypeError / ValueError."""
    lim = js_string(limit)
    if isinstance(value, np.ndarray):
        if value.ndim != 2 or value.shape[1] != 6 or value.dtype.kind not in "iuf":
            raise TypeError(f"{name} must be an (n, 6) array of numbers x, y, vx, vy, ax, ay, got shape {value.shape}")
        rows = value.astype(np.float64)
        count = rows.shape[0]
        if count < 1 or count > max_count:
            raise ValueError(f"{name} must hold 1 to {max_count} via points{limit_note}, got {count}")
        bad = ~((rows >= -limit) & (rows <= limit))
        if bad.any():
            i, k = (int(v) for v in np.argwhere(bad)[0])
            raise ValueError(
                f"{name}[{i}].{VIA_FIELDS[k]} must be a number from -{lim} to {lim}, got {js_string(rows[i, k])}"
            )
        return rows + 0.0
    if not isinstance(value, (list, tuple)):
        raise TypeError(
            f"{name} must be a list of 1 to {max_count} via points {{ x, y, vx, vy, ax, ay }}, got {show(value)}"
        )
    if len(value) < 1 or len(value) > max_count:
        raise ValueError(f"{name} must hold 1 to {max_count} via points{limit_note}, got {len(value)}")
    out = np.empty((len(value), 6))
    for i, p in enumerate(value):
        if not isinstance(p, dict):
            raise TypeError(f"{name}[{i}] must be a dict {{ x, y, vx, vy, ax, ay }}, got {show(p)}")
        for k, key in enumerate(VIA_FIELDS):
            v = p.get(key)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise TypeError(f"{name}[{i}].{key} must be a number from -{lim} to {lim}, got {show(v)}")
            fv = float(v)
            if not (-limit <= fv <= limit):
                raise ValueError(f"{name}[{i}].{key} must be a number from -{lim} to {lim}, got {js_string(fv)}")
            out[i, k] = fv + 0.0  # −0 read as 0, as packHandViaPoints does
    return out
