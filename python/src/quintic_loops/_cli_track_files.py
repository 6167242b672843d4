"""``generate``'s track files (src/cli/trackFormats.ts's trackFiles and generate.ts's writeMap):
tum-csv and track-svg on stdout or in --out, ros-map as NAME.png and NAME.yaml (both or neither),
each with its own flags read strictly, the core's refusals after "--format F: "."""

from __future__ import annotations

import math
import os
import re
from typing import Any, Mapping, Optional, Union

from ._cli_errors import UsageError, quote
from .codec import js_trim

_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")

TRACK_FILES_HELP = """  Files (--format): tum-csv (TUMFTM / f1tenth centre line, --scale m per unit, --ds step in m),
  ros-map (NAME.png and NAME.yaml from --out NAME, for nav2_map_server and f1tenth_gym;
  --scale, --resolution m/pixel, --border m), track-svg (both edges in mm: --units-per-mm U,
  default 1; --size A4|A3|A5|Letter|Legal, --landscape, --fit); json adds the "track" object."""


def _positive(values: Mapping[str, object], name: str, zero: bool = False) -> Optional[float]:
    """A flag's number above 0 (at least 0 with ``zero``), None when not given."""
    raw = values.get(name)
    if not isinstance(raw, str):
        return None
    t = js_trim(raw)
    v = float(t) if _NUMBER.fullmatch(t) else math.nan
    if not math.isfinite(v) or not (v >= 0 if zero else v > 0):
        raise UsageError(f"--{name} {quote(raw)} is not allowed (allowed: a number {'of at least 0' if zero else 'above 0'})")
    return v


def track_file(track: Any, fmt: str, values: Mapping[str, object], base: str) -> list[tuple[str, Union[str, bytes]]]:
    """A track's file(s) in ``fmt`` as (name suffix, data); ros-map gives the PNG and the YAML
    naming ``base``.png."""
    from .track_files import to_ros_map, to_track_svg, to_tum_csv

    scale = _positive(values, "scale")
    try:
        if fmt == "tum-csv":
            return [("", to_tum_csv(track, scale=scale, ds=_positive(values, "ds")))]
        if fmt == "ros-map":
            resolution, border = _positive(values, "resolution"), _positive(values, "border", True)
            png, yaml = to_ros_map(track, scale=scale, resolution=resolution, border=border, image=f"{base}.png")
            return [(".png", png), (".yaml", yaml)]
        size = values.get("size")
        if values.get("landscape") is True and size is None:
            raise UsageError("--landscape goes with --size")
        if values.get("fit") is True and values.get("units-per-mm") is not None:
            raise UsageError("--fit and --units-per-mm exclude each other: give one")
        svg = to_track_svg(
            track,
            scale=_positive(values, "units-per-mm"),
            size=size if isinstance(size, str) else None,
            orientation="landscape" if values.get("landscape") is True else None,
            fit=True if values.get("fit") is True else None,
        )
        return [("", svg)]
    except (ValueError, TypeError) as error:
        raise UsageError(f"--format {fmt}: {error}") from None


def map_base(out: str) -> str:
    """ros-map's two names from --out: NAME, NAME.png or NAME.yaml give NAME.png and NAME.yaml."""
    return re.sub(r"\.(png|ya?ml)$", "", out, flags=re.IGNORECASE)


def write_map(track: Any, values: Mapping[str, object], base: str) -> None:
    """--format ros-map: NAME.png and NAME.yaml, both or neither (the YAML names the PNG beside it)."""
    files = track_file(track, "ros-map", values, os.path.basename(base))
    temps: list[tuple[str, str]] = []
    try:
        for suffix, data in files:
            target = f"{base}{suffix}"
            if os.path.isdir(target):
                raise UsageError(f"--out {_json(target)} is a folder (a file is wanted)")
            tmp = os.path.join(os.path.dirname(os.path.abspath(target)), f".{os.path.basename(target)}.{os.getpid()}.tmp")
            try:
                handle = open(tmp, "wb")
            except OSError as error:
                why = "its folder does not exist" if isinstance(error, FileNotFoundError) else (error.strerror or str(error))
                raise UsageError(f"--out {_json(target)} cannot be written ({why})") from None
            temps.append((tmp, target))
            with handle:
                handle.write(data if isinstance(data, bytes) else data.encode("utf-8"))
        for tmp, target in temps:
            os.replace(tmp, target)
        temps = []
    finally:
        for tmp, _ in temps:
            if os.path.exists(tmp):
                os.remove(tmp)


def _json(text: str) -> str:
    import json

    return json.dumps(text, ensure_ascii=False)
