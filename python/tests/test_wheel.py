"""Issue 19's stranger: a wheel built from this tree (python -m build), installed on its own (not
the editable source), generates the loop of a share link with the app's bytes, samples it into
numpy and writes a Parquet data set on a 2-worker LocalCluster, from a folder outside the repo."""

from __future__ import annotations

import json
import subprocess
import sys
import zipfile
from pathlib import Path

from conftest import PYTHON_DIR
from quintic_loops import generate, parse_query, to_json

SCRIPT = r'''
import json, sys
import numpy as np
import quintic_loops as ql
from quintic_loops import dataset, generate, parse_query, to_json
import distributed

q = parse_query("https://example.org/loops/?seed=misty-heron-42&n=7&T=12.5")
loop = generate(q.params, q.seed)
xy = loop.contour.point_at_length(np.linspace(0, loop.contour.length, 1000, endpoint=False))
with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
    with distributed.Client(cluster) as client:
        summary = dataset.write(sys.argv[1], 40, "loop", {"via_point_count": 5}, shard_size=10, client=client)
print(json.dumps({"file": ql.__file__, "json": to_json(loop), "shape": list(xy.shape), "shards": summary.shards}))
'''


def test_a_wheel_installed_alone_does_what_the_readme_says(tmp_path):
    built = subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir", str(tmp_path / "dist"), str(PYTHON_DIR)],
        capture_output=True, text=True, check=False,
    )
    assert built.returncode == 0, built.stderr[-3000:]
    (wheel,) = (tmp_path / "dist").glob("quintic_loops-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "quintic_loops/py.typed" in names and not any(n.startswith("tests/") for n in names)
    site = tmp_path / "site"
    installed = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(site), str(wheel)],
        capture_output=True, text=True, check=False,
    )
    assert installed.returncode == 0, installed.stderr[-3000:]
    away = tmp_path / "elsewhere"
    away.mkdir()
    ran = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(away / "set")],
        cwd=away, env={"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin"}, capture_output=True, text=True, check=False,
    )
    assert ran.returncode == 0, ran.stderr[-3000:]
    out = json.loads(ran.stdout.strip().splitlines()[-1])
    assert Path(out["file"]).resolve().is_relative_to(site.resolve())  # the wheel's copy, not src/
    assert out["shape"] == [1000, 2]
    assert out["shards"] == 4
    assert sorted(p.name for p in (away / "set").glob("loops-*.parquet")) == [f"loops-0000{i}.parquet" for i in range(4)]
    # The source's bytes (test_golden.py and test_cross_language.py hold those to the app's).
    q = parse_query("?seed=misty-heron-42&n=7&T=12.5")
    assert out["json"] == to_json(generate(q.params, q.seed))
    assert json.loads(out["json"])["query"] == "seed=misty-heron-42&n=7&T=12.5"
