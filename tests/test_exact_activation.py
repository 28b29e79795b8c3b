"""Exact excitation-driven activation inside segments of constant excitation (engines/dopri.py, ``driven``).

References: SciPy's DOP853 on the same equations at rtol 1e-11 (an independent integrator that integrates every
state), the engine before the exact treatment (``tests/data/integrated_activation_reference.npz``, written by
``make_integrated_activation_reference.py`` from commit ebc0a96) and the closed forms of docs/model.md §3.2.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import cafaxc
from cafaxc.engines.compiled import constant_on
from cafaxc.simulation import prepare
from pulse_reference import pulse_calcium_and_facilitation

HERE = Path(__file__).parent / "data"
sys.path.insert(0, str(HERE))
try:
    from make_integrated_activation_reference import CONSTANT, run_all
finally:
    sys.path.pop(0)


@pytest.fixture(scope="module")
def reference():
    return np.load(HERE / "integrated_activation_reference.npz")


def test_runs_whose_excitation_varies_inside_a_segment_are_bit_for_bit_unchanged(reference):
    # cubic and linear samples (the shape of OpenSim CMC controls), the smooth τ switch, through simulate,
    # simulate_batch, simulate_members and a moving segment: the state is integrated exactly as before
    new = run_all()
    assert set(new) == {k for k in reference.files if not k.startswith("tight__")}
    for key, value in new.items():
        assert np.array_equal(reference[key], value), key


@pytest.mark.parametrize("name", list(CONSTANT))
def test_exact_activation_agrees_with_scipy_and_with_the_integrated_engine(human, reference, name):
    model, excitation, mtu, kw = CONSTANT[name]
    scipy = cafaxc.simulate(model, human, excitation, mtu, engine="scipy", rtol=1e-11, atol=1e-13, **kw)
    tight = cafaxc.simulate(model, human, excitation, mtu, rtol=1e-10, atol=1e-12, **kw)
    for state in tight.states:
        scale = np.max(np.abs(scipy[state]))
        assert np.max(np.abs(tight[state] - scipy[state])) <= 1e-7 * scale, state
        assert np.max(np.abs(tight[state] - reference[f"tight__{name}__{state}"])) <= 1e-7 * scale, state
    assert np.max(np.abs(tight.F_se - scipy.F_se)) <= 1e-6 * np.max(scipy.F_se)


def test_exact_treatment_takes_fewer_steps_on_a_tetanus_and_a_twitch(human, reference):
    # before the exact treatment (commit ebc0a96): tetanus 102 accepted steps and 614 rhs evaluations, twitch
    # (0.5 s) 96 steps and 7 rejections, 622 evaluations; at rtol 1e-10 the counts of the reference file
    for name in ("tetanus", "twitch", "train", "segment", "hill_train"):
        model, excitation, mtu, kw = CONSTANT[name]
        tight = cafaxc.simulate(model, human, excitation, mtu, rtol=1e-10, atol=1e-12, **kw)
        assert tight.stats["steps"] < int(reference[f"tight__{name}__steps"]), name
    tetanus = cafaxc.simulate("cafaxc", human, cafaxc.Step())
    twitch = cafaxc.simulate("cafaxc", human, cafaxc.Pulse(), duration=0.5)
    assert tetanus.stats["rhs_evaluations"] < 614 and tetanus.stats["steps"] < 102
    assert twitch.stats["rhs_evaluations"] < 622


def test_calcium_is_its_closed_form_at_default_tolerances(human):
    """c(t) of a pulse train from §3.2 in closed form, segment by segment, to rounding."""
    r = cafaxc.simulate("cafaxc", human, cafaxc.PulseTrain(40.0, width=0.005))
    u_min = cafaxc.NumericalSettings().u_min
    c, t0, expected = u_min, 0.0, np.empty(r.t.size)
    edges = [e for k in range(12) for e in (k / 40.0, k / 40.0 + 0.005)] + [1.0]
    for lo, hi in zip(edges[:-1], edges[1:]):
        on = round((lo * 40.0) % 1.0, 9) == 0.0
        target = 1.0 if on else u_min
        tau = human.tau_act if target > c else human.tau_deact
        rows = (r.t > lo) & (r.t <= hi)
        expected[rows] = target + (c - target) * np.exp(-(r.t[rows] - lo) / tau)
        c = target + (c - target) * math.exp(-(hi - lo) / tau)
    expected[0] = u_min
    assert np.max(np.abs(r["c"] - expected)) <= 1e-14


def test_maximal_stimulation_and_the_floor_keep_calcium_exactly(human):
    r = cafaxc.simulate("cafaxc", human, cafaxc.Pulse(), options=cafaxc.ModelOptions(maximal=True),
                        initial={"c": 0.7})
    assert np.all(r["c"] == 0.7)  # rate 0: the closed form returns the state itself
    rest = cafaxc.simulate("cafaxc", human, cafaxc.Step(start=0.2), duration=0.1,
                           settings=cafaxc.NumericalSettings(u_min=0.02), initial={"c": 0.02})
    assert np.all(rest["c"] == 0.02)  # u = 0 below the floor: c sits on u_min


def test_facilitation_after_a_twitch_matches_an_independent_solution_at_default_tolerances(human):
    """r(t) integrated here from §3.3 with the closed-form c(t): the τ switch at the peak of r (c = r) is a kink
    that the step now ends at; the engine before was off by 2e-5 there (60 rtol of the peak)."""
    p, u_min = human, cafaxc.NumericalSettings().u_min
    r = cafaxc.simulate("cafaxc", p, cafaxc.Pulse())
    _, facilitation = pulse_calcium_and_facilitation(p, u_min, r.t)
    assert np.max(np.abs(r["r"] - facilitation)) <= 3e-6 * np.max(facilitation)  # 3 rtol


def test_batch_and_members_equal_serial_runs_bitwise(human):
    taus = [0.03, 0.06, 0.09]
    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.PulseTrain(20.0), vary={"tau_fac": taus})
    for i, tau in enumerate(taus):
        serial = cafaxc.simulate("cafaxc", human.replace(tau_fac=tau), cafaxc.PulseTrain(20.0))
        assert np.array_equal(batch.F_se[i], serial.F_se) and np.array_equal(batch.states["c"][i], serial["c"])
    members = [("human-quadriceps", cafaxc.Pulse(), None), ("mouse-edl", cafaxc.Step(), None),
               ("human-quadriceps", cafaxc.PulseTrain(30.0), 60.0)]
    runs = cafaxc.simulate_members("cafaxc", members)
    for (params, excitation, mtu), run in zip(members, runs):
        serial = cafaxc.simulate("cafaxc", params, excitation, mtu)
        assert np.array_equal(run.F_se, serial.F_se) and run.stats["steps"] == serial.stats["steps"]


def test_constant_on_reads_the_piece_coefficients(human):
    step = prepare("cafaxc", human, cafaxc.PulseTrain(50.0), duration=0.1)
    breaks, coef = step.inputs.u_breaks, step.inputs.u_coefficients
    for lo, hi in zip(step.segments[:-1], step.segments[1:]):
        constant, value = constant_on(breaks, coef, lo, hi)
        assert constant and value == float(step.excitation(0.5 * (lo + hi)))
    cubic = prepare("cafaxc", human, ([0.0, 0.05, 0.1], [0.2, 0.6, 0.3]), duration=0.1)
    assert not constant_on(cubic.inputs.u_breaks, cubic.inputs.u_coefficients, 0.0, 0.1)[0]
    flat = cafaxc.Sampled((0.0, 0.02, 0.05, 0.08), (0.0, 0.5, 0.5, 0.1), kind="linear").piecewise(0.1)
    assert constant_on(flat.breaks, flat.coefficients, 0.02, 0.05) == (True, 0.5)  # the flat piece alone
    assert not constant_on(flat.breaks, flat.coefficients, 0.0, 0.05)[0]
