"""Cross-bridge rate constants from a Hill force–velocity curve (MODEL.md §6.2, procedures P1 and P2; §16 B8)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from ..equations.crossbridge import huxley_force_velocity
from ..equations.hill import hill_velocity
from ..parameters import ParameterError

START = (150.0, 1000.0, 100.0)  # (f1 = g1, g2, g3) in 1/s, §6.2


@dataclass(frozen=True)
class HillCurve:
    """A Hill force–velocity curve at full activation and overlap (§4.3): v_max in ℓ_opt/s, curvature A, asymptote."""

    v_max: float
    curvature: float
    asymptote: float = 1.5
    slope_factor: float = 2.0

    def __post_init__(self):
        for name, lo in (("v_max", 0.0), ("curvature", 0.0), ("asymptote", 1.0), ("slope_factor", 0.0)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= lo:
                raise ParameterError(f"Hill curve '{name}' must be a finite number above {lo:g}, got {v!r}")

    def velocity(self, force):
        """ṽ(F) in ℓ_opt/s (− shortening), unguarded §4.1 formula at a = F_i = 1."""
        return np.array([hill_velocity(1.0, f, 1.0, self.v_max, self.curvature, self.asymptote, self.slope_factor, 0.0)
                         for f in np.atleast_1d(force)])


@dataclass(frozen=True)
class RateFit:
    f1: float
    g1: float
    g2: float
    g3: float
    cost: float
    rms_residual: float  # RMS force error (F/F0) on the fit grid
    procedure: str
    iterations: int
    converged: bool


def crossbridge_force(velocities, gamma, f1, g2, g3):
    """Huxley steady-state force F/F0 at normalised velocities with g1 = f1 (§6.1)."""
    return np.array([huxley_force_velocity(v, gamma, f1, f1, g2, g3) for v in np.atleast_1d(velocities)])


def _fit(cost, options, procedure, n_points):
    res = minimize(cost, np.array(START), method="Nelder-Mead", options=options)
    f1, g2, g3 = (float(v) for v in res.x)
    if not all(math.isfinite(v) and v > 0 for v in (f1, g2, g3)):
        raise ParameterError(f"rate fit {procedure} did not find positive rates for this Hill curve ({res.x})")
    return RateFit(f1, f1, g2, g3, float(res.fun), math.sqrt(res.fun / n_points), procedure, int(res.nit),
                   bool(res.success))


def fit_rates(curve: HillCurve, gamma: float, procedure: str = "P1") -> RateFit:
    """Fit f1 = g1, g2, g3 so that the Huxley steady state matches the Hill curve (§6.2).

    P1 (force grid, the published values): 100 forces on [0, F_asy], the last (at the asymptote) dropped;
    Nelder–Mead from (150, 1000, 100) with default tolerances. P2 (velocity grid, the 50197d4 routine): 100
    velocities on [−V, V/2] against the Hill curve interpolated from 100 forces on [0, 0.99 F_asy], tolerances 0.1.
    """
    if not (isinstance(gamma, (int, float)) and math.isfinite(gamma) and gamma > 0):
        raise ParameterError(f"'gamma' must be a positive number, got {gamma!r}")
    if procedure == "P1":
        forces = np.linspace(0.0, curve.asymptote, 100)[:-1]
        velocities = curve.velocity(forces)

        def cost(x):
            if np.any(x <= 0):
                return 1e6
            return float(np.sum((forces - crossbridge_force(velocities, gamma, *x)) ** 2))

        return _fit(cost, {"xatol": 1e-4, "fatol": 1e-4, "maxiter": 600, "maxfev": 600}, "P1", forces.size)
    if procedure == "P2":
        velocities = np.linspace(-curve.v_max, curve.v_max / 2.0, 100)
        f_grid = np.linspace(0.0, 0.99 * curve.asymptote, 100)
        target = np.interp(velocities, curve.velocity(f_grid), f_grid)

        def cost(x):
            if np.any(x <= 0):
                return 1e6
            return float(np.sum((target - crossbridge_force(velocities, gamma, *x)) ** 2))

        return _fit(cost, {"xatol": 0.1, "fatol": 0.1, "maxiter": 1000, "maxfev": 2000}, "P2", velocities.size)
    raise ParameterError(f"rate-fit procedure must be 'P1' or 'P2', got {procedure!r}")


def dm_steady_force_velocity(params, velocities, step=0.02):
    """DM steady-state force Q1/Q̂1 at imposed normalised velocities (§7.6).

    Marches outward from isometric on a ladder of velocities no more than ``step`` ℓ_opt/s apart (concentric and
    eccentric separately), each solution the next initial guess, as the reference does.
    """
    from scipy.optimize import fsolve

    from ..equations.crossbridge import dm_kinetics, dm_moment_rates

    rates = (params.f1, params.g1, params.g2, params.g3)
    q_hat = np.array(params.q_hat)
    velocities = np.asarray(velocities, float)
    out = np.full(velocities.shape, np.nan)
    for sign in (1.0, -1.0):
        wanted = velocities[(velocities * sign) > 0] * sign
        if wanted.size == 0:
            continue
        ladder = np.union1d(np.arange(step, wanted.max(), step), wanted)
        guess = q_hat.copy()
        for v in ladder * sign:
            w = v / params.gamma

            def residual(q, w=w):
                psi = dm_kinetics(q[0], q[1], q[2], 1.0, *rates)
                return dm_moment_rates(*psi, q[0], q[1], w)

            guess, info, ier, msg = fsolve(residual, guess, xtol=1e-12, full_output=True)
            if ier != 1 and np.max(np.abs(residual(guess))) > 1e-8 * params.f1:
                raise RuntimeError(f"DM steady state did not converge at v = {v:.4g} l_opt/s: {msg}")
            out[velocities == v] = guess[1] / q_hat[1]
    out[velocities == 0] = 1.0
    return out
