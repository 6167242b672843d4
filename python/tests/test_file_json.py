"""to_json of a track (its ``track`` object) and of a retimed loop (``retime=``: its ``retime``
object), with the link keys they add to ``query``: the JavaScript core's bytes (Node writes them
live: python/tests/node/fileJSON.ts). Refusals name what was given."""

from __future__ import annotations

import json

import pytest

from conftest import run_node
from quintic_loops import from_json, generate, generate_track, retime, to_json
from quintic_loops.params import PARAM_SPECS

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}


def snake(params: dict) -> dict:
    return {SNAKE[k]: v for k, v in params.items()}


@pytest.fixture(scope="module")
def cases(tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    out = tmp_path_factory.mktemp("node") / "file-json.jsonl"
    done = run_node("python/tests/node/fileJSON.ts", str(out))
    assert done.returncode == 0, done.stderr[-4000:]
    return [json.loads(line) for line in out.read_text(encoding="utf-8").splitlines()]


def test_every_kind_was_written(cases):
    kinds = [c["kind"] for c in cases]
    assert kinds.count("track") == 12 and kinds.count("retime") == 25 and kinds.count("both") == 1


def loop_of(case: dict):
    if case["kind"] == "retime":
        return generate(snake(case["params"]), case["seed"])
    o = case["options"]
    return generate_track(snake(case["params"]), case["seed"], o["width"], o.get("gap", 0), o.get("kmax"))


@pytest.fixture(scope="module")
def made(cases: list[dict]) -> list[tuple[dict, object, object]]:
    """Each case's loop and (when it has limits) its retimed lap, made once."""
    out = []
    for case in cases:
        loop = loop_of(case)
        out.append((case, loop, retime(loop.contour, case["limits"]) if "limits" in case else None))
    return out


def test_tracks_and_retimed_loops_give_the_javascript_bytes(made):
    for case, loop, profile in made:
        assert to_json(loop, retime=profile) == case["json"], (case["kind"], case["seed"])


def test_the_objects_read_back(made):
    for case, _loop, profile in made:
        if profile is None:
            continue
        read = from_json(case["json"])
        # The limits as given: adec equal to along is along's default, so not written.
        assert read.retime == profile.limits
        assert read.problems == []


def test_refusals_name_the_value():
    loop = generate({}, "misty-heron-42")
    with pytest.raises(TypeError, match=r"retime must be retime\(contour, limits\) of this loop, got"):
        to_json(loop, retime={"vmax": 30})
    other = retime(generate({}, "another").contour, {"vmax": 5})
    with pytest.raises(TypeError, match=r"retime must be retime\(contour, limits\) of this loop, got"):
        to_json(loop, retime=other)
    # Without a profile, the bytes are format 1's as always.
    assert to_json(loop, retime=None) == to_json(loop)
