"""One leg of the Rajagopal 2016 full-body model through ``cafaxc opensim solve --coordinates`` (issue 17 item 2):
the muscles are those spanning the right leg's coordinates, every other coordinate is reported, the patella's coupled
coordinate is never balanced and the knee's moment arms come through its coupler. Kept fast: eight frames of the
benchmark's motion (benchmarks/bench_solve_rajagopal.py), the OpenSim caches in a temporary folder."""
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from cafaxc.cli import main
from cafaxc.data import default_data_dir
from cafaxc.opensim import opensim_available, read_storage, solve

DATA = default_data_dir()
RAJAGOPAL = DATA / "opensim" / "rajagopal2016" / "Rajagopal2016.osim" if DATA else None
GRF = DATA / "opensim" / "gait10dof18musc" / "subject01_walk_grf.xml" if DATA else None
pytestmark = [pytest.mark.skipif(RAJAGOPAL is None or not RAJAGOPAL.is_file() or not GRF.is_file(),
                                 reason="Rajagopal model or the walk's loads not available"),
              pytest.mark.skipif(not opensim_available(), reason="the opensim package is not installed")]
BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


@pytest.fixture()
def walk(tmp_path, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path / "cache"))
    sys.path.insert(0, str(BENCHMARKS))
    try:
        import bench_solve_rajagopal as bench
    finally:
        sys.path.remove(str(BENCHMARKS))
    # 0.83–0.95 s: mid-stance of the right leg (the right force plate loaded)
    return bench, bench.write_walk(tmp_path / "walk.mot", DATA, rows=slice(50, 58))


def test_the_right_leg_of_rajagopal_alone_with_its_coupled_knee(walk, tmp_path, capsys):
    bench, motion = walk
    r = solve(RAJAGOPAL, motion, external_loads=GRF, id_lowpass=None, coordinates=list(bench.LEG), model="so")
    s = r.solution
    assert r.converged and s.coordinates == bench.LEG
    # the muscles spanning the right hip, knee, ankle and subtalar joint: the 40 of the right leg, none of the left
    assert len(s.muscles) == 40 and all(m.endswith("_r") for m in s.muscles)
    assert {"recfem_r", "vasmed_r", "glmed1_r", "soleus_r", "tibpost_r", "bflh_r"} <= set(s.muscles)
    # what those muscles also cross is left out and said so; the patella's coordinate is dependent, never balanced
    # (no muscle of the leg reaches the torso: the pelvis's coordinates move them all rigidly, unspanned)
    assert r.left_out == ("mtp_angle_r",)
    assert r.dependent == ("knee_angle_r_beta", "knee_angle_l_beta")
    assert {"pelvis_tilt", "pelvis_tx", "hip_flexion_l", "knee_angle_l", "lumbar_extension", "arm_flex_r"} <= \
        set(r.unspanned)
    assert "knee_angle_r_beta" not in r.unspanned + r.left_out + s.coordinates
    # the quadriceps act on the knee through the patella (its coupler): extensors of a few centimetres
    moment_arms = _knee_moment_arms(r, ["recfem_r", "vasmed_r", "vaslat_r", "vasint_r"])
    assert np.all(moment_arms < -0.02) and np.all(moment_arms > -0.07), moment_arms
    rms = np.sqrt(np.mean(s.moments ** 2, axis=0))
    assert np.all(np.abs(s.balance_residual()) <= 1e-6 * rms)
    out = tmp_path / "so"
    code = main(["opensim", "solve", "--osim", str(RAJAGOPAL), "--kinematics", str(motion), "--external-loads",
                 str(GRF), "--id-lowpass", "0", "--coordinates", ",".join(bench.LEG), "--model", "so",
                 "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 0, err
    assert "left out of the balance: mtp_angle_r\n" in err and "not balanced: pelvis_tilt, pelvis_list" in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["left_out_coordinates"] == list(r.left_out) and len(summary["muscles"]) == 40
    written = read_storage(out / "excitations.sto")
    np.testing.assert_allclose(np.column_stack([written.column(m) for m in s.muscles]), s.excitation, atol=1e-6)


def _knee_moment_arms(result, muscles):
    """OpenSim's moment arms (m) about the right knee of ``muscles`` over the motion (the cached geometry the solve
    used): (frames, muscles)."""
    from cafaxc.opensim import geometry_from_opensim, import_model

    model = import_model(RAJAGOPAL)
    geometry = geometry_from_opensim(model.path, result.kinematics_path, list(model.muscles), model.coordinates)
    return np.column_stack([geometry.moment_arm(m, "knee_angle_r") for m in muscles])


CHILD_PROLOGUE = """
import json, math, sys
import opensim
req = json.load(open(sys.argv[1]))
opensim.Logger.setLevelString("error")
model = opensim.Model(req["model"])
state = model.initSystem()
table = opensim.TimeSeriesTable(req["kinematics"])
coords = model.getCoordinateSet()
labels = list(table.getColumnLabels())


def assemble(i):  # the model at row i of the kinematics (degrees), the dependent coordinates by its constraints
    row = table.getRowAtIndex(i)
    for j, label in enumerate(labels):
        c = coords.get(label)
        if not c.isDependent(state):
            rotational = c.getMotionType() == opensim.Coordinate.Rotational
            c.setValue(state, row[j] * (math.pi / 180 if rotational else 1.0), False)
    model.assemble(state)
"""

FIBRE_CHILD = CHILD_PROLOGUE + """
out = {"knee": [], "beta": [], **{k: {m: [] for m in req["muscles"]} for k in ("length", "tendon", "fibre")}}
for i in range(table.getNumRows()):
    assemble(i)
    for m in req["muscles"]:
        model.getMuscles().get(m).setActivation(state, 0.01)
    model.equilibrateMuscles(state)
    model.realizeDynamics(state)
    out["knee"].append(coords.get("knee_angle_r").getValue(state))
    out["beta"].append(coords.get("knee_angle_r_beta").getValue(state))
    for m in req["muscles"]:
        muscle = model.getMuscles().get(m)
        out["length"][m].append(muscle.getLength(state))
        out["tendon"][m].append(muscle.getTendonLength(state))
        out["fibre"][m].append(muscle.getNormalizedFiberLength(state))
json.dump(out, open(req["out"], "w"))
"""


def _run_child(source, request, folder):
    """Run the OpenSim script ``source`` on Rajagopal in a child process (OpenSim's CasADi and PyPI's clash in one
    process) with ``request`` (a dict, "model" and "out" added) in ``folder``; returns the JSON it wrote."""
    import subprocess

    folder.mkdir(parents=True, exist_ok=True)
    script, asked, out = folder / "child.py", folder / "request.json", folder / "out.json"
    script.write_text(source)
    asked.write_text(json.dumps({**request, "model": str(RAJAGOPAL), "out": str(out)}))
    proc = subprocess.run([sys.executable, str(script), str(asked)], capture_output=True, text=True, cwd=folder,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    return json.loads(out.read_text())


def test_the_walk_in_swing_is_a_flexed_knee_and_semimem_short_as_opensim_itself_reports(walk, tmp_path):
    # the motion of the benchmark at the right leg's peak knee flexion in swing (1.43-1.52 s): OpenSim's own
    # equilibrium (Millard, activation 0.01) puts semimem_r's fibre at 0.34 l_opt, below the force-length range
    # of cafaxc's curve (0.44 l_opt); `below_overlap` measures that fibre (pennation included: semimem_r's MTU is
    # only 0.23 l_opt longer than its tendon slack length there, the fibre 15 deg pennate), not the bare difference
    import dataclasses

    from cafaxc.opensim import import_model
    from cafaxc.opensim.rest_fibre import below_overlap, rest_fibre, slack_tendon_fibre

    bench, _ = walk
    motion = bench.write_walk(tmp_path / "swing.mot", DATA, rows=slice(86, 92))
    muscles = ["semimem_r", "semiten_r", "bflh_r", "gasmed_r"]  # the hamstrings and gastrocnemius: short in swing
    opensim_says = _run_child(FIBRE_CHILD, {"kinematics": str(motion), "muscles": muscles}, tmp_path / "fibre")
    # Rajagopal's knee is flexion-positive (range 0-120 deg) and the patella's coupler follows it in the assembly
    knee = np.degrees(opensim_says["knee"])
    assert np.all((knee > 50.0) & (knee < 75.0)), knee
    np.testing.assert_allclose(opensim_says["beta"], opensim_says["knee"], atol=1e-9)
    params = import_model(RAJAGOPAL).muscles
    for m in muscles:
        length, tendon = np.array(opensim_says["length"][m]), np.array(opensim_says["tendon"][m])
        p = params[m]
        # the constant-thickness pennation is OpenSim's: its fibre from its own tendon length, exactly
        np.testing.assert_allclose(slack_tendon_fibre(dataclasses.replace(p, se_slack=1.0), length - tendon + 1.0),
                                   opensim_says["fibre"][m], rtol=1e-9, err_msg=m)
        # at 1 % activation the tendons are hardly stretched (strain < 0.3 %; semimem_r's 0.35 m by 0.2 mm), so
        # the slack-tendon fibre is OpenSim's to that stretch over l_opt
        strain = tendon / p.se_slack - 1.0
        assert np.all((strain >= 0) & (strain < 3e-3)), (m, strain)
        np.testing.assert_allclose(slack_tendon_fibre(p, length), opensim_says["fibre"][m],
                                   atol=1.01 * (strain * p.se_slack / p.l_opt).max() + 1e-9, err_msg=m)
    semimem = np.array(opensim_says["fibre"]["semimem_r"])
    assert semimem.min() == pytest.approx(0.34, abs=0.01)
    assert rest_fibre(params["semimem_r"], opensim_says["length"]["semimem_r"]).min() == pytest.approx(0.23, abs=0.01)
    time = np.arange(semimem.size, dtype=float)
    lengths = {m: np.array(opensim_says["length"][m]) for m in muscles}
    found = below_overlap({m: params[m] for m in muscles}, time, lengths, time[0], time[-1])
    assert list(found) == ["semimem_r"] and found["semimem_r"][0] == pytest.approx(semimem.min(), abs=5e-3)


FEET_CHILD = CHILD_PROLOGUE + """
out = {"time": list(table.getIndependentColumn()), **{b: [] for b in req["bodies"]}}
for i in range(table.getNumRows()):
    assemble(i)
    model.realizePosition(state)
    for b in req["bodies"]:
        p = model.getBodySet().get(b).getPositionInGround(state)
        out[b].append([p.get(0), p.get(1), p.get(2)])
json.dump(out, open(req["out"], "w"))
"""


def _lateral_offsets(motion, tmp_path):
    """side -> the vertical-force-weighted mean of (centre of pressure − foot) along ground z (m) over the frames of
    ``motion`` where that foot carries more than 50 N: the walk's measured centres of pressure against OpenSim's own
    foot (the mid-point of the calcaneus and toes origins) on the model driven by ``motion``."""
    feet = _run_child(FEET_CHILD, {"kinematics": str(motion), "bodies": ["calcn_r", "toes_r", "calcn_l", "toes_l"]},
                      tmp_path / motion.stem)
    t = np.array(feet["time"])
    grf = read_storage(DATA / "opensim" / "gait10dof18musc" / "subject01_walk_grf.mot")
    offsets = {}
    for side, prefix in (("r", ""), ("l", "1_")):
        load = np.interp(t, grf.time, grf.column(prefix + "ground_force_vy"))
        cop = np.interp(t, grf.time, grf.column(prefix + "ground_force_pz"))
        foot = 0.5 * (np.array(feet[f"calcn_{side}"])[:, 2] + np.array(feet[f"toes_{side}"])[:, 2])
        weight = np.where(load > 50.0, load, 0.0)
        offsets[side] = float(np.sum(weight * (cop - foot)) / weight.sum())
    return offsets


def test_the_walk_puts_the_model_over_the_measured_centres_of_pressure(walk, tmp_path):
    # the benchmark's inverse dynamics applies the walk's measured ground reaction forces at their measured centres
    # of pressure: the model's feet must be under them. With the pelvis at z = 0 (the generator before 24 Dec,
    # afternoon) the right foot's centre of pressure was 5.1 cm lateral of the foot over the cycle (OpenSim's own
    # foot positions; the left's 1.8 cm medial), and the right hip's inverse-dynamics moment in stance an internal
    # adduction (up to +31 N·m at 0.67 s) where walking has an abduction; the pelvis at PELVIS_TZ = 0.035 m (the
    # mean of the two feet's offsets) leaves each foot 1.6 cm from its centre of pressure, the right lateral, the
    # left medial (the generic model's step width is 3.2 cm narrower than the subject's), and the stance moment an
    # abduction
    bench, _ = walk
    rows = np.arange(37, 112, 2)  # 0.62-1.85 s, every other frame: both feet's stance
    offsets = {tz: _lateral_offsets(bench.write_walk(tmp_path / f"walk_{tz}.mot", DATA, rows=rows, pelvis_tz=tz),
                                    tmp_path)
               for tz in (0.0, bench.PELVIS_TZ)}
    before, now = offsets[0.0], offsets[bench.PELVIS_TZ]
    assert before["r"] == pytest.approx(0.051, abs=0.002) and before["l"] == pytest.approx(0.018, abs=0.002)
    assert abs(now["r"]) < 0.02 and abs(now["l"]) < 0.02, now  # lateral of the right foot is +z, of the left -z
    assert abs(now["r"] + now["l"]) < 0.002, now  # the pelvis centred between the two feet's offsets
    np.testing.assert_allclose(before["r"] - now["r"], bench.PELVIS_TZ, atol=1e-6)  # a rigid shift of the model


def test_muscle_analysis_files_of_the_coupled_knee_leave_the_patella_unbalanced(walk, tmp_path):
    """Found trying the no-OpenSim path as a new user: OpenSim's MuscleAnalysis writes a moment-arm file for every
    coordinate, the patella's ``knee_angle_r_beta`` too (OpenSim's computeMomentArm gives it the knee's moment arms,
    measured: vaslat_r 0.04525 m about both), and the inverse dynamics has a ``knee_angle_r_beta_force`` column;
    from such files the solve balanced the dependent coordinate as a second knee. The model's
    CoordinateCouplerConstraints say which coordinates are dependent, whatever the geometry's source."""
    from cafaxc.opensim import geometry_from_opensim, geometry_from_storage, import_model, write_storage

    bench, motion = walk
    model = import_model(RAJAGOPAL)
    geo = geometry_from_opensim(model.path, motion, list(model.muscles), model.coordinates)
    assert geo.dependent == ("knee_angle_r_beta", "knee_angle_l_beta")
    write_storage(tmp_path / "walk_Length.sto", geo.time, {m: geo.length(m) for m in geo.muscles})
    files = [write_storage(tmp_path / f"walk_MomentArm_{c}.sto", geo.time, {m: geo.moment_arm(m, c) for m in geo.muscles})
             for c in geo.coordinates]
    offline = geometry_from_storage(tmp_path / "walk_Length.sto", files)
    kwargs = dict(external_loads=GRF, id_lowpass=None, muscles=["vaslat_r", "bflh_r", "recfem_r"], model="so")
    a = solve(RAJAGOPAL, motion, **kwargs)
    b = solve(RAJAGOPAL, motion, geometry=offline, **kwargs)
    assert "knee_angle_r_beta" not in b.solution.coordinates and b.dependent == a.dependent
    assert b.solution.coordinates == a.solution.coordinates
    np.testing.assert_allclose(b.solution.excitation, a.solution.excitation, atol=1e-9)
