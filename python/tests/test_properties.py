"""Property tests (hypothesis): round trips, bounds, accuracy, and input that must be refused."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from quintic_loops import from_json, generate, parse_query, to_json, to_query
from quintic_loops._poly import roots_in_interval
from quintic_loops.codec import form_decode_pairs, form_encode

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])

seeds = st.text(
    alphabet=st.characters(blacklist_categories=("Cs",)), min_size=1, max_size=64
)


@st.composite
def params(draw):
    lo_x = draw(st.integers(-1_000_000, 1_000_000))
    lo_y = draw(st.integers(-1_000_000, 1_000_000))
    return {
        "via_point_count": draw(st.integers(1, 12)),
        "rand_point_count": draw(st.integers(0, 20)),
        "step_size": draw(st.floats(0.001, 10_000)),
        "min_x": lo_x,
        "max_x": draw(st.integers(lo_x, 1_000_000)),
        "min_y": lo_y,
        "max_y": draw(st.integers(lo_y, 1_000_000)),
        "vel_thresh": draw(st.integers(0, 100_000)),
        "acc_thresh": draw(st.integers(0, 100_000)),
    }


@SETTINGS
@given(params(), seeds)
def test_a_link_reads_back_to_the_same_state(p, seed):
    back = parse_query(to_query(p, seed))
    assert back.problems == []
    assert back.seed == seed
    assert back.params == p


@SETTINGS
@given(params(), seeds)
def test_an_export_reads_back_to_the_same_bytes(p, seed):
    text = to_json(generate(p, seed))
    parsed = from_json(text)
    assert parsed.problems == []
    assert to_json(generate(parsed.params, parsed.seed, parsed.via_points)) == text


@SETTINGS
@given(params(), seeds)
def test_samples_stay_in_the_bounds_and_lengths_invert(p, seed):
    c = generate(p, seed).contour
    b = c.bounds
    xy = c.point_at(np.linspace(0, c.period, 200, endpoint=False))
    size = max(b["max_x"] - b["min_x"], b["max_y"] - b["min_y"], 1.0)
    assert np.all(xy[:, 0] >= b["min_x"] - 1e-9 * size) and np.all(xy[:, 0] <= b["max_x"] + 1e-9 * size)
    assert np.all(xy[:, 1] >= b["min_y"] - 1e-9 * size) and np.all(xy[:, 1] <= b["max_y"] + 1e-9 * size)
    s = np.linspace(0, c.length, 50, endpoint=False)
    t = c.t_at_length(s)
    assert np.all((t >= 0) & (t < c.period))
    # SPEC.md: lengthAt(tAtLength(s)) within 1e-9·L of s
    assert np.max(np.abs(c.length_at(t) - s), initial=0) <= 1e-9 * c.length
    lengths = c.length_at(np.sort(np.linspace(0, c.period, 40, endpoint=False)))
    assert np.all(np.diff(lengths) >= 0)


@SETTINGS
@given(st.text(max_size=200))
def test_parse_query_never_raises(text):
    p = parse_query(text)
    assert isinstance(p.problems, list) and len(p.problems) <= 12
    generate(p.params, p.seed or "fallback", p.via_points)  # whatever it read is valid


@SETTINGS
@given(st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=80))
def test_form_encoding_reads_back(text):
    assert form_decode_pairs("k=" + form_encode(text)) == [("k", text)]


@SETTINGS
@given(st.text(max_size=300))
def test_from_json_never_raises_on_text(text):
    parsed = from_json(text)
    assert (parsed.params is None) == (parsed.seed is None)
    assert parsed.problems


@SETTINGS
@given(
    st.dictionaries(
        st.sampled_from(["via_point_count", "step_size", "min_x", "vel_thresh", "n", "T", "stepsize"]),
        st.one_of(st.integers(-10**7, 10**7), st.floats(allow_nan=True), st.text(max_size=3), st.none()),
        max_size=3,
    )
)
def test_bad_input_raises_only_type_or_value_errors(p):
    try:
        generate(p, "s")
    except (TypeError, ValueError) as error:
        assert str(error)


@SETTINGS
@given(
    st.lists(
        st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=8, max_size=8),
        min_size=1,
        max_size=40,
    )
)
def test_roots_are_the_same_vectorised_and_in_python_floats(rows):
    c = np.array(rows)
    a = roots_in_interval(c, 0.0, 1.0, vectorised=True)
    b = roots_in_interval(c, 0.0, 1.0, vectorised=False)
    for x, y in zip(a, b):
        assert x.tolist() == y.tolist()
        assert all(0 < r < 1 for r in x.tolist())
