"""CasADi evaluation of the same right-hand sides on symbols (the basis for optimal control and exact sensitivities)."""
import casadi as ca
import numpy as np

from ..models import get_model
from ..models import layout
from ..parameters import preset


def symbolic_rhs(model, params="human-quadriceps", options=None, parameters_symbolic=False):
    """A ``casadi.Function`` (x, u, l_mt, v_mt[, p]) → ẋ of ``model``, traced from the same equations numba compiles.

    With ``parameters_symbolic`` the flat parameter vector (see :mod:`cafaxc.models.layout`) is an extra
    input, so gradients with respect to parameters are available; switches (optimum, maximal, no-tendon)
    are then taken from the ``options`` at trace time.
    """
    from ..simulation import ModelOptions

    model = get_model(model)
    if model.rhs is None:
        raise ValueError(f"model '{model.name}' has no moment-form right-hand side for CasADi")
    params = preset(params)
    options = options or ModelOptions()
    p_num = layout.pack(params, options, model.q1_max(params))
    x = ca.SX.sym("x", model.n_states)
    u, l_mt, v_mt = ca.SX.sym("u"), ca.SX.sym("l_mt"), ca.SX.sym("v_mt")
    if parameters_symbolic:
        p_sym = ca.SX.sym("p", layout.SIZE)
        flags = (layout.OPTIMUM, layout.NO_TENDON, layout.MAXIMAL, layout.HILL_GUARD, layout.SWITCH_WIDTH)
        p = [p_num[i] if i in flags else p_sym[i] for i in range(layout.SIZE)]
        dx = ca.vertcat(*model.rhs(x, p, u, l_mt, v_mt))
        return ca.Function(f"{model.name}_rhs", [x, u, l_mt, v_mt, p_sym], [dx], ["x", "u", "l_mt", "v_mt", "p"], ["xdot"])
    dx = ca.vertcat(*model.rhs(x, p_num, u, l_mt, v_mt))
    return ca.Function(f"{model.name}_rhs", [x, u, l_mt, v_mt], [dx], ["x", "u", "l_mt", "v_mt"], ["xdot"])


def evaluate(function, x, u, l_mt, v_mt):
    return np.asarray(function(x, u, l_mt, v_mt)).ravel()
