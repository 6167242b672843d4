"""``generate --from FILE`` (src/cli/generate.ts's readFromFile and handLoop): the loop a file
Quintic Loops wrote holds (a JSON export, an SVG, a PNG, a video, a GIF, a CSV with its link line),
read strictly: a file whose values had to be corrected is refused, naming the first. A drawn
track comes back as its keys (drawn again), an edited one as its via points with its keys
(hand_track), a retimed file's limits as flags under those given on the command line."""

from __future__ import annotations

import errno
import json
import os
from dataclasses import dataclass
from typing import Any, Mapping, Optional

from ._cli_errors import UsageError
from ._jsnum import js_string
from .codec import VIA_KEY
from .files import from_file
from .params import PARAM_SPECS

#: Files past this are refused unread (from_file reads at most this).
MAX_FROM_BYTES = 512 * 1024 * 1024


@dataclass
class FromFile:
    """What --from gives: the loop, and a drawn track's keys or an edited track's keys."""

    params: dict[str, float]
    seed: str
    via_points: Optional[list[dict[str, float]]]
    track: Optional[dict[str, float]]
    hand_track: Optional[dict[str, float]]


def read_from_file(values: dict[str, object], path: str) -> FromFile:
    """The file's loop; its retiming limits are merged into ``values`` (flags given win)."""
    given = [k for k in ("seed", "query", VIA_KEY, *(s.key for s in PARAM_SPECS)) if values.get(k) is not None]
    if given:
        raise UsageError(f"--from gives the whole loop; leave out --{given[0]}")
    where = json.dumps(path, ensure_ascii=False)
    try:
        size = os.stat(path).st_size
        if size > MAX_FROM_BYTES:
            raise UsageError(f"--from {where} is {size} bytes, more than the {MAX_FROM_BYTES} read")
        with open(path, "rb") as handle:
            data = handle.read()
    except OSError as error:
        code = "no such file" if isinstance(error, FileNotFoundError) else errno.errorcode.get(error.errno or 0, str(error))
        raise UsageError(f"--from {where} cannot be read ({code})") from None
    parsed = from_file(data)
    if parsed.params is None or parsed.seed is None:
        raise UsageError(f"--from {where}: {parsed.problems[0]}")
    if parsed.problems:
        raise UsageError(f"--from {where}: {parsed.problems[0]} (a file written by Quintic Loops needs no correction)")
    for key, value in (parsed.retime or {}).items():
        values.setdefault(key, value if isinstance(value, str) else js_string(value))
    drawn = parsed.via_points is None
    return FromFile(
        params=parsed.params,
        seed=parsed.seed,
        via_points=parsed.via_points,
        track=parsed.track if drawn else None,
        hand_track=None if drawn else parsed.track,
    )


def hand_loop(request: FromFile) -> Any:
    """The loop of a file's track whose via points were set by hand, with its track object."""
    from .generate import generate
    from .track_files import hand_track

    generated = generate(request.params, request.seed, request.via_points)
    keys: Mapping[str, Any] = request.hand_track or {}
    try:
        return hand_track(generated, keys.get("width"), keys.get("gap", 0), keys.get("kmax"))
    except (ValueError, TypeError) as error:
        raise UsageError(f"--from: {error}") from None
