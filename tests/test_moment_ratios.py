"""The DM closure's lifted form in the joint solve (``solve_joints(..., moment_ratios=True)``): Q1/Q0 and Q2/Q0 the
variables instead of Q1 and Q2. The substitution is exact (each form's constraints hold at the other's solution),
both forms reach the same optimum where every muscle is active, and the dynamics' curvature of a resting muscle is
much smaller lifted (where the lifted form converges worse: docs/guide/opensim.md, "Where the curvature is")."""
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from cafaxc.control.redundancy import (JointProblem, moment_ratio_states, moment_ratios_of, solve_joints)
from cafaxc.data import default_data_dir
from cafaxc.parameters import ParameterError, preset

QUAD = preset("human-quadriceps")
NAMES = ("c", "r", "Q0", "Q1", "Q2", "l_ce")
BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


def _agonist_and_resting_antagonist():
    """Two muscles on one joint, isometric, the agonist (arm +4 cm) making a smooth force pulse (2–42 % of F_max),
    the antagonist (arm −4 cm) with nothing to do: it rests at u_min."""
    t = np.linspace(0.0, 1.0, 101)
    force = QUAD.f_max * (0.02 + 0.4 * np.exp(-0.5 * ((t - 0.5) / 0.08) ** 2))
    lengths = np.full((t.size, 2), QUAD.l_opt + QUAD.se_slack)  # at rest: fibres at ℓ_opt, tendons at slack
    arms = np.zeros((t.size, 2, 1))
    arms[:, 0, 0], arms[:, 1, 0] = 0.04, -0.04
    return JointProblem(t, ("agonist", "antagonist"), (QUAD, QUAD), lengths, arms, ("knee",),
                        (0.04 * force)[:, None])


def _two_joints():
    """Two muscles on two joints (arms +4 and −3 cm), isometric, each making its own smooth force pulse: both
    active throughout (Q0/Q̂0 ≥ 0.05)."""
    t = np.linspace(0.0, 1.0, 101)
    forces = QUAD.f_max * np.column_stack([0.1 + 0.3 * np.exp(-0.5 * ((t - 0.5) / 0.12) ** 2),
                                           0.15 + 0.15 * np.sin(2 * np.pi * t) ** 2])
    arms = np.zeros((t.size, 2, 2))
    arms[:, 0, 0], arms[:, 1, 1] = 0.04, -0.03
    return JointProblem(t, ("quad", "other"), (QUAD, QUAD), np.full((t.size, 2), QUAD.l_opt + QUAD.se_slack), arms,
                        ("knee", "ankle"), np.einsum("nmc,nm->nc", arms, forces))


def _captured_solve(problem, **options):
    """(solution, Opti, its variables in declaration order, IPOPT's solution object, the constraint blocks) of one
    `solve_joints` call (`diagnose_curvature.capturing`)."""
    sys.path.insert(0, str(BENCHMARKS))
    try:
        import diagnose_curvature
    finally:
        sys.path.remove(str(BENCHMARKS))
    with diagnose_curvature.capturing() as captured:
        solution = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, **options)
    return solution, captured["opti"], captured["variables"], captured["sol"], captured["blocks"]


def _lifted_point(opti, variables, values):
    """The NLP vector of the lifted form's ``opti`` at the default form's variable ``values`` (the same variables in
    the same order, X, U, R, W, Wm, Xm; then the ratios of X and Xm, the lifted form's own)."""
    for v, value in zip(variables, values):
        opti.set_initial(v, np.array(value, float).reshape(v.shape))
    for v, states in zip(variables[len(values):], (values[0], values[-1])):
        opti.set_initial(v, moment_ratios_of(np.array(states, float).reshape(-1, v.shape[1]), NAMES, 2))
    return np.array(opti.debug.value(opti.x, opti.initial()), float).ravel()


def _plain_point(opti, variables, values):
    """The NLP vector of the default form's ``opti`` at the lifted form's variable ``values`` (its ratios dropped)."""
    for v, value in zip(variables, values):
        opti.set_initial(v, np.array(value, float).reshape(v.shape))
    return np.array(opti.debug.value(opti.x, opti.initial()), float).ravel()


def _rows(opti, x, blocks):
    """kind -> (g, lower, upper) of the rows of that kind of ``opti`` at the NLP vector ``x``."""
    g = np.array(ca.Function("g", [opti.x], [opti.g])(x), float).ravel()
    lower = np.array(opti.debug.value(opti.lbg), float).ravel()
    upper = np.array(opti.debug.value(opti.ubg), float).ravel()
    out = {}
    for kind, first, last, _, _ in blocks:
        rows = out.setdefault(kind, [[], [], []])
        for part, whole in zip(rows, (g, lower, upper)):
            part.append(whole[first:last])
    return {kind: tuple(np.concatenate(part) for part in rows) for kind, rows in out.items()}


def _gap(g, lower, upper):
    return np.maximum(np.maximum(lower - g, g - upper), 0.0)


@pytest.fixture(scope="module")
def problem():
    return _agonist_and_resting_antagonist()


def test_the_substitution_is_exact_both_ways_and_both_forms_reach_one_optimum():
    # both muscles active (a resting one: the curvature test below; the lifted form did not converge on that
    # problem, 1173 iterations, where the default converges in 158: docs/guide/opensim.md)
    problem = _two_joints()
    plain, opti_p, vars_p, sol_p, blocks_p = _captured_solve(problem)
    lifted, opti_l, vars_l, sol_l, blocks_l = _captured_solve(problem, moment_ratios=True)
    assert plain.converged and lifted.converged, (plain.status, lifted.status)  # measured: 32 and 46 iterations
    assert len(vars_l) == len(vars_p) + 2  # the ratios at the nodes and the mid-points
    at_plain = [np.array(sol_p.value(v), float) for v in vars_p]
    at_lifted = [np.array(sol_l.value(v), float) for v in vars_l]
    x_p, x_l = (np.array(sol.value(o.x), float).ravel() for sol, o in ((sol_p, opti_p), (sol_l, opti_l)))
    # the default form's solution in the lifted variables has its ties exactly (p = Q1/Q0); the lifted form's in
    # the default's has its states X, tied to the lifted states Xs to IPOPT's tolerance
    for own, other, agree in (
            ((opti_p, x_p, blocks_p), (opti_l, _lifted_point(opti_l, vars_l, at_plain), blocks_l), 1e-10),
            ((opti_l, x_l, blocks_l), (opti_p, _plain_point(opti_p, vars_p, at_lifted), blocks_p), 1e-6)):
        mine, theirs = _rows(*own), _rows(*other)
        # at the other form's solution every constraint holds as at a solution of its own: IPOPT stops at a scaled
        # error ≤ tol = 1e-6 with constraint violations up to constr_viol_tol = 1e-4 allowed (measured 3.9e-7 and
        # 7.5e-7) ...
        assert max(_gap(*rows).max() for rows in theirs.values()) <= 1e-5
        # ... and the rows both forms have (the collocation, the contraction, the balance, the first node, the
        # bounds) are, at the same states, the same functions of them: equal to rounding, or to the ties' own
        # tolerance; the closure's bound in the ratios is the default's divided by (Q0/Q̂0)² (not compared), the
        # ties Q1 = Q0 p the lifted form's own
        for kind in set(mine) & set(theirs) - {"closure"}:
            np.testing.assert_allclose(theirs[kind][0], mine[kind][0], rtol=0, atol=agree, err_msg=kind)
    assert set(_rows(opti_l, x_l, blocks_l)) - set(_rows(opti_p, x_p, blocks_p)) == {"moment ratios"}
    # the same optimum (the same problem from the same start, both converged to tol 1e-6): the excitations agree
    # to 1e-5 (measured 1.6e-6), the states to 1e-5 relative (2.0e-6), and the moment balance holds at every node
    # to 1e-6 of the moment's RMS
    np.testing.assert_allclose(lifted.excitation, plain.excitation, rtol=0, atol=1e-5)
    np.testing.assert_allclose(lifted.states, plain.states, rtol=1e-5, atol=1e-7 * np.abs(plain.states).max())
    scale = np.sqrt(np.mean(lifted.moments ** 2, axis=0))
    assert np.all(np.abs(lifted.balance_residual()) <= 1e-6 * scale)
    assert lifted.state_names == plain.state_names  # returned in the usual states (Q0, Q1, Q2)
    assert lifted.violations.muscle["moment ratios"].max() <= 1e-6  # the ties in the violations' report


def test_the_resting_muscles_dynamics_curvature_is_much_smaller_in_the_ratios(problem):
    # the antagonist rests at the last nodes (Q0/Q̂0 down to 9.4e-4)
    # the Hessian of λᵀ g over the Hermite–Simpson defects (IPOPT's multipliers of the default form's solution, the
    # same rows in both forms) at the same point, in each form's variables
    plain, opti_p, vars_p, sol_p, blocks = _captured_solve(problem)
    assert plain.converged and (plain.states[:, 1, NAMES.index("Q0")] / QUAD.q_hat[0]).min() < 2e-3
    _, opti_l, vars_l, _, blocks_l = _captured_solve(problem, moment_ratios=True, max_iterations=0)
    x_p = np.array(sol_p.value(opti_p.x), float).ravel()
    x_l = _lifted_point(opti_l, vars_l, [sol_p.value(v) for v in vars_p])
    multipliers = np.array(sol_p.value(opti_p.lam_g), float).ravel()
    (_, defects, defects_end, _, _), = [b for b in blocks if b[0] == "dynamics"]
    largest = []
    for opti, x, rows in ((opti_p, x_p, blocks), (opti_l, x_l, blocks_l)):
        (_, first, last, _, _), = [b for b in rows if b[0] == "dynamics"]
        weights = np.zeros(opti.ng)
        weights[first:last] = multipliers[defects:defects_end]
        z = ca.SX.sym("z", opti.nx)
        g = ca.Function("g", [opti.x], [opti.g]).expand()(z)
        H = ca.Function("h", [z], [ca.hessian(ca.dot(ca.DM(weights), g), z)[0]])(x)
        largest.append(float(np.abs(np.array(ca.densify(H))).max()))
    # measured: 1.6e3 in (Q0, Q1, Q2), 19 in the ratios (84× smaller)
    assert largest[1] < 0.1 * largest[0], largest


def test_a_lead_in_in_the_lifted_form_returns_the_same_window():
    # the lifted form with a lead-in from rest (the combination measured on the walk's cycle): the nodes before the
    # window are discarded as in the default form, and both reach one optimum (measured: excitations 2.1e-9 apart,
    # states 4.5e-9 relative; 28 and 35 iterations)
    problem = _two_joints()
    plain, lifted = (solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, window=(0.3, 1.0), lead_in=0.2,
                                  moment_ratios=flag) for flag in (False, True))
    assert plain.converged and lifted.converged, (plain.status, lifted.status)
    assert lifted.t[0] == pytest.approx(0.3) and lifted.t.size == plain.t.size == 36
    np.testing.assert_allclose(lifted.excitation, plain.excitation, rtol=0, atol=1e-5)
    np.testing.assert_allclose(lifted.states, plain.states, rtol=1e-5, atol=1e-7 * np.abs(plain.states).max())
    scale = np.sqrt(np.mean(lifted.moments ** 2, axis=0))
    assert np.all(np.abs(lifted.balance_residual()) <= 1e-6 * scale)


def test_the_ratio_maps_are_inverses_and_a_guess_without_q0_gets_finite_ratios():
    rng = np.random.default_rng(5)
    states = rng.uniform(0.1, 2.0, (2 * len(NAMES), 7))
    ratios = moment_ratios_of(states, NAMES, 2)
    assert ratios.shape == (4, 7)
    np.testing.assert_allclose(ratios[1], states[len(NAMES) + 3] / states[len(NAMES) + 2], rtol=1e-15)  # p̃, 2nd
    np.testing.assert_allclose(moment_ratio_states(states, ratios, NAMES, 2), states, rtol=1e-14)
    symbolic = moment_ratio_states(ca.DM(states), ca.DM(ratios), NAMES, 2)
    np.testing.assert_allclose(np.array(symbolic), states, rtol=1e-14)
    # a guess with Q0 ≤ 0 (outside the closure's domain) takes its muscle's median ratio there, never inf or NaN
    states[2, 3] = 0.0
    ratios = moment_ratios_of(states, NAMES, 2)
    assert np.all(np.isfinite(ratios))
    assert ratios[0, 3] == pytest.approx(np.median(np.delete(states[3], 3) / np.delete(states[2], 3)))


def test_bad_moment_ratios_are_one_sentence(problem):
    with pytest.raises(ParameterError, match=r"'moment_ratios' must be True or False.*got 'yes'"):
        solve_joints(problem, "cafaxc", moment_ratios="yes")
    with pytest.raises(ParameterError, match=r"True only for a model with cross-bridge moments.*model 'hill'"):
        solve_joints(problem, "hill", moment_ratios=True)


DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_walk = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")


@needs_walk
def test_the_walks_ankle_converges_in_both_forms_and_balances_every_node(monkeypatch, tmp_path_factory):
    # the right ankle's three muscles, 0.62–1.0 s, dt 0.02 s, `solve`'s defaults (a free first node, Q floors)
    from cafaxc.opensim import opensim_available, solve

    if not opensim_available():
        pytest.skip("the opensim package is not installed")
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))
    files = (GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto")
    kwargs = dict(coordinates=["ankle_angle_r"], t0=0.62, t1=1.0, dt=0.02)
    plain, lifted = (solve(*files, moment_ratios=flag, **kwargs).solution for flag in (False, True))
    assert plain.converged and lifted.converged, (plain.status, lifted.status)
    for s in (plain, lifted):
        scale = np.sqrt(np.mean(s.moments ** 2, axis=0))
        assert np.all(np.abs(s.balance_residual()) <= 1e-6 * scale)
    # the same problem, but IPOPT's paths differ: measured (24 Dec, one BLAS thread) the default form 41 iterations
    # to a cost of 0.10548, the lifted one 1157 (the adaptive barrier update's 1000, then the monotone one's) to
    # another local optimum, 0.13657, reserve 0.47 % of the ID RMS against 0.37 % (docs/guide/opensim.md)
    assert lifted.reserve_fraction()["ankle_angle_r"] < 0.01


@needs_walk
def test_the_option_is_refused_for_models_without_moments_before_any_work(tmp_path, capsys):
    from cafaxc.cli import main
    from cafaxc.opensim import solve

    files = (GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto")
    for model in ("hill", "opensim", "cafac"):
        with pytest.raises(ParameterError, match=rf"'moment_ratios' \(--moment-ratios\).*model '{model}' has none"):
            solve(*files, model=model, moment_ratios=True)
    with pytest.raises(ParameterError, match=r"'moment_ratios' \(--moment-ratios\) is an option of the joint solve"):
        solve(*files, model="so", moment_ratios=True)
    with pytest.raises(ParameterError, match=r"'moment_ratios' must be True or False, got 'no'"):
        solve(*files, moment_ratios="no")
    out = tmp_path / "out"
    code = main(["opensim", "solve", "--osim", str(files[0]), "--kinematics", str(files[1]), "--moments",
                 str(files[2]), "--model", "hill", "--moment-ratios", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "'moment_ratios' (--moment-ratios)" in err and "Traceback" not in err
    assert not out.exists()
