"""docs/format.md's retimed table (src/core/retime/retimedTable.ts and
src/core/export/retimedTable.ts): one retimed lap sampled evenly in retimed time or in arc
length, twelve columns, each the TypeScript's double, and its CSV and JSON byte for byte.

Columns, in order (RETIMED_COLUMNS): t, s, x, y, vx, vy, ax, ay, speed, curvature, a_long, a_lat
(a = a_long·T̂ + a_lat·N̂, N̂ the left normal). curvature and a_lat are NaN at a stall (an empty
CSV cell, a JSON null).

The rows are filled in order by a sampler that walks the spans (no search a row), one Python
loop iteration a row: the reader is scalar so that every row is the TypeScript's arithmetic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar
from typing import Any, Iterator, Mapping

import numpy as np

from ._columns import ColumnTable
from ._jsnum import js_string, js_stringify, show
from ._row_geometry import RowGeometry
from ._spans import BRAKING, LATERAL, THROTTLE
from .contour import Contour
from .retime import SpeedProfile, retime

__all__ = [
    "RETIMED_COLUMNS",
    "MAX_RETIMED_ROWS",
    "RetimedTable",
    "check_retimed_options",
    "sample_retimed",
    "sample_profile",
    "retimed_csv_chunks",
    "to_retimed_csv",
    "to_retimed_json",
]

#: docs/format.md's retimed columns, in order.
RETIMED_COLUMNS = ("t", "s", "x", "y", "vx", "vy", "ax", "ay", "speed", "curvature", "a_long", "a_lat")
MAX_RETIMED_ROWS = 10_000_000
#: Rows a block of the streamed text (the bytes do not depend on it).
BLOCK_ROWS = 4096
NAN = math.nan


@dataclass(frozen=True)
class RetimedTable(ColumnTable):
    """A retimed lap as columns (read-only float64 numpy arrays, ``table["speed"]`` or
    ``table.speed``), with the row count, how it was sampled and the lap time."""

    count: int
    by: str
    lap_time: float
    columns: dict[str, np.ndarray]

    COLUMN_NAMES: ClassVar[tuple[str, ...]] = RETIMED_COLUMNS


def check_retimed_options(count: Any, by: Any) -> tuple[int, str]:
    """retimedTable.ts's checkRetimedOptions: count a whole number from 1 to 10 000 000, by "time"
    or "length". TypeError for a count that is not a number or a bad by, ValueError for a number
    out of range, each naming the value."""
    rows = f"a whole number from 1 to {MAX_RETIMED_ROWS}"
    if isinstance(count, bool) or not isinstance(count, (int, float, np.integer, np.floating)):
        raise TypeError(f"count must be {rows}, got {show(count)}")
    c = float(count)
    if not (math.isfinite(c) and c == math.floor(c) and 1 <= c <= MAX_RETIMED_ROWS):
        raise ValueError(f"count must be {rows}, got {js_string(c)}")
    if by not in ("time", "length") or not isinstance(by, str):
        raise TypeError(f'by must be "time" or "length", got {show(by)}')
    return int(c), by


def _check_contour(contour: Any) -> None:
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")


class _Sampler:
    """retimedTable.ts's RetimedSampler: rows filled in order, the span kept between blocks."""

    def __init__(self, profile: SpeedProfile, count: int, by: str) -> None:
        reader = profile._reader
        if reader is None:
            raise TypeError(f"profile must be a speed profile from retime, got {show(profile)}")
        self.reader = reader
        self.lap = profile.lap_time
        self.L = profile.length
        self.count = count
        self.by = by
        self.row = 0
        self.span = 0
        self.g = RowGeometry()

    def fill(self, rows: int) -> dict[str, np.ndarray]:
        """Rows row … row + rows − 1, as twelve new arrays."""
        reader = self.reader
        g = self.g
        spans = reader.spans
        limits = reader.limits
        coef = reader.coef
        alat, along, adec = limits["alat"], limits["along"], limits["adec"]
        ellipse = reader.ellipse
        kinds = spans.kind
        t0s = spans.t0
        s0s = spans.s0
        lap = self.lap
        L = self.L
        m = self.count
        by_time = self.by == "time"
        last = spans.count - 1
        out = [[0.0] * rows for _ in RETIMED_COLUMNS]
        ct, cs, cx, cy, cvx, cvy, cax, cay, cv, ck, cal, caa = out
        span = self.span
        for j in range(rows):
            k = self.row + j
            if by_time:
                t = (k * lap) / m
                while span < last and t0s[span + 1] <= t:
                    span += 1
                v = reader.length_at_time(span, t)
                s = reader.s
            else:
                s = (k * L) / m
                while span < last and s0s[span + 1] <= s:
                    span += 1
                reader.place(span, s)
                v = math.sqrt(reader.squared_speed(span, s))
                t = reader.time_at(span, s, v)
            kind = kinds[span]
            g.at(coef[reader.segment], reader.w)
            curvature = g.curvature
            if ellipse:
                # The friction ellipse at full grip: what the lateral part leaves of the limit.
                grip = (v * v * curvature) / alat if curvature == curvature else 0.0
                r = 1 - grip * grip
                share = math.sqrt(r if r > 0 or r != r else 0.0)
            else:
                share = 1.0
            if kind == THROTTLE:
                a_long = along * share
            elif kind == BRAKING:
                a_long = -adec * share
            elif kind == LATERAL:
                a_long = alat * g.lateral_slope
            else:
                a_long = 0.0
            a_lat = NAN if g.stall else v * v * curvature
            # The left normal N̂ = (−T̂y, T̂x); at a stall only a_long acts.
            lat = 0.0 if g.stall else a_lat
            tx, ty = g.tx, g.ty
            ct[j] = t
            cs[j] = s
            cx[j] = g.x
            cy[j] = g.y
            cvx[j] = v * tx
            cvy[j] = v * ty
            cax[j] = a_long * tx - lat * ty
            cay[j] = a_long * ty + lat * tx
            cv[j] = v
            ck[j] = curvature
            cal[j] = a_long
            caa[j] = a_lat
        self.span = span
        self.row += rows
        return {name: np.array(col, dtype=np.float64) for name, col in zip(RETIMED_COLUMNS, out)}


def sample_profile(profile: SpeedProfile, count: int, by: str = "time") -> RetimedTable:
    """sample_retimed from a profile already computed by retime()."""
    if not isinstance(profile, SpeedProfile):
        raise TypeError(f"profile must be a speed profile from retime, got {show(profile)}")
    m, by = check_retimed_options(count, by)
    sampler = _Sampler(profile, m, by)
    blocks = [sampler.fill(min(BLOCK_ROWS * 16, m - r)) for r in range(0, m, BLOCK_ROWS * 16)]
    columns = {c: np.concatenate([b[c] for b in blocks]) for c in RETIMED_COLUMNS}
    for a in columns.values():
        a.setflags(write=False)
    return RetimedTable(count=m, by=by, lap_time=profile.lap_time, columns=columns)


def sample_retimed(contour: Contour, limits: Mapping[str, Any], count: int, by: str = "time") -> RetimedTable:
    """docs/format.md's retimed table: ``count`` rows (1 to 10 000 000) evenly spaced in retimed
    time, t_k = k·lap_time/count (``by="time"``), or in arc length, s_k = k·L/count
    (``by="length"``), of the lap driven as fast as ``limits`` allow (as :func:`retime` takes them:
    vmax required, alat, along, adec, grip).

    Returns a :class:`RetimedTable`: ``count``, ``by``, ``lap_time`` and the columns t, s, x, y,
    vx, vy, ax, ay, speed, curvature, a_long, a_lat as float64 arrays (``table["speed"]``,
    ``table.to_numpy()`` for a structured array, ``table.to_pandas()``); curvature and a_lat
    are NaN at a stall. Each number is the JavaScript core's sampleRetimed's double.

    The options are checked before the limits (as the core does): TypeError or ValueError
    naming the value and what is allowed."""
    _check_contour(contour)
    m, by = check_retimed_options(count, by)
    return sample_profile(retime(contour, limits), m, by)


def _rows_text(block: dict[str, np.ndarray], json_rows: bool, last_row: bool) -> str:
    """trajectoryTable.ts's writeRows: String(v) for each cell, NaN empty (CSV) or null (JSON)."""
    cols = [block[c].tolist() for c in RETIMED_COLUMNS]
    js = js_string
    empty = "null" if json_rows else ""
    rows = len(cols[0])
    lines = []
    for j in range(rows):
        values = ",".join([js(v) if v == v else empty for v in (col[j] for col in cols)])
        if json_rows:
            comma = "" if (last_row and j == rows - 1) else ","
            lines.append("    [" + values + "]" + comma + "\n")
        else:
            lines.append(values + "\n")
    return "".join(lines)


def _blocks(profile: SpeedProfile, count: int, by: str, json_rows: bool) -> Iterator[str]:
    sampler = _Sampler(profile, count, by)
    while sampler.row < count:
        block = sampler.fill(min(BLOCK_ROWS, count - sampler.row))
        yield _rows_text(block, json_rows, sampler.row >= count)


def retimed_csv_chunks(contour: Contour, limits: Mapping[str, Any], count: int, by: str = "time") -> Iterator[str]:
    """The retimed CSV a piece at a time: the header line, then one string a block of rows. The
    arguments are checked, and the profile computed, at the call (not at the first chunk)."""
    m, by = check_retimed_options(count, by)
    return _profile_chunks(retime(contour, limits), m, by)


def _profile_chunks(profile: SpeedProfile, count: int, by: str) -> Iterator[str]:
    """The CSV's header and blocks for a profile already computed (options checked)."""
    yield ",".join(RETIMED_COLUMNS) + "\n"
    yield from _blocks(profile, count, by, False)


def to_retimed_csv(contour: Contour, limits: Mapping[str, Any], count: int, by: str = "time") -> str:
    """The retimed table as CSV, byte for byte the JavaScript core's toRetimedCSV: the header
    ``t,s,x,y,vx,vy,ax,ay,speed,curvature,a_long,a_lat``, one line a row, each number the shortest
    round-trip decimal (JavaScript's String(number)), curvature and a_lat empty at a stall."""
    return "".join(retimed_csv_chunks(contour, limits, count, by))


def to_retimed_json(result: Any, limits: Mapping[str, Any], count: int, by: str = "time") -> str:
    """The retimed table as JSON, byte for byte the core's toRetimedJSON: ``{ "formatVersion",
    "seed", "params", "retime": { the limits given, "grip", "lapTime" }, "columns", "rows" }``,
    one row a line, null for empty cells."""
    from .export import js_params
    from .generate import Generated

    if not isinstance(result, Generated):
        raise TypeError("result must be the result of generate(params, seed)")
    m, by = check_retimed_options(count, by)
    profile = retime(result.contour, limits)
    given = dict(profile.limits)
    given["grip"] = given.get("grip", "box")
    given["lapTime"] = profile.lap_time
    head = [
        "{",
        f'  "formatVersion": {js_stringify(result.format_version)},',
        f'  "seed": {js_stringify(result.seed)},',
        f'  "params": {js_stringify(js_params(dict(result.params)))},',
        f'  "retime": {js_stringify(given)},',
        f'  "columns": {js_stringify(list(RETIMED_COLUMNS))},',
        '  "rows": [',
    ]
    return "\n".join(head) + "\n" + "".join(_blocks(profile, m, by, True)) + "  ]\n}\n"
