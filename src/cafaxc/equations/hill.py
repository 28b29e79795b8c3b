"""Hill-type force–velocity relation (docs/model.md §4.1)."""
from ..ops import register_jitable

from ..ops import fmax, fmin, is_set, where

ACTIVATION_EXPONENT = 0.3  # A_a = A a^-0.3 (§4.1, §16 B20)
ECCENTRIC_GUARD = 1e-3  # §16 B1: y is capped at F_i F_asy (1 − guard)


@register_jitable
def hill_velocity(a, force, f_iso, v_max, curvature, asymptote, slope_factor, guarded):
    """Normalised CE velocity ṽ (ℓ_opt/s, + lengthening) at activation a and CE force F/F_max (§4.1).

    ``guarded`` (an option flag, `cafaxc.ops.is_set`: 1.0 or 0.0) caps y = F/a just below the eccentric asymptote
    F_i F_asy (§16 B1) so the eccentric branch never turns negative; 0.0 keeps the reference formula. F_i = 0 gives ṽ = 0 (§16 B2).
    """
    a = fmax(a, 1e-12)  # a >= u_min > 0 in every protocol; keeps a**-0.3 finite at u_min = 0
    curv_a = curvature * a ** (-ACTIVATION_EXPONENT)
    y_raw = force / a
    y = fmin(y_raw, f_iso * asymptote * (1.0 - ECCENTRIC_GUARD)) if is_set(guarded) else y_raw
    vc = v_max * curvature * (y - f_iso) / (y + curv_a)
    safe_iso = where(f_iso > 0.0, f_iso, 1.0)
    ce = v_max * curvature * safe_iso**2 * (asymptote - 1.0) ** 2 / (slope_factor * (safe_iso + curv_a))
    gap = safe_iso * asymptote - y
    ecc = ce * (1.0 / where(gap != 0.0, gap, 1e-300) - 1.0 / (safe_iso * (asymptote - 1.0)))
    v = where(vc < 0.0, vc, where(y == f_iso, 0.0, ecc))
    return where(f_iso > 0.0, v, 0.0)


@register_jitable
def hill_force_velocity_factor(v_norm, v_max, curvature, asymptote, slope_factor):
    """F/F_iso of this library's Hill force–velocity relation at full activation: the inverse of `hill_velocity`
    at a = 1, f_iso = 1 (docs/model.md §4.1). v_norm in ℓ_opt/s (+ lengthening); 0 beyond V_max shortening."""
    conc = curvature * (v_max + v_norm) / (v_max * curvature - v_norm)
    slope = v_max * curvature * (asymptote - 1.0) ** 2 / (slope_factor * (1.0 + curvature))
    ecc = asymptote - 1.0 / (v_norm / slope + 1.0 / (asymptote - 1.0))
    return where(v_norm < 0.0, fmax(conc, 0.0), ecc)
