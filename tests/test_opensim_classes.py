"""OpenSim's Thelen2003Muscle and DeGrooteFregly2016Muscle as cafaxc models (issue 16 items 1-2): the shared walk's
muscles replaced by each class (OpenSim itself makes the model), OpenSim's forward simulation of it, and parity of
cafaxc's models of these classes with it."""
import math

import numpy as np
import pytest

from cafaxc.opensim.osim import muscle_elements, _parse
from test_opensim_compare import GAIT, _opensim_importable, needs_data

needs_opensim = pytest.mark.skipif(not _opensim_importable(), reason="the opensim package (cafaxc[opensim]) is not installed")


def _properties(path):
    _, model = _parse(path)
    out = {}
    for name, cls, e in muscle_elements(model):
        out[name] = (cls, {child.tag: child.text for child in e if child.text and child.text.strip()
                           and not len(child)})
    return out


@needs_data
@needs_opensim
@pytest.mark.parametrize("muscle_class", ["Thelen2003Muscle", "DeGrooteFregly2016Muscle"])
def test_replaced_walk_model_keeps_each_muscles_numbers(muscle_class, tmp_path, monkeypatch):
    from cafaxc.opensim.forward import replace_muscles

    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path))
    path = replace_muscles(GAIT / "subject01.osim", muscle_class)
    assert path.parent == tmp_path / "opensim-replaced" and replace_muscles(GAIT / "subject01.osim", muscle_class) == path
    before, after = _properties(GAIT / "subject01.osim"), _properties(path)
    assert list(after) == list(before) and len(after) == 18
    for name, (cls, props) in after.items():
        assert cls == muscle_class
        for prop in ("max_isometric_force", "optimal_fiber_length", "tendon_slack_length",
                     "pennation_angle_at_optimal", "max_contraction_velocity", "activation_time_constant",
                     "deactivation_time_constant"):
            assert float(props[prop]) == float(before[name][1][prop]), (name, prop)
        strain = "FmaxTendonStrain" if muscle_class == "Thelen2003Muscle" else "tendon_strain_at_one_norm_force"
        assert float(props[strain]) == 0.049  # the Millard tendon's strain at F_max (its default)


def test_replace_muscles_refuses_bad_input(tmp_path):
    from cafaxc.opensim.forward import replace_muscles
    from cafaxc.parameters import ParameterError

    with pytest.raises(ParameterError, match="osim file .* does not exist"):
        replace_muscles(tmp_path / "none.osim", "Thelen2003Muscle")
    model = tmp_path / "m.osim"
    model.write_text("<OpenSimDocument/>")
    with pytest.raises(ParameterError, match="'muscle_class' must be one of"):
        replace_muscles(model, "Hill")


# ---- the models: defaults, engines, OpenSim's forward simulation --------------------------------------------

import json  # noqa: E402
from pathlib import Path  # noqa: E402

import cafaxc  # noqa: E402
from cafaxc.models.degroote import DeGrooteParameters  # noqa: E402
from cafaxc.models.thelen import ThelenParameters  # noqa: E402
from cafaxc.opensim.degroote import PROPERTIES as DEGROOTE_PROPERTIES, FLAGS as DEGROOTE_FLAGS  # noqa: E402
from cafaxc.opensim.thelen import PROPERTIES as THELEN_PROPERTIES  # noqa: E402
from cafaxc.parameters import ParameterError  # noqa: E402

CURVES = {cls: sets["varied"]["states"] for cls, sets in json.loads(
    (Path(__file__).parent / "data" / "opensim_curves.json").read_text(encoding="utf-8"))["classes"].items()
    if "varied" in sets}
PENNATE_THELEN = ThelenParameters(name="pennate", f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.25,
                                  max_tendon_strain=0.035, af=0.3, flen=1.6, fv_extrapolation_threshold=0.9)
PENNATE_DEGROOTE = DeGrooteParameters(name="pennate", f_max=1500.0, l_opt=0.09, se_slack=0.25, pennation=0.25,
                                      tendon_strain=0.04, width_scale=1.3, fiber_damping=0.05)
PARAMETER_SETS = {
    "thelen2003": [ThelenParameters(), PENNATE_THELEN],
    "degroote2016": [DeGrooteParameters(), PENNATE_DEGROOTE, PENNATE_DEGROOTE.replace(rigid_tendon=True),
                     PENNATE_DEGROOTE.replace(ignore_passive=True, smoothing=10.0)],
}


@pytest.mark.parametrize("cls, parameters, properties", [
    ("Thelen2003Muscle", ThelenParameters(), THELEN_PROPERTIES),
    ("DeGrooteFregly2016Muscle", DeGrooteParameters(), {**DEGROOTE_PROPERTIES, **DEGROOTE_FLAGS}),
])
def test_parameter_defaults_are_opensims(cls, parameters, properties):
    opensim = CURVES[cls]["defaults"]
    for prop, name in properties.items():
        assert getattr(parameters, name) == opensim[prop], (cls, prop)


def _random_state(params, rng):
    l_m = params.l_opt * rng.uniform(0.6, 1.4)
    l_mt = params.se_slack * (1.0 + rng.uniform(-0.01, 0.05)) + l_m * math.cos(params.pennation)
    return np.array([rng.uniform(0.02, 1.0), l_m]), rng.uniform(0.0, 1.0), l_mt, rng.uniform(-0.5, 0.5)


@pytest.mark.parametrize("name", ["thelen2003", "degroote2016"])
def test_numba_and_casadi_right_hand_sides_agree_at_random_states(name):
    from cafaxc.engines.casadi_engine import evaluate, symbolic_rhs
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import KernelInputs

    model = cafaxc.get_model(name)
    numba_rhs = entries(model, False).evaluate
    rng = np.random.default_rng(16)
    for params in PARAMETER_SETS[name]:
        f = symbolic_rhs(model, params)
        p = model.pack(params, cafaxc.ModelOptions(), cafaxc.NumericalSettings())
        for _ in range(40):
            x, u, l_mt, v_mt = _random_state(params, rng)
            inp = KernelInputs.constant(u, l_mt, v_mt)
            a = numba_rhs(0.0, x, p, inp)
            b = evaluate(f, x, u, l_mt, v_mt)
            python = np.array([float(v) for v in model.rhs(x, p, u, l_mt, v_mt)])
            assert np.all(np.isfinite(a))
            assert np.all(np.abs(a - b) <= 1e-12 * np.maximum(np.abs(a), 1e-300) + 1e-300), (params.name, x, a, b)
            assert np.all(np.abs(a - python) <= 1e-12 * np.maximum(np.abs(a), 1e-300) + 1e-300)


def _casadi_tetanus(model, params, l_mt, x0, t_out):
    import casadi

    from cafaxc.engines.casadi_engine import symbolic_rhs

    f = symbolic_rhs(model, params)
    x = casadi.SX.sym("x", model.n_states)
    integrator = casadi.integrator("tetanus", "cvodes", {"x": x, "ode": f(x, 1.0, l_mt, 0.0)}, 0.0, list(t_out[1:]),
                                   {"reltol": 1e-11, "abstol": 1e-13})
    xs = np.asarray(integrator(x0=x0)["xf"]).T
    return np.vstack([x0, xs])


@pytest.mark.parametrize("name", ["thelen2003", "degroote2016"])
def test_numba_scipy_and_casadi_tetanus_agree(name):
    # an isometric tetanus from rest at the MTU length of the 90-degree reference angle (the fibre near ℓ_opt)
    model = cafaxc.get_model(name)
    for params in PARAMETER_SETS[name][:2]:
        t_out = np.linspace(0.0, 0.3, 61)
        runs = {engine: cafaxc.simulate(model, params, 1.0, 90.0, t_out=t_out, engine=engine, rtol=1e-10, atol=1e-12)
                for engine in ("numba", "scipy")}
        numba, scipy = runs["numba"], runs["scipy"]
        x0 = np.array([numba["a"][0], numba["l_ce"][0]])
        casadi_states = _casadi_tetanus(model, params, float(numba.l_mt[0]), x0, t_out)
        assert numba.F_se[-1] > 0.5 * params.f_max  # it did contract
        assert np.max(np.abs(numba.F_se - scipy.F_se)) <= 1e-6 * params.f_max
        assert np.max(np.abs(numba["l_ce"] - casadi_states[:, 1])) <= 1e-8 * params.l_opt
        assert np.max(np.abs(numba["a"] - casadi_states[:, 0])) <= 1e-8


@pytest.mark.parametrize("cls, bad, message", [
    (ThelenParameters, {"flen": 1.0}, "'flen' must exceed 1"),
    (ThelenParameters, {"fv_extrapolation_threshold": 0.5}, "'fv_extrapolation_threshold' must lie in"),
    (ThelenParameters, {"min_activation": 0.0}, "'min_activation' must lie in"),
    (ThelenParameters, {"max_tendon_strain": float("nan")}, "'max_tendon_strain' must be a finite number"),
    (DeGrooteParameters, {"tendon_strain": -0.01}, "'tendon_strain' must be positive"),
    (DeGrooteParameters, {"rigid_tendon": 1}, "'rigid_tendon' must be True or False"),
    (DeGrooteParameters, {"pennation": 1.6}, "'pennation' must lie in"),
])
def test_bad_parameters_are_one_sentence(cls, bad, message):
    with pytest.raises(ParameterError, match=message):
        cls(**bad)
    with pytest.raises(ParameterError, match="unknown"):
        cls().replace(shape=1.0)


def test_class_models_refuse_muscle_parameters():
    with pytest.raises(ParameterError, match="runs ThelenParameters parameter sets"):
        cafaxc.simulate("thelen2003", "human-quadriceps", 1.0, 90.0)


def test_reader_takes_the_xml_properties_and_refuses_what_it_cannot_run(tmp_path):
    from cafaxc.opensim import import_model

    element = """<DeGrooteFregly2016Muscle name="m"><max_isometric_force>800</max_isometric_force>
        <fiber_damping>0.02</fiber_damping><ignore_tendon_compliance>true</ignore_tendon_compliance>{extra}
        </DeGrooteFregly2016Muscle><Thelen2003Muscle name="t"><Flen>1.8</Flen><FmaxTendonStrain>0.033
        </FmaxTendonStrain></Thelen2003Muscle>"""
    document = "<OpenSimDocument><Model><ForceSet><objects>{}</objects></ForceSet></Model></OpenSimDocument>"
    path = tmp_path / "m.osim"
    path.write_text(document.format(element.format(extra="")))
    native = import_model(path).native
    assert native["m"] == DeGrooteParameters(name="m", f_max=800.0, fiber_damping=0.02, rigid_tendon=True)
    assert native["t"] == ThelenParameters(name="t", flen=1.8, max_tendon_strain=0.033)
    path.write_text(document.format(element.format(extra="<ignore_activation_dynamics>true</ignore_activation_dynamics>")))
    with pytest.raises(ParameterError, match="ignore_activation_dynamics is not supported"):
        import_model(path)
    path.write_text(document.format(element.format(extra="<tendon_compliance_dynamics_mode>mixed</tendon_compliance_dynamics_mode>")))
    with pytest.raises(cafaxc.data.DataError, match="must be explicit or implicit"):
        import_model(path)
    path.write_text(document.format(element.format(extra="")).replace("<Flen>", "<ignore_tendon_compliance>true"
                                                                      "</ignore_tendon_compliance><Flen>"))
    with pytest.raises(ParameterError, match="'t' .*ignore_tendon_compliance is not implemented by Thelen2003Muscle"):
        import_model(path)


@pytest.fixture(scope="module")
def replaced_walks(tmp_path_factory):
    """class -> (replaced model, OpenSim's forward simulation of it over the whole walk), cached for this module."""
    from cafaxc.opensim.forward import opensim_forward, replace_muscles

    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("CAFAXC_CACHE", str(tmp_path_factory.mktemp("opensim-cache")))
        out = {}
        for cls in ("Thelen2003Muscle", "DeGrooteFregly2016Muscle"):
            path = replace_muscles(GAIT / "subject01.osim", cls)
            out[cls] = path, opensim_forward(path, GAIT / "walk_subject_Kinematics_q.sto",
                                             GAIT / "walk_subject_controls.sto")
        yield out


@needs_data
@needs_opensim
@pytest.mark.parametrize("cls", ["Thelen2003Muscle", "DeGrooteFregly2016Muscle"])
def test_each_class_reproduces_opensims_forward_simulation_of_the_walk(cls, replaced_walks):
    """The 18 walk muscles replaced by the class (OpenSim makes the model), OpenSim's forward simulation of it on
    CMC's excitations (coordinates prescribed, 0.03–2.494 s), and cafaxc's model of the class (``model_kind=
    "opensim"``) on the same excitations and the MuscleAnalysis path lengths. Goal (issue 16): median R² ≥ 0.99,
    worst ≥ 0.95 for tendon force. Measured: Thelen median 0.9999997, worst 0.999998 (gastroc_r, RMS 0.5 N);
    DeGroote median 0.999999, worst 0.99997 (gastroc_l, RMS 2.4 N of 1.7 kN). Also asserted: every muscle's RMS
    difference within 0.5 % of its peak force, and its first value within 0.5 N of OpenSim's (the equilibrium)."""
    from cafaxc.analysis.timing import compare_traces
    from cafaxc.opensim import run

    path, reference = replaced_walks[cls]
    result = run(path, excitations=GAIT / "walk_subject_controls.sto",
                 lengths=GAIT / "walk_subject_MuscleAnalysis_Length.sto", model_kind="opensim")
    model = "thelen2003" if cls == "Thelen2003Muscle" else "degroote2016"
    assert {r.model for r in result.results.values()} == {model}
    r2 = {}
    for muscle, force in result.forces().items():
        c = compare_traces(reference.t, reference.forces[muscle], result.time, force)
        r2[muscle] = c.r2
        assert c.rms_difference <= 0.005 * reference.forces[muscle].max(), muscle
        assert abs(force[0] - reference.forces[muscle][0]) <= 0.5, muscle
    assert len(r2) == 18
    assert np.median(list(r2.values())) >= 0.99 and min(r2.values()) >= 0.95, r2
    assert min(r2.values()) >= 0.9999, r2  # what it reaches today (see above): a regression shows


def test_rigid_degroote_forces_are_opensims_with_the_path_velocity():
    # OpenSim's rigid-tendon DeGroote (ignore_tendon_compliance, fiber_damping 0.05) at set (a, ℓ_MT, v_MT): the
    # model's velocity forces give OpenSim's tendon force; a simulated ramp tabulates them with the ramp's v_MT
    from cafaxc.models import degroote

    props = CURVES["DeGrooteFregly2016Muscle"]["properties"]
    params = DeGrooteParameters(f_max=props["max_isometric_force"], l_opt=props["optimal_fiber_length"],
                                se_slack=props["tendon_slack_length"], pennation=props["pennation_angle_at_optimal"],
                                v_max=props["max_contraction_velocity"], tendon_strain=props["tendon_strain_at_one_norm_force"],
                                passive_strain=props["passive_fiber_strain_at_one_norm_force"],
                                width_scale=props["active_force_width_scale"], fiber_damping=props["fiber_damping"],
                                rigid_tendon=True)
    p = degroote.pack(params, cafaxc.ModelOptions(), cafaxc.NumericalSettings())
    for a, l_mt, v_mt, l_m, v_m, force in CURVES["DeGrooteFregly2016Muscle"]["rigid_tendon_force"]:
        f_t, _, _ = degroote.degroote_velocity_forces(np.array([a, 0.0]), p, l_mt, v_mt)
        assert f_t == pytest.approx(force, rel=1e-12)
    ramp = cafaxc.Ramp(velocity=-0.1, hold=0.05, duration=0.1)
    r = cafaxc.simulate("degroote2016", params, 1.0, ramp, duration=0.2, dt=0.001)
    moving = np.flatnonzero((r.t > 0.06) & (r.t < 0.14))  # the ramp moves at -0.1 m/s from 0.05 to 0.15 s
    expected = [degroote.degroote_velocity_forces(np.array([r["a"][i], r["l_ce"][i]]), p, r.l_mt[i], -0.1)[0]
                for i in moving]
    assert moving.size > 50 and np.allclose(r.F_se[moving], expected, rtol=1e-12)
    at_rest = [degroote.degroote_forces(np.array([r["a"][i], r["l_ce"][i]]), p, r.l_mt[i])[0] for i in moving]
    assert not np.allclose(r.F_se[moving], at_rest, rtol=1e-3)  # the velocity matters (damping, force-velocity)


def test_cli_runs_each_muscle_with_its_own_class(tmp_path, capsys):
    # a Thelen and a DeGroote muscle in one file: 'cafaxc opensim run --model opensim' runs each with its class's
    # model and writes what run(..., model_kind="opensim") returns
    from cafaxc.cli import main
    from cafaxc.opensim import read_storage, run
    from cafaxc.opensim.storage import write_storage
    from test_opensim_import import THELEN

    model = tmp_path / "m.osim"
    model.write_text(THELEN)
    t = np.linspace(0.0, 0.4, 81)
    u = write_storage(tmp_path / "u.sto", t, {"m1": 0.05 + 0.5 * (t > 0.1), "m2": 0.05 + 0.4 * (t > 0.2)})
    lengths = write_storage(tmp_path / "l.sto", t, {"m1": 0.33 + 0.01 * np.sin(8 * t), "m2": 0.30 + 0.005 * t})
    out = tmp_path / "forces.sto"
    assert main(["opensim", "run", "--osim", str(model), "--excitations", str(u), "--lengths", str(lengths),
                 "--model", "opensim", "--out", str(out)]) == 0
    written = read_storage(out)
    expected = run(model, None, u, "opensim", lengths=lengths)
    assert {r.model for r in expected.results.values()} == {"thelen2003", "degroote2016"}
    assert written.labels == ("m1", "m2")
    for j, m in enumerate(written.labels):
        assert np.allclose(written.data[:, j], expected.forces()[m], rtol=1e-9, atol=1e-9)
    assert expected.forces()["m1"].max() > 100.0 and expected.forces()["m2"].max() > 50.0  # they contracted


@pytest.mark.parametrize("name", ["thelen2003", "degroote2016"])
def test_maximal_stimulation_holds_the_activation(name):
    model = cafaxc.get_model(name)
    params = PARAMETER_SETS[name][1]
    # frozen at its initial value: the equilibrium at the first excitation (a run from rest would hold a_min)
    r = cafaxc.simulate(model, params, 1.0, 90.0, duration=0.2, options=cafaxc.ModelOptions(maximal=True),
                        initial="excitation")
    assert np.all(r["a"] == 1.0) and r.F_se[-1] > 0.5 * params.f_max
    rest = cafaxc.simulate(model, params, 1.0, 90.0, duration=0.2, options=cafaxc.ModelOptions(maximal=True))
    assert np.all(rest["a"] == rest["a"][0]) and rest["a"][0] < 0.02
    with pytest.raises(ParameterError, match="not supported"):
        cafaxc.simulate(model, params, 1.0, 90.0, duration=0.2, options=cafaxc.ModelOptions(switch_width=0.01))


def _varied_parameters(cls):
    """The cafaxc parameter set of the table's non-default ("varied") OpenSim muscle."""
    from cafaxc.opensim.degroote import PROPERTIES as DP
    from cafaxc.opensim.thelen import PROPERTIES as TP

    props = CURVES[cls]["properties"]
    table, parameter_type = (TP, ThelenParameters) if cls == "Thelen2003Muscle" else (DP, DeGrooteParameters)
    return parameter_type(**{name: props[prop] for prop, name in table.items() if prop in props})


@pytest.mark.parametrize("cls, model", [("Thelen2003Muscle", "thelen2003"), ("DeGrooteFregly2016Muscle", "degroote2016")])
def test_forward_simulation_with_non_default_properties_is_opensims(cls, model):
    # OpenSim's Manager (accuracy 1e-9) on a one-muscle model with every class property changed from its default,
    # a sinusoidal path (±12 mm at 2.5 Hz) and excitation ramps up to 1, down to 0.02 and back to 0.6; cafaxc on
    # the same path (a cubic spline through it every 0.5 ms) and excitation, from its own equilibrium at the first
    # excitation (initial="excitation", as OpenSim starts).
    # Measured, largest difference after the first 20 ms: 3.6e-4 N (Thelen) and 3.1e-6 N (DeGroote) of ~1.1 kN,
    # fibre length 1.2e-9 m and 1.5e-11 m. At t = 0 DeGroote's equilibrium is OpenSim's (9e-13 m); Thelen's differs
    # by 0.9 µm (0.085 N of 135 N): OpenSim's initial estimate gives the tendon 0.34 % of the path's speed, the
    # stiffness share here 0.12 % — a start-up difference that has decayed below 1e-3 N within 20 ms.
    forward = CURVES[cls]["forward"]
    params = _varied_parameters(cls)
    path = forward["path"]
    t = np.arange(0.0, 0.5 + 1e-12, 5e-4)
    mtu = cafaxc.LengthTrajectory(t, path["offset"] + path["amplitude"] * np.sin(path["omega"] * t))
    times, values = np.array(forward["excitation"]).T
    rows = np.array(forward["rows"])
    r = cafaxc.simulate(model, params, cafaxc.Sampled(times, values, kind="linear"), mtu, t_out=rows[:, 0],
                        rtol=1e-10, atol=1e-12, initial="excitation")  # OpenSim's start
    assert rows[:, 1].max() > 0.5 * params.f_max and rows.shape[0] > 100
    later = rows[:, 0] > 0.02
    assert np.max(np.abs(r.F_se - rows[:, 1])[later]) <= 1e-3
    assert np.max(np.abs(r["l_ce"] - rows[:, 2])[later]) <= 1e-8
    assert abs(r.F_se[0] - rows[0, 1]) <= (1e-3 if cls == "Thelen2003Muscle" else 1e-5) * rows[0, 1]


def test_thelen_compiled_rest_state_is_the_root_scipy_finds():
    # the compiled rest (what simulate runs) against SciPy's Brent on the same residual, evaluated in Python
    from scipy.optimize import brentq

    from cafaxc.engines.compiled import rest_entry
    from cafaxc.models import thelen

    model = cafaxc.get_model("thelen2003")
    rng = np.random.default_rng(3)
    for params in PARAMETER_SETS["thelen2003"]:
        p = model.pack(params, cafaxc.ModelOptions(), cafaxc.NumericalSettings())
        for _ in range(10):
            l_mt = params.se_slack * (1.0 + rng.uniform(0.0, 0.04)) + params.l_opt * rng.uniform(0.7, 1.3)
            v_mt, u = rng.uniform(-0.5, 0.5), rng.uniform(0.02, 1.0)
            a, l_m = rest_entry(model)(p, l_mt, v_mt, u)
            lo = max(params.min_fibre_length, 1e-6 * params.l_opt)
            slack = math.hypot(l_mt - params.se_slack, params.pennation_height)
            root = brentq(lambda x: float(thelen.thelen_share_residual(x, u, l_mt, v_mt, p)), lo, slack, xtol=1e-15)
            assert a == u and l_m == pytest.approx(root, rel=1e-13, abs=1e-15)
            assert model.muscle_class.rest_state(params, p, l_mt, v_mt, u, None)[1] == pytest.approx(l_m, rel=1e-14)
