"""Flat parameter vector seen by compiled right-hand sides: one index per quantity.

Compiled code indexes ``p[F_MAX]`` etc.; `pack` builds the vector from
`MuscleParameters`, the numerical settings (`NumericalSettings`: U_MIN) and the model options.

Section numbers (§) refer to docs/model.md.
"""
import math

import numpy as np

NAMES = (
    "F_MAX", "L_OPT", "FL_WIDTH", "V_MAX", "HILL_CURVATURE", "HILL_ASYMPTOTE", "HILL_SLOPE", "U_MIN",
    "PE_SLACK", "PE_MAX", "SE_SLACK", "SE_TOE_STRAIN", "SE_TOE_FORCE", "SE_STIFFNESS", "SE_SHAPE",
    "GAMMA", "MU", "F1", "G1", "G2", "G3", "TAU_ACT", "TAU_DEACT", "TAU_FAC", "TAU_DEF", "Q1_MAX",
    "FIXED_OVERLAP", "FIXED_OVERLAP_VALUE", "NO_TENDON", "MAXIMAL", "HILL_GUARD", "SWITCH_WIDTH", "L_MT0", "MOMENT_ARM",
    "PENNATION_H", "PE_WIDTH", "SE_EXP_SHAPE", "RIGID_TENDON",
)
(F_MAX, L_OPT, FL_WIDTH, V_MAX, HILL_CURVATURE, HILL_ASYMPTOTE, HILL_SLOPE, U_MIN,
 PE_SLACK, PE_MAX, SE_SLACK, SE_TOE_STRAIN, SE_TOE_FORCE, SE_STIFFNESS, SE_SHAPE,
 GAMMA, MU, F1, G1, G2, G3, TAU_ACT, TAU_DEACT, TAU_FAC, TAU_DEF, Q1_MAX,
 FIXED_OVERLAP, FIXED_OVERLAP_VALUE, NO_TENDON, MAXIMAL, HILL_GUARD, SWITCH_WIDTH, L_MT0, MOMENT_ARM,
 PENNATION_H, PE_WIDTH, SE_EXP_SHAPE, RIGID_TENDON) = range(len(NAMES))
SIZE = len(NAMES)


# Slots holding a MuscleParameters field as it is (everything else is derived or an option switch).
FIELD_SLOTS = {
    "f_max": F_MAX, "l_opt": L_OPT, "fl_width": FL_WIDTH, "v_max": V_MAX, "hill_curvature": HILL_CURVATURE,
    "hill_asymptote": HILL_ASYMPTOTE, "hill_slope_factor": HILL_SLOPE, "pe_slack": PE_SLACK,
    "pe_max_length": PE_MAX, "se_slack": SE_SLACK, "se_toe_strain": SE_TOE_STRAIN, "se_toe_force": SE_TOE_FORCE,
    "se_stiffness": SE_STIFFNESS, "mu": MU, "f1": F1, "g1": G1, "g2": G2, "g3": G3, "tau_act": TAU_ACT,
    "tau_deact": TAU_DEACT, "tau_fac": TAU_FAC, "tau_def": TAU_DEF, "moment_arm": MOMENT_ARM,
}
# Slots holding a MuscleParameters switch field (`cafaxc.parameters.SWITCH_FIELDS`) as 1.0 or 0.0: physiology, but
# a switch like the options, so CasADi traces take them as numbers (`TRACE_CONSTANT_SLOTS`), never as parameters
SWITCH_FIELD_SLOTS = {"rigid_tendon": RIGID_TENDON}
SETTING_SLOTS = {"u_min": U_MIN}  # slots holding a NumericalSettings field as it is
# σ, γ, Q1_max, ℓ_MT0, h = ℓ_opt sin α_opt and e^σ (computed once here: the right-hand side and the forces table
# would evaluate exp(σ) at every call, since numba cannot hoist a read of p past the integrator's stores)
DERIVED_SLOTS = (SE_SHAPE, GAMMA, Q1_MAX, L_MT0, PENNATION_H, SE_EXP_SHAPE)
OPTION_SLOTS = (FIXED_OVERLAP, FIXED_OVERLAP_VALUE, NO_TENDON, MAXIMAL, HILL_GUARD, SWITCH_WIDTH, PE_WIDTH)
# The option switches among them: 1.0 set, 0.0 not, read as `cafaxc.ops.is_set` (p[MAXIMAL]) by every stage. They
# are numbers of the vector, not compile-time constants, so that one compiled kernel serves every option.
FLAG_SLOTS = (FIXED_OVERLAP, NO_TENDON, MAXIMAL, HILL_GUARD, RIGID_TENDON)
# Slots a CasADi trace holds as numbers (the options and the switch fields): the stages branch on them at trace time
TRACE_CONSTANT_SLOTS = (*OPTION_SLOTS, *SWITCH_FIELD_SLOTS.values())


def pack(params, options, q1_max, settings):
    """Parameter vector for compiled code; ``q1_max`` is the model's isometric first moment (§5.5), ``settings``
    the run's `NumericalSettings`."""
    p = np.empty(SIZE)
    for name, slot in FIELD_SLOTS.items():
        p[slot] = getattr(params, name)
    for name, slot in SWITCH_FIELD_SLOTS.items():
        p[slot] = 1.0 if getattr(params, name) else 0.0
    for name, slot in SETTING_SLOTS.items():
        p[slot] = getattr(settings, name)
    p[SE_SHAPE], p[GAMMA], p[Q1_MAX], p[L_MT0] = params.se_shape, params.gamma, q1_max, params.l_mt0
    p[PENNATION_H] = params.pennation_height
    p[SE_EXP_SHAPE] = math.exp(p[SE_SHAPE])  # the same libm exp as compiled code's: bitwise its exp(σ)
    p[FIXED_OVERLAP] = 1.0 if options.fixed_overlap is not None else 0.0
    p[FIXED_OVERLAP_VALUE] = options.fixed_overlap if options.fixed_overlap is not None else 1.0
    p[NO_TENDON] = float(options.no_tendon)
    p[MAXIMAL] = float(options.maximal)
    p[HILL_GUARD] = float(options.hill_guard)
    p[SWITCH_WIDTH] = options.switch_width
    p[PE_WIDTH] = options.pe_smoothing
    return p

assert sorted((*FIELD_SLOTS.values(), *SWITCH_FIELD_SLOTS.values(), *SETTING_SLOTS.values(), *DERIVED_SLOTS,
               *OPTION_SLOTS)) == list(range(SIZE)), "every slot once"


class ClassLayout:
    """Slots of the flat vector of a model with parameters of its own (a muscle class, docs/design.md §6).

    The vector starts with the `SIZE` slots above (the shared header: engines read U_MIN, MAXIMAL, SWITCH_WIDTH and
    the relaxation time constants there, whatever the model), then the class's scalar slots ``names`` in order,
    then its blocks (e.g. a curve's packed control points) of the given sizes.

    Parameters
    ----------
    names : sequence of str
        The class's scalar slots; ``layout.index[name]`` (or attribute access) is each one's position in the vector.
    blocks : sequence of (str, int)
        Named blocks of consecutive slots after the scalars: ``layout.index[name]`` is the block's first slot.
    """

    def __init__(self, names, blocks=()):
        self.index = {}
        at = SIZE
        for name in names:
            self.index[name] = at
            at += 1
        for name, size in blocks:
            self.index[name] = at
            at += int(size)
        self.size = at

    def __getattr__(self, name):
        try:
            return self.__dict__["index"][name]
        except KeyError:
            raise AttributeError(name) from None

    def empty(self, settings, options, **shared):
        """A vector of this layout: header slots U_MIN (from ``settings``), MAXIMAL (from ``options``) and the shared
        slots given by keyword (``F_MAX=...``, upper-case header names), everything else 0."""
        p = np.zeros(self.size)
        p[U_MIN] = settings.u_min
        p[MAXIMAL] = float(options.maximal)
        for name, value in shared.items():
            p[NAMES.index(name)] = value
        return p
