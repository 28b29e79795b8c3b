"""``cafaxc opensim solve`` and `cafaxc.opensim.solve` on the Gait10dof18musc walk (issue 17 items 2–4, bad inputs)."""
import json
import os
from pathlib import Path

import numpy as np
import pytest

from cafaxc.cli import main
from cafaxc.data import DataError, default_data_dir
from cafaxc.files import OutputError
from cafaxc.opensim import opensim_available, read_storage, solve, write_storage
from cafaxc.opensim.solve import OUTPUT_FILES
from cafaxc.parameters import ParameterError

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
pytestmark = [pytest.mark.skipif(GAIT is None or not GAIT.is_dir(), reason="OpenSim example data not available"),
              pytest.mark.skipif(not opensim_available(), reason="the opensim package is not installed")]


def _args(out, *extra):
    return ["opensim", "solve", "--osim", str(GAIT / "subject01.osim"), "--kinematics",
            str(GAIT / "subject01_walk_IK.mot"), "--moments", str(GAIT / "subject01_walk_ID.sto"), "--out", str(out),
            *extra]


@pytest.fixture(autouse=True)
def _cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def test_static_optimization_of_the_whole_walk_writes_the_fixed_outputs(tmp_path, capsys):
    out = tmp_path / "so"
    assert main(_args(out, "--model", "so", "--t0", "0.62", "--t1", "1.85")) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["converged"] and summary["model"] == "so" and len(summary["muscles"]) == 18
    # the pelvis and lumbar coordinates carry no muscle of this model: reported, not silently dropped
    assert summary["unspanned_coordinates"] == ["pelvis_tilt", "pelvis_tx", "pelvis_ty", "lumbar_extension"]
    err = capsys.readouterr().err
    assert "not balanced: pelvis_tilt" in err
    assert f"(Solve_Succeeded, {summary['nodes']} bounded least squares," in err  # one per node, not IPOPT iterations
    assert max(summary["reserve_fraction_of_moment_rms"].values()) < 0.01
    exc = read_storage(out / "excitations.sto")
    assert exc.name == "controls" and set(exc.labels) == set(summary["muscles"])
    assert exc.time[0] == pytest.approx(0.62) and exc.time[-1] == pytest.approx(1.85)
    assert read_storage(out / "reserves.sto").labels == tuple(summary["coordinates"])
    assert main(_args(out, "--model", "so")) == 2  # refused: outputs exist and no --force
    assert "already holds 'excitations.sto'" in capsys.readouterr().err
    assert main(_args(out, "--model", "so", "--force")) == 0


def test_one_ankle_jointly_with_cafaxc_balances_every_node():
    # --coordinates alone: the muscles are those spanning the right ankle; the knee the gastrocnemius also crosses is
    # left out of the balance and said so
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              coordinates=["ankle_angle_r"], t0=0.8, t1=1.1)
    s = r.solution
    assert r.converged, s.status
    assert set(s.muscles) == {"gastroc_r", "soleus_r", "tib_ant_r"}
    assert r.left_out == ("knee_angle_r",) and "hip_flexion_l" in r.unspanned
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    assert s.reserve_fraction()["ankle_angle_r"] < 0.02
    assert set(r.summary()["delays"]) == set(s.muscles)
    frame = r.to_dataframe()
    assert list(frame.columns[:2]) == ["time", "gastroc_r|excitation"] and len(frame) == s.t.size
    units = frame.attrs["units"]  # the column names are the .sto outputs'; their units beside them
    assert set(units) == set(frame.columns) and units["time"] == "s" and units["soleus_r|tendon_force"] == "N"
    assert units["ankle_angle_r|reserve"] == "N·m" and units["tib_ant_r|excitation"] == "-"
    # one line each (a notebook cell ending in `r` printed every array of the solution: ~600 lines here)
    for text in (repr(r), repr(s)):
        assert "\n" not in text and len(text) < 400, text
    assert repr(s).startswith("JointSolution(cafaxc, 3 muscles, 1 coordinate, 0.8-1.1 s, ") and "converged" in repr(s)


def test_muscle_analysis_files_give_the_same_solution_as_opensim(tmp_path):
    # the no-OpenSim path: lengths and moment arms as MuscleAnalysis writes them (here from OpenSim's own numbers)
    from cafaxc.opensim import geometry_from_opensim, geometry_from_storage, import_model

    model = import_model(GAIT / "subject01.osim")
    geo = geometry_from_opensim(model.path, GAIT / "subject01_walk_IK.mot", list(model.muscles), model.coordinates)
    write_storage(tmp_path / "walk_Length.sto", geo.time, {m: geo.length(m) for m in geo.muscles})
    files = [write_storage(tmp_path / f"walk_MomentArm_{c}.sto", geo.time,
                           {m: geo.moment_arm(m, c) for m in geo.muscles}) for c in geo.coordinates]
    offline = geometry_from_storage(tmp_path / "walk_Length.sto", files)
    kwargs = dict(moments=GAIT / "subject01_walk_ID.sto", model="so", t0=0.7, t1=1.2)
    a = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", **kwargs).solution
    b = solve(GAIT / "subject01.osim", geometry=offline, **kwargs).solution
    assert a.coordinates == b.coordinates
    np.testing.assert_allclose(b.excitation, a.excitation, atol=1e-9)


def test_an_unconverged_solve_is_not_a_success(tmp_path, capsys):
    code = main(_args(tmp_path / "u", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0",
                      "--max-iterations", "2"))
    assert code == 1
    assert json.loads((tmp_path / "u" / "summary.json").read_text())["converged"] is False
    assert "NOT converged" in capsys.readouterr().err


def test_bad_inputs_are_one_sentence_and_write_nothing(tmp_path, capsys):
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    columns = {(c if c != "knee_angle_r" else "knee_r"): ik.data[:, k] for k, c in enumerate(ik.labels)}
    bad_ik = write_storage(tmp_path / "bad_ik.mot", ik.time, columns, in_degrees=True)
    ident = read_storage(GAIT / "subject01_walk_ID.sto")
    no_knee = write_storage(tmp_path / "id.sto", ident.time, {c: ident.data[:, k] for k, c in enumerate(ident.labels)
                                                              if c != "knee_angle_l_moment"})
    late = write_storage(tmp_path / "late.sto", ident.time + 10.0, dict(zip(ident.labels, ident.data.T)))
    emg = write_storage(tmp_path / "emg.sto", ik.time, {"TA": np.sin(ik.time)})
    (tmp_path / "map.txt").write_text("tib_ant_r = TA\nvastus = TA\n")
    (tmp_path / "map2.txt").write_text("tib_ant_r = TIBANT\n")
    cases = [
        (["--kinematics", str(bad_ik)], "column 'knee_r' is not a coordinate of model"),
        (["--moments", str(no_knee)], "has no moment for coordinate 'knee_angle_l'"),
        (["--moments", str(late)], "the time ranges do not overlap"),
        (["--coordinates", "ankle_angle_r", "--emg", str(emg), "--emg-map", str(tmp_path / "map.txt")],
         "names muscle 'vastus', which is not one of the muscles solved"),
        (["--coordinates", "ankle_angle_r", "--emg", str(emg), "--emg-map", str(tmp_path / "map2.txt")],
         "names column 'TIBANT' (muscle 'tib_ant_r'), which EMG file"),
        (["--coordinates", "pelvis_tilt"], "coordinate 'pelvis_tilt' is spanned by none of the muscles"),
        (["--muscles", "vasti_x"], "muscle 'vasti_x' is not a supported muscle"),
        (["--model", "so", "--t0", "3.0"], "is not inside the common time range"),
    ]
    for extra, message in cases:
        out = tmp_path / "out"
        args = _args(out, *extra)
        for flag in ("--kinematics", "--moments"):  # a repeated flag replaces the default one
            if flag in extra and args.count(flag) == 2:
                i = args.index(flag)
                del args[i:i + 2]
        assert main(args) == 2, extra
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
        assert not out.exists()
    with pytest.raises(ParameterError, match="either the joint moments .* or the external loads"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              external_loads=GAIT / "subject01_walk_grf.xml")


def test_opensim_classes_through_the_joint_solve_with_the_muscles_chosen():
    # MocoInverse's muscles (DeGroote, rigid tendon, no passive force, width 1.5) for the three right-ankle muscles;
    # --muscles without --coordinates solves those muscles only (it once solved every muscle of the model)
    from cafaxc.models.degroote import DeGrooteParameters
    from cafaxc.opensim import import_model

    chosen = ["gastroc_r", "soleus_r", "tib_ant_r"]
    imported = import_model(GAIT / "subject01.osim")
    native = {m: DeGrooteParameters(name=m, f_max=p.f_max, l_opt=p.l_opt, se_slack=p.se_slack, pennation=p.pennation,
                                    v_max=p.v_max, tau_act=p.tau_act, tau_deact=p.tau_deact, ignore_passive=True,
                                    width_scale=1.5, rigid_tendon=True)
              for m, p in imported.native.items() if m in chosen}
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              model="opensim", native=native, muscles=chosen, t0=0.8, t1=1.1)
    s = r.solution
    assert r.converged, s.status
    assert s.model == "opensim" and list(s.muscles) == chosen
    assert set(s.coordinates) == {"knee_angle_r", "ankle_angle_r"}  # the knee only through the gastrocnemius
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    assert s.reserve_fraction()["ankle_angle_r"] < 0.02  # measured 0.02 %


def test_the_models_own_compliant_classes_converge_on_the_right_ankle(tmp_path, capsys):
    # --model opensim with compliant tendons, the implicit form: the file's own Millard2012 muscles (damped) through
    # the Python API, and the same muscles as OpenSim's Thelen2003 replacement through the command. Measured (0.8–1.1
    # s, nodes 0.02 s): Millard 64 iterations, reserve 0.23 % of the ankle's ID RMS; Thelen 34, 0.46 %. The
    # excitations stay at or above the classes' minimum activation (0.01), their lower bound
    from cafaxc.opensim.forward import replace_muscles

    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              model="opensim", coordinates=["ankle_angle_r"], t0=0.8, t1=1.1, dt=0.02)
    s = r.solution
    assert r.converged, s.status
    assert set(s.muscles) == {"gastroc_r", "soleus_r", "tib_ant_r"} and s.model == "opensim"
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    assert s.reserve_fraction()["ankle_angle_r"] < 0.01 and s.excitation.min() >= 0.01
    thelen = replace_muscles(GAIT / "subject01.osim", "Thelen2003Muscle")
    out = tmp_path / "thelen"
    args = ["opensim", "solve", "--osim", str(thelen), "--kinematics", str(GAIT / "subject01_walk_IK.mot"),
            "--moments", str(GAIT / "subject01_walk_ID.sto"), "--model", "opensim", "--coordinates", "ankle_angle_r",
            "--t0", "0.8", "--t1", "1.1", "--dt", "0.02", "--out", str(out)]
    assert main(args) == 0, capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["converged"] and summary["model"] == "opensim"
    assert summary["reserve_fraction_of_moment_rms"]["ankle_angle_r"] < 0.01
    excitations = read_storage(out / "excitations.sto")
    assert excitations.data.min() >= 0.01


def test_the_right_leg_in_early_stance_converges_with_the_state_floors():
    # the nine right-leg muscles, 0.62–1.0 s, nodes 0.02 s: without the floors on the cross-bridge moments
    # (redundancy.STATE_FLOORS) IPOPT's iterates reach negative Q0, Q2, where the DM closure's rates explode, and the
    # solve ended in a restoration failure (158 iterations); with them it converges (165 iterations). Measured in the
    # explicit form under IPOPT's monotone barrier update, and pinned to them: the defaults (implicit form, adaptive
    # update first) converge with the floors too (114 iterations) but at another local optimum (hip 10.0 %, knee
    # 8.0 %), and without them at this one or that one, as the last bits of the moment arms fall (test below)
    from cafaxc.control.redundancy import STATE_FLOORS

    leg = ["hamstrings_r", "bifemsh_r", "glut_max_r", "iliopsoas_r", "rect_fem_r", "vasti_r", "gastroc_r", "soleus_r",
           "tib_ant_r"]
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              muscles=leg, t0=0.62, t1=1.0, dt=0.02, state_floors=True, formulation="explicit",
              initial_activation="steady", ipopt_options={"mu_strategy": "monotone"})
    s = r.solution
    assert r.converged, s.status
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    for k, name in enumerate(s.state_names):
        if name in ("Q0", "Q2"):
            assert s.states[:, :, k].min() >= STATE_FLOORS[name] - 1e-6
    assert max(s.reserve_fraction().values()) < 0.08  # measured 6.6 % (knee), 6.4 % (hip), 0.8 % (ankle)


def _short_soleus_model(tmp_path):
    """The walk's model with soleus_r's tendon slack length 0.2735 m: its resting fibre below 0.5 l_opt."""
    text = (GAIT / "subject01.osim").read_text()
    start = text.index('<Millard2012EquilibriumMuscle name="soleus_r">')
    at = text.index("<tendon_slack_length>", start)
    end = text.index("</tendon_slack_length>", at)
    model = tmp_path / "short_soleus.osim"
    model.write_text(text[:at] + "<tendon_slack_length>0.2735" + text[end:])
    return model


def test_a_short_resting_fibre_is_a_warning_and_the_joint_solve_runs(tmp_path):
    """A resting fibre below 0.5 l_opt (soleus_r with a longer tendon) stopped the solve's warm start with advice to
    pass --allow-unphysical, a flag `solve` does not have; now the paths are checked first (a warning naming the
    muscle) and the solve runs, as `run` and `track` do (whether IPOPT then converges on a soleus this far down its
    ascending limb is the solver's matter: it is reported, not refused)."""
    model = _short_soleus_model(tmp_path)
    with pytest.warns(UserWarning, match="soleus_r"):
        r = solve(model, GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
                  coordinates=["ankle_angle_r"], t0=0.8, t1=1.1, max_iterations=50)
    assert set(r.solution.muscles) == {"gastroc_r", "soleus_r", "tib_ant_r"} and r.solution.status


def test_every_model_of_the_issue_is_offered_and_an_unconverged_hill_solve_exits_1(tmp_path, capsys):
    from cafaxc.opensim.cli import SOLVE_CHOICES
    from cafaxc.opensim.solve import SOLVE_MODELS

    assert SOLVE_CHOICES == SOLVE_MODELS and {"cafaxc", "opensim", "hill", "dm", "so"} <= set(SOLVE_MODELS)
    code = main(_args(tmp_path / "h", "--model", "hill", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1",
                      "1.0", "--max-iterations", "3"))
    summary = json.loads((tmp_path / "h" / "summary.json").read_text())
    err = capsys.readouterr().err
    assert code == 1 and summary["converged"] is False and summary["model"] == "hill"
    assert "did not converge" in err and "last iterate, not a solution" in err


def test_state_floors_on_the_command_line_reach_the_solve(tmp_path, monkeypatch):
    import sys

    solve_module = sys.modules["cafaxc.opensim.solve"]  # the package's `solve` is the function, not the module
    seen = {}

    def stop(*args, **kwargs):
        seen.update(kwargs)
        raise ParameterError("stopped here")

    monkeypatch.setattr(solve_module, "solve", stop)
    assert main(_args(tmp_path / "f", "--state-floors")) == 2 and seen["state_floors"] is True
    assert main(_args(tmp_path / "g", "--no-state-floors", "--initial-activation", "steady", "--formulation",
                      "explicit", "--no-closure")) == 2
    assert seen["state_floors"] is False and seen["initial_activation"] == "steady" and seen["closure"] is False
    assert seen["formulation"] == "explicit"
    # not given: None, which `solve` resolves by model (solve.MOTION_DEFAULTS)
    assert main(_args(tmp_path / "h")) == 2
    assert seen["state_floors"] is None and seen["initial_activation"] is None and seen["formulation"] is None
    assert seen["closure"] is None
    assert not (tmp_path / "f").exists()


def test_the_right_leg_in_early_stance_converges_without_the_state_floors():
    # the nine right-leg muscles, 0.62–1.0 s, nodes 0.02 s, no floors: the explicit form under IPOPT's monotone barrier
    # update ended in a restoration failure (123 iterations), the implicit form under it at the iteration limit
    # (1000); the implicit form under the adaptive update (redundancy.BARRIER_STRATEGIES) converges. Asserted: what
    # every converged point of this problem satisfies (IPOPT's acceptance, the moment balance at every node, the
    # bounds), not which local optimum it is. The problem has (at least) two: with the moment arms as OpenSim's child
    # computes them, 140 iterations to reserves of 6.4 %, 6.6 %, 0.7 % of the ID RMS (hip, knee, ankle; cost 10.28);
    # with them scaled by 1 + 1e-15, 327 iterations to 10.0 %, 8.0 %, 0.8 % (cost 13.66, a worse optimum), by
    # 1 − 1e-15 246 iterations to the same (measured; so do 1 + 1e-14, at 1 − 1e-13 and 1 + 1e-12 the first). The
    # reserves of this problem's better optimum are asserted by the test with the floors above (explicit form, monotone
    # update: 6.4 %, 6.6 %, 0.8 % with the moment arms scaled by 1, 1 ± 1e-15 and 1 + 1e-14 alike, measured), and the
    # defaults' by the test below
    from cafaxc.settings import DEFAULT_SETTINGS

    leg = ["hamstrings_r", "bifemsh_r", "glut_max_r", "iliopsoas_r", "rect_fem_r", "vasti_r", "gastroc_r", "soleus_r",
           "tib_ant_r"]
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              muscles=leg, t0=0.62, t1=1.0, dt=0.02, initial_activation="steady", state_floors=False)
    s = r.solution
    assert r.converged, s.status
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)  # measured 2.5e-10 and 1.6e-9 at the two optima
    # IPOPT accepts a point whose every constraint is met to constr_viol_tol (1e-4 by default) in the problem's own
    # scaling; measured at most 4e-7 (the implicit contraction residual at the worse optimum)
    for kind, violation in s.violations.muscle.items():
        assert violation.max() <= 1e-4, kind
    assert s.excitation.min() >= DEFAULT_SETTINGS.u_min and s.excitation.max() <= 1.0
    assert np.all(np.isfinite(s.states)) and np.all(np.isfinite(s.tendon_force))


def test_the_defaults_let_the_muscles_enter_the_window_active():
    # the nine right-leg muscles, 0.62–1.0 s (right heel strike), nodes 0.02 s, with the defaults of `solve`
    # (solve.MOTION_DEFAULTS: a free first node and the floors on Q0, Q2 for CaFaXC). With the muscles held in the
    # steady state of their first excitation (the old default, test above) the right hip's reserve RMS is 6.4 % of
    # its ID RMS, most of it at the first nodes: the hip moment goes from −9 to −37 N·m in the first 20 ms and a
    # resting muscle cannot follow (24.6 % of the hip's ID RMS at the first node, 140 iterations). Measured with the
    # defaults: 132 iterations, reserves 1.42 % (hip), 3.89 % (knee), 0.88 % (ankle), 1.7 % at the first node; with
    # the moment arms scaled by 1 ± 1e-15 (the test above is sensitive to that) 117 and 135 iterations, hip 1.42 and
    # 1.35 %, knee 3.89 and 3.90 %, first node 1.73 and 1.78 %: the same optimum
    leg = ["hamstrings_r", "bifemsh_r", "glut_max_r", "iliopsoas_r", "rect_fem_r", "vasti_r", "gastroc_r", "soleus_r",
           "tib_ant_r"]
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              muscles=leg, t0=0.62, t1=1.0, dt=0.02)
    s = r.solution
    assert r.converged, s.status
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    hip = s.coordinates.index("hip_flexion_r")
    assert abs(s.reserves[0, hip]) < 0.05 * rms[hip]
    fractions = s.reserve_fraction()
    assert fractions["hip_flexion_r"] < 0.02 and fractions["knee_angle_r"] < 0.05 and fractions["ankle_angle_r"] < 0.01
    for k, name in enumerate(s.state_names):  # the floors are on by default
        if name in ("Q0", "Q2"):
            assert s.states[:, :, k].min() >= -1e-6


def test_more_bad_inputs_are_one_sentence_before_any_work(tmp_path, capsys, monkeypatch):
    """Found trying the command as a new user: a muscle named twice was solved as two muscles sharing its load
    (exit 0), a muscle chosen beside coordinates it does not cross was written with its excitation at the floor as if
    solved, --id-lowpass beside --moments was ignored, --coordinates '' was reported as an empty --muscles, --t1 before --t0 as a window outside the files, a
    negative --max-iterations and an --out below a file were tracebacks or errno text after the solve, an EMG map
    naming a muscle twice kept the last line, and a flat EMG column was not named."""
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    t = np.linspace(0.0, 2.5, 2501)  # raw EMG at 1 kHz
    emg = write_storage(tmp_path / "emg.sto", t, {"TA": np.sin(40 * t), "FLAT": np.zeros(t.size)})
    (tmp_path / "twice.txt").write_text("tib_ant_r = TA\ntib_ant_r = FLAT\n")
    (tmp_path / "flat.txt").write_text("tib_ant_r = FLAT\n")
    (tmp_path / "a_file").write_text("")
    ident = read_storage(GAIT / "subject01_walk_ID.sto")
    both = write_storage(tmp_path / "both.sto", ident.time, {**dict(zip(ident.labels, ident.data.T)),
                                                             "ankle_angle_r_force": ident.data[:, 0]})
    degrees = write_storage(tmp_path / "motion_copy.mot", ik.time, dict(zip(ik.labels, ik.data.T)), in_degrees=True)
    ankle = ["--model", "so", "--coordinates", "ankle_angle_r"]
    cases = [
        (["--model", "so", "--muscles", "soleus_r,tib_ant_r,soleus_r"], "names muscle 'soleus_r' twice"),
        (["--model", "so", "--coordinates", "ankle_angle_r,ankle_angle_r"], "names coordinate 'ankle_angle_r' twice"),
        (["--model", "so", "--coordinates", ""], "--coordinates '' names no coordinate"),
        (["--model", "so", "--moments", str(both)], "has two columns for coordinate 'ankle_angle_r' "
                                                    "('ankle_angle_r_moment' and 'ankle_angle_r_force')"),
        (["--model", "so", "--muscles", "soleus_r,vasti_r", "--coordinates", "ankle_angle_r"],
         "muscle 'vasti_r' spans none of the coordinates balanced (ankle_angle_r); add one it spans (knee_angle_r)"),
        (["--model", "so", "--t0", "1.0", "--t1", "0.8"], "t1 = 0.8 s is not after t0 = 1 s"),
        (["--model", "so", "--cost", "activation3"], "'cost' (--cost) is an option of the joint solve"),  # ignored
        (["--model", "so", "--max-iterations", "5"], "'max_iterations' (--max-iterations) is an option of the joint "
                                                     "solve; static optimization (model 'so') has no muscle dynamics "
                                                     "and no IPOPT"),  # was accepted and ignored
        # the motion given as the moments: its bare coordinate columns were read as N·m (exit 0, reserves 2.2 %)
        (["--model", "so", "--moments", str(GAIT / "subject01_walk_IK.mot")],
         "is the kinematics file; pass OpenSim's inverse-dynamics result as the moments"),
        (["--model", "so", "--moments", str(degrees)], "says inDegrees=yes: it holds angles (a kinematics file?), not "
                                                       "joint moments"),
        (["--model", "so", "--t0", "0.8", "--t1", "0.82", "--dt", "0.1"],
         "'dt' = 0.1 s is longer than the window 0.8–0.82 s"),  # named neither the window nor --t0/--t1
        (["--model", "so", "--dt", "1e-6"], "'dt' = 1e-06 s over the window 0–2.5 s gives 2,499,998 nodes; the limit"
                                            " is 100,000"),  # static optimization of 2.5 million nodes (stopped)
        (["--model", "so", "--id-lowpass", "4"], "--id-lowpass filters the coordinates of OpenSim's inverse dynamics "
                                                 "(--external-loads); the moments of --moments are used as they are"),
        (["--coordinates", "ankle_angle_r", "--max-iterations", "-5"], "'max_iterations' must be a positive whole"),
        ([*ankle, "--emg", str(emg)], "--emg needs --emg-map FILE"),  # was "needs both the EMG file and the EMG map"
        ([*ankle, "--emg-map", str(tmp_path / "flat.txt")], "and --emg-map needs --emg EMG.sto"),
        ([*ankle, "--emg", str(emg), "--emg-map", str(tmp_path / "twice.txt")],
         "line 2: muscle 'tib_ant_r' is mapped again (to column 'FLAT', already to 'TA')"),
        ([*ankle, "--emg", str(emg), "--emg-map", str(tmp_path / "flat.txt")],
         "column 'FLAT' (muscle 'tib_ant_r'): EMG envelope is zero everywhere"),
    ]
    for extra, message in cases:
        out = tmp_path / "out"
        args = _args(out, *extra)
        if args.count("--moments") == 2:  # a repeated flag replaces the default one
            i = args.index("--moments")
            del args[i:i + 2]
        assert main(args) == 2, extra
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
        assert not out.exists()
    monkeypatch.chdir(tmp_path)
    assert main(_args("-", "--model", "so")) == 2 and not (tmp_path / "-").exists()  # it made a folder named '-'
    assert "the solve writes a folder of files, not standard output" in capsys.readouterr().err
    assert main(_args(tmp_path / "a_file" / "out", "--model", "so")) == 2
    err = capsys.readouterr().err
    assert "output folder '" in err and "is a file, not a folder" in err and err.count("\n") == 1, err
    # a file system that refuses new entries although access() says yes (root; /proc): the solve ran, then
    # "output folder '/proc/x' cannot be made: No such file or directory"
    assert main(_args("/proc/cafaxc-out", "--model", "so", "--coordinates", "ankle_angle_r")) == 2
    err = capsys.readouterr().err
    refused = "nothing can be created in '/proc'" if os.access("/proc", os.W_OK) else "'/proc' is not writable"
    assert err.startswith(f"cafaxc: error: output folder '/proc/cafaxc-out' cannot be written: {refused}")
    assert err.count("\n") == 1, err
    read_only = tmp_path / "read_only"
    read_only.mkdir()
    monkeypatch.setattr(os, "access", lambda path, mode: Path(path) != read_only)  # as a user without root sees it
    assert main(_args(read_only / "out", "--model", "so")) == 2
    err = capsys.readouterr().err
    assert f"cannot be written: '{read_only}' is not writable" in err and err.count("\n") == 1, err


def test_the_correlation_and_lag_of_an_excitation_at_its_bound_are_undefined(tmp_path):
    # static optimization leaves tib_ant_r at the excitation floor over 0.8-1.0 s: its correlation with an EMG
    # envelope and its lags were reported as numbers (0.0 and -0.14 s) computed from rounding
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    t = np.arange(0.0, 2.5, 0.001)
    emg = write_storage(tmp_path / "emg.sto", t, {"TA": np.sin(40 * t) * (1 + np.sin(t))})
    (tmp_path / "map.txt").write_text("tib_ant_r = TA\n")
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, emg=emg, emg_map=tmp_path / "map.txt")
    k = r.solution.muscles.index("tib_ant_r")
    assert np.ptp(r.solution.excitation[:, k]) == 0.0 and ik.time[0] <= 0.8
    assert r.emg["tib_ant_r"]["correlation"] is None and r.emg["tib_ant_r"]["lag_s"] is None
    summary = r.summary()
    still = "the excitation does not change over the window"
    assert summary["delays"]["tib_ant_r"] == {"xcorr_lag_s": None, "xcorr_correlation": None, "onset_delay_s": None,
                                              "xcorr_lag_reason": still, "onset_delay_reason": still}
    soleus = summary["delays"]["soleus_r"]  # active: its delays stay numbers
    assert isinstance(soleus["xcorr_lag_s"], float) and soleus["xcorr_lag_reason"] is None


def test_a_path_warning_is_one_line_and_the_flag_it_names_exists(tmp_path, capsys):
    """The warning of a short resting fibre came out of `opensim solve` as Python's two-line warning with a source
    line, and advised --allow-unphysical, which `opensim solve` did not have."""
    model = _short_soleus_model(tmp_path)
    args = ["opensim", "solve", "--osim", str(model), "--kinematics", str(GAIT / "subject01_walk_IK.mot"), "--moments",
            str(GAIT / "subject01_walk_ID.sto"), "--model", "so", "--coordinates", "ankle_angle_r", "--t0", "0.8",
            "--t1", "1.1"]
    assert main([*args, "--out", str(tmp_path / "a")]) == 0
    warnings = [line for line in capsys.readouterr().err.splitlines() if "soleus_r" in line]
    assert len(warnings) == 1 and warnings[0].startswith("cafaxc: warning: muscle 'soleus_r'"), warnings
    assert "--allow-unphysical" in warnings[0]
    assert main([*args, "--allow-unphysical", "--out", str(tmp_path / "b")]) == 0
    assert "soleus_r" not in capsys.readouterr().err


@pytest.mark.parametrize("change, message", [
    ({"muscles": []}, "'muscles' must name at least one muscle"),  # was every muscle
    ({"muscles": "soleus_r,,tib_ant_r"}, "'muscles' must name at least one muscle, each by a non-empty name"),
    ({"coordinates": []}, "'coordinates' must name at least one coordinate"),  # was 'need at least one array'
    ({"reserve_weight": -1.0}, "'reserve_weight' must be a positive number, got -1.0"),  # was 'math domain error'
    ({"reserve_weight": float("nan")}, "'reserve_weight' must be a positive number, got nan"),  # LAPACK's complaint
    ({"cost": "excitation3"}, "'cost' must be one of excitation2, activation3, got 'excitation3'"),  # so: ignored
    ({"tolerance": -1.0}, "'tolerance' must be IPOPT's positive convergence tolerance, got -1.0"),  # CasADi's stats
    ({"t0": True}, "'t0' must be a time in s, got True"),  # was 1 s
    ({"ipopt_options": {"max_cpu_tim": 60}}, "'ipopt_options': IPOPT refuses option 'max_cpu_tim' = 60 (no such "
                                             "option)"),  # "you have not solved the Opti stack yet", after the guess
    ({"ipopt_options": {"max_cpu_time": 60, "mu_strategy": "fast"}},
     "'ipopt_options': IPOPT refuses option 'mu_strategy' = 'fast' (a value of the wrong type or outside its range)"),
    ({"ipopt_options": {"linear_solver": "ma27"}}, "IPOPT refuses option 'linear_solver' = 'ma27' (not available "
                                                   "here)"),  # HSL is not in PyPI casadi's IPOPT
    ({"ipopt_options": ["max_cpu_time", 60]}, "'ipopt_options' must be a dict of IPOPT option names to values"),
    # options static optimization ignored without a word (it minimises the squared activations node by node)
    ({"cost": "activation3"}, "'cost' (--cost) is an option of the joint solve; static optimization (model 'so')"),
    ({"state_floors": False}, "'state_floors' (--state-floors) is an option of the joint solve"),
    ({"initial_activation": "free"}, "'initial_activation' (--initial-activation) is an option of the joint solve"),
    ({"formulation": "implicit"}, "'formulation' (--formulation) is an option of the joint solve"),
    ({"model": "hill", "state_floors": True}, "'state_floors' (--state-floors) bounds the cross-bridge moments Q0, "
                                              "Q2 of CaFaXC and DM; model 'hill' has none"),
    # IPOPT's options with static optimization (no IPOPT), accepted and ignored until 24 Dec
    ({"max_iterations": 5}, "'max_iterations' (--max-iterations) is an option of the joint solve; static "
                            "optimization (model 'so') has no muscle dynamics and no IPOPT"),
    ({"tolerance": 1e-3}, "'tolerance' is an option of the joint solve"),
    ({"ipopt_options": {"max_cpu_time": 60}}, "'ipopt_options' is an option of the joint solve"),
    ({"verbose": True}, "'verbose' is an option of the joint solve"),
    # the inverse dynamics' filter with the moments given (the command refused --id-lowpass with --moments already)
    ({"id_lowpass": 4.0}, "'id_lowpass' = 4.0 filters the coordinates of OpenSim's inverse dynamics "
                          "(external_loads=...); the moments given are used as they are"),
    ({"id_lowpass": None}, "'id_lowpass' = None filters the coordinates"),
    # OpenSim's class parameters with a model that does not run the classes
    ({"model": "cafaxc", "native": {}}, "'native' replaces the parameter sets of the muscles' OpenSim classes, which "
                                        "only model 'opensim' uses; model 'cafaxc' would ignore it"),
    ({"closure": True}, "'closure' (--closure) is an option of the joint solve"),
    ({"model": "opensim", "closure": True}, "'closure' (--closure) bounds the cross-bridge moments Q0, Q1, Q2 of "
                                            "CaFaXC and DM; model 'opensim' has none"),
    ({"lead_in": 0.2}, "'lead_in' (--lead-in) is an option of the joint solve"),
    ({"model": "cafaxc", "lead_in": -0.1}, "'lead_in' (--lead-in) must be a non-negative time in s solved before the "
                                           "window, got -0.1"),
    ({"model": "cafaxc", "lead_in": "0.2"}, "'lead_in' (--lead-in) must be a non-negative time in s"),
    ({"model": "cafaxc", "lead_in": 1e-9}, "'lead_in' (--lead-in) = 1e-09 s is shorter than half the node spacing"),
    ({"switch_width": 0.001}, "'switch_width' (--switch-width) is an option of the joint solve"),
    ({"model": "cafaxc", "switch_width": 0.0}, "'switch_width' (--switch-width) must be a positive number"),
    ({"model": "cafaxc", "switch_width": True}, "'switch_width' (--switch-width) must be a positive number"),
], ids=["no-muscle", "empty-name", "no-coordinate", "negative-weight", "nan-weight", "unknown-cost",
        "negative-tolerance", "bool-time", "misspelt-ipopt-option", "ipopt-value", "ipopt-solver", "ipopt-list",
        "so-cost", "so-floors", "so-start", "so-formulation", "hill-floors", "so-iterations", "so-tolerance",
        "so-ipopt", "so-verbose", "lowpass-with-moments", "unfiltered-with-moments", "cafaxc-native", "so-closure", "opensim-closure", "so-lead-in", "negative-lead-in",
        "string-lead-in", "tiny-lead-in", "so-switch-width", "zero-switch-width", "bool-switch-width"])
def test_bad_python_arguments_are_one_sentence(change, message, monkeypatch):
    import sys

    def import_model(*args, **kwargs):
        raise AssertionError("the model was read before the arguments were checked")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "import_model", import_model)
    kwargs = {"model": "so", "coordinates": ["ankle_angle_r"], "t0": 0.8, "t1": 1.0, **change}
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace(")", r"\)")):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", **kwargs)


def test_the_implicit_form_of_a_rigid_tendon_class_is_one_sentence_before_the_warm_start(monkeypatch):
    # OpenSim's compliant classes have the implicit form (the default); a rigid tendon's fibre is the path's geometry
    # and has none: asking for it names the muscle before static optimization or the solve runs
    import sys

    from cafaxc.models.degroote import DeGrooteParameters

    def static_optimization(*args, **kwargs):
        raise AssertionError("the warm start ran before the formulation was checked")

    monkeypatch.setattr(sys.modules["cafaxc.control.redundancy"], "static_optimization", static_optimization)
    native = {m: DeGrooteParameters(name=m, rigid_tendon=True) for m in ("gastroc_r", "soleus_r", "tib_ant_r")}
    with pytest.raises(ParameterError, match="'formulation' \\(--formulation\\) 'implicit' is not available for "
                                             "muscle 'gastroc_r': its OpenSim class has a rigid tendon"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              model="opensim", native=native, coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, formulation="implicit")


def test_numpy_numbers_are_numbers_and_good_ipopt_options_pass(capfd, monkeypatch):
    # a window and a node spacing as numpy float32 were refused ("'dt' must be a positive node spacing in s, got
    # np.float32(0.01)"); IPOPT options it accepts pass the check silently (the model is read after the checks),
    # and its help text of a refused one stays off the terminal
    import sys

    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              coordinates=["ankle_angle_r"], t0=np.float32(0.8), t1=np.float64(1.0), dt=np.float32(0.02))
    assert r.converged and r.solution.t[0] == pytest.approx(0.8) and r.solution.t.size == 11

    class Checked(Exception):
        pass

    def import_model(*args, **kwargs):
        raise Checked

    with monkeypatch.context() as m:
        m.setattr(sys.modules["cafaxc.opensim.solve"], "import_model", import_model)
        with pytest.raises(Checked):
            solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
                  model="cafaxc", ipopt_options={"max_cpu_time": 60, "mu_strategy": "monotone"})
    with pytest.raises(ParameterError, match="mu_strategy"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="cafaxc",
              ipopt_options={"mu_strategy": "fast"})
    out, err = capfd.readouterr()
    assert "mu_strategy" not in out and "mu_strategy" not in err


def test_times_that_do_not_overlap_are_refused_before_opensim_computes_the_geometry(tmp_path, monkeypatch):
    # the moment arms of a first solve take OpenSim seconds to minutes (Rajagopal: 40 s); the files' times are known
    import sys

    solve_module = sys.modules["cafaxc.opensim.solve"]

    def geometry_from_opensim(*args, **kwargs):
        raise AssertionError("OpenSim's geometry was computed before the times were checked")

    monkeypatch.setattr(solve_module, "geometry_from_opensim", geometry_from_opensim)
    ident = read_storage(GAIT / "subject01_walk_ID.sto")
    late = write_storage(tmp_path / "late.sto", ident.time + 10.0, dict(zip(ident.labels, ident.data.T)))
    with pytest.raises(DataError, match="the time ranges do not overlap: inverse-dynamics file '.*late.sto' covers"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", late, model="so")
    with pytest.raises(DataError, match="the window 3–4 s is not inside the common time range"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              t0=3.0, t1=4.0)

    def inverse_dynamics(*args, **kwargs):
        raise AssertionError("OpenSim's inverse dynamics ran before the window was checked against the motion")

    monkeypatch.setattr(solve_module, "inverse_dynamics", inverse_dynamics)
    with pytest.raises(DataError, match="the window 3–4 s is not inside the common time range 0–2.5 s \\(kinematics"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", external_loads=GAIT / "subject01_walk_grf.xml",
              model="so", t0=3.0, t1=4.0)
    with pytest.raises(ParameterError, match="'dt' = 1 s is longer than the window 0.8–1 s"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", external_loads=GAIT / "subject01_walk_grf.xml",
              model="so", t0=0.8, t1=1.0, dt=1.0)


def test_a_lead_in_before_the_inputs_is_refused_before_opensim_computes_the_geometry(tmp_path, monkeypatch,
                                                                                        capsys):
    import sys

    def geometry_from_opensim(*args, **kwargs):
        raise AssertionError("OpenSim's geometry was computed before the lead-in was checked")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "geometry_from_opensim", geometry_from_opensim)
    out = tmp_path / "out"
    assert main(_args(out, "--coordinates", "ankle_angle_r", "--t0", "0.3", "--t1", "0.6", "--lead-in", "0.5")) == 2
    err = capsys.readouterr().err
    assert "'lead_in' (--lead-in) = 0.5 s starts the solve at -0.2 s, before the inputs' common first time 0 s " \
           "(inverse-dynamics file" in err and "shorten it or start the window later (--t0)" in err, err
    assert err.count("\n") == 1 and not out.exists()


def test_the_command_and_the_solution_say_the_window_was_solved_after_a_lead_in(tmp_path, capsys):
    """With --lead-in the command's line, the solution's repr and the report's title said only "0.8-1 s", as for a
    solve without one; they now add "after a 0.1 s lead-in"."""
    out = tmp_path / "out"
    assert main(_args(out, "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0", "--dt", "0.02",
                      "--lead-in", "0.1")) == 0
    err = capsys.readouterr().err
    assert "3 muscles, 1 coordinate, 0.8-1 s after a 0.1 s lead-in; largest reserve" in err, err
    summary = json.loads((out / "summary.json").read_text())
    # the lead-in starts CaFaXC at rest, where it otherwise starts free: summary.json did not say which start was
    # solved (nor the closure's form), so two output folders could not be told apart
    assert summary["lead_in_s"] == 0.1 and summary["initial_activation"] == "steady"
    assert summary["state_floors"] is True and summary["moment_ratios"] is False
    plain = tmp_path / "plain"
    assert main(_args(plain, "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0", "--dt", "0.02",
                      "--moment-ratios")) == 0
    summary = json.loads((plain / "summary.json").read_text())
    assert summary["lead_in_s"] == 0.0 and summary["initial_activation"] == "free" and summary["moment_ratios"] is True
    so = tmp_path / "so"
    assert main(_args(so, "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0", "--model", "so")) == 0
    summary = json.loads((so / "summary.json").read_text())
    assert (summary["initial_activation"], summary["state_floors"], summary["moment_ratios"]) == (None, None, None)


def test_a_lead_in_from_rest_reaches_the_right_leg_in_stance():
    # the nine right-leg muscles at right heel strike (0.62–1.0 s, nodes 0.02 s) solved from rest 0.2 s before it,
    # through the late swing (the default for CaFaXC without a lead-in is a free first node: the test above, hip
    # 1.42 %, knee 3.89 %, ankle 0.88 %). Measured: 177 iterations; reserves 2.28 % (hip), 1.27 % (knee), 0.64 %
    # (ankle) of their ID RMS, 6.4 % of the hip's at the first node of the window
    leg = ["hamstrings_r", "bifemsh_r", "glut_max_r", "iliopsoas_r", "rect_fem_r", "vasti_r", "gastroc_r", "soleus_r",
           "tib_ant_r"]
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              muscles=leg, t0=0.62, t1=1.0, dt=0.02, lead_in=0.2)
    s = r.solution
    assert r.converged, s.status
    summary = r.summary()
    assert summary["t0"] == pytest.approx(0.62) and summary["nodes"] == 20 and summary["lead_in_s"] == pytest.approx(0.2)
    assert s.violations.t[0] == pytest.approx(0.42)
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    fractions = s.reserve_fraction()
    assert fractions["hip_flexion_r"] < 0.03 and fractions["knee_angle_r"] < 0.02 and fractions["ankle_angle_r"] < 0.01


def test_a_write_stopped_midway_leaves_the_folder_as_it_was(tmp_path, monkeypatch):
    # --force wrote the files one by one over the old ones, the summary before the figure: stopped in the figure,
    # the folder held the new summary beside the old report (or, stopped earlier, the old summary beside new data)
    kwargs = dict(model="so", coordinates=["ankle_angle_r"])
    first = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
                  t0=0.8, t1=1.0, **kwargs)
    second = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
                   t0=0.9, t1=1.2, **kwargs)
    out = first.write(tmp_path / "out")
    assert json.loads((out / "summary.json").read_text())["t0"] == pytest.approx(0.8)

    def stopped(*args, **kwargs):
        raise KeyboardInterrupt

    import matplotlib.figure

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", stopped)
    with pytest.raises(KeyboardInterrupt):
        second.write(out, overwrite=True)
    # the new files are written aside first: stopped, the folder holds the previous solve whole, and nothing else
    assert json.loads((out / "summary.json").read_text())["t0"] == pytest.approx(0.8)
    assert read_storage(out / "excitations.sto").time[0] == pytest.approx(0.8)
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUT_FILES)
    # a new folder stopped midway is not there at all (it held the files written so far, without a summary)
    with pytest.raises(KeyboardInterrupt):
        second.write(tmp_path / "new" / "out")
    assert not (tmp_path / "new" / "out").exists() and list((tmp_path / "new").iterdir()) == []
    monkeypatch.undo()
    second.write(out, overwrite=True)
    assert json.loads((out / "summary.json").read_text())["t0"] == pytest.approx(0.9)
    assert (out / "report.png").stat().st_size > 0 and sorted(p.name for p in out.iterdir()) == sorted(OUTPUT_FILES)
    assert second.write(tmp_path / "new" / "out") == tmp_path / "new" / "out"
    assert sorted(p.name for p in (tmp_path / "new" / "out").iterdir()) == sorted(OUTPUT_FILES)


def test_an_emg_file_sampled_like_envelopes_is_a_warning(tmp_path):
    # envelopes at the motion's 60 Hz given as --emg were high-passed at 20 Hz, rectified and tracked, without a word
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    envelope = write_storage(tmp_path / "envelopes.sto", ik.time, {"TA": 0.2 + 0.1 * np.sin(2 * np.pi * ik.time)})
    (tmp_path / "map.txt").write_text("tib_ant_r = TA\n")
    kwargs = dict(model="so", coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, emg_map=tmp_path / "map.txt")
    with pytest.warns(UserWarning, match=r"EMG file '.*envelopes.sto' is sampled at 60 Hz, below the 500 Hz of raw"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              emg=envelope, **kwargs)
    t = np.arange(0.0, 2.5, 0.001)
    raw = write_storage(tmp_path / "raw.sto", t, {"TA": np.sin(40 * t)})
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", emg=raw,
              **kwargs)


@pytest.mark.slow
def test_the_hill_model_solves_the_right_leg_swing_and_its_excitations_run_exactly_make_the_moments():
    # late swing: the knee extensors' MTUs shorten faster than their fibres' zero-load speed at rest, their tendons
    # go slack and the CE force clamps at 0; with those kinks exact both barrier updates stopped at 1000 iterations
    # (vasti_r's contraction residual at 1.77 s). Rounded in the collocation (HILL_ROUNDING) it converges (measured:
    # 84 iterations with one BLAS thread; reserves 0.14-0.20 % of the ID RMS)
    from cafaxc.control.collocation import SWITCH_WIDTH
    from cafaxc.inputs import LengthTrajectory, Sampled
    from cafaxc.models.options import ModelOptions
    from cafaxc.opensim import import_model
    from cafaxc.opensim.geometry import geometry_from_opensim
    from cafaxc.simulation import simulate

    coordinates = ["hip_flexion_r", "knee_angle_r", "ankle_angle_r"]
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="hill",
              coordinates=coordinates, t0=1.2, t1=1.85, dt=0.02, ipopt_options={"max_cpu_time": 300})
    s = r.solution
    assert r.converged, s.status
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    assert max(s.reserve_fraction().values()) < 0.005
    # the solved excitations run by the numba engine (no rounding, no blended force–velocity kink), from the steady
    # state under the first excitation (the solve's start): the moments their tendon forces make about each
    # coordinate against the solved muscles' moments, RMS over the nodes / the coordinate's ID RMS. Measured: with
    # the exact activation (τ switched by the sign of u − a) hip 3.5 %, knee 3.2 %, ankle 1.35 % (tendon forces within
    # 0.5-1.3 % of F_max); with the collocation's smooth τ switch (SWITCH_WIDTH) hip 1.9 %, knee 0.38 %, ankle 0.30 %:
    # most of the miss is the τ switch of deactivation, what is left the rounding and the force–velocity blend
    imported = import_model(GAIT / "subject01.osim")
    geometry = geometry_from_opensim(imported.path, GAIT / "subject01_walk_IK.mot", list(imported.muscles),
                                     imported.coordinates)
    after = geometry.time >= s.t[0]
    for options, bounds in ((ModelOptions(), (0.05, 0.05, 0.05)), (ModelOptions(switch_width=SWITCH_WIDTH),
                                                                   (0.03, 0.01, 0.01))):
        forces = np.empty_like(s.tendon_force)
        for k, m in enumerate(s.muscles):
            p, path = imported.muscles[m], geometry.lengths[:, geometry.muscles.index(m)]
            l0 = float(np.interp(s.t[0], geometry.time, path))
            settle = simulate("hill", p, float(s.excitation[0, k]), LengthTrajectory((0.0, 1.0), (l0, l0)),
                              t_out=np.array([0.0, 2.0]), options=options)
            run = simulate("hill", p, Sampled(tuple(s.t - s.t[0]), tuple(s.excitation[:, k]), kind="linear"),
                           LengthTrajectory(tuple(geometry.time[after] - s.t[0]), tuple(path[after])),
                           t_out=s.t - s.t[0], initial={n: settle.states[n][-1] for n in settle.states}, rtol=1e-9,
                           atol=1e-11, allow_unphysical=True, options=options)
            forces[:, k] = run.F_se
            assert np.abs(run.F_se - s.tendon_force[:, k]).max() < 0.025 * p.f_max, m
        miss = np.einsum("nmc,nm->nc", s.moment_arms, forces - s.tendon_force)
        fraction = np.sqrt(np.mean(miss ** 2, axis=0)) / rms
        assert np.all(fraction < np.array(bounds)), dict(zip(s.coordinates, fraction))


def test_a_kinematics_file_in_degrees_read_as_radians_is_one_sentence_before_opensim(tmp_path, capsys, monkeypatch):
    # the IK file with its header's inDegrees=yes changed to no (or the line lost): OpenSim computed the geometry of a
    # body folded many times over, 18 range warnings and 18 resting-fibre warnings followed, and the solve stopped on
    # "tendon slack length 0.3548 m exceeds the MTU length" of rect_fem_r, naming neither the file nor the cause
    import sys

    from cafaxc.opensim import check_kinematics, import_model

    text = (GAIT / "subject01_walk_IK.mot").read_text()
    assert "inDegrees=yes" in text
    (tmp_path / "says_no.mot").write_text(text.replace("inDegrees=yes", "inDegrees=no"))
    (tmp_path / "no_flag.mot").write_text(text.replace("inDegrees=yes\n", ""))
    geometry_module = sys.modules["cafaxc.opensim.geometry"]

    def child_result(*args, **kwargs):
        raise AssertionError("OpenSim was asked for the geometry of a motion in the wrong units")

    monkeypatch.setattr(geometry_module, "child_result", child_result)
    for name, flag in (("says_no.mot", "has inDegrees=no"), ("no_flag.mot", "has no inDegrees line")):
        args = _args(tmp_path / "out", "--model", "so")
        args[args.index("--kinematics") + 1] = str(tmp_path / name)
        assert main(args) == 2
        err = capsys.readouterr().err
        assert f"kinematics file '{tmp_path / name}' {flag} (angles in radians), but coordinate" in err, err
        assert "read as degrees; if its angles are in degrees, put inDegrees=yes in its header" in err
        assert err.count("\n") == 1 and not (tmp_path / "out").exists(), err
    # the same angles converted to radians (a rotational coordinate's range in the model is in radians) pass
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    coordinates = import_model(GAIT / "subject01.osim").coordinates
    radians = {c: np.radians(ik.data[:, k]) if coordinates[c].rotational else ik.data[:, k]
               for k, c in enumerate(ik.labels)}
    fine = read_storage(write_storage(tmp_path / "radians.mot", ik.time, radians))
    assert set(check_kinematics(fine, coordinates).values()) == set(coordinates)
    with pytest.raises(DataError, match="coordinate 'pelvis_tilt' \\(and 7 more\\) moves over"):  # the first column
        check_kinematics(read_storage(tmp_path / "says_no.mot"), coordinates)
    # one coordinate past a turn among others that fit (a subject turning on the spot) stays a range warning
    radians["hip_flexion_r"] = radians["hip_flexion_r"] + 2 * np.pi * np.linspace(0.0, 1.5, ik.time.size)
    turning = read_storage(write_storage(tmp_path / "turning.mot", ik.time, radians))
    with pytest.warns(UserWarning, match="coordinate 'hip_flexion_r' moves over .* outside the model's range"):
        check_kinematics(turning, coordinates)


def test_an_emg_map_is_checked_before_opensim_computes_the_geometry(tmp_path, monkeypatch):
    # a misspelt muscle or column of the map was found after OpenSim's moment arms (40 s for a new Rajagopal motion)
    import sys

    def geometry_from_opensim(*args, **kwargs):
        raise AssertionError("OpenSim's geometry was computed before the EMG map was checked")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "geometry_from_opensim", geometry_from_opensim)
    t = np.arange(0.0, 2.5, 0.001)
    emg = write_storage(tmp_path / "emg.sto", t, {"TA": np.sin(40 * t)})
    (tmp_path / "muscle.txt").write_text("tibant_r = TA\n")
    (tmp_path / "column.txt").write_text("tib_ant_r = TIBANT\n")
    kwargs = dict(model="so", coordinates=["ankle_angle_r"], emg=emg)
    with pytest.raises(DataError, match="names muscle 'tibant_r', which is not one of the muscles solved: the model "
                                        "has no supported muscle of that name"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              emg_map=tmp_path / "muscle.txt", **kwargs)
    with pytest.raises(DataError, match="names column 'TIBANT' \\(muscle 'tib_ant_r'\\), which EMG file"):
        solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
              emg_map=tmp_path / "column.txt", **kwargs)


def test_the_report_legend_names_the_emg_envelope_when_the_first_muscle_has_none(tmp_path):
    # the envelope × scale line of soleus_r was grey and nameless: the legend was the first panel's (gastroc_r)
    t = np.arange(0.0, 2.5, 0.001)
    emg = write_storage(tmp_path / "emg.sto", t, {"SOL": np.sin(40 * t) * (1 + np.sin(t))})
    (tmp_path / "map.txt").write_text("soleus_r = SOL\n")
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              coordinates=["ankle_angle_r"], t0=0.8, t1=1.1, emg=emg, emg_map=tmp_path / "map.txt")
    assert r.solution.muscles[0] == "gastroc_r"
    figure = r.figure()
    texts = [t.get_text() for t in figure.axes[0].get_legend().get_texts()]
    assert texts == ["static optimization", "EMG envelope × fitted scale"], texts


def test_excitations_sto_is_read_by_opensim_as_a_control_set(tmp_path):
    # the promise of the outputs: excitations.sto in OpenSim's controls layout, as CMC's *_controls.sto; OpenSim's own
    # ControlSet (child process: its CasADi clashes with PyPI casadi) reads a control per muscle with the solved values
    import subprocess
    import sys

    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              t0=0.62, t1=1.0)
    out = r.write(tmp_path / "so")
    s = r.solution
    k = s.t.size // 2
    code = ("import json, sys, opensim\n"
            "cs = opensim.ControlSet(opensim.Storage(sys.argv[1]))\n"
            "t = float(sys.argv[2])\n"
            "print(json.dumps([(cs.get(i).getName(), cs.get(i).getControlValue(t)) for i in range(cs.getSize())]))\n")
    done = subprocess.run([sys.executable, "-c", code, str(out / "excitations.sto"), repr(float(s.t[k]))],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    controls = dict(json.loads(done.stdout.strip().splitlines()[-1]))
    assert list(controls) == list(s.muscles)
    np.testing.assert_allclose([controls[m] for m in s.muscles], s.excitation[k], rtol=1e-12, atol=1e-15)


def test_cafaxc_and_cafac_lag_their_excitations_by_more_than_hill_on_the_walk(tmp_path):
    # the paper's point, on a short window of the walk (right stance 0.62-1.0 s, the three ankle muscles): CaFaXC's
    # force follows its excitation later than the Hill model's. Measured: lags 59, 64, 61 ms against 16, 21, 15 ms
    # (the page's nine muscles: CaFaXC 37-67 ms, median 52; Hill 4-29, median 17; the former metric gave CaFaXC a
    # median of 0 ms there and bifemsh_r -280 ms); every lag here correlates at r >= 0.85
    common = dict(muscles=["gastroc_r", "soleus_r", "tib_ant_r"], coordinates=["ankle_angle_r"], t0=0.62, t1=1.0,
                  dt=0.02, ipopt_options={"max_cpu_time": 60})
    files = (GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto")
    cafaxc, hill = (solve(*files, model=model, **common) for model in ("cafaxc", "hill"))
    assert cafaxc.converged and hill.converged
    for m in common["muscles"]:
        c, h = cafaxc.solution.delays()[m], hill.solution.delays()[m]
        assert c.lag_reason == h.lag_reason == "" and min(c.correlation, h.correlation) > 0.8
        assert 0.0 < h.lag < c.lag - 0.03 and c.lag < 0.12, (m, c.lag, h.lag)
    # CaFaC (calcium and facilitation on the Hill contraction; offered by the command since 24 Dec, it was
    # solve_joints only): the facilitation stage alone lags the Hill model's force too (measured 38, 101, 52 ms)
    out = tmp_path / "cafac"
    assert main(_args(out, "--model", "cafac", "--muscles", ",".join(common["muscles"]), "--coordinates",
                      "ankle_angle_r", "--t0", "0.62", "--t1", "1.0", "--dt", "0.02")) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["converged"] and summary["model"] == "cafac"
    for m in common["muscles"]:
        assert summary["delays"][m]["xcorr_lag_s"] > hill.solution.delays()[m].lag + 0.015, m
    cafaxc.write(tmp_path / "out")
    delays = json.loads((tmp_path / "out" / "summary.json").read_text())["delays"]
    assert delays["soleus_r"]["xcorr_lag_s"] == pytest.approx(cafaxc.solution.delays()["soleus_r"].lag)
    assert set(delays["soleus_r"]) == {"xcorr_lag_s", "xcorr_correlation", "onset_delay_s", "xcorr_lag_reason",
                                       "onset_delay_reason"}


def test_moments_sampled_apart_from_the_motion_are_balanced_as_sampled(tmp_path):
    """Found trying the command as a new user: the ID moments were resampled *linearly* onto the motion's samples
    before the solve's cubic splines, so moments sampled on another grid than the kinematics (CMC's kinematics, 4416
    rows, beside the 60 Hz ID file) were balanced as a polyline: on 0.62-1.85 s the right hip's moment at the nodes
    moved by up to 2.07 N·m (8 % of its RMS) from the ID file's own spline. Moments that are a cubic in time, sampled
    at 25 Hz, must reach the nodes exactly (a not-a-knot spline reproduces a cubic), whatever the motion's grid."""
    from cafaxc.opensim import geometry_from_opensim, import_model
    from cafaxc.opensim.geometry import MuscleGeometry

    model = import_model(GAIT / "subject01.osim")
    geo = geometry_from_opensim(model.path, GAIT / "subject01_walk_IK.mot", list(model.muscles), model.coordinates)
    t_id = np.arange(0.0, 2.5 + 1e-9, 0.04)

    def cubic(t):  # N·m, of the ankle's size over the window
        return -60.0 + 80.0 * (t - 0.9) - 900.0 * (t - 0.9) ** 2 + 2000.0 * (t - 0.9) ** 3

    ident = write_storage(tmp_path / "id_25hz.sto", t_id, {"ankle_angle_r_moment": cubic(t_id)})
    # the motion's own samples, offset from the ID's (the walk's geometry at 60 Hz)
    geometry = MuscleGeometry(geo.time, geo.muscles, geo.coordinates, geo.lengths, geo.moment_arms, geo.dependent,
                              "the walk's geometry")
    r = solve(GAIT / "subject01.osim", moments=ident, geometry=geometry, model="so", coordinates=["ankle_angle_r"],
              t0=0.8123, t1=0.9877)
    s = r.solution
    np.testing.assert_allclose(s.moments[:, 0], cubic(s.t), rtol=0, atol=1e-9 * np.abs(cubic(s.t)).max())


def test_an_input_in_the_output_folder_is_never_overwritten(tmp_path, capsys):
    """Found trying the command as a new user: the ID file kept in the output folder as ``reserves.sto`` and solved
    again with ``--force`` was replaced by the reserves (exit 0): the input was lost. Every input named like an
    output is refused, with or without --force, before any work; in Python `SolveResult.write` refuses to replace
    the files the result was solved from."""
    import shutil

    folder = tmp_path / "work"
    folder.mkdir()
    moments = folder / "reserves.sto"
    shutil.copy(GAIT / "subject01_walk_ID.sto", moments)
    before = moments.read_bytes()
    args = _args(folder, "--model", "so", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0", "--force")
    args[args.index("--moments") + 1] = str(moments)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert f"output folder '{folder}' would replace input file '{moments}'" in err and err.count("\n") == 1, err
    assert moments.read_bytes() == before and sorted(p.name for p in folder.iterdir()) == ["reserves.sto"]
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", moments, model="so",
              coordinates=["ankle_angle_r"], t0=0.8, t1=1.0)
    with pytest.raises(OutputError, match="would replace input file"):
        r.write(folder, overwrite=True)
    assert moments.read_bytes() == before and sorted(p.name for p in folder.iterdir()) == ["reserves.sto"]


def test_a_new_output_folder_is_made_as_any_folder_and_a_killed_writers_is_cleared(tmp_path):
    """Found trying the command as a new user: the folder the solve made was ``drwx------`` (the 0700 of the hidden
    folder it is written in first), so a colleague or a web server could not read the results, while every file in
    it was 0644 and every other command's folder follows the umask; and the hidden folder of a write killed with
    SIGKILL stayed beside it for good. A new folder is written through `cafaxc.files.atomic_folder` (the project's
    one helper: the umask's mode, a killed writer's folder removed by the next write of the same path)."""
    import os
    import tempfile

    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              coordinates=["ankle_angle_r"], t0=0.8, t1=1.0)
    umask = os.umask(0)
    os.umask(umask)
    killed = Path(tempfile.mkdtemp(prefix=".out.", suffix=".partial", dir=tmp_path))  # as a SIGKILL leaves it
    (killed / "excitations.sto").write_text("half")
    out = r.write(tmp_path / "out")
    assert out.stat().st_mode & 0o777 == 0o777 & ~umask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUT_FILES)


def test_a_folder_where_a_file_belongs_and_a_file_where_the_folder_belongs_are_named_so(tmp_path, capsys):
    """Found trying the command as a new user: ``--kinematics`` naming a folder said the folder 'does not exist', and
    ``--out`` naming an existing file said '(pass --force to overwrite)', which --force did not change."""
    (tmp_path / "a_file").write_text("mine")
    folder = tmp_path / "a_folder"
    folder.mkdir()
    (tmp_path / "map.txt").write_text("soleus_r = A\n")
    so = ["--model", "so", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0"]
    cases = [
        (["--kinematics", str(folder)], f"storage file '{folder}' is a folder, not a file"),
        (["--moments", str(folder)], f"storage file '{folder}' is a folder, not a file"),
        (["--osim", str(folder)], f"model file '{folder}' is a folder, not a file"),
        (["--emg", str(folder), "--emg-map", str(tmp_path / "map.txt")], f"storage file '{folder}' is a folder"),
        (["--emg", str(tmp_path / "a_file"), "--emg-map", str(folder)], f"EMG map '{folder}' is a folder, not a file"),
    ]
    for extra, message in cases:
        args = _args(tmp_path / "out", *so)
        for flag in ("--kinematics", "--moments", "--osim"):
            if flag in extra:
                i = args.index(flag)
                del args[i:i + 2]
        assert main([*args, *extra]) == 2, extra
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
        assert not (tmp_path / "out").exists()
    for force in ((), ("--force",)):
        assert main(_args(tmp_path / "a_file", *so, *force)) == 2
        err = capsys.readouterr().err
        assert f"output folder '{tmp_path / 'a_file'}' is a file; choose a folder" in err, err
        assert "--force" not in err and err.count("\n") == 1, err
        assert (tmp_path / "a_file").read_text() == "mine"


def test_the_summary_names_its_inputs_so_that_a_script_elsewhere_finds_them(tmp_path, monkeypatch):
    """Found trying the command as a new user: run from the data folder with relative names, ``summary.json`` held
    the model as an absolute path but the kinematics and the moments as given ('subject01_walk_IK.mot'), which a
    script reading the summary from anywhere else could not open."""
    monkeypatch.chdir(GAIT)
    out = tmp_path / "so"
    assert main(["opensim", "solve", "--osim", "subject01.osim", "--kinematics", "subject01_walk_IK.mot", "--moments",
                 "subject01_walk_ID.sto", "--model", "so", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1",
                 "1.0", "--out", str(out)]) == 0
    inputs = json.loads((out / "summary.json").read_text())["inputs"]
    monkeypatch.chdir(tmp_path)
    for key, name in (("model", "subject01.osim"), ("kinematics", "subject01_walk_IK.mot"),
                      ("moments", "subject01_walk_ID.sto")):
        assert Path(inputs[key]).is_absolute() and Path(inputs[key]).samefile(GAIT / name), (key, inputs[key])


def test_seconds_mean_the_same_for_static_optimization_and_a_joint_solve():
    """Found comparing summaries side by side: a joint solve's ``seconds`` was the whole `solve` call (reading the
    files, the geometry, the warm start, IPOPT) and static optimization's its least squares alone (0.04 s of a
    0.3 s call), so the two could not be compared. Both are the whole call now."""
    import time

    for model in ("so", "hill"):
        clock = time.perf_counter()
        r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
                  model=model, coordinates=["ankle_angle_r"], t0=0.8, t1=0.9)
        call = time.perf_counter() - clock
        assert 0.9 * call <= r.summary()["seconds"] <= call, (model, r.summary()["seconds"], call)


def test_a_motion_of_too_few_samples_is_named_before_opensim(tmp_path, capsys, monkeypatch):
    """Found trying the command as a new user: a kinematics file of two or three rows ran OpenSim's geometry and then
    said "'t' must be at least 4 strictly increasing finite sample times (s)", naming neither the file nor the
    option; one row said the time ranges did not overlap."""
    import sys

    def geometry_from_opensim(*args, **kwargs):
        raise AssertionError("OpenSim computed the geometry of a motion the solve cannot use")

    monkeypatch.setattr(sys.modules["cafaxc.opensim.solve"], "geometry_from_opensim", geometry_from_opensim)
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    for n in (1, 3):
        short = write_storage(tmp_path / f"rows{n}.mot", ik.time[48:48 + n],
                              {c: ik.column(c)[48:48 + n] for c in ik.labels}, in_degrees=True)
        args = _args(tmp_path / "out", "--model", "so", "--coordinates", "ankle_angle_r")
        args[args.index("--kinematics") + 1] = str(short)
        assert main(args) == 2
        err = capsys.readouterr().err
        assert f"kinematics file '{short}' holds {n} sample" in err and "at least 4" in err, err
        assert err.count("\n") == 1 and not (tmp_path / "out").exists()


@pytest.mark.parametrize("change, message", [
    ({"osim": None}, "'osim' must be the path of an .osim model file, got None"),  # TypeError from pathlib
    ({"kinematics": 123}, "'kinematics' must be the path of a .mot/.sto file, got 123"),
    ({"moments": ["id.sto"]}, "'moments' must be the path of an inverse-dynamics .sto file (or a Storage), got"),
    ({"cache_dir": GAIT / "subject01.osim" if GAIT else None}, "'cache_dir' must be a folder, got"),  # FileExistsError
    ({"allow_unphysical": "no"}, "'allow_unphysical' must be True or False, got 'no'"),  # 'no' was True
    ({"slack_rounding": "no"}, "'slack_rounding' must be True or False, got 'no'"),
], ids=["osim-none", "kinematics-int", "moments-list", "cache-dir-file", "allow-unphysical-str", "slack-rounding-str"])
def test_python_arguments_of_the_wrong_kind_are_one_sentence(change, message):
    """Found trying the Python API as a new user: a path of the wrong type was a TypeError from pathlib, a cache
    folder that is a file was errno text, and ``allow_unphysical="no"`` silenced the warnings (a non-empty string is
    true)."""
    kwargs = {"osim": GAIT / "subject01.osim", "kinematics": GAIT / "subject01_walk_IK.mot",
              "moments": GAIT / "subject01_walk_ID.sto", "model": "so", "coordinates": ["ankle_angle_r"], "t0": 0.8,
              "t1": 1.0, **change}
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace(")", r"\)").replace(".", r"\.")):
        solve(kwargs.pop("osim"), kwargs.pop("kinematics"), kwargs.pop("moments"), **kwargs)


def test_a_kinematics_file_in_radians_read_as_degrees_is_a_warning(tmp_path, capsys):
    """Found trying the command as a new user: the walk's IK in radians under a header saying inDegrees=yes ran
    silently on a body that barely moves (the knee's 1.2 rad of flexion read as 1.2°) against the ID moments of the
    real walk, and static optimization "converged" with 0.00 % reserves. Every rotational coordinate within ±π while
    one moves by half a unit or more is a warning naming the largest; a motion in degrees is not."""
    ik = read_storage(GAIT / "subject01_walk_IK.mot")
    radians = {c: np.radians(ik.column(c)) if c not in ("pelvis_tx", "pelvis_ty") else ik.column(c) for c in ik.labels}
    wrong = write_storage(tmp_path / "radians_as_degrees.mot", ik.time, radians, in_degrees=True)
    still = write_storage(tmp_path / "standing.mot", ik.time,  # quiet standing in degrees: every angle within ±0.2°
                          {c: 0.2 * np.sin(ik.time) if c not in ("pelvis_tx", "pelvis_ty") else ik.column(c)
                           for c in ik.labels}, in_degrees=True)
    so = ["--model", "so", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0"]
    for motion, warned in ((wrong, True), (GAIT / "subject01_walk_IK.mot", False), (still, False)):
        args = _args(tmp_path / motion.stem, *so)
        args[args.index("--kinematics") + 1] = str(motion)
        assert main(args) == 0
        lines = [line for line in capsys.readouterr().err.splitlines() if "inDegrees" in line]
        if warned:
            assert len(lines) == 1 and lines[0].startswith(f"cafaxc: warning: kinematics file '{wrong}' says "
                                                           "inDegrees=yes, but every rotational coordinate"), lines
            assert "'knee_angle_" in lines[0] and "put inDegrees=no" in lines[0], lines
        else:
            assert lines == [], lines
    # a CSV in degrees: refused (read as radians), with advice a CSV can follow (it has no header for inDegrees)
    csv = write_storage(tmp_path / "walk.csv", ik.time, dict(zip(ik.labels, ik.data.T)))
    args = _args(tmp_path / "csv", *so)
    args[args.index("--kinematics") + 1] = str(csv)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert f"kinematics file '{csv}' has no header (a CSV) (angles in radians)" in err, err
    assert err.rstrip().endswith("a CSV has no header to say so: convert its angles to radians, or write it as an "
                                 "OpenSim .mot with inDegrees=yes in its header"), err


def test_a_cache_folder_that_cannot_be_written_is_named(tmp_path, capsys, monkeypatch):
    """Found trying the command as a new user: CAFAXC_CACHE naming a file or an unwritable place was
    "[Errno 20] Not a directory: '.../opensim'", naming neither the cache nor CAFAXC_CACHE."""
    (tmp_path / "a_file").write_text("")
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path / "a_file"))
    ik = read_storage(GAIT / "subject01_walk_IK.mot")  # a motion of its own: its geometry is not cached
    motion = write_storage(tmp_path / "walk.mot", ik.time, dict(zip(ik.labels, ik.data.T)), in_degrees=True)
    args = _args(tmp_path / "out", "--model", "so", "--coordinates", "ankle_angle_r", "--t0", "0.8", "--t1", "1.0")
    args[args.index("--kinematics") + 1] = str(motion)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"cafaxc: error: the OpenSim cache folder '{tmp_path / 'a_file' / 'opensim'}' "
                          "(CAFAXC_CACHE) cannot be written: Not a directory; set CAFAXC_CACHE"), err
    assert err.count("\n") == 1 and not (tmp_path / "out").exists()


def test_moment_arm_files_in_any_order_give_the_columns_in_the_models_order(tmp_path):
    """Found running OpenSim's own MuscleAnalysis (AnalyzeTool) and passing its files as a shell glob sorts them:
    the reserves' columns came in the files' alphabetical order (ankle_angle_l first), not the model's, so the
    same solve from OpenSim's geometry and from its MuscleAnalysis files wrote reserves.sto differently."""
    from cafaxc.opensim import geometry_from_opensim, geometry_from_storage, import_model

    model = import_model(GAIT / "subject01.osim")
    geo = geometry_from_opensim(model.path, GAIT / "subject01_walk_IK.mot", list(model.muscles), model.coordinates)
    write_storage(tmp_path / "walk_Length.sto", geo.time, {m: geo.length(m) for m in geo.muscles})
    files = sorted(write_storage(tmp_path / f"walk_MomentArm_{c}.sto", geo.time,
                                 {m: geo.moment_arm(m, c) for m in geo.muscles}) for c in geo.coordinates)
    offline = geometry_from_storage(tmp_path / "walk_Length.sto", files)
    assert offline.coordinates[0] == "ankle_angle_l"  # the glob's order
    kwargs = dict(moments=GAIT / "subject01_walk_ID.sto", model="so", t0=0.7, t1=1.0)
    a = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", **kwargs)
    b = solve(GAIT / "subject01.osim", geometry=offline, **kwargs)
    assert b.solution.coordinates == a.solution.coordinates == tuple(c for c in model.coordinates
                                                                      if c in a.solution.coordinates)
    assert b.unspanned == a.unspanned
    np.testing.assert_allclose(b.solution.reserves, a.solution.reserves, atol=1e-9)


def test_the_summary_says_the_node_spacing_used_when_dt_does_not_divide_the_window():
    """Found trying the command as a new user: ``--dt 0.03`` over 0.8-1.0 s solved on nodes 0.2/7 = 0.0286 s apart
    (the step closest to dt that divides the window), and nothing written said so."""
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, dt=0.03)
    summary = r.summary()
    assert summary["nodes"] == 8 and summary["node_spacing_s"] == pytest.approx(0.2 / 7, rel=1e-12)
    np.testing.assert_allclose(np.diff(r.solution.t), 0.2 / 7, rtol=1e-9)


def test_a_narrower_switch_brings_the_solved_ankle_closer_to_its_model_run_forward(tmp_path):
    # the right ankle's three muscles in early stance, 0.62-0.8 s (dt 0.02 s): with the default blend of the τ switch
    # (0.01) the reserve is 0.18 % of the ID RMS but the muscles run forward through the exact model miss 12.3 %
    # (the small excitations of tib_ant_r, 0.01-0.25, sit inside the blend); with 0.001, 3.7 % (and 0.4 % at dt
    # 0.005 s, where the default still misses 6.8 %); measured, 38 and 118 iterations
    out = tmp_path / "narrow"
    assert main(_args(out, "--model", "cafaxc", "--muscles", "soleus_r,gastroc_r,tib_ant_r", "--coordinates",
                      "ankle_angle_r", "--t0", "0.62", "--t1", "0.8", "--dt", "0.02", "--switch-width", "0.001")) == 0
    narrow = json.loads((out / "summary.json").read_text())
    wide = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto",
                 model="cafaxc", muscles=["soleus_r", "gastroc_r", "tib_ant_r"], coordinates=["ankle_angle_r"],
                 t0=0.62, t1=0.8, dt=0.02).summary()
    assert narrow["switch_width"] == 0.001 and wide["switch_width"] == 0.01
    assert narrow["converged"] and wide["converged"]
    miss, default_miss = (d["forward_miss_fraction_of_moment_rms"]["ankle_angle_r"] for d in (narrow, wide))
    assert miss < 0.5 * default_miss and default_miss > 10 * wide["reserve_fraction_of_moment_rms"]["ankle_angle_r"]
