"""The track files in Python give the core's bytes (issue 19, issue 17's files): the TUM CSV, the
edges' SVG and the ROS map's YAML of every golden track case, of some with scale, ds, page, pen and
map options, and of hand-set tracks are the bytes the TypeScript core writes (node/trackFiles.ts,
run live); the map's PNG is the same bytes and, decoded by Pillow, the same pixels. Independent
readers read them back: numpy.loadtxt as TUMFTM's import_track.py calls it, PyYAML as f1tenth_gym
and nav2_map_server read a map's YAML. Bad options get the core's sentences in Python names."""

from __future__ import annotations

import io
import json
import math
import re
import struct
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from PIL import Image

from quintic_loops import generate, generate_track, hand_track, to_json, to_ros_map, to_track_svg, to_tum_csv

from conftest import run_node


def snake(name: str) -> str:
    return re.sub(r"[A-Z]", lambda m: "_" + m.group(0).lower(), name)


def kwargs(options: dict) -> dict:
    return {snake(k): v for k, v in options.items()}


@pytest.fixture(scope="module")
def core() -> tuple[dict, Path]:
    """The JavaScript core's files (node/trackFiles.ts) and the folder holding its PNGs."""
    folder = Path(tempfile.mkdtemp(prefix="track-files-"))
    done = run_node("python/tests/node/trackFiles.ts", str(folder))
    assert done.returncode == 0, done.stderr[-4000:]
    return json.loads((folder / "track-files.json").read_text(encoding="utf-8")), folder


_TRACKS: dict[str, Any] = {}


def make(source: dict) -> Any:
    """The loop a record was written from, made again in Python (once per source)."""
    key = json.dumps(source, sort_keys=True)
    if key not in _TRACKS:
        params = kwargs(source["params"])
        if source["kind"] == "case":
            o = source["options"]
            _TRACKS[key] = generate_track(params, source["seed"], width=o["width"], gap=o.get("gap", 0), kmax=o.get("kmax"))
        else:
            loop = generate(params, source["seed"], via_points=source["via"])
            _TRACKS[key] = hand_track(loop, source["width"], source.get("gap", 0), source.get("kmax"))
    return _TRACKS[key]


def test_the_fixture_covers_cases_options_and_hand_set_tracks(core: tuple[dict, Path]) -> None:
    data, _ = core
    kinds = [f["source"]["kind"] for f in data["files"]]
    assert kinds.count("case") == 32 and kinds.count("hand") == 3
    assert sum(len(f["csv"]) for f in data["files"]) >= 60
    assert sum(len(f["svg"]) for f in data["files"]) >= 75
    assert len(data["maps"]) >= 60
    assert {snake(k) for m in data["maps"] for k in m["options"]} == {"scale", "resolution", "border", "image"}


def test_csv_svg_and_json_are_the_cores_bytes(core: tuple[dict, Path]) -> None:
    data, _ = core
    compared = 0
    for f in data["files"]:
        g = make(f["source"])
        assert to_json(g) == f["json"]
        for c in f["csv"]:
            assert to_tum_csv(g, **kwargs(c["options"])) == c["text"], (f["source"].get("seed"), c["options"])
            compared += 1
        for c in f["svg"]:
            assert to_track_svg(g, **kwargs(c["options"])) == c["text"], (f["source"].get("seed"), c["options"])
            compared += 1
    assert compared >= 140


def png_chunks(data: bytes) -> list[tuple[bytes, int]]:
    """Each chunk's type and length, walked by hand (independent of both encoders)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    at, out = 8, []
    while at < len(data):
        (n,) = struct.unpack(">I", data[at : at + 4])
        out.append((data[at + 4 : at + 8], n))
        at += 12 + n
    assert at == len(data)
    return out


def test_ros_maps_are_the_cores_yaml_png_bytes_and_pixels(core: tuple[dict, Path]) -> None:
    data, folder = core
    for m in data["maps"]:
        g = make(m["source"])
        png, text = to_ros_map(g, **kwargs(m["options"]))
        assert text == m["yaml"]
        theirs = (folder / m["file"]).read_bytes()
        # The core's own run-only deflate coder is ported, not zlib's: the bytes match too.
        assert png == theirs
        mine_image, their_image = Image.open(io.BytesIO(png)), Image.open(io.BytesIO(theirs))
        assert mine_image.mode == their_image.mode == "L"
        assert np.array_equal(np.asarray(mine_image), np.asarray(their_image))
        assert mine_image.info == their_image.info
        chunks = png_chunks(png)
        assert [c[0] for c in chunks] == [b"IHDR", b"IDAT", b"IEND"]  # no text chunks on either side
        assert chunks == png_chunks(theirs)


def test_the_csv_reads_back_with_numpy_loadtxt_as_tumftm_reads_it(core: tuple[dict, Path]) -> None:
    data, _ = core
    for f in data["files"]:
        g = make(f["source"])
        for c in f["csv"]:
            o = kwargs(c["options"])
            scale = o.get("scale", 1)
            text = to_tum_csv(g, **o)
            rows = np.loadtxt(io.StringIO(text), comments="#", delimiter=",")
            assert rows.ndim == 2 and rows.shape[1] == 4
            said = int(re.search(r"(\d+) rows ", text.splitlines()[1]).group(1))
            assert rows.shape[0] == said >= 3
            assert np.all(rows[:, 2] == 0.5 * g.track.width * scale) and np.all(rows[:, 3] == rows[:, 2])
            start = g.track.start
            assert (rows[0, 0], rows[0, 1]) == (start.x * scale, start.y * scale)
            step = (g.contour.length * scale) / said
            assert step <= o.get("ds", max(1, g.contour.length * scale / 10_000))
            chords = np.hypot(*(np.roll(rows[:, :2], -1, axis=0) - rows[:, :2]).T)
            # Chords of arcs of length step: never longer than the arc plus SPEC's 1e-9·L of each
            # end's tAtLength, and the closed polygon nearly the length.
            assert np.all(chords <= step + 2e-9 * g.contour.length * scale)
            # Schur: with |κ| ≤ K, an arc of length s has a chord of at least (2/K)·sin(K·s/2).
            K = g.track.stats.max_curvature / scale
            if K * step <= math.pi:
                assert np.all(chords >= (2 / K) * math.sin(K * step / 2) - 2e-9 * g.contour.length * scale)


def test_the_yaml_reads_back_with_pyyaml_and_maps_the_centre_line_to_free_pixels(core: tuple[dict, Path]) -> None:
    data, _ = core
    for m in data["maps"]:
        g = make(m["source"])
        o = kwargs(m["options"])
        png, text = to_ros_map(g, **o)
        doc = yaml.safe_load(text)
        assert set(doc) == {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}
        assert doc["image"] == o.get("image", "map.png")
        assert (doc["negate"], doc["occupied_thresh"], doc["free_thresh"], doc["mode"]) == (0, 0.65, 0.196, "trinary")
        assert isinstance(doc["resolution"], float) and all(isinstance(v, float) for v in doc["origin"])
        assert doc["origin"][2] == 0.0
        pixels = np.asarray(Image.open(io.BytesIO(png)))
        H, W = pixels.shape
        assert set(np.unique(pixels).tolist()) == {0, 254}
        # Every centre-line point (the CSV's rows at the map's scale) falls in a free pixel.
        scale = o.get("scale", 1)
        rows = np.loadtxt(io.StringIO(to_tum_csv(g, scale=scale)), comments="#", delimiter=",")
        ox, oy = doc["origin"][:2]
        res = doc["resolution"]
        col = np.floor((rows[:, 0] - ox) / res).astype(int)
        row = H - 1 - np.floor((rows[:, 1] - oy) / res).astype(int)
        assert np.all((0 <= col) & (col < W) & (0 <= row) & (row < H))
        # (A track that breaks a condition, alpha's hand-set bend tighter than w/2, folds its edges over.)
        assert np.all(pixels[row, col] == 254) or g.track.stats.fails == "curvature"
        # A border is occupied all round.
        if o.get("border", 1) > 0:  # border 0: the outer edge may reach the image side
            assert not pixels[0].any() and not pixels[-1].any() and not pixels[:, 0].any() and not pixels[:, -1].any()


PY_NAMES = {"strokeWidth": "stroke_width", "fit must be true or false": "fit must be True or False"}
WRITERS = {"csv": to_tum_csv, "svg": to_track_svg, "ros": to_ros_map}


def python_sentence(message: str) -> str:
    for js, py in PY_NAMES.items():
        message = message.replace(js, py)
    return message


def test_bad_options_raise_the_cores_sentences(core: tuple[dict, Path]) -> None:
    data, _ = core
    base = generate_track({"via_point_count": 8}, "misty-heron-42", width=20, gap=10)
    bad = [e for e in data["errors"] if e["writer"] in WRITERS]
    assert len(bad) >= 40
    for e in bad:
        error = ValueError if e["name"] == "RangeError" else TypeError
        assert e["name"] in ("RangeError", "TypeError")
        with pytest.raises(error) as caught:
            WRITERS[e["writer"]](base, **kwargs(e["options"]))
        assert str(caught.value) == python_sentence(e["message"]), e["options"]


def test_hand_track_refuses_a_loop_of_length_0_with_the_cores_sentence(core: tuple[dict, Path]) -> None:
    data, _ = core
    (e,) = [e for e in data["errors"] if e["writer"] == "hand"]
    with pytest.raises(ValueError) as caught:
        hand_track(generate({}, "still", via_points=e["via"]), 20)
    assert str(caught.value) == e["message"]


@pytest.mark.parametrize("writer", [to_tum_csv, to_track_svg, to_ros_map])
def test_the_writers_need_a_track(writer: Any) -> None:
    with pytest.raises(TypeError) as caught:
        writer(generate({}, "alpha"))
    assert str(caught.value) == f"{writer.__name__} expects the result of generate_track(params, seed, width) or hand_track"
    with pytest.raises(TypeError):
        writer("a track")


def test_hand_track_has_no_attempts_and_reports_validity() -> None:
    edited = generate({}, "alpha", via_points=generate({}, "alpha").via_points)
    g = hand_track(edited, 20)
    assert g.track.attempts is None and g.edited is True
    assert g.track.stats.fails == "curvature"  # the seed's own draw has a bend too tight: written, not refused
    doc = json.loads(to_json(g))
    assert "attempts" not in doc["track"] and doc["track"]["width"] == 20
    assert to_tum_csv(g).startswith("# x_m,y_m,w_tr_right_m,w_tr_left_m\n")
    with pytest.raises(TypeError) as caught:
        hand_track("alpha", 20)
    assert str(caught.value) == 'hand_track expects the result of generate(params, seed, via_points), got "alpha"'
    with pytest.raises(ValueError) as caught:
        hand_track(edited, 0)
    assert str(caught.value) == "track width must be 0 < width ≤ 100000, got 0"
    with pytest.raises(TypeError) as caught:
        hand_track(edited, 20, kmax="x")
    assert str(caught.value) == 'track kmax must be a number, 0 < kmax ≤ 1000000, got "x"'


def test_an_unknown_option_is_refused_by_python() -> None:
    base = generate_track({"via_point_count": 8}, "misty-heron-42", width=20, gap=10)
    with pytest.raises(TypeError, match="strokeWidth"):
        to_track_svg(base, strokeWidth=1)  # type: ignore[call-arg]
