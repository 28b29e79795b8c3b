"""CaFaXC and Hill on an imported muscle's own OpenSim curves (issue 16 item 3): models cafaxc_own and hill_own."""
import numpy as np
import pytest

import cafaxc
from cafaxc.data import default_data_dir
from cafaxc.models import millard as M
from cafaxc.models.own_curves import OwnCurveParameters, own_elements
from cafaxc.parameters import ParameterError
from cafaxc.settings import DEFAULT_SETTINGS

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_data = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")


def _muscle():
    curves = M.MillardParameters(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1)
    base = cafaxc.preset("human-quadriceps").replace(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1,
                                                       l_m0=0.09)
    return OwnCurveParameters(base, curves)


@pytest.mark.parametrize("name", ["cafaxc_own", "hill_own"])
def test_elements_are_the_muscles_own_curves(name):
    """At the rest state the forces are the Millard curves' (tendon, passive) and the fibre is in equilibrium."""
    params = _muscle()
    model = cafaxc.get_model(name)
    p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    l_mt = 0.25 + 0.1
    x = model.rest_state(params, p, l_mt, DEFAULT_SETTINGS)
    l_m = x[-1]
    f_se, f_pe, f_ce = model.forces(np.array(x), p, l_mt)
    curves = M.MillardParameters(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1).curves()
    cos_a = np.sqrt(1 - (0.09 * np.sin(0.1) / l_m) ** 2)
    tendon, _ = curves["tendon_force_length"]((l_mt - l_m * cos_a) / 0.25)
    passive, _ = curves["fiber_force_length"](l_m / 0.09)
    assert f_se == pytest.approx(1500.0 * tendon, rel=1e-12)
    assert f_pe == pytest.approx(1500.0 * passive, rel=1e-12, abs=1e-12)
    f_l, _, _, _, _, _ = own_elements(l_m, l_mt, p)
    u_min = DEFAULT_SETTINGS.u_min
    assert (passive + u_min * f_l) * cos_a == pytest.approx(tendon, rel=1e-9, abs=1e-12)


def test_rhs_numba_casadi_python_agree():
    from cafaxc.engines.casadi_engine import evaluate, symbolic_rhs
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs

    params = _muscle()
    for name in ("cafaxc_own", "hill_own"):
        model = cafaxc.get_model(name)
        p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
        x0 = np.array(model.rest_state(params, p, 0.345, DEFAULT_SETTINGS), float)
        x = x0 * (1.0 + 0.01 * np.arange(x0.size))
        x[0] = 0.4
        inp = KernelInputs.constant(0.7, 0.345, -0.05)
        numba = entries(model, False).evaluate(0.0, x, p, inp)
        python = np.array(model.rhs(x, p, 0.7, 0.345, -0.05), float)
        casadi = evaluate(symbolic_rhs(model, params), x, 0.7, 0.345, -0.05)
        assert np.allclose(numba, python, rtol=1e-12, atol=1e-14)
        assert np.allclose(casadi, python, rtol=1e-10, atol=1e-12)


def test_tetanus_runs_and_engines_agree():
    params = _muscle()
    a = cafaxc.simulate("cafaxc_own", params, cafaxc.Step(), 90.0, duration=0.3, rtol=1e-8, atol=1e-12)
    b = cafaxc.simulate("cafaxc_own", params, cafaxc.Step(), 90.0, duration=0.3, engine="scipy")
    assert np.allclose(a.F_se, b.F_se, rtol=1e-5, atol=1e-4)
    assert 0.5 * 1500.0 < a.F_se[-1] < 1500.0


def test_parameters_must_describe_one_muscle():
    with pytest.raises(ParameterError, match="base 'f_max' .* differs from the curves'"):
        OwnCurveParameters(cafaxc.preset("human-quadriceps"), M.MillardParameters())


@needs_data
def test_walk_on_own_curves():
    """run(curves='own'): every imported muscle on its own curves, rates refitted to its own force–velocity curve;
    the DM steady state of the fitted rates follows that curve (P1 fit residual)."""
    from cafaxc.opensim import import_model, run
    from cafaxc.opensim.classes import own_rates as _own_rates
    from cafaxc.opensim.millard import MillardForceVelocity

    model = import_model(GAIT / "subject01.osim", muscles=["vasti_r", "soleus_r"])
    own = run(model, None, GAIT / "walk_subject_controls.sto", "cafaxc", lengths=GAIT / "walk_subject_MuscleAnalysis_Length.sto",
              start=0.5, end=0.9, curves="own")
    assert own.results["vasti_r"].model == "cafaxc_own"
    for m, params in own.params.items():
        assert isinstance(params, OwnCurveParameters) and params.base.f1 != model.muscles[m].f1
        fit = _own_rates(MillardForceVelocity(params.curves.replace(name="", f_max=1.0, l_opt=1.0, se_slack=1.0,
                                                                    pennation=0.0)), params.base.gamma)
        assert fit.converged and fit.rms_residual < 0.05
        assert np.all(np.isfinite(own.forces()[m])) and own.forces()[m].max() > 0
    with pytest.raises(ParameterError, match="curves='own' applies to the cafaxc and hill kinds"):
        run(model, None, GAIT / "walk_subject_controls.sto", "dm", lengths=GAIT / "walk_subject_MuscleAnalysis_Length.sto",
            curves="own")


# ---- Thelen2003Muscle's and DeGrooteFregly2016Muscle's own curves -------------------------------------------------

from cafaxc.models.degroote import DeGrooteParameters  # noqa: E402
from cafaxc.models.thelen import ThelenParameters  # noqa: E402

ANALYTIC = {"thelen2003": ThelenParameters(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1, k_shape_active=0.5,
                                           max_muscle_strain=0.55, k_shape_passive=4.5, max_tendon_strain=0.045),
            "degroote2016": DeGrooteParameters(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1, width_scale=1.2,
                                               passive_strain=0.55, tendon_strain=0.045)}
L_MT = 0.25 * 1.02 + 0.09 * np.cos(0.1)  # tendon 2 % beyond slack with the fibre at ℓ_opt
HOLD = cafaxc.LengthTrajectory((0.0, 0.5), (L_MT, L_MT))


def _analytic(cls):
    from cafaxc.opensim.classes import registered_classes

    entry = {e.model: e for e in registered_classes().values()}[cls]
    base = cafaxc.preset("human-quadriceps").replace(f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.1,
                                                       l_m0=0.09)
    return entry.own_curves(base, ANALYTIC[cls])


@pytest.mark.parametrize("cls", list(ANALYTIC))
@pytest.mark.parametrize("name", ["cafaxc_own", "hill_own"])
def test_analytic_elements_are_the_class_models_own(cls, name):
    """On Thelen's and DeGroote's curves the tendon and passive forces at any fibre length are those of the class's
    own model (`thelen2003`, `degroote2016`, whose curves are pinned to OpenSim's values) at the same fibre length,
    and the rest state is in equilibrium with them."""
    params = _analytic(cls)
    own = cafaxc.get_model(name)
    p = own.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    native = cafaxc.get_model(cls)
    q = native.pack(params.curves, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    rest = own.rest_state(params, p, L_MT, DEFAULT_SETTINGS)
    for l_m in (rest[-1], 0.07, 0.09, 0.1, 0.12):
        x = np.array(rest, float)
        x[-1] = l_m
        f_se, f_pe, _ = own.forces(x, p, L_MT)
        c_se, c_pe, _ = native.forces(np.array([0.5, l_m]), q, L_MT)
        assert f_se == pytest.approx(c_se, rel=1e-13, abs=1e-9) and f_pe == pytest.approx(c_pe, rel=1e-13, abs=1e-9)
    f_l, f_pe, _, f_t, _, cos_a = own_elements(rest[-1], L_MT, p)
    assert f_t > 1e-3 and (f_pe + DEFAULT_SETTINGS.u_min * f_l) * cos_a == pytest.approx(f_t, rel=1e-9)
    assert p[layout_index("FAMILY")] == {"thelen2003": 1.0, "degroote2016": 2.0}[cls]


def layout_index(name):
    from cafaxc.models.own_curves import LAYOUT

    return LAYOUT.index[name]


@pytest.mark.parametrize("cls", list(ANALYTIC))
def test_analytic_rhs_numba_casadi_python_agree_and_tetanus(cls):
    from cafaxc.engines.casadi_engine import evaluate, symbolic_rhs
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs

    params = _analytic(cls)
    for name in ("cafaxc_own", "hill_own"):
        model = cafaxc.get_model(name)
        p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
        x0 = np.array(model.rest_state(params, p, L_MT, DEFAULT_SETTINGS), float)
        x = x0 * (1.0 + 0.01 * np.arange(x0.size))
        x[0] = 0.4
        inp = KernelInputs.constant(0.7, L_MT, -0.05)
        numba = entries(model, False).evaluate(0.0, x, p, inp)
        python = np.array(model.rhs(x, p, 0.7, L_MT, -0.05), float)
        casadi = evaluate(symbolic_rhs(model, params), x, 0.7, L_MT, -0.05)
        assert np.allclose(numba, python, rtol=1e-12, atol=1e-14)
        assert np.allclose(casadi, python, rtol=1e-10, atol=1e-12)
        a = cafaxc.simulate(name, params, cafaxc.Step(), HOLD, duration=0.3, rtol=1e-8, atol=1e-12)
        b = cafaxc.simulate(name, params, cafaxc.Step(), HOLD, duration=0.3, engine="scipy")
        assert np.allclose(a.F_se, b.F_se, rtol=1e-5, atol=1e-4)
        assert a.F_se[0] < 0.1 * 1500.0 and 0.5 * 1500.0 < a.F_se[-1] < 1.2 * 1500.0


@pytest.mark.parametrize("cls", list(ANALYTIC))
def test_analytic_rates_follow_the_classs_force_velocity_curve(cls):
    """The cross-bridge rates are refitted (P1) to the class's own force–velocity curve: the fit converges, and the
    DM steady state of the fitted rates follows the curve's velocities (checked against the class's equation at
    three forces)."""
    from cafaxc.equations.degroote import degroote_fibre_velocity
    from cafaxc.equations.thelen import thelen_fibre_velocity
    from cafaxc.fitting.rates import crossbridge_force
    from cafaxc.opensim.classes import own_rates
    from cafaxc.opensim.degroote import degroote_force_velocity_of
    from cafaxc.opensim.thelen import thelen_force_velocity

    params = _analytic(cls)
    native = params.curves
    curve = (thelen_force_velocity if cls == "thelen2003" else degroote_force_velocity_of)(native)
    fit = own_rates(curve, params.base.gamma)
    assert fit.converged and fit.rms_residual < 0.05
    assert (params.base.f1, params.base.g2, params.base.g3) == (fit.f1, fit.g2, fit.g3)
    assert params.base.f1 != cafaxc.preset("human-quadriceps").f1
    for force in (0.2, 0.6, 1.2):
        if cls == "thelen2003":
            v = thelen_fibre_velocity(1.0, 1.0, force, native.af, native.flen, native.fv_extrapolation_threshold)
        else:
            v = degroote_fibre_velocity(force)
        assert curve.velocity(force)[0] == pytest.approx(v * native.v_max, rel=1e-14)
        model_force = crossbridge_force(np.array([v * native.v_max]), params.base.gamma, fit.f1, fit.g2, fit.g3)[0]
        assert model_force == pytest.approx(force, abs=0.08)


def test_run_on_own_curves_of_thelen_and_degroote_muscles(tmp_path):
    """run(curves='own') on a file with a Thelen and a DeGroote muscle: each muscle on its class's own curves."""
    from cafaxc.opensim import run
    from cafaxc.opensim.storage import write_storage
    from test_opensim_import import THELEN

    model = tmp_path / "m.osim"
    model.write_text(THELEN)
    t = np.linspace(0.0, 0.4, 81)
    u = write_storage(tmp_path / "u.sto", t, {"m1": 0.05 + 0.5 * (t > 0.1), "m2": 0.05 + 0.4 * (t > 0.2)})
    lengths = write_storage(tmp_path / "l.sto", t, {"m1": 0.33 + 0.01 * np.sin(8 * t), "m2": 0.30 + 0.005 * t})
    own = run(model, None, u, "hill", lengths=lengths, curves="own")
    assert {type(p.curves) for p in own.params.values()} == {ThelenParameters, DeGrooteParameters}
    for m, r in own.results.items():
        assert r.model == "hill_own" and np.all(np.isfinite(r.F_se)) and r.F_se.max() > 50.0
