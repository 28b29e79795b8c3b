"""Force-rate compatibility: the contractile velocity (MODEL.md §8)."""
from numba.extending import register_jitable


@register_jitable
def compatible_velocity(k_se, k_pe, q0, psi1, q1_max, gamma, v_mtu):
    """Normalised fibre velocity ṽ_M (ℓ_opt/s) keeping d/dt(F_T − F_P − F_CE) = 0 (§8, boxed formula).

    Stiffnesses are normalised (F_max per ℓ_opt), ψ1 = ρ f_L β1 − φ1, q1_max = δ F_max.
    """
    k_ce = q0 / (q1_max * gamma)
    return (k_se * v_mtu - psi1 / q1_max) / (k_se + k_pe + k_ce)
