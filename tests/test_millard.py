"""OpenSim's Millard2012EquilibriumMuscle as the cafaxc model ``millard2012`` (issue 16 items 1–2).

Curves pinned to values computed by OpenSim itself (tests/data/opensim_curves.json, written by
tests/data/make_opensim_curves.py); numba, CasADi and SciPy on the same equations; the initial equilibrium; the
18 muscles of the shared walk against OpenSim's own forward simulation.
"""
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import cafaxc
from cafaxc.data import default_data_dir
from cafaxc.equations.bezier import curve_point
from cafaxc.models import millard as M
from cafaxc.opensim.lengths import opensim_available
from cafaxc.parameters import ParameterError

TABLE = json.loads((Path(__file__).parent / "data" / "opensim_curves.json").read_text())
MILLARD = TABLE["classes"]["Millard2012EquilibriumMuscle"]
DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_data = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")
needs_opensim = pytest.mark.skipif(not opensim_available(), reason="the opensim package is not installed")

FV_KEYS = ("concentric_slope_at_vmax", "concentric_slope_near_vmax", "isometric_slope", "eccentric_slope_at_vmax",
           "eccentric_slope_near_vmax", "max_eccentric_velocity_force_multiplier", "concentric_curviness",
           "eccentric_curviness")
BUILD = {
    "ActiveForceLengthCurve": lambda p: M.active_force_length_curve(
        p["min_norm_active_fiber_length"], p["transition_norm_fiber_length"], p["max_norm_active_fiber_length"],
        p["shallow_ascending_slope"], p["minimum_value"]),
    "ForceVelocityCurve": lambda p: M.force_velocity_curve(*(p[k] for k in FV_KEYS)),
    "ForceVelocityInverseCurve": lambda p: M.force_velocity_inverse_curve(*(p[k] for k in FV_KEYS)),
    "FiberForceLengthCurve": lambda p: M.fiber_force_length_curve(
        p["strain_at_zero_force"], p["strain_at_one_norm_force"], p["stiffness_at_low_force"],
        p["stiffness_at_one_norm_force"], p["curviness"]),
    "TendonForceLengthCurve": lambda p: M.tendon_force_length_curve(
        p["strain_at_one_norm_force"], p["stiffness_at_one_norm_force"], p["norm_force_at_toe_end"], p["curviness"]),
}
CASES = [(s, c) for s, entry in MILLARD.items() for c in entry["curves"]]


@pytest.mark.parametrize("property_set,curve", CASES)
def test_curve_values_and_slopes_are_opensims(property_set, curve):
    """Every curve, at points inside and on both straight extensions, equals OpenSim's value and slope to 1e-9
    relative (reached: below 1e-11; absolute 1e-12 where OpenSim's value is ~0)."""
    entry = MILLARD[property_set]["curves"][curve]
    built = BUILD[curve](entry["properties"])
    for x, value, slope in entry["points"]:
        y, dydx = built(x)
        assert y == pytest.approx(value, rel=1e-9, abs=1e-12), (curve, x)
        assert dydx == pytest.approx(slope, rel=1e-9, abs=1e-9), (curve, x)


def test_parameter_defaults_are_opensims():
    """The dataclass defaults are the property values of OpenSim 4.6's default curves (as written in the table)."""
    p = M.MillardParameters()
    props = {c: e["properties"] for c, e in MILLARD["default"]["curves"].items()}
    prefixes = {"ActiveForceLengthCurve": "afl_", "ForceVelocityCurve": "fv_", "FiberForceLengthCurve": "fpe_",
                "TendonForceLengthCurve": "tfl_"}
    for curve, prefix in prefixes.items():
        for name, value in props[curve].items():
            assert getattr(p, prefix + name) == value, (curve, name)
    muscle = MILLARD["default"]["muscle"]
    assert (p.f_max, p.l_opt, p.se_slack, p.v_max, p.fiber_damping, p.min_activation) == (
        muscle["max_isometric_force"], muscle["optimal_fiber_length"], muscle["tendon_slack_length"],
        muscle["max_contraction_velocity"], muscle["fiber_damping"], muscle["minimum_activation"])


@pytest.mark.parametrize("name", list(M.SEGMENTS))
def test_bezier_inversion_is_exact(name):
    """x → u inversion (3 bisections, a secant step, 2 Halley steps kept in the bracket): the curve point found lies at the
    requested x to 1e-13."""
    curve = M.MillardParameters().curves()[name]
    p = curve.packed()
    for x in np.linspace(curve.x_lo, curve.x_hi, 401):
        x_found, _, _ = curve_point(p, 0, len(curve.segments), 0.0, 1.0, x)
        assert abs(x_found - x) <= 1e-13 * max(1.0, abs(x))


@pytest.mark.parametrize("name", list(M.SEGMENTS))
def test_curve_value_is_curve_point_at_a_0_b_1(name):
    """`curve_value` (y(x) with its own inversion of x(u)) gives the numbers of the general `curve_point` with
    a = 0, b = 1, bitwise, inside the curve and on both straight extensions."""
    curve = M.MillardParameters().curves()[name]
    p = curve.packed()
    span = curve.x_hi - curve.x_lo
    for x in np.linspace(curve.x_lo - 0.3 * span, curve.x_hi + 0.3 * span, 257):
        _, y, dydx = curve_point(p, 0, len(curve.segments), 0.0, 1.0, x)
        assert M.curve_value(p, 0, len(curve.segments), x) == (y, dydx), x


def test_damped_equilibrium_and_force_inversion_are_exact():
    """a·f_V(v) + β v = c solved on the force–velocity curve (the damped fibre velocity of the right-hand side) and
    its y → x inversion (a = 1, b = 0: velocity from force, `cafaxc.opensim.millard`): the point found satisfies its
    equation to 1e-13 (residual from the curve's own x and y at that point). The force inversion is checked from 1 %
    inside the curve's ends: there f_V flattens (slope 0), and the root is ill-conditioned."""
    curve = M.MillardParameters().curves()["force_velocity"]
    p = curve.packed()
    n = len(curve.segments)
    for a in np.linspace(0.01, 1.0, 12):
        for beta in (0.1, 0.01):
            for c in np.linspace(a * p[2] + beta * p[0], a * p[3] + beta * p[1], 101):
                x, y, _ = curve_point(p, 0, n, a, beta, c)
                assert abs(a * y + beta * x - c) <= 1e-13 * max(1.0, abs(c)), (a, beta, c)
    span = p[3] - p[2]
    for force in np.linspace(p[2] + 0.01 * span, p[3] - 0.01 * span, 501):
        _, y, _ = curve_point(p, 0, n, 1.0, 0.0, force)
        assert abs(y - force) <= 1e-13, force


def _states():
    """(x, u, l_mt, v_mt) around the default muscle's operating range, including a shortening and a lengthening
    fibre, low activation and a pennated muscle."""
    return [([0.3, 0.095], 0.8, 0.297, -0.3), ([0.9, 0.11], 1.0, 0.31, 0.4), ([0.02, 0.1], 0.5, 0.3, 0.0),
            ([0.6, 0.085], 0.1, 0.29, -1.0)]


@pytest.mark.parametrize("params", [M.MillardParameters(), M.MillardParameters(pennation=0.3, fiber_damping=0.0),
                                    M.MillardParameters(fiber_damping=0.05, tfl_strain_at_one_norm_force=0.1)])
def test_rhs_numba_casadi_python_agree(params):
    from cafaxc.engines.casadi_engine import evaluate, symbolic_rhs
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs
    from cafaxc.settings import DEFAULT_SETTINGS

    model = cafaxc.get_model("millard2012")
    p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    compiled = entries(model, False).evaluate
    symbolic = symbolic_rhs(model, params)
    for x, u, l_mt, v_mt in _states():
        python = np.array(M.millard_rhs(np.array(x), p, u, l_mt, v_mt), float)
        inp = KernelInputs.constant(u, l_mt, v_mt)
        numba = compiled(0.0, np.array(x, float), p, inp)
        casadi = evaluate(symbolic, x, u, l_mt, v_mt)
        assert np.allclose(numba, python, rtol=1e-12, atol=1e-14)
        assert np.allclose(casadi, python, rtol=1e-10, atol=1e-13)
        assert python[1] != 0.0


def test_casadi_velocity_is_differentiable():
    """The CasADi right-hand side has the derivative of finite differences (the curves' inversion and the damped
    equilibrium are smooth in the states)."""
    import casadi as ca

    from cafaxc.engines.casadi_engine import symbolic_rhs

    f = symbolic_rhs("millard2012", M.MillardParameters())
    x = ca.MX.sym("x", 2)
    jac = ca.Function("j", [x], [ca.jacobian(f(x, 0.7, 0.3, 0.1), x)])
    x0 = np.array([0.5, 0.098])
    exact = np.asarray(jac(x0))
    for j, h in ((0, 1e-6), (1, 1e-8)):
        dx = np.zeros(2)
        dx[j] = h
        fd = (np.asarray(f(x0 + dx, 0.7, 0.3, 0.1)) - np.asarray(f(x0 - dx, 0.7, 0.3, 0.1))).ravel() / (2 * h)
        assert np.allclose(exact[:, j], fd, rtol=1e-5, atol=1e-6)


def test_tetanus_numba_and_scipy_agree():
    params = M.MillardParameters()
    kw = dict(duration=0.3, dt=0.002)
    a = cafaxc.simulate("millard2012", params, cafaxc.Step(start=0.05), 90.0, rtol=1e-8, atol=1e-12, **kw)
    b = cafaxc.simulate("millard2012", params, cafaxc.Step(start=0.05), 90.0, engine="scipy", **kw)
    assert a.F_se[-1] > 0.9 * params.f_max  # near optimal length, full activation
    assert np.allclose(a.F_se, b.F_se, rtol=1e-5, atol=1e-6 * params.f_max)
    assert a["a"][0] == pytest.approx(params.min_activation)  # at rest: excitation 0 clamped to a_min


def test_initial_state_is_in_equilibrium():
    """Isometric start: the fibre does not move; the fibre force along the tendon equals the tendon force."""
    params = M.MillardParameters(pennation=0.2)
    model = cafaxc.get_model("millard2012")
    from cafaxc.settings import DEFAULT_SETTINGS

    p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    for u, l_mt in ((0.01, 0.3), (0.5, 0.31), (1.0, 0.29)):
        a, l_m = model.rest_state(params, p, l_mt, DEFAULT_SETTINGS, 0.0, u)
        assert a == pytest.approx(max(u, params.min_activation))
        _, dl = M.millard_rhs(np.array([a, l_m]), p, u, l_mt, 0.0)
        assert abs(dl) < 1e-9 * params.l_opt * params.v_max
        f_se, f_pe, f_ce = M.millard_forces(np.array([a, l_m]), p, l_mt)
        cos_a = float(M.millard_cosine(l_m, p))
        f_l, _ = M.curve_value(p, M.AFL, 5, l_m / params.l_opt)
        assert f_ce == pytest.approx(params.f_max * a * f_l, rel=1e-8)  # isometric: f_V(0) = 1, no damping force
        assert f_se == pytest.approx((f_pe + f_ce) * cos_a, rel=1e-12)


def test_stiff_tendon_approaches_the_rigid_tendon():
    """ignore_tendon_compliance: the fibre follows the path (v = v_MT cos α). A compliant tendon made stiffer
    (smaller strain at F_max) gives forces that approach the rigid tendon's, during a tetanus with a shortening
    and a lengthening ramp (the rigid force needs v_MT: `MuscleClass.velocity_forces`)."""
    path = cafaxc.Ramp(velocity=-0.1, hold=0.1, duration=0.05)
    back = cafaxc.Ramp(velocity=0.1, hold=0.1, duration=0.05)
    kw = dict(duration=0.2, dt=0.002, rtol=1e-8, atol=1e-12)
    for ramp in (path, back):
        rigid = cafaxc.simulate("millard2012", M.MillardParameters(rigid_tendon=True), cafaxc.Step(start=0.01), ramp,
                                **kw)
        assert rigid["l_ce"][-1] == pytest.approx(0.1 + ramp.velocity * ramp.duration, rel=1e-6)
        errors = []
        for strain in (0.049, 0.01, 0.002, 0.0004):
            compliant = cafaxc.simulate("millard2012", M.MillardParameters(tfl_strain_at_one_norm_force=strain),
                                        cafaxc.Step(start=0.01), ramp, **kw)
            # a rigid tendon's force jumps with v_MT at the ramp's corners; a compliant one needs a moment there
            away = (rigid.t > 0.05) & (np.abs(rigid.t - 0.1) > 0.005) & (np.abs(rigid.t - 0.15) > 0.005)
            errors.append(np.max(np.abs(compliant.F_se - rigid.F_se)[away]))
        assert np.all(np.diff(errors) < 0), errors
        assert errors[-1] < 0.01 * 1000.0, errors  # within 1 % of F_max


def test_bad_input_is_one_sentence():
    with pytest.raises(ParameterError, match="Millard parameter 'f_max' must be positive"):
        M.MillardParameters(f_max=-1.0)
    with pytest.raises(ParameterError, match="runs MillardParameters parameter sets"):
        cafaxc.simulate("millard2012", "human-quadriceps")
    with pytest.raises(ParameterError, match="not on a moving Segment"):
        cafaxc.simulate("millard2012", M.MillardParameters(), mtu=cafaxc.Segment())
    with pytest.raises(ParameterError, match="not supported by MillardParameters"):
        cafaxc.simulate("millard2012", M.MillardParameters(), options=cafaxc.ModelOptions(no_tendon=True))
    with pytest.raises(ParameterError, match="unknown Millard parameter 'nope'"):
        M.MillardParameters().replace(nope=1.0)


@needs_data
def test_import_reads_the_classes_properties():
    from cafaxc.opensim import import_model

    rajagopal = import_model(DATA / "opensim" / "rajagopal2016" / "Rajagopal2016.osim", muscles=["soleus_r"])
    soleus = rajagopal.native["soleus_r"]
    assert isinstance(soleus, M.MillardParameters)
    assert (soleus.afl_min_norm_active_fiber_length, soleus.afl_transition_norm_fiber_length,
            soleus.afl_max_norm_active_fiber_length, soleus.afl_shallow_ascending_slope) == (0.25, 0.77, 1.9, 0.75)
    assert soleus.f_max == pytest.approx(6194.8426229508204) and soleus.pennation == pytest.approx(0.38142888)
    gait = import_model(GAIT / "subject01.osim")
    assert len(gait.native) == 18 and gait.native["vasti_r"].afl_minimum_value == 0.0


@needs_data
@needs_opensim
def test_walk_matches_opensims_forward_simulation():
    """The 18 Millard muscles of the shared walk, driven by CMC's excitations on OpenSim's path lengths, reproduce
    OpenSim's own forward simulation of the same muscles (coordinates and excitations prescribed): goal median
    R² ≥ 0.99 and worst ≥ 0.95 (measured: median 0.99999, worst 0.9998, RMS ≤ 2.2 N)."""
    from cafaxc.analysis.timing import compare_traces
    from cafaxc.opensim import run
    from cafaxc.opensim.forward import opensim_forward

    files = {k: GAIT / v for k, v in (("osim", "subject01.osim"), ("q", "walk_subject_Kinematics_q.sto"),
                                      ("u", "walk_subject_controls.sto"),
                                      ("l", "walk_subject_MuscleAnalysis_Length.sto"))}
    ours = run(files["osim"], None, files["u"], "opensim", lengths=files["l"])
    assert ours.model_kind == "opensim" and all(isinstance(p, M.MillardParameters) for p in ours.params.values())
    fwd = opensim_forward(files["osim"], files["q"], files["u"])
    cmp = {m: compare_traces(fwd.t, fwd.forces[m], ours.time, ours.forces()[m]) for m in ours.muscles}
    r2 = np.array([c.r2 for c in cmp.values()])
    assert np.median(r2) >= 0.99 and r2.min() >= 0.95, {m: round(c.r2, 5) for m, c in cmp.items()}
    assert max(c.rms_difference for c in cmp.values()) < 5.0  # N


@needs_data
def test_cli_runs_each_muscle_with_its_own_class(tmp_path):
    from cafaxc.cli import main
    from cafaxc.opensim import read_storage

    out = tmp_path / "forces.sto"
    assert main(["opensim", "run", "--osim", str(GAIT / "subject01.osim"), "--excitations",
                 str(GAIT / "walk_subject_controls.sto"), "--lengths", str(GAIT / "walk_subject_MuscleAnalysis_Length.sto"),
                 "--model", "opensim", "--muscles", "vasti_r,soleus_r", "--start", "0.5", "--end", "0.6",
                 "--out", str(out)]) == 0
    s = read_storage(out)
    assert s.labels == ("vasti_r", "soleus_r")
    from cafaxc.opensim import run

    same = run(GAIT / "subject01.osim", None, GAIT / "walk_subject_controls.sto", "millard2012",
               muscles=["vasti_r", "soleus_r"], start=0.5, end=0.6,
               lengths=GAIT / "walk_subject_MuscleAnalysis_Length.sto")
    for j, m in enumerate(s.labels):
        assert np.allclose(s.data[:, j], same.forces()[m], rtol=1e-6, atol=1e-6)  # the file's printed digits
    assert np.all(s.data >= 0) and s.data[:, 1].min() > 10.0


def test_batch_and_members_equal_serial_runs():
    """simulate_batch (parameter sets) and simulate_members give each member's simulate() result bitwise."""
    params = [M.MillardParameters(), M.MillardParameters(fiber_damping=0.2, pennation=0.2),
              M.MillardParameters(rigid_tendon=True)]
    path = cafaxc.Ramp(velocity=0.05, hold=0.05, duration=0.1)
    kw = dict(duration=0.2, dt=0.005)
    serial = [cafaxc.simulate("millard2012", p, cafaxc.Step(start=0.02), path, **kw) for p in params]
    batch = cafaxc.simulate_batch("millard2012", params[0], cafaxc.Step(start=0.02), path, param_sets=params, **kw)
    members = cafaxc.simulate_members("millard2012", [(p, cafaxc.Step(start=0.02), path) for p in params], **kw)
    varied = cafaxc.simulate_batch("millard2012", params[0], cafaxc.Step(start=0.02), path,
                                   vary={"fiber_damping": [0.1, 0.2]}, **kw)
    for i, s in enumerate(serial):
        assert np.array_equal(batch[i].F_se, s.F_se) and np.array_equal(members[i].F_se, s.F_se)
        assert np.array_equal(members[i]["l_ce"], s["l_ce"])
    assert np.array_equal(varied[0].F_se, serial[0].F_se)
    assert not np.array_equal(varied[1].F_se, serial[0].F_se)
