"""The package's API: arguments checked with the core's sentences, vectorised samplers equal to
their scalar calls, and the seedrandom port's known values."""

from __future__ import annotations

import math

import numpy as np
import pytest

import quintic_loops as ql
from quintic_loops import generate, parse_query, seedrandom, to_json, to_query


def test_seedrandom_gives_the_documented_first_value():
    # seedrandom's README: Math.seedrandom('hello.'); Math.random() === 0.9282578795792454
    assert seedrandom("hello.")() == 0.9282578795792454


def test_a_numeric_seed_is_not_its_string():
    assert seedrandom(5)() != seedrandom("5")()
    assert seedrandom(5)() == seedrandom("5\0")()


def test_an_unknown_parameter_names_the_nearest_known_one():
    with pytest.raises(TypeError, match=r"^unknown parameter n; did you mean via_point_count \(n in a link\)\?$"):
        generate({"n": 7}, "s")
    with pytest.raises(TypeError, match="did you mean via_point_count"):
        generate({"viaPointCount": 7}, "s")
    with pytest.raises(TypeError, match="did you mean step_size"):
        generate({"stepsize": 7}, "s")


@pytest.mark.parametrize(
    ("params", "error", "message"),
    [
        ({"via_point_count": 0}, ValueError, "via_point_count must be a whole number from 1 to 10000, got 0"),
        ({"via_point_count": 2.5}, ValueError, "via_point_count must be a whole number from 1 to 10000, got 2.5 (not whole)"),
        ({"step_size": "10"}, TypeError, 'step_size must be a number from 0.001 to 10000, got "10"'),
        ({"step_size": math.inf}, ValueError, "step_size must be a number from 0.001 to 10000, got Infinity"),
        ({"min_x": 5, "max_x": 1}, ValueError, "min_x must not exceed max_x, got min_x = 5 and max_x = 1"),
        ({"vel_thresh": True}, TypeError, "vel_thresh must be a whole number from 0 to 100000, got True"),
    ],
)
def test_bad_parameters_raise_the_cores_sentence(params, error, message):
    with pytest.raises(error) as raised:
        generate(params, "s")
    assert str(raised.value) == message


@pytest.mark.parametrize(
    ("seed", "error", "message"),
    [
        ("", ValueError, "seed must be 1 to 64 characters long, got 0"),
        ("x" * 65, ValueError, "seed must be 1 to 64 characters long, got 65"),
        (42, TypeError, "seed must be a string of 1 to 64 characters, got 42"),
        ("a\ud800", ValueError, "seed must be well-formed text (it holds half of a surrogate pair, which a link cannot carry)"),
    ],
)
def test_bad_seeds_raise_the_cores_sentence(seed, error, message):
    with pytest.raises(error) as raised:
        generate(None, seed)
    assert str(raised.value) == message


def test_a_seed_of_64_astral_characters_is_64_characters():
    g = generate({"via_point_count": 2}, "😀" * 64)
    assert g.seed == "😀" * 64


def test_vectorised_samplers_equal_their_scalar_calls():
    c = generate({"via_point_count": 9}, "vector").contour
    t = np.linspace(-c.period, 2 * c.period, 257)
    s = np.linspace(-c.length, 2 * c.length, 263)
    for name, values in (("point_at", t), ("velocity_at", t), ("acceleration_at", t), ("jerk_at", t)):
        many = getattr(c, name)(values)
        assert many.shape == (values.size, 2)
        for k in range(0, values.size, 16):
            assert tuple(many[k]) == getattr(c, name)(float(values[k]))
    lengths = c.length_at(t)
    times = c.t_at_length(s)
    points = c.point_at_length(s)
    curv = c.curvature_at(t)
    for k in range(0, 250, 25):
        assert lengths[k] == c.length_at(float(t[k]))
        assert times[k] == c.t_at_length(float(s[k]))
        assert tuple(points[k]) == c.point_at_length(float(s[k]))
        assert curv[k] == c.curvature_at(float(t[k]))
    assert c.point_at(t.reshape(1, -1)).shape == (1, t.size, 2)


def test_samplers_refuse_what_is_not_a_finite_number():
    c = generate(None, "s").contour
    with pytest.raises(TypeError, match="t must be a finite number"):
        c.point_at("1")
    with pytest.raises(ValueError, match="t must be a finite number, got NaN"):
        c.point_at(math.nan)
    with pytest.raises(ValueError, match="s must be finite numbers, got Infinity"):
        c.point_at_length(np.array([1.0, math.inf]))


def test_random_points_lie_on_the_contour_at_their_lengths():
    g = generate({"rand_point_count": 50}, "points")
    rp = g.random_points
    assert rp.shape == (50, 4)
    np.testing.assert_array_equal(g.contour.point_at_length(rp[:, 3]), rp[:, 0:2])
    # by time the point is found again from t = i·T + w·T, which rounds: within rounding, not to the bit
    size = max(g.contour.bounds["max_x"] - g.contour.bounds["min_x"], g.contour.bounds["max_y"] - g.contour.bounds["min_y"])
    assert np.max(np.abs(g.contour.point_at(rp[:, 2]) - rp[:, 0:2])) <= 1e-12 * size


def test_a_loop_of_length_zero_is_valid():
    g = generate(
        {"min_x": 7, "max_x": 7, "min_y": 7, "max_y": 7, "vel_thresh": 0, "acc_thresh": 0, "rand_point_count": 3},
        "still",
    )
    assert g.contour.length == 0
    assert g.contour.point_at_length(123.0) == (7.0, 7.0)
    assert g.contour.t_at_length(5.0) == 0.0


def test_hand_set_via_points_replace_the_draw_and_round_trip_through_a_link():
    via = [{"x": 0, "y": 0, "vx": 100, "vy": 0, "ax": 0, "ay": 20}, {"x": 300, "y": 200, "vx": -50, "vy": 80, "ax": 0, "ay": -0.0}]
    g = generate({"via_point_count": 7}, "edited", via)
    assert g.params["via_point_count"] == 2 and g.edited
    q = to_query(g.params, g.seed, via)
    assert q == "seed=edited&n=2&via=0,0,100,0,0,20;300,200,-50,80,0,-0"
    back = parse_query(q)
    assert back.problems == []
    assert to_json(generate(back.params, back.seed, back.via_points)) == to_json(g)


def test_parse_query_reads_a_whole_link():
    p = parse_query("https://example.org/loops/?seed=misty-heron-42&n=7#x")
    assert (p.seed, p.params["via_point_count"], p.problems) == ("misty-heron-42", 7, [])
    assert parse_query("#seed=a&T=2").params["step_size"] == 2


def test_parse_query_corrects_and_says_so():
    p = parse_query("seed=s&n=0&T=abc&x0=900&zoom=2&n=3")
    assert p.params["via_point_count"] == 1
    assert p.params["step_size"] == 10
    assert p.problems == [
        'n="0" is out of range; using 1 (allowed: a whole number from 1 to 10000)',
        'T="abc" is not a number; using 10 (allowed: a number from 0.001 to 10000)',
        'unknown key "zoom" ignored',
        '"n" is given more than once; using the first',
        "x0=900 is above x1=800; swapped them",
    ]


def test_the_public_names_are_importable():
    for name in ql.__all__:
        assert hasattr(ql, name), name
