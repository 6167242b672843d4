"""Points at many arc lengths at once: arcLength/batch.ts's loop, vectorised in blocks.

The arithmetic per sample is table.ts's single look-up (find, inverseAt, both quintics), in its
order, so every point is the TypeScript's to the bit. What makes it fast in numpy:

- blocks of ``BLOCK`` samples, so every temporary stays in cache (and is reused, no allocation
  per block);
- the table's columns laid out by piece (each piece's start, 1/length, q0…q7 and its segment's
  X0…X5, Y0…Y5 as contiguous arrays), so every gather is one ``np.take(..., mode="clip")`` with
  a preallocated ``out`` (the default mode buffers its output);
- the grid's scan past the cell's first piece done only for the samples that need it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["LengthSampler", "BLOCK"]

#: Samples a block: 32 768 doubles (256 kB) a temporary.
BLOCK = 1 << 15


class LengthSampler:
    """A table's look-up columns, laid out by piece, for :meth:`points`."""

    __slots__ = ("length", "scale", "grid", "next_start", "start", "inv_length", "q", "cx", "cy")

    def __init__(self, table, coef: np.ndarray) -> None:  # type: ignore[no-untyped-def]
        self.length = float(table.length)
        cells = int(table.grid.shape[0])
        # gridScale as find() computes it: cells / L.
        self.scale = cells / self.length
        # One cell more, a copy of the last: s·scale for s < L rounds to at most `cells`, where
        # find() clamps to the last cell; so no clamp per sample.
        grid = np.asarray(table.grid, dtype=np.intp)
        self.grid = np.append(grid, grid[-1])
        self.next_start = np.ascontiguousarray(table.starts[1:])  # piece k + 1's start (∞ at the end)
        self.start = np.ascontiguousarray(table.starts[:-1])
        self.inv_length = np.ascontiguousarray(table.inv_length)
        self.q = [np.ascontiguousarray(table.inverse[:, j]) for j in range(8)]
        by_piece = coef[table.segment]
        self.cx = [np.ascontiguousarray(by_piece[:, j]) for j in range(6)]
        self.cy = [np.ascontiguousarray(by_piece[:, 6 + j]) for j in range(6)]

    def points(self, s: np.ndarray, wrap) -> np.ndarray:  # type: ignore[no-untyped-def]
        """(x, y) at each arc length in the flat float64 array ``s`` (any real; ``wrap`` takes an
        array modulo L as wrapModulo does), as an (N, 2) array."""
        n = s.shape[0]
        out = np.empty((n, 2))
        if n == 0:
            return out
        L = self.length
        b = min(BLOCK, n)
        kf = np.empty(b)
        k = np.empty(b, dtype=np.intp)
        x = np.empty(b)
        w = np.empty(b)
        t = np.empty(b)
        v = np.empty(b)
        step = np.empty(b, dtype=bool)
        grid, nxt, scale = self.grid, self.next_start, self.scale
        q = self.q
        for a in range(0, n, b):
            m = min(b, n - a)
            if m != b:
                kf, k, x, w, t, v, step = kf[:m], k[:m], x[:m], w[:m], t[:m], v[:m], step[:m]
            r = s[a : a + m]
            # wrapLength: s itself inside (0, L), else wrapModulo(s, L)
            if not (r.min() > 0 and r.max() < L):
                r = np.where((r > 0) & (r < L), r, wrap(r, L))
            # find: the cell floor(r · cells / L) (r ≥ 0, so truncation is the floor), its first
            # piece, then on while the next piece starts at or before r.
            np.multiply(r, scale, out=kf)
            k[...] = kf
            np.take(grid, k, out=k, mode="clip")
            np.take(nxt, k, out=t, mode="clip")
            np.less_equal(t, r, out=step)
            if step.any():
                idx = np.flatnonzero(step)
                kk = k[idx] + 1
                rr = r[idx]
                while True:
                    more = nxt[kk] <= rr
                    if not more.any():
                        break
                    sub = np.flatnonzero(more)
                    kk[sub] += 1
                    if 2 * sub.size < kk.size:
                        k[idx] = kk
                        idx, kk, rr = idx[sub], kk[sub], rr[sub]
                k[idx] = kk
            # inverseAt: x = (r − start) · (1 / length); w = q7; w = w·x + q6 … + q0; clamp
            np.take(self.start, k, out=x, mode="clip")
            np.subtract(r, x, out=x)
            np.take(self.inv_length, k, out=t, mode="clip")
            x *= t
            np.take(q[7], k, out=w, mode="clip")
            for j in range(6, -1, -1):
                w *= x
                np.take(q[j], k, out=t, mode="clip")
                w += t
            np.minimum(w, 1.0, out=w)
            np.maximum(w, 0.0, out=w)
            # quintic: c0 + w(c1 + w(c2 + w(c3 + w(c4 + w c5)))), from the inside out
            for axis, c in ((0, self.cx), (1, self.cy)):
                np.take(c[5], k, out=v, mode="clip")
                for j in range(4, -1, -1):
                    v *= w
                    np.take(c[j], k, out=t, mode="clip")
                    v += t
                out[a : a + m, axis] = v
        return out
