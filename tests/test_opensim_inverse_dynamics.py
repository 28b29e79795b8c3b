"""Joint moments by OpenSim's own inverse dynamics from the motion and an ExternalLoads file (issue 17 item 1,
``--external-loads``): against OpenSim's ID result of the walk, through the joint solve, and the bad inputs."""
import json
import re

import numpy as np
import pytest

from cafaxc.cli import main
from cafaxc.data import DataError, default_data_dir
from cafaxc.opensim import inverse_dynamics, opensim_available, read_external_loads, read_storage, solve, write_storage

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
pytestmark = [pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available"),
              pytest.mark.skipif(not opensim_available(), reason="the opensim package is not installed")]


@pytest.fixture(autouse=True)
def _cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def _files():
    return GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_grf.xml"


def test_the_walk_moments_match_opensims_own_inverse_dynamics_result():
    # subject01_walk_ID.sto is walk_Setup_ID.xml's result (coordinates low-passed at 6 Hz, muscles excluded); the
    # same filter here reproduces it to the file's printed precision (measured: at most 1.0e-4 N·m at pelvis_tilt,
    # 2.9e-5 N·m at the ankles, against RMS moments of 14–60 N·m)
    ours = inverse_dynamics(*_files())
    reference = read_storage(GAIT / "subject01_walk_ID.sto")
    np.testing.assert_allclose(ours.time, reference.time, atol=1e-9)
    assert set(ours.labels) == set(reference.labels)
    for label in reference.labels:
        ref = reference.column(label)
        assert np.abs(ours.column(label) - ref).max() <= 2e-4, label
        assert np.abs(ours.column(label) - ref).max() <= 1e-5 * np.sqrt(np.mean(ref ** 2)), label
    # the filter is what the reference used: unfiltered, the hips differ by tens of N·m (measured 43 N·m)
    raw = inverse_dynamics(*_files(), lowpass_hz=None)
    assert np.abs(raw.column("hip_flexion_r_moment") - reference.column("hip_flexion_r_moment")).max() > 10.0


def test_solving_from_external_loads_is_solving_from_the_id_file(tmp_path):
    model, ik, grf = _files()
    a = solve(model, ik, external_loads=grf, model="so", t0=0.7, t1=1.2)
    b = solve(model, ik, GAIT / "subject01_walk_ID.sto", model="so", t0=0.7, t1=1.2)
    assert a.solution.coordinates == b.solution.coordinates
    np.testing.assert_allclose(a.solution.moments, b.solution.moments, atol=2e-4)
    np.testing.assert_allclose(a.solution.excitation, b.solution.excitation, atol=1e-5)
    out = tmp_path / "so"
    assert main(["opensim", "solve", "--osim", str(model), "--kinematics", str(ik), "--external-loads", str(grf),
                 "--model", "so", "--t0", "0.7", "--t1", "1.2", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["inputs"]["external_loads"] == str(grf)
    assert "OpenSim inverse dynamics" in summary["inputs"]["moments"]


def test_the_opensim_child_writes_nothing_into_the_working_folder(tmp_path, monkeypatch):
    """OpenSim writes an opensim.log into its working folder: the children ran in the user's, leaving (or
    overwriting) an opensim.log there. They now run in a temporary folder; a relative CAFAXC_CACHE still works."""
    work = tmp_path / "work"
    work.mkdir()
    (work / "opensim.log").write_text("the user's own file\n")
    monkeypatch.chdir(work)
    monkeypatch.setenv("CAFAXC_CACHE", "relative-cache")
    moments = inverse_dynamics(*_files(), lowpass_hz=5.0)  # a key no other test computes: the child runs
    assert moments.time.size > 0 and np.all(np.isfinite(moments.column("hip_flexion_r_moment")))
    assert (work / "opensim.log").read_text() == "the user's own file\n"
    assert sorted(p.name for p in work.iterdir()) == ["opensim.log", "relative-cache"]
    assert list((work / "relative-cache" / "opensim").glob("inverse-dynamics-*.npz"))


def _loads_copy(folder, datafile=None, body="calcn_r"):
    """A copy of the walk's ExternalLoads file in ``folder`` naming ``datafile`` (default: the walk's, absolute) and
    applying the right foot's force to ``body``."""
    datafile = datafile or str(GAIT / "subject01_walk_grf.mot")
    text = (GAIT / "subject01_walk_grf.xml").read_text()
    text = text.replace("<datafile>subject01_walk_grf.mot</datafile>", f"<datafile>{datafile}</datafile>")
    path = folder / f"grf_{body}_{abs(hash(datafile))}.xml"
    path.write_text(text.replace("<applied_to_body>calcn_r</applied_to_body>",
                                 f"<applied_to_body>{body}</applied_to_body>"))
    return path


def test_bad_external_loads_are_one_sentence_and_write_nothing(tmp_path, capsys, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv("CAFAXC_CACHE", str(cache))
    grf = read_storage(GAIT / "subject01_walk_grf.mot")
    write_storage(tmp_path / "late.mot", grf.time + 10.0, dict(zip(grf.labels, grf.data.T)))
    write_storage(tmp_path / "no_torque.mot", grf.time, {c: grf.column(c) for c in grf.labels
                                                         if c != "ground_torque_y"})
    (tmp_path / "garbled.xml").write_text("<OpenSimDocument><ExternalLoads><datafile>x.mot</datafi")
    (tmp_path / "other.xml").write_text("<OpenSimDocument><Model name='m'/></OpenSimDocument>")
    cases = [
        (tmp_path / "missing.xml", "external loads file '.*missing.xml' does not exist"),
        (tmp_path / "garbled.xml", "external loads file '.*garbled.xml' is not an XML file"),
        (tmp_path / "other.xml", "holds no <ExternalLoads> element"),
        (_loads_copy(tmp_path, "nowhere.mot"), "names data file 'nowhere.mot', which does not exist"),
        (_loads_copy(tmp_path, str(tmp_path / "no_torque.mot")),
         "ExternalForce 'right' reads column 'ground_torque_y' \\(torque_identifier\\), which data file"),
        (_loads_copy(tmp_path, body="foot_r"), "applied to body 'foot_r', which model .* does not have"),
        (_loads_copy(tmp_path, str(tmp_path / "late.mot")), "the time ranges do not overlap: kinematics file"),
    ]
    model, ik, _ = _files()
    for loads, message in cases:
        out = tmp_path / "out"
        code = main(["opensim", "solve", "--osim", str(model), "--kinematics", str(ik), "--external-loads",
                     str(loads), "--model", "so", "--out", str(out)])
        err = capsys.readouterr().err
        assert code == 2, err
        assert err.count("\n") == 1, err
        assert re.search(message, err), err
        assert not out.exists()
        assert not cache.exists() or not any(cache.rglob("inverse-dynamics-*"))
    with pytest.raises(DataError, match="names no <datafile>"):
        (tmp_path / "nodata.xml").write_text("<OpenSimDocument><ExternalLoads/></OpenSimDocument>")
        read_external_loads(tmp_path / "nodata.xml")
    assert main(["opensim", "solve", "--osim", str(model), "--kinematics", str(ik), "--external-loads",
                 str(GAIT / "subject01_walk_grf.xml"), "--id-lowpass", "-3", "--out", str(tmp_path / "o")]) == 2
    assert "must be a positive frequency in Hz" in capsys.readouterr().err


def test_a_cutoff_the_motions_sampling_cannot_carry_is_one_sentence_before_opensim(tmp_path, capsys, monkeypatch):
    """Found trying the command as a new user: ``--id-lowpass 1000`` on the walk's 60 Hz motion (Nyquist 30 Hz) ran,
    converged and exited 0 with OpenSim's filter output instead of moments: the right hip's ID RMS 1035 N·m against
    28.9 unfiltered and 24.9 at 6 Hz (measured 24 Dec; 30 Hz: 60.6, 29.5 Hz: 1916, 28.8 Hz: 55.0, while 6-28.5 Hz give
    24.9-28.6, approaching the unfiltered 28.9 as they should). A cut-off at or above 0.9 of the Nyquist frequency of
    the motion's samples is refused, naming the file, its rate and the limit, before OpenSim runs."""
    import sys

    from cafaxc.parameters import ParameterError

    idyn = sys.modules["cafaxc.opensim.inverse_dynamics"]  # the package's name is the function

    def child_result(*args, **kwargs):
        raise AssertionError("OpenSim's inverse dynamics ran with a cut-off the motion cannot carry")

    model, ik, grf = _files()
    # the refused cut-offs: what OpenSim's filter answers there, measured (right hip ID RMS, N·m; unfiltered 28.9)
    for hz in (27.1, 28.8, 30.0, 1000.0):
        monkeypatch.setattr(idyn, "child_result", child_result)
        with pytest.raises(ParameterError, match=r"cut-off of the inverse dynamics, "
                                                      rf"{hz:g} Hz, is not below 27 Hz \(0.9 of the Nyquist frequency"
                                                      r" of kinematics file '.*subject01_walk_IK.mot', sampled at "
                                                      r"60 Hz\)"):
            inverse_dynamics(model, ik, grf, lowpass_hz=hz)
    out = tmp_path / "o"
    assert main(["opensim", "solve", "--osim", str(model), "--kinematics", str(ik), "--external-loads", str(grf),
                 "--model", "so", "--id-lowpass", "1000", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--id-lowpass" in err and "is not below 27 Hz" in err, err
    assert not out.exists()
    monkeypatch.undo()
    # just below the limit OpenSim's filter still works: the hip's RMS between the 6 Hz and the unfiltered ones
    hip = [np.sqrt(np.mean(inverse_dynamics(model, ik, grf, lowpass_hz=hz).column("hip_flexion_r_moment") ** 2))
           for hz in (6.0, 26.9, None)]
    assert hip[0] < hip[1] < hip[2] < 1.1 * hip[0] + 5.0, hip
