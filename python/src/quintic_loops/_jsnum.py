"""Numbers and strings written as JavaScript writes them.

``js_string(v)`` is ECMAScript's ``Number::toString(v)`` (what ``String(v)`` and ``JSON.stringify``
give): the shortest decimal that reads back to the same double, laid out with JavaScript's rules
(``1e+21``, ``1.5e-7``, ``0.000001``, ``100``), not Python's ``repr`` (``1e+21``, ``1.5e-07``,
``1e-06``, ``100.0``). The digits are Python's shortest round-trip digits, which are the same
digits: both pick the fewest digits that round back, the nearest to the value among them.
"""

from __future__ import annotations

import math
from decimal import ROUND_HALF_UP, Decimal
from typing import Any

__all__ = ["js_string", "exact_number", "to_fixed", "rounded_number", "json_quote", "js_stringify", "show"]


def _digits(a: float) -> tuple[str, int]:
    """Shortest digits s and exponent n of a finite a > 0, with a = 0.s × 10^n."""
    text = repr(a)
    if "e" in text:
        mantissa, exp = text.split("e")
        e = int(exp)
    else:
        mantissa, e = text, 0
    if "." in mantissa:
        whole, frac = mantissa.split(".")
    else:
        whole, frac = mantissa, ""
    digits = whole + frac
    point = len(whole) + e
    stripped = digits.lstrip("0")
    point -= len(digits) - len(stripped)
    stripped = stripped.rstrip("0")
    return stripped, point


def js_string(v: float) -> str:
    """JavaScript's ``String(v)`` for a number (−0 gives "0")."""
    if 1e-4 <= v < 1e16 or -1e16 < v <= -1e-4:
        # repr writes these without an exponent, as JavaScript does: only its ".0" differs.
        text = repr(float(v))
        return text[:-2] if text[-2:] == ".0" else text
    v = float(v)
    if v != v:
        return "NaN"
    if v == math.inf:
        return "Infinity"
    if v == -math.inf:
        return "-Infinity"
    if v == 0:
        return "0"
    sign = "-" if v < 0 else ""
    s, n = _digits(-v if v < 0 else v)
    k = len(s)
    if k <= n <= 21:
        body = s + "0" * (n - k)
    elif 0 < n <= 21:
        body = s[:n] + "." + s[n:]
    elif -6 < n <= 0:
        body = "0." + "0" * (-n) + s
    else:
        e = n - 1
        exp = ("+" if e >= 0 else "-") + str(abs(e))
        body = (s if k == 1 else s[0] + "." + s[1:]) + "e" + exp
    return sign + body


def exact_number(v: float) -> str:
    """The core's exactNumber: String(v), −0 as "0"."""
    return js_string(v)


def to_fixed(v: float, decimals: int) -> str:
    """JavaScript's ``v.toFixed(decimals)``: the exact value rounded half away from zero."""
    v = float(v)
    if v != v:
        return "NaN"
    if abs(v) >= 1e21 or math.isinf(v):
        return js_string(v)
    d = Decimal(v)  # exact
    q = d.copy_abs().quantize(Decimal(1).scaleb(-decimals), rounding=ROUND_HALF_UP)
    text = f"{q:f}"
    if decimals > 0 and "." not in text:
        text += "." + "0" * decimals
    # JavaScript keeps the sign of a negative value even when it rounds to zero ("-0.000").
    return ("-" if v < 0 else "") + text


def rounded_number(v: float, decimals: int) -> str:
    """The core's roundedNumber: toFixed without trailing zeros, never "-0"."""
    text = to_fixed(v, decimals)
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


_ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\f": "\\f", "\n": "\\n", "\r": "\\r", "\t": "\\t"}


def json_quote(text: str) -> str:
    """JavaScript's ``JSON.stringify`` of a string (well-formed: lone surrogates as \\udxxx)."""
    out = ['"']
    for ch in text:
        code = ord(ch)
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif code < 0x20 or 0xD800 <= code <= 0xDFFF:
            out.append(f"\\u{code:04x}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def js_stringify(value: Any, indent: int = 0) -> str:
    """``JSON.stringify(value, null, indent)`` for None, bools, numbers, strings, lists and dicts."""
    parts: list[str] = []
    _write(value, indent, "", parts)
    return "".join(parts)


def _write(value: Any, indent: int, prefix: str, out: list[str]) -> None:
    if value is None:
        out.append("null")
    elif value is True:
        out.append("true")
    elif value is False:
        out.append("false")
    elif isinstance(value, str):
        out.append(json_quote(value))
    elif isinstance(value, (int, float)):
        f = float(value)
        out.append(js_string(f) if math.isfinite(f) else "null")
    elif isinstance(value, dict):
        if not value:
            out.append("{}")
            return
        inner = prefix + " " * indent
        out.append("{")
        first = True
        for key, item in value.items():
            if not first:
                out.append(",")
            first = False
            if indent:
                out.append("\n" + inner)
            out.append(json_quote(str(key)))
            out.append(": " if indent else ":")
            _write(item, indent, inner, out)
        if indent:
            out.append("\n" + prefix)
        out.append("}")
    elif isinstance(value, (list, tuple)):
        if not value:
            out.append("[]")
            return
        inner = prefix + " " * indent
        out.append("[")
        first = True
        for item in value:
            if not first:
                out.append(",")
            first = False
            if indent:
                out.append("\n" + inner)
            _write(item, indent, inner, out)
        if indent:
            out.append("\n" + prefix)
        out.append("]")
    else:
        # numpy scalars and the like
        try:
            f = float(value)
        except (TypeError, ValueError):
            raise TypeError(f"cannot write {type(value).__name__} as JSON") from None
        out.append(js_string(f) if math.isfinite(f) else "null")


def show(value: Any) -> str:
    """How a message shows a refused value: the core's show(), for Python values."""
    if isinstance(value, str):
        units = value.encode("utf-16-le", "surrogatepass")
        if len(units) > 80:
            cut = units[:80].decode("utf-16-le", "surrogatepass") + "…"
        else:
            cut = value
        return json_quote(cut)
    if value is None:
        return "None"
    if isinstance(value, bool):
        return "True" if value else "False"
    if isinstance(value, (int, float)):
        try:
            return js_string(float(value))
        except OverflowError:
            return str(value)
    if isinstance(value, (list, tuple)):
        return "a list" if isinstance(value, list) else "a tuple"
    if isinstance(value, dict):
        return "a dict"
    return f"a {type(value).__name__}"
