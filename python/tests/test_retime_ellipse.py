"""retime with grip="ellipse" (the friction ellipse, _retime_ellipse.py and _ellipse_ode.py): the lap
time, the phases, and every span's and node's double are the JavaScript core's
(python/tests/data/retime-ellipse.json, from python/tests/node/retimeEllipse.ts), and the refusals
are its sentences."""

from __future__ import annotations

import hashlib
import json
import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import build_contour, generate
from quintic_loops._ellipse_ode import NODE_STRIDE, hermite, node_at, node_value
from quintic_loops._retime_ellipse import ellipse_spans, first_stall
from quintic_loops.params import PARAM_SPECS
from quintic_loops.retime import retime
from quintic_loops.retime_limits import check_retime_limits

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
DATA = json.loads((PYTHON_DIR / "tests" / "data" / "retime-ellipse.json").read_text(encoding="utf-8"))
CASES = DATA["cases"]
REFUSED = DATA["refused"]
#: The JavaScript error classes as Python's (RangeError is a ValueError).
ERRORS = {"TypeError": TypeError, "RangeError": ValueError}


def contour_of(loop):
    if "via" in loop:
        return build_contour(loop["via"], loop["stepSize"])
    return generate({SNAKE[k]: v for k, v in loop["params"].items()}, loop["seed"]).contour


def loop_id(loop):
    if "via" in loop:
        return f"via{len(loop['via'])}-T{loop['stepSize']}"
    params = "-".join(f"{k}{v}" for k, v in loop["params"].items())
    return "-".join([loop["seed"], *([params] if params else [])])


def case_id(c):
    return "-".join([loop_id(c["loop"]), *(str(v) for k, v in c["limits"].items() if k != "grip")])


def spans_sha256(spans):
    """The fixture's hash: every span's numbers, the lap time, then every panel's and node's, as little-endian doubles."""
    values = [spans.count]
    for k in range(spans.count):
        values += (spans.kind[k], spans.segment[k], spans.w0[k], spans.w1[k], spans.s0[k], spans.s1[k])
        values += (spans.u0[k], spans.u1[k], spans.t0[k], spans.first_panel[k], spans.panel_count[k])
    values.append(spans.t0[spans.count])
    values += spans.panels
    return hashlib.sha256(struct.pack(f"<{len(values)}d", *values)).hexdigest()


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_lap_time_phases_and_nodes_are_the_javascript_cores(case):
    contour = contour_of(case["loop"])
    profile = retime(contour, case["limits"])
    assert profile.lap_time == case["lapTime"]
    assert [[p.kind, p.from_, p.to] for p in profile.phases] == case["phases"]
    # The spans the profile keeps for its reader (_profile_reader.py): the TypeScript's, node by node.
    spans = profile._reader.spans
    assert (spans.count, len(spans.panels)) == (case["spans"]["count"], case["spans"]["panels"])
    assert spans_sha256(spans) == case["spans"]["sha256"]
    assert spans.t0[spans.count] == profile.lap_time


def test_the_fixtures_cover_the_limits_and_every_phase_kind():
    assert len(CASES) >= 30
    assert {p[0] for c in CASES for p in c["phases"]} == {"topSpeed", "lateral", "throttle", "braking"}
    limits = [c["limits"] for c in CASES]
    assert any("adec" not in lim for lim in limits) and any(lim.get("adec", lim["along"]) != lim["along"] for lim in limits)
    assert any(lim["alat"] == lim["along"] == lim.get("adec") for lim in limits)
    assert min(lim["alat"] for lim in limits) == 1e-9 and max(lim["vmax"] for lim in limits) == 1e9
    # vmax binding (a top-speed phase) and not (none, with a tight lateral limit).
    assert any(any(p[0] == "topSpeed" for p in c["phases"]) for c in CASES)
    assert any(all(p[0] != "topSpeed" for p in c["phases"]) for c in CASES)
    # Ellipse passes carry nodes (throttle or braking spans): the reader's layout is exercised.
    assert sum(c["spans"]["panels"] > 0 for c in CASES) >= 30


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_the_ellipse_lap_is_no_faster_than_the_box_lap(case):
    """The friction ellipse lies inside the box of the same limits, so its lap cannot be faster:
    every fixture case holds this in JavaScript to the bit (not every loop does: see the property
    test below), and Python's box lap is the JavaScript's."""
    assert case["lapTime"] >= case["boxLapTime"]
    box = retime(contour_of(case["loop"]), {**case["limits"], "grip": "box"})
    assert box.lap_time == case["boxLapTime"]


@pytest.mark.parametrize("case", REFUSED, ids=[f"{loop_id(c['loop'])}-{c['message'][:30]}" for c in REFUSED])
def test_refusals_are_the_javascript_sentences(case):
    contour = contour_of(case["loop"])
    with pytest.raises(ERRORS[case["error"]]) as caught:
        retime(contour, case["limits"])
    assert str(caught.value) == case["message"]


def test_the_refusals_cover_missing_axes_length_zero_and_stalls():
    messages = [c["message"] for c in REFUSED]
    assert any("alat missing" in m for m in messages) and any("along missing" in m for m in messages)
    assert any("alat and along missing" in m for m in messages)
    assert any("has length 0" in m for m in messages)
    stalls = [m for m in messages if m.startswith("grip=ellipse cannot retime a loop that stops")]
    assert len(stalls) >= 4 and any("t = 2.5" in m for m in stalls)


def test_nodes_are_read_by_hermite_between_them():
    """node_at finds the interval by bisection (the last node at or before w, never the last node);
    node_value interpolates u (which = 1) or T (which = 3) with the nodes' derivatives."""
    nodes = [0.0, 1.0, 2.0, 0.0, 1.0, 0.5, 2.0, 2.0, 0.5, 1.0, 1.0, 3.0, 2.0, 1.0, 1.0]
    assert [node_at(nodes, 0, 3, w) for w in (-1.0, 0.0, 0.49, 0.5, 0.99, 1.0, 2.0)] == [0, 0, 0, 5, 5, 5, 5]
    assert node_at(nodes, 0, 1, 0.7) == 0
    assert node_value(nodes, 0, 0.0, 1) == 1.0 and node_value(nodes, 0, 0.5, 1) == 2.0
    assert node_value(nodes, 5, 0.75, 3) == hermite(0.5, 1.0, 0.5, 1.0, 1.0, 1.0, 0.75)
    # A cubic is reproduced exactly by its values and slopes at two nodes (here u = w³ on [1, 2]).
    assert hermite(1.0, 2.0, 1.0, 3.0, 8.0, 12.0, 1.5) == 3.375
    assert hermite(1.0, 1.0, 4.0, 0.0, 9.0, 0.0, 1.0) == 4.0
    assert NODE_STRIDE == 5


@settings(max_examples=6, deadline=None)
@given(
    seed=st.text(min_size=1, max_size=6),
    vmax=st.floats(min_value=1, max_value=300),
    alat=st.floats(min_value=0.5, max_value=50),
    along=st.floats(min_value=0.5, max_value=20),
    adec=st.one_of(st.none(), st.floats(min_value=0.5, max_value=20)),
)
def test_the_ellipse_is_no_faster_than_the_box_but_for_rounding(seed, vmax, alat, along, adec):
    """For any loop and limits the exact ellipse profile is at most the box's (the ellipse lies
    inside the box), but the computed laps are not ordered to the bit: where the ellipse does not
    bind, the two laps are the same integral summed over different spans, and the JavaScript core
    itself gives an ellipse lap 1 or 2 ulp shorter in 3 of 1000 random cases of these ranges
    (worst 2.2e-16 relative). So the order is asserted up to 1e-12 of the lap, far above that
    rounding and far below any real difference. The phases tile [0, L]."""
    contour = generate({"via_point_count": 4}, seed).contour
    limits = {"vmax": vmax, "alat": alat, "along": along, **({} if adec is None else {"adec": adec})}
    ellipse = retime(contour, {**limits, "grip": "ellipse"})
    box = retime(contour, limits)
    assert ellipse.lap_time >= box.lap_time * (1 - 1e-12)
    assert ellipse.lap_time >= contour.length / vmax
    assert ellipse.phases[0].from_ == 0 and ellipse.phases[-1].to == contour.length
    assert all(a.kind != b.kind for a, b in zip(ellipse.phases, ellipse.phases[1:]))


def test_ellipse_spans_alone_refuse_a_loop_that_stops_and_give_the_profiles_spans():
    """ellipse_spans is what retime() keeps; a loop at rest at a via point stops at its time."""
    contour = contour_of(CASES[0]["loop"])
    spans = ellipse_spans(contour, check_retime_limits(CASES[0]["limits"]))
    assert spans_sha256(spans) == CASES[0]["spans"]["sha256"]
    assert first_stall(contour) is None
    stopping = next(c for c in REFUSED if "t = 2.5" in c["message"])
    assert first_stall(contour_of(stopping["loop"])) == 2.5


def test_a_lap_the_steps_cannot_reach_is_refused_with_the_javascript_sentence():
    """ellipsePasses.ts refuses a pass whose steps run out short of its interval (it once returned a
    lap of 1.48e15 s against the box grip's 16 604 s); the sentence is the JavaScript core's."""
    contour = generate({"via_point_count": 5}, "p6-0.63061420302805").contour
    limits = {"vmax": 0.6905597979342069, "alat": 0.007537280587843892, "along": 577.0588287733996, "adec": 0.006259194541378333}
    with pytest.raises(ValueError) as refused:
        retime(contour, {**limits, "grip": "ellipse"})
    assert str(refused.value) == (
        "grip=ellipse could not integrate this loop's lap (segment 2, w = 0.5534904831883899: the steps became too "
        "small where along far exceeds what the curve's ceiling allows): use grip=box, or a smaller along"
    )
