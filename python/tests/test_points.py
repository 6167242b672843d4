"""point_at_length on arrays (the blocked numpy loop of _batch.py) gives the JavaScript core's
pointAtLength to the bit (python/tests/data/points.json, from python/tests/node/fixtures.ts)."""

from __future__ import annotations

import hashlib
import json
import zlib

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import generate
from quintic_loops._batch import BLOCK
from quintic_loops.params import PARAM_SPECS

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
CASES = json.loads((PYTHON_DIR / "tests" / "data" / "points.json").read_text(encoding="utf-8"))
EPS = 2.0**-52


def lengths(L: float) -> np.ndarray:
    """fixtures.ts's lengths: (k·φ mod 1)·3L − L for k < 4096, then edge values."""
    k = np.arange(4096, dtype=np.float64)
    s = ((k * 0.6180339887498949) % 1) * 3 * L - L
    return np.concatenate([s, [0.0, -0.0, L, -L, 2 * L, 1e-300, -1e-300, 1e300, -1e300, L * (1 - EPS)]])


def test_points_at_lengths_are_the_javascript_cores():
    assert len(CASES) == 4
    for case in CASES:
        contour = generate({SNAKE[k]: v for k, v in case["params"].items()}, case["seed"]).contour
        assert contour.length == case["length"]
        s = lengths(contour.length)
        assert s.shape[0] == case["count"]
        xy = np.ascontiguousarray(contour.point_at_length(s), dtype="<f8")
        assert list(xy[0]) == case["first"]
        assert hashlib.sha256(xy.tobytes()).hexdigest() == case["sha256"], case["seed"]


def reference(contour, s: np.ndarray) -> np.ndarray:
    """The unblocked path (table look-up by _locate, then the quintic), element by element."""
    seg, w = contour._locate(s)
    c = contour.coefficients[seg]
    out = np.empty((s.shape[0], 2))
    for axis in (0, 1):
        o = 6 * axis
        v = c[:, o + 5].copy()
        for j in range(4, -1, -1):
            v = v * w + c[:, o + j]
        out[:, axis] = v
    return out


@settings(max_examples=20, deadline=None)
@given(
    seed=st.text(min_size=1, max_size=10),
    n=st.integers(min_value=1, max_value=30),
    extra=st.integers(min_value=-3, max_value=3),
    span=st.sampled_from([1.0, 3.0, 1e6]),
)
def test_blocks_change_nothing(seed, n, extra, span):
    """Across block boundaries, wrapped lengths and shapes, the array answer is the unblocked one."""
    contour = generate({"via_point_count": n}, seed).contour
    L = contour.length
    count = BLOCK + 7 + extra
    rng = np.random.default_rng(zlib.crc32(seed.encode("utf-8", "surrogatepass")))
    s = (rng.random(count) * 2 - 1) * span * L
    s[: count // 3] = np.abs(s[: count // 3]) % L  # a run inside (0, L) in the first block
    got = contour.point_at_length(s)
    np.testing.assert_array_equal(got.view(np.uint64), reference(contour, s).view(np.uint64))
    shaped = contour.point_at_length(s[:12].reshape(3, 4))
    assert shaped.shape == (3, 4, 2)
    np.testing.assert_array_equal(shaped.reshape(12, 2), got[:12])
    assert contour.point_at_length(float(s[5])) == tuple(got[5])


def test_a_stall_at_both_ends_of_a_long_segment_is_the_javascript_cores():
    """tests/core/arcLength/handValues.test.ts's fixed example: beside the stall at (0, 0) the
    speed is rounding noise, and pieces shorter than the tolerance take a straight line (227
    pieces, not 221 906). The times are the JavaScript core's tAtLength(j/20 · L), to the bit."""
    via = [
        {"x": 558, "y": 1 / 3, "vx": 0, "vy": 0, "ax": 0, "ay": 0.1},
        {"x": 0, "y": 0, "vx": 0, "vy": 0, "ax": 0, "ay": 0},
    ]
    contour = generate({"step_size": 1}, "s", via).contour
    assert contour.length == 1116.0001991985064
    assert contour._table.count == 227
    t = contour.t_at_length(np.linspace(0, 20, 21) / 20 * contour.length)
    # fmt: off
    js = [0, 0.24663645458661276, 0.3265979391274899, 0.38981835161639045, 0.4462540984586331,
          0.5000000008787503, 0.5537459032980332, 0.6101816501374675, 0.6734020626202535,
          0.7533635471462314, 1, 1.2466364528537686, 1.3265979373797467, 1.3898183498625325,
          1.446254096701967, 1.4999999991212498, 1.5537459015413668, 1.6101816483836096,
          1.6734020608725102, 1.7533635454133871, 0]
    # fmt: on
    assert [float(x) for x in t] == js
