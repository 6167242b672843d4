"""A loop as text and back: the share link's query (query.ts, viaQuery.ts) and an exported JSON
file read back (fromJSON.ts). Reading never raises: it says, in a sentence each, what it
corrected or ignored."""

from __future__ import annotations

import json
import math
import re
from urllib.parse import urlsplit
from dataclasses import dataclass, field
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from ._jsnum import js_string, show
from ._quintic import VIA_FIELDS
from .contour import _check_via_points
from .generate import FORMAT_VERSION
from .retime_limits import RETIME_KEYS, read_retime_query, write_retime_query
from .track_query import TRACK_KEYS, object_texts, read_track_query, write_track_query
from .params import (
    DEFAULT_PARAMS,
    LIMITS,
    ORDERED_PAIRS,
    PARAM_SPEC,
    PARAM_SPECS,
    ParamSpec,
    check_seed,
    describe_range,
    normalize_seed,
    resolve_params,
    seed_problem,
)

__all__ = [
    "SEED_KEY",
    "FORMAT_KEY",
    "VIA_KEY",
    "ParsedQuery",
    "ParsedJSON",
    "to_query",
    "parse_query",
    "from_json",
    "form_encode",
    "form_decode_pairs",
    "js_trim",
    "write_via",
]

SEED_KEY = "seed"
FORMAT_KEY = "fv"
VIA_KEY = "via"
MAX_PROBLEMS = 12

_DECIMAL = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
# ECMAScript's WhiteSpace and LineTerminator: what String.prototype.trim removes.
_JS_SPACE = "\t\n\v\f\r \u00a0\u1680\u2000\u2001\u2002\u2003\u2004\u2005\u2006\u2007\u2008\u2009\u200a\u2028\u2029\u202f\u205f\u3000\ufeff"


def js_trim(text: str) -> str:
    return text.strip(_JS_SPACE)


def is_decimal(text: str) -> bool:
    return _DECIMAL.fullmatch(text) is not None


# -- application/x-www-form-urlencoded, as URLSearchParams writes and reads it -----------------
_SAFE = frozenset(b"abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789*-._")


def _to_usv(text: str) -> str:
    """A JavaScript string as a USVString: lone surrogates become U+FFFD."""
    text = normalize_seed(text)
    if any(0xD800 <= ord(c) <= 0xDFFF for c in text):
        text = "".join("\ufffd" if 0xD800 <= ord(c) <= 0xDFFF else c for c in text)
    return text


def form_encode(text: str) -> str:
    out = []
    for b in _to_usv(text).encode("utf-8"):
        if b in _SAFE:
            out.append(chr(b))
        elif b == 0x20:
            out.append("+")
        else:
            out.append(f"%{b:02X}")
    return "".join(out)


_HEX = b"0123456789abcdefABCDEF"


def _percent_decode(data: bytes) -> bytes:
    out = bytearray()
    k = 0
    n = len(data)
    while k < n:
        c = data[k]
        if c == 0x25 and k + 2 < n + 0 and data[k + 1] in _HEX and data[k + 2] in _HEX:
            out.append(int(data[k + 1 : k + 3], 16))
            k += 3
        else:
            out.append(c)
            k += 1
    return bytes(out)


def form_decode_pairs(query: str) -> list[tuple[str, str]]:
    """URLSearchParams' parsing of a query (without "?"): the (name, value) pairs in order."""
    pairs = []
    for seq in _to_usv(query).encode("utf-8").split(b"&"):
        if not seq:
            continue
        name, eq, value = seq.partition(b"=")
        name = name.replace(b"+", b" ")
        value = value.replace(b"+", b" ")
        pairs.append(
            (_percent_decode(name).decode("utf-8", "replace"), _percent_decode(value).decode("utf-8", "replace"))
        )
    return pairs


# -- writing ------------------------------------------------------------------------------------
def _via_number(v: float) -> str:
    return "-0" if v == 0 and math.copysign(1.0, v) < 0 else js_string(v)


def write_via(points: np.ndarray) -> str:
    """The ``via`` value: ``,`` inside a tuple, ``;`` between tuples, unescaped."""
    return ";".join(",".join(_via_number(v) for v in row) for row in points.tolist())


def params_query(params: Optional[Mapping[str, Any]]) -> str:
    """The parameters alone, as a link writes them (no seed; "" at the defaults)."""
    p = resolve_params(params)
    parts = []
    for spec in PARAM_SPECS:
        if p[spec.name] != DEFAULT_PARAMS[spec.name]:
            parts.append(f"{form_encode(spec.key)}={form_encode(js_string(p[spec.name]))}")
    return "&".join(parts)


def _raw_via(via_points: Any) -> np.ndarray:
    """The via points as given (−0 kept: a link writes it "-0")."""
    if isinstance(via_points, np.ndarray):
        return via_points.astype(np.float64)
    return np.array([[float(p[k]) for k in VIA_FIELDS] for p in via_points], dtype=np.float64)


def to_query(
    params: Optional[Mapping[str, Any]],
    seed: str,
    via_points: Any = None,
    *,
    retime: Optional[Mapping[str, Any]] = None,
    track: Optional[Mapping[str, Any]] = None,
) -> str:
    """The share link's query: the seed, the parameters that differ from the defaults (SPEC.md's
    order), a track's keys (``track`` {width, gap?, kmax?}), the retiming keys of ``retime``
    (limits {vmax, alat?, along?, adec?, grip?}, checked: TypeError / ValueError), then ``via``
    when the via points were set by hand."""
    p = resolve_params(params)
    seed = check_seed(seed)
    edited = via_points is not None
    if edited:
        mx = LIMITS.max_link_via_points
        why = f" for a share link (docs/format.md: a link holds at most {mx}; a JSON export holds up to {LIMITS.max_via_points})"
        _check_via_points(via_points, "via_points", mx, LIMITS.max_via_value, why)
        p["via_point_count"] = len(via_points)
    parts = (params_query(p), write_track_query(track), write_retime_query(retime))
    rest = "&".join(part for part in parts if part != "")
    out = f"{SEED_KEY}={form_encode(seed)}" + ("" if rest == "" else f"&{rest}")
    return f"{out}&{VIA_KEY}={write_via(_raw_via(via_points))}" if edited else out


# -- reading ------------------------------------------------------------------------------------
@dataclass
class ParsedQuery:
    """What a share link says, corrected where it had to be."""

    params: dict[str, float]
    seed: Optional[str]
    via_points: Optional[list[dict[str, float]]]
    problems: list[str] = field(default_factory=list)
    format_version: int = FORMAT_VERSION
    #: The retiming limits the link's keys vmax, alat, along, adec, grip say (docs/format.md's
    #: Retiming), as a dict of the keys given; None when there is no valid vmax.
    retime: Optional[dict[str, Any]] = None
    #: The track's keys (track, gap, kmax: trackQuery.ts) as {"width", "gap", "kmax"?}; None: not a track.
    track: Optional[dict[str, float]] = None


def _js_round(x: float) -> float:
    if not math.isfinite(x):
        return x
    r = math.floor(x)
    return float(r + 1 if x - r >= 0.5 else r)


def nearest_allowed(spec: ParamSpec, value: float) -> float:
    v = min(spec.max, max(spec.min, _js_round(value) if spec.integer else value))
    return 0.0 if v == 0 else v


def _value_of(spec: ParamSpec, v: float) -> float:
    return int(v) if spec.integer and math.isfinite(v) else float(v)


def _read_number(spec: ParamSpec, text: str) -> tuple[float, Optional[str]]:
    key = spec.key
    fallback = spec.default
    allowed = f"allowed: {describe_range(spec)}"
    trimmed = js_trim(text)
    if trimmed == "":
        return fallback, f"{key} is empty; using {js_string(fallback)} ({allowed})"
    if not is_decimal(trimmed):
        return fallback, f"{key}={show(text)} is not a number; using {js_string(fallback)} ({allowed})"
    raw = float(trimmed)
    value = nearest_allowed(spec, raw)
    if value != raw:
        why = "is out of range" if (not math.isfinite(raw) or raw < spec.min or raw > spec.max) else "is not a whole number"
        return _value_of(spec, value), f"{key}={show(trimmed)} {why}; using {js_string(value)} ({allowed})"
    return _value_of(spec, value), None


def correct_param(name: str, value: Any) -> tuple[float, Optional[str]]:
    """The nearest valid value for one parameter from anything typed, with the sentence if it changed."""
    spec = PARAM_SPEC.get(name)
    if spec is None:
        raise TypeError(f"name must be one of {', '.join(s.name for s in PARAM_SPECS)}, got {show(name)}")
    if isinstance(value, str):
        return _read_number(spec, value)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return _read_number(spec, js_string(float(value)))
    return spec.default, (
        f"{spec.key}={show(value)} is not a number; using {js_string(spec.default)} (allowed: {describe_range(spec)})"
    )


def truncate_seed(seed: str) -> tuple[str, Optional[str]]:
    cut = seed[: LIMITS.max_seed_length]
    if cut == seed:
        return seed, None
    m = LIMITS.max_seed_length
    return cut, f"seed is longer than {m} characters; using its first {m}"


def _order_pairs(params: dict[str, float], problems: list[str]) -> None:
    for lo, hi in ORDERED_PAIRS:
        if params[lo] > params[hi]:
            problems.append(
                f"{PARAM_SPEC[lo].key}={js_string(params[lo])} is above {PARAM_SPEC[hi].key}={js_string(params[hi])}; "
                "swapped them"
            )
            params[lo], params[hi] = params[hi], params[lo]


_IGNORED = "ignoring via (using the seed's via points)"


def read_via(text: str) -> tuple[Optional[list[dict[str, float]]], list[str]]:
    """A ``via`` value read by SPEC.md's rules; never raises."""

    def ignored(problem: str) -> tuple[None, list[str]]:
        return None, [f"{problem}; {_IGNORED}"]

    if text == "":
        return ignored("via is empty")
    mx = LIMITS.max_link_via_points
    count = text.count(";") + 1
    if count > mx:
        return ignored(f"via holds {count} tuples, more than the {mx} a link may carry")
    tuples = text.split(";")
    values: list[float] = []
    for i in range(count):
        tup = tuples[i]
        if tup == "":
            return ignored(f"via tuple {i} is empty")
        fields = tup.split(",")
        if len(fields) != 6:
            return ignored(f"via tuple {i} ({show(tup)}) has {len(fields)} values, not 6")
        for f in fields:
            if f == "":
                return ignored(f"via tuple {i} has an empty value")
            if not is_decimal(f):
                return ignored(f"via tuple {i} holds {show(f)}, which is not a number")
            values.append(float(f))
    problems: list[str] = []
    limit = float(LIMITS.max_via_value)
    clamped = 0
    for k, v in enumerate(values):
        if -limit <= v <= limit:
            continue
        used = limit if v > 0 else -limit
        values[k] = used
        if clamped == 0:
            i = k // 6
            where = f"via tuple {i} {VIA_FIELDS[k - 6 * i]}={show(tuples[i].split(',')[k - 6 * i])}"
            problems.append(
                f"{where} is out of range; using {js_string(used)} (allowed: {js_string(-limit)} to {js_string(limit)})"
            )
        clamped += 1
    if clamped > 1:
        problems[0] += f" (and {clamped - 1} more values out of range, clamped alike)"
    points = [dict(zip(VIA_FIELDS, values[o : o + 6])) for o in range(0, len(values), 6)]
    return points, problems


_SCHEME = re.compile(r"^[a-z][a-z0-9+.-]*:", re.IGNORECASE)


def _without_fragment(query: str) -> str:
    hash_at = query.find("#")
    return query if hash_at == -1 else query[:hash_at]


def link_query(link: str) -> str:
    """query.ts's linkQuery: the query of a share link however it comes (a whole URL, a relative
    one, "?seed=…", a bare query, or the hash form "#seed=…")."""
    text = js_trim(link)
    if _SCHEME.match(text):
        try:
            parts = urlsplit(text)
        except ValueError:
            parts = None
        if parts is not None:
            search = parts.query
            return search if search != "" else re.sub(r"^\?", "", parts.fragment)
    if text.startswith("#"):
        return re.sub(r"^\?", "", text[1:])
    if text.startswith("?"):
        return _without_fragment(text[1:])
    mark = text.find("?")
    hash_at = text.find("#")
    end = min(len(text) if mark == -1 else mark, len(text) if hash_at == -1 else hash_at)
    head = text[:end]
    if end == len(text) or re.search(r"[=&]", head):
        return _without_fragment(text)
    query = _without_fragment(text[mark + 1 :]) if mark != -1 and (hash_at == -1 or mark < hash_at) else ""
    if query != "" or hash_at == -1:
        return query
    return re.sub(r"^\?", "", text[hash_at + 1 :])


def parse_query(query: Union[str, Sequence[tuple[str, str]]]) -> ParsedQuery:
    """A share link read back: a query (with or without "?"), a whole link, or (name, value) pairs.

    Never raises: whatever arrives, the result is a valid state, and ``problems`` says in a sentence
    each what was corrected or ignored (as JavaScript's ``parseQuery``).
    """
    problems: list[str] = []
    params: dict[str, float] = dict(DEFAULT_PARAMS)
    seed: Optional[str] = None
    if isinstance(query, str):
        pairs = form_decode_pairs(link_query(query))
    else:
        try:
            pairs = [(str(k), str(v)) for k, v in query]
        except Exception:
            pairs = []
            problems.append("the link's query could not be read; using the defaults")
    seen: dict[str, int] = {}
    retime_texts: dict[str, str] = {}
    track_texts: dict[str, str] = {}
    via_text: Optional[str] = None
    count_key: Optional[float] = None
    for key, value in pairs:
        times = seen.get(key, 0) + 1
        seen[key] = times
        if times > 1:
            if times == 2:
                problems.append(f"{show(key)} is given more than once; using the first")
            continue
        if key == SEED_KEY:
            if value == "":
                problems.append("seed is empty; using a new random seed")
            else:
                seed, problem = truncate_seed(value)
                if problem is not None:
                    problems.append(problem)
            continue
        if key == FORMAT_KEY:
            if js_trim(value) != str(FORMAT_VERSION):
                problems.append(
                    f"format version fv={show(value)} is not one this release knows; "
                    f"reading the link as version {FORMAT_VERSION}"
                )
            continue
        if key == VIA_KEY:
            via_text = value
            continue
        if key in RETIME_KEYS:
            retime_texts[key] = value
            continue
        if key in TRACK_KEYS:
            track_texts[key] = value
            continue
        spec = next((s for s in PARAM_SPECS if s.key == key), None)
        if spec is None:
            problems.append(f"unknown key {show(key)} ignored")
            continue
        v, problem = _read_number(spec, value)
        params[spec.name] = v
        if spec.name == "via_point_count":
            count_key = v
        if problem is not None:
            problems.append(problem)
    _order_pairs(params, problems)
    via_points = None
    if via_text is not None:
        via_points, via_problems = read_via(via_text)
        problems.extend(via_problems)
        if via_points is not None:
            if count_key is not None and count_key != len(via_points):
                problems.append(
                    f"n={js_string(count_key)} disagrees with the {len(via_points)} tuples of via; using {len(via_points)}"
                )
            params["via_point_count"] = len(via_points)
    retime = read_retime_query(retime_texts, problems)
    track = read_track_query(track_texts, params, via_points is not None, problems)
    if len(problems) > MAX_PROBLEMS:
        more = len(problems) - (MAX_PROBLEMS - 1)
        del problems[MAX_PROBLEMS - 1 :]
        problems.append(f"and {more} more problems")
    return ParsedQuery(params=params, seed=seed, via_points=via_points, problems=problems, retime=retime, track=track)


# -- an exported JSON read back -----------------------------------------------------------------
@dataclass
class ParsedJSON:
    """What an exported JSON file says: the state to generate, or Nones and the reason."""

    params: Optional[dict[str, float]]
    seed: Optional[str]
    via_points: Optional[list[dict[str, float]]]
    problems: list[str] = field(default_factory=list)
    #: A track's keys (the JSON's ``track`` object {width, gap, kmax}), or None: not a track.
    track: Optional[dict[str, float]] = None
    #: The driving limits (the JSON's ``retime`` object), or None.
    retime: Optional[dict[str, Any]] = None


MAX_JSON_LENGTH = 32 * 1024 * 1024
_MAX_DEPTH = 8
_FORMAT = "quintic-loops"


class _Refusal(Exception):
    pass


def _js_show(value: Any) -> str:
    """show() for a value parsed from JSON, as JavaScript names it."""
    if value is None:
        return "null"
    if value is True:
        return "true"
    if value is False:
        return "false"
    if isinstance(value, list):
        return "an array"
    if isinstance(value, dict):
        return "a object"
    return show(value)


def _nesting_depth(text: str, limit: int) -> int:
    depth = deepest = 0
    in_string = False
    k = 0
    n = len(text)
    while k < n:
        c = text[k]
        if in_string:
            if c == "\\":
                k += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
        elif c in "[{":
            depth += 1
            if depth > deepest:
                deepest = depth
                if deepest > limit:
                    return deepest
        elif c in "]}":
            depth -= 1
        k += 1
    return deepest


def _record(value: Any, name: str) -> dict:
    if not isinstance(value, dict):
        raise _Refusal(f"{name} must be an object, got {_js_show(value)}")
    return value


def _is_num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _read(text: Any) -> ParsedJSON:
    problems: list[str] = []
    if not isinstance(text, str):
        raise _Refusal(f"the file must be text, got {show(text)}")
    units = len(text.encode("utf-16-le", "surrogatepass")) // 2
    if units > MAX_JSON_LENGTH:
        raise _Refusal(
            f"the file is {units} characters long, more than the {MAX_JSON_LENGTH} read (the largest export is about 20 MB)"
        )
    if js_trim(text) == "":
        raise _Refusal("the file is empty")
    if _nesting_depth(text, _MAX_DEPTH) > _MAX_DEPTH:
        raise _Refusal(f"the file nests arrays or objects more than {_MAX_DEPTH} deep; an export nests 4")

    def _constant(name: str) -> float:
        raise ValueError(name)

    try:
        parsed = json.loads(text, parse_constant=_constant)
    except (ValueError, RecursionError):
        raise _Refusal("the file is not JSON (it does not parse)") from None

    def holds_proto(v: Any) -> bool:
        if isinstance(v, list):
            return any(holds_proto(x) for x in v)
        if isinstance(v, dict):
            return "__proto__" in v or any(holds_proto(x) for x in v.values())
        return False

    if holds_proto(parsed):
        raise _Refusal('the file holds a "__proto__" key, which no export has')
    root = _record(parsed, "the file")
    fmt = root.get("format")
    if fmt != _FORMAT:
        raise _Refusal(f'the file is not a Quintic Loops export (its format is {_js_show(fmt) if "format" in root else "undefined"}, not "{_FORMAT}")')
    version = root.get("formatVersion")
    if not (_is_num(version) and version == FORMAT_VERSION):
        shown = _js_show(version) if "formatVersion" in root else "undefined"
        raise _Refusal(f"the file's formatVersion is {shown}; this release reads format {FORMAT_VERSION}")
    seed_value = root.get("seed")
    if not isinstance(seed_value, str) or seed_value == "":
        shown = _js_show(seed_value) if "seed" in root else "undefined"
        raise _Refusal(f"seed must be text of 1 to 64 characters, got {shown}")
    seed, cut_problem = truncate_seed(normalize_seed(seed_value))
    problem = seed_problem(seed)
    if problem is not None:
        raise _Refusal(problem)
    if cut_problem is not None:
        problems.append(cut_problem)
    obj = _record(root.get("params"), "params")
    params: dict[str, float] = {}
    for spec in PARAM_SPECS:
        raw = obj.get(spec.js_name)
        if not _is_num(raw):
            got = "nothing" if spec.js_name not in obj else _js_show(raw)
            raise _Refusal(f"params.{spec.js_name} must be {describe_range(spec)}, got {got}")
        rawf = float(raw)
        used = nearest_allowed(spec, rawf)
        if used != rawf:
            why = "is out of range" if (not math.isfinite(rawf) or rawf < spec.min or rawf > spec.max) else "is not a whole number"
            problems.append(
                f"params.{spec.js_name}={js_string(rawf)} {why}; using {js_string(used)} (allowed: {describe_range(spec)})"
            )
        params[spec.name] = _value_of(spec, used)
    for lo, hi in ORDERED_PAIRS:
        if params[lo] > params[hi]:
            problems.append(
                f"params.{PARAM_SPEC[lo].js_name}={js_string(params[lo])} is above "
                f"params.{PARAM_SPEC[hi].js_name}={js_string(params[hi])}; swapped them"
            )
            params[lo], params[hi] = params[hi], params[lo]
    edited = root.get("edited", False)
    if edited is None:
        edited = False
    if not isinstance(edited, bool):
        raise _Refusal(f"edited must be true, false or absent, got {_js_show(edited)}")
    via_points = None
    if edited:
        via_points = _read_via_points(root.get("viaPoints"), problems)
        if params["via_point_count"] != len(via_points):
            problems.append(
                f"params.viaPointCount={js_string(params['via_point_count'])} disagrees with the "
                f"{len(via_points)} via points; using {len(via_points)}"
            )
            params["via_point_count"] = len(via_points)
    # A track's object names its keys by option (width, gap, kmax); the link reads them as track, gap, kmax.
    track_texts = object_texts(root.get("track"), "track", ("width", "gap", "kmax"), "track" in root, problems)
    if "width" in track_texts:
        track_texts = {"track": track_texts.pop("width"), **track_texts}
    track = read_track_query(track_texts, params, via_points is not None, problems)
    retime_texts = object_texts(root.get("retime"), "retime", RETIME_KEYS, "retime" in root, problems)
    retime = read_retime_query(retime_texts, problems)
    return ParsedJSON(params=params, seed=seed, via_points=via_points, problems=problems, track=track, retime=retime)


def _read_via_points(value: Any, problems: list[str]) -> list[dict[str, float]]:
    mx = LIMITS.max_via_points
    if not isinstance(value, list):
        raise _Refusal(f"viaPoints must be an array of 1 to {mx} via points, got {_js_show(value) if value is not None else 'undefined'}")
    if len(value) < 1 or len(value) > mx:
        raise _Refusal(f"viaPoints must hold 1 to {mx} via points, got {len(value)}")
    limit = float(LIMITS.max_via_value)
    points = []
    clamped = 0
    for i, item in enumerate(value):
        obj = _record(item, f"viaPoints[{i}]")
        point: dict[str, float] = {}
        for key in VIA_FIELDS:
            v = obj.get(key)
            if not _is_num(v):
                raise _Refusal(f"viaPoints[{i}].{key} must be a number, got {_js_show(v) if key in obj else 'undefined'}")
            fv = float(v)
            if -limit <= fv <= limit:
                point[key] = fv
            else:
                point[key] = limit if fv > 0 else -limit
                if clamped == 0:
                    problems.append(
                        f"viaPoints[{i}].{key}={js_string(fv)} is out of range; using {js_string(point[key])} "
                        f"(allowed: {js_string(-limit)} to {js_string(limit)})"
                    )
                clamped += 1
        points.append(point)
    if clamped > 1:
        problems[-1] += f" (and {clamped - 1} more values out of range, clamped alike)"
    return points


def from_json(text: str) -> ParsedJSON:
    """An exported JSON file (to_json's, or the app's Export JSON) read back into the state it
    describes: ``generate(parsed.params, parsed.seed, parsed.via_points)`` gives the file again.
    Never raises: a file that is not an export gives Nones and one sentence saying why."""
    try:
        return _read(text)
    except _Refusal as refusal:
        return ParsedJSON(params=None, seed=None, via_points=None, problems=[str(refusal)])
    except Exception:
        return ParsedJSON(params=None, seed=None, via_points=None, problems=["the file could not be read"])
