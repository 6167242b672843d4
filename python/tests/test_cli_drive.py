"""python -m quintic_loops generate's retiming, robot-format and track flags against the JavaScript
command (src/cli: drive.ts, trackFormats.ts): for each argument list, the same stdout bytes, the
same stderr sentence and the same exit status. The JavaScript side runs every case in one Node
process (tests/node/cliDrive.ts calls runGenerate as main.ts does); a few cases also go through
both real commands (src/cli/main.ts and python -m quintic_loops) as subprocesses."""

from __future__ import annotations

import base64
import io
import json
import subprocess
import sys
from typing import Any

import pytest

from conftest import PYTHON_DIR, REPO, npx, run_node
from quintic_loops import cli, generate, to_json
from quintic_loops.track_files import hand_track

VIA = "0,0,100,0,0,20;300,200,-50,80,0,0;100,300,0,-40,0,0"
LIMITS = ["--vmax", "30", "--alat", "9.81"]

GOOD = [
    ["--seed", "misty-heron-42", *LIMITS],
    ["--seed", "misty-heron-42", *LIMITS, "--along", "3", "--adec", "5", "-f", "query"],
    ["--seed", "s", "--vmax", "50", "--alat", "9", "--along", "4", "--grip", "ellipse", "-f", "svg"],
    ["--seed", "s", "--vmax", "20", "-f", "csv", "--comment"],
    ["--seed", "s", "--vmax", "20", "--alat", "3", "-f", "svg", "--plain", "--via", VIA],
    ["--seed", "a", "-f", "retimed-csv", *LIMITS, "--rows", "50"],
    ["--seed", "a", "-f", "retimed-csv", "--vmax", "1e9", "--rows", "7", "--by", "length"],
    ["--seed", "a", "-f", "retimed-json", *LIMITS, "--rows", "20", "--by", "length"],
    ["--seed", "Grüße 😀", "-f", "retimed-json", "--vmax", "12", "--along", "2", "--rows", "9"],
    ["--seed", "a", "-f", "tum-raceline", *LIMITS, "--rows", "40", "--scale", "0.1"],
    ["--seed", "b", "--n", "9", "-f", "tum-raceline", "--vmax", "80", "--alat", "12", "--along", "6", "--grip", "ellipse"],
    ["--seed", "a", "-f", "crazyflie-csv"],
    ["--seed", "a", "-f", "crazyflie-csv", "--yaw", "tangent", "--height", "0.5", "--duration", "20", "--scale", "0.002"],
    ["--seed", "c", "--n", "40", "-f", "crazyflie-csv", "--yaw", "tangent"],
    ["--seed", "a", "-f", "ros-path-yaml", "--rows", "30"],
    ["--seed", "a", "-f", "ros-path-yaml", "--rows", "30", *LIMITS, "--by", "length"],
    ["--seed", "a", "-f", "ros-multidof-yaml", "--rows", "25", "--duration", "12"],
    ["--seed", "a", "-f", "ros-multidof-yaml", "--rows", "25", *LIMITS, "--along", "2", "--grip", "ellipse"],
    ["--query", "seed=q&n=6&vmax=25&alat=8", "-f", "retimed-csv", "--rows", "10"],
    ["--query", "seed=q&vmax=25&grip=ellipse&alat=3&along=2", "--vmax", "40", "-f", "query"],
    ["--seed", "misty-heron-42", "--track", "20", "--gap", "10"],
    ["--seed", "misty-heron-42", "--track", "20", "--gap", "10", "--kmax", "0.05", "-f", "query"],
    ["--seed", "t", "--track", "30", "-f", "svg"],
    ["--seed", "t", "--track", "30", *LIMITS, "-f", "json"],
    ["--seed", "t", "--track", "30", "--kmax", "0.1", "--vmax", "30", "-f", "retimed-csv", "--rows", "10"],
    ["--seed", "t", "--track", "30", "--vmax", "30", "-f", "ros-path-yaml", "--rows", "5"],
    ["--query", "?seed=t&track=25&gap=5", "-f", "query"],
    ["--query", "seed=t&track=25&gap=5", "--gap", "0", "-f", "csv", "--comment", "--vmax", "9"],
    ["--seed", "t", "--track", "30", "--vmax", "30", "-f", "query"],
    ["--seed", "a", "--rows", "5", "--yaw", "tangent", "-f", "json"],
    ["--seed", "a", "-f", "crazyflie-csv", "--duration", " 5 ", "--scale", "+2", "--height", "0x10"],
    ["--seed", "misty-heron-42", "--track", "20", "--gap", "10", "-f", "tum-csv", "--scale", "0.1"],
    ["--seed", "misty-heron-42", "--track", "20", "--gap", "10", "-f", "tum-csv", "--ds", "5"],
    ["--seed", "t", "--track", "30", "--kmax", "0.1", "-f", "track-svg"],
    ["--seed", "t", "--track", "30", "-f", "track-svg", "--size", "A4", "--landscape", "--fit"],
    ["--seed", "t", "--track", "30", "-f", "track-svg", "--units-per-mm", "5", "--size", "Letter"],
]

FILES = str(PYTHON_DIR / "tests" / "data" / "files")
#: Placeholder for an edited track's JSON (hand-set via points with the track keys), written by the fixture.
EDITED_TRACK = "{edited-track}"
FROM = [
    ["--from", f"{FILES}/plain.json"],
    ["--from", f"{FILES}/plain.svg", "-f", "svg"],
    ["--from", f"{FILES}/plain.png", "-f", "csv", "--comment"],
    ["--from", f"{FILES}/plain.csv", "-f", "query"],
    ["--from", f"{FILES}/retimed.json", "-f", "query"],
    ["--from", f"{FILES}/retimed.json", "--vmax", "40", "--grip", "ellipse", "--along", "2"],
    ["--from", f"{FILES}/retimed.json", "-f", "retimed-csv", "--rows", "10"],
    ["--from", f"{FILES}/track.json"],
    ["--from", f"{FILES}/track.json", "-f", "tum-csv", "--ds", "3"],
    ["--from", f"{FILES}/track-link.webm", "-f", "query"],
    ["--from", f"{FILES}/track-link.webm", "-f", "tum-raceline", "--rows", "30"],
    ["--from", f"{FILES}/edited.json", "-f", "query"],
    ["--from", EDITED_TRACK],
    ["--from", EDITED_TRACK, "-f", "query", "--vmax", "7"],
    ["--from", EDITED_TRACK, "-f", "track-svg"],
]
GOOD += FROM

BAD = [
    ["--from", f"{FILES}/plain.json", "--seed", "x"],
    ["--from", f"{FILES}/plain.json", "--n", "5"],
    ["--from", f"{FILES}/plain.json", "--query", "seed=a"],
    ["--from", f"{FILES}/no-such-file.json"],
    ["--from", FILES],
    ["--from", f"{FILES}/notes.txt"],
    ["--from", f"{FILES}/bad-retime.json"],
    ["--from", f"{FILES}/no-seed.csv"],
    ["--from", f"{FILES}/track.json", "--track", "10"],
    ["--from", f"{FILES}/plain.json", "--track", "10"],
    ["--from", f"{FILES}/plain.json", "-f", "tum-csv"],
    ["--from", f"{FILES}/plain.json", "-f", "retimed-csv"],
    ["--seed", "a", "--vmax", "0"],
    ["--seed", "a", "--vmax", "abc", "-f", "query"],
    ["--seed", "a", "--vmax", "1e10", "-f", "retimed-csv"],
    ["--seed", "a", "--alat", "9"],
    ["--seed", "a", "--alat", "9", "--grip", "ellipse", "-f", "svg"],
    ["--seed", "a", "--vmax", "30", "--grip", "ellipse"],
    ["--seed", "a", "--vmax", "30", "--alat", "3", "--grip", "ellipse", "-f", "retimed-csv"],
    ["--seed", "a", "--vmax", "30", "--grip", "round"],
    ["--seed", "a", "--vmax", "30", "--along", "0", "-f", "tum-raceline"],
    ["--seed", "a", "-f", "retimed-csv"],
    ["--seed", "a", "-f", "retimed-json", "--rows", "5"],
    ["--seed", "a", "-f", "tum-raceline"],
    ["--seed", "a", "-f", "retimed-csv", "--vmax", "30", "--rows", "0"],
    ["--seed", "a", "-f", "ros-path-yaml", "--rows", "1.5"],
    ["--seed", "a", "-f", "ros-path-yaml", "--rows", " 5"],
    ["--seed", "a", "-f", "ros-path-yaml", "--rows", "10000001"],
    ["--seed", "a", "-f", "crazyflie-csv", "--yaw", "sideways"],
    ["--seed", "a", "-f", "ros-path-yaml", "--by", "distance"],
    ["--seed", "a", "-f", "crazyflie-csv", "--duration=-1"],
    ["--seed", "a", "-f", "crazyflie-csv", "--scale", "0"],
    ["--seed", "a", "-f", "crazyflie-csv", "--scale", "inf"],
    ["--seed", "a", "-f", "crazyflie-csv", "--height", "abc"],
    ["--seed", "a", "-f", "ros-path-yaml", "--vmax", "30", "--duration", "10"],
    ["--seed", "a", "--track", "20", "--via", VIA],
    ["--seed", "a", "--track", "20", "--vmax", "0", "-f", "query"],
    ["--seed", "a", "--track", "20", "--alat", "2", "-f", "query"],
    ["--seed", "a", "--track", "0"],
    ["--seed", "a", "--track", "abc", "-f", "query"],
    ["--seed", "a", "--track", "1e999"],
    ["--seed", "a", "--gap", "5"],
    ["--seed", "a", "--kmax", "5", "-f", "query"],
    ["--seed", "a", "--track", "20", "--gap=-1"],
    ["--seed", "a", "--track", "20", "--kmax", "2000000"],
    ["--seed", "a", "--track", "20", "--n", "2"],
    ["--seed", "a", "--track", "900", "--gap", "200"],
    ["--seed", "a", "--track", "400", "--x1", "300"],
    ["--seed", "a", "-f", "json", "--ds", "1"],
    ["--seed", "a", "-f", "svg", "--fit"],
    ["--seed", "a", "-f", "tum-csv"],
    ["--seed", "a", "-f", "track-svg", "--scale", "1"],
    ["--seed", "a", "--track", "20", "-f", "track-svg", "--scale", "1"],
    ["--seed", "a", "--track", "20", "-f", "track-svg", "--landscape"],
    ["--seed", "a", "--track", "20", "-f", "track-svg", "--fit", "--units-per-mm", "2"],
    ["--seed", "a", "--track", "20", "-f", "track-svg", "--size", "B5"],
    ["--seed", "a", "--track", "20", "-f", "track-svg", "--units-per-mm", "0"],
    ["--seed", "a", "--track", "20", "-f", "tum-csv", "--ds", "0"],
    ["--seed", "a", "--track", "20", "-f", "tum-csv", "--scale=-2"],
    ["--seed", "a", "--track", "20", "-f", "ros-map"],
    ["--seed", "a", "--track", "20", "-f", "ros-map", "-o", "-"],
    ["--seed", "a", "--track", "20", "-f", "json", "--border", "1"],
    ["--seed", "a", "--track", "400", "-f", "query"],
    ["--query", "seed=a&vmax=30&alat=bad"],
    ["--seed", "a", "--via", "0,0,0,0,0,0;0,0,0,0,0,0;0,0,0,0,0,0", "--vmax", "30", "-f", "query"],
    ["--seed", "a", "--via", "0,0,0,0,0,0;0,0,0,0,0,0;0,0,0,0,0,0", "--vmax", "30", "-f", "retimed-csv"],
    ["--seed", "a", "-f", "crazyflie-csv", "--height", "1e999"],
    ["--seed", "a", "-f", "ros-multidof-yaml", "--rows", "+5"],
    ["--seed", "a", "-f", "bogus"],
    ["--query", "seed=a&bogus=1"],
    ["--query", "seed=a&vmax=1&vmax=2"],
    ["--query", "seed=a&track=0"],
    ["--seed", "a", "--vmax"],
    ["--seed", "a", "--vmx", "3"],
    ["--seed", "a", "--heigth", "1"],
    ["--seed", "a", "--fro", "x"],
    ["--seed", "a", "--landscap"],
    ["--seed", "a", "--gp", "1"],
    ["--seed", "a", "--fit=yes"],
]


@pytest.fixture(scope="module")
def javascript(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    """The JavaScript command's answer to every case, GOOD then BAD, from one Node process."""
    folder = tmp_path_factory.mktemp("cli-drive")
    loop = generate(None, "hand", [dict(zip(("x", "y", "vx", "vy", "ax", "ay"), map(float, t.split(",")))) for t in VIA.split(";")])
    (folder / "edited-track.json").write_text(to_json(hand_track(loop, 20, 5)), encoding="utf-8")
    for args in GOOD + BAD:
        args[:] = [str(folder / "edited-track.json") if a == EDITED_TRACK else a for a in args]
    (folder / "cases.json").write_text(json.dumps(GOOD + BAD), encoding="utf-8")
    done = run_node("python/tests/node/cliDrive.ts", str(folder / "cases.json"), str(folder / "out.jsonl"))
    assert done.returncode == 0, done.stderr[-4000:]
    records = [json.loads(line) for line in (folder / "out.jsonl").read_text(encoding="utf-8").splitlines()]
    assert len(records) == len(GOOD) + len(BAD)
    return records


class _Out:
    def __init__(self) -> None:
        self.buffer = io.BytesIO()

    def write(self, text: str) -> None:  # pragma: no cover - main writes to .buffer
        self.buffer.write(text.encode("utf-8"))

    def flush(self) -> None:
        pass


def python_generate(args: list[str], monkeypatch: pytest.MonkeyPatch) -> tuple[bytes, str, int]:
    """cli.main(["generate", …]) in this process: stdout's bytes, stderr's text, the status."""
    out, err = _Out(), io.StringIO()
    with monkeypatch.context() as m:
        m.setattr(sys, "stdout", out)
        m.setattr(sys, "stderr", err)
        status = cli.main(["generate", *args])
    return out.buffer.getvalue(), err.getvalue(), status


def _js(record: dict[str, Any]) -> tuple[bytes, str, int]:
    return base64.b64decode(record["stdout"]), record["stderr"], record["status"]


@pytest.mark.parametrize("k", range(len(GOOD)), ids=[" ".join(a)[:60] for a in GOOD])
def test_the_same_bytes_as_the_javascript_command(k, javascript, monkeypatch):
    theirs = _js(javascript[k])
    assert theirs[2] == 0, theirs[1]
    mine = python_generate(GOOD[k], monkeypatch)
    assert mine[1] == "" and mine[2] == 0
    assert mine[0] == theirs[0]


@pytest.mark.parametrize("k", range(len(BAD)), ids=[" ".join(a)[:60] for a in BAD])
def test_bad_flags_exit_2_with_the_javascript_sentence(k, javascript, monkeypatch):
    theirs = _js(javascript[len(GOOD) + k])
    mine = python_generate(BAD[k], monkeypatch)
    assert theirs[2] == 2 and theirs[0] == b""
    assert mine == theirs


def test_a_bad_case_writes_no_file(tmp_path, monkeypatch):
    target = tmp_path / "lap.csv"
    out, err, status = python_generate(["--seed", "a", "-f", "retimed-csv", "--rows", "0", "--vmax", "3", "-o", str(target)], monkeypatch)
    assert status == 2 and out == b"" and "--rows 0 is not allowed" in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "args",
    [
        ["--seed", "a", "-f", "tum-raceline", *LIMITS, "--rows", "12"],
        ["--seed", "a", "-f", "crazyflie-csv", "--yaw", "sideways"],
    ],
)
def test_the_real_commands_agree(args):
    """Both programs as a user runs them: their process wrappers (stdout, stderr, status) too."""
    mine = subprocess.run([sys.executable, "-m", "quintic_loops", "generate", *args], capture_output=True, cwd=PYTHON_DIR, timeout=120)
    theirs = subprocess.run([npx(), "tsx", "src/cli/main.ts", "generate", *args], capture_output=True, cwd=REPO, timeout=300)
    assert (mine.returncode, mine.stdout, mine.stderr) == (theirs.returncode, theirs.stdout, theirs.stderr)


def test_help_lists_the_new_flags(monkeypatch):
    out, _, status = python_generate(["--help"], monkeypatch)
    text = out.decode()
    assert status == 0
    for flag in ("--vmax V", "--grip box|ellipse", "--rows N", "--yaw zero|tangent", "--track W", "--gap G", "--kmax K"):
        assert flag in text


def test_ros_map_writes_the_javascript_commands_two_files(tmp_path, monkeypatch):
    """--format ros-map -o NAME: NAME.png and NAME.yaml (naming NAME.png), the same bytes."""
    args = ["--seed", "misty-heron-42", "--track", "20", "--gap", "10", "-f", "ros-map", "--scale", "0.1", "--resolution", "0.2"]
    (tmp_path / "js").mkdir()
    (tmp_path / "py").mkdir()
    theirs = subprocess.run(
        [npx(), "tsx", "src/cli/main.ts", "generate", *args, "-o", str(tmp_path / "js" / "map.yaml")],
        capture_output=True, cwd=REPO, timeout=300,
    )
    assert theirs.returncode == 0, theirs.stderr.decode()
    assert python_generate([*args, "-o", str(tmp_path / "py" / "map")], monkeypatch) == (b"", "", 0)
    names = sorted(p.name for p in (tmp_path / "js").iterdir())
    assert names == ["map.png", "map.yaml"] == sorted(p.name for p in (tmp_path / "py").iterdir())
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "js" / name).read_bytes()
    assert b'image: "map.png"' in (tmp_path / "py" / "map.yaml").read_bytes()


def test_out_holds_what_stdout_shows(tmp_path, monkeypatch):
    args = ["--seed", "a", "-f", "ros-multidof-yaml", "--rows", "7", *LIMITS]
    shown, _, _ = python_generate(args, monkeypatch)
    assert python_generate([*args, "-o", str(tmp_path / "lap.yaml")], monkeypatch) == (b"", "", 0)
    assert (tmp_path / "lap.yaml").read_bytes() == shown
