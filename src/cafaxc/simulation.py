"""``simulate`` and ``simulate_batch``: parameters + inputs + model → engine → `Result`."""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .engines.kernel_io import KernelInputs, RunTables
from .engines.problem import EngineInput
from .engines.status import IntegrationError, describe
from .inputs import (Constant, FixedAngle, FunctionOfTime, LengthTrajectory, Piecewise, Sampled, Segment, Step,
                     consecutive_rows, check_levels, check_start_length, excitation_from, mtu_from)
from .models import get_model
from .models import layout
from .models.initial import mtu_length_at
from .models.options import ModelOptions
from .parameters import SWITCH_FIELDS, ParameterError
from .result import BatchResult
from .settings import DEFAULT_SETTINGS, NumericalSettings, check_settings, setting_names
from .validation import MAX_OUTPUT_SAMPLES, MAX_RTOL, integer, number


def _pack(params, options, model, settings):
    return model.pack(params, options, settings)


MEMO_SAMPLES = 20_000
STARTS = ("rest", "excitation")  # the named starts of `simulate` (``initial``)
"""Largest output grid (samples) whose set-up `simulate` memoises: the memo holds at most 64 set-ups."""


@lru_cache(maxsize=64, typed=True)  # typed: True and 1 (or 1.0) are different keys, so validation is not skipped
def _cached(build, *key):
    """Memoise pure set-up steps on hashable (frozen) inputs; the arrays returned are never mutated."""
    return build(*key)


def _memo(build, *key):
    try:
        return _cached(build, *key)
    except TypeError:  # an input holding arrays (unhashable): build without the memo
        return build(*key)


def _pieces(spec, *args):
    """``spec.piecewise(*args)``: sampled inputs keep their own pieces (built once per object, so their samples are
    never hashed); the other inputs' pieces go through the set-up memo."""
    if isinstance(spec, (Sampled, LengthTrajectory)):
        return spec.piecewise(*args)
    return _memo(type(spec).piecewise, spec, *args)


def _uniform_grid(duration, dt):
    n = int(round(duration / dt))
    return np.linspace(0.0, n * dt, n + 1) if abs(n * dt - duration) < 1e-9 * duration else np.append(
        np.arange(0.0, duration, dt), duration)


def _time_grid(duration, dt, t_out):
    """The output times: ``t_out`` checked, or the uniform grid 0, dt, …, duration; at most MAX_OUTPUT_SAMPLES."""
    if t_out is not None:
        try:
            t_out = np.asarray(t_out, float)
        except (TypeError, ValueError):
            raise ParameterError("'t_out' must be a 1-D array of times in seconds") from None
        if t_out.size > MAX_OUTPUT_SAMPLES:
            raise ParameterError(f"'t_out' holds {t_out.size:,} times; the limit is {MAX_OUTPUT_SAMPLES:,} "
                                 "(cafaxc.validation.MAX_OUTPUT_SAMPLES)")
        if t_out.ndim != 1 or t_out.size == 0 or not np.all(np.isfinite(t_out)) or np.any(np.diff(t_out) < 0):
            raise ParameterError("'t_out' must be a non-empty, non-decreasing 1-D array of finite times")
        if t_out[0] < 0:
            raise ParameterError("'t_out' must start at or after 0")
        return t_out
    duration = number("'duration'", duration, positive=True, what="positive number of seconds")
    dt = number("'dt'", dt, positive=True, what="positive number of seconds")
    samples = duration / dt + 1.0
    if not samples <= MAX_OUTPUT_SAMPLES:
        raise ParameterError(f"'duration' {duration:g} s with 'dt' {dt:g} s gives {samples:.3g} output times; the "
                             f"limit is {MAX_OUTPUT_SAMPLES:,} (cafaxc.validation.MAX_OUTPUT_SAMPLES): choose a larger "
                             "'dt' or a shorter 'duration'")
    return _uniform_grid(duration, dt) if duration / dt > MEMO_SAMPLES else _memo(_uniform_grid, duration, dt)


_ACTIVATION_STATES = ("a", "c", "r")  # fractions in [0, 1] (§3)
_LENGTH_STATES = ("l_ce", "l_mt")  # lengths in m, positive


def _initial_value(name, value, allow_unphysical):
    """An initial-state override as a float; activation-like states in [0, 1] and lengths > 0 unless allowed."""
    v = number(f"initial state '{name}'", value)
    if allow_unphysical:
        return v
    advice = "pass allow_unphysical=True to use it anyway"
    if name in _LENGTH_STATES and not v > 0:
        raise ParameterError(f"initial state '{name}' is a length in m and must be positive, got {value!r}; {advice}")
    if name in _ACTIVATION_STATES and not 0.0 <= v <= 1.0:
        raise ParameterError(f"initial state '{name}' is a fraction and must lie in [0, 1], got {value!r}; {advice}")
    return v


def _solver_settings(rtol, atol, max_step, max_steps, allow_unphysical):
    """(rtol, atol, largest step in s, step budget) checked for every engine before any work (memoised: a
    refused value raises every time, an accepted one is the same tuple)."""
    return _memo(_checked_solver_settings, rtol, atol, max_step, max_steps, allow_unphysical)


def _checked_solver_settings(rtol, atol, max_step, max_steps, allow_unphysical):
    rtol = number("'rtol'", rtol, positive=True, what="positive number")
    atol = number("'atol'", atol, positive=True, what="positive number")
    if rtol > MAX_RTOL and not allow_unphysical:
        raise ParameterError(f"'rtol' {rtol:g} is looser than {MAX_RTOL:g} (cafaxc.validation.MAX_RTOL), where the "
                             "step control no longer bounds the force error; pass allow_unphysical=True to use it anyway")
    h_max = math.inf if max_step is None else number("'max_step'", max_step, positive=True, allow_inf=True,
                                                     what="positive number of seconds (or None)")
    steps = integer("'max_steps'", max_steps, minimum=1)
    return rtol, atol, h_max, steps


class _FunctionPiecewise:
    """Stands in for the excitation polynomial of a callable excitation when tabulating ``Result.u``."""

    def __init__(self, function):
        self.function = function

    def __call__(self, t):
        return np.array([self.function(float(ti)) for ti in np.atleast_1d(t)])


def _segments(u_pp, m_pp, t_end):
    """Segment boundaries (s) and, per boundary, whether the right-hand side is continuous across it.

    Excitation jumps and every break of the MTU path's slope (v_MT enters the right-hand side) are restarts; an
    excitation kink (u continuous, only its slope jumps) and a join of the excitation (a spline's knot: value and
    slope continuous) are smooth boundaries. No step crosses either kind. The joins of a sampled MTU path are not
    boundaries: its length and velocity enter the right-hand side continuously (no state is driven by it the way
    a brief pulse drives calcium), the error control resolves them, and ending a step at each of the 4416 knots of
    the OpenSim walk's paths costs run time for an error change below the tolerance (measured: docs/design.md §2).
    """
    jumps = [t for t in (*u_pp.discontinuities, *m_pp.discontinuities, *m_pp.kinks) if 0.0 < t < t_end]
    parts = [times for times in (u_pp.kinks, u_pp.joins) if len(times)]
    if not parts:
        segments = np.array(sorted({0.0, t_end, *jumps}))
        return segments, np.zeros(segments.size, np.bool_)
    ends = np.asarray(parts[0], float) if len(parts) == 1 else np.concatenate([np.asarray(p, float) for p in parts])
    ends = ends[(ends > 0.0) & (ends < t_end)]
    if not jumps and len(parts) == 1 and np.all(np.diff(ends) > 0):  # one increasing set and nothing else: no sort
        segments = np.concatenate([[0.0], ends, [t_end]])
        smooth = np.ones(segments.size, np.bool_)
        smooth[0] = smooth[-1] = False
    else:
        segments = np.unique(np.concatenate([[0.0, t_end], jumps, ends]))
        smooth = np.isin(segments, ends) & ~np.isin(segments, jumps)
    return _without_close_smooth(segments, smooth)


CLOSE_BOUNDARY = 1e-12
"""Relative gap (of max(1, t) s) below which a smooth boundary next to another boundary is dropped: the integrator
cannot take a step that short (its floor is 1e-14 max(1, |t|) s), and the continuous right-hand side over it
cannot matter (sample times that round to just before the end of a run, an excitation kink at a path break)."""


def _without_close_smooth(segments, smooth):
    """``segments``, ``smooth`` without the smooth boundaries closer than CLOSE_BOUNDARY to a neighbour: of two
    boundaries that close the later goes if it is smooth (and not the end), else the earlier if it is smooth."""
    while True:
        close = np.diff(segments) < CLOSE_BOUNDARY * np.maximum(1.0, np.abs(segments[1:]))
        if not close.any():
            return segments, smooth
        pairs = np.flatnonzero(close)  # boundaries pairs[i] and pairs[i] + 1 are too close
        later = pairs + 1
        drop = np.where(smooth[later] & (later < segments.size - 1), later, pairs)
        drop = drop[smooth[drop] & (drop > 0)]
        if drop.size == 0:  # two restarts (or the start and the end) that close: the integrator reports it
            return segments, smooth
        keep = np.ones(segments.size, np.bool_)
        keep[drop] = False
        segments, smooth = segments[keep], smooth[keep]


def prepare(model, params, excitation, mtu=None, duration=0.3, dt=0.001, t_out=None, options=None, initial=None,
            allow_unphysical=False, settings=DEFAULT_SETTINGS):
    """Resolve and validate one run into the `EngineInput` every engine takes.

    Arguments as `simulate` (``excitation`` must be an excitation object, a number or samples; a
    `FunctionOfTime` is substituted by `simulate`). Every check happens here, before
    any integration.
    """
    model = get_model(model)
    params = model.resolve(params)
    settings = check_settings(settings)
    options = ModelOptions() if options is None else options
    if not isinstance(options, ModelOptions):
        raise ParameterError(f"'options' must be a cafaxc.ModelOptions, got {type(options).__name__}")
    if options.pe_smoothing != 0.0:  # the initial equilibrium (§10) is solved with the exact element
        raise ParameterError(f"ModelOptions.pe_smoothing = {options.pe_smoothing:g} rounds the PE slack kink for the "
                             "collocation only (track_force); a simulation uses the exact element: leave it 0")
    if initial is not None and not isinstance(initial, Mapping) and not (
            isinstance(initial, str) and initial in STARTS):
        raise ParameterError(f"'initial' must be a mapping of state name to value, e.g. {{'c': 0.5}}, or one of "
                             f"{', '.join(map(repr, STARTS))}, got {initial!r}")
    if initial == "excitation" and model.muscle_class is None:
        raise ParameterError(f"initial='excitation' starts a model of an OpenSim muscle class from its equilibrium "
                             f"at the first excitation; model '{model.name}' starts at rest (docs/model.md §10): "
                             "leave 'initial' None")
    excitation = excitation_from(excitation)
    mtu = mtu_from(mtu)
    t_out = _time_grid(duration, dt, t_out)
    t_end = float(t_out[-1])
    if t_end <= 0:
        raise ParameterError("the simulated time span must be positive")
    u_pp = _pieces(excitation, t_end)
    if not np.all(np.isfinite(u_pp.coefficients)):
        raise ParameterError("excitation contains NaN or infinite values; expected finite numbers")
    if not allow_unphysical:
        check_levels(u_pp, t_end)
    segment = isinstance(mtu, Segment)
    if segment and model.muscle_class is not None:
        raise ParameterError(f"model '{model.name}' runs on a prescribed MTU path (a joint angle, Ramp or "
                             "LengthTrajectory), not on a moving Segment")
    rigid = model.muscle_class is None and params.rigid_tendon
    if rigid and (segment or model.distribution):
        raise ParameterError(f"parameter set '{params.name}' has a rigid tendon (rigid_tendon = true), which model "
                             f"'{model.name}' runs only on a prescribed MTU path"
                             + (" and not as the Huxley distribution" if model.distribution else
                                ", not on a moving Segment"))
    p = params
    if segment:
        l_mt_start = mtu_length_at(p, mtu.start_angle(p))
        m_pp = FixedAngle(0.0).piecewise(p, t_end)
        seg_vec = mtu.vector()
    else:
        m_pp = _pieces(mtu, p, t_end)
        l_mt_start = float(m_pp(0.0))
        seg_vec = np.zeros(3)
    if not allow_unphysical:
        check_start_length(p, l_mt_start, mtu.start_angle(p))
    if rigid:
        _check_rigid_path(p, m_pp, t_out)
    inputs = KernelInputs(u_pp.breaks, u_pp.coefficients, m_pp.breaks, m_pp.coefficients, seg_vec)
    packed = _memo(_pack, p, options, model, settings)
    if model.muscle_class is None:
        x0 = model.rest_state(p, packed, l_mt_start, settings)
    else:  # a muscle class starts in its equilibrium with the path's velocity, at rest or at the first excitation
        v_mt0 = float(m_pp.coefficients[0, 1]) if not segment else 0.0
        u0 = model.muscle_class.start_excitation(packed, settings, initial, float(u_pp(0.0)))
        if model.muscle_class.compiled_rest is not None:
            x0 = [float(v) for v in _compiled().rest_entry(model)(packed, l_mt_start, v_mt0, u0)]
        else:
            x0 = model.rest_state(p, packed, l_mt_start, settings, v_mt0, u0)
    state_names = list(model.state_names)
    state_units = list(model.state_units)
    if segment:
        x0 += [math.radians(mtu.start_angle(p)), math.radians(mtu.angular_velocity)]
        state_names += ["phi", "omega"]
        state_units += ["rad", "rad/s"]
    for name, value in (initial if isinstance(initial, Mapping) else {}).items():
        if name not in state_names:
            raise ParameterError(f"initial state '{name}' is not a state of model '{model.name}'; "
                                 f"states: {', '.join(state_names)}")
        x0[state_names.index(name)] = _initial_value(name, value, allow_unphysical)
    segments, smooth = _segments(u_pp, m_pp, t_end)
    return EngineInput(model, params, options, packed, np.array(x0, float), t_out, segments, smooth, inputs, u_pp, m_pp,
                       segment, tuple(state_names), tuple(state_units), settings)


_COMPILED = []


def _compiled():
    """`cafaxc.engines.compiled`, imported on first use (its import hashes the package sources for the compile cache);
    kept here so that `simulate` runs no import statement per call (its cost: README, speed)."""
    if not _COMPILED:
        from .engines import compiled

        _COMPILED.append(compiled)
    return _COMPILED[0]


def _prepare_for(_identity, *args):
    return prepare(*args)


def _prepared(model, params, excitation, mtu, duration, dt, *rest):
    """`prepare` memoised on hashable arguments; keyed on the parameter object's identity too, so a Result's
    ``params`` is the caller's object. A preset name is resolved first (a replaced entry of `PRESETS` is a new key).
    Long output grids are not memoised. The `EngineInput` returned is shared and never mutated."""
    if isinstance(params, str):
        params = get_model(model).resolve(params)
    args = (model, params, excitation, mtu, duration, dt, *rest)
    try:
        long_grid = float(duration) / float(dt) > MEMO_SAMPLES
    except (TypeError, ValueError, ZeroDivisionError):
        long_grid = False  # prepare refuses it with its own sentence
    if long_grid:
        return prepare(*args)
    return _memo(_prepare_for, id(params), *args)


def simulate(model="cafaxc", params="human-quadriceps", excitation=None, mtu=None, *, duration=0.3, dt=0.001,
             t_out=None, options=None, initial=None, rtol=1e-6, atol=1e-9, max_step=None, max_steps=2_000_000,
             huxley_step=5e-5, engine="numba", allow_unphysical=False, settings=DEFAULT_SETTINGS):
    """Simulate one model run from its resting equilibrium (docs/model.md §9–§11).

    Parameters
    ----------
    model : str or Model
        ``"cafaxc"``, ``"hill"``, ``"dm"``, ``"cafac"``, ``"huxley"``, or a `Model` object.
    params : str or MuscleParameters
        A preset name (see `cafaxc.PRESETS`) or a parameter set (SI units).
    excitation : excitation object, float or (times, values), optional
        Neural excitation u(t), dimensionless in [0, 1]: `Step`, `Pulse`, `PulseTrain`, `Constant`, `Sampled`,
        `FunctionOfTime` (``engine="scipy"`` only); a number is a constant; ``(times, values)`` in (s, –) is a
        cubic spline. Default: a unit step from t = 0 (tetanus).
    mtu : float or MTU path object, optional
        Joint angle in degrees (isometric muscle–tendon unit), or `FixedAngle`, `Ramp`, `LengthTrajectory`,
        `Segment`. Default: the preset's default angle (`cafaxc.presets.default_angle`: 90°, mouse-edl 120°).
    duration : float, default 0.3
        Simulated time, s (ignored when ``t_out`` is given).
    dt : float, default 0.001
        Output interval, s; outputs are at 0, dt, 2 dt, ..., duration.
    t_out : array_like, optional
        Output times, s, non-decreasing, starting at or after 0 (overrides ``duration`` and ``dt``).
    options : ModelOptions, optional
        Model switches (optimum flag, no-tendon variant, maximal stimulation, Hill eccentric guard, smooth
        time-constant switch). Default: ``ModelOptions()``.
    initial : dict of str to float, or {"rest", "excitation"}, optional
        Initial values overriding the resting state, by state name (units as in ``Result.units``). None or
        ``"rest"``: every model starts at rest (docs/model.md §10; a model of an OpenSim muscle class with its
        activation at the class's resting value, its fibre in equilibrium there). ``"excitation"``: a muscle
        class model starts as OpenSim starts its muscles, in its equilibrium at the first excitation (what
        `cafaxc.opensim.run` uses; refused for the other models).
    rtol, atol : float, default 1e-6 and 1e-9
        Relative and absolute error tolerances of the adaptive Dormand–Prince 5(4) integrator (atol in the
        units of each state).
    max_step : float, optional
        Largest integrator step, s (default: unlimited).
    max_steps : int, default 2_000_000
        Largest number of integrator steps before `IntegrationError`.
    huxley_step : float, default 5e-5
        Fixed step of the Huxley model's scheme along the strain characteristics, s (docs/model.md §9.4).
    engine : {"numba", "scipy"}, default "numba"
        ``"numba"``: the compiled DP5(4) integrator, restarted exactly at every input discontinuity.
        ``"scipy"``: the same equations integrated by SciPy's DOP853, stepped to every output time (no
        interpolation) with the same relaxation step cap; the only engine that runs a Python-callable excitation.
    allow_unphysical : bool, default False
        Run inputs that are not physical instead of refusing them: excitation levels outside [0, 1], a start
        joint angle or MTU length outside the parameter set's range (`cafaxc.inputs.angle_range`), initial
        activations outside [0, 1] or non-positive lengths, and ``rtol`` above 1e-2 (`cafaxc.validation.MAX_RTOL`).
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings: the excitation floor ``u_min`` and the Huxley strain grid (`cafaxc.NumericalSettings`).

    Returns
    -------
    Result
        Time (s), excitation, every state by name, the forces ``F_se``, ``F_pe``, ``F_ce`` (N), the MTU length
        (m), the force-equilibrium residual (N) and the solver statistics.

    Raises
    ------
    ParameterError
        If an argument is invalid (the message names it); raised before any integration.
    IntegrationError
        If the integrator cannot continue (the message gives the time and the state).

    Examples
    --------
    >>> import cafaxc
    >>> tet = cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Step())
    >>> tw = cafaxc.simulate("hill", "mouse-edl", cafaxc.Pulse(), duration=0.1)
    """
    if engine not in ("numba", "scipy"):
        raise ParameterError(f"'engine' must be 'numba' or 'scipy', got {engine!r}")
    function = excitation if isinstance(excitation, FunctionOfTime) else None
    if function is not None and engine != "scipy":
        raise ParameterError("a FunctionOfTime excitation runs on the SciPy engine: pass engine='scipy'")
    rtol, atol, h_max, max_steps = _solver_settings(rtol, atol, max_step, max_steps, allow_unphysical)
    setup = _prepared(model, params, Constant(0.0) if function else (excitation if excitation is not None else Step()),
                      mtu, duration, dt, t_out, options, initial, allow_unphysical, settings)
    if function is not None:
        setup = dataclasses.replace(setup, excitation=_FunctionPiecewise(function))
        if not allow_unphysical:  # a callable is checked where it is tabulated, before integrating
            u = setup.excitation(setup.t_out)
            check_levels(Piecewise(setup.t_out, np.column_stack([u, np.zeros((u.size, 3))])), setup.t_end)
    if engine == "scipy":
        if setup.model.distribution:
            raise ParameterError("the full Huxley model runs on its own engine, not engine='scipy'")
        from .engines.scipy_engine import run_scipy

        return run_scipy(setup, rtol=rtol, atol=atol, max_step=h_max, function=function)
    if setup.model.distribution:
        from .engines.huxley import run_huxley

        return run_huxley(setup, huxley_step)
    run = _compiled().entries(setup.model, setup.segment).simulate
    n_t = setup.t_out.size
    x_out = np.full((n_t, setup.x0.size), np.nan)
    stats = np.zeros(3, np.int64)
    l_mt = np.empty(n_t) if setup.segment else setup.l_mt(None)  # the entry fills a moving segment's
    forces = np.empty((n_t, 3))
    end = run(setup.x0, setup.t_out, setup.segments, setup.smooth, setup.p, setup.inputs, rtol, atol, h_max,
              max_steps, x_out, stats, RunTables(l_mt, forces))
    if end.status != 0:
        raise setup.failure(end.status, end.t, end.x)
    return setup.result(x_out, {"steps": int(stats[0]), "rejected": int(stats[1]), "rhs_evaluations": int(stats[2]),
                                "engine": "numba-dopri5", "status": 0, "failure": ""}, l_mt=l_mt, forces=forces)


# Fields that enter the compiled parameter vector directly: varying them changes neither derived quantities
# (σ, Q̂, γ), the MTU path nor the initial equilibrium, so a batch can vary them without re-solving §10 per member.
_DIRECT_FIELDS = {
    "tau_act": layout.TAU_ACT, "tau_deact": layout.TAU_DEACT, "tau_fac": layout.TAU_FAC, "tau_def": layout.TAU_DEF,
    "v_max": layout.V_MAX, "hill_curvature": layout.HILL_CURVATURE, "hill_asymptote": layout.HILL_ASYMPTOTE,
    "hill_slope_factor": layout.HILL_SLOPE, "mu": layout.MU,
}


class _VariedParams(Sequence):
    """Per-member parameter sets of a ``vary`` batch over direct fields, built (and validated) when asked for."""

    def __init__(self, base, columns):
        self._base, self._columns = base, columns
        self._size = next(iter(columns.values())).size

    def __len__(self):
        return self._size

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[k] for k in range(*i.indices(self._size))]
        return self._base.replace(**{k: float(v[i]) for k, v in self._columns.items()})


def _blank_failures(x_out, status, t_fail, failures, model_name, label):
    """Raise on the first failed member (``failures="raise"``), else set the failed members' rows of ``x_out`` to
    NaN: a failed member's partial trajectory is not a result. ``label(i)`` names member i in the message."""
    bad = np.flatnonzero(status)
    if bad.size and failures == "raise":
        i = int(bad[0])
        raise IntegrationError(f"{label(i)} of model '{model_name}' failed at t = {t_fail[i]:.6g} s "
                               f"({describe(status[i])})")
    x_out[bad] = np.nan


def _member_setup(i, vary, model, params, *rest):
    """`prepare` for batch member ``i``; a refusal names the member by its index (and its parameter set's name), so
    that one of many members built from one preset can be found."""
    try:
        return prepare(model, params, *rest)
    except ParameterError as err:
        name = params if isinstance(params, str) else getattr(params, "name", None)
        where = f"vary member {i}" if vary is not None else f"param_sets[{i}]"
        raise ParameterError(f"{where}" + (f" ('{name}')" if name else "") + f": {err}") from None


def simulate_batch(model="cafaxc", params="human-quadriceps", excitation=None, mtu=None, *, vary=None,
                   param_sets=None, duration=0.3, dt=0.001, t_out=None, options=None, initial=None, rtol=1e-6,
                   atol=1e-9, max_step=None, max_steps=2_000_000, failures="raise", allow_unphysical=False,
                   settings=DEFAULT_SETTINGS, out=None):
    """Simulate many parameter sets of one model on shared inputs, in parallel threads (numba ``prange``).

    Each member gets its own MTU path (ℓ_MT depends on ``se_slack``, ``l_m0``, ``moment_arm``),
    initial equilibrium (docs/model.md §10) and derived quantities, so member i equals `simulate` with that
    member's parameters. The Huxley model is not batched (loop `simulate`).

    Parameters
    ----------
    model : str or Model
        ``"cafaxc"``, ``"hill"``, ``"dm"`` or ``"cafac"``.
    params : str or MuscleParameters
        The base parameter set (preset name or parameter set) that ``vary`` modifies.
    excitation : excitation object, float or (times, values), optional
        Excitation u(t), dimensionless, shared by every member (as in `simulate`; default a unit step).
    mtu : float or MTU path object, optional
        Joint angle in degrees or an MTU path, as in `simulate`; each member's own geometry applies.
    duration : float, default 0.3
        Simulated time, s.
    dt : float, default 0.001
        Output interval, s.
    t_out : array_like, optional
        Output times, s (overrides ``duration`` and ``dt``).
    options : ModelOptions, optional
        Model switches shared by every member.
    initial : dict of str to float, or {"rest", "excitation"}, optional
        State overrides by name, or the named start, applied to every member (as in `simulate`).
    rtol, atol : float, default 1e-6 and 1e-9
        Integrator tolerances (atol in the units of each state).
    max_step : float, optional
        Largest integrator step, s.
    max_steps : int, default 2_000_000
        Largest number of integrator steps per member.
    vary : dict of str to array_like, optional
        Parameter name → 1-D array of values (in that field's unit), all of the same length m; member i takes
        the i-th value of every array. A `NumericalSettings` name (``u_min``) varies that setting.
    param_sets : list of (str or MuscleParameters), optional
        The members' parameter sets. Exactly one of ``vary`` and ``param_sets`` must be given.
    failures : {"raise", "record"}, default "raise"
        ``"raise"``: an `IntegrationError` for the first failing member. ``"record"``: every member runs;
        ``stats["status"]`` holds each member's status (0 = ok) and ``stats["failure"]`` its reason ("" if ok);
        a failed member's rows are NaN.
    allow_unphysical : bool, default False
        As in `simulate`: run inputs that are not physical instead of refusing them.
    settings : NumericalSettings or sequence of NumericalSettings, default NumericalSettings()
        Numerical settings (as in `simulate`) shared by every member, or with ``param_sets`` one per member.
    out : BatchResult, optional
        An earlier batch of the same model, number of members and output times whose arrays this call
        overwrites and returns in a new `BatchResult` (``out`` then shows this call's values too): a loop of
        batches reuses its memory instead of asking the operating system for fresh pages every time
        (benchmarks/bench_batch.py). The values are those of a call without ``out``.

    Returns
    -------
    BatchResult
        The fields of `Result` with arrays indexed [member, time]; ``batch[i]`` is member i as a `Result`.

    Raises
    ------
    ParameterError
        If an argument or a member's parameter set is invalid; raised before any integration.
    IntegrationError
        If a member's integration fails (the message names the member).

    Examples
    --------
    >>> import cafaxc
    >>> batch = cafaxc.simulate_batch("cafaxc", "human-quadriceps", cafaxc.Pulse(),
    ...                               vary={"tau_fac": [0.03, 0.06, 0.12]})
    >>> batch.F_se.shape
    (3, 301)
    """
    if failures not in ("raise", "record"):
        raise ParameterError(f"'failures' must be 'raise' or 'record', got {failures!r}")
    excitation = excitation if excitation is not None else Step()
    rtol, atol, h_max, max_steps = _solver_settings(rtol, atol, max_step, max_steps, allow_unphysical)
    member_settings = None
    if not isinstance(settings, NumericalSettings):
        if param_sets is None or not isinstance(settings, Sequence) or isinstance(settings, str):
            raise ParameterError(f"'settings' must be a cafaxc.NumericalSettings (or, with 'param_sets', a sequence "
                                 f"of them, one per member), got {settings!r}")
        member_settings = [check_settings(s, f"settings[{i}]") for i, s in enumerate(settings)]
        if len(member_settings) != len(param_sets):
            raise ParameterError(f"'settings' holds {len(member_settings)} entries for {len(param_sets)} parameter "
                                 "sets; expected one per member")
        settings = member_settings[0] if member_settings else DEFAULT_SETTINGS
    base = prepare(model, params, excitation, mtu, duration, dt, t_out, options, initial, allow_unphysical, settings)
    if base.model.distribution:
        raise ParameterError("simulate_batch runs the ODE models (hill, dm, cafaxc, cafac); loop simulate() for huxley")
    if (vary is None) == (param_sets is None):
        raise ParameterError("simulate_batch needs exactly one of 'vary' or 'param_sets'")
    if vary is not None:
        if not isinstance(vary, dict) or not vary:
            raise ParameterError("'vary' must be a non-empty dict of parameter name -> array of values")
        columns = {}
        for name, values in vary.items():  # a switch field (rigid_tendon) keeps its values, checked as bools below
            arr = np.atleast_1d(np.asarray(values) if name in SWITCH_FIELDS else np.asarray(values, float))
            if arr.ndim != 1:
                raise ParameterError(f"vary['{name}'] must be a 1-D array of values")
            columns[name] = arr
        sizes = {v.size for v in columns.values()}
        if len(sizes) != 1:
            raise ParameterError("all arrays in 'vary' must have the same length")
        m = sizes.pop()
        if set(columns) <= set(_DIRECT_FIELDS) and base.model.muscle_class is None:
            for name, arr in columns.items():  # validate with the dataclass rules on the extremes
                if not np.all(np.isfinite(arr)):
                    raise ParameterError(f"vary['{name}'] contains NaN or infinite values")
                for v in (arr.min(), arr.max()):
                    base.params.replace(**{name: float(v)})
            ps = np.tile(base.p, (m, 1))
            for name, arr in columns.items():
                ps[:, _DIRECT_FIELDS[name]] = arr
            x0s = np.tile(base.x0, (m, 1))
            mtu_coefficients = np.tile(base.inputs.mtu_coefficients, (m, 1, 1))  # one path shared by every member
            member_params = _VariedParams(base.params, columns)
            member_settings = [base.settings] * m
        else:
            varied = {k: v for k, v in columns.items() if k in setting_names()}
            param_sets = [base.params.replace(**{k: v[i].item() for k, v in columns.items() if k not in varied})
                          for i in range(m)]
            if varied:
                member_settings = [base.settings.replace(**{k: v[i].item() for k, v in varied.items()})
                                   for i in range(m)]
    if param_sets is not None:
        member_settings = member_settings or [base.settings] * len(param_sets)
        setups = [_member_setup(i, vary, model, ps_i, excitation, mtu, duration, dt, t_out, options, initial,
                                allow_unphysical, s_i) for i, (ps_i, s_i) in enumerate(zip(param_sets, member_settings))]
        if not setups:
            raise ParameterError("'param_sets' is empty")
        for s in setups:  # the MTU path's pieces and the restart times depend on the inputs, never on parameters
            if not (np.array_equal(s.inputs.mtu_breaks, base.inputs.mtu_breaks)
                    and np.array_equal(s.segments, base.segments) and np.array_equal(s.smooth, base.smooth)):
                raise ParameterError("simulate_batch members need the same MTU path breaks; loop simulate() instead")
        ps = np.array([s.p for s in setups])
        x0s = np.array([s.x0 for s in setups])
        mtu_coefficients = np.array([s.inputs.mtu_coefficients for s in setups])
        member_params = [s.params for s in setups]
    from .engines.compiled import entries

    run = entries(base.model, base.segment).batch
    m = len(ps)
    # the tables the entry fills: each member's state rows (NaN if it fails), forces and, for a moving segment, l_MT
    x_out, forces, l_mt = _batch_tables(out, base, m)
    if not base.segment:
        if bool(np.all(mtu_coefficients == base.inputs.mtu_coefficients)):  # every member on the base path
            l_mt[:] = base.l_mt(None)
        else:
            for i, c in enumerate(mtu_coefficients):
                l_mt[i] = Piecewise(base.mtu_length.breaks, c)(base.t_out)
    ends = run(x0s, base.t_out, base.segments, base.smooth, ps, base.inputs, np.ascontiguousarray(mtu_coefficients),
               rtol, atol, h_max, max_steps, x_out, l_mt, forces)
    status, t_fail, stats = ends.status, ends.t_fail, ends.stats
    _blank_failures(x_out, status, t_fail, failures, base.model.name, lambda i: f"batch member {i}")
    failed = status != 0
    if base.model.forces_with_velocity is not None and not base.segment:
        for i in np.flatnonzero(~failed):  # a model whose forces need v_MT (a rigid tendon): each member's path
            member = dataclasses.replace(base, p=ps[i],
                                         mtu_length=Piecewise(base.mtu_length.breaks, mtu_coefficients[i]))
            forces[i] = member.velocity_forces(x_out[i], l_mt[i], forces[i])
    forces[failed] = np.nan
    if base.segment:
        l_mt[failed] = np.nan
    states = {n: x_out[:, :, i] for i, n in enumerate(base.state_names)}
    stats = {"steps": stats[:, 0], "rejected": stats[:, 1], "rhs_evaluations": stats[:, 2], "engine": "numba-dopri5",
             "status": status, "failure": _failures(base, status, t_fail)}
    return BatchResult(base.model.name, base.t_out.copy(), base.excitation(base.t_out), states,
                       dict(zip(base.state_names, base.state_units)), forces[..., 0], forces[..., 1], forces[..., 2],
                       l_mt, stats, member_params, base.options, member_settings, (x_out, forces, l_mt))


def _check_rigid_path(params, path, t_out):
    """One sentence unless the MTU path ``path`` stays longer than the tendon slack length of a rigid tendon
    (whose fibre is ℓ_MT − ℓ_T0 along it) at every output time and break."""
    times = np.concatenate([np.asarray(t_out, float), path.breaks[(path.breaks >= 0) & (path.breaks <= t_out[-1])]])
    lengths = np.asarray(path(times), float)
    k = int(np.argmin(lengths))
    if not lengths[k] > params.se_slack:
        raise ParameterError(f"parameter set '{params.name}' has a rigid tendon of slack length {params.se_slack:.6g} "
                             f"m, but the MTU path is {lengths[k]:.6g} m long at t = {times[k]:.6g} s; a rigid "
                             "tendon needs an MTU longer than its tendon everywhere")


def _batch_tables(out, base, m):
    """The states (m, n_t, n_x), forces (m, n_t, 3) and l_MT (m, n_t) tables of a batch: ``out``'s (a `BatchResult`
    of the same model, member count and output times, checked) or new ones."""
    shapes = ((m, base.t_out.size, base.x0.size), (m, base.t_out.size, 3), (m, base.t_out.size))
    if out is None:
        return tuple(np.empty(shape) for shape in shapes)
    if not isinstance(out, BatchResult):
        raise ParameterError(f"'out' must be a BatchResult returned by simulate_batch, got {type(out).__name__}")
    if out.tables is None:
        raise ParameterError("'out' is a BatchResult without the tables of its run (a pickled copy, or built by "
                             "hand); expected one returned by simulate_batch in this process")
    if (out.model != base.model.name or tuple(out.states) != tuple(base.state_names)
            or tuple(a.shape for a in out.tables) != shapes or not np.array_equal(out.t, base.t_out)):
        raise ParameterError(f"'out' holds {len(out)} members of model '{out.model}' at {out.t.size} output times; "
                             f"expected {m} members of model '{base.model.name}' at the {base.t_out.size} output "
                             "times of this call")
    return out.tables


def _failures(base, status, t_fail):
    """Per member, why it failed ("" if it did not), as an array of strings."""
    messages = [""] * status.size
    for i in np.flatnonzero(status):
        messages[i] = _member_failure(base, int(status[i]), t_fail[i])
    return np.array(messages)


def _member_failure(base, status, t):
    """Reason a batch member failed ("" if it did not)."""
    if status == 0:
        return ""
    return f"integration of model '{base.model.name}' failed at t = {t:.6g} s ({describe(status)})"


def _stack(arrays):
    """Arrays stacked along axis 0 and the offsets of each (member i: rows offsets[i]:offsets[i + 1]); arrays that
    are already consecutive rows of one array (the inputs of `Sampled.many`) are that array, not copied."""
    offsets = np.zeros(len(arrays) + 1, np.int64)
    offsets[1:] = np.cumsum([a.shape[0] for a in arrays])
    rows = consecutive_rows(arrays)
    if rows is not None:
        return rows.reshape((-1,) + rows.shape[2:]), offsets
    return np.ascontiguousarray(np.concatenate(arrays)), offsets


def simulate_members(model="cafaxc", members=(), *, labels=None, duration=0.3, dt=0.001, t_out=None, options=None, initial=None,
                     rtol=1e-6, atol=1e-9, max_step=None, max_steps=2_000_000, failures="raise",
                     allow_unphysical=False, settings=DEFAULT_SETTINGS):
    """Simulate members that each have their own parameters, excitation and MTU path in one parallel compiled call.

    Member i equals ``simulate(model, *members[i], ...)`` with the same keyword arguments, bitwise: each member
    is prepared by the same `prepare` and integrated by the same Dormand–Prince code, the members running
    in parallel threads (numba ``prange``). The Huxley model is not batched (loop `simulate`).

    Parameters
    ----------
    model : str or Model
        ``"cafaxc"``, ``"hill"``, ``"dm"`` or ``"cafac"``.
    members : sequence of (params, excitation, mtu)
        Per member: a preset name or `MuscleParameters`, an excitation (as in `simulate`; None: a unit step) and
        an MTU path (as in `simulate`; None: the preset's default angle).
    labels : sequence of str, optional
        How error messages name the members (for example muscle names); default ``member 0``, ``member 1``, ….
    duration, dt, t_out, options, initial, rtol, atol, max_step, max_steps, allow_unphysical, settings
        As in `simulate`, shared by every member (times in s).
    failures : {"raise", "record"}, default "raise"
        ``"raise"``: an `IntegrationError` naming the first failing member. ``"record"``: every member runs and a
        failed member's Result has NaN rows, ``stats["status"]`` its status code and ``stats["failure"]`` why.

    Returns
    -------
    list of Result
        One `Result` per member, in the order of ``members``.

    Raises
    ------
    ParameterError
        If an argument or a member's input is invalid (the message names the member); before any integration.
    IntegrationError
        If a member's integration fails and ``failures="raise"``.

    Examples
    --------
    >>> import cafaxc
    >>> runs = cafaxc.simulate_members("cafaxc", [("human-quadriceps", cafaxc.Pulse(), None),
    ...                                           ("mouse-edl", cafaxc.Step(), None)], duration=0.1)
    >>> len(runs)
    2
    """
    if failures not in ("raise", "record"):
        raise ParameterError(f"'failures' must be 'raise' or 'record', got {failures!r}")
    rtol, atol, h_max, max_steps = _solver_settings(rtol, atol, max_step, max_steps, allow_unphysical)
    try:
        members = list(members)
    except TypeError:
        raise ParameterError("'members' must be a sequence of (params, excitation, mtu) tuples") from None
    if not members:
        raise ParameterError("'members' is empty; expected at least one (params, excitation, mtu) tuple")
    if labels is None:
        labels = [f"member {i}" for i in range(len(members))]
    elif len(labels) != len(members):
        raise ParameterError(f"'labels' has {len(labels)} names for {len(members)} members; expected one per member")
    setups = []
    for label, member in zip(labels, members):
        if not (isinstance(member, (tuple, list)) and len(member) == 3):
            raise ParameterError(f"{label} must be a (params, excitation, mtu) tuple, got {member!r}")
        params, excitation, mtu = member
        if isinstance(excitation, FunctionOfTime):
            raise ParameterError(f"{label}: a FunctionOfTime excitation runs only on simulate(engine='scipy')")
        try:
            setups.append(prepare(model, params, excitation if excitation is not None else Step(), mtu, duration, dt,
                                  t_out, options, initial, allow_unphysical, settings))
        except ParameterError as err:
            raise ParameterError(f"{label}: {err}") from None
    base = setups[0]
    if base.model.distribution:
        raise ParameterError("simulate_members runs the ODE models (hill, dm, cafaxc, cafac); loop simulate() for "
                             "huxley")
    if len({s.segment for s in setups}) != 1:
        raise ParameterError("simulate_members needs every member on a prescribed MTU path or every member on a "
                             "moving Segment, not a mix")
    from .engines.compiled import entries, tabulate_entry

    segments, seg_off = _stack([s.segments for s in setups])
    smooth, _ = _stack([s.smooth for s in setups])
    u_breaks, u_off = _stack([s.inputs.u_breaks for s in setups])
    u_coef, _ = _stack([s.inputs.u_coefficients for s in setups])
    m_breaks, m_off = _stack([s.inputs.mtu_breaks for s in setups])
    m_coef, _ = _stack([s.inputs.mtu_coefficients for s in setups])
    run = entries(base.model, base.segment).batch_each
    ps = np.array([s.p for s in setups])
    # u and a prescribed l_MT of every member tabulated in one compiled pass; the integration entry fills each
    # member's forces (and a moving segment's l_MT) in its own parallel iteration
    tabulate = tabulate_entry()
    u = np.empty((len(setups), base.t_out.size))
    tabulate(u_breaks, u_coef, u_off, base.t_out, u)
    l_mt = np.empty_like(u)
    if not base.segment:
        tabulate(m_breaks, m_coef, m_off, base.t_out, l_mt)
    forces = np.empty(u.shape + (3,))
    x0s = np.array([s.x0 for s in setups])
    x_out = np.empty((len(setups), base.t_out.size, x0s.shape[1]))  # the entry fills each member's rows
    ends = run(x0s, base.t_out, segments, smooth, seg_off, ps, u_breaks, u_coef, u_off, m_breaks, m_coef, m_off,
               np.array([s.inputs.segment for s in setups]), rtol, atol, h_max, max_steps, x_out, l_mt, forces)
    status, t_fail, stats = ends.status, ends.t_fail, ends.stats
    _blank_failures(x_out, status, t_fail, failures, base.model.name, labels.__getitem__)
    failed = status != 0
    forces[failed] = np.nan
    if base.segment:
        l_mt[failed] = np.nan
    return [s.result(x_out[i], {"steps": int(stats[i, 0]), "rejected": int(stats[i, 1]),
                                "rhs_evaluations": int(stats[i, 2]), "engine": "numba-dopri5",
                                "status": int(status[i]), "failure": _member_failure(base, int(status[i]), t_fail[i])},
                     u=u[i], l_mt=l_mt[i], forces=forces[i])
            for i, s in enumerate(setups)]
