"""Quintic Loops in Python: random smooth closed curves of quintic segments, the web app's bits.

>>> from quintic_loops import generate, to_json, parse_query
>>> loop = generate({"via_point_count": 7, "step_size": 12.5}, "misty-heron-42")
>>> loop.contour.length  # L, the same double as the app's
"""

from __future__ import annotations

from ._arc4 import seedrandom
from .codec import FORMAT_KEY, SEED_KEY, VIA_KEY, ParsedJSON, ParsedQuery, correct_param, from_json, parse_query, to_query
from .contour import Contour, build_contour
from .export import to_coefficient_csv, to_csv, to_json
from .generate import FORMAT_VERSION, Generated, draw_via_points, evenly_spaced_points, generate, random_points
from .files import ParsedFile, from_file
from .stats import ContourStats, Extreme, contour_stats
from .retime import Phase, SpeedProfile, retime
from .retimed_table import RETIMED_COLUMNS, RetimedTable, retimed_csv_chunks, sample_retimed, to_retimed_csv, to_retimed_json
from .track import GeneratedTrack, TrackEdges, TrackInfo, TrackStart, TrackStats, generate_track, track_edges, track_start, track_stats
from .track_files import hand_track, to_ros_map, to_track_svg, to_tum_csv
from .retime_limits import RETIME_KEYS, check_retime_limits, given_limits
from .formats import to_crazyflie_csv, to_retimed_crazyflie_csv, to_ros_multidof_yaml, to_ros_path_yaml, to_tum_raceline
from .params import DEFAULT_PARAMS, LIMITS, ORDERED_PAIRS, PARAM_SPEC, PARAM_SPECS, ParamSpec, check_seed, describe_range, resolve_params, seed_problem

__version__ = "0.3.0"

__all__ = [
    "DEFAULT_PARAMS",
    "FORMAT_KEY",
    "FORMAT_VERSION",
    "LIMITS",
    "ORDERED_PAIRS",
    "PARAM_SPEC",
    "PARAM_SPECS",
    "RETIME_KEYS",
    "RETIMED_COLUMNS",
    "RetimedTable",
    "retimed_csv_chunks",
    "sample_retimed",
    "to_retimed_csv",
    "to_retimed_json",
    "to_crazyflie_csv",
    "to_retimed_crazyflie_csv",
    "to_ros_multidof_yaml",
    "to_ros_path_yaml",
    "to_tum_raceline",
    "SEED_KEY",
    "VIA_KEY",
    "Contour",
    "ContourStats",
    "Extreme",
    "Generated",
    "ParamSpec",
    "Phase",
    "ParsedFile",
    "ParsedJSON",
    "ParsedQuery",
    "SpeedProfile",
    "build_contour",
    "check_retime_limits",
    "contour_stats",
    "check_seed",
    "correct_param",
    "describe_range",
    "draw_via_points",
    "evenly_spaced_points",
    "from_file",
    "from_json",
    "generate",
    "generate_track",
    "track_edges",
    "track_start",
    "track_stats",
    "hand_track",
    "to_ros_map",
    "to_track_svg",
    "to_tum_csv",
    "GeneratedTrack",
    "TrackEdges",
    "TrackInfo",
    "TrackStart",
    "TrackStats",
    "given_limits",
    "parse_query",
    "random_points",
    "resolve_params",
    "retime",
    "seed_problem",
    "seedrandom",
    "to_coefficient_csv",
    "to_csv",
    "to_json",
    "to_query",
]
