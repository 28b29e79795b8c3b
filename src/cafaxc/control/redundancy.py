"""Muscle redundancy at the joints: static optimization, and direct collocation of every selected muscle's
dynamics jointly with Σ moment arm × tendon force + reserve = joint moment at every node and coordinate.

The joint side is a `JointProblem` (sample times, MTU lengths, moment arms, joint moments; no OpenSim here). Static
optimization (`static_optimization`) treats each muscle as an ideal force generator at its force–length–velocity on
a rigid tendon and solves one bounded least-squares problem per time. The joint solve (`solve_joints`) collocates
the full dynamics of any model with a CasADi right-hand side (`MuscleDynamics`, built by `dynamics_of` from a
`cafaxc.models.Model`: ``cafaxc``, ``hill``, ``dm``, ``cafac``; or, muscle by muscle, `class_dynamics` of an OpenSim
class's own parameter set: ``model="opensim"``) by separated Hermite–Simpson on one IPOPT problem
with exact sparse derivatives, warm-started from static optimization; every contraction of the project's stages in
its implicit form by default (`MuscleDynamics.given_velocity`): the DM-type (CaFaXC, DM) with the force-rate
compatibility a residual, the Hill-type (``hill``, ``cafac``) with the force equilibrium F_CE = a F_max y(ṽ_M) a
residual (`cafaxc.models.stages.hill_contraction_rounded`: no division by the activation; the force–velocity
kink at isometric blended over the smooth switch width, and the two kinks at zero force, the tendon's at slack and
the CE force's clamp, rounded: `HILL_ROUNDING`, collocation-side approximations; with ``slack_rounding``, a
compliant DM-type tendon's kink at slack rounded the same way). Round trips and the isometric
pulse converge for all four, and so does the 18-muscle gait cycle with the Hill model. A muscle on a rigid tendon
(`MuscleParameters.rigid_tendon`, OpenSim's ``ignore_tendon_compliance``) has its fibre on the path's geometry
(`dynamics_of` with ``rigid_tendon=True``: one dynamics object per model and kind of tendon, mapped apart).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..analysis.delays import MAX_LAG, ONSET_FRACTION, excitation_force_delay  # noqa: F401 (API)
from ..equations.crossbridge import dm_kinetics, rate_scale
from ..equations.elements import force_length, pe_force, se_strain
from ..equations.hill import hill_force_velocity_factor
from ..equations.pennation import pennation_cosine
from ..models import get_model
from ..models import layout
from ..models.catalog import MODELS
from ..models.options import ModelOptions
from ..models.stages import (dm_ce_force, dm_contraction_implicit, dm_tendon_force, fibre_cosine, fibre_length,
                             hill_ce_force_rounded, hill_contraction_rounded, hill_fibre_rate, hill_rigid_forces,
                             overlap, pe_force_newton, se_force_newton, se_force_rounded)
from ..parameters import MuscleParameters, ParameterError
from ..settings import DEFAULT_SETTINGS, check_settings
from .collocation import SWITCH_WIDTH, constraint_jacobian, hermite_simpson, lagrangian_hessian, solve
from .compiled import compiled
from .feasibility import acceptable_checked

COSTS = ("excitation2", "activation3")
FORMULATIONS = ("implicit", "explicit")
# IPOPT's barrier updates tried in turn until one converges (unless ``ipopt_options`` names one): the adaptive update
# converges where the monotone default fails on the nine right-leg muscles of the walk, 0.62–1.0 s, dt 0.02 s (explicit
# form: restoration failure; implicit: the iteration limit), and fails (restoration) where the monotone one converges
# on the DM isometric pulse of tests/test_redundancy.py
BARRIER_STRATEGIES = ("adaptive", "monotone")
INITIAL_ACTIVATIONS = ("steady", "free")
# How the NLP's derivatives are built (`solve_joints`' ``construction``): "expanded" (the default), the whole problem
# expanded into scalar operations before CasADi differentiates it; "mapped", each node's functions of all muscles
# expanded once (`_stacked`) and mapped over the nodes, the Hessian of that graph and the constraint Jacobian of its
# expansion (`cafaxc.control.collocation.constraint_jacobian`, built once for every barrier strategy). The same
# derivatives to rounding, the same optimum; on the 18-muscle gait cycle (dt 0.02 s) the derivatives build in ~1/3 of
# the CPU time mapped, each evaluates about as fast, but the rounding differences take IPOPT's adaptive barrier on
# another path: 1000 iterations unconverged instead of 284 (benchmarks/bench_construction.py, docs/guide/opensim.md)
# "compiled": the mapped construction with its Lagrangian Hessian compiled by gcc (`cafaxc.control.compiled`: the
# same values bit for bit, so the same IPOPT path as "mapped"; each Hessian evaluation ~3.4× faster)
CONSTRUCTIONS = ("expanded", "mapped", "compiled")
# Lower bound of the activation states at a free first node (``initial_activation="free"``, = the default u_min):
# on the nine right-leg muscles of the walk, 0.62–1.0 s, dt 0.02 s, a bound of 0 without the state floors ended in a
# restoration failure (r → 0, Q0 < 0: the moment closure degenerate); 0.01 without the floors converged in 571
# iterations, 0.01 with them in 155 and 0.001 with them in 118 (reserves 1.4 %, 3.9 %, 0.9 % of the ID RMS)
FREE_START_FLOOR = 0.001
RESERVE_WEIGHT = 1000.0  # weight of Σ (reserve / coordinate's ID RMS)² against Σ u² (both integrated over time)
EMG_WEIGHT = 1.0  # weight of Σ (u − s·EMG)² in the cost when EMG is tracked
# Weight of Σ (u_{i+1} − u_i)² / (number of intervals): with calcium rising in 2 ms and falling in 50 ms (τ_act ≪ node
# spacing ≪ τ_deact) an excitation alternating node to node drives more force for the same Σ u² than a steady one,
# so without it the solved excitations chatter at the mesh's resolution (seen on a round trip: ±0.2 node to node)
SMOOTHING = 10.0
# Floors of the (scaled) states at the nodes: ℓ_M > 0.05 ℓ_opt, and the cross-bridge moments Q0 (bound fraction) and
# Q2 non-negative: their exact trajectories are, but without the floors IPOPT's iterates on the 18-muscle gait cycle
# reach Q0 = −1.7 Q̂0, Q2 = −1e4 Q̂2 (gastroc_r at the second node, with r = −0.5), where the DM closure's rates are
# 1e7 times their scale, and the solve ends in a restoration failure. Floors on c and r too made the three-ankle-muscle
# walk (tests/test_opensim_solve.py) stop at 1000 iterations; and the Q floors make the CaFaXC round trip
# (tests/test_redundancy.py) stop at 1000 iterations, so they are an option (``state_floors``), off by default
# (The closure's bounds below, on by default for CaFaXC and DM, keep Q0 and Q2 of one sign; with the mean bounds
# they imply the Q floors.)
STATE_FLOORS = {"l_ce": 0.05, "Q0": 0.0, "Q2": 0.0}
# The domain of the DM closure (docs/model.md §7.4) kept by constraints that every exact trajectory satisfies
# (``closure``, `closure_bounds`; the solve imposes the variance bound, `CLOSURE_SOLVE_MEAN`): at every node and
# mid-point the mean bridge strain p = Q1/Q0 within
# CLOSURE_MEAN = (p_lo, p_hi), as p_lo Q0 ≤ Q1 ≤ p_hi Q0 (linear, so IPOPT's iterates satisfy it after a full step),
# and the variance Q2/Q0 − p² ≥ CLOSURE_VARIANCE, as Q0 Q2 − Q1² ≥ CLOSURE_VARIANCE Q0² (a rotated cone: with the
# mean bounds it implies Q0, Q2 ≥ 0). Measured (numba forward simulations, 24 Dec; the paper's rates, which every
# imported muscle has): the 18 muscles of the walk under their static-optimization excitations and random steps
# (u_min–1, held 20–150 ms), nodes and mid-points of 0.62–1.85 s at 0.01 s: p in [−0.016, 1.87], variance ≥ 0.053;
# the 39 right-leg muscles of Rajagopal 2016 (semimem_r apart) likewise: p in [−0.064, 2.01], variance ≥ 0.053; the
# isovelocity steady states at |ṽ_M| ≤ v_max and ρ = 0.001–1: p in [−0.87, 2.53], variance ≥ 0.061 (isometric
# maximum: p 0.614, variance 0.055 ≈ 1/18, the attachment density's); a fibre about ℓ_opt driven by fast steps at
# up to 2.8 v_max (tendon recoil; tests/test_closure_domain.py): p in [−1.3, 6.2], variance ≥ 0.049. Only a fibre
# at the end of its force–length range (f_L → 0, Q0 → 1e-4 Q̂0) went lower (0.039 at 0.7 v_max, 0.003 beyond
# v_max): `solve` warns of those muscles (`cafaxc.opensim.rest_fibre.below_overlap`). Rajagopal's ankle group (11
# muscles, dt 0.04 s): without the bounds 800 iterations unconverged (88.5 CPU s); the variance bound alone
# converged in 370, the mean bounds alone in 768 (at a variance of −1.2: the closure outside its domain), both in
# 227 with p in [−1.5, 3.2], 177 with these; κ = 0 instead of 0.02: 800, unconverged. The 18-muscle walk (dt 0.02 s):
# 322 iterations with the variance bound (336 with one BLAS thread), 284 (323) without (docs/guide/opensim.md)
CLOSURE_MEAN = (-2.5, 7.0)
CLOSURE_VARIANCE = 0.02
# The mean bounds the joint solve imposes (None: the variance bound alone). With both, the ankle group converged
# faster (177 iterations against 370), but on the walk's three ankle muscles over 0.62–1.0 s (dt 0.02 s,
# tests/test_opensim_solve.py) they took IPOPT to a worse local optimum (cost 0.1139 against 0.1055, soleus_r's lag
# 40 ms against 64 ms) although no bound was active there; the variance bound alone reaches the optimum of the
# solve without bounds (cost 0.105479, 37 iterations against 40)
CLOSURE_SOLVE_MEAN = None
# Half-width (units of v_max ℓ_opt) over which the implicit form blends Thelen2003's force–velocity kink at isometric
# (its slope doubles there, eq. 6): on the 18-muscle walk (Thelen muscles, one gait cycle, dt 0.02 s) IPOPT cycled
# for 2000 iterations with the kink, converged in 577 with a width of 0.01 and in 366 with 0.002 (reserves ≤ 0.7 %
# of the ID RMS); the blend moves the force by at most 0.0014 a f_L/(0.25 + 0.75a) (tests/test_redundancy.py)
FV_KINK_WIDTH = 0.002
GUESS_EXCITATION = 0.1  # the flat warm start of muscles without a static optimization (OpenSim classes' own sets)
PE_SMOOTHING = 0.01  # PE slack kink rounded over 1 % of ℓ_opt, as in cafaxc.opensim.track (walking fibres cross it)
# Lower bound of a Hill-type model's drive activation (hill: a, cafac: r) at the nodes, as a fraction of u_min: the
# exact state stays ≥ u_min, but its force–velocity relation has a^-0.3, and IPOPT's iterates that took a to 0 and
# below (where the equations floor it at 1e-12) needed a regularisation of 1e8 for 130 iterations: on the Hill round
# trip of tests/test_redundancy.py 437 iterations (adaptive barrier) without the bound, 102 with it
HILL_DRIVE_FLOOR = 0.5
# The Hill-type models' two kinks at zero force rounded in the collocation (`hill_contraction_rounded`; the
# simulation's equations keep them): the tendon's at slack over a strain of 1e-4 and the CE force's clamp at 0 over
# 1e-4 F_max. A resting muscle (u_min = 0.001) carries ~1e-3 F_max at a tendon strain of ~1e-4, so the rounding is of
# its size: F_T = 5e-4 F_max at ε_T = 0 for the paper's tendon, below the 1.4e-3 F_max the fibre at u_min can resist
# (a width of 1e-3 gave 5e-3 F_max there: the resting fibres' explicit rate ran to the eccentric asymptote, and the
# right-leg swing converged or not with the BLAS thread count). Measured on the gait cycle (dt 0.02 s): the exact
# kinks kept both barrier updates at 1000 iterations (the late-swing knee extensors shortening at their zero-load
# speed with the tendon at or below slack); rounded, the 18 muscles converge (docs/guide/opensim.md). The slack
# width can also round a compliant DM-type tendon (CaFaXC, DM: `solve_joints(..., slack_rounding=True)`): exact, the
# Rajagopal hip group's IPOPT iterates stalled on piri_r and glmin3_r with their tendons at slack in late stance
# (docs/guide/opensim.md)
HILL_ROUNDING = (1e-4, 1e-4)


@dataclass(frozen=True)
class JointProblem:
    """The joint side of a redundancy problem, on the samples of the motion.

    Attributes
    ----------
    t : ndarray (n,)
        Sample times, s, strictly increasing.
    muscles : tuple of str
        Muscle names.
    params : tuple of MuscleParameters
        One per muscle.
    lengths : ndarray (n, M)
        MTU path lengths, m.
    moment_arms : ndarray (n, M, C)
        Moment arm of each muscle about each coordinate, m.
    coordinates : tuple of str
        The coordinates balanced.
    moments : ndarray (n, C)
        Joint moments to be produced (inverse dynamics), N·m (N for a translation).
    """

    t: np.ndarray
    muscles: tuple
    params: tuple
    lengths: np.ndarray
    moment_arms: np.ndarray
    coordinates: tuple
    moments: np.ndarray

    def __post_init__(self):
        t = np.asarray(self.t, float)
        n, m, c = t.size, len(self.muscles), len(self.coordinates)
        if t.ndim != 1 or n < 4 or np.any(np.diff(t) <= 0) or not np.all(np.isfinite(t)):
            raise ParameterError("'t' must be at least 4 strictly increasing finite sample times (s)")
        if m == 0 or c == 0 or len(self.params) != m:
            raise ParameterError("a joint problem needs at least one muscle (with its parameters) and one coordinate")
        for name, value, shape in (("lengths", self.lengths, (n, m)), ("moment_arms", self.moment_arms, (n, m, c)),
                                   ("moments", self.moments, (n, c))):
            value = np.asarray(value, float)
            if value.shape != shape or not np.all(np.isfinite(value)):
                raise ParameterError(f"'{name}' must be finite with shape {shape}, got {value.shape}")
        if np.any(np.asarray(self.lengths) <= 0):
            raise ParameterError("'lengths' must be positive MTU lengths in m")

    def at(self, times):
        """(l_mt (k, M) m, v_mt (k, M) m/s, moment arms (k, M, C) m, moments (k, C)) at ``times`` (s): not-a-knot
        cubic splines through the samples (the velocity the derivative of the length spline)."""
        from scipy.interpolate import CubicSpline

        times = np.asarray(times, float)
        lengths = CubicSpline(self.t, np.asarray(self.lengths, float), axis=0)
        arms = CubicSpline(self.t, np.asarray(self.moment_arms, float), axis=0)(times)
        return lengths(times), lengths(times, 1), arms, CubicSpline(self.t, np.asarray(self.moments, float),
                                                                    axis=0)(times)


@dataclass
class JointSolution:
    """Excitations, states, tendon forces and reserves on the nodes of a solved `JointProblem`.

    Attributes
    ----------
    t : ndarray (N,)
        Node times, s.
    model : str
        The muscle model (``"so"`` for static optimization).
    muscles, coordinates : tuple of str
    excitation : ndarray (N, M)
        Excitation u (static optimization: activation), dimensionless.
    activation : ndarray (N, M)
        The model's force-driving activation state (r for CaFaXC, a for Hill and DM), dimensionless.
    states : ndarray (N, M, n_states)
        Every state of every muscle, in the units of ``state_names``.
    state_names : tuple of str
    tendon_force : ndarray (N, M)
        N.
    reserves : ndarray (N, C)
        Reserve moment of each coordinate, N·m (N for a translation).
    moments : ndarray (N, C)
        The joint moments balanced, at the nodes.
    moment_arms : ndarray (N, M, C)
        m, at the nodes.
    status : str
        IPOPT's return status (``"Solve_Succeeded"``), or that of static optimization.
    converged : bool
    iterations : int
    seconds : float
        Wall time of the solve (set-up and IPOPT), s.
    emg_scale : dict
        muscle -> fitted EMG scale, when EMG was tracked.
    violations : ConstraintViolations or None
        How far the returned point (IPOPT's last iterate when not converged) is from each constraint, per muscle,
        node and kind (joint solves only).
    lead_in : float
        Seconds solved before the first node and discarded (`solve_joints`' ``lead_in``); ``violations`` cover them.
    forward_tendon_force : ndarray (N, M) or None
        N: the tendon forces of the solved excitations run forward through the exact model (numba engine,
        `solve_joints`), from the states at the first node, the excitation linear between nodes; None for static
        optimization or when the run failed. `forward_reserve_fraction` and `forward_force_error` compare them.
    """

    t: np.ndarray
    model: str
    muscles: tuple
    coordinates: tuple
    excitation: np.ndarray
    activation: np.ndarray
    states: np.ndarray
    state_names: tuple
    tendon_force: np.ndarray
    reserves: np.ndarray
    moments: np.ndarray
    moment_arms: np.ndarray
    status: str
    converged: bool
    iterations: int
    seconds: float
    emg_scale: dict = field(default_factory=dict)
    violations: object = None
    lead_in: float = 0.0
    forward_tendon_force: np.ndarray = None

    def balance_residual(self):
        """Σ moment arm × tendon force + reserve − moment at every node and coordinate, (N, C)."""
        return np.einsum("nmc,nm->nc", self.moment_arms, self.tendon_force) + self.reserves - self.moments

    def delays(self, onset_fraction=ONSET_FRACTION, max_lag=MAX_LAG):
        """muscle -> `cafaxc.analysis.delays.Delay` from excitation to tendon force: the lag of their detrended
        cross-correlation, searched over 0–``max_lag`` s (force after excitation), and the onset-to-onset delay at
        ``onset_fraction`` of each range, s; each NaN with the reason where the window cannot tell it
        (`cafaxc.analysis.delays.excitation_force_delay`)."""
        return {m: excitation_force_delay(self.t, self.excitation[:, k], self.tendon_force[:, k], onset_fraction,
                                          max_lag) for k, m in enumerate(self.muscles)}

    def reserve_rms(self):
        """coordinate -> RMS of its reserve over the nodes (N·m)."""
        return {c: float(np.sqrt(np.mean(self.reserves[:, j] ** 2))) for j, c in enumerate(self.coordinates)}

    def __repr__(self):  # one line: the arrays (thousands of numbers) stay in the attributes
        fraction = self.reserve_fraction()
        worst = max(fraction, key=fraction.get) if fraction else None
        m, c = len(self.muscles), len(self.coordinates)
        return (f"JointSolution({self.model}, {m} muscle{'s' * (m != 1)}, {c} coordinate{'s' * (c != 1)}, "
                f"{self.window_label()}, {self.t.size} nodes, "
                + ("converged" if self.converged else "NOT converged") + f" ({self.status}, {self.iterations} "
                "iterations)" + (f", largest reserve {100 * fraction[worst]:.2f} % of the ID RMS ({worst})"
                                 if worst else "") + ")")

    def window_label(self):
        """The solved window as printed: ``"0.62-1 s"``, with ``" after a 0.2 s lead-in"`` when one was solved."""
        lead = f" after a {self.lead_in:.4g} s lead-in" if self.lead_in else ""
        return f"{self.t[0]:.4g}-{self.t[-1]:.4g} s{lead}"

    def reserve_fraction(self):
        """coordinate -> RMS of its reserve as a fraction of the RMS of its joint moment."""
        return _rms_fractions(self.reserves, self.moments, self.coordinates)

    def forward_reserve_fraction(self):
        """coordinate -> RMS of what the muscles run forward miss of the joint moment, M − Σ r F_forward (the
        reserve the exact model would need under the solved excitations), as a fraction of the moment's RMS; {}
        without a forward run. Above `reserve_fraction` by the collocation's discretisation error (the mesh, the
        blended τ switch) and the reserve itself."""
        if self.forward_tendon_force is None:
            return {}
        missed = self.moments - np.einsum("nmc,nm->nc", self.moment_arms, self.forward_tendon_force)
        return _rms_fractions(missed, self.moments, self.coordinates)

    def forward_force_error(self):
        """muscle -> RMS over the nodes of the forward minus the collocated tendon force, N; {} without a forward
        run."""
        if self.forward_tendon_force is None:
            return {}
        error = np.sqrt(np.mean((self.forward_tendon_force - self.tendon_force) ** 2, axis=0))
        return {m: float(e) for m, e in zip(self.muscles, error)}


def _rms_fractions(values, moments, coordinates):
    """coordinate -> RMS of ``values`` (N, C) over that of ``moments`` (N, C)."""
    return {c: float(np.sqrt(np.mean(values[:, j] ** 2)) / max(np.sqrt(np.mean(moments[:, j] ** 2)), 1e-12))
            for j, c in enumerate(coordinates)}


@dataclass
class ConstraintViolations:
    """Constraint violations of a joint solve's returned point, by kind, muscle and node: where an unconverged
    solve's infeasibility sits.

    Each violation is max(lower − g, g − upper, 0) of one constraint row g in the problem's own scaling (states
    divided by `MuscleDynamics.scale`, contraction residuals in F_max/s, balances divided by the coordinate's ID
    RMS); a row of an interval (collocation defect, mid-point) counts for both of its nodes.

    Attributes
    ----------
    t : ndarray (N,)
        Node times, s.
    muscles, coordinates : tuple of str
    muscle : dict
        kind -> (N, M) largest violation of that kind per node and muscle (kinds: ``"dynamics"`` the
        Hermite–Simpson defects, ``"contraction"`` the implicit form's residual, ``"fibre velocity"``,
        ``"start"`` the first node's consistency, ``"state floor"``, ``"closure"`` the domain of the DM closure
        (in the lifted form, ``moment_ratios``, the bound on the ratios: the default's divided by (Q0/Q̂0)²),
        ``"moment ratios"`` the lifted form's ties Q1 = Q0 p, Q2 = Q0 s, ``"excitation"``).
    balance : ndarray (N, C)
        Violation of Σ r F + τ = M per node and coordinate (in units of the coordinate's ID RMS).
    """

    t: np.ndarray
    muscles: tuple
    coordinates: tuple
    muscle: dict
    balance: np.ndarray

    def per_muscle(self):
        """muscle -> (largest violation, its kind, its time s), largest first."""
        rows = []
        for k, m in enumerate(self.muscles):
            kind, value = max(((kd, float(v[:, k].max())) for kd, v in self.muscle.items()), key=lambda kv: kv[1])
            rows.append((m, value, kind, float(self.t[int(np.argmax(self.muscle[kind][:, k]))])))
        return {m: (v, kd, tt) for m, v, kd, tt in sorted(rows, key=lambda r: -r[1])}

    def per_node(self):
        """(N,) largest violation of any constraint at each node."""
        return np.max([v.max(axis=1) for v in self.muscle.values()] + [self.balance.max(axis=1)], axis=0)

    def worst(self, count=10):
        """The ``count`` largest violations as (value, kind, muscle or coordinate, time s), largest first."""
        entries = [(float(v[i, k]), kind, self.muscles[k], float(self.t[i]))
                   for kind, v in self.muscle.items() for i, k in zip(*np.nonzero(v))]
        entries += [(float(self.balance[i, j]), "balance", self.coordinates[j], float(self.t[i]))
                    for i, j in zip(*np.nonzero(self.balance))]
        return sorted(entries, key=lambda e: -e[0])[:count]


def _violations(values, lower, upper, blocks, t, muscles, coordinates, start_rows):
    """`ConstraintViolations` from the constraint values and bounds of an Opti problem and ``blocks``:
    (kind, first row, last row + 1, layout) with layout ``"intervals"`` ((rows per interval, N−1) column-major, each
    muscle's rows given by the number of rows per muscle), ``"nodes"`` ((M, N) column-major), ``"mids"`` ((M, N−1)),
    ``"both"`` (M × (2N−1), nodes then mid-points, row-major by muscle), ``"balance"`` ((1, N) of coordinate j),
    ``"start"`` (rows of muscle ``start_rows[r]``), ``"states"`` (rows × N column-major of the muscle's states)."""
    values, lower, upper = (np.asarray(a, float).ravel() for a in (values, lower, upper))
    gap = np.maximum(np.maximum(lower - values, values - upper), 0.0)
    N, M = t.size, len(muscles)
    out = {}
    balance = np.zeros((N, len(coordinates)))

    def add(kind, per_node):
        out[kind] = np.maximum(out.get(kind, np.zeros((N, M))), per_node)

    def both_ends(per_interval):  # (N−1, M) -> (N, M): an interval's row counts for its two nodes
        ends = np.zeros((N, M))
        ends[:-1] = per_interval
        ends[1:] = np.maximum(ends[1:], per_interval)
        return ends

    for kind, first, last, layout, extra in blocks:
        g = gap[first:last]
        if layout == "intervals":  # extra: rows per muscle (each interval: mid then step, muscle by muscle)
            add(kind, both_ends(g.reshape(N - 1, 2, M, extra).max(axis=(1, 3))))
        elif layout == "nodes":
            add(kind, g.reshape(N, M))
        elif layout == "mids":
            add(kind, both_ends(g.reshape(N - 1, M)))
        elif layout == "both":
            v = g.reshape(2 * N - 1, M)
            add(kind, np.maximum(v[:N], both_ends(v[N:])))
        elif layout == "balance":
            balance[:, extra] = np.maximum(balance[:, extra], g)
        elif layout == "start":
            first_node = np.zeros((N, M))
            np.maximum.at(first_node[0], np.asarray(start_rows), g)
            add(kind, first_node)
        elif layout == "states":  # extra: the muscle of each bounded state row
            v = np.zeros((N, M))
            np.maximum.at(v, (np.repeat(np.arange(N), len(extra)), np.tile(extra, N)), g)
            add(kind, v)
    return ConstraintViolations(t, tuple(muscles), tuple(coordinates), out, balance)


# ---------------------------------------------------------------------------------------------- static optimization

def force_velocity(params, v_norm):
    """Hill force–velocity factor f_V at ṽ = v_M/ℓ_opt (1/s, + lengthening), elementwise: the Hill curve at a = 1,
    F_i = 1 (docs/model.md §4.1, §4.3) solved for the force (`hill_force_velocity_factor`); ṽ ≤ −v_max gives 0."""
    v = np.asarray(v_norm, float)
    args = (params.v_max, params.hill_curvature, params.hill_asymptote, params.hill_slope_factor)
    return np.array([hill_force_velocity_factor(float(x), *args) for x in v.ravel()]).reshape(v.shape)


def rigid_tendon_fibre(params, l_mt, v_mt):
    """(ℓ_M m, v_M m/s, cos α) of a fibre on a rigid tendon at MTU length ``l_mt`` (m) and velocity ``v_mt``
    (m/s): the fibre along the tendon is ℓ_MT − ℓ_T0, with constant-thickness pennation."""
    along = np.asarray(l_mt, float) - params.se_slack
    if np.any(along <= 0):
        raise ParameterError(f"muscle parameters '{params.name}': tendon slack length {params.se_slack:.4g} m "
                             f"exceeds the MTU length ({np.min(l_mt):.4g} m) on a rigid tendon")
    h = params.pennation_height
    l_m = np.hypot(along, h)
    cos_a = along / l_m
    return l_m, np.asarray(v_mt, float) * cos_a, cos_a


def _reserve_scale(moments):
    """Per-coordinate reserve unit: the RMS of its joint moment (1 N·m or N when it is zero)."""
    rms = np.sqrt(np.mean(np.asarray(moments, float) ** 2, axis=0))
    return np.where(rms > 1e-9, rms, 1.0)


def static_optimization(problem: JointProblem, times=None, *, reserve_weight=RESERVE_WEIGHT, reserve_scale=None,
                        lower=DEFAULT_SETTINGS.u_min) -> JointSolution:
    """Activations a ∈ [``lower``, 1] minimising Σ a² + w Σ (τ_j/s_j)² with Σ r F + τ = M at each time on its own.

    Each muscle is an ideal force generator along its tendon, F = (a F_max f_L(ℓ_M) f_V(v_M) + F_P(ℓ_M)) cos α, with
    ℓ_M, v_M on a rigid tendon (`rigid_tendon_fibre`), f_V of `force_velocity`. Eliminating the reserves τ makes each
    time one bounded linear least-squares problem (``scipy.optimize.lsq_linear``, exact). ``reserve_scale`` s_j
    (N·m) defaults to the RMS of each coordinate's moment; ``times`` (s) default to the problem's samples.
    """
    from scipy.optimize import lsq_linear

    clock = time.perf_counter()
    t = problem.t if times is None else np.asarray(times, float)
    l_mt, v_mt, arms, moments = problem.at(t)
    n, m = l_mt.shape
    active, passive = np.empty((n, m)), np.empty((n, m))
    for k, p in enumerate(problem.params):
        l_m, v_m, cos_a = rigid_tendon_fibre(p, l_mt[:, k], v_mt[:, k])
        f_l = np.array([force_length(x, p.l_opt, p.fl_width) for x in l_m])
        active[:, k] = p.f_max * f_l * force_velocity(p, v_m / p.l_opt) * cos_a
        passive[:, k] = np.array([pe_force(x, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length) for x in l_m]) * cos_a
    scale = _reserve_scale(moments) if reserve_scale is None else np.asarray(reserve_scale, float)
    weight = math.sqrt(reserve_weight) / scale
    a = np.empty((n, m))
    status = "Solve_Succeeded"
    for i in range(n):
        A = arms[i].T * active[i]  # (C, M): moment per unit activation
        rhs = moments[i] - arms[i].T @ passive[i]
        res = lsq_linear(np.vstack([np.eye(m), weight[:, None] * A]), np.concatenate([np.zeros(m), weight * rhs]),
                         bounds=(lower, 1.0), method="bvls", tol=1e-12)
        if not res.success:
            status = f"lsq_linear failed at t = {t[i]:.4g} s: {res.message}"
        a[i] = res.x
    force = a * active + passive
    reserves = moments - np.einsum("nmc,nm->nc", arms, force)
    return JointSolution(t, "so", tuple(problem.muscles), tuple(problem.coordinates), a, a, a[:, :, None],
                         ("a",), force, reserves, moments, arms, status, status == "Solve_Succeeded", n,
                         time.perf_counter() - clock)


# ---------------------------------------------------------------------------------------------- muscle dynamics

@dataclass(frozen=True)
class MuscleDynamics:
    """A muscle model as the joint solver uses it: CasADi functions over the model's flat parameter vector ``p``.

    Any model with a CasADi-traceable right-hand side goes through the solver in this form (`dynamics_of` builds it
    from a `cafaxc.models.Model`).

    Attributes
    ----------
    name : str
    state_names : tuple of str
    rhs : casadi.Function
        (x, u, l_mt, v_mt, p) -> ẋ (per s).
    tendon_force : casadi.Function
        (x, l_mt, v_mt, p) -> F_T (N).
    start : casadi.Function
        (x, u, l_mt, v_mt, p) -> residuals that vanish when x is a consistent start under excitation u (the first
        node).
    drive : int
        Index of the force-driving activation state (the ``activation3`` cost, the reported activation).
    pack : callable
        MuscleParameters -> numeric ``p`` (numpy array).
    scale : callable
        MuscleParameters -> typical magnitude of each state (the NLP's variables are the states divided by it).
    activation_states : tuple of str
        The activation chain (e.g. ``("c", "r")``): ``start``'s first residuals, one per state, tie them to the
        excitation (steady state under u); the others, the contraction's, hold at any activation.
    given_velocity : casadi.Function or None
        The implicit form: (x, u, l_mt, v_mt, w, p) -> (ẋ, residual) with the normalised fibre velocity
        w = v_M/ℓ_opt (1/s) given; the residual (F_max/s) of the contraction vanishes where ``rhs`` gives the same
        dℓ_M/dt = w ℓ_opt. None for models solved in the explicit form only.
    floors : dict
        state name -> lower bound at the nodes that the model's equations need (the Hill-type drive, whose
        force–velocity relation has a^-0.3: `HILL_DRIVE_FLOOR`).
    guess_rhs : casadi.Function or None
        The right-hand side of the simulation's own equations, where ``rhs`` differs from them (a Hill-type model's
        rounded kinks): the fibre velocities of the warm start, whose states a simulation made. None: ``rhs``.
    excitation_floor : float
        Lower bound of the excitation besides u_min (an OpenSim class's minimum activation; 0: none).
    """

    name: str
    state_names: tuple
    rhs: ca.Function
    tendon_force: ca.Function
    start: ca.Function
    drive: int
    pack: object
    scale: object
    activation_states: tuple = ()
    given_velocity: ca.Function = None
    floors: dict = field(default_factory=dict)
    guess_rhs: ca.Function = None
    excitation_floor: float = 0.0

    @property
    def n_states(self):
        return len(self.state_names)


def dynamics_of(model, options=None, settings=DEFAULT_SETTINGS, hill_rounding=HILL_ROUNDING,
                rigid_tendon=False, dm_slack_rounding=False, like=None) -> MuscleDynamics:
    """`MuscleDynamics` of a `cafaxc.models.Model` (or its name) with the project's one set of equations.

    The right-hand side and the tendon force are the model's own (`Model.rhs`, `Model.forces`), traced on CasADi
    symbols over the flat parameter vector of `cafaxc.models.layout` (option switches fixed from ``options``; the
    excitation floor is dropped, u ≥ u_min being a bound of the problem). The consistent start: the activation chain in
    steady state under u (each relaxation state equal to its input); with cross-bridge moments, their isometric steady
    state ψ(Q) = 0 at the drive ρ f_L (§7.1) and the tendon force equal to the fibre's, (F_CE + F_P) cos α.

    A Hill-type model (``hill``, ``cafac``) has, in all three (the tendon force, the fibre rate of either form, the
    force equilibrium), its two kinks at zero force rounded: ``hill_rounding`` = (tendon slack width in strain, CE
    clamp width in F_max), `HILL_ROUNDING` by default, (0, 0) the exact kinks
    (`cafaxc.models.stages.hill_contraction_rounded`). The simulation engines never round them. With
    ``dm_slack_rounding`` (`solve_joints` sets it for the implicit form with ``slack_rounding=True``) a compliant DM-type tendon (CaFaXC, DM) has
    its force's kink at slack rounded the same way (the first width; `se_force_rounded` in the tendon force and the
    start's equilibrium); its fibre velocity, the force-rate compatibility, is the model's own either way (with the
    toe's slope as the slack tendon's stiffness, §16 B3).

    ``rigid_tendon`` fixes the tendon at trace time (the `MuscleParameters` switch, one dynamics object per value;
    ``pack`` refuses a parameter set of the other kind): the fibre is the path's geometry and moves with it
    (`cafaxc.models.stages.fibre_length`), the tendon force is the fibre's, (F_CE + F_P) cos α (for the Hill-type
    models F_CE = a F_max y(v_MT cos α/ℓ_opt); for either, the clamp of F_T at 0 rounded over the CE clamp width
    above: `cafaxc.models.stages.dm_tendon_force`), the contraction residual of the implicit form
    ṽ_M − v_MT cos α/ℓ_opt and the start's fibre residual (ℓ_M − geometry)/ℓ_opt.

    A model with cross-bridge moments on element curves of its own (``cafaxc_own``: a `MuscleClass` with
    ``moment_start_forces`` and ``moment_contraction_implicit``) or with the Hill-type contraction on them
    (``hill_own``: ``hill_contraction_rounded``, the CE clamp rounded, the tendon its own curve, the explicit form
    the model's exact rate), compliant tendons only, is traced over its class's
    vector, its ``trace_slots`` (the family of curves) held as the numbers of the parameter set ``like``; ``pack``
    refuses a set that differs there (`muscle_dynamics` builds one object per family).
    """
    model = get_model(model)
    if model.rhs is None:
        raise ParameterError(f"model '{model.name}' has no moment-form right-hand side for the joint solve")
    cls = model.muscle_class
    if cls is not None and cls.moment_contraction_implicit is None and cls.hill_contraction_rounded is None:
        raise ParameterError(f"model '{model.name}' runs {cls.parameter_type.__name__} parameter sets and has no form "
                             "for the joint solve (OpenSim's classes: model 'opensim'; the own curves: 'cafaxc_own', "
                             "'hill_own')")
    if cls is not None and dm_slack_rounding:
        raise ParameterError(f"'slack_rounding' rounds the kink at slack of cafaxc's tendon curve; model "
                             f"'{model.name}' has the muscle's own tendon curve: leave it out")
    if cls is not None and like is None:
        raise ParameterError(f"model '{model.name}' runs {cls.parameter_type.__name__} parameter sets: "
                             "dynamics_of(..., like=PARAMETERS) names one whose curve family the trace takes")
    options = options or ModelOptions(switch_width=SWITCH_WIDTH, pe_smoothing=PE_SMOOTHING)
    settings = check_settings(settings)
    u_floor, settings = settings.u_min, settings.replace(u_min=0.0)
    names = tuple(model.state_names)
    chain = [names.index(s) for s in model.activation_states]
    i_l = names.index("l_ce")
    rigid = bool(rigid_tendon)
    if cls is None:
        option_values = layout.pack(_any_params().replace(rigid_tendon=rigid), options, 1.0, settings)
        constant_slots = layout.TRACE_CONSTANT_SLOTS
    else:  # the class's vector (its pack refuses a rigid tendon), its code-selecting slots those of ``like``
        option_values = cls.pack(like, options, settings)
        constant_slots = (*layout.TRACE_CONSTANT_SLOTS, *cls.trace_slots)

    def pack(params):
        if bool(params.rigid_tendon) != rigid:
            raise ParameterError(f"muscle parameters '{params.name}' have a {_tendon_kind(params.rigid_tendon)} "
                                 f"tendon; these {model.name} dynamics were built for a {_tendon_kind(rigid)} one "
                                 "(dynamics_of(..., rigid_tendon=...))")
        if cls is None:
            return layout.pack(params, options, model.q1_max(params), settings)
        packed = cls.pack(params, options, settings)
        if any(packed[i] != option_values[i] for i in cls.trace_slots):
            raise ParameterError(f"muscle parameters '{params.name}' have curves of another family than these "
                                 f"{model.name} dynamics were traced for (dynamics_of(..., like=...))")
        return packed

    size = option_values.size
    x, u, l_mt, v_mt = ca.SX.sym("x", len(names)), ca.SX.sym("u"), ca.SX.sym("l_mt"), ca.SX.sym("v_mt")
    p_sym = ca.SX.sym("p", size)
    p = [float(option_values[i]) if i in constant_slots else p_sym[i] for i in range(size)]
    own_hill = cls is not None and cls.hill_contraction_rounded is not None  # hill_own
    hill_type = "Q1" not in names and (cls is None or own_hill)  # hill, cafac: the stage of models/stages.py
    slack_width, clamp_width = hill_rounding

    def hill_contraction(v_n):
        """(dℓ_M/dt, residual) of the Hill-type stage at the normalised fibre velocity v_n, its kinks rounded (on a
        muscle's own curves only the CE clamp's: the tendon is its own curve)."""
        if own_hill:
            return cls.hill_contraction_rounded(x[chain[-1]], x[i_l], l_mt, v_n, p, clamp_width)
        return hill_contraction_rounded(x[chain[-1]], x[i_l], l_mt, v_mt, v_n, p, slack_width, clamp_width)

    dm_slack = slack_width if dm_slack_rounding else 0.0
    explicit = list(model.rhs(x, p, u, l_mt, v_mt))
    exact = ca.Function(f"{model.name}_rhs", [x, u, l_mt, v_mt, p_sym], [ca.vertcat(*explicit)])
    geometry_mismatch = (x[i_l] - fibre_length(x[i_l], l_mt, p)) / p[layout.L_OPT]  # a rigid tendon's fibre residual
    if hill_type and not rigid and not own_hill:  # the explicit form's fibre rate at the rounded CE force, as the
        # implicit form's has it (on the own curves the explicit form keeps the model's exact rate)
        force = hill_ce_force_rounded(l_mt, x[i_l], p, slack_width, clamp_width) / p[layout.F_MAX]
        explicit[i_l] = hill_fibre_rate(x[chain[-1]], x[i_l], force, p)
    rhs = ca.Function(f"{model.name}_rhs", [x, u, l_mt, v_mt, p_sym], [ca.vertcat(*explicit)]) if hill_type else exact
    if hill_type and rigid:
        tendon_force = hill_rigid_forces(x[chain[-1]], fibre_length(x[i_l], l_mt, p), v_mt, p, clamp_width)[0]
    elif hill_type and not own_hill:
        tendon_force = se_force_rounded(l_mt, x[i_l], p, slack_width)
    elif rigid:  # the fibre's force, its clamp at 0 rounded as the Hill-type CE force's
        tendon_force = dm_tendon_force(l_mt, fibre_length(x[i_l], l_mt, p), x[names.index("Q1")], p, clamp_width)
    elif dm_slack:  # a compliant DM-type tendon: its kink at slack rounded as the Hill-type's
        tendon_force = se_force_rounded(l_mt, x[i_l], p, dm_slack)
    else:
        tendon_force = model.forces(x, p, l_mt)[0]
    tendon = ca.Function(f"{model.name}_tendon", [x, l_mt, v_mt, p_sym], [tendon_force])
    residual = [x[chain[0]] - u] + [x[b] - x[a] for a, b in zip(chain, chain[1:])]
    if "Q1" in names:
        q = [x[names.index(s)] for s in ("Q0", "Q1", "Q2")]
        rho, l_m = x[chain[-1]], fibre_length(x[i_l], l_mt, p)
        s = rate_scale(rho, p[layout.MU])
        if cls is None:  # cafaxc's curves
            f_l, f_pe, cos_a = overlap(l_m, p), pe_force_newton(l_m, p), fibre_cosine(l_m, p)
            tendon_now = se_force_rounded(l_mt, l_m, p, dm_slack) if dm_slack else se_force_newton(l_mt, l_m, p)
        else:
            f_l, f_pe, tendon_now, cos_a = cls.moment_start_forces(l_m, l_mt, p)
        residual += [psi / p[layout.Q1_MAX] for psi in dm_kinetics(*q, rho * f_l, s * p[layout.F1],
                                                                   s * p[layout.G1], s * p[layout.G2],
                                                                   s * p[layout.G3])]
        fibre = (dm_ce_force(q[1], p) + f_pe) * cos_a
        residual.append(geometry_mismatch if rigid else (tendon_now - fibre) / p[layout.F_MAX])
    if hill_type:  # the Hill-type contraction driven by the last activation state: the fibre in isometric equilibrium
        residual.append(geometry_mismatch if rigid else hill_contraction(0.0)[1])
    start = ca.Function(f"{model.name}_start", [x, u, l_mt, v_mt, p_sym], [ca.vertcat(*residual)])
    # the implicit form (fibre velocity given) of the contraction driven by the last activation state
    w = ca.SX.sym("w")
    rates = None
    if "Q1" in names:  # the DM stage: the force-rate compatibility a residual
        implicit = dm_contraction_implicit if cls is None else cls.moment_contraction_implicit
        *contraction, mismatch = implicit(x[chain[-1]], *q, l_m, l_mt, v_mt, w, p)
        rates = dict(zip(("Q0", "Q1", "Q2", "l_ce"), contraction))
    elif hill_type:  # the Hill-type stage: the force equilibrium a residual
        fibre_rate, mismatch = hill_contraction(w)
        rates = {"l_ce": fibre_rate}
    given = None if rates is None else ca.Function(
        f"{model.name}_given_velocity", [x, u, l_mt, v_mt, w, p_sym],
        [ca.vertcat(*(rates.get(nm, explicit[i]) for i, nm in enumerate(names))), mismatch])

    def scale(params):
        typical = {"l_ce": params.l_opt, "Q0": params.q_hat[0], "Q1": params.q_hat[1], "Q2": params.q_hat[2]}
        return np.array([typical.get(n, 1.0) for n in names])

    floors = {names[chain[-1]]: HILL_DRIVE_FLOOR * u_floor} if hill_type else {}
    return MuscleDynamics(model.name, names, rhs, tendon, start, chain[-1], pack, scale,
                          tuple(names[i] for i in chain), given, floors, exact if hill_type else None)


def _class_model(params):
    """The registered model of the OpenSim class whose parameter type ``params`` is; one sentence if none."""
    model = next((m for m in MODELS.values() if m.muscle_class is not None
                  and isinstance(params, m.muscle_class.parameter_type)), None)
    if model is None or model.rhs is None or tuple(model.state_names) != ("a", "l_ce"):
        raise ParameterError(f"muscle parameters {getattr(params, 'name', params)!r}: no OpenSim muscle class with "
                             "the states (a, l_ce) runs this parameter type")
    return model


def has_implicit_form(params):
    """True if `class_dynamics` of ``params`` (an OpenSim class's parameter set) has the implicit form: a compliant
    tendon of a class with a ``contraction_implicit``."""
    return (_class_model(params).muscle_class.contraction_implicit is not None
            and not getattr(params, "rigid_tendon", False))


def class_dynamics(params, settings=DEFAULT_SETTINGS, switch_width=SWITCH_WIDTH,
                   kink_width=FV_KINK_WIDTH) -> MuscleDynamics:
    """`MuscleDynamics` of one muscle of an OpenSim class (``params`` of a class's own parameter type: a
    `cafaxc.models.muscle_class.MuscleClass` model, e.g. ``degroote2016``, ``millard2012``, ``thelen2003``).

    The class's packed parameters are fixed in the functions (its equations branch on its flags, e.g. the rigid
    tendon, at trace time); the ``p`` input is kept for the common signature and not used. The tendon force is the
    class's ``velocity_forces`` where it has them (a rigid tendon's force depends on the path's velocity). The
    consistent start: a = u and the fibre in OpenSim's equilibrium, moving with the path (tendon length constant,
    v_M = v_MT cos α; for a rigid tendon ℓ_M is the path's geometry). A compliant tendon of a class with a
    ``contraction_implicit`` (Thelen2003, DeGrooteFregly2016, Millard2012) has the implicit form
    (``given_velocity``: the force equilibrium a residual, in F_max) and its fibre bounded below by the class's
    minimum fibre length at the nodes (where the explicit form stops shortening). The excitation is bounded below
    by the class's resting activation (``excitation_floor``: Thelen's and Millard's ``minimum_activation``, else
    u_min): an excitation below it makes the same force (Millard clamps u; Thelen's a then drifts below
    ``minimum_activation``, where its clamped activation makes the same force), a flat direction on which IPOPT
    stalled on the right-ankle muscles of the walk (2000 iterations; 252 with ``minimum_activation`` = u_min). A
    class with a
    ``smooth_activation`` (Thelen2003, Millard2012) has its activation's time-constant switch blended over
    ``switch_width`` (default `SWITCH_WIDTH`), as the paper's models in the collocation; Thelen's force–velocity
    kink at isometric is blended over ṽ = ±``kink_width`` v_max ℓ_opt in the implicit form (`FV_KINK_WIDTH`; the
    explicit form keeps the kink). Both 0: the class's own equations exactly.
    """
    model = _class_model(params)
    p_num = model.muscle_class.packed(params, ModelOptions(), check_settings(settings).replace(u_min=0.0))
    x, u, l_mt, v_mt = ca.SX.sym("x", 2), ca.SX.sym("u"), ca.SX.sym("l_mt"), ca.SX.sym("v_mt")
    p_sym = ca.SX.sym("p", p_num.size)
    rates = list(model.rhs(x, p_num, u, l_mt, v_mt))
    if model.muscle_class.smooth_activation is not None:  # the time-constant switch blended (both forms)
        rates[0] = model.muscle_class.smooth_activation(u, x[0], p_num, switch_width)
    dx = ca.vertcat(*rates)
    forces = model.muscle_class.velocity_forces
    f_t = forces(x, p_num, l_mt, v_mt)[0] if forces is not None else model.forces(x, p_num, l_mt)[0]
    h = params.pennation_height
    if getattr(params, "rigid_tendon", False):
        fibre = (x[1] - ca.sqrt((l_mt - params.se_slack) ** 2 + h * h)) / params.l_opt
    else:
        cos_a = ca.sqrt(ca.fmax(x[1] ** 2 - h * h, 0.0)) / x[1]
        fibre = (dx[1] - v_mt * cos_a) / (params.v_max * params.l_opt)
    label = f"{model.name}_{params.name}"
    implicit = model.muscle_class.contraction_implicit
    given, floors = None, {}
    if has_implicit_form(params):
        w = ca.SX.sym("w")
        fibre_rate, mismatch = implicit(x[0], x[1], l_mt, w, p_num, kink_width)
        given = ca.Function(f"{label}_given_velocity", [x, u, l_mt, v_mt, w, p_sym],
                            [ca.vertcat(dx[0], fibre_rate), mismatch])
        floors = {"l_ce": getattr(params, "min_fibre_length", 0.0) / params.l_opt}
    resting = model.muscle_class.resting_excitation  # the excitation's lower bound (see the docstring)
    u_floor = 0.0 if resting is None else float(resting(p_num, check_settings(settings)))
    return MuscleDynamics(model.name, ("a", "l_ce"), ca.Function(f"{label}_rhs", [x, u, l_mt, v_mt, p_sym], [dx]),
                          ca.Function(f"{label}_tendon", [x, l_mt, v_mt, p_sym], [f_t]),
                          ca.Function(f"{label}_start", [x, u, l_mt, v_mt, p_sym], [ca.vertcat(x[0] - u, fibre)]),
                          0, lambda _: p_num, lambda q: np.array([1.0, q.l_opt]), ("a",), given, floors,
                          excitation_floor=u_floor)


def muscle_dynamics(problem, model, options=None, settings=DEFAULT_SETTINGS, dm_slack_rounding=False):
    """One `MuscleDynamics` per muscle of ``problem``: ``model`` a model (name, `Model` or `MuscleDynamics`) for
    all, a sequence of them (one per muscle), or ``"opensim"``: each muscle with its own OpenSim class
    (`class_dynamics` of its parameter set). Muscles of one model and one kind of tendon (``rigid_tendon``) share
    one object; ``dm_slack_rounding`` as in `dynamics_of`."""
    m = len(problem.muscles)
    if isinstance(model, str) and model == "opensim":
        width = SWITCH_WIDTH if options is None else options.switch_width
        return [class_dynamics(p, settings, switch_width=width) for p in problem.params]
    models = list(model) if isinstance(model, (list, tuple)) else [model] * m
    if len(models) != m:
        raise ParameterError(f"'model' must name one model per muscle ({m}), got {len(models)}")
    built = {}
    out = []
    for entry, params in zip(models, problem.params):
        if isinstance(entry, MuscleDynamics):
            out.append(entry)
            continue
        # the tendon (and a class's code-selecting slots: the curve family) fixed at trace time
        key = (id(entry), bool(getattr(params, "rigid_tendon", False)), _trace_key(entry, params, options, settings))
        if key not in built:
            built[key] = dynamics_of(entry, options, settings, rigid_tendon=key[1],
                                     dm_slack_rounding=dm_slack_rounding, like=params)
        out.append(built[key])
    if len({d.state_names for d in out}) > 1:
        raise ParameterError("the muscles of one joint solve must have models with the same states, got "
                             + ", ".join(sorted({f"{d.name} {d.state_names}" for d in out})))
    return out


def _trace_key(entry, params, options, settings):
    """The values of the ``trace_slots`` of ``params`` packed for the model ``entry`` (a `MuscleClass` model: its
    family of curves), () for a model of `MuscleParameters`."""
    cls = get_model(entry).muscle_class
    if cls is None or not cls.trace_slots:
        return ()
    packed = cls.pack(params, options or ModelOptions(), check_settings(settings))
    return tuple(float(packed[i]) for i in cls.trace_slots)


def _tendon_kind(rigid):
    return "rigid" if rigid else "compliant"


def _any_params():
    from ..parameters import preset

    return preset("human-quadriceps")


# ---------------------------------------------------------------------------------------------- joint collocation

def node_times(t0, t1, dt):
    """Uniform node times from ``t0`` to ``t1`` (s) with a step as close to ``dt`` as divides the window."""
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and 0 < dt <= t1 - t0):
        raise ParameterError(f"'dt' must be a positive node spacing (s) shorter than the window, got {dt!r}")
    return np.linspace(t0, t1, max(int(round((t1 - t0) / dt)), 2) + 1)


def _groups(dynamics):
    """[(MuscleDynamics, muscle indices)] of the muscles sharing one dynamics object, in first-use order."""
    groups = {}
    for k, d in enumerate(dynamics):
        groups.setdefault(id(d), (d, []))[1].append(k)
    return list(groups.values())


def _stacked(dynamics, packed, scalar=False):
    """Functions of all muscles at one node: f(X (M·n), U (M), L (M), V (M)) -> Ẋ, F(X, L, V) -> tendon forces (M),
    S(X, U, L, V) -> start residuals, S'(X, U, L, V) -> those of the contraction only (without the activation
    chain's); ``dynamics`` and ``packed`` one per muscle (muscles of one dynamics mapped).
    When every muscle has an implicit form, also g(X, [U; W] (2M), L, V) -> Ẋ at the normalised fibre velocities W
    and R(X, U, L, V, W) -> the contraction residuals (M)."""
    n, m = dynamics[0].n_states, len(dynamics)
    X, U, L, V = ca.MX.sym("X", n * m), ca.MX.sym("U", m), ca.MX.sym("L", m), ca.MX.sym("V", m)
    Xr = ca.reshape(X, n, m)
    W, UW = ca.MX.sym("W", m), ca.MX.sym("UW", 2 * m)
    dx, force, starts, free_starts, dx_given, mismatch = [None] * m, [None] * m, [], [], [None] * m, [None] * m
    implicit = all(d.given_velocity is not None for d in dynamics)
    for d, rows in _groups(dynamics):
        P = ca.DM(np.column_stack([packed[k] for k in rows]))
        args = (Xr[:, rows], U[rows].T, L[rows].T, V[rows].T)
        rates = d.rhs.map(len(rows))(*args, P)
        tendon = d.tendon_force.map(len(rows))(args[0], args[2], args[3], P)
        residuals = d.start.map(len(rows))(*args, P)
        starts.append(ca.vec(residuals))
        free_starts.append(ca.vec(residuals[len(d.activation_states):, :]))
        given = d.given_velocity.map(len(rows))(*args, W[rows].T, P) if implicit else None
        for j, k in enumerate(rows):
            dx[k], force[k] = rates[:, j], tendon[:, j]
            if implicit:
                dx_given[k], mismatch[k] = given[0][:, j], given[1][:, j]
    functions = [ca.Function("muscles_rhs", [X, U, L, V], [ca.vec(ca.horzcat(*dx))]),
                 ca.Function("muscles_force", [X, L, V], [ca.horzcat(*force).T]),
                 ca.Function("muscles_start", [X, U, L, V], [ca.vertcat(*starts)]),
                 ca.Function("muscles_free_start", [X, U, L, V], [ca.vertcat(*free_starts)])]
    if implicit:
        given_rhs = ca.Function("muscles_given", [X, U, L, V, W], [ca.vec(ca.horzcat(*dx_given))])
        functions += [ca.Function("muscles_given_rhs", [X, UW, L, V], [given_rhs(X, UW[:m], L, V, UW[m:])]),
                      ca.Function("muscles_mismatch", [X, U, L, V, W], [ca.vertcat(*mismatch)])]
    # ``scalar``: in scalar operations (a node's work as one instruction list): mapped over the nodes, an unexpanded
    # problem's derivatives then cost per iteration about what the whole problem's expansion does (`CONSTRUCTIONS`)
    return [f.expand() for f in functions] if scalar else functions


def closure_bounds(states, state_names, q_hat, mean=CLOSURE_MEAN, variance=CLOSURE_VARIANCE):
    """The closure's domain constraints g ≥ 0 of one or more muscles' cross-bridge moments (docs/model.md §7.4).

    ``states``: scaled states (the NLP's: each moment divided by its Q̂), rows ``state_names`` per muscle, muscle
    after muscle (n·M rows, any number of columns, numeric or CasADi); ``q_hat`` (M, 3) each muscle's Q̂. Returns
    (M, columns) arrays, each ≥ 0 where the closure is defined: Q1/Q̂0 − p_lo Q0/Q̂0 and p_hi Q0/Q̂0 − Q1/Q̂0 (the
    mean p = Q1/Q0 within ``mean``; left out when ``mean`` is None), then (Q0 Q2 − Q1² − ``variance`` Q0²)/(Q̂0 Q̂2)
    (the variance Q2/Q0 − p² ≥ ``variance``); see `CLOSURE_MEAN` for the measured range of exact trajectories.
    """
    n = len(state_names)
    q_hat = np.asarray(q_hat, float).reshape(-1, 3)
    M = q_hat.shape[0]
    y0, y1, y2 = (states[[k * n + state_names.index(s) for k in range(M)], :] for s in ("Q0", "Q1", "Q2"))
    return _closure_rows(y0, y1, y2, q_hat, mean, variance)


def ratio_closure_bounds(ratios, q_hat, mean=CLOSURE_MEAN, variance=CLOSURE_VARIANCE):
    """`closure_bounds` of the lifted form's ratios (2M rows: p̃ of each muscle, then s̃; `moment_ratio_states`):
    each bound divided by (Q0/Q̂0)^k, its degree k in Q0 (1 for the mean's, 2 for the variance's), so linear in p̃
    and s̃ (the variance's convex) and independent of Q0."""
    q_hat = np.asarray(q_hat, float).reshape(-1, 3)
    M = q_hat.shape[0]
    y1, y2 = ratios[:M, :], ratios[M:, :]
    ones = ca.DM.ones(y1.shape) if isinstance(y1, (ca.MX, ca.SX, ca.DM)) else np.ones(y1.shape)
    return _closure_rows(ones, y1, y2, q_hat, mean, variance)


def _closure_rows(y0, y1, y2, q_hat, mean, variance):
    """The bounds of `closure_bounds` of the scaled moments y = Q/Q̂ (M, columns) of muscles with Q̂ ``q_hat``."""
    columns = y0.shape[1]

    def per_muscle(values):
        return ca.repmat(ca.DM(values), 1, columns) if isinstance(y0, (ca.MX, ca.SX, ca.DM)) else values[:, None]

    ratio = per_muscle(q_hat[:, 1] / q_hat[:, 0])  # Q1 in units of Q̂0
    lo, hi = mean if mean is not None else (None, None)
    cross = per_muscle(q_hat[:, 1] ** 2 / (q_hat[:, 0] * q_hat[:, 2]))
    spread = per_muscle(q_hat[:, 0] / q_hat[:, 2])
    spread_row = y0 * y2 - cross * y1 * y1 - variance * spread * y0 * y0
    return (spread_row,) if mean is None else (ratio * y1 - lo * y0, hi * y0 - ratio * y1, spread_row)


def _ratio_maps(state_names, muscles):
    """Constant matrices (keep, from_q0, place) of `moment_ratio_states` for ``muscles`` muscles of ``state_names``
    (n·M rows): keep selects every row but Q1 and Q2, from_q0 puts each muscle's Q0 row in its Q1 and Q2 rows, place
    (n·M × 2M) puts the ratios' rows (p̃ of each muscle, then s̃ of each) in the Q1 and Q2 rows."""
    n = len(state_names)
    i0, i1, i2 = (state_names.index(s) for s in ("Q0", "Q1", "Q2"))
    keep, from_q0, place = np.eye(n * muscles), np.zeros((n * muscles, n * muscles)), np.zeros((n * muscles, 2 * muscles))
    for k in range(muscles):
        for j, i in enumerate((i1, i2)):
            keep[k * n + i, k * n + i] = 0.0
            from_q0[k * n + i, k * n + i0] = 1.0
            place[k * n + i, j * muscles + k] = 1.0
    return keep, from_q0, place


def moment_ratio_states(states, ratios, state_names, muscles):
    """The scaled states with Q1 and Q2 made of Q0 and the lifted closure's ratios (``solve_joints(...,
    moment_ratios=True)``).

    ``states``: n·M rows (``state_names`` per muscle, muscle after muscle), any columns, numeric or CasADi, each
    state divided by its scale (`MuscleDynamics.scale`); ``ratios`` (2M rows, the same columns): the normalised
    moments p̃ = (Q1/Q0)(Q̂0/Q̂1) of each muscle, then s̃ = (Q2/Q0)(Q̂0/Q̂2) of each (the mean and the mean square of
    the bound bridges' strain, in units of Q̂1/Q̂0 and Q̂2/Q̂0). Returns ``states`` with Q1/Q̂1 = (Q0/Q̂0) p̃ and
    Q2/Q̂2 = (Q0/Q̂0) s̃ (their own Q1, Q2 rows unused). `moment_ratios_of` is its inverse.
    """
    keep, from_q0, place = _ratio_maps(tuple(state_names), muscles)
    if isinstance(states, (ca.MX, ca.SX, ca.DM)) or isinstance(ratios, (ca.MX, ca.SX, ca.DM)):
        keep, from_q0, place = (ca.DM(ca.sparsify(ca.DM(a))) for a in (keep, from_q0, place))
        return ca.mtimes(keep, states) + ca.mtimes(from_q0, states) * ca.mtimes(place, ratios)
    return keep @ states + (from_q0 @ states) * (place @ ratios)


def moment_ratios_of(states, state_names, muscles):
    """The ratios (2M, columns) of `moment_ratio_states` of numeric scaled ``states``: each muscle's Q1 and Q2 rows
    divided by its Q0 row. Where Q0 ≤ 0 (no ratio: a guess outside the closure's domain) the muscle's median ratio
    over its other columns, or 1 (Q̂1/Q̂0, Q̂2/Q̂0: the isometric maximum's) if it has none."""
    states = np.asarray(states, float)
    n = len(state_names)
    out = np.empty((2 * muscles, states.shape[1]))
    for k in range(muscles):
        q0 = states[k * n + state_names.index("Q0")]
        valid = q0 > 0
        for j, name in enumerate(("Q1", "Q2")):
            ratio = np.divide(states[k * n + state_names.index(name)], q0, out=np.full(q0.shape, np.nan),
                              where=valid)
            out[j * muscles + k] = np.where(valid, ratio, np.median(ratio[valid]) if valid.any() else 1.0)
    return out


def check_switch_width(value, flag=""):
    """Refuse, in one sentence, a ``switch_width`` that is not a positive finite number (a bool included);
    ``flag``: the command's flag, named after the parameter (e.g. " (--switch-width)")."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) or not (
            math.isfinite(value) and value > 0):
        raise ParameterError(f"'switch_width'{flag} must be a positive number (units of the activation states), "
                             f"got {value!r}")


def solve_joints(problem: JointProblem, model="cafaxc", *, dt=0.01, window=None, cost="excitation2", reserve_weight=RESERVE_WEIGHT,
                 smoothing=SMOOTHING, emg=None, emg_weight=EMG_WEIGHT, guess=None, tolerance=1e-6, max_iterations=1000,
                 options=None, ipopt_options=None, verbose=False, settings=DEFAULT_SETTINGS,
                 state_floors=False, formulation=None, initial_activation="steady",
                 construction="expanded", closure=None, slack_rounding=False, lead_in=0.0,
                 moment_ratios=False, switch_width=None) -> JointSolution:
    """Excitations of every muscle of ``problem`` solved jointly with the muscles' full dynamics (direct collocation).

    Every muscle's model (`dynamics_of`: for CaFaXC calcium, facilitation, cross-bridge moments, contraction against
    a compliant tendon, pennation; the MTU length and velocity known inputs from the problem's splines) is
    discretised by separated Hermite–Simpson on uniform nodes ``dt`` apart; at every node and coordinate
    Σ moment arm × tendon force + reserve = joint moment (each coordinate's equation divided by the RMS of its
    moment); u ∈ [u_min, 1]; the first node starts consistent (`MuscleDynamics.start`). The cost, integrated over
    time (trapezoidal) and divided by the duration, is Σ u² (``cost="excitation2"``) or Σ a³ of the drive state
    (``"activation3"``) plus ``reserve_weight`` × Σ (τ_j / RMS of M_j)², plus ``smoothing`` × the mean of
    Σ (u_{i+1} − u_i)² over the intervals (`SMOOTHING`: without it the excitations chatter node to node), plus, with ``emg``, ``emg_weight`` ×
    Σ (u − s_m EMG_m)² with a scale s_m ≥ 0 per muscle fitted in the same problem. One IPOPT problem, exact sparse
    derivatives (the expanded CasADi graph); warm start: the quasi-static state of the static-optimization
    solution (``guess``, computed on the nodes when None).

    Parameters
    ----------
    problem : JointProblem
    model : str, Model, MuscleDynamics, a sequence of them (one per muscle), or "opensim"
        ``"opensim"``: each muscle with its own OpenSim class (`class_dynamics`; ``problem.params`` the classes'
        parameter sets, e.g. ``ImportedModel.native``).
    dt : float
        Node spacing, s.
    window : (float, float), optional
        Start and end of the nodes, s, inside the problem's samples (default: all of them; the splines of the known
        inputs are built on every sample either way).
    cost : {"excitation2", "activation3"}
    reserve_weight : float
    emg : dict, optional
        muscle -> (times s, envelope) of processed EMG to track; muscles not in it are not tracked.
    guess : JointSolution, optional
        A static-optimization solution (its excitations are interpolated to the nodes, the states are those of a
        forward simulation of them), or a joint solution of a model with the same states (its excitations and
        states interpolated to the nodes and mid-points: a re-solve, e.g. with another reserve weight, started
        from a solution; it must cover the window and have the problem's muscles). Default: static
        optimization of ``problem``; for muscles with parameters of their own (OpenSim classes), which static
        optimization does not run, a flat `GUESS_EXCITATION`.
    tolerance : float
        IPOPT's tolerance.
    settings : NumericalSettings
        ``settings.u_min`` is the lower bound of u.
    state_floors : bool
        Also bound the cross-bridge moments Q0, Q2 ≥ 0 at the nodes (`STATE_FLOORS`; ℓ_M ≥ 0.05 ℓ_opt always).
    closure : bool, optional
        Keep every muscle's cross-bridge moments where the DM closure is defined, at the nodes and mid-points: the
        variance Q2/Q0 − (Q1/Q0)² ≥ `CLOSURE_VARIANCE` (and the mean Q1/Q0 within `CLOSURE_SOLVE_MEAN` when that is
        set; `closure_bounds`: constraints every exact trajectory satisfies). Default: on for models with cross-bridge moments (CaFaXC,
        DM); True for a model without them is refused.
    initial_activation : {"steady", "free"}
        The first node: ``"steady"``, the activation chain in steady state under the first excitation (the
        muscles at rest before the window); ``"free"``, the activation states chosen by the solve in
        [`FREE_START_FLOOR`, 1] (a window cut out of a movement: the muscles enter it active), the cross-bridges and
        the fibre consistent with them either way (`MuscleDynamics.start` without the chain's residuals).
    formulation : {"implicit", "explicit"}, optional
        ``"implicit"`` (the default where every muscle's model has one, `MuscleDynamics.given_velocity`): the
        normalised fibre velocity is a variable at every node and mid-point and the contraction's residual a
        constraint (De Groote et al. 2016); ``"explicit"``: the fibre velocity of the model's right-hand side.
        Both collocate the same equations: at a solution the velocities agree.
    slack_rounding : bool
        The implicit form with each compliant CaFaXC/DM tendon's kink at slack rounded (`dynamics_of`'s
        ``dm_slack_rounding``: the Hill-type models' strain width, `HILL_ROUNDING`). Off by default: on the
        Gait10dof18musc cycle it stopped at 2000 iterations unconverged where the exact kink converges (1430); on the
        Rajagopal hip group it lowers the largest reserve of the unconverged last iterate from 6.9 % to 0.73 %
        (docs/guide/opensim.md, "Where the hip group stalled").
    moment_ratios : bool
        The lifted form of the DM closure (models with cross-bridge moments only): the normalised moments
        p̃ = (Q1/Q0)(Q̂0/Q̂1) and s̃ = (Q2/Q0)(Q̂0/Q̂2) become variables at every node and mid-point, the model's
        functions (the dynamics, the contraction, the tendon force, the first node) are evaluated at
        (Q0, Q0 p, Q0 s) (`moment_ratio_states`), the constraints Q1 = Q0 p, Q2 = Q0 s tie them to the states
        (kind ``"moment ratios"`` of `ConstraintViolations`), and the closure's bound is on the ratios alone (the
        variance s − p² ≥ `CLOSURE_VARIANCE`, convex: `ratio_closure_bounds`). The same collocated trajectories and
        optimum where Q0 > 0; the solution is returned in the usual states. Why: the closure's rates are
        homogeneous of degree one in (Q0, Q1, Q2), so their curvature in the moments scales as 1/Q0, and a resting
        muscle's (Q0/Q̂0 ≈ 4e-4) put entries of 5e7 into the dynamics' Hessian on the walk; in the ratios it is
        bounded, but a resting muscle's ratios are then nearly undetermined (they enter every constraint times Q0).
        Off by default: from the free first node it converged less often and more slowly on the walk (the cycle
        unconverged at 2000 iterations, where the default form converges in 1430); from rest with
        ``lead_in=0.2`` it converged the cycle in 470 iterations against 1959 (docs/guide/opensim.md, "Where the
        curvature is").
    construction : {"expanded", "mapped", "compiled"}
        How the derivatives are built (`CONSTRUCTIONS`): the same problem and optimum; "mapped" sets up ~3× faster,
        IPOPT's path may differ; "compiled" is "mapped" with the Hessian compiled by gcc (cached on disk: the same
        values and path as "mapped", faster iterations).
    lead_in : float
        Seconds solved before the window and then discarded (default 0): nodes about ``dt`` apart from
        ``window[0] − lead_in``, the first node started by ``initial_activation``, the balance, dynamics and cost
        there as in the window (the reserves' scaling that of the window). The muscles then enter the window in the
        states the motion before it leaves them, instead of a first node chosen by the solve (``"free"``) or at
        rest (``"steady"``). The solution covers the window; its ``violations`` cover every node solved.
    switch_width : float, optional
        Width (in units of the activation states) over which the activation chain's time-constant switch
        (τ_act/τ_deact, τ_fac/τ_def; an OpenSim class's own) is blended in the collocation (`SWITCH_WIDTH` when
        None; set in ``options`` instead when those are given). The forward run (`JointSolution.forward_tendon_force`)
        uses the exact switch: a narrower blend is closer to the model and harder for IPOPT.

    Returns
    -------
    JointSolution
    """
    if initial_activation not in INITIAL_ACTIVATIONS:
        raise ParameterError(f"'initial_activation' must be one of {', '.join(INITIAL_ACTIVATIONS)}, "
                             f"got {initial_activation!r}")
    if switch_width is not None:
        check_switch_width(switch_width)
        if options is not None:
            raise ParameterError("'switch_width' and 'options' both set the time-constant switch's width: give "
                                 "'options' with its switch_width, or 'switch_width' alone")
        options = ModelOptions(switch_width=float(switch_width), pe_smoothing=PE_SMOOTHING)
    if cost not in COSTS:
        raise ParameterError(f"'cost' must be one of {', '.join(COSTS)}, got {cost!r}")
    if construction not in CONSTRUCTIONS:
        raise ParameterError(f"'construction' must be one of {', '.join(CONSTRUCTIONS)}, got {construction!r}")
    if not (isinstance(reserve_weight, (int, float)) and reserve_weight > 0):
        raise ParameterError(f"'reserve_weight' must be a positive number, got {reserve_weight!r}")
    settings = check_settings(settings)
    clock = time.perf_counter()
    for name, flag in (("slack_rounding", slack_rounding), ("state_floors", state_floors)):
        if not isinstance(flag, (bool, np.bool_)):  # "no" is truthy: it would turn the option on
            raise ParameterError(f"'{name}' must be True or False, got {flag!r}")
    if slack_rounding and formulation == "explicit":
        raise ParameterError("'slack_rounding' rounds the tendon's kink at slack in the implicit form only; "
                             "formulation 'explicit' keeps the exact kink: leave one of them out")
    lo, hi = (float(problem.t[0]), float(problem.t[-1])) if window is None else (float(v) for v in window)
    if not problem.t[0] <= lo < hi <= problem.t[-1]:
        raise ParameterError(f"'window' ({lo:.6g}–{hi:.6g} s) must lie inside the problem's samples "
                             f"({problem.t[0]:.6g}–{problem.t[-1]:.6g} s)")
    t, first_in_window = _nodes_with_lead_in(problem, lo, hi, dt, lead_in)  # before the dynamics are traced
    dynamics = muscle_dynamics(problem, model, options, settings, dm_slack_rounding=bool(slack_rounding))
    dyn = dynamics[0]
    moments_model = "Q1" in dyn.state_names
    if slack_rounding and not moments_model:
        raise ParameterError(f"'slack_rounding' rounds the kink at slack of a compliant CaFaXC or DM tendon; model "
                             f"'{dyn.name}' has none (the Hill-type models' kinks are rounded always): leave it out")
    if closure is None:
        closure = moments_model
    if not isinstance(closure, (bool, np.bool_)) or (closure and not moments_model):
        raise ParameterError(f"'closure' must be True or False, and True only for a model with cross-bridge moments "
                             f"(Q0, Q1, Q2), got {closure!r} for model '{dyn.name}'")
    if not isinstance(moment_ratios, (bool, np.bool_)) or (moment_ratios and not moments_model):
        raise ParameterError(f"'moment_ratios' must be True or False, and True only for a model with cross-bridge "
                             f"moments (Q0, Q1, Q2), got {moment_ratios!r} for model '{dyn.name}'")
    N, M, C, n = t.size, len(problem.muscles), len(problem.coordinates), dyn.n_states
    h = np.diff(t)
    tm = 0.5 * (t[:-1] + t[1:])
    l_n, v_n, arms, moments = problem.at(t)
    l_m, v_m, _, _ = problem.at(tm)
    params = problem.params
    packed = [d.pack(p) for d, p in zip(dynamics, params)]
    _check_rigid_paths(problem, params, np.concatenate([l_n, l_m]), np.concatenate([v_n, v_m]))
    scale = np.concatenate([d.scale(p) for d, p in zip(dynamics, params)])
    f_all, force_all, start_all, free_start_all, *given = _stacked(dynamics, packed, construction != "expanded")
    if formulation is None:
        formulation = "implicit" if given else "explicit"
    if formulation not in FORMULATIONS:
        raise ParameterError(f"'formulation' must be one of {', '.join(FORMULATIONS)}, got {formulation!r}")
    if formulation == "implicit" and not given:
        raise ParameterError(f"model '{dyn.name}' has no implicit form (fibre velocity given); use "
                             "formulation='explicit'")

    opti = ca.Opti()
    X = opti.variable(n * M, N)
    U = opti.variable(M, N)
    R = opti.variable(C, N)  # reserves in units of each coordinate's moment RMS
    node_args, mid_args = [(l_n[i], v_n[i]) for i in range(N)], [(l_m[i], v_m[i]) for i in range(N - 1)]
    S = ca.DM(scale)
    v_limit = ca.DM(np.array([p.v_max for p in params]))  # normalised: |dℓ_M/dt| ≤ v_max ℓ_opt
    blocks = []  # (kind, first row, last row + 1, layout, extra) of the constraints, for `_violations`

    def mark(kind, first, layout, extra=None):
        blocks.append((kind, first, opti.ng, layout, extra))

    def mid_states():
        """The mid-points' states Xm (declared after the other variables, as `hermite_simpson` does), and the states
        at which the model's functions are evaluated (nodes, mid-points): X and Xm, or in the lifted form
        (``moment_ratios``) X and Xm with Q1 = Q0 p, Q2 = Q0 s of the ratios' variables (p̃ of each muscle, then
        s̃; tied to X and Xm below), with those variables."""
        Xm = opti.variable(n * M, N - 1)
        if not moment_ratios:
            return Xm, X, Xm, ()
        ratios = (opti.variable(2 * M, N), opti.variable(2 * M, N - 1))
        return (Xm, *(moment_ratio_states(Z, P, dyn.state_names, M) for Z, P in zip((X, Xm), ratios)), ratios)

    if formulation == "implicit":
        # De Groote et al. 2016's implicit form: the normalised fibre velocity W a variable at every node and
        # mid-point, the contraction's residual (the force-rate compatibility, not divided by its stiffness) a
        # constraint there; the bound |W| ≤ v_max is then a simple bound
        given_rhs, mismatch = given
        W, Wm = opti.variable(M, N), opti.variable(M, N - 1)
        Um = 0.5 * (U[:, :-1] + U[:, 1:])
        Xm, Xs, Xms, ratios = mid_states()
        first = opti.ng
        hermite_simpson(opti, given_rhs, X, ca.vertcat(U, W), h, scale, node_args=node_args, mid_args=mid_args,
                        mid_controls=ca.vertcat(Um, Wm), mid_states=Xm, rhs_at=(Xs, Xms))
        mark("dynamics", first, "intervals", n)
        first = opti.ng
        opti.subject_to(mismatch.map(N)(ca.repmat(S, 1, N) * Xs, U, ca.DM(l_n.T), ca.DM(v_n.T), W) == 0)
        mark("contraction", first, "nodes")
        first = opti.ng
        opti.subject_to(mismatch.map(N - 1)(ca.repmat(S, 1, N - 1) * Xms, Um, ca.DM(l_m.T), ca.DM(v_m.T), Wm) == 0)
        mark("contraction", first, "mids")
        first = opti.ng
        opti.subject_to(opti.bounded(-1.0, ca.vec(ca.horzcat(W, Wm) / ca.repmat(v_limit, 1, 2 * N - 1)), 1.0))
        mark("fibre velocity", first, "both")
    else:
        Xm, Xs, Xms, ratios = mid_states()
        first = opti.ng
        hermite_simpson(opti, f_all, X, U, h, scale, node_args=node_args, mid_args=mid_args, mid_states=Xm,
                        rhs_at=(Xs, Xms))
        mark("dynamics", first, "intervals", n)
    for Z, Zs, layout in ((X, Xs, "nodes"), (Xm, Xms, "mids")) if moment_ratios else ():
        for name in ("Q1", "Q2"):  # the lifted form's ties: Q1 = Q0 p, Q2 = Q0 s
            rows = [k * n + dyn.state_names.index(name) for k in range(M)]
            first = opti.ng
            opti.subject_to(Z[rows, :] - Zs[rows, :] == 0)
            mark("moment ratios", first, layout)
    F = force_all.map(N)(ca.repmat(S, 1, N) * Xs, ca.DM(l_n.T), ca.DM(v_n.T))  # (M, N) tendon forces, N
    rms = _reserve_scale(moments[first_in_window:])  # the window's: a lead-in does not reweigh the reserves
    for j in range(C):
        r_j = ca.DM(arms[:, :, j].T)  # (M, N)
        first = opti.ng
        opti.subject_to(ca.sum1(r_j * F) / rms[j] + R[j, :] == ca.DM((moments[:, j] / rms[j]).reshape(1, -1)))
        mark("balance", first, "balance", j)
    x0 = Xs[:, 0] * S
    first = opti.ng
    if initial_activation == "steady":
        opti.subject_to(start_all(x0, U[:, 0], ca.DM(l_n[0]), ca.DM(v_n[0])) == 0)
        start_rows = _start_rows(dynamics, False)
    else:  # the activation chain free in [FREE_START_FLOOR, 1] at the first node, the contraction consistent with it
        opti.subject_to(free_start_all(x0, U[:, 0], ca.DM(l_n[0]), ca.DM(v_n[0])) == 0)
        chain = [k * n + dyn.state_names.index(a) for k in range(M) for a in dyn.activation_states]
        opti.subject_to(opti.bounded(FREE_START_FLOOR, X[chain, 0], 1.0))
        start_rows = _start_rows(dynamics, True) + [i // n for i in chain]
    mark("start", first, "start")
    first = opti.ng
    u_lower = np.array([max(settings.u_min, d.excitation_floor) for d in dynamics])  # (M,)
    opti.subject_to(opti.bounded(ca.vec(ca.repmat(ca.DM(u_lower), 1, N)), ca.vec(U), 1.0))
    mark("excitation", first, "nodes")
    floors = STATE_FLOORS if state_floors else {"l_ce": STATE_FLOORS["l_ce"]}
    lower = np.concatenate([[max(floors.get(nm, -np.inf), d.floors.get(nm, -np.inf)) for nm in dyn.state_names]
                            for d in dynamics])
    bounded = [int(i) for i in np.flatnonzero(np.isfinite(lower))]
    first = opti.ng
    opti.subject_to(ca.vec(X[bounded, :]) >= ca.vec(ca.repmat(ca.DM(lower[bounded]), 1, N)))
    mark("state floor", first, "states", np.array(bounded) // n)
    if closure:
        # the variance bound alone (`CLOSURE_SOLVE_MEAN`)
        q_hat = [p.q_hat for p in params]
        for bound in (ratio_closure_bounds(ca.horzcat(*ratios), q_hat, mean=CLOSURE_SOLVE_MEAN) if moment_ratios
                      else closure_bounds(ca.horzcat(X, Xm), dyn.state_names, q_hat, mean=CLOSURE_SOLVE_MEAN)):
            first = opti.ng
            opti.subject_to(ca.vec(bound) >= 0)
            mark("closure", first, "both")
    fibre = [k * n + dyn.state_names.index("l_ce") for k in range(M)]
    l_opt = np.array([p.l_opt for p in params])
    if formulation == "explicit":
        # |dℓ_M/dt| ≤ v_max ℓ_opt at the nodes: the physiological range, which keeps IPOPT's iterates out of the
        # near-singular regions (the Hill eccentric asymptote, a fibre with slack tendon at rest) where the fibre
        # velocity of the explicit dynamics grows without bound
        rates = f_all.map(N)(ca.repmat(S, 1, N) * Xs, U, ca.DM(l_n.T), ca.DM(v_n.T))[fibre, :]
        first = opti.ng
        opti.subject_to(opti.bounded(-1.0, ca.vec(rates / ca.repmat(v_limit * ca.DM(l_opt), 1, N)), 1.0))
        mark("fibre velocity", first, "nodes")
    Wt = ca.DM(_mean_weights(t).reshape(1, -1))
    if cost == "excitation2":
        effort = ca.sum2(ca.sum1(U ** 2) * Wt)
    else:
        drive = X[[k * n + dyn.drive for k in range(M)], :]
        effort = ca.sum2(ca.sum1(ca.fmax(drive, 0) ** 3) * Wt)
    objective = effort + reserve_weight * ca.sum2(ca.sum1(R ** 2) * Wt)
    if smoothing:
        objective += smoothing * ca.sumsqr(U[:, 1:] - U[:, :-1]) / (N - 1)
    # EMG tracked over the window only (its envelopes need not reach into a lead-in)
    in_window = np.concatenate([np.zeros(first_in_window), _mean_weights(t[first_in_window:])])
    tracked, emg_scale = _emg_term(opti, problem, emg, t, U, ca.DM(in_window.reshape(1, -1))) if emg else ([], None)
    if tracked:
        objective += emg_weight * tracked[0]
    opti.minimize(objective)

    if guess is None and all(isinstance(p, MuscleParameters) for p in params):
        guess = static_optimization(problem, t, reserve_weight=reserve_weight, lower=settings.u_min)
    if guess is None:  # parameters of their own (OpenSim classes): no static optimization of them, a flat guess
        u_guess = np.maximum(np.full((N, M), GUESS_EXCITATION), u_lower)
    else:
        u_guess = np.clip(np.column_stack([np.interp(t, guess.t, guess.excitation[:, k]) for k in range(M)]),
                          u_lower, 1.0)
    simulated = not (guess is not None and tuple(guess.state_names) == tuple(dyn.state_names))
    if not simulated:
        # a joint solution of a model with these states: its own states, on its nodes
        if np.shape(guess.states)[1] != M or guess.t[0] > t[0] + 1e-9 or guess.t[-1] < t[-1] - 1e-9:
            raise ParameterError(f"'guess' (a joint solution of {np.shape(guess.states)[1]} muscles, "
                                 f"{guess.t[0]:.6g}–{guess.t[-1]:.6g} s) must have the problem's {M} muscles and "
                                 f"cover the nodes ({t[0]:.6g}–{t[-1]:.6g} s)")
        xg, xmg = _interpolated_states(guess, t, tm)
    else:
        xg, xmg, _ = _forward_simulation(dynamics, params, t, u_guess, l_n, l_m, settings)
    for var, ratio, states in zip((X, Xm), ratios or (None, None), (xg, xmg)):
        scaled = (states.reshape(-1, M * n) / scale).T
        opti.set_initial(var, scaled)
        if ratio is not None:
            opti.set_initial(ratio, moment_ratios_of(scaled, dyn.state_names, M))
    opti.set_initial(U, u_guess.T)
    if formulation == "implicit":  # the fibre velocities of the forward guess, inside their bounds |W| ≤ v_max
        for var, states, u_at, lengths, speeds in ((W, xg, u_guess, l_n, v_n),
                                                   (Wm, xmg, 0.5 * (u_guess[:-1] + u_guess[1:]), l_m, v_m)):
            k = states.shape[0]
            if simulated and any(d.guess_rhs is not None for d in dynamics):  # the simulation's own rates (Hill)
                rate = _simulated_fibre_rates(dynamics, packed, states, u_at, lengths, speeds)
            else:
                rate = np.array(f_all.map(k)(ca.DM(states.reshape(k, M * n).T), ca.DM(u_at.T), ca.DM(lengths.T),
                                             ca.DM(speeds.T)))[fibre, :]
            v_top = np.array([p.v_max for p in params])[:, None]
            opti.set_initial(var, np.clip(rate / l_opt[:, None], -v_top, v_top))
    force_guess = np.array(force_all.map(N)(ca.DM(xg.reshape(N, M * n).T), ca.DM(l_n.T),
                                            ca.DM(v_n.T))).reshape(M, N).T
    opti.set_initial(R, ((moments - np.einsum("nmc,nm->nc", arms, force_guess)) / rms).T)
    # the guess often has u at its lower bound (static optimization at rest): IPOPT's default push of 0.01 into the
    # interior would move u = u_min = 0.001 to 0.011 before the first iteration, far from the dynamics of the guess
    ipopt = {"bound_push": 1e-8, "bound_frac": 1e-8, "max_cpu_time": 1800.0, **(ipopt_options or {})}
    strategies = [ipopt["mu_strategy"]] if "mu_strategy" in ipopt else list(BARRIER_STRATEGIES)
    iterations = 0
    # the constraint Jacobian expanded into scalar operations once, for every barrier strategy; the rest of the
    # problem (mapped calls of the scalar-expanded functions of `_stacked`) differentiated unexpanded (`solve`)
    jacobian, hessian = _derivatives(opti, construction)
    for strategy in strategies:  # from the same initial point each time (Opti keeps it)
        sol, success, status, its, _ = solve(opti, max_iterations, tolerance, {**ipopt, "mu_strategy": strategy},
                                             verbose, construction == "expanded", jacobian, hessian)
        iterations += its
        success, status = acceptable_checked(sol, opti, success, status, ipopt)
        if success:
            break
    x = (np.array(sol.value(X)).reshape(n * M, N) * scale[:, None]).T.reshape(N, M, n)
    u = np.clip(np.array(sol.value(U)).reshape(M, N).T, u_lower, 1.0)
    reserves = np.array(sol.value(R)).reshape(C, N).T * rms
    force = np.array(sol.value(F)).reshape(M, N).T
    scales = {}
    if emg_scale is not None:
        values = np.atleast_1d(np.array(sol.value(emg_scale)).ravel())
        scales = dict(zip(tracked[1], (float(v) for v in values)))
    name = dyn.name if len({d.name for d in dynamics}) == 1 and model != "opensim" else "opensim"
    violations = _violations(sol.value(opti.g), sol.value(opti.lbg), sol.value(opti.ubg), blocks, t,
                             problem.muscles, problem.coordinates, start_rows)
    w = slice(first_in_window, None)  # the window's nodes: a lead-in is discarded
    forward = _forward_run(dynamics, params, t[w], u[w], (l_n[w], l_m[w]), x[first_in_window], settings)
    return JointSolution(t[w], name, tuple(problem.muscles), tuple(problem.coordinates), u[w], x[w, :, dyn.drive],
                         x[w], dyn.state_names, force[w], reserves[w], moments[w], arms[w], status, success,
                         iterations, time.perf_counter() - clock, scales, violations, float(t[first_in_window] - t[0]),
                         forward)


def _forward_run(dynamics, params, t, u, lengths, start, settings):
    """(N, M) tendon forces (N) at the nodes of the solved excitations ``u`` (N, M) run forward through the exact
    model (`_forward_simulation` from the solution's first-node states ``start`` (M, n), ``lengths`` = (node, mid-point)
    MTU lengths); None with a warning when the run fails (an iterate outside the model's domain): the solution
    stands without its check."""
    import warnings

    try:
        _, _, values = _forward_simulation(dynamics, params, t, u, *lengths, settings, start=start)
    except (ArithmeticError, ValueError, RuntimeError) as exc:
        warnings.warn(f"the forward run of the solved excitations failed ({exc}); the solution has no forward "
                      "check", UserWarning, stacklevel=3)
        return None
    if not np.all(np.isfinite(values)):
        warnings.warn("the forward run of the solved excitations gave non-finite tendon forces; the solution has no "
                      "forward check", UserWarning, stacklevel=3)
        return None
    return values


def _mean_weights(t):
    """(N,) trapezoidal weights of the nodes ``t`` (s) whose sum with values is their mean over ``t[0]``–``t[-1]``."""
    h = np.diff(t)
    weights = np.zeros(t.size)
    weights[:-1] += h / 2
    weights[1:] += h / 2
    return weights / (t[-1] - t[0])


def _nodes_with_lead_in(problem, lo, hi, dt, lead_in):
    """(node times s, index of the window's first node): `node_times` of the window ``lo``–``hi`` preceded by
    ``lead_in`` s of nodes as close to ``dt`` apart as divide it (none for 0), inside the problem's samples."""
    if not (isinstance(lead_in, (int, float, np.integer, np.floating)) and not isinstance(lead_in, (bool, np.bool_))
            and math.isfinite(lead_in) and lead_in >= 0):
        raise ParameterError(f"'lead_in' must be a non-negative number of seconds, got {lead_in!r}")
    window = node_times(lo, hi, dt)
    if lead_in == 0:
        return window, 0
    if lead_in < 0.5 * dt:
        raise ParameterError(f"'lead_in' ({float(lead_in):.6g} s) is shorter than half the node spacing "
                             f"({0.5 * dt:.6g} s): give at least that, or 0 for none")
    start = lo - float(lead_in)
    if start < problem.t[0] - 1e-9:
        raise ParameterError(f"'lead_in' ({float(lead_in):.6g} s) starts the solve at {start:.6g} s, before the "
                             f"problem's first sample ({problem.t[0]:.6g} s): shorten it or start the window later")
    before = np.linspace(max(start, float(problem.t[0])), lo, max(int(round(lead_in / dt)), 1) + 1)[:-1]
    return np.concatenate([before, window]), before.size


def _check_rigid_paths(problem, params, lengths, speeds):
    """One sentence unless every muscle on a rigid tendon (`MuscleParameters.rigid_tendon`) keeps a fibre along its
    path (ℓ_MT > ℓ_T0) moving slower than v_max ℓ_opt (the implicit form's bound of its velocity, which a rigid
    fibre cannot leave) at the nodes and mid-points ``lengths``, ``speeds`` ((2N−1, M), m and m/s)."""
    for k, p in enumerate(params):
        if not getattr(p, "rigid_tendon", False) or not isinstance(p, MuscleParameters):
            continue
        _, v_m, _ = rigid_tendon_fibre(p, lengths[:, k], speeds[:, k])
        fastest = float(np.max(np.abs(v_m))) / p.l_opt
        if not fastest < p.v_max:
            raise ParameterError(f"muscle '{problem.muscles[k]}' has a rigid tendon, and its path moves its fibre at "
                                 f"{fastest:.4g} ℓ_opt/s, beyond its v_max ({p.v_max:.4g} ℓ_opt/s)")


def _derivatives(opti, construction):
    """(constraint Jacobian, Lagrangian Hessian) built for `solve`, or (None, None) for CasADi's own (expanded)."""
    if construction == "expanded":
        return None, None
    hessian = lagrangian_hessian(opti)
    if construction == "compiled":  # checked bit for bit against the uncompiled Hessian at the initial point
        check = np.random.default_rng(0).standard_normal(opti.ng)
        hessian = compiled(hessian, (opti.debug.value(opti.x, opti.initial()), np.zeros(opti.np), 1.0, check))
    return constraint_jacobian(opti), hessian


def _start_rows(dynamics, free):
    """The muscle of each row of the stacked start residuals (`_stacked`: group by group, muscle by muscle);
    ``free``: without the activation chain's rows."""
    rows = []
    for d, members in _groups(dynamics):
        count = d.start.size1_out(0) - (len(d.activation_states) if free else 0)
        rows += [k for k in members for _ in range(count)]
    return rows


def _simulated_fibre_rates(dynamics, packed, states, u, lengths, speeds):
    """(M, k) dℓ_M/dt (m/s) of each muscle at the guess ``states`` (k, M, n) under ``u``, ``lengths``, ``speeds``
    (k, M) by `MuscleDynamics.guess_rhs` (the simulation's equations that made the states; ``rhs`` without one)."""
    k, M, n = states.shape
    i_l = dynamics[0].state_names.index("l_ce")
    rate = np.empty((M, k))
    for d, rows in _groups(dynamics):
        f = (d.guess_rhs if d.guess_rhs is not None else d.rhs).map(k * len(rows))
        flat = states[:, rows, :].reshape(k * len(rows), n).T
        P = np.tile(np.column_stack([packed[j] for j in rows]), k)
        out = np.array(f(ca.DM(flat), ca.DM(u[:, rows].reshape(1, -1)), ca.DM(lengths[:, rows].reshape(1, -1)),
                         ca.DM(speeds[:, rows].reshape(1, -1)), ca.DM(P)))
        rate[rows, :] = out[i_l].reshape(k, len(rows)).T
    return rate


def _interpolated_states(solution, t, t_mid):
    """States (N, M, n) at the nodes ``t`` and (N−1, M, n) at the mid-points ``t_mid`` (s) of a joint solution's
    node states, by monotone piecewise-cubic (PCHIP) interpolation: no overshoot, so every state stays within the
    range of its neighbouring nodes (its floors and bounds hold)."""
    from scipy.interpolate import PchipInterpolator

    shape = solution.states.shape
    spline = PchipInterpolator(solution.t, solution.states.reshape(shape[0], -1), axis=0)
    return (spline(t).reshape(t.size, *shape[1:]), spline(t_mid).reshape(t_mid.size, *shape[1:]))


def _forward_simulation(dynamics, params, t, u, l_nodes, l_mids, settings, start=None):
    """States (N, M, n) at the nodes and (N−1, M, n) at the mid-points, and tendon forces (N, M) N at the nodes, of
    a forward simulation (numba engine) of each muscle under the excitations ``u`` (N, M), linear between nodes, on
    its MTU path (the node and mid-point lengths).

    The warm start (``start`` None): from the isometric steady state under u[0] at the first length (2 s settled),
    consistent with `MuscleDynamics.start`, its states satisfying the collocated dynamics to the discretisation's
    error, so that IPOPT starts feasible (the reserves take up the moments the muscles miss). The forward check
    (`_forward_run`): from ``start`` (M, n), each muscle's states at a solution's first node."""
    from ..inputs import LengthTrajectory, Sampled
    from ..simulation import simulate

    times = np.concatenate([t, 0.5 * (t[:-1] + t[1:])])
    order = np.argsort(times)
    rel = times[order] - t[0]
    N, M = u.shape
    nodes, mids = np.empty((N, M, dynamics[0].n_states)), np.empty((N - 1, M, dynamics[0].n_states))
    forces = np.empty((N, M))
    for k, (dyn, p) in enumerate(zip(dynamics, params)):
        lengths = np.concatenate([l_nodes[:, k], l_mids[:, k]])[order]
        if start is None:
            still = LengthTrajectory((0.0, 1.0), (float(l_nodes[0, k]),) * 2)
            # the warm start runs whatever geometry the collocation accepts (solve checks the paths and warns)
            settle = simulate(dyn.name, p, float(u[0, k]), still, t_out=np.array([0.0, 2.0]), settings=settings,
                              allow_unphysical=True)
            first = {nm: settle.states[nm][-1] for nm in dyn.state_names}
        else:
            first = {nm: float(start[k, j]) for j, nm in enumerate(dyn.state_names)}
        run = simulate(dyn.name, p, Sampled(tuple(t - t[0]), tuple(u[:, k]), kind="linear"),
                       LengthTrajectory(tuple(rel), tuple(lengths)), t_out=rel, initial=first, settings=settings,
                       allow_unphysical=True)
        states, force = np.empty((times.size, dyn.n_states)), np.empty(times.size)
        states[order] = np.column_stack([run.states[nm] for nm in dyn.state_names])
        force[order] = run.F_se
        nodes[:, k], mids[:, k], forces[:, k] = states[:N], states[N:], force[:N]
    return nodes, mids, forces


def _emg_term(opti, problem, emg, t, U, Wt):
    """(term, names) of the EMG-tracking cost Σ_m ∫ (u_m − s_m EMG_m)² and the scale variables s (≥ 0)."""
    names = [m for m in problem.muscles if m in emg]
    unknown = [m for m in emg if m not in problem.muscles]
    if unknown:
        raise ParameterError(f"EMG given for muscle '{unknown[0]}', which is not one of the muscles solved")
    if not names:
        return [], None
    s = opti.variable(len(names))
    opti.subject_to(s >= 0)
    opti.set_initial(s, 1.0)
    term = 0
    for k, m in enumerate(names):
        times, values = (np.asarray(v, float) for v in emg[m])
        envelope = ca.DM(np.interp(t, times, values).reshape(1, -1))
        row = problem.muscles.index(m)
        term += ca.sum2((U[row, :] - s[k] * envelope) ** 2 * Wt)
    return [term, names], s
