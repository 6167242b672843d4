"""A uniform grid over a closed polyline's edges (src/core/analysis/edgeGrid.ts), for
_crossings.py: the pairs of edges that come within reach of each other, in the TypeScript's order."""

from __future__ import annotations

import math
from typing import Optional


class EdgeGrid:
    """edgeGrid.ts's uniform grid over a closed polyline's edges."""

    def __init__(self, x: list[float], y: list[float], M: int, reach: list[float]) -> None:
        self.x, self.y, self.M, self.reach = x, y, M, reach
        min_x = min_y = math.inf
        max_x = max_y = -math.inf
        total = 0.0
        widest = 0.0
        for k in range(M):
            k1 = k + 1 if k + 1 < M else 0
            min_x = min(min_x, x[k])
            max_x = max(max_x, x[k])
            min_y = min(min_y, y[k])
            max_y = max(max_y, y[k])
            dx = x[k1] - x[k]
            dy = y[k1] - y[k]
            total += math.sqrt(dx * dx + dy * dy)
            widest = max(widest, reach[k])
        width = max_x - min_x + 2 * widest
        height = max_y - min_y + 2 * widest
        size = max(total / M, math.sqrt((width * height) / (4 * M)), 1e-300)
        while (math.floor(width / size) + 1) * (math.floor(height / size) + 1) > 4 * M + 16:
            size *= 1.5
        self.size = size
        self.x0 = min_x - widest
        self.y0 = min_y - widest
        self.columns = math.floor(width / size) + 1
        self.rows = math.floor(height / size) + 1
        cell_count = self.columns * self.rows
        self.edge_cells = [self._cells_of(k) for k in range(M)]
        items: dict[int, list[int]] = {}
        for k in range(M):
            for cell in self.edge_cells[k]:
                items.setdefault(cell, []).append(k)
        self.items = items
        self.stamp = [-1] * M
        _ = cell_count

    def _cells_of(self, k: int) -> list[int]:
        x, y, M = self.x, self.y, self.M
        k1 = k + 1 if k + 1 < M else 0
        ax, ay, bx, by = x[k], y[k], x[k1], y[k1]
        if ax > bx:
            ax, ay, bx, by = bx, by, ax, ay
        h = self.size
        r = self.reach[k] + 1e-9 * h
        c0 = max(0, math.floor((ax - r - self.x0) / h))
        c1 = min(self.columns - 1, math.floor((bx + r - self.x0) / h))
        dx = bx - ax
        cells: list[int] = []
        for c in range(c0, c1 + 1):
            xa = self.x0 + c * h - r
            xb = xa + h + 2 * r
            xa = ax if xa < ax else (bx if xa > bx else xa)
            xb = ax if xb < ax else (bx if xb > bx else xb)
            ya = ay + ((xa - ax) / dx) * (by - ay) if dx > 0 else ay
            yb = ay + ((xb - ax) / dx) * (by - ay) if dx > 0 else by
            r0 = max(0, math.floor((min(ya, yb) - r - self.y0) / h))
            r1 = min(self.rows - 1, math.floor((max(ya, yb) + r - self.y0) / h))
            cells.extend(row * self.columns + c for row in range(r0, r1 + 1))
        return cells

    def partners_of(self, a: int, fresh: Optional[bytearray]) -> list[int]:
        stamp = self.stamp
        out: list[int] = []
        for cell in self.edge_cells[a]:
            for b in self.items[cell]:
                if b != a and stamp[b] != a and (b > a if fresh is None else (fresh[b] == 0 or b > a)):
                    stamp[b] = a
                    out.append(b)
        return out
