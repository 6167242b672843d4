"""contour_stats against the JavaScript core's contourStats (python/tests/data/stats.json, from
python/tests/node/fixtures.ts) and its self-crossing count against shapely's noder, an
independent implementation."""

from __future__ import annotations

import collections
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import build_contour, generate, parse_query
from quintic_loops._polyline import flatten_loop
from quintic_loops.params import PARAM_SPECS
from quintic_loops.stats import contour_stats

shapely = pytest.importorskip("shapely")

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
CASES = json.loads((PYTHON_DIR / "tests" / "data" / "stats.json").read_text(encoding="utf-8"))
FIGURES = [
    ("maxSpeed", "max_speed"),
    ("minSpeed", "min_speed"),
    ("maxAcceleration", "max_acceleration"),
    ("maxJerk", "max_jerk"),
    ("maxCurvature", "max_curvature"),
    ("minRadius", "min_radius"),
]


def loop_of(case):
    if case["seed"].startswith("seed="):
        q = parse_query(case["seed"])
        return generate(q.params, q.seed, q.via_points)
    return generate({SNAKE[k]: v for k, v in case["params"].items()}, case["seed"])


def bits(v: float) -> int:
    return int(np.float64(v).view(np.uint64))


@pytest.mark.parametrize("case", CASES, ids=[f"{k}-{c['seed'][:24]}" for k, c in enumerate(CASES)])
def test_stats_are_the_javascript_cores_to_the_bit(case):
    s = contour_stats(loop_of(case).contour)
    assert s.self_intersections == case["selfIntersections"]
    assert bits(s.length) == bits(case["length"])
    for js, py in FIGURES:
        e = getattr(s, py)
        value = case[js][0]
        want = [float(value) if isinstance(value, str) else value, case[js][1], case[js][2]]
        assert [bits(e.value), bits(e.t), bits(e.s)] == [bits(v) for v in want], py


def test_the_fixtures_hold_loops_with_many_crossings_and_contacts():
    counts = [c["selfIntersections"] for c in CASES]
    assert len(CASES) == 38 and max(counts) > 2_000 and 0 in counts
    assert sum(c["seed"].startswith("seed=") for c in CASES) == 3


def shapely_count(contour) -> int:
    """Crossings as GEOS nodes them: the loop flattened finely (1e-6 of its size, adaptive, so the
    tight turns beside near-stalls are resolved), noded, and each node where four pieces meet
    counted (six at the ring's own start)."""
    b = contour.bounds
    size = max(b["max_x"] - b["min_x"], b["max_y"] - b["min_y"])
    p = flatten_loop(contour.coefficients.tolist(), 1e-6 * size)
    xy = np.column_stack([p.x, p.y])
    ring = shapely.geometry.LineString(np.vstack([xy, xy[:1]]))
    ends: collections.Counter = collections.Counter()
    for piece in shapely.get_parts(shapely.node(ring)):
        c = np.asarray(piece.coords)
        ends[tuple(c[0])] += 1
        ends[tuple(c[-1])] += 1
    start = tuple(xy[0])
    return sum(1 for point, k in ends.items() if k == 4 or (k == 6 and point == start))


# shapely cannot tell a touch from a crossing where two branches share a vertex (the via-point
# contacts, counted by the order of directions in crossings.ts): those stay with the JavaScript
# comparison above.
INDEPENDENT = [c for c in CASES if not c["seed"].startswith("seed=")]


@pytest.mark.parametrize("case", INDEPENDENT, ids=[f"{k}-{c['seed'][:24]}" for k, c in enumerate(INDEPENDENT)])
def test_self_crossings_agree_with_shapely(case):
    contour = loop_of(case).contour
    assert contour_stats(contour).self_intersections == shapely_count(contour)


@settings(max_examples=10, deadline=None)
@given(
    n=st.integers(min_value=1, max_value=9),
    seed=st.text(min_size=1, max_size=12),
    step=st.sampled_from([0.01, 1.0, 12.5, 1000.0]),
)
def test_mirroring_a_loop_keeps_its_count(n, seed, step):
    """x ↔ y swaps every coefficient exactly and flips every orientation: the count is the same."""
    via = generate({"via_point_count": n, "step_size": step}, seed).contour.via_array
    mirrored = via[:, [1, 0, 3, 2, 5, 4]]
    a = contour_stats(build_contour(via, step)).self_intersections
    b = contour_stats(build_contour(mirrored, step)).self_intersections
    assert a == b and (a is None or a >= 0)


def test_a_figure_eight_crosses_once_and_a_circle_never():
    r = 100.0
    circle = [{"x": r * math.cos(a), "y": r * math.sin(a), "vx": -r * math.sin(a), "vy": r * math.cos(a),
               "ax": -r * math.cos(a), "ay": -r * math.sin(a)} for a in np.arange(8) * (math.pi / 4)]
    assert contour_stats(build_contour(circle, math.pi / 4)).self_intersections == 0
    eight = [{"x": 0, "y": 0, "vx": 10, "vy": 10, "ax": 0, "ay": 0}, {"x": 50, "y": 0, "vx": 0, "vy": -10, "ax": 0, "ay": 0},
             {"x": 0, "y": 0, "vx": -10, "vy": 10, "ax": 0, "ay": 0}, {"x": -50, "y": 0, "vx": 0, "vy": -10, "ax": 0, "ay": 0}]
    assert contour_stats(build_contour(eight, 1.0)).self_intersections == 1
