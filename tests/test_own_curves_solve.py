"""CaFaXC on each muscle's own OpenSim curves inside the joint solver (issue 17: `solve(..., curves="own")`,
``cafaxc opensim solve --curves own``): the collocation's CasADi functions against the numba kernel they are
generated with, a round trip, the default path unchanged bit for bit, and the refusals."""
import json
import sys

import numpy as np
import pytest

import cafaxc
from cafaxc.cli import main
from cafaxc.control.redundancy import JointProblem, dynamics_of, solve_joints
from cafaxc.data import default_data_dir
from cafaxc.models import millard as M
from cafaxc.models.degroote import DeGrooteParameters
from cafaxc.models.own_curves import OwnCurveParameters
from cafaxc.models.thelen import ThelenParameters
from cafaxc.parameters import ParameterError
from cafaxc.settings import DEFAULT_SETTINGS

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_walk = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")


def _opensim_available():
    from cafaxc.opensim import opensim_available

    return opensim_available()


needs_opensim = pytest.mark.skipif(not _opensim_available(), reason="the opensim package is not installed")
QUAD = cafaxc.preset("human-quadriceps")
SHAPE = dict(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1)
FAMILIES = {
    "millard": M.MillardParameters(**SHAPE),
    "millard rajagopal": M.MillardParameters(**SHAPE, afl_min_norm_active_fiber_length=0.25, afl_minimum_value=0.0,
                                             afl_transition_norm_fiber_length=0.77,
                                             afl_max_norm_active_fiber_length=1.9, afl_shallow_ascending_slope=0.75),
    "thelen": ThelenParameters(**SHAPE, k_shape_active=0.5, max_muscle_strain=0.55, k_shape_passive=4.5,
                               max_tendon_strain=0.045),
    "degroote": DeGrooteParameters(**SHAPE, width_scale=1.2, passive_strain=0.55, tendon_strain=0.045),
}


def _own(curves, **base):
    return OwnCurveParameters(QUAD.replace(**SHAPE, l_m0=0.09, **base), curves)


def _random_state(rng, params):
    q = params.q_hat
    return np.array([rng.uniform(0.01, 1.0), rng.uniform(0.01, 1.0), rng.uniform(0.02, 0.6) * q[0],
                     rng.uniform(0.02, 0.5) * q[1], rng.uniform(0.1, 0.8) * q[2], rng.uniform(0.3, 1.6) * 0.09])


@pytest.mark.parametrize("family", list(FAMILIES))
def test_the_collocations_own_curve_rhs_is_the_numba_kernels(family):
    """(a) At random states, excitations and paths the CasADi right-hand side the joint solve collocates
    (`dynamics_of("cafaxc_own")`, traced from the equations the kernel is generated from) equals the generated numba
    kernel's on the same parameter vector; its implicit form at the explicit fibre velocity gives the same rates
    and a zero residual, and off it the residual is linear in the velocity error."""
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs

    params = _own(FAMILIES[family])
    dyn = dynamics_of("cafaxc_own", like=params)
    p = dyn.pack(params)
    kernel = entries(cafaxc.get_model("cafaxc_own"), False)
    rng = np.random.default_rng(17)
    i_l = dyn.state_names.index("l_ce")
    for _ in range(25):
        x = _random_state(rng, params)
        u, l_mt, v_mt = rng.uniform(0.0, 1.0), 0.25 * rng.uniform(0.98, 1.06) + x[-1] * 0.99, rng.uniform(-0.4, 0.4)
        numba = kernel.evaluate(0.0, x, p, KernelInputs.constant(u, l_mt, v_mt))
        casadi = np.array(dyn.rhs(x, u, l_mt, v_mt, p)).ravel()
        np.testing.assert_allclose(casadi, numba, rtol=1e-12, atol=1e-12 * np.abs(numba).max())
        w = numba[i_l] / params.l_opt
        rates, residual = (np.array(v).ravel() for v in dyn.given_velocity(x, u, l_mt, v_mt, w, p))
        np.testing.assert_allclose(rates, numba, rtol=1e-12, atol=1e-12 * np.abs(numba).max())
        off = [float(dyn.given_velocity(x, u, l_mt, v_mt, w + d, p)[1]) for d in (0.1, 0.2)]
        assert abs(residual[0]) <= 1e-9 * max(abs(off[0]), 1e-12)
        assert off[0] != 0.0 and abs(off[1] - 2 * off[0]) < 1e-8 * abs(off[0])
        f_se, _, _ = cafaxc.get_model("cafaxc_own").forces(x, p, l_mt)
        assert float(dyn.tendon_force(x, l_mt, v_mt, p)) == pytest.approx(f_se, rel=1e-13, abs=1e-12)


@pytest.mark.parametrize("family", ["millard", "thelen", "degroote"])
def test_the_first_node_is_consistent_at_the_simulations_rest_state(family):
    """The start residuals (`MuscleDynamics.start`: calcium and facilitation at u, the isometric cross-bridge steady
    state, the tendon's force equal to the fibre's on the own curves) vanish at the rest state `cafaxc.simulate`
    starts from (solved apart: brentq on the own curves, §10) and not at a perturbed fibre."""
    params = _own(FAMILIES[family])
    model = cafaxc.get_model("cafaxc_own")
    u_min = DEFAULT_SETTINGS.u_min
    l_mt = 0.25 * 1.01 + 0.09 * np.cos(0.1)
    rest = np.array(model.rest_state(params, model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS), l_mt,
                                     DEFAULT_SETTINGS), float)
    dyn = dynamics_of("cafaxc_own", like=params)
    p = dyn.pack(params)
    residual = np.array(dyn.start(rest, u_min, l_mt, 0.0, p)).ravel()
    assert np.abs(residual).max() < 1e-9, residual
    moved = rest.copy()
    moved[-1] *= 1.01
    assert abs(float(np.array(dyn.start(moved, u_min, l_mt, 0.0, p)).ravel()[-1])) > 1e-4


def test_one_trace_per_family_and_the_forms_without_one_are_refused():
    millard, thelen = _own(FAMILIES["millard"]), _own(FAMILIES["thelen"])
    dyn = dynamics_of("cafaxc_own", like=millard)
    with pytest.raises(ParameterError, match="curves of another family than these cafaxc_own dynamics"):
        dyn.pack(thelen)
    with pytest.raises(ParameterError, match="like=PARAMETERS"):
        dynamics_of("cafaxc_own")
    with pytest.raises(ParameterError, match="model 'millard2012' runs MillardParameters parameter sets and has no "
                                             "form for the joint solve"):
        dynamics_of("millard2012", like=FAMILIES["millard"])
    with pytest.raises(ParameterError, match="'slack_rounding' rounds the kink at slack of cafaxc's tendon curve"):
        dynamics_of("cafaxc_own", like=millard, dm_slack_rounding=True)
    from cafaxc.control.redundancy import muscle_dynamics

    t = np.linspace(0.0, 1.0, 11)
    problem = JointProblem(t, ("a", "b", "c"), (millard, thelen, millard), np.full((11, 3), 0.35),
                           np.full((11, 3, 1), 0.03), ("knee",), np.ones((11, 1)))
    built = muscle_dynamics(problem, "cafaxc_own")
    assert built[0] is built[2] and built[1] is not built[0]


@pytest.mark.parametrize("family", ["millard", "thelen", "degroote"])
def test_the_implicit_own_hill_form_is_the_explicit_rhs_at_its_velocity(family):
    """hill_own in the joint solve: without the smooth switch and the clamp's rounding, the implicit form's rates at
    the explicit right-hand side's fibre velocity are the explicit ones (the numba kernel's) and its residual (the
    force equilibrium on the own curves) vanishes, shortening and lengthening; it grows with the velocity error."""
    from test_redundancy import assert_implicit_form_at

    from cafaxc.control.redundancy import PE_SMOOTHING
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs

    params = _own(FAMILIES[family])
    dyn = dynamics_of("hill_own", cafaxc.ModelOptions(switch_width=0.0, pe_smoothing=PE_SMOOTHING),
                      hill_rounding=(0.0, 0.0), like=params)
    p = dyn.pack(params)
    kernel = entries(cafaxc.get_model("hill_own"), False)
    from scipy.optimize import brentq

    from cafaxc.models.own_curves import own_elements

    x = np.array([0.3, 1.03 * params.l_opt])
    speeds = []
    for tendon_force in (0.1, 0.4):  # F_max: below and above the isometric a f_L, below a f_L F_asy (the guard)
        l_mt = brentq(lambda length: own_elements(x[1], length, p)[3] - tendon_force, 0.3, 0.4, xtol=1e-14)
        numba = kernel.evaluate(0.0, x, p, KernelInputs.constant(0.5, l_mt, 0.0))
        explicit = np.array(dyn.rhs(x, 0.5, l_mt, 0.0, p)).ravel()
        np.testing.assert_allclose(explicit, numba, rtol=1e-12)
        w = explicit[1] / params.l_opt
        speeds.append(w)
        assert_implicit_form_at(dyn, x, l_mt, p, explicit, w)
    assert speeds[0] < 0.0 < speeds[1]


@pytest.mark.parametrize("model", ["cafaxc_own", "hill_own"])
def test_round_trip_on_the_own_curves_solves_back_the_excitations(model):
    """(b) Two muscles on Millard curves (one of them Rajagopal's, zero below 0.25 l_opt), one per coordinate: the
    moments are r × the tendon forces of numba forward runs under known excitations (tests/test_redundancy.py's
    problem); the joint solve on the same own curves gives those excitations back and balances every node to 1e-6
    of the moment RMS."""
    from test_redundancy import T, _one_muscle_per_joint

    params = (_own(FAMILIES["millard"]), _own(FAMILIES["millard rajagopal"]))
    problem, u = _one_muscle_per_joint(model, ("m1", "m2"), params, [0.25 * 1.005 + 0.09 * np.cos(0.1)] * 2)
    sol = solve_joints(problem, model, dt=0.01, reserve_weight=1e4)
    assert sol.converged and sol.model == model, sol.status
    truth = np.column_stack([np.interp(sol.t, T, u[:, k]) for k in range(2)])
    error = np.sqrt(np.mean((sol.excitation - truth) ** 2, axis=0))
    assert np.all(error < 0.03), error
    assert max(sol.reserve_fraction().values()) < 1e-3
    assert np.all(np.abs(sol.balance_residual()) <= 1e-6 * np.sqrt(np.mean(sol.moments ** 2, axis=0)))


def test_the_fibre_below_the_own_curves_range_is_that_of_the_own_curve():
    """Rajagopal's Millard curve is zero below its min_norm_active_fiber_length (0.25 l_opt), OpenSim's default
    one (minimum 0.1) and the analytic families never: `lowest_active_length` follows the curve evaluated."""
    from cafaxc.models.own_curves import own_elements
    from cafaxc.opensim.rest_fibre import lowest_active_length

    model = cafaxc.get_model("cafaxc_own")
    expected = {"millard": 0.0, "millard rajagopal": 0.25, "thelen": 0.0, "degroote": 0.0}
    for family, curves in FAMILIES.items():
        params = _own(curves)
        lowest = lowest_active_length(params)
        assert lowest == expected[family]
        p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
        l_mt = 1.0  # f_L does not depend on the tendon
        assert own_elements(0.34 * 0.09, l_mt, p)[0] > 0.0  # semimem_r's fibre in swing
        if lowest > 0:
            assert own_elements(0.999 * lowest * 0.09, l_mt, p)[0] == 0.0
            assert own_elements(1.05 * lowest * 0.09, l_mt, p)[0] > 0.0
        else:
            assert own_elements(0.1 * 0.09, l_mt, p)[0] > 0.0
    assert lowest_active_length(QUAD) == pytest.approx(1.0 - QUAD.fl_width)


# ---- cafaxc.opensim.solve(curves=...) and the command line, on the Gait10dof18musc walk ------------------------

def _solve_args(out, *extra):
    return ["opensim", "solve", "--osim", str(GAIT / "subject01.osim"), "--kinematics",
            str(GAIT / "subject01_walk_IK.mot"), "--moments", str(GAIT / "subject01_walk_ID.sto"), "--out", str(out),
            *extra]


@pytest.fixture
def _cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


@needs_walk
@needs_opensim
def test_the_right_ankle_on_its_own_curves_balances_every_node_and_the_default_is_unchanged(tmp_path, _cache,
                                                                                          capsys):
    """(b, c) `cafaxc opensim solve --curves own` on the right ankle's three muscles: converged, every node balanced
    to 1e-6 of the ID RMS, the forces those of the own curves (the tendon curve of each muscle at the solved
    states), summary.json says so; ``curves="cafaxc"`` is the solve without the option, bit for bit."""
    from cafaxc.opensim import import_model, solve
    from cafaxc.opensim.motion import own_curve_parameters

    out = tmp_path / "own"
    window = ["--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.1", "--tendons", "compliant"]
    assert main(_solve_args(out, *window, "--curves", "own")) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["converged"] and summary["curves"] == "own" and summary["model"] == "cafaxc_own"
    assert set(summary["muscles"]) == {"gastroc_r", "soleus_r", "tib_ant_r"}
    kw = dict(coordinates=["ankle_angle_r"], t0=0.8, t1=1.1, tendons="compliant")
    files = (GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto")
    own = solve(*files, curves="own", **kw)
    s = own.solution
    assert own.converged and own.curves == "own"
    np.testing.assert_array_equal(s.excitation.T, np.array([read_column(out, m) for m in s.muscles]))
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    model = import_model(files[0], tendons="compliant")  # the forces: each muscle's own tendon curve at its states
    kernel = cafaxc.get_model("cafaxc_own")
    for k, m in enumerate(s.muscles):
        params = own_curve_parameters(model, m)
        p = kernel.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
        lengths = _path_lengths(own, m)
        forces = [kernel.forces(s.states[i, k], p, lengths[i])[0] for i in range(s.t.size)]
        np.testing.assert_allclose(s.tendon_force[:, k], forces, rtol=1e-9, atol=1e-9 * params.f_max)
    plain = solve(*files, **kw)
    same = solve(*files, curves="cafaxc", **kw)
    assert plain.summary()["curves"] == "cafaxc" and plain.solution.model == "cafaxc"
    for name in ("excitation", "states", "tendon_force", "reserves"):
        np.testing.assert_array_equal(getattr(same.solution, name), getattr(plain.solution, name))
    assert same.solution.iterations == plain.solution.iterations
    assert not np.allclose(plain.solution.tendon_force, s.tendon_force, rtol=1e-3)  # the curves do differ


def read_column(out, muscle):
    from cafaxc.opensim import read_storage

    return read_storage(out / "excitations.sto").column(muscle)


def _path_lengths(result, muscle):
    """The MTU length (m) of ``muscle`` at the solution's nodes, from the cached geometry the solve used."""
    from cafaxc.opensim import import_model
    from cafaxc.opensim.geometry import geometry_from_opensim
    from scipy.interpolate import CubicSpline

    model = import_model(result.model_path)
    geometry = geometry_from_opensim(model.path, result.kinematics_path, list(model.muscles), model.coordinates)
    return CubicSpline(geometry.time, geometry.lengths[:, geometry.muscles.index(muscle)])(result.solution.t)


@needs_walk
@pytest.mark.parametrize("change, message", [
    (dict(curves="paper"), "'curves' must be 'cafaxc' or 'own', got 'paper'"),
    (dict(curves="own", model="so"), "model 'so' is static optimization, whose ideal force generators stand on "
                                     "cafaxc's curves"),
    (dict(curves="own", model="cafac"), "model 'cafac' has no model on the own curves"),
    (dict(curves="own", model="dm"), "model 'dm' has no model on the own curves"),
    (dict(curves="own", model="opensim"), "model 'opensim' runs each muscle's own OpenSim class"),
    (dict(curves="own", slack_rounding=True, tendons="compliant"),
     "'slack_rounding' .* rounds the kink at slack of cafaxc's tendon curve; with curves='own'"),
    (dict(curves="own", tendons="rigid"), "tendons='rigid' .* which curves='own' .* does not run"),
])
def test_bad_curves_are_one_sentence_before_any_work(change, message, monkeypatch):
    """(d) Refused before OpenSim or the solve starts: the geometry and the joint solve would fail the test."""
    from cafaxc.control import redundancy
    from cafaxc.opensim import solve

    def untouched(*args, **kwargs):
        raise AssertionError("work started before the refusal")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "geometry_from_opensim", untouched)
    monkeypatch.setattr(redundancy, "solve_joints", untouched)
    kw = dict(coordinates=["ankle_angle_r"], t0=0.8, t1=1.1, **change)
    with pytest.raises(ParameterError, match=message) as info:
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", **kw)
    assert "\n" not in str(info.value)


@needs_walk
def test_a_rigid_tendon_of_the_file_with_own_curves_names_the_muscle_before_the_geometry(tmp_path, monkeypatch,
                                                                                         capsys):
    """(d) A muscle whose file makes its tendon rigid (ignore_tendon_compliance) is named, before OpenSim computes
    the geometry; on the command line one line and exit 2, --curves own with --model so too."""
    from cafaxc.opensim import solve

    text = (GAIT / "subject01.osim").read_text(encoding="utf-8")
    tag = '<Millard2012EquilibriumMuscle name="soleus_r">'
    osim = tmp_path / "rigid_soleus.osim"
    osim.write_text(text.replace(tag, tag + "<ignore_tendon_compliance>true</ignore_tendon_compliance>"),
                    encoding="utf-8")

    def untouched(*args, **kwargs):
        raise AssertionError("OpenSim's geometry started before the refusal")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "geometry_from_opensim", untouched)
    with pytest.raises(ParameterError, match="muscle 'soleus_r' has a rigid tendon .* which curves='own' "
                                             r"\(--curves own\) does not run: pass tendons='compliant'"):
        solve(osim, GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", muscles=["soleus_r"],
              t0=0.8, t1=1.1, curves="own")
    out = tmp_path / "out"
    argv = ["opensim", "solve", "--osim", str(osim), "--kinematics", str(GAIT / "subject01_walk_IK.mot"),
            "--moments", str(GAIT / "subject01_walk_ID.sto"), "--out", str(out), "--muscles", "soleus_r",
            "--curves", "own"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "muscle 'soleus_r' has a rigid tendon" in err[0], err
    assert main([*argv[:-2], "--curves", "own", "--model", "so"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "model 'so' is static optimization" in err[0], err
    assert not out.exists()
