"""What the trajectory table and the retimed table share: float64 columns read by name or as
attributes, and their numpy, dict and pandas views, in the table's column order."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np


class ColumnTable:
    """A mixin for a frozen dataclass with ``count`` rows and ``columns`` by name."""

    COLUMN_NAMES: ClassVar[tuple[str, ...]] = ()
    count: int
    columns: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __getattr__(self, name: str) -> np.ndarray:
        columns = object.__getattribute__(self, "columns")
        if name in columns:
            return columns[name]
        raise AttributeError(name)

    def to_numpy(self) -> np.ndarray:
        """A structured array with the table's columns."""
        out = np.empty(self.count, dtype=[(c, np.float64) for c in self.COLUMN_NAMES])
        for c in self.COLUMN_NAMES:
            out[c] = self.columns[c]
        return out

    def to_dict(self) -> dict[str, np.ndarray]:
        return dict(self.columns)

    def to_pandas(self) -> Any:
        """A pandas DataFrame (needs pandas: ``pip install quintic-loops[pandas]``)."""
        try:
            import pandas as pd
        except ImportError as error:  # pragma: no cover - depends on the environment
            raise ImportError("to_pandas needs pandas: pip install 'quintic-loops[pandas]'") from error
        return pd.DataFrame({c: self.columns[c] for c in self.COLUMN_NAMES})
