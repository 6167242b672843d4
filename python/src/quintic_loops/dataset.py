"""Data sets at scale: ``write`` puts N loops into Parquet shards, in one process or mapped over
a Dask cluster (``client=distributed.Client(...)``). Shard i holds the seeds
``prefix-(i·k)`` … ``prefix-(i·k + k − 1)``, so every shard is the same table whichever machine or
worker writes it, and the same bytes for the same pyarrow version (the writer's options are
pinned: zstd level 3, one row group a shard, no dictionary, format 2.6, statistics on)."""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from .generate import FORMAT_VERSION, evenly_spaced_points, generate
from .params import LIMITS, PARAM_SPECS, resolve_params, seed_problem
from .sampling import TRAJECTORY_COLUMNS, sample_trajectory
from .stats import _as_row, contour_stats

__all__ = ["write", "write_shard", "shard_name", "LOOP_COLUMNS", "WRITER_OPTIONS", "DatasetSummary"]

#: The loop table's columns, in order.
LOOP_COLUMNS = (
    "seed", "index",
    *(s.name for s in PARAM_SPECS),
    "via_x", "via_y", "via_vx", "via_vy", "via_ax", "via_ay",
    "length", "period", "min_x_bound", "min_y_bound", "max_x_bound", "max_y_bound",
    "max_speed", "min_speed", "max_acceleration", "max_jerk", "max_curvature", "min_radius",
)
_VIA_COLUMNS = ("via_x", "via_y", "via_vx", "via_vy", "via_ax", "via_ay")
#: pyarrow.parquet.write_table's options, pinned so that a shard's bytes do not depend on the writer.
WRITER_OPTIONS: dict[str, Any] = {
    "compression": "zstd",
    "compression_level": 3,
    "use_dictionary": False,
    "write_statistics": True,
    "version": "2.6",
    "data_page_version": "1.0",
    "data_page_size": 1 << 20,
    "use_compliant_nested_type": True,
}


@dataclass(frozen=True)
class DatasetSummary:
    path: str
    count: int
    shards: int
    files: list[str]


def shard_name(i: int, table: str = "loops") -> str:
    return f"{table}-{i:05d}.parquet"


def _pyarrow() -> Any:
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError as error:  # pragma: no cover - depends on the environment
        raise ImportError("dataset.write needs pyarrow: pip install 'quintic-loops[parquet]'") from error
    return pa, pq


def _check_table(points: Any) -> Optional[tuple]:
    """points: None, "random", ("even", m) or ("trajectory", m, "time" | "length")."""
    if points is None:
        return None
    if points == "random":
        return ("random",)
    if isinstance(points, (tuple, list)) and points and points[0] == "even" and len(points) == 2:
        return ("even", int(points[1]))
    if isinstance(points, (tuple, list)) and points and points[0] == "trajectory" and len(points) == 3:
        if points[2] not in ("time", "length"):
            raise ValueError(f'points ("trajectory", m, by): by must be "time" or "length", got {points[2]!r}')
        return ("trajectory", int(points[1]), points[2])
    raise ValueError(f'points must be None, "random", ("even", m) or ("trajectory", m, by), got {points!r}')


def write_shard(
    path: Union[str, os.PathLike], shard: int, count: int, seed_prefix: str, params: Optional[Mapping[str, Any]],
    shard_size: int, columns: Optional[Sequence[str]] = None, points: Any = None, start: int = 0,
) -> list[str]:
    """Writes shard ``shard`` (loops start + shard·k … of the data set) and returns its files."""
    pa, pq = _pyarrow()
    p = resolve_params(params)
    first = start + shard * shard_size
    last = min(start + count, first + shard_size)
    loops: dict[str, list] = {c: [] for c in LOOP_COLUMNS}
    table_rows: dict[str, list] = {}
    spec = _check_table(points)
    for index in range(first, last):
        seed = f"{seed_prefix}-{index}"
        g = generate(p, seed)
        c = g.contour
        via = c.via_array
        loops["seed"].append(seed)
        loops["index"].append(index)
        for s in PARAM_SPECS:
            loops[s.name].append(g.params[s.name])
        for k, name in enumerate(("via_x", "via_y", "via_vx", "via_vy", "via_ax", "via_ay")):
            loops[name].append(via[:, k])
        b = c.bounds
        loops["length"].append(c.length)
        loops["period"].append(c.period)
        loops["min_x_bound"].append(b["min_x"])
        loops["min_y_bound"].append(b["min_y"])
        loops["max_x_bound"].append(b["max_x"])
        loops["max_y_bound"].append(b["max_y"])
        for name, value in _as_row(contour_stats(c, count_crossings=False)).items():
            loops[name].append(value)
        if spec is not None:
            if spec[0] in ("random", "even"):
                pts = g.random_points if spec[0] == "random" else evenly_spaced_points(c, spec[1])
                block = {"x": pts[:, 0], "y": pts[:, 1], "t": pts[:, 2], "s": pts[:, 3]}
            else:
                tr = sample_trajectory(c, spec[1], spec[2])
                block = {name: tr[name] for name in TRAJECTORY_COLUMNS}
            rows = next(iter(block.values())).shape[0]
            table_rows.setdefault("seed", []).append(np.full(rows, seed, dtype=object))
            table_rows.setdefault("k", []).append(np.arange(rows, dtype=np.int64))
            for name, values in block.items():
                table_rows.setdefault(name, []).append(values)
    keep = list(LOOP_COLUMNS if columns is None else columns)
    unknown = [c for c in keep if c not in LOOP_COLUMNS]
    if unknown:
        raise ValueError(f"columns: unknown column {unknown[0]!r} (columns: {', '.join(LOOP_COLUMNS)})")
    arrays = {}
    for name in keep:
        values = loops[name]
        if name == "seed":
            arrays[name] = pa.array(values, type=pa.string())
        elif name in _VIA_COLUMNS:
            arrays[name] = pa.array([v.tolist() for v in values], type=pa.list_(pa.float64()))
        elif name in ("index", "via_point_count", "rand_point_count", "min_x", "max_x", "min_y", "max_y", "vel_thresh", "acc_thresh"):
            arrays[name] = pa.array(values, type=pa.int64())
        else:
            arrays[name] = pa.array(values, type=pa.float64())
    meta = {
        "quintic_loops.format_version": str(FORMAT_VERSION),
        "quintic_loops.seed_prefix": seed_prefix,
        "quintic_loops.first_index": str(first),
        "quintic_loops.params": json.dumps({s.name: p[s.name] for s in PARAM_SPECS}, sort_keys=True),
    }
    folder = Path(path)
    folder.mkdir(parents=True, exist_ok=True)
    files = []
    table = pa.table(arrays).replace_schema_metadata(meta)
    target = folder / shard_name(shard)
    _write(pq, table, target)
    files.append(str(target))
    if spec is not None:
        if table_rows:
            cols = {name: np.concatenate(parts) for name, parts in table_rows.items()}
        else:
            names = ["seed", "k", *(["x", "y", "t", "s"] if spec[0] != "trajectory" else TRAJECTORY_COLUMNS)]
            cols = {name: np.empty(0) for name in names}
        pt = pa.table(
            {
                name: pa.array(values.tolist() if name == "seed" else values, type=pa.string() if name == "seed" else (pa.int64() if name == "k" else pa.float64()))
                for name, values in cols.items()
            }
        ).replace_schema_metadata(meta)
        target = folder / shard_name(shard, "points")
        _write(pq, pt, target)
        files.append(str(target))
    return files


def _write(pq: Any, table: Any, target: Path) -> None:
    tmp = target.with_name(f".{target.name}.{os.getpid()}.tmp")
    pq.write_table(table, tmp, row_group_size=max(1, table.num_rows), **WRITER_OPTIONS)
    os.replace(tmp, target)


def write(
    path: Union[str, os.PathLike],
    count: int,
    seed_prefix: str = "loop",
    params: Optional[Mapping[str, Any]] = None,
    *,
    shard_size: int = 10_000,
    columns: Optional[Sequence[str]] = None,
    points: Any = None,
    client: Any = None,
    start: int = 0,
) -> DatasetSummary:
    """Writes ``count`` loops (seeds ``seed_prefix-start`` … ``seed_prefix-(start+count−1)``) to
    Parquet shards of ``shard_size`` loops in the folder ``path``: ``loops-00000.parquet`` … one row
    a loop (seed, params, via points, L, period, bounds, extremes), and with ``points``
    (``"random"``, ``("even", m)`` or ``("trajectory", m, "time" | "length")``) a
    ``points-00000.parquet`` table beside each. With ``client`` (a ``distributed.Client``) the
    shards are mapped over its cluster; the files are the same bytes either way."""
    if isinstance(count, bool) or not isinstance(count, int) or not (1 <= count <= 10**9):
        raise ValueError(f"count must be a whole number from 1 to 1000000000, got {count!r}")
    if isinstance(shard_size, bool) or not isinstance(shard_size, int) or not (1 <= shard_size <= 10**7):
        raise ValueError(f"shard_size must be a whole number from 1 to 10000000, got {shard_size!r}")
    if isinstance(start, bool) or not isinstance(start, int) or start < 0:
        raise ValueError(f"start must be a whole number of at least 0, got {start!r}")
    resolve_params(params)
    _check_table(points)
    for seed in (f"{seed_prefix}-{start}", f"{seed_prefix}-{start + count - 1}"):
        problem = seed_problem(seed)
        if problem is not None:
            raise ValueError(f"seed_prefix {seed_prefix!r}: seed {seed!r}: {problem}")
    _pyarrow()
    shards = math.ceil(count / shard_size)
    args = (str(path), count, seed_prefix, dict(params) if params else None, shard_size, columns, points, start)
    if client is None:
        files = [f for i in range(shards) for f in write_shard(args[0], i, *args[1:])]
    else:
        futures = client.map(
            write_shard, [args[0]] * shards, range(shards), *[[a] * shards for a in args[1:]], pure=False
        )
        files = [f for part in client.gather(futures) for f in part]
    return DatasetSummary(path=str(path), count=count, shards=shards, files=files)


_ = LIMITS
