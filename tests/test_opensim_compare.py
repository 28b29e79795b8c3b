"""Side-by-side metrics on synthetic traces with a known lag and smoothing; OpenSim's own forward simulation
against the pipeline's Actuation_force.sto; force tracking on a recorded MTU path (round trip)."""
import math

import numpy as np
import pytest

from cafaxc.analysis.timing import compare_traces, cross_correlation_lag, first_order, smoothing_time_constant


def bumps(t):
    """A gait-like force: three Gaussian bursts of different widths and heights."""
    return (800 * np.exp(-0.5 * ((t - 0.4) / 0.05) ** 2) + 500 * np.exp(-0.5 * ((t - 0.9) / 0.09) ** 2)
            + 1200 * np.exp(-0.5 * ((t - 1.5) / 0.07) ** 2) + 50)


def test_a_solve_whose_forward_check_misses_is_not_reported_as_reached():
    """Review finding: `reached` looked at the collocated residual only (gastroc_l, 20 ms nodes: 0.66 % on the
    nodes, 1.58 % in the forward simulation of the excitation, reported "converged")."""
    from cafaxc.opensim.track import REACH_TOLERANCE, MuscleTrack

    t = np.linspace(0.0, 1.0, 101)
    target = 100.0 + 50.0 * np.sin(2 * np.pi * t)
    peak = target.max()

    def track(forward_offset):
        return MuscleTrack("m", t, np.full(t.size, 0.1), target, target.copy(), target + forward_offset * peak,
                           "Solve_Succeeded", True, 10, 1.0, residual=0.002)

    good, coarse = track(0.5 * REACH_TOLERANCE), track(2.5 * REACH_TOLERANCE)
    assert good.rms_error == pytest.approx(0.5 * REACH_TOLERANCE) and good.reached and good.verdict == "converged"
    assert coarse.rms_error == pytest.approx(2.5 * REACH_TOLERANCE) and not coarse.reached
    assert "forward simulation" in coarse.verdict and "2.5 %" in coarse.verdict


@pytest.mark.parametrize("lag", [0.037, -0.0213, 0.0])
def test_cross_correlation_recovers_a_known_shift(lag):
    t = np.arange(0.0, 2.0, 1e-3)
    ref, sig = bumps(t), bumps(t - lag)  # the signal comes `lag` seconds later
    assert cross_correlation_lag(t, ref, sig) == pytest.approx(lag, abs=2e-4)
    c = compare_traces(t, ref, t, sig)
    assert c.lag == pytest.approx(lag, abs=2e-4)
    assert c.peak_time_difference == pytest.approx(lag, abs=1.5e-3)  # peak times on the 1 ms grid
    assert c.peak_difference == pytest.approx(0.0, abs=1.0)


def test_no_lag_when_the_match_is_outside_the_range():
    t = np.arange(0.0, 2.0, 1e-3)
    assert math.isnan(cross_correlation_lag(t, bumps(t), bumps(t - 0.3), max_lag=0.2))
    assert cross_correlation_lag(t, bumps(t), bumps(t - 0.3), max_lag=0.4) == pytest.approx(0.3, abs=2e-4)


def test_first_order_matches_an_ode_solution():
    from scipy.integrate import solve_ivp

    t = np.arange(0.0, 2.0, 1e-3)
    tau = 0.04
    sol = solve_ivp(lambda s, x: (np.interp(s, t, bumps(t)) - x) / tau, (0, t[-1]), [bumps(t)[0]], t_eval=t,
                    rtol=1e-10, atol=1e-8, max_step=1e-3)
    assert np.max(np.abs(first_order(t, bumps(t), tau) - sol.y[0])) < 1e-3 * 1200


@pytest.mark.parametrize("tau", [0.015, 0.06])
def test_smoothing_time_constant_recovers_a_known_filter(tau):
    from scipy.integrate import solve_ivp

    t = np.arange(0.0, 2.0, 1e-3)
    ref = bumps(t)
    sol = solve_ivp(lambda s, x: (np.interp(s, t, ref) - x) / tau, (0, t[-1]), [ref[0]], t_eval=t, rtol=1e-10,
                    atol=1e-8, max_step=1e-3)
    sig = 0.7 * sol.y[0]  # smoothed and with a different gain
    assert smoothing_time_constant(t, ref, sig) == pytest.approx(tau, rel=0.02)
    c = compare_traces(t, ref, t, sig)
    assert c.tau == pytest.approx(tau, rel=0.02)
    assert 0.3 * tau < c.lag < 1.2 * tau  # a first-order filter delays these bursts by a little less than τ


def test_identical_traces_and_r2():
    t = np.linspace(0.0, 2.0, 777)  # not the comparison grid: resampled
    c = compare_traces(t, bumps(t), t, bumps(t))
    assert c.r2 == pytest.approx(1.0, abs=1e-12)
    assert c.lag == 0.0 and c.tau == pytest.approx(0.0, abs=1e-3)
    # R² against a constant offset of 10 % of the reference's standard deviation: 1 − 0.01 exactly
    grid = np.arange(0.0, 2.0, 1e-3)
    ref = bumps(grid)
    c = compare_traces(grid, ref, grid, ref + 0.1 * ref.std())
    assert c.r2 == pytest.approx(0.99, abs=1e-9)
    assert c.rms_difference == pytest.approx(0.1 * ref.std(), rel=1e-9)


def test_comparison_rejects_traces_that_do_not_overlap():
    from cafaxc import ParameterError

    t = np.linspace(0, 1, 100)
    with pytest.raises(ParameterError, match="overlap"):
        compare_traces(t, t, t + 5, t)
    with pytest.raises(ParameterError, match="strictly increasing"):
        compare_traces(t[::-1], t, t, t)


# ---- data-dependent: the Gait10dof18musc example ------------------------------------------------------------------

from cafaxc.data import default_data_dir  # noqa: E402
from cafaxc.settings import DEFAULT_SETTINGS  # noqa: E402

U_MIN = DEFAULT_SETTINGS.u_min  # the default excitation floor (docs/model.md §3.1)

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_data = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")


@pytest.fixture(scope="module")
def gait():
    from cafaxc.opensim import import_model, read_storage

    return (import_model(GAIT / "subject01.osim"), read_storage(GAIT / "walk_subject_MuscleAnalysis_Length.sto"),
            read_storage(GAIT / "walk_subject_Actuation_force.sto"))


@needs_data
def test_tracking_round_trip_on_a_recorded_path(gait):
    """Simulate vasti_r on its recorded path with a known excitation, track the force it produced, and recover
    the excitation (RMS within 0.03 of a 0.6 burst) and the force: the collocated force within 0.1 % of peak,
    a forward simulation of the recovered excitation within 1.5 % (measured 1.0 %: the Hermite–Simpson error
    of 10 ms nodes against the 2 ms calcium time constant, not a tracking error)."""
    from cafaxc import simulate
    from cafaxc.control.collocation import track_force
    from cafaxc.inputs import LengthTrajectory, Sampled

    model, lengths, _ = gait
    p = model.muscles["vasti_r"]
    t = np.linspace(0.0, 0.6, 61)  # 10 ms nodes
    fine = np.arange(0.0, 0.6005, 1e-3)
    path = LengthTrajectory(tuple(fine), tuple(np.interp(fine + 0.5, lengths.time, lengths.column("vasti_r"))))
    u_true = U_MIN + 0.6 * np.exp(-0.5 * ((t - 0.25) / 0.07) ** 2)
    run = simulate("cafaxc", p, Sampled(tuple(t), tuple(u_true), kind="linear"), path, t_out=t, rtol=1e-9,
                   atol=1e-12)
    target = run.F_se / p.f_max
    res = track_force(t, target, "cafaxc", p, mtu=path, output="F_se", initial="rest", tolerance=1e-8)
    assert res.success, res.status
    back = simulate("cafaxc", p, res.excitation(), path, t_out=t)
    inner = slice(0, -2)  # the last node's excitation acts only through the last half-interval: weakly determined
    assert res.rms_error < 1e-3
    assert np.sqrt(np.mean((back.F_se - run.F_se)[inner] ** 2)) < 0.015 * run.F_se.max()
    assert np.sqrt(np.mean((res.u - u_true)[inner] ** 2)) < 0.03
    assert abs(t[np.argmax(res.u)] - 0.25) <= 0.011  # the excitation's peak at the right node (±1)


def _rect_fem_path(lengths, start=0.6, duration=0.6):
    from cafaxc.inputs import LengthTrajectory

    fine = np.arange(0.0, duration + 5e-4, 1e-3)
    return LengthTrajectory(tuple(fine), tuple(np.interp(fine + start, lengths.time, lengths.column("rect_fem_l"))))


@needs_data
def test_tracking_recovers_an_excitation_across_the_pe_slack_length(gait):
    """rect_fem_l's recorded path (0.6–1.2 s) stretches the fibre from 0.78 to 1.22 ℓ_opt and back, across the PE
    slack length where the exact stiffness has a kink. A force made by a forward CaFaXC simulation (exact model) of
    a known excitation is tracked with the PE kink rounded over 1 % of ℓ_opt (as `cafaxc opensim track` does): IPOPT
    converges, the collocated force is within 0.1 % of peak (measured 0.02 %), the excitation within 0.03 RMS of
    the 0.5 burst (measured 0.006), its peak at the right node (±1)."""
    from cafaxc import simulate
    from cafaxc.control.collocation import track_force
    from cafaxc.inputs import Sampled
    from cafaxc.opensim.track import PE_SMOOTHING

    model, lengths, _ = gait
    p = model.muscles["rect_fem_l"]
    t = np.linspace(0.0, 0.6, 61)
    path = _rect_fem_path(lengths)
    u_true = U_MIN + 0.5 * np.exp(-0.5 * ((t - 0.25) / 0.07) ** 2)
    run = simulate("cafaxc", p, Sampled(tuple(t), tuple(u_true), kind="linear"), path, t_out=t, rtol=1e-9,
                   atol=1e-12)
    lam = run.states["l_ce"] / p.l_opt
    assert lam.min() < p.pe_slack - 0.1 and lam.max() > p.pe_slack + 0.1  # the kink is crossed, both ways
    res = track_force(t, run.F_se / p.f_max, "cafaxc", p, mtu=path, output="F_se", initial="rest", tolerance=1e-8,
                      pe_smoothing=PE_SMOOTHING)
    assert res.success, res.status
    inner = slice(0, -2)  # the last node's excitation acts only through the last half-interval
    assert res.rms_error < 1e-3
    assert np.sqrt(np.mean((res.u - u_true)[inner] ** 2)) < 0.03
    assert abs(t[np.argmax(res.u)] - 0.25) <= 0.011
    assert res.bound_limited(0.01, U_MIN) == (0, 0)


@needs_data
def test_an_unreachable_target_is_a_least_squares_answer_with_its_residual(gait):
    """A constant 1 % F_max target on rect_fem_l's stretched path: its passive force alone reaches 17 % F_max, so
    the target is infeasible. The solve converges to the least-squares answer, u = u_min where the passive force is
    above the target, and its residual equals (within 2 %, measured 0.2 %) the independent lower bound from a
    forward simulation at u = u_min: RMS of max(F(u_min) − target, 0). `track_one` reports it as converged but
    not reachable, naming the nodes held at u_min."""
    from cafaxc import simulate
    from cafaxc.control.collocation import track_force
    from cafaxc.inputs import Constant
    from cafaxc.opensim.track import PE_SMOOTHING, REACH_TOLERANCE, track_one

    model, lengths, _ = gait
    p = model.muscles["rect_fem_l"]
    t = np.linspace(0.0, 0.6, 61)
    path = _rect_fem_path(lengths)
    target = np.full(t.size, 0.01)
    floor = simulate("cafaxc", p, Constant(U_MIN), path, t_out=t).F_se / p.f_max
    assert floor.max() > 10 * target.max()
    bound = np.sqrt(np.mean(np.maximum(floor - target, 0.0) ** 2)) / target.max()
    res = track_force(t, target, "cafaxc", p, mtu=path, output="F_se", initial="rest", tolerance=1e-8,
                      pe_smoothing=PE_SMOOTHING)
    assert res.success, res.status
    assert res.rms_error == pytest.approx(bound, rel=0.02)
    n_floor, n_ceiling = res.bound_limited(REACH_TOLERANCE, U_MIN)
    assert n_ceiling == 0 and n_floor >= np.sum(floor - target > 0.05 * target.max()) - 2
    tr = track_one("rect_fem_l", p, t + 0.6, target * p.f_max, lengths.time, lengths.column("rect_fem_l"))
    assert tr.success and not tr.reached and tr.floor_nodes > 0
    assert tr.verdict.startswith("converged, target not reachable") and "u = u_min" in tr.verdict


@needs_data
def test_tracking_all_18_walking_muscles_converges(report):
    """The walking example: CMC's forces of all 18 muscles on their paths (20 ms nodes, as the report page), two
    processes. Every solve converges (before the PE kink was rounded, soleus_l and rect_fem_l cycled to IPOPT's
    limits). rect_fem_l's and rect_fem_r's CMC forces are below CaFaXC's passive force at u_min in mid-swing
    (checked here by a forward simulation at u = u_min): reported as not reachable, with nodes held at u_min.

    The tracking is the report page's own (`report`, tests/conftest.py): ``track_muscles`` of every muscle of
    subject01.osim on walk_subject_MuscleAnalysis_Length.sto and CMC's walk_subject_Actuation_force.sto, dt 0.02 s,
    ``parallel="process"``, computed once per session."""
    from cafaxc import simulate
    from cafaxc.inputs import Constant, LengthTrajectory
    from cafaxc.opensim import import_model, read_storage

    model = import_model(GAIT / "subject01.osim")
    lengths = read_storage(GAIT / "walk_subject_MuscleAnalysis_Length.sto")
    res = report[1]["opensim_gait"].traces["tracking"]
    assert report[1]["opensim_gait"].traces["names"] == list(model.muscles)
    assert len(res.muscles) == 18
    assert all(r.success for r in res.muscles.values()), res.statuses
    for m in ("rect_fem_l", "rect_fem_r"):
        tr, p = res.muscles[m], model.muscles[m]
        fine = np.arange(tr.t[0], tr.t[-1] + 5e-4, 1e-3)
        path = LengthTrajectory(tuple(fine - tr.t[0]), tuple(np.interp(fine, lengths.time, lengths.column(m))))
        passive = simulate("cafaxc", p, Constant(U_MIN), path, t_out=tr.t - tr.t[0]).F_se
        assert np.any(passive > tr.target + 0.05 * tr.target.max())  # CMC's force below the passive floor
        assert not tr.reached and tr.floor_nodes > 0 and "not reachable" in res.statuses[m]
    reached = [m for m, r in res.muscles.items() if r.reached]
    assert all(res.statuses[m] == "converged" for m in reached)


def _opensim_importable():
    import subprocess
    import sys

    try:
        out = subprocess.run([sys.executable, "-c", "import opensim"], capture_output=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return out.returncode == 0


@needs_data
def test_opensim_forward_child_reproduces_the_pipeline_forces(gait, tmp_path, monkeypatch):
    """OpenSim's own forward simulation (child process; coordinates and excitations prescribed) against the
    forces CMC's forward simulation wrote: same model, same excitations, but CMC's initial muscle states are not
    in the files, so the first 0.1 s are left out. Measured over 0.1–0.8 s: R² 0.63 (glut_max_l) to 0.99, median
    0.92 (the whole walk: 0.65 to 0.97, median 0.94). Asserted: the qualitative level, R² ≥ 0.6 for every muscle
    and a median ≥ 0.9."""
    if not _opensim_importable():
        pytest.skip("the opensim package (cafaxc[opensim]) is not installed")
    import casadi  # noqa: F401  (the parent may hold PyPI's CasADi: OpenSim runs in its own process)

    from cafaxc.opensim.forward import opensim_forward

    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path))
    _, _, actuation = gait
    res = opensim_forward(GAIT / "subject01.osim", GAIT / "walk_subject_Kinematics_q.sto",
                          GAIT / "walk_subject_controls.sto", end=0.8)
    assert res.info["integrate_seconds"] > 0 and res.info["end"] == pytest.approx(0.8)
    assert list((tmp_path / "opensim-forward").glob("*.sto")) == [res.path]
    assert sorted(p.name for p in res.path.parent.iterdir()) == [res.path.name, res.path.name + ".json"]  # no temporary
    r2 = {m: compare_traces(actuation.time, actuation.column(m), res.t, f, window=(0.1, 0.8)).r2
          for m, f in res.forces.items()}
    assert len(r2) == 18
    assert min(r2.values()) >= 0.6 and np.median(list(r2.values())) >= 0.9, r2
    again = opensim_forward(GAIT / "subject01.osim", GAIT / "walk_subject_Kinematics_q.sto",
                            GAIT / "walk_subject_controls.sto", end=0.8)  # from the cache: the same file
    assert again.path == res.path and np.array_equal(again.forces["vasti_r"], res.forces["vasti_r"])


def test_gait_page_is_skipped_without_data(tmp_path):
    from cafaxc.experiments.opensim_gait import run_opensim_gait

    exp = run_opensim_gait(tmp_path)  # a data directory without the OpenSim example
    assert exp.metrics == [] and "Skipped" in exp.notes[0]


@needs_data
def test_gait_page_on_two_muscles(tmp_path):
    """The report page on two muscles (no OpenSim forward run): CaFaXC develops force later than OpenSim's Millard
    muscle and than cafaxc's own Hill model with the same imported parameters (the paper's point); the figures,
    the per-muscle table and metrics.json keys are written."""
    import json

    from cafaxc.analysis.figures import make_figures
    from cafaxc.analysis.report import write_metrics, write_report
    from cafaxc.experiments.opensim_gait import run_opensim_gait

    exp = run_opensim_gait(DATA, forward=False, muscles=["vasti_r", "soleus_r"])
    m = {x.key: x.model for x in exp.metrics + exp.detail}
    for muscle in ("vasti_r", "soleus_r"):
        assert m[f"opensim_gait.{muscle}.lag_ms"] > m[f"opensim_gait.{muscle}.hill_lag_ms"] + 10
        assert m[f"opensim_gait.{muscle}.lag_ms"] > 10
        assert m[f"opensim_gait.{muscle}.r2_hill_vs_cmc"] > 0.5
    assert m["opensim_gait.tracking_solved"] == 2
    assert m["opensim_gait.median_excitation_lead_ms"] > 0  # CaFaXC must be excited earlier than CMC's muscles
    figures = make_figures({"opensim_gait": exp}, tmp_path)
    assert {"opensim_gait_forces", "opensim_gait_tracking"} <= set(figures)
    write_metrics({"opensim_gait": exp}, tmp_path / "metrics.json")
    keys = json.loads((tmp_path / "metrics.json").read_text())
    assert "opensim_gait.vasti_r.r2_cafaxc_vs_cmc" in keys and "opensim_gait.median_lag_ms" in keys
    write_report({"opensim_gait": exp}, figures, tmp_path / "report.html")
    page = (tmp_path / "report.html").read_text()
    solved = "solve" in exp.traces  # the joint solve of the page needs OpenSim's moment arms (or their cache)
    assert solved == ("opensim_gait_solve" in figures)
    assert "soleus_r" in page and page.count("<img") == 2 + solved
    if solved:
        assert exp.traces["solve"]["solutions"]["SO"].muscles == ("vasti_r", "soleus_r")


@needs_data
def test_cli_track_writes_excitations_and_refuses_bad_input(tmp_path, capsys):
    from cafaxc.cli import main
    from cafaxc.opensim import read_storage

    files = ["--osim", str(GAIT / "subject01.osim"), "--forces", str(GAIT / "walk_subject_Actuation_force.sto"),
             "--lengths", str(GAIT / "walk_subject_MuscleAnalysis_Length.sto")]
    out = tmp_path / "exc.sto"
    assert main(["opensim", "track", *files, "--muscles", "vasti_r,tib_ant_r", "--end", "0.4", "--out",
                 str(out)]) == 0
    table = read_storage(out)
    assert table.labels == ("vasti_r", "tib_ant_r")
    assert table.time[0] == pytest.approx(0.03) and table.time[-1] == pytest.approx(0.4)
    assert np.all((table.data >= 0.001 - 1e-12) & (table.data <= 1.0))
    err = capsys.readouterr().err
    assert "vasti_r" in err and "2 solves converged" in err
    before = out.read_bytes()
    # bad input: one sentence, nothing written
    cases = [(["--muscles", "vasti_r", "--out", str(out)], "already exists"),
             (["--muscles", "vasti_r", "--start", "5", "--out", str(tmp_path / "a.sto")], "do not overlap"),
             (["--muscles", "nope", "--out", str(tmp_path / "b.sto")], "nope")]
    for extra, message in cases:
        assert main(["opensim", "track", *files, *extra]) != 0
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err and err.count("\n") == 1, err
    bad = tmp_path / "forces.sto"  # a force file without the muscle's column
    bad.write_text("f\nendheader\ntime\tother\n0\t1\n1\t2\n")
    assert main(["opensim", "track", "--osim", str(GAIT / "subject01.osim"), "--forces", str(bad), "--lengths",
                 str(GAIT / "walk_subject_MuscleAnalysis_Length.sto"), "--muscles", "vasti_r", "--out",
                 str(tmp_path / "c.sto")]) != 0
    assert "has no column for muscle 'vasti_r'" in capsys.readouterr().err
    assert out.read_bytes() == before and not any((tmp_path / n).exists() for n in ("a.sto", "b.sto", "c.sto"))
