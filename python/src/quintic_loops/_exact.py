"""Error-free transformations (Dekker, Knuth, Shewchuk), as src/core/math/exact.ts computes them.

An expansion is a list of doubles whose exact sum is the value, smallest magnitude first. Python
floats are IEEE doubles with round-to-nearest, so every operation here gives JavaScript's bits.
"""

from __future__ import annotations

__all__ = [
    "two_sum",
    "two_product",
    "grow_expansion",
    "sum_expansion",
    "scale_terms",
    "to_double_double",
    "divide_double_double",
]

SPLITTER = 134217729.0  # 2^27 + 1


def two_sum(a: float, b: float) -> tuple[float, float]:
    hi = a + b
    bv = hi - a
    av = hi - bv
    return hi, (a - av) + (b - bv)


def two_product(a: float, b: float) -> tuple[float, float]:
    hi = a * b
    c = SPLITTER * a
    ahi = c - (c - a)
    alo = a - ahi
    c = SPLITTER * b
    bhi = c - (c - b)
    blo = b - bhi
    return hi, alo * blo - (((hi - ahi * bhi) - alo * bhi) - ahi * blo)


def grow_expansion(e: list[float], b: float) -> list[float]:
    out: list[float] = []
    q = b
    for x in e:
        hi = q + x
        bv = hi - q
        av = hi - bv
        lo = (q - av) + (x - bv)
        q = hi
        if lo != 0:
            out.append(lo)
    if q != 0:
        out.append(q)
    return out


def sum_expansion(terms: list[float]) -> list[float]:
    e: list[float] = []
    for t in terms:
        e = grow_expansion(e, t)
    return e


def scale_terms(e: list[float], b: float) -> list[float]:
    out: list[float] = []
    for x in e:
        hi, lo = two_product(x, b)
        out.append(hi)
        out.append(lo)
    return out


def to_double_double(e: list[float]) -> tuple[float, float]:
    hi = 0.0
    lo = 0.0
    for i in range(len(e) - 1, -1, -1):
        hi, l2 = two_sum(hi, e[i])
        lo += l2
    return two_sum(hi, lo)


def divide_double_double(nh: float, nl: float, dh: float, dl: float) -> float:
    q1 = nh / dh
    ph, pl = two_product(q1, dh)
    r = (((nh - ph) - pl) + nl) - q1 * dl
    return q1 + r / dh
