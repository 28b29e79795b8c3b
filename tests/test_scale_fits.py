"""Population fits on Dask and emcee posteriors, on synthetic recordings with known time constants."""
import csv
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("emcee")

from cafaxc import preset, simulate  # noqa: E402
from cafaxc.cli import main  # noqa: E402
from cafaxc.fitting.traces import _predict, twitch_tetanus_recordings  # noqa: E402
from cafaxc.inputs import Pulse, Step  # noqa: E402
from cafaxc.parameters import ParameterError, load_parameters  # noqa: E402
from cafaxc.scale.population import find_pairs  # noqa: E402
from cafaxc.scale.posterior import BatchPredictor, sample_posterior  # noqa: E402

T = np.linspace(0.005, 0.3, 40)


def _synthetic(truth, noise, seed):
    """(t, F_rel) twitch and tetanus of ``truth`` over the tetanic rise, with Gaussian noise of SD ``noise``."""
    rng = np.random.default_rng(seed)
    grid = np.union1d([0.0], T)
    tet = simulate("cafaxc", truth, Step(), t_out=grid)
    tw = simulate("cafaxc", truth, Pulse(), t_out=grid)
    f0, span = tet.F_se[0], tet.F_se.max() - tet.F_se[0]
    y_tet = (np.interp(T, grid, tet.F_se) - f0) / span + rng.normal(0, noise, T.size)
    y_tw = (np.interp(T, grid, tw.F_se) - f0) / span + rng.normal(0, noise, T.size)
    return (T, y_tw), (T, y_tet)


def _write_pair(folder, name, twitch, tetanus, scale=1000.0):
    for kind, (t, y) in (("twitch", twitch), ("tetanus", tetanus)):
        with open(folder / f"{name}_{kind}.csv", "w", newline="") as fh:
            csv.writer(fh).writerows(zip(t, y * scale + 5.0))  # arbitrary unit and baseline, as in a recording


TRUTHS = {"s1": (0.040, 0.050), "s2": (0.050, 0.070), "s3": (0.065, 0.085)}  # (tau_deact, tau_fac), s


def test_batch_fit_recovers_each_recording(tmp_path):
    data = tmp_path / "recordings"
    data.mkdir()
    base = preset("human-quadriceps")
    for k, (name, (td, tf)) in enumerate(TRUTHS.items()):
        _write_pair(data, name, *_synthetic(base.replace(tau_deact=td, tau_fac=tf), 0.003, k))
    out = tmp_path / "fits"
    assert main(["fit", "time-constants", "--batch", str(data), "--free", "tau_deact,tau_fac", "--starts", "1",
                 "--workers", "2", "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "summary.csv")))
    assert [r["name"] for r in rows] == list(TRUTHS)
    for r in rows:
        td, tf = TRUTHS[r["name"]]
        assert float(r["tau_deact"]) == pytest.approx(td, rel=0.05)
        assert float(r["tau_fac"]) == pytest.approx(tf, rel=0.05)
        assert float(r["r2_twitch"]) > 0.99 and float(r["r2_tetanus"]) > 0.99
        assert 0 < float(r["relative_se_tau_fac"]) < 0.1
        assert (r["quality"], r["problems"]) == ("acceptable", "")
        fitted = load_parameters(out / f"{r['name']}.toml")
        assert fitted.tau_fac == pytest.approx(float(r["tau_fac"]))
    assert (out / "distribution.png").stat().st_size > 5000


def test_batch_summary_states_a_poor_fit_as_the_single_fit_does(tmp_path, capsys):
    """The shared human recording with all three time constants free: tau_def runs to its 1 ms bound. The single
    fit refuses to write it (POOR); the batch summary said nothing of it (converged = True, no quality column)."""
    human = Path("/work/shared/data/human")
    if not human.is_dir():
        pytest.skip("the shared human data are not here")
    out = tmp_path / "fits"
    assert main(["fit", "time-constants", "--batch", str(human), "--starts", "1", "--workers", "1",
                 "--out", str(out)]) == 0
    problem = "'tau_def' = 0.001 sits at its lower bound 0.001, so the data do not determine it"
    (row,) = list(csv.DictReader(open(out / "summary.csv")))
    assert float(row["tau_def"]) == pytest.approx(0.001)
    assert (row["quality"], row["problems"]) == ("poor", problem)
    assert "fit quality: 0 acceptable, 1 POOR" in capsys.readouterr().out
    import tomllib

    fit = tomllib.loads((out / "human.toml").read_text())["fit"]
    assert fit["acceptable"] is False and fit["problems"] == [problem]
    single = main(["fit", "time-constants", "--twitch", str(human / "twitch.csv"), "--tetanus",
                   str(human / "tetanus.csv"), "--starts", "1", "--out", str(tmp_path / "one.toml")])
    assert single == 3 and problem in capsys.readouterr().err  # the same verdict


def test_batch_sources_and_bad_input(tmp_path):
    shared = Path(__file__).resolve().parents[2] / "shared" / "data" / "human"
    if not shared.is_dir():
        shared = Path("/work/shared/data/human")
    if shared.is_dir():  # the shared human recording is found as one pair named after its folder
        assert [(p.name, p.twitch.name) for p in find_pairs(shared)] == [("human", "twitch.csv")]
    table = tmp_path / "list.csv"
    table.write_text("name,twitch,tetanus\nA,a_tw.csv,a_tet.csv\n")
    assert find_pairs(table)[0].tetanus == tmp_path / "a_tet.csv"
    (tmp_path / "x_twitch.csv").write_text("0,1\n")
    with pytest.raises(ParameterError, match="has x_twitch.csv but no x_tetanus.csv"):
        find_pairs(tmp_path)
    with pytest.raises(ParameterError, match="does not exist"):
        find_pairs(tmp_path / "nothing")
    for name in ("../escape", "a/b", "", ".hidden"):  # the name becomes FITS/NAME.toml, written after every fit
        table.write_text(f"name,twitch,tetanus\n{name},a_tw.csv,a_tet.csv\n")
        with pytest.raises(ParameterError, match=r"list.csv, line 2: recording name .* cannot name its parameter "
                                                 r"file NAME.toml"):
            find_pairs(table)
    bad = tmp_path / "bad.csv"
    bad.write_text("who,what\n")
    with pytest.raises(ParameterError, match="header line 'name,twitch,tetanus'"):
        find_pairs(bad)


def test_vectorised_prediction_equals_the_serial_one():
    tw, tet = _synthetic(preset("human-quadriceps"), 0.0, 0)
    values = np.array([[0.05, 0.06], [0.03, 0.09]])
    batch = BatchPredictor(tw, tet, free=("tau_deact", "tau_fac"))(values)
    for i, (td, tf) in enumerate(values):
        serial = _predict("cafaxc", preset("human-quadriceps").replace(tau_deact=td, tau_fac=tf),
                          twitch_tetanus_recordings(tw, tet))
        for name in ("twitch", "tetanus"):
            assert np.allclose(batch[name][i], serial[name], rtol=0, atol=1e-9)


def test_posterior_covers_the_truth():
    """Synthetic data with known tau_fac and noise SD: both inside the 95 % intervals, after convergence."""
    truth = preset("human-quadriceps").replace(tau_fac=0.075)
    tw, tet = _synthetic(truth, 0.01, 3)
    post = sample_posterior(tw, tet, free=("tau_fac",), walkers=8, max_steps=4000, check_every=500, seed=1)
    assert post.converged, post.message
    lo, hi = post.interval["tau_fac"]
    assert lo < 0.075 < hi and hi - lo < 0.01
    for s in ("sigma_twitch", "sigma_tetanus"):
        lo, hi = post.interval[s]
        assert lo < 0.01 < hi
    assert min(post.ess.values()) > 100
    assert post.steps >= 50 * max(post.autocorr.values())


def test_posterior_refuses_to_report_an_unconverged_chain(tmp_path, capsys):
    tw, tet = _synthetic(preset("human-quadriceps"), 0.01, 4)
    for kind, (t, y) in (("twitch", tw), ("tetanus", tet)):
        np.savetxt(tmp_path / f"{kind}.csv", np.c_[t, y], delimiter=",")
    code = main(["fit", "time-constants", "--twitch", str(tmp_path / "twitch.csv"), "--tetanus",
                 str(tmp_path / "tetanus.csv"), "--free", "tau_fac", "--starts", "1", "--posterior", "--steps", "100",
                 "--out", str(tmp_path / "p.toml")])
    assert code == 2 and "NOT converged" in capsys.readouterr().err
    assert not (tmp_path / "p.toml").exists()


@pytest.mark.parametrize("extra, message", [
    (["--steps", "50"], "--steps must be at least 100 (a chain long enough to estimate its autocorrelation), got 50"),
    (["--walkers", "3"], "--walkers must be at least 6 (twice the 3 sampled parameters: the free time constants and "
                         "the two noise scales), got 3"),
    (["--starts", "0"], "--starts must be a positive integer, got '0'"),  # was '--workers must be …'
    (["--walkers", "x"], "--walkers must be a positive integer, got 'x'"),
])
def test_posterior_options_are_checked_before_the_fit(tmp_path, capsys, extra, message):
    """--steps below 100 was emcee's 'max_steps' sentence after the least-squares fit; walkers too few the same;
    every count option's error named --workers."""
    for kind in ("twitch", "tetanus"):
        np.savetxt(tmp_path / f"{kind}.csv", np.c_[T, T], delimiter=",")
    argv = ["fit", "time-constants", "--twitch", str(tmp_path / "twitch.csv"), "--tetanus", str(tmp_path / "tetanus.csv"),
            "--free", "tau_fac", "--posterior", "--out", str(tmp_path / "p.toml"), *extra]
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse
        code = exc.code
    err = capsys.readouterr()
    assert code == 2 and err.err.strip().endswith(message) and err.out == ""  # no fit summary printed: no work
    assert not (tmp_path / "p.toml").exists()


def test_a_params_files_settings_reach_batch_fits_and_posteriors(tmp_path):
    """--params FILE with a [settings] table: the single fit simulates with them, the batch fit and the posterior
    used the defaults (silently another fit: u_min = 0.05 moves tau_fac), and the written files lost them."""
    from cafaxc.parameters import load_settings
    from cafaxc.settings import NumericalSettings

    settings = NumericalSettings(u_min=0.05)
    base = preset("human-quadriceps")
    params_file = tmp_path / "base.toml"
    base.to_toml(params_file, settings=settings)
    tw, tet = _synthetic(base.replace(tau_fac=0.07), 0.003, 5)
    data = tmp_path / "rec"
    data.mkdir()
    _write_pair(data, "a", tw, tet)
    assert main(["fit", "time-constants", "--batch", str(data), "--params", str(params_file), "--free", "tau_fac",
                 "--workers", "1", "--out", str(tmp_path / "fits")]) == 0
    (row,) = list(csv.DictReader(open(tmp_path / "fits" / "summary.csv")))
    assert main(["fit", "time-constants", "--twitch", str(data / "a_twitch.csv"), "--tetanus",
                 str(data / "a_tetanus.csv"), "--params", str(params_file), "--free", "tau_fac",
                 "--out", str(tmp_path / "one.toml")]) == 0
    single = load_parameters(tmp_path / "one.toml").tau_fac
    assert float(row["tau_fac"]) == pytest.approx(single, rel=1e-9)
    assert load_settings(tmp_path / "fits" / "a.toml") == settings
    assert main(["fit", "time-constants", "--batch", str(data), "--free", "tau_fac", "--workers", "1",
                 "--out", str(tmp_path / "default")]) == 0
    (default,) = list(csv.DictReader(open(tmp_path / "default" / "summary.csv")))
    assert abs(float(default["tau_fac"]) / single - 1) > 1e-3  # the settings matter for this fit
    values = np.array([[0.05], [0.08]])
    batch = BatchPredictor(tw, tet, free=("tau_fac",), settings=settings)(values)
    for i, (tf,) in enumerate(values):
        serial = _predict("cafaxc", base.replace(tau_fac=tf), twitch_tetanus_recordings(tw, tet), settings)
        for name in ("twitch", "tetanus"):
            assert np.allclose(batch[name][i], serial[name], rtol=0, atol=1e-9)
