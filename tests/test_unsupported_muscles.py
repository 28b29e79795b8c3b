"""A muscle of a class cafaxc has no model of: reported by the import and the solve, refused only when selected.

The test model is the Gait10dof18musc model with ``glut_max_l`` turned into an OpenSim ``RigidTendonMuscle`` (a class
OpenSim loads and cafaxc has no model of), written to ``tmp_path``.
"""
import json
import re

import pytest

from cafaxc.cli import main
from cafaxc.data import default_data_dir
from cafaxc.opensim import import_model, opensim_available, solve
from cafaxc.opensim.osim import UnsupportedMuscles
from cafaxc.parameters import ParameterError

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
needs_data = pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available")
needs_opensim = pytest.mark.skipif(not opensim_available(), reason="the opensim package is not installed")
pytestmark = needs_data
OTHER = "RigidTendonMuscle"


@pytest.fixture(autouse=True)
def _cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    text = (GAIT / "subject01.osim").read_text()
    pattern = re.compile(r'<Millard2012EquilibriumMuscle name="glut_max_l">(.*?)</Millard2012EquilibriumMuscle>', re.S)
    changed, count = pattern.subn(lambda m: f'<{OTHER} name="glut_max_l">{m.group(1)}</{OTHER}>', text)
    assert count == 1
    path = tmp_path_factory.mktemp("unsupported") / "subject01_rigid_glut.osim"
    path.write_text(changed)
    return path


def _no_geometry(monkeypatch):
    """OpenSim's geometry made to fail: a refusal must come before it."""
    import sys

    solve_module = sys.modules["cafaxc.opensim.solve"]

    def geometry_from_opensim(*args, **kwargs):
        raise AssertionError("the geometry was computed before the refusal")

    monkeypatch.setattr(solve_module, "geometry_from_opensim", geometry_from_opensim)


def test_the_import_of_every_muscle_lists_the_unsupported_ones_with_their_class(model):
    with pytest.warns(UnsupportedMuscles, match=f"glut_max_l \\({OTHER}\\)"):
        imported = import_model(model)
    assert imported.unsupported == {"glut_max_l": OTHER}
    assert len(imported.muscles) == 17 and "glut_max_l" not in imported.muscles
    # the other muscles are those of the unchanged model, number for number
    whole = import_model(GAIT / "subject01.osim")
    assert whole.unsupported == {}
    assert all(imported.muscles[m] == whole.muscles[m] for m in imported.muscles)
    with pytest.raises(ParameterError, match=f"muscle 'glut_max_l' .* is a {OTHER}, which cafaxc has no model of"):
        import_model(model, muscles=["soleus_r", "glut_max_l"])


def test_a_model_of_only_unsupported_muscles_is_one_sentence(model, tmp_path):
    text = model.read_text().replace("Millard2012EquilibriumMuscle", OTHER)
    only = tmp_path / "only.osim"
    only.write_text(text)
    with pytest.raises(ParameterError, match="has no muscle of a class cafaxc can import: hamstrings_r "
                                             f"\\({OTHER}\\), .*; supported classes"):
        import_model(only)


def test_the_import_command_writes_the_others_and_prints_the_list(model, tmp_path, capsys):
    out = tmp_path / "m.toml"
    assert main(["opensim", "import", str(model), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert f"glut_max_l ({OTHER})" in err and "wrote 17 muscles" in err and "glut_max_l," not in err.split("wrote")[1]
    assert main(["opensim", "import", str(model), "--out", str(tmp_path / "n.toml"), "--muscles", "glut_max_l"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and OTHER in err and not (tmp_path / "n.toml").exists()


@needs_opensim
def test_a_solve_that_leaves_the_muscle_out_runs_and_reports_it(model, tmp_path, capsys):
    out = tmp_path / "so"
    assert main(["opensim", "solve", "--osim", str(model), "--kinematics", str(GAIT / "subject01_walk_IK.mot"),
                 "--moments", str(GAIT / "subject01_walk_ID.sto"), "--model", "so", "--coordinates", "ankle_angle_r",
                 "--t0", "0.8", "--t1", "1.0", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["unsupported_muscles"] == {"glut_max_l": OTHER}
    assert summary["muscles"] == ["gastroc_r", "soleus_r", "tib_ant_r"]
    r = solve(model, GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              muscles=["soleus_r", "tib_ant_r"], t0=0.8, t1=1.0)
    assert r.unsupported == {"glut_max_l": OTHER} and r.solution.muscles == ("soleus_r", "tib_ant_r")
    # the same numbers as the unchanged model's solve
    same = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
                 muscles=["soleus_r", "tib_ant_r"], t0=0.8, t1=1.0)
    assert same.unsupported == {} and (r.solution.excitation == same.solution.excitation).all()


@needs_opensim
def test_a_solve_that_selects_the_muscle_is_one_sentence(model, monkeypatch, capsys):
    args = (model, GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto")
    sentence = f"muscle 'glut_max_l' of model file '.*' is a {OTHER}, which cafaxc has no model of"
    with pytest.raises(ParameterError, match=sentence + ".*--coordinates"):  # by the coordinate it spans
        solve(*args, model="so", coordinates=["hip_flexion_l"], t0=0.8, t1=1.0)
    _no_geometry(monkeypatch)
    with pytest.raises(ParameterError, match=sentence + ".*--muscles"):  # by name
        solve(*args, model="so", muscles=["soleus_r", "glut_max_l"], t0=0.8, t1=1.0)
    with pytest.raises(ParameterError, match=sentence + ".*--muscles"):  # every muscle, the default
        solve(*args, model="so", t0=0.8, t1=1.0)
    assert main(["opensim", "solve", "--osim", str(model), "--kinematics", str(GAIT / "subject01_walk_IK.mot"),
                 "--moments", str(GAIT / "subject01_walk_ID.sto"), "--model", "so", "--muscles", "glut_max_l",
                 "--out", str(model.parent / "never")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and OTHER in err and not (model.parent / "never").exists()


@needs_opensim
def test_an_emg_map_naming_the_muscle_names_its_class(model, tmp_path, monkeypatch):
    import numpy as np

    from cafaxc.data import DataError
    from cafaxc.opensim import write_storage

    t = np.arange(0.0, 2.0, 1e-3)
    emg = write_storage(tmp_path / "emg.sto", t, {"GMAX": np.sin(200 * t)}, name="emg")
    emg_map = tmp_path / "map.txt"
    emg_map.write_text("glut_max_l = GMAX\n")
    _no_geometry(monkeypatch)
    with pytest.raises(DataError, match=f"EMG map '.*' names muscle 'glut_max_l', a {OTHER}, which cafaxc has no "
                                        "model of: leave it out of the map"):
        solve(model, GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="cafaxc",
              muscles=["soleus_r"], emg=emg, emg_map=emg_map, t0=0.8, t1=1.0)


def test_an_override_of_an_unsupported_muscle_is_refused_naming_its_class(model, tmp_path, capsys):
    """An override file's ``[muscles.glut_max_l]`` for a muscle whose class cafaxc has no model of was accepted and
    silently never used (the muscle is left out). Refused, as it can apply in no selection of this model: one
    sentence naming the file, the muscle and its class, before anything is written."""
    overrides = tmp_path / "overrides.toml"
    overrides.write_text("[muscles.glut_max_l]\nf_max = 2000.0\n")
    expected = (f"override file '{overrides}': muscle 'glut_max_l' of model file '{model}' is a {OTHER}, which cafaxc "
                "has no model of")
    for muscles in (None, ["soleus_r"]):
        with pytest.raises(ParameterError, match=re.escape(expected)):
            import_model(model, muscles=muscles, overrides=overrides)
    out = tmp_path / "m.toml"
    assert main(["opensim", "import", str(model), "--overrides", str(overrides), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert expected in err and "[muscles.glut_max_l]" in err and len(err.strip().splitlines()) == 1 and not out.exists()
    overrides.write_text("[muscles.soleus_l]\nf_max = 2000.0\n")  # a supported muscle left unselected: accepted
    assert import_model(model, muscles=["soleus_r"], overrides=overrides).muscles.keys() == {"soleus_r"}
