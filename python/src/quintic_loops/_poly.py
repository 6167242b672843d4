"""Polynomials as coefficient arrays, lowest degree first (src/core/math/polynomial.ts).

``roots_in_interval`` solves many polynomials at once: each one's sequence of operations is the
TypeScript's, element by element (numpy's elementwise + − × ÷ are IEEE's, as JavaScript's), and
an element that has finished is frozen while the others go on, so every root has the same bits.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["horner", "derivative", "multiply", "add", "roots_in_interval"]

EPSILON = 2.0**-52


def horner(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Horner's rule, row-wise: c is (P, degree + 1), x is (P,) or (P, K)."""
    deg = c.shape[1] - 1
    if x.ndim == 1:
        v = c[:, deg].copy()
        for k in range(deg - 1, -1, -1):
            v = v * x + c[:, k]
        return v
    v = np.repeat(c[:, deg : deg + 1], x.shape[1], axis=1)
    for k in range(deg - 1, -1, -1):
        v = v * x + c[:, k : k + 1]
    return v


def derivative(c: np.ndarray) -> np.ndarray:
    """k·c[k] for k ≥ 1, row-wise."""
    k = np.arange(1, c.shape[1], dtype=np.float64)
    return k * c[:, 1:]


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The product, row-wise, summed in the TypeScript's order (from +0, i outer, j inner)."""
    out = np.zeros((a.shape[0], a.shape[1] + b.shape[1] - 1), dtype=np.float64)
    for i in range(a.shape[1]):
        for j in range(b.shape[1]):
            out[:, i + j] += a[:, i] * b[:, j]
    return out


def add(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    out = np.zeros((a.shape[0], max(a.shape[1], b.shape[1])), dtype=np.float64)
    out[:, : a.shape[1]] += a
    out[:, : b.shape[1]] += b
    return out


def _bracketed_root(
    p: np.ndarray, dp: np.ndarray, lo: np.ndarray, hi: np.ndarray, flo: np.ndarray
) -> np.ndarray:
    """polynomial.ts's bracketedRoot for each row (p monotone on [lo, hi], changing sign)."""
    tolerance = 4 * EPSILON * np.maximum(np.abs(lo), np.abs(hi))
    lo = lo.copy()
    hi = hi.copy()
    x = 0.5 * (lo + hi)
    result = x.copy()
    active = np.arange(lo.shape[0])
    neg_flo = flo < 0
    for _ in range(200):
        if active.size == 0:
            break
        pa = p[active]
        xa = x[active]
        fx = horner(pa, xa)
        zero = fx == 0
        la = lo[active]
        ha = hi[active]
        same = (fx < 0) == neg_flo[active]
        la = np.where(same, xa, la)
        ha = np.where(same, ha, xa)
        nxt = xa - fx / horner(dp[active], xa)
        step = np.where((nxt > la) & (nxt < ha), nxt, 0.5 * (la + ha)) 
        tol = tolerance[active]
        done = (np.abs(step - xa) <= tol) | (ha - la <= tol)
        value = np.where(zero, xa, step)
        finished = zero | done
        result[active[finished]] = value[finished]
        keep = ~finished
        lo[active] = la
        hi[active] = ha
        x[active] = step
        active = active[keep]
    if active.size:
        result[active] = x[active]
    return result


def _degree_of(c: np.ndarray) -> np.ndarray:
    """degreeOf for each row: the highest k > 0 with c[k] ≠ 0, else 0."""
    nz = c[:, 1:] != 0
    deg = np.zeros(c.shape[0], dtype=np.int64)
    any_nz = nz.any(axis=1)
    last = nz.shape[1] - np.argmax(nz[:, ::-1], axis=1)
    deg[any_nz] = last[any_nz]
    return deg


#: Below this many polynomials, plain Python floats are faster than numpy (the same bits).
SCALAR_BELOW = 24


def roots_in_interval(c: np.ndarray, lo: float, hi: float, vectorised: bool | None = None) -> list[np.ndarray]:
    """The real roots of each row of c strictly inside (lo, hi), ascending, as polynomial.ts's
    rootsInInterval finds them: one array a row."""
    P = c.shape[0]
    out: list[np.ndarray] = [np.empty(0)] * P
    if P == 0:
        return out
    if vectorised is False or (vectorised is None and P < SCALAR_BELOW):
        return [np.array(scalar_roots(row, lo, hi)) for row in c.tolist()]
    degrees = _degree_of(c)
    with np.errstate(all="ignore"):
        for deg in np.unique(degrees):
            deg = int(deg)
            rows = np.nonzero(degrees == deg)[0]
            if deg == 0:
                continue
            found = _roots_of_degree(c[rows, : deg + 1], deg, lo, hi)
            for r, roots in zip(rows.tolist(), found):
                out[r] = roots
    return out


def _roots_of_degree(c: np.ndarray, deg: int, lo: float, hi: float) -> list[np.ndarray]:
    P = c.shape[0]
    chain: list[np.ndarray] = [np.empty((P, 0))] * (deg + 1)
    chain[deg] = c
    for k in range(deg, 0, -1):
        chain[k - 1] = derivative(chain[k])
    r = -chain[1][:, 0] / chain[1][:, 1]
    inside = (r > lo) & (r < hi)
    # roots: (P, width) padded with NaN, counts (P,)
    roots = np.where(inside, r, np.nan)[:, None]
    counts = inside.astype(np.int64)
    for k in range(2, deg + 1):
        p = chain[k]
        width = roots.shape[1]
        # endpoints: lo, the roots, hi (then padding)
        E = np.full((P, width + 2), np.nan)
        E[:, 0] = lo
        E[:, 1 : width + 1] = roots
        E[np.arange(P), counts + 1] = hi
        fE = horner(p, E)
        a = E[:, :-1]
        b = E[:, 1:]
        fa = fE[:, :-1]
        fb = fE[:, 1:]
        valid = np.arange(width + 1)[None, :] <= counts[:, None]
        at_a = valid & (fa == 0) & (a > lo)
        bracket = valid & (fa != 0) & (fb != 0) & ((fa < 0) != (fb < 0))
        new = np.full(a.shape, np.nan)
        new[at_a] = a[at_a]
        if bracket.any():
            ri, ci = np.nonzero(bracket)
            new[ri, ci] = _bracketed_root(p[ri], chain[k - 1][ri], a[ri, ci], b[ri, ci], fa[ri, ci])
        has = at_a | bracket
        counts = has.sum(axis=1)
        w = int(counts.max()) if P else 0
        compact = np.full((P, max(w, 1)), np.nan)
        if w:
            # stable compaction of each row's roots, in interval order
            order = np.argsort(~has, axis=1, kind="stable")
            taken = np.take_along_axis(new, order, axis=1)[:, :w]
            compact[:, :w] = taken
        roots = compact
    return [roots[i, : counts[i]].copy() for i in range(P)]


# -- the same in plain Python floats (IEEE doubles): a port line for line ------------------------
def horner_list(c: list[float], deg: int, x: float) -> float:
    v = c[deg]
    for k in range(deg - 1, -1, -1):
        v = v * x + c[k]
    return v


def derivative_list(c: list[float]) -> list[float]:
    return [k * c[k] for k in range(1, len(c))]


def multiply_list(a: list[float], b: list[float]) -> list[float]:
    out = [0.0] * (len(a) + len(b) - 1)
    for i in range(len(a)):
        for j in range(len(b)):
            out[i + j] += a[i] * b[j]
    return out


def add_list(a: list[float], b: list[float]) -> list[float]:
    out = [0.0] * max(len(a), len(b))
    for i, v in enumerate(a):
        out[i] += v
    for i, v in enumerate(b):
        out[i] += v
    return out


def _make_bracketed(deg: int):  # type: ignore[no-untyped-def]
    """bracketedRoot for one degree, its two Horner forms written out (the same operations)."""
    p_names = ", ".join(f"p{k}" for k in range(deg + 1))
    d_names = ", ".join(f"d{k}" for k in range(deg))
    hp = f"p{deg}"
    for k in range(deg - 1, -1, -1):
        hp = f"({hp}) * x + p{k}"
    hd = f"d{deg - 1}"
    for k in range(deg - 2, -1, -1):
        hd = f"({hd}) * x + d{k}"
    src = f"""
def bracketed(p, dp, lo, hi, flo):
    {p_names}, = p
    {d_names}, = dp
    tolerance = FOUR_EPS * max(abs(lo), abs(hi))
    x = 0.5 * (lo + hi)
    neg = flo < 0
    for _ in range(200):
        fx = {hp}
        if fx == 0:
            return x
        if (fx < 0) == neg:
            lo = x
        else:
            hi = x
        d = {hd}
        if d != 0:
            nxt = x - fx / d
        else:
            nxt = _divide_by_zero(x, fx, d)
        step = nxt if (nxt > lo and nxt < hi) else 0.5 * (lo + hi)
        if abs(step - x) <= tolerance or hi - lo <= tolerance:
            return step
        x = step
    return x
"""
    scope = {"FOUR_EPS": 4 * EPSILON, "_divide_by_zero": _divide_by_zero}
    exec(src, scope)  # noqa: S102 - generated from the degree alone
    return scope["bracketed"]


def _divide_by_zero(x: float, fx: float, d: float) -> float:
    """x − fx / d for d = ±0, as JavaScript divides: ±Infinity or NaN."""
    if fx != fx:
        return math.nan
    q = math.copysign(math.inf, fx) * math.copysign(1.0, d)
    return x - q


_BRACKETED = {deg: _make_bracketed(deg) for deg in range(2, 16)}


def _scalar_bracketed(p: list[float], dp: list[float], deg: int, lo: float, hi: float, flo: float) -> float:
    return _BRACKETED[deg](p, dp, lo, hi, flo)


def scalar_roots(c: list[float], lo: float, hi: float) -> list[float]:
    """polynomial.ts's rootsInInterval for one polynomial, in Python floats."""
    deg = len(c) - 1
    while deg > 0 and c[deg] == 0:
        deg -= 1
    if deg == 0:
        return []
    chain: list[list[float]] = [[] for _ in range(deg + 1)]
    chain[deg] = [float(v) for v in c[: deg + 1]]
    for k in range(deg, 0, -1):
        ck = chain[k]
        chain[k - 1] = [j * ck[j] for j in range(1, k + 1)]
    roots: list[float] = []
    a1 = chain[1]
    try:
        r = -a1[0] / a1[1]
    except ZeroDivisionError:
        r = math.nan
    if r > lo and r < hi:
        roots.append(r)
    for k in range(2, deg + 1):
        p = chain[k]
        nxt: list[float] = []
        a = lo
        fa = horner_list(p, k, a)
        count = len(roots)
        for j in range(count + 1):
            b = roots[j] if j < count else hi
            fb = horner_list(p, k, b)
            if fa == 0:
                if a > lo:
                    nxt.append(a)
            elif fb != 0 and (fa < 0) != (fb < 0):
                nxt.append(_scalar_bracketed(p, chain[k - 1], k, a, b, fa))
            a = b
            fa = fb
        roots = nxt
    return roots
