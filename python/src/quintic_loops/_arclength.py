"""Arc length both ways (src/core/arcLength/*), with the TypeScript's arithmetic, vectorised.

Each segment is cut at the critical points of its squared speed, then halved until the 15-point
Gauss–Kronrod rule agrees with its Gauss rule and the septic inverse reproduces s at σ = ¼, ½, ¾.
The TypeScript refines depth first, one piece at a time; here every piece of a level is decided
at once (breadth first). A piece's decision depends on the piece alone (and the lap's tolerance),
so the set of pieces is the same, and sorting them by where they start gives the TypeScript's
order. Every number is computed by the same operations in the same order, elementwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._poly import add, derivative, multiply, roots_in_interval

__all__ = ["ArcTable", "build_table", "RECORD"]

KRONROD_NODES = np.array(
    [0.9914553711208126, 0.9491079123427585, 0.8648644233597691, 0.7415311855993945, 0.5860872354676911,
     0.4058451513773972, 0.20778495500789848, 0.0]
)
KRONROD_WEIGHTS = [
    0.022935322010529224, 0.06309209262997856, 0.10479001032225019, 0.14065325971552592, 0.1690047266392679,
    0.19035057806478542, 0.20443294007529889, 0.20948214108472782,
]
GAUSS_WEIGHTS = [0.1294849661688697, 0.27970539148927664, 0.3818300505051189, 0.4179591836734694]

QUADRATURE_TOLERANCE = 1e-10
MAX_DEPTH = 52
INVERSE_TOLERANCE = 1e-10
MIN_INVERSE_TOLERANCE = 2.2250738585072014e-308
SPEED_RATIO = 4.0
TINY = 1e-289
EPSILON = 2.0**-52
NOISE = 256 * EPSILON
ADAPTIVE_LIMIT = 0.1 * QUADRATURE_TOLERANCE
TWO_32 = 4294967296.0
SCALE_TINY = 1 / (TWO_32 * TWO_32)
MAX_SCALE = TWO_32**30
INVERSE_DEGREE = 7
INVERSE_STRIDE = 8
#: A record a piece, as the TypeScript packs it: start, 1/length, coefficient offset, q0…q7.
RECORD = 3 + INVERSE_STRIDE
#: Elements a block of the speed's evaluation: its temporaries stay in cache.
CHUNK = 1 << 15


def arc_scales(coef: np.ndarray) -> np.ndarray:
    """speed.ts's arcScale for every segment (1 unless every slope coefficient is below 2^-64)."""
    mags = np.abs(np.concatenate([coef[:, 1:6], coef[:, 7:12]], axis=1))
    # Math.max over the values in order: the largest (no NaN can be here: coefficients are finite)
    m = mags.max(axis=1)
    scales = np.ones(coef.shape[0])
    for i in np.nonzero((m > 0) & (m < SCALE_TINY))[0].tolist():
        scale = 1.0
        mi = float(m[i])
        while mi * scale < 1 / TWO_32 and scale < MAX_SCALE:
            scale *= TWO_32
        scales[i] = scale
    return scales


class Speed:
    """The speed integrand of a batch of (segment) rows: speed.ts's SpeedIntegrand, vectorised.

    ``c`` holds, for each row and axis, the loaded (scaled) slope coefficients c1…c5 and the
    products the TypeScript forms on the fly (2·c2, 3·c3, …): the same doubles.
    """

    __slots__ = ("c1", "c2", "c3", "c4", "c5", "c2d", "c3d", "c4d", "c3e", "c4e", "c4j", "m")

    def __init__(self, table: "SegmentTerms", rows: np.ndarray) -> None:
        g = table.terms[rows]  # (K, 2, 11)
        self.c1 = g[:, :, 0]
        self.c2 = g[:, :, 1]
        self.c3 = g[:, :, 2]
        self.c4 = g[:, :, 3]
        self.c5 = g[:, :, 4]
        self.c2d = g[:, :, 5]
        self.c3d = g[:, :, 6]
        self.c4d = g[:, :, 7]
        self.c3e = g[:, :, 8]
        self.c4e = g[:, :, 9]
        self.c4j = g[:, :, 10]
        self.m = table.m[rows]  # (K, 5)

    def speed(self, w: np.ndarray) -> np.ndarray:
        """|P'(w)| for w of shape (K,) or (K, J): x1 + w(2x2 + w(3x3 + w(4x4 + (w·5)·x5))), in place."""
        if w.ndim == 1:
            return self.speed(w[:, None])[:, 0]
        K = w.shape[0]
        out = np.empty(w.shape)
        step = max(1, CHUNK // max(1, w.shape[1]))
        for lo in range(0, K, step):
            hi = min(K, lo + step)
            ww = w[lo:hi]
            total = None
            for axis in (0, 1):
                t = ww * 5
                t *= self.c5[lo:hi, axis, None]
                t += self.c4d[lo:hi, axis, None]
                t *= ww
                t += self.c3d[lo:hi, axis, None]
                t *= ww
                t += self.c2d[lo:hi, axis, None]
                t *= ww
                t += self.c1[lo:hi, axis, None]
                t *= t
                if total is None:
                    total = t
                else:
                    total += t
            np.sqrt(total, out=out[lo:hi])
        return out

    def noise(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        m = self.m
        s = (((m[:, 4] * b + m[:, 3]) * b + m[:, 2]) * b + m[:, 1]) * b + m[:, 0]
        return (NOISE * (b - a)) * s

    def integrate(self, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The Kronrod value and |Kronrod − Gauss| on [a, b], row by row."""
        half = 0.5 * (b - a)
        mid = 0.5 * (a + b)
        dx = half[:, None] * KRONROD_NODES[None, :7]
        m = mid[:, None]
        nodes = np.concatenate([m, m - dx, m + dx], axis=1)
        f = self.speed(nodes)
        fc = f[:, 0]
        sums = f[:, 1:8] + f[:, 8:15]
        kronrod = fc * KRONROD_WEIGHTS[7]
        gauss = fc * GAUSS_WEIGHTS[3]
        for j in range(7):
            s = sums[:, j]
            kronrod = kronrod + KRONROD_WEIGHTS[j] * s
            if j & 1:
                gauss = gauss + GAUSS_WEIGHTS[j >> 1] * s
        return kronrod * half, np.abs((kronrod - gauss) * half)

    def derivatives(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """|P'|, d|P'|/dw, d²|P'|/dw² at w (K,)."""
        wv = w[:, None]
        d1 = self.c1 + wv * (self.c2d + wv * (self.c3d + wv * (self.c4d + (wv * 5) * self.c5)))
        d2 = self.c2d + wv * (self.c3e + wv * (self.c4e + (wv * 20) * self.c5))
        d3 = self.c3e + wv * (self.c4j + (wv * 60) * self.c5)
        d1x, d1y = d1[:, 0], d1[:, 1]
        d2x, d2y = d2[:, 0], d2[:, 1]
        v = np.sqrt(d1x * d1x + d1y * d1y)
        v1 = (d1x * d2x + d1y * d2y) / v
        v2 = ((((d2x * d2x + d2y * d2y) + d1x * d3[:, 0]) + d1y * d3[:, 1]) - v1 * v1) / v
        return v, v1, v2


class SegmentTerms:
    """Every segment's loaded integrand: slope coefficients times its scale, and their products."""

    def __init__(self, coef: np.ndarray, scales: np.ndarray) -> None:
        n = coef.shape[0]
        terms = np.empty((n, 2, 11))
        for axis in (0, 1):
            o = 6 * axis
            c = coef[:, o + 1 : o + 6] * scales[:, None]
            terms[:, axis, 0:5] = c
            terms[:, axis, 5] = 2 * c[:, 1]
            terms[:, axis, 6] = 3 * c[:, 2]
            terms[:, axis, 7] = 4 * c[:, 3]
            terms[:, axis, 8] = 6 * c[:, 2]
            terms[:, axis, 9] = 12 * c[:, 3]
            terms[:, axis, 10] = 24 * c[:, 3]
        self.terms = terms
        m = np.empty((n, 5))
        for k in range(5):
            m[:, k] = (k + 1) * (np.abs(terms[:, 0, k]) + np.abs(terms[:, 1, k]))
        self.m = m


def _unit_septic(f0, g0, h0, j0, f1, g1, h1, j1):  # type: ignore[no-untyped-def]
    q2 = h0 / 2
    q3 = j0 / 6
    r0 = f1 - (((f0 + g0) + q2) + q3)
    r1 = g1 - ((g0 + 2 * q2) + 3 * q3)
    r2 = h1 - (2 * q2 + 6 * q3)
    r3 = j1 - 6 * q3
    return [
        f0,
        g0,
        q2,
        q3,
        ((35 * r0 - 15 * r1) + 2.5 * r2) - r3 / 6,
        ((-84 * r0 + 39 * r1) - 7 * r2) + r3 / 2,
        ((70 * r0 - 34 * r1) + 6.5 * r2) - r3 / 2,
        ((-20 * r0 + 10 * r1) - 2 * r2) + r3 / 6,
    ]


def _inverse_interpolant(aw, av, av1, av2, bw, bv, bv1, bv2, ell):  # type: ignore[no-untyped-def]
    """inverseSeptic.ts's inverseInterpolant, row by row: (K, 8)."""
    smooth = np.minimum(av, bv) * SPEED_RATIO >= np.maximum(av, bv)
    linear = ~((ell > 0) & smooth)
    e2 = ell * ell
    e3 = e2 * ell
    va3 = (av * av) * av
    vb3 = (bv * bv) * bv
    normal = (e3 > TINY) & ((va3 * av) * av > TINY) & ((vb3 * bv) * bv > TINY)
    out = np.empty((ell.shape[0], 8))
    lin = linear
    main = ~linear & normal
    ratio = ~linear & ~normal
    if lin.any():
        d = bw[lin] - aw[lin]
        z = np.zeros(d.shape)
        out[lin] = np.stack(_unit_septic(aw[lin], d, z, z, bw[lin], d, z, z), axis=1)
    if main.any():
        k = main
        a_w, a_v, a_v1, a_v2 = aw[k], av[k], av1[k], av2[k]
        b_w, b_v, b_v1, b_v2 = bw[k], bv[k], bv1[k], bv2[k]
        E2, E3, A3, B3, L = e2[k], e3[k], va3[k], vb3[k], ell[k]
        out[k] = np.stack(
            _unit_septic(
                a_w,
                L / a_v,
                (-E2 * a_v1) / A3,
                (E3 * ((3 * a_v1) * a_v1 - a_v * a_v2)) / ((A3 * a_v) * a_v),
                b_w,
                L / b_v,
                (-E2 * b_v1) / B3,
                (E3 * ((3 * b_v1) * b_v1 - b_v * b_v2)) / ((B3 * b_v) * b_v),
            ),
            axis=1,
        )
    if ratio.any():
        k = ratio
        L = ell[k]
        ra = L / av[k]
        rb = L / bv[k]
        pa = av1[k] / av[k]
        pb = bv1[k] / bv[k]
        out[k] = np.stack(
            _unit_septic(
                aw[k],
                ra,
                ((-ra) * ra) * pa,
                ((ra * ra) * ra) * ((3 * pa) * pa - av2[k] / av[k]),
                bw[k],
                rb,
                ((-rb) * rb) * pb,
                ((rb * rb) * rb) * ((3 * pb) * pb - bv2[k] / bv[k]),
            ),
            axis=1,
        )
    return out


def _horner8(c: np.ndarray, x: float) -> np.ndarray:
    v = c[:, 7]
    for k in range(6, -1, -1):
        v = v * x + c[:, k]
    return v


def _misses(
    terms: "SegmentTerms", seg: np.ndarray, inv: np.ndarray, aw: np.ndarray, bw: np.ndarray, value: np.ndarray,
    tol: np.ndarray,
) -> np.ndarray:
    """Whether each piece's septic misses s at σ = ¼, ½, ¾ by more than the tolerance (pieces.ts's
    refine). The three w and their integrals do not depend on each other's outcome, so they are
    computed at once; the TypeScript's early exits are then replayed in order."""
    K = seg.shape[0]
    w1 = _horner8(inv, 0.25)
    w2 = _horner8(inv, 0.5)
    w3 = _horner8(inv, 0.75)
    f = Speed(terms, np.concatenate([seg, seg, seg]))
    v, _ = f.integrate(np.concatenate([aw, w1, w2]), np.concatenate([w1, w2, w3]))
    miss = np.zeros(K)
    alive = np.ones(K, dtype=bool)
    s_prev = np.zeros(K)
    w_prev = aw
    for q, w in ((1, w1), (2, w2), (3, w3)):
        alive = alive & (miss <= tol)
        bad = alive & ~((w >= w_prev) & (w < bw))
        miss = np.where(bad, math.inf, miss)
        alive = alive & ~bad
        s_prev = s_prev + v[(q - 1) * K : q * K]
        miss = np.where(alive, np.abs(s_prev - (0.25 * q) * value), miss)
        w_prev = w
    return miss > tol


@dataclass
class ArcTable:
    """The arc-length table (table.ts's ArcLengthTable), as numpy arrays."""

    length: float
    first_piece: np.ndarray  # (n + 1,) int
    piece_length: np.ndarray  # (pieces,)
    starts: np.ndarray  # (pieces + 1,): the records' starts, then +inf (the sentinel)
    inv_length: np.ndarray  # (pieces,)
    segment: np.ndarray  # (pieces,) int
    inverse: np.ndarray  # (pieces, 8): q0…q7
    grid: np.ndarray  # (cells,) piece index
    inverse_tolerance: float

    @property
    def count(self) -> int:
        return int(self.piece_length.shape[0])


def _speed_critical_points(coef: np.ndarray, scales: np.ndarray, rows: np.ndarray) -> list[np.ndarray]:
    c = coef[rows]
    s = scales[rows][:, None]
    dx = derivative(c[:, 0:6]) * s
    dy = derivative(c[:, 6:12]) * s
    poly = add(multiply(dx, derivative(dx)), multiply(dy, derivative(dy)))
    return roots_in_interval(poly, 0.0, 1.0)


def build_table(coef: np.ndarray) -> ArcTable:
    n = coef.shape[0]
    with np.errstate(all="ignore"):
        return _build(coef, n)


def _build(coef: np.ndarray, n: int) -> ArcTable:
    scales = arc_scales(coef)
    terms = SegmentTerms(coef, scales)
    still = np.all(coef[:, 1:6] == 0, axis=1) & np.all(coef[:, 7:12] == 0, axis=1)
    moving = np.nonzero(~still)[0]
    roots = _speed_critical_points(coef, scales, moving)
    # The first pass: the parts between critical points, in order.
    part_seg: list[int] = []
    part_a: list[float] = []
    part_b: list[float] = []
    for i, r in zip(moving.tolist(), roots):
        stops = [0.0, *r.tolist(), 1.0]
        for k in range(len(stops) - 1):
            part_seg.append(i)
            part_a.append(stops[k])
            part_b.append(stops[k + 1])
    seg = np.array(part_seg, dtype=np.int64)
    aw = np.array(part_a)
    bw = np.array(part_b)
    if seg.size:
        f = Speed(terms, seg)
        value, error = f.integrate(aw, bw)
        lengths = value / scales[seg]
        av, av1, av2 = f.derivatives(aw)
        bv, bv1, bv2 = f.derivatives(bw)
    else:
        value = error = lengths = av = av1 = av2 = bv = bv1 = bv2 = np.empty(0)
    # The tolerance: a plain sum of the parts' lengths, segment by segment, part by part.
    total = 0.0
    for x in lengths.tolist():
        total += x
    tolerance = max(INVERSE_TOLERANCE * total, MIN_INVERSE_TOLERANCE)

    leaves_part: list[np.ndarray] = []
    leaves_w: list[np.ndarray] = []
    leaves_len: list[np.ndarray] = []
    leaves_inv: list[np.ndarray] = []
    part = np.arange(seg.size, dtype=np.int64)
    depth = 0
    inv_scales = 1 / scales
    while seg.size:
        f = Speed(terms, seg)
        tol = tolerance * scales[seg]
        m = 0.5 * (aw + bw)
        deeper = (m > aw) & (m < bw) if depth < MAX_DEPTH else np.zeros(seg.size, dtype=bool)
        unresolved = (error > QUADRATURE_TOLERANCE * value) & (error > f.noise(aw, bw))
        smooth = np.minimum(av, bv) * SPEED_RATIO >= np.maximum(av, bv)
        split = deeper & (unresolved | (~smooth & (value > tol)))
        rest = np.nonzero(~split)[0]
        if rest.size:
            inv = _inverse_interpolant(
                aw[rest], av[rest], av1[rest], av2[rest], bw[rest], bv[rest], bv1[rest], bv2[rest], value[rest]
            )
            check = deeper[rest] & (value[rest] > 0)
            keep = np.ones(rest.size, dtype=bool)
            ci = np.nonzero(check)[0]
            if ci.size:
                rows = rest[ci]
                failed = _misses(terms, seg[rows], inv[ci], aw[rows], bw[rows], value[rows], tol[rows])
                # pieces.ts: a piece shorter than the tolerance takes a straight line instead.
                line = failed & (value[rows] <= tol[rows])
                if line.any():
                    li = ci[line]
                    d = bw[rest[li]] - aw[rest[li]]
                    z = np.zeros(d.shape)
                    inv[li] = np.stack(_unit_septic(aw[rest[li]], d, z, z, bw[rest[li]], d, z, z), axis=1)
                    failed = failed & ~line
                keep[ci[failed]] = False
                split[rows[failed]] = True
            kept = rest[keep]
            if kept.size:
                leaves_part.append(part[kept])
                leaves_w.append(aw[kept])
                leaves_len.append(value[kept] * inv_scales[seg[kept]])
                leaves_inv.append(inv[keep])
        si = np.nonzero(split)[0]
        if si.size == 0:
            break
        # Halve: the midpoint's end, and both halves' Kronrod values.
        s_seg = seg[si]
        mid = m[si]
        a_w, b_w = aw[si], bw[si]
        seg = np.concatenate([s_seg, s_seg])
        f2 = Speed(terms, seg)
        ends = np.concatenate([a_w, mid, b_w])
        value, error = f2.integrate(ends[: 2 * si.size], ends[si.size :])
        mv, mv1, mv2 = Speed(terms, s_seg).derivatives(mid)
        part = np.concatenate([part[si], part[si]])
        aw = ends[: 2 * si.size]
        bw = ends[si.size :]
        av = np.concatenate([av[si], mv])
        av1 = np.concatenate([av1[si], mv1])
        av2 = np.concatenate([av2[si], mv2])
        bv = np.concatenate([mv, bv[si]])
        bv1 = np.concatenate([mv1, bv1[si]])
        bv2 = np.concatenate([mv2, bv2[si]])
        depth += 1

    # Assemble: the pieces in the TypeScript's order (segment, part, then w), still segments as one
    # piece of length 0.
    n_parts = len(part_seg)
    part_segment = np.array(part_seg, dtype=np.int64)
    if leaves_part:
        lp = np.concatenate(leaves_part)
        lw = np.concatenate(leaves_w)
        ll = np.concatenate(leaves_len)
        li = np.concatenate(leaves_inv)
        lseg = part_segment[lp]
    else:
        lp = np.empty(0, dtype=np.int64)
        lw = ll = np.empty(0)
        li = np.empty((0, 8))
        lseg = np.empty(0, dtype=np.int64)
    still_idx = np.nonzero(still)[0]
    if still_idx.size:
        lseg = np.concatenate([lseg, still_idx])
        lp = np.concatenate([lp, np.full(still_idx.size, -1)])
        lw = np.concatenate([lw, np.zeros(still_idx.size)])
        ll = np.concatenate([ll, np.zeros(still_idx.size)])
        li = np.concatenate([li, np.zeros((still_idx.size, 8))])
    order = np.lexsort((lw, lp, lseg))
    lseg = lseg[order]
    piece_length = ll[order]
    inverse = li[order]
    count = piece_length.shape[0]
    first_piece = np.searchsorted(lseg, np.arange(n + 1), side="left").astype(np.int64)
    del n_parts

    # The starts: Neumaier's compensated prefix sums, in order.
    starts = np.empty(count + 1)
    s = 0.0
    carry = 0.0
    st = starts
    k = 0
    for x in piece_length.tolist():
        st[k] = s + carry
        t = s + x
        if abs(s) >= abs(x):
            carry += (s - t) + x
        else:
            carry += (x - t) + s
        s = t
        k += 1
    length = s + carry
    starts[count] = math.inf
    with np.errstate(divide="ignore"):
        inv_length = np.where(piece_length > 0, 1 / np.where(piece_length > 0, piece_length, 1), 0.0)
    grid = _build_grid(starts, count, length)
    return ArcTable(
        length=length,
        first_piece=first_piece,
        piece_length=piece_length,
        starts=starts,
        inv_length=inv_length,
        segment=lseg,
        inverse=inverse,
        grid=grid,
        inverse_tolerance=tolerance,
    )


def _build_grid(starts: np.ndarray, count: int, length: float) -> np.ndarray:
    cells = max(1, count)
    last = count - 1
    scale = cells / length if length > 0 else 0.0
    body = starts[1:count]  # starts[k + 1] for k = 0 … last − 1
    if length > 0 and (body.size < 2 or bool(np.all(body[1:] >= body[:-1]))):
        s = np.arange(cells, dtype=np.float64) / scale
        k = np.searchsorted(body, s, side="right")
        return np.minimum(k, max(last, 0)).astype(np.int64)
    grid = np.zeros(cells, dtype=np.int64)
    k = 0
    for c in range(cells):
        s = c / scale if scale != 0 else (math.nan if c == 0 else math.inf)
        while k < last and starts[k + 1] <= s:
            k += 1
        grid[c] = k
    return grid
