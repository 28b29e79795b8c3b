"""CasADi parameter sensitivities: derived quantities are expressions of the primary parameters (issue 7 §1.4).

Every parameter's derivative of the right-hand side is checked against central finite differences of the
numba right-hand side, whose derived quantities (σ, γ, Q̂, ℓ_MT0) are recomputed numerically per perturbed set.
"""
import casadi as ca
import numpy as np
import pytest

import cafaxc
from cafaxc.engines.casadi_engine import SENSITIVITY_PARAMETERS, sensitivity_values, symbolic_rhs
from cafaxc.engines.compiled import entries
from cafaxc.engines.kernel_io import KernelInputs
from cafaxc.models import layout

# (fibre length, MTU length, MTU velocity): tendon in the toe region, tendon linear with PE slack, tendon slack
STATES = [(0.1076, 0.328, 0.1), (0.085, 0.328, -0.2), (0.125, 0.328, 0.0)]
ACTIVE = {"a": 0.5, "c": 0.6, "r": 0.4, "Q0": 0.1, "Q1": 0.05, "Q2": 0.03}


def _numeric_rhs(model, params, options, x, u, l_mt, v_mt):
    p = layout.pack(params, options, model.q1_max(params), cafaxc.NumericalSettings())
    inp = KernelInputs.constant(u, l_mt, v_mt)
    return entries(model, False).evaluate(0.0, x, p, inp)


def _jacobian(f, n_states):
    X, U, L, V = ca.MX.sym("x", n_states), ca.MX.sym("u"), ca.MX.sym("l"), ca.MX.sym("v")
    P = ca.MX.sym("p", len(SENSITIVITY_PARAMETERS))
    return ca.Function("J", [X, U, L, V, P], [ca.jacobian(f(X, U, L, V, P), P)])


def test_sensitivity_parameters_cover_every_field_the_model_uses():
    # the switches (rigid_tendon) are not numbers to differentiate by: the traces hold them fixed
    assert set(SENSITIVITY_PARAMETERS) == set(cafaxc.parameters.parameter_names()) - {
        "name", *cafaxc.parameters.SWITCH_FIELDS}


@pytest.mark.parametrize("name", ["dm", "cafaxc", "hill", "cafac"])
@pytest.mark.parametrize("options", [cafaxc.ModelOptions(), cafaxc.ModelOptions(switch_width=0.01)])
@pytest.mark.parametrize("pennation", [0.0, 0.2])
def test_every_parameter_derivative_matches_finite_differences(human, name, options, pennation):
    human = human.replace(pennation=pennation)
    model = cafaxc.get_model(name)
    f = symbolic_rhs(model, human, options, parameters_symbolic=True)
    jac = _jacobian(f, model.n_states)
    theta = sensitivity_values(human)
    for l_m, l_mt, v_mt in STATES:
        x = np.array([ACTIVE.get(n, l_m) for n in model.state_names])
        f0 = _numeric_rhs(model, human, options, x, 0.7, l_mt, v_mt)
        assert np.asarray(f(x, 0.7, l_mt, v_mt, theta)).ravel() == pytest.approx(f0, rel=1e-12, abs=1e-15)
        exact = np.array(jac(x, 0.7, l_mt, v_mt, theta))
        for j, field in enumerate(SENSITIVITY_PARAMETERS):
            value = getattr(human, field)
            if value == 0.0:  # pennation 0 is the boundary of its domain; covered by the pennated set
                continue
            step = 1e-6 * abs(value)
            up = _numeric_rhs(model, human.replace(**{field: value + step}), options, x, 0.7, l_mt, v_mt)
            down = _numeric_rhs(model, human.replace(**{field: value - step}), options, x, 0.7, l_mt, v_mt)
            fd = (up - down) / (2 * step)
            floor = 1e-8 * (np.abs(f0) + 1e-3 * np.max(np.abs(f0))) / abs(value)
            assert np.all(np.abs(exact[:, j] - fd) <= 1e-5 * np.abs(fd) + floor), (field, l_m, exact[:, j], fd)


def test_tendon_stiffness_sensitivity_in_the_toe_region_is_not_zero(human):
    """Issue 7 §1.4: with σ a constant symbol d(dℓ_M/dt)/d se_stiffness was exactly 0 in the toe region."""
    model = cafaxc.get_model("cafaxc")
    f = symbolic_rhs(model, human, parameters_symbolic=True)
    x = np.array([0.6, 0.4, 0.1, 0.05, 0.03, 0.1076])  # tendon strain 0.075 < ε_m = 0.1
    exact = np.array(_jacobian(f, 6)(x, 0.7, 0.328, 0.1, sensitivity_values(human)))
    j = SENSITIVITY_PARAMETERS.index("se_stiffness")
    step = 1e-4
    fd = (_numeric_rhs(model, human.replace(se_stiffness=31 + step), cafaxc.ModelOptions(), x, 0.7, 0.328, 0.1)
          - _numeric_rhs(model, human.replace(se_stiffness=31 - step), cafaxc.ModelOptions(), x, 0.7, 0.328, 0.1)) / (
        2 * step)
    assert fd[5] != 0.0 and exact[5, j] == pytest.approx(fd[5], rel=1e-5)


def test_derived_quantities_follow_the_parameter_input(human, mouse):
    """The human-traced function evaluated at the mouse parameters is the mouse right-hand side (σ, γ, Q̂, ℓ_MT0
    recomputed from the input, not frozen at trace time)."""
    model = cafaxc.get_model("cafaxc")
    f = symbolic_rhs(model, human, parameters_symbolic=True)
    for params, l_m, l_mt in ((mouse, 0.0167, 0.0545),
                              (human.replace(se_toe_strain=0.08, sarcomere=2.4e-6, f1=200.0), 0.1076, 0.328)):
        x = np.array([0.6, 0.4, 0.1, 0.05, 0.03, l_m])
        got = np.asarray(f(x, 0.7, l_mt, 0.01, sensitivity_values(params))).ravel()
        assert got == pytest.approx(_numeric_rhs(model, params, cafaxc.ModelOptions(), x, 0.7, l_mt, 0.01),
                                    rel=1e-10, abs=1e-14)
