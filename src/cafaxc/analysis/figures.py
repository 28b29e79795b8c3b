"""Figures of the paper's experiments (Figs 3, 4, 5, 7, 8, S1, S2, contributions) as PNG and PDF.

Data are drawn as markers, models as lines; every axis is labelled with its unit.

Figures are built as `matplotlib.figure.Figure` objects (no pyplot), inside a style context: importing
this module, or making a figure, never changes matplotlib's backend or the caller's ``rcParams``.

Section numbers (§) refer to docs/model.md.
"""
from __future__ import annotations

import functools
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.figure import Figure

from ..files import atomic_open

MODEL_COLOURS = {"hill": "#1f77b4", "huxley": "#d62728", "dm": "#2ca02c", "cafaxc": "#9467bd"}
DATA_STYLE = dict(linestyle="none", marker="o", markersize=3, markerfacecolor="none", color="0.3", alpha=0.9)
MAX_MARKERS = 70  # dense digitised traces are thinned to this many markers
STYLE = {"font.size": 9, "axes.spines.top": False, "axes.spines.right": False, "figure.dpi": 110,
         "savefig.dpi": 200, "legend.frameon": False}


def _styled(make):
    """Run a figure function inside ``matplotlib.rc_context(STYLE)``: the style applies to that figure only."""

    @functools.wraps(make)
    def wrapper(*args, **kwargs):
        with matplotlib.rc_context(STYLE):
            return make(*args, **kwargs)

    return wrapper


def _subplots(nrows=1, ncols=1, *, figsize, **kwargs):
    """A new figure and its axes, like ``pyplot.subplots`` but without pyplot's global state or backend."""
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(nrows, ncols, **kwargs)


def _save(fig, out_dir, name):
    out_dir = Path(out_dir)
    fig.tight_layout()
    paths = [out_dir / f"{name}.png", out_dir / f"{name}.pdf"]
    for p in paths:
        with atomic_open(p, "wb") as fh:  # a complete figure or the old one, never a truncated file
            fig.savefig(fh, format=p.suffix[1:])
    return paths[0]


def _data(ax, curve, label=None, marker="o"):
    """Data as markers (thinned for dense traces, NaN samples dropped)."""
    if curve is None:
        return
    ok = np.isfinite(curve.y)
    x, y = curve.x[ok], curve.y[ok]
    step = max(1, len(x) // MAX_MARKERS)
    ax.plot(x[::step], y[::step], label=label or curve.label, **{**DATA_STYLE, "marker": marker})


@_styled
def figure_fig3(exp, out_dir):
    grid, curves = exp.traces["first_order"]
    data = exp.traces.get("data", {})
    fig, ax = _subplots(figsize=(4.2, 3.0))
    for name, style in (("calcium", "-"), ("force", "--")):
        if name in data:
            ax.plot(data[name].x * 1e3, data[name].y, linestyle="none", marker="o" if name == "calcium" else "s",
                    markersize=2.5, color="0.35" if name == "calcium" else "0.6", label=data[name].label)
        tau = 2 if name == "calcium" else 50
        ax.plot(grid * 1e3, curves[name], style, color="k", label=f"first order, τ = {tau} ms")
    ax.set(xlabel="time (ms)", ylabel="normalised CaTrop or force (–)", xlim=(0, 200), ylim=(-0.05, 1.25))
    ax.legend(fontsize=7)
    ax.set_title("Fig 3: mouse EDL tetanus — calcium fast, force slow", fontsize=9)
    return _save(fig, out_dir, "fig3")


@_styled
def figure_conventional(exp, out_dir):
    """2 × 2: activation and force for fast (calcium-based) and slow (force-based) activation."""
    models = [k for k in exp.traces if k != "data"]
    data = exp.traces.get("data", {})
    fig, axes = _subplots(2, 2, figsize=(7.2, 5.2), sharex=True)
    for col, kind in enumerate(("fast", "slow")):
        ax_a, ax_f = axes[0, col], axes[1, col]
        for name in ("calcium_tetanus", "calcium_twitch"):
            if name in data:
                _data(ax_a, _ms(data[name]), "CaTrop data" if name == "calcium_tetanus" else None)
        _data(ax_f, _ms(data.get("tetanus")), "tetanus data")
        _data(ax_f, _ms(data.get("twitch")), "twitch data", marker="s")
        for model in models:
            tr = exp.traces[model][kind]
            colour = MODEL_COLOURS.get(model)
            ax_a.plot(tr["t"] * 1e3, tr["activation_tetanus"], color=colour, label=f"{model} tetanus")
            ax_a.plot(tr["t"] * 1e3, tr["activation_twitch"], color=colour, linestyle="--", label=f"{model} twitch")
            ax_f.plot(tr["t"] * 1e3, tr["tetanus"], color=colour, label=f"{model} tetanus")
            ax_f.plot(tr["t"] * 1e3, tr["twitch"], color=colour, linestyle="--", label=f"{model} twitch")
        label = "calcium-based (τ_act = 2 ms)" if kind == "fast" else "force-based (slow τ_act)"
        ax_a.set_title(label, fontsize=9)
        ax_a.set(ylabel="activation a (–)", ylim=(-0.05, 1.2))
        ax_f.set(xlabel="time (ms)", ylabel="normalised force (–)", ylim=(-0.05, 1.2),
                 xlim=(0, 150 if exp.name in ("fig4", "figS1") else 300))
    axes[0, 1].legend(fontsize=6, loc="lower right")
    axes[1, 1].legend(fontsize=6, loc="lower right")
    fig.suptitle(exp.title, fontsize=10)
    return _save(fig, out_dir, exp.name)


def _scaled(curve, factor):
    """The curve with its abscissa multiplied by ``factor`` (s → ms, m → cm)."""
    if curve is None:
        return None
    return type(curve)(curve.x * factor, curve.y, curve.label)


def _ms(curve):
    return _scaled(curve, 1e3)


@_styled
def figure_fig7(exp, out_dir):
    fig, axes = _subplots(2, 2, figsize=(7.2, 5.2), sharex="col")
    for col, species in enumerate(("human", "mouse")):
        tr = exp.traces[species]
        data = exp.traces.get(f"data_{species}", {})
        t = tr["t"] * 1e3
        ax_c, ax_f = axes[0, col], axes[1, col]
        for name in ("calcium_tetanus", "calcium_twitch"):
            if name in data:
                _data(ax_c, _ms(data[name]), "CaTrop data" if name == "calcium_tetanus" else None)
        ax_c.plot(t, tr["c_tetanus"], color="#ff7f0e", label="calcium c, tetanus")
        ax_c.plot(t, tr["c_twitch"], color="#ff7f0e", linestyle="--", label="calcium c, twitch")
        ax_c.plot(t, tr["r_tetanus"], color="#8c564b", label="facilitation r, tetanus")
        ax_c.plot(t, tr["r_twitch"], color="#8c564b", linestyle="--", label="facilitation r, twitch")
        _data(ax_f, _ms(data.get("tetanus")), "tetanus data")
        _data(ax_f, _ms(data.get("twitch")), "twitch data", marker="s")
        ax_f.plot(t, tr["tetanus"], color=MODEL_COLOURS["cafaxc"], label="CaFaXC tetanus")
        ax_f.plot(t, tr["twitch"], color=MODEL_COLOURS["cafaxc"], linestyle="--", label="CaFaXC twitch")
        ax_c.set(ylabel="state (–)", ylim=(-0.05, 1.2), title=f"{species}")
        ax_f.set(xlabel="time (ms)", ylabel="normalised force (–)", ylim=(-0.05, 1.2),
                 xlim=(0, 300 if species == "human" else 150))
        ax_c.legend(fontsize=6, loc="center right")
        ax_f.legend(fontsize=6, loc="center right")
    fig.suptitle(exp.title, fontsize=10)
    return _save(fig, out_dir, "fig7")


@_styled
def figure_fig8(experiments, out_dir):
    """Fig 8 panels: force–velocity, force–length, tetanus, twitch, force–frequency, low-pass gain and phase."""
    fig, axes = _subplots(3, 3, figsize=(8.4, 7.4))
    ax = axes.ravel()
    fv = experiments.get("force_velocity")
    if fv:
        v, f = fv.traces["model"]
        _data(ax[0], fv.traces.get("data"))
        ax[0].plot(v, f, color=MODEL_COLOURS["cafaxc"], label="CaFaXC")
        ax[0].set(xlabel="shortening velocity (m/s)", ylabel="force / F_max (–)", title="force–velocity")
        ax[0].legend(fontsize=6)
    fl = experiments.get("force_length")
    if fl:
        _data(ax[1], _scaled(fl.traces.get("data"), 100.0))
        for key, style in (("human-quadriceps", "-"), ("human-quadriceps-7140063", ":")):
            if key in fl.traces:
                l, f = fl.traces[key]
                ax[1].plot(l * 100, f, style, color=MODEL_COLOURS["cafaxc"], label=f"CaFaXC ({key})")
        ax[1].set(xlabel="fascicle length (cm)", ylabel="force / max (–)", title="force–length")
        ax[1].legend(fontsize=6)
    f7 = experiments.get("fig7")
    if f7:
        tr = f7.traces.get("fig8_window", f7.traces["human"])
        data = f7.traces.get("data_human", {})
        for i, (kind, title) in enumerate((("tetanus", "tetanus"), ("twitch", "twitch"))):
            _data(ax[3 + i], _ms(data.get(kind)))
            ax[3 + i].plot(tr["t"] * 1e3, tr[kind], color=MODEL_COLOURS["cafaxc"], label="CaFaXC")
            ax[3 + i].set(xlabel="time (ms)", ylabel="normalised force (–)", title=f"human {title}", xlim=(-50, 500))
            ax[3 + i].legend(fontsize=6)
    ff = experiments.get("force_frequency")
    if ff:
        rates, rel = ff.traces["model"]
        _data(ax[5], ff.traces.get("data"))
        ax[5].semilogx(rates, rel, color=MODEL_COLOURS["cafaxc"], label="CaFaXC")
        ax[5].set(xlabel="stimulation rate (Hz)", ylabel="ΔF / max ΔF (–)", title="force–frequency")
        ax[5].legend(fontsize=6)
    lp = experiments.get("lowpass")
    for i, (key, ylabel) in enumerate((("gain", "gain (scaled, –)"), ("phase", "phase (deg)"))):
        a = ax[6 + i]
        if lp and key in lp.traces:
            f_model, model, f_data, data = lp.traces[key]
            if data is not None:
                a.plot(f_data, data, **DATA_STYLE, label="experiment (van der Zee & Kuo 2021)")
            a.plot(f_model, model, "-o", markersize=3, color=MODEL_COLOURS["cafaxc"], label="CaFaXC")
            a.legend(fontsize=6)
        else:
            a.text(0.5, 0.5, "cyclic optimal-control study\nnot run", ha="center", va="center",
                   transform=a.transAxes, fontsize=8, color="0.4")
        a.set(xlabel="frequency (Hz)", ylabel=ylabel, title=f"low-pass {key}")
    contrib = experiments.get("contributions")
    if contrib:
        names = ("calcium", "facilitation", "cross-bridge", "contraction")
        for j, species in enumerate(("human", "mouse")):
            left = 0.0
            for name, share, colour in zip(names, contrib.traces[species]["shares"],
                                           ("#ff7f0e", "#8c564b", "#2ca02c", "#7f7f7f")):
                ax[2].barh(j, share * 100, left=left, color=colour, label=name if j == 0 else None)
                left += share * 100
        ax[2].set(yticks=[0, 1], yticklabels=["human", "mouse"], xlabel="share of force τ90 (%)",
                  title="rate-limiting contributions")
        ax[2].legend(fontsize=6, loc="lower right")
    ax[8].axis("off")
    fig.suptitle("Fig 8 — CaFaXC against the classic experiments", fontsize=10)
    return _save(fig, out_dir, "fig8")


@_styled
def figure_rates(exp, out_dir):
    fig, axes = _subplots(1, 2, figsize=(7.2, 3.0))
    for ax, species in zip(axes, ("human", "mouse")):
        tr = exp.traces[species]
        v_hill, f_hill = tr["hill"]
        ax.plot(v_hill, f_hill, color="k", label="Hill curve (§4.3)")
        ax.plot(tr["v"], tr["huxley"], color=MODEL_COLOURS["huxley"], linestyle="--", label="Huxley steady state")
        ax.plot(tr["v"], tr["dm"], color=MODEL_COLOURS["dm"], linestyle=":", label="DM steady state")
        ax.set(xlabel="fibre velocity (l_opt/s, + lengthening)", ylabel="force / F0 (–)", title=species,
               xlim=(tr["v"][0], tr["v"][-1]), ylim=(0, 1.6))
        ax.legend(fontsize=6)
    return _save(fig, out_dir, "rates")


@_styled
def figure_time_constants(exp, out_dir):
    data = exp.traces.get("data")
    if data is None:
        return None
    fig, axes = _subplots(1, 2, figsize=(7.2, 3.0))
    for ax, kind in zip(axes, ("tetanus", "twitch")):
        _data(ax, _ms(data[kind]))
        for model in ("cafaxc", "hill"):
            fit = exp.traces[model]
            curve = data[kind]
            ax.plot(curve.x * 1e3, curve.y + fit.residuals[kind], color=MODEL_COLOURS[model],
                    label=f"{model} fitted (R² {fit.r2[kind]:.3f})")
        ax.set(xlabel="time (ms)", ylabel="normalised force (–)", title=f"human {kind}")
        ax.legend(fontsize=6)
    return _save(fig, out_dir, "time_constants")


@_styled
def figure_energetics(exp, out_dir):
    """Energy rate and efficiency against velocity (DM, Huxley, Hill's heat) and the cost of cyclic force."""
    curves = exp.traces["steady"]
    params = exp.traces.get("params", "human-quadriceps")
    from ..energetics import hill_shortening_energy
    from ..parameters import preset

    p = preset(params)
    table = exp.traces.get("ablation")
    fig, axes = _subplots(1, 3 if table is None else 4, figsize=(13, 4.4) if table is None else (17.5, 4.4))
    ax = axes[0]
    for m, c in curves.items():
        i0 = int(np.argmin(np.abs(c.v)))
        ax.plot(-c.v / p.v_max, c.energy / c.energy[i0], color=MODEL_COLOURS[m], label=f"{m} (energy rate)")
        ax.plot(-c.v / p.v_max, c.crossbridge / c.crossbridge[i0], color=MODEL_COLOURS[m], ls=":", lw=1.0,
                label=f"{m} (cross-bridge ATP only)")
        if m == "dm":
            hill = (c.energy[i0] + hill_shortening_energy(p, c.v, c.force)) / c.energy[i0]
            ax.plot(-c.v[c.v < 0] / p.v_max, hill[c.v < 0], "k--", label="Hill 1938: E_iso + (F + a) v")
    ax.axhline(1.0, color="0.7", lw=0.8)
    ax.axhline(2.7, color="#d62728", ls="-.", lw=1.0,
               label="Potma & Stienen 1996, skinned rabbit psoas:\nATP rate up to ≈2.7× isometric")
    ax.set_xlabel("shortening velocity (V_max)")
    ax.set_ylabel("energy rate / isometric")
    ax.set_ylim(0, 4.6)
    ax.legend(fontsize=6, loc="upper left")
    ax = axes[1]
    for m, c in curves.items():
        ax.plot(-c.v / p.v_max, c.efficiency(p), color=MODEL_COLOURS[m], label=f"{m} (calcium included)")
        ax.plot(-c.v / p.v_max, c.crossbridge_efficiency(p), color=MODEL_COLOURS[m], ls=":", lw=1.0,
                label=f"{m} (cross-bridge ATP only)")
    ax.axhline(0.5, color="0.6", ls=":", label="Barclay 2015: ≈50 % cross-bridge maximum")
    ax.axhspan(0.21, 0.27, color="#d62728", alpha=0.15, label="He et al. 2000 (human fibres) maximum, 12 °C")
    ax.axhline(0.4, color="#d62728", ls="-.", lw=1.0, label="He et al. 2000 maximum, 20 °C (≈0.4)")
    ax.set_xlim(0, 1)
    ax.set_xlabel("shortening velocity (V_max)")
    ax.set_ylabel("efficiency work / (ΔG_ATP · ATP)")
    ax.set_ylim(0, 1.0)
    ax.legend(fontsize=6, loc="upper right")
    ax = axes[2]
    cost = exp.traces["cyclic"]
    freqs = np.array(sorted(cost))  # the cyclic frequencies the experiment ran (Hz)
    bottom = np.zeros(freqs.size)
    for key, colour, label in (("calcium", "#9467bd", "CaFaXC calcium"),
                               ("crossbridge_force_level", "#c5b0d5", "CaFaXC cross-bridge, force level"),
                               ("crossbridge_work", "#e7d4e8", "CaFaXC cross-bridge, work vs SE")):
        vals = np.array([cost[f]["cafaxc"][0][key] for f in freqs])
        ax.bar(freqs, vals, width=0.3, bottom=bottom, color=colour, label=label)
        bottom += vals
    for model, style in (("hill_umberger2003", "s-"), ("hill_bhargava2004", "o-"), ("hill_lichtwark2005", "^-")):
        if model not in cost[freqs[0]]:
            continue
        ax.plot(freqs, [cost[f][model][0]["energy"] for f in freqs], style, color=MODEL_COLOURS["hill"],
                mfc="none" if "umberger" not in model else None, label=model.replace("hill_", "Hill + "))
    ax.set_xlabel("cycle frequency (Hz)")
    ax.set_ylabel("net metabolic rate (W)")
    ax.legend(fontsize=7)
    if table is not None:
        _cost_per_cycle_panel(axes[3], table, exp.traces.get("per_leg_data", {}))
    return _save(fig, out_dir, "energetics")


def _cost_per_cycle_panel(ax, table, data):
    """Energy per cycle of one leg (J) against frequency: each ablation variant, the Hill models, the data."""
    styles = {"cafaxc.today": ("#9467bd", "-", "o"), "cafaxc.relengthening": ("#8c564b", "--", "v"),
              "cafaxc.calcium_release": ("#d62728", "-", "s"), "cafaxc.fibre_pools": ("#2ca02c", "--", "^"),
              "cafaxc.all": ("#000000", "-", "D"), "cafaxc.rfd_recruitment": ("#17becf", "-.", "<"),
              "cafaxc.all_four": ("#7f7f7f", "-.", "d"), "hill_umberger2003": (MODEL_COLOURS["hill"], ":", "s"),
              "hill_bhargava2004": (MODEL_COLOURS["hill"], ":", "o"), "hill_lichtwark2005": (MODEL_COLOURS["hill"], ":", "^"),
              "cafaxc_lichtwark2005": ("#9467bd", ":", "^")}
    for v, row in table.items():
        colour, ls, marker = styles.get(v, ("0.5", "-", "."))
        freqs = np.array(sorted(row["per_cycle_j"]))
        ax.plot(freqs, [row["per_cycle_j"][f] for f in freqs], ls=ls, marker=marker, color=colour, ms=4,
                label=v.replace("cafaxc.", "CaFaXC ").replace("cafaxc_", "CaFaXC + ").replace("hill_", "Hill + "))
    if data:
        f = np.array(sorted(data))
        ax.plot(f, [data[x] / x for x in f], "k*", ms=12, label="van der Zee & Kuo 2021 (per leg)")
    ax.set_yscale("log")
    ax.set_xlabel("cycle frequency (Hz)")
    ax.set_ylabel("net energy per cycle, one leg (J)")
    ax.legend(fontsize=6)


def make_figures(experiments, out_dir):
    """All figures for the experiments present; returns {name: png path}."""
    made = {}
    if "fig3" in experiments:
        made["fig3"] = figure_fig3(experiments["fig3"], out_dir)
    for name in ("fig4", "fig5", "figS1", "figS2"):
        if name in experiments:
            made[name] = figure_conventional(experiments[name], out_dir)
    if "fig7" in experiments:
        made["fig7"] = figure_fig7(experiments["fig7"], out_dir)
    if any(k in experiments for k in ("force_velocity", "force_length", "force_frequency", "fig7", "lowpass",
                                      "contributions")):
        made["fig8"] = figure_fig8(experiments, out_dir)
    if "rates" in experiments:
        made["rates"] = figure_rates(experiments["rates"], out_dir)
    if "energetics" in experiments:
        made["energetics"] = figure_energetics(experiments["energetics"], out_dir)
    if "time_constants" in experiments and figure_time_constants(experiments["time_constants"], out_dir):
        made["time_constants"] = Path(out_dir) / "time_constants.png"
    if "opensim_gait" in experiments and "tracking" in experiments["opensim_gait"].traces:
        made["opensim_gait_forces"] = figure_opensim_forces(experiments["opensim_gait"], out_dir)
        made["opensim_gait_tracking"] = figure_opensim_tracking(experiments["opensim_gait"], out_dir)
    if "opensim_gait" in experiments and "solve" in experiments["opensim_gait"].traces:
        made["opensim_gait_solve"] = figure_opensim_solve(experiments["opensim_gait"], out_dir)
    return made


def _muscle_grid(names, title, sharex=True):
    ncols = 6
    nrows = int(np.ceil(len(names) / ncols))
    fig, axes = _subplots(nrows, ncols, figsize=(13, 2.0 * nrows + 0.6), sharex=sharex, squeeze=False)
    fig.suptitle(title, fontsize=10)
    for ax in axes.ravel()[len(names):]:
        ax.set_visible(False)
    return fig, axes.ravel()


def _label_grid(axes, ylabel):
    """Axis labels on the outer panels of a 6-column muscle grid, and the legend on the first."""
    for ax in axes[::6]:
        ax.set_ylabel(ylabel, fontsize=8)
    for ax in axes[-6:]:
        ax.set_xlabel("time (s)", fontsize=8)
    axes[0].legend(fontsize=6, loc="upper right")


@_styled
def figure_opensim_forces(exp, out_dir):
    """18 panels: CMC's (OpenSim) tendon force, OpenSim's own forward run, cafaxc Hill and CaFaXC, same excitations."""
    tr = exp.traces
    fig, axes = _muscle_grid(tr["names"], "Tendon force from CMC's excitations: OpenSim's Millard muscles vs "
                                          "cafaxc (imported parameters, same paths)")
    styles = {"CMC": dict(color="0.55", lw=1.6, label="OpenSim, CMC (Actuation_force.sto)"),
              "OpenSim forward": dict(color="k", lw=0.8, ls="--", label="OpenSim, forward (prescribed)")}
    labels = {"cafaxc": "CaFaXC", "hill": "cafaxc Hill"}
    for ax, m in zip(axes, tr["names"]):
        for ref, (t, forces) in tr["refs"].items():
            ax.plot(t, forces[m], **styles.get(ref, {"label": ref}))
        for kind, (t, forces) in tr["runs"].items():
            ax.plot(t, forces[m], color=MODEL_COLOURS[kind], lw=0.9, label=labels.get(kind, kind))
        ax.axvspan(t[0], tr["window"][0], color="0.92", lw=0)
        ax.set_title(m, fontsize=8)
        ax.tick_params(labelsize=7)
    _label_grid(axes, "force (N)")
    return _save(fig, out_dir, "opensim_gait_forces")


@_styled
def figure_opensim_tracking(exp, out_dir):
    """18 panels: CMC's excitation vs the excitation CaFaXC needs to produce CMC's force on the same path."""
    tr = exp.traces
    fig, axes = _muscle_grid(tr["names"], "Excitation: CMC's vs what CaFaXC needs for CMC's force "
                                          "(lead: how much earlier, cross-correlation)")
    tc, controls = tr["controls"]
    for ax, m in zip(axes, tr["names"]):
        res = tr["tracking"].muscles[m]
        ax.plot(tc, controls[m], color="0.55", lw=1.2, label="CMC")
        ax.plot(res.t, res.excitation, color=MODEL_COLOURS["cafaxc"], lw=0.9, label="CaFaXC (tracked)")
        lead = tr["lead"][m]
        ax.set_title(f"{m}: lead {lead:.0f} ms" if np.isfinite(lead) else f"{m}: no lag within ±200 ms", fontsize=8)
        ax.set_ylim(0, 1.02)
        ax.tick_params(labelsize=7)
    _label_grid(axes, "excitation (–)")
    return _save(fig, out_dir, "opensim_gait_tracking")


SOLVE_COLOURS = {"so": "#ff7f0e", "opensim": "#8c564b", "cafac": "#17becf"}  # beside MODEL_COLOURS


@_styled
def figure_solved_excitations(solutions, reference=None, title="Excitations solved jointly at the joints"):
    """A panel per muscle: the excitations of joint solves (and a reference's, e.g. CMC's), and a panel of reserves.

    Parameters
    ----------
    solutions : dict
        label -> a solved motion (`cafaxc.control.redundancy.JointSolution`: ``t`` s, ``muscles``,
        ``excitation``, ``model``, ``converged``, ``status``, ``reserve_fraction()``, ``delays()``). An unconverged
        one is drawn dashed and labelled "not converged".
    reference : (label, times s, {muscle: excitation}), optional
        Drawn in grey under the solved excitations.

    Returns
    -------
    matplotlib.figure.Figure
        Panel titles give each converged dynamic solve's excitation-to-force lag (cross-correlation, ms); the last
        panel the RMS reserve of each coordinate as a percentage of its ID moment's RMS.
    """
    first = next(iter(solutions.values()))
    names = list(first.muscles)
    fig, axes = _muscle_grid(names + ["reserves"], title, sharex=False)  # the reserves panel has its own x
    for ax, m in zip(axes, names):
        if reference is not None and m in reference[2]:
            ax.plot(reference[1], reference[2][m], color="0.65", lw=0.7, label=reference[0])
        lags = []
        for label, s in solutions.items():
            if m not in s.muscles:
                continue
            k = list(s.muscles).index(m)
            ax.plot(s.t, s.excitation[:, k], color=MODEL_COLOURS.get(s.model, SOLVE_COLOURS.get(s.model, "k")),
                    lw=0.9, ls="-" if s.converged else "--", label=label if s.converged else f"{label} (not converged)")
            lag = s.delays()[m].lag
            if s.converged and s.model != "so" and np.isfinite(lag):
                lags.append(f"{label} {1e3 * lag:.0f}")
        ax.set_xlim(first.t[0], first.t[-1])
        ax.set_ylim(0, 1.02)
        ax.set_title(m + (f"\nu→F lag (ms): {', '.join(lags)}" if lags else ""), fontsize=7)
        ax.tick_params(labelsize=7)
    ax = axes[len(names)]
    coords = list(first.coordinates)
    width = 0.8 / len(solutions)
    percent = {label: [100 * s.reserve_fraction().get(c, np.nan) for c in coords] for label, s in solutions.items()}
    shown = [v for label, s in solutions.items() if s.converged for v in percent[label] if np.isfinite(v)]
    top = max(2.5 * max(shown, default=1.0), 2.0)  # an unconverged iterate's reserves can dwarf the others: clipped
    for i, (label, s) in enumerate(solutions.items()):
        x = np.arange(len(coords)) + i * width
        ax.bar(x, np.minimum(percent[label], top), width, color=MODEL_COLOURS.get(s.model, SOLVE_COLOURS.get(
            s.model, "k")), hatch=None if s.converged else "//", label=label)
        for xi, v in zip(x, percent[label]):
            if v > top:
                ax.text(xi, top, f"{v:.0f}", ha="center", va="bottom", fontsize=6)
    ax.set_ylim(0, 1.12 * top)
    ax.set_xticks(np.arange(len(coords)) + 0.4 - width / 2, [c.replace("_angle", "").replace("_flexion", "")
                                                            for c in coords], rotation=60, fontsize=6)
    ax.set_title("reserve RMS (% of ID RMS)", fontsize=7)
    ax.tick_params(labelsize=7)
    _label_grid(axes[:len(names)], "excitation (–)")
    shown = {}  # the legend names every line of the grid, not only the first panel's (a reference on later muscles)
    for panel in axes[:len(names)]:
        for handle, text in zip(*panel.get_legend_handles_labels()):
            shown.setdefault(text, handle)
    axes[0].legend(list(shown.values()), list(shown), fontsize=6, loc="upper right")
    fig.tight_layout()
    return fig


@_styled
def figure_opensim_solve(exp, out_dir):
    """The ``opensim_gait`` page's joint solves (`figure_solved_excitations`) beside CMC's excitations."""
    solved = exp.traces["solve"]
    return _save(figure_solved_excitations(solved["solutions"], solved["reference"], "Excitations solved jointly at "
                                           "the joints (right leg, right stance) beside CMC's; reserves"),
                 out_dir, "opensim_gait_solve")
