"""SVG output (src/core/export/svg.ts, flatten.ts, metadata.ts): the loop as a standalone SVG,
as the app's Export SVG writes it, and the file metadata (the share link and the JSON)."""

from __future__ import annotations

import math
import re
from typing import Any, Optional

import numpy as np

from ._jsnum import js_string, rounded_number, show
from .contour import Contour
from .params import LIMITS

__all__ = ["flatten_contour", "to_svg", "file_metadata", "svg_metadata", "link_comment"]

DECIMALS = 3
ROUNDING = 0.5e-3 * math.sqrt(2)  # Math.SQRT2 is the double nearest √2, as math.sqrt(2) is
MAX_DEPTH = 40
# svgParts.ts's COLOR with JavaScript's \s (Python's \s also takes U+001C…U+001F and U+0085, not
# U+FEFF); read with fullmatch, since Python's $ also matches before a final "\n".
_JS_SPACE = "\t\n\v\f\r \u00a0\u1680\u2000-\u200a\u2028\u2029\u202f\u205f\u3000\ufeff"
_COLOR = re.compile(f"(#[0-9a-fA-F]{{3,8}}|[a-zA-Z]{{1,20}}|(rgb|hsl)a?\\([0-9.,%{_JS_SPACE}]{{1,40}}\\))")
META_NAMESPACE = "urn:quintic-loops:metadata:1"
COMMENT_PREFIX = "# quintic-loops: "


def _second_bound(c: list[float], m: float, r: float) -> float:
    c2, c3, c4, c5 = c[2], c[3], c[4], c[5]
    d2 = 2 * c2 + m * (6 * c3 + m * (12 * c4 + (m * 20) * c5))
    d3 = 6 * c3 + m * (24 * c4 + (m * 60) * c5)
    d4 = 24 * c4 + (m * 120) * c5
    d5 = 120 * c5
    return abs(d2) + r * (abs(d3) + r * (abs(d4) / 2 + r * (abs(d5) / 6)))


def _q(c: list[float], w: float) -> float:
    return c[0] + w * (c[1] + w * (c[2] + w * (c[3] + w * (c[4] + w * c[5]))))


def flatten_contour(contour: Contour, tolerance: float, max_points: int = 4_000_000) -> tuple[np.ndarray, np.ndarray]:
    """A closed polyline within ``tolerance`` of the curve: (xy (count, 2), t (count,)); the last
    point repeats the first (flatten.ts's flattenContour)."""
    if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float)):
        raise TypeError(f"tolerance must be a positive number of world units, got {show(tolerance)}")
    if not (tolerance > 0) or not math.isfinite(tolerance):
        raise ValueError(f"tolerance must be a positive number of world units, got {show(tolerance)}")
    T = contour.step_size
    limit = 8 * tolerance
    xs: list[float] = []
    ys: list[float] = []
    ts: list[float] = []
    for i, row in enumerate(contour.coefficients.tolist()):
        cx, cy = row[0:6], row[6:12]
        if i == 0:
            xs.append(_q(cx, 0.0))
            ys.append(_q(cy, 0.0))
            ts.append(0.0)
        stack = [(0.0, 1.0, 0)]
        while stack:
            a, b, depth = stack.pop()
            h = b - a
            m = 0.5 * (a + b)
            bx = _second_bound(cx, m, 0.5 * h)
            by = _second_bound(cy, m, 0.5 * h)
            if (h * h) * math.sqrt(bx * bx + by * by) <= limit or depth >= MAX_DEPTH:
                if len(xs) >= max_points:
                    raise ValueError(
                        f"the contour needs more than {max_points} points at tolerance {js_string(tolerance)}; "
                        "use a larger tolerance"
                    )
                xs.append(_q(cx, b))
                ys.append(_q(cy, b))
                ts.append((i + b) * T)
                continue
            stack.append((m, b, depth + 1))
            stack.append((a, m, depth + 1))
    return np.column_stack([np.array(xs), np.array(ys)]), np.array(ts)


def is_css_colour(value: Any) -> bool:
    """svgParts.ts's test: a CSS colour that cannot break out of an attribute."""
    return isinstance(value, str) and _COLOR.fullmatch(value) is not None


def _colour(name: str, value: Optional[str], fallback: str) -> str:
    if value is None:
        return fallback
    if not is_css_colour(value):
        raise TypeError(f'{name} must be a CSS colour such as "#1d4ed8" or "black", got {show(value)}')
    return value


def escape_xml_text(text: str) -> str:
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return text.replace("\ufffe", "\\ufffe").replace("\uffff", "\\uffff")


def file_metadata(result: Any, *, retime: Any = None) -> dict[str, Optional[str]]:
    """fileMetadata(result, undefined, { retime }): the loop's link (the query alone, "?…") and its
    JSON, a track's keys and the retimed lap's limits (``retime``: a SpeedProfile) in both."""
    from .codec import to_query
    from .export import _track_part, to_json

    json_text = to_json(result, retime=retime)
    linkable = not result.edited or result.contour.via_point_count <= LIMITS.max_link_via_points
    if not linkable:
        return {"link": None, "json": json_text}
    track = _track_part(result)
    query = to_query(
        result.params,
        result.seed,
        result.contour.via_array if result.edited else None,
        track=None if track is None else track[0],
        retime=None if retime is None else retime.limits,
    )
    return {"link": f"?{query}", "json": json_text}


def svg_metadata(metadata: dict[str, Optional[str]]) -> str:
    link = metadata.get("link")
    part = "" if link is None else f"<ql:link>{escape_xml_text(link)}</ql:link>\n"
    return f'<metadata xmlns:ql="{META_NAMESPACE}">\n{part}<ql:json>{escape_xml_text(metadata["json"] or "")}</ql:json>\n</metadata>'


def link_comment(metadata: dict[str, Optional[str]]) -> Optional[str]:
    link = metadata.get("link")
    return None if link is None else f"{COMMENT_PREFIX}{link}\n"


def to_svg(
    contour: Contour,
    *,
    tolerance: float = 0.05,
    show_via_points: bool = False,
    random_points: Any = None,
    stroke: Optional[str] = None,
    background: Optional[str] = None,
    width: float = 800,
    metadata: Optional[dict[str, Optional[str]]] = None,
) -> str:
    """The contour as a standalone SVG document, y pointing up as in the seed's figures (the
    core's toSVG without ``size``; plotter pages are not ported yet)."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float)):
        raise TypeError(f"tolerance must be a number of world units, got {show(tolerance)}")
    if not (tolerance > ROUNDING * 2) or not math.isfinite(tolerance):
        raise ValueError(f"tolerance must be a number of world units above {js_string(ROUNDING * 2)}, got {show(tolerance)}")
    if isinstance(width, bool) or not isinstance(width, (int, float)):
        raise TypeError(f"width must be a number from 16 to 16384, got {show(width)}")
    if not (16 <= width <= 16384):
        raise ValueError(f"width must be a number from 16 to 16384, got {show(width)}")
    stroke = _colour("stroke", stroke, "#1d4ed8")
    background = _colour("background", background, "white")
    xy, _ = flatten_contour(contour, tolerance - ROUNDING)
    b = contour.bounds
    size = max(b["max_x"] - b["min_x"], b["max_y"] - b["min_y"]) or 1
    margin = 0.05 * size
    x0 = b["min_x"] - margin
    y0 = -(b["max_y"] + margin)
    w = (b["max_x"] - b["min_x"]) + 2 * margin
    h = (b["max_y"] - b["min_y"]) + 2 * margin

    def f(v: float) -> str:
        return rounded_number(v, DECIMALS)

    dot = 0.006 * size
    path = "".join(f"{'M' if k == 0 else 'L'}{f(x)} {f(-y)}" for k, (x, y) in enumerate(xy.tolist()))
    parts = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{js_string(width)}" height="{rounded_number((width * h) / w, 1)}" viewBox="{f(x0)} {f(y0)} {f(w)} {f(h)}">',
        f"<title>Quintic loop: {contour.via_point_count} via points, length {rounded_number(contour.length, 3)}</title>",
    ]
    if metadata is not None:
        parts.append(svg_metadata(metadata))
    parts += [
        f'<rect x="{f(x0)}" y="{f(y0)}" width="{f(w)}" height="{f(h)}" fill="{background}"/>',
        f'<path d="{path}Z" fill="none" stroke="{stroke}" stroke-width="2" vector-effect="non-scaling-stroke" stroke-linejoin="round"/>',
    ]
    if show_via_points:
        parts.append('<g fill="#111827">')
        for x, y in contour.via_array[:, 0:2].tolist():
            parts.append(f'<circle cx="{f(x)}" cy="{f(-y)}" r="{f(dot)}"/>')
        parts.append("</g>")
    pts = np.empty((0, 2)) if random_points is None else np.asarray(random_points, dtype=np.float64)[:, 0:2]
    if pts.shape[0] > 0:
        parts.append('<g fill="#dc2626">')
        for x, y in pts.tolist():
            parts.append(f'<circle cx="{f(x)}" cy="{f(-y)}" r="{f(dot)}"/>')
        parts.append("</g>")
    parts.append("</svg>")
    return "\n".join(parts) + "\n"
