"""``generate``'s retimed and robot formats (src/cli/drive.ts): the limits as flags (--vmax,
--alat, --along, --adec, --grip: the share link's keys, read by parse_query's rules but strictly: a
value a link would ignore is a usage error, in its sentence), and the files: the retimed table
(CSV, JSON), the Crazyflie CSV, ROS 2 Path and MultiDOFJointTrajectory YAML, TUMFTM's race
trajectory. The same flags, sentences and order of checks as the TypeScript, so that both commands
refuse the same command lines with the same words."""

from __future__ import annotations

import math
import re
from typing import Any, Optional

from ._cli_errors import UsageError, quote
from .codec import is_decimal, js_trim, parse_query
from .formats import to_crazyflie_csv, to_ros_multidof_yaml, to_ros_path_yaml, to_tum_raceline
from .retime import SpeedProfile, retime
from .retimed_table import to_retimed_csv, to_retimed_json

DRIVE_FORMATS = ("retimed-csv", "retimed-json", "crazyflie-csv", "ros-path-yaml", "ros-multidof-yaml", "tum-raceline")
#: The formats that need limits (a retimed lap); the Crazyflie file is the loop's own timing.
NEEDS_LIMITS = ("retimed-csv", "retimed-json", "tum-raceline")
LIMIT_KEYS = ("vmax", "alat", "along", "adec", "grip")
#: name → (takes a value, short letter), as cli.read_flags takes them.
DRIVE_FLAGS = {k: (True, None) for k in (*LIMIT_KEYS, "rows", "by", "duration", "scale", "height", "yaw")}

DRIVE_HELP = """Drive (docs/format.md's Retiming; retimed-csv, retimed-json and tum-raceline need --vmax):
  --vmax V --alat A --along A --adec A --grip box|ellipse   the limits of a retimed lap
    (json, svg, csv and query carry them too: the link's keys and the JSON's retime object)
  --format retimed-csv|retimed-json|crazyflie-csv|ros-path-yaml|ros-multidof-yaml|tum-raceline
  --rows N (default 1000), --by time|length, --duration D (s), --scale S (m per unit),
  --height H and --yaw zero|tangent (crazyflie-csv)"""

_POSITIVE = re.compile(r"\+?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")
_RADIX = re.compile(r"0([xXoObB])([0-9a-fA-F]+)")


def _text(values: dict[str, object], name: str) -> Optional[str]:
    v = values.get(name)
    return v if isinstance(v, str) else None


def js_number(text: str) -> float:
    """JavaScript's Number(text) for a string: trimmed, "" is 0, Infinity and 0x/0o/0b literals,
    else NaN (Python's float would take "inf", "nan" and "1_0", which JavaScript does not)."""
    t = js_trim(text)
    if t == "":
        return 0.0
    if t in ("Infinity", "+Infinity", "-Infinity"):
        return -math.inf if t[0] == "-" else math.inf
    m = _RADIX.fullmatch(t)
    if m is not None:
        try:
            return float(int(m.group(2), {"x": 16, "o": 8, "b": 2}[m.group(1).lower()]))
        except ValueError:
            return math.nan
    return float(t) if is_decimal(t) else math.nan


def read_limits(values: dict[str, object]) -> Optional[dict[str, Any]]:
    """The limits the flags give, or None when none is given; UsageError naming the flag, the
    value and what is allowed (parse_query's sentence without its "ignored" tail)."""
    pairs = [(key, v) for key in LIMIT_KEYS if (v := _text(values, key)) is not None]
    if not pairs:
        return None
    parsed = parse_query(pairs)
    if parsed.problems:
        problem = re.sub(r"; (ignored|using grip=box).*$", "", parsed.problems[0], count=1)
        alone = r" ignored: retiming applies only with a top speed vmax.*"
        problem = re.sub(alone, " goes with --vmax (retiming applies only with a top speed)", problem, count=1)
        raise UsageError(f"--{problem}")
    return parsed.retime


def retime_of_flags(generated: Any, values: dict[str, object]) -> Optional[SpeedProfile]:
    """The retimed lap the limit flags give (None: none), which json, svg, csv and query carry."""
    limits = read_limits(values)
    if limits is None:
        return None
    try:
        return retime(generated.contour, limits)
    except (ValueError, TypeError) as error:
        raise UsageError(f"--vmax: {error}") from None


def _positive(values: dict[str, object], name: str, fallback: Optional[float]) -> Optional[float]:
    raw = _text(values, name)
    if raw is None:
        return fallback
    t = js_trim(raw)
    v = float(t) if _POSITIVE.fullmatch(t) else math.nan
    if not (v > 0) or not math.isfinite(v):
        raise UsageError(f"--{name} {quote(raw)} is not allowed (allowed: a number above 0)")
    return v


def drive_document(generated: Any, fmt: str, values: dict[str, object]) -> str:
    """One loop in a retimed or robot format; UsageError for flags that do not fit the format, or
    limits the core refuses (its sentence after "--format F: ")."""
    limits = read_limits(values)
    if fmt in NEEDS_LIMITS and limits is None:
        raise UsageError(f"--format {fmt} is a retimed lap: give its limits, at least --vmax (e.g. --vmax 30 --alat 9.81)")
    rows_text = _text(values, "rows")
    if rows_text is not None and not (re.fullmatch(r"[0-9]+", rows_text) and 1 <= int(rows_text) <= 10_000_000):
        raise UsageError(f"--rows {quote(rows_text)} is not allowed (allowed: a whole number from 1 to 10000000)")
    rows = 1000 if rows_text is None else int(rows_text)
    by = _text(values, "by")
    by = "time" if by is None else by
    if by not in ("time", "length"):
        raise UsageError(f"--by {quote(by)} is not allowed (allowed: time, length)")
    duration = _positive(values, "duration", None)
    scale = _positive(values, "scale", 1.0)
    contour = generated.contour
    try:
        if fmt == "retimed-csv":
            return to_retimed_csv(contour, limits, rows, by)  # type: ignore[arg-type]
        if fmt == "retimed-json":
            return to_retimed_json(generated, limits, rows, by)  # type: ignore[arg-type]
        if fmt == "tum-raceline":
            return to_tum_raceline(contour, limits, rows, scale=scale)  # type: ignore[arg-type]
        if fmt == "crazyflie-csv":
            yaw = _text(values, "yaw")
            yaw = "zero" if yaw is None else yaw
            if yaw not in ("zero", "tangent"):
                raise UsageError(f"--yaw {quote(yaw)} is not allowed (allowed: zero, tangent)")
            height_text = _text(values, "height")
            height = 1.0 if height_text is None else js_number(height_text)
            return to_crazyflie_csv(contour, duration=duration, scale=scale, height=height, yaw=yaw).csv
        write = to_ros_path_yaml if fmt == "ros-path-yaml" else to_ros_multidof_yaml
        return write(contour, rows, by=by, scale=scale, limits=limits, duration=duration)
    except (ValueError, TypeError) as error:
        raise UsageError(f"--format {fmt}: {error}") from None
