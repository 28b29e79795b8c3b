"""CasADi evaluation of the same right-hand sides on symbols (the basis for optimal control and exact sensitivities).

Section numbers (§) refer to docs/model.md.
"""
import casadi as ca
import numpy as np

from ..equations.crossbridge import dm_kinetics, gear_ratio
from ..equations.elements import mtu_rest_length, se_shape_residual
from ..equations.pennation import pennation_height
from ..models import get_model
from ..models import layout
from ..models.options import ModelOptions
from ..parameters import preset
from ..settings import DEFAULT_SETTINGS

# Primary parameters of the sensitivity form, in the order of its input ``p``: every MuscleParameters field
# the right-hand side depends on (directly, or through σ, γ, Q̂, ℓ_MT0 and the pennation thickness h).
SENSITIVITY_PARAMETERS = (*layout.FIELD_SLOTS, "reach", "sarcomere", "l_m0", "pennation")


def sensitivity_values(params):
    """Values of `SENSITIVITY_PARAMETERS` for a parameter set (SI units), the numeric ``p`` input."""
    params = preset(params)
    return np.array([getattr(params, name) for name in SENSITIVITY_PARAMETERS], float)


def _root(name, residual, x0, parameters):
    """The root of ``residual(x, parameters)`` near x0 as an expression of ``parameters`` (MX).

    ``casadi.rootfinder`` (Newton) solves it at evaluation time; its derivatives follow from the
    implicit-function theorem, so derivatives through the root are exact.
    """
    x = ca.SX.sym("x", len(x0))
    q = ca.SX.sym("q", parameters.numel())
    g = ca.Function(f"{name}_residual", [x, q], [ca.vertcat(*residual(x, q))])
    solver = ca.rootfinder(name, "newton", g, {"abstol": 1e-13, "abstolStep": 1e-15, "max_iter": 100})
    return solver(ca.DM(list(x0)), parameters)


def _derived_parameter_vector(theta, p_num, params):
    """The flat vector of `cafaxc.models.layout` with fields and derived slots as expressions of ``theta``."""
    if set(layout.DERIVED_SLOTS) != {layout.GAMMA, layout.L_MT0, layout.SE_SHAPE, layout.Q1_MAX, layout.PENNATION_H,
                                     layout.SE_EXP_SHAPE}:
        raise NotImplementedError("a derived parameter slot has no symbolic expression in the sensitivity form")
    th = {name: theta[i] for i, name in enumerate(SENSITIVITY_PARAMETERS)}
    p = [ca.MX(float(v)) for v in p_num]  # option switches stay numbers
    for name, slot in layout.FIELD_SLOTS.items():
        p[slot] = th[name]
    p[layout.GAMMA] = gear_ratio(th["reach"], th["sarcomere"])
    p[layout.L_MT0] = mtu_rest_length(th["se_slack"], th["l_m0"])
    # σ: the non-trivial root of the toe-slope mismatch; dividing by σ removes the trivial root σ = 0 (§2.3)
    p[layout.SE_SHAPE] = _root("se_shape", lambda s, q: [se_shape_residual(s[0], q[0], q[1], q[2]) / s[0]],
                               [params.se_shape], ca.vertcat(th["se_toe_strain"], th["se_toe_force"],
                                                             th["se_stiffness"]))
    p[layout.SE_EXP_SHAPE] = ca.exp(p[layout.SE_SHAPE])
    # Q̂: the DM isometric steady state at ρ = f_L = 1 (§7.5); Q1_max = Q̂1 for every moment-form model
    q_hat = _root("q_hat", lambda x, q: dm_kinetics(x[0], x[1], x[2], 1.0, q[0], q[1], q[2], q[3]), params.q_hat,
                  ca.vertcat(th["f1"], th["g1"], th["g2"], th["g3"]))
    p[layout.Q1_MAX] = q_hat[1]
    p[layout.PENNATION_H] = pennation_height(th["l_opt"], th["pennation"])
    return ca.vertcat(*p)


def symbolic_rhs(model, params="human-quadriceps", options=None, parameters_symbolic=False, settings=DEFAULT_SETTINGS):
    """A ``casadi.Function`` (x, u, l_mt, v_mt[, p]) → ẋ of ``model``, traced from the same equations numba compiles.

    With ``parameters_symbolic`` the primary parameters `SENSITIVITY_PARAMETERS` (SI units, values from
    `sensitivity_values`) are an extra input ``p`` and every derived quantity (σ, γ, Q̂, ℓ_MT0) is an
    expression of them — σ and Q̂ through ``casadi.rootfinder`` started from the values of ``params`` — so
    derivatives with respect to ``p`` are exact; switches (fixed overlap, maximal, no-tendon) are taken from the
    ``options`` at trace time, the excitation floor from ``settings`` (`cafaxc.NumericalSettings`).
    """
    model = get_model(model)
    if model.rhs is None:
        raise ValueError(f"model '{model.name}' has no moment-form right-hand side for CasADi")
    params = model.resolve(params)
    options = options or ModelOptions()
    p_num = model.pack(params, options, settings)
    x = ca.SX.sym("x", model.n_states)
    u, l_mt, v_mt = ca.SX.sym("u"), ca.SX.sym("l_mt"), ca.SX.sym("v_mt")
    if not parameters_symbolic:
        dx = ca.vertcat(*model.rhs(x, p_num, u, l_mt, v_mt))
        return ca.Function(f"{model.name}_rhs", [x, u, l_mt, v_mt], [dx], ["x", "u", "l_mt", "v_mt"], ["xdot"])
    if model.muscle_class is not None:
        raise ValueError(f"model '{model.name}' has parameters of its own; no sensitivity form for it")
    if model.q1_max(params) != params.q_hat[1]:
        raise ValueError(f"model '{model.name}' does not scale force by Q̂1; no sensitivity form for it")
    p_sym = ca.SX.sym("p", layout.SIZE)
    p = [p_num[i] if i in layout.TRACE_CONSTANT_SLOTS else p_sym[i] for i in range(layout.SIZE)]
    flat = ca.Function("flat_rhs", [x, u, l_mt, v_mt, p_sym], [ca.vertcat(*model.rhs(x, p, u, l_mt, v_mt))])
    X, U, L, V = ca.MX.sym("x", model.n_states), ca.MX.sym("u"), ca.MX.sym("l_mt"), ca.MX.sym("v_mt")
    theta = ca.MX.sym("p", len(SENSITIVITY_PARAMETERS))
    dx = flat(X, U, L, V, _derived_parameter_vector(theta, p_num, params))
    return ca.Function(f"{model.name}_rhs", [X, U, L, V, theta], [dx], ["x", "u", "l_mt", "v_mt", "p"], ["xdot"])


def evaluate(function, x, u, l_mt, v_mt):
    return np.asarray(function(x, u, l_mt, v_mt)).ravel()
