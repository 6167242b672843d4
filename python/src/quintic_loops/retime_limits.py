"""The retiming limits (docs/format.md's Retiming, v1 extension) and their share-link keys
``vmax``, ``alat``, ``along``, ``adec``, ``grip``: src/core/retime/limits.ts and
src/core/codec/retimeQuery.ts, with their sentences.

Limits are a dict ``{"vmax": …, "alat": …, "along": …, "adec": …, "grip": "box" | "ellipse"}``,
vmax required, every other key optional; each number from 1e-9 to 1e9.
"""

from __future__ import annotations

import math
from typing import Any, Mapping, Optional

from ._jsnum import js_string, show

__all__ = [
    "RETIME_MIN",
    "RETIME_MAX",
    "RETIME_NUMBER_KEYS",
    "RETIME_KEYS",
    "check_retime_limits",
    "given_limits",
    "retime_value_problem",
    "grip_problem",
    "write_retime_query",
    "read_retime_query",
]

RETIME_MIN = 1e-9
RETIME_MAX = 1e9
#: The numeric keys in docs/format.md's order.
RETIME_NUMBER_KEYS = ("vmax", "alat", "along", "adec")
#: The share link's retiming keys, in docs/format.md's order.
RETIME_KEYS = (*RETIME_NUMBER_KEYS, "grip")

_RANGE = f"a number from {js_string(RETIME_MIN)} to {js_string(RETIME_MAX)}"
_MEANING = {
    "vmax": "top speed",
    "alat": "lateral acceleration limit",
    "along": "forward acceleration limit",
    "adec": "braking limit",
}


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def retime_value_problem(key: str, value: Any) -> Optional[str]:
    """Why ``value`` is not a valid limit ``key``, in one sentence; None when it is valid."""
    if _is_number(value) and RETIME_MIN <= value <= RETIME_MAX:
        return None
    got = js_string(float(value)) if _is_number(value) else show(value)
    return f"{key} ({_MEANING[key]}) must be {_RANGE}, got {got}"


def grip_problem(grip: Any, alat: Any, along: Any) -> Optional[str]:
    """Why the grip is refused, or None."""
    if grip is not None and grip != "box" and grip != "ellipse":
        return f'grip must be "box" or "ellipse", got {show(grip)}'
    if grip == "ellipse" and (alat is None or along is None):
        missing = [k for k, v in (("alat", alat), ("along", along)) if v is None]
        them = "them" if len(missing) > 1 else "it"
        return (
            f"grip=ellipse needs both alat and along (the ellipse's axes); {' and '.join(missing)} missing: "
            f"give {them} or use grip=box"
        )
    return None


def check_retime_limits(limits: Any) -> dict[str, Any]:
    """The limits checked and completed (limits.ts's checkRetimeLimits): every key present, ``inf``
    standing for "none", adec defaulting to along, grip to "box".

    Raises TypeError or ValueError with a sentence naming the value and what is allowed."""
    if not isinstance(limits, Mapping):
        raise TypeError(f"limits must be a dict {{ vmax, alat?, along?, adec?, grip? }}, got {show(limits)}")
    if limits.get("vmax") is None:
        raise TypeError(f"limits.vmax (top speed) is required: {_RANGE}")
    for key in RETIME_NUMBER_KEYS:
        if key != "vmax" and limits.get(key) is None:
            continue
        problem = retime_value_problem(key, limits[key])
        if problem is not None:
            raise ValueError(problem) if _is_number(limits[key]) else TypeError(problem)
    problem = grip_problem(limits.get("grip"), limits.get("alat"), limits.get("along"))
    if problem is not None:
        raise TypeError(problem)
    along = float(limits["along"]) if limits.get("along") is not None else math.inf
    return {
        "vmax": float(limits["vmax"]),
        "alat": float(limits["alat"]) if limits.get("alat") is not None else math.inf,
        "along": along,
        "adec": float(limits["adec"]) if limits.get("adec") is not None else along,
        "grip": limits.get("grip") or "box",
    }


def given_limits(checked: Mapping[str, Any]) -> dict[str, Any]:
    """Checked limits as given (no inf), for a JSON export or a link: the keys that are set."""
    out: dict[str, Any] = {"vmax": checked["vmax"]}
    if checked["alat"] < math.inf:
        out["alat"] = checked["alat"]
    if checked["along"] < math.inf:
        out["along"] = checked["along"]
    if checked["adec"] < math.inf and checked["adec"] != checked["along"]:
        out["adec"] = checked["adec"]
    if checked["grip"] == "ellipse":
        out["grip"] = "ellipse"
    return out


def write_retime_query(limits: Optional[Mapping[str, Any]]) -> str:
    """The retiming keys of the limits, as a query part without a leading "&" ("" for None):
    the keys that differ from their defaults, each number as JavaScript's String(number)."""
    if limits is None:
        return ""
    given = given_limits(check_retime_limits(limits))
    parts = [f"{key}={js_string(given[key])}" for key in RETIME_NUMBER_KEYS if key in given]
    if given.get("grip") == "ellipse":
        parts.append("grip=ellipse")
    return "&".join(parts)


def read_retime_query(texts: Mapping[str, str], problems: list[str]) -> Optional[dict[str, Any]]:
    """The limits a link's retiming keys say, or None (no retiming); ``texts`` holds each key's
    first value as it came. Never raises: each key corrected or ignored appends a sentence."""
    from .codec import is_decimal, js_trim  # codec imports this module: imported late, when first read

    if not any(k in RETIME_KEYS for k in texts):
        return None
    values: dict[str, float] = {}
    for key in RETIME_NUMBER_KEYS:
        text = texts.get(key)
        if text is None:
            continue
        trimmed = js_trim(text)
        what = "the loop keeps its own timing" if key == "vmax" else f"no {key}"
        value: Any = float(trimmed) if is_decimal(trimmed) else trimmed
        problem = retime_value_problem(key, value)
        if problem is not None:
            problems.append(f"{problem}; ignored, {what}")
        else:
            values[key] = value
    grip_text = texts.get("grip")
    if "vmax" not in values:
        others = [k for k in RETIME_KEYS if k != "vmax" and k in texts and (k == "grip" or k in values)]
        if others:
            why = "vmax is not valid" if "vmax" in texts else "vmax is absent"
            problems.append(f"{', '.join(others)} ignored: retiming applies only with a top speed vmax, and {why}")
        return None
    limits: dict[str, Any] = {"vmax": values["vmax"]}
    for key in ("alat", "along", "adec"):
        if key in values:
            limits[key] = values[key]
    if grip_text is not None:
        grip = js_trim(grip_text)
        problem = grip_problem(grip, limits.get("alat"), limits.get("along"))
        if problem is not None:
            problems.append(f"{problem}; using grip=box")
        elif grip == "ellipse":
            limits["grip"] = "ellipse"
    return limits
