"""Tracks checked by shapely, an implementation of its own (issue 17).

Every golden track's centre line, drawn by the JavaScript core, must be a simple ring whose band
of half-width w/2 is an annulus (one hole, no overlap: its area is the length times the width, as
Federer's reach promises when the track conditions hold), and whose band of half-width (w + g)/2
still has exactly one hole (facing stretches keep more than the gap between their edges). At a
width just past a track's certified shortest chord or tightest bend, trackStats says it fails.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

shapely = pytest.importorskip("shapely")
from shapely.geometry import LinearRing, Polygon  # noqa: E402

from conftest import run_node  # noqa: E402


@pytest.fixture(scope="module")
def bands(tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    out = Path(tmp_path_factory.mktemp("tracks")) / "bands.json"
    done = run_node("python/tests/node/trackBands.ts", str(out))
    assert done.returncode == 0, done.stderr[-4000:]
    return json.loads(out.read_text(encoding="utf-8"))


def ring(record: dict) -> LinearRing:
    c = record["centre"]
    return LinearRing(list(zip(c[0::2], c[1::2])))


def test_every_golden_track_is_a_simple_ring(bands: list[dict]) -> None:
    assert len(bands) >= 24
    for r in bands:
        assert ring(r).is_simple, r["seed"]


def test_each_band_is_an_annulus_of_area_length_times_width(bands: list[dict]) -> None:
    for r in bands:
        band = Polygon(ring(r)).exterior.buffer(r["width"] / 2, quad_segs=32)
        assert band.geom_type == "Polygon", r["seed"]
        assert len(band.interiors) == 1, r["seed"]
        # The polyline's chords are shorter than the curve by ~1e-7 relative at 4 000 samples;
        # an overlap anywhere would take away at least a bend's worth of area.
        assert band.area == pytest.approx(r["length"] * r["width"], rel=2e-3), r["seed"]


def test_facing_stretches_keep_the_gap(bands: list[dict]) -> None:
    for r in bands:
        band = ring(r).buffer((r["width"] + r["gap"]) / 2 * (1 - 1e-3), quad_segs=32)
        assert band.geom_type == "Polygon" and len(band.interiors) == 1, r["seed"]


def test_too_wide_fails_by_name(bands: list[dict]) -> None:
    for r in bands:
        assert r["tooWideFails"] in ("curvature", "chord", "simple"), r["seed"]
