"""The retiming keys of a share link (vmax, alat, along, adec, grip): parse_query's retime and
problems and to_query's text, as the JavaScript core's parseQuery and toQuery give them
(python/tests/data/retime-query.json, from python/tests/node/fixtures.ts)."""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import check_retime_limits, given_limits, parse_query, to_query

DATA = json.loads((PYTHON_DIR / "tests" / "data" / "retime-query.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize("case", DATA["read"], ids=[c["link"][7:40] for c in DATA["read"]])
def test_links_read_as_the_javascript_core_reads_them(case):
    q = parse_query(case["link"])
    assert q.retime == case["retime"]
    assert q.problems == case["problems"]


@pytest.mark.parametrize("case", DATA["written"], ids=[str(c["retime"])[:40] for c in DATA["written"]])
def test_limits_write_as_the_javascript_core_writes_them(case):
    assert to_query({"via_point_count": 7}, "s", retime=case["retime"]) == case["query"]


def test_the_fixtures_cover_every_key_and_refusal():
    links = " ".join(c["link"] for c in DATA["read"])
    assert all(f"{k}=" in links for k in ("vmax", "alat", "along", "adec", "grip"))
    problems = " ".join(p for c in DATA["read"] for p in c["problems"])
    for part in ("ignored, the loop keeps its own timing", "vmax is absent", "vmax is not valid", "using grip=box"):
        assert part in problems


limit = st.floats(min_value=1e-9, max_value=1e9, allow_nan=False)


@settings(deadline=None)
@given(
    vmax=limit,
    alat=st.none() | limit,
    along=st.none() | limit,
    adec=st.none() | limit,
    ellipse=st.booleans(),
)
def test_limits_round_trip_through_a_link(vmax, alat, along, adec, ellipse):
    limits = {"vmax": vmax, "alat": alat, "along": along, "adec": adec}
    if ellipse and alat is not None and along is not None:
        limits["grip"] = "ellipse"
    q = parse_query(to_query(None, "s", retime=limits))
    assert q.problems == []
    assert q.retime == given_limits(check_retime_limits(limits))


@pytest.mark.parametrize(
    ("limits", "error", "words"),
    [
        ({}, TypeError, "limits.vmax (top speed) is required: a number from 1e-9 to 1000000000"),
        ({"vmax": 0}, ValueError, "vmax (top speed) must be a number from 1e-9 to 1000000000, got 0"),
        ({"vmax": 1, "alat": math.inf}, ValueError, "alat (lateral acceleration limit) must be a number from 1e-9 to 1000000000, got Infinity"),
        ({"vmax": "30"}, TypeError, 'vmax (top speed) must be a number from 1e-9 to 1000000000, got "30"'),
        ({"vmax": 1, "grip": "ellipse", "alat": 2}, TypeError, "along missing: give it or use grip=box"),
        ({"vmax": 1, "grip": "ice"}, TypeError, 'grip must be "box" or "ellipse", got "ice"'),
        ([1], TypeError, "limits must be a dict"),
    ],
)
def test_bad_limits_raise_with_a_sentence(limits, error, words):
    with pytest.raises(error, match=None) as info:
        to_query(None, "s", retime=limits)
    assert words in str(info.value)


def test_adec_defaults_to_along_and_is_written_only_when_it_differs():
    assert check_retime_limits({"vmax": 5, "along": 2}) == {"vmax": 5.0, "alat": math.inf, "along": 2.0, "adec": 2.0, "grip": "box"}
    assert to_query(None, "s", retime={"vmax": 5, "along": 2, "adec": 2}) == "seed=s&vmax=5&along=2"
    assert parse_query("seed=s&n=3").retime is None
