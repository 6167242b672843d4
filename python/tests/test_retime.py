"""retime (box grip): the lap time and the phases are the JavaScript core's doubles
(python/tests/data/retime.json, from python/tests/node/fixtures.ts)."""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import build_contour, generate
from quintic_loops.params import PARAM_SPECS
from quintic_loops.retime import retime

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
CASES = json.loads((PYTHON_DIR / "tests" / "data" / "retime.json").read_text(encoding="utf-8"))


def contour_of(case):
    return generate({SNAKE[k]: v for k, v in case["params"].items()}, case["seed"]).contour


def case_id(c):
    params = "-".join(f"{k}{v}" for k, v in c["params"].items())
    return "-".join([c["seed"], *([params] if params else []), *map(str, c["limits"].values())])


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_lap_time_and_phases_are_the_javascript_cores(case):
    profile = retime(contour_of(case), case["limits"])
    assert profile.lap_time == case["lapTime"]
    assert [[p.kind, p.from_, p.to] for p in profile.phases] == case["phases"]
    assert profile.length == contour_of(case).length


def test_the_fixtures_hold_every_phase_kind():
    kinds = {p[0] for c in CASES for p in c["phases"]}
    assert kinds == {"topSpeed", "lateral", "throttle", "braking"}
    assert len(CASES) == 30
    # Loops that stall (velThresh 0 or accThresh 0) with a lateral limit, with and without cones.
    stalling = [c for c in CASES if c["params"].get("velThresh") == 0 or c["params"].get("accThresh") == 0]
    assert len([c for c in stalling if "alat" in c["limits"]]) == 10
    assert any("alat" in c["limits"] and "along" not in c["limits"] for c in stalling)


@settings(max_examples=8, deadline=None)
@given(
    seed=st.text(min_size=1, max_size=8),
    vmax=st.floats(min_value=1, max_value=500),
    along=st.floats(min_value=0.5, max_value=50),
)
def test_the_lap_is_no_faster_than_top_speed_and_limits_only_slow_it(seed, vmax, along):
    """L / vmax is the fastest lap; adding a forward limit can only make it longer."""
    contour = generate({"via_point_count": 5}, seed).contour
    free = retime(contour, {"vmax": vmax}).lap_time
    assert free == pytest.approx(contour.length / vmax, rel=1e-12)
    limited = retime(contour, {"vmax": vmax, "along": along})
    assert limited.lap_time >= free * (1 - 1e-12)
    assert limited.phases[0].from_ == 0 and limited.phases[-1].to == contour.length
    # A segment's end is lengthAt(i, 1) and the next one's start its record's start: equal but for
    # the rounding of the quadrature (as in the TypeScript).
    L = contour.length
    assert all(abs(a.to - b.from_) <= 1e-12 * L and a.kind != b.kind for a, b in zip(limited.phases, limited.phases[1:]))


def test_bad_limits_and_loops_raise_with_a_sentence():
    contour = generate(None, "a").contour
    with pytest.raises(TypeError, match=r"limits.vmax \(top speed\) is required"):
        retime(contour, {"alat": 3})
    with pytest.raises(ValueError, match=r"alat \(lateral acceleration limit\) must be a number from 1e-9 to 1000000000, got 0"):
        retime(contour, {"vmax": 3, "alat": 0})
    with pytest.raises(TypeError, match=r"grip=ellipse needs both alat and along \(the ellipse's axes\); along missing"):
        retime(contour, {"vmax": 3, "alat": 1, "grip": "ellipse"})
    still = build_contour([{"x": 1, "y": 1, "vx": 0, "vy": 0, "ax": 0, "ay": 0}], 1.0)
    with pytest.raises(ValueError, match="has length 0"):
        retime(still, {"vmax": 3})
    with pytest.raises(TypeError, match="contour must be"):
        retime("loop", {"vmax": 3})
    assert math.isfinite(retime(contour, {"vmax": 3}).lap_time)
