"""Reading experimental data files: the data directory, two-column CSV files, `DataError`.

The digitised figure data are third-party material and never part of this package: they are read from
``--data DIR``, else the ``CAFAXC_DATA`` environment variable, else ``../shared/data`` beside the repository, else
the user data folder `user_data_dir` where ``cafaxc data fetch`` puts them (`cafaxc.data_fetch`).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np


class DataError(ValueError):
    """A data file is missing or malformed; the message names the file (and line)."""


DATA_VARIABLE = "CAFAXC_DATA"


def user_data_dir() -> Path:
    """The user data folder that ``cafaxc data fetch`` writes by default: ``$XDG_DATA_HOME/cafaxc/data``, else
    ``~/.local/share/cafaxc/data`` (it may not exist)."""
    base = os.environ.get("XDG_DATA_HOME") or os.path.join(os.path.expanduser("~"), ".local", "share")
    return Path(base) / "cafaxc" / "data"


def repository_data_dir() -> Path:
    """``../shared/data`` beside the repository checkout (it may not exist)."""
    return Path(__file__).resolve().parents[3] / "shared" / "data"


def default_data_dir():
    """``CAFAXC_DATA`` if set, else ``../shared/data`` beside the repository, else the user data folder
    (`user_data_dir`, where ``cafaxc data fetch`` writes); None if none exists.

    A ``CAFAXC_DATA`` that names no folder is an error (the user asked for that folder), not a silent fallback.
    """
    env = os.environ.get(DATA_VARIABLE)
    if env:
        path = Path(env)
        if not path.is_dir():
            raise DataError(f"environment variable {DATA_VARIABLE} names '{path}', which is not an existing folder")
        return path
    for candidate in (repository_data_dir(), user_data_dir()):
        if candidate.is_dir():
            return candidate
    return None


def resolve_data_dir(data_dir=None):
    """The data directory to use: the argument, then ``CAFAXC_DATA``, then ``../shared/data``, then the user data
    folder (`default_data_dir`); None if absent."""
    if data_dir is not None:
        path = Path(data_dir)
        if not path.is_dir():
            raise DataError(f"data directory '{path}' does not exist")
        return path
    return default_data_dir()


def check_input_file(path, what) -> Path:
    """``path`` as a `Path` if it names an existing file; else one `DataError` naming ``what`` (e.g. "storage file")
    and saying whether nothing or a folder is there."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{what} '{path}' " + ("is a folder, not a file" if path.is_dir() else "does not exist"))
    return path


def read_two_columns(path):
    """(x, y) from a two-column comma-separated file without header; errors name the file and line."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"data file '{path}' does not exist")
    xs, ys = [], []
    with path.open(encoding="utf-8-sig") as fh:  # a byte-order mark is not part of the first number
        for number, line in enumerate(fh, start=1):
            text = line.strip()
            if not text:
                continue
            parts = [p.strip() for p in text.split(",")]
            if len(parts) != 2:
                raise DataError(f"{path}, line {number}: expected two comma-separated numbers, got {text!r}")
            try:
                x, y = float(parts[0]), float(parts[1])
            except ValueError:
                raise DataError(f"{path}, line {number}: expected two numbers, got {text!r}") from None
            if not (math.isfinite(x) and math.isfinite(y)):
                raise DataError(f"{path}, line {number}: values must be finite, got {text!r}")
            xs.append(x)
            ys.append(y)
    if len(xs) < 2:
        raise DataError(f"data file '{path}' holds fewer than two rows")
    return np.array(xs), np.array(ys)


@dataclass(frozen=True)
class Curve:
    """A normalised data series with a label for plots and reports."""

    x: np.ndarray
    y: np.ndarray
    label: str
