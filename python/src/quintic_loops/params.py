"""The nine generator parameters of SPEC.md, their ranges and defaults, and the seed's rules.

Python names are the core's in snake_case (``via_point_count`` for ``viaPointCount``); messages are
the core's sentences with the Python names.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Mapping, Optional

from ._jsnum import js_string, show

__all__ = [
    "ParamSpec",
    "PARAM_SPECS",
    "PARAM_SPEC",
    "DEFAULT_PARAMS",
    "LIMITS",
    "ORDERED_PAIRS",
    "describe_range",
    "resolve_params",
    "seed_problem",
    "check_seed",
    "normalize_seed",
]


@dataclass(frozen=True)
class ParamSpec:
    """One parameter: its Python name, the core's name, the URL key, kind, range and default."""

    name: str
    js_name: str
    key: str
    seed_name: str
    integer: bool
    min: float
    max: float
    default: float
    description: str


class _Limits:
    __slots__ = ()
    max_via_points = 10_000
    max_rand_points = 100_000
    min_step_size = 0.001
    max_step_size = 10_000
    max_coordinate = 1_000_000
    max_threshold = 100_000
    max_via_magnitude = 1e9
    max_via_value = 1_000_000
    max_link_via_points = 1_000
    min_seed_length = 1
    max_seed_length = 64

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("LIMITS cannot be changed")

    def __repr__(self) -> str:
        names = [n for n in dir(_Limits) if not n.startswith("_")]
        return "LIMITS(" + ", ".join(f"{n}={getattr(self, n)!r}" for n in names) + ")"


LIMITS = _Limits()

_C = LIMITS.max_coordinate

PARAM_SPECS: tuple[ParamSpec, ...] = (
    ParamSpec("via_point_count", "viaPointCount", "n", "VIA_POINT_COUNT", True, 1, LIMITS.max_via_points, 5,
              "via points the contour visits"),
    ParamSpec("rand_point_count", "randPointCount", "r", "RAND_POINT_COUNT", True, 0, LIMITS.max_rand_points, 2,
              "random points drawn on the contour"),
    ParamSpec("step_size", "stepSize", "T", "STEP_SIZE", False, LIMITS.min_step_size, LIMITS.max_step_size, 10,
              "time from one via point to the next"),
    ParamSpec("min_x", "minX", "x0", "MIN_X_POS", True, -_C, _C, 0, "smallest via point x"),
    ParamSpec("max_x", "maxX", "x1", "MAX_X_POS", True, -_C, _C, 800, "largest via point x"),
    ParamSpec("min_y", "minY", "y0", "MIN_Y_POS", True, -_C, _C, 0, "smallest via point y"),
    ParamSpec("max_y", "maxY", "y1", "MAX_Y_POS", True, -_C, _C, 600, "largest via point y"),
    ParamSpec("vel_thresh", "velThresh", "v", "VEL_THRESH", True, 0, LIMITS.max_threshold, 500,
              "via velocities drawn in [-v, v]"),
    ParamSpec("acc_thresh", "accThresh", "a", "ACC_THRESH", True, 0, LIMITS.max_threshold, 100,
              "via accelerations drawn in [-a, a]"),
)

PARAM_SPEC: Mapping[str, ParamSpec] = MappingProxyType({s.name: s for s in PARAM_SPECS})
DEFAULT_PARAMS: Mapping[str, float] = MappingProxyType({s.name: s.default for s in PARAM_SPECS})
ORDERED_PAIRS: tuple[tuple[str, str], ...] = (("min_x", "max_x"), ("min_y", "max_y"))

_BY_KEY = {s.key: s for s in PARAM_SPECS}
_BY_JS = {s.js_name: s for s in PARAM_SPECS}


def describe_range(spec: ParamSpec) -> str:
    """A parameter's allowed values in words: "a whole number from 1 to 10000"."""
    kind = "a whole number" if spec.integer else "a number"
    return f"{kind} from {js_string(spec.min)} to {js_string(spec.max)}"


def _is_number(value: Any) -> bool:
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float)):
        return True
    # numpy scalars
    return type(value).__module__ == "numpy" and hasattr(value, "dtype") and value.dtype.kind in "iuf"


def _as_float(value: Any) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def param_problem(spec: ParamSpec, value: Any) -> Optional[str]:
    """Why ``value`` is not allowed for ``spec``, or None."""
    if not _is_number(value) or not math.isfinite(_as_float(value)):
        return f"{spec.name} must be {describe_range(spec)}, got {show(value)}"
    v = _as_float(value)
    if spec.integer and v != math.floor(v):
        return f"{spec.name} must be {describe_range(spec)}, got {js_string(v)} (not whole)"
    if v < spec.min or v > spec.max:
        return f"{spec.name} must be {describe_range(spec)}, got {js_string(v)}"
    return None


def _levenshtein(a: str, b: str) -> int:
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def nearest_param(key: str) -> ParamSpec:
    """The known parameter a mistyped or foreign key most likely means."""
    if key in _BY_KEY:
        return _BY_KEY[key]
    if key in _BY_JS:
        return _BY_JS[key]
    folded = _snake(key).replace("-", "_").lower()
    for spec in PARAM_SPECS:
        if folded == spec.name or folded.replace("_", "") == spec.name.replace("_", ""):
            return spec
    return min(PARAM_SPECS, key=lambda s: (_levenshtein(folded, s.name), PARAM_SPECS.index(s)))


def unknown_param_message(key: Any) -> str:
    spec = nearest_param(str(key))
    return f"unknown parameter {key}; did you mean {spec.name} ({spec.key} in a link)?"


def resolve_params(params: Optional[Mapping[str, Any]] = None) -> dict[str, float]:
    """All nine parameters from any subset (None: the defaults), checked.

    Raises TypeError or ValueError naming the parameter, the value and the allowed range; an
    unknown key raises a TypeError naming the nearest known one.
    """
    if params is None:
        params = {}
    if not isinstance(params, Mapping):
        raise TypeError(f"params must be a dict of contour parameters, got {show(params)}")
    for key in params:
        if key not in PARAM_SPEC:
            raise TypeError(unknown_param_message(key))
    out: dict[str, float] = dict(DEFAULT_PARAMS)
    for spec in PARAM_SPECS:
        if spec.name not in params:
            continue
        value = params[spec.name]
        if value is None:
            continue
        problem = param_problem(spec, value)
        if problem is not None:
            raise (ValueError(problem) if _is_number(value) else TypeError(problem))
        v = _as_float(value)
        out[spec.name] = int(v) if spec.integer else v
    for lo, hi in ORDERED_PAIRS:
        if out[lo] > out[hi]:
            raise ValueError(
                f"{lo} must not exceed {hi}, got {lo} = {js_string(out[lo])} and {hi} = {js_string(out[hi])}"
            )
    return out


def normalize_seed(seed: str) -> str:
    """A surrogate pair written as two code points becomes the one character it stands for."""
    if any(0xD800 <= ord(c) <= 0xDFFF for c in seed):
        return seed.encode("utf-16-le", "surrogatepass").decode("utf-16-le", "surrogatepass")
    return seed


def seed_problem(seed: Any) -> Optional[str]:
    """Why ``seed`` cannot be a seed, or None: 1 to 64 characters (code points), no lone surrogate."""
    if not isinstance(seed, str):
        return (
            f"seed must be a string of {LIMITS.min_seed_length} to {LIMITS.max_seed_length} characters, "
            f"got {show(seed)}"
        )
    seed = normalize_seed(seed)
    if any(0xD800 <= ord(c) <= 0xDFFF for c in seed):
        return "seed must be well-formed text (it holds half of a surrogate pair, which a link cannot carry)"
    length = len(seed)
    if length < LIMITS.min_seed_length or length > LIMITS.max_seed_length:
        return f"seed must be {LIMITS.min_seed_length} to {LIMITS.max_seed_length} characters long, got {length}"
    return None


def check_seed(seed: Any) -> str:
    """The seed (normalised), if it can be one; otherwise a TypeError or ValueError."""
    problem = seed_problem(seed)
    if problem is not None:
        raise (ValueError(problem) if isinstance(seed, str) else TypeError(problem))
    return normalize_seed(seed)
