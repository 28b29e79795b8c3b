"""Fitting any named parameters of any model to recorded traces (least squares, several starts, bounds).

A `Recording` pairs a protocol (what was done to the muscle) with what was measured. Model output is the
SE force normalised like the data: by a reference recording's rise (max − first sample; the tetanus for
twitch–tetanus data) or by F_max. Time zero is the stimulus onset; samples before it are the resting muscle.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from ..analysis.metrics import r_squared, rise_normalised
from ..protocols import Protocol
from ..inputs import Pulse, Step
from ..parameters import SWITCH_FIELDS, ParameterError, parameter_names, preset
from ..settings import DEFAULT_SETTINGS
from ..engines.status import IntegrationError


@dataclass(frozen=True)
class Recording:
    """A measured force trace and the protocol that produced it.

    Parameters
    ----------
    name : str
        Label of the recording (other recordings may refer to it in ``normalise_by``).
    protocol : Protocol
        What was done to the muscle (excitation, MTU path, options); its parameter set is ignored.
    t : array_like
        Sample times, s, strictly increasing, zero at the stimulus onset (earlier samples: the resting muscle).
    y : array_like
        Measured force, normalised as ``normalise_by`` says.
    normalise_by : str, optional
        None: by this recording's own rise (max − first sample); the name of another recording: by that
        recording's rise (e.g. a twitch by its tetanus); ``"f_max"``: F/F_max; ``"newton"``: force in N.
    weight : float, default 1.0
        Weight of this recording in the least-squares cost, dimensionless.
    """

    name: str
    protocol: Protocol
    t: np.ndarray
    y: np.ndarray
    normalise_by: str | None = None
    weight: float = 1.0

    def __post_init__(self):
        t = np.asarray(self.t, float)
        y = np.asarray(self.y, float)
        if t.ndim != 1 or t.shape != y.shape or t.size < 3:
            raise ParameterError(f"recording '{self.name}': t and y must be 1-D of equal length (at least 3)")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(y))):
            raise ParameterError(f"recording '{self.name}' contains NaN or infinite values")
        if np.any(np.diff(t) <= 0):
            raise ParameterError(f"recording '{self.name}': times must be strictly increasing")
        if t[-1] <= 0:
            raise ParameterError(f"recording '{self.name}' has no samples after the stimulus onset (t > 0)")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "y", y)


R2_THRESHOLD = 0.9
"""A fit with R² below this on any recording is reported as poor (`FitResult.problems`)."""

BOUND_TOLERANCE = 0.01
"""A fitted value within this relative distance of a bound "sits at the bound" (it is not determined by the data)."""

PLAUSIBLE_SPAN = (0.02, 20.0)
"""Time spans (s) of twitch or tetanus recordings outside this range suggest a ms/s unit mismatch."""


def time_unit_hint(span):
    """A hint when a recording span of ``span`` seconds suggests times in the wrong unit, else None."""
    if span > PLAUSIBLE_SPAN[1]:
        return (f"the recordings span {span:.4g} s, longer than any twitch or tetanus: if their times are in "
                "milliseconds, convert them to seconds")
    if span < PLAUSIBLE_SPAN[0]:
        return (f"the recordings span only {span * 1e3:.4g} ms: if their times are in seconds, they were read as "
                "milliseconds")
    return None


@dataclass
class FitResult:
    """Fitted parameter set, residuals, R² per recording and how well each free parameter is determined.

    Attributes
    ----------
    params : MuscleParameters
        The base parameter set with the fitted values.
    values : dict of str to float
        Fitted value of each free parameter, in its own unit (s for time constants).
    cost : float
        Weighted sum of squared residuals at the optimum, in the (normalised) units of the data squared.
    r2 : dict of str to float
        Coefficient of determination per recording (docs/model.md §13.4).
    residuals : dict of str to numpy.ndarray
        Model minus data per recording, at the data's times.
    relative_standard_error : dict of str to float
        Standard error of each free parameter relative to its value, from the Gauss–Newton covariance in
        log-parameter space (0.05 = ±5 %).
    correlation : numpy.ndarray
        Correlation matrix of the free parameters (order of ``values``).
    success : bool
        The optimiser's convergence flag (not a judgement of the fit's quality: check ``r2``).
    message : str
        The optimiser's message.
    evaluations : int
        Number of model evaluations.
    starts : list
        (start values, final cost) of every start.
    bounds : dict of str to (float, float)
        (lower, upper) of each free parameter.
    problems : list of str
        Why the fit cannot be trusted, one sentence each: an R² below `R2_THRESHOLD` (0.9), a value within
        `BOUND_TOLERANCE` (1 %) of a bound, no convergence. Empty for an acceptable fit.
    hint : str or None
        A likely cause of a poor fit (a ms/s mismatch of the time unit), from `fit_time_constants`.
    acceptable : bool
        True when ``problems`` is empty.
    """

    params: object
    values: dict
    cost: float
    r2: dict
    residuals: dict
    relative_standard_error: dict  # from the Gauss–Newton covariance in log-parameter space
    correlation: np.ndarray
    success: bool
    message: str
    evaluations: int
    starts: list = field(default_factory=list)  # (start values, final cost) per start
    bounds: dict = field(default_factory=dict)  # name -> (lower, upper)
    problems: list = field(default_factory=list)
    hint: str | None = None

    @property
    def acceptable(self) -> bool:
        """True when no R² is below the threshold, no value sits at a bound and the optimiser converged."""
        return not self.problems

    def summary(self):
        lines = [f"cost {self.cost:.6g}  ({'converged' if self.success else 'not converged'}: {self.message})"]
        for k, v in self.values.items():
            se = self.relative_standard_error.get(k, float("nan"))
            lines.append(f"  {k} = {v:.6g}  (±{100 * se:.2g} %)")
        lines += [f"  R² {name} = {value:.4f}" for name, value in self.r2.items()]
        lines.append("fit quality: " + ("acceptable" if self.acceptable else "POOR"))
        lines += [f"  - {p}" for p in self.problems]
        if self.hint:
            lines.append(f"  hint: {self.hint}")
        return "\n".join(lines)


def assess_fit(values, bounds, r2, success=True, message=""):
    """Sentences naming why a fit cannot be trusted: R² below `R2_THRESHOLD`, values at a bound, no convergence."""
    problems = []
    for name, value in r2.items():
        if not (value >= R2_THRESHOLD):
            problems.append(f"R² of recording '{name}' is {value:.3g}, below the threshold {R2_THRESHOLD}")
    for name, value in values.items():
        lo, hi = bounds[name]
        for side, bound in (("lower", lo), ("upper", hi)):
            if abs(math.log(value / bound)) <= BOUND_TOLERANCE:
                problems.append(f"'{name}' = {value:.4g} sits at its {side} bound {bound:.4g}, so the data do not "
                                "determine it")
    if not success:
        problems.append(f"the optimiser did not converge ({message})")
    return problems


def _predict(model, params, recordings, settings=None):
    runs = {}
    for rec in recordings:
        t_pos = rec.t[rec.t >= 0]
        duration = float(rec.t[-1])
        proto = rec.protocol
        result = Protocol(proto.name, params, proto.excitation, proto.mtu, duration, tuple(np.union1d([0.0], t_pos)),
                          options=proto.options, initial=proto.initial, settings=proto.settings).run(model, settings)
        runs[rec.name] = result
    out = {}
    for rec in recordings:
        result = runs[rec.name]
        f = np.interp(rec.t, result.t, result.F_se, left=result.F_se[0])
        if rec.normalise_by in ("f_max", "newton"):
            out[rec.name] = f / params.f_max if rec.normalise_by == "f_max" else f
            continue
        ref = runs[rec.normalise_by or rec.name].F_se
        out[rec.name] = rise_normalised(f, ref)
    return out


def _check_free(base, free, bounds):
    names = set(parameter_names())
    if not free:
        raise ParameterError("no free parameters given; name at least one parameter to fit")
    for name in free:
        if name not in names or name == "name" or name in SWITCH_FIELDS:
            raise ParameterError(f"cannot fit unknown or non-numeric parameter '{name}'")
    out = {}
    for name in free:
        value = getattr(base, name)
        lo, hi = bounds.get(name, (value / 10.0, value * 10.0))
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
            raise ParameterError(f"bounds of '{name}' must satisfy 0 < lower < upper, got ({lo}, {hi})")
        out[name] = (float(lo), float(hi))
    return out


def fit_parameters(model, params, recordings, free, bounds=None, starts=3, seed=0, max_evaluations=400,
                   settings=None):
    """Least-squares fit of any named parameters of a model to recorded traces (fitted in log space within bounds).

    Parameters
    ----------
    model : str or Model
        The model to fit (``"cafaxc"``, ``"hill"``, ...).
    params : str or MuscleParameters
        Base parameter set; the parameters not in ``free`` keep its values.
    recordings : iterable of Recording
        The traces to fit, all at once.
    free : sequence of str
        Names of the (positive, numeric) parameters to fit.
    bounds : dict of str to (float, float), optional
        (lower, upper) per free parameter, in its unit; default a factor 10 either side of the base value.
    starts : int, default 3
        Number of starts: the base values plus ``starts − 1`` log-uniform random points within the bounds;
        the best optimum is returned.
    seed : int, default 0
        Seed of the random starts.
    max_evaluations : int, default 400
        Largest number of model evaluations per start.
    settings : NumericalSettings, optional
        Numerical settings of every simulated run; None: each recording's protocol's own settings.

    Returns
    -------
    FitResult
        Fitted values, R² per recording, residuals and parameter uncertainties.
    """
    base = preset(params)
    recordings = list(recordings)
    if not recordings:
        raise ParameterError("no recordings to fit")
    known = {r.name for r in recordings}
    for r in recordings:
        if r.normalise_by not in (None, "f_max", "newton") and r.normalise_by not in known:
            raise ParameterError(f"recording '{r.name}' is normalised by unknown recording '{r.normalise_by}'")
    limits = _check_free(base, list(free), dict(bounds or {}))
    names = list(limits)
    lo = np.log([limits[n][0] for n in names])
    hi = np.log([limits[n][1] for n in names])
    data = np.concatenate([r.y * math.sqrt(r.weight) for r in recordings])
    evaluations = [0]

    def params_at(z):
        return base.replace(**{n: float(math.exp(v)) for n, v in zip(names, z)})

    def residual(z):
        evaluations[0] += 1
        try:
            pred = _predict(model, params_at(z), recordings, settings)
        except (IntegrationError, ParameterError):
            return np.full(data.size, 1e3)
        model_y = np.concatenate([pred[r.name] * math.sqrt(r.weight) for r in recordings])
        res = model_y - data
        return np.where(np.isfinite(res), res, 1e3)

    rng = np.random.default_rng(seed)
    z0 = np.clip(np.log([getattr(base, n) for n in names]), lo + 1e-9, hi - 1e-9)
    candidates = [z0] + [rng.uniform(lo, hi) for _ in range(max(0, starts - 1))]
    best, tried = None, []
    for z in candidates:
        sol = least_squares(residual, z, bounds=(lo, hi), x_scale=1.0, diff_step=1e-4, max_nfev=max_evaluations)
        tried.append(({n: float(math.exp(v)) for n, v in zip(names, z)}, float(sol.cost * 2)))
        if best is None or sol.cost < best.cost:
            best = sol
    fitted = params_at(best.x)
    pred = _predict(model, fitted, recordings, settings)
    residuals = {r.name: pred[r.name] - r.y for r in recordings}
    r2 = {r.name: r_squared(r.t, r.y, r.t, pred[r.name]) for r in recordings}
    se, corr = _uncertainty(best.jac, best.fun, names)
    values = {n: getattr(fitted, n) for n in names}
    problems = assess_fit(values, limits, r2, bool(best.success), str(best.message))
    return FitResult(fitted, values, float(2 * best.cost), r2, residuals, se, corr, bool(best.success),
                     str(best.message), evaluations[0], tried, limits, problems)


def _uncertainty(jac, fun, names):
    """Relative standard errors (log space ⇒ relative) and correlations from J at the optimum."""
    m, k = jac.shape
    dof = max(1, m - k)
    s2 = float(fun @ fun) / dof
    try:
        cov = np.linalg.inv(jac.T @ jac) * s2
        sd = np.sqrt(np.clip(np.diag(cov), 0, None))
        corr = cov / np.outer(sd, sd)
    except np.linalg.LinAlgError:  # parameters not identifiable from these traces
        sd = np.full(k, np.inf)
        corr = np.full((k, k), np.nan)
    return {n: float(v) for n, v in zip(names, sd)}, corr


def twitch_tetanus_recordings(twitch, tetanus):
    """Recordings of a 5 ms twitch and a step tetanus, both normalised by the tetanic rise (docs/model.md §11.3, §13.1).

    ``twitch`` and ``tetanus`` are ``(t, F_rel)`` pairs: times in s from the stimulus onset, force normalised by
    the tetanus's rise above its first sample.
    """
    tw_t, tw_y = twitch
    tet_t, tet_y = tetanus
    return [Recording("tetanus", Protocol("tetanus", None, Step()), tet_t, tet_y),
            Recording("twitch", Protocol("twitch", None, Pulse()), tw_t, tw_y, normalise_by="tetanus")]


TIME_CONSTANTS = ("tau_act", "tau_deact", "tau_fac", "tau_def")


def fit_time_constants(twitch, tetanus, params="human-quadriceps", model="cafaxc",
                       free=("tau_deact", "tau_fac", "tau_def"), bounds=None, starts=3, seed=0,
                       settings=DEFAULT_SETTINGS):
    """Time constants from whole twitch and tetanus traces (least squares on both curves together).

    Parameters
    ----------
    twitch : (array_like, array_like)
        ``(t, F_rel)`` of a twitch (a single 5 ms pulse at t = 0): times in s, force normalised by the tetanic
        rise, (F − F_tet(0)) / (max F_tet − F_tet(0)).
    tetanus : (array_like, array_like)
        ``(t, F_rel)`` of a tetanus (a unit step of excitation at t = 0), normalised the same way.
    params : str or MuscleParameters, default "human-quadriceps"
        Base parameter set, also the start of the fit.
    model : str or Model, default "cafaxc"
        The model to fit.
    free : sequence of str, default ("tau_deact", "tau_fac", "tau_def")
        The time constants to fit, among ``tau_act``, ``tau_deact``, ``tau_fac``, ``tau_def``.
    bounds : dict of str to (float, float), optional
        (lower, upper) in s per time constant; default 0.001–0.5 s.
    starts : int, default 3
        Number of starts (see `fit_parameters`).
    seed : int, default 0
        Seed of the random starts.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings of the simulated runs (`cafaxc.NumericalSettings`).

    Returns
    -------
    FitResult
        Fitted time constants (s), R² of each trace and their uncertainties; ``problems``/``acceptable`` report
        its quality and ``hint`` a likely time-unit mismatch when a poor fit's traces span an implausible time.
    """
    for name in free:
        if name not in TIME_CONSTANTS:
            raise ParameterError(f"'{name}' is not a time constant; choose from {', '.join(TIME_CONSTANTS)}")
    limits = {n: (0.001, 0.5) for n in free}
    limits.update(bounds or {})
    recordings = twitch_tetanus_recordings(twitch, tetanus)
    fit = fit_parameters(model, params, recordings, free, limits, starts, seed, settings=settings)
    if fit.problems:
        fit.hint = time_unit_hint(max(float(r.t[-1] - r.t[0]) for r in recordings))
    return fit


def twitch_features(model, params, duration=0.3, dt=5e-4, settings=DEFAULT_SETTINGS):
    """Summary features of a model's tetanus and twitch (docs/model.md §11.10).

    Parameters
    ----------
    model : str or Model
        The model.
    params : str or MuscleParameters
        The parameter set.
    duration : float, default 0.3
        Simulated time of each run, s.
    dt : float, default 5e-4
        Output interval, s.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings of the simulated runs (`cafaxc.NumericalSettings`).

    Returns
    -------
    tuple of float
        (tetanus τ90 in s, twitch time to peak in s, twitch/tetanus ratio (dimensionless), twitch
        half-relaxation time in s after the peak).
    """
    from ..analysis.metrics import peak, rise_time

    tet = Protocol("tetanus", params, Step(), duration=duration, dt=dt, settings=settings).run(model)
    tw = Protocol("twitch", params, Pulse(), duration=duration, dt=dt, settings=settings).run(model)
    f_tet, f_tw = rise_normalised(tet.F_se), rise_normalised(tw.F_se, tet.F_se)
    y2, t2 = peak(tw.t, f_tw)
    above = np.flatnonzero(f_tw > y2 / 2)
    t3 = tw.t[above[-1]]
    return rise_time(tet.t, f_tet), t2, y2, t3 - t2


def fit_time_constants_to_features(targets, params="human-quadriceps", model="cafaxc",
                                   free=("tau_deact", "tau_fac", "tau_def"), starts=3, seed=0,
                                   settings=DEFAULT_SETTINGS):
    """Time constants from summary features of twitch and tetanus (docs/model.md §11.10).

    Parameters
    ----------
    targets : dict of str to float
        Any of ``tetanus_rise`` (τ90, s), ``twitch_peak_time`` (s), ``twitch_ratio`` (dimensionless),
        ``half_relaxation`` (s).
    params : str or MuscleParameters, default "human-quadriceps"
        Base parameter set and start of the fit.
    model : str or Model, default "cafaxc"
        The model.
    free : sequence of str, default ("tau_deact", "tau_fac", "tau_def")
        The time constants to fit.
    starts : int, default 3
        Number of Nelder–Mead starts (in log space).
    seed : int, default 0
        Seed of the perturbed starts.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings of the simulated runs (`cafaxc.NumericalSettings`).

    Returns
    -------
    tuple
        (fitted MuscleParameters, final cost in s² or ratio², dict of the fitted model's features).
    """
    from scipy.optimize import minimize

    order = ("tetanus_rise", "twitch_peak_time", "twitch_ratio", "half_relaxation")
    unknown = set(targets) - set(order)
    if unknown or not targets:
        raise ParameterError(f"feature targets must be among {', '.join(order)}, got {sorted(targets)}")
    base = preset(params)
    names = list(_check_free(base, list(free), {n: (1e-3, 0.5) for n in free}))
    want = np.array([targets.get(k, np.nan) for k in order])

    def cost(z):
        p = base.replace(**{n: float(math.exp(v)) for n, v in zip(names, z)})
        try:
            got = np.array(twitch_features(model, p, settings=settings))
        except (IntegrationError, ParameterError):
            return 1e3
        diff = np.where(np.isfinite(want), got - want, 0.0)
        return float(np.nansum(diff**2)) if np.all(np.isfinite(got[np.isfinite(want)])) else 1e3

    rng = np.random.default_rng(seed)
    z0 = np.log([getattr(base, n) for n in names])
    best = None
    for z in [z0] + [z0 + rng.normal(0, 0.3, z0.size) for _ in range(max(0, starts - 1))]:
        sol = minimize(cost, z, method="Nelder-Mead", options={"xatol": 1e-4, "fatol": 1e-10, "maxfev": 400})
        if best is None or sol.fun < best.fun:
            best = sol
    fitted = base.replace(**{n: float(math.exp(v)) for n, v in zip(names, best.x)})
    return fitted, float(best.fun), dict(zip(order, twitch_features(model, fitted, settings=settings)))
