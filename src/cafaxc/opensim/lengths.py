"""Muscle–tendon path lengths over a motion.

Without OpenSim: from a MuscleAnalysis ``*_Length.sto`` file (columns by muscle, metres). With the optional
``cafaxc[opensim]`` extra: from the model and a ``.mot``/``.sto`` of coordinates through OpenSim's own path
geometry (wrapping included), computed in a CHILD PROCESS (the opensim wheel's bundled CasADi library clashes
with PyPI casadi in one process) and cached in a file keyed by a hash of the model, the motion and the muscles.
The lengthening velocity used by the simulation is the derivative of the not-a-knot cubic spline interpolating
the length samples (`cafaxc.LengthTrajectory`); no smoothing is applied.
"""
from __future__ import annotations

import contextlib
import hashlib
import importlib.util
import json
import math
import os
import re
import shutil
import subprocess
import sys
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..data import DataError
from ..files import atomic_write, held_lock, partial_folder
from .storage import Storage, read_storage

CHILD = Path(__file__).with_name("_opensim_child.py")
CACHE_VERSION = b"cafaxc-opensim-lengths-1"
CHILD_FOLDER = "opensim-child"
"""Each OpenSim child process runs in a hidden, locked ``.opensim-child.<random>.partial`` folder of its cache folder
(`cafaxc.files.partial_folder`): the next child run there removes those of killed runs, never a running one's."""
LEGACY_CHILD_FILES = re.compile(r"tmp[a-z0-9_]{8}(\.json)?|.+\.(tmp\.sto|json\.tmp|tmp\.osim)")
"""What OpenSim child runs of versions before `CHILD_FOLDER` left in a cache folder when they were killed (their
``tempfile`` folders and request files, the children's own temporary outputs): removed after a day
(`cafaxc.files.LEGACY_AGE_S`)."""


class OpenSimUnavailable(RuntimeError):
    """The optional ``opensim`` package is needed but not installed."""


@dataclass(frozen=True)
class MuscleLengths:
    """Path lengths (m) of muscles at sample times (s)."""

    time: np.ndarray
    lengths: dict  # muscle -> (n,) m
    source: str = ""

    def velocity(self, muscle) -> np.ndarray:
        """Lengthening velocity (m/s) at the samples: derivative of the not-a-knot cubic spline through them."""
        from scipy.interpolate import CubicSpline

        return CubicSpline(self.time, self.lengths[muscle], bc_type="not-a-knot")(self.time, 1)


def opensim_available() -> bool:
    """True when the ``opensim`` package can be imported (checked without importing it here)."""
    return importlib.util.find_spec("opensim") is not None


def coordinate_name(label):
    """Coordinate name of a column label: ``knee_angle_r`` or OpenSim 4 paths such as ``/jointset/knee_r/knee_angle_r/value``."""
    parts = [p for p in label.split("/") if p]
    if len(parts) >= 2 and parts[-1] in ("value", "speed"):
        return parts[-2]
    return parts[-1] if parts else label


def check_kinematics(kinematics: Storage, coordinates: dict, model_path="model") -> dict:
    """Match the columns of a coordinates file to the model's coordinates: {label: coordinate name}.

    Errors (one sentence naming the file): a column that is no coordinate of the model, a model coordinate with
    no column. A value outside a coordinate's range is a warning naming the coordinate.
    """
    columns = {}
    for label in kinematics.labels:
        name = coordinate_name(label)
        if name not in coordinates:
            raise DataError(f"kinematics file '{kinematics.path}': column '{label}' is not a coordinate of model "
                            f"'{model_path}' (coordinates: {', '.join(coordinates)})")
        if label.endswith("/speed"):
            continue
        columns[label] = name
    missing = [c for c in coordinates if c not in columns.values()]
    if missing:
        raise DataError(f"kinematics file '{kinematics.path}' has no column for coordinate '{missing[0]}' of model "
                        f"'{model_path}'")
    if not kinematics.in_degrees:
        _refuse_degrees_read_as_radians(kinematics, columns, coordinates)
    else:
        _warn_radians_read_as_degrees(kinematics, columns, coordinates)
    for label, name in columns.items():
        coord = coordinates[name]
        values = kinematics.column(label)
        scale = np.pi / 180.0 if (kinematics.in_degrees and coord.rotational) else 1.0
        lo, hi = coord.range
        v_lo, v_hi = values.min() * scale, values.max() * scale
        tol = 1e-9 * max(1.0, abs(lo), abs(hi))
        if v_lo < lo - tol or v_hi > hi + tol:
            unit, k = ("deg", 180.0 / np.pi) if coord.rotational else ("m", 1.0)
            warnings.warn(f"kinematics file '{kinematics.path}': coordinate '{name}' moves over "
                          f"[{v_lo * k:.4g}, {v_hi * k:.4g}] {unit}, outside the model's range "
                          f"[{lo * k:.4g}, {hi * k:.4g}] {unit}", UserWarning, stacklevel=3)
    return columns


RADIANS_AS_DEGREES_MOTION = 0.5  # the largest range (file units) that, all angles within ±π, says radians


def _warn_radians_read_as_degrees(kinematics: Storage, columns: dict, coordinates: dict):
    """A warning when a file read as degrees looks like radians: two or more rotational coordinates, every value of
    each within ±π, one of them moving by `RADIANS_AS_DEGREES_MOTION` or more (the walk's IK in radians under
    ``inDegrees=yes`` read as a body that barely moves: the knee's 1.2 rad of flexion as 1.2°, solved against the ID
    moments of the real walk without a word). A warning, not an error: a still posture in degrees can look so."""
    ranges = {name: (float(kinematics.column(label).min()), float(kinematics.column(label).max()))
              for label, name in columns.items() if coordinates[name].rotational}
    if len(ranges) < 2 or any(max(abs(lo), abs(hi)) > math.pi for lo, hi in ranges.values()):
        return
    name, (lo, hi) = max(ranges.items(), key=lambda kv: kv[1][1] - kv[1][0])
    if hi - lo >= RADIANS_AS_DEGREES_MOTION:
        warnings.warn(f"kinematics file '{kinematics.path}' says inDegrees=yes, but every rotational coordinate lies "
                      f"within ±π: the one moving most, '{name}', moves over [{lo:.4g}, {hi:.4g}], {hi - lo:.3g}° read "
                      "as degrees; if its angles are in radians, put inDegrees=no in its header", UserWarning,
                      stacklevel=4)


def _refuse_degrees_read_as_radians(kinematics: Storage, columns: dict, coordinates: dict):
    """One sentence when a file read as radians holds degrees: rotational coordinates that turn more than once
    (|q| > 2π rad) outside the model's range and lie inside it read as degrees, two or more of them (or the model's
    only rotational ones). A header that lost its ``inDegrees=yes`` line (or says ``no`` over angles in degrees)
    otherwise gives path lengths of a body folded many times over, and the muscles fail far downstream with messages
    about tendon slack. One such coordinate among others stays a range warning: a subject turning on the spot winds
    the pelvis rotation past a turn in radians."""
    flag = "inDegrees=no" if "inDegrees" in kinematics.metadata else "no inDegrees line"
    suspects, rotational = [], 0
    for label, name in columns.items():
        coord = coordinates[name]
        lo, hi = coord.range
        if not coord.rotational or not (math.isfinite(lo) and math.isfinite(hi)):
            continue
        rotational += 1
        values = kinematics.column(label)
        v_lo, v_hi = float(values.min()), float(values.max())
        tol = 1e-9 * max(1.0, abs(lo), abs(hi))
        turns = max(abs(v_lo), abs(v_hi)) > 2 * math.pi
        outside = v_lo < lo - tol or v_hi > hi + tol
        inside_as_degrees = math.radians(v_lo) >= lo - tol and math.radians(v_hi) <= hi + tol
        if turns and outside and inside_as_degrees:
            suspects.append((name, v_lo, v_hi, lo, hi))
    if len(suspects) >= 2 or (suspects and len(suspects) == rotational):
        name, v_lo, v_hi, lo, hi = suspects[0]
        more = f" (and {len(suspects) - 1} more)" if len(suspects) > 1 else ""
        csv = kinematics.path.lower().endswith(".csv")  # a CSV has no header to say so
        advice = ("a CSV has no header to say so: convert its angles to radians, or write it as an OpenSim .mot "
                  "with inDegrees=yes in its header" if csv else "put inDegrees=yes in its header")
        raise DataError(f"kinematics file '{kinematics.path}' has {'no header (a CSV)' if csv else flag} (angles in "
                        f"radians), but coordinate '{name}'{more} moves over [{v_lo:.4g}, {v_hi:.4g}] rad, more than a "
                        f"turn and outside the model's range [{lo:.4g}, {hi:.4g}] rad, and inside it read as degrees; "
                        f"if its angles are in degrees, {advice}")


def lengths_from_storage(source, muscles=None) -> MuscleLengths:
    """Muscle–tendon lengths from a MuscleAnalysis ``*_Length.sto`` file (or a `Storage`): no OpenSim needed.

    ``muscles`` (default: every column) must all be columns; lengths must be positive metres.
    """
    table = source if isinstance(source, Storage) else read_storage(source)
    names = list(table.labels) if muscles is None else list(muscles)
    out = {}
    for m in names:
        if m not in table.labels:
            raise DataError(f"length file '{table.path}' has no column for muscle '{m}'")
        values = table.column(m)
        if np.any(values <= 0):
            raise DataError(f"length file '{table.path}', column '{m}': muscle–tendon lengths must be positive metres")
        out[m] = values.copy()
    return MuscleLengths(table.time.copy(), out, table.path)


def cache_root() -> Path:
    """``CAFAXC_CACHE`` if set, else ``~/.cache/cafaxc``: where results of OpenSim child processes are kept."""
    return Path(os.environ.get("CAFAXC_CACHE") or Path.home() / ".cache" / "cafaxc").absolute()


def unwritable_cache(folder, exc, source=None) -> DataError:
    """The sentence for an OpenSim cache ``folder`` that cannot be made or written (``exc``, an `OSError`), naming
    where it came from: ``source`` (e.g. ``"cache_dir"``), else ``CAFAXC_CACHE`` when set, else the default cache."""
    source = source or ("CAFAXC_CACHE" if os.environ.get("CAFAXC_CACHE") else "the default cache")
    return DataError(f"the OpenSim cache folder '{folder}' ({source}) cannot be written: {exc.strerror or exc}; set "
                     "CAFAXC_CACHE to a folder you can write")


def _cache_dir(cache_dir):
    return Path(cache_dir).absolute() if cache_dir is not None else cache_root() / "opensim"


def cache_key(model_path, kinematics_path, muscles) -> str:
    """SHA-256 (hex, 24 characters) of the model file, the motion file and the muscle list."""
    h = hashlib.sha256(CACHE_VERSION)
    for p in (model_path, kinematics_path):
        h.update(Path(p).read_bytes())
        h.update(b"\0")
    h.update("\n".join(muscles).encode())
    return h.hexdigest()[:24]


def lengths_from_opensim(model_path, kinematics_path, muscles, coordinates=None, *, cache_dir=None,
                         timeout=600) -> MuscleLengths:
    """Muscle path lengths through OpenSim's geometry, computed in a child process and cached.

    Parameters
    ----------
    model_path, kinematics_path : path-like
        ``.osim`` model and ``.mot``/``.sto`` coordinates file (degrees or radians, as its header says).
    muscles : sequence of str
        Muscles whose lengths are wanted.
    coordinates : dict, optional
        The model's coordinates (`cafaxc.opensim.osim.read_coordinates`) to check the file against.
    cache_dir : path-like, optional
        Default ``$CAFAXC_CACHE/opensim`` or ``~/.cache/cafaxc/opensim``.
    """
    if not opensim_available():
        raise OpenSimUnavailable("computing muscle path lengths from kinematics needs the optional 'opensim' "
                                 "package (pip install 'cafaxc[opensim]'); without it pass a MuscleAnalysis "
                                 "*_Length.sto file as the lengths")
    model_path, kinematics_path = Path(model_path).resolve(), Path(kinematics_path).resolve()
    kin = read_storage(kinematics_path)
    if coordinates is None:
        from .osim import _parse, read_coordinates

        coordinates = read_coordinates(_parse(model_path)[1])
    columns = check_kinematics(kin, coordinates, str(model_path))
    muscles = list(muscles)
    target = child_result("lengths", model_path, kinematics_path, muscles, columns, cache_dir=cache_dir,
                          timeout=timeout, what="the path lengths")
    with np.load(target) as data:
        time, values = data["time"], data["lengths"]
    return MuscleLengths(time, {m: values[:, k].copy() for k, m in enumerate(muscles)},
                         f"OpenSim geometry ({target.name})")


def cached_child_result(prefix, model_path, kinematics_path, muscles, extra=None, *, cache_dir=None) -> Path:
    """Where `child_result` keeps (or would keep) the ``.npz`` of that request: ``PREFIX-KEY.npz`` in the cache
    folder (it may not exist yet)."""
    extra = dict(extra or {})
    key_items = list(muscles) + ([json.dumps(extra, sort_keys=True)] if extra else [])
    return _cache_dir(cache_dir) / f"{prefix}-{cache_key(model_path, kinematics_path, key_items)}.npz"


def _readable_npz(path) -> bool:
    """Whether every array of the ``.npz`` at ``path`` can be read."""
    import zipfile

    try:
        with np.load(path) as data:
            for name in data.files:
                data[name]
        return True
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile):
        return False


def child_result(prefix, model_path, kinematics_path, muscles, columns, extra=None, *, cache_dir=None, timeout=600,
                 what="the path lengths", script=CHILD) -> Path:
    """The ``.npz`` of one child-process request (model, motion, muscles, ``columns`` {label: coordinate} and the
    ``extra`` request keys) to ``script`` (default `_opensim_child`), computed unless cached as ``PREFIX-KEY.npz``;
    its path.

    The key hashes the model file, the motion file, the muscles and ``extra``; a failed child is one `DataError`
    naming the model, the motion and ``what`` was being computed.
    """
    extra = dict(extra or {})
    target = cached_child_result(prefix, model_path, kinematics_path, muscles, extra, cache_dir=cache_dir)
    folder = target.parent
    if target.is_file() and not _readable_npz(target):  # damaged (a copy cut short, a full disk): computed again
        target.unlink()
    if not target.is_file():
        with contextlib.ExitStack() as stack:
            try:
                folder.mkdir(parents=True, exist_ok=True)
                tmp = stack.enter_context(partial_folder(folder, CHILD_FOLDER, legacy=LEGACY_CHILD_FILES))
            except OSError as exc:
                raise unwritable_cache(folder, exc, "cache_dir" if cache_dir is not None else None) from None
            request = tmp / "request.json"
            out = tmp / "result.npz"
            atomic_write(request, json.dumps({"model": str(model_path), "kinematics": str(kinematics_path),
                                              "muscles": list(muscles), "columns": columns, "out": str(out),
                                              **extra}))
            env = {k: v for k, v in os.environ.items()}
            # run in the (locked) partial folder: OpenSim writes its opensim.log into the working folder, never the
            # user's; the child holds the lock too, so that its folder is never cleared while it runs
            proc = subprocess.run([sys.executable, str(script), str(request)], capture_output=True, text=True,
                                  timeout=timeout, env=env, cwd=tmp, pass_fds=held_lock(tmp))
            if proc.returncode != 0 or not out.is_file():
                last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
                raise DataError(f"OpenSim could not compute {what} of model '{model_path}' over "
                                f"'{kinematics_path}': {last}")
            os.replace(out, target)
            shutil.rmtree(tmp, ignore_errors=True)
    return target
