"""OpenSim lengths, excitations, EMG and ``cafaxc.opensim.run`` (issue 8 items 3–5 and its bad inputs)."""
import subprocess
import sys
import warnings

import numpy as np
import pytest

import cafaxc
from cafaxc.data import DataError, default_data_dir
from cafaxc.opensim import (Excitations, import_model, lengths_from_opensim, lengths_from_storage, opensim_available,
                            process_emg, read_storage, run, write_storage)
from cafaxc.parameters import ParameterError

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_data = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")
needs_opensim = pytest.mark.skipif(not opensim_available(), reason="the opensim package (cafaxc[opensim]) is not installed")
MUSCLES = ["vasti_r", "soleus_r", "hamstrings_l"]


@pytest.fixture(scope="module")
def gait():
    return import_model(GAIT / "subject01.osim", muscles=MUSCLES)


@pytest.fixture(scope="module")
def files():
    return {k: GAIT / f for k, f in (("q", "walk_subject_Kinematics_q.sto"), ("u", "walk_subject_controls.sto"),
                                     ("l", "walk_subject_MuscleAnalysis_Length.sto"), ("f", "walk_subject_Actuation_force.sto"))}


# ---- EMG ----------------------------------------------------------------------------------------

def test_emg_envelope_of_a_synthetic_signal():
    # Gaussian noise carrier amplitude-modulated by a known slow envelope e(t), plus a 2 Hz movement artefact.
    # Rectified Gaussian noise has mean σ √(2/π), so with maximum = 1.2 √(2/π) max e the processed excitation is
    # e(t)/(1.2 max e) up to the low-pass ripple (RMS ≈ √((1 − 2/π) 2·6 Hz/fs) of the mean, ≈ 5 %) and the ~1 %
    # of noise power below the 20 Hz high-pass.
    rng = np.random.default_rng(1)
    fs, t_end = 2000.0, 4.0
    t = np.arange(0, t_end, 1 / fs)
    envelope = 0.55 + 0.4 * np.sin(2 * np.pi * 0.75 * t)
    emg = envelope * rng.standard_normal(t.size) + 0.3 * np.sin(2 * np.pi * 2.0 * t)
    scale = 1.2 * np.sqrt(2 / np.pi) * envelope.max()
    u = process_emg(t, emg, maximum=scale) * 1.2
    inner = (t > 0.5) & (t < t_end - 0.5)
    expected = envelope / envelope.max()
    assert np.mean(u[inner] / expected[inner]) == pytest.approx(1.0, abs=0.03)
    assert np.sqrt(np.mean((u - expected)[inner] ** 2)) < 0.05
    assert np.corrcoef(u[inner], expected[inner])[0, 1] > 0.98
    # default normalisation: the trial's peak envelope maps to 1
    u_peak = process_emg(t, emg)
    assert u_peak.max() == pytest.approx(1.0) and u_peak.min() >= 0.0
    # without the high-pass the artefact leaks into the envelope (error more than doubles)
    u_raw = process_emg(t, emg, highpass=None, maximum=2 * scale) * 2.4
    assert np.sqrt(np.mean((u_raw - expected)[inner] ** 2)) > 2 * np.sqrt(np.mean((u - expected)[inner] ** 2))


def test_emg_bad_input():
    t = np.arange(0, 1, 1e-3)
    with pytest.raises(DataError, match="'lowpass' cut-off must be between 0 and the Nyquist"):
        process_emg(t, np.ones_like(t), lowpass=600.0)
    with pytest.raises(DataError, match="uniformly spaced"):
        process_emg(np.sort(np.random.default_rng(0).uniform(0, 1, 100)), np.ones(100))
    with pytest.raises(DataError, match="exceeds the normalisation maximum"):
        process_emg(t, np.sin(2 * np.pi * 50 * t), maximum=1e-6)


# ---- lengths --------------------------------------------------------------------------------------

@needs_data
def test_lengths_from_the_muscle_analysis_file(files):
    ln = lengths_from_storage(files["l"], MUSCLES)
    assert ln.time.size == 4416 and ln.lengths["vasti_r"][0] == pytest.approx(0.2190213268)
    # the spline velocity against a central difference of the samples
    v = ln.velocity("vasti_r")
    i = 2000
    fd = (ln.lengths["vasti_r"][i + 1] - ln.lengths["vasti_r"][i - 1]) / (ln.time[i + 1] - ln.time[i - 1])
    assert v[i] == pytest.approx(fd, rel=1e-3, abs=1e-4)
    with pytest.raises(DataError, match="has no column for muscle 'nope'"):
        lengths_from_storage(files["l"], ["nope"])


@needs_data
@needs_opensim
def test_opensim_lengths_in_a_child_process_match_the_shared_file(gait, files, tmp_path):
    import casadi

    before = float(casadi.DM(casadi.Function("f", [x := casadi.SX.sym("x")], [x * x])(3.0)))
    ln = lengths_from_opensim(gait.path, files["q"], MUSCLES, gait.coordinates, cache_dir=tmp_path)
    ref = lengths_from_storage(files["l"], MUSCLES)
    assert np.array_equal(ln.time, ref.time)
    for m in MUSCLES:
        assert np.max(np.abs(ln.lengths[m] - ref.lengths[m])) < 1e-6
    assert "opensim" not in sys.modules  # never imported in this process
    cached = list(tmp_path.glob("lengths-*.npz"))
    assert len(cached) == 1
    again = lengths_from_opensim(gait.path, files["q"], MUSCLES, gait.coordinates, cache_dir=tmp_path)
    assert np.array_equal(again.lengths["soleus_r"], ln.lengths["soleus_r"])
    # CasADi (and optimal control on it) still works after the child ran
    after = float(casadi.DM(casadi.Function("f", [x], [x * x])(3.0)))
    assert before == after == 9.0
    from cafaxc.engines.casadi_engine import symbolic_rhs

    assert symbolic_rhs("cafaxc").n_in() == 4


_ORDER_SCRIPT = """
import sys, numpy as np
from cafaxc.opensim import import_model, lengths_from_opensim
def control():
    from cafaxc.control.collocation import track_force
    import casadi
    return float(casadi.DM(casadi.sqrt(casadi.DM(16.0))))
def lengths():
    m = import_model(sys.argv[1], muscles=["vasti_r"])
    return lengths_from_opensim(m.path, sys.argv[2], ["vasti_r"], m.coordinates, cache_dir=sys.argv[3]).lengths["vasti_r"][0]
first, second = (control, lengths) if sys.argv[4] == "control-first" else (lengths, control)
print(first(), second(), "opensim" in sys.modules)
"""


@needs_data
@needs_opensim
@pytest.mark.parametrize("order", ["control-first", "lengths-first"])
def test_both_orders_in_a_fresh_process(files, tmp_path, order):
    out = subprocess.run([sys.executable, "-c", _ORDER_SCRIPT, str(GAIT / "subject01.osim"), str(files["q"]),
                          str(tmp_path), order], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    values = out.stdout.split()
    a, b = (values[0], values[1]) if order == "control-first" else (values[1], values[0])
    assert float(a) == 4.0 and float(b) == pytest.approx(0.2190213268, abs=1e-6) and values[2] == "False"


# ---- run --------------------------------------------------------------------------------------------

@needs_data
def test_run_without_opensim(gait, files, tmp_path):
    r = run(gait, files["q"], files["u"], "hill", lengths=files["l"], start=0.5, end=0.9)
    assert r.muscles == MUSCLES and r.time[0] == 0.5 and r.time[-1] == 0.9
    u_file = read_storage(files["u"])
    inside = (u_file.time > 0.5) & (u_file.time < 0.9)
    assert np.array_equal(r.time[1:-1], u_file.time[inside])
    for m in MUSCLES:
        o = r.outputs[m]
        # the inputs reach the simulation: excitation and MTU length at the file's samples
        assert np.allclose(o["excitation"][1:-1], u_file.column(m)[inside], atol=1e-12)
        assert np.allclose(o["mtu_length"][1:-1], read_storage(files["l"]).column(m)[
            (read_storage(files["l"]).time > 0.5) & (read_storage(files["l"]).time < 0.9)], atol=1e-12)
        assert np.all(np.isfinite(o["tendon_force"])) and o["tendon_force"].max() > 0
        # equilibrium along the tendon with the pennation of the muscle
        assert np.max(np.abs(r.results[m].residual)) < 1e-6 * gait.muscles[m].f_max
    # the simulated fibre velocity is the derivative of the fibre length (finite differences)
    o = r.outputs["soleus_r"]
    i = len(r.time) // 2
    fd = (o["fibre_length"][i + 5] - o["fibre_length"][i - 5]) / (r.time[i + 5] - r.time[i - 5])
    assert o["fibre_velocity"][i] == pytest.approx(fd, rel=0.05, abs=1e-3)
    # outputs: .sto round trip, CSV, DataFrame
    path = r.to_sto(tmp_path / "forces.sto")
    back = read_storage(path)
    assert back.labels == tuple(MUSCLES) and np.array_equal(back.column("vasti_r"), r.forces()["vasti_r"])
    full = read_storage(r.to_sto(tmp_path / "all.csv", quantities=None))
    assert "soleus_r|fibre_length" in full.labels and "vasti_r|Q0" not in full.labels  # hill: no cross-bridges
    df = r.to_dataframe()
    assert np.array_equal(df["hamstrings_l|tendon_force"].to_numpy(), r.forces()["hamstrings_l"])


@needs_data
def test_run_cafaxc_is_the_single_muscle_simulation(gait, files):
    # one muscle of run() equals cafaxc.simulate() with the same inputs built by hand
    r = run(gait, None, files["u"], "cafaxc", muscles=["vasti_r"], lengths=files["l"], start=0.4, end=0.6)
    u_file, l_file = read_storage(files["u"]), read_storage(files["l"])
    sel = (u_file.time > 0.4) & (u_file.time < 0.6)
    t = np.concatenate([[0.4], u_file.time[sel], [0.6]])
    ue = np.interp(t, u_file.time, u_file.column("vasti_r"))
    from scipy.interpolate import CubicSpline

    le = CubicSpline(l_file.time, l_file.column("vasti_r"))(t)
    le[1:-1] = l_file.column("vasti_r")[sel]
    from cafaxc.opensim.motion import KinkedSamples

    mtu = cafaxc.LengthTrajectory(tuple(t - 0.4), tuple(le))
    ref = cafaxc.simulate("cafaxc", gait.muscles["vasti_r"], KinkedSamples(tuple(t - 0.4), tuple(ue)), mtu,
                          t_out=t - 0.4)
    assert np.array_equal(r.forces()["vasti_r"], ref.F_se)
    # every piecewise-linear Sampled input declares its slope changes as kinks (cafaxc.inputs.sample_boundaries),
    # as KinkedSamples always did: the same run, bit for bit
    plain = cafaxc.simulate("cafaxc", gait.muscles["vasti_r"], cafaxc.Sampled(tuple(t - 0.4), tuple(ue), kind="linear"),
                            mtu, t_out=t - 0.4)
    assert np.array_equal(plain.F_se, ref.F_se)
    o = r.outputs["vasti_r"]
    assert set(o) >= {"activation", "facilitation", "Q0", "Q1", "Q2", "fibre_length", "fibre_velocity"}
    # the fibre velocity (computed when first read, for every muscle of the run) is the derivative of the spline
    # through the fibre length
    from scipy.interpolate import CubicSpline

    expected = CubicSpline(r.time, o["fibre_length"], bc_type="not-a-knot")(r.time, 1)
    assert np.array_equal(o["fibre_velocity"], expected)
    # several muscles in one parallel compiled call: each equals its own simulate() (its own excitation and path)
    both = run(gait, None, files["u"], "cafaxc", lengths=files["l"], start=0.4, end=0.6)
    for m in MUSCLES:
        mtu = cafaxc.LengthTrajectory(tuple(t - 0.4), tuple(np.concatenate(
            [[l_file.column(m)[l_file.time == 0.4][0]], l_file.column(m)[sel], [l_file.column(m)[l_file.time == 0.6][0]]])))
        alone = cafaxc.simulate("cafaxc", gait.muscles[m], KinkedSamples(tuple(t - 0.4), tuple(
            np.interp(t, u_file.time, u_file.column(m)))), mtu, t_out=t - 0.4)
        assert np.array_equal(both.forces()[m], alone.F_se), m
        assert np.array_equal(both.outputs[m]["activation"], alone["c"]), m
        velocity = CubicSpline(both.time, both.outputs[m]["fibre_length"], bc_type="not-a-knot")(both.time, 1)
        assert np.allclose(both.outputs[m]["fibre_velocity"], velocity, rtol=1e-12, atol=1e-15), m
    assert np.array_equal(o["facilitation"], ref["r"]) and np.array_equal(o["activation"], ref["c"])


@needs_data
@needs_opensim

def test_member_inputs_are_the_runs_own_inputs(gait, files):
    """`member_inputs` (public: the benchmarks time a run's pieces with it) gives each muscle the inputs `run`
    simulates: each muscle's `cafaxc.simulate` on them is the run's force bit for bit, and ``vasti_r``'s inputs are
    those built by hand above (the same force)."""
    from cafaxc.opensim import excitations_from, member_inputs

    r = run(gait, None, files["u"], "cafaxc", lengths=files["l"], start=0.4, end=0.6)
    jobs = member_inputs(gait, MUSCLES, excitations_from(files["u"], MUSCLES), lengths_from_storage(files["l"], MUSCLES),
                         0.4, 0.6)
    assert list(jobs) == MUSCLES
    t_out = r.time - 0.4
    for muscle, (params, excitation, mtu) in jobs.items():
        assert params == gait.muscles[muscle]
        alone = cafaxc.simulate("cafaxc", params, excitation, mtu, t_out=t_out)
        assert np.array_equal(alone.F_se, r.forces()[muscle]), muscle
    by_hand = run(gait, None, files["u"], "cafaxc", muscles=["vasti_r"], lengths=files["l"], start=0.4, end=0.6)
    assert np.array_equal(by_hand.forces()["vasti_r"], r.forces()["vasti_r"])


def test_run_with_opensim_lengths_and_sto_read_by_opensim(gait, files, tmp_path, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path))
    a = run(gait, files["q"], files["u"], "hill", muscles=["vasti_r"], start=0.4, end=0.6)
    b = run(gait, files["q"], files["u"], "hill", muscles=["vasti_r"], start=0.4, end=0.6, lengths=files["l"])
    assert np.max(np.abs(a.forces()["vasti_r"] - b.forces()["vasti_r"])) < 1e-3 * gait.muscles["vasti_r"].f_max
    path = a.to_sto(tmp_path / "f.sto", quantities=None)
    code = ("import sys, opensim\ntab = opensim.TimeSeriesTable(sys.argv[1])\n"
            "print(tab.getNumRows(), tab.getDependentColumn('vasti_r|tendon_force')[5])")
    out = subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    rows, value = out.stdout.split()[-2:]
    assert int(rows) == a.time.size and float(value) == pytest.approx(a.forces()["vasti_r"][5], rel=1e-12)


# ---- bad input ----------------------------------------------------------------------------------

@needs_data
def test_bad_excitations(gait, files, tmp_path):
    u = read_storage(files["u"])
    cols = {k: u.column(k) for k in u.labels if k != "soleus_r"}
    missing = write_storage(tmp_path / "missing.sto", u.time, cols)
    with pytest.raises(DataError, match=r"excitation file '.*missing.sto' has no column for muscle 'soleus_r'"):
        run(gait, None, missing, lengths=files["l"])
    cols = {k: u.column(k).copy() for k in u.labels}
    cols["vasti_r"][100] = 1.2
    high = write_storage(tmp_path / "high.sto", u.time, cols)
    with pytest.raises(DataError, match=r"column 'vasti_r': value 1.2 at t = .* is outside \[0, 1\]"):
        run(gait, None, high, lengths=files["l"])
    later = write_storage(tmp_path / "later.sto", u.time + 10.0, {k: u.column(k) for k in u.labels})
    with pytest.raises(DataError, match="the time ranges do not overlap"):
        run(gait, None, later, lengths=files["l"])
    with pytest.raises(DataError, match="is not inside the common time range"):
        run(gait, None, files["u"], lengths=files["l"], start=0.0, end=1.0)


@needs_data
def test_bad_kinematics(gait, files, tmp_path):
    q = read_storage(files["q"])
    cols = {k: q.column(k) for k in q.labels if k != "knee_angle_r"}
    missing = write_storage(tmp_path / "q1.sto", q.time, cols, in_degrees=True)
    with pytest.raises(DataError, match=r"'.*q1.sto' has no column for coordinate 'knee_angle_r'"):
        run(gait, missing, files["u"], lengths=files["l"])
    cols = {k: q.column(k) for k in q.labels}
    cols["elbow_flex"] = q.column("knee_angle_r")
    extra = write_storage(tmp_path / "q2.sto", q.time, cols, in_degrees=True)
    with pytest.raises(DataError, match="column 'elbow_flex' is not a coordinate of model"):
        run(gait, extra, files["u"], lengths=files["l"])
    cols = {k: q.column(k).copy() for k in q.labels}
    cols["ankle_angle_l"][50] = 75.0  # the model's range is ±60°
    wide = write_storage(tmp_path / "q3.sto", q.time, cols, in_degrees=True)
    with pytest.warns(UserWarning, match="coordinate 'ankle_angle_l' moves over .* outside the model's range"):
        run(gait, wide, files["u"], "hill", muscles=["vasti_r"], lengths=files["l"], start=0.5, end=0.55)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run(gait, files["q"], files["u"], "hill", muscles=["vasti_r"], lengths=files["l"], start=0.5, end=0.55)


def test_run_needs_lengths_or_kinematics(tmp_path):
    from test_opensim_import import THELEN

    model = tmp_path / "m.osim"
    model.write_text(THELEN)
    u = write_storage(tmp_path / "u.sto", [0.0, 1.0], {"m1": [0.1, 0.2], "m2": [0.1, 0.3]})
    with pytest.raises(ParameterError, match="needs kinematics .* or lengths"):
        run(model, None, u)
    with pytest.raises(ParameterError, match="model_kind must be one of"):
        run(model, None, u, "cafac")


@needs_data
def test_cli_run(files, tmp_path, capsys):
    from cafaxc.cli import main

    out = tmp_path / "forces.sto"
    args = ["opensim", "run", "--osim", str(GAIT / "subject01.osim"), "--kinematics", str(files["q"]),
            "--excitations", str(files["u"]), "--lengths", str(files["l"]), "--model", "hill", "--muscles",
            "vasti_r,soleus_r", "--start", "0.5", "--end", "0.6", "--out", str(out)]
    assert main(args) == 0
    s = read_storage(out)
    assert s.labels == ("vasti_r", "soleus_r") and s.time[0] == 0.5 and s.time[-1] == 0.6
    before = out.read_bytes()
    capsys.readouterr()
    assert main(args) == 2
    assert "already exists" in capsys.readouterr().err and out.read_bytes() == before
    bad = tmp_path / "bad.sto"
    assert main(args[:-2] + ["--out", str(bad), "--muscles", "nope"]) == 2
    err = capsys.readouterr().err
    assert "muscle 'nope' is not in model file" in err and not bad.exists()


def test_excitations_from_csv_and_emg_files(tmp_path):
    from cafaxc.opensim import excitations_from, excitations_from_emg

    t = np.arange(0, 2, 1e-3)
    rng = np.random.default_rng(3)
    envelope = 0.5 + 0.3 * np.sin(2 * np.pi * t)
    raw = write_storage(tmp_path / "emg.csv", t, {"m1": envelope * rng.standard_normal(t.size), "other": t})
    exc = excitations_from_emg(raw, ["m1"], lowpass=5.0)
    assert np.array_equal(exc.values["m1"], process_emg(t, read_storage(raw).column("m1"), lowpass=5.0))
    with pytest.raises(DataError, match="EMG file '.*emg.csv' has no column for muscle 'm2'"):
        excitations_from_emg(raw, ["m2"])
    csv = write_storage(tmp_path / "u.csv", t, {"m1": exc.values["m1"], "FX": 50 * t})  # FX: a reserve, ignored
    got = excitations_from(csv, ["m1"])
    assert list(got.values) == ["m1"] and np.array_equal(got.values["m1"], exc.values["m1"])


@needs_data
def test_without_opensim_lengths_need_the_length_file(gait, files, monkeypatch, capsys, tmp_path):
    import cafaxc.opensim.lengths as lengths_module
    from cafaxc.cli import main
    from cafaxc.opensim import OpenSimUnavailable

    monkeypatch.setattr(lengths_module, "opensim_available", lambda: False)
    with pytest.raises(OpenSimUnavailable, match=r"needs the optional 'opensim' package .*\*_Length.sto"):
        run(gait, files["q"], files["u"], "hill")
    out = tmp_path / "f.sto"
    assert main(["opensim", "run", "--osim", str(GAIT / "subject01.osim"), "--kinematics", str(files["q"]),
                 "--excitations", str(files["u"]), "--muscles", "vasti_r", "--out", str(out)]) == 2
    assert "pip install 'cafaxc[opensim]'" in capsys.readouterr().err and not out.exists()


@needs_data
def test_run_huxley_on_the_walk_agrees_with_its_moment_approximation(gait, files):
    """The full Huxley model ran into a Newton failure at t = 0 (slack tendon while the MTU shortens); it now runs
    and its peak forces match the distribution-moment model (the same cross-bridge kinetics, docs/model.md §6)."""
    hux = run(gait, None, files["u"], "huxley", muscles=["vasti_r", "soleus_r"], lengths=files["l"], start=0.4, end=0.6)
    dm = run(gait, None, files["u"], "dm", muscles=["vasti_r", "soleus_r"], lengths=files["l"], start=0.4, end=0.6)
    for m in ("vasti_r", "soleus_r"):
        assert hux.forces()[m][0] == pytest.approx(dm.forces()[m][0], abs=1e-9 * gait.muscles[m].f_max)
        assert hux.forces()[m].max() == pytest.approx(dm.forces()[m].max(), rel=0.02), m


def test_fibre_velocity_read_late_is_of_the_run_not_of_an_output_changed_in_place():
    # the velocity is computed when first read: an output array scaled in place before that (fibre length to mm)
    # must not scale it (it did, by 1000); the reference is the spline's derivative through the run's own lengths
    from scipy.interpolate import CubicSpline

    from cafaxc.opensim.motion import _outputs

    results = {m: cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(),
                                  cafaxc.Ramp(velocity=v, hold=0.05, duration=0.05)) for m, v in (("a", -0.05), ("b", 0.03))}
    expected = {m: CubicSpline(r.t, r["l_ce"], bc_type="not-a-knot")(r.t, 1) for m, r in results.items()}
    outputs = _outputs(results, "cafaxc")
    for m in results:
        length = outputs[m]["fibre_length"]
        length *= 1000.0
    for m in results:
        assert np.allclose(outputs[m]["fibre_velocity"], expected[m], rtol=1e-12, atol=1e-15), m


def test_outputs_with_their_velocity_not_yet_computed_copy_and_pickle():
    # the outputs hold a lock for the velocity computed on first read: copy.deepcopy of an OpenSimRun and pickling
    # its outputs raised "cannot pickle '_thread.lock' object" (the plain dicts before did not)
    import copy
    import pickle

    from cafaxc.opensim.motion import OpenSimRun, _outputs

    results = {m: cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.1) for m in ("a", "b")}
    outputs = _outputs(results, "cafaxc")
    run = OpenSimRun(results["a"].t, "cafaxc", outputs, results)
    copied = copy.deepcopy(run)
    loaded = pickle.loads(pickle.dumps(outputs))
    for m in results:
        velocity = outputs[m]["fibre_velocity"]
        assert np.array_equal(copied.outputs[m]["fibre_velocity"], velocity)
        assert np.array_equal(loaded[m]["fibre_velocity"], velocity)
        assert np.array_equal(loaded[m]["tendon_force"], results[m].F_se)


def test_outputs_behave_as_a_dict():
    # the outputs were plain dicts before the velocity became lazy: `o["tendon_force"] /= weight` changed the array
    # in place and then raised TypeError on the read-only mapping; `in` computed the spline
    from cafaxc.opensim.motion import _outputs

    results = {m: cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.1) for m in ("a", "b")}
    outputs = _outputs(results, "cafaxc")
    o = outputs["a"]
    assert "fibre_velocity" in o and o._columns["fibre_velocity"] is None  # membership computes nothing
    o["tendon_force"] = o["tendon_force"] / 700.0
    assert np.array_equal(o["tendon_force"], results["a"].F_se / 700.0)
    o["fibre_velocity"] = np.zeros(results["a"].t.size)  # the user's value replaces the one not yet computed
    assert not o["fibre_velocity"].any()
    del o["Q2"]
    assert "Q2" not in o and "Q2" in outputs["b"]
