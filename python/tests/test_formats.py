"""The robot formats (quintic_loops.formats) against the TypeScript's (src/formats), from
python/tests/data/formats.json (python/tests/node/formats.ts): every field the TypeScript's bytes,
the angles within 1e-12 rad (issue 19); each file read back as its readers read it (numpy.loadtxt as
crazyswarm's uav_trajectory.py and TUMFTM do, PyYAML as ros2 topic does)."""

from __future__ import annotations

import functools
import io
import json
import math

import numpy as np
import pytest
import yaml

from conftest import PYTHON_DIR
from quintic_loops import (
    build_contour,
    generate,
    retime,
    to_crazyflie_csv,
    to_retimed_crazyflie_csv,
    to_ros_multidof_yaml,
    to_ros_path_yaml,
    to_tum_raceline,
)
from quintic_loops.formats import CRAZYFLIE_HEADER, lap_rows
from quintic_loops.formats._fdlibm import atan2, cos, sin
from quintic_loops.formats.crazyflie import NODES, VANDERMONDE, horner
from quintic_loops.formats.numbers import js_round, ros_time, shortest, yaml_float
from quintic_loops.params import PARAM_SPECS
from quintic_loops.retimed_table import sample_retimed
from quintic_loops.sampling import sample_trajectory

DATA = json.loads((PYTHON_DIR / "tests" / "data" / "formats.json").read_text(encoding="utf-8"))
SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
OPTION = {"maxPieces": "max_pieces", "frameId": "frame_id", "jointName": "joint_name"}
ANGLE = 1e-12
SPECIAL = {"NaN": math.nan, "-0": -0.0, "Infinity": math.inf, "-Infinity": -math.inf}


def number(v):
    return SPECIAL[v] if isinstance(v, str) and v in SPECIAL else v


@functools.lru_cache(maxsize=None)
def _contour(seed, params):
    return generate({SNAKE[k]: v for k, v in json.loads(params).items()}, seed).contour


def contour_of(case):
    return _contour(case["seed"], json.dumps(case["params"]))


def options_of(case):
    return {OPTION.get(k, k): number(v) for k, v in case["options"].items()}


def case_id(case):
    return "-".join([case["seed"], *(f"{k}{v}" for k, v in case["params"].items()), json.dumps(case["options"])])


WRITERS = {
    "crazyflie": lambda c, case, o: to_crazyflie_csv(c, **o),
    "crazyflieRetimed": lambda c, case, o: to_retimed_crazyflie_csv(c, case["limits"], **o),
    "rosPath": lambda c, case, o: to_ros_path_yaml(c, o.pop("count"), **o),
    "rosMultiDOF": lambda c, case, o: to_ros_multidof_yaml(c, o.pop("count"), **o),
    "tum": lambda c, case, o: to_tum_raceline(c, case["limits"], o.pop("count"), **o),
}


@functools.lru_cache(maxsize=None)
def _written(kind, index):
    case = DATA[kind][index]
    return WRITERS[kind](contour_of(case), case, options_of(case))


def written(kind, case):
    """What the Python writes for a fixture case (each written once for all the tests)."""
    return _written(kind, DATA[kind].index(case))


def same_double(a, b):  # the same double, −0 and NaN included
    return (a != a and b != b) or (a == b and math.copysign(1, a) == math.copysign(1, b))


def test_the_nodes_and_their_powers_are_the_typescripts():
    assert list(NODES) == DATA["nodes"]
    assert [list(r) for r in VANDERMONDE] == DATA["vandermonde"]


def test_atan2_is_v8s_fdlibm_bit_for_bit():
    rows = DATA["atan2"]
    assert len(rows) > 2000
    for y, x, r in rows:
        got = atan2(number(y), number(x))
        assert same_double(got, number(r)), (y, x, r, got)
        # and within an ulp of the platform's (correctly rounded on glibc) atan2
        ref = math.atan2(number(y), number(x))
        assert same_double(got, ref) or abs(got - ref) <= math.ulp(ref)


def test_sin_and_cos_are_v8s_fdlibm_bit_for_bit():
    rows = DATA["sincos"]
    assert len(rows) == 2000
    for x, s, c in rows:
        assert same_double(sin(x), number(s)) and same_double(cos(x), number(c)), x
        assert abs(sin(x) - math.sin(x)) <= math.ulp(1.0) and abs(cos(x) - math.cos(x)) <= math.ulp(1.0)


def test_every_file_is_the_typescripts_bytes_with_v8s_angles():
    """With atan2, sin and cos as V8's (the two tests above), the angles too are the fixture's
    bits, so every file is byte for byte the TypeScript's (the contract is 1e-12 rad: the tests
    below; this one says that the port is exact against the Node that wrote the fixture)."""
    for kind in ("crazyflie", "crazyflieRetimed"):
        for case in DATA[kind]:
            assert written(kind, case).csv == case["csv"], case_id(case)
    for kind in ("rosPath", "rosMultiDOF", "tum"):
        for case in DATA[kind]:
            assert written(kind, case) == case["text"], case_id(case)


def test_numbers_as_the_typescript_writes_them():
    assert [shortest(v) for v in (-0.0, 0.0, 1.0, 1e21, 1.5e-7, -2.5)] == ["-0", "0", "1", "1e+21", "1.5e-7", "-2.5"]
    assert [yaml_float(v) for v in (0.0, -0.0, 3.0, 1e-7, 1e21, 2.5e300, math.nan, math.inf, -math.inf)] == [
        "0.0", "-0.0", "3.0", "1.0e-7", "1.0e+21", "2.5e+300", ".nan", ".inf", "-.inf"]
    assert all(yaml.safe_load(yaml_float(v)) == v and isinstance(yaml.safe_load(yaml_float(v)), float) for v in (1e-7, 1e21, -3.0))
    assert [js_round(v) for v in (0.5, 1.5, 2.5, -0.5, -1.5, 0.49999999999999994, -0.2)] == [1, 2, 3, 0, -1, 0, 0]
    assert math.copysign(1, js_round(-0.2)) < 0 and math.copysign(1, js_round(-0.5)) < 0
    assert ros_time(1.9999999999) == (2, 0) and ros_time(3.25) == (3, 250_000_000)


# -- the Crazyflie file ------------------------------------------------------------------------


def yaw_fits_agree(js_rows, py_rows):
    """The yaw columns: the fitted polynomial's values at 65 times a piece within 1e-12 rad."""
    for a, b in zip(js_rows, py_rows):
        pa = [float(v) for v in a[25:]]
        pb = [float(v) for v in b[25:]]
        d = float(a[0])
        for j in range(65):
            tau = (j / 64) * d
            assert abs(horner(pa, tau) - horner(pb, tau)) <= ANGLE


def check_crazyflie(case, out, retimed):
    js = case["csv"].splitlines()
    py = out.csv.splitlines()
    assert py[0] == js[0] == CRAZYFLIE_HEADER
    assert len(py) == len(js) == out.piece_count + 1 == case["pieceCount"] + 1
    js_rows = [line.split(",") for line in js[1:]]
    py_rows = [line.split(",") for line in py[1:]]
    for a, b in zip(js_rows, py_rows):
        assert len(b) == 33
        assert b[:25] == a[:25]  # duration, x, y, z: the TypeScript's bytes
    yaw = case["options"].get("yaw", "zero")
    if yaw == "zero":
        assert out.csv == case["csv"]
        assert out.yaw_error == case["yawError"] == 0
    else:
        yaw_fits_agree(js_rows, py_rows)
        assert abs(out.yaw_error - case["yawError"]) <= ANGLE
    assert out.note == case["note"]
    pieces = options_of(case).get("max_pieces", 31)
    assert len(out.files) == case["fileCount"]
    lines = py[1:]
    assert out.files == [
        "\n".join([CRAZYFLIE_HEADER, *lines[k : k + pieces]]) + "\n" for k in range(0, len(lines), pieces)
    ]
    # crazyswarm's uav_trajectory.py: np.loadtxt(filename, delimiter=",", skiprows=1, ndmin=2)
    table = np.loadtxt(io.StringIO(out.csv), delimiter=",", skiprows=1, ndmin=2)
    assert table.shape == (out.piece_count, 33)
    if retimed:
        assert math.isclose(table[:, 0].sum(), out.lap_time, rel_tol=1e-12)
    return table


@pytest.mark.parametrize("case", DATA["crazyflie"], ids=[case_id(c) for c in DATA["crazyflie"]])
def test_crazyflie_is_the_typescripts(case):
    contour = contour_of(case)
    out = written("crazyflie", case)
    table = check_crazyflie(case, out, retimed=False)
    # The file's polynomials (an independent Horner, numpy's) give the trajectory table's x, y, v.
    o = options_of(case)
    sc = o.get("scale", 1)
    origin = o.get("origin", {"x": 0, "y": 0})
    lap = o.get("duration", contour.period)
    n = contour.via_point_count
    trajectory = sample_trajectory(contour, 4 * n, "time", lap)
    for k in range(4 * n):
        i, tau = divmod(trajectory.t[k], lap / n)
        row = table[min(int(i), n - 1)]
        x = np.polynomial.polynomial.polyval(tau, row[1:9])
        y = np.polynomial.polynomial.polyval(tau, row[9:17])
        vx = np.polynomial.polynomial.polyval(tau, np.polynomial.polynomial.polyder(row[1:9]))
        size = max(1.0, abs(trajectory.x[k]) + abs(trajectory.y[k])) * sc
        assert abs(x - (trajectory.x[k] - origin["x"]) * sc) <= 1e-9 * size
        assert abs(y - (trajectory.y[k] - origin["y"]) * sc) <= 1e-9 * size
        assert abs(vx - trajectory.vx[k] * sc) <= 1e-9 * max(size, abs(trajectory.speed[k] * sc))
    assert np.all(table[:, 17] == o.get("height", 1))


@pytest.mark.parametrize("case", DATA["crazyflieRetimed"], ids=[case_id(c) for c in DATA["crazyflieRetimed"]])
def test_retimed_crazyflie_is_the_typescripts(case):
    out = written("crazyflieRetimed", case)
    check_crazyflie(case, out, retimed=True)
    assert out.lap_time == case["lapTime"] == retime(contour_of(case), case["limits"]).lap_time
    assert out.fit_error == case["fitError"]
    assert out.velocity_error == case["velocityError"]


# -- ROS ------------------------------------------------------------------------------------


def compare_ros(js_text, py_text):
    """Every line the TypeScript's bytes but the quaternions', whose components agree within 1e-12."""
    js = js_text.splitlines()
    py = py_text.splitlines()
    assert len(js) == len(py)
    quaternions = 0
    for a, b in zip(js, py):
        key = a.strip().split(":")[0]
        if key in ("orientation", "rotation"):
            qa = yaml.safe_load(a.split(": ", 1)[1])
            qb = yaml.safe_load(b.split(": ", 1)[1])
            assert b.split("{")[0] == a.split("{")[0]
            assert qa["x"] == qb["x"] == 0 and qa["y"] == qb["y"] == 0
            assert abs(qa["z"] - qb["z"]) <= ANGLE and abs(qa["w"] - qb["w"]) <= ANGLE
            quaternions += 1
        else:
            assert b == a
    return quaternions


def ros_call(kind, case):
    o = options_of(case)
    count = o.pop("count")
    return written(kind, case), count, o


def rows_of(case):
    o = options_of(case)
    count = o.pop("count")
    keep = {k: v for k, v in o.items() if k in ("by", "limits", "duration", "scale", "origin")}
    return lap_rows(contour_of(case), count, **keep)


@pytest.mark.parametrize("case", DATA["rosPath"], ids=[case_id(c) for c in DATA["rosPath"]])
def test_ros_path_is_the_typescripts(case):
    text, count, o = ros_call("rosPath", case)
    assert compare_ros(case["text"], text) == count
    # PyYAML (YAML 1.1, as ros2 topic pub reads it): floats are floats, the numbers the rows'.
    doc = yaml.safe_load(text)
    js_doc = yaml.safe_load(case["text"])
    assert doc["header"] == js_doc["header"] == {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": o.get("frame_id", "map")}
    rows = rows_of(case)
    assert len(doc["poses"]) == count
    for k, pose in enumerate(doc["poses"]):
        p = pose["pose"]["position"]
        assert all(isinstance(p[a], float) for a in "xyz")
        assert p["x"] == rows.x[k] and p["y"] == rows.y[k] and p["z"] == o.get("height", 0)
        stamp = pose["header"]["stamp"]
        assert isinstance(stamp["sec"], int) and 0 <= stamp["nanosec"] < 1_000_000_000
        assert abs(stamp["sec"] + stamp["nanosec"] * 1e-9 - rows.t[k]) <= 5e-10 + 1e-15 * rows.t[k]
        q = pose["pose"]["orientation"]
        assert abs(q["z"] ** 2 + q["w"] ** 2 - 1) < 1e-15
        if rows.speed[k] > 0:  # the quaternion's yaw is the heading (modulo 2π)
            turn = math.atan2(2 * q["z"] * q["w"], q["w"] ** 2 - q["z"] ** 2) - math.atan2(rows.vy[k], rows.vx[k])
            assert abs(math.remainder(turn, 2 * math.pi)) < 1e-9


@pytest.mark.parametrize("case", DATA["rosMultiDOF"], ids=[case_id(c) for c in DATA["rosMultiDOF"]])
def test_ros_multidof_is_the_typescripts(case):
    text, count, o = ros_call("rosMultiDOF", case)
    assert compare_ros(case["text"], text) == count
    doc = yaml.safe_load(text)
    assert doc["joint_names"] == [o.get("joint_name", "base_link")]
    rows = rows_of(case)
    for k, point in enumerate(doc["points"]):
        v = point["velocities"][0]
        a = point["accelerations"][0]
        assert (v["linear"]["x"], v["linear"]["y"], v["angular"]["z"]) == (rows.vx[k], rows.vy[k], rows.yaw_rate[k])
        assert (a["linear"]["x"], a["linear"]["y"]) == (rows.ax[k], rows.ay[k])
        expected = 0 if rows.yaw_acceleration is None else rows.yaw_acceleration[k]
        assert a["angular"]["z"] == expected
        assert all(isinstance(v["linear"][c], float) for c in "xyz")


def test_a_stall_keeps_the_previous_heading():
    case = next(c for c in DATA["rosPath"] if c["seed"] == "stall-v" and "limits" not in c["options"])
    rows = rows_of(case)
    stalled = [k for k in range(rows.count) if rows.vx[k] == 0 and rows.vy[k] == 0]
    assert len(stalled) > 1
    poses = yaml.safe_load(to_ros_path_yaml(contour_of(case), case["options"]["count"]))["poses"]
    for k in stalled:
        if k == 0:  # nothing before the first row: heading 0
            assert poses[0]["pose"]["orientation"] == {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
        else:
            assert poses[k]["pose"]["orientation"] == poses[k - 1]["pose"]["orientation"]


# -- TUMFTM ---------------------------------------------------------------------------------


@pytest.mark.parametrize("case", DATA["tum"], ids=[case_id(c) for c in DATA["tum"]])
def test_tum_raceline_is_the_typescripts(case):
    o = options_of(case)
    count = o.pop("count")
    text = written("tum", case)
    js = case["text"].splitlines()
    py = text.splitlines()
    assert len(py) == len(js) == count + 4
    assert py[:3] == js[:3]
    for a, b in zip(js[3:], py[3:]):
        fa, fb = a.split("; "), b.split("; ")
        assert fa[:3] + fa[4:] == fb[:3] + fb[4:]  # every column but psi: the TypeScript's bytes
        assert abs(float(fa[3]) - float(fb[3])) <= ANGLE
    # As TUMFTM reads it: np.loadtxt(file, comments="#", delimiter=";").
    table = np.loadtxt(io.StringIO(text), comments="#", delimiter=";")
    assert table.shape == (count + 1, 7)
    rows = sample_retimed(contour_of(case), case["limits"], count, "length")
    sc = o.get("scale", 1)
    assert np.array_equal(table[:-1, 0], rows.s * sc)
    assert table[-1, 0] == contour_of(case).length * sc
    assert np.array_equal(table[-1, 1:], table[0, 1:])
    assert np.array_equal(table[:-1, 5], rows.speed * sc)
    assert np.all(table[:, 3] >= -math.pi) and np.all(table[:, 3] < math.pi)
    # ax: (v_{i+1}² − v_i²) / (2Δs), the closing row's the first's
    ds = np.diff(table[:, 0])
    assert np.allclose(table[:-1, 6] * 2 * ds, np.diff(table[:, 5] ** 2), rtol=1e-9, atol=1e-9 * sc**2)


def test_the_fixtures_cover_what_the_brief_asks_for():
    cases = DATA["crazyflie"]
    assert len(cases) >= 10 and {c["options"].get("yaw", "zero") for c in cases} == {"zero", "tangent"}
    assert any("origin" in c["options"] and "scale" in c["options"] for c in cases)
    assert any(c["params"].get("velThresh") == 0 for c in cases)  # a loop that stalls at its via points
    assert any(c["note"] is not None for c in cases) and any(c["fileCount"] > 1 for c in cases)
    cases = DATA["rosPath"]
    assert len(cases) >= 10 and {c["options"].get("by", "time") for c in cases} == {"time", "length"}
    assert any("limits" in c["options"] for c in cases) and any("duration" in c["options"] for c in cases)
    stalls = [c for c in cases if c["params"].get("velThresh") == 0]
    assert any("limits" in c["options"] for c in stalls) and any("limits" not in c["options"] for c in stalls)
    for kind in ("tum", "crazyflieRetimed"):
        cases = DATA[kind]
        assert len(cases) >= 10 and any(c["params"].get("velThresh") == 0 for c in cases)
        assert any("scale" in c["options"] for c in cases) and any("origin" in c["options"] for c in cases)


# -- bad input ------------------------------------------------------------------------------


def python_sentence(message):
    for js, py in OPTION.items():
        message = message.replace(js, py)
    return message


@pytest.mark.parametrize("error", DATA["errors"], ids=[f"{e['fn']}-{json.dumps(e['options'])}" for e in DATA["errors"]])
def test_bad_options_get_the_typescripts_sentence(error):
    contour = generate(None, "misty-heron-42").contour
    with pytest.raises((ValueError, TypeError)) as caught:
        WRITERS[error["fn"]](contour, error, options_of(error))
    assert str(caught.value) == python_sentence(error["message"])


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda c: to_crazyflie_csv(c, scale="2"), TypeError, 'scale must be a finite number above 0 (units of the robot per world unit), got "2"'),
        (lambda c: to_crazyflie_csv(c, origin=(1, 2)), TypeError, "origin must be a dict { x, y } with finite numbers, got a tuple"),
        (lambda c: to_crazyflie_csv(c, origin={"x": 1}), TypeError, "origin must be a dict { x, y } with finite numbers, got a dict"),
        (lambda c: to_crazyflie_csv(c, origin={"x": math.nan, "y": 0}), TypeError, "origin must be a dict"),
        (lambda c: to_crazyflie_csv(c, duration="10"), TypeError, 'duration must be a finite number of seconds above 0, got "10"'),
        (lambda c: to_crazyflie_csv(c, max_pieces=True), ValueError, "max_pieces must be a whole number from 1 up, got True"),
        (lambda c: to_crazyflie_csv(c, height=None, yaw=3), TypeError, 'yaw must be "zero" or "tangent", got 3'),
        (lambda c: to_ros_path_yaml(c, 5, frame_id=7), TypeError, "frame_id must be a non-empty string, got 7"),
        (lambda c: to_ros_multidof_yaml(c, 5, height="1"), TypeError, 'height must be a finite number, got "1"'),
        (lambda c: to_tum_raceline(c, {"vmax": 5, "grip": "sand"}, 5), TypeError, 'grip must be "box" or "ellipse", got "sand"'),
        (lambda c: to_retimed_crazyflie_csv(c, {"vmax": 5}, tolerance="1"), TypeError, 'tolerance must be a finite number above 0 (robot units), got "1"'),
        (lambda c: to_crazyflie_csv("loop"), TypeError, 'contour must be a contour from build_contour or generate, got "loop"'),
        (lambda c: to_ros_path_yaml(c, 5, limits={"vmax": 3}, duration=2.5), TypeError, "duration (2.5) applies to the loop's own timing"),
    ],
)
def test_bad_input_names_the_value(call, error, words):
    contour = generate(None, "misty-heron-42").contour
    with pytest.raises(error) as caught:
        call(contour)
    assert str(caught.value).startswith(words)


def test_a_loop_of_length_zero_has_no_retimed_file():
    still = build_contour([{"x": 5, "y": 5, "vx": 0, "vy": 0, "ax": 0, "ay": 0}] * 3, 1)
    for write in (lambda: to_tum_raceline(still, {"vmax": 1}, 5), lambda: to_retimed_crazyflie_csv(still, {"vmax": 1})):
        with pytest.raises(ValueError, match="length 0"):
            write()
