"""The joint solve on the ``opensim_gait`` report page and the correlations it (and benchmarks/bench_solve.py)
reports (issue 17: the reproduce page, the side-by-side with MocoInverse)."""
import dataclasses
import math

import numpy as np
import pytest

from cafaxc.analysis.timing import correlations
from cafaxc.data import default_data_dir
from cafaxc.parameters import ParameterError

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_gait = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")


def test_correlations_against_a_hand_computed_case():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    # x − x̄ = (−1.5, −0.5, 0.5, 1.5), y − ȳ = (−3.25, −1.25, 0.75, 3.75): r = 11.5 / √(5 · 26.75)
    r = correlations(t, {"a": [1, 2, 3, 4], "b": [4, 3, 2, 1], "flat": [0.001] * 4, "extra": [1, 2, 3, 5]}, t,
                     {"a": [2, 4, 6, 9], "b": [2, 4, 6, 9], "flat": [2, 4, 6, 9]})
    assert r["a"] == pytest.approx(11.5 / math.sqrt(5 * 26.75), abs=1e-12)  # 0.994393
    assert r["b"] == pytest.approx(-r["a"], abs=1e-12)
    assert math.isnan(r["flat"])  # a signal held at a bound: no correlation, not 0 or round-off
    assert "extra" not in r  # no reference of that name


def test_correlations_interpolate_the_reference_and_keep_to_its_range_and_the_window():
    t = np.linspace(0.0, 4.0, 9)
    x = np.where(t <= 2.0, t, 4.0 - t)  # a tent, peak at 2 s
    ref_t = np.array([0.5, 2.0, 3.0])  # linear between its samples: 2 t on 0.5–2 s, then falling by 1 per s
    ref = np.array([1.0, 4.0, 3.0])
    keep = (t >= 0.5) & (t <= 3.0)
    expected = np.corrcoef(x[keep], np.interp(t[keep], ref_t, ref))[0, 1]
    assert correlations(t, {"m": x}, ref_t, {"m": ref})["m"] == pytest.approx(expected, abs=1e-12)
    assert correlations(t, {"m": x}, ref_t, {"m": ref}, window=(0.5, 2.0))["m"] == pytest.approx(1.0, abs=1e-12)
    with pytest.raises(ParameterError, match="fewer than 3"):
        correlations(t, {"m": x}, ref_t, {"m": ref}, window=(2.9, 3.5))


def _page(muscles, models, window=(0.8, 1.1)):
    from cafaxc.analysis.records import Experiment
    from cafaxc.experiments.gait_solve import add_solve_section

    exp = Experiment("opensim_gait", "test")
    add_solve_section(exp, GAIT, muscles=muscles, window=window, models=models)
    return exp


@needs_gait
def test_the_page_metrics_are_those_of_the_solutions(tmp_path, monkeypatch):
    """The page's numbers recomputed from its solutions by hand (np.corrcoef against CMC's controls, the RMS of the
    reserves and of the moments), SO's reserves ~0 and CaFaXC converged on the three ankle muscles, the figure
    written; then the same page from the geometry cache with the opensim package hidden."""
    from cafaxc.analysis.figures import figure_solved_excitations, make_figures
    from cafaxc.opensim import geometry, opensim_available, read_storage

    if not opensim_available():
        pytest.skip("the opensim package is not installed (the first run needs it for the moment arms)")
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path / "cache"))
    muscles = ["gastroc_r", "soleus_r", "tib_ant_r"]
    exp = _page(muscles, ("so", "cafaxc"))
    metrics = {m.key: m.model for m in exp.metrics}
    solutions = exp.traces["solve"]["solutions"]
    assert set(solutions) == {"SO", "CaFaXC"} and solutions["CaFaXC"].converged
    controls = read_storage(GAIT / "walk_subject_controls.sto")
    for model, label in (("so", "SO"), ("cafaxc", "CaFaXC")):
        s = solutions[label]
        r = [np.corrcoef(s.excitation[:, k], np.interp(s.t, controls.time, controls.column(m)))[0, 1]
             for k, m in enumerate(s.muscles)]
        assert metrics[f"opensim_gait.solve.{model}.median_r_vs_cmc"] == pytest.approx(np.median(r), abs=1e-12)
        worst = max(np.sqrt(np.mean(s.reserves[:, j] ** 2)) / np.sqrt(np.mean(s.moments[:, j] ** 2))
                    for j in range(len(s.coordinates)))
        assert metrics[f"opensim_gait.solve.{model}.max_reserve_pct"] == pytest.approx(100 * worst, rel=1e-12)
        assert metrics[f"opensim_gait.solve.{model}.converged"] == 1.0
    # the ankle has all three muscles: SO balances it; the knee only gastroc_r (a flexor), so its reserve is large
    ankle = exp.traces["solve"]["metrics"]["SO"]["reserve_fraction"]
    assert ankle["ankle_angle_r"] < 1e-3 and ankle["knee_angle_r"] > 0.1
    lags = [v for v in exp.traces["solve"]["metrics"]["CaFaXC"]["lag"].values()]
    # the median over the muscles whose lag is defined (`cafaxc.analysis.delays`: NaN where the window cannot tell)
    assert metrics["opensim_gait.solve.cafaxc.median_lag_ms"] == pytest.approx(1e3 * np.nanmedian(lags))
    assert any(n.startswith("Excitation-to-force lag: the peak of the detrended cross-correlation") for n in exp.notes)
    assert exp.tables[-1][1] == ["model"] + list(solutions["SO"].coordinates)
    figures = make_figures({"opensim_gait": exp}, tmp_path)
    assert figures["opensim_gait_solve"].is_file()
    # an unconverged solve is drawn dashed and labelled so; the reserves panel gives each coordinate's RMS in %
    fig = figure_solved_excitations({"SO": solutions["SO"], "X": dataclasses.replace(solutions["CaFaXC"],
                                                                                     converged=False)})
    lines = {ln.get_label(): ln for ln in fig.axes[0].get_lines()}
    assert lines["X (not converged)"].get_linestyle() == "--" and lines["SO"].get_linestyle() == "-"
    bars = [p.get_height() for p in fig.axes[len(muscles)].patches]
    so_fraction = exp.traces["solve"]["metrics"]["SO"]["reserve_fraction"]
    assert bars[:len(so_fraction)] == pytest.approx([100 * v for v in so_fraction.values()])

    monkeypatch.setattr(geometry, "opensim_available", lambda: False)  # the cached geometry needs no OpenSim
    again = _page(muscles, ("so",))
    assert np.array_equal(again.traces["solve"]["solutions"]["SO"].excitation, solutions["SO"].excitation)
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path / "empty"))
    skipped = _page(muscles, ("so",))
    assert "solve" not in skipped.traces and skipped.notes[0].startswith("Joint solve skipped: ")
    assert "opensim" in skipped.notes[0]
