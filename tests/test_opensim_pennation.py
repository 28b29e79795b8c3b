"""Constant-thickness pennation stage (issue 8 item 2): zero-pennation identity and independent closed forms."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import cafaxc
from cafaxc import Ramp, simulate
from cafaxc.equations.elements import force_length, pe_force, se_force
from cafaxc.equations.pennation import pennation_cosine
from cafaxc.models.initial import fibre_equilibrium

HERE = Path(__file__).parent / "data"


def test_zero_pennation_is_bit_for_bit_the_unpennated_code():
    # The reference arrays were written by tests/data/make_pennation_reference.py from the code before the
    # pennation stage existed (same runs, same options); np.array_equal, no tolerance.
    sys.path.insert(0, str(HERE))
    try:
        from make_pennation_reference import run_all
    finally:
        sys.path.pop(0)
    ref = np.load(HERE / "pennation_zero_reference.npz")
    new = run_all()
    assert set(ref.files) == set(new)
    for key in ref.files:
        assert np.array_equal(ref[key], new[key]), key


def test_projection_closed_form():
    l_opt, alpha_opt = 0.05, 0.436
    h = l_opt * math.sin(alpha_opt)
    assert pennation_cosine(l_opt, h) == pytest.approx(math.cos(alpha_opt), rel=1e-14)
    for l_m in (0.03, 0.05, 0.08):
        # fibre length along the tendon: ℓ cos α = √(ℓ² − h²) with h constant
        assert l_m * pennation_cosine(l_m, h) == pytest.approx(math.sqrt(l_m**2 - h**2), rel=1e-14)
    assert pennation_cosine(0.9 * h, h) == pytest.approx(0.1)  # clamp at α = acos(0.1)


def test_velocity_relation_by_finite_differences():
    # d(ℓ cos α)/dt = v / cos α along ℓ(t) = ℓ0 + A sin(ωt)
    h = 0.05 * math.sin(0.3)
    l0, amp, omega = 0.05, 0.01, 7.0
    for t in (0.1, 0.4, 0.9):
        step = 1e-6
        along = [(l0 + amp * math.sin(omega * s)) * pennation_cosine(l0 + amp * math.sin(omega * s), h)
                 for s in (t - step, t + step)]
        l_m = l0 + amp * math.sin(omega * t)
        v = amp * omega * math.cos(omega * t)
        assert (along[1] - along[0]) / (2 * step) == pytest.approx(v / pennation_cosine(l_m, h), rel=1e-8)


@pytest.fixture(scope="module")
def pennate():
    return cafaxc.preset("human-quadriceps").replace(pennation=0.4)


def test_initial_equilibrium_closed_form(pennate):
    p = pennate
    h = p.l_opt * math.sin(0.4)
    l_mt = 0.33
    l_m = fibre_equilibrium(p, l_mt)
    cos_a = math.sqrt(1 - (h / l_m) ** 2)
    tendon = p.f_max * se_force((l_mt - math.sqrt(l_m**2 - h**2) - p.se_slack) / p.se_slack, p.se_toe_strain,
                                p.se_toe_force, p.se_stiffness, p.se_shape)
    fibre = pe_force(l_m, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length) + cafaxc.NumericalSettings().u_min * p.f_max * force_length(
        l_m, p.l_opt, p.fl_width)
    assert tendon == pytest.approx(fibre * cos_a, rel=1e-9)
    assert l_m != fibre_equilibrium(cafaxc.preset("human-quadriceps"), l_mt)


@pytest.mark.parametrize("model", ["dm", "cafaxc"])
def test_cross_bridge_velocity_keeps_the_pennated_equilibrium(pennate, model):
    # The compatibility velocity is derived from d/dt[F_T − (F_P + F_CE) cos α] = 0; if any pennation term were
    # wrong the residual would drift during a tetanus with the MTU shortening and lengthening. Integrated at rtol
    # 1e-8 like the unpennated test (test_models): at rtol 1e-6 a step may leave ℓ_M off by ~1e-7 m, ~0.1 N of
    # tendon force, more than the bound below (the integration error, not the equations).
    r = simulate(model, pennate, 1.0, Ramp(velocity=-0.1, hold=0.1, duration=0.1), duration=0.35, dt=0.001,
                 rtol=1e-8, atol=1e-10)
    assert r.F_se.max() > 0.5 * pennate.f_max
    assert np.max(np.abs(r.residual)) < 1e-5 * pennate.f_max
    # and the pennated muscle differs from the unpennated one
    r0 = simulate(model, "human-quadriceps", 1.0, Ramp(velocity=-0.1, hold=0.1, duration=0.1), duration=0.35)
    assert abs(r.F_se[-1] - r0.F_se[-1]) > 1.0


def test_hill_isometric_force_is_projected(pennate):
    # Isometric tetanus at full activation: v = 0 needs F_CE = F_max f_L, so F_T = (F_P + F_max f_L) cos α.
    p = pennate
    r = simulate("hill", p, 1.0, 60.0, duration=1.0, dt=0.01)
    l_m = r["l_ce"][-1]
    cos_a = math.sqrt(1 - (p.l_opt * math.sin(0.4) / l_m) ** 2)
    expected = (pe_force(l_m, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length)
                + p.f_max * force_length(l_m, p.l_opt, p.fl_width)) * cos_a
    assert r.F_se[-1] == pytest.approx(expected, rel=1e-4)


def test_huxley_pennated_equilibrium(pennate):
    p = pennate
    r = simulate("huxley", p, 1.0, Ramp(velocity=-0.05, hold=0.02, duration=0.02), duration=0.06, dt=0.001,
                 settings=cafaxc.NumericalSettings(huxley_bins=4000, huxley_range=10.0))
    assert r.F_se.max() > 0.3 * p.f_max
    assert np.max(np.abs(r.residual - r.residual[0])) < 1e-6 * p.f_max


def test_casadi_and_numba_agree_with_pennation(pennate):
    from cafaxc.engines.casadi_engine import evaluate, symbolic_rhs
    from cafaxc.models import get_model
    from cafaxc.models.layout import pack

    model = get_model("cafaxc")
    fn = symbolic_rhs(model, pennate)
    x = np.array([0.6, 0.5, 0.3, 0.2, 0.15, 0.1])
    p = pack(pennate, cafaxc.ModelOptions(), model.q1_max(pennate), cafaxc.NumericalSettings())
    direct = np.array(model.rhs(x, p, 0.8, 0.31, -0.02))
    assert np.allclose(evaluate(fn, x, 0.8, 0.31, -0.02), direct, rtol=1e-12, atol=1e-12)


def test_pennated_compatible_velocity_balances_the_force_rates():
    from cafaxc.equations.compatibility import compatible_velocity

    # normalised: k_T (ṽ_MT − ṽ/c) = c (k_P ṽ + (ψ1 + Q0 ṽ/γ)/Q1max) + F̃ ṽ dc/dλ, with dc/dλ = (1 − c²)/(λ c)
    k_se, k_pe, q0, psi1, q1max, gamma, v_mt = 20.0, 3.0, 0.2, 5.0, 0.25, 0.01, 0.1
    lam, c, fibre = 1.1, math.cos(0.35), 0.7
    k_geom = fibre * (1 - c * c) / (c * c) / lam
    v = compatible_velocity(k_se, k_pe, q0, psi1, q1max, gamma, v_mt, c, k_geom)
    lhs = k_se * (v_mt - v / c)
    rhs = c * (k_pe * v + (psi1 + q0 * v / gamma) / q1max) + fibre * v * (1 - c * c) / (lam * c)
    assert lhs == pytest.approx(rhs, rel=1e-12)
