"""Tracks (src/core/track): generate_track, track_stats and track_start, the core's bits.

>>> from quintic_loops.track import generate_track
>>> loop = generate_track({"via_point_count": 8}, "misty-heron-42", width=20, gap=10)
>>> loop.track.attempts, loop.track.start.x
(1, 412.54771003970245)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Optional

import numpy as np

from ._jsnum import js_string, show
from ._track_chords import sample_at, shortest_double_normal
from ._track_draw import TRACK_MARGIN, draw_track_via_points, sampled_bend_fails
from ._track_edges import TrackEdges, track_edges
from .contour import Contour
from .generate import Generated, random_points, via_point_stream
from .params import check_seed, resolve_params
from .stats import contour_stats

__all__ = [
    "MAX_ATTEMPTS",
    "STRAIGHT_FRACTION",
    "TRACK_MARGIN",
    "GeneratedTrack",
    "TrackEdges",
    "TrackInfo",
    "TrackStart",
    "TrackStats",
    "check_track_options",
    "generate_track",
    "track_edges",
    "track_start",
    "track_stats",
]

MAX_ATTEMPTS = 1000
TRACK_VIA_POINTS = (3, 100)
STRAIGHT_FRACTION = 0.25
START_SAMPLES = 1024
_RANGES = {"width": (0, 100_000), "gap": (0, 100_000), "kmax": (0, 1_000_000)}
CONDITIONS = ("speed", "curvature", "kmax", "simple", "chord")
WORDS = {
    "speed": "the speed came to 0",
    "curvature": "a bend was tighter than half the width",
    "kmax": "a bend was tighter than kmax allows",
    "simple": "the centre line crossed itself",
    "chord": "facing stretches came within the width plus the gap",
}


@dataclass(frozen=True)
class TrackStats:
    """Each condition's margin (≥ 1e-6 passes) and the first that fails (trackStats.ts)."""

    speed: float
    curvature: float
    kmax: float
    simple: float
    chord: Optional[float]
    max_curvature: float
    shortest_chord: Optional[float]
    fails: Optional[str]


@dataclass(frozen=True)
class TrackStart:
    """The start/finish pose: a point and its heading as a unit vector."""

    t: float
    s: float
    x: float
    y: float
    dx: float
    dy: float


@dataclass(frozen=True)
class TrackInfo:
    """The format's ``track`` object (kmax None when not given)."""

    width: float
    gap: float
    kmax: Optional[float]
    attempts: Optional[int]  # None for a hand-set track (hand_track): no draw was taken
    start: TrackStart
    stats: TrackStats


@dataclass(frozen=True)
class GeneratedTrack(Generated):
    """A Generated loop with its ``track``."""

    track: Optional[TrackInfo] = None


def _is_number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer, np.floating))


def check_track_options(width: Any, gap: Any = 0, kmax: Any = None) -> tuple[float, float, Optional[float]]:
    """keys.ts's checkTrackOptions: a sentence naming the key, the value and its range."""

    def read(name: str, value: Any) -> float:
        lo, hi = _RANGES[name]
        opening = "0 ≤" if name == "gap" else "0 <"
        if not _is_number(value) or not math.isfinite(float(value)):
            raise TypeError(f"track {name} must be a number, {opening} {name} ≤ {js_string(hi)}, got {show(value)}")
        v = float(value)
        if not (v >= lo if name == "gap" else v > lo) or v > hi:
            raise ValueError(f"track {name} must be {opening} {name} ≤ {js_string(hi)}, got {show(value)}")
        return v

    w = read("width", width)
    g = 0.0 if gap is None else read("gap", gap)
    k = None if kmax is None else read("kmax", kmax)
    return w, g, k


def track_stats(contour: Contour, width: Any, gap: Any = 0, kmax: Any = None) -> TrackStats:
    """How far the contour is from each track condition at width w, gap g and cap kmax."""
    if not isinstance(contour, Contour):
        raise TypeError(f"contour must be a contour from build_contour or generate, got {show(contour)}")
    return _measure(contour, *check_track_options(width, gap, kmax), decide=False)


def _measure(contour: Contour, width: float, gap: float, kmax: Optional[float], decide: bool) -> TrackStats:
    """trackStats.ts's measureTrack."""
    stats = contour_stats(contour)
    max_speed = stats.max_speed.value
    min_speed = stats.min_speed.value
    speed = min_speed / max_speed if max_speed > 0 else 0.0
    k = stats.max_curvature.value if min_speed > 0 else math.inf
    curvature = 1 - (k * width) / 2
    capped = math.inf if kmax is None else 1 - k / kmax
    crossings = stats.self_intersections
    simple = 1.0 if crossings == 0 else -(math.inf if crossings is None else float(crossings))
    threshold = (width + gap) * (1 + TRACK_MARGIN)
    target = 2 * (width + gap)
    shortest: Optional[float] = None
    before = speed >= TRACK_MARGIN and curvature >= TRACK_MARGIN
    if before and (not decide or (capped >= TRACK_MARGIN and simple >= TRACK_MARGIN)):
        cells = min(2048, max(64, math.ceil(stats.length / (width + gap))))
        stop_below = threshold if decide else -math.inf
        shortest = shortest_double_normal(contour, k, stats.length / cells, target, stop_below)
    chord = None if shortest is None else min(shortest, target) / (width + gap) - 1
    fails: Optional[str] = None
    for name, m in zip(CONDITIONS, (speed, curvature, capped, simple, chord)):
        if m is not None and not (m >= TRACK_MARGIN):
            fails = name
            break
    else:
        if chord is None:
            fails = "chord"
    return TrackStats(
        speed=speed,
        curvature=curvature,
        kmax=capped,
        simple=simple,
        chord=chord,
        max_curvature=k,
        shortest_chord=None if shortest is None else (math.inf if shortest >= target else shortest),
        fails=fails,
    )


def track_start(contour: Contour, max_curvature: float) -> TrackStart:
    """The middle of the longest stretch (1 024 samples evenly in arc length) with |κ| at most
    STRAIGHT_FRACTION of the largest, its heading a unit vector (s = 0 if none)."""
    L = contour.length
    s_k = (np.arange(START_SAMPLES, dtype=np.float64) * L) / START_SAMPLES
    seg, w = contour._locate(s_k)
    t_k = contour._time_of(seg, w)
    seg, w = contour._locate_time(t_k)
    with np.errstate(all="ignore"):
        kappa = np.abs(contour._curvature(seg, w))
        straight = (kappa <= STRAIGHT_FRACTION * max_curvature).tolist()
    best_start = 0
    best_length = 0
    if False in straight:
        first = straight.index(False)
        run = 0
        for q in range(1, START_SAMPLES + 1):
            k = (first + q) % START_SAMPLES
            if straight[k]:
                run += 1
                if run > best_length:
                    best_length, best_start = run, (k - run + 1 + START_SAMPLES) % START_SAMPLES
            else:
                run = 0
    middle = (best_start + best_length // 2) % START_SAMPLES
    s = (middle * L) / START_SAMPLES
    x, y, dx, dy = sample_at(contour, np.array([s]))
    seg, w = contour._locate(np.array([s]))
    t = float(contour._time_of(seg, w)[0])
    return TrackStart(t=t, s=s, x=float(x[0]), y=float(y[0]), dx=float(dx[0]), dy=float(dy[0]))


def _check_track_params(p: Mapping[str, float], width: float, gap: float) -> None:
    n = p["via_point_count"]
    if n < TRACK_VIA_POINTS[0] or n > TRACK_VIA_POINTS[1]:
        raise ValueError(f"a track needs via_point_count from 3 to 100, got {show(n)}")
    side = min(p["max_x"] - p["min_x"], p["max_y"] - p["min_y"])
    if not (width + gap < side):
        raise ValueError(
            f"a track of width {show(width)} and gap {show(gap)} cannot fit: width + gap must be less "
            f"than the smaller side of the bounds, {show(side)}"
        )


def generate_track(
    params: Optional[Mapping[str, Any]], seed: str, width: Any = None, gap: Any = 0, kmax: Any = None
) -> GeneratedTrack:
    """The first of at most 1 000 draws of the track rule from the seed's via-point stream that is
    a valid track of width w with gap g (and |κ| ≤ kmax when given), as the core's generateTrack.

    Raises TypeError or ValueError on a bad value before any attempt, and ValueError with the
    format's sentence when no attempt is valid.
    """
    w, g, k = check_track_options(width, gap, kmax)
    p = resolve_params(params)
    seed = check_seed(seed)
    _check_track_params(p, w, g)
    stream = via_point_stream(seed)
    failures = dict.fromkeys(CONDITIONS, 0)
    T = float(p["step_size"])
    for attempt in range(1, MAX_ATTEMPTS + 1):
        via = draw_track_via_points(p, 0.5 * (w + g), stream)
        bend = sampled_bend_fails(via, T, w, k)
        if bend is not None:
            failures[bend] += 1
            continue
        contour = Contour(via, T)
        stats = _measure(contour, w, g, k, decide=True)
        if stats.fails is not None:
            failures[stats.fails] += 1
            continue
        points = random_points(contour, int(p["rand_point_count"]), seed)
        points.setflags(write=False)
        info = TrackInfo(width=w, gap=g, kmax=k, attempts=attempt, start=track_start(contour, stats.max_curvature), stats=stats)
        return GeneratedTrack(params=dict(p), seed=seed, contour=contour, random_points=points, edited=False, track=info)
    worst = CONDITIONS[0]
    for name in CONDITIONS[1:]:
        if failures[name] > failures[worst]:
            worst = name
    raise ValueError(
        f"no valid track for seed {show(seed)} in {MAX_ATTEMPTS} attempts: most often ({failures[worst]} times) "
        f"{WORDS[worst]}; try a smaller width or gap, larger bounds or fewer via points"
    )
