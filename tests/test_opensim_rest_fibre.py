"""Resting fibres outside the force-length range (issue 17, the Rajagopal leg): named before a joint solve, and the
CaFaXC collocation's infeasibility sits where such a fibre is (the measured reason for leaving the muscle out)."""
import numpy as np
import pytest

from cafaxc.control.redundancy import JointProblem, solve_joints
from cafaxc.opensim.rest_fibre import below_overlap
from cafaxc.parameters import preset

QUAD = preset("human-quadriceps")
T = np.linspace(0.0, 1.0, 101)


def _dipping_path(depth, centre=0.5):
    """MTU lengths (m) whose resting fibre is (1 − depth·bump) ℓ_opt, a Gaussian bump at ``centre`` s."""
    return QUAD.se_slack + QUAD.l_opt * (1.0 - depth * np.exp(-0.5 * ((T - centre) / 0.08) ** 2))


def test_below_overlap_names_the_muscle_its_smallest_resting_fibre_and_the_time():
    edge = 1.0 - QUAD.fl_width  # 0.44: f_L is 0 below it
    paths = {"deep": _dipping_path(0.65), "shallow": _dipping_path(0.5), "late": _dipping_path(0.65, 0.9)}
    params = {m: QUAD for m in paths}
    found = below_overlap(params, T, paths, 0.0, 0.8)
    assert list(found) == ["deep"]  # 0.5 l_opt stays inside; the late dip is outside the window
    value, at = found["deep"]
    assert value == pytest.approx(0.35, abs=1e-12) and at == pytest.approx(0.5, abs=1e-12)
    assert value < edge
    assert list(below_overlap(params, T, paths, 0.0, 1.0)) == ["deep", "late"]


def test_the_cafaxc_solve_stalls_where_the_resting_fibre_leaves_the_overlap_range():
    # one muscle, one joint, two moment pulses (0.2, 0.8 s) away from a dip of the resting fibre to 0.35 l_opt at
    # 0.5 s: IPOPT stops without converging and the largest constraint violation sits on the dip (measured: the
    # Hermite-Simpson defects there, 0.9 after 342 iterations; reserves 44 % of the moment's RMS)
    moment = 0.04 * QUAD.f_max * (0.05 + 0.1 * np.exp(-0.5 * ((T - 0.2) / 0.05) ** 2)
                                  + 0.1 * np.exp(-0.5 * ((T - 0.8) / 0.05) ** 2))
    problem = JointProblem(T, ("m",), (QUAD,), _dipping_path(0.65)[:, None], np.full((T.size, 1, 1), 0.04), ("j",),
                           moment[:, None])
    sol = solve_joints(problem, "cafaxc", dt=0.02, max_iterations=100)
    assert not sol.converged
    value, kind, muscle, at = sol.violations.worst(1)[0]
    assert value > 1e-3 and 0.4 <= at <= 0.6, (value, kind, at)
