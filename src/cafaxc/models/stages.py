"""Model stages over the flat parameter vector: activation, facilitation, Hill and DM contraction (docs/model.md §9).

Each stage is a backend-neutral scalar function (numba and CasADi), composed into model right-hand
sides in `cafaxc.models.catalog`.
"""
from ..ops import register_jitable

from ..equations.activation import excitation_floor, first_order_rate
from ..equations.compatibility import compatibility_terms
from ..equations.crossbridge import dm_kinetics, dm_moment_rates, rate_scale
from ..equations.elements import (force_length, pe_force, pe_stiffness, rounded_clamp, se_force_given_exp,
                                  se_stiffness_given_exp)
from ..equations.hill import hill_force_given_velocity, hill_velocity
from ..equations.pennation import pennation_cosine, pennation_tan2
from ..ops import fmax, is_set, sqrt, where
from .layout import (
    F1, F_MAX, FIXED_OVERLAP, FIXED_OVERLAP_VALUE, FL_WIDTH, G1, G2, G3, GAMMA, HILL_ASYMPTOTE, HILL_CURVATURE,
    HILL_GUARD, HILL_SLOPE, L_OPT, MAXIMAL, MU, NO_TENDON, PE_MAX, PE_SLACK, PE_WIDTH, PENNATION_H, Q1_MAX,
    RIGID_TENDON, SE_EXP_SHAPE, SE_SHAPE, SE_SLACK, SE_STIFFNESS, SE_TOE_FORCE, SE_TOE_STRAIN, SWITCH_WIDTH, TAU_ACT,
    TAU_DEACT, TAU_DEF, TAU_FAC, U_MIN, V_MAX,
)


@register_jitable
def activation_stage(u, a, p):
    """ȧ (or ċ) from excitation u (§3.2); zero under maximal stimulation."""
    u_min, tau_act, tau_deact, width, maximal = p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL]
    rate = first_order_rate(excitation_floor(u, u_min), a, tau_act, tau_deact, width)
    return where(is_set(maximal), 0.0, rate)


@register_jitable
def activation_segment(u, a0, p):
    """(target, τ) of the activation state over a stretch of constant excitation u starting at ``a0`` (§3.2).

    The target is ū = max(u, u_min) and τ the branch `activation_stage` takes at ``a0`` (τ_act if ū > a0,
    else τ_deact), so that `cafaxc.equations.activation.first_order_solution` is the exact state there; under
    maximal stimulation the target is ``a0`` itself (the state does not move). Only without the smooth τ switch.
    """
    maximal, u_min, tau_act, tau_deact = p[MAXIMAL], p[U_MIN], p[TAU_ACT], p[TAU_DEACT]
    target = where(is_set(maximal), a0, excitation_floor(u, u_min))
    return target, where(target > a0, tau_act, tau_deact)


@register_jitable
def facilitation_stage(c, r, p):
    """ṙ from calcium c (§3.3)."""
    return first_order_rate(c, r, p[TAU_FAC], p[TAU_DEF], p[SWITCH_WIDTH])


@register_jitable
def overlap(l_m, p):
    """f_L(ℓ_M), or the constant ``ModelOptions.fixed_overlap`` when one is set (§2.1, §16 B21)."""
    return where(is_set(p[FIXED_OVERLAP]), p[FIXED_OVERLAP_VALUE], force_length(l_m, p[L_OPT], p[FL_WIDTH]))


@register_jitable
def fibre_cosine(l_m, p):
    """cos α of the fibre (constant-thickness pennation stage; exactly 1 without pennation)."""
    return pennation_cosine(l_m, p[PENNATION_H])


@register_jitable
def fibre_length(l_state, l_mt, p):
    """ℓ_M (m) the stages use: the fibre-length state ``l_state``, or on a rigid tendon (p[RIGID_TENDON] set) the
    path's geometry √((ℓ_MT − ℓ_T0)² + h²), the fibre whose length along the tendon is ℓ_MT − ℓ_T0 (constant
    thickness h; ℓ_MT − ℓ_T0 itself for h = 0). The state still integrates v_MT cos α and so follows it."""
    along, h = l_mt - p[SE_SLACK], p[PENNATION_H]
    return where(is_set(p[RIGID_TENDON]), sqrt(along * along + h * h), l_state)


@register_jitable
def rigid_fibre_velocity(l_m, v_mt, p):
    """v_M = v_MT cos α (m/s) of a fibre of length ``l_m`` (m) on a rigid tendon, the path lengthening at ``v_mt``
    (m/s): d√(along² + h²)/dt = (along/ℓ_M) d along/dt."""
    return v_mt * fibre_cosine(l_m, p)


@register_jitable
def tendon_strain(l_mt, l_m, p):
    """ε_T = (ℓ_MT − ℓ_M cos α − ℓ_T0)/ℓ_T0 (§2.3 with the pennation stage)."""
    return (l_mt - l_m * fibre_cosine(l_m, p) - p[SE_SLACK]) / p[SE_SLACK]


@register_jitable
def se_force_newton(l_mt, l_m, p):
    """F_T in N (§2.3)."""
    f_max, toe_strain, toe_force, stiffness, shape, exp_shape = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE],
                                                                  p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    eps = tendon_strain(l_mt, l_m, p)
    return f_max * se_force_given_exp(eps, toe_strain, toe_force, stiffness, shape, exp_shape)


@register_jitable
def pe_force_newton(l_m, p):
    """F_P in N (§2.2)."""
    return pe_force(l_m, p[L_OPT], p[F_MAX], p[PE_SLACK], p[PE_MAX], p[PE_WIDTH])


@register_jitable
def hill_ce_force(l_mt, l_m, p):
    """CE force of the Hill model along the fibre, max(F_T/cos α − F_P, 0) (§4.2 with pennation)."""
    return fmax(se_force_newton(l_mt, l_m, p) / fibre_cosine(l_m, p) - pe_force_newton(l_m, p), 0.0)


@register_jitable
def hill_fibre_rate(a, l_m, force, p):
    """dℓ_M/dt (m/s) of the Hill-type model at normalised CE force ``force`` = F_CE/F_max (§4.1)."""
    v_max, guarded = p[V_MAX], p[HILL_GUARD]
    curvature, asymptote, slope = p[HILL_CURVATURE], p[HILL_ASYMPTOTE], p[HILL_SLOPE]
    v = hill_velocity(a, force, overlap(l_m, p), v_max, curvature, asymptote, slope, guarded)
    return v * p[L_OPT]


@register_jitable
def hill_contraction(a, l_m, l_mt, p):
    """dℓ_M/dt of the Hill-type model on a compliant tendon (§4.2)."""
    return hill_fibre_rate(a, l_m, hill_ce_force(l_mt, l_m, p) / p[F_MAX], p)


@register_jitable
def hill_contraction_any(a, l_state, l_mt, v_mt, p):
    """dℓ_M/dt of the Hill-type model: `hill_contraction` of the state, or on a rigid tendon v_MT cos α of the
    path's geometry (`fibre_length`, `rigid_fibre_velocity`)."""
    l_m = fibre_length(l_state, l_mt, p)
    return where(is_set(p[RIGID_TENDON]), rigid_fibre_velocity(l_m, v_mt, p), hill_contraction(a, l_state, l_mt, p))


@register_jitable
def hill_rigid_forces(a, l_m, v_mt, p, clamp_width):
    """(F_T, F_P, F_CE) in N of a Hill-type fibre of length ``l_m`` (m, the path's geometry) on a rigid tendon, the
    path lengthening at ``v_mt`` (m/s): F_CE = F_max a y(ṽ_M) at ṽ_M = v_MT cos α/ℓ_opt (§4.1, the inverse of the
    fibre rate: `hill_force_given_velocity`, over the switch width p[SWITCH_WIDTH]), at least 0 as the compliant
    form's clamp (`rounded_clamp` over ``clamp_width`` F_max; 0: max(·, 0) exactly), and F_T = (F_CE + F_P) cos α."""
    cos_a = fibre_cosine(l_m, p)
    v_n = rigid_fibre_velocity(l_m, v_mt, p) / p[L_OPT]
    y = hill_force_given_velocity(a, v_n, overlap(l_m, p), p[V_MAX], p[HILL_CURVATURE], p[HILL_ASYMPTOTE],
                                  p[HILL_SLOPE], p[SWITCH_WIDTH])
    f_ce = p[F_MAX] * rounded_clamp(fmax(a, 1e-12) * y, clamp_width)
    f_pe = pe_force_newton(l_m, p)
    return (f_ce + f_pe) * cos_a, f_pe, f_ce


@register_jitable
def hill_equilibrium(a, l_m, v_n, force, p):
    """F̃_CE − a·y(ṽ_M): the Hill-type force equilibrium at normalised CE force ``force`` (F_CE/F_max) and fibre
    velocity ṽ_M = ``v_n`` (ℓ_opt/s), y of `hill_force_given_velocity` at F_i = f_L(ℓ_M), blended over the smooth
    switch width p[SWITCH_WIDTH] (dimensionless)."""
    return hill_equilibrium_given(a, overlap(l_m, p), v_n, force, p)


@register_jitable
def hill_equilibrium_given(a, f_l, v_n, force, p):
    """`hill_equilibrium` given the active force–length factor ``f_l`` at the fibre (a muscle's own curves supply
    it, `cafaxc.models.own_curves`)."""
    y = hill_force_given_velocity(a, v_n, f_l, p[V_MAX], p[HILL_CURVATURE], p[HILL_ASYMPTOTE],
                                  p[HILL_SLOPE], p[SWITCH_WIDTH])
    return force - fmax(a, 1e-12) * y


@register_jitable
def se_force_rounded(l_mt, l_m, p, slack_width):
    """F_T in N (§2.3) with the kink at tendon slack rounded: F_max F̃_T(ε_w), ε_w = `rounded_clamp` (ε_T,
    ``slack_width``) (strain), so F_T > 0 also for a slack tendon (F_max F̃_T'(0) w/2 at ε_T = 0). ``slack_width``
    0 is `se_force_newton`'s value exactly. Collocation only (`hill_contraction_rounded`)."""
    eps = rounded_clamp(tendon_strain(l_mt, l_m, p), slack_width)
    return p[F_MAX] * se_force_given_exp(eps, p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE],
                                         p[SE_EXP_SHAPE])


@register_jitable
def hill_contraction_rounded(a, l_m, l_mt, v_mt, v_n, p, slack_width, clamp_width):
    """(dℓ_M/dt, residual) of the Hill-type model with the normalised fibre velocity ṽ_M = ``v_n`` (ℓ_opt/s) given,
    the implicit form of the joint solve (De Groote et al. 2016: no division by the activation): the force
    equilibrium F_CE/F_max − a·y(ṽ_M) (`hill_equilibrium`), zero exactly where `hill_contraction` gives
    dℓ_M/dt = ṽ_M ℓ_opt (for p[SWITCH_WIDTH] = 0, below the eccentric guard, both widths 0). For the collocation
    only, its two kinks at zero force rounded: the tendon's at slack (`se_force_rounded`, ``slack_width`` in
    strain) and the CE force's clamp max(F_T/cos α − F_P, 0) (`rounded_clamp` over ``clamp_width`` in F_max).

    A fibre whose MTU shortens faster than its zero-load speed V f_L a^0.3 (knee extensors in late swing) slackens
    its tendon; the exact residual's derivatives jump where it does, and IPOPT's iterates straddling that point on
    the gait cycle never converged (docs/guide/opensim.md).

    On a rigid tendon (p[RIGID_TENDON]) the residual is ṽ_M − v_MT cos α/ℓ_opt (1/s) of the path's geometry, the
    force then following from the velocity (`hill_rigid_forces`); ``v_mt`` (m/s) is only read there."""
    force = hill_ce_force_rounded(l_mt, l_m, p, slack_width, clamp_width) / p[F_MAX]
    rigid = v_n - rigid_fibre_velocity(fibre_length(l_m, l_mt, p), v_mt, p) / p[L_OPT]
    return v_n * p[L_OPT], where(is_set(p[RIGID_TENDON]), rigid, hill_equilibrium(a, l_m, v_n, force, p))


@register_jitable
def hill_ce_force_rounded(l_mt, l_m, p, slack_width, clamp_width):
    """`hill_ce_force` (N) with the tendon's slack kink (`se_force_rounded`, ``slack_width`` in strain) and the
    clamp at 0 (`rounded_clamp` over ``clamp_width`` F_max) rounded; collocation only (`hill_contraction_rounded`;
    the explicit form's fibre rate is `hill_fibre_rate` of it)."""
    excess = se_force_rounded(l_mt, l_m, p, slack_width) / fibre_cosine(l_m, p) - pe_force_newton(l_m, p)
    return p[F_MAX] * rounded_clamp(excess / p[F_MAX], clamp_width)


@register_jitable
def dm_elements(l_m, l_mt, p):
    """(f_L, k_SE, k_PE, f_PE, cos α) at the fibre: overlap, tendon and PE stiffness (F_max per ℓ_opt), PE force
    (F_max) and the pennation cosine, as `dm_contraction_given` takes them."""
    f_max, l_opt, se_slack = p[F_MAX], p[L_OPT], p[SE_SLACK]
    toe_strain, toe_force, stiffness, shape, exp_shape = (p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS],
                                                          p[SE_SHAPE], p[SE_EXP_SHAPE])
    pe_slack, pe_max, pe_width = p[PE_SLACK], p[PE_MAX], p[PE_WIDTH]
    f_l = overlap(l_m, p)
    k_se = se_stiffness_given_exp(tendon_strain(l_mt, l_m, p), toe_strain, toe_force, stiffness, shape,
                                  exp_shape) * l_opt / se_slack
    k_pe = pe_stiffness(l_m, l_opt, f_max, pe_slack, pe_max, pe_width) * l_opt / f_max
    f_pe = pe_force_newton(l_m, p) / f_max
    return f_l, k_se, k_pe, f_pe, fibre_cosine(l_m, p)


@register_jitable
def dm_contraction(rho, q0, q1, q2, l_m, l_mt, v_mt, p):
    """(dQ0, dQ1, dQ2, dℓ_M) of the DM cross-bridge stage driven by ρ (§7.1, §8, §9.2); on a rigid tendon at the
    path's geometry (`fibre_length`), moving with it."""
    l_m = fibre_length(l_m, l_mt, p)
    f_l, k_se, k_pe, f_pe, cos_a = dm_elements(l_m, l_mt, p)
    return dm_contraction_given(rho, q0, q1, q2, l_m, v_mt, f_l, k_se, k_pe, f_pe, cos_a, p)


@register_jitable
def dm_compatibility(rho, q0, q1, q2, l_m, v_mt, f_l, k_se, k_pe, f_pe, cos_a, p):
    """(ψ0, ψ1, ψ2, numerator, stiffness) of the DM stage given the elements at the fibre (as
    `dm_contraction_given`): the velocity-independent moment rates (§7.1) and the terms of the compatible velocity
    ṽ_M = numerator / stiffness (§8, `cafaxc.equations.compatibility.compatibility_terms`)."""
    mu, f1, g1, g2, g3 = p[MU], p[F1], p[G1], p[G2], p[G3]
    l_opt, q1_max, gamma = p[L_OPT], p[Q1_MAX], p[GAMMA]
    s = rate_scale(rho, mu)
    psi0, psi1, psi2 = dm_kinetics(q0, q1, q2, rho * f_l, s * f1, s * g1, s * g2, s * g3)
    v_mt_n = v_mt / l_opt
    fibre_force = q1 / q1_max + f_pe
    k_geom = fibre_force * pennation_tan2(cos_a) * l_opt / l_m
    numerator, stiffness = compatibility_terms(k_se, k_pe, q0, psi1, q1_max, gamma, v_mt_n, cos_a, k_geom)
    return psi0, psi1, psi2, numerator, stiffness


@register_jitable
def dm_contraction_given(rho, q0, q1, q2, l_m, v_mt, f_l, k_se, k_pe, f_pe, cos_a, p):
    """`dm_contraction` given the elements at the fibre: overlap f_L, tendon stiffness k_SE and PE stiffness
    k_PE (both in F_max per ℓ_opt), PE force f_PE (in F_max) and cos α (a muscle's own curves supply them). On a
    rigid tendon (p[RIGID_TENDON]) the fibre moves with the path, ṽ_M = ṽ_MT cos α (``l_m`` its geometry)."""
    l_opt, gamma, no_tendon = p[L_OPT], p[GAMMA], p[NO_TENDON]
    psi0, psi1, psi2, numerator, stiffness = dm_compatibility(rho, q0, q1, q2, l_m, v_mt, f_l, k_se, k_pe, f_pe,
                                                              cos_a, p)
    v_n = where(is_set(p[RIGID_TENDON]), v_mt * cos_a / l_opt, numerator / stiffness)
    v_n = where(is_set(no_tendon), v_mt / l_opt, v_n)  # §8 no-tendon variant, with v_M = v_MT (§16 B6)
    dq0, dq1, dq2 = dm_moment_rates(psi0, psi1, psi2, q0, q1, v_n / gamma)
    return dq0, dq1, dq2, v_n * l_opt


@register_jitable
def dm_contraction_implicit(rho, q0, q1, q2, l_m, l_mt, v_mt, v_n, p):
    """(dQ0, dQ1, dQ2, dℓ_M, residual) of the DM stage with the normalised fibre velocity ṽ_M = ``v_n`` (ℓ_opt/s)
    given: the moment rates at that velocity and the force-rate compatibility as a residual, stiffness × ṽ_M −
    numerator (F_max/s; ṽ_M − ṽ_MT without a tendon), zero exactly where `dm_contraction` gives the same ṽ_M.
    The implicit form of the joint solve: no division by the stiffness, which vanishes for an inactive fibre
    (Q0 → 0) on a slack tendon below its PE slack length. On a rigid tendon (p[RIGID_TENDON]) the fibre is the
    path's geometry (`fibre_length`) and the residual ṽ_M − ṽ_MT cos α (1/s)."""
    l_m = fibre_length(l_m, l_mt, p)
    f_l, k_se, k_pe, f_pe, cos_a = dm_elements(l_m, l_mt, p)
    return dm_contraction_implicit_given(rho, q0, q1, q2, l_m, v_mt, v_n, f_l, k_se, k_pe, f_pe, cos_a, p)


@register_jitable
def dm_contraction_implicit_given(rho, q0, q1, q2, l_m, v_mt, v_n, f_l, k_se, k_pe, f_pe, cos_a, p):
    """`dm_contraction_implicit` given the elements at the fibre (as `dm_contraction_given` takes them: a muscle's
    own curves supply them, `cafaxc.models.own_curves`)."""
    l_opt, gamma, no_tendon = p[L_OPT], p[GAMMA], p[NO_TENDON]
    psi0, psi1, psi2, numerator, stiffness = dm_compatibility(rho, q0, q1, q2, l_m, v_mt, f_l, k_se, k_pe, f_pe,
                                                              cos_a, p)
    compliant = where(is_set(p[RIGID_TENDON]), v_n - v_mt * cos_a / l_opt, stiffness * v_n - numerator)
    residual = where(is_set(no_tendon), v_n - v_mt / l_opt, compliant)
    dq0, dq1, dq2 = dm_moment_rates(psi0, psi1, psi2, q0, q1, v_n / gamma)
    return dq0, dq1, dq2, v_n * l_opt, residual


@register_jitable
def dm_ce_force(q1, p):
    """F_CE = Q1/δ = F_max Q1/Q1_max in N (§5.5)."""
    return p[F_MAX] * q1 / p[Q1_MAX]


@register_jitable
def dm_tendon_force(l_mt, l_m, q1, p, clamp_width):
    """F_T in N of the DM-type models: the tendon's (§2.3) at fibre length ``l_m`` (m), or on a rigid tendon the
    fibre's (F_CE + F_P) cos α (``l_m`` then the path's geometry, `fibre_length`), at least 0: a tendon cannot push
    (bridges dragged past zero strain by a path shortening faster than they cycle make F_CE < 0; a compliant tendon
    goes slack there). ``clamp_width`` (F_max) rounds that clamp for the collocation (`rounded_clamp`; 0 exactly)."""
    fibre = (dm_ce_force(q1, p) + pe_force_newton(l_m, p)) * fibre_cosine(l_m, p)
    rigid = p[F_MAX] * rounded_clamp(fibre / p[F_MAX], clamp_width)
    return where(is_set(p[RIGID_TENDON]), rigid, se_force_newton(l_mt, l_m, p))
