"""OpenSim storage files (``.sto``/``.mot``): a header ending in ``endheader``, then a tab-separated table whose
first column is ``time``. Reading needs no OpenSim; the files written here are read back by OpenSim's own
``TimeSeriesTable`` (tested in a child process when the ``opensim`` package is installed).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..data import DataError, check_input_file


@dataclass(frozen=True)
class Storage:
    """A table from an OpenSim storage file.

    Attributes
    ----------
    time : ndarray, shape (n,)
        Times in s, strictly increasing.
    labels : tuple of str
        Column labels after ``time``.
    data : ndarray, shape (n, len(labels))
        Values, in the file's units (angles in degrees when ``in_degrees``).
    in_degrees : bool
        The header's ``inDegrees`` flag (False when absent).
    name : str
        The first header line (OpenSim's table name), '' when absent.
    path : str
        The file read, for messages ('' for tables built in memory).
    metadata : dict
        The other ``key=value`` header lines.
    """

    time: np.ndarray
    labels: tuple
    data: np.ndarray
    in_degrees: bool = False
    name: str = ""
    path: str = ""
    metadata: dict = field(default_factory=dict)

    def column(self, label) -> np.ndarray:
        """Values of the column ``label``; a `DataError` naming the file when absent."""
        try:
            return self.data[:, self.labels.index(label)]
        except ValueError:
            raise DataError(f"storage file '{self.path or self.name}' has no column '{label}'") from None

    def to_dataframe(self):
        """A pandas DataFrame with a ``time`` column then the labels (requires pandas)."""
        import pandas as pd

        return pd.DataFrame(np.column_stack([self.time, self.data]), columns=["time", *self.labels])


def read_storage(path) -> Storage:
    """Read an OpenSim ``.sto``/``.mot`` file (or a CSV with a ``time`` header column).

    Errors are one `DataError` sentence naming the file: missing file, no ``endheader``,
    no ``time`` column, a label given twice, rows of the wrong length, fewer rows than the header's ``nRows`` (a file cut at a line break),
    non-numeric or non-finite values, times not increasing.
    """
    path = check_input_file(path, "storage file")
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()
    except UnicodeDecodeError:
        raise DataError(f"storage file '{path}' is not a text file") from None
    csv = str(path).lower().endswith(".csv")
    meta, name, start = {}, "", 0
    if not csv:
        for i, line in enumerate(lines):
            text = line.strip()
            if text.lower() == "endheader":
                start = i + 1
                break
            if "=" in text:
                key, _, value = text.partition("=")
                meta[key.strip()] = value.strip()
            elif i == 0:
                name = text
        else:
            raise DataError(f"storage file '{path}' has no 'endheader' line; expected an OpenSim .sto/.mot file")
    rows = [(n, line) for n, line in enumerate(lines[start:], start=start + 1) if line.strip()]
    if not rows:
        raise DataError(f"storage file '{path}' has no column labels after its header")
    sep = "," if csv else "\t"
    number, header = rows[0]
    labels = [s.strip() for s in (header.split(sep) if sep in header else header.split())]
    if not labels or labels[0].lower() != "time":
        raise DataError(f"storage file '{path}', line {number}: the first column must be 'time', got {labels[0]!r}")
    twice = [(k, label) for k, label in enumerate(labels) if label in labels[:k]]
    if twice:  # which of the two a reader takes would be a silent choice (OpenSim's readers take either)
        k, label = twice[0]
        raise DataError(f"storage file '{path}', line {number}: column '{label}' appears twice (columns "
                        f"{labels.index(label) + 1} and {k + 1}); each column needs its own label")
    table = _fast_table([line for _, line in rows[1:]], sep, len(labels))
    values = []
    for number, line in (rows[1:] if table is None else ()):
        parts = line.split(sep) if sep in line else line.split()
        if len(parts) != len(labels):
            raise DataError(f"storage file '{path}', line {number}: expected {len(labels)} values, got {len(parts)}")
        try:
            row = [float(p) for p in parts]
        except ValueError:
            raise DataError(f"storage file '{path}', line {number}: values must be numbers") from None
        if not all(math.isfinite(v) for v in row):
            raise DataError(f"storage file '{path}', line {number}: values must be finite numbers")
        values.append(row)
    if table is None:
        if not values:
            raise DataError(f"storage file '{path}' has no data rows")
        table = np.array(values)
    declared = meta.get("nRows", "").strip()
    if declared.isdigit() and table.shape[0] < int(declared):  # cut at a line break: no short row tells
        raise DataError(f"storage file '{path}' holds {table.shape[0]} data rows, fewer than the nRows={declared} of "
                        "its header; the file looks truncated")
    time = table[:, 0]
    if np.any(np.diff(time) <= 0):
        bad = int(np.flatnonzero(np.diff(time) <= 0)[0])
        raise DataError(f"storage file '{path}': times must increase (t = {time[bad + 1]} s follows {time[bad]} s)")
    in_degrees = meta.get("inDegrees", "no").strip().lower() == "yes"
    return Storage(time, tuple(labels[1:]), table[:, 1:], in_degrees, name, str(path), meta)


def _fast_table(lines, sep, width):
    """The data rows as an array when every row is well formed (numbers, finite, ``width`` wide), else None
    (the row-by-row reader then names the first bad line)."""
    if not lines:
        return None
    try:
        text = "\n".join(lines)
        flat = np.array(text.replace(",", " ").split() if sep == "," else text.split(), dtype=float)
    except ValueError:
        return None
    if flat.size != width * len(lines) or not np.all(np.isfinite(flat)):
        return None
    table = flat.reshape(len(lines), width)
    if any(len(line.split(sep) if sep in line else line.split()) != width for line in lines):
        return None
    return table


def write_storage(path, time, columns: dict, *, name="cafaxc", in_degrees=False, overwrite=False, comment=None):
    """Write an OpenSim storage file (or CSV when ``path`` ends in ``.csv``) atomically.

    Parameters
    ----------
    path : path-like
        Output file; refused if it exists unless ``overwrite``, or if its folder does not exist.
    time : array_like, shape (n,)
        Times in s.
    columns : dict
        label -> array of n values.
    name : str
        OpenSim table name (first header line).
    in_degrees : bool
        The ``inDegrees`` header flag.
    comment : str, optional
        Extra header line(s) (ignored by OpenSim).
    """
    from ..files import check_output_file

    path = check_output_file(path, overwrite)
    time = np.asarray(time, float)
    labels = list(columns)
    for label in labels:
        if any(c in label for c in "\t\n\r"):
            raise ValueError(f"column label {label!r} may not contain tabs or line breaks")
    data = np.column_stack([time] + [np.asarray(columns[k], float) for k in labels]) if labels else time[:, None]
    if data.shape[0] != time.size:
        raise ValueError("every column must have one value per time")
    csv = str(path).lower().endswith(".csv")
    sep = "," if csv else "\t"
    out = []
    if not csv:
        out += [name, "version=1", f"nRows={time.size}", f"nColumns={len(labels) + 1}",
                f"inDegrees={'yes' if in_degrees else 'no'}"]
        if comment:
            out += [line for line in comment.splitlines() if "=" not in line and line.strip().lower() != "endheader"]
        out.append("endheader")
    out.append(sep.join(["time", *labels]))
    out += [sep.join(repr(float(v)) for v in row) for row in data]
    _write_atomic(path, "\n".join(out) + "\n")
    return path


def _write_atomic(path: Path, text: str):
    from ..files import atomic_write  # the one atomic-write helper of the package

    atomic_write(path, text)
