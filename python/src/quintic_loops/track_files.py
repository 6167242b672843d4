"""The files track tools read (src/core/trackFiles), with the core's bytes.

Signatures (each ``track`` is generate_track's result or hand_track's)::

    to_tum_csv(track, scale=None, ds=None) -> str
    to_track_svg(track, *, scale=None, size=None, orientation=None, margin=None, fit=None,
                 stroke_width=None, tolerance=None, stroke=None, layer=None) -> str
    to_ros_map(track, scale=None, resolution=None, border=None, image=None) -> tuple[bytes, str]
    hand_track(generated, width, gap=0, kmax=None) -> GeneratedTrack

An option left at None takes the core's default (JavaScript's ``undefined``). Bad options raise
TypeError or ValueError with the core's sentences, in the Python names (``stroke_width``).

>>> from quintic_loops import generate_track, to_tum_csv
>>> csv = to_tum_csv(generate_track({}, "misty-heron-42", width=20, gap=10), scale=0.1, ds=0.5)
>>> csv.splitlines()[0]
'# x_m,y_m,w_tr_right_m,w_tr_left_m'
"""

from __future__ import annotations

import dataclasses
import math
import unicodedata
from typing import Any, Mapping, Optional, Union

import numpy as np

from ._jsnum import exact_number, js_string, json_quote, rounded_number, show
from ._track_edges import track_edges
from ._track_raster import FREE, OCCUPIED, encode_grey_png, rasterise
from .contour import Contour
from .generate import Generated
from .svg import DECIMALS, ROUNDING, is_css_colour
from .track import GeneratedTrack, TrackInfo, _measure, check_track_options, track_start

__all__ = ["MAX_MAP_PIXELS", "hand_track", "to_ros_map", "to_track_svg", "to_tum_csv"]

TUM_DEFAULT_DS = 1
TUM_DEFAULT_ROWS = 10_000
TUM_MAX_ROWS = 1_000_000
MAX_MAP_PIXELS = 50_000_000
DEFAULT_MAP_SIDE = 4000
MIN_TRACK_PIXELS = 2
MAX_SVG_SAMPLES = 200_000
PAPER = {"A3": (297, 420), "A4": (210, 297), "A5": (148, 210), "Letter": (215.9, 279.4), "Legal": (215.9, 355.6)}
MAX_PAGE_MM = 10_000


def _is_number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer, np.floating))


def _div(a: float, b: float) -> float:
    """a / b as JavaScript divides (±Infinity or NaN for b = 0, where Python raises)."""
    if b != 0:
        return a / b
    if a != a or a == 0:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def _ceil(v: float) -> float:
    """Math.ceil, keeping ±Infinity and NaN (math.ceil raises on them)."""
    return float(math.ceil(v)) if math.isfinite(v) else v


def _check_track(generated: Any, writer: str) -> Any:
    """common.ts's checkGeneratedTrack: a contour and a track with a width and a start."""
    expects = f"{writer} expects the result of generate_track(params, seed, width) or hand_track"
    track = getattr(generated, "track", None)
    if track is None:
        raise TypeError(expects)
    width = getattr(track, "width", None)
    start = getattr(track, "start", None)
    if not _is_number(width) or not (width > 0) or not math.isfinite(width) or not _is_number(getattr(start, "s", None)):
        raise TypeError(expects)
    if not isinstance(getattr(generated, "contour", None), Contour):
        raise TypeError(expects)
    return generated


def _number_option(name: str, value: Any, fallback: float, maximum: float, what: str, zero: bool = False) -> float:
    """common.ts's numberOption: a number in (0, max] (or [0, max] when ``zero``), or the fallback."""
    if value is None:
        return fallback
    span = f"{'0 ≤' if zero else '0 <'} {name} ≤ {js_string(maximum)} ({what})"
    if not _is_number(value) or not math.isfinite(float(value)):
        raise TypeError(f"{name} must be a number, {span}, got {show(value)}")
    v = float(value)
    if not (v >= 0 if zero else v > 0) or v > maximum:
        raise ValueError(f"{name} must be {span}, got {show(value)}")
    return v


def _comment_seed(seed: str) -> str:
    """common.ts's commentSeed: the JSON string, with U+0085, U+2028 and U+2029 escaped too."""
    text = json_quote(seed)
    for c in ("\u0085", "\u2028", "\u2029"):
        text = text.replace(c, f"\\u{ord(c):04x}")
    return text


def hand_track(generated: Generated, width: Any, gap: Any = 0, kmax: Any = None) -> GeneratedTrack:
    """handTrack.ts: a loop whose via points were set by hand, as a track of these keys for its
    files: its start pose and track_stats' verdict, no attempts (no draw was taken). Validity is
    reported in ``track.stats``, never enforced."""
    if not isinstance(generated, Generated) or not isinstance(generated.seed, str):
        raise TypeError(f"hand_track expects the result of generate(params, seed, via_points), got {show(generated)}")
    contour = generated.contour
    if not isinstance(contour, Contour):
        raise TypeError(f"hand_track expects the result of generate(params, seed, via_points), got {show(generated)}")
    w, g, k = check_track_options(width, gap, kmax)
    if not (contour.length > 0):
        raise ValueError("a loop of length 0 has no track: move a via point or give it a velocity")
    stats = _measure(contour, w, g, k, decide=False)
    start = track_start(contour, stats.max_curvature if math.isfinite(stats.max_curvature) else 0)
    info = TrackInfo(width=w, gap=g, kmax=k, attempts=None, start=start, stats=stats)
    fields = {f.name: getattr(generated, f.name) for f in dataclasses.fields(Generated)}
    return GeneratedTrack(**fields, track=info)


def to_tum_csv(track: Any, scale: Optional[float] = None, ds: Optional[float] = None) -> str:
    """The centre line for TUMFTM's optimizer and the f1tenth tools (tumCsv.ts): N = ⌈L/Δs⌉ rows
    (at least 3) evenly in arc length from the start pose, x_m, y_m = point × scale and
    w_tr_right_m = w_tr_left_m = w/2 × scale; the loop not closed by a repeated row."""
    g = _check_track(track, "to_tum_csv")
    scale = _number_option("scale", scale, 1, 1e9, "metres per world unit")
    length = g.contour.length * scale
    ds = _number_option("ds", ds, max(TUM_DEFAULT_DS, length / TUM_DEFAULT_ROWS), 1e9, "metres")
    rows = max(3.0, _ceil(length / ds))
    if not (rows <= TUM_MAX_ROWS):
        raise ValueError(
            f"ds = {js_string(ds)} m gives {js_string(rows)} rows along a track of {exact_number(length)} m, "
            f"more than the {TUM_MAX_ROWS} allowed: use ds ≥ {exact_number(length / TUM_MAX_ROWS)}"
        )
    rows = int(rows)
    t = g.track
    edges = track_edges(g.contour, t.width, rows, t.start.s)
    half = exact_number(0.5 * t.width * scale)
    lines = [
        "# x_m,y_m,w_tr_right_m,w_tr_left_m",
        f"# quintic-loops track {_comment_seed(g.seed)}: begins at the start pose (s = {exact_number(t.start.s)} of "
        f"{exact_number(g.contour.length)} world units, heading {exact_number(t.start.dx)},{exact_number(t.start.dy)}), "
        f"{rows} rows {exact_number(length / rows)} m apart, {exact_number(scale)} m per world unit; the last row joins the first",
    ]
    xy = edges.centre * scale
    tail = f",{half},{half}"
    lines += [f"{js_string(x)},{js_string(y)}{tail}" for x, y in xy.tolist()]
    return "\n".join(lines) + "\n"


def _page_size(size: Any, orientation: Any) -> tuple[float, float]:
    """plotterSvg.ts's pageSize: the page's width and height in mm, turned as asked."""
    named = ", ".join(PAPER)
    if isinstance(size, str):
        if size not in PAPER:
            raise ValueError(f"size must be one of {named} or {{ width, height, unit }}, got {show(size)}")
        width, height = (float(v) for v in PAPER[size])
        if orientation is None:
            orientation = "portrait"
    elif isinstance(size, Mapping):
        unit = size.get("unit")
        if unit not in ("mm", "in") or not isinstance(unit, str):
            raise TypeError(f'size.unit must be "mm" or "in", got {show(unit)}')
        factor = 25.4 if unit == "in" else 1
        top = MAX_PAGE_MM / factor
        what = f"a positive number of {unit} up to {js_string(top)}"
        sides = []
        for name in ("width", "height"):
            v = size.get(name)
            if not _is_number(v):
                raise TypeError(f"size.{name} must be {what}, got {show(v)}")
            if not (v > 0 and v <= top):
                raise ValueError(f"size.{name} must be {what}, got {js_string(float(v))}")
            sides.append(float(v) * factor)
        width, height = sides
    else:
        raise TypeError(f"size must be one of {named} or {{ width, height, unit }}, got {show(size)}")
    if orientation is not None and orientation not in ("portrait", "landscape"):
        raise TypeError(f'orientation must be "portrait" or "landscape", got {show(orientation)}')
    long, short = max(width, height), min(width, height)
    if orientation == "portrait":
        return short, long
    if orientation == "landscape":
        return long, short
    return width, height


def _escape_attribute(value: str) -> str:
    for c, e in (("&", "&amp;"), ("<", "&lt;"), (">", "&gt;"), ('"', "&quot;"), ("'", "&#39;")):
        value = value.replace(c, e)
    return value


def _utf16_length(text: str) -> int:
    return len(text.encode("utf-16-le", "surrogatepass")) // 2


def to_track_svg(
    track: Any,
    *,
    scale: Optional[float] = None,
    size: Union[str, Mapping[str, Any], None] = None,
    orientation: Optional[str] = None,
    margin: Optional[float] = None,
    fit: Optional[bool] = None,
    stroke_width: Optional[float] = None,
    tolerance: Optional[float] = None,
    stroke: Optional[str] = None,
    layer: Optional[str] = None,
) -> str:
    """Both edges of a track as closed paths from the start pose on a page in mm (trackSvg.ts):
    ``scale`` world units per mm (default 1) or ``fit`` to ``size`` (a paper name or
    {"width", "height", "unit": "mm" | "in"}), pen ``stroke_width`` mm, chords within ``tolerance`` mm."""
    g = _check_track(track, "to_track_svg")
    margin = _number_option("margin", margin, 10, 1000, "mm", True)
    stroke_width = _number_option("stroke_width", stroke_width, 0.3, 10, "a pen width in mm")
    tolerance = _number_option("tolerance", tolerance, 0.01, 10, "mm")
    if not (tolerance > 2 * ROUNDING):
        raise ValueError(f"tolerance must be above {js_string(2 * ROUNDING)} mm, got {js_string(tolerance)}")
    if fit is not None and not isinstance(fit, bool):
        raise TypeError(f"fit must be True or False, got {show(fit)}")
    if fit is True and scale is not None:
        raise TypeError("fit and scale exclude each other: give one")
    if fit is True and size is None:
        raise TypeError("fit needs a page size (size) to fill")
    if orientation is not None and size is None:
        raise TypeError("orientation goes with size")
    layer = "Track edges" if layer is None else layer
    if not isinstance(layer, str) or not (1 <= _utf16_length(layer) <= 100):
        raise TypeError(f"layer must be a label of 1 to 100 characters, got {show(layer)}")
    if stroke is None:
        stroke = "black"
    elif not is_css_colour(stroke):
        raise TypeError(f'stroke must be a CSS colour such as "#1d4ed8" or "black", got {show(stroke)}')
    page = None if size is None else _page_size(size, orientation)

    t, contour = g.track, g.contour
    b = contour.bounds
    half = 0.5 * t.width
    bw = b["max_x"] - b["min_x"] + t.width
    bh = b["max_y"] - b["min_y"] + t.width
    if fit is True:
        assert page is not None
        units_per_mm = max(_div(bw, page[0] - 2 * margin), _div(bh, page[1] - 2 * margin))
        # Half the page's side as margin leaves 0 mm: Infinity units per mm (trackSvg.ts refuses it too).
        if not (units_per_mm > 0 and math.isfinite(units_per_mm)):
            raise ValueError(f"margin {js_string(margin)} mm leaves no room on the page")
    else:
        units_per_mm = _number_option("scale", scale, 1, 1.7976931348623157e308, "world units per mm")
    k = _div(1, units_per_mm)

    # Chords within the tolerance: the sagitta is at most step²·max|κ|/4 (trackSvg.ts).
    tol_world = (tolerance - ROUNDING) * units_per_mm
    kmax = t.stats.max_curvature if t.stats.max_curvature > 0 else 1 / contour.length
    step = math.sqrt(_div(4 * tol_world, kmax))
    count = int(min(MAX_SVG_SAMPLES, max(256, _ceil(_div(contour.length, step)))))
    edges = track_edges(contour, t.width, count, t.start.s)
    both = np.concatenate([edges.left, edges.right])
    x0, y0 = float(both[:, 0].min()), float(both[:, 1].min())
    x1, y1 = float(both[:, 0].max()), float(both[:, 1].max())
    w_mm = (x1 - x0) * k
    h_mm = (y1 - y0) * k
    if page is None:
        W, H = w_mm + 2 * margin, h_mm + 2 * margin
    else:
        W, H = page
        if w_mm > W - 2 * margin + 1e-9 or h_mm > H - 2 * margin + 1e-9:
            raise ValueError(
                f"at scale {js_string(units_per_mm)} world units per mm the track is {rounded_number(w_mm, 3)} × "
                f"{rounded_number(h_mm, 3)} mm, more than the {rounded_number(W - 2 * margin, 3)} × "
                f"{rounded_number(H - 2 * margin, 3)} mm inside the margin"
            )
    left = (W - w_mm) / 2
    top = (H - h_mm) / 2

    def mm(v: float) -> str:
        return rounded_number(v, DECIMALS)

    def path(xy: np.ndarray) -> str:
        px = (left + (xy[:, 0] - x0) * k).tolist()
        py = (top + (y1 - xy[:, 1]) * k).tolist()
        return "".join(f"{'M' if q == 0 else 'L'}{mm(a)} {mm(c)}" for q, (a, c) in enumerate(zip(px, py))) + "Z"

    style = f'fill="none" stroke="{stroke}" stroke-width="{mm(stroke_width)}" stroke-linecap="round" stroke-linejoin="round"'
    parts = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
        f'width="{mm(W)}mm" height="{mm(H)}mm" viewBox="0 0 {mm(W)} {mm(H)}">',
        f"<title>Quintic track: width {rounded_number(t.width, 6)}, {contour.via_point_count} via points, "
        f"{rounded_number(units_per_mm, 6)} world units per mm</title>",
        f"<desc>Both edges, w/2 = {rounded_number(half, 6)} either side of the centre line, each a closed path from the start pose.</desc>",
        f'<g inkscape:groupmode="layer" inkscape:label="{_escape_attribute(layer)}" id="layer1">',
        f'<path id="left-edge" d="{path(edges.left)}" {style}/>',
        f'<path id="right-edge" d="{path(edges.right)}" {style}/>',
        "</g>",
        "</svg>",
    ]
    return "\n".join(parts) + "\n"


def _default_resolution(extent: float) -> float:
    """The first of 0.05, 0.1, 0.2, 0.5, 1, 2, 5, … m/pixel with at most 4 000 pixels a side."""
    for e in range(-2, 12):
        for m in [5] if e == -2 else [1, 2, 5]:
            res = float(f"{m}e{e}")
            if extent / res <= DEFAULT_MAP_SIDE:
                return res
    return 1e12


def _yaml_number(text: str) -> str:
    return text if "." in text else f"{text}.0"


def _file_name(image: Any) -> bool:
    """rosMap.ts's /^[^\\p{Cc}\\p{Zl}\\p{Zp}]{1,255}$/u: 1 to 255 code points, no control or line/paragraph separator."""
    if not isinstance(image, str) or not (1 <= len(image) <= 255):
        return False
    return not any(unicodedata.category(c) in ("Cc", "Zl", "Zp") for c in image)


def to_ros_map(
    track: Any,
    scale: Optional[float] = None,
    resolution: Optional[float] = None,
    border: Optional[float] = None,
    image: Optional[str] = None,
) -> tuple[bytes, str]:
    """The track as a ROS occupancy map for nav2_map_server and f1tenth_gym (rosMap.ts): the PNG's
    bytes (8-bit grey, FREE 254 between the edges, OCCUPIED 0 elsewhere, the core's encoder) and
    the YAML naming it; map x, y = world x, y × scale, the origin the image's lower-left corner."""
    g = _check_track(track, "to_ros_map")
    scale = _number_option("scale", scale, 1, 1e9, "metres per world unit")
    width = g.track.width * scale
    border = _number_option("border", border, width, 1e9, "metres", True)
    image = "map.png" if image is None else image
    if not _file_name(image):
        raise TypeError(f"image must be a file name of 1 to 255 characters without control characters, got {show(image)}")
    b = g.contour.bounds
    extent = max(b["max_x"] - b["min_x"], b["max_y"] - b["min_y"]) * scale + width + 2 * border
    res = _number_option("resolution", resolution, _default_resolution(extent), 1e6, "metres per pixel, at least 1e-6")
    if res < 1e-6:
        raise ValueError(f"resolution must be from 1e-6 to 1e6 metres per pixel, got {show(res)}")
    if width / res < MIN_TRACK_PIXELS:
        raise ValueError(
            f"the track is {rounded_number(width / res, 3)} pixels wide at resolution {exact_number(res)} m/pixel, "
            f"fewer than {MIN_TRACK_PIXELS}: use a resolution of at most {exact_number(width / MIN_TRACK_PIXELS)}"
        )
    half_w = 0.5 * width
    min_x = b["min_x"] * scale - half_w - border
    min_y = b["min_y"] * scale - half_w - border
    W = _ceil((b["max_x"] * scale + half_w + border - min_x) / res) + 1
    H = _ceil((b["max_y"] * scale + half_w + border - min_y) / res) + 1
    if not (W * H <= MAX_MAP_PIXELS):
        at = rounded_number(res * math.sqrt((W * H) / MAX_MAP_PIXELS) * 1.05, 6)
        raise ValueError(
            f"the map would be {js_string(W)} × {js_string(H)} = {js_string(W * H)} pixels at resolution "
            f"{exact_number(res)} m/pixel, more than the {MAX_MAP_PIXELS} allowed: use a resolution of about {at} "
            "or more, or a smaller border"
        )
    ox_text = _yaml_number(rounded_number(math.floor(min_x / res) * res, 9))
    oy_text = _yaml_number(rounded_number(math.floor(min_y / res) * res, 9))
    ox, oy = float(ox_text), float(oy_text)
    count = int(min(400_000, max(256, _ceil((2 * g.contour.length * scale) / res))))
    edges = track_edges(g.contour, g.track.width, count, g.track.start.s)
    rings = [edges.left * scale, edges.right * scale]
    pixels = rasterise(rings, int(W), int(H), ox, oy, res)
    start = g.track.start
    yaml = [
        f"# quintic-loops track {_comment_seed(g.seed)}: width {exact_number(width)} m, free ({FREE}) between the edges, "
        f"occupied ({OCCUPIED}) elsewhere; {int(W)} × {int(H)} pixels.",
        f"# Map x, y = world x, y × {exact_number(scale)}; the start pose: x {exact_number(start.x * scale)}, "
        f"y {exact_number(start.y * scale)}, heading {exact_number(start.dx)}, {exact_number(start.dy)}.",
        f"image: {json_quote(image)}",
        f"resolution: {_yaml_number(exact_number(res))}",
        f"origin: [{ox_text}, {oy_text}, 0.0]",
        "negate: 0",
        "occupied_thresh: 0.65",
        "free_thresh: 0.196",
        "mode: trinary",
    ]
    return encode_grey_png(pixels), "\n".join(yaml) + "\n"
