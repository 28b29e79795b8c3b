"""The benchmark scripts of the joint solve are user-facing too (the README and the guide quote their commands): a
bad flag is one line naming it, before any work (no OpenSim call: the cache folder stays empty), never a traceback;
an output file is checked before any work and never overwritten without ``--force``."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from cafaxc.data import default_data_dir

ROOT = Path(__file__).resolve().parents[1]
DATA = default_data_dir()
pytestmark = pytest.mark.skipif(DATA is None or not (DATA / "opensim" / "gait10dof18musc").is_dir(),
                                reason="OpenSim example data not available")


def _run(script, args, tmp_path):
    cache = tmp_path / "cache"
    cache.mkdir(exist_ok=True)
    env = {**os.environ, "CAFAXC_CACHE": str(cache), "CAFAXC_DATA": str(DATA),
           "PYTHONPATH": str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / script), *args], capture_output=True, text=True,
                          env=env, timeout=120, cwd=tmp_path)
    return proc, sorted(p.name for p in cache.iterdir())


SOLVE = "bench_solve.py"
RAJAGOPAL = "bench_solve_rajagopal.py"
CURVATURE = "diagnose_curvature.py"
LIFTED = "bench_moment_ratios.py"


@pytest.mark.parametrize("script, args, message", [
    (SOLVE, ["--dt", "-1", "--skip-moco", "--rows", "so"], "--dt must be a positive finite number, got '-1'"),
    (SOLVE, ["--dt", "5", "--skip-moco"], "--dt 5 s is longer than the cycle 0.62–1.85 s"),
    (SOLVE, ["--max-seconds", "-5", "--skip-moco"], "--max-seconds must be a positive finite number, got '-5'"),
    (SOLVE, ["--rows", "so,,hill", "--skip-moco"], "--rows 'so,,hill' holds an empty name"),
    (SOLVE, ["--rows", "so,so", "--skip-moco"], "--rows names 'so' twice"),
    (SOLVE, ["--rows", "foo"], "--rows: unknown name 'foo'; choose from degroote_rigid"),
    (SOLVE, ["--moco-tendons", "rigid,rigid"], "--moco-tendons names 'rigid' twice"),
    (SOLVE, ["--data", "/nonexistent"], "data directory '/nonexistent' does not exist"),
    (SOLVE, ["--moco", "/nonexistent.json", "--rows", "so"], "--moco '/nonexistent.json' does not exist"),
    (SOLVE, ["--moco", "bad.json", "--rows", "so"], "--moco 'bad.json' is not MocoInverse's runs as --save-moco "
                                                    "writes them"),
    (SOLVE, ["--moco", "bad.json", "--skip-moco"], "--moco and --skip-moco exclude each other"),
    (SOLVE, ["--skip-moco", "--save-moco", "m.json"], "--save-moco writes MocoInverse's runs, which --skip-moco "
                                                      "leaves out"),
    (SOLVE, ["--save-moco", "/nonexistent/dir/m.json"], "--save-moco '/nonexistent/dir/m.json': the folder "
                                                        "'/nonexistent/dir' does not exist"),
    (SOLVE, ["--save-moco", "old.json"], "output file 'old.json' already exists; choose another name or allow "
                                         "overwriting (pass --force to overwrite)"),
    (SOLVE, ["--rows", "so,hill", "--closure", "--skip-moco"], "--closure bounds the cross-bridge moments of the "
                                                               "cafaxc and dm rows; --rows has neither"),
    (SOLVE, ["--lead-in", "-0.1"], "--lead-in must be a finite number >= 0, got '-0.1'"),
    (SOLVE, ["--lead-in", "0.3", "--rows", "so,cafaxc"], "--lead-in sets the lead-in of the row cafaxc_lead_in, "
                                                         "which --rows leaves out"),
    (RAJAGOPAL, ["--lead-in", "0.1", "--models", "so"], "--lead-in applies to the joint solves; static optimization"),
    (RAJAGOPAL, ["--window", "0.62"], "--window must be two times in s, T0,T1, got '0.62'"),
    (RAJAGOPAL, ["--window", "a,b"], "--window must be two times in s, T0,T1, got 'a,b'"),
    (RAJAGOPAL, ["--window", "1.0,0.9"], "--window must end after it starts, got '1.0,0.9'"),
    (RAJAGOPAL, ["--models", "foo"], "--models: unknown name 'foo'; choose from so, cafaxc"),
    (RAJAGOPAL, ["--dt", "0"], "--dt must be a positive finite number, got '0'"),
    (RAJAGOPAL, ["--dt", "2"], "--dt 2 s is longer than the cycle 0.62–1.85 s"),
    (RAJAGOPAL, ["--data", "/nonexistent"], "data directory '/nonexistent' does not exist"),
    (RAJAGOPAL, ["--ipopt", "foo=1"], "IPOPT refuses option 'foo' = 1 (no such option)"),
    (RAJAGOPAL, ["--ipopt", "nonsense"], "--ipopt must be KEY=VALUE (an IPOPT option), got 'nonsense'"),
    (RAJAGOPAL, ["--work", "a_file"], "--work 'a_file' is a file; name a folder"),
    (RAJAGOPAL, ["--work", "a_file/sub"], "--work 'a_file/sub' cannot be made or written: Not a directory; name a "
                                          "folder you can write"),  # was a traceback
    (RAJAGOPAL, ["--max-iterations", "0"], "--max-iterations must be a positive integer, got '0'"),
    (RAJAGOPAL, ["--max-cpu", "-1"], "--max-cpu must be a positive finite number, got '-1'"),
    (RAJAGOPAL, ["--diagnose", "-1"], "--diagnose must be an integer >= 0, got '-1'"),
    (RAJAGOPAL, ["--reserve-weight", "nan"], "--reserve-weight must be a positive finite number, got 'nan'"),
    (RAJAGOPAL, ["--coordinates", ","], "--coordinates ',' names no coordinate"),
    (RAJAGOPAL, ["--muscles", "soleus_r,,gasmed_r"], "--muscles 'soleus_r,,gasmed_r' holds an empty name"),
    (RAJAGOPAL, ["--slack-rounding", "--models", "so,hill"], "--slack-rounding rounds the tendons of the cafaxc and "
                                                             "dm rows; --models has neither"),
    (RAJAGOPAL, ["--moment-ratios", "--models", "so"], "--moment-ratios applies to the muscles of the cafaxc and dm "
                                                       "rows; --models has neither"),
    (RAJAGOPAL, ["--curves", "own", "--models", "so,dm"], "--curves own applies to the cafaxc and hill rows; --models "
                                                          "has neither"),
    (RAJAGOPAL, ["--curves", "own", "--models", "cafaxc"], "--curves own runs compliant tendons only, and --tendons "
                                                           "file leaves Rajagopal's rigid ones"),
    (RAJAGOPAL, ["--curves", "own", "--tendons", "compliant", "--slack-rounding", "--models", "cafaxc"],
     "--slack-rounding rounds cafaxc's tendon curve; with --curves own"),
    (CURVATURE, ["--t1", "0.5"], "--t1 must be after the window's start, 0.62 s, got '0.5'"),
    (CURVATURE, ["--t1", "5"], "the window 0.62–5 s is not inside the common time range"),
    (CURVATURE, ["--dt", "-1"], "--dt must be a positive finite number, got '-1'"),
    (CURVATURE, ["--dt", "0.5"], "--dt 0.5 s is longer than the window 0.62–1 s"),
    (CURVATURE, ["--iterations", "0"], "--iterations must be a positive integer, got '0'"),
    (CURVATURE, ["--data", "/nonexistent"], "data directory '/nonexistent' does not exist"),
    (CURVATURE, ["--t1", "abc"], "--t1 must be a finite number, got 'abc'"),
    (SOLVE, ["--rows", "so,hill", "--moment-ratios", "--skip-moco"], "--moment-ratios lifts the cross-bridge moments "
                                                                     "of the cafaxc and dm rows; --rows has neither"),
    (LIFTED, ["--forms", "lifted,x"], "--forms: unknown name 'x'; choose from default, lifted"),
    (LIFTED, ["--t1", "0.5"], "--t1 0.5 s must be after --t0 0.62 s"),
    (LIFTED, ["--dt", "0.5"], "--dt 0.5 s is longer than the window 0.62–1 s"),
    (LIFTED, ["--lead-in", "-1"], "--lead-in must be a finite number >= 0, got '-1'"),
    (LIFTED, ["--t1", "5"], "the window 0.62–5 s is not inside the common time range"),
    # a lead-in before the data was refused only when its row came: after MocoInverse's runs and the other rows
    (SOLVE, ["--rows", "so,cafaxc_lead_in", "--skip-moco", "--lead-in", "0.7"],
     "--lead-in 0.7 s starts the solve at -0.08 s, before the data (subject01_walk_IK.mot starts at 0 s, "
     "subject01_walk_ID.sto starts at -5e-07 s); at most 0.62 s before the window's start 0.62 s"),
    (LIFTED, ["--lead-in", "0.7"], "--lead-in 0.7 s starts the solve at -0.08 s, before the data"),
    (LIFTED, ["--t0", "0.3", "--lead-in", "0.31"], "--lead-in 0.31 s starts the solve at -0.01 s, before the data"),
    (RAJAGOPAL, ["--lead-in", "0.7", "--models", "cafaxc"], "--lead-in 0.7 s starts the solve at -0.08 s, before the "
                                                            "data (subject01_walk_IK.mot starts at 0 s)"),
    # the row named for its lead-in solved the cafaxc row under that name (no lead-in, the first node free)
    (SOLVE, ["--rows", "cafaxc_lead_in", "--skip-moco", "--lead-in", "0"],
     "--lead-in 0 would make the row cafaxc_lead_in the row cafaxc (no lead-in, its first node free, not at rest)"),
], ids=lambda v: v if isinstance(v, str) and v.endswith(".py") else None)
def test_a_bad_flag_is_one_line_before_any_work(script, args, message, tmp_path):
    (tmp_path / "bad.json").write_text("not json")
    (tmp_path / "old.json").write_text("{}")
    (tmp_path / "a_file").write_text("mine")
    proc, cache = _run(script, args, tmp_path)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith(f"{script}: error: "), proc.stderr
    assert message in proc.stderr, proc.stderr
    assert cache == [] and proc.stdout == ""  # nothing computed, nothing printed
    assert (tmp_path / "old.json").read_text() == "{}" and not (tmp_path / "m.json").exists()


def test_help_runs_without_the_data(tmp_path):
    for script in (SOLVE, RAJAGOPAL, CURVATURE, LIFTED):
        proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / script), "--help"], capture_output=True,
                              text=True, timeout=300, env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
        assert proc.returncode == 0 and "usage:" in proc.stdout, proc.stderr


def test_saved_moco_runs_are_written_whole_and_read_back(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import bench_solve
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    runs = {"rigid": {"seconds": 4.2, "cpu_seconds": 3.9, "iterations": 12, "status": "Solve_Succeeded",
                      "time": [0.62, 0.64], "controls": {"soleus_r": [0.1, 0.2]}}}
    path = tmp_path / "moco.json"
    bench_solve.save_moco(path, runs)
    assert bench_solve.load_moco(path) == runs and json.loads(path.read_text()) == runs
    assert sorted(p.name for p in tmp_path.iterdir()) == ["moco.json"]  # no temporary file left


def test_each_row_of_the_rajagopal_benchmark_gets_the_options_its_solve_has(tmp_path, monkeypatch):
    """``--verbose`` stopped the default rows at the first, static optimization: 'verbose' is an option of the joint
    solve (a traceback, after OpenSim's minutes). Each row's options pass the solve's own checks, here on the
    Gait10dof18musc ankle (static optimization solved; each joint solve stopped right after the checks)."""
    import contextlib

    from cafaxc.control import redundancy
    from cafaxc.opensim import opensim_available, solve
    from cafaxc.parameters import ParameterError

    if not opensim_available():
        pytest.skip("the opensim package is not installed")
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path / "cache"))
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import bench_solve_rajagopal as bench
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    gait = DATA / "opensim" / "gait10dof18musc"
    files = (gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto")

    def checked(*args, **kwargs):
        raise ParameterError("checked")

    monkeypatch.setattr(redundancy, "solve_joints", checked)
    for flags in (["--verbose"], ["--verbose", "--slack-rounding", "--no-closure", "--ipopt", "mu_strategy=monotone"],
                  ["--curves", "own", "--tendons", "compliant"]):
        args, _ = bench.parse_arguments(["--models", ",".join(bench.MODELS), *flags])
        for model in bench.MODELS:
            options = bench.solve_options(model, args, {"max_cpu_time": 60}, None)
            options.pop("native")  if model == "degroote" else None  # the file's Millard muscles stand in here
            joint = pytest.raises(ParameterError, match="^checked$") if model != "so" else contextlib.nullcontext()
            with joint:
                solve(*files, coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, **options)


def _rajagopal_bench():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import bench_solve_rajagopal
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    return bench_solve_rajagopal


def test_a_users_motion_in_the_rajagopal_work_folder_is_never_overwritten_without_force(tmp_path):
    """``bench_solve_rajagopal.py --work DIR`` rewrote ``DIR/rajagopal_walk.mot`` on every run, whatever was there.
    A file that is not the script's motion is now refused in one line before any OpenSim work, left as it was."""
    work = tmp_path / "work"
    work.mkdir()
    mine = work / "rajagopal_walk.mot"
    mine.write_text("my own motion\n")
    proc, cache = _run(RAJAGOPAL, ["--work", str(work), "--models", "so"], tmp_path)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1, proc.stderr
    assert proc.stderr == (f"{RAJAGOPAL}: error: --work: '{mine}' exists and is not the motion this script writes "
                           "(a file of yours, or one of another version of the script); choose another --work folder "
                           "(pass --force to overwrite)\n")
    assert cache == [] and proc.stdout == "" and mine.read_text() == "my own motion\n"


def test_the_rajagopal_work_folders_motion_is_written_reused_or_replaced_with_force(tmp_path):
    """`walk_in`: a missing folder is made and the motion written; the script's own motion there is reused as it is
    (not rewritten: the same inode and time); another file is replaced only with ``force``; nothing else is left."""
    bench = _rajagopal_bench()
    work = tmp_path / "new" / "work"
    path = bench.walk_in(work, DATA)
    expected = bench.write_walk(tmp_path / "reference.mot", DATA).read_bytes()
    assert path == work / bench.MOTION and path.read_bytes() == expected
    before = path.stat()
    assert bench.walk_in(work, DATA) == path
    after = path.stat()
    assert (after.st_ino, after.st_mtime_ns) == (before.st_ino, before.st_mtime_ns)
    path.write_bytes(expected[:-10])  # as another version of the script (or a copy cut short) left it
    with pytest.raises(FileExistsError, match="is not the motion this script writes"):
        bench.walk_in(work, DATA)
    assert path.read_bytes() == expected[:-10]
    assert bench.walk_in(work, DATA, force=True).read_bytes() == expected
    assert sorted(p.name for p in work.iterdir()) == [bench.MOTION]
