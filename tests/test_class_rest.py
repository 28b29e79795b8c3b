"""The rest state of OpenSim's muscle classes (issue 16 follow-up): `cafaxc.simulate` starts a class model at rest like
every other model (activation at the class's resting value, the fibre in equilibrium there); the OpenSim bridge asks
for OpenSim's own start, the equilibrium at the first excitation (``initial="excitation"``)."""
import numpy as np
import pytest
from scipy.integrate import quad

import cafaxc
from cafaxc.equations.degroote import degroote_activation_rate
from cafaxc.equations.thelen import thelen_activation_rate
from cafaxc.models.degroote import DeGrooteParameters
from cafaxc.models.millard import MillardParameters, millard_activation_rate
from cafaxc.models.thelen import ThelenParameters
from cafaxc.parameters import ParameterError
from cafaxc.settings import DEFAULT_SETTINGS

U_MIN = DEFAULT_SETTINGS.u_min


def _millard_rate(params):
    p = cafaxc.get_model("millard2012").pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    return lambda a: float(millard_activation_rate(1.0, a, p))


# model, parameters, resting activation, da/dt at u = 1 (the class's own activation equation)
CLASSES = [
    ("millard2012", MillardParameters(), 0.01, _millard_rate(MillardParameters())),
    ("millard2012", MillardParameters(rigid_tendon=True), 0.01, _millard_rate(MillardParameters())),
    ("thelen2003", ThelenParameters(), 0.01, lambda a: float(thelen_activation_rate(1.0, a, 0.015, 0.05, 0.01))),
    ("degroote2016", DeGrooteParameters(), U_MIN,
     lambda a: float(degroote_activation_rate(1.0, a, 0.015, 0.06, 0.1))),
    ("degroote2016", DeGrooteParameters(rigid_tendon=True), U_MIN,
     lambda a: float(degroote_activation_rate(1.0, a, 0.015, 0.06, 0.1))),
]
IDS = [c[0] + ("-rigid" if getattr(c[1], "rigid_tendon", False) else "") for c in CLASSES]


def _crossing(t, y, level):
    """First time (s) y reaches ``level``, linearly interpolated between samples."""
    k = int(np.argmax(y >= level))
    assert k > 0 and y[k] >= level
    return t[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1])


@pytest.mark.parametrize("name, params, a_rest, rate", CLASSES, ids=IDS)
def test_step_tetanus_rises_from_rest(name, params, a_rest, rate):
    """Step() (u = 1 from t = 0): the run starts at the resting activation with the fibre in equilibrium (F at t = 0
    is the rest equilibrium's force, the fibre does not move), and the activation reaches 0.9 when the class's own
    activation equation says (quadrature of dt = da / (da/dt) from the resting activation). A rigid tendon's
    isometric force is F_max (a f_L + f_PE) cos α: its 90 % rise time is the activation's to 90 % of its range;
    a compliant tendon's force follows later (measured: Millard 81 ms vs 32.5 ms, Thelen 78 vs 48.8 ms, DeGroote
    75 vs 61 ms: the fibre shortens while the tendon stretches)."""
    model = cafaxc.get_model(name)
    run = cafaxc.simulate(name, params, cafaxc.Step(), 90.0, duration=0.4, dt=2e-4, rtol=1e-10, atol=1e-12)
    assert run["a"][0] == pytest.approx(a_rest, rel=1e-15)
    p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    l_mt = float(run.l_mt[0])
    x0 = np.array([run["a"][0], run["l_ce"][0]])
    _, fibre_speed = model.rhs(x0, p, a_rest, l_mt, 0.0)  # the excitation the rest is in equilibrium with
    assert abs(float(fibre_speed)) <= 1e-9 * params.v_max * params.l_opt
    f_rest = float(model.forces(x0, p, l_mt)[0])
    assert run.F_se[0] == f_rest and f_rest < 0.02 * params.f_max  # the resting force, far below the tetanus
    t_a90 = quad(lambda a: 1.0 / rate(a), a_rest, 0.9, epsabs=1e-13, epsrel=1e-12)[0]
    assert _crossing(run.t, run["a"], 0.9) == pytest.approx(t_a90, abs=2e-6)
    plateau = run.F_se[-1]
    assert plateau > 0.8 * params.f_max
    t_f90 = _crossing(run.t, run.F_se, f_rest + 0.9 * (plateau - f_rest))
    t_range90 = quad(lambda a: 1.0 / rate(a), a_rest, a_rest + 0.9 * (1.0 - a_rest), epsabs=1e-13, epsrel=1e-12)[0]
    if getattr(params, "rigid_tendon", False):
        assert t_f90 == pytest.approx(t_range90, abs=1e-6)
    else:
        assert t_range90 < t_f90 < 3.0 * t_range90, (t_range90, t_f90)


@pytest.mark.parametrize("name, params, a_rest, rate", CLASSES, ids=IDS)
def test_excitation_start_is_the_equilibrium_at_the_first_excitation(name, params, a_rest, rate):
    """initial="excitation": the rest state at the first excitation (OpenSim's start), bitwise; batch and members
    take the same start."""
    model = cafaxc.get_model(name)
    ramp = cafaxc.Ramp(velocity=-0.05, hold=0.05, duration=0.1)
    u = cafaxc.Sampled((0.0, 0.1, 0.2), (0.6, 1.0, 0.3), kind="linear")
    kw = dict(duration=0.2, dt=0.005)
    first = cafaxc.simulate(name, params, u, ramp, initial="excitation", **kw)
    rest = cafaxc.simulate(name, params, u, ramp, **kw)
    p = model.pack(params, cafaxc.ModelOptions(), DEFAULT_SETTINGS)
    x0 = model.rest_state(params, p, float(first.l_mt[0]), DEFAULT_SETTINGS, 0.0, 0.6)
    assert [first["a"][0], first["l_ce"][0]] == pytest.approx(x0, rel=1e-14)
    assert first["a"][0] == pytest.approx(0.6) and rest["a"][0] == pytest.approx(a_rest)
    assert first.F_se[0] > 2.0 * rest.F_se[0]
    assert cafaxc.simulate(name, params, u, ramp, initial="rest", **kw).F_se.tolist() == rest.F_se.tolist()
    members = cafaxc.simulate_members(name, [(params, u, ramp)], initial="excitation", **kw)[0]
    batch = cafaxc.simulate_batch(name, params, u, ramp, param_sets=[params], initial="excitation", **kw)[0]
    assert np.array_equal(members.F_se, first.F_se) and np.array_equal(batch.F_se, first.F_se)


def test_bad_starts_are_one_sentence():
    with pytest.raises(ParameterError, match="'initial' must be a mapping .* or one of 'rest', 'excitation'"):
        cafaxc.simulate("thelen2003", ThelenParameters(), initial="first")
    with pytest.raises(ParameterError, match="model 'cafaxc' starts at rest"):
        cafaxc.simulate("cafaxc", "human-quadriceps", initial="excitation")
    own = cafaxc.get_model("hill_own").muscle_class
    with pytest.raises(ParameterError, match="initial='excitation' is not a start of OwnCurveParameters models"):
        own.start_excitation(None, DEFAULT_SETTINGS, "excitation", 0.5)


def test_bridge_starts_each_class_at_the_first_excitation(tmp_path):
    """cafaxc.opensim.run keeps OpenSim's start: each class muscle's first state is the rest state at its first
    excitation (computed here by the class's compiled rest entry), and its forces are simulate(...,
    initial="excitation") bitwise."""
    from cafaxc.engines.compiled import rest_entry
    from cafaxc.opensim import run
    from cafaxc.opensim.storage import write_storage
    from cafaxc.opensim import import_model
    from cafaxc.opensim.excitations import excitations_from
    from cafaxc.opensim.lengths import lengths_from_storage
    from cafaxc.opensim.motion import member_inputs
    from cafaxc.simulation import prepare
    from test_opensim_import import THELEN

    model = tmp_path / "m.osim"
    model.write_text(THELEN)  # a Thelen and a DeGroote muscle
    t = np.linspace(0.0, 0.4, 81)
    u = write_storage(tmp_path / "u.sto", t, {"m1": 0.05 + 0.5 * (t > 0.1), "m2": 0.3 + 0.4 * (t > 0.2)})
    lengths = write_storage(tmp_path / "l.sto", t, {"m1": 0.33 + 0.01 * np.sin(8 * t), "m2": 0.30 + 0.005 * t})
    result = run(model, None, u, "opensim", lengths=lengths)
    imported = import_model(model)
    jobs = member_inputs(imported, ["m1", "m2"], excitations_from(u, ["m1", "m2"]),
                          lengths_from_storage(lengths, ["m1", "m2"]), 0.0, 0.4)
    t_out = result.time - result.time[0]
    for muscle, u0 in (("m1", 0.05), ("m2", 0.3)):
        name, (_, e, mtu), params = result.results[muscle].model, jobs[muscle], imported.native[muscle]
        r = result.results[muscle]
        serial = cafaxc.simulate(name, params, e, mtu, t_out=t_out, initial="excitation")
        assert np.array_equal(serial.F_se, result.forces()[muscle])
        setup = prepare(name, params, e, mtu, t_out=t_out)
        l_mt0, v_mt0 = setup.inputs.mtu_coefficients[0, :2]  # the path's first piece at t = 0
        m = cafaxc.get_model(name)
        expected = m.muscle_class.rest_state(params, setup.p, l_mt0, v_mt0, u0, DEFAULT_SETTINGS)
        if m.muscle_class.compiled_rest is not None:
            expected = list(rest_entry(m)(setup.p, l_mt0, v_mt0, u0))
        assert [r["a"][0], r["l_ce"][0]] == expected
        assert r["a"][0] == pytest.approx(u0, rel=1e-12) and setup.x0[0] != u0  # simulate's own start: at rest
