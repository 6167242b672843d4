"""dataset.write: Parquet shards, the same bytes in one process and on a 2-worker LocalCluster."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from quintic_loops import dataset, generate


def digests(folder: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.glob("*.parquet"))}


def test_shards_hold_the_seeds_in_order_with_the_loops_figures(tmp_path):
    summary = dataset.write(tmp_path / "a", 25, "train", {"via_point_count": 4}, shard_size=10, points="random")
    assert summary.shards == 3
    assert sorted(Path(f).name for f in summary.files) == [
        "loops-00000.parquet", "loops-00001.parquet", "loops-00002.parquet",
        "points-00000.parquet", "points-00001.parquet", "points-00002.parquet",
    ]
    table = pq.read_table(tmp_path / "a" / "loops-00001.parquet").to_pydict()
    assert table["seed"] == [f"train-{i}" for i in range(10, 20)]
    g = generate({"via_point_count": 4}, "train-13")
    row = table["seed"].index("train-13")
    assert table["length"][row] == g.contour.length
    assert table["via_x"][row] == g.contour.via_array[:, 0].tolist()
    assert table["via_point_count"][row] == 4
    pts = pq.read_table(tmp_path / "a" / "points-00001.parquet").to_pydict()
    mine = [i for i, s in enumerate(pts["seed"]) if s == "train-13"]
    assert [pts["x"][i] for i in mine] == g.random_points[:, 0].tolist()
    last = pq.read_table(tmp_path / "a" / "loops-00002.parquet")
    assert last.num_rows == 5


def test_the_same_shards_have_the_same_bytes_and_a_later_start_continues_them(tmp_path):
    dataset.write(tmp_path / "a", 12, "s", shard_size=4)
    dataset.write(tmp_path / "b", 12, "s", shard_size=4)
    assert digests(tmp_path / "a") == digests(tmp_path / "b")
    # loops 4 … 11 written from index 4 on: the shards hold the same loops
    dataset.write(tmp_path / "c", 8, "s", shard_size=4, start=4)
    a = pq.read_table(tmp_path / "a" / "loops-00001.parquet").to_pydict()
    c = pq.read_table(tmp_path / "c" / "loops-00000.parquet").to_pydict()
    assert a == c


def test_bad_arguments_are_refused(tmp_path):
    with pytest.raises(ValueError, match="count must be"):
        dataset.write(tmp_path, 0)
    with pytest.raises(ValueError, match="too long|characters long"):
        dataset.write(tmp_path, 10, "x" * 63)
    with pytest.raises(TypeError, match="unknown parameter"):
        dataset.write(tmp_path, 1, "s", {"n": 3})
    with pytest.raises(ValueError, match="points must be"):
        dataset.write(tmp_path, 1, "s", points="all")


def test_a_local_cluster_of_two_workers_writes_the_same_bytes(tmp_path):
    import distributed
    dataset.write(tmp_path / "single", 30, "dask", {"via_point_count": 6}, shard_size=5, points=("trajectory", 50, "time"))
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            summary = dataset.write(
                tmp_path / "cluster", 30, "dask", {"via_point_count": 6}, shard_size=5,
                points=("trajectory", 50, "time"), client=client,
            )
            workers = len(client.scheduler_info()["workers"])
    assert workers == 2
    assert summary.shards == 6
    single = digests(tmp_path / "single")
    assert len(single) == 12
    assert digests(tmp_path / "cluster") == single
