"""Initial conditions: fibre equilibrium at a joint angle and the exact cross-bridge state (MODEL.md §10)."""
from functools import lru_cache

from ..equations.elements import force_length, mtu_length, pe_force, se_force
from ..parameters import ParameterError


def mtu_length_at(params, angle):
    """ℓ_MT at a joint angle in degrees (§2.4)."""
    return mtu_length(angle, params.l_mt0, params.moment_arm)


@lru_cache(maxsize=4096)
def fibre_equilibrium(params, l_mt, u_min=None):
    """Fibre length ℓ_M0 with F_P + u_min F_max f_L = F_T at MTU length ``l_mt`` (§10 steps 1–2)."""
    u_min = params.u_min if u_min is None else u_min
    guess = l_mt - params.se_slack
    if guess <= 0:
        raise ParameterError(
            f"parameter 'se_slack' ({params.se_slack} m) leaves no fibre length at MTU length {l_mt:.6g} m; "
            "expected se_slack shorter than the MTU"
        )
    pe_slack = params.pe_slack * params.l_opt
    if guess <= pe_slack:
        return guess

    def residual(l_m):
        strain = (l_mt - l_m - params.se_slack) / params.se_slack
        tendon = params.f_max * se_force(strain, params.se_toe_strain, params.se_toe_force, params.se_stiffness,
                                         params.se_shape)
        active = u_min * params.f_max * force_length(l_m, params.l_opt, params.fl_width)
        return pe_force(l_m, params.l_opt, params.f_max, params.pe_slack, params.pe_max_length) + active - tendon

    from scipy.optimize import brentq  # imported here: keeps `import cafaxc` light

    lo, hi = pe_slack, guess
    if residual(lo) > 0:  # PE slack and the tiny active force already exceeds the tendon force
        return guess
    return brentq(residual, lo, hi, xtol=1e-15, rtol=1e-15)
