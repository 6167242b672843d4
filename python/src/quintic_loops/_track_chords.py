"""The shortest double-normal chord's lower bound (src/core/track/chords.ts), vectorised.

The core decides its cells depth first; here each depth is one numpy pass over every live cell,
with the same operations in the same order per cell, so every leaf has the core's bits. The
bound without an early stop is the least leaf, whatever the order; with one (``stop_below``), the
core returns the first leaf in its own depth-first order that falls below it: each leaf carries
its rank in that order (its pair's index, then 2p + q at each cut) to pick the same one.
"""

from __future__ import annotations

import math

import numpy as np

from .contour import Contour, _quintic, _slope

__all__ = ["shortest_double_normal", "sample_at"]

MAX_DEPTH = 8
HALF_PI = 1.5707963267948966
#: Top-level pairs decided per numpy pass (bounds the memory of a pass).
CHUNK = 1 << 16


def sample_at(contour: Contour, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """chords.ts's sampleAt for each s: x, y and the unit tangent at arc length s."""
    seg, w = contour._locate(s)
    t = contour._time_of(seg, w)
    seg, w = contour._locate_time(t)
    c = contour.coefficients[seg]
    k = 1 / contour.step_size
    vx = _slope(c[:, 0:6], w) * k
    vy = _slope(c[:, 6:12], w) * k
    length = np.sqrt(vx * vx + vy * vy)
    return _quintic(c[:, 0:6], w), _quintic(c[:, 6:12], w), vx / length, vy / length


def shortest_double_normal(contour: Contour, kmax: float, h: float, target: float, stop_below: float = -math.inf) -> float:
    """chords.ts's shortestDoubleNormal(...).bound."""
    L = contour.length
    N = max(16, math.ceil(L / h))
    step = L / N
    gx, gy, gtx, gty = sample_at(contour, np.arange(N, dtype=np.float64) * step)
    separation = HALF_PI / kmax if kmax > 0 else math.inf
    ii, jj = np.triu_indices(N, 1)
    diff = jj - ii
    gap = np.minimum(diff, N - diff) * step
    keep = ~(gap + step < separation)
    ii, jj = ii[keep], jj[keep]
    best = math.inf
    with np.errstate(all="ignore"):
        for lo in range(0, ii.shape[0], CHUNK):
            i = ii[lo : lo + CHUNK]
            j = jj[lo : lo + CHUNK]
            cells = (
                i * step, j * step, gx[i], gy[i], gtx[i], gty[i], gx[j], gy[j], gtx[j], gty[j],
                i.astype(np.int64) * N + j,
            )
            lows, keys = _decide(contour, L, kmax, separation, target, step, cells)
            if lows.size == 0:
                continue
            below = lows < stop_below
            if below.any():
                return float(lows[below][np.argmin(keys[below])])
            fine = lows[~np.isnan(lows)]
            if fine.size:
                best = min(best, float(fine.min()))
    return best


def _decide(contour: Contour, L: float, kmax: float, separation: float, target: float, size: float, cells: tuple) -> tuple[np.ndarray, np.ndarray]:
    s, t, ax, ay, atx, aty, bx, by, btx, bty, key = cells
    for depth in range(MAX_DEPTH + 1):
        apart = t - s
        live = ~((apart + size < separation) | (apart - size > L - separation))
        dx = ax - bx
        dy = ay - by
        d = np.sqrt(dx * dx + dy * dy)
        live &= ~(d - 2 * size > target)
        f1 = dx * atx + dy * aty
        f2 = dx * btx + dy * bty
        reach = (2 + kmax * (d + 2 * size)) * size * (1 + 1e-9) + 1e-12 * L
        live &= ~((np.abs(f1) > reach) | (np.abs(f2) > reach))
        idx = np.nonzero(live)[0]
        if depth >= MAX_DEPTH:
            low = np.maximum(0.0, d[idx] - 2 * size)
            ok = ~np.isnan(low)
            return low[ok], key[idx][ok]
        if idx.size == 0:
            return np.empty(0), np.empty(0, dtype=np.int64)
        s, t, key = s[idx], t[idx], key[idx]
        half = 0.5 * size
        sh = s + half
        th = t + half
        m = s.shape[0]
        both = sample_at(contour, np.concatenate([s, sh, t, th]))
        a0, a1, b0, b1 = ([v[r * m : (r + 1) * m] for v in both] for r in range(4))
        # children in the core's order: (p, q) = (0, 0), (0, 1), (1, 0), (1, 1)
        order = ((0, 0), (0, 1), (1, 0), (1, 1))
        s = np.concatenate([s if p == 0 else sh for p, _ in order])
        t = np.concatenate([t if q == 0 else th for _, q in order])
        a = [np.concatenate([(a0 if p == 0 else a1)[m] for p, _ in order]) for m in range(4)]
        b = [np.concatenate([(b0 if q == 0 else b1)[m] for _, q in order]) for m in range(4)]
        ax, ay, atx, aty = a
        bx, by, btx, bty = b
        key = np.concatenate([key * 4 + (2 * p + q) for p, q in order])
        size = half
    raise AssertionError("unreachable")
