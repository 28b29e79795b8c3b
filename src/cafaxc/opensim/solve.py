"""The excitations every muscle of an OpenSim model needs for a measured motion: `solve`.

The joint side comes from OpenSim (`cafaxc.opensim.geometry`: path lengths and ``computeMomentArm`` in a child
process, cached) and an inverse-dynamics ``.sto``; the muscles are solved jointly by
`cafaxc.control.redundancy.solve_joints` (CaFaXC or DM: full dynamics, compliant tendon) or by static
optimization (``model="so"``). Outputs (`SolveResult.write`) have fixed names so that scripts can read them:
``excitations.sto`` (OpenSim controls layout), ``reserves.sto``, ``activations.sto``, ``tendon_forces.sto``,
``states.sto`` and ``summary.json``.
"""
from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import math
import numbers
import os
import re
import sys
import tempfile
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .rest_fibre import below_overlap, check_paths, lowest_active_length
from ..analysis.delays import MAX_LAG, excitation_force_delay, varies
from ..data import DataError, check_input_file
from ..files import OutputError, same_path
from ..parameters import ParameterError
from ..validation import is_number, reported_time, to_float
from .geometry import SPAN_THRESHOLD, geometry_from_opensim, moment_column, read_moments
from .inverse_dynamics import DEFAULT_LOWPASS_HZ, inverse_dynamics
from .motion import CURVES, _window, compliant_only, own_curve_parameters
from .osim import (CLASSES_KEEP_TENDONS, UnsupportedMuscles, import_model, paper_tendons_only, tendon_choice,
                   unsupported_muscle)
from .storage import Storage, read_storage, write_storage
from .track import MAX_NODES

# "so": static optimization; "opensim": each muscle with the model of its own OpenSim class (ImportedModel.native);
# "hill": the paper's Hill model through the same solver (implicit form, its kinks at zero force rounded in the
# collocation: `cafaxc.control.redundancy.HILL_ROUNDING`; the 18-muscle cycle converges). An unconverged solve of any
# model is reported as such: summary.json "converged": false, the command exits 1
SOLVE_MODELS = ("cafaxc", "hill", "dm", "cafac", "opensim", "so")
# model -> (initial_activation, state_floors) of `solve` when they are not given: a window cut out of a measured
# motion, so the muscles enter it active ("free" first node), and, for CaFaXC, the cross-bridge moments Q0, Q2 ≥ 0.
# Measured on the 18-muscle gait cycle (0.62–1.85 s, nodes 0.02 s): the steady start converged in 1246 iterations
# (adaptive barrier update at its limit, then monotone) with 34 % of the right hip's ID RMS as reserve at the first
# node alone (4.9 % over the cycle); the free start with the floors converged in 284 (adaptive), reserves ≤ 2.2 %.
# Other models keep the steady start without floors (not measured on the cycle with these).
MOTION_DEFAULTS = {"cafaxc": ("free", True)}
# With a lead-in (`solve`'s ``lead_in``) every model starts at rest ("steady") that long before the window
PARTIAL_NAME = "cafaxc"  # `SolveResult.write` into an existing folder fills a hidden ``.cafaxc.<random>.partial`` first
# what versions before the lock left in (or beside) an output folder when killed, and `check_outputs`' probe: removed
# by the next write there once a day old (`cafaxc.files.LEGACY_AGE_S`; they have no lock to tell a live writer's)
LEGACY_PARTIAL = re.compile(r"\.cafaxc-(partial|probe)-[a-z0-9_]{8}")
OUTPUT_FILES = ("excitations.sto", "reserves.sto", "activations.sto", "tendon_forces.sto", "states.sto",
                "summary.json", "report.png")
MAX_ITERATIONS = 1000  # IPOPT iteration limit of each barrier strategy of a joint solve (`solve`'s default)
TOLERANCE = 1e-6  # IPOPT's convergence tolerance of a joint solve (`solve`'s default)
# the joint solve's options that have a flag of `cafaxc opensim solve`; static optimization refuses each by name
JOINT_SOLVE_FLAGS = {"cost": "--cost", "state_floors": "--state-floors", "formulation": "--formulation",
                     "initial_activation": "--initial-activation", "max_iterations": "--max-iterations",
                     "closure": "--closure", "slack_rounding": "--slack-rounding", "lead_in": "--lead-in",
                     "moment_ratios": "--moment-ratios", "switch_width": "--switch-width"}
RAW_EMG_MIN_RATE = 500.0  # Hz: raw surface EMG is recorded at 1-2 kHz; a slower file is most likely envelopes
MODEL_LABELS = {"so": "static optimization", "cafaxc": "CaFaXC", "hill": "Hill", "dm": "DM", "cafac": "CaFaC",
                "opensim": "OpenSim classes", "cafaxc_own": "CaFaXC on the muscles' own curves",
                "hill_own": "Hill on the muscles' own curves"}
# curves="own": model -> why the joint solve has no form of it on each muscle's own OpenSim curves
NO_OWN_CURVES = {
    "so": "is static optimization, whose ideal force generators stand on cafaxc's curves and rigid tendons",
    "opensim": "runs each muscle's own OpenSim class, on its own curves already",
    "dm": "has no model on the own curves", "cafac": "has no model on the own curves"}


@dataclass
class SolveResult:
    """A solved motion: the `cafaxc.control.redundancy.JointSolution` and what was (not) balanced.

    Attributes
    ----------
    solution : JointSolution
        Excitations, states, tendon forces (N), reserves (N·m) on the nodes; ``solution.t`` is in the motion's clock.
    unspanned : tuple of str
        Coordinates of the model no selected muscle spans (not balanced, reported).
    left_out : tuple of str
        Coordinates spanned by a selected muscle but left out of the balance (``coordinates`` chose others).
    dependent : tuple of str
        Coordinates a constraint makes dependent (never balanced).
    emg : dict
        muscle -> {"column", "scale", "correlation", "lag_s"} when EMG was given (tracked by a joint solve, compared
        with static optimization's activations); envelopes in ``emg_envelopes``.
    unsupported : dict
        muscle -> OpenSim class, for the muscles of the model whose class cafaxc has no model of (none of them is
        solved: `cafaxc.opensim.osim.ImportedModel.unsupported`).
    start : dict
        The joint solve's first node and form as solved, after the defaults (a lead-in starts every model at rest):
        ``initial_activation`` ("steady" or "free"), ``state_floors``, ``moment_ratios`` and ``switch_width``
        (the τ switch's blend); empty for static optimization (null in ``summary.json``).
    """

    solution: object
    model_path: str
    kinematics_path: str
    moments_path: str
    unspanned: tuple = ()
    left_out: tuple = ()
    dependent: tuple = ()
    emg: dict = field(default_factory=dict)
    emg_envelopes: dict = field(default_factory=dict)
    external_loads_path: str = ""
    reserve_units: dict = field(default_factory=dict)  # coordinate -> "N·m", or "N" (its ID column is '<c>_force')
    unsupported: dict = field(default_factory=dict)
    start: dict = field(default_factory=dict)  # how a joint solve started: initial_activation, state_floors, ...
    curves: str = "cafaxc"  # the element curves (`solve`'s ``curves``)

    @property
    def converged(self):
        return bool(self.solution.converged)

    def __repr__(self):  # one line (the default printed every array of the solution)
        return (f"SolveResult({self.solution!r}, model file '{self.model_path}', kinematics '{self.kinematics_path}'"
                + (f", {len(self.unspanned)} coordinates unspanned" if self.unspanned else "") + ")")

    def to_storage(self, path, quantity="excitation", overwrite=False) -> Path:
        """Write one quantity as an OpenSim storage file: ``"excitation"`` (controls layout, a column per muscle),
        ``"activation"``, ``"tendon_force"`` (N), ``"reserve"`` (a column per coordinate, N·m) or ``"state"``
        (``muscle|state`` columns)."""
        s = self.solution
        tables = {
            "excitation": ("controls", {m: s.excitation[:, k] for k, m in enumerate(s.muscles)}),
            "activation": ("activations", {m: s.activation[:, k] for k, m in enumerate(s.muscles)}),
            "tendon_force": ("tendon_forces", {m: s.tendon_force[:, k] for k, m in enumerate(s.muscles)}),
            "reserve": ("reserves", {c: s.reserves[:, j] for j, c in enumerate(s.coordinates)}),
            "state": ("states", {f"{m}|{n}": s.states[:, k, i] for k, m in enumerate(s.muscles)
                                 for i, n in enumerate(s.state_names)}),
        }
        if quantity not in tables:
            raise ParameterError(f"unknown quantity '{quantity}'; choose from: {', '.join(tables)}")
        name, columns = tables[quantity]
        return write_storage(path, s.t, columns, name=name, overwrite=overwrite,
                             comment=f"cafaxc opensim solve, model {s.model}, from {self.kinematics_path}")

    def to_dataframe(self):
        """Wide pandas DataFrame: ``time`` (s), then ``muscle|excitation``, ``muscle|activation`` (dimensionless),
        ``muscle|tendon_force`` (N) and ``coordinate|reserve`` (N·m; N for a translational coordinate) columns, the
        names those of the ``.sto`` outputs and of `cafaxc.opensim.run`'s frames; ``frame.attrs["units"]`` maps
        each column to its unit (requires pandas)."""
        import pandas as pd

        s = self.solution
        data, units = {"time": s.t}, {"time": "s"}
        for k, m in enumerate(s.muscles):
            data.update({f"{m}|excitation": s.excitation[:, k], f"{m}|activation": s.activation[:, k],
                         f"{m}|tendon_force": s.tendon_force[:, k]})
            units.update({f"{m}|excitation": "-", f"{m}|activation": "-", f"{m}|tendon_force": "N"})
        data.update({f"{c}|reserve": s.reserves[:, j] for j, c in enumerate(s.coordinates)})
        units.update({f"{c}|reserve": self.reserve_units.get(c, "N·m") for c in s.coordinates})
        frame = pd.DataFrame(data)
        frame.attrs["units"] = units
        return frame

    def summary(self) -> dict:
        """What ``summary.json`` holds: convergence, IPOPT status, seconds (wall time of the whole `solve` call:
        reading, geometry, warm start and solve, for every model), reserves per coordinate (RMS, N·m, and as a
        fraction of the ID moment's RMS), what the muscles miss of each moment when the solved excitations are run
        forward through the exact model (`JointSolution.forward_reserve_fraction`) and each tendon force's error
        then (N RMS), delays per muscle, the coordinates not balanced."""
        s = self.solution
        delays = s.delays()
        return {
            "converged": self.converged, "status": s.status, "iterations": s.iterations, "seconds": s.seconds,
            "model": s.model, "curves": self.curves, "muscles": list(s.muscles), "coordinates": list(s.coordinates),
            "t0": reported_time(s.t[0]), "t1": reported_time(s.t[-1]), "nodes": int(s.t.size),
            "node_spacing_s": reported_time((s.t[-1] - s.t[0]) / (s.t.size - 1)),  # dt made to divide the window
            "lead_in_s": reported_time(s.lead_in),
            **{key: self.start.get(key) for key in ("initial_activation", "state_floors", "moment_ratios",
                                                    "switch_width")},
            "reserve_rms": s.reserve_rms(), "reserve_fraction_of_moment_rms": s.reserve_fraction(),
            # the solved excitations run forward through the exact model: what the muscles then miss of each moment,
            # and how far each tendon force is from the collocated one (empty for static optimization)
            "forward_miss_fraction_of_moment_rms": s.forward_reserve_fraction(),
            "forward_tendon_force_error_rms": s.forward_force_error(),
            "moment_rms": {c: float(np.sqrt(np.mean(s.moments[:, j] ** 2))) for j, c in enumerate(s.coordinates)},
            "delays": {m: {"xcorr_lag_s": _finite(d.lag), "xcorr_correlation": _finite(d.correlation),
                           "onset_delay_s": _finite(d.onset), "xcorr_lag_reason": d.lag_reason or None,
                           "onset_delay_reason": d.onset_reason or None} for m, d in delays.items()},
            "delay_search_s": [0.0, MAX_LAG],
            "unspanned_coordinates": list(self.unspanned), "left_out_coordinates": list(self.left_out),
            "dependent_coordinates": list(self.dependent), "unsupported_muscles": dict(self.unsupported),
            "emg": self.emg,
            "inputs": {"model": self.model_path, "kinematics": self.kinematics_path, "moments": self.moments_path,
                       "external_loads": self.external_loads_path or None},
            "span_threshold_m": SPAN_THRESHOLD,
        }

    def figure(self, reference=None):
        """The report figure (`cafaxc.analysis.figures.figure_solved_excitations`): a panel per muscle with its
        solved excitation (dashed and labelled when not converged) and, with EMG tracked, its envelope × the fitted
        scale, or ``reference`` = (label, times s, {muscle: excitation}) such as CMC's controls; a panel of the
        reserves (RMS, % of each coordinate's ID RMS). Returns a `matplotlib.figure.Figure`."""
        from ..analysis.figures import figure_solved_excitations

        s = self.solution
        if reference is None and self.emg_envelopes:
            reference = ("EMG envelope × fitted scale", s.t,
                         {m: env * (s.emg_scale.get(m) or 1.0) for m, env in self.emg_envelopes.items()})
        label = MODEL_LABELS.get(s.model, s.model)
        return figure_solved_excitations({label: s}, reference, f"cafaxc opensim solve: {label}, {len(s.muscles)} "
                                         f"muscles, {s.window_label()} ("
                                         + ("converged" if s.converged else f"NOT converged: {s.status}") + ")")

    def input_files(self) -> tuple:
        """The files the result was solved from (model, kinematics, moments, external loads), those that exist."""
        names = (self.model_path, self.kinematics_path, self.moments_path, self.external_loads_path)
        return tuple(n for n in names if n and Path(n).is_file())

    def write(self, folder, overwrite=False) -> Path:
        """Write `OUTPUT_FILES` into ``folder`` (``report.png``: `figure`); refused before anything is written if one
        exists and not ``overwrite``. Every file is first written into a hidden folder beside them
        (``.cafaxc.<random>.partial``, `cafaxc.files.partial_folder`: removed after, and that of a writer killed
        with SIGKILL removed by the next write into the folder; the unlocked ``.cafaxc-partial-*`` of earlier
        versions once a day old, `LEGACY_PARTIAL`), so that a write stopped midway (Ctrl-C, a full
        disk) leaves a new folder absent and an existing one as it was. A new folder then appears whole (one
        rename); into an existing one, with ``overwrite``, the previous outputs are removed (the summary first) and the new ones moved in with
        ``summary.json`` last, so that no folder holds the summary of one solve beside the files of another. An input
        of the solve (`input_files`) is never replaced."""
        from ..files import atomic_folder, partial_folder

        folder = Path(folder)
        check_outputs(folder, overwrite, self.input_files())
        figure = self.figure()  # before anything is written
        if not folder.is_dir():
            try:  # the whole folder at once, with the umask's mode (mkdtemp's is 0700)
                folder.absolute().parent.mkdir(parents=True, exist_ok=True)
                with atomic_folder(folder.absolute(), legacy=LEGACY_PARTIAL) as work:
                    self._write_files(Path(work), figure)
            except OSError as exc:
                raise OutputError(f"output folder '{folder}' cannot be made: {exc.strerror or exc}") from None
            return folder
        with partial_folder(folder, PARTIAL_NAME, legacy=LEGACY_PARTIAL) as work:  # a killed writer's: cleared first
            self._write_files(work, figure)
            for name in ("summary.json", *OUTPUT_FILES):  # the summary first: it says the folder is complete
                (folder / name).unlink(missing_ok=True)
            for name in (*(n for n in OUTPUT_FILES if n != "summary.json"), "summary.json"):
                os.replace(work / name, folder / name)
            work.rmdir()
        return folder

    def _write_files(self, work, figure):
        """`OUTPUT_FILES` into the (hidden, new) folder ``work``."""
        from ..files import atomic_open, atomic_write

        for quantity, name in (("excitation", "excitations.sto"), ("reserve", "reserves.sto"),
                               ("activation", "activations.sto"), ("tendon_force", "tendon_forces.sto"),
                               ("state", "states.sto")):
            self.to_storage(work / name, quantity)
        with atomic_open(work / "report.png", "wb") as fh:
            figure.savefig(fh, format="png", dpi=150)
        atomic_write(work / "summary.json", json.dumps(self.summary(), indent=2) + "\n")


def _absolute(name) -> str:
    """``name`` as an absolute path when it names a file (the summary's inputs, read by scripts run anywhere), else
    as it is (a label such as "OpenSim inverse dynamics of ...", or None)."""
    return str(Path(name).absolute()) if name and Path(name).is_file() else str(name)


def _finite(v):
    return float(v) if math.isfinite(v) else None


def check_outputs(folder, overwrite, inputs=()):
    """One sentence, before any work, if ``folder`` cannot be written (it, or the nearest folder above it that exists,
    is a file, not writable, or refuses a new entry: an empty folder is made there and removed), if one of
    `OUTPUT_FILES` there is one of the ``inputs`` (never replaced, not even with ``overwrite``) or if it already
    holds one of them (and not ``overwrite``). A missing folder is made by `SolveResult.write`."""
    if str(folder) == "-":  # standard output for the commands that write one file
        raise OutputError("output folder '-': the solve writes a folder of files, not standard output; name a folder")
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():  # not FileExistsError: --force would not change it
        raise OutputError(f"output folder '{folder}' is a file; choose a folder")
    above = folder.absolute()
    while not above.exists():
        above = above.parent
    if not above.is_dir():
        raise OutputError(f"output folder '{folder}' cannot be made: '{above}' is a file, not a folder")
    if not os.access(above, os.W_OK | os.X_OK):
        raise OutputError(f"output folder '{folder}' cannot be written: '{above}' is not writable")
    try:  # access() says yes to root everywhere and to file systems that refuse new entries (/proc, /sys, read-only)
        os.rmdir(tempfile.mkdtemp(prefix=".cafaxc-probe-", dir=above))
    except OSError as exc:
        raise OutputError(f"output folder '{folder}' cannot be written: nothing can be created in '{above}' "
                          f"({exc.strerror})") from None
    existing = [n for n in OUTPUT_FILES if (folder / n).exists()]
    for name in existing:
        for source in inputs:
            if source is not None and Path(source).is_file() and same_path(folder / name, source):
                raise OutputError(f"output folder '{folder}' would replace input file '{source}' (its {name}); "
                                  "choose another output folder or move the input")
    if existing and not overwrite:
        raise FileExistsError(f"output folder '{folder}' already holds '{existing[0]}'; choose another folder or "
                              "allow overwriting")


def read_emg_map(path) -> dict:
    """muscle -> EMG column from a map file: one ``muscle = column`` (or ``muscle,column``, ``muscle column``) a line;
    ``#`` starts a comment."""
    path = check_input_file(path, "EMG map")
    out = {}
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        for sep in ("=", ",", None):
            parts = [p.strip() for p in text.split(sep)] if sep else text.split()
            if len(parts) == 2 and all(parts):
                break
        else:
            raise DataError(f"EMG map '{path}', line {number}: expected 'muscle = column', got {line.strip()!r}")
        if parts[0] in out:
            raise DataError(f"EMG map '{path}', line {number}: muscle '{parts[0]}' is mapped again (to column "
                            f"'{parts[1]}', already to '{out[parts[0]]}'); map each muscle once")
        out[parts[0]] = parts[1]
    if not out:
        raise DataError(f"EMG map '{path}' maps no muscle")
    return out


def _read_emg(emg_path, emg_map, model_muscles, unsupported=None):
    """(EMG table, muscle -> column) of the EMG file and its map, each column in the file and each muscle one of
    ``model_muscles`` (``unsupported``: muscle -> the OpenSim class cafaxc has no model of, named if mapped): checked
    before OpenSim computes the geometry (which muscles are solved is known after it)."""
    mapping = read_emg_map(emg_map)
    table = read_storage(emg_path)
    for m, column in mapping.items():
        if m in (unsupported or {}):
            raise DataError(f"EMG map '{emg_map}' names muscle '{m}', a {unsupported[m]}, which cafaxc has no model "
                            "of: leave it out of the map")
        if m not in model_muscles:
            raise DataError(f"EMG map '{emg_map}' names muscle '{m}', which is not one of the muscles solved: the "
                            "model has no supported muscle of that name")
        if column not in table.labels:
            raise DataError(f"EMG map '{emg_map}' names column '{column}' (muscle '{m}'), which EMG file "
                            f"'{emg_path}' does not have")
    return table, mapping


def _emg_envelopes(table, mapping, emg_path, emg_map, muscles, t0, t1):
    """muscle -> (time, envelope in [0, 1]) of the mapped EMG columns (`process_emg`: band-pass, rectify, low-pass,
    each column divided by its maximum)."""
    from .excitations import process_emg

    for m in mapping:
        if m not in muscles:
            raise DataError(f"EMG map '{emg_map}' names muscle '{m}', which is not one of the muscles solved "
                            f"({', '.join(muscles)})")
    if table.time[0] > t0 or table.time[-1] < t1:
        raise DataError(f"EMG file '{emg_path}' covers {table.time[0]:.6g}–{table.time[-1]:.6g} s, not the whole "
                        f"window {t0:.6g}–{t1:.6g} s")
    rate = 1.0 / float(np.median(np.diff(table.time))) if table.time.size > 1 else 0.0
    if rate < RAW_EMG_MIN_RATE:  # envelopes given as raw EMG would be high-passed, rectified and tracked as if raw
        warnings.warn(f"EMG file '{emg_path}' is sampled at {rate:.4g} Hz, below the {RAW_EMG_MIN_RATE:g} Hz of raw "
                      "surface EMG: it is band-passed (20 Hz high-pass), rectified and low-passed as raw EMG; if it "
                      "holds envelopes already, the tracked envelopes are not those", stacklevel=3)
    envelopes = {}
    for m, c in mapping.items():
        try:
            envelopes[m] = (table.time, process_emg(table.time, table.column(c)))
        except DataError as exc:
            raise DataError(f"EMG file '{emg_path}', column '{c}' (muscle '{m}'): {exc}") from None
    return envelopes, mapping


INPUT_KINDS = {"osim": "an .osim model file", "kinematics": "a .mot/.sto file",
               "moments": "an inverse-dynamics .sto file (or a Storage)", "external_loads": "an ExternalLoads .xml file",
               "emg": "an EMG .sto file", "emg_map": "an EMG map file"}


def _check_inputs(allow_unphysical, cache_dir, slack_rounding, verbose=False, state_floors=None, closure=None,
                  moment_ratios=False, **paths):
    """One sentence for an input that is not a path (None where it may be left out; the moments may be a `Storage`
    in memory), a cache folder that is a file, and an ``allow_unphysical``, ``slack_rounding``, ``verbose``,
    ``moment_ratios``, ``state_floors`` or ``closure`` that is not a bool (``"no"`` is true; the last two may be
    None)."""
    for name, value in paths.items():
        if value is None and name != "osim" or isinstance(value, (str, os.PathLike)) or \
                name == "moments" and isinstance(value, Storage):
            continue
        raise ParameterError(f"'{name}' must be the path of {INPUT_KINDS[name]}, got {value!r}")
    if cache_dir is not None and (not isinstance(cache_dir, (str, os.PathLike)) or Path(cache_dir).is_file()):
        raise ParameterError(f"'cache_dir' must be a folder, got {cache_dir!r}")
    for name, flag in (("allow_unphysical", allow_unphysical), ("slack_rounding", slack_rounding),
                       ("verbose", verbose), ("moment_ratios", moment_ratios)):
        if not isinstance(flag, (bool, np.bool_)):
            raise ParameterError(f"'{name}' must be True or False, got {flag!r}")
    for name, flag in (("state_floors", state_floors), ("closure", closure)):  # None: the model's default
        if flag is not None and not isinstance(flag, (bool, np.bool_)):
            raise ParameterError(f"'{name}' must be True, False or None (the model's default), got {flag!r}")


def _name_list(names, what):
    """``names`` (None, a comma-separated string or a sequence of names) as a list, or None for "every one"; one
    sentence for an empty selection or an empty name (an empty list once meant every muscle)."""
    if names is None:
        return None
    listed = [s.strip() for s in names.split(",")] if isinstance(names, str) else list(names)
    if not listed or not all(isinstance(n, str) and n for n in listed):
        raise ParameterError(f"'{what}' must name at least one {what[:-1]}, each by a non-empty name, got {names!r} "
                             f"(None: every {what[:-1]})")
    return listed


def _real(value) -> bool:
    """A finite real number (`cafaxc.validation.is_number`: numpy's included, not a bool or a string)."""
    return is_number(value) and math.isfinite(value)


def _check_arguments(muscles, coordinates, t0, t1, dt, max_iterations, reserve_weight, tolerance=1e-6,
                     cost="excitation2", ipopt_options=None, lead_in=None):
    """One sentence, before any work, for names given twice (a muscle counted twice in the balance), a window that
    is not two finite times in order, a node spacing, an iteration limit, a reserve weight or a tolerance that is
    not positive, an unknown cost, and IPOPT options that IPOPT refuses."""
    from ..control.redundancy import COSTS

    for what, names in (("muscle", muscles), ("coordinate", coordinates)):
        names = list(names or ())
        twice = [n for k, n in enumerate(names) if n in names[:k]]
        if twice:
            raise ParameterError(f"'{what}s' names {what} '{twice[0]}' twice; name each {what} once")
    for name, value in (("t0", t0), ("t1", t1)):
        if value is not None and not _real(value):
            raise ParameterError(f"'{name}' must be a time in s, got {value!r}")
    if t0 is not None and t1 is not None and not t1 > t0:
        raise ParameterError(f"the window must end after it starts: t1 = {t1:g} s is not after t0 = {t0:g} s")
    if not (_real(dt) and dt > 0):
        raise ParameterError(f"'dt' must be a positive node spacing in s, got {dt!r}")
    if lead_in is not None and not (_real(lead_in) and lead_in >= 0):
        raise ParameterError(f"'lead_in' (--lead-in) must be a non-negative time in s solved before the window, "
                             f"got {lead_in!r}")
    if lead_in is not None and 0 < lead_in < 0.5 * dt:  # one node interval of that length: no lead-in but a stiff step
        raise ParameterError(f"'lead_in' (--lead-in) = {lead_in:g} s is shorter than half the node spacing "
                             f"({0.5 * dt:g} s): give at least that, or 0 for none")
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, numbers.Integral) or max_iterations < 1:
        raise ParameterError(f"'max_iterations' must be a positive whole number of IPOPT iterations, got "
                             f"{max_iterations!r}")
    if reserve_weight is not None and not (_real(reserve_weight) and reserve_weight > 0):
        raise ParameterError(f"'reserve_weight' must be a positive number, got {reserve_weight!r}")
    if not (_real(tolerance) and tolerance > 0):
        raise ParameterError(f"'tolerance' must be IPOPT's positive convergence tolerance, got {tolerance!r}")
    if cost not in COSTS:
        raise ParameterError(f"'cost' must be one of {', '.join(COSTS)}, got {cost!r}")
    if ipopt_options is not None:
        check_ipopt_options(ipopt_options)


def check_ipopt_options(options):
    """Check IPOPT options (`solve`'s ``ipopt_options``, ``--ipopt NAME=VALUE``) before any work: IPOPT itself judges
    them on a one-variable problem (milliseconds; its printed option help silenced). Without this a misspelt option
    stopped a solve after its warm start with CasADi's "you have not solved the Opti stack yet".

    Parameters
    ----------
    options : dict
        IPOPT option names to values.

    Raises
    ------
    cafaxc.ParameterError
        Not a dict of names, or one sentence naming the first option IPOPT refuses (an unknown name, a value of the
        wrong type or outside its range, a linear solver not available).
    """
    import casadi as ca

    if not isinstance(options, dict) or not all(isinstance(k, str) for k in options):
        raise ParameterError(f"'ipopt_options' must be a dict of IPOPT option names to values, got {options!r}")
    x = ca.MX.sym("x")

    def refused(chosen):
        try:
            probe = ca.nlpsol("ipopt_options_probe", "ipopt", {"x": x, "f": (x - 1) ** 2},
                              {"ipopt": {"sb": "yes", **chosen, "print_level": 0}, "print_time": False,
                               "error_on_fail": False})
            probe(x0=0.0)
        except RuntimeError as exc:
            return str(exc).strip().splitlines()[-1]
        status = str(probe.stats().get("return_status"))
        return status if status == "Invalid_Option" else None

    with _stdout_silenced():  # IPOPT prints its documentation of a refused option on the C-level standard output
        if refused(options) is None:
            return
        for name, value in options.items():
            reason = refused({name: value})
            if reason is not None:
                raise ParameterError(f"'ipopt_options': IPOPT refuses option {name!r} = {value!r} ("
                                     + ("no such option" if "No such IPOPT option" in reason else
                                        "not available here" if reason == "Invalid_Option" else
                                        "a value of the wrong type or outside its range") + ")")
    raise ParameterError(f"'ipopt_options': IPOPT refuses the options {options!r} together")


@contextlib.contextmanager
def _stdout_silenced():
    """Standard output discarded for the duration: Python's (CasADi prints IPOPT's messages through it) and file
    descriptor 1 (C libraries print there, below Python; left as it is when it cannot be duplicated)."""
    sys.stdout.flush()
    _flush_c_stdout()
    try:
        saved = os.dup(1)
    except OSError:
        saved = None
    if saved is not None:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.close(null)
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            yield
    finally:
        _flush_c_stdout()  # what the C library buffered goes to the null device, not to the restored descriptor
        if saved is not None:
            os.dup2(saved, 1)
            os.close(saved)


def _flush_c_stdout():
    import ctypes

    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass


def _check_model_options(model, cost, state_floors, formulation, initial_activation, max_iterations=None,
                         tolerance=None, ipopt_options=None, native=None, verbose=False, closure=None,
                         slack_rounding=False, tendons="file", lead_in=None, moment_ratios=False, switch_width=None):
    """One sentence for an option the chosen model would ignore: the joint solve's options with static optimization
    (no dynamics, no IPOPT: Σ a² per node), the floors on the cross-bridge moments with a model that has none, the
    OpenSim classes' parameter sets (``native``) with a model other than ``"opensim"``, the slack rounding without
    a compliant CaFaXC or DM tendon in the implicit form."""
    if model == "so":
        given = [name for name, value in (("cost", None if cost == "excitation2" else cost),
                                          ("state_floors", state_floors), ("formulation", formulation),
                                          ("initial_activation", initial_activation),
                                          ("max_iterations", max_iterations), ("tolerance", tolerance),
                                          ("ipopt_options", ipopt_options), ("verbose", verbose or None),
                                          ("closure", closure), ("slack_rounding", slack_rounding or None),
                                          ("lead_in", lead_in), ("moment_ratios", moment_ratios or None),
                                          ("switch_width", switch_width))
                 if value is not None]
        if given:
            flag = f" ({JOINT_SOLVE_FLAGS[given[0]]})" if given[0] in JOINT_SOLVE_FLAGS else ""
            raise ParameterError(f"'{given[0]}'{flag} is an option of the joint solve; static optimization (model "
                                 "'so') has no muscle dynamics and no IPOPT: it minimises the sum of squared "
                                 "activations at each node: leave it out, or choose a joint-solve model")
    if native is not None and model != "opensim":
        raise ParameterError(f"'native' replaces the parameter sets of the muscles' OpenSim classes, which only model "
                             f"'opensim' uses; model '{model}' would ignore it: leave it out, or choose 'opensim'")
    if model in ("hill", "cafac", "opensim") and state_floors:
        raise ParameterError(f"'state_floors' (--state-floors) bounds the cross-bridge moments Q0, Q2 of CaFaXC and DM; "
                             f"model '{model}' has none: leave it out")
    if model in ("hill", "cafac", "opensim") and closure:
        raise ParameterError(f"'closure' (--closure) bounds the cross-bridge moments Q0, Q1, Q2 of CaFaXC and DM; "
                             f"model '{model}' has none: leave it out")
    if switch_width is not None:
        from ..control.redundancy import check_switch_width

        check_switch_width(switch_width, " (--switch-width)")
    if model in ("hill", "cafac", "opensim") and moment_ratios:
        raise ParameterError(f"'moment_ratios' (--moment-ratios) changes the variables of the cross-bridge moments "
                             f"Q1, Q2 of CaFaXC and DM; model '{model}' has none: leave it out")
    if slack_rounding and model in ("hill", "cafac", "opensim"):
        raise ParameterError("'slack_rounding' (--slack-rounding) rounds the kink at slack of a compliant CaFaXC or DM "
                             f"tendon; model '{model}' has none (" + ("its tendon's kink is rounded always" if model !=
                                                                      "opensim" else "OpenSim's classes keep their "
                                                                      "own tendon curves") + "): leave it out")
    if slack_rounding and formulation == "explicit":
        raise ParameterError("'slack_rounding' (--slack-rounding) rounds the kink in the implicit form only; the "
                             "explicit form keeps it exact: leave one of them out")
    if slack_rounding and tendons == "rigid":
        raise ParameterError("'slack_rounding' (--slack-rounding) rounds the kink at slack of a compliant tendon; with "
                             "every tendon rigid (--tendons rigid) there is none: leave it out")


def _check_curves(curves, model, slack_rounding, tendons):
    """One sentence for ``curves`` other than `CURVES`, and for the own curves with a model that has no joint-solve
    form on them (`NO_OWN_CURVES`), with the slack rounding (of cafaxc's tendon curve) or with every tendon rigid."""
    if curves not in CURVES:
        raise ParameterError(f"'curves' must be 'cafaxc' or 'own', got {curves!r}")
    if curves != "own":
        return
    if model in NO_OWN_CURVES:
        raise ParameterError(f"'curves' 'own' (--curves own) runs CaFaXC or Hill on each muscle's own OpenSim "
                             f"curves; model '{model}' {NO_OWN_CURVES[model]}: leave --curves out or choose model "
                             "'cafaxc' or 'hill'")
    if slack_rounding:
        raise ParameterError("'slack_rounding' (--slack-rounding) rounds the kink at slack of cafaxc's tendon curve; "
                             "with curves='own' (--curves own) every tendon follows its muscle's own OpenSim curve: "
                             "leave one of them out")
    if tendons == "rigid":
        raise ParameterError("tendons='rigid' (--tendons rigid) makes every tendon rigid, which curves='own' "
                             "(--curves own) does not run: leave it out or pass tendons='compliant' (--tendons "
                             "compliant)")


def _moments_at(times, id_time, id_moments):
    """The inverse-dynamics moments (n, C) at ``times`` (s, the motion's samples): the not-a-knot cubic spline
    through the file's own samples, as the solve interpolates every other input, held constant outside them (a
    linear resampling onto a motion sampled apart from the moments balanced a polyline: up to 8 % of the right
    hip's RMS with CMC's kinematics beside the 60 Hz ID file)."""
    from scipy.interpolate import CubicSpline

    inside = np.clip(np.asarray(times, float), id_time[0], id_time[-1])
    if id_time.size < 4:  # too few samples for the not-a-knot spline: linear
        return np.column_stack([np.interp(inside, id_time, column) for column in id_moments.T])
    return CubicSpline(id_time, id_moments, axis=0)(inside)


def _check_samples(times, label):
    """One sentence when a motion has fewer than the 4 samples its not-a-knot splines (paths, moment arms) need."""
    if times.size < 4:
        raise DataError(f"{label} holds {times.size} sample{'s' * (times.size != 1)} ({times[0]:.6g}–{times[-1]:.6g} "
                        "s); the solve needs at least 4, since the paths and moment arms are cubic splines through "
                        "them")


def _checked_window(pieces, t0, t1, dt, lead_in):
    """The window (s) of `_window` with the node spacing checked (`_check_nodes`); one sentence when ``lead_in`` s
    before it reach before the pieces' common first time."""
    lo, hi = _window(pieces, t0, t1)
    first = max(t[0] for _, t in pieces)
    if lo - lead_in < first - 1e-9:
        spans = "; ".join(f"{label} starts at {t[0]:.6g} s" for label, t in pieces)
        raise ParameterError(f"'lead_in' (--lead-in) = {lead_in:g} s starts the solve at {lo - lead_in:.6g} s, before "
                             f"the inputs' common first time {first:.6g} s ({spans}): shorten it or start the "
                             "window later (--t0)")
    _check_nodes(lo, hi, dt)
    return lo, hi


def _check_nodes(lo, hi, dt):
    """One sentence when the node spacing does not fit the window ``lo``–``hi`` (s): longer than it, or so short
    that the nodes exceed `MAX_NODES` (``dt`` = 1e-6 s over the walk ran static optimization for 2.5 million nodes)."""
    if dt > hi - lo:
        raise ParameterError(f"'dt' = {dt:g} s is longer than the window {lo:g}–{hi:g} s; choose a smaller node "
                             "spacing (--dt) or a longer window (--t0/--t1)")
    nodes = (hi - lo) / dt
    if nodes > MAX_NODES:
        raise ParameterError(f"'dt' = {dt:g} s over the window {lo:g}–{hi:g} s gives {nodes:,.0f} nodes; the limit is "
                             f"{MAX_NODES:,} (cafaxc.opensim.track.MAX_NODES): choose a larger node spacing (--dt) or "
                             "a shorter window (--t0/--t1)")


def _select(geometry, model_coordinates, muscles_given, coordinates):
    """(muscles, coordinates balanced, unspanned, left out) from the spans of the geometry."""
    spans = geometry.spans()
    if coordinates is not None:
        for c in coordinates:
            if c not in model_coordinates:
                raise ParameterError(f"coordinate '{c}' is not a coordinate of the model (coordinates: "
                                     f"{', '.join(model_coordinates)})")
            if c in geometry.dependent:
                raise ParameterError(f"coordinate '{c}' is dependent (a constraint sets it); choose its independent "
                                     "coordinate")
            if not spans.get(c):
                raise ParameterError(f"coordinate '{c}' is spanned by none of the muscles"
                                     + (" chosen" if muscles_given else " of the model"))
        chosen = list(muscles_given) if muscles_given else [m for m in geometry.muscles
                                                             if any(m in spans[c] for c in coordinates)]
        balanced = list(coordinates)
    else:
        chosen = list(muscles_given) if muscles_given else list(geometry.muscles)
        balanced = [c for c, ms in spans.items() if any(m in ms for m in chosen)]
    for m in chosen:  # it would be solved for nothing: its excitation at the floor, read as a result
        if not any(m in spans.get(c, ()) for c in balanced):
            own = [c for c, ms in spans.items() if m in ms]
            raise ParameterError(f"muscle '{m}' spans none of the coordinates balanced ({', '.join(balanced)}); "
                                 + (f"add one it spans ({', '.join(own)}) or leave it out" if own else
                                    "it spans no coordinate of the motion: leave it out"))
    spanned_by_chosen = {c for c, ms in spans.items() if any(m in ms for m in chosen)}
    order = {c: k for k, c in enumerate(model_coordinates)}  # the model's order, whatever the geometry's files'
    listed = sorted(spans, key=lambda c: order.get(c, len(order)))
    if coordinates is None:
        balanced = [c for c in listed if c in balanced]
    unspanned = tuple(c for c in listed if c not in spanned_by_chosen)
    left_out = tuple(c for c in listed if c in spanned_by_chosen and c not in balanced)
    return chosen, balanced, unspanned, left_out


def solve(osim, kinematics=None, moments=None, *, geometry=None, external_loads=None, model="cafaxc", muscles=None,
          coordinates=None, emg=None, emg_map=None, t0=None, t1=None, dt=0.01, cost="excitation2", reserve_weight=None,
          base="human-quadriceps", tendons="file", cache_dir=None, max_iterations=None, tolerance=None,
          verbose=False,
          native=None, ipopt_options=None, state_floors=None, formulation=None,
          initial_activation=None, id_lowpass=DEFAULT_LOWPASS_HZ, allow_unphysical=False, closure=None,
          slack_rounding=False, lead_in=None, moment_ratios=False, switch_width=None,
          curves="cafaxc") -> SolveResult:
    """The excitations of an OpenSim model's muscles for a motion, solved jointly at the joints.

    Parameters
    ----------
    osim : path-like
        The ``.osim`` model (its muscles imported with `import_model` and ``base``).
    kinematics : path-like
        Coordinates (``.mot``/``.sto``), checked against the model; the path lengths and moment arms come from it
        through OpenSim (child process, cached) unless ``geometry`` is given.
    moments : path-like
        Inverse-dynamics ``.sto`` (``<coordinate>_moment`` / ``_force`` columns).
    geometry : MuscleGeometry, optional
        Path lengths and moment arms without OpenSim, e.g. `geometry_from_storage` of MuscleAnalysis files (every
        muscle solved must be in it).
    external_loads : path-like, optional
        OpenSim ``ExternalLoads`` ``.xml`` instead of ``moments``: the moments are computed by OpenSim's own
        inverse dynamics of ``kinematics`` (`cafaxc.opensim.inverse_dynamics.inverse_dynamics`, child process,
        cached), the coordinates low-passed at ``id_lowpass`` Hz (None: unfiltered).
    model : {"cafaxc", "hill", "dm", "cafac", "opensim", "so"}
        The muscle model of the joint solve, or static optimization (``"cafac"``: CaFaXC's calcium and facilitation
        on the Hill contraction, which separates the activation dynamics from the cross-bridge dynamics). ``"opensim"``: each muscle with the cafaxc model
        of its own OpenSim class and its parameter set from the file (`ImportedModel.native`), warm-started from the
        static optimization of its imported `MuscleParameters`.
    muscles : sequence of str, optional
        Default: every muscle of the model, or with ``coordinates`` the muscles that span them. A muscle selected
        (by name, by default or by a coordinate it spans) whose OpenSim class cafaxc has no model of is refused, one
        sentence naming it and its class; the others are solved, those muscles listed in `SolveResult.unsupported`.
    coordinates : sequence of str, optional
        Coordinates to balance (default: every coordinate a selected muscle spans). Coordinates no selected muscle
        spans are reported in `SolveResult.unspanned`, spanned ones not chosen in `SolveResult.left_out`.
    emg, emg_map : path-like, optional
        Raw EMG file and the map ``muscle = column``: the processed envelopes are tracked with a fitted scale per muscle
        (static optimization: compared with its activations, not tracked; `SolveResult.emg`).
    t0, t1 : float, optional
        Window, s (default: the common range of the motion and the moments).
    dt : float
        Node spacing, s.
    cost, reserve_weight :
        As in `cafaxc.control.redundancy.solve_joints`.
    tendons : {"file", "compliant", "rigid"}
        The tendons of the paper's models (`import_model`): each muscle's ``ignore_tendon_compliance`` (default:
        Rajagopal 2016's hip muscles rigid), or every one compliant or rigid; a rigid one collocates the fibre on
        the path's geometry (`cafaxc.control.redundancy.dynamics_of`). ``model="opensim"`` keeps the file's.
    max_iterations, tolerance : int, float, optional
        IPOPT's iteration limit (of each barrier strategy) and convergence tolerance of a joint solve (default
        `MAX_ITERATIONS`, `TOLERANCE`). Static optimization uses no IPOPT: with ``model="so"`` these, ``cost``,
        ``ipopt_options``, ``verbose``, ``state_floors``, ``formulation`` and ``initial_activation`` are refused, one
        sentence.
    native : dict, optional
        muscle -> parameter set of an OpenSim class, replacing the file's for ``model="opensim"`` (e.g. every muscle
        as a rigid-tendon ``DeGrooteParameters``, what MocoInverse solves); refused with any other model.
    ipopt_options : dict, optional
        Extra IPOPT options of a joint solve (e.g. ``{"max_cpu_time": 60}``).
    state_floors : bool, optional
        As in `cafaxc.control.redundancy.solve_joints` (Q0, Q2 ≥ 0). Default: `MOTION_DEFAULTS` (True for CaFaXC).
    formulation : {"implicit", "explicit"}, optional
        As in `cafaxc.control.redundancy.solve_joints` (implicit by default for CaFaXC, DM, Hill and OpenSim's
        classes with compliant tendons, the paper's models with either; a class's rigid tendon has only the explicit
        form).
    initial_activation : {"steady", "free"}, optional
        As in `cafaxc.control.redundancy.solve_joints` (``"free"``: the muscles enter the window active). Default:
        `MOTION_DEFAULTS` (``"free"`` for CaFaXC, ``"steady"`` otherwise).
    closure : bool, optional
        As in `cafaxc.control.redundancy.solve_joints`: the cross-bridge moments kept where the DM closure is
        defined (variance ≥ `redundancy.CLOSURE_VARIANCE`). Default: on for CaFaXC and DM.
    slack_rounding : bool
        As in `cafaxc.control.redundancy.solve_joints`: each compliant CaFaXC/DM tendon's kink at slack rounded
        in the implicit form (default off); refused, one sentence, where it would change nothing (static
        optimization, Hill, CaFaC, OpenSim's classes, the explicit form, every tendon rigid).
    lead_in : float, optional
        Seconds solved before ``t0`` and discarded (`cafaxc.control.redundancy.solve_joints`' ``lead_in``; the
        motion and moments must reach back to ``t0 − lead_in``): the muscles enter the window in the states the
        motion before it leaves them. With a lead-in the first node starts at rest (``initial_activation``
        "steady") unless told otherwise. Default none. Refused with static optimization.
    moment_ratios : bool
        As in `cafaxc.control.redundancy.solve_joints`: the lifted form of the DM closure, Q1/Q0 and Q2/Q0 the
        variables instead of Q1 and Q2 (CaFaXC and DM only; default off).
    switch_width : float, optional
        As in `cafaxc.control.redundancy.solve_joints`: the width over which the activation chain's time-constant
        switch is blended (`redundancy.SWITCH_WIDTH` when None); ``summary.json`` records it. Narrower is closer to
        the exact model run forward (``forward_miss_fraction_of_moment_rms``) and harder for IPOPT.
    id_lowpass : float or None
        Low-pass cut-off (Hz) of the coordinates in OpenSim's inverse dynamics (with ``external_loads`` only); the
        default 6 Hz is that of the example's ``walk_Setup_ID.xml``.
    allow_unphysical : bool
        No warning for a muscle whose resting fibre leaves [0.5, 2] ℓ_opt over the window (it is solved either way).
    curves : {"cafaxc", "own"}
        Element curves of ``model="cafaxc"`` and ``"hill"``, as in `cafaxc.opensim.run`: ``"cafaxc"`` the paper's
        (docs/model.md §2, with the imported parameters); ``"own"`` each muscle's own OpenSim curves (active
        force–length, passive, tendon) and cross-bridge rates fitted to its own force–velocity curve (models
        ``cafaxc_own``, ``hill_own``, `cafaxc.models.own_curves`; compliant tendons only, warm-started from the
        static optimization of the imported `MuscleParameters`). Refused, one sentence, with any other model, with
        ``slack_rounding`` and with every tendon rigid.
    """
    from ..control import redundancy

    clock = time.perf_counter()
    if model not in SOLVE_MODELS:
        raise ParameterError(f"model must be one of {', '.join(SOLVE_MODELS)}, got {model!r}")
    if external_loads is not None and moments is not None:
        raise ParameterError("pass either the joint moments (an inverse-dynamics .sto) or the external loads (for "
                             "OpenSim's inverse dynamics), not both")
    if external_loads is not None and kinematics is None:
        raise ParameterError("OpenSim's inverse dynamics from external loads needs the kinematics (the motion)")
    if moments is None and external_loads is None:
        raise ParameterError("solve() needs the joint moments: an inverse-dynamics .sto (moments=...) or an "
                             "ExternalLoads file for OpenSim's inverse dynamics (external_loads=...)")
    if (emg is None) != (emg_map is None):
        raise ParameterError("EMG tracking needs both the EMG file and the EMG map (muscle = column)")
    if external_loads is None and id_lowpass != DEFAULT_LOWPASS_HZ:
        raise ParameterError(f"'id_lowpass' = {id_lowpass!r} filters the coordinates of OpenSim's inverse dynamics "
                             "(external_loads=...); the moments given are used as they are: leave it out")
    _check_inputs(osim=osim, kinematics=kinematics, moments=moments, external_loads=external_loads, emg=emg,
                  emg_map=emg_map, cache_dir=cache_dir, allow_unphysical=allow_unphysical,
                  slack_rounding=slack_rounding, verbose=verbose, state_floors=state_floors, closure=closure,
                  moment_ratios=moment_ratios)
    muscles, coordinates = _name_list(muscles, "muscles"), _name_list(coordinates, "coordinates")
    _check_arguments(muscles, coordinates, t0, t1, dt, MAX_ITERATIONS if max_iterations is None else max_iterations,
                     reserve_weight, TOLERANCE if tolerance is None else tolerance, cost, ipopt_options, lead_in)
    t0, t1, dt = (None if v is None else to_float(v) for v in (t0, t1, dt))  # np.float32(0.8) is 0.8
    _check_model_options(model, cost, state_floors, formulation, initial_activation, max_iterations, tolerance,
                         ipopt_options, native, verbose, closure, slack_rounding=slack_rounding, tendons=tendons,
                         lead_in=lead_in, moment_ratios=moment_ratios, switch_width=switch_width)
    _check_curves(curves, model, slack_rounding, tendons)
    lead_in = 0.0 if lead_in is None else to_float(lead_in)
    max_iterations = MAX_ITERATIONS if max_iterations is None else max_iterations
    tolerance = TOLERANCE if tolerance is None else tolerance
    if model in ("so", "opensim"):
        paper_tendons_only(tendons, "static optimization puts every muscle on a rigid tendon" if model == "so" else
                           CLASSES_KEEP_TENDONS)
    tendon_choice(tendons)
    with warnings.catch_warnings():  # reported in SolveResult.unsupported; refused below when selected
        warnings.simplefilter("ignore", UnsupportedMuscles)
        everything = import_model(osim, base, tendons=tendons)
    if native is not None:
        everything.native.update(native)
    unsupported = everything.unsupported
    if muscles:
        refused = [m for m in muscles if m in unsupported]
        if refused:
            raise ParameterError(unsupported_muscle(everything.path, refused[0], unsupported[refused[0]],
                                                    "leave it out of the muscles chosen (--muscles)"))
    elif coordinates is None and unsupported:
        first = next(iter(unsupported))
        raise ParameterError(unsupported_muscle(everything.path, first, unsupported[first],
                                                "every muscle is solved by default; choose the muscles (--muscles) "
                                                "or the coordinates (--coordinates) without it"))
    if muscles:
        unknown = [m for m in muscles if m not in everything.muscles]
        if unknown:
            raise ParameterError(f"muscle '{unknown[0]}' is not a supported muscle of model '{everything.path}'")
        if curves == "own":  # before OpenSim's geometry (with the coordinates alone: once the muscles are known)
            compliant_only(everything, muscles, "curves='own' (--curves own)", tendons)
    emg_read = _read_emg(emg, emg_map, everything.muscles, unsupported) if emg is not None else None
    kin = read_storage(kinematics) if kinematics is not None else None
    if kin is not None:
        _check_samples(kin.time, f"kinematics file '{kin.path}'")
    if geometry is not None:
        _check_samples(geometry.time, f"the geometry from {geometry.source}")
    kin_pieces = [(f"kinematics file '{kin.path}'", kin.time)] if kin is not None else []
    if external_loads is not None:  # checked (loads file, its data, bodies, times) before any OpenSim work
        _checked_window(kin_pieces, t0, t1, dt, lead_in)  # the window in the motion, before OpenSim's inverse dynamics
        moments = inverse_dynamics(everything.path, kinematics, external_loads, lowpass_hz=id_lowpass,
                                   cache_dir=cache_dir)
    if kinematics is not None and moments is not None and not isinstance(moments, Storage) and \
            Path(moments).is_file() and Path(kinematics).is_file() and Path(moments).samefile(kinematics):
        raise DataError(f"the inverse-dynamics file '{moments}' is the kinematics file; pass OpenSim's "
                        "inverse-dynamics result as the moments (or --external-loads to compute it)")
    moments = moments if isinstance(moments, Storage) else read_storage(moments)
    moments_label = moments.path
    moments_piece = (f"inverse-dynamics file '{moments_label}'" if external_loads is None else moments_label,
                     moments.time)
    if geometry is None:  # the times first: OpenSim's geometry can take minutes
        _checked_window([moments_piece, *kin_pieces], t0, t1, dt, lead_in)
        if kinematics is None:
            raise ParameterError("solve() needs the kinematics (moment arms through OpenSim) or a geometry "
                                 "(geometry_from_storage of MuscleAnalysis files)")
        spanning = [] if muscles else list(unsupported)  # chosen by the coordinates they span: refused if so
        geometry = geometry_from_opensim(everything.path, kinematics, [*everything.muscles, *spanning],
                                         everything.coordinates, cache_dir=cache_dir)
    missing = [m for m in (muscles or ()) if m not in geometry.muscles]
    if missing:
        raise DataError(f"the geometry from {geometry.source} has no muscle '{missing[0]}'")
    foreign = [m for m in geometry.muscles if m not in everything.muscles and m not in unsupported]
    if foreign:
        raise DataError(f"the geometry from {geometry.source} has muscle '{foreign[0]}', which is not a supported "
                        f"muscle of model '{everything.path}'")
    coupled = set(geometry.dependent) | set(everything.dependent)  # MuscleAnalysis files do not say which
    geometry = dataclasses.replace(geometry, dependent=tuple(c for c in geometry.coordinates if c in coupled))
    chosen, balanced, unspanned, left_out = _select(geometry, everything.coordinates, muscles, coordinates)
    refused = [m for m in chosen if m in unsupported]  # spanning a coordinate chosen
    if refused:
        raise ParameterError(unsupported_muscle(everything.path, refused[0], unsupported[refused[0]],
                                                "it spans a coordinate chosen (--coordinates); choose the muscles "
                                                "(--muscles) without it"))
    if model == "opensim":
        without = [m for m in chosen if m not in everything.native]
        if without:
            raise ParameterError(f"muscle '{without[0]}' of model '{everything.path}' is of an OpenSim class "
                                 f"({everything.info.get(without[0], {}).get('class', 'unknown')}) that cafaxc has "
                                 "no model of; solve it with --model cafaxc or leave it out (--muscles)")
        explicit_only = [m for m in chosen if not redundancy.has_implicit_form(everything.native[m])]
        if formulation == "implicit" and explicit_only:
            raise ParameterError(f"'formulation' (--formulation) 'implicit' is not available for muscle "
                                 f"'{explicit_only[0]}': its OpenSim class has a rigid tendon (or no implicit form), "
                                 "whose fibre velocity is the path's; leave --formulation out or choose 'explicit'")
    id_time, id_moments = read_moments(moments, balanced)
    lo, hi = _checked_window([(f"geometry from {geometry.source}", geometry.time), moments_piece, *kin_pieces], t0,
                             t1, dt, lead_in)
    rows = [geometry.muscles.index(m) for m in chosen]
    # a resting fibre outside the usual range is the model's geometry: a warning naming muscle, time and value
    chosen_params = {m: everything.muscles[m] for m in chosen}
    if curves == "own":
        compliant_only(everything, chosen, "curves='own' (--curves own)", tendons)
        own_params = {m: own_curve_parameters(everything, m) for m in chosen}
    chosen_lengths = {m: geometry.lengths[:, r] for m, r in zip(chosen, rows)}
    solved_from = lo - lead_in  # a lead-in's muscles are solved as the window's
    check_paths(chosen_params, geometry.time, chosen_lengths, solved_from, hi, allow_unphysical=allow_unphysical)
    if model in ("cafaxc", "dm"):  # the cross-bridge moments vanish there: the joint solve stalls (measured)
        curve_params = own_params if curves == "own" else chosen_params
        for m, (value, at) in below_overlap(curve_params, geometry.time, chosen_lengths, solved_from, hi).items():
            warnings.warn(f"muscle '{m}': its fibre (tendon at slack) reaches {value:.3g} l_opt at t = {at:.4g} s, "
                          f"below its force-length range ({lowest_active_length(curve_params[m]):.3g} l_opt), where it makes no "
                          f"active force and its cross-bridge moments vanish; the {model} joint solve stalls on such "
                          "a muscle: leave it out (muscles=...) if the solve does not converge", UserWarning,
                          stacklevel=2)
    cols = [geometry.coordinates.index(c) for c in balanced]
    problem = redundancy.JointProblem(
        geometry.time, tuple(chosen), tuple(everything.muscles[m] for m in chosen), geometry.lengths[:, rows],
        geometry.moment_arms[:, rows][:, :, cols], tuple(balanced),
        _moments_at(geometry.time, id_time, id_moments))
    envelopes, mapping = _emg_envelopes(*emg_read, emg, emg_map, chosen, lo, hi) if emg is not None else ({}, {})
    weight = redundancy.RESERVE_WEIGHT if reserve_weight is None else reserve_weight
    start, floors = MOTION_DEFAULTS.get(model, ("steady", False))
    start = "steady" if lead_in else start
    initial_activation = start if initial_activation is None else initial_activation
    state_floors = floors if state_floors is None else state_floors
    if model == "so":
        solution = redundancy.static_optimization(problem, redundancy.node_times(lo, hi, dt), reserve_weight=weight)
    else:
        guess = None
        if model == "opensim" or curves == "own":  # static optimization of the imported MuscleParameters warm-starts
            guess = redundancy.static_optimization(problem, redundancy.node_times(lo, hi, dt), reserve_weight=weight)
            own = tuple(own_params[m] for m in chosen) if curves == "own" else None
            problem = dataclasses.replace(problem, params=own or tuple(everything.native[m] for m in chosen))
            model = f"{model}_own" if curves == "own" else model
        solution = redundancy.solve_joints(problem, model, dt=dt, window=(lo, hi), cost=cost, reserve_weight=weight,
                                           emg=envelopes or None, guess=guess, tolerance=tolerance,
                                           max_iterations=max_iterations, ipopt_options=ipopt_options, verbose=verbose,
                                           state_floors=state_floors, formulation=formulation,
                                           initial_activation=initial_activation, closure=closure,
                                           slack_rounding=slack_rounding, lead_in=lead_in,
                                           moment_ratios=moment_ratios, switch_width=switch_width)
    solution.seconds = time.perf_counter() - clock  # the whole call, for every model (summary.json's "seconds")
    report = {}
    for m, (et, ev) in envelopes.items():
        k = chosen.index(m)
        env = np.interp(solution.t, et, ev)
        u = solution.excitation[:, k]
        defined = varies(env) and varies(u)  # else the correlation and the lag are undefined: None
        delay = excitation_force_delay(solution.t, env, u, min_lag=-MAX_LAG)  # u after the envelope: positive
        report[m] = {"column": mapping[m], "scale": solution.emg_scale.get(m),
                     "correlation": float(np.corrcoef(env, u)[0, 1]) if defined else None,
                     "lag_s": _finite(delay.lag) if defined else None, "lag_reason": delay.lag_reason or None}
    return SolveResult(solution, _absolute(everything.path), _absolute(kinematics), _absolute(moments_label), unspanned,
                       left_out, geometry.dependent, report,
                       {m: np.interp(solution.t, *envelopes[m]) for m in envelopes},
                       "" if external_loads is None else _absolute(external_loads),
                       {c: "N" if moment_column(moments, c).endswith("_force") else "N·m" for c in balanced},
                       dict(unsupported), {} if model == "so" else {"initial_activation": initial_activation,
                                                                   "state_floors": bool(state_floors),
                                                                   "moment_ratios": bool(moment_ratios),
                                                                   "switch_width": float(
                                                                       redundancy.SWITCH_WIDTH if switch_width is None
                                                                       else switch_width)}, curves)
