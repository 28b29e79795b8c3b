"""OpenSim import (issue 8 item 1) and the storage-file reader/writer: numbers checked by hand from the XML."""
import math
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import cafaxc
from cafaxc.data import DataError, default_data_dir
from cafaxc.opensim import import_model, read_storage, write_storage
from cafaxc.opensim.osim import degroote_force_velocity, hill_asymptote_through, tendon_of
from cafaxc.parameters import ParameterError

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_data = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")


@pytest.fixture(scope="module")
def gait():
    return import_model(GAIT / "subject01.osim")


@needs_data
def test_import_numbers_checked_by_hand(gait):
    assert list(gait.muscles)[:3] == ["hamstrings_r", "bifemsh_r", "glut_max_r"] and len(gait.muscles) == 18
    # From subject01.osim (read by eye): <max_isometric_force>, <optimal_fiber_length>, <tendon_slack_length>,
    # <pennation_angle_at_optimal>, <max_contraction_velocity>.
    expected = {
        "vasti_r": (5000.0, 0.124678696688354, 0.13516568986774899, 0.052359879999999998, 10.0),
        "soleus_r": (5137.0, 0.050288844245806, 0.25144422122902998, 0.43633231, 10.0),
        "tib_ant_l": (3000.0, 0.097912574684154305, 0.22280106280169801, 0.087266460000000004, 10.0),
        "glut_max_l": (1944.0, 0.1708506011799, 0.079817393667856201, 0.0, 10.0),
    }
    for name, (f_max, l_opt, slack, penn, v_max) in expected.items():
        p = gait.muscles[name]
        assert (p.f_max, p.l_opt, p.se_slack, p.pennation, p.v_max) == (f_max, l_opt, slack, penn, v_max)
        assert p.name == name
        # Millard ForceVelocityCurve: isometric_slope 5 -> A = 1/(5 - 1) = 0.25; S = 1; the Hill eccentric branch
        # through 1.4 F_max at v_max: F_asy = (1.25*1.4 - 0.25*0.4)/(1.25 - 0.25*0.4) = 1.65/1.15.
        assert p.hill_curvature == 0.25 and p.hill_slope_factor == 1.0
        assert p.hill_asymptote == pytest.approx(1.65 / 1.15, rel=1e-12)
        # Millard TendonForceLengthCurve defaults (the file leaves them out): strain 0.049 at F_max, stiffness
        # 1.375/0.049 = 28.0612 F_max/strain there, toe-end force 2/3, toe strain 0.049 - (1/3)/28.0612 = 0.0371212.
        assert p.se_stiffness == pytest.approx(1.375 / 0.049, rel=1e-12)
        assert p.se_toe_force == pytest.approx(2 / 3, rel=1e-12)
        assert p.se_toe_strain == pytest.approx(0.049 - (1 / 3) / (1.375 / 0.049), rel=1e-12)
        # base preset fields
        base = cafaxc.preset("human-quadriceps")
        assert (p.tau_act, p.tau_fac, p.pe_max_length, p.reach) == (base.tau_act, base.tau_fac, base.pe_max_length,
                                                                    base.reach)
    assert gait.info["vasti_r"]["class"] == "Millard2012EquilibriumMuscle"
    assert gait.info["vasti_r"]["activation_time_constant"] == 0.01


@needs_data
def test_tendon_reaches_fmax_at_the_opensim_strain(gait):
    from cafaxc.equations.elements import se_force

    for p in gait.muscles.values():
        f = se_force(0.049, p.se_toe_strain, p.se_toe_force, p.se_stiffness, p.se_shape)
        assert f == pytest.approx(1.0, rel=1e-12)


@needs_data
def test_rates_are_the_p1_fit_of_the_muscles_hill_curve(gait):
    from cafaxc.fitting.rates import HillCurve, crossbridge_force, fit_rates

    p = gait.muscles["soleus_r"]
    fit = fit_rates(HillCurve(10.0, 0.25, 1.65 / 1.15, 1.0), p.gamma, "P1")
    assert (p.f1, p.g1, p.g2, p.g3) == (fit.f1, fit.g1, fit.g2, fit.g3)
    # the fitted cross-bridge steady state reproduces the Hill curve: isometric at 0, about zero force at -v_max
    assert crossbridge_force([-10.0], p.gamma, p.f1, p.g2, p.g3)[0] == pytest.approx(0.0, abs=0.06)
    assert fit.rms_residual < 0.05


def test_thelen_tendon_is_thelens_own_curve():
    # Thelen 2003: toe force 0.33 at strain 0.609 e0, linear slope 1.712/e0, exponential shape k_toe = 3; the
    # cafaxc tendon with these numbers has slope-continuity shape sigma = 3 (to the rounding of 0.609 e0).
    from cafaxc.equations.elements import se_shape

    e0, toe_strain, toe_force, stiffness = tendon_of("Thelen2003Muscle", {"FmaxTendonStrain": 0.04})
    assert toe_strain == pytest.approx(0.609 * 0.04, rel=1e-3) and toe_force == 0.33
    assert stiffness == pytest.approx(1.712 / 0.04)
    assert se_shape(toe_strain, toe_force, stiffness) == pytest.approx(3.0, rel=2e-3)


def test_degroote_curve_mapping():
    # DeGroote 2016 f_v: ~0 at -v_max, 1 at 0, ~1.79 at +v_max
    assert degroote_force_velocity(-1.0) == pytest.approx(0.0, abs=2e-3)
    assert degroote_force_velocity(0.0) == pytest.approx(1.0, abs=1e-3)
    assert degroote_force_velocity(1.0) == pytest.approx(1.794, abs=1e-3)
    # the asymptote formula: the eccentric Hill branch passes through m at v = +v_max
    a, s, m = 0.4, 1.0, 1.8
    f_asy = hill_asymptote_through(a, s, m)
    from cafaxc.fitting.rates import HillCurve

    v = HillCurve(1.0, a, f_asy, s).velocity([m])[0]
    assert v == pytest.approx(1.0, rel=1e-12)


def _osim(tmp_path, body, name="m.osim"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(body))
    return path


THELEN = """\
<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="t">
    <ForceSet><objects>
      <Thelen2003Muscle name="m1">
        <max_isometric_force>800</max_isometric_force>
        <optimal_fiber_length>0.08</optimal_fiber_length>
        <tendon_slack_length>0.25</tendon_slack_length>
        <pennation_angle_at_optimal>0.2</pennation_angle_at_optimal>
        <max_contraction_velocity>8</max_contraction_velocity>
        <FmaxTendonStrain>0.033</FmaxTendonStrain>
        <Af>0.3</Af>
        <Flen>1.8</Flen>
      </Thelen2003Muscle>
      <DeGrooteFregly2016Muscle name="m2">
        <max_isometric_force>500</max_isometric_force>
      </DeGrooteFregly2016Muscle>
      <CoordinateActuator name="reserve"/>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
"""


def test_thelen_and_degroote_classes(tmp_path):
    m = import_model(_osim(tmp_path, THELEN))
    assert list(m.muscles) == ["m1", "m2"]
    p1, p2 = m.muscles["m1"], m.muscles["m2"]
    assert (p1.f_max, p1.l_opt, p1.se_slack, p1.pennation, p1.v_max) == (800.0, 0.08, 0.25, 0.2, 8.0)
    assert (p1.hill_curvature, p1.hill_asymptote, p1.hill_slope_factor) == (0.3, 1.8, 2.0)  # Thelen: exact
    assert p1.se_stiffness == pytest.approx(1.712 / 0.033)
    # DeGroote with every property absent: OpenSim 4.6 defaults (Muscle: l_opt 0.1, slack 0.2, v_max 10)
    assert (p2.f_max, p2.l_opt, p2.se_slack, p2.pennation, p2.v_max) == (500.0, 0.1, 0.2, 0.0, 10.0)
    assert m.info["m2"]["tendon_strain_at_fmax"] == 0.049
    # DeGroote isometric slope d1 d2 / sqrt(d3^2 + 1) = 2.4511 -> A = 1/1.4511
    assert p2.hill_curvature == pytest.approx(1 / (0.3211346127989808 * 8.149 / math.sqrt(0.374**2 + 1) - 1))


def test_overrides_and_selection(tmp_path):
    over = tmp_path / "o.toml"
    over.write_text('[default]\ntau_fac = 0.08\n[muscles.m2]\ntau_act = 0.004\nf1 = 200.0\ng1 = 200.0\n')
    m = import_model(_osim(tmp_path, THELEN), muscles=["m2"], overrides=over, base="mouse-edl")
    p = m.muscles["m2"]
    assert list(m.muscles) == ["m2"]
    assert (p.tau_fac, p.tau_act, p.f1, p.g1) == (0.08, 0.004, 200.0, 200.0)
    assert p.g2 == cafaxc.preset("mouse-edl").g2 and p.reach == cafaxc.preset("mouse-edl").reach
    over.write_text("[muscles.nope]\ntau_fac = 0.08\n")
    with pytest.raises(ParameterError, match="muscle 'nope' is not in the model"):
        import_model(_osim(tmp_path, THELEN), overrides=over)
    over.write_text("[default]\ntau_fak = 0.08\n")
    with pytest.raises(ParameterError, match="unknown parameter 'tau_fak'"):
        import_model(_osim(tmp_path, THELEN), overrides=over)
    with pytest.raises(ParameterError, match="muscle 'm9' is not in model file"):
        import_model(_osim(tmp_path, THELEN), muscles=["m9"])


def test_toml_round_trip(tmp_path):
    m = import_model(_osim(tmp_path, THELEN))
    out = m.to_toml(tmp_path / "muscles.toml")
    back = cafaxc.load_muscles(out)
    assert back == m.muscles
    assert cafaxc.load_parameters(out, muscle="m1") == m.muscles["m1"]
    with pytest.raises(ParameterError, match="pass muscle= one of them"):
        cafaxc.load_parameters(out)
    with pytest.raises(FileExistsError):
        m.to_toml(out)


# ---- bad input: one sentence naming the file or muscle ---------------------------------------

def test_bad_model_files(tmp_path):
    with pytest.raises(DataError, match="is not an XML file"):
        import_model(_osim(tmp_path, "not <xml"))
    with pytest.raises(DataError, match="is not an OpenSim model: its root element is <html>"):
        import_model(_osim(tmp_path, "<html><body/></html>"))
    with pytest.raises(DataError, match="has no muscles"):
        import_model(_osim(tmp_path, "<OpenSimDocument><Model><ForceSet><objects/></ForceSet></Model></OpenSimDocument>"))
    with pytest.raises(DataError, match="does not exist"):
        import_model(tmp_path / "missing.osim")
    bad = THELEN.replace("<Af>0.3</Af>", "<Af>abc</Af>")
    with pytest.raises(DataError, match="muscle 'm1': property <Af> must be a number"):
        import_model(_osim(tmp_path, bad))


def test_unsupported_class(tmp_path):
    from cafaxc.opensim.osim import UnsupportedMuscles

    body = THELEN.replace("DeGrooteFregly2016Muscle", "Schutte1993Muscle_Deprecated")
    with pytest.raises(ParameterError, match="muscle 'm2' .* is a Schutte1993Muscle_Deprecated, which cafaxc has no"):
        import_model(_osim(tmp_path, body), muscles=["m2"])
    assert list(import_model(_osim(tmp_path, body), muscles=["m1"]).muscles) == ["m1"]
    with pytest.warns(UnsupportedMuscles, match=r"left out: m2 \(Schutte1993Muscle_Deprecated\)"):
        every = import_model(_osim(tmp_path, body))
    assert list(every.muscles) == ["m1"] and every.unsupported == {"m2": "Schutte1993Muscle_Deprecated"}


def test_cli_import(tmp_path, capsys):
    from cafaxc.cli import main

    model = _osim(tmp_path, THELEN)
    out = tmp_path / "x.toml"
    assert main(["opensim", "import", str(model), "--out", str(out), "--muscles", "m1"]) == 0
    assert list(cafaxc.load_muscles(out)) == ["m1"]
    before = out.read_text()
    assert main(["opensim", "import", str(model), "--out", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err and out.read_text() == before
    assert main(["opensim", "import", str(model), "--out", str(out), "--force"]) == 0
    assert list(cafaxc.load_muscles(out)) == ["m1", "m2"]
    bad = _osim(tmp_path, THELEN.replace("DeGrooteFregly2016Muscle", "RigidTendonMuscle"), "b.osim")
    out2 = tmp_path / "y.toml"
    capsys.readouterr()
    assert main(["opensim", "import", str(bad), "--out", str(out2), "--muscles", "m2"]) == 2
    err = capsys.readouterr().err
    assert "RigidTendonMuscle" in err and err.count("\n") == 1 and not out2.exists()
    assert main(["opensim", "import", str(bad), "--out", str(out2)]) == 0  # the others, the class's listed
    err = capsys.readouterr().err
    assert "m2 (RigidTendonMuscle)" in err and "wrote 1 muscle (m1)" in err
    assert list(cafaxc.load_muscles(out2)) == ["m1"]


# ---- storage files -----------------------------------------------------------------------------

def test_storage_round_trip(tmp_path):
    t = np.array([0.0, 0.01, 0.0200001])
    cols = {"a": np.array([1.0, 2.5, -3e-7]), "b|tendon_force": np.array([1e3, 2e3, 3.14159])}
    path = write_storage(tmp_path / "x.sto", t, cols, name="forces")
    s = read_storage(path)
    assert s.name == "forces" and s.labels == ("a", "b|tendon_force") and not s.in_degrees
    assert np.array_equal(s.time, t) and np.array_equal(s.data, np.column_stack(list(cols.values())))
    with pytest.raises(FileExistsError):
        write_storage(path, t, cols)
    csv = write_storage(tmp_path / "x.csv", t, cols)
    c = read_storage(csv)
    assert np.array_equal(c.data, s.data) and c.labels == s.labels


@needs_data
def test_read_example_files():
    q = read_storage(GAIT / "walk_subject_Kinematics_q.sto")
    assert q.in_degrees and q.time.size == 4416 and q.labels[0] == "pelvis_tilt"
    assert q.time[0] == pytest.approx(0.03) and q.data[0, 0] == pytest.approx(10.06913620)
    ln = read_storage(GAIT / "walk_subject_MuscleAnalysis_Length.sto")
    assert not ln.in_degrees and ln.column("vasti_r")[0] == pytest.approx(0.2190213268)


def test_bad_storage_files(tmp_path):
    p = tmp_path / "s.sto"
    p.write_text("x\nversion=1\ntime\ta\n0\t1\n")
    with pytest.raises(DataError, match="has no 'endheader' line"):
        read_storage(p)
    p.write_text("x\nendheader\ntime\ta\n0\t1\n0.1\t2\t3\n")
    with pytest.raises(DataError, match="line 5: expected 2 values, got 3"):
        read_storage(p)
    p.write_text("x\nendheader\ntime\ta\n0\t1\n0\t2\n")
    with pytest.raises(DataError, match="times must increase"):
        read_storage(p)
    p.write_text("x\nendheader\nt\ta\n0\t1\n")
    with pytest.raises(DataError, match="first column must be 'time'"):
        read_storage(p)
    # a label twice: readers took the first silently (a pelvis moment balanced at the knee)
    p.write_text("x\nendheader\ntime\tknee_moment\tb\tknee_moment\n0\t1\t2\t3\n")
    with pytest.raises(DataError, match=r"line 3: column 'knee_moment' appears twice \(columns 2 and 4\)"):
        read_storage(p)


def test_a_storage_file_cut_at_a_line_break_is_refused(tmp_path):
    # cut mid-row a file is refused by its short last row; cut at a line break only the header's nRows can tell
    # (OpenSim's own readers take the shorter table without a word)
    t = np.linspace(0.0, 1.0, 11)
    whole = write_storage(tmp_path / "whole.sto", t, {"a": np.sin(t)})
    lines = whole.read_text().splitlines(keepends=True)
    cut = tmp_path / "cut.sto"
    cut.write_text("".join(lines[:-4]))
    with pytest.raises(DataError, match=r"'.*cut.sto' holds 7 data rows, fewer than the nRows=11 of its header"):
        read_storage(cut)
    assert read_storage(whole).time.size == 11
    longer = tmp_path / "longer.sto"  # more rows than declared (a file appended to): read as it is
    longer.write_text("".join(lines) + "1.1\t0.5\n")
    assert read_storage(longer).time.size == 12


def _opensim_python():
    """A Python that can import opensim (the extra), or None."""
    try:
        out = subprocess.run([sys.executable, "-c", "import opensim"], capture_output=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return sys.executable if out.returncode == 0 else None


def test_opensim_reads_our_sto(tmp_path):
    python = _opensim_python()
    if python is None:
        pytest.skip("the opensim package (cafaxc[opensim]) is not installed")
    t = np.linspace(0.0, 0.1, 11)
    path = write_storage(tmp_path / "f.sto", t, {"m1": np.sin(t), "m2|tendon_force": 1e3 * t})
    code = ("import sys, opensim\n"
            "tab = opensim.TimeSeriesTable(sys.argv[1])\n"
            "print(tab.getNumRows(), tab.getNumColumns(), list(tab.getColumnLabels()), tab.getIndependentColumn()[3],"
            " tab.getDependentColumn('m2|tendon_force')[10])\n")
    out = subprocess.run([python, "-c", code, str(path)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    line = out.stdout.strip().splitlines()[-1]
    assert line.startswith("11 2 ['m1', 'm2|tendon_force']")
    assert float(line.split()[-2]) == pytest.approx(0.03) and float(line.split()[-1]) == pytest.approx(100.0)
