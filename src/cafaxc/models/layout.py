"""Flat parameter vector seen by compiled right-hand sides: one index per quantity.

Compiled code indexes ``p[F_MAX]`` etc.; :func:`pack` builds the vector from
:class:`~cafaxc.parameters.MuscleParameters` and the model options.
"""
import numpy as np

NAMES = (
    "F_MAX", "L_OPT", "FL_WIDTH", "V_MAX", "HILL_CURVATURE", "HILL_ASYMPTOTE", "HILL_SLOPE", "U_MIN",
    "PE_SLACK", "PE_MAX", "SE_SLACK", "SE_TOE_STRAIN", "SE_TOE_FORCE", "SE_STIFFNESS", "SE_SHAPE",
    "GAMMA", "MU", "F1", "G1", "G2", "G3", "TAU_ACT", "TAU_DEACT", "TAU_FAC", "TAU_DEF", "Q1_MAX",
    "OPTIMUM", "OPTIMUM_FL", "NO_TENDON", "MAXIMAL", "HILL_GUARD", "SWITCH_WIDTH", "L_MT0", "MOMENT_ARM",
)
(F_MAX, L_OPT, FL_WIDTH, V_MAX, HILL_CURVATURE, HILL_ASYMPTOTE, HILL_SLOPE, U_MIN,
 PE_SLACK, PE_MAX, SE_SLACK, SE_TOE_STRAIN, SE_TOE_FORCE, SE_STIFFNESS, SE_SHAPE,
 GAMMA, MU, F1, G1, G2, G3, TAU_ACT, TAU_DEACT, TAU_FAC, TAU_DEF, Q1_MAX,
 OPTIMUM, OPTIMUM_FL, NO_TENDON, MAXIMAL, HILL_GUARD, SWITCH_WIDTH, L_MT0, MOMENT_ARM) = range(len(NAMES))
SIZE = len(NAMES)


def pack(params, options, q1_max):
    """Parameter vector for compiled code; ``q1_max`` is the model's isometric first moment (§5.5)."""
    p = np.empty(SIZE)
    p[F_MAX], p[L_OPT], p[FL_WIDTH] = params.f_max, params.l_opt, params.fl_width
    p[V_MAX], p[HILL_CURVATURE] = params.v_max, params.hill_curvature
    p[HILL_ASYMPTOTE], p[HILL_SLOPE], p[U_MIN] = params.hill_asymptote, params.hill_slope_factor, params.u_min
    p[PE_SLACK], p[PE_MAX] = params.pe_slack, params.pe_max_length
    p[SE_SLACK], p[SE_TOE_STRAIN], p[SE_TOE_FORCE] = params.se_slack, params.se_toe_strain, params.se_toe_force
    p[SE_STIFFNESS], p[SE_SHAPE] = params.se_stiffness, params.se_shape
    p[GAMMA], p[MU] = params.gamma, params.mu
    p[F1], p[G1], p[G2], p[G3] = params.f1, params.g1, params.g2, params.g3
    p[TAU_ACT], p[TAU_DEACT], p[TAU_FAC], p[TAU_DEF] = params.tau_act, params.tau_deact, params.tau_fac, params.tau_def
    p[Q1_MAX] = q1_max
    p[OPTIMUM] = 1.0 if options.optimum is not None else 0.0
    p[OPTIMUM_FL] = options.optimum if options.optimum is not None else 1.0
    p[NO_TENDON] = float(options.no_tendon)
    p[MAXIMAL] = float(options.maximal)
    p[HILL_GUARD] = float(options.hill_guard)
    p[SWITCH_WIDTH] = options.switch_width
    p[L_MT0], p[MOMENT_ARM] = params.l_mt0, params.moment_arm
    return p
