"""Shared fixtures: the repository's paths and what the JavaScript core gives (run with Node)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any, Iterator

import pytest

PYTHON_DIR = Path(__file__).resolve().parents[1]
REPO = PYTHON_DIR.parent
GOLDEN = REPO / "tests" / "golden" / "v1.json"

#: How many random share queries and ARC4 seeds the cross-language test compares (issue 19).
CROSS_QUERIES = int(os.environ.get("QL_CROSS_QUERIES", "2000"))
CROSS_SEEDS = int(os.environ.get("QL_CROSS_SEEDS", "10000"))


def npx() -> str:
    found = shutil.which("npx")
    if found is None:
        raise RuntimeError("the cross-language tests need Node's npx on PATH (the repository's npm ci installs tsx)")
    return found


def run_node(script: str, *args: str, timeout: float = 900) -> subprocess.CompletedProcess[str]:
    """Runs a TypeScript file of the repository with tsx, from the repository's root."""
    return subprocess.run(
        [npx(), "tsx", script, *args], cwd=REPO, capture_output=True, text=True, timeout=timeout, check=False
    )


@pytest.fixture(scope="session")
def crosscheck(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """The JavaScript core's answers (python/tests/node/crosscheck.ts), grouped by kind."""
    out = tmp_path_factory.mktemp("node") / "crosscheck.jsonl"
    done = run_node("python/tests/node/crosscheck.ts", str(out), str(CROSS_QUERIES), str(CROSS_SEEDS))
    assert done.returncode == 0, done.stderr[-4000:]
    records: dict[str, Any] = {"arc4": [], "numbers": [], "query": [], "end": None}
    with out.open(encoding="utf-8") as lines:
        for line in lines:
            r = json.loads(line)
            if r["kind"] == "end":
                records["end"] = r
            elif r["kind"] == "numbers":
                records["numbers"].extend(r["numbers"])
            else:
                records[r["kind"]].append(r)
    return records


@pytest.fixture(scope="session")
def golden() -> dict[str, Any]:
    with GOLDEN.open(encoding="utf-8") as f:
        return json.load(f)


def iter_golden() -> Iterator[dict[str, Any]]:
    with GOLDEN.open(encoding="utf-8") as f:
        yield from json.load(f)["cases"]
