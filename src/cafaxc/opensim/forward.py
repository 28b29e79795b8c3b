"""OpenSim's own forward simulation of a model's muscles (coordinates and excitations prescribed), in a child process.

The ``opensim`` 4.6 wheel bundles a CasADi library under the file name of PyPI's ``casadi``; one process cannot
hold both. So OpenSim runs in a separate interpreter (``_forward_child.py``, started by path so that it imports
neither cafaxc nor CasADi), and its result is cached in a file keyed by the contents of every input: every cafaxc
feature keeps working in the calling process, whether or not it has imported CasADi.
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..parameters import ParameterError
from .lengths import CHILD_FOLDER, LEGACY_CHILD_FILES, cache_root, opensim_available, unwritable_cache
from .storage import read_storage

CHILD = Path(__file__).with_name("_forward_child.py")
REPLACE_CHILD = Path(__file__).with_name("_replace_child.py")


class OpenSimError(RuntimeError):
    """OpenSim (in its child process) could not run; the message is OpenSim's or the child's, in one sentence."""


@dataclass
class ForwardResult:
    """Tendon forces (N) of OpenSim's forward simulation at its (thinned) integrator steps, and its timings."""

    t: np.ndarray
    forces: dict  # muscle -> (n,) N
    info: dict  # integrate_seconds (wall, excluding model loading), load_seconds, integrator_steps, accuracy, ...
    path: Path  # the cached .sto file


def _digest(files, options, child=CHILD):
    h = hashlib.sha256()
    for f in files:
        h.update(Path(f).read_bytes())
    h.update(child.read_bytes())
    h.update(json.dumps(options, sort_keys=True).encode())
    return h.hexdigest()[:24]


def _run_child(script, request, out, python, timeout, what, suffixes=("",)):
    """Run the child ``script`` on ``request``, its output ``out`` (and ``out`` + each of ``suffixes``) moved into
    ``out``'s folder when it succeeds; one sentence if it fails.

    The request, the child's working folder (OpenSim writes its ``opensim.log`` there, never into the user's) and its
    outputs are in a hidden, locked folder of the cache folder (`cafaxc.files.partial_folder`, `CHILD_FOLDER`), which
    the child holds locked as well: the next child run there removes those of killed runs, never a running one's.
    """
    from ..files import atomic_write, held_lock, partial_folder

    folder = out.parent
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # the child needs numpy + opensim only
    with contextlib.ExitStack() as stack:
        try:
            folder.mkdir(parents=True, exist_ok=True)
            work = stack.enter_context(partial_folder(folder, CHILD_FOLDER, legacy=LEGACY_CHILD_FILES))
        except OSError as exc:
            raise unwritable_cache(folder, exc) from None
        atomic_write(work / "request.json", json.dumps({**request, "out": str(work / out.name)}))
        try:
            proc = subprocess.run([python or sys.executable, str(script), str(work / "request.json")],
                                  capture_output=True, text=True, timeout=timeout, env=env, cwd=work,
                                  pass_fds=held_lock(work))
        except subprocess.TimeoutExpired:
            raise OpenSimError(f"{what} did not finish within {timeout:g} s") from None
        if proc.returncode != 0:
            lines = [x for x in proc.stderr.strip().splitlines() if x.strip()]
            raise OpenSimError(f"{what} failed: {lines[-1] if lines else proc.returncode}")
        for suffix in sorted(suffixes, key=len, reverse=True):  # ``out`` itself last: the caller checks it first
            os.replace(work / (out.name + suffix), folder / (out.name + suffix))
        shutil.rmtree(work, ignore_errors=True)


REPLACEMENT_CLASSES = ("Thelen2003Muscle", "DeGrooteFregly2016Muscle")


def replace_muscles(osim, muscle_class, *, cache=True, python=None, timeout=600.0) -> Path:
    """The model ``osim`` with every muscle replaced by one of class ``muscle_class``, as a cached ``.osim`` file.

    Made by OpenSim itself in a child process (``_replace_child.py``): ``DeGrooteFregly2016Muscle`` with
    OpenSim's ``DeGrooteFregly2016Muscle.replaceMuscles`` (Moco's ``ModOpReplaceMusclesWithDeGrooteFregly2016``),
    ``Thelen2003Muscle`` by a Thelen muscle of the same name, path, base properties and time constants (the
    script's docstring lists what is copied). The file lives under `cache_root()` / ``opensim-replaced``, keyed
    by the contents of the model and the script; it is never written next to the model.

    Parameters
    ----------
    osim : path-like
        The ``.osim`` model.
    muscle_class : {"Thelen2003Muscle", "DeGrooteFregly2016Muscle"}
    cache : bool, default True
        False remakes the file.
    python : str, optional
        The interpreter that runs OpenSim (default: this one).
    timeout : float, default 600
        Seconds before the child is stopped.

    Returns
    -------
    Path
        The replaced model file.

    Raises
    ------
    OpenSimError
        If the ``opensim`` package is not installed or OpenSim fails (its message, one sentence).
    """
    source = Path(osim)
    if not source.is_file():
        raise ParameterError(f"osim file '{source}' does not exist")
    if muscle_class not in REPLACEMENT_CLASSES:
        raise ParameterError(f"'muscle_class' must be one of {', '.join(REPLACEMENT_CLASSES)}, got {muscle_class!r}")
    if python is None and not opensim_available():
        raise OpenSimError("replacing a model's muscles needs the 'opensim' package (pip install 'cafaxc[opensim]')")
    folder = cache_root() / "opensim-replaced"
    out = folder / f"{source.stem}-{muscle_class}-{_digest([source], {'class': muscle_class}, REPLACE_CHILD)}.osim"
    if not (cache and out.is_file()):
        request = {"osim": str(source.resolve()), "muscle_class": muscle_class}
        _run_child(REPLACE_CHILD, request, out, python, timeout, f"replacing the muscles of '{source}'")
    return out


def opensim_forward(osim, kinematics, controls, *, muscles=None, start=None, end=None, accuracy=1e-6,
                    report_interval=1e-3, cache=True, python=None, timeout=3600.0):
    """OpenSim's own forward simulation of a model's muscles, coordinates and excitations prescribed.

    Every coordinate follows ``kinematics`` (natural cubic splines, rotational coordinates in radians), every
    muscle's excitation follows ``controls`` (linear between samples, through a ``PrescribedController``); the
    muscles start in equilibrium with the first excitation and OpenSim's ``Manager`` integrates at ``accuracy``.
    Runs in a child process and caches the result under `cache_root()` / ``opensim-forward`` keyed by the contents of the three
    files, the child script and the options.

    Parameters
    ----------
    osim, kinematics, controls : path-like
        The ``.osim`` model, the coordinates (``.mot``/``.sto``, degrees or radians as the header says) and the
        excitations (an OpenSim controls ``.sto`` with one column per muscle).
    muscles : sequence of str, optional
        Muscles whose tendon forces are written (default: all; every muscle is simulated).
    start, end : float, optional
        Window, s (default: the common range of kinematics and controls).
    accuracy : float, default 1e-6
        OpenSim integrator accuracy.
    report_interval : float, default 1e-3
        Minimum time between reported integrator steps, s.
    cache : bool, default True
        False recomputes (and replaces the cached file).
    python : str, optional
        The interpreter that runs OpenSim (default: this one).
    timeout : float, default 3600
        Seconds before the child is stopped.

    Returns
    -------
    ForwardResult
        Tendon forces (N) at the reported steps, and ``info`` with ``integrate_seconds`` (wall time of the
        integration alone, model loading excluded), ``integrator_steps`` and the OpenSim version.

    Raises
    ------
    OpenSimError
        If the ``opensim`` package is not installed or OpenSim fails (its message, one sentence).
    """
    files = [Path(osim), Path(kinematics), Path(controls)]
    for label, f in zip(("osim", "kinematics", "controls"), files):
        if not f.is_file():
            raise ParameterError(f"{label} file '{f}' does not exist")
    if not (isinstance(accuracy, (int, float)) and 0 < accuracy < 1):
        raise ParameterError(f"'accuracy' must be a number in (0, 1), got {accuracy!r}")
    if python is None and not opensim_available():
        raise OpenSimError("OpenSim's forward simulation needs the 'opensim' package (pip install 'cafaxc[opensim]')")
    options = {"muscles": list(muscles) if muscles else None, "start": start, "end": end, "accuracy": float(accuracy),
               "report_interval": float(report_interval)}
    folder = cache_root() / "opensim-forward"
    out = folder / f"{_digest(files, options)}.sto"
    if not (cache and out.is_file() and Path(str(out) + ".json").is_file()):
        request = {"osim": str(files[0].resolve()), "kinematics": str(files[1].resolve()),
                   "controls": str(files[2].resolve()), **options}
        _run_child(CHILD, request, out, python, timeout, "OpenSim's forward simulation", suffixes=("", ".json"))
    table = read_storage(out)
    info = json.loads(Path(str(out) + ".json").read_text(encoding="utf-8"))
    return ForwardResult(table.time, {m: table.data[:, j].copy() for j, m in enumerate(table.labels)}, info, out)
