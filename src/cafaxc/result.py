"""Simulation result: time, states by name, forces in newtons, constraint residual, solver statistics."""
from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class Result:
    model: str
    t: np.ndarray
    u: np.ndarray
    states: dict  # name -> array
    units: dict  # name -> unit
    F_se: np.ndarray
    F_pe: np.ndarray
    F_ce: np.ndarray
    l_mt: np.ndarray
    stats: dict
    params: object
    options: object = None
    extra: dict = field(default_factory=dict)  # e.g. the final Huxley distribution

    @property
    def residual(self) -> np.ndarray:
        """Force-equilibrium residual F_T − F_P − F_CE in N (MODEL.md §16 B5)."""
        return self.F_se - self.F_pe - self.F_ce

    def __getitem__(self, name):
        if name in self.states:
            return self.states[name]
        if name in self.columns():
            return getattr(self, name)
        raise KeyError(f"no output {name!r}; available: {', '.join(self.columns())}")

    def columns(self):
        return ["t", "u", *self.states, "F_se", "F_pe", "F_ce"]

    def table(self) -> np.ndarray:
        cols = [self.t, self.u, *self.states.values(), self.F_se, self.F_pe, self.F_ce]
        return np.column_stack(cols)

    def to_csv(self, path, overwrite: bool = False):
        """Write a CSV with a header row (columns as :meth:`columns`); refuses to replace a file unless ``overwrite``."""
        path = Path(path)
        if path.exists() and not overwrite:
            raise FileExistsError(f"output file '{path}' already exists; choose another name or allow overwriting")
        with path.open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(self.columns())
            for row in self.table():
                writer.writerow([repr(float(v)) for v in row])
        return path

    def to_dataframe(self):
        """A pandas DataFrame of :meth:`table` (requires pandas)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Result.to_dataframe needs pandas: pip install pandas") from None
        return pd.DataFrame(self.table(), columns=self.columns())

    def normalised_force(self):
        """(F_se − F_se(0)) / (max − min): the Fig 7 normalisation of a single run (MODEL.md §13.1)."""
        f = self.F_se
        return (f - f[0]) / (f.max() - f.min())
