"""The compliant tendon of the DM-type models (CaFaXC, DM) in the joint solve: its force's kink at slack rounded as
the Hill-type's (`redundancy.HILL_ROUNDING`), the fibre velocity the model's own. Without the rounding the Rajagopal
hip group's IPOPT iterates stalled on piri_r and glmin3_r with their tendons at slack (docs/guide/opensim.md,
"Where the hip group stalled")."""
import numpy as np
import pytest

from cafaxc.control.redundancy import HILL_ROUNDING, dynamics_of
from cafaxc.equations.elements import se_force, se_stiffness
from cafaxc.parameters import preset

QUAD = preset("human-quadriceps").replace(pennation=0.2)  # pennate: the cos α terms take part
U, V_MT = 0.3, 0.05  # excitation, MTU velocity (m/s)
CURVE = (QUAD.se_toe_strain, QUAD.se_toe_force, QUAD.se_stiffness, QUAD.se_shape)
L_MT = QUAD.se_slack + QUAD.l_opt


def _state(model, strain):
    """A state of ``model`` whose tendon is at ``strain`` at the MTU length `L_MT` (m)."""
    along = L_MT - QUAD.se_slack * (1.0 + strain)
    moments = U * np.array(QUAD.q_hat)
    fibre = np.hypot(along, QUAD.pennation_height)
    return np.array([U, U, *moments, fibre] if model == "cafaxc" else [U, *moments, fibre])


@pytest.mark.parametrize("model", ["cafaxc", "dm"])
@pytest.mark.parametrize("strain", [0.03, 1e-4, 0.0, -2e-3])
def test_the_fibre_velocity_is_the_models_and_the_tendon_force_the_curve_at_the_rounded_strain(model, strain):
    dyn, exact = dynamics_of(model, dm_slack_rounding=True), dynamics_of(model, hill_rounding=(0.0, 0.0))
    x, p = _state(model, strain), dyn.pack(QUAD)
    # the right-hand side and the implicit form's residual are the model's own, taut or slack
    np.testing.assert_array_equal(np.array(dyn.rhs(x, U, L_MT, V_MT, p)), np.array(exact.rhs(x, U, L_MT, V_MT, p)))
    for w in (-1.0, 0.5):
        np.testing.assert_array_equal(np.array(dyn.given_velocity(x, U, L_MT, V_MT, w, p)[1]),
                                      np.array(exact.given_velocity(x, U, L_MT, V_MT, w, p)[1]))
    # F_T = F_max F̃_T(ε_w), ε_w = (ε + √(ε² + w²))/2 (`se_force_rounded`): 5e-5 of strain at slack
    width = HILL_ROUNDING[0]
    force = float(dyn.tendon_force(x, L_MT, V_MT, p)) / QUAD.f_max
    np.testing.assert_allclose(force, se_force(0.5 * (strain + np.hypot(strain, width)), *CURVE), rtol=1e-9)
    exact_force = float(exact.tendon_force(x, L_MT, V_MT, p)) / QUAD.f_max
    assert exact_force == pytest.approx(se_force(strain, *CURVE), rel=1e-12, abs=0.0)
    if strain >= 0.03:  # taut (ε ≫ the width): the curve at ε + O(w²/(4ε)), the slope times that shift at most
        shift = 0.5 * (np.hypot(strain, width) - strain)
        assert 0.0 < force - exact_force <= se_stiffness(strain + shift, *CURVE) * shift * (1 + 1e-9)
    elif strain < 0:  # slack: the exact force is 0, the rounded one ~F̃'(0) w²/(4|ε|), positive and smooth
        assert exact_force == 0.0 and 0.0 < force < 1.01 * se_stiffness(0.0, *CURVE) * width ** 2 / (4 * -strain)
    # the start's equilibrium takes the same force as the balance: F_T − (F_CE + F_P) cos α
    start = dyn.start(x, U, L_MT, V_MT, p)
    gap_exact = float(exact.start(x, U, L_MT, V_MT, p)[-1])
    assert float(start[-1]) - gap_exact == pytest.approx(force - exact_force, rel=1e-9, abs=1e-15)


def test_the_explicit_form_keeps_the_exact_tendon():
    # `solve_joints(..., slack_rounding=True)` rounds the slack kink for the implicit form only: the explicit form's
    # tendon force is the model's, 0 on a slack tendon
    exact = dynamics_of("cafaxc", dm_slack_rounding=False)
    x, p = _state("cafaxc", -2e-3), exact.pack(QUAD)
    assert float(exact.tendon_force(x, L_MT, V_MT, p)) == 0.0
    assert float(dynamics_of("cafaxc", dm_slack_rounding=True).tendon_force(x, L_MT, V_MT, p)) > 0.0
