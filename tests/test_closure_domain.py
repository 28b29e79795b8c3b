"""The joint solve's constraints on the DM closure's domain (`redundancy.closure_bounds`): exact trajectories
satisfy them with margin, and where they are inactive a solve reaches the same optimum with and without them."""
import numpy as np
import pytest

from cafaxc.control.redundancy import (CLOSURE_MEAN, CLOSURE_VARIANCE, JointProblem, closure_bounds, dynamics_of,
                                       solve_joints)
from cafaxc.inputs import LengthTrajectory, Sampled
from cafaxc.parameters import ParameterError, preset
from cafaxc.simulation import simulate

QUAD = preset("human-quadriceps")
NAMES = dynamics_of("cafaxc").state_names


def _scaled(states, params):
    """(n, k) the NLP's scaled states of one muscle from a simulation's state dict (each moment over its Q̂)."""
    unit = {"Q0": params.q_hat[0], "Q1": params.q_hat[1], "Q2": params.q_hat[2], "l_ce": params.l_opt}
    return np.array([np.asarray(states[n]) / unit.get(n, 1.0) for n in NAMES])


def _moments(states):
    q0, q1, q2 = (np.asarray(states[n]) for n in ("Q0", "Q1", "Q2"))
    p = q1 / q0
    return p, q2 / q0 - p * p


def _fast_run(params, seed):
    """A numba forward run of a CaFaXC muscle under excitation steps (u_min–1, held 20–150 ms) on an MTU path
    about the fibre's optimal length, moving at up to ~v_max ℓ_opt (the fibre faster: its tendon recoils), 2 s."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 2.0, 2001)
    u = np.empty(t.size)
    i = 0
    while i < t.size:
        width = int(rng.integers(20, 150))
        u[i:i + width] = rng.choice([0.001, rng.uniform(0.001, 1.0), 1.0])
        i += width
    swing = 0.15 * params.l_opt * (np.sin(2 * np.pi * 5.0 * t) + 0.5 * np.sin(2 * np.pi * 11.0 * t + seed))
    lengths = 1.03 * params.se_slack + params.l_opt + swing
    speed = np.max(np.abs(np.gradient(lengths, t))) / params.l_opt
    still = LengthTrajectory((0.0, 1.0), (float(lengths[0]),) * 2)
    settle = simulate("cafaxc", params, float(u[0]), still, t_out=np.array([0.0, 2.0]))
    run = simulate("cafaxc", params, Sampled(tuple(t), tuple(u), kind="linear"),
                   LengthTrajectory(tuple(t), tuple(lengths)), t_out=t,
                   initial={n: settle.states[n][-1] for n in settle.states})
    return run.states, speed


def test_forward_simulated_cross_bridge_moments_stay_inside_the_closures_domain_with_margin():
    # exact trajectories (numba engine) of fast, strongly modulated contractions: the mean bridge strain and the
    # variance stay well inside the bounds the joint solve imposes (measured: p in [-1.18, 5.69], variance >= 0.049
    # over three seeds, the path at up to 9.9 l_opt/s, the fibre at up to 19, v_max = 10; the fibre within
    # 0.67-1.13 l_opt), so the bounds cut off no exact trajectory the collocation admits (|v_M| <= v_max ℓ_opt)
    reached = []
    for seed in range(3):
        states, speed = _fast_run(QUAD, seed)
        assert speed > 0.9 * QUAD.v_max
        p, variance = _moments(states)
        assert CLOSURE_MEAN[0] + 1.0 < p.min() and p.max() < CLOSURE_MEAN[1] - 1.0, (p.min(), p.max())
        reached += [p.min(), p.max()]
        assert variance.min() > 2.4 * CLOSURE_VARIANCE, variance.min()
        lower, upper, spread = closure_bounds(_scaled(states, QUAD), NAMES, [QUAD.q_hat])
        q0 = np.asarray(states["Q0"]) / QUAD.q_hat[0]
        # the constraint rows themselves: positive, by at least their margin in units of the muscle's Q0
        assert np.all(lower > 1.0 * q0) and np.all(upper > 1.0 * q0)
        assert np.all(spread > 1.4 * CLOSURE_VARIANCE * QUAD.q_hat[0] / QUAD.q_hat[2] * q0 ** 2)
    assert min(reached) < -1.0 and max(reached) > 5.0  # far from the isometric 0.61 both ways


def test_the_isometric_maximum_is_inside_and_the_rows_are_the_closures_mean_and_variance():
    # Q̂ itself (p = 0.614, variance 0.055): the rows are Q0/Q̂0 (p − p_lo), Q0/Q̂0 (p_hi − p) and
    # Q0² (variance − κ)/(Q̂0 Q̂2), here at Q = 0.3 Q̂
    q = 0.3 * np.array(QUAD.q_hat)
    x = np.array([[1.0, 1.0, 0.3, 0.3, 0.3, 1.0]]).T
    p, variance = q[1] / q[0], q[2] / q[0] - (q[1] / q[0]) ** 2
    lower, upper, spread = closure_bounds(x, NAMES, [QUAD.q_hat])
    assert lower[0, 0] == pytest.approx(0.3 * (p - CLOSURE_MEAN[0]), rel=1e-12)
    assert upper[0, 0] == pytest.approx(0.3 * (CLOSURE_MEAN[1] - p), rel=1e-12)
    assert spread[0, 0] == pytest.approx(q[0] ** 2 * (variance - CLOSURE_VARIANCE) / (QUAD.q_hat[0] * QUAD.q_hat[2]),
                                         rel=1e-12)
    # outside: a mean beyond p_hi, a negative variance
    assert closure_bounds(np.array([[1, 1, 0.1, 0.1 * 7.1 * QUAD.q_hat[0] / QUAD.q_hat[1], 1.0, 1]]).T, NAMES,
                          [QUAD.q_hat])[1][0, 0] < 0
    assert closure_bounds(np.array([[1, 1, 0.1, 0.1, 0.0, 1]]).T, NAMES, [QUAD.q_hat])[2][0, 0] < 0


def test_a_round_trip_reaches_the_same_optimum_with_and_without_the_closure_bounds():
    # one muscle per coordinate, moments forward-simulated under known excitations (tests/test_redundancy.py's round
    # trip): the bounds are inactive at the optimum (variance >= 0.050, p in [0.36, 1.14]), so it is an optimum of
    # the problem without them too: re-solved without them from it, IPOPT stays there. (Solved independently, the
    # two reach neighbouring optima of this flat problem, costs 0.171099 with and 0.171188 without the bounds,
    # excitations up to 0.08 apart at single nodes, both 0.012-0.018 RMS from the truth: measured)
    from test_redundancy import _two_joint_problem

    problem, _ = _two_joint_problem("cafaxc")
    with_bounds = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4)
    without = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4, closure=False, guess=with_bounds)
    assert with_bounds.converged and without.converged
    np.testing.assert_allclose(without.excitation, with_bounds.excitation, atol=1e-4)
    np.testing.assert_allclose(without.tendon_force, with_bounds.tendon_force, rtol=1e-4, atol=1e-2)
    for k in range(2):
        states = {n: with_bounds.states[:, k, with_bounds.state_names.index(n)] for n in ("Q0", "Q1", "Q2")}
        p, variance = _moments(states)
        assert CLOSURE_MEAN[0] + 1 < p.min() and p.max() < CLOSURE_MEAN[1] - 1 and variance.min() > 2 * CLOSURE_VARIANCE


def test_the_closure_option_is_refused_for_a_model_without_cross_bridge_moments():
    t = np.linspace(0.0, 0.2, 5)
    problem = JointProblem(t, ("quad",), (QUAD,), np.full((5, 1), QUAD.l_mt0), np.full((5, 1, 1), 0.04), ("knee",),
                           np.full((5, 1), 10.0))
    with pytest.raises(ParameterError, match="'closure' must be True or False, and True only for a model with"):
        solve_joints(problem, "hill", closure=True)
    with pytest.raises(ParameterError, match="'closure' must be True or False"):
        solve_joints(problem, "cafaxc", closure="yes")
