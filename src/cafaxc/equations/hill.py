"""Hill-type force–velocity relation (docs/model.md §4.1)."""
from ..ops import register_jitable

from ..ops import fmax, fmin, is_set, tanh, where

ACTIVATION_EXPONENT = 0.3  # A_a = A a^-0.3 (§4.1, §16 B20)
ECCENTRIC_GUARD = 1e-3  # §16 B1: y is capped at F_i F_asy (1 − guard)
ISO_FLOOR = 1e-9  # F_i below this is taken as this in the forward relation (§16 B2: F_i = 0 has no curve)
POLE_MARGIN = 0.9  # each branch of the forward relation is evaluated no nearer its pole than this fraction of it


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
def hill_force_given_velocity(a, v_norm, f_iso, v_max, curvature, asymptote, slope_factor, switch_width):
    """y = F_CE/(a F_max) at normalised CE velocity ṽ (ℓ_opt/s, + lengthening): the forward relation of §4.1, the
    inverse of `hill_velocity` in y at activation a and isometric capacity F_i (docs/model.md §4.1 solved for y).

    Concentric (ṽ < 0): y = (V A F_i + ṽ A_a)/(V A − ṽ); eccentric (ṽ > 0): y = F_i F_asy − 1/(ṽ/c_e +
    1/(F_i (F_asy − 1))), A_a = A a^-0.3, c_e as in §4.1. Both give y = F_i at ṽ = 0 but with slopes
    (F_i + A_a)/(V A) and S times that: a kink at isometric. ``switch_width`` (a number) = 0 takes the branch by
    the sign of ṽ (exact); > 0 blends the two by (1 + tanh(ṽ/w))/2 over w = ``switch_width`` · A · V (ℓ_opt/s),
    smooth for optimal control, each branch evaluated no nearer its pole than `POLE_MARGIN` of it (the
    concentric formula's at ṽ = V A, the eccentric's at ṽ = −c_e/(F_i (F_asy − 1))). Range: y > −A_a; y → F_i F_asy
    as ṽ → ∞ (the guard of `hill_velocity` does not apply). F_i is floored at `ISO_FLOOR` (§16 B2).
    """
    a = fmax(a, 1e-12)
    f_i = fmax(f_iso, ISO_FLOOR)
    curv_a = curvature * a ** (-ACTIVATION_EXPONENT)
    ce = v_max * curvature * f_i**2 * (asymptote - 1.0) ** 2 / (slope_factor * (f_i + curv_a))
    if switch_width > 0.0:
        v_c = fmin(v_norm, POLE_MARGIN * v_max * curvature)
        v_e = fmax(v_norm, -POLE_MARGIN * ce / (f_i * (asymptote - 1.0)))
    else:
        v_c = fmin(v_norm, 0.0)
        v_e = fmax(v_norm, 0.0)
    conc = (v_max * curvature * f_i + v_c * curv_a) / (v_max * curvature - v_c)
    ecc = f_i * asymptote - 1.0 / (v_e / ce + 1.0 / (f_i * (asymptote - 1.0)))
    if switch_width > 0.0:
        return conc + (ecc - conc) * 0.5 * (1.0 + tanh(v_norm / (switch_width * curvature * v_max)))
    return where(v_norm < 0.0, conc, ecc)


@register_jitable
def hill_force_velocity_factor(v_norm, v_max, curvature, asymptote, slope_factor):
    """F/F_iso of this library's Hill force–velocity relation at full activation: the inverse of `hill_velocity`
    at a = 1, f_iso = 1 (docs/model.md §4.1). v_norm in ℓ_opt/s (+ lengthening); 0 beyond V_max shortening."""
    return fmax(hill_force_given_velocity(1.0, v_norm, 1.0, v_max, curvature, asymptote, slope_factor, 0.0), 0.0)
