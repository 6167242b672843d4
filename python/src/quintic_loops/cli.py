"""``python -m quintic_loops``: the JavaScript command's ``generate`` (src/cli), with its flags,
its sentences and its exit statuses: 0 done, 1 failed while writing, 2 bad flags or values
(nothing written), 130 interrupted."""

from __future__ import annotations

import json
import os
import re
import sys
from typing import Callable, Optional, Sequence

from . import __version__
from ._cli_drive import DRIVE_FLAGS, DRIVE_FORMATS, drive_document, retime_of_flags
from ._cli_errors import EXIT_FAILURE, EXIT_INTERRUPTED, EXIT_OK, EXIT_USAGE, UsageError, quote
from ._cli_from import hand_loop, read_from_file
from ._cli_help import GENERATE_HELP, MAIN_HELP
from ._cli_track_files import map_base, track_file, write_map
from ._cli_track import TRACK_FLAGS, TRACK_FORMATS, check_track_flags, read_track, track_keys, track_of, track_query
from ._jsnum import js_string
from .codec import FORMAT_KEY, SEED_KEY, VIA_KEY, correct_param, form_decode_pairs, link_query, parse_query
from .export import to_csv, to_json
from .generate import FORMAT_VERSION, evenly_spaced_points, generate
from .params import LIMITS, ORDERED_PAIRS, PARAM_SPEC, PARAM_SPECS, describe_range, seed_problem
from .svg import file_metadata, link_comment, to_svg

NAME = "quintic-loops"
GENERATE_FORMATS = ("json", "svg", "csv", "query")
__all__ = ["EXIT_FAILURE", "EXIT_INTERRUPTED", "EXIT_OK", "EXIT_USAGE", "UsageError", "main", "quote", "run_generate"]

#: name → (takes a value, short letter)
CONTOUR_FLAGS = {s.key: (True, None) for s in PARAM_SPECS} | {"via": (True, None), "query": (True, None)}
GENERATE_FLAGS = CONTOUR_FLAGS | {
    "format": (True, "f"), "out": (True, "o"), "help": (False, "h"), "plain": (False, None),
    "seed": (True, "s"), "even": (True, None), "from": (True, None), "comment": (False, None),
} | DRIVE_FLAGS | TRACK_FLAGS
KNOWN_KEYS = [SEED_KEY, FORMAT_KEY, *(s.key for s in PARAM_SPECS), VIA_KEY]
#: Keys a --query may carry that are flags of their own (the limits, the track keys): flags beside it win.
FLAG_KEYS = ["vmax", "alat", "along", "adec", "grip", "track", "gap", "kmax"]


def _edit_distance(a: str, b: str) -> int:
    x, y = a.lower(), b.lower()
    previous = list(range(len(y) + 1))
    for i in range(1, len(x) + 1):
        row = [i]
        for j in range(1, len(y) + 1):
            row.append(min(previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (x[i - 1] != y[j - 1])))
        previous = row
    return previous[-1]


def _nearest(key: str, known: Sequence[str]) -> Optional[str]:
    best, distance = None, 10**9
    for name in known:
        d = _edit_distance(key, name)
        if d < distance:
            best, distance = name, d
    if best is None:
        return None
    return best if distance <= max(1, max(len(key), len(best)) // 3) else None


def _allowed_value(name: str) -> Optional[str]:
    spec = next((s for s in PARAM_SPECS if s.key == name), None)
    if spec is not None:
        return describe_range(spec)
    if name == "seed":
        return f"1 to {LIMITS.max_seed_length} characters"
    if name == "via":
        return "x,y,vx,vy,ax,ay;… (one tuple a via point)"
    if name == "query":
        return "a share link or its query"
    return None


def read_flags(command: str, args: Sequence[str], flags: dict) -> dict[str, object]:
    """node:util parseArgs, strict, with the JavaScript command's sentences."""
    shorts = {short: name for name, (_, short) in flags.items() if short}
    values: dict[str, object] = {}
    raw_names: dict[str, str] = {}
    k = 0
    while k < len(args):
        arg = args[k]
        k += 1
        if arg.startswith("--"):
            name, eq, inline = arg[2:].partition("=")
            raw = "--" + name
        elif arg.startswith("-") and len(arg) > 1:
            name = shorts.get(arg[1], "")
            raw = arg[:2]
            eq, inline = ("=", arg[2:]) if len(arg) > 2 else ("", "")
            if name == "":
                raise UsageError(f"{command}: unknown flag {arg[:2]}")
        else:
            raise UsageError(f"{command}: unexpected argument {json.dumps(arg, ensure_ascii=False)} (every value follows its flag)")
        if name not in flags:
            near = _nearest(name, list(flags))
            hint = "" if near is None else f"; did you mean --{near}?"
            raise UsageError(f"{command}: unknown flag --{name}{hint}")
        takes_value = flags[name][0]
        if name in raw_names:
            first = raw_names[name]
            also = "" if first == raw else f" (as {first} and {raw})"
            raise UsageError(f"{command}: --{name} is given twice{also}; give each flag once")
        raw_names[name] = raw
        if takes_value:
            if eq:
                values[name] = inline
            elif k < len(args) and not args[k].startswith("-"):
                values[name] = args[k]
                k += 1
            elif k < len(args) and args[k] != "-":
                raise UsageError(f"{command}: --{name} needs a value; write a negative one as --{name}=-100")
            elif k < len(args):
                values[name] = args[k]
                k += 1
            else:
                allowed = _allowed_value(name)
                raise UsageError(f"{command}: --{name} needs a value{'' if allowed is None else f' (allowed: {allowed})'}")
        else:
            if eq:
                raise UsageError(f"{command}: --{name} takes no value (it is on when given)")
            values[name] = True
    return values


def _param_text_problem(spec, value: str) -> Optional[str]:  # type: ignore[no-untyped-def]
    _, problem = correct_param(spec.name, value)
    if problem is None:
        return None
    m = re.search(r"is empty|is not a number|is out of range|is not a whole number", problem)
    return f"{m.group(0) if m else 'is not allowed'} (allowed: {describe_range(spec)})"


class _Search:
    """URLSearchParams' get/set/has over (key, value) pairs."""

    def __init__(self) -> None:
        self.pairs: list[list[str]] = []

    def has(self, key: str) -> bool:
        return any(p[0] == key for p in self.pairs)

    def get(self, key: str) -> Optional[str]:
        return next((p[1] for p in self.pairs if p[0] == key), None)

    def set(self, key: str, value: str) -> None:
        for k, p in enumerate(self.pairs):
            if p[0] == key:
                p[1] = value
                self.pairs = self.pairs[: k + 1] + [q for q in self.pairs[k + 1 :] if q[0] != key]
                return
        self.pairs.append([key, value])


def read_contour(values: dict[str, object]):  # type: ignore[no-untyped-def]
    """The contour flags and --query as one link, checked strictly; the --query's FLAG_KEYS are
    merged into ``values`` under the flags given (they win), as mergeQueryFlags does."""
    search = _Search()
    origin: dict[str, str] = {}
    query_flags: dict[str, str] = {}
    link = values.get("query")
    if isinstance(link, str):
        for key, value in form_decode_pairs(link_query(link)):
            if key in FLAG_KEYS:
                if key in query_flags:
                    raise UsageError(f"--query: key {quote(key)} is given more than once")
                query_flags[key] = value
                continue
            if key not in KNOWN_KEYS:
                raise UsageError(f"--query: unknown key {quote(key)} (allowed: {', '.join(KNOWN_KEYS + FLAG_KEYS)})")
            if search.has(key):
                raise UsageError(f"--query: key {quote(key)} is given more than once")
            search.set(key, value)
            origin[key] = f"--query {key}"
    for key in [SEED_KEY, *(s.key for s in PARAM_SPECS), VIA_KEY]:
        value = values.get(key)
        if isinstance(value, str):
            search.set(key, value)
            origin[key] = f"--{key}"
    fv = search.get(FORMAT_KEY)
    if fv is not None and fv.strip() != str(FORMAT_VERSION):
        raise UsageError(f"--query fv={quote(fv)} is not a format this release knows (allowed: {FORMAT_VERSION})")
    for spec in PARAM_SPECS:
        value = search.get(spec.key)
        if value is None:
            continue
        problem = _param_text_problem(spec, value)
        if problem is not None:
            raise UsageError(f"{origin[spec.key]}={quote(value)} {problem}")
    seed = search.get(SEED_KEY)
    if seed is not None:
        problem = seed_problem(seed)
        if problem is not None:
            raise UsageError(f"{origin[SEED_KEY]}={quote(seed)}: {problem}")
    for lo, hi in ORDERED_PAIRS:
        a, b = PARAM_SPEC[lo], PARAM_SPEC[hi]
        low = float(search.get(a.key) or a.default)
        high = float(search.get(b.key) or b.default)
        if low > high:
            def where(spec, value):  # type: ignore[no-untyped-def]
                v = js_string(value)
                return f"{origin[spec.key]}={v}" if spec.key in origin else f"{spec.key}={v} (the default)"

            raise UsageError(f"{where(a, low)} is above {where(b, high)} (allowed: {a.key} at most {b.key})")
    parsed = parse_query([(k, v) for k, v in search.pairs])
    if parsed.problems:
        label = origin.get(VIA_KEY, "--query")
        problem = re.sub(r"; using [^(]*\(", " (", parsed.problems[0])
        problem = re.sub(r"; ignoring via.*$", "", problem)
        raise UsageError(f"{label}: {problem}")
    for key, value in query_flags.items():
        values.setdefault(key, value)
    return parsed.params, seed, parsed.via_points


def _whole_number(values: dict[str, object], name: str, lo: int, hi: int, fallback: int) -> int:
    raw = values.get(name)
    if not isinstance(raw, str):
        return fallback
    trimmed = raw.strip()
    ok = re.fullmatch(r"\+?[0-9]+", trimmed) is not None
    value = int(trimmed) if ok else None
    if value is None or value > 2**53 - 1 or value < lo or value > hi:
        raise UsageError(f"--{name} {quote(raw)} is not allowed (allowed: a whole number from {lo} to {hi})")
    return value


def _svg_tolerance(g) -> float:  # type: ignore[no-untyped-def]
    b = g.contour.bounds
    return max(0.05, 1e-6 * max(b["max_x"] - b["min_x"], b["max_y"] - b["min_y"]))


def run_generate(args: Sequence[str], write: Callable[[str], None]) -> int:
    values = read_flags("generate", args, GENERATE_FLAGS)
    if values.get("help") is True:
        write(GENERATE_HELP)
        return EXIT_OK
    source = values.get("from")
    request = read_from_file(values, source) if isinstance(source, str) else None
    params, seed, via = read_contour(values) if request is None else (request.params, request.seed, request.via_points)
    if seed is None:
        raise UsageError("generate: --seed is required (1 to 64 characters), or seed= in --query")
    fmt = values.get("format", "json")
    formats = (*GENERATE_FORMATS, *DRIVE_FORMATS, *TRACK_FORMATS)
    if fmt not in formats:
        raise UsageError(f"--format {quote(str(fmt))} is not allowed (allowed: {', '.join(formats)})")
    if values.get("plain") is True and fmt != "svg":
        raise UsageError("--plain goes with --format svg")
    if "even" in values and fmt != "csv":
        raise UsageError("--even goes with --format csv")
    if "comment" in values and fmt != "csv":
        raise UsageError("--comment goes with --format csv")
    even = _whole_number(values, "even", 1, 1_000_000, 0)
    check_track_flags(values, str(fmt), request is not None and (request.track or request.hand_track) is not None)
    if request is not None and values.get("track") is not None:
        raise UsageError("--from gives the whole loop; leave out --track")
    track = read_track(values, params) if request is None else request.track
    if track is not None and via is not None:
        raise UsageError("--track draws its own via points (the format's rule for tracks); leave out --via")
    out = values.get("out")
    if fmt == "ros-map":
        if out is None or out == "-":
            raise UsageError("--format ros-map writes two files: give --out NAME for NAME.png and NAME.yaml")
        loop = hand_loop(request) if track is None else track_of(params, seed, track)  # type: ignore[arg-type]
        write_map(loop, values, map_base(str(out)))
        return EXIT_OK
    target = None if out is None or out == "-" else str(out)
    tmp = None
    if target is not None:
        if os.path.isdir(target):
            raise UsageError(f"--out {json.dumps(target)} is a folder (a file is wanted)")
        tmp = os.path.join(os.path.dirname(os.path.abspath(target)), f".{os.path.basename(target)}.{os.getpid()}.tmp")
        try:
            handle = open(tmp, "w", encoding="utf-8", newline="")
        except OSError as error:
            why = "its folder does not exist" if isinstance(error, FileNotFoundError) else (error.strerror or str(error))
            raise UsageError(f"--out {json.dumps(target)} cannot be written ({why})") from None
    try:
        hand = request is not None and request.hand_track is not None
        g = track_of(params, seed, track) if track is not None else hand_loop(request) if hand else generate(params, seed, via)  # type: ignore[arg-type]
        if fmt in TRACK_FORMATS:
            document = str(track_file(g, str(fmt), values, "")[0][1])
        elif fmt in DRIVE_FORMATS:
            document = drive_document(g, str(fmt), values)
        elif getattr(g, "track", None) is not None and fmt == "query":
            document = track_query(g, track_keys(g.track), retime_of_flags(g, values)) + "\n"
        else:
            document = _loop_document(g, str(fmt), values, even, retime_of_flags(g, values))
        if tmp is None:
            write(document)
        else:
            handle.write(document)
            handle.close()
            os.replace(tmp, target)  # type: ignore[arg-type]
            tmp = None
    finally:
        if tmp is not None:
            handle.close()
            if os.path.exists(tmp):
                os.remove(tmp)
    return EXIT_OK


def _loop_document(g, fmt: str, values: dict[str, object], even: int, retime) -> str:  # type: ignore[no-untyped-def]
    """formats.ts's formatLoop: json, query, csv or svg, carrying the retimed lap's limits."""
    if fmt == "json":
        return to_json(g, retime=retime)
    if fmt == "query":
        from .codec import to_query

        via = g.contour.via_array if g.edited else None
        return to_query(g.params, g.seed, via, retime=None if retime is None else retime.limits) + "\n"
    if fmt == "csv":
        pts = evenly_spaced_points(g.contour, even) if even > 0 else g.random_points
        head = (link_comment(file_metadata(g, retime=retime)) or "") if values.get("comment") is True else ""
        return head + to_csv(pts)
    plain = values.get("plain") is True
    return to_svg(
        g.contour,
        tolerance=_svg_tolerance(g),
        show_via_points=not plain,
        random_points=None if plain else g.random_points,
        metadata=file_metadata(g, retime=retime),
    )


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    out = sys.stdout

    def write(text: str) -> None:
        out.buffer.write(text.encode("utf-8")) if hasattr(out, "buffer") else out.write(text)
        out.flush()

    try:
        if not argv:
            sys.stderr.write(MAIN_HELP)
            return EXIT_USAGE
        command, rest = argv[0], argv[1:]
        if command == "generate":
            return run_generate(rest, write)
        if command == "help":
            if rest[:1] == ["generate"]:
                return run_generate(["--help"], write)
            write(MAIN_HELP)
            return EXIT_OK
        if command in ("--help", "-h"):
            write(MAIN_HELP)
            return EXIT_OK
        if command in ("--version", "-V"):
            write(f"{__version__}\n")
            return EXIT_OK
        raise UsageError(f"unknown command {json.dumps(command)} (commands: generate; see --help)")
    except UsageError as error:
        sys.stderr.write(f"{NAME}: {error}\n")
        return EXIT_USAGE
    except KeyboardInterrupt:
        sys.stderr.write(f"\r\x1b[2K{NAME}: interrupted (SIGINT); nothing written\n")
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return EXIT_OK
    except (OSError, ValueError, TypeError) as error:
        sys.stderr.write(f"{NAME}: {error}\n")
        return EXIT_FAILURE
