"""Whole-model runs: the §15.3 re-simulation targets, engine parity, steady states, options, batch."""
import math

import numpy as np
import pytest

import cafaxc
from cafaxc.analysis.metrics import FIGURE_GRID, peak, resample, rise_time
from cafaxc.equations.crossbridge import huxley_force_velocity

U_MIN = cafaxc.NumericalSettings().u_min  # the default excitation floor (docs/model.md §3.1)


def _pair(model, params, tau_act=None):
    p = cafaxc.preset(params)
    if tau_act is not None:
        p = p.replace(tau_act=tau_act)
    tet = cafaxc.simulate(model, p, cafaxc.Step())
    tw = cafaxc.simulate(model, p, cafaxc.Pulse())
    return resample(tet.t, tet.F_se), resample(tw.t, tw.F_se)


# docs/model.md §15.3: (tetanus τ90 ms, twitch peak, time of peak ms); tolerances ±2 ms, ±3 %, ±2 ms.
CONVENTIONAL = [
    ("human-quadriceps", "hill", None, 120.8, 0.3888, 44.1),
    ("human-quadriceps", "hill", 0.060, 199.7, 0.0438, 24.0),
    ("human-quadriceps", "dm", None, 107.0, 0.3624, 51.9),
    ("human-quadriceps", "dm", 0.060, 197.6, 0.0322, 41.8),
    ("human-quadriceps", "huxley", None, 126.4, 0.351, 50.7),
    ("human-quadriceps", "huxley", 0.060, 209.2, 0.0326, 40.8),
    ("mouse-edl", "hill", None, 40.6, 0.4547, 12.4),
    ("mouse-edl", "hill", 0.040, 122.3, 0.0795, 7.7),
    ("mouse-edl", "dm", None, 32.3, 0.4831, 12.9),
    ("mouse-edl", "dm", 0.040, 111.1, 0.0717, 9.3),
    ("mouse-edl", "huxley", None, 37.0, 0.472, 12.6),
    ("mouse-edl", "huxley", 0.040, 117.2, 0.0708, 9.2),
]


@pytest.mark.parametrize("params,model,tau_act,tau90,twitch,t_peak", CONVENTIONAL)
def test_conventional_models_reproduce_section_15_3(params, model, tau_act, tau90, twitch, t_peak):
    tet, tw = _pair(model, params, tau_act)
    base = tet[0]
    if params == "mouse-edl":  # Fig 4: twitches normalised by the calcium-based tetanus (§13.1)
        fast_tet, _ = _pair(model, params) if tau_act is not None else (tet, None)
        denominator = (fast_tet - base).max()
    else:  # Fig 5: by the tetanus of the same activation type
        denominator = (tet - base).max()
    assert rise_time(FIGURE_GRID, (tet - base) / (tet - base).max()) * 1e3 == pytest.approx(tau90, abs=2.0)
    value, time = peak(FIGURE_GRID, (tw - base) / denominator)
    assert value == pytest.approx(twitch, rel=0.03)
    assert time * 1e3 == pytest.approx(t_peak, abs=2.0)


@pytest.mark.parametrize("params,tau90,twitch,t_peak", [("human-quadriceps", 198.8, 0.2102, 95.5),
                                                        ("mouse-edl", 101.0, 0.1985, 28.4)])
def test_cafaxc_reproduces_section_15_3(params, tau90, twitch, t_peak):
    tet, tw = _pair("cafaxc", params)
    span = tet.max() - tet.min()
    assert rise_time(FIGURE_GRID, (tet - tet[0]) / span) * 1e3 == pytest.approx(tau90, abs=2.0)
    value, time = peak(FIGURE_GRID, (tw - tet[0]) / span)
    assert value == pytest.approx(twitch, rel=0.03)
    assert time * 1e3 == pytest.approx(t_peak, abs=2.0)


def test_peak_calcium_and_facilitation_after_a_pulse(human, mouse):
    r = cafaxc.simulate("cafaxc", human, cafaxc.Pulse(), dt=1e-4)
    assert r["c"].max() == pytest.approx(1 - 0.999 * math.exp(-2.5), rel=1e-4)  # 0.9180 (§9.5)
    assert r["r"].max() == pytest.approx(0.329, abs=2e-3)
    assert cafaxc.simulate("cafaxc", mouse, cafaxc.Pulse(), dt=1e-4)["r"].max() == pytest.approx(0.232, abs=2e-3)


@pytest.mark.parametrize("stimulus", [cafaxc.Step(), cafaxc.Pulse()])
def test_numba_and_scipy_engines_agree(human, stimulus):
    a = cafaxc.simulate("cafaxc", human, stimulus, rtol=1e-10, atol=1e-12)
    b = cafaxc.simulate("cafaxc", human, stimulus, engine="scipy", rtol=1e-10, atol=1e-12)
    for name in a.states:
        assert np.max(np.abs(a[name] - b[name])) <= 1e-6 * np.max(np.abs(b[name]))
    assert np.max(np.abs(a.F_se - b.F_se)) <= 1e-6 * np.max(b.F_se)


def _random_state(model, rng):
    x = []
    for name in model.state_names:
        x.append({"a": rng.uniform(1e-3, 1), "c": rng.uniform(1e-3, 1), "r": rng.uniform(1e-3, 1),
                  "l_ce": rng.uniform(0.08, 0.12), "Q0": rng.uniform(1e-4, 0.45), "Q1": rng.uniform(-0.05, 0.3),
                  "Q2": 0.0}[name])
    if "Q0" in model.state_names:
        i = model.state_names.index("Q0")
        x[i + 2] = x[i + 1] ** 2 / x[i] + rng.uniform(0.0, 0.1)
    return np.array(x)


@pytest.mark.parametrize("name", ["hill", "dm", "cafaxc", "cafac"])
@pytest.mark.parametrize("options", [cafaxc.ModelOptions(), cafaxc.ModelOptions(fixed_overlap=1.0, no_tendon=True),
                                     cafaxc.ModelOptions(switch_width=0.01),
                                     cafaxc.ModelOptions(switch_width=0.01, pe_smoothing=0.01)])
def test_numba_and_casadi_right_hand_sides_agree(human, name, options):
    from cafaxc.engines.casadi_engine import evaluate, symbolic_rhs
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs
    from cafaxc.models import layout

    model = cafaxc.get_model(name)
    f = symbolic_rhs(model, human, options)
    numba_rhs = entries(model, False).evaluate
    p = layout.pack(human, options, model.q1_max(human), cafaxc.NumericalSettings())
    rng = np.random.default_rng(7)
    for _ in range(40):
        x = _random_state(model, rng)
        u, l_mt, v_mt = rng.uniform(0, 1), 0.328 + rng.uniform(-0.01, 0.01), rng.uniform(-0.5, 0.5)
        inp = KernelInputs.constant(u, l_mt, v_mt)
        a = numba_rhs(0.0, x, p, inp)
        b = evaluate(f, x, u, l_mt, v_mt)
        assert np.all(np.abs(a - b) <= 1e-12 * np.maximum(np.abs(a), 1e-300) + 1e-300)


@pytest.mark.parametrize("v", [-3.0, -1.0, -0.3, 0.0, 0.3, 1.0])
def test_huxley_isovelocity_force_matches_analytic_curve(human, v):
    w = abs(v) / human.gamma
    duration = 0.3 if v == 0 else min(0.3, 30.0 / w)  # keep bins inside the ±50 h grid
    r = cafaxc.simulate("huxley", human, cafaxc.Constant(1.0), cafaxc.Ramp(velocity=v * human.l_opt),
                        duration=duration, options=cafaxc.ModelOptions(fixed_overlap=1.0, no_tendon=True, maximal=True),
                        initial={"a": 1.0})
    force = r.F_ce[-1] / human.f_max
    expected = huxley_force_velocity(v, human.gamma, human.f1, human.g1, human.g2, human.g3)
    assert force == pytest.approx(expected, rel=0.01)


def test_dm_isometric_steady_state_in_a_simulation(human):
    """A maximally stimulated, tendon-free isometric DM run stays at ρ f_L Q̂ exactly (§7.5)."""
    fl = 0.8785
    q = [x * fl for x in human.q_hat]
    r = cafaxc.simulate("dm", human, cafaxc.Constant(1.0), options=cafaxc.ModelOptions(fixed_overlap=fl, maximal=True,
                                                                                       no_tendon=True),
                        initial={"a": 1.0, "Q0": q[0], "Q1": q[1], "Q2": q[2]}, rtol=1e-13, atol=1e-16)
    for name, value in zip(("Q0", "Q1", "Q2"), q):  # bounded by the integration tolerance
        assert np.max(np.abs(r[name] - value)) < 1e-10 * value


@pytest.mark.parametrize("model", ["dm", "cafaxc"])
def test_constraint_residual_stays_small_in_a_tetanus(human, model):
    r = cafaxc.simulate(model, human, cafaxc.Step(), rtol=1e-8, atol=1e-10)
    drift = np.max(np.abs(r.residual - r.residual[0]))
    assert drift < 1e-6 * human.f_max
    assert abs(r.residual[0]) < 1e-9 * human.f_max  # the exact initial state satisfies equilibrium (§10)


@pytest.mark.parametrize("angle", [60.0, 90.0, 110.0])
def test_hill_tetanus_settles_at_the_isometric_capacity(human, angle):
    """After 1 s of tetanus the fibre is at rest, so the Hill CE force is a f_L(ℓ_M) F_max (§4.1 at ṽ = 0), with
    f_L written here from §2.1 (110°: on the descending limb)."""
    r = cafaxc.simulate("hill", human, cafaxc.Step(), angle, duration=1.0)
    lam = r["l_ce"][-1] / human.l_opt
    f_l = 1.0 - (lam - 1.0) ** 2 / human.fl_width**2
    assert r.F_ce[-1] == pytest.approx(r["a"][-1] * f_l * human.f_max, abs=2e-6 * human.f_max)
    assert abs(r["l_ce"][-1] - r["l_ce"][-2]) < 1e-9


def test_maximal_stimulation_freezes_calcium(human):
    r = cafaxc.simulate("cafaxc", human, cafaxc.Pulse(), options=cafaxc.ModelOptions(maximal=True),
                        initial={"c": 1.0})
    assert np.all(r["c"] == 1.0)
    assert r["r"][-1] > 0.99


@pytest.mark.parametrize("name", ["cafac", "cafaxc"])
def test_calcium_and_facilitation_after_a_pulse_match_independent_solutions(human, name):
    """c(t) of a 5 ms pulse in closed form (§3.2) and r(t) integrated here from §3.3 with that c(t)."""
    from pulse_reference import pulse_calcium_and_facilitation

    p = human
    r = cafaxc.simulate(name, p, cafaxc.Pulse(), rtol=1e-10, atol=1e-12)
    c, facilitation = pulse_calcium_and_facilitation(p, U_MIN, r.t)
    assert np.max(np.abs(r["c"] - c)) < 1e-9
    assert np.max(np.abs(r["r"] - facilitation)) < 1e-8
    assert r["r"].max() == pytest.approx(0.329, abs=2e-3)  # docs/model.md §15.3


def test_pulse_train_merges_into_tetanus_at_high_rates(human):
    tet = cafaxc.simulate("cafaxc", human, cafaxc.Step())
    train = cafaxc.simulate("cafaxc", human, cafaxc.PulseTrain(300.0))
    assert np.array_equal(tet.F_se, train.F_se)
    train20 = cafaxc.simulate("cafaxc", human, cafaxc.PulseTrain(20.0))
    assert train20.u[0] == 1.0 and train20.u[10] == 0.0 and train20.u[50] == 1.0


def test_pulse_train_starting_after_the_window_is_rest(human):
    r = cafaxc.simulate("cafaxc", human, cafaxc.PulseTrain(10.0, start=0.5), duration=0.1)
    assert np.all(r.u == 0.0) and abs(r.F_se[-1] - r.F_se[0]) < 1e-6 * human.f_max


def test_pulse_edges_are_exact(human):
    """Restart at the pulse edge: calcium peaks at exactly t = 5 ms."""
    r = cafaxc.simulate("cafaxc", human, cafaxc.Pulse(), t_out=np.array([0.0, 0.005, 0.0051]))
    assert r["c"][1] == pytest.approx(1 - 0.999 * math.exp(-2.5), rel=1e-6)
    assert r["c"][2] < r["c"][1]


def test_segment_is_moved_by_the_muscle(human):
    tet = cafaxc.simulate("cafaxc", human, cafaxc.Step(), cafaxc.Segment(angle=90.0), duration=0.3)
    rest = cafaxc.simulate("cafaxc", human, cafaxc.Constant(0.0), cafaxc.Segment(angle=90.0), duration=0.3)
    assert tet["phi"][-1] < rest["phi"][-1] - math.radians(20.0)  # the knee extends under a tetanus
    # the joint obeys I φ̈ = −R F_T + m g d sin(φ_hang − φ): check it on the output by finite differences
    seg = cafaxc.Segment(angle=90.0)
    phi, t = tet["phi"], tet.t
    acc = np.gradient(np.gradient(phi, t), t)[20:-20]
    torque = (-human.moment_arm * tet.F_se + seg.mass * seg.gravity * seg.radius * np.sin(math.pi / 2 - phi))[20:-20]
    assert np.max(np.abs(acc * seg.mass * seg.radius**2 - torque)) < 0.02 * np.max(np.abs(torque))


def test_ramp_prescribes_the_mtu_path(human):
    r = cafaxc.simulate("cafaxc", human, cafaxc.Step(), cafaxc.Ramp(velocity=-0.1, hold=0.1, duration=0.1))
    l0 = r.l_mt[0]
    assert r.l_mt[100] == pytest.approx(l0)
    assert r.l_mt[150] == pytest.approx(l0 - 0.005, abs=1e-12)
    assert r.l_mt[-1] == pytest.approx(l0 - 0.01, abs=1e-12)


def test_sampled_excitation_and_length_trajectory(human):
    t = np.linspace(0, 0.3, 31)
    u = 0.5 * (1 - np.cos(2 * np.pi * t / 0.3))
    r = cafaxc.simulate("dm", human, (t, u), cafaxc.LengthTrajectory(tuple(t), tuple(0.3279 + 0.001 * t)))
    assert r.u[150] == pytest.approx(1.0, abs=1e-3)
    assert np.all(np.isfinite(r.F_se))


def test_batch_matches_single_runs(human):
    taus = np.array([0.04, 0.06, 0.08])
    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": taus})
    for i, tau in enumerate(taus):
        single = cafaxc.simulate("cafaxc", human.replace(tau_fac=tau), cafaxc.Pulse())
        assert np.array_equal(batch.F_se[i], single.F_se)
    sets = cafaxc.simulate_batch("dm", param_sets=["human-quadriceps", "human-quadriceps-a6d888d"])
    assert sets.F_se.shape == (2, 301)
    assert np.array_equal(sets.F_se[1], cafaxc.simulate("dm", "human-quadriceps-a6d888d").F_se)


def test_result_csv_and_dataframe(tmp_path, human):
    r = cafaxc.simulate("cafaxc", human, cafaxc.Pulse(), duration=0.01)
    path = r.to_csv(tmp_path / "out.csv")
    header = path.read_text().splitlines()[0]
    assert header == "t,u,c,r,Q0,Q1,Q2,l_ce,F_se,F_pe,F_ce"
    with pytest.raises(FileExistsError):
        r.to_csv(path)
    df = r.to_dataframe()
    assert list(df.columns) == header.split(",") and len(df) == 11
    assert r.stats["steps"] > 0 and r.params is human
