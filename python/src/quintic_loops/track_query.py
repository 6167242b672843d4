"""docs/format.md's track keys in a share link (Tracks, v1 extension): ``track`` (the width w),
``gap`` (g, default 0) and ``kmax`` (a curvature cap), read as src/core/codec/trackQuery.ts reads
them, with its sentences: a bad value is ignored with a sentence naming it and its range; with a
track, n is 3 … 100 and w + g must be less than the bounds' smaller side, else no track.

A track is a dict ``{"width": w, "gap": g}`` plus ``"kmax"`` only when a cap is set.
"""

from __future__ import annotations

import math
from typing import Any, Mapping, Optional

from ._jsnum import js_string, show

__all__ = ["TRACK_KEYS", "read_track_query", "track_value_problem", "track_fit_problem", "write_track_query"]

#: The share link's track keys, in the order a link writes them.
TRACK_KEYS = ("track", "gap", "kmax")
_OPTION = {"track": "width", "gap": "gap", "kmax": "kmax"}
_KEY = {v: k for k, v in _OPTION.items()}
# option: (min, max, lower end excluded)
_RULES = {"width": (0, 100_000, True), "gap": (0, 100_000, False), "kmax": (0, 1_000_000, True)}
TRACK_VIA_POINTS = (3, 100)


def _range(option: str) -> str:
    lo, hi, is_open = _RULES[option]
    return f"{lo} {'<' if is_open else '≤'} {_KEY[option]} ≤ {hi}"


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def track_value_problem(option: str, value: Any, typed: Optional[str] = None) -> Optional[str]:
    """Why ``value`` cannot be the option (a sentence naming the key, value and range), or None."""
    lo, hi, is_open = _RULES[option]
    ok = _is_number(value) and math.isfinite(value) and (value > lo if is_open else value >= lo) and value <= hi
    if ok:
        return None
    got = typed if typed is not None else (js_string(float(value)) if _is_number(value) else show(value))
    what = "is out of range" if _is_number(value) and not math.isnan(value) else "is not a number"
    return f"{_KEY[option]}={got} {what} (allowed: {_range(option)})"


def write_track_query(track: Optional[Mapping[str, Any]]) -> str:
    """trackQuery.ts's writeTrackQuery: ``track=w`` then ``gap=g`` (when not 0) and ``kmax`` (when
    set); "" for None. ValueError / TypeError naming a key out of its range."""
    if track is None:
        return ""
    if not isinstance(track, Mapping):
        raise TypeError(f"a track must be a dict {{ width, gap?, kmax? }}, got {show(track)}")
    values = {"width": track.get("width"), "gap": track.get("gap", 0), "kmax": track.get("kmax")}
    for option, value in values.items():
        if option == "kmax" and value is None:
            continue
        problem = track_value_problem(option, value)
        if problem is not None:
            raise (TypeError if not _is_number(value) else ValueError)(problem)
    parts = [f"track={js_string(values['width'])}"]
    if values["gap"] != 0:
        parts.append(f"gap={js_string(values['gap'])}")
    if values["kmax"] is not None:
        parts.append(f"kmax={js_string(values['kmax'])}")
    return "&".join(parts)


def _read_value(key: str, text: str) -> tuple[Optional[float], Optional[str]]:
    from .codec import is_decimal, js_trim  # codec imports this module

    trimmed = js_trim(text)
    option = _OPTION[key]
    if trimmed == "":
        return None, f"{key} is empty (allowed: {_range(option)})"
    if is_decimal(trimmed):
        value = float(trimmed)
        problem = track_value_problem(option, value, show(trimmed)[1:-1])
    else:
        problem = track_value_problem(option, trimmed)
    if problem is not None:
        return None, problem
    return value, None


def track_fit_problem(params: Mapping[str, float], track: Mapping[str, float], has_via: bool = False) -> Optional[str]:
    """Why a track cannot be drawn with these parameters, before any attempt, or None."""
    if has_via:
        return None
    n = params["via_point_count"]
    lo, hi = TRACK_VIA_POINTS
    if n < lo or n > hi:
        return f"a track needs n from {lo} to {hi}, got n={js_string(n)}"
    side = min(params["max_x"] - params["min_x"], params["max_y"] - params["min_y"])
    if not (track["width"] + track["gap"] < side):
        return (
            f"a track of width {js_string(track['width'])} and gap {js_string(track['gap'])} cannot fit: "
            f"width + gap must be less than the smaller side of the bounds, {js_string(side)}"
        )
    return None


def read_track_query(
    texts: Mapping[str, str], params: Mapping[str, float], has_via: bool, problems: list[str]
) -> Optional[dict[str, float]]:
    """The track a link's keys say, or None (not a track); ``texts`` holds each track key's first
    value as it came. Never raises; each key ignored appends one sentence to ``problems``."""
    if not any(k in TRACK_KEYS for k in texts):
        return None
    values: dict[str, float] = {}
    for key in TRACK_KEYS:
        text = texts.get(key)
        if text is None:
            continue
        value, problem = _read_value(key, text)
        if problem is not None:
            what = "not a track" if key == "track" else "using gap=0" if key == "gap" else "no cap"
            problems.append(f"{problem}; ignored, {what}")
        else:
            values[key] = value  # type: ignore[assignment]
    if "track" not in values:
        others = [k for k in ("gap", "kmax") if k in values]
        if others:
            why = "track is not valid" if "track" in texts else "track is absent"
            problems.append(f"{', '.join(others)} ignored: they apply only to a track of width track, and {why}")
        return None
    track = {"width": values["track"], "gap": values.get("gap", 0.0)}
    if "kmax" in values:
        track["kmax"] = values["kmax"]
    fit = track_fit_problem(params, track, has_via)
    if fit is not None:
        problems.append(f"{fit}; track ignored, not a track")
        return None
    return track


def object_texts(value: Any, name: str, keys: tuple[str, ...], present: bool, problems: list[str]) -> dict[str, str]:
    """An export's ``track`` or ``retime`` object read by the link's rules (fromJSON.ts's
    objectTexts): each field as the text a link would carry."""
    texts: dict[str, str] = {}
    if not present:
        return texts
    if not isinstance(value, dict):
        from .codec import _js_show

        problems.append(f"{name} must be an object, got {_js_show(value)}; ignored")
        return texts
    for key in keys:
        v = value.get(key)
        if v is None:
            continue
        if isinstance(v, str):
            texts[key] = v
        elif _is_number(v):
            texts[key] = js_string(float(v))
        else:
            from .codec import _js_show

            problems.append(f"{name}.{key} must be a number, got {_js_show(v)}; ignored")
    return texts
