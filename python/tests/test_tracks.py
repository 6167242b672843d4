"""Tracks in Python give the core's bits (issue 19): every case of tests/golden/tracks-v1.json,
written by the TypeScript core, is drawn again here with the same attempt, via points, random
points, start pose and certified extremes (float equality after the JSON round trip), and bad
input gets the core's sentences."""

from __future__ import annotations

import json
import math
import re
import tempfile
from pathlib import Path

import pytest

from quintic_loops import generate
from quintic_loops.track import generate_track, track_edges, track_start, track_stats

from conftest import run_node

GOLDEN = Path(__file__).resolve().parents[2] / "tests" / "golden" / "tracks-v1.json"
CASES = json.loads(GOLDEN.read_text(encoding="utf-8"))["cases"]


def snake(name: str) -> str:
    return re.sub(r"[A-Z]", lambda m: "_" + m.group(0).lower(), name)


def case_id(case: dict) -> str:
    return f"{case['seed']}-{json.dumps(case['params'], separators=(',', ':'))}-{json.dumps(case['options'], separators=(',', ':'))}"


def test_the_golden_file_holds_31_cases() -> None:
    assert len(CASES) == 31


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_golden_track(case: dict) -> None:
    params = {snake(k): v for k, v in case["params"].items()}
    o = case["options"]
    g = generate_track(params, case["seed"], width=o["width"], gap=o.get("gap", 0), kmax=o.get("kmax"))
    want = case["track"]
    track = g.track
    assert track.attempts == want["attempts"]
    assert g.via_points == want["viaPoints"]
    assert g.random_point_dicts() == want["randomPoints"]
    start = track.start
    assert {k: getattr(start, k) for k in ("t", "s", "x", "y", "dx", "dy")} == want["start"]
    assert track.stats.max_curvature == want["maxCurvature"]
    chord = track.stats.shortest_chord
    assert (("Infinity" if chord == math.inf else chord)) == want["shortestChord"]
    assert track.stats.fails is None
    assert (track.width, track.gap, track.kmax) == (o["width"], o.get("gap", 0), o.get("kmax"))
    # The kept loop measured again by the public track_stats (no early stop): the same verdict
    # and extremes.
    again = track_stats(g.contour, o["width"], o.get("gap", 0), o.get("kmax"))
    assert again == track.stats


@pytest.fixture(scope="module")
def core() -> dict:
    """The JavaScript core's trackStats, trackStart and generateTrack answers (node/tracks.ts)."""
    out = Path(tempfile.mkdtemp(prefix="tracks-")) / "tracks.json"
    done = run_node("python/tests/node/tracks.ts", str(out))
    assert done.returncode == 0, done.stderr[-4000:]
    return json.loads(out.read_text(encoding="utf-8"))


def number(value: object) -> object:
    return {"Infinity": math.inf, "-Infinity": -math.inf}.get(value, value) if isinstance(value, str) else value


STATS_KEYS = {
    "speed": "speed",
    "curvature": "curvature",
    "kmax": "kmax",
    "simple": "simple",
    "chord": "chord",
    "maxCurvature": "max_curvature",
    "shortestChord": "shortest_chord",
    "fails": "fails",
}


def same_stats(got: object, want: dict) -> None:
    mine = {js: getattr(got, py) for js, py in STATS_KEYS.items()}
    theirs = {js: number(want[js]) if js != "fails" else want[js] for js in STATS_KEYS}
    assert mine == theirs


def test_track_stats_gives_the_cores_margins(core: dict) -> None:
    # Drawn loops (crossing, too tight) and golden tracks at widths up to and past their limits,
    # with gaps wide enough for a finite chord bound: every margin to the bit, no early stop.
    assert len(core["stats"]) == 201
    fails = {r["stats"]["fails"] for r in core["stats"]}
    assert fails == {None, "curvature", "simple", "chord"}
    for r in core["stats"]:
        contour = golden_contour(r) if "track" in r else generate(snake_params(r["params"]), r["seed"]).contour
        same_stats(track_stats(contour, **track_kwargs(r["options"])), r["stats"])


def track_kwargs(o: dict) -> dict:
    return {"width": o["width"], "gap": o.get("gap", 0), "kmax": o.get("kmax")}


_CONTOURS: dict[str, object] = {}


def snake_params(params: dict) -> dict:
    return {snake(k): v for k, v in params.items()}


def golden_contour(r: dict) -> object:
    """The golden track of a record's seed, params and track options (drawn once)."""
    key = json.dumps([r["seed"], r["params"], r["track"]])
    if key not in _CONTOURS:
        _CONTOURS[key] = generate_track(snake_params(r["params"]), r["seed"], **track_kwargs(r["track"])).contour
    return _CONTOURS[key]


def test_track_start_gives_the_cores_pose(core: dict) -> None:
    for r in core["starts"]:
        start = track_start(golden_contour(r), r["k"])
        assert {k: getattr(start, k) for k in ("t", "s", "x", "y", "dx", "dy")} == r["start"]


def test_track_edges_give_the_cores_samples(core: dict) -> None:
    assert len(core["edges"]) >= 9
    for r in core["edges"]:
        e = track_edges(golden_contour(r), r["width"], r["count"], r["startS"])
        want = r["edges"]
        assert e.count == want["count"]
        assert e.s.tolist() == want["s"]
        for name in ("centre", "left", "right"):
            assert getattr(e, name).reshape(-1).tolist() == want[name]
        assert [number(v) for v in e.curvature.tolist()] == [number(v) for v in want["curvature"]]


@pytest.mark.parametrize(
    ("width", "count", "error", "sentence"),
    [
        (0, None, ValueError, "track width must be a number above 0, got 0"),
        (math.inf, None, ValueError, "track width must be a number above 0, got Infinity"),
        ("5", None, TypeError, "track width must be a number above 0, got 5"),
        (5, 2, ValueError, "edge samples must be an integer of at least 3, got 2"),
        (5, 3.5, ValueError, "edge samples must be an integer of at least 3, got 3.5"),
    ],
)
def test_bad_edge_options(width: object, count: object, error: type, sentence: str) -> None:
    with pytest.raises(error) as caught:
        track_edges(generate({}, "alpha").contour, width, count)
    assert str(caught.value) == sentence


def test_harder_draws_keep_the_cores_attempt_or_sentence(core: dict) -> None:
    # Many attempts (every condition's refusal, the early chord stop), and draws with no track.
    assert max(r.get("attempts", 0) for r in core["draws"]) >= 10
    assert sum("error" in r for r in core["draws"]) >= 2
    for r in core["draws"]:
        params = {snake(k): v for k, v in r["params"].items()}
        if "error" in r:
            with pytest.raises(ValueError) as caught:
                generate_track(params, r["seed"], **track_kwargs(r["options"]))
            assert str(caught.value) == r["error"]
            continue
        g = generate_track(params, r["seed"], **track_kwargs(r["options"]))
        assert g.track.attempts == r["attempts"]
        assert g.via_points == r["viaPoints"]
        assert {k: getattr(g.track.start, k) for k in ("t", "s", "x", "y", "dx", "dy")} == r["start"]
        same_stats(g.track.stats, r["stats"])


@pytest.mark.parametrize(
    ("kwargs", "error", "sentence"),
    [
        ({"width": 0}, ValueError, "track width must be 0 < width ≤ 100000, got 0"),
        ({"width": 100001}, ValueError, "track width must be 0 < width ≤ 100000, got 100001"),
        ({"width": "20"}, TypeError, 'track width must be a number, 0 < width ≤ 100000, got "20"'),
        ({"width": math.nan}, TypeError, "track width must be a number, 0 < width ≤ 100000, got NaN"),
        ({"width": True}, TypeError, "track width must be a number, 0 < width ≤ 100000, got True"),
        ({"width": 20, "gap": -1}, ValueError, "track gap must be 0 ≤ gap ≤ 100000, got -1"),
        ({"width": 20, "kmax": 0}, ValueError, "track kmax must be 0 < kmax ≤ 1000000, got 0"),
        ({"width": 20, "kmax": 2e6}, ValueError, "track kmax must be 0 < kmax ≤ 1000000, got 2000000"),
    ],
)
def test_bad_track_options(kwargs: dict, error: type, sentence: str) -> None:
    with pytest.raises(error) as caught:
        generate_track({}, "alpha", **kwargs)
    assert str(caught.value) == sentence


@pytest.mark.parametrize("n", [1, 2, 101])
def test_a_track_needs_3_to_100_via_points(n: int) -> None:
    with pytest.raises(ValueError) as caught:
        generate_track({"via_point_count": n}, "alpha", width=20)
    assert str(caught.value) == f"a track needs via_point_count from 3 to 100, got {n}"


def test_a_width_that_cannot_fit() -> None:
    params = {"min_x": 0, "max_x": 10, "min_y": 0, "max_y": 10}
    with pytest.raises(ValueError) as caught:
        generate_track(params, "alpha", width=8, gap=2)
    assert str(caught.value) == (
        "a track of width 8 and gap 2 cannot fit: width + gap must be less than the smaller side of the bounds, 10"
    )


def test_no_valid_track_names_the_condition_that_failed_most() -> None:
    # A cap no loop of these bounds can meet (the core's sentence, 997 times, checked with tsx).
    with pytest.raises(ValueError) as caught:
        generate_track({"via_point_count": 8}, "alpha", width=1, kmax=1e-6)
    assert str(caught.value) == (
        'no valid track for seed "alpha" in 1000 attempts: most often (997 times) a bend was tighter '
        "than kmax allows; try a smaller width or gap, larger bounds or fewer via points"
    )


def test_a_bad_seed_is_refused_before_any_attempt() -> None:
    with pytest.raises(ValueError):
        generate_track({}, "", width=20)
