"""tests/golden/v1.json: every frozen case gives the same to_json bytes in Python."""

from __future__ import annotations

import pytest

from conftest import iter_golden
from quintic_loops import from_json, generate, to_json
from quintic_loops._jsnum import js_stringify
from quintic_loops.params import PARAM_SPECS

SNAKE = {s.js_name: s.name for s in PARAM_SPECS}
CASES = list(iter_golden())


def test_the_golden_file_holds_every_case(golden):
    assert golden["formatVersion"] == 1
    assert len(CASES) == 32
    assert len({(c["seed"], tuple(sorted(c["params"].items()))) for c in CASES}) == 32


@pytest.mark.parametrize("case", CASES, ids=[f"{k}-{c['seed'][:20]}" for k, c in enumerate(CASES)])
def test_case_reproduces_its_json_export_to_the_byte(case):
    want = js_stringify(case["json"], 2) + "\n"  # JSON.stringify(json, null, 2) + "\n", as golden.test.ts
    params = {SNAKE[k]: v for k, v in case["params"].items()}
    assert to_json(generate(params, case["seed"])) == want


@pytest.mark.parametrize("case", CASES[:8], ids=[c["seed"] for c in CASES[:8]])
def test_the_export_reads_back_into_the_same_loop(case):
    text = js_stringify(case["json"], 2) + "\n"
    parsed = from_json(text)
    assert parsed.problems == []
    assert to_json(generate(parsed.params, parsed.seed, parsed.via_points)) == text
