"""python -m quintic_loops generate against the JavaScript command (src/cli): the same bytes on
stdout for the same flags, the same exit statuses; and the JS batch's --start."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import PYTHON_DIR, REPO, npx
from quintic_loops import generate, to_json

CASES = [
    ["--seed", "misty-heron-42", "--n", "7", "--T", "12.5"],
    ["--query", "https://example.org/loops/?seed=misty-heron-42&n=7", "-f", "svg"],
    ["--seed", "track", "--x0=-500", "--x1", "500", "--format", "csv", "--even", "100"],
    ["--seed", "s", "--via", "0,0,100,0,0,20;300,200,-50,80,0,0", "--format", "query"],
    ["--seed", "Grüße 😀", "--r", "5", "-f", "csv", "--comment"],
    ["--seed", "plain", "-f", "svg", "--plain", "--T", "0.001"],
]
BAD = [
    ["--seed", "s", "--n", "0"],
    ["--seed", "s", "--x0", "-100"],
    ["--n", "5"],
    ["--seed", "s", "--frmat", "json"],
    ["--seed", "s", "--seed", "t"],
    ["--seed", "s", "--x0", "900"],
    ["--seed", "s", "--via", "1,2,3"],
]


def python_cli(*args: str) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run([sys.executable, "-m", "quintic_loops", *args], capture_output=True, cwd=PYTHON_DIR, timeout=120)


def node_cli(*args: str) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run([npx(), "tsx", "src/cli/main.ts", *args], capture_output=True, cwd=REPO, timeout=300)


@pytest.mark.parametrize("args", CASES, ids=[" ".join(a)[:40] for a in CASES])
def test_generate_writes_the_javascript_commands_bytes(args):
    mine = python_cli("generate", *args)
    theirs = node_cli("generate", *args)
    assert theirs.returncode == 0, theirs.stderr.decode()
    assert mine.returncode == 0, mine.stderr.decode()
    assert mine.stdout == theirs.stdout


@pytest.mark.parametrize("args", BAD, ids=[" ".join(a)[:40] for a in BAD])
def test_bad_flags_exit_2_with_the_same_sentence(args):
    mine = python_cli("generate", *args)
    theirs = node_cli("generate", *args)
    assert (mine.returncode, theirs.returncode) == (2, 2)
    assert mine.stdout == b""
    assert mine.stderr.decode() == theirs.stderr.decode()


def test_out_is_written_whole(tmp_path):
    target = tmp_path / "loop.json"
    done = python_cli("generate", "--seed", "a", "--out", str(target))
    assert done.returncode == 0 and done.stdout == b""
    assert target.read_text(encoding="utf-8") == to_json(generate(None, "a"))
    missing = python_cli("generate", "--seed", "a", "--out", str(tmp_path / "no" / "x.json"))
    assert missing.returncode == 2
    assert b"cannot be written (its folder does not exist)" in missing.stderr


def test_help_and_version():
    assert python_cli("--version").stdout.decode().strip() == "0.3.0"
    assert python_cli("generate", "--help").returncode == 0
    assert python_cli().returncode == 2


def test_javascript_batch_start_k_gives_the_seeds_from_k_on():
    done = node_cli("batch", "--count", "3", "--start", "5", "-p", "job", "--out", "-", "--jobs", "1", "-q", "--n", "4")
    assert done.returncode == 0, done.stderr.decode()
    lines = done.stdout.decode().splitlines()
    assert [json.loads(line)["seed"] for line in lines] == ["job-5", "job-6", "job-7"]
    for k, line in enumerate(lines):
        mine = json.dumps(json.loads(to_json(generate({"via_point_count": 4}, f"job-{5 + k}"))))
        assert json.loads(line) == json.loads(mine)
