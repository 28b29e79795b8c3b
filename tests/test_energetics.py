"""Energetics (docs/energetics.md): equations, backend parity, calibration, Fenn effect, efficiency, DM vs Huxley,
conservation, bad input. Every number comes from an independent source named in the test."""
import math
import subprocess
import sys

import casadi as ca
import numba
import numpy as np
import pytest
from scipy.integrate import quad

from cafaxc.energetics import (
    DEFAULT, EnergeticsParameters, _huxley_steady_fluxes, calibrate, elastic_energy, muscle_mass, steady_energetics,
)
from cafaxc.equations import energetics as eq
from cafaxc.equations.crossbridge import dm_loss_rates
from cafaxc.equations.elements import force_length, pe_force, se_force
from cafaxc.analysis.records import Metric
from cafaxc.experiments.energetics import (
    EFFICIENCY_RANGE, HE_2000_EFFICIENCY, HE_2000_LINEARITY, POTMA_1996, _published_metric, published_comparison,
)
from cafaxc.inputs import FixedAngle, Pulse, Ramp, Sampled, Step
from cafaxc.parameters import ParameterError, preset
from cafaxc.models.options import ModelOptions
from cafaxc.simulation import simulate

HUMAN = preset("human-quadriceps")


# ---- equations: backend parity and independent checks --------------------------------------------------------

CASES = {  # function -> argument tuples (covering every branch)
    eq.dm_detachment_fluxes: [(0.408347, 0.253310, 0.178784, 140.0, 1388.0, 78.0), (0.2, 0.05, 0.03, 100.0, 900.0, 60.0),
                              (0.3, 0.4, 0.7, 140.0, 1388.0, 78.0)],
    eq.huxley_bin_detachment: [(-0.3, 0.005, 0.2, 140.0, 1388.0, 78.0), (0.001, 0.005, 0.3, 140.0, 1388.0, 78.0),
                               (0.999, 0.005, 0.3, 140.0, 1388.0, 78.0), (1.3, 0.005, 0.1, 140.0, 1388.0, 78.0)],
    eq.crossbridge_atp_power: [(120.0, 4779.0, 0.25331, 24e-12, 0.09, 2.64e-6, 1e-19)],
    eq.calcium_atp_power: [(0.7, 0.05, 9e-5, 1.8, 60221.0)],
    eq.ce_power: [(1000.0, -0.1), (1000.0, 0.2)],
    eq.se_energy: [(-0.01, 0.1, 0.5, 31.0, 6.187256), (0.05, 0.1, 0.5, 31.0, 6.187256), (0.13, 0.1, 0.5, 31.0, 6.187256)],
    eq.pe_energy: [(0.08, 0.09, 4779.0, 1.0, 1.6), (0.11, 0.09, 4779.0, 1.0, 1.6)],
    eq.umberger2003_rates: [(0.8, 0.5, 0.95, -1.2, 0.9, 6.0, 0.5, 1.5, 1.8), (0.3, 0.5, 1.1, 0.7, 0.9, 6.0, 0.5, 1.5, 1.8)],
    eq.umberger2003_heat_floor: [(0.5, 0.2, 1.8), (2.0, 0.1, 1.8)],
    eq.bhargava2004_rates: [(0.6, 0.9, -0.1, 900.0, 1500.0, 0.5, 1.8, 40.0, 133.0, 74.0, 111.0),
                            (0.6, 1.2, 0.1, 900.0, 1500.0, 0.5, 1.8, 40.0, 133.0, 74.0, 111.0),
                            (0.2, 0.3, 0.0, 9.0, 15.0, 0.5, 1.8, 40.0, 133.0, 74.0, 111.0)],
    eq.bhargava_length_factor: [(0.2,), (0.8,), (1.2,), (1.7,)],
    eq.hill_force_velocity_factor: [(-7.0, 6.0, 0.2, 1.5, 2.0), (-2.0, 6.0, 0.2, 1.5, 2.0), (0.0, 6.0, 0.2, 1.5, 2.0),
                                    (1.5, 6.0, 0.2, 1.5, 2.0)],
    eq.lichtwark_labile_factor: [(0.0,), (0.7,), (30.0,)],
    eq.rfd_threshold_scale: [(0.1, 0.15, 0.4), (0.3, 0.15, 0.4), (0.9, 0.15, 0.4)],
    eq.rfd_recruited_calcium_weight: [(0.3, 0.8, 0.0, 0.5, 3.5), (0.3, 0.8, 0.5, 0.5, 3.5), (0.3, 0.8, 1.0, 0.5, 3.5),
                                      (0.1, 0.2, 0.3, 0.5, 3.5), (0.0, 0.0, 0.0, 0.5, 3.5)],
    eq.lichtwark2005_rates: [(0.8, 0.9, -1.2, 0.5, 0.9, 6.0, 4.0, 4779.0, 0.09),
                             (0.8, 0.9, 0.0, 1.0, 0.4, 6.0, 4.0, 4779.0, 0.09),
                             (0.4, 0.7, 0.8, 1.3, 1.0, 6.0, 4.0, 4779.0, 0.09)],
}


def _as_tuple(v):
    return tuple(v) if isinstance(v, tuple) else (v,)


@pytest.mark.parametrize("fn", list(CASES), ids=lambda f: f.__name__)
def test_numba_casadi_parity(fn):
    """The same equation compiled by numba and traced by CasADi agrees to 1e-12 (like the rhs parity tests)."""
    n = len(CASES[fn][0])
    jit = numba.njit(lambda *a: fn(*a))
    syms = [ca.SX.sym(f"x{i}") for i in range(n)]
    traced = ca.Function("f", syms, list(_as_tuple(fn(*syms))))
    for args in CASES[fn]:
        ref = _as_tuple(fn(*args))
        got_nb = _as_tuple(jit(*args))
        outs = traced(*args)
        got_ca = [float(v) for v in (outs if isinstance(outs, (tuple, list)) else [outs])]
        for r, a, b in zip(ref, got_nb, got_ca):
            assert a == pytest.approx(r, rel=1e-12, abs=1e-12)
            assert b == pytest.approx(r, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("q", [(0.408347, 0.253310, 0.178784), (0.2, 0.05, 0.03), (0.3, 0.4, 0.7)])
def test_dm_fluxes_equal_quadrature_of_the_gaussian(q):
    """Closed-form partial moments vs direct quadrature of g(ξ) n(ξ) for the Gaussian of §7.2."""
    g1, g2, g3 = 140.0, 1388.0, 78.0
    q0, q1, q2 = q
    p, s = q1 / q0, math.sqrt(q2 / q0 - (q1 / q0) ** 2)

    def n(x):
        return q0 / (math.sqrt(2 * math.pi) * s) * math.exp(-((x - p) ** 2) / (2 * s * s))

    cycling = quad(lambda x: g2 * n(x), -np.inf, 0)[0] + quad(lambda x: g1 * x * n(x), 0, 1)[0]
    forced = quad(lambda x: (g1 * x + g3 * (x - 1)) * n(x), 1, np.inf)[0]
    got = eq.dm_detachment_fluxes(q0, q1, q2, g1, g2, g3)
    assert got[0] == pytest.approx(cycling, rel=1e-9)
    assert got[1] == pytest.approx(forced, rel=1e-9, abs=1e-12)
    # and the g-part plus the f-part ∫ f n over (0, 1] is the λ = 0 loss φ0 of §7.3
    f_part = quad(lambda x: g1 * x * n(x), 0, 1)[0]
    assert got[0] + got[1] + f_part == pytest.approx(dm_loss_rates(q0, q1, q2, g1, g1, g2, g3)[0], rel=1e-9)


def test_elastic_energies_integrate_the_forces():
    """d/dε of the SE energy is the SE force and d/dℓ of the PE energy the PE force (central differences)."""
    p = HUMAN
    for e in (0.02, 0.07, 0.099, 0.101, 0.15):
        h = 1e-7
        d = (eq.se_energy(e + h, p.se_toe_strain, p.se_toe_force, p.se_stiffness, p.se_shape)
             - eq.se_energy(e - h, p.se_toe_strain, p.se_toe_force, p.se_stiffness, p.se_shape)) / (2 * h)
        assert d == pytest.approx(se_force(e, p.se_toe_strain, p.se_toe_force, p.se_stiffness, p.se_shape), rel=1e-6)
    for l in (0.095, 0.12):
        h = 1e-8
        d = (eq.pe_energy(l + h, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length)
             - eq.pe_energy(l - h, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length)) / (2 * h)
        assert d == pytest.approx(pe_force(l, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length), rel=1e-6)
    assert eq.se_energy(-0.01, p.se_toe_strain, p.se_toe_force, p.se_stiffness, p.se_shape) == 0.0


def test_phenomenological_models_match_their_published_constants():
    """Umberger 2003: isometric full activation at ℓ_opt gives (128(1−r) + 25) S W/kg; Bhargava 2004 gives
    r(40 + 74) + (1−r)(133 + 111) W/kg; Bhargava shortening heat (0.16 F_iso + 0.18 F)|v|."""
    m, r = 2.0, 0.5
    am, sl = eq.umberger2003_rates(1.0, 1.0, 1.0, 0.0, 1.0, 6.0, r, 1.5, m)
    assert am == pytest.approx(m * 89.0 * 1.5) and sl == 0.0
    act, maint, short = eq.bhargava2004_rates(1.0, 1.0, -0.2, 800.0, 1000.0, r, m, 40.0, 133.0, 74.0, 111.0)
    assert act + maint == pytest.approx(m * (r * 114.0 + (1 - r) * 244.0))
    assert short == pytest.approx((0.16 * 1000.0 + 0.18 * 800.0) * 0.2)
    # shortening heat of Umberger: −(100/(V/2.5) r + 153/V (1 − r)) ṽ A² S per kg
    am, sl = eq.umberger2003_rates(1.0, 1.0, 1.0, -1.0, 1.0, 6.0, r, 1.5, m)
    assert sl == pytest.approx(m * (100 / 2.4 * r + 153 / 6 * (1 - r)) * 1.5)
    # the 1 W/kg floor on the heat rate (Umberger 2003 p. 104)
    assert eq.umberger2003_heat_floor(0.1, -0.5, m) == pytest.approx(m - 0.1)


# ---- Lichtwark & Wilson (2005) ------------------------------------------------------------------------------

def test_hill_force_velocity_factor_inverts_the_hill_relation():
    """g(ṽ) is the force of the library's own Hill relation (docs/model.md §4.1) at full activation: hill_velocity
    of g gives ṽ back, g(0) = 1, g → 0 at −V_max and g → F_asy for fast stretch."""
    from cafaxc.equations.hill import hill_velocity

    p = HUMAN
    args = (p.v_max, p.hill_curvature, p.hill_asymptote, p.hill_slope_factor)
    for v in (-0.99 * p.v_max, -2.0, -0.3, 0.2, 1.0, 5.0):
        g = eq.hill_force_velocity_factor(v, *args)
        assert hill_velocity(1.0, g, 1.0, p.v_max, p.hill_curvature, p.hill_asymptote, p.hill_slope_factor,
                             0.0) == pytest.approx(v, rel=1e-12, abs=1e-12)
    assert eq.hill_force_velocity_factor(0.0, *args) == 1.0
    assert eq.hill_force_velocity_factor(-p.v_max, *args) == pytest.approx(0.0, abs=1e-15)
    assert eq.hill_force_velocity_factor(1e6, *args) == pytest.approx(p.hill_asymptote, rel=1e-5)


def test_lichtwark_limits_of_the_published_equations():
    """The published constants as limits: isometric heat = maintenance heat γ(t) a (0.3 + 0.7 f_L) V_max/G²
    F_max ℓ_opt with γ(0) = 0.975 and γ(∞) = 0 (0.175 e^{−0.022 t}: the stable rate decays over minutes);
    shortening heat = Hill's (1938) heat of shortening a·v with a = F_max/G (A = 1/G); the heat of a stretch is
    half the negative work of a fully active fibre, −0.5 g F_max f_L V."""
    f_max, l_opt, vmax, big_g = 4779.0, 0.09, 6.0, 4.0
    assert eq.lichtwark_labile_factor(0.0) == pytest.approx(0.975)
    assert eq.lichtwark_labile_factor(10.0) == pytest.approx(0.8 * math.exp(-7.2) + 0.175 * math.exp(-0.22))
    act, maint, short = eq.lichtwark2005_rates(0.6, 0.8, 0.0, 1.0, 0.975, vmax, big_g, f_max, l_opt)
    stable = 0.975 * vmax / big_g ** 2 * f_max * l_opt
    assert act == pytest.approx(0.3 * 0.6 * stable) and maint == pytest.approx(0.7 * 0.6 * 0.8 * stable)
    assert short == 0.0
    for v in (0.5, 2.0, 4.0):  # shortening at v ℓ_opt/s, fully active at ℓ_opt
        act, maint, short = eq.lichtwark2005_rates(1.0, 1.0, -v, 0.3, 0.975, vmax, big_g, f_max, l_opt)
        assert short == pytest.approx((f_max / big_g) * v * l_opt)  # Hill: a v
        assert act + maint == pytest.approx(stable)  # maintenance unchanged while shortening
    g = 1.3
    act, maint, short = eq.lichtwark2005_rates(1.0, 0.9, 0.5, g, 0.975, vmax, big_g, f_max, l_opt)
    assert short == pytest.approx(0.5 * g * 0.9 * f_max * 0.5 * l_opt)  # half the work absorbed, g a f_L F_max v
    lengthening = stable * (0.3 + 0.7 * math.exp(-7 * vmax * 0.3))  # the maintenance heat falls while stretched
    assert act + maint == pytest.approx((0.3 + 0.7 * 0.9) * lengthening)


def test_stimulation_time_restarts_with_each_contraction():
    from cafaxc.energetics import stimulation_time

    t = np.arange(8) * 0.1
    u = np.array([0.01, 0.5, 0.5, 0.01, 0.01, 0.3, 0.3, 0.3])
    assert np.allclose(stimulation_time(t, u, 0.01), [0, 0.1, 0.2, 0, 0, 0.1, 0.2, 0.3])


def test_lichtwark_on_a_hill_tetanus():
    """Hill tetanus at the preset's angle: after 1 s the heat rate is γ(1) a (0.3 + 0.7 f_L) V_max/G² F_max ℓ_opt
    (isometric: no shortening heat, no work); the mechanistic-style error names the new method too."""
    run = simulate("hill", HUMAN, Step(), duration=1.0)
    r = run.energetics("lichtwark2005")
    assert r.components == ("activation", "maintenance", "shortening", "work")
    a = run.states["a"][-1]
    f_l = force_length(run.states["l_ce"][-1], HUMAN.l_opt, HUMAN.fl_width)
    gamma = 0.8 * math.exp(-0.72 * 1.0) + 0.175 * math.exp(-0.022 * 1.0)
    stable = gamma * HUMAN.v_max / 16.0 * HUMAN.f_max * HUMAN.l_opt
    assert r.rates["activation"][-1] + r.rates["maintenance"][-1] == pytest.approx(a * (0.3 + 0.7 * f_l) * stable,
                                                                                  rel=1e-3)
    assert abs(r.rates["shortening"][-1]) < 1e-3 * stable and abs(r.work[-1]) < 1e-3 * stable
    # stimulation starts at t = 0 (the first interval), so γ is 0.975 at the start
    assert r.rates["activation"][1] == pytest.approx(0.3 * run.states["a"][1] * 0.975 * HUMAN.v_max / 16.0
                                                     * HUMAN.f_max * HUMAN.l_opt, rel=2e-3)
    steady = run.energetics("lichtwark2005", DEFAULT.replace(lichtwark_labile_heat=False))  # γ = 1 throughout
    assert steady.rates["activation"][-1] == pytest.approx(r.rates["activation"][-1] / gamma, rel=1e-12)


# ---- calibration ----------------------------------------------------------------------------------------------

def test_calibration_reproduces_the_isometric_targets():
    """Simulated CaFaXC tetanus at full overlap: total rate = the published isometric ATP rate × ΔG per kg, and the
    calcium share = 35 %; the two scales themselves are pinned (a change of equations or data shows here)."""
    run = simulate("cafaxc", HUMAN, Step(), options=ModelOptions(fixed_overlap=1.0), duration=1.0, dt=0.01)
    rates = run.energetics()
    target = 5.6e-3 * 0.23 / 0.5 * 100e-21 * 6.02214076e23  # W/kg, from the sources in EnergeticsParameters
    assert rates.energy[-1] / rates.mass == pytest.approx(target, rel=1e-5)
    assert rates.rates["calcium"][-1] / rates.energy[-1] == pytest.approx(0.35, rel=1e-5)
    assert rates.mass == pytest.approx(4779 * 0.09 * 1059.7 / 0.25e6)
    cal = calibrate(HUMAN)
    summary = cal.summary(HUMAN)
    assert summary["bridge_force_pN"] == pytest.approx(24.05, abs=0.01)
    assert summary["calcium_umol_per_kg"] == pytest.approx(90.16, abs=0.01)
    assert 1.0 < summary["bridge_stiffness_pN_per_nm"] < 3.5  # literature range of a myosin head, not fitted


# ---- Huxley engine against the analytic distribution -----------------------------------------------------------

def test_huxley_engine_flux_matches_the_analytic_distribution():
    """Engine bin sums vs the §6.1 steady distributions (quadrature): isometric g1 f1/(2(f1+g1)), and shortening."""
    opts = ModelOptions(maximal=True, fixed_overlap=1.0, no_tendon=True)
    iso = simulate("huxley", HUMAN, Step(), FixedAngle(90.0), options=opts, duration=0.4, dt=0.01,
                   initial={"a": 1.0})
    assert iso.extra["detachment_cycling"][-1] == pytest.approx(140 * 140 / (2 * 280), rel=5e-4)
    assert abs(iso.extra["detachment_forced"][-1]) < 2e-4 * 35.0  # only the cell straddling ξ = 1
    v = -1.5 * HUMAN.l_opt  # 0.25 V_max
    short = simulate("huxley", HUMAN, Step(), Ramp(v, angle=120.0), options=opts, duration=0.12, dt=0.01,
                     initial={"a": 1.0})
    cycling, forced = _huxley_steady_fluxes(HUMAN, v / HUMAN.l_opt)
    assert short.extra["detachment_cycling"][-1] == pytest.approx(cycling, rel=1e-3)
    assert short.extra["v_ce"][-1] == pytest.approx(v, rel=1e-9)


# ---- classic checks ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def curves():
    return {m: steady_energetics(HUMAN, None, m) for m in ("dm", "huxley")}


@pytest.mark.parametrize("model", ["dm", "huxley"])
def test_fenn_effect(curves, model):
    """Shortening raises the energy rate above isometric, monotonically with speed; lengthening lowers it."""
    c = curves[model]
    i0 = int(np.argmin(np.abs(c.v)))
    e = c.energy / c.energy[i0]
    short = e[: i0 + 1][::-1]  # from isometric towards V_max
    assert np.all(np.diff(short) > 0)
    assert np.interp(-1.5, c.v, e) == pytest.approx(1.45, abs=0.02)  # 0.25 V_max: pinned value
    length = e[i0:]
    assert np.all(np.diff(length) < 0) and length[-1] < 0.6
    assert np.all(c.calcium > 0) and np.all(c.crossbridge > 0)


# Published maximum efficiency of intact mammalian muscle, activation cost included: Barclay (1994), J Exp Biol
# 193:65, mouse at 31 °C: "The maximum initial mechanical efficiency of slow-twitch soleus muscle was 0.52 ± 0.01"
# and "The maximum efficiency of fast-twitch extensor digitorum longus muscle was 0.34 ± 0.03".
PUBLISHED_EFFICIENCY = (0.34, 0.52)


@pytest.mark.parametrize("model", ["dm", "huxley"])
def test_efficiency_maximum(curves, model):
    """Maximum of work / (ΔG ATP), calcium included, inside the published range, at a lower speed than maximum
    power (Hill 1939)."""
    c = curves[model]
    eta = c.efficiency(HUMAN)
    k = int(np.nanargmax(eta))
    assert EFFICIENCY_RANGE == PUBLISHED_EFFICIENCY  # the page compares with the same cited range
    assert PUBLISHED_EFFICIENCY[0] <= eta[k] <= PUBLISHED_EFFICIENCY[1]
    assert -c.v[k] < -c.v[int(np.argmax(c.work(HUMAN)))]
    assert np.nanmax(eta) < 1.0


@pytest.mark.parametrize("model,peak,proportionality,xb_efficiency",
                         [("dm", 1.916, 0.212, 0.652), ("huxley", 1.901, 0.209, 0.629)])
def test_published_atp_velocity_measurements(curves, model, peak, proportionality, xb_efficiency):
    """Cross-bridge ATP against skinned-fibre measurements (no SR pump there, so calcium is left out):

    * Potma & Stienen (1996), J Physiol 496:1: "ATP turnover during the isovelocity shortenings ... increased with
      increasing shortening velocity up to about 2.7 times the isometric value" — band ±15 %: the model's largest
      ratio (1.92 DM, 1.90 Huxley) is BELOW it (a discrepancy reported on the page and in docs/energetics.md);
    * He et al. (2000), Biophys J 79:945: "The ATP consumption rate increased during shortening in proportion to
      shortening velocity" — the model's rate is concave (second quarter of V_max adds 0.21 of the first): outside;
    * He et al. (2000): maximum efficiency 0.21–0.27 at 12 °C, ≈0.4 at 20 °C — the model's cross-bridge-only
      maximum (0.65 DM, 0.63 Huxley) is above that range and above Barclay's (2015) ≈50 % cross-bridge ceiling.
    The values are computed here from the curves, independently of the page code, then pinned; the page's rows must
    carry the same values and an honest verdict."""
    c = curves[model]
    i0 = int(np.argmin(np.abs(c.v)))
    ratio = c.crossbridge / c.crossbridge[i0]
    got_peak = ratio[c.v < 0].max()
    quarter, half = (np.interp(-x * HUMAN.v_max, c.v, ratio) for x in (0.25, 0.5))
    got_prop = (half - quarter) / (quarter - 1.0)
    work = -c.force * HUMAN.f_max * c.v * HUMAN.l_opt
    got_eff = np.max((work / c.crossbridge)[c.v < 0])
    assert got_peak == pytest.approx(peak, abs=0.005)
    assert got_prop == pytest.approx(proportionality, abs=0.005)
    assert got_eff == pytest.approx(xb_efficiency, abs=0.005)
    assert POTMA_1996.value == 2.7 and POTMA_1996.band == pytest.approx((2.7 * 0.85, 2.7 * 1.15), abs=0.01)
    assert HE_2000_EFFICIENCY.band == (0.21, 0.40) and HE_2000_LINEARITY.value == 1.0
    page = published_comparison(curves, HUMAN)
    for pub, value in ((POTMA_1996, got_peak), (HE_2000_LINEARITY, got_prop), (HE_2000_EFFICIENCY, got_eff)):
        assert page[pub.key][model] == pytest.approx(value, rel=1e-9)
        row = _published_metric(pub, model, page[pub.key][model])
        inside = bool(pub.band[0] <= value <= pub.band[1])
        assert row.passed is inside and (("inside" if inside else "OUTSIDE") in row.note)
        assert pub.quote[:40] in row.note
    assert got_peak < POTMA_1996.band[0] and got_eff > 0.5  # the discrepancies the docs state


def test_dm_steady_state_on_a_sparse_unordered_grid(curves):
    """A jump from isometric straight to ±0.25 V_max (given in any order) is marched through and gives the same
    steady state as the dense default grid (no solver failure)."""
    sparse = steady_energetics(HUMAN, [0.0, 1.5, -1.5], "dm")
    dense = curves["dm"]
    assert sparse.energy == pytest.approx(np.interp(sparse.v, dense.v, dense.energy), rel=1e-9)


def test_published_band_metric():
    """A Metric with a published band passes inside it only, and metrics.json carries the band."""
    from cafaxc.analysis.records import Experiment
    from cafaxc.analysis.report import metrics_dict

    inside = Metric("x.in", "q", "–", 0.3, data=0.25, data_range=(0.21, 0.4))
    outside = Metric("x.out", "q", "–", 0.65, data_range=(0.21, 0.4))
    assert inside.passed is True and outside.passed is False
    assert inside.difference == pytest.approx(0.05) and outside.difference == pytest.approx(0.65 - 0.305)
    exp = Experiment("e", "t", metrics=[inside, outside])
    out = metrics_dict({"e": exp})
    assert out["x.out"]["data_range"] == [0.21, 0.4] and out["x.out"]["passed"] is False


def test_dm_vs_huxley_energy_error(curves):
    """Gaussian-closure error in energy rate: 2.0 % isometric, ≤ 5 % at any shortening velocity (pinned)."""
    dm, hx = curves["dm"], curves["huxley"]
    rel = (dm.energy - hx.energy) / hx.energy
    i0 = int(np.argmin(np.abs(dm.v)))
    assert rel[i0] == pytest.approx(-0.0202, abs=0.001)
    assert np.max(np.abs(rel[dm.v < 0])) < 0.05


@pytest.mark.parametrize("model", ["cafaxc", "dm", "huxley"])
def test_conservation_and_work_identity(model):
    """energy − work − heat = 0 to rounding; CE work to peak twitch force = ΔE of tendon + PE (isometric MTU)."""
    run = simulate(model, HUMAN, Pulse(), duration=0.2, dt=2e-4 if model != "huxley" else 1e-4)
    rates = run.energetics()
    assert np.max(np.abs(rates.energy - rates.work - rates.heat)) <= 1e-12 * np.max(rates.energy)
    totals = rates.integrals()
    assert totals["energy"] == pytest.approx(totals["calcium"] + totals["crossbridge"], rel=1e-12)
    se, pe = elastic_energy(run)
    k = int(np.argmax(run.F_se))
    work = np.trapezoid(rates.work[: k + 1], run.t[: k + 1])
    assert work == pytest.approx(se[k] - se[0] + pe[k] - pe[0], rel=5e-3)
    # ATP is never negative (no clipping anywhere)
    assert np.all(rates.rates["calcium"] >= 0) and np.all(rates.rates["crossbridge"] >= 0)


def test_phenomenological_on_hill_run():
    """Hill tetanus: Bhargava's activation + maintenance at u = 1 is the published 179 W/kg × L(ℓ̃)."""
    run = simulate("hill", HUMAN, Step(), duration=0.3)
    b = run.energetics("bhargava2004")
    l_norm = run.states["l_ce"][-1] / HUMAN.l_opt
    expected = b.mass * (0.5 * 40 + 0.5 * 133) + b.mass * eq.bhargava_length_factor(l_norm) * (0.5 * 74 + 0.5 * 111)
    assert b.rates["activation"][-1] + b.rates["maintenance"][-1] == pytest.approx(expected, rel=1e-9)
    u = run.energetics("umberger2003")
    assert set(u.components) == {"activation_maintenance", "shortening", "work"}
    assert np.allclose(u.energy, u.heat + u.work)


# ---- bad input ----------------------------------------------------------------------------------------------

def test_mechanistic_output_of_a_hill_model_is_an_error():
    run = simulate("hill", HUMAN, Step(), duration=0.05)
    with pytest.raises(ParameterError, match="cannot give cross-bridge ATP"):
        run.energetics()
    with pytest.raises(ParameterError, match="unknown energetics method"):
        run.energetics("margaria")


@pytest.mark.parametrize("change", [{"atp_energy": -1.0}, {"calcium_share": 1.0}, {"dry_fraction": float("nan")},
                                    {"forced_detachment_atp": 1}, {"slow_fraction": True},
                                    {"forbid_negative_total_power": "yes"}, {"calcium_release": 1},
                                    {"release_depletion": 0.0}, {"release_recovery": -1.0}, {"release_anchor": 1.5},
                                    {"fast_calcium_ratio": float("inf")}, {"action_potential_width": 0.0}])
def test_bad_energetics_parameters(change):
    with pytest.raises(ParameterError, match="energetics parameter"):
        DEFAULT.replace(**change)


def test_forced_detachment_option_raises_lengthening_cost(curves):
    """Counting torn-off bridges as ATP (the literal g-pathway) makes stretch costlier than isometric."""
    c = steady_energetics(HUMAN, [0.0, 1.5], "huxley", DEFAULT.replace(forced_detachment_atp=True))
    assert c.energy[1] > c.energy[0]
    assert muscle_mass(HUMAN) == pytest.approx(1.82315, abs=1e-4)
    assert isinstance(DEFAULT, EnergeticsParameters)


def test_cli_energetics_columns(tmp_path):
    out = tmp_path / "run.csv"
    cmd = [sys.executable, "-m", "cafaxc", "simulate", "--model", "dm", "--duration", "0.02", "--energetics",
           "--out", str(out)]
    assert subprocess.run(cmd, capture_output=True, text=True).returncode == 0
    header = out.read_text().splitlines()[0].split(",")
    assert {"E_calcium_W", "E_crossbridge_W", "E_work_W", "E_heat_W", "E_energy_W"} <= set(header)
    bad = subprocess.run([sys.executable, "-m", "cafaxc", "simulate", "--model", "hill", "--energetics"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "no cross-bridge ATP" in bad.stderr and "Traceback" not in bad.stderr
    assert "lichtwark2005" in bad.stderr
    lw = tmp_path / "lw.csv"
    cmd = [sys.executable, "-m", "cafaxc", "simulate", "--model", "hill", "--duration", "0.02", "--energetics",
           "lichtwark2005", "--out", str(lw)]
    assert subprocess.run(cmd, capture_output=True, text=True).returncode == 0
    assert {"E_activation_W", "E_maintenance_W", "E_shortening_W", "E_work_W"} <= set(
        lw.read_text().splitlines()[0].split(","))



def test_steady_energetics_refuses_velocities_far_beyond_v_max():
    """The DM steady states are marched in 0.025 V_max steps: −1e6 V_max would run for hours (review finding)."""
    from cafaxc.energetics import STEADY_SPEED_LIMIT, steady_energetics

    v_max = HUMAN.v_max
    with pytest.raises(ParameterError, match="'velocities' reach"):
        steady_energetics(HUMAN, [-1e6 * v_max], "dm")
    assert steady_energetics(HUMAN, [-STEADY_SPEED_LIMIT * v_max], "dm").v.size == 1


# ---- OpenSim 4.6 probe limits (issue 19 item 2) --------------------------------------------------------------

def _probe_total(run, method, forbid, floor):
    """The total rate of OpenSim 4.6's Bhargava2004MuscleMetabolicsProbe / Umberger2010MuscleMetabolicsProbe,
    written here from their documented formulas, independently of cafaxc.energetics: raw heat terms, then
    ``if A+M+S+W < 0: S -= A+M+S+W`` (forbid_negative_total_power), then ``heat = max(A+M+S, 1 W/kg · m)``
    (enforce_minimum_heat_rate_per_muscle), E = heat + W; W = −F_CE v_CE (negative work included)."""
    p = run.params
    m = p.f_max * p.l_opt * 1059.7 / 0.25e6
    u = np.maximum(run.u, run.settings.u_min)
    act = run.states["a"] if "a" in run.states else run.states["r"]
    v = run.extra["v_ce"]
    f = run.F_ce
    ln = run.states["l_ce"] / p.l_opt
    fl = np.array([force_length(x, p.l_opt, p.fl_width) for x in run.states["l_ce"]])
    w = -f * v
    r = 0.5
    if method == "bhargava2004":
        slow, fast = r * np.sin(np.pi * u / 2), (1 - r) * (1 - np.cos(np.pi * u / 2))
        length = np.interp(ln, [0.0, 0.5, 1.0, 1.5, 10.0], [0.5, 0.5, 1.0, 0.0, 0.0])
        other = m * (40 * slow + 133 * fast) + m * length * (74 * slow + 111 * fast)
        alpha = np.where(v <= 0, 0.16 * act * fl * p.f_max + 0.18 * f, 0.157 * f)
        s = -alpha * v
    else:
        big_a = np.where(u > act, u, 0.5 * (u + act))
        vn = v / p.l_opt
        am = (128 * (1 - r) + 25) * big_a ** 0.6 * 1.5
        other = m * np.where(ln > 1, am * (0.4 + 0.6 * fl), am)
        a_slow, a_fast = 100 / (p.v_max / 2.5), 153 / p.v_max
        s = np.where(vn <= 0, -(a_slow * r + a_fast * (1 - r)) * vn * big_a ** 2, 4 * a_slow * vn * big_a) * 1.5
        s = m * np.where(ln > 1, s * fl, s)
    if forbid:
        total = other + s + w
        s = np.where(total < 0, s - total, s)
    heat = other + s
    if floor:
        heat = np.maximum(heat, m)
    return heat + w


@pytest.fixture(scope="module")
def stretch_runs():
    """Isometric tetanus then a stretch (CaFaXC, Hill), a stretched resting muscle and a twitch (issue 19)."""
    ramp = Ramp(0.25, hold=0.4, duration=0.15, angle=60.0)
    return {"cafaxc_tetanus_stretch": simulate("cafaxc", HUMAN, Step(), ramp, duration=0.6, dt=1e-3),
            "hill_tetanus_stretch": simulate("hill", HUMAN, Step(), ramp, duration=0.6, dt=1e-3),
            "resting_stretch": simulate("hill", HUMAN, Step(level=0.0), ramp, duration=0.6, dt=1e-3),
            "twitch": simulate("cafaxc", HUMAN, Pulse(), duration=0.3, dt=5e-4)}


OFF = DEFAULT.replace(forbid_negative_total_power=False, enforce_minimum_heat_rate=False)


@pytest.mark.parametrize("case", ["cafaxc_tetanus_stretch", "hill_tetanus_stretch", "resting_stretch", "twitch"])
@pytest.mark.parametrize("method", ["bhargava2004", "umberger2003"])
def test_probe_defaults_never_create_energy(stretch_runs, case, method):
    """OpenSim 4.6's defaults (both limits on) give the probe formula's total at every instant, never below zero."""
    run = stretch_runs[case]
    rates = run.energetics(method)
    expected = _probe_total(run, method, forbid=True, floor=True)
    assert rates.energy == pytest.approx(expected, rel=1e-9, abs=1e-9)
    assert np.all(rates.energy >= -1e-9)
    assert np.all(rates.heat >= rates.mass * (1 - 1e-12))  # the 1 W/kg heat floor
    assert np.allclose(rates.energy, sum(rates.rates[k] for k in rates.components), rtol=0, atol=1e-9)


@pytest.mark.parametrize("case", ["cafaxc_tetanus_stretch", "hill_tetanus_stretch", "resting_stretch"])
def test_bhargava_without_the_limits_creates_energy_and_is_flagged(stretch_runs, case):
    """Both options off: the raw Bhargava formulas (the numbers cafaxc gave before), a negative integral over the
    stretch, and a warning that names the method and the value."""
    run = stretch_runs[case]
    with pytest.warns(RuntimeWarning, match=r"'bhargava2004'.*-\d"):
        raw = run.energetics("bhargava2004", OFF)
    assert raw.energy == pytest.approx(_probe_total(run, "bhargava2004", False, False), rel=1e-9, abs=1e-9)
    assert raw.integrals()["energy"] < 0.0
    assert run.energetics("bhargava2004").integrals()["energy"] > 0.0


def test_options_off_give_the_previous_numbers_exactly(stretch_runs):
    """forbid off reproduces the former Umberger totals (floor only) bit for bit, both off the former Bhargava
    totals: the raw equations of cafaxc.equations.energetics without any limit."""
    run = stretch_runs["twitch"]
    p = HUMAN
    m = muscle_mass(p)
    u = np.maximum(run.u, run.settings.u_min)
    act, v, f = run.states["r"], run.extra["v_ce"], run.F_ce  # CaFaXC: facilitation r is the activation
    ln = run.states["l_ce"] / p.l_opt
    fl = np.array([force_length(x, p.l_opt, p.fl_width) for x in run.states["l_ce"]])
    raw = np.array([sum(eq.bhargava2004_rates(u[i], ln[i], v[i], f[i], act[i] * fl[i] * p.f_max, 0.5, m, 40.0,
                                              133.0, 74.0, 111.0)) - f[i] * v[i] for i in range(u.size)])
    assert np.array_equal(run.energetics("bhargava2004", OFF).energy, raw)
    assert raw.min() < 0.0  # the twitch's heat rate went negative (−4 W) before the floor
    umb = np.empty(u.size)
    for i in range(u.size):
        am, sl = eq.umberger2003_rates(u[i], act[i], ln[i], v[i] / p.l_opt, fl[i], p.v_max, 0.5, 1.5, m)
        umb[i] = am + eq.umberger2003_heat_floor(am, sl, m) - f[i] * v[i]
    got = run.energetics("umberger2003", DEFAULT.replace(forbid_negative_total_power=False)).energy
    assert np.array_equal(got, umb)


def test_mechanistic_energetics_never_warns(stretch_runs):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rates = stretch_runs["cafaxc_tetanus_stretch"].energetics()
    assert rates.integrals()["energy"] > 0


# ---- mechanisms of the cost of rapid force --------------------------------------------------------

from cafaxc.energetics import RELEASE_FIT, released_calcium  # noqa: E402
from cafaxc.experiments.energetics import (  # noqa: E402
    BERGSTROM_1988, CALIBRATION_TARGETS, MECHANISMS, NEWHAM_1995, PER_LEG_DATA, TEVALD_2010, ablation,
    calibration_protocols, protocol_runs, release_misfit,
)

ALL_ON = DEFAULT.replace(**MECHANISMS["all"])


def fields_doc(name):
    from dataclasses import fields

    return next(f.metadata["source"] for f in fields(EnergeticsParameters) if f.name == name)


@pytest.mark.parametrize("args", [(0.3, 0.5, 3.5), (0.7, 0.5, 3.5), (1.0, 0.5, 3.5), (0.0, 0.3, 4.0)])
def test_recruited_calcium_weight_parity_and_limits(args):
    """numba = CasADi = Python, and the analytic values: c < r gives c/(r + k(1 − r)), c = 1 gives 1."""
    c, r, k = args
    ref = eq.recruited_calcium_weight(c, r, k)
    jit = numba.njit(lambda *a: eq.recruited_calcium_weight(*a))
    syms = [ca.SX.sym(f"x{i}") for i in range(3)]
    traced = ca.Function("f", syms, [eq.recruited_calcium_weight(*syms)])
    assert jit(*args) == pytest.approx(ref, abs=1e-15) and float(traced(*args)) == pytest.approx(ref, abs=1e-15)
    expected = (min(c, r) + k * max(c - r, 0.0)) / (r + k * (1 - r))
    assert ref == pytest.approx(expected, rel=1e-15)
    if c <= r:
        assert ref == pytest.approx(c / (r + k * (1 - r)))


def test_rfd_thresholds_from_desmedt_godaux():
    """The frozen constants are the quoted rise times (ballistic < 0.15 s, fast ramp 0.4 s keeps the ramp order);
    s = 1 gives the ramp weighting exactly; a ballistic contraction to 0.8 recruits the fast units at its onset:
    at c = 0.3 the calcium is 0.3 w(0.8)/0.8 = 0.2583 instead of w(0.3) = 0.1333 (0.5 slow, ×3.5 fast)."""
    assert (DEFAULT.ballistic_rise_time, DEFAULT.ramp_rise_time) == (0.15, 0.4)
    assert "0·15 sec" in fields_doc("ballistic_rise_time") and "0·4 sec" in fields_doc("ramp_rise_time")
    assert eq.rfd_threshold_scale(0.1, 0.15, 0.4) == 0.0 and eq.rfd_threshold_scale(0.5, 0.15, 0.4) == 1.0
    assert eq.rfd_threshold_scale(0.25, 0.15, 0.4) == pytest.approx(0.4)
    for c in (0.1, 0.3, 0.6, 0.9):
        assert eq.rfd_recruited_calcium_weight(c, 1.0, 1.0, 0.5, 3.5) == eq.recruited_calcium_weight(c, 0.5, 3.5)
    assert eq.rfd_recruited_calcium_weight(0.3, 0.8, 0.0, 0.5, 3.5) == pytest.approx(0.3 * 1.55 / 2.25 / 0.8)
    assert eq.recruited_calcium_weight(0.3, 0.5, 3.5) == pytest.approx(0.3 / 2.25)
    # half-way (s = 0.5): units of rank c/s = 0.6 are active at c = 0.3
    assert eq.rfd_recruited_calcium_weight(0.3, 0.8, 0.5, 0.5, 3.5) == pytest.approx(0.3 * (0.5 + 0.35) / 2.25 / 0.6)


def test_rfd_thresholds_cannot_reach_fast_fibres_below_the_slow_share():
    """A contraction whose peak stays within the slow pool (c ≤ 0.5) moves the same calcium whatever its rise time:
    the reason the cyclic task (peaks 0.09–0.18) cannot feel this mechanism (docs/energetics.md)."""
    for c_peak in (0.1, 0.2, 0.5):
        for s in (0.0, 0.3, 1.0):
            for c in np.linspace(0.0, c_peak, 7):
                assert eq.rfd_recruited_calcium_weight(c, c_peak, s, 0.5, 3.5) == pytest.approx(
                    eq.recruited_calcium_weight(c, 0.5, 3.5), rel=1e-12, abs=1e-15)


def test_contractions_are_found_with_their_rise_times():
    from cafaxc.energetics import contractions

    t = np.linspace(0.0, 2.0, 2001)
    x = np.where(t < 1.0, np.sin(np.pi * t) ** 2, 0.5 * np.sin(np.pi * (t - 1.0)) ** 2)
    peak, rise = contractions(t, x)
    ten = math.asin(math.sqrt(0.1)) / math.pi  # sin² reaches 10 % of its rise
    assert np.all(peak[:1000] == 1.0) and np.all(peak[1001:] == 0.5)
    assert rise[0] == pytest.approx(0.5 - ten, abs=1e-3) and rise[-1] == pytest.approx(0.5 - ten, abs=1e-3)
    peak, rise = contractions(t, np.minimum(t / 0.05, 1.0))  # a ramp to a plateau: peak at its first sample
    assert np.all(peak == 1.0) and rise[0] == pytest.approx(0.045, abs=1.001e-3)  # to one grid step


def test_rfd_recruitment_needs_the_fibre_pools():
    with pytest.raises(ParameterError, match="set fibre_pools=True"):
        DEFAULT.replace(rfd_recruitment=True)
    with pytest.raises(ParameterError, match="must be shorter than 'ramp_rise_time'"):
        DEFAULT.replace(ballistic_rise_time=0.5)


def test_release_availability_step_is_the_exact_solution():
    """h(t) = h∞ + (h0 − h∞) e^{−a t}, a = 1/τ_rec + κ u/w: many small steps = one step = the closed form."""
    h0, u, dt, w, kappa, trec = 0.6, 0.3, 0.01, 0.005, 0.16, 1.2
    a = 1 / trec + kappa * u / w
    closed = (1 / trec) / a + (h0 - (1 / trec) / a) * math.exp(-a * dt)
    h = h0
    for _ in range(100):
        h = eq.release_availability_step(h, u, dt / 100, w, kappa, trec)
    assert h == pytest.approx(closed, rel=1e-12)
    assert eq.release_availability_step(h0, u, dt, w, kappa, trec) == pytest.approx(closed, rel=1e-14)


def test_released_calcium_without_depletion_pumps_what_the_excitation_releases():
    """κ → 0: dR/dt = (u − u_min)/τ − R/τ, so all that is pumped, ∫R/τ dt, equals ∫(u − u_min) dt/τ (a twitch
    followed by 1 s of rest); and a steady tetanus at u = 1 gives R = 1 (the calcium calibration is kept)."""
    en = DEFAULT.replace(calcium_release=True, release_depletion=1e-12)
    t = np.arange(0.0, 1.2, 1e-4)
    u = np.where((t > 0) & (t <= 0.005), 1.0, 0.0)
    pool = released_calcium(t, u, HUMAN, en)
    tau = HUMAN.tau_deact
    assert np.trapezoid(pool / tau, t) == pytest.approx(np.trapezoid(u, t) / tau, rel=2e-3)
    t = np.arange(0.0, 40.0, 1e-3)  # fitted depletion: τ_rec = 1.2 s, so 40 s is steady
    pool = released_calcium(t, np.ones_like(t), HUMAN, DEFAULT.replace(calcium_release=True))
    assert pool[-1] == pytest.approx(1.0, rel=1e-9)
    half = released_calcium(t, np.full_like(t, 0.5), HUMAN, DEFAULT.replace(calcium_release=True))
    k, trec = RELEASE_FIT
    h_half, h_one = 1 / (1 + k * trec * 0.5 / 0.005), 1 / (1 + k * trec / 0.005)
    assert half[-1] == pytest.approx(0.5 * h_half / h_one, rel=1e-9)  # per-AP release higher at the lower rate


def test_isometric_calibration_holds_with_every_mechanism():
    """A CaFaXC tetanus at full overlap: total rate and the 35 % calcium share unchanged by the options (they
    change transients, not the isometric maximum they are normalised on)."""
    run = simulate("cafaxc", HUMAN, Step(), options=ModelOptions(fixed_overlap=1.0), duration=40.0, dt=0.01)
    base = run.energetics()
    # the release model fires no action potential at the excitation floor: its steady pool at u = 1 is
    # u' h(u')/h(1) with u' = 1 − u_min, h(x) = 1/(1 + κ τ_rec x/w)
    k, trec = RELEASE_FIT
    u1 = 1.0 - run.settings.u_min
    depleted = (1 + k * trec / 0.005) / (1 + k * trec * u1 / 0.005)
    pool = u1 * depleted
    pools = (0.5 + 3.5 * (u1 - 0.5)) / (0.5 + 3.5 * 0.5) * depleted  # fibre-type weighted release amount
    for name, changes in MECHANISMS.items():
        got = run.energetics("mechanistic", DEFAULT.replace(**changes))
        scale = (pools if "fibre_pools" in changes else pool) if "calcium_release" in changes else 1.0
        assert got.rates["calcium"][-1] == pytest.approx(scale * base.rates["calcium"][-1], rel=1e-9), name
        assert got.rates["crossbridge"][-1] == pytest.approx(base.rates["crossbridge"][-1], rel=1e-12), name
    assert base.rates["calcium"][-1] / base.energy[-1] == pytest.approx(0.35, rel=1e-5)
    assert abs(pool - 1.0) < 3e-5 and abs(pools - 1.0) < 2e-3  # the floor shifts the isometric maximum by 0.0025 % (0.16 %)


def test_options_off_give_todays_mechanistic_numbers_exactly(stretch_runs):
    """Every new option off (the default): calcium = ΔG ½ C m c/τ and cross-bridge ATP from the cycling flux,
    computed here from the equations, bit for bit."""
    run = stretch_runs["cafaxc_tetanus_stretch"]
    cal = calibrate(HUMAN)
    off = DEFAULT.replace(relengthening_atp=False, calcium_release=False, fibre_pools=False)
    assert off == DEFAULT
    rates = run.energetics("mechanistic", off)
    ca_expected = np.array([eq.calcium_atp_power(c, HUMAN.tau_deact, cal.calcium_content, cal.mass,
                                                 DEFAULT.atp_molar_energy) for c in run.states["c"]])
    assert np.array_equal(rates.rates["calcium"], ca_expected)
    q = [np.ascontiguousarray(run.states[k]) for k in ("Q0", "Q1", "Q2")]
    from cafaxc.equations.crossbridge import rate_scale

    flux = np.array([eq.dm_detachment_fluxes(q[0][i], q[1][i], q[2][i], *(rate_scale(run.states["r"][i], HUMAN.mu) * g
                                                                          for g in (HUMAN.g1, HUMAN.g2, HUMAN.g3)))[0]
                     for i in range(run.t.size)])
    xb = np.array([eq.crossbridge_atp_power(f, HUMAN.f_max, HUMAN.q_hat[1], cal.bridge_force, HUMAN.l_opt,
                                            HUMAN.sarcomere, DEFAULT.atp_energy) for f in flux])
    assert rates.rates["crossbridge"] == pytest.approx(xb, rel=1e-12, abs=1e-12)


def test_relengthening_charges_attached_bridges_only_while_lengthening(stretch_runs):
    """Relengthening ATP ≥ the default while the fibre lengthens, equal otherwise; it raises the stretch's cost."""
    run = stretch_runs["cafaxc_tetanus_stretch"]
    base = run.energetics()
    on = run.energetics("mechanistic", DEFAULT.replace(relengthening_atp=True))
    v = run.extra["v_ce"]
    assert np.array_equal(on.rates["crossbridge"][v <= 0], base.rates["crossbridge"][v <= 0])
    assert np.all(on.rates["crossbridge"][v > 0] >= base.rates["crossbridge"][v > 0])
    assert on.integrals()["crossbridge"] > 1.05 * base.integrals()["crossbridge"]


@pytest.mark.parametrize("method", ["mechanistic", "umberger2003", "bhargava2004", "lichtwark2005"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_energy_balance_with_every_option_on_random_protocols(method, seed):
    """energy = heat + work to rounding, components add up, work splits into its two signs, for every option on
    a random excitation and MTU stretch-shortening (issue 19 'beyond the list')."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 0.6, 13)
    u = rng.uniform(0.0, 1.0, t.size)
    run = simulate("cafaxc", HUMAN, Sampled(tuple(t), tuple(u), kind="linear"),
                   Ramp(float(rng.uniform(-0.2, 0.2)), hold=0.2, duration=0.2, angle=70.0), duration=0.6, dt=1e-3)
    variants = [DEFAULT.replace(**c) for c in MECHANISMS.values()] + [OFF, ALL_ON.replace(forced_detachment_atp=True)]
    if method != "mechanistic":  # the mechanisms are refused by the heat models (they were ignored); their options
        variants = [DEFAULT, OFF, DEFAULT.replace(forbid_negative_total_power=False),
                    DEFAULT.replace(enforce_minimum_heat_rate=False)]
    for en in variants:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # OFF may integrate to a negative Bhargava energy
            r = run.energetics(method, en)
        scale = np.max(np.abs(r.energy))
        assert np.max(np.abs(r.energy - r.work - r.heat)) <= 1e-12 * scale
        assert np.allclose(r.energy, sum(r.rates[k] for k in r.components), rtol=0, atol=1e-9 * scale)
        split = r.work_split()
        assert split["positive"] >= 0 >= split["negative"]
        assert split["positive"] + split["negative"] == pytest.approx(r.integrals()["work"], rel=1e-9, abs=1e-12)


def test_calibration_targets_are_the_quoted_numbers():
    """The targets are computed from the quoted sentences: Tevald 0.18 mM per twitch and 2.0 mM/s at 25 Hz;
    Newham 46 vs 27 mmol/l; Bergström & Hultman 37 %."""
    assert TEVALD_2010.value == pytest.approx(0.18 / (2.0 / 25)) and "0.18 ± 0.06" in TEVALD_2010.quote
    assert TEVALD_2010.band == pytest.approx((2.25 * (1 - 0.348), 2.25 * (1 + 0.348)))
    assert math.hypot(0.06 / 0.18, 0.2 / 2.0) == pytest.approx(0.348, abs=5e-4)
    assert NEWHAM_1995.value == pytest.approx(46 / 27) and "27 mmol" in NEWHAM_1995.quote
    assert BERGSTROM_1988.value == 0.37 and "37%" in BERGSTROM_1988.quote
    assert PER_LEG_DATA == {0.5: 5.25, 2.5: 23.4}


RFD_PINS = (1.306, 0.009, 1.016)  # fibre pools + falling thresholds: a twitch is ballistic, its fast units fire at once
ALL_FOUR_PINS = (3.104, 0.184, 1.268)  # = all three: rectangular excitation pulses are recruited whole either way


@pytest.fixture(scope="module")
def protocol_values():
    runs = protocol_runs(HUMAN)
    return runs, {name: calibration_protocols(HUMAN, DEFAULT.replace(**c), runs) for name, c in MECHANISMS.items()}


def test_calibration_protocols_pinned(protocol_values):
    """The model against its independent calibration data (pinned; every one is OUTSIDE its band, the negative
    result docs/energetics.md states): today's model has no on/off cost (Bergström–Hultman 1 % vs 37 %, Newham
    1.02 vs 1.70, twitch 1.33 vs 2.25 × a tetanic pulse); calcium per release, fitted to Tevald and Bergström,
    reaches 3.08 and 18 % at best."""
    _, got = protocol_values
    pins = {"today": (1.331, 0.010, 1.018), "calcium_release": (3.081, 0.181, 1.261), "fibre_pools": (1.126, 0.002,
                                                                                                    1.003),
            "rfd_recruitment": RFD_PINS, "all_four": ALL_FOUR_PINS}
    for name, (tev, bh, nh) in pins.items():
        assert got[name][TEVALD_2010.key] == pytest.approx(tev, abs=2e-3), name
        assert got[name][BERGSTROM_1988.key] == pytest.approx(bh, abs=2e-3), name
        assert got[name][NEWHAM_1995.key] == pytest.approx(nh, abs=2e-3), name
    for target in CALIBRATION_TARGETS[1:]:  # no variant reaches the on/off cost of the data
        assert all(not (target.band[0] <= g[target.key] <= target.band[1]) for g in got.values())


def test_release_fit_is_the_minimum_of_its_misfit(protocol_values):
    """RELEASE_FIT (frozen) is a local minimum of the Tevald + Bergström misfit: ±5 % on either parameter is worse."""
    runs, _ = protocol_values
    k, trec = RELEASE_FIT
    best = release_misfit(k, trec, HUMAN, runs)
    for dk, dt in ((1.05, 1), (0.95, 1), (1, 1.05), (1, 0.95)):
        assert release_misfit(k * dk, trec * dt, HUMAN, runs) > best


def test_ablation_arithmetic():
    """The ablation table from a hand-made cost: growth, J per cycle, share of the measured per-leg rise."""
    freqs = (0.5, 1.0, 2.5)
    cost = {f: {} for f in freqs}
    for f in freqs:
        for name in MECHANISMS:
            cost[f][f"cafaxc.{name}"] = ({"energy": 5.0 + (2.0 if name == "all" else 1.0) * f}, 0.0)
        cost[f]["hill_umberger2003"] = cost[f]["hill_bhargava2004"] = ({"energy": 10.0}, 0.0)
        cost[f]["cafaxc.today"][0].update(work_positive=f, work_negative=-0.9 * f)  # done and absorbed, apart
    table = ablation(cost, freqs)
    assert table["cafaxc.today"]["work_w"][2.5] == (2.5, -2.25)
    assert all(math.isnan(w) for w in table["hill_bhargava2004"]["work_w"][2.5])
    rise = 23.4 - 5.25
    assert table["cafaxc.today"]["growth"] == pytest.approx(7.5 / 5.5)
    assert table["cafaxc.all"]["rise_explained"] == pytest.approx(4.0 / rise)
    assert table["cafaxc.all"]["added_rise"] == pytest.approx(2.0 / rise)
    assert table["cafaxc.today"]["per_cycle_j"][2.5] == pytest.approx(7.5 / 2.5)
    assert math.isnan(table["hill_bhargava2004"]["added_rise"])
    assert "hill_lichtwark2005" not in table  # rows only for the variants that were run


@pytest.mark.parametrize("t,u", [([0.0, 0.1, 0.1], [0.0, 1.0, 1.0]), ([0.0, 0.1], [0.0]), ([0.0, float("nan")], [0, 0]),
                                 ([0.0], [1.0])])
def test_released_calcium_refuses_bad_grids(t, u):
    with pytest.raises(ParameterError, match="released_calcium: 't'"):
        released_calcium(t, u, HUMAN)


@pytest.mark.parametrize("option", ["fibre_pools", "calcium_release", "relengthening_atp", "forced_detachment_atp"])
def test_a_mechanism_with_a_heat_model_is_refused_not_ignored(option):
    """Hill + Lichtwark & Wilson with fibre_pools=True gave exactly the default's 65.418 J, without a word: the
    mechanisms are read by the mechanistic method only."""
    run = simulate("hill", HUMAN, Step(), duration=0.1)
    for method in ("umberger2003", "bhargava2004", "lichtwark2005"):
        with pytest.raises(ParameterError, match=f"option '{option}' is a mechanism of the mechanistic energetics, "
                                                 f"which method '{method}' would ignore"):
            run.energetics(method, DEFAULT.replace(**{option: True}))
    xb = simulate("cafaxc", HUMAN, Step(), duration=0.1)
    assert np.isfinite(xb.energetics("mechanistic", DEFAULT.replace(**{option: True})).energy).all()
