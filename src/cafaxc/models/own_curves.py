"""CaFaXC and the Hill model on an imported muscle's own OpenSim curves: the models ``cafaxc_own``, ``hill_own``.

The stages are today's (activation, facilitation, DM or Hill contraction, docs/model.md §9) with the element
curves replaced by the muscle's own: the active force–length factor f_L, the passive fibre force
f_PE and the tendon force f_T with their stiffnesses are the OpenSim class's curves — Millard2012EquilibriumMuscle's
quintic Bézier curves (`cafaxc.models.millard`, built from the muscle's XML properties as they stand, without the
equilibrium model's damping-mode adjustments, evaluated by `cafaxc.equations.bezier`), Thelen2003Muscle's
exponential curves (`cafaxc.equations.thelen`) or DeGrooteFregly2016Muscle's analytic ones
(`cafaxc.equations.degroote`; its tendon curve is negative below the slack length, as in OpenSim) — chosen by the
type of ``curves`` (`CURVE_FAMILIES`). A class's rigid-tendon flag does not carry over: these models have a
compliant tendon. Everything else — time
constants, facilitation, cross-bridge geometry and rates, the Hill curve — is the `MuscleParameters` ``base`` (for
an imported muscle: `cafaxc.opensim.import_model`'s set, its cross-bridge rates refitted to the muscle's own
force–velocity curve). So Hill-vs-CaFaXC on one muscle differs only by activation, facilitation and cross-bridge
dynamics. The fibre starts at rest as in §10: activation states at u_min, the fibre in equilibrium with the passive
and u_min active forces on these curves, the cross-bridge moments at their exact steady state.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ..equations.bezier import block_size, curve_value
from ..equations.degroote import (degroote_active_force_length, degroote_passive_force_length,
                                  degroote_passive_stiffness, degroote_tendon_force, degroote_tendon_stiffness,
                                  tendon_shape)
from ..equations.thelen import (thelen_active_force_length, thelen_passive_force_length, thelen_passive_stiffness,
                                thelen_tendon_force, thelen_tendon_stiffness)
from ..ops import fmax, register_jitable
from ..parameters import MuscleParameters, ParameterError
from . import layout
from .catalog import (CAFAXC_STATES, HILL_STATES, Model, RELAXATION_SLOTS, register_model, state_index, _names, _units,
                      uses_activation_stage)
from .layout import (F_MAX, HILL_ASYMPTOTE, HILL_CURVATURE, HILL_GUARD, HILL_SLOPE, L_OPT, SE_SLACK, V_MAX)
from .degroote import DeGrooteParameters
from .millard import MillardParameters, active_force_length_curve, fiber_force_length_curve, tendon_force_length_curve
from .muscle_class import MuscleClass
from .thelen import ThelenParameters
from .stages import (activation_stage, dm_ce_force, dm_contraction_given, dm_contraction_implicit_given,
                     facilitation_stage, fibre_cosine, hill_equilibrium_given)
from ..equations.elements import rounded_clamp
from ..equations.hill import hill_velocity

# FAMILY: which curves (BEZIER, THELEN, DEGROOTE); the shapes of the analytic families: ACTIVE_SHAPE (Thelen's
# KshapeActive, DeGroote's active_force_width_scale), PASSIVE_STRAIN (the passive curve's strain at F_max),
# PASSIVE_SHAPE (Thelen's KshapePassive; DeGroote: 1, or 0 with ignore_passive_fiber_force), TENDON_SHAPE (Thelen's
# FmaxTendonStrain, DeGroote's k_T); the Bézier blocks of Millard's curves
LAYOUT = layout.ClassLayout(("FAMILY", "ACTIVE_SHAPE", "PASSIVE_STRAIN", "PASSIVE_SHAPE", "TENDON_SHAPE"),
                            [("ACTIVE_FORCE_LENGTH", block_size(5)), ("FIBER_FORCE_LENGTH", block_size(2)),
                             ("TENDON_FORCE_LENGTH", block_size(2))])
AFL, FPE, TFL = LAYOUT.ACTIVE_FORCE_LENGTH, LAYOUT.FIBER_FORCE_LENGTH, LAYOUT.TENDON_FORCE_LENGTH
FAMILY, ACTIVE_SHAPE, PASSIVE_STRAIN = LAYOUT.FAMILY, LAYOUT.ACTIVE_SHAPE, LAYOUT.PASSIVE_STRAIN
PASSIVE_SHAPE, TENDON_SHAPE = LAYOUT.PASSIVE_SHAPE, LAYOUT.TENDON_SHAPE
BEZIER, THELEN, DEGROOTE = 0.0, 1.0, 2.0  # the values of p[FAMILY]


def _pack_bezier(curves, p):
    """Millard's curves: their Bézier blocks (`cafaxc.models.millard.Curve.packed`)."""
    for start, curve in zip((AFL, FPE, TFL), bezier_curves(curves)):
        block = curve.packed()
        p[start:start + block.size] = block


def _pack_thelen(curves, p):
    p[FAMILY] = THELEN
    p[ACTIVE_SHAPE] = curves.k_shape_active
    p[PASSIVE_STRAIN] = curves.max_muscle_strain
    p[PASSIVE_SHAPE] = curves.k_shape_passive
    p[TENDON_SHAPE] = curves.max_tendon_strain


def _pack_degroote(curves, p):
    p[FAMILY] = DEGROOTE
    p[ACTIVE_SHAPE] = curves.width_scale
    p[PASSIVE_STRAIN] = curves.passive_strain
    p[PASSIVE_SHAPE] = 0.0 if curves.ignore_passive else 1.0
    p[TENDON_SHAPE] = tendon_shape(curves.tendon_strain)


# the parameter type of an OpenSim class -> how its element curves are packed (p[FAMILY], its slots)
CURVE_FAMILIES = {MillardParameters: _pack_bezier, ThelenParameters: _pack_thelen, DeGrooteParameters: _pack_degroote}


def bezier_curves(c):
    """(active force–length, fibre force–length, tendon force–length) `cafaxc.models.millard.Curve` objects of a
    `MillardParameters` set, from its XML properties as they stand."""
    return (active_force_length_curve(c.afl_min_norm_active_fiber_length, c.afl_transition_norm_fiber_length,
                                      c.afl_max_norm_active_fiber_length, c.afl_shallow_ascending_slope,
                                      c.afl_minimum_value),
            fiber_force_length_curve(c.fpe_strain_at_zero_force, c.fpe_strain_at_one_norm_force,
                                     c.fpe_stiffness_at_low_force, c.fpe_stiffness_at_one_norm_force, c.fpe_curviness),
            tendon_force_length_curve(c.tfl_strain_at_one_norm_force, c.tfl_stiffness_at_one_norm_force,
                                      c.tfl_norm_force_at_toe_end, c.tfl_curviness))


@dataclass(frozen=True)
class OwnCurveParameters:
    """A muscle on its own OpenSim curves: ``base`` for everything but the element curves, ``curves`` for them.

    ``curves`` is the muscle's own parameter set (`MillardParameters`, `ThelenParameters` or `DeGrooteParameters`,
    `CURVE_FAMILIES`); ``base`` and ``curves`` must describe the same muscle–tendon unit (F_max, ℓ_opt, ℓ_T0 and
    pennation equal).
    """

    base: MuscleParameters
    curves: object

    def __post_init__(self):
        if not isinstance(self.base, MuscleParameters) or type(self.curves) not in CURVE_FAMILIES:
            raise ParameterError("OwnCurveParameters needs a MuscleParameters 'base' and 'curves' of one of "
                                 f"{', '.join(t.__name__ for t in CURVE_FAMILIES)}, got {type(self.curves).__name__}")
        pairs = (("f_max", "f_max"), ("l_opt", "l_opt"), ("se_slack", "se_slack"), ("pennation", "pennation"))
        for b, c in pairs:
            if not math.isclose(getattr(self.base, b), getattr(self.curves, c), rel_tol=1e-12, abs_tol=1e-15):
                raise ParameterError(f"OwnCurveParameters: base '{b}' ({getattr(self.base, b)!r}) differs from the "
                                     f"curves' '{c}' ({getattr(self.curves, c)!r}); expected one muscle")

    def __getattr__(self, name):  # name, f_max, l_opt, se_slack, pennation_height, l_mt0, q_hat … of the base
        if name in ("base", "curves") or name.startswith("__"):
            raise AttributeError(name)
        return getattr(self.base, name)

    def replace(self, **changes):
        """A checked copy with ``changes`` to the base's fields."""
        return dataclasses.replace(self, base=self.base.replace(**changes))

    def element_curves(self):
        """(active force–length, fibre force–length, tendon force–length) `cafaxc.models.millard.Curve` objects of
        Millard's curves (`bezier_curves`)."""
        if not isinstance(self.curves, MillardParameters):
            raise ParameterError(f"the element curves of {type(self.curves).__name__} are analytic, not Bézier curves")
        return bezier_curves(self.curves)


def pack(params, options, settings):
    """Today's vector of the base (`cafaxc.models.layout.pack`), then the family's slots or curve blocks; a rigid
    tendon is not a form of the own curves (one sentence)."""
    if params.base.rigid_tendon:
        raise ParameterError(f"muscle '{params.base.name}' has a rigid tendon, and the own-curve models run a "
                             "compliant one on its own curve: set rigid_tendon = false on the base (an OpenSim "
                             "import: tendons='compliant')")
    p = np.zeros(LAYOUT.size)
    p[:layout.SIZE] = layout.pack(params.base, options, params.base.q_hat[1], settings)
    CURVE_FAMILIES[type(params.curves)](params.curves, p)
    return p


@register_jitable
def own_elements(l_m, l_mt, p):
    """(f_L, f_PE, df_PE/d(ℓ_M/ℓ_opt), f_T, df_T/d(ℓ_T/ℓ_T0), cos α) on the muscle's own curves (p[FAMILY])."""
    cos_a = fibre_cosine(l_m, p)
    lam = l_m / p[L_OPT]
    norm_tendon = (l_mt - l_m * cos_a) / p[SE_SLACK]
    if p[FAMILY] == BEZIER:  # a parameter (a number in CasADi too): one family's curves are evaluated
        f_l, _ = curve_value(p, AFL, 5, lam)
        f_pe, k_pe = curve_value(p, FPE, 2, lam)
        f_t, k_t = curve_value(p, TFL, 2, norm_tendon)
    elif p[FAMILY] == THELEN:
        f_l = thelen_active_force_length(lam, p[ACTIVE_SHAPE])
        f_pe = thelen_passive_force_length(lam, p[PASSIVE_STRAIN], p[PASSIVE_SHAPE])
        k_pe = thelen_passive_stiffness(lam, p[PASSIVE_STRAIN], p[PASSIVE_SHAPE])
        f_t = thelen_tendon_force(norm_tendon - 1.0, p[TENDON_SHAPE])
        k_t = thelen_tendon_stiffness(norm_tendon - 1.0, p[TENDON_SHAPE])
    else:
        f_l = degroote_active_force_length(lam, p[ACTIVE_SHAPE])
        f_pe = p[PASSIVE_SHAPE] * degroote_passive_force_length(lam, p[PASSIVE_STRAIN])
        k_pe = p[PASSIVE_SHAPE] * degroote_passive_stiffness(lam, p[PASSIVE_STRAIN])
        f_t = degroote_tendon_force(norm_tendon, p[TENDON_SHAPE])
        k_t = degroote_tendon_stiffness(norm_tendon, p[TENDON_SHAPE])
    return f_l, f_pe, k_pe, f_t, k_t, cos_a


_CX_C, _CX_R, _CX_Q0, _CX_Q1, _CX_Q2, _CX_L = (state_index(CAFAXC_STATES, n) for n in ("c", "r", "Q0", "Q1", "Q2",
                                                                                        "l_ce"))
_HILL_A, _HILL_L = state_index(HILL_STATES, "a"), state_index(HILL_STATES, "l_ce")


@uses_activation_stage
@register_jitable
def own_cafaxc_rhs(x, p, u, l_mt, v_mt):
    """CaFaXC (§9.3) with the DM contraction on the muscle's own element curves."""
    c, r, q0, q1, q2, l_m = x[_CX_C], x[_CX_R], x[_CX_Q0], x[_CX_Q1], x[_CX_Q2], x[_CX_L]
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(l_m, l_mt, p)
    k_se = k_t * p[L_OPT] / p[SE_SLACK]
    dq0, dq1, dq2, dl = dm_contraction_given(r, q0, q1, q2, l_m, v_mt, f_l, k_se, k_pe, f_pe, cos_a, p)
    return (activation_stage(u, c, p), facilitation_stage(c, r, p), dq0, dq1, dq2, dl)


@register_jitable
def own_moment_start_forces(l_m, l_mt, p):
    """(f_L, F_PE N, F_T N, cos α) at fibre length ``l_m`` and MTU length ``l_mt`` (m) on the muscle's own curves:
    the joint solve's consistent first node (`MuscleClass.moment_start_forces`)."""
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(l_m, l_mt, p)
    return f_l, p[F_MAX] * f_pe, p[F_MAX] * f_t, cos_a


@register_jitable
def own_moment_contraction_implicit(rho, q0, q1, q2, l_m, l_mt, v_mt, v_n, p):
    """(dQ0, dQ1, dQ2, dℓ_M, residual) of `own_cafaxc_rhs`'s DM contraction with the normalised fibre velocity
    ṽ_M = ``v_n`` (ℓ_opt/s) given: the joint solve's implicit form on the muscle's own curves
    (`cafaxc.models.stages.dm_contraction_implicit_given`), its residual zero exactly where `own_cafaxc_rhs` gives
    dℓ_M/dt = ṽ_M ℓ_opt."""
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(l_m, l_mt, p)
    k_se = k_t * p[L_OPT] / p[SE_SLACK]
    return dm_contraction_implicit_given(rho, q0, q1, q2, l_m, v_mt, v_n, f_l, k_se, k_pe, f_pe, cos_a, p)


@register_jitable
def own_cafaxc_forces(x, p, l_mt):
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(x[_CX_L], l_mt, p)
    return p[F_MAX] * f_t, p[F_MAX] * f_pe, dm_ce_force(x[_CX_Q1], p)


@uses_activation_stage
@register_jitable
def own_hill_rhs(x, p, u, l_mt, v_mt):
    """The Hill-type model (§9.1) on the muscle's own element curves (its Hill curve from the base)."""
    a, l_m = x[_HILL_A], x[_HILL_L]
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(l_m, l_mt, p)
    force = fmax(f_t / cos_a - f_pe, 0.0)
    v = hill_velocity(a, force, f_l, p[V_MAX], p[HILL_CURVATURE], p[HILL_ASYMPTOTE], p[HILL_SLOPE], p[HILL_GUARD])
    return (activation_stage(u, a, p), v * p[L_OPT])


@register_jitable
def own_hill_contraction_rounded(a, l_m, l_mt, v_n, p, clamp_width):
    """(dℓ_M/dt m/s, residual) of `own_hill_rhs` with the normalised fibre velocity ṽ_M = ``v_n`` (ℓ_opt/s) given:
    the joint solve's implicit form on the muscle's own curves, the force equilibrium F_CE/F_max − a·y(ṽ_M)
    (`cafaxc.models.stages.hill_equilibrium_given`), zero exactly where `own_hill_rhs` gives dℓ_M/dt = ṽ_M ℓ_opt (no
    smooth switch, ``clamp_width`` 0); the CE force's clamp max(f_T/cos α − f_PE, 0) rounded over ``clamp_width``
    (F_max), as `cafaxc.models.stages.hill_contraction_rounded` rounds it; the tendon is the muscle's own curve."""
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(l_m, l_mt, p)
    force = rounded_clamp(f_t / cos_a - f_pe, clamp_width)
    return v_n * p[L_OPT], hill_equilibrium_given(a, f_l, v_n, force, p)


@register_jitable
def own_hill_forces(x, p, l_mt):
    f_l, f_pe, k_pe, f_t, k_t, cos_a = own_elements(x[_HILL_L], l_mt, p)
    return p[F_MAX] * f_t, p[F_MAX] * f_pe, p[F_MAX] * fmax(f_t / cos_a - f_pe, 0.0)


def own_fibre_equilibrium(params, p, l_mt, u_min):
    """ℓ_M0 (m) with (f_PE + u_min f_L) cos α = f_T at MTU length ``l_mt`` (m) on the own curves (§10 steps 1–2)."""
    along = l_mt - params.se_slack
    if not along > 0:
        raise ParameterError(f"parameter 'se_slack' ({params.se_slack} m) leaves no fibre length at MTU length "
                             f"{l_mt:.6g} m; expected se_slack shorter than the MTU")
    h = params.pennation_height
    slack = math.hypot(along, h)

    def residual(l_m):
        f_l, f_pe, _, f_t, _, cos_a = own_elements(l_m, l_mt, p)
        return float((f_pe + u_min * f_l) * cos_a - f_t)

    from scipy.optimize import brentq  # imported here: keeps `import cafaxc` light

    lo = max(h / 0.995, 0.05 * params.l_opt)
    if residual(slack) <= 0.0 or residual(lo) >= 0.0:
        return slack if residual(slack) <= 0.0 else lo
    return brentq(residual, lo, slack, xtol=1e-15, rtol=4 * 2.220446049250313e-16, maxiter=200)


def _rest(model_name):
    def rest_state(params, p, l_mt, v_mt, u, settings):
        l_m0 = own_fibre_equilibrium(params, p, l_mt, settings.u_min)
        f_l0 = own_elements(l_m0, l_mt, p)[0]
        return MODELS_OWN[model_name].initial_state(params.base, l_m0, float(f_l0), settings.u_min)

    return rest_state


def _class(model_name, states, **joint_solve):
    return MuscleClass(OwnCurveParameters, pack, _rest(model_name),
                       tuple((n, RELAXATION_SLOTS[n]) for n in states), closed_form=True,
                       keep=(curve_value,), trace_slots=(FAMILY,), **joint_solve)


MODELS_OWN = {}
for _model in (
        Model("cafaxc_own", "CaFaXC on the muscle's own OpenSim curves (f_L, f_PE, f_T): calcium + facilitation + DM",
              _names(CAFAXC_STATES), _units(CAFAXC_STATES), own_cafaxc_rhs, own_cafaxc_forces,
              lambda params: params.base.q_hat[1], activation_states=("c", "r"),
              muscle_class=_class("cafaxc_own", ("c", "r"), moment_start_forces=own_moment_start_forces,
                                  moment_contraction_implicit=own_moment_contraction_implicit)),
        Model("hill_own", "Hill-type model on the muscle's own OpenSim curves (f_L, f_PE, f_T)",
              _names(HILL_STATES), _units(HILL_STATES), own_hill_rhs, own_hill_forces,
              lambda params: params.base.q_hat[1],
              muscle_class=_class("hill_own", ("a",), hill_contraction_rounded=own_hill_contraction_rounded))):
    MODELS_OWN[_model.name] = register_model(_model)
