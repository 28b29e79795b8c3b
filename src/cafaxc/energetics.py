"""Energy rates of a simulation: the mechanistic model (calcium transport + cross-bridge ATP) and the
phenomenological models of Umberger et al. (2003), Bhargava et al. (2004) and Lichtwark & Wilson (2005)
(docs/energetics.md).

``result.energetics()`` (or `energy_rates`) returns an `EnergyRates` with every component in W, the
work rate of the contractile element and the heat rate (energy − work), and their integrals in J.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, fields

import numpy as np

from .engines.kernels import SharedKernel
from .equations.crossbridge import huxley_isometric_q1, rate_scale
from .equations.elements import force_length
from .equations.energetics import (
    AVOGADRO, bhargava2004_rates, calcium_atp_power, ce_power, crossbridge_atp_power, dm_detachment_fluxes,
    lichtwark2005_rates, nonnegative_total_shortening, umberger2003_heat_floor, umberger2003_rates,
)
from .parameters import ParameterError, preset

METHODS = ("mechanistic", "umberger2003", "bhargava2004", "lichtwark2005")
MECHANISTIC_OPTIONS = ("forced_detachment_atp", "relengthening_atp", "calcium_release", "fibre_pools",
                       "rfd_recruitment")
"""The switches of `EnergeticsParameters` that only the mechanistic method reads (refused with the others)."""


def _e(unit, doc, source, check="positive"):
    return field(metadata={"unit": unit, "doc": doc, "source": source, "check": check})


@dataclass(frozen=True)
class EnergeticsParameters:
    """Physiological constants of the energy models, each with its source (docs/energetics.md).

    The two free scales of the mechanistic model (force of one cross-bridge and calcium per unit calcium state)
    are not typed in: `calibrate` derives them from ``isometric_atp_rate`` and ``calcium_share``.
    """

    atp_energy: float = _e("J", "free energy of ATP hydrolysis per molecule", "Barclay 2015, Compr Physiol 5:961 "
                           "('each ATP molecule provides 100 zJ')")
    measured_atp_rate: float = _e("mol/(kg s)", "isometric ATP turnover of human quadriceps per kg DRY muscle",
                                  "Hultman & Sjöholm 1983 (J Physiol 345:525), as quoted by Spriet et al. 1987 (J Appl "
                                  "Physiol 62:611): 5.6 mmol/(kg dry muscle·s) in the initial 10 s of continuous electrical "
                                  "stimulation")
    measured_force_fraction: float = _e("-", "force of the measured contraction as a fraction of the maximum",
                                        "assumed: the stimulated contractions were set to ≈50 % of MVC; the ATP "
                                        "rate is scaled linearly to full activation", "in (0, 1]")
    dry_fraction: float = _e("-", "dry mass per wet mass of muscle (converts the dry-mass ATP rate)",
                             "typical water content of human muscle, 77 % (assumed)", "in (0, 1)")
    calcium_share: float = _e("-", "share of the isometric tetanic ATP turnover used for Ca²⁺ (and Na⁺) pumping",
                              "Barclay 2015, Compr Physiol 5:961: 30–40 % (middle value)", "in (0, 1)")
    specific_tension: float = _e("Pa", "specific tension (muscle mass = F_max ℓ_opt ρ / σ)",
                                 "OpenSim Umberger2010/Bhargava2004 probes, mammalian default 0.25 MPa")
    density: float = _e("kg/m³", "muscle density", "OpenSim metabolics probes default (mammalian muscle)")
    slow_fraction: float = _e("-", "fraction of slow-twitch fibres (phenomenological models)",
                              "OpenSim probes default 0.5; human vastus lateralis ≈ 50 % type I", "in [0, 1]")
    aerobic_factor: float = _e("-", "Umberger et al. 2003 scaling S (1.5 aerobic, 1.0 anaerobic)",
                               "Umberger et al. 2003; 1.5 for sustained (aerobic) work")
    activation_slow: float = _e("W/kg", "Bhargava activation constant, slow fibres", "Bhargava et al. 2004")
    activation_fast: float = _e("W/kg", "Bhargava activation constant, fast fibres", "Bhargava et al. 2004")
    maintenance_slow: float = _e("W/kg", "Bhargava maintenance constant, slow fibres", "Bhargava et al. 2004")
    maintenance_fast: float = _e("W/kg", "Bhargava maintenance constant, fast fibres", "Bhargava et al. 2004")
    basal_coefficient: float = _e("W/kg", "basal rate per kg of body mass (whole body, excluded from net rates)",
                                  "Umberger et al. 2003 p. 105 (standing) / Bhargava et al. 2004")
    forced_detachment_atp: bool = _e("", "count bridges torn off beyond their reach (ξ ≥ 1) as splitting ATP",
                                     "False: forcible detachment during stretch without ATP (Barclay 2015: "
                                     "lengthening lowers the ATP rate)", "bool")
    forbid_negative_total_power: bool = _e(
        "", "phenomenological models: raise the shortening heat so that heat + work never falls below zero",
        "OpenSim 4.6 Umberger2010MuscleMetabolicsProbe, Bhargava2004MuscleMetabolicsProbe and Moco's "
        "Bhargava2004SmoothedMuscleMetabolics: forbid_negative_total_power, default true", "bool")
    enforce_minimum_heat_rate: bool = _e(
        "", "phenomenological models: the total heat rate of the muscle is at least 1 W/kg",
        "Umberger et al. 2003 p. 104; OpenSim 4.6 probes: enforce_minimum_heat_rate_per_muscle, default true",
        "bool")
    relengthening_atp: bool = _e(
        "", "mechanistic: while the fibre lengthens, its attached bridges split ATP at least at their isometric "
        "cycling rate (a relaxing fibre stretched back by its tendon), instead of the steady-lengthening discount",
        "modelling choice; off by default, see docs/energetics.md", "bool")
    calcium_release: bool = _e(
        "", "mechanistic: SR-pump ATP on a released-calcium flux with its own availability (release per action "
        "potential falls in a train and recovers), instead of on the removal of the calcium state",
        "off by default: rejected by its calibration (docs/energetics.md)", "bool")
    release_depletion: float = _e("-", "share κ of the available release used by one action potential",
                                  "calibrated on Tevald et al. 2010 and Bergström & Hultman 1988 "
                                  "(experiments.energetics.calibrate_release)")
    release_recovery: float = _e("s", "recovery time constant τ_rec of the calcium release",
                                 "calibrated with release_depletion")
    release_anchor: float = _e("-", "constant excitation at which the released calcium equals the calcium state "
                               "(the calibration of the calcium content is kept there)",
                               "1 (the isometric maximum, as the calcium state's calibration)", "in (0, 1]")
    action_potential_width: float = _e("s", "excitation pulse that stands for one action potential",
                                       "the model's twitch: one 5 ms pulse at u = 1 (docs/model.md §11.1)")
    fibre_pools: bool = _e(
        "", "mechanistic: slow and fast fibre pools recruited in order (slow first, share slow_fraction), fast "
        "fibres moving fast_calcium_ratio times the calcium of slow ones", "off by default (docs/energetics.md)",
        "bool")
    rfd_recruitment: bool = _e(
        "", "fibre_pools: recruitment thresholds that fall with the rate of force development (a contraction's rise "
        "time): at the ramp rise time and slower the ramp order, at the ballistic rise time and faster every unit of "
        "the contraction active from its onset", "Desmedt & Godaux 1977 (J Physiol 264:673); off by default "
        "(docs/energetics.md)", "bool")
    ballistic_rise_time: float = _e("s", "rfd_recruitment: rise time at and below which the contraction is ballistic",
                                    "Desmedt & Godaux 1977: 'brisk ballistic contractions reaching a peak force of "
                                    "12 kg in less than 0·15 sec'")
    ramp_rise_time: float = _e("s", "rfd_recruitment: rise time at and above which the ramp thresholds hold",
                               "Desmedt & Godaux 1977: the ballistic pattern 'was not found in even fast tracking "
                               "ramp contractions achieving 12 kg in only 0·4 sec'")
    lichtwark_curvature: float = _e("-", "Lichtwark & Wilson: curvature G of the force–velocity relation (shortening "
                                    "heat coefficient 1/G, stable maintenance heat V_max/G² in F_max ℓ_opt/s)",
                                    "G = 4, the value of the Lichtwark & Wilson (2007, J Biomech 40:1768) supplement "
                                    "for human muscle, as transcribed by Koelewijn et al. (2019, PLoS ONE 14:e0222037)")
    lichtwark_labile_heat: bool = _e(
        "", "Lichtwark & Wilson: the maintenance heat starts labile and decays with the time since the stimulation "
        "began, γ = 0.8 e^{−0.72 t} + 0.175 e^{−0.022 t}; False: γ = 1 (a constant stable maintenance heat)",
        "Lichtwark & Wilson 2005 (dogfish data of Curtin & Woledge), as transcribed by Koelewijn et al. 2019", "bool")
    fast_calcium_ratio: float = _e("-", "calcium released per action potential, fast / slow fibres",
                                   "Baylor & Hollingworth 2012, J Gen Physiol 139:261: 'three- to fourfold larger "
                                   "in fast-twitch fibers' (middle value 3.5)")

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if f.metadata["check"] == "bool":
                if not isinstance(v, bool):
                    raise ParameterError(f"energetics parameter '{f.name}' must be true or false, got {v!r}")
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ParameterError(f"energetics parameter '{f.name}' must be a finite number, got {v!r}")
            check = f.metadata["check"]
            ok = {"positive": v > 0, "in (0, 1)": 0 < v < 1, "in [0, 1]": 0 <= v <= 1, "in (0, 1]": 0 < v <= 1}[check]
            if not ok:
                raise ParameterError(f"energetics parameter '{f.name}' must be {check}, got {v!r}")
        if self.rfd_recruitment and not self.fibre_pools:
            raise ParameterError("energetics parameter 'rfd_recruitment' scales the thresholds of the fibre pools: "
                                 "set fibre_pools=True with it")
        if not self.ballistic_rise_time < self.ramp_rise_time:
            raise ParameterError(f"energetics parameter 'ballistic_rise_time' ({self.ballistic_rise_time:g} s) must "
                                 f"be shorter than 'ramp_rise_time' ({self.ramp_rise_time:g} s)")

    @property
    def isometric_atp_rate(self):
        """Isometric ATP turnover at full activation per kg wet muscle, mol/(kg s): measured × dry / force fraction."""
        return self.measured_atp_rate * self.dry_fraction / self.measured_force_fraction

    @property
    def atp_molar_energy(self):
        """ΔG_ATP per mole, J/mol."""
        return self.atp_energy * AVOGADRO

    def replace(self, **changes):
        import dataclasses

        unknown = set(changes) - {f.name for f in fields(self)}
        if unknown:
            raise ParameterError(f"unknown energetics parameter '{sorted(unknown)[0]}'")
        return dataclasses.replace(self, **changes)


RELEASE_FIT = (0.1603, 1.225)
"""(κ, τ_rec in s) of the calcium-release model, frozen from `cafaxc.experiments.energetics.calibrate_release`."""

DEFAULT = EnergeticsParameters(
    atp_energy=100e-21, measured_atp_rate=5.6e-3, measured_force_fraction=0.5, dry_fraction=0.23, calcium_share=0.35,
    specific_tension=0.25e6, density=1059.7, slow_fraction=0.5, aerobic_factor=1.5,
    activation_slow=40.0, activation_fast=133.0, maintenance_slow=74.0, maintenance_fast=111.0,
    basal_coefficient=1.2, forced_detachment_atp=False, forbid_negative_total_power=True,
    enforce_minimum_heat_rate=True, relengthening_atp=False, calcium_release=False, release_depletion=RELEASE_FIT[0],
    release_recovery=RELEASE_FIT[1], release_anchor=1.0, action_potential_width=0.005, fibre_pools=False, fast_calcium_ratio=3.5, lichtwark_curvature=4.0,
    lichtwark_labile_heat=True, rfd_recruitment=False, ballistic_rise_time=0.15, ramp_rise_time=0.4,
)


def muscle_mass(params, energetics=DEFAULT):
    """Muscle mass in kg from F_max ℓ_opt ρ / σ (PCSA × fibre length × density, as OpenSim's probes)."""
    params = preset(params)
    return params.f_max * params.l_opt * energetics.density / energetics.specific_tension


def isometric_flux_per_q1(params, model="cafaxc", energetics=DEFAULT):
    """ATP-splitting detachment flux per bridge over Q1 at the isometric maximum (ρ = f_L = 1), 1/s.

    DM models: the Gaussian-closure flux at Q̂ over Q̂1; full Huxley: the exact g1 f1/(2(f1+g1)) over 1/4 (the
    isometric distribution lies on (0, 1], so nothing is forced off).
    """
    params = preset(params)
    if getattr(model, "distribution", model == "huxley"):
        return params.g1 * params.f1 / (2.0 * (params.f1 + params.g1)) / huxley_isometric_q1(params.f1, params.g1)
    q = params.q_hat
    cycling, forced = dm_detachment_fluxes(q[0], q[1], q[2], params.g1, params.g2, params.g3)
    return (cycling + (forced if energetics.forced_detachment_atp else 0.0)) / q[1]


@dataclass(frozen=True)
class Calibration:
    """The two free scales of the mechanistic model, calibrated on the isometric CaFaXC maximum."""

    bridge_force: float  # N, force of one attached bridge at unit strain ξ = 1 (k h)
    calcium_content: float  # mol Ca²⁺ per kg muscle per unit calcium state
    mass: float  # kg
    isometric_rate: float  # W, total at the isometric maximum (target)

    def summary(self, params):
        params = preset(params)
        n_par = params.f_max / (params.q_hat[1] * self.bridge_force)
        n_total = n_par * 2.0 * params.l_opt / params.sarcomere
        return {"bridge_force_pN": self.bridge_force * 1e12, "bridge_stiffness_pN_per_nm": self.bridge_force / params.reach * 1e3,
                "bridges_per_kg": n_total / self.mass, "myosin_heads_umol_per_kg": n_total / self.mass / AVOGADRO * 1e6,
                "calcium_umol_per_kg": self.calcium_content * 1e6, "mass_kg": self.mass,
                "isometric_rate_w": self.isometric_rate, "isometric_rate_w_per_kg": self.isometric_rate / self.mass}


def calibrate(params="human-quadriceps", energetics=DEFAULT):
    """Bridge force and calcium content that give ``isometric_atp_rate`` with ``calcium_share`` of it for calcium.

    Evaluated at the isometric maximum of the CaFaXC (DM) model: c = r = 1, f_L = 1 (docs/model.md §7.5), where the
    calcium removal flux is 1/τ_deact and the cross-bridge flux is Φ̂ = (flux/Q1) Q̂1. Uses isometric data only.
    """
    params = preset(params)
    mass = muscle_mass(params, energetics)
    total = energetics.isometric_atp_rate * energetics.atp_molar_energy * mass
    xb = (1.0 - energetics.calcium_share) * total
    ca = energetics.calcium_share * total
    flux_per_q1 = isometric_flux_per_q1(params, "cafaxc", energetics)
    n_series = 2.0 * params.l_opt / params.sarcomere
    # xb = ΔG · F_max/(Q̂1 F_xb) · n_series · Φ̂  with Φ̂ = flux_per_q1 · Q̂1
    bridge_force = energetics.atp_energy * params.f_max * n_series * flux_per_q1 / xb
    calcium_content = 2.0 * ca * params.tau_deact / (energetics.atp_molar_energy * mass)
    return Calibration(bridge_force, calcium_content, mass, total)


# ---- tabulation over a result ---------------------------------------------------------------------------------

_dm_flux_table = SharedKernel("dm_flux_table")  # compiled `cafaxc.engines.energy_tables` functions
_release_table = SharedKernel("release_table")
_recruited_table = SharedKernel("recruited_table")


_rfd_recruited_table = SharedKernel("rfd_recruited_table")
_lichtwark_table = SharedKernel("lichtwark_table")


@dataclass
class EnergyRates:
    """Energy-rate series of one run (W) on the result's time grid, and their integrals (J).

    ``rates`` holds every component; ``energy`` is the total metabolic rate, ``work`` the CE mechanical power
    (−F_CE v_CE) and ``heat`` = energy − work. ``components`` names the parts that add up to ``energy``.
    """

    method: str
    t: np.ndarray
    rates: dict
    components: tuple
    mass: float
    calibration: Calibration | None = None
    fluxes: dict = field(default_factory=dict)  # detachment per bridge (1/s): cycling (ξ < 1) and forced (ξ ≥ 1)

    @property
    def energy(self):
        return self.rates["energy"]

    @property
    def work(self):
        return self.rates["work"]

    @property
    def heat(self):
        return self.rates["heat"]

    def integrals(self):
        """Every series integrated over the run by the trapezoid rule, in J."""
        return {k: float(np.trapezoid(v, self.t)) for k, v in self.rates.items()}

    def work_split(self):
        """CE work done (positive, shortening) and absorbed (negative, lengthening) over the run, in J."""
        w = self.rates["work"]
        return {"positive": float(np.trapezoid(np.maximum(w, 0.0), self.t)),
                "negative": float(np.trapezoid(np.minimum(w, 0.0), self.t))}

    def breakdown(self):
        """Share of each component in the integrated energy (fractions of ``energy``)."""
        total = self.integrals()
        return {k: total[k] / total["energy"] for k in self.components}

    def columns(self):
        """(names, arrays) of CSV columns: ``E_<series>_W``."""
        names = [f"E_{k}_W" for k in self.rates]
        return names, list(self.rates.values())


def _activation_name(result):
    for name in ("a", "r"):
        if name in result.states:
            return name
    raise ParameterError(f"model '{result.model}' has no activation state")


def _fibre_velocity(result):
    v = result.extra.get("v_ce")
    if v is None:
        velocity = result.extra.get("velocity")
        if velocity is None:
            raise ParameterError("this result carries no fibre velocity; energetics needs a result of simulate()")
        v = velocity()
        result.extra["v_ce"] = v
    return np.asarray(v, float)


def _overlap(result, params):
    opts = result.options
    l_ce = result.states["l_ce"]
    if opts is not None and opts.fixed_overlap is not None:
        return np.full_like(l_ce, opts.fixed_overlap)
    return np.array([force_length(l, params.l_opt, params.fl_width) for l in l_ce])


def energy_rates(result, method="mechanistic", energetics=None):
    """Energy-rate series of ``result`` (a `Result`) by ``method`` (one of `METHODS`).

    mechanistic (dm, cafaxc, huxley): calcium = SR-pump ATP from the first activation state (c, or a), crossbridge
    = g-pathway detachment ATP, split into ``crossbridge_force_level`` (the isometric turnover at the same force)
    and ``crossbridge_work`` (the rest); umberger2003 / bhargava2004 / lichtwark2005 (any model): the published
    heat terms driven by excitation, activation (a, or facilitation r), fibre length, velocity and CE force.
    """
    energetics = DEFAULT if energetics is None else energetics
    if not isinstance(energetics, EnergeticsParameters):
        raise ParameterError("'energetics' must be an EnergeticsParameters instance or None")
    if method not in METHODS:
        raise ParameterError(f"unknown energetics method {method!r}; choose one of: {', '.join(METHODS)}")
    ignored = [name for name in MECHANISTIC_OPTIONS if getattr(energetics, name)] if method != "mechanistic" else []
    if ignored:
        raise ParameterError(f"energetics option '{ignored[0]}' is a mechanism of the mechanistic energetics, which "
                             f"method '{method}' would ignore; use method 'mechanistic' or leave it off")
    params = result.params
    mass = muscle_mass(params, energetics)
    v_ce = _fibre_velocity(result)
    f_ce = np.asarray(result.F_ce, float)
    work = ce_power(f_ce, v_ce)
    if method == "mechanistic":
        return _mechanistic(result, params, energetics, mass, work)
    u = np.maximum(np.asarray(result.u, float), result.settings.u_min)
    act = np.asarray(result.states[_activation_name(result)], float)
    l_norm = result.states["l_ce"] / params.l_opt
    f_l = _overlap(result, params)
    if method == "lichtwark2005":
        return _lichtwark(result, params, energetics, mass, work, u, act, f_l, v_ce)
    if method == "umberger2003":
        am = np.empty_like(u)
        sl = np.empty_like(u)
        for i in range(u.size):
            am[i], sl[i] = umberger2003_rates(u[i], act[i], l_norm[i], v_ce[i] / params.l_opt, f_l[i], params.v_max,
                                              energetics.slow_fraction, energetics.aerobic_factor, mass)
        sl = _probe_limits(am, sl, work, mass, energetics)
        heat = am + sl
        rates = {"activation_maintenance": am, "shortening": sl, "work": work, "energy": heat + work, "heat": heat}
        return _flag_negative(EnergyRates(method, result.t.copy(), rates,
                                          ("activation_maintenance", "shortening", "work"), mass))
    act_h = np.empty_like(u)
    maint = np.empty_like(u)
    short = np.empty_like(u)
    f_iso = act * f_l * params.f_max
    for i in range(u.size):
        act_h[i], maint[i], short[i] = bhargava2004_rates(
            u[i], l_norm[i], v_ce[i], f_ce[i], f_iso[i], energetics.slow_fraction, mass, energetics.activation_slow,
            energetics.activation_fast, energetics.maintenance_slow, energetics.maintenance_fast)
    short = _probe_limits(act_h + maint, short, work, mass, energetics)
    heat = act_h + maint + short
    rates = {"activation": act_h, "maintenance": maint, "shortening": short, "work": work, "energy": heat + work,
             "heat": heat}
    return _flag_negative(EnergyRates(method, result.t.copy(), rates,
                                      ("activation", "maintenance", "shortening", "work"), mass))


def stimulation_time(t, u, u_min):
    """Time since the stimulation began (s) on the grid t: the excitation u above its floor u_min counts as
    stimulated, and the clock restarts each time u rises from the floor (0 while at the floor)."""
    t = np.asarray(t, float)
    on = np.asarray(u, float) > u_min * (1.0 + 1e-9) + 1e-12
    index = np.arange(t.size)
    first = on & ~np.r_[False, on[:-1]]  # the excitation left its floor during the interval before this sample
    begun = np.maximum.accumulate(np.where(first, index, 0))
    start = np.where(begun > 0, t[np.maximum(begun - 1, 0)], t[0] if t.size else 0.0)
    return np.where(on, t - start, 0.0)


def _lichtwark(result, params, energetics, mass, work, u, act, f_l, v_ce):
    """Lichtwark & Wilson (2005) heat rates (`lichtwark2005_rates`) and the CE work; no probe limits (the model has
    none): a fast stretch can make the total negative, flagged like the other models."""
    arrays = (np.ascontiguousarray(x, dtype=float) for x in (act, f_l, v_ce / params.l_opt,
                                                             stimulation_time(result.t, u, result.settings.u_min)))
    parts = _lichtwark_table(*arrays, energetics.lichtwark_labile_heat, params.v_max, params.hill_curvature,
                             params.hill_asymptote, params.hill_slope_factor, energetics.lichtwark_curvature,
                             params.f_max, params.l_opt)
    heat = parts[0] + parts[1] + parts[2]
    rates = {"activation": parts[0], "maintenance": parts[1], "shortening": parts[2], "work": work,
             "energy": heat + work, "heat": heat}
    return _flag_negative(EnergyRates("lichtwark2005", result.t.copy(), rates,
                                      ("activation", "maintenance", "shortening", "work"), mass),
                          "the Lichtwark & Wilson model, as published, has no limit on the total (the heat of a "
                          "stretch is half the work absorbed)")


def _probe_limits(other_heat, short, work, mass, energetics):
    """Shortening heat after OpenSim 4.6's two probe limits, in their order: heat + work ≥ 0
    (``forbid_negative_total_power``), then total heat ≥ 1 W/kg (``enforce_minimum_heat_rate``); both charged to
    the shortening heat so that the components still add up to the total."""
    short = np.array(short, float)
    for i in range(short.size):
        if energetics.forbid_negative_total_power:
            short[i] = nonnegative_total_shortening(other_heat[i], short[i], work[i])
        if energetics.enforce_minimum_heat_rate:
            short[i] = umberger2003_heat_floor(other_heat[i], short[i], mass)
    return short


NEGATIVE_ADVICE = ("keep forbid_negative_total_power=True (OpenSim's default) for a physical total")


def _flag_negative(rates, advice=NEGATIVE_ADVICE):
    """Warn when the integrated metabolic energy of a run is negative (a muscle creating energy)."""
    total = rates.integrals()["energy"]
    if total < 0.0:
        warnings.warn(f"energetics method '{rates.method}': the integrated metabolic energy is {total:.4g} J, "
                      f"negative, so the muscle creates energy; {advice}", RuntimeWarning, stacklevel=3)
    return rates


def _mechanistic(result, params, energetics, mass, work):
    from .models import get_model

    model = get_model(result.model)
    if "Q1" not in model.state_names:
        raise ParameterError(f"model '{result.model}' has no cross-bridges, so it cannot give cross-bridge ATP; "
                             "use a cross-bridge model (dm, cafaxc, huxley) or method 'umberger2003'/'bhargava2004'/"
                             "'lichtwark2005'")
    cal = calibrate(params, energetics)
    q1_max = model.q1_max(params)
    rho = np.asarray(result.states["r" if "r" in result.states else "a"], float)
    calcium_state = np.asarray(result.states["c" if "c" in result.states else "a"], float)
    q0, q1, q2 = (np.ascontiguousarray(result.states[k], dtype=float) for k in ("Q0", "Q1", "Q2"))
    if model.distribution:
        cycling = np.asarray(result.extra["detachment_cycling"], float)
        forced = np.asarray(result.extra["detachment_forced"], float)
    else:
        table = _dm_flux_table(np.ascontiguousarray(rho), q0, q1, q2, params.mu, params.g1, params.g2, params.g3)
        cycling, forced = table[:, 0], table[:, 1]
    flux = cycling + forced if energetics.forced_detachment_atp else cycling
    if energetics.relengthening_atp:
        flux = np.where(_fibre_velocity(result) > 0.0, np.maximum(flux, _attached_cycling_flux(params, model, rho, q0,
                                                                                             energetics)), flux)
    xb = np.array([crossbridge_atp_power(f, params.f_max, q1_max, cal.bridge_force, params.l_opt, params.sarcomere,
                                         energetics.atp_energy) for f in flux])
    if energetics.calcium_release or energetics.fibre_pools:  # arithmetic only: the same numbers as the loop below
        calcium = calcium_atp_power(_pumped_calcium(result, params, energetics, calcium_state), params.tau_deact,
                                    cal.calcium_content, mass, energetics.atp_molar_energy)
    else:
        calcium = np.array([calcium_atp_power(c, params.tau_deact, cal.calcium_content, mass,
                                              energetics.atp_molar_energy) for c in calcium_state])
    # isometric turnover at the same CE force and overlap: ρ_iso f_L = Q1/Q1_max, flux = s(ρ_iso) ρ_iso f_L Φ̂
    f_l = _overlap(result, params)
    level = np.maximum(q1, 0.0) / q1_max
    rho_iso = np.minimum(level / np.maximum(f_l, 1e-12), 1.0)
    flux_iso = rate_scale(rho_iso, params.mu) * level * q1_max * isometric_flux_per_q1(params, model, energetics)
    xb_level = np.array([crossbridge_atp_power(f, params.f_max, q1_max, cal.bridge_force, params.l_opt,
                                               params.sarcomere, energetics.atp_energy) for f in flux_iso])
    energy = calcium + xb
    rates = {"calcium": calcium, "crossbridge": xb, "crossbridge_force_level": xb_level,
             "crossbridge_work": xb - xb_level, "work": work, "energy": energy, "heat": energy - work}
    return EnergyRates("mechanistic", result.t.copy(), rates, ("calcium", "crossbridge"), mass, cal,
                       {"cycling": cycling, "forced": forced})


def _attached_cycling_flux(params, model, rho, q0, energetics):
    """ATP flux per bridge if the attached bridges (Q0) cycled at their isometric rate: s(ρ) Q0 Φ̂/Q̂0, 1/s."""
    if model.distribution:
        q0_iso = params.f1 / (params.f1 + params.g1)
        per_q1 = isometric_flux_per_q1(params, model, energetics) * huxley_isometric_q1(params.f1, params.g1)
    else:
        q0_iso = params.q_hat[0]
        per_q1 = isometric_flux_per_q1(params, model, energetics) * params.q_hat[1]
    return rate_scale(rho, params.mu) * np.maximum(q0, 0.0) * per_q1 / q0_iso


def _pumped_calcium(result, params, energetics, calcium_state):
    """The calcium the SR pump removes, in calcium-state units (its removal flux is this / τ_deact).

    Default: the model's calcium state; ``calcium_release``: the released-calcium pool driven by the excitation;
    ``fibre_pools``: either one weighted by the fibre type of the recruited fibres.
    """
    weigh = energetics.fibre_pools
    if not energetics.calcium_release:
        if not weigh:
            return calcium_state
        return recruitment_weighting(result.t, calcium_state, energetics)
    return released_calcium(result.t, result.u, params, energetics, result.settings.u_min)


def recruitment_weighting(t, x, energetics):
    """Calcium moved per unit of ``x`` (the calcium state, or the excitation) with the fibre pools recruited in order;
    with ``rfd_recruitment`` each contraction's thresholds are scaled by its rise time (`contractions`)."""
    x = np.ascontiguousarray(x, dtype=float)
    if not energetics.rfd_recruitment:
        return _recruited_table(x, energetics.slow_fraction, energetics.fast_calcium_ratio)
    peak, rise = contractions(t, x)
    return _rfd_recruited_table(x, peak, rise, energetics.ballistic_rise_time, energetics.ramp_rise_time,
                                energetics.slow_fraction, energetics.fast_calcium_ratio)


CONTRACTION_PROMINENCE = 0.1
"""A contraction is a peak of the signal rising by at least this share of the signal's largest value."""


def contractions(t, x):
    """(peak, rise time) of the contraction each sample belongs to: peaks of x of prominence ≥ 10 % of its maximum
    (the run's ends count), a contraction running from the trough before its peak to the trough before the next;
    rise time from 10 % of its rise to the peak, the first sample of a flat top (s)."""
    from scipy.signal import find_peaks

    t = np.asarray(t, float)
    x = np.asarray(x, float)
    top = float(np.max(x)) if x.size else 0.0
    peak = np.zeros(x.size)
    rise = np.full(x.size, np.inf)
    if x.size == 0 or top <= 0.0:
        return peak, rise
    low = float(np.min(x)) - top
    _, found = find_peaks(np.r_[low, x, low], prominence=CONTRACTION_PROMINENCE * top, plateau_size=1)
    peaks = found["left_edges"] - 1  # a flat top is reached at its first sample
    troughs = [int(np.argmin(x[(peaks[j - 1] if j else 0):peaks[j] + 1])) + (peaks[j - 1] if j else 0)
               for j in range(peaks.size)]
    for j, (k, trough) in enumerate(zip(peaks, troughs)):
        end = troughs[j + 1] if j + 1 < peaks.size else x.size
        start = 0 if j == 0 else trough
        onset_level = x[trough] + 0.1 * (x[k] - x[trough])
        onset = trough + int(np.argmax(x[trough:k + 1] >= onset_level))
        peak[start:end] = x[k]
        rise[start:end] = t[k] - t[onset]
    return peak, rise


def released_calcium(t, u, params, energetics=None, u_min=0.0, power=False):
    """Released myoplasmic calcium (calcium-state units) of the ``calcium_release`` model over an excitation u(t).

    t: increasing times in s (from rest), u: excitation on them; the excitation floor u_min (a numerical floor,
    docs/model.md §3) fires no action potential, so the rate is (u − u_min)⁺/w. With ``power`` the SR-pump ATP rate
    in W instead (2 Ca²⁺ per ATP on the removal flux R/τ_deact, the calibrated calcium content).
    """
    params = preset(params)
    energetics = DEFAULT if energetics is None else energetics
    t = np.asarray(t, float)
    u = np.asarray(u, float)
    if t.ndim != 1 or t.shape != u.shape or t.size < 2 or not (np.all(np.isfinite(t)) and np.all(np.isfinite(u))) \
            or np.any(np.diff(t) <= 0):
        raise ParameterError("released_calcium: 't' (s) and 'u' must be 1-D finite arrays of the same length "
                             "(at least 2) with 't' strictly increasing")
    u = np.ascontiguousarray(np.maximum(u - u_min, 0.0))
    amount = u if not energetics.fibre_pools else recruitment_weighting(t, u, energetics)
    pool = _release_table(np.ascontiguousarray(t, dtype=float), u, np.ascontiguousarray(amount),
                          energetics.action_potential_width, energetics.release_depletion,
                          energetics.release_recovery, params.tau_deact, energetics.release_anchor)
    if not power:
        return pool
    cal = calibrate(params, energetics)
    return calcium_atp_power(pool, params.tau_deact, cal.calcium_content, cal.mass, energetics.atp_molar_energy)


# ---- steady isovelocity energetics (Fenn effect, efficiency) ------------------------------------------------

@dataclass
class SteadyEnergetics:
    """Steady isovelocity contraction at full activation and overlap, per velocity (W and F/F_max)."""

    model: str
    v: np.ndarray  # ṽ in ℓ_opt/s, negative = shortening
    force: np.ndarray  # F/F_max
    calcium: np.ndarray  # W
    crossbridge: np.ndarray  # W
    forced: np.ndarray  # detachment beyond ξ = 1 per bridge, 1/s

    @property
    def energy(self):
        return self.calcium + self.crossbridge

    def work(self, params):
        """Mechanical power −F v in W (positive when shortening)."""
        params = preset(params)
        return -self.force * params.f_max * self.v * params.l_opt

    def efficiency(self, params):
        """work / energy (the contraction-coupling efficiency with ΔG_ATP; NaN where the muscle is stretched)."""
        w = self.work(params)
        return np.where(self.v < 0, w / self.energy, np.nan)

    def crossbridge_efficiency(self, params):
        """work / cross-bridge ATP energy alone (calcium left out, as in skinned fibres; NaN where stretched)."""
        w = self.work(params)
        return np.where(self.v < 0, w / self.crossbridge, np.nan)


def _dm_steady_moments(params, velocities):
    """DM steady states at imposed ṽ (ρ = f_L = 1, §7.6), marching outward from isometric."""
    from scipy.optimize import fsolve

    from .equations.crossbridge import dm_kinetics, dm_moment_rates

    rates = (params.f1, params.g1, params.g2, params.g3)
    out = np.empty((velocities.size, 3))
    order = np.argsort(np.abs(velocities), kind="stable")
    guesses = {1: np.array(params.q_hat), -1: np.array(params.q_hat)}
    reached = {1: 0.0, -1: 0.0}  # last solved velocity on each side of isometric
    step = 0.025 * params.v_max  # largest continuation step (a sparse or unordered grid is marched through)

    def solve(v, guess):
        w = v / params.gamma

        def residual(q):
            return dm_moment_rates(*dm_kinetics(q[0], q[1], q[2], 1.0, *rates), q[0], q[1], w)

        q, info, ier, msg = fsolve(residual, guess, xtol=1e-13, full_output=True)
        if max(abs(r) for r in residual(q)) > 1e-9 * params.f1:
            raise ParameterError(f"no DM steady state at velocity {v:.4g} l_opt/s: {msg}")
        return q

    for i in order:
        v = velocities[i]
        side = 1 if v >= 0 else -1
        n = max(1, int(np.ceil(abs(v - reached[side]) / step)))
        for vk in np.linspace(reached[side], v, n + 1)[1:]:
            guesses[side] = solve(vk, guesses[side])
        reached[side] = v
        out[i] = guesses[side]
    return out


def _huxley_steady_fluxes(params, v):
    """(cycling, forced) detachment per bridge of the analytic steady Huxley distribution (docs/model.md §6.1)."""
    from scipy.integrate import quad

    f1, g1, g2, g3 = params.f1, params.g1, params.g2, params.g3
    w = v / params.gamma
    fg = f1 + g1
    n0 = f1 / fg
    if w == 0:
        return g1 * n0 / 2.0, 0.0
    if w < 0:
        big_w = -w
        inside = quad(lambda x: g1 * x * n0 * (1.0 - math.exp(fg * (x * x - 1.0) / (2.0 * big_w))), 0.0, 1.0,
                      epsabs=1e-12, epsrel=1e-12, limit=200)[0]
        n_zero = n0 * (1.0 - math.exp(-fg / (2.0 * big_w)))
        return inside + n_zero * big_w, 0.0  # ∫_{−∞}^0 g2 n(0) e^{g2 ξ/W} dξ = n(0) W
    inside = quad(lambda x: g1 * x * n0 * (1.0 - math.exp(-fg * x * x / (2.0 * w))), 0.0, 1.0, epsabs=1e-12,
                  epsrel=1e-12, limit=200)[0]
    n_one = n0 * (1.0 - math.exp(-fg / (2.0 * w)))
    gg = g1 + g3

    def beyond(x):
        return (g1 * x + g3 * (x - 1.0)) * n_one * math.exp(-(gg * (x * x - 1.0) - 2.0 * g3 * (x - 1.0)) / (2.0 * w))

    return inside, quad(beyond, 1.0, np.inf, epsabs=1e-12, epsrel=1e-12, limit=200)[0]


STEADY_SPEED_LIMIT = 5.0
"""Largest |velocity| of `steady_energetics`, in units of the muscle's V_max (its DM states are marched from 0)."""


def steady_energetics(params="human-quadriceps", velocities=None, model="dm", energetics=None):
    """Energy rates of steady isovelocity contraction, tetanised (c = r = 1) at full overlap.

    model "dm": the DM steady state (Gaussian closure, §7.6); "huxley": the analytic Huxley distribution (§6.1),
    fluxes by quadrature. velocities: ṽ in ℓ_opt/s (default 61 values on [−V, V/2]).
    """
    from .equations.crossbridge import huxley_force_velocity

    params = preset(params)
    energetics = DEFAULT if energetics is None else energetics
    v = np.linspace(-params.v_max, 0.5 * params.v_max, 61) if velocities is None else np.asarray(velocities, float)
    if v.ndim != 1 or v.size == 0 or not np.all(np.isfinite(v)):
        raise ParameterError("'velocities' must be a non-empty 1-D array of finite velocities in l_opt/s")
    if np.max(np.abs(v)) > STEADY_SPEED_LIMIT * params.v_max:  # the DM steady states are marched out from 0
        raise ParameterError(f"'velocities' reach {np.max(np.abs(v)):g} l_opt/s; steady energetics covers |v| up to "
                             f"{STEADY_SPEED_LIMIT:g} V_max = {STEADY_SPEED_LIMIT * params.v_max:g} l_opt/s")
    if model not in ("dm", "huxley"):
        raise ParameterError(f"steady energetics: model must be 'dm' or 'huxley', got {model!r}")
    cal = calibrate(params, energetics)
    if model == "dm":
        q = _dm_steady_moments(params, v)
        fl = np.array([dm_detachment_fluxes(*qi, params.g1, params.g2, params.g3) for qi in q])
        q1_max, force = params.q_hat[1], q[:, 1] / params.q_hat[1]
    else:
        fl = np.array([_huxley_steady_fluxes(params, vi) for vi in v])
        q1_max = huxley_isometric_q1(params.f1, params.g1)
        force = np.array([huxley_force_velocity(vi, params.gamma, params.f1, params.g1, params.g2, params.g3)
                          for vi in v])
    flux = fl[:, 0] + (fl[:, 1] if energetics.forced_detachment_atp else 0.0)
    xb = np.array([crossbridge_atp_power(f, params.f_max, q1_max, cal.bridge_force, params.l_opt, params.sarcomere,
                                         energetics.atp_energy) for f in flux])
    calcium = np.full(v.size, calcium_atp_power(1.0, params.tau_deact, cal.calcium_content, cal.mass,
                                                energetics.atp_molar_energy))
    return SteadyEnergetics(model, v, force, calcium, xb, fl[:, 1])


def hill_shortening_energy(params, v, force):
    """Hill's (1938) extra energy rate of shortening above isometric, (F + a) v_s in W, with a = A F_max.

    v: ṽ (ℓ_opt/s, negative = shortening), force: F/F_max at that velocity; zero for lengthening.
    """
    params = preset(params)
    v = np.asarray(v, float)
    return np.where(v < 0, (np.asarray(force) + params.hill_curvature) * params.f_max * (-v) * params.l_opt, 0.0)


def elastic_energy(result):
    """(SE, PE) elastic energy series in J of a result (docs/energetics.md: work identity)."""
    from .equations.energetics import pe_energy, se_energy

    p = result.params
    l_ce = result.states["l_ce"]
    strain = (result.l_mt - l_ce - p.se_slack) / p.se_slack
    se = np.array([se_energy(e, p.se_toe_strain, p.se_toe_force, p.se_stiffness, p.se_shape) for e in strain])
    pe = np.array([pe_energy(l, p.l_opt, p.f_max, p.pe_slack, p.pe_max_length) for l in l_ce])
    return se * p.f_max * p.se_slack, pe
