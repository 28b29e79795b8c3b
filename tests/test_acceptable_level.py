"""IPOPT's acceptable level (constraints to 0.01) counts as converged only with every constraint held to
``constr_viol_tol`` (1e-4), in every caller of `cafaxc.control.collocation.solve`: the force tracking (and through
it `cafaxc.opensim.track` and the cyclic full-model solve) and the cyclic stages, as in the joint solve
(tests/test_redundancy.py)."""
import numpy as np
import pytest

import cafaxc.control.collocation as collocation
import cafaxc.control.cyclic as cyclic
from cafaxc.control.feasibility import largest_violation

# told to accept the first iterate within IPOPT's acceptable constraint violation (0.01), whatever its optimality
LOOSE = {"acceptable_iter": 1, "acceptable_tol": 1e20, "acceptable_dual_inf_tol": 1e20,
         "acceptable_compl_inf_tol": 1e20, "acceptable_obj_change_tol": 1e20, "max_cpu_time": 60}
T = np.linspace(0.0, 0.3, 31)
TARGET = 0.3 * np.sin(np.pi * T / 0.3) ** 2


@pytest.fixture
def violations(monkeypatch):
    """The largest constraint violation of each IPOPT solve's returned point, recorded around the real solve."""
    seen = []
    real = collocation.solve

    def recorded(opti, *args, **kwargs):
        out = real(opti, *args, **kwargs)
        seen.append((largest_violation(out[0], opti), out[2]))
        return out

    monkeypatch.setattr(collocation, "solve", recorded)
    monkeypatch.setattr(cyclic, "solve", recorded)
    return seen


def test_force_tracking_stopped_at_the_acceptable_level_while_infeasible_is_not_converged(violations):
    # an excitation guess of 0.9 against u_initial = 0.001: IPOPT's early iterates violate the collocation defects
    r = collocation.track_force(T, TARGET, "cafaxc", guess=np.full(T.size, 0.9), u_initial=0.001,
                                ipopt_options=LOOSE, max_iterations=50)
    (violation, ipopt_status), = violations
    assert ipopt_status == "Solved_To_Acceptable_Level" and 1e-4 < violation <= 0.01  # CasADi: a success
    assert not r.success
    assert r.status == "Solved_To_Acceptable_Level with constraints violated by more than 0.0001"
    done = collocation.track_force(T, TARGET, "cafaxc", u_initial=0.001)
    assert done.success and done.status == "Solve_Succeeded" and violations[-1][0] <= 1e-4
    # the acceptable level at a point that holds every constraint (the converged excitations as the guess) is
    # converged
    again = collocation.track_force(T, TARGET, "cafaxc", u_initial=0.001, guess=done.u,
                                    ipopt_options={**LOOSE, "acceptable_constr_viol_tol": 1e-6})
    assert violations[-1][1] == "Solved_To_Acceptable_Level" and violations[-1][0] <= 1e-4
    assert again.success and again.status == "Solved_To_Acceptable_Level"


def test_a_cyclic_stage_stopped_at_the_acceptable_level_while_infeasible_says_so(monkeypatch, violations):
    # the staged method with each stage accepted at its first iterate within 0.01: a stage whose point violates a
    # constraint by more than 1e-4 says so in its status (the stages report statuses, not a success flag); measured,
    # the facilitation and activation stages stop at 3e-4 and 4e-4 (from the cross-bridge stage's infeasible r*)
    from cafaxc.experiments.constants import LOWPASS_TASK

    recorded = cyclic.solve
    monkeypatch.setattr(cyclic, "solve", lambda opti, n, ipopt_options=None: recorded(
        opti, n, ipopt_options={**(ipopt_options or {}), **LOOSE}))
    sol = cyclic.staged_excitation("human-quadriceps", 1.5, LOWPASS_TASK)
    assert len(violations) == 3
    flagged = 0
    for (violation, ipopt_status), stage in zip(violations, ("crossbridge", "facilitation", "activation")):
        if ipopt_status == "Solved_To_Acceptable_Level" and violation > 1e-4:
            flagged += 1
            assert sol.statuses[stage] == f"{ipopt_status} with constraints violated by more than 0.0001"
        else:
            assert sol.statuses[stage] == ipopt_status
    assert flagged >= 1
