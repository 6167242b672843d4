"""The same bits as the JavaScript core, proved against Node (python/tests/node/crosscheck.ts):

- npm seedrandom's doubles for every seed (the ARC4 port);
- String(x) and toFixed for doubles of every kind (the number writer);
- random share queries across the whole parameter ranges (via links, emoji and long seeds,
  numeric-looking seeds, T = 0.001 and 10⁴, n up to 1 000, corrected values): parse_query reads
  each as parseQuery does, and to_json gives the JSON export's bytes (SHA-256 of the UTF-8);
- the trajectory CSV's bytes for a subset.
"""

from __future__ import annotations

import hashlib
import json
import struct

from conftest import CROSS_QUERIES, CROSS_SEEDS
from quintic_loops import generate, parse_query, seedrandom, to_json
from quintic_loops._jsnum import js_string, to_fixed
from quintic_loops.params import PARAM_SPECS
from quintic_loops.sampling import to_trajectory_csv

JS = {s.name: s.js_name for s in PARAM_SPECS}


def digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def first_difference(mine: str, theirs: str) -> str:
    a, b = mine.splitlines(), theirs.splitlines()
    for k, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"line {k}: python {x!r} vs node {y!r}"
    return f"{len(a)} lines vs {len(b)}"


def test_node_answered_every_question(crosscheck):
    assert crosscheck["end"] == {"kind": "end", "queries": CROSS_QUERIES, "seeds": CROSS_SEEDS}
    assert len(crosscheck["arc4"]) == CROSS_SEEDS >= 10_000
    assert len(crosscheck["query"]) == CROSS_QUERIES >= 2_000


def test_arc4_gives_npm_seedrandoms_doubles_for_every_seed(crosscheck):
    kinds = {"empty": 0, "number": 0, "nul": 0, "astral": 0, "long": 0, "64": 0}
    failures = []
    for r in crosscheck["arc4"]:
        seed = r["seed"]
        value = float(seed["number"]) if isinstance(seed, dict) else seed
        rng = seedrandom(value)
        got = [rng() for _ in r["doubles"]]
        if got != r["doubles"] or rng.int32() != r["int32"] or rng.quick() != r["quick"]:
            failures.append(seed)
        if isinstance(seed, dict):
            kinds["number"] += 1
        else:
            kinds["empty"] += seed == ""
            kinds["nul"] += "\0" in seed
            kinds["astral"] += any(ord(c) > 0xFFFF for c in seed)
            kinds["long"] += len(seed) >= 256
            kinds["64"] += len(seed) == 64
    assert failures == []
    assert all(count > 0 for count in kinds.values()), kinds


def test_numbers_are_written_as_javascript_writes_them(crosscheck):
    failures = []
    for bits, text, fixed3, fixed1 in crosscheck["numbers"]:
        v = struct.unpack(">d", bytes.fromhex(bits))[0]
        if (js_string(v), to_fixed(v, 3), to_fixed(v, 1)) != (text, fixed3, fixed1):
            failures.append((bits, text, js_string(v), fixed3, to_fixed(v, 3), fixed1, to_fixed(v, 1)))
    assert len(crosscheck["numbers"]) >= 30_000
    assert failures[:5] == []


def _plain(value):
    """JSON-equal values compare equal whatever their Python types (5 and 5.0)."""
    return json.loads(json.dumps(value), parse_int=float)


def test_queries_read_and_export_as_the_javascript_core_does(crosscheck):
    parse_failures = []
    json_failures = []
    stats = {"via": 0, "problems": 0, "n>=400": 0, "T=0.001": 0, "T=10000": 0, "astral seed": 0}
    for r in crosscheck["query"]:
        parsed = parse_query(r["query"])
        mine = {
            "params": {JS[k]: v for k, v in parsed.params.items()},
            "seed": parsed.seed,
            "viaPoints": parsed.via_points,
            "problems": parsed.problems,
            "formatVersion": parsed.format_version,
        }
        theirs = {key: r["parsed"][key] for key in mine}
        assert r["parsed"].get("retime") is None  # no retiming keys in these links
        if _plain(mine) != _plain(theirs):
            parse_failures.append((r["query"], mine, r["parsed"]))
            continue
        result = generate(parsed.params, parsed.seed if parsed.seed is not None else "fallback", parsed.via_points)
        text = to_json(result)
        if digest(text) != r["sha256"]:
            why = first_difference(text, r["json"]) if "json" in r else f"{len(text)} vs {r['bytes']} characters"
            json_failures.append((r["query"], why))
        stats["via"] += parsed.via_points is not None
        stats["problems"] += len(parsed.problems) > 0
        stats["n>=400"] += parsed.params["via_point_count"] >= 400
        stats["T=0.001"] += parsed.params["step_size"] == 0.001
        stats["T=10000"] += parsed.params["step_size"] == 10_000
        stats["astral seed"] += any(ord(c) > 0xFFFF for c in parsed.seed or "")
    assert parse_failures[:3] == []
    assert json_failures[:3] == []
    assert all(count >= 10 for count in stats.values()), stats


def test_trajectory_csv_bytes_match_for_a_subset(crosscheck):
    failures = []
    count = {"time": 0, "length": 0, "duration": 0}
    for r in crosscheck["query"]:
        if "trajectory" not in r:
            continue
        parsed = parse_query(r["query"])
        result = generate(parsed.params, parsed.seed if parsed.seed is not None else "fallback", parsed.via_points)
        o = r["trajectory"]["options"]
        csv = to_trajectory_csv(result.contour, o["count"], o["by"], o.get("duration"))
        if digest(csv) != r["trajectory"]["sha256"]:
            theirs = r["trajectory"].get("csv")
            failures.append((r["query"], o, first_difference(csv, theirs) if theirs else "digest"))
        count[o["by"]] += 1
        count["duration"] += "duration" in o
    assert failures[:3] == []
    assert sum(count[k] for k in ("time", "length")) >= 100
    assert min(count.values()) >= 20, count
