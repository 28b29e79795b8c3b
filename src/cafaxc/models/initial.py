"""Initial conditions: fibre equilibrium at a joint angle and the exact cross-bridge state (docs/model.md §10)."""
import math
from functools import lru_cache

from ..equations.elements import force_length, mtu_length, pe_force, se_force
from ..equations.pennation import MIN_COSINE, pennation_cosine
from ..parameters import ParameterError
from ..settings import DEFAULT_SETTINGS


def mtu_length_at(params, angle):
    """ℓ_MT at a joint angle in degrees (§2.4)."""
    return mtu_length(angle, params.l_mt0, params.moment_arm)


@lru_cache(maxsize=4096)
def fibre_equilibrium(params, l_mt, u_min=DEFAULT_SETTINGS.u_min):
    """Fibre length ℓ_M0 (m) with (F_P + u_min F_max f_L) cos α = F_T at MTU length ``l_mt`` (m) (§10 steps 1–2).

    ``u_min`` is the excitation floor of the run (`cafaxc.NumericalSettings`), dimensionless.

    With pennation (constant thickness h) the tendon length is ℓ_MT − ℓ_M cos α and the slack guess is the
    fibre whose length along the tendon is ℓ_MT − ℓ_T0, √((ℓ_MT − ℓ_T0)² + h²).

    With the slack-tendon guess ℓ* = ℓ_MT − ℓ_T0 at or below the PE slack length, ℓ_M0 = ℓ* (the tiny active
    force is ignored, §10 step 2). Otherwise the residual F_P + u_min F_max f_L − F_T is positive at ℓ* (tendon
    slack) and negative at ℓ_M → 0 (tendon carrying the whole MTU length), so a root exists; it is bracketed on
    (ℓ_P0, ℓ*) when the residual at the PE slack length ℓ_P0 is negative, else on (0, ℓ_P0], where the PE is
    slack and the tendon carries the active force alone.

    On a rigid tendon (``params.rigid_tendon``) the fibre is the path's geometry, √((ℓ_MT − ℓ_T0)² + h²).
    """
    along = l_mt - params.se_slack  # fibre length along the tendon with the tendon at slack length
    h = params.pennation_height
    guess = math.hypot(along, h) if h > 0 else along
    if not along > 0:
        raise ParameterError(
            f"parameter 'se_slack' ({params.se_slack} m) leaves no fibre length at MTU length {l_mt:.6g} m; "
            "expected se_slack shorter than the MTU"
        )
    if params.rigid_tendon:  # the path's geometry, as `cafaxc.models.stages.fibre_length` computes it
        return math.sqrt(along * along + h * h)
    pe_slack = params.pe_slack * params.l_opt
    if guess <= pe_slack:
        return guess

    def residual(l_m):
        cos_a = pennation_cosine(l_m, h) if l_m > 0 else MIN_COSINE
        strain = (l_mt - l_m * cos_a - params.se_slack) / params.se_slack
        tendon = params.f_max * se_force(strain, params.se_toe_strain, params.se_toe_force, params.se_stiffness,
                                         params.se_shape)
        active = u_min * params.f_max * force_length(l_m, params.l_opt, params.fl_width)
        fibre = pe_force(l_m, params.l_opt, params.f_max, params.pe_slack, params.pe_max_length) + active
        return fibre * cos_a - tendon

    from scipy.optimize import brentq  # imported here: keeps `import cafaxc` light

    lo = pe_slack if residual(pe_slack) < 0 else 0.0
    if not (residual(lo) < 0 < residual(guess)):  # only non-finite element forces can break the bracket
        raise ParameterError(f"no fibre length balances the tendon, PE and active forces of parameter set "
                             f"'{params.name}' at MTU length {l_mt:.6g} m; check the element parameters")
    root = brentq(residual, lo, guess, xtol=1e-15, rtol=1e-15, maxiter=200)
    return root
