"""The cyclic low-pass study (docs/model.md §11.8): excitations for cyclic knee torque, then gain and phase.

Two ways to find the excitation: the paper's staged method (cross-bridge, then facilitation, then activation,
each a Hermite–Simpson problem with IPOPT, with the smoothing of §11.8) and, warm-started from it, the full
CaFaXC model with its tendon in one problem (`track_force`). The forward
evaluation, gain and phase follow §11.8 exactly (cubic-spline excitation, c starting at 0, 10 Hz filtered
excitation for the phase).
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from scipy.signal import butter, filtfilt

from ..equations.activation import first_order_rate
from ..equations.crossbridge import dm_kinetics, dm_moment_rates, rate_scale
from ..equations.elements import force_length, se_strain
from ..inputs import FixedAngle, Sampled
from ..models.initial import mtu_length_at
from ..ops import fmax
from ..parameters import preset
from ..settings import DEFAULT_SETTINGS, check_settings
from ..simulation import simulate
from .collocation import hermite_simpson, solve, track_force
from .feasibility import acceptable_checked

NODES = 100
REGULARISATION = 1e-4  # weight of Σ(Δu)² added to the pure tracking cost: suppresses node-to-node chattering of the
# collocated input (a singular direction of Hermite–Simpson with u_mid = mean), which the 30 Hz smoothing cannot remove
# when the node spacing is coarse (0.5 Hz: 20 ms, Nyquist 25 Hz)


@dataclass(frozen=True)
class CyclicTask:
    """A cyclic isometric torque target: T(t) = t_min + t_amp/2 (1 − cos 2πft) at a fixed joint angle.

    Parameters
    ----------
    t_min : float
        Lowest torque, N·m.
    t_amp : float
        Peak-to-peak torque amplitude, N·m.
    angle : float
        Joint angle held throughout, deg.
    nodes : int, default 100
        Number of equally spaced collocation nodes on one cycle.

    Notes
    -----
    The paper's low-pass study is ``cafaxc.experiments.constants.LOWPASS_TASK``.
    """

    t_min: float
    t_amp: float
    angle: float
    nodes: int = NODES


def cyclic_target(params, frequency, task):
    """Node times on one cycle and the cyclic target force F = T/R of ``task`` (docs/model.md §11.8).

    Parameters
    ----------
    params : MuscleParameters
        The muscle (moment arm R in m, F_max in N).
    frequency : float
        Cycle frequency, Hz.
    task : CyclicTask
        Torque range (N·m), joint angle and number of nodes.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Node times in s and the target F/F_max.
    """
    t = np.linspace(0.0, 1.0 / frequency, task.nodes)
    torque = task.t_min + 0.5 * task.t_amp * (1.0 - np.cos(2.0 * np.pi * frequency * t))
    return t, torque / params.moment_arm / params.f_max


def five_point_derivative(y, dt):
    """Five-point finite difference on a uniform grid; central at the second/penultimate node, one-sided at the ends."""
    d = np.empty_like(y)
    d[2:-2] = (y[:-4] - 8 * y[1:-3] + 8 * y[3:-1] - y[4:]) / (12 * dt)
    d[1], d[-2] = (y[2] - y[0]) / (2 * dt), (y[-1] - y[-3]) / (2 * dt)
    d[0], d[-1] = (y[1] - y[0]) / dt, (y[-1] - y[-2]) / dt
    return d


def target_kinematics(params, t, force, angle):
    """Fibre length, overlap and cross-bridge strain rate implied by the target force at ``angle`` (deg)
    (inverse SE, §11.8)."""
    strain = np.array([se_strain(f, params.se_toe_strain, params.se_toe_force, params.se_stiffness, params.se_shape)
                       for f in force])
    l_m = mtu_length_at(params, angle) - params.se_slack * (1.0 + strain)
    f_l = np.array([force_length(l, params.l_opt, params.fl_width) for l in l_m])
    w = five_point_derivative(l_m, t[1] - t[0]) / (params.gamma * params.l_opt)
    return l_m, f_l, w


def smooth(t, y, cutoff=30.0, points=1000):
    """Upsample linearly to ``points``, 2nd-order Butterworth low-pass forward and backward, resample (§11.8)."""
    tu = np.linspace(t[0], t[-1], points)
    b, a = butter(2, cutoff / (0.5 * (points - 1) / (t[-1] - t[0])))
    return np.interp(t, tu, filtfilt(b, a, np.interp(tu, t, y)))


def _crossbridge_stage(params, t, target, f_l, w, u_min, guess=None):
    """Stage 1: facilitation r(t) making the DM moments (prescribed w, f_L per node) produce the target (§11.8)."""
    mu, rates = params.mu, (params.f1, params.g1, params.g2, params.g3)
    q1_hat = params.q_hat[1]

    def f(q, r, fl, wi):
        r = fmax(r, 0.0)
        s = rate_scale(r, mu)
        q0, q1, q2 = fmax(q[0], 0.0), fmax(q[1], 0.0), fmax(q[2], 0.0)
        psi = dm_kinetics(q0, q1, q2, r * fl, *(s * k for k in rates))
        return ca.vertcat(*dm_moment_rates(*psi, q0, q1, wi))

    opti = ca.Opti()
    N = t.size
    Q = opti.variable(3, N)
    R = opti.variable(1, N)
    hermite_simpson(opti, f, Q, R, np.diff(t), node_args=[(f_l[i], w[i]) for i in range(N)])
    q_rest = np.array(params.q_hat) * u_min * f_l[0]
    opti.subject_to(Q[:, 0] == q_rest)
    opti.subject_to(R[0] == u_min)
    opti.subject_to(opti.bounded(u_min, R, 1.0))
    opti.minimize(ca.sumsqr((Q[1, :].T / q1_hat - target) / target.max()) + REGULARISATION * ca.sumsqr(ca.diff(R)))
    r0 = np.clip(target / np.maximum(f_l, 1e-3), u_min, 1.0) if guess is None else guess
    opti.set_initial(R, r0)
    opti.set_initial(Q, np.outer(params.q_hat, r0 * f_l))
    # the adaptive barrier update avoids thousands of iterations at some frequencies (1 Hz: 4476 → ~60)
    options = {"mu_strategy": "adaptive"}
    sol, ok, status, iters, secs = solve(opti, 10000, ipopt_options=options)
    return np.array(sol.value(R)).ravel(), acceptable_checked(sol, opti, ok, status, options)[1], secs


def _first_order_stage(t, target, tau_rise, tau_fall, x0, u0, lower):
    """Stages 2–3: input of ẋ = (u − x)/τ tracking ``target``, τ pre-assigned by the target's peak (§11.8, §16 B16)."""
    N = t.size
    i_peak = int(np.argmax(target))
    taus = [tau_rise if i < i_peak else tau_fall for i in range(N)]
    opti = ca.Opti()
    X = opti.variable(1, N)
    U = opti.variable(1, N)
    hermite_simpson(opti, lambda x, u, tau: first_order_rate(fmax(u, 0.0), fmax(x, 0.0), tau, tau, 0.0), X, U,
                    np.diff(t), node_args=[(taus[i],) for i in range(N)])
    opti.subject_to(X[0] == x0)
    opti.subject_to(U[0] == u0)
    opti.subject_to(opti.bounded(lower, U, 1.0))
    opti.minimize(ca.sumsqr((X.T - target) / target.max()) + REGULARISATION * ca.sumsqr(ca.diff(U)))
    opti.set_initial(X, target)
    opti.set_initial(U, np.clip(target, lower, 1.0))
    sol, ok, status, iters, secs = solve(opti, 10000)
    return np.array(sol.value(U)).ravel(), acceptable_checked(sol, opti, ok, status)[1], secs


@dataclass
class CyclicSolution:
    """An excitation for one cycle of a `CyclicTask` at the nodes, with the solver's report."""

    frequency: float
    task: CyclicTask
    t: np.ndarray
    target: np.ndarray
    u: np.ndarray  # excitation at the nodes (what the forward evaluation interpolates)
    method: str
    statuses: dict
    seconds: float
    r_star: np.ndarray | None = None  # stage-1 facilitation (staged method), the next frequency's warm start


def staged_excitation(params, frequency, task, guess=None, settings=DEFAULT_SETTINGS):
    """The paper's staged method (docs/model.md §11.8): r* from the cross-bridges, c* from r*, u* from c*.

    Parameters
    ----------
    params : str or MuscleParameters
        The muscle.
    frequency : float
        Cycle frequency, Hz.
    task : CyclicTask
        The torque target and joint angle.
    guess : array_like, optional
        Facilitation r* at the nodes from a neighbouring frequency (the paper warm-starts from high to low).
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings (``settings.u_min``: the excitation floor and lower bound).

    Returns
    -------
    CyclicSolution
        The smoothed excitation at the nodes (dimensionless), the target, and each stage's IPOPT status.
    """
    params = preset(params)
    u_min = check_settings(settings).u_min
    t, target = cyclic_target(params, frequency, task)
    _, f_l, w = target_kinematics(params, t, target, task.angle)
    r_star, s1, t1 = _crossbridge_stage(params, t, target, f_l, w, u_min, guess)
    c_star, s2, t2 = _first_order_stage(t, r_star, params.tau_fac, params.tau_def, u_min, u_min, u_min)
    c_smooth = smooth(t, c_star)
    u_star, s3, t3 = _first_order_stage(t, c_smooth, params.tau_act, params.tau_deact, u_min, u_min, u_min)
    u_smooth = smooth(t, u_star)
    return CyclicSolution(frequency, task, t, target, u_smooth, "staged",
                          {"crossbridge": s1, "facilitation": s2, "activation": s3}, t1 + t2 + t3, r_star)


def full_model_excitation(params, frequency, task, warm_start=None, smoothing=0.0, settings=DEFAULT_SETTINGS):
    """The cyclic excitation from one problem on the full CaFaXC model with its tendon (see `track_force`).

    Parameters
    ----------
    params : str or MuscleParameters
        The muscle.
    frequency : float
        Cycle frequency, Hz.
    task : CyclicTask
        The torque target and joint angle.
    warm_start : array_like, optional
        Initial guess of the excitation at the nodes (e.g. the staged solution's ``u``).
    smoothing : float, default 0.0
        Weight of the penalty on node-to-node changes of u.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings (``settings.u_min``: the excitation floor and lower bound).

    Returns
    -------
    (CyclicSolution, ControlResult)
        The solution in the form `forward_evaluation` takes, and IPOPT's full result.
    """
    params = preset(params)
    t, target = cyclic_target(params, frequency, task)
    settings = check_settings(settings)
    res = track_force(t, target, "cafaxc", params, task.angle, u_initial=settings.u_min, guess=warm_start,
                      smoothing=smoothing, max_iterations=1500, settings=settings)
    return CyclicSolution(frequency, task, t, target, res.u, "full", {"full": res.status}, res.seconds), res


@dataclass
class Evaluation:
    t: np.ndarray
    force: np.ndarray  # F_CE/F_max = Q1/Q̂1
    gain: float
    phase: float  # deg
    rms_error: float  # forward force vs target at the nodes, relative to the target's peak


def forward_evaluation(params, solution, settings=DEFAULT_SETTINGS):
    """The low-pass study's forward run, gain and phase (docs/model.md §11.8).

    CaFaXC at the task's joint angle driven by the cubic-spline excitation through the nodes (floored at u_min), one cycle from
    c = 0. Gain = 1 / max u; phase = −360° f (t_F − t_E) from the force peak and the peak of the 10 Hz
    low-pass-filtered excitation.

    Parameters
    ----------
    params : str or MuscleParameters
        The muscle.
    solution : CyclicSolution
        From `staged_excitation` or `full_model_excitation`.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings (``settings.u_min``: the excitation floor and lower bound).

    Returns
    -------
    Evaluation
        Time (s), force F_CE/F_max, gain (1/excitation), phase (deg) and the RMS error against the target
        relative to its peak.
    """
    params = preset(params)
    f, t = solution.frequency, solution.t
    settings = check_settings(settings)
    u_nodes = np.maximum(solution.u, settings.u_min)
    period = 1.0 / f
    run = simulate("cafaxc", params, Sampled(tuple(t), tuple(u_nodes)), FixedAngle(solution.task.angle), duration=period,
                   dt=period / 2000, initial={"c": 0.0}, settings=settings)
    force = run["Q1"] / params.q_hat[1]
    tu = np.linspace(0.0, period, 1000)
    u_up = np.interp(tu, t, u_nodes)
    b, a = butter(2, 10.0 / (0.5 * 999 / period))
    t_e = tu[np.argmax(filtfilt(b, a, u_up))]
    t_f = run.t[np.argmax(force)]
    rms = float(np.sqrt(np.mean((np.interp(t, run.t, force) - solution.target) ** 2)) / solution.target.max())
    return Evaluation(run.t, force, float(1.0 / u_up.max()), float(-360.0 * f * (t_f - t_e)), rms)
