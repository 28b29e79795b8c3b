"""Direct collocation (Hermite–Simpson, separated form) with IPOPT on the CasADi evaluation of the model equations.

The right-hand side is the one numba compiles (traced by `cafaxc.engines.casadi_engine.symbolic_rhs`),
with the smooth time-constant switch (§3.2, docs/design.md §2) so that gradients exist everywhere.
"""
from __future__ import annotations

import contextlib
import math
import signal
import threading
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..engines.casadi_engine import symbolic_rhs
from ..inputs import FixedAngle, Sampled
from ..models import get_model
from ..models.initial import fibre_equilibrium, mtu_length_at
from ..parameters import ParameterError, preset
from ..presets import default_angle
from ..settings import DEFAULT_SETTINGS, check_settings
from ..models.options import ModelOptions
from ..simulation import simulate
from .feasibility import acceptable_checked

SWITCH_WIDTH = 0.01  # smooth τ switch width (units of the activation state)

# IPOPT's linear solver in the casadi wheel (MUMPS) is not thread-safe: two solves running at once in one process
# can crash it (seen here as a segmentation fault). Every solve in this process takes this lock; run solves side
# by side in separate processes instead.
_IPOPT_LOCK = threading.Lock()


def hermite_simpson(opti, f, X, U, h, scale=None, node_args=None, mid_args=None, mid_controls=None, mid_states=None,
                    rhs_at=None):
    """Add separated Hermite–Simpson defects for ẋ = f(x, u, *args): x_mid = (x_i + x_{i+1})/2 + h/8 (f_i − f_{i+1}),
    x_{i+1} − x_i = h/6 (f_i + 4 f_mid + f_{i+1}), u_mid = (u_i + u_{i+1})/2. Known inputs: with ``node_args``
    alone, the left node's ``node_args[i]`` hold over interval i (§11.8); with ``mid_args`` too, each node and
    mid-point takes its own (``node_args[i]``, ``mid_args[i]``: a trajectory such as the MTU length sampled there;
    with a mapped ``f`` each argument may be a vector per node, one entry per muscle of a joint problem).
    X, U are scaled by ``scale``; returns the mid-point states (new variables, or ``mid_states`` when given: the
    caller's own, e.g. to tie them to other variables).
    ``mid_controls`` (vectorised form only): the controls at the mid-points, variables of their own (an algebraic
    variable such as a fibre velocity), instead of the mean of the nodes'. ``rhs_at`` (vectorised form only):
    (nodes, mid-points) scaled states at which f is evaluated instead of X and the mid-point states, expressions
    that the caller's constraints make equal to them (a substitution, e.g. the lifted closure of
    `cafaxc.control.redundancy.solve_joints`); the defects stay linear in X and the mid-point states."""
    n, N = X.shape
    scale = np.ones(n) if scale is None else np.asarray(scale, float)
    S = ca.DM(scale)
    Xm = opti.variable(n, N - 1) if mid_states is None else mid_states
    if isinstance(f, ca.Function) and mid_args is not None:  # vectorised: one mapped call per node set
        # each known input as a (width, nodes) matrix: a scalar per node is one row, a vector per node a column
        nodes = [ca.DM(np.asarray(a, float).reshape(N, -1).T) for a in zip(*node_args)]
        mids = [ca.DM(np.asarray(a, float).reshape(N - 1, -1).T) for a in zip(*mid_args)]
        at_nodes, at_mids = (X, Xm) if rhs_at is None else rhs_at
        Fn = f.map(N)(ca.repmat(S, 1, N) * at_nodes, U, *nodes)
        Um = 0.5 * (U[:, :-1] + U[:, 1:]) if mid_controls is None else mid_controls
        Fm = f.map(N - 1)(ca.repmat(S, 1, N - 1) * at_mids, Um, *mids)
        Hs = ca.DM(np.asarray(h, float).reshape(1, -1))
        fi, fj = Fn[:, :-1], Fn[:, 1:]
        Sm = ca.repmat(S, 1, N - 1)
        mid = Xm * Sm - 0.5 * (X[:, :-1] + X[:, 1:]) * Sm - ca.repmat(Hs / 8, n, 1) * (fi - fj)
        step = X[:, 1:] - X[:, :-1] - ca.repmat(Hs / 6, n, 1) * (fi + 4 * Fm + fj) / Sm
        opti.subject_to(ca.vertcat(mid, step) == 0)  # column-major: interval by interval, as the loop below orders them
        return Xm
    if mid_controls is not None or rhs_at is not None:
        raise ParameterError("'mid_controls' and 'rhs_at' need the vectorised form (a casadi.Function with mid_args)")
    args = node_args if node_args is not None else [()] * N
    held = node_args is not None and mid_args is None
    F = [f(X[:, i] * S, U[:, i], *args[i]) for i in range(N)]
    for i in range(N - 1):
        fm = f(Xm[:, i] * S, 0.5 * (U[:, i] + U[:, i + 1]), *(mid_args[i] if mid_args is not None else args[i]))
        fi, fj = (F[i], F[i + 1]) if not held else (F[i], f(X[:, i + 1] * S, U[:, i + 1], *args[i]))
        opti.subject_to(Xm[:, i] * S == 0.5 * (X[:, i] + X[:, i + 1]) * S + h[i] / 8 * (fi - fj))
        opti.subject_to(X[:, i + 1] - X[:, i] == h[i] / 6 * (fi + 4 * fm + fj) / S)
    return Xm


@contextlib.contextmanager
def _interrupts_kept():
    """While IPOPT runs: the exceptions that the handlers of SIGINT, SIGTERM and SIGHUP raise (Ctrl-C, `timeout`),
    kept in the yielded list. CasADi catches an exception raised inside IPOPT and ends the solve as a failure
    (``NonIpopt_Exception_Thrown``), so without this an interrupted solve looked like one that had not converged.
    Main thread only (elsewhere signals are not delivered); the handlers are restored after."""
    kept = []
    if threading.current_thread() is not threading.main_thread():
        yield kept
        return
    previous = {}

    def keep(signum, frame):
        try:
            previous[signum](signum, frame)
        except BaseException as exc:
            kept.append(exc)
            raise

    for name in ("SIGINT", "SIGTERM", "SIGHUP"):
        number = getattr(signal, name, None)
        handler = signal.getsignal(number) if number is not None else None
        if callable(handler):  # a default action or an ignored signal stays as it is
            previous[number] = signal.signal(number, keep)
    try:
        yield kept
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def constraint_jacobian(opti):
    """The constraint Jacobian of an Opti problem as one function of scalar operations, for `solve`'s ``jacobian``.

    The constraints are expanded into scalar operations (SX) and differentiated there, where the zeros of the
    sparse seeds drop out symbolically: evaluating it costs as much as the fully expanded problem's Jacobian, while
    the same Jacobian of the unexpanded graph (forward sweeps of mapped functions) costs ~7× more per iteration.

    Returns
    -------
    casadi.Function
        (x, p) -> (g, ∂g/∂x), IPOPT's ``nlp_jac_g``; built once, it serves every solve of the same problem.
    """
    constraints = ca.Function("nlp_g", [opti.x, opti.p], [opti.g]).expand()
    x, p = ca.SX.sym("x", opti.nx), ca.SX.sym("p", opti.np)
    g = constraints(x, p)
    return ca.Function("nlp_jac_g", [x, p], [g, ca.jacobian(g, x)], ["x", "p"], ["g", "jac_g_x"])


def lagrangian_hessian(opti):
    """The upper triangle of the Hessian of an Opti problem's Lagrangian, for `solve`'s ``hessian``.

    Differentiated on the problem's own graph (unexpanded: mapped calls stay calls, whose second derivatives are
    functions of one node each), as CasADi's ``nlpsol`` does with ``expand=False``.

    Returns
    -------
    casadi.Function
        (x, p, lam_f, lam_g) -> ∇²ₓₓ (lam_f f + lam_gᵀ g), upper triangle: IPOPT's ``nlp_hess_l``.
    """
    lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", opti.ng)
    hessian = ca.triu(ca.hessian(lam_f * opti.f + ca.dot(lam_g, opti.g), opti.x)[0])
    return ca.Function("nlp_hess_l", [opti.x, opti.p, lam_f, lam_g], [hessian], ["x", "p", "lam_f", "lam_g"],
                       ["triu_hess_gamma_x_x"])


def solve(opti, max_iterations=3000, tolerance=1e-8, ipopt_options=None, verbose=False, expand=True, jacobian=None,
          hessian=None):
    """IPOPT on an Opti problem; returns (solution or last iterate, success, status, iterations, seconds).

    ``expand``: CasADi expands the whole problem into scalar operations before differentiating it (fast iterations,
    set-up of seconds for hundreds of nodes); False keeps mapped right-hand sides as single call nodes (set-up
    ~10× shorter, each iteration ~40 % longer; the same optimum to IPOPT's tolerance). ``jacobian``: the
    constraint Jacobian built beforehand (`constraint_jacobian`), used instead of CasADi's with ``expand=False``:
    with mapped right-hand sides that are themselves scalar-expanded, the Hessian of the unexpanded graph costs
    what the expanded one does and builds in a fraction of a second, so only the Jacobian is expanded (the set-up
    of the 18-muscle gait cycle in ~1/3 of the CPU time, each iteration about as fast; docs/guide/opensim.md).
    ``hessian``: the Lagrangian Hessian built beforehand (`lagrangian_hessian`, e.g. compiled by
    `cafaxc.control.compiled.compiled`), with ``expand=False`` too.
    """
    ipopt = {"max_iter": int(max_iterations), "tol": tolerance, "print_level": 5 if verbose else 0, "sb": "yes",
             "max_cpu_time": 120.0, **(ipopt_options or {})}
    if (jacobian is not None or hessian is not None) and expand:
        raise ParameterError("'jacobian' and 'hessian' are the unexpanded problem's: pass them with expand=False")
    extra = {key: f for key, f in (("jac_g", jacobian), ("hess_lag", hessian)) if f is not None}
    opti.solver("ipopt", {"expand": bool(expand), "print_time": False, **extra}, ipopt)
    start = time.perf_counter()
    with _IPOPT_LOCK, _interrupts_kept() as interrupts:
        failure = None
        try:
            sol, success = opti.solve(), True
        except RuntimeError as exc:  # the last iterate is used even if the solver fails (§11.8)
            sol, success, failure = opti.debug, False, exc
    if interrupts:  # CasADi turned Ctrl-C (or SIGTERM) into a failed solve: stop, never go on to another attempt
        raise interrupts[0]
    try:
        stats = opti.stats()
    except RuntimeError:  # no statistics: the solver was never built (e.g. derivatives of the wrong size), not a
        raise failure from None  # failed solve; its own error, not Opti's "not solved yet"
    return sol, success, str(stats.get("return_status")), int(stats.get("iter_count", -1)), time.perf_counter() - start


@dataclass
class ControlResult:
    """The optimal excitation at the nodes, the collocated trajectory, and the solver's report.

    Attributes
    ----------
    t : numpy.ndarray
        Node times, s, shape (N,).
    u : numpy.ndarray
        Optimal excitation at the nodes, dimensionless in [u_min, 1].
    states : numpy.ndarray
        Collocated model states at the nodes, shape (N, n_states), in the units of the model's states.
    output : numpy.ndarray
        Tracked output at the nodes, F/F_max.
    target : numpy.ndarray
        The target at the nodes, F/F_max.
    status : str
        IPOPT's return status (``"Solve_Succeeded"`` when it converged).
    success : bool
        Whether IPOPT converged.
    iterations : int
        IPOPT iterations.
    seconds : float
        Wall time of the solve, s.
    rms_error : float
        RMS error of the collocated output relative to the target's peak, dimensionless.
    """

    t: np.ndarray
    u: np.ndarray
    states: np.ndarray  # (N, n_states) at the nodes
    output: np.ndarray  # tracked output at the nodes (F/F_max)
    target: np.ndarray
    status: str
    success: bool
    iterations: int
    seconds: float
    rms_error: float  # of the collocated output, relative to the target's peak

    def bound_limited(self, tolerance, u_min):
        """Nodes where the target is missed by more than ``tolerance`` × its peak with the excitation at a bound.

        Returns (floor, ceiling): the output above the target while u = ``u_min`` (less force is not possible
        there: passive force, or force that cannot decay faster), and below it while u = 1 (more force is not
        possible). At a converged least-squares optimum these residuals are the target's infeasibility.
        """
        miss = (self.output - self.target) / max(float(self.target.max()), 1e-9)
        low, high = self.u <= u_min + 1e-6, self.u >= 1.0 - 1e-6
        return int(np.sum((miss > tolerance) & low)), int(np.sum((miss < -tolerance) & high))

    def excitation(self, kind="linear"):
        """The excitation as a `Sampled` input for `cafaxc.simulate` (``kind="linear"``: as collocated)."""
        return Sampled(tuple(self.t), tuple(np.maximum(self.u, 0.0)), kind=kind)


def _output_expr(model, params, x, l_mt, output, settings):
    if output == "F_ce":
        i = model.state_names.index("Q1")
        return x[i] / model.q1_max(params)
    if output == "F_se":
        from ..models.layout import pack
        from ..models.stages import se_force_newton

        p = pack(params, ModelOptions(), model.q1_max(params), settings)
        return se_force_newton(l_mt, x[model.n_states - 1], p) / params.f_max
    raise ParameterError(f"'output' must be 'F_ce' or 'F_se', got {output!r}")


def _path_samples(mtu, params, t):
    """(l_mt, v_mt) at the nodes and at the interval mid-points of a known MTU path on the time axis of ``t``."""
    from ..inputs import mtu_from

    path = mtu_from(mtu)
    if not hasattr(path, "lengths"):
        raise ParameterError("'mtu' must be a LengthTrajectory (MTU length in m over the times of 't')")
    pp = path.piecewise(params, float(t[-1]))
    times = np.concatenate([t, 0.5 * (t[:-1] + t[1:])])
    k = np.maximum(np.searchsorted(pp.breaks, times, side="right") - 1, 0)
    s = times - pp.breaks[k]
    c = pp.coefficients[k]
    length = c[:, 0] + s * (c[:, 1] + s * (c[:, 2] + s * c[:, 3]))
    speed = c[:, 1] + s * (2 * c[:, 2] + 3 * s * c[:, 3])
    n = t.size
    return length[:n], speed[:n], length[n:], speed[n:]


def _settled_on_target(settled, output, params, target, u_lo, u_hi):
    """The settled run (``settled(u)``: a `Result` held at a constant excitation u) whose final ``output``
    (F/F_max) equals ``target``: brentq on u in [u_lo, u_hi], or the run at the nearer bound if out of reach."""
    from scipy.optimize import brentq

    def excess(u):
        run = settled(u)
        return float(getattr(run, output)[-1]) / params.f_max - target, run

    low, run_low = excess(u_lo)
    if low >= 0.0:
        return run_low
    high, run_high = excess(u_hi)
    if high <= 0.0:
        return run_high
    u = brentq(lambda v: excess(v)[0], u_lo, u_hi, xtol=1e-9, rtol=1e-12, maxiter=100)
    return settled(u)


def track_force(t, target, model="cafaxc", params="human-quadriceps", angle=None, *, mtu=None, output="F_ce",
                initial="rest", u_initial=None, switch_width=SWITCH_WIDTH, pe_smoothing=0.0, max_iterations=3000,
                tolerance=1e-8, guess=None, smoothing=0.0, ipopt_options=None, verbose=False, expand=True,
                settings=DEFAULT_SETTINGS, allow_unphysical=False):
    """Excitation u(t) in [u_min, 1] that makes a model produce a target force (direct collocation + IPOPT).

    The model (with its tendon) is discretised by Hermite–Simpson on the nodes ``t``, with the smooth
    time-constant switch, and solved by IPOPT through CasADi (docs/model.md §11.8). The MTU is isometric at
    ``angle``, or follows the known path ``mtu`` (its length and lengthening velocity enter every node and
    mid-point). The cost is pure tracking, Σ (y_i − target_i)², scaled by the target's peak, plus
    ``smoothing`` × Σ (u_{i+1} − u_i)².

    Parameters
    ----------
    t : array_like
        Node times, s, strictly increasing (at least 3).
    target : array_like
        Target force at the nodes, F/F_max (non-negative).
    model : str or Model, default "cafaxc"
        A model with a moment-form right-hand side (``"cafaxc"``, ``"dm"``, ``"hill"``, ``"cafac"``).
    params : str or MuscleParameters, default "human-quadriceps"
        The muscle.
    angle : float, optional
        Joint angle, deg (default: `cafaxc.presets.default_angle`); ignored when ``mtu`` is given.
    mtu : LengthTrajectory, optional
        The MTU length, m, over time on the time axis of ``t`` (s); None: isometric at ``angle``.
    output : {"F_ce", "F_se"}, default "F_ce"
        The tracked force: contractile element (Q1/Q̂1) or tendon.
    initial : {"rest", "steady", "target"}, default "rest"
        The state at ``t[0]``: the rest state of docs/model.md §10, the isometric steady state at the first
        node's MTU length under the first guessed excitation (for a target that does not start at rest), or
        ``"target"``: the isometric steady state there whose output equals the first target (the constant
        excitation found by root finding in [u_min, 1]; the nearer bound when the target is outside its reach).
    u_initial : float, optional
        Excitation fixed at the first node (the paper's u_min); None leaves it free.
    switch_width : float
        Width of the tanh time-constant switch, dimensionless (excitation − activation).
    pe_smoothing : float, default 0.0
        Width over which the parallel-elastic slack kink is rounded, units of ℓ_opt (`ModelOptions.pe_smoothing`;
        0: exact). A fibre that crosses its PE slack length makes IPOPT cycle on the kink of the exact stiffness.
    max_iterations : int, default 3000
        IPOPT iteration limit.
    tolerance : float, default 1e-8
        IPOPT convergence tolerance.
    guess : array_like, optional
        Initial guess of the excitation at the nodes (default: quasi-static, target / f_L).
    smoothing : float, default 0.0
        Weight of the penalty on node-to-node changes of u, dimensionless.
    ipopt_options : dict, optional
        Extra IPOPT options.
    verbose : bool, default False
        Print IPOPT's iterations.
    expand : bool, default True
        Expand the problem into scalar operations before IPOPT (see `solve`); False sets up faster on many nodes.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings; ``settings.u_min`` is the lower bound of the excitation and the rest state's floor.
    allow_unphysical : bool, default False
        Passed to the simulations of the initial guess and of ``initial="steady"`` or ``"target"``
        (`cafaxc.simulate`): True accepts a first node whose resting fibre lies outside [0.5, 2] ℓ_opt (an OpenSim
        model's geometry, `cafaxc.opensim.track`).

    Returns
    -------
    ControlResult
        The excitation at the nodes, the collocated states and IPOPT's status; ``.excitation()`` turns it into an
        input for `cafaxc.simulate`.

    Raises
    ------
    ParameterError
        If the nodes, target, path or ``initial`` are invalid, or the target exceeds what the muscle can produce.
    """
    from ..equations.elements import force_length
    from ..inputs import LengthTrajectory

    model = get_model(model)
    if model.muscle_class is not None:
        raise ParameterError(f"track_force tracks the models of MuscleParameters (cafaxc, dm, hill, cafac); "
                             f"'{model.name}' runs an OpenSim class's own parameters: solve its excitations with "
                             f"cafaxc.opensim.solve(..., model='opensim') instead")
    params = preset(params)
    settings = check_settings(settings)
    t = np.asarray(t, float)
    target = np.asarray(target, float)
    if t.ndim != 1 or t.shape != target.shape or t.size < 3:
        raise ParameterError("'t' and 'target' must be 1-D arrays of the same length (at least 3 nodes)")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(target))) or np.any(np.diff(t) <= 0):
        raise ParameterError("'t' must be strictly increasing and 't', 'target' finite")
    if model.rhs is None:
        raise ParameterError(f"model '{model.name}' has no moment-form right-hand side for optimal control")
    if initial not in ("rest", "steady", "target"):
        raise ParameterError(f"'initial' must be 'rest', 'steady' or 'target', got {initial!r}")
    if target.min() < 0:
        raise ParameterError("target force must be non-negative")
    u_lo, u_hi = settings.u_min, 1.0
    N = t.size
    if mtu is None:
        angle = default_angle(params) if angle is None else float(angle)
        l_node = np.full(N, mtu_length_at(params, angle))
        v_node, l_mid, v_mid = np.zeros(N), np.full(N - 1, l_node[0]), np.zeros(N - 1)
        where = f"at {angle:g}°"
    else:
        l_node, v_node, l_mid, v_mid = _path_samples(mtu, params, t)
        where = "on its path"
    l_m0 = fibre_equilibrium(params, float(l_node[0]), settings.u_min)
    f_l0 = force_length(l_m0, params.l_opt, params.fl_width)
    capacity = 1.0 if mtu is not None else max(f_l0, 1e-3)
    if target.max() > 1.5 * capacity:
        raise ParameterError(f"target force peaks at {target.max():.3g} F_max, above what the muscle can produce "
                             f"{where} (about {capacity:.3g} F_max)")
    # u >= u_min is a bound of the problem, so the excitation floor max(u, u_min) of §3.1 is redundant here; it is
    # dropped (u_min = 0 in the traced equations) because its kink at the bound would stall IPOPT's dual steps
    f = symbolic_rhs(model, params, ModelOptions(switch_width=switch_width, pe_smoothing=pe_smoothing),
                     settings=settings.replace(u_min=0.0))
    n = model.n_states
    h = np.diff(t)
    u0 = np.clip(target / max(f_l0, 1e-3), u_lo, u_hi) if guess is None else np.clip(np.asarray(guess, float), u_lo,
                                                                                       u_hi)
    if initial == "rest":
        x_start = np.array(model.initial_state(params, l_m0, f_l0, settings.u_min))
    else:  # the isometric steady state under a constant excitation: settle for 2 s at the first node's length
        def settled(u):
            still = LengthTrajectory((0.0, 1.0), (float(l_node[0]), float(l_node[0])))
            return simulate(model, params, float(u), still, t_out=np.array([0.0, 2.0]), settings=settings,
                            allow_unphysical=allow_unphysical)

        settle = settled(u0[0]) if initial == "steady" else _settled_on_target(settled, output, params, target[0],
                                                                               u_lo, u_hi)
        x_start = np.array([settle.states[nm][-1] for nm in model.state_names])
        if initial == "target":
            u0[0] = float(settle.u[-1])

    opti = ca.Opti()
    X = opti.variable(n, N)
    U = opti.variable(1, N)
    scale = np.ones(n)  # activation states are O(1); moments O(0.1); the fibre length in metres
    scale[model.state_names.index("l_ce")] = l_m0
    Xm = hermite_simpson(opti, f, X, U, h, scale, node_args=[(l_node[i], v_node[i]) for i in range(N)],
                         mid_args=[(l_mid[i], v_mid[i]) for i in range(N - 1)])
    S = ca.DM(scale)
    opti.subject_to(X[:, 0] == x_start / scale)  # (a free steady state, f(x_0) = 0, leaves IPOPT badly scaled)
    if u_initial is not None:
        opti.subject_to(U[0] == u_initial)
    opti.subject_to(opti.bounded(u_lo, U, u_hi))
    y = ca.vertcat(*[_output_expr(model, params, X[:, i] * S, l_node[i], output, settings) for i in range(N)])
    peak = max(float(target.max()), 1e-9)
    opti.minimize(ca.sumsqr((y - target) / peak) + smoothing * ca.sumsqr(U[1:] - U[:-1]))
    # initial guess: a forward simulation of the guessed (default: quasi-static) excitation, at tolerances tight
    # enough that the guess is that response (to ~1e-8), not the default tolerances' step-dependent ~1e-5 error
    # (IPOPT's convergence at 2 Hz was seen to flip on differences of that size in its start)
    times = np.concatenate([t, 0.5 * (t[:-1] + t[1:])])
    order = np.argsort(times)
    path = LengthTrajectory(tuple(times[order] - t[0]), tuple(np.concatenate([l_node, l_mid])[order]))
    sim = simulate(model, params, Sampled(tuple(t - t[0]), tuple(u0), kind="linear"), path, t_out=t - t[0],
                   initial=dict(zip(model.state_names, x_start)), settings=settings, rtol=1e-8, atol=1e-10,
                   allow_unphysical=allow_unphysical)
    xg = np.column_stack([sim.states[nm] for nm in model.state_names]) / scale
    opti.set_initial(X, xg.T)
    opti.set_initial(Xm, 0.5 * (xg[:-1] + xg[1:]).T)
    opti.set_initial(U, u0)
    sol, success, status, iterations, seconds = solve(opti, max_iterations, tolerance, ipopt_options, verbose,
                                                      expand)
    success, status = acceptable_checked(sol, opti, success, status, ipopt_options)
    u = np.clip(np.array(sol.value(U)).ravel(), u_lo, u_hi)  # IPOPT relaxes bounds by ~1e-8; report them exact
    x = (np.array(sol.value(X)).reshape(n, N) * scale[:, None]).T
    out = np.array(sol.value(y)).ravel()
    rms = float(np.sqrt(np.mean((out - target) ** 2)) / peak)
    return ControlResult(t, u, x, out, target, status, success, iterations, seconds, rms)
