"""Independent reference for a 5 ms unit pulse (tests only): calcium in closed form, facilitation by SciPy.

c(t) is the closed form of docs/model.md §3.2 for a unit pulse from the floor u_min; r(t) is §3.3 integrated by
SciPy at rtol 1e-12 with that c(t), on each side of the pulse end (where c(t) has a kink).
"""
import math

import numpy as np
from scipy.integrate import solve_ivp

PULSE = 0.005  # s


def pulse_calcium_and_facilitation(params, u_min, t):
    """(c, r) at the times ``t`` (s) after a 5 ms unit pulse, both starting at ``u_min`` (dimensionless)."""
    t = np.asarray(t, dtype=float)
    c_end = 1.0 - (1.0 - u_min) * math.exp(-PULSE / params.tau_act)

    def calcium(s):
        if s < PULSE:
            return 1.0 - (1.0 - u_min) * math.exp(-s / params.tau_act)
        return u_min + (c_end - u_min) * math.exp(-(s - PULSE) / params.tau_deact)

    def rate(s, y):
        target = calcium(s)
        return [(target - y[0]) / (params.tau_fac if target > y[0] else params.tau_def)]

    first = solve_ivp(rate, (0, PULSE), [u_min], rtol=1e-12, atol=1e-14, dense_output=True)
    second = solve_ivp(rate, (PULSE, t[-1]), first.y[:, -1], rtol=1e-12, atol=1e-14, dense_output=True)
    c = np.where(t < PULSE, 1.0 - (1.0 - u_min) * np.exp(-t / params.tau_act),
                 u_min + (c_end - u_min) * np.exp(-(t - PULSE) / params.tau_deact))
    r = np.where(t <= PULSE, first.sol(np.minimum(t, PULSE))[0], second.sol(np.maximum(t, PULSE))[0])
    return c, r
