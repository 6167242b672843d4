"""The Crazyflie's piecewise polynomial trajectory (src/formats/crazyflie.ts): the CSV that
crazyswarm's uav_trajectory.py reads (np.loadtxt, one header line skipped, 33 columns) and the
firmware's upload_trajectory takes: ``duration,x^0,…,x^7,y^0,…,y^7,z^0,…,z^7,yaw^0,…,yaw^7``, one
row a piece, each polynomial in the piece's own time τ ∈ [0, duration], lowest power first.

The pieces are the loop's own segments: segment i's quintic x(u) = Σ c_k·u^k (u ∈ [0, T]), run in
a lap duration D (each piece D/n, q = n·T/D, u = q·τ) and a unit scale σ about an origin o:
x^0 = σ·(c_0 − o_x), x^k = σ·c_k·q^k (q^k by k − 1 products), x^6 = x^7 = 0; z a constant
height. These are the TypeScript's bits. Yaw is 0, or along the tangent: ψ = atan2(ẏ, ẋ),
unwrapped along the lap, fitted in each piece by the degree-7 polynomial through ψ at the 8
Chebyshev–Lobatto points of the piece; its error is measured against atan2 at 256 points a piece
and reported (``yaw_error``). The yaw columns agree with the TypeScript's within rounding of the
angles (1e-12 rad in value), not bit for bit.

The firmware's trajectory memory holds about 31 pieces of this size (crazyswarm#87): a lap of
more pieces is also written as files of at most ``max_pieces`` pieces.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional, Sequence

import numpy as np

from .._jsnum import show
from ..contour import Contour
from .angles import heading, unwrap_near
from .lap import check_contour, check_placement
from .numbers import shortest

__all__ = [
    "CRAZYFLIE_HEADER",
    "CRAZYFLIE_PIECES",
    "NODES",
    "VANDERMONDE",
    "CrazyflieExport",
    "horner",
    "interpolate",
    "js_max",
    "to_crazyflie_csv",
]

_AXES = ("x", "y", "z", "yaw")
#: The header line: ``duration,x^0,…,yaw^7``, as crazyswarm's example files (figure8_smooth.csv) have it.
CRAZYFLIE_HEADER = ",".join(["duration", *(f"{a}^{k}" for a in _AXES for k in range(8))])
CRAZYFLIE_PIECES = 31

#: The 8 Chebyshev–Lobatto points of [0, 1], 0.5·(1 − cos(jπ/7)), as the TypeScript's Math.cos
#: gives them (written out: they are constants, and a platform's cos need not round the same).
NODES: tuple[float, ...] = (
    0.0,
    0.04951556604879043,
    0.1882550990706332,
    0.3887395330218428,
    0.6112604669781572,
    0.8117449009293667,
    0.9504844339512095,
    1.0,
)
def _powers(x: float) -> tuple[float, ...]:
    """x^0 … x^7 by repeated products, as crazyflie.ts makes its Vandermonde rows (never ``**``,
    which rounds differently from engine to engine)."""
    row = [1.0]
    for k in range(1, 8):
        row.append(row[k - 1] * x)
    return tuple(row)


#: NODES[j]^k, the rows of the interpolation system.
VANDERMONDE: tuple[tuple[float, ...], ...] = tuple(_powers(x) for x in NODES)


def js_max(a: float, b: float) -> float:
    """JavaScript's Math.max of two numbers (NaN if either is NaN)."""
    if a != a or b != b:
        return math.nan
    return a if a > b else b


def interpolate(values: Sequence[float]) -> list[float]:
    """The monomial coefficients on [0, 1] of the degree-7 polynomial through (NODES[j], values[j]):
    the Vandermonde system by Gaussian elimination with partial pivoting, the TypeScript's loops."""
    A = [[*VANDERMONDE[j], float(values[j])] for j in range(8)]
    for c in range(8):
        p = c
        for r in range(c + 1, 8):
            if abs(A[r][c]) > abs(A[p][c]):
                p = r
        A[c], A[p] = A[p], A[c]
        for r in range(c + 1, 8):
            f = A[r][c] / A[c][c]
            row_r, row_c = A[r], A[c]
            for k in range(c, 9):
                row_r[k] -= f * row_c[k]
    a = [0.0] * 8
    for r in range(7, -1, -1):
        s = A[r][8]
        for k in range(r + 1, 8):
            s -= A[r][k] * a[k]
        a[r] = s / A[r][r]
    return a


def horner(c: Sequence[float], x: float) -> float:
    """Σ c_k·x^k by Horner's rule, highest power first (the TypeScript's loop)."""
    v = 0.0
    for k in range(len(c) - 1, -1, -1):
        v = v * x + c[k]
    return v


@dataclass(frozen=True)
class CrazyflieExport:
    """The Crazyflie files of a lap: the whole lap (``csv``), the lap in ``files`` of at most
    max_pieces pieces, the yaw fit's largest error against atan2 (radians, 0 for "zero"), and
    ``note`` when the lap has more pieces than a file holds (None otherwise)."""

    csv: str
    files: list
    piece_count: int
    yaw_error: float
    note: Optional[str]


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))


def check_height(height: Any, default: float) -> float:
    h = default if height is None else height
    if not _is_number(h) or not math.isfinite(float(h)):
        raise TypeError(f"height must be a finite number, got {show(height)}")
    return float(h)


def check_yaw(yaw: Any) -> str:
    y = "zero" if yaw is None else yaw
    if y != "zero" and y != "tangent":
        raise TypeError(f'yaw must be "zero" or "tangent", got {show(yaw)}')
    return y


def check_max_pieces(max_pieces: Any) -> int:
    m = CRAZYFLIE_PIECES if max_pieces is None else max_pieces
    whole = _is_number(m) and math.isfinite(float(m)) and float(m) == math.floor(float(m))
    if not whole or float(m) < 1:
        raise ValueError(f"max_pieces must be a whole number from 1 up, got {show(max_pieces)}")
    return int(m)


def crazyflie_files(rows: list[str], max_pieces: int) -> tuple[str, list[str]]:
    """The whole file and the files of at most max_pieces rows each."""

    def file(part: list[str]) -> str:
        return CRAZYFLIE_HEADER + "\n" + "\n".join(part) + "\n"

    return file(rows), [file(rows[k : k + max_pieces]) for k in range(0, len(rows), max_pieces)]


def to_crazyflie_csv(
    contour: Contour,
    *,
    duration: Any = None,
    height: Any = None,
    yaw: Optional[str] = None,
    max_pieces: Any = None,
    scale: Any = None,
    origin: Any = None,
) -> CrazyflieExport:
    """The loop as the Crazyflie's piecewise polynomial trajectory (crazyswarm's uav_trajectory.py
    format): one piece a segment, the loop's own quintics rescaled to the lap ``duration`` (seconds,
    default n·T) and ``scale`` about ``origin``; z = ``height`` (default 1); ``yaw`` "zero"
    (default) or "tangent"; files of at most ``max_pieces`` (default 31) pieces.
    Raises TypeError / ValueError naming the value and what is allowed."""
    check_contour(contour)
    D = contour.period if duration is None else duration
    if not _is_number(D) or not (float(D) > 0) or not math.isfinite(float(D)):
        error = ValueError if _is_number(D) else TypeError
        raise error(f"duration must be a finite number of seconds above 0, got {show(duration)}")
    D = float(D)
    z = check_height(height, 1.0)
    yaw_kind = check_yaw(yaw)
    pieces = check_max_pieces(max_pieces)
    sc, ox, oy = check_placement(scale, origin)
    n = contour.via_point_count
    d = D / n
    q = contour.period / D
    qk = [1.0]
    for k in range(1, 6):
        qk.append(qk[k - 1] * q)
    dk = [1.0]
    for k in range(1, 8):
        dk.append(dk[k - 1] * d)
    rows: list[str] = []
    yaw_error = 0.0
    last = 0.0
    for i in range(n):
        c = contour.segment_coefficients(i)
        px = [(v - ox) * sc if k == 0 else v * qk[k] * sc for k, v in enumerate(c["x"])] + [0.0, 0.0]
        py = [(v - oy) * sc if k == 0 else v * qk[k] * sc for k, v in enumerate(c["y"])] + [0.0, 0.0]
        pyaw = [0.0] * 8
        if yaw_kind == "tangent":
            dx = [(k + 1) * v for k, v in enumerate(px[1:])]
            dy = [(k + 1) * v for k, v in enumerate(py[1:])]

            def psi_at(tau: float, near: float) -> float:
                return unwrap_near(heading(horner(dx, tau), horner(dy, tau)), near)

            values = []
            for x in NODES:
                last = psi_at(x * d, last)
                values.append(last)
            a = interpolate(values)
            pyaw = [v / dk[k] for k, v in enumerate(a)]
            near = values[0]
            for j in range(257):
                tau = (j / 256) * d
                near = psi_at(tau, near)
                yaw_error = js_max(yaw_error, abs(horner(pyaw, tau) - near))
        pz = [z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        rows.append(",".join(shortest(v) for v in [d, *px, *py, *pz, *pyaw]))
    csv, files = crazyflie_files(rows, pieces)
    note = (
        f"this lap has {n} pieces and a Crazyflie's trajectory memory holds about {pieces} (crazyswarm#87): "
        f"upload it as the {len(files)} files of at most {pieces} pieces, one after another, or use fewer via points"
        if n > pieces
        else None
    )
    return CrazyflieExport(csv=csv, files=files, piece_count=n, yaw_error=yaw_error, note=note)
