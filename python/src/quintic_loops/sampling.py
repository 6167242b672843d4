"""SPEC.md's trajectory table (src/core/sampling/trajectory*.ts): one lap sampled by time or by
length, twelve columns, with the TypeScript's arithmetic. By length and the columns other than s
are vectorised; s by time is integrated row to row, as the TypeScript does, in Python floats."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar
from typing import Any, Iterator, Optional

import numpy as np

from ._arclength import MAX_DEPTH, ADAPTIVE_LIMIT, NOISE, KRONROD_NODES, KRONROD_WEIGHTS, GAUSS_WEIGHTS
from ._columns import ColumnTable
from ._jsnum import js_string, js_stringify, show
from .contour import Contour
from .params import PARAM_SPECS

__all__ = ["TRAJECTORY_COLUMNS", "Trajectory", "sample_trajectory", "to_trajectory_csv", "trajectory_csv_chunks",
           "to_trajectory_json"]

TRAJECTORY_COLUMNS = ("t", "s", "x", "y", "vx", "vy", "ax", "ay", "jx", "jy", "speed", "curvature")
MAX_TRAJECTORY_ROWS = 10_000_000
DURATION_RATIO_LIMIT = 1e9
MAX_SUBSTEPS = 8
AGREEMENT = 1e-11
HALVING_AGREEMENT = 1e-10
EPSILON = 2.0**-52
BLOCK_ROWS = 65536


@dataclass(frozen=True)
class Trajectory(ColumnTable):
    """The table as columns (numpy arrays); row k of every column is one sample."""

    count: int
    by: str
    duration: float
    columns: dict[str, np.ndarray]

    COLUMN_NAMES: ClassVar[tuple[str, ...]] = TRAJECTORY_COLUMNS


def _check_options(contour: Contour, count: Any, by: Any, duration: Any) -> tuple[int, str, float]:
    rows = f"a whole number from 1 to {MAX_TRAJECTORY_ROWS}"
    if isinstance(count, bool) or not isinstance(count, (int, float, np.integer, np.floating)):
        raise TypeError(f"count must be {rows}, got {show(count)}")
    c = float(count)
    if not (math.isfinite(c) and c == math.floor(c) and 1 <= c <= MAX_TRAJECTORY_ROWS):
        raise ValueError(f"count must be {rows}, got {show(count)}")
    if by not in ("time", "length"):
        raise TypeError(f'by must be "time" or "length", got {show(by)}')
    period = contour.period
    if duration is not None:
        lo = period / DURATION_RATIO_LIMIT
        hi = period * DURATION_RATIO_LIMIT
        what = (
            f"a number of time units per lap from {js_string(lo)} to {js_string(hi)} "
            f"(n·T = {js_string(period)}, times 1e-9 to 1e9)"
        )
        if isinstance(duration, bool) or not isinstance(duration, (int, float, np.integer, np.floating)):
            raise TypeError(f"duration must be {what}, got {show(duration)}")
        d = float(duration)
        if not (lo <= d <= hi):
            raise ValueError(f"duration must be {what}, got {js_string(d)}")
        return int(c), by, d
    return int(c), by, period


class _Sampler:
    """trajectorySampler.ts's TrajectorySampler: rows filled in order, s's integral kept between blocks."""

    def __init__(self, contour: Contour, count: int, by: str, duration: float) -> None:
        self.contour = contour
        self.count = count
        self.by = by
        self.duration = duration
        period = contour.period
        q = period / duration
        self.time_scale = duration / period
        self.q1 = q
        self.q2 = q * q
        self.q3 = self.q2 * q
        self.row = 0
        # the running integral of s (by time)
        self.segment = -1
        self.piece = -1
        self.piece_start = 0.0
        self.piece_end = 0.0
        self.sum = 0.0
        self.carry = 0.0
        self.w0 = 0.0
        self.f0 = 0.0
        self.d0 = 0.0
        self.e0 = 0.0

    def fill(self, rows: int) -> dict[str, np.ndarray]:
        k = np.arange(self.row, self.row + rows, dtype=np.float64)
        out = self._by_time(k) if self.by == "time" else self._by_length(k)
        self.row += rows
        return out

    # -- the columns other than s, vectorised ------------------------------------------------
    def _columns(self, seg: np.ndarray, w: np.ndarray) -> dict[str, Any]:
        c = self.contour.coefficients[seg]
        T = self.contour.step_size
        k1 = 1 / T
        k2 = 1 / (T * T)
        k3 = 1 / ((T * T) * T)
        q1, q2, q3 = self.q1, self.q2, self.q3
        out: dict[str, Any] = {}
        d = {}
        for axis, name in ((0, "x"), (1, "y")):
            o = 6 * axis
            c0, c1, c2, c3, c4, c5 = (c[:, o + j] for j in range(6))
            c2d, c3d, c4d = 2 * c2, 3 * c3, 4 * c4
            c3e, c4e, c4j = 6 * c3, 12 * c4, 24 * c4
            d1 = c1 + w * (c2d + w * (c3d + w * (c4d + (w * 5) * c5)))
            d2 = c2d + w * (c3e + w * (c4e + (w * 20) * c5))
            d3 = c3e + w * (c4j + (w * 60) * c5)
            out[name] = c0 + w * (c1 + w * (c2 + w * (c3 + w * (c4 + w * c5))))
            out["v" + name] = (d1 * k1) * q1
            out["a" + name] = (d2 * k2) * q2
            out["j" + name] = (d3 * k3) * q3
            d[name] = (d1, d2, d3)
        vx, vy = out["vx"], out["vy"]
        out["speed"] = np.sqrt(vx * vx + vy * vy)
        dx, ddx, _ = d["x"]
        dy, ddy, _ = d["y"]
        with np.errstate(all="ignore"):
            s2 = dx * dx + dy * dy
            f = np.sqrt(s2)
            cube = s2 * f
            out["curvature"] = np.where((out["speed"] > 0) & (cube > 1e-290), (dx * ddy - dy * ddx) / cube, np.nan)
        out["_d"] = d
        out["_f"] = f
        return out

    def _by_length(self, k: np.ndarray) -> dict[str, np.ndarray]:
        contour = self.contour
        tb = contour._table
        T = contour.step_size
        period = contour.period
        L = tb.length
        m = self.count
        s = (k * L) / m
        if L > 0:
            cells = tb.grid.shape[0]
            cell = np.floor(s * (cells / L))
            cell = np.where(cell >= cells, cells - 1, cell).astype(np.int64)
            r = tb.grid[cell]
            while True:
                more = tb.starts[r + 1] <= s
                if not more.any():
                    break
                r = r + more
            x = (s - tb.starts[r]) * tb.inv_length[r]
            q = tb.inverse[r]
            w = q[:, 7]
            for j in range(6, -1, -1):
                w = w * x + q[:, j]
            w = np.where(w < 0, 0.0, np.where(w > 1, 1.0, w))
            seg = tb.segment[r]
        else:
            w = np.zeros(k.shape)
            seg = np.zeros(k.shape, dtype=np.int64)
        out = self._columns(seg, w)
        u = seg * T + w * T
        last_t = period * (1 - EPSILON)
        out["t"] = np.where(u < period, u, last_t) * self.time_scale
        out["s"] = s
        return out

    def _by_time(self, k: np.ndarray) -> dict[str, np.ndarray]:
        contour = self.contour
        T = contour.step_size
        n = contour.via_point_count
        step = (n * T) / self.count
        seg = np.floor((k * ((n * T) / self.count)) / T)
        seg = np.where(seg >= n, n - 1, seg).astype(np.int64)
        t = k * step
        w = (t - seg * T) / T
        w = np.where(w < 0, 0.0, np.where(w > 1, 1.0, w))
        out = self._columns(seg, w)
        out["t"] = t * self.time_scale
        out["s"] = self._lengths(seg, w, out["_f"], out["_d"])
        return out

    def _lengths(self, seg: np.ndarray, w: np.ndarray, f: np.ndarray, d: dict) -> np.ndarray:
        """s by time: each row's step from the last node, summed (Neumaier) from the piece's start."""
        (dx, ddx, dddx), (dy, ddy, dddy) = d["x"], d["y"]
        with np.errstate(all="ignore"):
            inverse = 1 / f
            dd = (dx * ddx + dy * ddy) * inverse
            ee = ((((ddx * ddx + ddy * ddy) + dx * dddx) + dy * dddy) - dd * dd) * inverse
        tb = self.contour._table
        coef = self.contour.coefficients
        first = tb.first_piece.tolist()
        q0 = tb.inverse[:, 0].tolist()
        starts = tb.starts
        plen = tb.piece_length
        out = np.empty(seg.shape[0])
        piece, piece_start, piece_end = self.piece, self.piece_start, self.piece_end
        total, carry, w0, f0, d0, e0 = self.sum, self.carry, self.w0, self.f0, self.d0, self.e0
        segment = self.segment
        consts = None
        seg_l, w_l, f_l, d_l, e_l = seg.tolist(), w.tolist(), f.tolist(), dd.tolist(), ee.tolist()
        last = 0
        for j in range(len(seg_l)):
            sg = seg_l[j]
            wj = w_l[j]
            if sg != segment or consts is None:
                if sg != segment:
                    segment = sg
                    piece = -1
                consts = _segment_constants(coef[sg])
                last = first[sg + 1] - 1
            nxt = first[sg] if piece < 0 else piece
            while nxt < last and q0[nxt + 1] <= wj:
                nxt += 1
            if nxt != piece:
                piece = nxt
                piece_start = float(starts[piece])
                w0 = q0[piece]
                piece_end = (q0[piece + 1] if piece < last else 1.0) - w0
                total = 0.0
                carry = 0.0
                f0, d0, e0 = _node_division(consts, w0)
            if wj > w0 and plen[piece] != 0:
                fj, dj, ej = f_l[j], d_l[j], e_l[j]
                x = _step(consts, w0, f0, d0, e0, wj, fj, dj, ej, piece_end)
                if not (x >= 0):
                    x = _adaptive(consts, w0, wj, 0)
                t2 = total + x
                if abs(total) >= abs(x):
                    carry += (total - t2) + x
                else:
                    carry += (x - t2) + total
                total = t2
                w0, f0, d0, e0 = wj, fj, dj, ej
            out[j] = piece_start + (total + carry)
        self.piece, self.piece_start, self.piece_end = piece, piece_start, piece_end
        self.sum, self.carry, self.w0, self.f0, self.d0, self.e0 = total, carry, w0, f0, d0, e0
        self.segment = segment
        return out


def _segment_constants(c: np.ndarray) -> tuple[float, ...]:
    x1, x2, x3, x4, x5 = (float(v) for v in c[1:6])
    y1, y2, y3, y4, y5 = (float(v) for v in c[7:12])
    return (
        x1, 2 * x2, 3 * x3, 4 * x4, x5, 6 * x3, 12 * x4, 24 * x4,
        y1, 2 * y2, 3 * y3, 4 * y4, y5, 6 * y3, 12 * y4, 24 * y4,
        x2, x3, y2, y3, x4, y4,
    )


def _node_division(k: tuple[float, ...], a: float) -> tuple[float, float, float]:
    """The speed and its slopes at w = a, with divisions (the piece start's and substeps' form)."""
    x1, x2d, x3d, x4d, x5, x3e, x4e, x4j, y1, y2d, y3d, y4d, y5, y3e, y4e, y4j = k[:16]
    ax1 = x1 + a * (x2d + a * (x3d + a * (x4d + (a * 5) * x5)))
    ay1 = y1 + a * (y2d + a * (y3d + a * (y4d + (a * 5) * y5)))
    ax2 = x2d + a * (x3e + a * (x4e + (a * 20) * x5))
    ay2 = y2d + a * (y3e + a * (y4e + (a * 20) * y5))
    f0 = math.sqrt(ax1 * ax1 + ay1 * ay1)
    d0 = _div(ax1 * ax2 + ay1 * ay2, f0)
    ax3 = x3e + a * (x4j + (a * 60) * x5)
    ay3 = y3e + a * (y4j + (a * 60) * y5)
    e0 = _div((((ax2 * ax2 + ay2 * ay2) + ax1 * ax3) + ay1 * ay3) - d0 * d0, f0)
    return f0, d0, e0


def _div(a: float, b: float) -> float:
    """a / b as JavaScript divides (±Infinity or NaN for b = ±0)."""
    if b != 0:
        return a / b
    if a != a or a == 0:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def _step(
    k: tuple[float, ...], w0: float, f0: float, d0: float, e0: float, w: float, f: float, d: float, e: float,
    piece_end: float,
) -> float:
    h = w - w0
    limit = 0.125 * piece_end
    parts = 1 if h <= limit else math.ceil(_div(h, limit)) if limit != 0 else math.inf
    if not (parts <= MAX_SUBSTEPS):
        return math.nan
    parts = int(parts)
    x = 0.0
    wa, fa, da, ea = w0, f0, d0, e0
    for part in range(1, parts + 1):
        wb, fb, db, eb = w, f, d, e
        if part < parts:
            wb = w0 + part * (h / parts)
            fb, db, eb = _node_division(k, wb)
        g = wb - wa
        trapezoid = (0.5 * g) * (fa + fb)
        slopes = (g * g) * (da - db)
        cubic = trapezoid + slopes / 12
        step = (trapezoid + slopes / 10) + (((g * g) * g) * (ea + eb)) / 120
        if not (abs(step - cubic) <= AGREEMENT * step):
            m = wa + 0.5 * g
            fm, dm, em = _node_division(k, m)
            g1 = m - wa
            g2 = wb - m
            halves = (((0.5 * g1) * (fa + fm) + ((g1 * g1) * (da - dm)) / 10) + (((g1 * g1) * g1) * (ea + em)) / 120) + (
                ((0.5 * g2) * (fm + fb) + ((g2 * g2) * (dm - db)) / 10) + (((g2 * g2) * g2) * (em + eb)) / 120
            )
            step = halves if abs(halves - step) <= HALVING_AGREEMENT * halves else math.nan
        x += step
        if not (x >= 0):
            break
        wa, fa, da, ea = wb, fb, db, eb
    return x


def _speed_at(k: tuple[float, ...], w: float) -> float:
    x1, x2d, x3d, x4d, x5 = k[0:5]
    y1, y2d, y3d, y4d, y5 = k[8:13]
    dx = x1 + w * (x2d + w * (x3d + w * (x4d + (w * 5) * x5)))
    dy = y1 + w * (y2d + w * (y3d + w * (y4d + (w * 5) * y5)))
    return math.sqrt(dx * dx + dy * dy)


_KN = KRONROD_NODES.tolist()


def _integrate(k: tuple[float, ...], a: float, b: float) -> tuple[float, float]:
    half = 0.5 * (b - a)
    mid = 0.5 * (a + b)
    fc = _speed_at(k, mid)
    kronrod = fc * KRONROD_WEIGHTS[7]
    gauss = fc * GAUSS_WEIGHTS[3]
    for j in range(7):
        dx = half * _KN[j]
        s = _speed_at(k, mid - dx) + _speed_at(k, mid + dx)
        kronrod += KRONROD_WEIGHTS[j] * s
        if j & 1:
            gauss += GAUSS_WEIGHTS[j >> 1] * s
    return kronrod * half, abs((kronrod - gauss) * half)


def _noise(k: tuple[float, ...], a: float, b: float) -> float:
    x2, x3, y2, y3, x4, y4 = k[16:22]
    m0 = 1 * (abs(k[0]) + abs(k[8]))
    m1 = 2 * (abs(x2) + abs(y2))
    m2 = 3 * (abs(x3) + abs(y3))
    m3 = 4 * (abs(x4) + abs(y4))
    m4 = 5 * (abs(k[4]) + abs(k[12]))
    m = (((m4 * b + m3) * b + m2) * b + m1) * b + m0
    return (NOISE * (b - a)) * m


def _adaptive(k: tuple[float, ...], a: float, b: float, depth: int) -> float:
    """speed.ts's integrateAdaptively with the segment loaded unscaled (as the sampler loads it)."""
    value, error = _integrate(k, a, b)
    m = 0.5 * (a + b)
    if error <= ADAPTIVE_LIMIT * value or error <= _noise(k, a, b) or depth >= MAX_DEPTH or not (m > a and m < b):
        return value
    return _adaptive(k, a, m, depth + 1) + _adaptive(k, m, b, depth + 1)


def sample_trajectory(contour: Contour, count: int, by: str = "time", duration: Optional[float] = None) -> Trajectory:
    """SPEC.md's trajectory table of one lap: ``count`` rows at t_k = k·n·T/m (``by="time"``) or
    s_k = k·L/m (``by="length"``), the lap's end not repeated. ``duration``: the time a lap takes
    (default n·T); velocities scale by q = n·T/D, accelerations by q², jerks by q³."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    m, by, d = _check_options(contour, count, by, duration)
    sampler = _Sampler(contour, m, by, d)
    blocks = [sampler.fill(min(BLOCK_ROWS, m - r)) for r in range(0, m, BLOCK_ROWS)]
    columns = {c: np.concatenate([b[c] for b in blocks]) for c in TRAJECTORY_COLUMNS}
    for a in columns.values():
        a.setflags(write=False)
    return Trajectory(count=m, by=by, duration=d, columns=columns)


def _rows_text(block: dict[str, np.ndarray], json_rows: bool, last_row: bool) -> str:
    cols = [block[c].tolist() for c in TRAJECTORY_COLUMNS]
    js = js_string
    lines = []
    rows = len(cols[0])
    for j in range(rows):
        values = [js(cols[c][j]) for c in range(11)]
        k = cols[11][j]
        values.append(js(k) if k == k else ("null" if json_rows else ""))
        if json_rows:
            comma = "" if (last_row and j == rows - 1) else ","
            lines.append("    [" + ",".join(values) + "]" + comma + "\n")
        else:
            lines.append(",".join(values) + "\n")
    return "".join(lines)


def _chunks(contour: Contour, count: int, by: str, duration: Optional[float], json_rows: bool) -> Iterator[str]:
    m, by, d = _check_options(contour, count, by, duration)
    sampler = _Sampler(contour, m, by, d)
    while sampler.row < m:
        rows = min(BLOCK_ROWS, m - sampler.row)
        block = sampler.fill(rows)
        yield _rows_text(block, json_rows, sampler.row >= m)


def trajectory_csv_chunks(
    contour: Contour, count: int, by: str = "time", duration: Optional[float] = None
) -> Iterator[str]:
    """The trajectory CSV a piece at a time (the header, then blocks of rows)."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    _check_options(contour, count, by, duration)
    yield ",".join(TRAJECTORY_COLUMNS) + "\n"
    yield from _chunks(contour, count, by, duration, False)


def to_trajectory_csv(contour: Contour, count: int, by: str = "time", duration: Optional[float] = None) -> str:
    """SPEC.md's trajectory table as CSV, byte for byte the JavaScript core's: the header
    ``t,s,x,y,vx,vy,ax,ay,jx,jy,speed,curvature``, each number the shortest round-trip decimal,
    the curvature cell empty where the speed is 0."""
    return "".join(trajectory_csv_chunks(contour, count, by, duration))


def to_trajectory_json(result: Any, count: int, by: str = "time", duration: Optional[float] = None) -> str:
    """The trajectory table as JSON: ``{formatVersion, seed, params, columns, rows}``."""
    from .export import js_params
    from .generate import Generated

    if not isinstance(result, Generated):
        raise TypeError("result must be the result of generate(params, seed)")
    _check_options(result.contour, count, by, duration)
    head = [
        "{",
        f'  "formatVersion": {js_stringify(result.format_version)},',
        f'  "seed": {js_stringify(result.seed)},',
        f'  "params": {js_stringify(js_params(dict(result.params)))},',
        f'  "columns": {js_stringify(list(TRAJECTORY_COLUMNS))},',
        '  "rows": [',
    ]
    body = "".join(_chunks(result.contour, count, by, duration, True))
    return "\n".join(head) + "\n" + body + "  ]\n}\n"
