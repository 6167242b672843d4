"""The retimed lap's readers (speed_at, ceiling_at, time_at, length_at_time) and the retimed table
(sample_retimed, to_retimed_csv, to_retimed_json) are the JavaScript core's doubles and bytes, for
box grip and the friction ellipse (python/tests/data/retimed-table.json, from
python/tests/node/retimedTable.ts), and behave."""

from __future__ import annotations

import hashlib
import json
import math

import numpy as np
import pytest
from hypothesis import Phase as HPhase
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import (
    RETIMED_COLUMNS,
    RetimedTable,
    generate,
    retime,
    retimed_csv_chunks,
    sample_retimed,
    to_retimed_csv,
    to_retimed_json,
)
from quintic_loops.params import PARAM_SPECS
from quintic_loops.retimed_table import _profile_chunks, sample_profile

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
DATA = json.loads((PYTHON_DIR / "tests" / "data" / "retimed-table.json").read_text(encoding="utf-8"))
CASES = DATA["cases"]
ERRORS = DATA["errors"]

_generated: dict[int, object] = {}
_profiles: dict[int, object] = {}


def generated(i):
    if i not in _generated:
        c = CASES[i]
        _generated[i] = generate({SNAKE[k]: v for k, v in c["params"].items()}, c["seed"])
    return _generated[i]


def profile_of(i):
    """The case's profile, computed once for the tests of this module."""
    if i not in _profiles:
        _profiles[i] = retime(generated(i).contour, CASES[i]["limits"])
    return _profiles[i]


def case_id(c):
    params = "-".join(f"{k}{v}" for k, v in c["params"].items())
    return "-".join([c["seed"], *([params] if params else []), *map(str, c["limits"].values())])


IDS = [case_id(c) for c in CASES]
sha = lambda text: hashlib.sha256(text.encode("utf-8")).hexdigest()  # noqa: E731
#: JavaScript's String.length: UTF-16 code units (an emoji seed counts two).
js_length = lambda text: len(text.encode("utf-16-le")) // 2  # noqa: E731


def test_the_fixtures_span_loops_limits_and_stalls():
    assert len(CASES) >= 20
    stalling = [c for c in CASES if c["params"].get("velThresh") == 0 or c["params"].get("accThresh") == 0]
    assert len(stalling) >= 10
    assert any("alat" not in c["limits"] for c in CASES)
    assert any("along" in c["limits"] and "adec" not in c["limits"] for c in CASES)
    assert any("adec" in c["limits"] and "along" not in c["limits"] for c in CASES)
    assert any("along" in c["limits"] and "adec" in c["limits"] for c in CASES)
    # The friction ellipse's nodes are read too (on the loops that never stop).
    assert len([c for c in CASES if c["limits"].get("grip") == "ellipse"]) >= 5
    # Some tables hold a stall's empty cells (curvature and a_lat).
    assert any(",," in line or line.endswith(",") for c in CASES for line in c["csv"]["length"]["head"][1:])


@pytest.mark.parametrize("i", range(len(CASES)), ids=IDS)
def test_the_readers_give_the_javascript_cores_doubles(i):
    c = CASES[i]
    p = profile_of(i)
    assert p.lap_time == c["lapTime"] and p.length == c["length"] and len(p.phases) == c["phases"]
    for name, method, args in (
        ("speedAt", p.speed_at, c["s"]),
        ("ceilingAt", p.ceiling_at, c["s"]),
        ("timeAt", p.time_at, c["s"]),
        ("lengthAtTime", p.length_at_time, c["t"]),
    ):
        got = [method(x) for x in args]
        wrong = [(x, g, e) for x, g, e in zip(args, got, c[name]) if g != e]
        assert not wrong, (name, wrong[:3])
        # An array gives the same doubles, in its shape.
        arr = method(np.array(args).reshape(-1, 1))
        assert arr.shape == (len(args), 1) and arr.reshape(-1).tolist() == got


@pytest.mark.parametrize("i", range(len(CASES)), ids=IDS)
def test_the_retimed_csv_is_the_javascript_cores_bytes(i):
    c = CASES[i]
    p = profile_of(i)
    for by in ("time", "length"):
        text = "".join(_profile_chunks(p, c["count"], by))
        expected = c["csv"][by]
        assert text.split("\n")[:6] == expected["head"]
        assert (sha(text), js_length(text)) == (expected["sha256"], expected["length"])
        # The table's numbers are the file's.
        table = sample_profile(p, c["count"], by)
        for k, line in enumerate(expected["head"][1:]):
            cells = [float(v) if v else math.nan for v in line.split(",")]
            row = [float(table[name][k]) for name in RETIMED_COLUMNS]
            assert [v if v == v else None for v in row] == [v if v == v else None for v in cells]


#: The public writers retime again: every fourth case and two of the friction ellipse.
PUBLIC = sorted({*range(0, len(CASES), 4), *[i for i, c in enumerate(CASES) if c["limits"].get("grip") == "ellipse"][:2]})


@pytest.mark.parametrize("i", PUBLIC, ids=[IDS[i] for i in PUBLIC])
def test_the_public_writers_give_the_same_bytes(i):
    c = CASES[i]
    g = generated(i)
    text = to_retimed_csv(g.contour, c["limits"], c["count"], "time")
    assert (sha(text), js_length(text)) == (c["csv"]["time"]["sha256"], c["csv"]["time"]["length"])
    doc = to_retimed_json(g, c["limits"], c["json"]["count"], c["json"]["by"])
    assert (sha(doc), js_length(doc)) == (c["json"]["sha256"], c["json"]["length"])
    parsed = json.loads(doc)
    assert parsed["columns"] == list(RETIMED_COLUMNS) and len(parsed["rows"]) == c["json"]["count"]
    assert parsed["retime"]["lapTime"] == c["lapTime"] and parsed["retime"]["grip"] == c["limits"].get("grip", "box")


def test_the_table_is_numpy_and_streams_in_blocks():
    g = generate({"via_point_count": 5}, "blocks")
    limits = {"vmax": 40, "alat": 9.81, "along": 3, "adec": 6}
    table = sample_retimed(g.contour, limits, 9000, by="length")
    assert isinstance(table, RetimedTable) and table.count == 9000 and table.by == "length"
    assert table.lap_time == retime(g.contour, limits).lap_time
    assert all(table[c].dtype == np.float64 and table[c].shape == (9000,) for c in RETIMED_COLUMNS)
    assert not table.speed.flags.writeable
    assert table.to_numpy().dtype.names == RETIMED_COLUMNS
    # Rows are spaced evenly in s; the chunks (3 blocks of 4096 rows) join to the whole text.
    assert table.s[0] == 0 and np.all(np.diff(table.s) > 0)
    chunks = list(retimed_csv_chunks(g.contour, limits, 9000, "length"))
    assert len(chunks) == 4 and chunks[0] == ",".join(RETIMED_COLUMNS) + "\n"
    assert "".join(chunks) == to_retimed_csv(g.contour, limits, 9000, "length")
    lines = "".join(chunks[1:]).splitlines()
    assert len(lines) == 9000 and float(lines[4096].split(",")[1]) == table.s[4096]


@pytest.mark.parametrize("e", ERRORS, ids=[f"{e['count']}-{e['by']}-{e['limits']}" for e in ERRORS])
def test_bad_options_raise_the_cores_sentences(e):
    """count and by (checked before the limits) and the limits: the JavaScript's sentence, as
    ValueError for a number out of range (RangeError) and TypeError otherwise."""
    contour = generate({"via_point_count": 4}, "errors").contour
    kind = ValueError if e["error"] == "RangeError" else TypeError
    count = e["count"]
    message = python_names(e["message"])
    with pytest.raises(kind) as raised:
        sample_retimed(contour, e["limits"], count, e["by"])
    assert str(raised.value) == message
    with pytest.raises(kind) as raised:
        to_retimed_csv(contour, e["limits"], count, e["by"])
    assert str(raised.value) == message


def python_names(message):
    """The JavaScript sentence with the refused value in Python's names (the package's show())."""
    for js, py in ((", got null", ", got None"), (", got true", ", got True"), (", got an array", ", got a list")):
        if message.endswith(js):
            return message[: -len(js)] + py
    return message


def test_each_option_and_argument_refuses_bad_input():
    g = generate({"via_point_count": 4}, "errors")
    contour = g.contour
    ok = {"vmax": 3}
    for count, kind in ((math.nan, ValueError), (math.inf, ValueError), (0.5, ValueError), (np.int64(0), ValueError)):
        with pytest.raises(kind, match=r"^count must be a whole number from 1 to 10000000, got "):
            sample_retimed(contour, ok, count)
    with pytest.raises(TypeError, match=r'^by must be "time" or "length", got a list$'):
        sample_retimed(contour, ok, 3, ["time"])
    with pytest.raises(TypeError, match="^contour must be a contour"):
        sample_retimed(g, ok, 3)
    with pytest.raises(TypeError, match=r"^result must be the result of generate\(params, seed\)$"):
        to_retimed_json(contour, ok, 3)
    with pytest.raises(TypeError, match="^profile must be a speed profile from retime"):
        sample_profile("profile", 3)
    p = retime(contour, ok)
    with pytest.raises(TypeError, match="^s must be a finite number"):
        p.speed_at("1")
    with pytest.raises(TypeError, match="^s must be a finite number"):
        p.time_at(True)
    with pytest.raises(ValueError, match="^s must be a finite number, got NaN$"):
        p.ceiling_at(math.nan)
    with pytest.raises(ValueError, match="^t must be a finite number, got Infinity$"):
        p.length_at_time(math.inf)
    with pytest.raises(ValueError, match="^s must be finite numbers, got NaN$"):
        p.speed_at(np.array([1.0, math.nan]))
    # Options good, the profile computed once: the counts' edges.
    assert sample_retimed(contour, ok, 1).count == 1
    assert sample_retimed(contour, ok, 2.0, "length").s.tolist() == [0.0, contour.length / 2]


@settings(max_examples=12, deadline=None)
@given(
    count=st.one_of(
        st.integers(max_value=0),
        st.integers(min_value=10_000_001),
        st.floats().filter(lambda x: not (math.isfinite(x) and x == math.floor(x) and 1 <= x <= 1e7)),
    ),
    by=st.text(max_size=8).filter(lambda b: b not in ("time", "length")),
)
def test_any_bad_count_or_by_is_refused_naming_it(count, by):
    contour = generate({"via_point_count": 3}, "bad").contour
    with pytest.raises(ValueError) as raised:
        sample_retimed(contour, {"vmax": 1}, count, "time")
    assert str(raised.value).startswith("count must be a whole number from 1 to 10000000, got ")
    with pytest.raises(TypeError) as raised:
        sample_retimed(contour, {"vmax": 1}, 3, by)
    assert str(raised.value) == f'by must be "time" or "length", got {json.dumps(by, ensure_ascii=False)}'


LOOPS = [generate({"via_point_count": n}, seed).contour for n, seed in ((4, "round"), (6, "trip"), (3, "slow"))]
STALL = generate({"via_point_count": 5, "vel_thresh": 0}, "a").contour


def unwrap(values, inputs, inputs_period, period):
    """Readers' values with a wrap at the lap's very end (an input in the second half of its period
    read as 0: just below the period, rounding to it) put back at the period, to compare in order."""
    return np.where((values == 0) & (inputs > 0.5 * inputs_period), period, values)


# No shrinking: each example retimes a loop, and shrinking a failure would take minutes.
@settings(max_examples=10, deadline=None, phases=[HPhase.explicit, HPhase.reuse, HPhase.generate])
@given(
    loop=st.sampled_from([*LOOPS, STALL]),
    vmax=st.floats(min_value=1, max_value=300),
    alat=st.one_of(st.none(), st.floats(min_value=0.5, max_value=50)),
    along=st.one_of(st.none(), st.floats(min_value=0.1, max_value=20)),
    adec=st.one_of(st.none(), st.floats(min_value=0.1, max_value=20)),
    fractions=st.lists(st.floats(min_value=0, max_value=1, exclude_max=True), min_size=1, max_size=40),
)
def test_time_is_monotone_and_time_and_length_invert_each_other(loop, vmax, alat, along, adec, fractions):
    """time_at rises with s (from 0 at s = 0, below the lap time); length_at_time(time_at(s))
    gives s back within 1e-9·L, and time_at(length_at_time(t)) gives t back within 1e-9 of the
    lap time where the speed there is at least 1e-3 of vmax (slower, t is ill-conditioned in s).
    Just below L (or the lap time) a reader may round to the lap's end, which is its start (0)."""
    limits = {"vmax": vmax, **{k: v for k, v in (("alat", alat), ("along", along), ("adec", adec)) if v is not None}}
    p = retime(loop, limits)
    L = p.length
    lap = p.lap_time
    s = np.sort(np.array(fractions) * L)
    t = p.time_at(s)
    # At s = 0 a lateral span's Chebyshev antiderivative gives its rounding (the core's 7e-18 or
    # −2.8e-17 for two), not 0: a few ulps of the lap either side.
    assert abs(p.time_at(0.0)) <= 1e-12 * lap and abs(p.length_at_time(0.0)) <= 1e-12 * L
    assert np.all((t >= -1e-12 * lap) & (t < lap))
    t = unwrap(t, s, L, lap)
    assert np.all(np.diff(t) >= 0)
    back = unwrap(p.length_at_time(t), t, lap, L)
    assert np.all(np.abs(back - s) <= 1e-9 * L), np.max(np.abs(back - s)) / L
    times = np.sort(np.array(fractions) * lap)
    lengths = p.length_at_time(times)
    # Near t = 0 on a lateral span the core's length antiderivative rounds to a few ulps of L below
    # 0 (−2.6e-14 for the default loop at vmax 300, alat 9.81): the same doubles here.
    assert np.all((lengths >= -1e-12 * L) & (lengths < L))
    lengths = unwrap(lengths, times, lap, L)
    assert np.all(np.diff(lengths) >= 0)
    fast = p.speed_at(lengths) >= 1e-3 * vmax
    again = unwrap(p.time_at(lengths), lengths, L, lap)
    assert np.all(np.abs(again - times)[fast] <= 1e-9 * lap)
    # Every speed is within the ceiling and vmax; but at a stall, where the ceiling falls to 0 at
    # one point, within the last ulps of s before it (v below 1e-6·vmax) the two are rounding, and
    # without along the speed at the stall's own point is the one it leaves at (the core's too).
    v = p.speed_at(s)
    ceiling = p.ceiling_at(s)
    jump = (ceiling == 0) & (along is None)
    assert np.all((v <= ceiling * (1 + 1e-12)) | (v <= 1e-6 * vmax) | jump) and np.all(v <= vmax)
