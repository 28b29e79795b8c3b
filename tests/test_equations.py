"""Element curves, kinetics and closure integrals against docs/model.md §2–§8 (analytic values, finite differences)."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from cafaxc.equations.activation import first_order_rate
from cafaxc.equations.compatibility import compatible_velocity
from cafaxc.equations.crossbridge import (
    attachment_rate, detachment_rate, dm_kinetics, dm_loss_rates, huxley_force_velocity,
)
from cafaxc.equations.elements import (
    force_length, mtu_length, pe_force, pe_stiffness, se_force, se_shape, se_stiffness, se_strain,
)
from cafaxc.equations.hill import hill_velocity
from cafaxc.models.initial import fibre_equilibrium, mtu_length_at


def test_force_length_canonical_points():
    assert force_length(0.09, 0.09, 0.56) == 1.0
    assert force_length(0.09 * 1.56, 0.09, 0.56) == pytest.approx(0.0, abs=1e-12)
    assert force_length(0.09 * 1.57, 0.09, 0.56) == 0.0
    assert force_length(0.09 * 0.43, 0.09, 0.56) == 0.0
    assert force_length(0.09 * 1.2, 0.09, 0.56) == pytest.approx(1 - 0.04 / 0.56**2, rel=1e-12)


def test_pe_reaches_fmax_at_max_length(human):
    p = human
    assert pe_force(1.6 * p.l_opt, p.l_opt, p.f_max, 1.0, 1.6) == pytest.approx(p.f_max, rel=1e-12)
    assert pe_force(0.99 * p.l_opt, p.l_opt, p.f_max, 1.0, 1.6) == 0.0
    assert p.pe_coefficient == pytest.approx(1.6389e6, rel=1e-4)


def test_se_shape_values():
    assert se_shape(0.1, 0.5, 31.0) == pytest.approx(6.187256, abs=5e-7)
    assert se_shape(0.097, 0.5, 31.0) == pytest.approx(5.999079, abs=5e-7)


def test_se_force_continuous_value_and_slope(human):
    args = (human.se_toe_strain, human.se_toe_force, human.se_stiffness, human.se_shape)
    em = human.se_toe_strain
    assert se_force(em, *args) == pytest.approx(0.5, rel=1e-12)
    assert se_force(em * (1 - 1e-12), *args) == pytest.approx(0.5, rel=1e-9)
    assert se_stiffness(em * (1 - 1e-12), *args) == pytest.approx(31.0, rel=1e-9)
    assert se_force(-0.01, *args) == 0.0
    assert se_stiffness(0.0, *args) == pytest.approx(0.064, abs=5e-4)  # slack-tendon stiffness (§16 B3)


@pytest.mark.parametrize("strain", [0.01, 0.05, 0.099, 0.101, 0.15])
def test_se_stiffness_matches_finite_difference(human, strain):
    args = (human.se_toe_strain, human.se_toe_force, human.se_stiffness, human.se_shape)
    h = 1e-7
    fd = (se_force(strain + h, *args) - se_force(strain - h, *args)) / (2 * h)
    assert se_stiffness(strain, *args) == pytest.approx(fd, rel=1e-6)


@pytest.mark.parametrize("lam", [1.01, 1.2, 1.5])
def test_pe_stiffness_matches_finite_difference(human, lam):
    p = human
    l = lam * p.l_opt
    h = 1e-8
    fd = (pe_force(l + h, p.l_opt, p.f_max, 1.0, 1.6) - pe_force(l - h, p.l_opt, p.f_max, 1.0, 1.6)) / (2 * h)
    assert pe_stiffness(l, p.l_opt, p.f_max, 1.0, 1.6) == pytest.approx(fd, rel=1e-6)


@pytest.mark.parametrize("lam", [0.9, 0.999, 1.0, 1.001, 1.01, 1.2])
def test_smoothed_pe_limits_and_stiffness(human, lam):
    """The rounded PE kink of optimal control (`ModelOptions.pe_smoothing`): (d + √(d² + w²))/2 replaces max(d, 0).
    Closed forms: at slack F = k0 w²/4 and dF/dℓ = k0 w/2; far from slack (|d| ≥ 10 w) the exact §2.2 force plus
    at most k0 w²/2 when stretched, at most k0 w⁴/(16 d²) when slack; the stiffness is the derivative of the force
    (central difference)."""
    p, width = human, 0.01
    k0, w, l = p.pe_coefficient, width * p.l_opt, lam * p.l_opt
    args = (p.l_opt, p.f_max, 1.0, 1.6, width)
    if lam == 1.0:
        assert pe_force(l, *args) == pytest.approx(k0 * w * w / 4, rel=1e-12)
        assert pe_stiffness(l, *args) == pytest.approx(k0 * w / 2, rel=1e-12)
    d = l - p.l_opt
    if d >= 10 * w:
        excess = pe_force(l, *args) - pe_force(l, p.l_opt, p.f_max, 1.0, 1.6)
        assert 0.0 < excess <= k0 * w * w * (0.5 + 1 / 1600)
    elif d <= -10 * w:
        assert 0.0 < pe_force(l, *args) <= k0 * w**4 / (16 * d * d)
    h = 1e-9
    fd = (pe_force(l + h, *args) - pe_force(l - h, *args)) / (2 * h)
    assert pe_stiffness(l, *args) == pytest.approx(fd, rel=1e-5, abs=1e-6 * k0 * w)


@pytest.mark.parametrize("force", [0.0, 0.01, 0.2, 0.4999, 0.5, 0.8, 2.0])
def test_se_inverse_round_trip(human, force):
    args = (human.se_toe_strain, human.se_toe_force, human.se_stiffness, human.se_shape)
    assert se_force(se_strain(force, *args), *args) == pytest.approx(force, abs=1e-12)


def test_mtu_length(human):
    assert mtu_length(90.0, human.l_mt0, human.moment_arm) == pytest.approx(0.262 + 0.042 * math.pi / 2, rel=1e-14)


@pytest.mark.parametrize("a,f_iso", [(1.0, 1.0), (0.5, 1.0), (0.2, 0.7)])
def test_hill_velocity_properties(human, a, f_iso):
    p = human
    args = (p.v_max, p.hill_curvature, p.hill_asymptote, p.hill_slope_factor, 1.0)
    assert hill_velocity(a, 0.0, f_iso, *args) == pytest.approx(-p.v_max * f_iso * a**0.3, rel=1e-12)
    assert hill_velocity(a, a * f_iso, f_iso, *args) == pytest.approx(0.0, abs=1e-12)
    h = 1e-7 * a
    conc = (hill_velocity(a, a * f_iso, f_iso, *args) - hill_velocity(a, a * f_iso - h, f_iso, *args)) / h
    ecc = (hill_velocity(a, a * f_iso + h, f_iso, *args) - hill_velocity(a, a * f_iso, f_iso, *args)) / h
    assert ecc == pytest.approx(conc / p.hill_slope_factor, rel=1e-5)


def test_hill_eccentric_guard(human):
    p = human
    args = (p.v_max, p.hill_curvature, p.hill_asymptote, p.hill_slope_factor)
    y_beyond = 1.6  # above the asymptote 1.5: the reference formula turns negative (§16 B1)
    assert hill_velocity(1.0, y_beyond, 1.0, *args, 0.0) < 0
    guarded = hill_velocity(1.0, y_beyond, 1.0, *args, 1.0)
    assert guarded > 10 * p.v_max  # very fast lengthening instead of shortening
    assert hill_velocity(1.0, 0.5, 0.0, *args, 1.0) == 0.0  # F_i = 0 (§16 B2)


def test_first_order_rate_switch_and_smooth_variant():
    assert first_order_rate(1.0, 0.2, 0.002, 0.05, 0.0) == pytest.approx(0.8 / 0.002)
    assert first_order_rate(0.0, 0.2, 0.002, 0.05, 0.0) == pytest.approx(-0.2 / 0.05)
    # smooth switch approaches the sharp one away from the switching point
    assert first_order_rate(1.0, 0.2, 0.002, 0.05, 1e-3) == pytest.approx(0.8 / 0.002, rel=1e-9)
    mid = first_order_rate(0.2 + 1e-9, 0.2, 0.002, 0.05, 1e-3) / 1e-9
    assert mid == pytest.approx(1 / 0.026, rel=1e-3)


def test_rate_functions():
    assert attachment_rate(0.5, 140.0) == 70.0
    assert attachment_rate(1.0, 140.0) == 140.0
    assert attachment_rate(1.0001, 140.0) == 0.0
    assert attachment_rate(0.0, 140.0) == 0.0
    assert detachment_rate(-0.1, 140.0, 1388.0, 78.0) == 1388.0
    assert detachment_rate(0.5, 140.0, 1388.0, 78.0) == 70.0
    assert detachment_rate(2.0, 140.0, 1388.0, 78.0) == pytest.approx(280.0 + 78.0)


def _huxley_numeric(v, gamma, f1, g1, g2, g3):
    """F/F0 from the closed-form steady distributions of §6.1, integrated numerically."""
    w = v / gamma
    n_iso = f1 / (f1 + g1)
    if w < 0:
        W = -w
        n01 = lambda x: n_iso * (1 - math.exp((f1 + g1) * (x * x - 1) / (2 * W)))
        n0 = n01(0.0)
        q1 = quad(lambda x: x * n01(x), 0, 1, limit=200)[0] + quad(lambda x: x * n0 * math.exp(g2 * x / W), -np.inf, 0)[0]
    else:
        n01 = lambda x: n_iso * (1 - math.exp(-(f1 + g1) * x * x / (2 * w)))
        n1 = n01(1.0)
        tail = lambda x: x * n1 * math.exp(-((g1 + g3) * (x * x - 1) - 2 * g3 * (x - 1)) / (2 * w))
        q1 = quad(lambda x: x * n01(x), 0, 1, limit=200)[0] + quad(tail, 1, np.inf, limit=200)[0]
    return q1 / (f1 / (2 * (f1 + g1)))


@pytest.mark.parametrize("v", [-6.0, -3.0, -1.0, -0.3, -0.01, 0.01, 0.3, 1.0, 3.0])
def test_huxley_force_velocity_matches_its_distribution(human, v):
    p = human
    args = (p.gamma, p.f1, p.g1, p.g2, p.g3)
    assert huxley_force_velocity(v, *args) == pytest.approx(_huxley_numeric(v, *args), rel=1e-6)


def test_huxley_force_velocity_isometric_and_continuity(human):
    args = (human.gamma, human.f1, human.g1, human.g2, human.g3)
    assert huxley_force_velocity(0.0, *args) == 1.0
    assert huxley_force_velocity(-1e-7, *args) == pytest.approx(1.0, abs=1e-5)
    assert huxley_force_velocity(1e-7, *args) == pytest.approx(1.0, abs=1e-5)


def test_q_hat_values(human, mouse):
    assert human.q_hat == pytest.approx((0.408347, 0.253310, 0.178784), abs=1e-5)
    assert mouse.q_hat == pytest.approx((0.413413, 0.254259, 0.179187), abs=1e-5)
    assert human.delta == pytest.approx(5.30047e-5, rel=1e-5)
    assert mouse.delta == pytest.approx(149.56, rel=1e-4)
    assert human.gamma == pytest.approx(0.0090909, rel=1e-4)


@pytest.mark.parametrize("k", [1e-3, 0.37, 2.5])
def test_dm_loss_rates_homogeneous_of_degree_one(human, k):
    q = (0.3, 0.15, 0.11)
    rates = (human.f1, human.g1, human.g2, human.g3)
    base = dm_loss_rates(*q, *rates)
    scaled = dm_loss_rates(*(k * x for x in q), *rates)
    assert scaled == pytest.approx(tuple(k * b for b in base), rel=1e-12)


@pytest.mark.parametrize("rho,fl", [(1.0, 1.0), (0.3, 0.8785), (1e-3, 0.5169)])
def test_dm_isometric_steady_state_is_rho_fl_qhat(human, rho, fl):
    s = human.mu + rho * (1 - human.mu)
    rates = tuple(s * r for r in (human.f1, human.g1, human.g2, human.g3))
    q = tuple(rho * fl * x for x in human.q_hat)
    psi = dm_kinetics(*q, rho * fl, *rates)
    assert max(abs(x) for x in psi) < 1e-12 * human.f1


def test_compatible_velocity_keeps_force_rate_balance():
    k_se, k_pe, q0, psi1, q1max, gamma, v_mt = 20.0, 3.0, 0.2, 5.0, 0.25, 0.01, 0.1
    v = compatible_velocity(k_se, k_pe, q0, psi1, q1max, gamma, v_mt, 1.0, 0.0)
    # normalised force rates: tendon k_se (v_mt − v) = PE k_pe v + CE (ψ1 + Q0 v/γ)/Q1max
    assert k_se * (v_mt - v) == pytest.approx(k_pe * v + (psi1 + q0 * v / gamma) / q1max, rel=1e-12)


EQUILIBRIA = [
    ("human-quadriceps", 90, 0.327973, 0.107566, 0.878524),
    ("human-quadriceps", 20, 0.276661, 0.071661, 0.867596),
    ("human-quadriceps", 80, 0.320643, 0.102454, 0.938943),
    ("human-quadriceps", 40, 0.291322, 0.086322, 0.994673),
    ("human-quadriceps", 120, 0.349965, 0.125030, 0.516908),
    ("mouse-edl", 120, 0.054439, 0.019449, 0.516908),
]


@pytest.mark.parametrize("name,angle,l_mt,l_m,fl", EQUILIBRIA)
def test_equilibrium_table(name, angle, l_mt, l_m, fl):
    import cafaxc

    p = cafaxc.preset(name)
    assert mtu_length_at(p, angle) == pytest.approx(l_mt, abs=1e-6)
    l_m0 = fibre_equilibrium(p, mtu_length_at(p, angle))
    assert l_m0 == pytest.approx(l_m, abs=1e-6)
    assert force_length(l_m0, p.l_opt, p.fl_width) == pytest.approx(fl, abs=1e-6)



def test_exp_shape_slot_is_the_exp_compiled_code_takes():
    """The parameter vector holds e^σ (layout.SE_EXP_SHAPE, math.exp in Python) so that the right-hand side and the
    forces table do not evaluate exp(σ) at every call; it is bitwise the exp numba-compiled code computes, so the
    tendon force and stiffness are bitwise those of se_force / se_stiffness, which take σ alone."""
    import numba

    import cafaxc
    from cafaxc.equations.elements import SE_SHAPE_BRACKET, se_force_given_exp, se_stiffness_given_exp
    from cafaxc.models import layout
    from cafaxc.models.catalog import CAFAXC
    from cafaxc.settings import DEFAULT_SETTINGS

    compiled_exp = numba.njit(lambda s: math.exp(s))
    shapes = np.concatenate([np.linspace(*SE_SHAPE_BRACKET, 20001),
                             np.random.default_rng(3).uniform(*SE_SHAPE_BRACKET, 20000)])
    assert all(compiled_exp(s) == math.exp(s) for s in shapes)

    @numba.njit
    def both(strain, args, e):
        a = (se_force(strain, *args), se_stiffness(strain, *args))
        b = (se_force_given_exp(strain, *args, e), se_stiffness_given_exp(strain, *args, e))
        return a, b

    for name in cafaxc.PRESETS:
        params = cafaxc.preset(name)
        p = layout.pack(params, cafaxc.ModelOptions(), CAFAXC.q1_max(params), DEFAULT_SETTINGS)
        assert p[layout.SE_EXP_SHAPE] == math.exp(params.se_shape) == compiled_exp(params.se_shape)
        args = (params.se_toe_strain, params.se_toe_force, params.se_stiffness, params.se_shape)
        for strain in np.linspace(-0.02, 2 * params.se_toe_strain, 101):
            a, b = both(strain, args, p[layout.SE_EXP_SHAPE])
            assert a == b, (name, strain)
