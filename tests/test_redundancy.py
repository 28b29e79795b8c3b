"""Muscle redundancy at the joints (issue 17): static optimization against its closed form, the joint collocation's
moment balance, a round trip without redundancy, CaFaXC against a first-order-activation model on one problem."""
import numpy as np
import pytest

from cafaxc.equations.elements import se_strain
from cafaxc.equations.pennation import pennation_cosine
from cafaxc.control.redundancy import JointProblem, excitation_force_delay, solve_joints, static_optimization
from cafaxc.inputs import LengthTrajectory, Sampled
from cafaxc.parameters import ParameterError, preset
from cafaxc.simulation import simulate

QUAD = preset("human-quadriceps")
T = np.linspace(0.0, 1.0, 101)


def _forward(model, params, u, lengths, t=T):
    """Tendon force (N) of a forward simulation (numba engine) from the isometric steady state under u[0]."""
    still = LengthTrajectory((0.0, 1.0), (float(lengths[0]),) * 2)
    settle = simulate(model, params, float(u[0]), still, t_out=np.array([0.0, 2.0]))
    start = {n: settle.states[n][-1] for n in settle.states}
    run = simulate(model, params, Sampled(tuple(t), tuple(u), kind="linear"), LengthTrajectory(tuple(t), tuple(lengths)),
                   t_out=t, initial=start)
    return run.F_se


def test_static_optimization_matches_the_closed_form_of_two_muscles_on_one_joint():
    # isometric at the optimal fibre length (f_L = f_V = 1, PE slack at ℓ_opt): F_k = a_k F_max,k, and
    # min Σ a² + w (τ/s)² with Σ r F + τ = M gives a_k = c M r_k F_k / (1 + c Σ (r_j F_j)²), c = w/s²
    second = QUAD.replace(f_max=2000.0, l_opt=0.12, se_slack=0.3)
    params = (QUAD, second)
    lengths = np.array([[p.se_slack + p.l_opt for p in params]] * T.size)
    arms = np.array([[[0.04], [0.025]]] * T.size)
    moment = 30.0 + 20.0 * np.sin(2 * np.pi * T)
    problem = JointProblem(T, ("a", "b"), params, lengths, arms, ("knee",), moment[:, None])
    w, s = 100.0, 7.0
    so = static_optimization(problem, reserve_weight=w, reserve_scale=[s], lower=0.0)
    rf = np.array([0.04 * QUAD.f_max, 0.025 * second.f_max])
    c = w / s ** 2
    expected = c * moment[:, None] * rf[None, :] / (1.0 + c * np.sum(rf ** 2))
    assert so.converged
    np.testing.assert_allclose(so.excitation, expected, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(so.reserves[:, 0], moment / (1.0 + c * np.sum(rf ** 2)), rtol=1e-9)
    np.testing.assert_allclose(so.balance_residual(), 0.0, atol=1e-9)


def _two_joint_problem(model):
    """Two coordinates, one muscle each (no redundancy): moments = r × the forward-simulated tendon force."""
    second = QUAD.replace(f_max=3000.0, l_opt=0.07, se_slack=0.25)
    params = (QUAD, second)
    return _one_muscle_per_joint(model, ("quad", "other"), params, [p.l_mt0 for p in params])


def _one_muscle_per_joint(model, names, params, rest_lengths):
    """The two-coordinate problem of muscles ``names`` (one per coordinate, MTU lengths swinging 8 mm about
    ``rest_lengths``, m) whose moments are r × the tendon forces forward-simulated under known excitations."""
    lengths = np.column_stack([l0 + 0.008 * np.sin(2 * np.pi * T + k) for k, l0 in enumerate(rest_lengths)])
    u = np.column_stack([0.2 + 0.15 * np.sin(2 * np.pi * 2 * T) ** 2, 0.3 + 0.1 * np.cos(2 * np.pi * 1.5 * T)])
    forces = np.column_stack([_forward(model, p, u[:, k], lengths[:, k]) for k, p in enumerate(params)])
    arms = np.zeros((T.size, 2, 2))
    arms[:, 0, 0], arms[:, 1, 1] = 0.04, -0.03
    moments = np.einsum("nmc,nm->nc", arms, forces)
    return JointProblem(T, tuple(names), params, lengths, arms, ("knee", "ankle"), moments), u


@pytest.mark.parametrize("model", ["cafaxc", "dm", "hill", "cafac"])
def test_round_trip_without_redundancy_solves_back_the_excitations(model):
    problem, u_true = _two_joint_problem(model)
    sol = solve_joints(problem, model, dt=0.01, reserve_weight=1e4)
    assert sol.converged, sol.status
    truth = np.column_stack([np.interp(sol.t, T, u_true[:, k]) for k in range(2)])
    rms = np.sqrt(np.mean((sol.excitation - truth) ** 2, axis=0))
    # the excitations of the forward runs come back to 0.03 RMS (10 % of their mean) with the reserves at 0.1 % of
    # the moments; the moment balance holds at every node to 1e-6 of each coordinate's moment RMS (measured, Hill:
    # 0.0068 and 0.0087 RMS, reserves 0.02 %; CaFaC 0.013, 0.018, 0.02 %)
    assert np.all(rms < 0.03), rms
    assert max(sol.reserve_fraction().values()) < 1e-3
    scale = np.sqrt(np.mean(sol.moments ** 2, axis=0))
    assert np.all(np.abs(sol.balance_residual()) <= 1e-6 * scale)


def test_a_lead_in_from_rest_solves_back_a_window_the_muscles_enter_active():
    # the round trip's forward runs start at rest under u[0] at t = 0; the window 0.3–1.0 s opens with both muscles
    # active and their cross-bridges off steady state. Solved from rest 0.3 s before it (the forward runs' own
    # start), the window's excitations come back from its first node on (measured: largest error 0.0074 over its
    # first five nodes, RMS 0.012 and 0.021, reserves 0.02 %); started in the window itself, at rest (steady) or
    # free, the first nodes are off by 0.20 (the reserves 0.16 and 0.36 %, 0.02 and 0.22 %)
    problem, u_true = _two_joint_problem("cafaxc")
    led = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4, window=(0.3, 1.0), lead_in=0.3)
    steady = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4, window=(0.3, 1.0))
    assert led.converged and steady.converged
    assert led.t[0] == pytest.approx(0.3) and led.t.size == steady.t.size == 71 and led.lead_in == pytest.approx(0.3)
    assert led.violations.t[0] == pytest.approx(0.0) and led.violations.t.size == 101  # every node solved
    # printed with its lead-in (a solution's repr and the command's line said only "0.3-1 s")
    assert "0.3-1 s after a 0.3 s lead-in, 71 nodes" in repr(led) and "lead-in" not in repr(steady)
    errors = {}
    for name, sol in (("lead-in", led), ("steady", steady)):
        truth = np.column_stack([np.interp(sol.t, T, u_true[:, k]) for k in range(2)])
        errors[name] = np.abs(sol.excitation - truth)
    assert errors["lead-in"][:5].max() < 0.02 and errors["steady"][:5].max() > 0.1
    assert np.all(np.sqrt(np.mean(errors["lead-in"] ** 2, axis=0)) < 0.03)
    assert max(led.reserve_fraction().values()) < 1e-3
    scale = np.sqrt(np.mean(led.moments ** 2, axis=0))
    assert np.all(np.abs(led.balance_residual()) <= 1e-6 * scale)
    # no lead-in is the solve without the argument, bit for bit
    zero = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4, window=(0.3, 1.0), lead_in=0)
    np.testing.assert_array_equal(zero.excitation, steady.excitation)
    assert zero.iterations == steady.iterations and zero.lead_in == 0.0


@pytest.mark.parametrize("lead_in, message", [
    (-0.1, "'lead_in' must be a non-negative number of seconds, got -0.1"),
    (True, "'lead_in' must be a non-negative number of seconds, got True"),
    ("0.2", "'lead_in' must be a non-negative number of seconds, got '0.2'"),
    (float("nan"), "'lead_in' must be a non-negative number of seconds, got nan"),
    (0.5, "'lead_in' (0.5 s) starts the solve at -0.2 s, before the problem's first sample (0 s): shorten it or "
          "start the window later"),
    (1e-9, "'lead_in' (1e-09 s) is shorter than half the node spacing"),
])
def test_a_bad_lead_in_is_one_sentence(lead_in, message):
    problem, _ = _two_joint_problem("cafaxc")
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace(")", r"\)")):
        solve_joints(problem, "cafaxc", dt=0.01, window=(0.3, 1.0), lead_in=lead_in)


def _pulse_problem():
    """One muscle on one joint, isometric, producing a smooth force pulse (peak 40 % of F_max at 0.5 s)."""
    t = np.linspace(0.0, 1.0, 101)
    force = QUAD.f_max * (0.02 + 0.4 * np.exp(-0.5 * ((t - 0.5) / 0.08) ** 2))
    strain = se_strain(0.2, QUAD.se_toe_strain, QUAD.se_toe_force, QUAD.se_stiffness, QUAD.se_shape)
    lengths = np.full((t.size, 1), QUAD.l_opt + QUAD.se_slack * (1 + strain))  # fibre at ℓ_opt at 20 % F_max
    return JointProblem(t, ("quad",), (QUAD,), lengths, np.full((t.size, 1, 1), 0.04), ("knee",),
                        (0.04 * force)[:, None])


def test_cafaxc_needs_earlier_and_larger_excitation_than_first_order_activation():
    # the same contraction (DM cross-bridges, tendon) with and without the facilitation stage: for the same force
    # CaFaXC's excitation rises earlier and higher, and leads the force by more (the paper's Discussion)
    problem = _pulse_problem()
    cafaxc, dm = (solve_joints(problem, m, dt=0.01, reserve_weight=1e4) for m in ("cafaxc", "dm"))
    assert cafaxc.converged and dm.converged
    target = problem.moments[:, 0] / 0.04
    for sol in (cafaxc, dm):  # both make the force (to 2 % of its peak; the reserve 1 % of the moment's RMS)
        assert max(sol.reserve_fraction().values()) < 0.02
        assert np.abs(sol.tendon_force[:, 0] - np.interp(sol.t, problem.t, target)).max() < 0.02 * target.max()
    lag_c, onset_c = (getattr(cafaxc.delays()["quad"], k) for k in ("lag", "onset"))
    lag_d, onset_d = (getattr(dm.delays()["quad"], k) for k in ("lag", "onset"))
    assert lag_c > lag_d + 0.02 and onset_c > onset_d + 0.02  # measured: 0.114 vs 0.077 s, 0.099 vs 0.062 s
    assert cafaxc.excitation.max() > 1.1 * dm.excitation.max()  # 0.61 vs 0.50


def test_excitation_force_delay_of_a_shifted_signal():
    t = np.linspace(0, 1, 201)
    u = np.exp(-0.5 * ((t - 0.4) / 0.05) ** 2)
    d = excitation_force_delay(t, u, np.exp(-0.5 * ((t - 0.46) / 0.05) ** 2))
    assert d.lag == pytest.approx(0.06, abs=1e-5) and d.onset == pytest.approx(0.06, abs=1e-3)


def test_bad_inputs_are_one_sentence():
    problem = _pulse_problem()
    with pytest.raises(ParameterError, match="'cost' must be one of excitation2, activation3"):
        solve_joints(problem, cost="u2")
    with pytest.raises(ParameterError, match="EMG given for muscle 'vasti', which is not one of the muscles"):
        solve_joints(problem, emg={"vasti": (T, T)})
    with pytest.raises(ParameterError, match="'moments' must be finite with shape"):
        JointProblem(T, ("a",), (QUAD,), np.full((T.size, 1), 0.3), np.zeros((T.size, 1, 1)), ("k",), np.zeros(T.size))
    with pytest.raises(ParameterError, match="no moment-form right-hand side"):
        solve_joints(problem, "huxley")
    with pytest.raises(ParameterError, match="'slack_rounding' must be True or False, got 'yes'"):
        solve_joints(problem, slack_rounding="yes")
    with pytest.raises(ParameterError, match="'state_floors' must be True or False, got 'no'"):
        solve_joints(problem, state_floors="no")  # truthy: it turned the floors on
    with pytest.raises(ParameterError, match="formulation 'explicit' keeps the exact kink"):
        solve_joints(problem, slack_rounding=True, formulation="explicit")  # was ignored
    with pytest.raises(ParameterError, match="model 'hill' has none \\(the Hill-type models' kinks are rounded"):
        solve_joints(problem, "hill", slack_rounding=True)  # was ignored


def test_emg_tracking_fits_the_scale_of_an_envelope_proportional_to_the_optimum():
    # an "EMG" equal to twice the excitations of the solve without EMG: the EMG term vanishes at s = 0.5 with every
    # other term at its optimum, so tracking it must return the same excitations and the scale 0.5
    problem = _pulse_problem()
    plain = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4)
    tracked = solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4,
                           emg={"quad": (plain.t, 2.0 * plain.excitation[:, 0])})
    assert plain.converged and tracked.converged
    # measured: scale 0.5017; the excitations equal but at the peak of the burst, where the cost is flat enough
    # that node-to-node wiggles of ±0.03 cost nothing measurable (0.526, 0.538, 0.599, 0.580 against 0.536, 0.555,
    # 0.563, 0.607): RMS difference below 0.01, at most 0.05
    assert tracked.emg_scale["quad"] == pytest.approx(0.5, rel=1e-2)
    difference = tracked.excitation - plain.excitation
    assert np.sqrt(np.mean(difference ** 2)) < 0.01 and np.abs(difference).max() < 0.05


def _class_problem(kind):
    """Two coordinates, one muscle each, of an OpenSim class with a compliant tendon (its own parameter set): moments
    = r × the tendon force of a forward run (numba engine) from the isometric rest under u[0]."""
    from cafaxc.models.degroote import DeGrooteParameters
    from cafaxc.models.millard import MillardParameters
    from cafaxc.models.thelen import ThelenParameters

    cls = {"degroote2016": DeGrooteParameters, "millard2012": MillardParameters, "thelen2003": ThelenParameters}[kind]
    params = (cls(name="a", f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1),
              cls(name="b", f_max=3000.0, l_opt=0.07, se_slack=0.25))
    return _one_muscle_per_joint(kind, ("a", "b"), params, [p.se_slack + p.l_m0 for p in params])


@pytest.mark.parametrize("formulation", ["implicit", "explicit"])
@pytest.mark.parametrize("kind", ["degroote2016", "millard2012", "thelen2003"])
def test_round_trip_of_opensim_classes_solves_back_the_excitations(kind, formulation):
    problem, u_true = _class_problem(kind)
    sol = solve_joints(problem, "opensim", dt=0.01, reserve_weight=1e4, formulation=formulation)
    assert sol.converged, sol.status
    assert sol.model == "opensim" and sol.state_names == ("a", "l_ce")
    truth = np.column_stack([np.interp(sol.t, T, u_true[:, k]) for k in range(2)])
    error = np.abs(sol.excitation - truth)
    # measured (either form): DeGroote 2.4e-4 and 2.2e-4 RMS after the first 0.05 s, Thelen 1.1e-3 and 1.3e-3 (1.4e-3
    # implicit, its force–velocity kink blended over FV_KINK_WIDTH),
    # Millard 1.5e-3 and 1.6e-3 (their activations' time-constant switch blended over SWITCH_WIDTH in the solve,
    # sharp in the forward run; Millard's sharp: 2.5e-4, 4.9e-4); 0.006–0.031 RMS overall. The first nodes differ
    # (at most 0.10 at 0.01 s): the solve starts in OpenSim's equilibrium, the fibre moving with the path, the
    # forward run from isometric rest, so the two start ~0.1 % of F_max apart and the reserves (0.3 % RMS; Thelen
    # 0.7 %) absorb it. Iterations (implicit / explicit): DeGroote 7 / 7, Millard 14 / 16, Thelen 23 / 28
    after_start = 1e-3 if kind == "degroote2016" else 2e-3
    assert np.all(np.sqrt(np.mean(error[5:] ** 2, axis=0)) < after_start), error
    assert np.all(np.sqrt(np.mean(error ** 2, axis=0)) < (0.04 if kind == "thelen2003" else 0.02))  # Thelen 0.031
    assert max(sol.reserve_fraction().values()) < 0.01
    scale = np.sqrt(np.mean(sol.moments ** 2, axis=0))
    assert np.all(np.abs(sol.balance_residual()) <= 1e-6 * scale)


def test_thelens_force_given_velocity_inverts_its_fibre_velocity():
    # thelen_force_given_velocity (the implicit form's f_V) is the inverse of eq. 6 as OpenSim computes it, on both
    # branches and both linear extrapolations (F < 0, F > θ a f_L F_len); its slope is continuous at the ends of the
    # extrapolations and doubles across isometric (eq. 6's slopes: a f_L (1 + 1/A_f)/s and a f_L (2 + 2/A_f)/s)
    from cafaxc.equations.thelen import thelen_fibre_velocity, thelen_force_given_velocity

    rng = np.random.default_rng(3)
    af, flen, threshold = 0.25, 1.4, 0.95
    for a, f_l, force in zip(rng.uniform(0.01, 1.0, 2000), rng.uniform(0.05, 1.0, 2000), rng.uniform(-0.5, 3.0, 2000)):
        v = thelen_fibre_velocity(a, f_l, force, af, flen, threshold)
        assert thelen_force_given_velocity(a, f_l, v, af, flen, threshold, 0.0) == pytest.approx(force, abs=1e-13)
    a, f_l, d = 0.4, 0.8, 1e-7
    s = 0.25 + 0.75 * a

    def slopes(v):
        f = [thelen_force_given_velocity(a, f_l, x, af, flen, threshold, 0.0) for x in (v - d, v, v + d)]
        return (f[1] - f[0]) / d, (f[2] - f[1]) / d

    v_end = thelen_fibre_velocity(a, f_l, threshold * flen * a * f_l, af, flen, threshold)
    for v in (-s, v_end):
        left, right = slopes(v)
        assert left == pytest.approx(right, rel=1e-5)
    left, right = slopes(0.0)
    assert left == pytest.approx(a * f_l * (1 + 1 / af) / s, rel=1e-5)
    assert right == pytest.approx(a * f_l * (2 + 2 / af) / s, rel=1e-5)
    # the joint solve's blend of the kink over ±FV_KINK_WIDTH: exact at isometric and beyond 30 widths
    from cafaxc.control.redundancy import FV_KINK_WIDTH

    for a in (0.01, 0.4, 1.0):
        grid = np.linspace(-0.05, 0.05, 4001)
        exact = np.array([thelen_force_given_velocity(a, f_l, v, af, flen, threshold, 0.0) for v in grid])
        blend = np.array([thelen_force_given_velocity(a, f_l, v, af, flen, threshold, FV_KINK_WIDTH) for v in grid])
        far = np.abs(grid) > 30 * FV_KINK_WIDTH
        np.testing.assert_allclose(blend[far], exact[far], rtol=1e-12)
        assert blend[2000] == exact[2000] == pytest.approx(a * f_l, rel=1e-15)
        # measured: at most 0.0014 a f_L/(0.25 + 0.75 a), i.e. 0.55 %, 0.26 %, 0.14 % of a f_L at a = 0.01, 0.4, 1
        assert np.abs(blend - exact).max() < 0.0016 * a * f_l / (0.25 + 0.75 * a)


def _class_sets():
    from cafaxc.models.degroote import DeGrooteParameters
    from cafaxc.models.millard import MillardParameters
    from cafaxc.models.thelen import ThelenParameters

    return {"thelen": ThelenParameters(name="t", pennation=0.2), "degroote": DeGrooteParameters(name="d", pennation=0.2),
            "millard damped": MillardParameters(name="m", pennation=0.2),
            "millard undamped": MillardParameters(name="u", pennation=0.2, fiber_damping=0.0)}


@pytest.mark.parametrize("kind", ["thelen", "degroote", "millard damped", "millard undamped"])
def test_the_implicit_form_of_each_opensim_class_is_its_explicit_rhs_at_its_velocity(kind):
    # random consistent states (activation, fibre length, tendon strain, path speed): at w = (dℓ_M/dt of the explicit
    # right-hand side)/ℓ_opt the implicit form's rates are the explicit ones and its residual (the force
    # equilibrium, F_max) vanishes to rounding; a faster fibre pulls harder, so the residual falls as w rises
    # (switch_width 0: Thelen's isometric kink and the activation switches sharp, as in the forward engines)
    from cafaxc.control.redundancy import class_dynamics

    params = _class_sets()[kind]
    dyn = class_dynamics(params, switch_width=0.0, kink_width=0.0)  # the class's own equations, no blend
    p = dyn.pack(params)
    rng = np.random.default_rng(7)
    checked = 0
    for a, lam, strain, v_mt, u in zip(rng.uniform(0.02, 1.0, 300), rng.uniform(0.6, 1.5, 300),
                                       rng.uniform(0.0, 0.05, 300), rng.uniform(-0.5, 0.5, 300),
                                       rng.uniform(0.0, 1.0, 300)):
        l_m = lam * params.l_opt
        l_mt = l_m * np.sqrt(1 - (params.pennation_height / l_m) ** 2) + params.se_slack * (1 + strain)
        x = np.array([a, l_m])
        explicit = np.array(dyn.rhs(x, u, l_mt, v_mt, p)).ravel()
        w = explicit[1] / params.l_opt
        if abs(w) > 1.5 * params.v_max:  # beyond the joint solve's bound |w| ≤ v_max
            continue
        rates, residual = (np.array(v).ravel() for v in dyn.given_velocity(x, u, l_mt, v_mt, w, p))
        np.testing.assert_allclose(rates, explicit, rtol=1e-14, atol=1e-14 * np.abs(explicit).max())
        assert abs(residual[0]) < 1e-13
        off = [float(dyn.given_velocity(x, u, l_mt, v_mt, w + dw, p)[1]) for dw in (0.05, 0.1)]
        assert off[1] < off[0] < 0.0
        checked += 1
    assert checked > 100
    assert dyn.floors == {"l_ce": params.min_fibre_length / params.l_opt} if hasattr(params, "min_fibre_length") \
        else dyn.floors == {"l_ce": 0.0}


def test_a_rigid_tendon_class_has_no_implicit_form_and_thelens_activation_is_blended_and_bounded():
    # a rigid tendon's fibre is the path's geometry (no equilibrium to make implicit); Thelen's activation in the
    # joint solve is its own rate away from u = â (the blend over SWITCH_WIDTH = 0.01 differs by tanh's tail) and at
    # width 0 is thelen_activation_rate exactly
    from cafaxc.control.collocation import SWITCH_WIDTH
    from cafaxc.control.redundancy import class_dynamics
    from cafaxc.equations.thelen import thelen_activation_rate
    from cafaxc.models.degroote import DeGrooteParameters
    from cafaxc.models.thelen import thelen_activation_blended

    assert class_dynamics(DeGrooteParameters(name="r", rigid_tendon=True)).given_velocity is None
    params = _class_sets()["thelen"]
    dyn = class_dynamics(params)
    p = dyn.pack(params)
    # the excitation's lower bound: the class's minimum activation (below it the same force), u_min for DeGroote
    assert dyn.excitation_floor == params.min_activation == 0.01
    assert class_dynamics(_class_sets()["millard damped"]).excitation_floor == 0.01
    assert class_dynamics(_class_sets()["degroote"]).excitation_floor == 0.001
    for u, a in ((0.6, 0.3), (0.1, 0.5), (0.005, 0.2), (0.3, 0.3 + 20 * SWITCH_WIDTH)):
        sharp = thelen_activation_rate(u, a, params.tau_act, params.tau_deact, params.min_activation)
        assert float(dyn.rhs([a, params.l_opt], u, params.l_mt0, 0.0, p)[0]) == pytest.approx(sharp, rel=1e-12)
        assert thelen_activation_blended(u, a, p, 0.0) == sharp
    near = float(dyn.rhs([0.3, params.l_opt], 0.3 + SWITCH_WIDTH, params.l_mt0, 0.0, p)[0])
    rise = thelen_activation_rate(0.3 + SWITCH_WIDTH, 0.3, params.tau_act, params.tau_deact, params.min_activation)
    fall_rate = SWITCH_WIDTH / (params.tau_deact / (0.5 + 1.5 * 0.3))
    assert fall_rate < near < rise  # inside the blend: between the falling and the rising time constant's rate


def test_a_joint_solve_refuses_models_with_different_states():
    problem, _ = _two_joint_problem("cafaxc")
    with pytest.raises(ParameterError, match="same states"):
        solve_joints(problem, ["cafaxc", "dm"])
    with pytest.raises(ParameterError, match="one model per muscle"):
        solve_joints(problem, ["cafaxc"])


@pytest.mark.parametrize("model", ["cafaxc", "dm"])
def test_the_implicit_form_is_the_explicit_rhs_at_the_compatible_velocity(model):
    # at w = (dℓ_M/dt of the explicit right-hand side)/ℓ_opt the implicit form's rates are the explicit ones and its
    # residual vanishes; away from it the residual is the stiffness times the velocity error (linear in w)
    from cafaxc.control.redundancy import dynamics_of

    dyn = dynamics_of(model)
    p = dyn.pack(QUAD)
    names = dyn.state_names
    typical = {"c": 0.4, "r": 0.3, "a": 0.3, "Q0": 0.25 * QUAD.q_hat[0], "Q1": 0.2 * QUAD.q_hat[1],
               "Q2": 0.22 * QUAD.q_hat[2], "l_ce": 1.03 * QUAD.l_opt}
    x = np.array([typical[n] for n in names])
    for l_mt, v_mt in ((QUAD.l_mt0, 0.05), (QUAD.l_mt0 + 0.01, -0.2)):
        explicit = np.array(dyn.rhs(x, 0.5, l_mt, v_mt, p)).ravel()
        w = explicit[names.index("l_ce")] / QUAD.l_opt
        rates, residual = (np.array(v).ravel() for v in dyn.given_velocity(x, 0.5, l_mt, v_mt, w, p))
        np.testing.assert_allclose(rates, explicit, rtol=1e-12, atol=1e-12 * np.abs(explicit).max())
        assert abs(residual[0]) < 1e-10
        off = [float(dyn.given_velocity(x, 0.5, l_mt, v_mt, w + d, p)[1]) for d in (0.1, 0.2)]
        assert off[0] != 0.0 and abs(off[1] - 2 * off[0]) < 1e-9 * abs(off[0])


def test_a_free_first_node_solves_back_a_window_cut_out_of_a_movement():
    # one muscle, one coordinate; the moment is r × the tendon force of a forward run that started 0.3 s before the
    # window (a burst of 0.7 ending 0.03 s before it), so the muscle enters the window with calcium and facilitation
    # far above the steady state of its first excitation. The free first node (activation states chosen by the solve)
    # gives the excitations back after its first 0.05 s (where it trades calcium against facilitation) with no
    # reserve; the steady start cannot make the window's first forces
    t_run = np.linspace(-0.3, 0.6, 91)
    u_run = np.where(t_run < -0.03, 0.7, 0.15 + 0.1 * np.sin(2 * np.pi * 1.5 * t_run))
    lengths = QUAD.l_mt0 + 0.006 * np.sin(2 * np.pi * t_run)
    force = _forward("cafaxc", QUAD, u_run, lengths, t=t_run - t_run[0])
    window = t_run >= -1e-12
    t = t_run[window]
    arms = np.full((t.size, 1, 1), 0.04)
    problem = JointProblem(t, ("quad",), (QUAD,), lengths[window, None], arms, ("knee",),
                           0.04 * force[window, None])
    free, steady = (solve_joints(problem, "cafaxc", dt=0.01, reserve_weight=1e4, initial_activation=start)
                    for start in ("free", "steady"))
    assert free.converged and steady.converged, (free.status, steady.status)
    scale = np.sqrt(np.mean(free.moments ** 2, axis=0))

    def misses(solution, t0, t1):
        """(RMS excitation error, RMS reserve / moment RMS) over the nodes in [t0, t1] s."""
        at = (solution.t >= t0 - 1e-9) & (solution.t <= t1 + 1e-9)
        truth = np.interp(solution.t[at], t, u_run[window])
        return (float(np.sqrt(np.mean((solution.excitation[at, 0] - truth) ** 2))),
                float(np.sqrt(np.mean(solution.reserves[at, 0] ** 2)) / scale[0]))

    # measured: free 0.010 RMS and 0.04 % reserve on 0.05–0.15 s (0.009, 0.02 % on 0.05–0.6 s); steady 0.070 and 1.6 %
    # (0.032, 0.7 %): the steady start makes too little force at first and the solve catches up with a burst
    free_error, free_reserve = misses(free, 0.05, 0.6)
    assert free_error < 0.02 and free_reserve < 1e-3, (free_error, free_reserve)
    steady_error, steady_reserve = misses(steady, 0.05, 0.15)
    assert steady_error > 3 * misses(free, 0.05, 0.15)[0] and steady_reserve > 0.01, (steady_error, steady_reserve)
    assert np.all(np.abs(free.balance_residual()) <= 1e-6 * scale)


def test_the_forward_hill_relation_inverts_hill_velocity_and_has_a_kink_at_isometric():
    # y(ṽ) of hill_force_given_velocity is the inverse of §4.1's hill_velocity at every activation and capacity; its
    # slope at ṽ = 0 is (F_i + A_a)/(V A) shortening and S times that lengthening (§4.1's properties): a kink, which
    # the collocation blends over ±SWITCH_WIDTH·A·V, within 0.3 % of F_i of the exact relation (measured 0.28 %)
    from cafaxc.control.collocation import SWITCH_WIDTH
    from cafaxc.equations.hill import hill_force_given_velocity, hill_velocity

    args = (QUAD.v_max, QUAD.hill_curvature, QUAD.hill_asymptote, QUAD.hill_slope_factor)
    width = SWITCH_WIDTH * QUAD.hill_curvature * QUAD.v_max
    for a in (0.01, 0.3, 1.0):
        for f_i in (0.4, 1.0):
            for v in (-5.0, -1.0, -0.1, -1e-4, 1e-4, 0.1, 1.0, 5.0):
                y = hill_force_given_velocity(a, v, f_i, *args, 0.0)
                assert hill_velocity(a, a * y, f_i, *args, 0.0) == pytest.approx(v, rel=1e-12, abs=1e-15)
                if abs(v) > 30 * width:
                    assert hill_force_given_velocity(a, v, f_i, *args, SWITCH_WIDTH) == pytest.approx(y, rel=1e-12)
            d = 1e-7
            y0 = hill_force_given_velocity(a, 0.0, f_i, *args, 0.0)
            concentric = (y0 - hill_force_given_velocity(a, -d, f_i, *args, 0.0)) / d
            eccentric = (hill_force_given_velocity(a, d, f_i, *args, 0.0) - y0) / d
            expected = (f_i + QUAD.hill_curvature * a ** -0.3) / (QUAD.v_max * QUAD.hill_curvature)
            assert y0 == pytest.approx(f_i, rel=1e-14)
            assert concentric == pytest.approx(expected, rel=1e-5)
            assert eccentric == pytest.approx(QUAD.hill_slope_factor * expected, rel=1e-5)
            grid = np.linspace(-0.2, 0.2, 2001)
            blend = [hill_force_given_velocity(a, v, f_i, *args, SWITCH_WIDTH) for v in grid]
            exact = [hill_force_given_velocity(a, v, f_i, *args, 0.0) for v in grid]
            assert np.abs(np.subtract(blend, exact)).max() < 3e-3


@pytest.mark.parametrize("model", ["hill", "cafac"])
def test_the_implicit_hill_form_is_the_explicit_rhs_at_its_velocity(model):
    # without the smooth switch, the implicit form's rates at w = (dℓ_M/dt of the explicit right-hand side)/ℓ_opt are
    # the explicit ones and its residual (the force equilibrium, F_max) vanishes, shortening and lengthening; the
    # residual grows with the velocity error (the force–velocity relation is increasing)
    from cafaxc.control.redundancy import PE_SMOOTHING, dynamics_of
    from cafaxc.models.options import ModelOptions

    dyn = dynamics_of(model, ModelOptions(switch_width=0.0, pe_smoothing=PE_SMOOTHING))
    p = dyn.pack(QUAD)
    names = dyn.state_names
    typical = {"a": 0.3, "c": 0.4, "r": 0.3, "l_ce": 1.03 * QUAD.l_opt}
    x = np.array([typical[n] for n in names])
    speeds = []
    cos_a = pennation_cosine(x[-1], QUAD.pennation_height)
    for tendon_force in (0.1, 0.4):  # F_max: below and above the isometric a f_L, below a f_L F_asy (the guard)
        strain = se_strain(tendon_force, QUAD.se_toe_strain, QUAD.se_toe_force, QUAD.se_stiffness, QUAD.se_shape)
        l_mt = x[-1] * cos_a + QUAD.se_slack * (1 + strain)
        explicit = np.array(dyn.rhs(x, 0.5, l_mt, 0.0, p)).ravel()
        w = explicit[names.index("l_ce")] / QUAD.l_opt
        speeds.append(w)
        assert_implicit_form_at(dyn, x, l_mt, p, explicit, w)
    assert speeds[0] < 0.0 < speeds[1]  # one shortening, one lengthening


def assert_implicit_form_at(dyn, x, l_mt, p, explicit, w):
    """The implicit form of ``dyn`` at the explicit rates' fibre velocity ``w`` (u = 0.5, v_MT = 0): the same rates,
    a zero contraction residual, and the residual falling below zero as w grows past it."""
    rates, residual = (np.array(v).ravel() for v in dyn.given_velocity(x, 0.5, l_mt, 0.0, w, p))
    np.testing.assert_allclose(rates, explicit, rtol=1e-12, atol=1e-12 * np.abs(explicit).max())
    assert abs(residual[0]) < 1e-12
    off = [float(dyn.given_velocity(x, 0.5, l_mt, 0.0, w + d, p)[1]) for d in (0.05, 0.1)]
    assert off[1] < off[0] < 0.0


def _resimulated_tendon_force(model, params, solution, k, problem):
    """Tendon force (N) at the nodes of a numba run of the solved excitations of muscle ``k`` (linear between
    nodes) on its MTU path, from the isometric steady state under the first excitation (the solve's start)."""
    still = LengthTrajectory((0.0, 1.0), (float(problem.lengths[0, k]),) * 2)
    settle = simulate(model, params, float(solution.excitation[0, k]), still, t_out=np.array([0.0, 2.0]))
    run = simulate(model, params, Sampled(tuple(solution.t - solution.t[0]), tuple(solution.excitation[:, k]),
                                          kind="linear"),
                   LengthTrajectory(tuple(problem.t - problem.t[0]), tuple(problem.lengths[:, k])),
                   t_out=solution.t - solution.t[0], initial={n: settle.states[n][-1] for n in settle.states},
                   rtol=1e-9, atol=1e-11)
    return run.F_se


def test_hill_excitations_resimulated_forward_reproduce_the_tendon_forces():
    # the collocation blends the force–velocity kink and the τ switch (SWITCH_WIDTH); the numba engine runs the exact
    # model. Its tendon forces under the solved excitations are the solved ones to 1.3 % (knee muscle) and 0.2 % of
    # the peak, 0.47 % and 0.1 % RMS (measured; with the switch width 0.003: 0.4 %, 0.1 %; 0.001: 0.1 %, 0.04 %, 695
    # iterations); CaFaXC's, with the τ switch only, 0.85 % and 0.6 % on the same problem
    problem, _ = _two_joint_problem("hill")
    sol = solve_joints(problem, "hill", dt=0.01, reserve_weight=1e4)
    assert sol.converged, sol.status
    for k, (p, worst, typical) in enumerate(zip(problem.params, (0.02, 0.005), (0.007, 0.002))):
        force = _resimulated_tendon_force("hill", p, sol, k, problem)
        miss = (force - sol.tendon_force[:, k]) / sol.tendon_force[:, k].max()
        assert np.abs(miss).max() < worst and np.sqrt(np.mean(miss ** 2)) < typical, (k, np.abs(miss).max())


@pytest.mark.parametrize("model, worst_miss, worst_error", [("cafaxc", 0.02, 1.5e-3), ("hill", 0.02, 1.5e-3)])
def test_the_forward_run_of_a_solve_is_the_numba_engines_and_reproduces_the_round_trip(model, worst_miss,
                                                                                        worst_error):
    # the solve runs its excitations forward through the exact model (numba engine, linear u between nodes, from the
    # solution's first-node states): the same run made here directly, to 1e-9 of F_max; on the round trip (dt 0.02 s)
    # the forward forces are the collocated ones to 0.055 % and 0.032 % of F_max RMS and the muscles then miss 0.89 %
    # and 0.25 % of the moments' RMS, against reserves of 0.014 % (measured, CaFaXC: the blended τ switch, not the
    # mesh: 0.045 % at dt 0.005 s; Hill: 0.061 % and 0.024 %, missing 0.91 % and 0.18 %)
    problem, _ = _two_joint_problem(model)
    sol = solve_joints(problem, model, dt=0.02, reserve_weight=1e4)
    assert sol.converged, sol.status
    for k, p in enumerate(problem.params):
        start = {n: float(sol.states[0, k, j]) for j, n in enumerate(sol.state_names)}
        run = simulate(model, p, Sampled(tuple(sol.t - sol.t[0]), tuple(sol.excitation[:, k]), kind="linear"),
                       LengthTrajectory(tuple(problem.t - problem.t[0]), tuple(problem.lengths[:, k])),
                       t_out=sol.t - sol.t[0], initial=start)
        np.testing.assert_allclose(sol.forward_tendon_force[:, k], run.F_se, rtol=0, atol=1e-9 * p.f_max)
    error = sol.forward_force_error()
    assert all(error[m] < worst_error * p.f_max for m, p in zip(problem.muscles, problem.params)), error
    missed = sol.forward_reserve_fraction()
    assert set(missed) == set(problem.coordinates) and max(missed.values()) < worst_miss, missed
    # the miss is the reserve plus what the forward forces lose: never below the collocated reserve by more than
    # the force error's share
    moments = np.einsum("nmc,nm->nc", sol.moment_arms, sol.forward_tendon_force)
    assert missed == pytest.approx({c: float(np.sqrt(np.mean((sol.moments[:, j] - moments[:, j]) ** 2))
                                             / np.sqrt(np.mean(sol.moments[:, j] ** 2)))
                                    for j, c in enumerate(problem.coordinates)}, rel=1e-12)


def test_static_optimization_has_no_forward_run_and_a_failed_run_leaves_the_solution_without_one(monkeypatch):
    import cafaxc.control.redundancy as redundancy

    problem, _ = _two_joint_problem("cafaxc")
    so = static_optimization(problem)
    assert so.forward_tendon_force is None and so.forward_reserve_fraction() == {} and so.forward_force_error() == {}

    def failing(*args, start=None, **kwargs):
        if start is not None:  # the forward check, not the warm start
            raise FloatingPointError("overflow in the integrator")
        return original(*args, **kwargs)

    original = redundancy._forward_simulation
    monkeypatch.setattr(redundancy, "_forward_simulation", failing)
    with pytest.warns(UserWarning, match="forward run of the solved excitations failed"):
        sol = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4)
    assert sol.converged and sol.forward_tendon_force is None and sol.forward_reserve_fraction() == {}


def test_a_narrower_switch_brings_the_collocated_muscles_closer_to_the_exact_model():
    # the forward run uses the exact τ switch; the collocation blends it over switch_width: on the round trip
    # (dt 0.02 s) the muscles run forward miss 0.89 % and 0.25 % of the moments' RMS with the default 0.01 and
    # 0.09 % and 0.034 % with 0.001 (measured; 121 and 134 iterations); SWITCH_WIDTH given is the default bit for bit
    from cafaxc.control.redundancy import SWITCH_WIDTH

    problem, _ = _two_joint_problem("cafaxc")
    default = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4)
    same = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, switch_width=SWITCH_WIDTH)
    assert np.array_equal(default.excitation, same.excitation) and default.iterations == same.iterations
    narrow = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, switch_width=0.001)
    assert narrow.converged, narrow.status
    wide, close = default.forward_reserve_fraction(), narrow.forward_reserve_fraction()
    assert all(close[c] < 0.25 * wide[c] for c in problem.coordinates), (wide, close)


@pytest.mark.parametrize("width, message", [(0.0, "positive number"), (-0.01, "positive number"),
                                            (True, "positive number"), ("0.01", "positive number"),
                                            (float("nan"), "positive number")])
def test_a_bad_switch_width_is_one_sentence(width, message):
    problem, _ = _two_joint_problem("cafaxc")
    with pytest.raises(ParameterError, match=message):
        solve_joints(problem, "cafaxc", dt=0.02, switch_width=width)


def test_a_switch_width_beside_options_is_refused():
    from cafaxc.models.options import ModelOptions

    problem, _ = _two_joint_problem("cafaxc")
    with pytest.raises(ParameterError, match="both set the time-constant switch"):
        solve_joints(problem, "cafaxc", dt=0.02, switch_width=0.001, options=ModelOptions(switch_width=0.01))


def test_cafaxc_needs_earlier_excitation_than_the_hill_model_for_the_same_force():
    # the pulse of _pulse_problem with the paper's Hill model (activation, Hill contraction) and CaFaXC: both make the
    # force, CaFaXC's excitation leads it by more (measured: lag 0.114 vs 0.057 s, onset 0.099 vs 0.038 s) and peaks
    # higher (0.61 vs 0.47)
    problem = _pulse_problem()
    cafaxc, hill = (solve_joints(problem, m, dt=0.01, reserve_weight=1e4) for m in ("cafaxc", "hill"))
    assert cafaxc.converged and hill.converged, hill.status
    target = problem.moments[:, 0] / 0.04
    for sol in (cafaxc, hill):
        assert max(sol.reserve_fraction().values()) < 0.02
        assert np.abs(sol.tendon_force[:, 0] - np.interp(sol.t, problem.t, target)).max() < 0.02 * target.max()
        assert np.all(np.abs(sol.balance_residual()) <= 1e-6 * np.sqrt(np.mean(sol.moments ** 2, axis=0)))
    lag_c, onset_c = (getattr(cafaxc.delays()["quad"], k) for k in ("lag", "onset"))
    lag_h, onset_h = (getattr(hill.delays()["quad"], k) for k in ("lag", "onset"))
    assert lag_c > lag_h + 0.03 and onset_c > onset_h + 0.03
    assert cafaxc.excitation.max() > 1.15 * hill.excitation.max()


def test_constraint_violations_of_an_unconverged_solve_name_the_muscle_node_and_kind():
    # stopped after 3 iterations: the reported violations are those of the returned point, evaluated independently
    # (the balance from the returned forces and reserves, the first node's consistency from MuscleDynamics.start)
    from cafaxc.control.redundancy import dynamics_of

    problem, _ = _two_joint_problem("cafaxc")
    sol = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, max_iterations=3)
    assert not sol.converged
    v = sol.violations
    scale = np.sqrt(np.mean(sol.moments ** 2, axis=0))
    np.testing.assert_allclose(v.balance, np.abs(sol.balance_residual()) / scale, rtol=1e-9, atol=1e-12)
    dyn = dynamics_of("cafaxc")
    l_mt, v_mt, _, _ = problem.at(sol.t[:1])
    for k, p in enumerate(problem.params):
        start = np.abs(np.array(dyn.start(sol.states[0, k], sol.excitation[0, k], l_mt[0, k], v_mt[0, k],
                                          dyn.pack(p))).ravel())
        assert v.muscle["start"][0, k] == pytest.approx(start.max(), rel=1e-6)
        assert np.all(v.muscle["start"][1:, k] == 0.0)
    worst = v.worst(1)[0]
    ranked = v.per_muscle()
    assert worst[0] > 0.1 and worst[2] == next(iter(ranked)) and ranked[worst[2]][0] == worst[0]
    assert np.allclose(v.per_node().max(), worst[0])


def test_a_joint_solution_as_guess_restarts_the_solve_from_its_own_states():
    # a re-solve started from a solution (e.g. with another reserve weight): its node states come back exactly,
    # the mid-points between them stay within their neighbours' range (monotone cubic), and the re-solve reaches
    # the same optimum; a guess without the problem's muscles or window is one ParameterError
    from cafaxc.control.redundancy import _interpolated_states

    problem, _ = _two_joint_problem("cafaxc")
    plain = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4)
    assert plain.converged, plain.status
    mids = 0.5 * (plain.t[:-1] + plain.t[1:])
    nodes, between = _interpolated_states(plain, plain.t, mids)
    np.testing.assert_allclose(nodes, plain.states, rtol=1e-12, atol=0.0)
    low, high = np.minimum(plain.states[:-1], plain.states[1:]), np.maximum(plain.states[:-1], plain.states[1:])
    assert np.all(between >= low - 1e-12 * np.abs(low)) and np.all(between <= high + 1e-12 * np.abs(high))
    again = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, guess=plain)
    assert again.converged, again.status
    np.testing.assert_allclose(again.excitation, plain.excitation, atol=1e-3)
    np.testing.assert_allclose(again.tendon_force, plain.tendon_force, rtol=1e-3)
    scale = np.sqrt(np.mean(again.moments ** 2, axis=0))
    assert np.all(np.abs(again.balance_residual()) <= 1e-6 * scale)
    with pytest.raises(ParameterError, match="cover the nodes"):
        solve_joints(problem, "cafaxc", dt=0.02, window=(0.0, 1.0), guess=solve_joints(
            problem, "cafaxc", dt=0.02, window=(0.0, 0.5), max_iterations=1))


def test_the_constraint_jacobian_of_the_expansion_is_the_unexpanded_graphs():
    # `constraint_jacobian` differentiates the scalar expansion; CasADi's own Jacobian of the unexpanded graph (MX,
    # a mapped function) is an independent computation of the same matrix, and the finite differences a third
    import casadi as ca

    from cafaxc.control.collocation import constraint_jacobian

    opti = ca.Opti()
    z = ca.SX.sym("z", 2)
    f = ca.Function("f", [z], [ca.vertcat(ca.exp(z[0]) * z[1], ca.erf(z[1]) - z[0] ** 3)])
    X = opti.variable(2, 5)
    opti.subject_to(ca.vec(f.map(5)(X)) + ca.vec(ca.sin(X[:, ::-1])) == 0)
    jacobian = constraint_jacobian(opti)
    graph = ca.Function("j", [opti.x], [ca.jacobian(opti.g, opti.x)])
    x = np.random.default_rng(3).normal(size=opti.nx)
    g, jac = (np.array(v) for v in jacobian(x, []))
    exact = np.array(graph(x))
    np.testing.assert_allclose(np.array(ca.densify(jac)), exact, rtol=1e-14, atol=1e-14)
    g_of = ca.Function("g", [opti.x], [opti.g])
    step = 1e-6
    fd = np.column_stack([(np.array(g_of(x + step * e)) - np.array(g_of(x - step * e))).ravel() / (2 * step)
                          for e in np.eye(opti.nx)])
    np.testing.assert_allclose(exact, fd, atol=1e-8)
    np.testing.assert_allclose(g.ravel(), np.array(g_of(x)).ravel(), rtol=1e-15)


@pytest.mark.parametrize("model, dt", [("cafaxc", 0.02), ("hill", 0.01)])
def test_the_mapped_construction_keeps_the_expanded_constructions_optimum(model, dt):
    # the derivatives built two ways (the whole problem expanded before differentiation; mapped scalar functions
    # with only the constraint Jacobian expanded) agree only to rounding, which can take IPOPT from one start to
    # different local optima (the Hill round trip: excitations 0.03 apart, both converged); started at the expanded
    # construction's optimum, the mapped one converges there: the same KKT point under both sets of derivatives
    from cafaxc.control.redundancy import CONSTRUCTIONS

    problem, _ = _two_joint_problem(model)
    expanded = solve_joints(problem, model, dt=dt, reserve_weight=1e4, construction=CONSTRUCTIONS[0])
    mapped = solve_joints(problem, model, dt=dt, reserve_weight=1e4, construction="mapped", guess=expanded)
    assert mapped.converged and expanded.converged, (mapped.status, expanded.status)
    np.testing.assert_allclose(mapped.excitation, expanded.excitation, atol=1e-5)
    np.testing.assert_allclose(mapped.states, expanded.states, rtol=1e-5, atol=1e-5 * np.abs(expanded.states).max())
    scale = np.sqrt(np.mean(expanded.moments ** 2, axis=0))
    assert np.all(np.abs(mapped.reserves - expanded.reserves) <= 1e-6 * scale)
    with pytest.raises(ParameterError, match="'construction'"):
        solve_joints(problem, model, dt=dt, construction="symbolic")


def test_a_solve_stopped_at_the_acceptable_level_while_infeasible_is_not_converged():
    # IPOPT's acceptable level allows constraints violated by 0.01; told to accept the first iterate, IPOPT stops
    # there with the warm start's violations (the reserves' guess balances the moments, the start residuals do not)
    problem, _ = _two_joint_problem("cafaxc")
    loose = {"acceptable_iter": 1, "acceptable_tol": 1e20, "acceptable_constr_viol_tol": 1e20,
             "acceptable_dual_inf_tol": 1e20, "acceptable_compl_inf_tol": 1e20, "mu_strategy": "monotone"}
    sol = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, ipopt_options=loose)
    assert sol.status.startswith("Solved_To_Acceptable_Level with constraints violated"), sol.status
    assert not sol.converged
    assert max(v for v, *_ in sol.violations.worst(1)) > 1e-4
    # the same acceptance with every constraint to 1e-4 at the point is a converged solve
    done = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4)
    assert done.converged and done.status == "Solve_Succeeded"
    again = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, guess=done,
                         ipopt_options={**loose, "acceptable_constr_viol_tol": 1e-6})
    assert again.converged, again.status


def test_the_unexpanded_hessian_has_the_expanded_ones_pattern_and_its_values_to_rounding(monkeypatch):
    # why "mapped" takes another IPOPT path than "expanded": not a structural zero or another sparsity pattern (the
    # same nonzeros, the same stored zeros), only the order of the floating-point sums (entries equal to ~1e-15 of
    # the largest; on the 18-muscle gait cycle 0.62–1.0 s a quarter of the entries differ, by ≤ 1e-16 relative)
    import casadi as ca

    from cafaxc.control import redundancy
    from cafaxc.control.collocation import lagrangian_hessian

    captured = []
    real = redundancy.solve
    monkeypatch.setattr(redundancy, "solve", lambda opti, *a, **k: captured.append(opti) or real(opti, *a, **k))
    problem, _ = _two_joint_problem("cafaxc")
    solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, construction="mapped", max_iterations=1,
                 ipopt_options={"mu_strategy": "adaptive"})
    opti = captured[0]
    expanded = ca.nlpsol("expanded", "ipopt", {"x": opti.x, "p": opti.p, "f": opti.f, "g": opti.g},
                         {"expand": True}).get_function("nlp_hess_l")
    rng = np.random.default_rng(4)
    x = np.array(opti.debug.value(opti.x, opti.initial())) * (1 + 0.01 * rng.standard_normal(opti.nx))
    lam = rng.standard_normal(opti.ng)
    a, b = expanded(x, [], 1.0, lam), lagrangian_hessian(opti)(x, [], 1.0, lam)
    assert a.sparsity() == b.sparsity()
    va, vb = np.array(a.nonzeros()), np.array(b.nonzeros())
    assert np.array_equal(va == 0, vb == 0)
    np.testing.assert_allclose(vb, va, rtol=0, atol=1e-13 * np.abs(va).max())
