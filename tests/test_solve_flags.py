"""The newest options of `cafaxc opensim solve` tried as a new user would (issue 17, trust): each flag reaches the
solve, and a value the chosen model would ignore is one sentence before any work."""
import sys

import pytest

from cafaxc.cli import main
from cafaxc.data import default_data_dir
from cafaxc.opensim import opensim_available, solve
from cafaxc.parameters import ParameterError

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
pytestmark = [pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available"),
              pytest.mark.skipif(not opensim_available(), reason="the opensim package is not installed")]
FILES = (GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto") if GAIT else ()


def _args(out, *extra):
    return ["opensim", "solve", "--osim", str(FILES[0]), "--kinematics", str(FILES[1]), "--moments", str(FILES[2]),
            "--out", str(out), *extra]


@pytest.fixture(autouse=True)
def _cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def _no_model_read(monkeypatch):
    def import_model(*args, **kwargs):
        raise AssertionError("the model was read before the arguments were checked")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "import_model", import_model)


def test_slack_rounding_on_the_command_line_reaches_the_solve(tmp_path, monkeypatch):
    """The README and the guide name ``--slack-rounding``; the command said 'unrecognized arguments'."""
    seen = {}

    def stop(*args, **kwargs):
        seen.update(kwargs)
        raise ParameterError("stopped here")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "solve", stop)
    assert main(_args(tmp_path / "a", "--slack-rounding")) == 2 and seen["slack_rounding"] is True
    assert main(_args(tmp_path / "b")) == 2 and seen["slack_rounding"] is False
    assert main(_args(tmp_path / "c", "--no-slack-rounding")) == 2 and seen["slack_rounding"] is False


@pytest.mark.parametrize("change, message", [
    ({"model": "so"}, "'slack_rounding' (--slack-rounding) is an option of the joint solve; static optimization"),
    ({"model": "hill"}, "'slack_rounding' (--slack-rounding) rounds the kink at slack of a compliant CaFaXC or DM "
                        "tendon; model 'hill' "),
    ({"model": "opensim"}, "model 'opensim' "),
    ({"model": "cafac"}, "model 'cafac' "),
    ({"model": "cafaxc", "formulation": "explicit"}, "'slack_rounding' (--slack-rounding) rounds the kink in the "
                                                     "implicit form only; the explicit form keeps it exact"),
    ({"model": "dm", "tendons": "rigid"}, "'slack_rounding' (--slack-rounding) rounds the kink at slack of a "
                                          "compliant tendon; with every tendon rigid (--tendons rigid) there is none"),
], ids=["so", "hill", "opensim", "cafac", "explicit", "rigid"])
def test_slack_rounding_that_the_solve_would_ignore_is_one_sentence(change, message, monkeypatch):
    _no_model_read(monkeypatch)
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace(")", r"\)")):
        solve(*FILES, coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, slack_rounding=True, **change)


RUN = ["opensim", "run", "--osim", str(FILES[0]) if FILES else "", "--excitations",
       str(GAIT / "walk_subject_controls.sto") if GAIT else "", "--lengths",
       str(GAIT / "walk_subject_MuscleAnalysis_Length.sto") if GAIT else "", "--muscles", "soleus_r", "--start", "0.8",
       "--end", "1.0"]


def test_run_refuses_tendons_that_its_model_would_ignore_or_blames_the_flag(tmp_path, capsys):
    """``opensim run --model opensim --tendons rigid`` ran the file's tendons and said nothing (``solve`` refuses
    it); ``--model huxley --tendons rigid`` blamed an ignore_tendon_compliance the file does not have."""
    out = tmp_path / "f.sto"
    assert main([*RUN, "--model", "opensim", "--tendons", "rigid", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "'tendons' = 'rigid' (--tendons) sets the tendons of the paper's models" in err, err
    assert "OpenSim's classes keep each muscle's own ignore_tendon_compliance" in err and not out.exists()
    assert main([*RUN, "--model", "huxley", "--tendons", "rigid", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "ignore_tendon_compliance in" not in err and "(--tendons rigid) makes every tendon rigid" in err, err
    assert main([*RUN, "--model", "hill", "--tendons", "rigid", "--out", str(out)]) == 0
    assert "wrote hill tendon forces of 1 muscle, 0.8–1 s" in capsys.readouterr().err


@pytest.mark.parametrize("name, value", [("state_floors", "yes"), ("state_floors", "no"), ("state_floors", 1),
                                         ("closure", "yes"), ("closure", 0), ("verbose", "no"), ("verbose", None)])
def test_a_switch_that_is_not_a_bool_is_one_sentence_before_any_work(name, value, monkeypatch):
    """``state_floors="no"`` was truthy: the floors were on, silently (``closure="yes"`` was refused only after
    OpenSim's geometry and the warm start)."""
    _no_model_read(monkeypatch)
    allowed = r"True, False or None \(the model's default\)" if name != "verbose" else "True or False"
    with pytest.raises(ParameterError, match=f"^'{name}' must be {allowed}, got {value!r}$"):
        solve(*FILES, model="cafaxc", coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, **{name: value})
