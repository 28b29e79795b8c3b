"""Every muscle of an OpenSim model over a motion in one call: `run`.

Each muscle has its own sampled excitation (piecewise-linear through the samples, so CMC's steps do not
overshoot, with an integrator step ending at every slope change) and MTU length trajectory (cubic spline, velocity
its derivative). The ODE models run every muscle in one parallel compiled call (`cafaxc.simulate_members`,
each muscle bitwise equal to `cafaxc.simulate` with its inputs); the Huxley model runs one
`cafaxc.simulate` per muscle in a thread pool (the compiled integrators release the GIL).

Simulation time starts at the start of the window (the muscle at rest there, docs/model.md §10: activation states
at the excitation floor, fibre in equilibrium with the first path length); the output keeps the file's times.
"""
from __future__ import annotations

import dataclasses
import math
import os
import threading
from collections.abc import MutableMapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..data import DataError
from ..inputs import LengthTrajectory, Piecewise, Sampled
from ..parameters import ParameterError
from ..settings import DEFAULT_SETTINGS
from .excitations import Excitations, excitations_from
from .rest_fibre import check_paths
from .lengths import MuscleLengths, check_kinematics, lengths_from_opensim, lengths_from_storage
from .classes import MODEL_KINDS, class_models, registered_classes
from .osim import ImportedModel, import_model, paper_tendons_only, tendon_choice
from .storage import Storage, read_storage, write_storage

# output quantity -> (state name per model kind, or a derived column), unit
QUANTITIES = {
    "tendon_force": "N", "fibre_length": "m", "fibre_velocity": "m/s", "activation": "-", "facilitation": "-",
    "Q0": "-", "Q1": "-", "Q2": "-", "excitation": "-", "mtu_length": "m",
}


@dataclass
class OpenSimRun:
    """Per-muscle results on one time grid.

    Attributes
    ----------
    time : ndarray (n,)
        Times in s (the input files' clock).
    model_kind : str
        cafaxc, hill, dm or huxley.
    outputs : dict
        muscle -> {quantity: (n,) array}; quantities: tendon_force (N), fibre_length (m), fibre_velocity (m/s,
        + lengthening; derivative of a cubic spline through the fibre length), activation (a, or calcium c for
        cafaxc), facilitation (r, cafaxc), Q0/Q1/Q2 (cross-bridge moments; not for hill), excitation, mtu_length (m).
    results : dict
        muscle -> the `cafaxc.Result` (its time starts at 0 at ``time[0]``).
    params : dict
        muscle -> the MuscleParameters used.
    """

    time: np.ndarray
    model_kind: str
    outputs: dict
    results: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)

    @property
    def muscles(self):
        return list(self.outputs)

    def forces(self) -> dict:
        """muscle -> tendon force (N)."""
        return {m: o["tendon_force"] for m, o in self.outputs.items()}

    def columns(self, quantities=None) -> dict:
        """``{"muscle|quantity": array}`` (or ``{muscle: tendon force}`` for ``quantities="tendon_force"``)."""
        if quantities == "tendon_force":
            return self.forces()
        wanted = list(QUANTITIES) if quantities is None else list(quantities)
        for q in wanted:
            if q not in QUANTITIES:
                raise ParameterError(f"unknown output quantity '{q}'; choose from: {', '.join(QUANTITIES)}")
        return {f"{m}|{q}": o[q] for m, o in self.outputs.items() for q in wanted if q in o}

    def to_dataframe(self, quantities=None):
        """Wide pandas DataFrame: ``time`` then one column per ``muscle|quantity`` (requires pandas)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("OpenSimRun.to_dataframe needs pandas: pip install pandas") from None
        return pd.DataFrame({"time": self.time, **self.columns(quantities)})

    def to_sto(self, path, quantities="tendon_force", overwrite=False) -> Path:
        """Write an OpenSim storage file (CSV if ``path`` ends in ``.csv``), atomically. Default: tendon forces, one
        column per muscle (like OpenSim's ``Actuation_force.sto``); ``quantities=None``: every quantity as
        ``muscle|quantity`` columns."""
        name = "cafaxc_forces" if quantities == "tendon_force" else "cafaxc_outputs"
        return write_storage(path, self.time, self.columns(quantities), name=name, overwrite=overwrite,
                             comment=f"cafaxc model {self.model_kind}")

    to_csv = to_sto


@dataclass(frozen=True, eq=False)  # eq=False: Sampled's equality and hash (on the checked samples)
class KinkedSamples(Sampled):
    """Piecewise-linear excitation through samples whose slope changes are declared kinks of the input.

    CMC's controls are steps smoothed over a few microseconds; with every slope change a kink the adaptive
    integrator ends a step exactly there (keeping its step size and derivative: u, hence the right-hand side, is
    continuous) instead of rejecting the steps that straddle it. Since every `Sampled` input declares its breaks
    (`cafaxc.inputs.sample_boundaries`), this is `Sampled` with ``kind="linear"`` as its default.
    """

    kind: str = "linear"


def _window(pieces, start, end):
    """Common time window of (label, time array) pieces within [start, end]; one sentence if they do not overlap."""
    lo = max(t[0] for _, t in pieces)
    hi = min(t[-1] for _, t in pieces)
    if not lo < hi:
        spans = "; ".join(f"{label} covers {t[0]:.6g}–{t[-1]:.6g} s" for label, t in pieces)
        raise DataError(f"the time ranges do not overlap: {spans}")
    for name, v in (("start", start), ("end", end)):
        if v is not None and not (isinstance(v, (int, float)) and math.isfinite(v)):
            raise ParameterError(f"'{name}' must be a time in s, got {v!r}")
    t0 = lo if start is None else float(start)
    t1 = hi if end is None else float(end)
    if t0 < lo or t1 > hi or not t0 < t1:
        spans = "; ".join(f"{label} covers {t[0]:.6g}–{t[-1]:.6g} s" for label, t in pieces)
        raise DataError(f"the window {t0:.6g}–{t1:.6g} s is not inside the common time range {lo:.6g}–{hi:.6g} s "
                        f"({spans})")
    return t0, t1


def _crop(time, values, t0, t1, kind):
    """Samples inside [t0, t1] with interpolated end points, times shifted to start at 0.

    ``values`` is (n,) or (n, muscles); returns the times and the values as (n_inside + 2,) or (n_inside + 2,
    muscles) arrays.
    """
    inside = (time > t0) & (time < t1)
    values = np.asarray(values, float)
    if kind == "linear":
        ends = np.array([[np.interp(te, time, column) for column in np.atleast_2d(values.T)] for te in (t0, t1)])
    else:  # not-a-knot cubic through the 8 samples around each end point (the spline's local value)
        from scipy.interpolate import CubicSpline

        ends = []
        for te in (t0, t1):
            k = int(np.searchsorted(time, te))
            lo = max(0, min(k - 4, time.size - 8))
            sl = slice(lo, lo + 8)
            ends.append(CubicSpline(time[sl], values[sl], bc_type="not-a-knot", axis=0)(te) if time.size >= 8
                        else np.array([np.interp(te, time, column) for column in np.atleast_2d(values.T)]))
        ends = np.array(ends)
    ends = ends.reshape((2,) + values.shape[1:])
    t = np.concatenate([[t0], time[inside], [t1]]) - t0
    v = np.concatenate([ends[:1], values[inside], ends[1:]])
    return t, v


def _resolve_model(model, muscles, base, overrides, tendons="file"):
    """(ImportedModel, muscle names): ``model`` imported with ``tendons`` (`import_model`), or an imported model
    whose paper-model tendons ``tendons`` sets unless it is ``"file"`` (then they stay as imported)."""
    tendon_choice(tendons)
    if isinstance(model, ImportedModel):
        if muscles is not None:
            unknown = [m for m in muscles if m not in model.muscles]
            if unknown:
                raise ParameterError(f"muscle '{unknown[0]}' is not in the imported model '{model.path}'")
        if tendons != "file":
            model = dataclasses.replace(model, muscles={m: p.replace(rigid_tendon=tendons == "rigid")
                                                        for m, p in model.muscles.items()})
        return model, list(model.muscles) if muscles is None else list(muscles)
    imported = import_model(model, base, muscles, overrides, tendons)
    return imported, list(imported.muscles)


def compliant_only(imported, names, what, tendons="file"):
    """One sentence if a muscle of ``names`` has a rigid tendon, which ``what`` does not run (``tendons`` as given to
    `run`: "rigid" made it so, else the file or the parameters did)."""
    rigid = [m for m in names if imported.muscles[m].rigid_tendon]
    if rigid and tendons == "rigid":
        raise ParameterError(f"tendons='rigid' (--tendons rigid) makes every tendon rigid, which {what} does not run: "
                             "leave it out or pass tendons='compliant' (--tendons compliant)")
    if rigid:
        raise ParameterError(f"muscle '{rigid[0]}' has a rigid tendon (ignore_tendon_compliance in "
                             f"'{imported.path}'{f' and {len(rigid) - 1} more' if len(rigid) > 1 else ''}), which "
                             f"{what} does not run: pass tendons='compliant' (--tendons compliant)")


def _simulate_one(model_kind, params, exc, mtu, t_out, rtol, atol, settings):
    from ..simulation import simulate

    return simulate(model_kind, params, exc, mtu, t_out=t_out, rtol=rtol, atol=atol, settings=settings,
                    allow_unphysical=True)


def member_inputs(imported, names, exc, paths, t0, t1):
    """The inputs `run` simulates each muscle with: muscle -> (parameters, excitation, MTU path) over the window
    [``t0``, ``t1``] s, time shifted to start at 0, ready for `cafaxc.simulate` or `cafaxc.simulate_members` (so one
    muscle of a run can be simulated alone, or a run timed piece by piece, with exactly the run's inputs).

    Parameters
    ----------
    imported : ImportedModel
        The imported model (`import_model`); its ``muscles`` give the parameters.
    names : sequence of str
        Muscles, each in ``imported``, ``exc`` and ``paths``.
    exc : Excitations
        Excitations (`excitations_from`), linear between samples.
    paths : MuscleLengths
        MTU lengths (m, `lengths_from_storage` / `lengths_from_opensim`), a not-a-knot cubic spline through them.
    t0, t1 : float
        The window, s, inside both inputs' times.

    Returns
    -------
    dict
        muscle -> (`MuscleParameters`, `KinkedSamples` excitation, `LengthTrajectory` MTU path); the excitations' and
        the paths' interpolants each built in one pass over every muscle.
    """
    et, ev = _crop(exc.time, np.column_stack([exc.values[m] for m in names]), t0, t1, "linear")
    lt, lv = _crop(paths.time, np.column_stack([paths.lengths[m] for m in names]), t0, t1, "cubic")
    excitations = KinkedSamples.many(et, ev)
    mtus = LengthTrajectory.many(lt, lv)
    return {m: (imported.muscles[m], e, mtu) for m, e, mtu in zip(names, excitations, mtus)}


def _simulate_all(model_kind, names, jobs, t_out, rtol, atol, workers, settings, initial=None):
    """muscle -> Result: the ODE models in one parallel compiled call per model (``model_kind`` a model name, or
    muscle -> model name), the Huxley model in a thread pool; ``initial`` as in `cafaxc.simulate_members`.

    The runs pass ``allow_unphysical=True``: the paths were checked by `cafaxc.opensim.rest_fibre.check_paths`
    (a resting fibre outside the usual range is the model's geometry: a warning), the excitations lie in [0, 1]
    (`excitations_from`) and the tolerances were checked by `run` with the caller's ``allow_unphysical``.
    """
    if model_kind != "huxley":
        from ..simulation import simulate_members

        kinds = model_kind if isinstance(model_kind, dict) else dict.fromkeys(names, model_kind)
        results = {}
        for kind in dict.fromkeys(kinds.values()):
            group = [m for m in names if kinds[m] == kind]
            runs = simulate_members(kind, [jobs[m] for m in group], labels=[f"muscle '{m}'" for m in group],
                                    t_out=t_out, rtol=rtol, atol=atol, settings=settings, initial=initial,
                                    allow_unphysical=True)
            results.update(zip(group, runs))
        return {m: results[m] for m in names}

    def one(m):
        params, e, mtu = jobs[m]
        try:
            return _simulate_one(model_kind, params, e, mtu, t_out, rtol, atol, settings)
        except ParameterError as err:
            raise ParameterError(f"muscle '{m}': {err}") from None

    if workers > 1 and len(names) > 1:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            return dict(zip(names, pool.map(one, names)))
    return {m: one(m) for m in names}


# the element curves of `run` and `cafaxc.opensim.solve` (``curves``): cafaxc's, or each muscle's own OpenSim curves
CURVES = ("cafaxc", "own")


def run(model, kinematics=None, excitations=None, model_kind="cafaxc", muscles=None, start=None, end=None, *,
        lengths=None, base="human-quadriceps", overrides=None, rtol=1e-6, atol=1e-9, workers=None,
        cache_dir=None, settings=DEFAULT_SETTINGS, curves="cafaxc", tendons="file",
        allow_unphysical=False) -> OpenSimRun:
    """Simulate every (or the chosen) muscle of an OpenSim model over a motion.

    Parameters
    ----------
    model : path-like or ImportedModel
        ``.osim`` file (imported with ``base``/``overrides``) or the result of `import_model`.
    kinematics : path-like or Storage, optional
        Coordinates (``.mot``/``.sto``, degrees or radians as the header says). Checked against the model's
        coordinates (errors for foreign or missing columns, a warning for values outside a coordinate's range);
        with ``lengths`` None, the path lengths come from it through OpenSim (child process, cached).
    excitations : path-like, Storage or Excitations
        OpenSim controls ``*_controls.sto`` or CSV, columns by muscle name, values in [0, 1]; others ignored.
    model_kind : {"cafaxc", "hill", "dm", "huxley", "opensim"} or the name of an OpenSim class model
        ``"opensim"``: every muscle with the cafaxc model of its own OpenSim class (`cafaxc.opensim.classes`, e.g.
        ``"millard2012"`` for Millard2012EquilibriumMuscle) and its own parameter set (``ImportedModel.native``);
        a class model's name: that model for every muscle (each must be of its class).
    muscles : sequence of str, optional
        Default: every muscle of the model.
    start, end : float, optional
        Window in s (default: the common range of the inputs).
    lengths : path-like, Storage or MuscleLengths, optional
        MuscleAnalysis ``*_Length.sto``: path lengths without OpenSim.
    rtol, atol : float
        Integrator tolerances. ``workers``: threads of the Huxley model's pool (default: the number of CPUs; the
        ODE models run in numba's thread pool).
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings of every muscle's run (`cafaxc.NumericalSettings`).
    curves : {"cafaxc", "own"}, default "cafaxc"
        Element curves of the ``cafaxc`` and ``hill`` kinds: ``"cafaxc"`` the paper's (docs/model.md §2, with the
        imported parameters); ``"own"`` the muscle's own OpenSim curves (active force–length, passive, tendon)
        and cross-bridge rates fitted to its own force–velocity curve (models ``cafaxc_own``, ``hill_own``;
        docs/guide/opensim.md).
    tendons : {"file", "compliant", "rigid"}, default "file"
        The tendons of the paper's models (`import_model`): each muscle's ``ignore_tendon_compliance`` (for an
        `ImportedModel`: as imported), or every one compliant or rigid. The Huxley kind and the own curves run
        compliant tendons only (a rigid one is one sentence); OpenSim's classes keep the file's.
    allow_unphysical : bool, default False
        A muscle whose resting fibre (MTU length minus tendon slack length) leaves [0.5, 2] ℓ_opt in the window
        runs either way (OpenSim runs it); False warns, naming the muscle, the time and the value
        (`cafaxc.opensim.rest_fibre.check_paths`); True also accepts an ``rtol`` looser than
        `cafaxc.validation.MAX_RTOL`. An MTU not longer than its tendon slack length at the start is an error.
    """
    from ..simulation import _solver_settings

    kinds = (*MODEL_KINDS, *class_models())
    if model_kind not in kinds:
        raise ParameterError(f"model_kind must be one of {', '.join(kinds)}, got {model_kind!r}")
    if curves not in CURVES:
        raise ParameterError(f"'curves' must be 'cafaxc' or 'own', got {curves!r}")
    if curves == "own" and model_kind not in ("cafaxc", "hill"):
        raise ParameterError(f"curves='own' applies to the cafaxc and hill kinds, not {model_kind!r}")
    if excitations is None:
        raise ParameterError("run() needs excitations (an OpenSim controls .sto, a CSV or an Excitations object)")
    _solver_settings(rtol, atol, None, 2_000_000, allow_unphysical)
    if isinstance(muscles, str):
        muscles = [s.strip() for s in muscles.split(",") if s.strip()]
    if model_kind == "opensim":
        paper_tendons_only(tendons)
    imported, names = _resolve_model(model, muscles, base, overrides, tendons)
    if model_kind == "huxley" or curves == "own":
        compliant_only(imported, names, "the Huxley distribution" if model_kind == "huxley" else "curves='own'",
                        tendons)
    exc = excitations_from(excitations, names)
    kin = None
    if kinematics is not None:
        kin = kinematics if isinstance(kinematics, Storage) else read_storage(kinematics)
        check_kinematics(kin, imported.coordinates, imported.path)
    if lengths is not None:
        paths = lengths if isinstance(lengths, MuscleLengths) else lengths_from_storage(lengths, names)
        missing = [m for m in names if m not in paths.lengths]
        if missing:
            raise DataError(f"the lengths from '{paths.source}' have no muscle '{missing[0]}'")
    elif kin is None:
        raise ParameterError("run() needs kinematics (coordinates, lengths through OpenSim) or lengths "
                             "(a MuscleAnalysis *_Length.sto)")
    else:
        if not kin.path:
            raise ParameterError("lengths through OpenSim need the kinematics as a file path")
        paths = lengths_from_opensim(imported.path, kin.path, names, imported.coordinates, cache_dir=cache_dir)
    pieces = [(f"excitation file '{exc.source}'", exc.time), (f"lengths '{paths.source}'", paths.time)]
    if kin is not None:
        pieces.append((f"kinematics file '{kin.path}'", kin.time))
    t0, t1 = _window(pieces, start, end)
    check_paths({m: imported.muscles[m] for m in names}, paths.time, paths.lengths, t0, t1,
                allow_unphysical=allow_unphysical)
    inside = (exc.time > t0) & (exc.time < t1)
    t_abs = np.concatenate([[t0], exc.time[inside], [t1]])
    t_out = t_abs - t0
    jobs = member_inputs(imported, names, exc, paths, t0, t1)
    kind, initial = model_kind, None
    if model_kind == "opensim" or model_kind in class_models():
        # OpenSim's start: each class model in its equilibrium at the first excitation (not at rest)
        kind, initial = _class_kinds(imported, names, model_kind), "excitation"
        jobs = {m: (imported.native[m], e, mtu) for m, (_, e, mtu) in jobs.items()}
    elif curves == "own":
        kind = f"{model_kind}_own"
        jobs = {m: (own_curve_parameters(imported, m), e, mtu) for m, (_, e, mtu) in jobs.items()}
    results = _simulate_all(kind, names, jobs, t_out, rtol, atol, workers or os.cpu_count() or 1, settings,
                            initial)
    return OpenSimRun(t_abs, model_kind, _outputs(results), results, {m: jobs[m][0] for m in names})


def own_curve_parameters(imported, muscle):
    """The ``cafaxc_own``/``hill_own`` parameters (`cafaxc.models.own_curves.OwnCurveParameters`) of a muscle of
    the `ImportedModel` ``imported`` (its class's ``own_curves``); one sentence if its class has none."""
    cls = imported.info.get(muscle, {}).get("class", "")
    entry = registered_classes().get(cls)
    if entry is None or entry.own_curves is None or muscle not in imported.native:
        raise ParameterError(f"muscle '{muscle}' is a {cls or 'muscle of unknown class'}, whose own curves cafaxc "
                             "cannot use yet; run it with curves='cafaxc'")
    return entry.own_curves(imported.muscles[muscle], imported.native[muscle])


def _class_kinds(imported, names, model_kind):
    """muscle -> the cafaxc model of its OpenSim class (``model_kind`` "opensim"), or ``model_kind`` for every muscle
    after checking that each is of that model's class; one sentence for a muscle whose class has no model."""
    classes = registered_classes()
    kinds = {}
    for m in names:
        cls = imported.info.get(m, {}).get("class", "")
        entry = classes.get(cls)
        if entry is None or m not in imported.native:
            have = ", ".join(f"{e.name} ({e.model})" for e in classes.values()) or "none"
            raise ParameterError(f"muscle '{m}' is a {cls or 'muscle of unknown class'}, which has no cafaxc model of "
                                 f"its own OpenSim class; classes with one: {have}")
        if model_kind != "opensim" and entry.model != model_kind:
            raise ParameterError(f"muscle '{m}' is a {cls}, not a muscle of model '{model_kind}'; use "
                                 f"model_kind='opensim' to run each muscle with its own class")
        kinds[m] = entry.model
    return kinds


class _FibreVelocities:
    """dℓ_M/dt (m/s) of every muscle of a run at the output times: the derivative of one not-a-knot cubic spline
    through all the fibre lengths, computed on first use (by any muscle's `MuscleOutputs`).

    The fibre lengths (m) are copied here, so a caller changing an output array in place (say to mm) before the
    first read does not change the velocities.
    """

    def __init__(self, t, fibre_lengths):
        self._t, self._fibre_lengths = t.copy(), np.column_stack(fibre_lengths)
        self._table = None
        self._lock = threading.Lock()

    def column(self, i):
        with self._lock:
            if self._table is None:
                from scipy.interpolate import CubicSpline

                self._table = CubicSpline(self._t, self._fibre_lengths, bc_type="not-a-knot", axis=0)(self._t, 1)
        return self._table[:, i]

    def __getstate__(self):  # a copy or a pickle (of an OpenSimRun, its outputs) gets a lock of its own
        return {k: v for k, v in self.__dict__.items() if k != "_lock"}

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._lock = threading.Lock()


class MuscleOutputs(MutableMapping):
    """One muscle's outputs of an `OpenSimRun`, quantity -> (n,) array (a dict-like mapping).

    ``fibre_velocity`` (m/s) is computed on first read (for every muscle of the run at once: one spline through
    the fibre lengths of the run); every other quantity is there from the start. Entries can be replaced or
    removed like a dict's (``o["tendon_force"] /= body_weight`` works), and ``in`` does not compute anything.
    """

    def __init__(self, columns, velocities, index):
        self._columns, self._velocities, self._index = columns, velocities, index

    def __getitem__(self, quantity):
        value = self._columns[quantity]
        if value is None:  # the fibre velocity, not computed yet
            value = self._columns[quantity] = self._velocities.column(self._index)
        return value

    def __setitem__(self, quantity, value):
        self._columns[quantity] = value

    def __delitem__(self, quantity):
        del self._columns[quantity]

    def __contains__(self, quantity):
        return quantity in self._columns

    def __iter__(self):
        return iter(self._columns)

    def __len__(self):
        return len(self._columns)

    def __repr__(self):
        return f"MuscleOutputs({', '.join(self._columns)})"


def _outputs(results, model_kind=None):
    """muscle -> `MuscleOutputs`; the fibre velocities (on first access) from one not-a-knot spline through every
    fibre length. Activation is the first excitation-driven state of each muscle's model (a, or calcium c), whatever
    ``model_kind`` (kept for callers that pass it)."""
    names = list(results)
    velocities = _FibreVelocities(results[names[0]].t, [results[m]["l_ce"] for m in names])
    outputs = {}
    for i, m in enumerate(names):
        r = results[m]
        states = r.states
        out = {"tendon_force": r.F_se, "fibre_length": r["l_ce"], "fibre_velocity": None,
               "activation": r["c"] if "c" in states else r["a"]}
        if "r" in states:
            out["facilitation"] = r["r"]
        if "Q0" in states:
            out.update(Q0=r["Q0"], Q1=r["Q1"], Q2=r["Q2"])
        out.update(excitation=r.u, mtu_length=r.l_mt)
        outputs[m] = MuscleOutputs(out, velocities, i)
    return outputs
