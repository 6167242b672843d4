"""Tracks on the command line (src/cli/trackFormats.ts): --track W --gap G --kmax K, the format's
keys read strictly (a bad value is a usage error naming the flag, the value and the range, before
any attempt), generate_track with its failure as a usage error (exit 2, nothing written), the
track's share-link query, and the flags of the track files, each only with its format."""

from __future__ import annotations

import math
import re
from typing import Any, Mapping, Optional

from ._cli_errors import UsageError, quote
from ._jsnum import js_string
from .codec import js_trim, to_query
from .track import GeneratedTrack, check_track_options, generate_track
from .track_query import TRACK_VIA_POINTS

TRACK_FORMATS = ("tum-csv", "ros-map", "track-svg")
#: The track keys and the track files' own flags, as cli.read_flags takes them.
TRACK_FLAGS: dict[str, tuple[bool, Optional[str]]] = {
    k: (True, None) for k in ("track", "gap", "kmax", "ds", "resolution", "border", "units-per-mm", "size")
} | {"landscape": (False, None), "fit": (False, None)}
#: Which flags go with which track file (generate takes no plot-sheet flags).
FILE_FLAGS = {
    "ds": ("tum-csv",),
    "resolution": ("ros-map",),
    "border": ("ros-map",),
    "units-per-mm": ("track-svg",),
    "size": ("track-svg",),
    "landscape": ("track-svg",),
    "fit": ("track-svg",),
}
_RANGE = {
    "track": "a number, 0 < track ≤ 100000",
    "gap": "a number, 0 ≤ gap ≤ 100000",
    "kmax": "a number, 0 < kmax ≤ 1000000",
}
_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")

TRACK_HELP = """Track (docs/tracks.md; the format's keys: every loop a track drawn by the track rule, n from 3 to 100):
  --track W   the track's width (0 < W ≤ 100000); with it the loop is a track
  --gap G     least clearance between facing stretches (0 ≤ G ≤ 100000; default 0)
  --kmax K    a cap on the centre line's curvature (0 < K ≤ 1000000; default none)
  W + G must be less than the bounds' smaller side. A seed with no valid track in 1000 attempts
  exits 2 with the reason and writes nothing."""


def _text(values: Mapping[str, object], name: str) -> Optional[str]:
    v = values.get(name)
    return v if isinstance(v, str) else None


def _in_range(key: str, v: float) -> bool:
    if key == "gap":
        return 0 <= v <= 100_000
    return 0 < v <= (1_000_000 if key == "kmax" else 100_000)


def read_track(values: Mapping[str, object], params: Mapping[str, float]) -> Optional[dict[str, float]]:
    """The track keys the flags give ({"width", "gap"?, "kmax"?}), or None without --track;
    UsageError naming the flag, the value and its range (n, and w + g against the bounds, too)."""
    raw = {k: _text(values, k) for k in ("track", "gap", "kmax")}
    if raw["track"] is None:
        for key in ("gap", "kmax"):
            if raw[key] is not None:
                raise UsageError(f"--{key} goes with --track W")
        return None
    numbers: dict[str, float] = {}
    for key, text in raw.items():
        if text is None:
            continue
        t = js_trim(text)
        v = float(t) if _NUMBER.fullmatch(t) else math.nan
        if not math.isfinite(v):
            raise UsageError(f"--{key} {quote(text)} is not a number (allowed: {_RANGE[key]})")
        numbers[key] = v
    options: dict[str, float] = {"width": numbers["track"]}
    for key in ("gap", "kmax"):
        if key in numbers:
            options[key] = numbers[key]
    try:
        check_track_options(options["width"], options.get("gap", 0), options.get("kmax"))
    except (ValueError, TypeError):
        bad = next((k for k in ("track", "gap", "kmax") if k in numbers and not _in_range(k, numbers[k])), "track")
        raise UsageError(f"--{bad} {quote(raw[bad] or '')} is out of range (allowed: {_RANGE[bad]})") from None
    n = params["via_point_count"]
    lo, hi = TRACK_VIA_POINTS
    if n < lo or n > hi:
        raise UsageError(f"--n {js_string(n)} is not allowed for a track (allowed: {lo} to {hi} with --track)")
    side = min(params["max_x"] - params["min_x"], params["max_y"] - params["min_y"])
    gap = options.get("gap", 0.0)
    if not (options["width"] + gap < side):
        gap_part = "" if raw["gap"] is None else f" --gap {raw['gap']}"
        raise UsageError(
            f"--track {raw['track']}{gap_part} cannot fit: width + gap = {js_string(options['width'] + gap)} must be "
            f"less than the bounds' smaller side, {js_string(side)} (x1 − x0, y1 − y0)"
        )
    return options


def track_of(params: Mapping[str, float], seed: str, options: Mapping[str, float]) -> GeneratedTrack:
    """generate_track, its refusal and its "no valid track in 1 000 attempts" as a usage error."""
    try:
        return generate_track(params, seed, options["width"], options.get("gap", 0), options.get("kmax"))
    except (ValueError, TypeError) as error:
        raise UsageError(str(error)) from None


def check_track_flags(values: Mapping[str, object], fmt: str, file_track: bool = False) -> None:
    """Track-file flags given without their format, and a track file without --track."""
    for flag, formats in FILE_FLAGS.items():
        if values.get(flag) is not None and fmt not in formats:
            raise UsageError(f"--{flag} goes with --format {' or '.join(formats)}")
    if fmt in TRACK_FORMATS and values.get("track") is None and not file_track:
        raise UsageError(f"--format {fmt} is a track's file: give its width, --track W (e.g. --track 20 --gap 10)")
    if fmt == "track-svg" and values.get("scale") is not None:
        raise UsageError("--scale (metres per world unit) is not a page scale: track-svg takes --units-per-mm")


def track_keys(info: Any) -> dict[str, float]:
    """A track's TrackInfo as the keys a link writes: width, gap, and kmax when set."""
    keys = {"width": info.width, "gap": info.gap}
    if info.kmax is not None:
        keys["kmax"] = info.kmax
    return keys


def track_query(generated: Any, options: Mapping[str, float], retime: Any = None) -> str:
    """The share link's query of a track: the loop's keys, the format's track keys, then the
    retimed lap's limits (``retime``: a SpeedProfile) when given, as the track's JSON's query."""
    keys: dict[str, Any] = {"width": options["width"], "gap": options.get("gap", 0.0)}
    if options.get("kmax") is not None:
        keys["kmax"] = options["kmax"]
    via = generated.contour.via_array if generated.edited else None
    limits = None if retime is None else retime.limits
    return to_query(generated.params, generated.seed, via, track=keys, retime=limits)
