"""Files written from a loop: the JSON export (json.ts), points and coefficient CSV (csv.ts,
coefficientTable.ts), byte for byte what the JavaScript core writes."""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from ._jsnum import js_string, js_stringify, json_quote, show
from .codec import to_query
from .contour import Contour
from .generate import Generated
from .params import LIMITS, PARAM_SPECS
from .retime import SpeedProfile

__all__ = ["to_json", "to_csv", "to_coefficient_csv", "COEFFICIENT_CSV_HEADER", "json_document"]

COEFFICIENT_CSV_HEADER = "segment,axis,t0,T,c0,c1,c2,c3,c4,c5"


def js_params(params: dict[str, float]) -> dict[str, float]:
    """The parameters under the core's names, in SPEC.md's order."""
    return {spec.js_name: params[spec.name] for spec in PARAM_SPECS}


def json_document(result: Generated) -> dict[str, Any]:
    """The export as a dict, keys in the core's order (what JSON.parse of to_json gives)."""
    if not isinstance(result, Generated):
        raise TypeError("to_json expects the result of generate(params, seed)")
    contour = result.contour
    edited = result.edited is True
    linkable = not edited or contour.via_point_count <= LIMITS.max_link_via_points
    segments = [contour.segment_coefficients(i) for i in range(contour.via_point_count)]
    b = contour.bounds
    doc: dict[str, Any] = {
        "format": "quintic-loops",
        "formatVersion": result.format_version,
        "seed": result.seed,
        "query": to_query(result.params, result.seed, contour.via_array if edited else None) if linkable else None,
    }
    if edited:
        doc["edited"] = True
    doc["params"] = js_params(dict(result.params))
    doc["viaPoints"] = contour.via_points
    doc["segments"] = segments
    doc["period"] = contour.period
    doc["length"] = contour.length
    doc["bounds"] = {"minX": b["min_x"], "minY": b["min_y"], "maxX": b["max_x"], "maxY": b["max_y"]}
    doc["randomPoints"] = result.random_point_dicts()
    return doc


def _objects(rows: list[list[float]], keys: tuple[str, ...], indent: str) -> str:
    """A JSON array of flat objects of numbers, as JSON.stringify(…, null, 2) lays it out."""
    if not rows:
        return "[]"
    inner = indent + "  "
    field = indent + "    "
    heads = [f'{field}"{k}": ' for k in keys]
    js = js_string
    parts = []
    for row in rows:
        parts.append(inner + "{\n" + ",\n".join(h + js(v) for h, v in zip(heads, row)) + "\n" + inner + "}")
    return "[\n" + ",\n".join(parts) + "\n" + indent + "]"


def _track_part(result: Generated) -> Optional[tuple[dict[str, float], list[str]]]:
    """trackPart.ts: a track's keys for the link and its ``track`` object's lines, or None."""
    track = getattr(result, "track", None)
    if track is None:
        return None
    keys: dict[str, float] = {"width": track.width, "gap": track.gap}
    if track.kmax is not None:
        keys["kmax"] = track.kmax
    js = js_string
    body = [f'    "{k}": {js(v)}' for k, v in keys.items()]
    # Hand-set via points are no draw: no attempts (docs/format.md).
    if result.edited is not True and track.attempts is not None:
        body.append(f'    "attempts": {js(track.attempts)}')
    s = track.start
    pose = ",\n".join(f'      "{k}": {js(getattr(s, k))}' for k in ("t", "s", "x", "y", "dx", "dy"))
    body.append('    "start": {\n' + pose + "\n    }")
    return keys, ['  "track": {\n' + ",\n".join(body) + "\n  }"]


def _retime_lines(profile: Any, contour: Contour) -> list[str]:
    """profile.ts's retimeRecord: the limits given, the grip spelled out, the lap time."""
    if not isinstance(profile, SpeedProfile) or profile.length != contour.length:
        raise TypeError(f"retime must be retime(contour, limits) of this loop, got {show(profile)}")
    record: dict[str, Any] = dict(profile.limits)
    record["grip"] = record.get("grip", "box")
    record["lapTime"] = profile.lap_time
    body = ",\n".join(f'    "{k}": {json_quote(v) if isinstance(v, str) else js_string(v)}' for k, v in record.items())
    return ['  "retime": {\n' + body + "\n  }"]


def to_json(result: Generated, *, retime: Optional[SpeedProfile] = None) -> str:
    """The whole generated state as the app's Export JSON, byte for byte (ending in a newline).
    A track (generate_track's result) adds its ``track`` object, and ``retime`` (retime(contour,
    limits) of this loop) the ``retime`` object; the link in ``query`` carries their keys."""
    if not isinstance(result, Generated):
        raise TypeError("to_json expects the result of generate(params, seed)")
    contour = result.contour
    edited = result.edited is True
    linkable = not edited or contour.via_point_count <= LIMITS.max_link_via_points
    track = _track_part(result)
    extra = [] if track is None else track[1]
    if retime is not None:
        extra = extra + _retime_lines(retime, contour)
    query = (
        to_query(
            result.params,
            result.seed,
            contour.via_array if edited else None,
            track=None if track is None else track[0],
            retime=None if retime is None else retime.limits,
        )
        if linkable
        else None
    )
    js = js_string
    lines = [
        "{",
        '  "format": "quintic-loops",',
        f'  "formatVersion": {js(result.format_version)},',
        f'  "seed": {json_quote(result.seed)},',
        f'  "query": {"null" if query is None else json_quote(query)},',
    ]
    if edited:
        lines.append('  "edited": true,')
    params = js_params(dict(result.params))
    lines.append('  "params": {')
    lines.append(",\n".join(f'    "{k}": {js(v)}' for k, v in params.items()))
    lines.append("  },")
    lines.append('  "viaPoints": ' + _objects(contour.via_array.tolist(), ("x", "y", "vx", "vy", "ax", "ay"), "  ") + ",")
    segs = []
    for i in range(contour.via_point_count):
        c = contour.segment_coefficients(i)
        x = ",\n".join("        " + js(v) for v in c["x"])
        y = ",\n".join("        " + js(v) for v in c["y"])
        segs.append('    {\n      "x": [\n' + x + '\n      ],\n      "y": [\n' + y + "\n      ]\n    }")
    lines.append('  "segments": [\n' + ",\n".join(segs) + "\n  ],")
    b = contour.bounds
    lines.append(f'  "period": {js(contour.period)},')
    lines.append(f'  "length": {js(contour.length)},')
    lines.append(
        '  "bounds": {\n'
        f'    "minX": {js(b["min_x"])},\n    "minY": {js(b["min_y"])},\n'
        f'    "maxX": {js(b["max_x"])},\n    "maxY": {js(b["max_y"])}\n'
        "  },"
    )
    lines.append('  "randomPoints": ' + _objects(result.random_points.tolist(), ("x", "y", "t", "s"), "  ") + ("," if extra else ""))
    if extra:
        lines.append(",\n".join(extra))
    lines.append("}")
    return "\n".join(lines) + "\n"


def to_csv(points: Any) -> str:
    """Points as CSV: the header "x,y,t,s" and one row a point (an (m, 4) array or dicts)."""
    if isinstance(points, np.ndarray):
        rows = points.tolist()
    elif isinstance(points, (list, tuple)):
        rows = [[p.get(k) for k in ("x", "y", "t", "s")] if isinstance(p, dict) else p for p in points]
    else:
        raise TypeError(f"points must be an array of x, y, t, s, got {show(points)}")
    lines = ["x,y,t,s"]
    for i, row in enumerate(rows):
        try:
            values = [float(v) for v in row]
        except (TypeError, ValueError):
            raise TypeError(f"points[{i}] must have finite numbers x, y, t and s, got {show(row)}") from None
        if len(values) != 4 or not all(v == v and abs(v) != float("inf") for v in values):
            raise TypeError(f"points[{i}] must have finite numbers x, y, t and s, got {show(row)}")
        lines.append(",".join(js_string(v) for v in values))
    return "\n".join(lines) + "\n"


def to_coefficient_csv(contour: Contour) -> str:
    """SPEC.md's coefficient table: two rows a segment (x then y), t0 = i·T, c0…c5 in local time."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    T = contour.step_size
    lines = [COEFFICIENT_CSV_HEADER]
    for i in range(contour.via_point_count):
        c = contour.segment_coefficients(i)
        times = f",{js_string(i * T)},{js_string(T)},"
        lines.append(f"{i},x{times}" + ",".join(js_string(v) for v in c["x"]))
        lines.append(f"{i},y{times}" + ",".join(js_string(v) for v in c["y"]))
    return "\n".join(lines) + "\n"
