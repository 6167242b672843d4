"""``python -m quintic_loops.bench``: the package's speed (a benchmark, never a test).

1. ``generate`` against the seed's own algorithm (random_curve.py: N·T·100 samples, chord sums, a
   linear walk per random point) for one loop at T = 1000 with 1000 random points;
2. ``point_at_length`` on 10⁶ lengths against the JavaScript core's samplePointsAtFractions
   (npx tsx, same loop, same lengths);
3. building the default loop (``generate({}, seed)``), the best of many runs;
4. ``dataset.write``: loops per second in one process, and on a 2-worker LocalCluster.

--sampling-only runs 2 alone. Options: --quick (skip the seed's algorithm, ~40 s, and use the issue's 35.8 s), --no-node,
--no-dask, --out FILE (the figures as JSON)."""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import generate
from ._arc4 import SeedRandom
from ._quintic import quintic_coefficients

SEED_SECONDS_IN_ISSUE = 35.8


def seed_algorithm(n: int, T: float, r: int, seed: str) -> list[tuple[float, float]]:
    """The seed script's method in plain Python: sample t at 100 points a unit of time, sum chord
    lengths, and walk the chord list for each random point."""
    rng = SeedRandom(seed)
    draw = lambda lo, hi: lo + math.floor(rng() * (hi - lo + 1))  # noqa: E731
    via = [(draw(0, 800), draw(0, 600), draw(-500, 500), draw(-500, 500), draw(-100, 100), draw(-100, 100)) for _ in range(n)]
    coefs = []
    for i in range(n):
        p, q = via[i], via[(i + 1) % n]
        coefs.append((quintic_coefficients(p[0], p[2], p[4], q[0], q[2], q[4], T), quintic_coefficients(p[1], p[3], p[5], q[1], q[3], q[5], T)))
    xs, ys, t_dist = [], [], []
    dist = 0.0
    steps = int(100 * T)
    for i in range(n):
        a, b = coefs[i]
        for k in range(steps):
            u = k / 100
            x = a[0] + a[1] * u + a[2] * u**2 + a[3] * u**3 + a[4] * u**4 + a[5] * u**5
            y = b[0] + b[1] * u + b[2] * u**2 + b[3] * u**3 + b[4] * u**4 + b[5] * u**5
            if xs:
                d = math.sqrt((x - xs[-1]) ** 2 + (y - ys[-1]) ** 2)
                t_dist.append(d)
                dist += d
            xs.append(x)
            ys.append(y)
    points = []
    prng = SeedRandom(seed + "/points")
    for _ in range(r):
        r_dist = dist * prng()
        k = 0
        while r_dist >= 0 and k < len(t_dist):
            r_dist -= t_dist[k]
            k += 1
        points.append((xs[k], ys[k]))
    return points


def best_of(f, runs: int) -> float:  # type: ignore[no-untyped-def]
    return best_of_both(f, runs)[0]


def best_of_both(f, runs: int) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """The best wall time and the best CPU time (this process) of `runs` calls, in seconds."""
    wall, cpu = [], []
    for _ in range(runs):
        c0 = time.process_time()
        t0 = time.perf_counter()
        f()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return min(wall), min(cpu)


NODE_SAMPLER = r"""
import { createHash } from "node:crypto";
import { generate, samplePointsAtFractions } from "./src/core/index.ts";
const [seed, count] = [process.argv[2], Number(process.argv[3])];
const loop = generate({}, seed);
const u = new Float64Array(count);
for (let k = 0; k < count; k++) u[k] = ((k * 0.6180339887498949) % 1);
const out = new Float64Array(2 * count);
samplePointsAtFractions(loop.contour, u, out); // warm
let best = Infinity;
let cpu = Infinity;
for (let r = 0; r < 9; r++) {
  const c0 = process.cpuUsage();
  const t0 = performance.now();
  samplePointsAtFractions(loop.contour, u, out);
  best = Math.min(best, performance.now() - t0);
  const c = process.cpuUsage(c0);
  cpu = Math.min(cpu, (c.user + c.system) / 1000);
}
const sha256 = createHash("sha256").update(new Uint8Array(out.buffer)).digest("hex");
console.log(JSON.stringify({ ms: best, cpuMs: cpu, sha256 }));
"""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m quintic_loops.bench", description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="skip the seed's algorithm (use the issue's 35.8 s)")
    ap.add_argument("--no-node", action="store_true", help="skip the JavaScript comparison")
    ap.add_argument("--no-dask", action="store_true", help="skip the 2-worker LocalCluster")
    ap.add_argument("--loops", type=int, default=400, help="loops for the data set figures (default 400)")
    ap.add_argument("--out", help="write the figures as JSON to this file")
    ap.add_argument("--sampling-only", action="store_true", help="run only the point_at_length comparison")
    args = ap.parse_args(argv)
    figures: dict[str, object] = {"python": sys.version.split()[0], "numpy": np.__version__, "cpus": os.cpu_count()}

    if not args.sampling_only:
        # 1. the seed's job: one loop at T = 1000 with 1000 random points
        job = {"step_size": 1000, "rand_point_count": 1000}
        ours = best_of(lambda: generate(job, "bench-seed"), 5)
        if args.quick:
            seed_s = SEED_SECONDS_IN_ISSUE
            figures["seed_algorithm_source"] = "issue 19 (35.8 s on this machine)"
        else:
            t0 = time.perf_counter()
            seed_algorithm(5, 1000.0, 1000, "bench-seed")
            seed_s = time.perf_counter() - t0
            figures["seed_algorithm_source"] = "measured (bench.seed_algorithm)"
        figures["seed_algorithm_s"] = seed_s
        figures["generate_seed_job_ms"] = ours * 1000
        figures["speedup_vs_seed"] = seed_s / ours
        print(f"seed's job (T = 1000, 1000 random points): seed's algorithm {seed_s:.1f} s, generate {ours * 1000:.2f} ms: {seed_s / ours:,.0f}× faster")

    # 2. point_at_length on 10^6 lengths
    c = generate(None, "bench-sampling").contour
    count = 1_000_000
    u = (np.arange(count, dtype=np.float64) * 0.6180339887498949) % 1
    s = u * c.length
    c.point_at_length(s[:1000])
    py_wall, py_cpu = best_of_both(lambda: c.point_at_length(s), 9)
    py_ms, py_cpu_ms = py_wall * 1000, py_cpu * 1000
    figures["point_at_length_1e6_ms"] = py_ms
    figures["point_at_length_1e6_cpu_ms"] = py_cpu_ms
    figures["load_average"] = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    line = f"point_at_length, 10^6 lengths (best of 9, wall / CPU): Python {py_ms:.0f} / {py_cpu_ms:.0f} ms"
    if not args.no_node and shutil.which("npx"):
        repo = Path(__file__).resolve().parents[3]
        with tempfile.NamedTemporaryFile("w", suffix=".ts", dir=repo, delete=False) as f:
            f.write(NODE_SAMPLER)
            script = f.name
        try:
            done = subprocess.run(["npx", "tsx", script, "bench-sampling", str(count)], cwd=repo, capture_output=True, text=True, timeout=600)
        finally:
            os.unlink(script)
        if done.returncode == 0:
            node = json.loads(done.stdout.strip().splitlines()[-1])
            xy = np.ascontiguousarray(c.point_at_length(s), dtype="<f8")
            figures["js_samplePointsAtFractions_1e6_ms"] = node["ms"]
            figures["js_samplePointsAtFractions_1e6_cpu_ms"] = node["cpuMs"]
            figures["python_over_js"] = py_ms / node["ms"]
            figures["python_over_js_cpu"] = py_cpu_ms / node["cpuMs"]
            figures["same_points"] = node["sha256"] == hashlib.sha256(xy.tobytes()).hexdigest()  # all 2·10⁶ doubles
            line += (
                f", JS core {node['ms']:.0f} / {node['cpuMs']:.0f} ms ({py_ms / node['ms']:.1f}× the JS wall time,"
                f" {py_cpu_ms / node['cpuMs']:.1f}× its CPU time; same points: {figures['same_points']})"
            )
        else:
            line += f" (the JS run failed: {done.stderr.strip()[-200:]})"
    print(line)

    if args.sampling_only:
        if args.out:
            Path(args.out).write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
        return 0

    # 3. the default loop
    build = best_of(lambda: generate(None, "misty-heron-42"), 50) * 1000
    figures["build_default_loop_ms"] = build
    print(f"building the default loop: {build:.2f} ms (best of 50)")

    # 4. data sets
    from . import dataset

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        dataset.write(Path(tmp) / "one", args.loops, "bench", shard_size=50)
        single = args.loops / (time.perf_counter() - t0)
        figures["dataset_loops_per_s_one_core"] = single
        line = f"dataset.write: {single:.0f} loops/s in one process"
        if not args.no_dask:
            import distributed

            with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
                with distributed.Client(cluster) as client:
                    dataset.write(Path(tmp) / "warm", 4, "warm", shard_size=2, client=client)
                    t0 = time.perf_counter()
                    dataset.write(Path(tmp) / "two", args.loops, "bench", shard_size=50, client=client)
                    two = args.loops / (time.perf_counter() - t0)
            figures["dataset_loops_per_s_two_workers"] = two
            figures["dataset_scaling_two_workers"] = two / single
            line += f", {two:.0f} loops/s on 2 workers ({two / single:.2f}×)"
        print(line)
    if args.out:
        Path(args.out).write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
