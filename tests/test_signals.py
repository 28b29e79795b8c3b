"""Signals (issue 19 item 6): SIGTERM and SIGHUP stop a command as Ctrl-C does (one line, the old file intact, no
temporary file left); temporary files of killed writers are cleared by the next write of that output; Ctrl-C or
SIGTERM of ``cafaxc reproduce`` exits at once. Real signals are sent to real subprocesses."""
import fcntl
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cafaxc.experiments.reproduce import MARKER
from cafaxc.files import atomic_folder, atomic_write

SRC = str(Path(__file__).resolve().parents[1] / "src")
ENV = {**os.environ, "PYTHONPATH": SRC}
# 300,001 rows with the Bhargava energetics columns: a CSV write of ~90 MB, long enough to be signalled midway
BIG = ["simulate", "--duration", "3", "--dt", "1e-5", "--energetics", "bhargava2004", "--force"]


def _temporaries(folder, name="x.csv"):
    return sorted(folder.glob(f".{name}.*.tmp"))


def _signal_mid_write(folder, signum):
    """Start a large CSV write of ``folder/x.csv`` and send ``signum`` once its temporary file has data."""
    out = folder / "x.csv"
    proc = subprocess.Popen([sys.executable, "-m", "cafaxc", *BIG, "--out", str(out)], stderr=subprocess.PIPE,
                            text=True, env=ENV)
    try:
        deadline = time.time() + 300
        while time.time() < deadline and proc.poll() is None:
            tmp = _temporaries(folder)
            if tmp and tmp[0].exists() and tmp[0].stat().st_size > 0:
                break
            time.sleep(0.005)
        assert proc.poll() is None, "the write ended before it could be signalled"
        proc.send_signal(signum)
        sent = time.monotonic()
        _, err = proc.communicate(timeout=60)
        return proc.returncode, err, time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT], ids=lambda s: s.name)
def test_a_signal_mid_write_is_one_line_and_leaves_the_old_file(tmp_path, signum):
    """SIGTERM/SIGHUP left a hidden 27-37 MB temporary file; Ctrl-C printed a 20-line traceback."""
    (tmp_path / "x.csv").write_text("the old file\n")
    code, err, seconds = _signal_mid_write(tmp_path, signum)
    name = "Ctrl-C" if signum == signal.SIGINT else signum.name
    assert code == 128 + signum and "Traceback" not in err, err
    assert [line for line in err.splitlines() if line.strip()] == [
        f"cafaxc: interrupted ({name}); a file being written was left as it was"]
    assert (tmp_path / "x.csv").read_text() == "the old file\n"
    assert _temporaries(tmp_path) == [] and seconds < 30


def test_temporary_files_of_a_killed_writer_are_cleared_by_the_next_write(tmp_path):
    """SIGKILL cannot be handled: its temporary file stays, until the next write of the same output removes it.
    A temporary file a live writer holds, and other files of similar names, are kept."""
    (tmp_path / "x.csv").write_text("the old file\n")
    code, _, _ = _signal_mid_write(tmp_path, signal.SIGKILL)
    assert code == -signal.SIGKILL
    (stale,) = _temporaries(tmp_path)
    assert stale.stat().st_size > 0 and (tmp_path / "x.csv").read_text() == "the old file\n"

    live = tmp_path / ".x.csv.live1234.tmp"  # the shape of a temporary name, held by a writer (this test)
    kept = [tmp_path / ".x.csv.notmine.tmp", tmp_path / ".x.csv.abc.defghijk.tmp", tmp_path / ".y.csv.abcdefgh.tmp"]
    for path in [live, *kept]:
        path.write_text("keep")
    with open(live, "rb") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        atomic_write(tmp_path / "x.csv", "new\n")
    assert (tmp_path / "x.csv").read_text() == "new\n"
    assert not stale.exists() and live.exists() and all(p.exists() for p in kept)
    assert sorted(tmp_path.glob(".*.tmp")) == sorted([live, *kept])


def test_folders_of_a_killed_folder_writer_are_cleared_by_the_next_one(tmp_path):
    """A `cafaxc data fetch` killed (SIGKILL) while it filled its folder left a hidden ``.data.*.partial`` folder for
    good. The next `atomic_folder` of the same destination removes it; one a live writer holds, and folders of other
    names, are kept."""
    dest = tmp_path / "data"
    script = ("import sys, time; from pathlib import Path; from cafaxc.files import atomic_folder\n"
              "with atomic_folder(Path(sys.argv[1])) as f:\n"
              "    (f / 'a.csv').write_text('1,2\\n'); print('filling', flush=True); time.sleep(120)\n")
    proc = subprocess.Popen([sys.executable, "-c", script, str(dest)], stdout=subprocess.PIPE, text=True, env=ENV)
    try:
        assert proc.stdout.readline().strip() == "filling"
    finally:
        proc.kill()
        proc.wait(timeout=60)
    (stale,) = sorted(tmp_path.glob(".data.*.partial"))
    assert (stale / "a.csv").read_text() == "1,2\n" and not dest.exists()

    live = tmp_path / ".data.live1234.partial"  # the shape of a temporary name, held by a writer (this test)
    kept = [tmp_path / ".data.notmine.partial", tmp_path / ".other.abcdefgh.partial"]
    for folder in [live, *kept]:
        folder.mkdir()
    _write_while_held(live, dest)
    assert (dest / "b.csv").read_text() == "3\n" and sorted(p.name for p in dest.iterdir()) == ["b.csv"]
    assert not stale.exists() and live.is_dir() and all(p.is_dir() for p in kept)


def _write_while_held(held, dest):
    """Write ``dest`` by `atomic_folder` while this process holds the writer's lock of the folder ``held``."""
    fd = os.open(held, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        with atomic_folder(dest) as folder:
            (folder / "b.csv").write_text("3\n")
    finally:
        os.close(fd)


def test_the_old_folder_of_a_writer_killed_between_its_moves_is_cleared_by_the_next_one(tmp_path):
    """`atomic_folder` over an existing folder moves it aside into a hidden ``.NAME.<random>.old`` folder, then moves
    the new one in: a writer killed between the two left that folder for good. It is locked as the partial folder
    is: the next write removes a killed writer's, never a live writer's."""
    dest = tmp_path / "data"
    dest.mkdir()
    stale = tmp_path / ".data.abcdefgh.old"  # as a SIGKILL between the moves leaves it: the previous folder inside
    (stale / "data").mkdir(parents=True)
    live = tmp_path / ".data.live1234.old"
    live.mkdir()
    _write_while_held(live, dest)
    assert (dest / "b.csv").read_text() == "3\n"
    assert not stale.exists() and live.is_dir()
    assert sorted(p.name for p in tmp_path.iterdir()) == [".data.live1234.old", "data"]


def _solved(tmp_path_factory):
    """A static optimization of the walk's right ankle (0.8-1.0 s), pickled for a writer in another process."""
    from cafaxc.data import default_data_dir
    from cafaxc.opensim import opensim_available, solve

    data = default_data_dir()
    gait = data / "opensim" / "gait10dof18musc" if data else None
    if gait is None or not gait.is_dir() or not opensim_available():
        pytest.skip("the OpenSim example data or the opensim package is not available")
    return solve(gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto", model="so",
                 coordinates=["ankle_angle_r"], t0=0.8, t1=1.0, cache_dir=tmp_path_factory.getbasetemp() / "cache")


# a writer of a solve's outputs into an existing folder that stops (forever) once its files are written aside
SLOW_SOLVE_WRITER = """\
import pickle, sys, time
from pathlib import Path
from cafaxc.opensim.solve import SolveResult
written = SolveResult._write_files
def slowly(self, work, figure):
    written(self, work, figure)
    print("filling", flush=True)
    time.sleep(120)
SolveResult._write_files = slowly
pickle.loads(Path(sys.argv[1]).read_bytes()).write(Path(sys.argv[2]), overwrite=True)
"""


def _writer(result_file, out):
    proc = subprocess.Popen([sys.executable, "-c", SLOW_SOLVE_WRITER, str(result_file), str(out)],
                            stdout=subprocess.PIPE, text=True, env=ENV)
    assert proc.stdout.readline().strip() == "filling"
    return proc


def test_a_solve_writer_killed_inside_an_existing_folder_leaves_nothing_after_the_next_write(tmp_path,
                                                                                         tmp_path_factory):
    """``SolveResult.write`` into an existing folder fills a hidden folder inside it first; a writer killed with
    SIGKILL left it there for good (``.cafaxc-partial-*``, never cleared). The next write removes a killed writer's
    folder and never that of a writer still filling its own."""
    import pickle

    from cafaxc.opensim.solve import OUTPUT_FILES

    result = _solved(tmp_path_factory)
    result_file = tmp_path / "result.pickle"
    result_file.write_bytes(pickle.dumps(result))
    out = result.write(tmp_path / "out")
    killed = _writer(result_file, out)
    killed.kill()
    killed.wait(timeout=60)
    (stale,) = [p for p in out.iterdir() if p.name.startswith(".")]  # the killed writer's files, written aside
    assert sorted(p.name for p in stale.iterdir()) == sorted(OUTPUT_FILES)
    live = _writer(result_file, out)
    try:
        (own,) = [p for p in out.iterdir() if p.name.startswith(".")]  # the live writer's: the stale one is gone
        assert own != stale and not stale.exists()
        result.write(out, overwrite=True)  # while the live writer fills its own
        assert own.is_dir() and sorted(p.name for p in own.iterdir()) == sorted(OUTPUT_FILES)
        assert sorted(p.name for p in out.iterdir()) == sorted([own.name, *OUTPUT_FILES])
    finally:
        live.kill()
        live.wait(timeout=60)
    result.write(out, overwrite=True)
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUT_FILES)


def test_unlocked_partial_folders_of_earlier_versions_are_cleared_once_a_day_old(tmp_path, tmp_path_factory):
    """Versions before the lock left an unlocked ``.cafaxc-partial-<random>`` folder inside an existing output folder
    (or beside a new one) when killed, which no write ever removed: it cannot tell a killed writer's from a live
    one's. The next write now removes those a day old (`cafaxc.files.LEGACY_AGE_S`), and keeps younger ones and
    other names."""
    from cafaxc.files import LEGACY_AGE_S
    from cafaxc.opensim.solve import OUTPUT_FILES

    result = _solved(tmp_path_factory)
    out = result.write(tmp_path / "out")
    old_inside, young = out / ".cafaxc-partial-ab12_xyz", out / ".cafaxc-partial-young123"
    old_beside, other = tmp_path / ".cafaxc-partial-k3j5h2g1", out / ".cafaxc-partial-notmine"
    for folder in (old_inside, young, old_beside, other):
        folder.mkdir()
        (folder / "summary.json").write_text("{}\n")
    for folder, age in ((old_inside, LEGACY_AGE_S + 60), (old_beside, LEGACY_AGE_S + 60), (other, 2 * LEGACY_AGE_S),
                        (young, LEGACY_AGE_S - 600)):
        then = time.time() - age
        os.utime(folder, (then, then))
    result.write(out, overwrite=True)  # into the existing folder: clears inside it
    assert sorted(p.name for p in out.iterdir()) == sorted([young.name, other.name, *OUTPUT_FILES])
    result.write(tmp_path / "new")  # a new folder: clears beside it
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new", "out"]


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=lambda s: s.name)
def test_reproduce_stops_at_once(tmp_path, signum):
    """Ctrl-C on `cafaxc reproduce` took about 3 minutes (the thread pool ran every queued experiment) and ended in
    a traceback. Now the queued experiments are cancelled and it exits within seconds, with one line."""
    proc = subprocess.Popen([sys.executable, "-m", "cafaxc", "reproduce", "--out", str(tmp_path / "report"),
                             "--jobs", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    try:
        # the report folder's marker is written inside the command's signal handlers, just before the experiments
        # start (a fixed sleep of 8 s was sometimes still the import on a loaded machine: killed by the signal itself)
        deadline = time.monotonic() + 180
        while not (tmp_path / "report" / MARKER).exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
        time.sleep(2)  # inside the first experiments
        assert proc.poll() is None
        proc.send_signal(signum)
        sent = time.monotonic()
        _, err = proc.communicate(timeout=60)
        seconds = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
    name = "Ctrl-C" if signum == signal.SIGINT else signum.name
    assert proc.returncode == 128 + signum and "Traceback" not in err, err
    assert err.strip().splitlines()[-1] == f"cafaxc: interrupted ({name}); a file being written was left as it was"
    assert seconds < 10
    assert not (tmp_path / "report" / "report.html").exists()


def test_the_handlers_are_restored_after_a_command(tmp_path):
    """`main` called in a process (a notebook, these tests) leaves its SIGTERM/SIGHUP handlers as they were."""
    from cafaxc.cli import main

    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGHUP)
    assert main(["simulate", "--duration", "0.01", "--out", str(tmp_path / "s.csv")]) == 0
    assert (signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGHUP)) == before


def test_an_interrupt_stops_the_worker_processes_of_a_running_pool(tmp_path):
    """Ctrl-C of `cafaxc reproduce` while `opensim track` ran its process pool (in an experiment thread): the
    command exited, but the pool's workers went on holding the terminal's output (the caller's `communicate` waited
    60 s and more). The interrupt now terminates the processes started through multiprocessing before it exits."""
    script = tmp_path / "pool.py"
    script.write_text(
        "import multiprocessing, signal, sys, threading, time\n"
        "from concurrent.futures import ProcessPoolExecutor\n"
        "from cafaxc.cli import _interrupted\n"
        "def main():\n"
        "    pool = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context('spawn'))\n"
        "    threading.Thread(target=lambda: pool.submit(time.sleep, 120).exception()).start()  # as reproduce's executor\n"
        "    while not multiprocessing.active_children():\n"
        "        time.sleep(0.05)\n"
        "    time.sleep(1.0)\n"
        "    print('pool running', flush=True)\n"
        "    _interrupted(signal.SIGINT, program=True)\n"
        "if __name__ == '__main__':\n"
        "    main()\n")
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=ENV)
    try:
        out, err = proc.communicate(timeout=60)  # returns once every holder of the pipes has exited
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130 and "pool running" in out, err
    assert err.strip().splitlines()[-1] == "cafaxc: interrupted (Ctrl-C); a file being written was left as it was"


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=lambda s: s.name)
def test_an_interrupt_during_ipopt_stops_the_solve(signum):
    """CasADi catches an exception raised while IPOPT runs and ends the solve as a failure: Ctrl-C in the middle of
    ``opensim solve`` returned 'User_Requested_Stop' (or 'NonIpopt_Exception_Thrown'), the joint solve went on to its
    next barrier strategy, converged and the command exited 0. The interrupt must come out of the solve."""
    import casadi as ca

    from cafaxc.cli import Stopped, _stop_signals
    from cafaxc.control.collocation import solve

    opti = ca.Opti()
    x = opti.variable(50)
    opti.minimize(ca.sumsqr(100 * (x[1:] - x[:-1] ** 2)) + ca.sumsqr(1 - x[:-1]))  # Rosenbrock: many iterations
    opti.set_initial(x, -1.2)
    seen = []

    def each_iteration(i):
        seen.append(i)
        if i == 3:
            os.kill(os.getpid(), signum)

    opti.callback(each_iteration)
    before = signal.getsignal(signal.SIGINT)
    with _stop_signals(), pytest.raises(KeyboardInterrupt) as caught:
        solve(opti, 1000, 1e-10)
    assert len(seen) == 4  # stopped at the iteration it was interrupted in
    assert (type(caught.value) is Stopped and caught.value.signum == signum) if signum != signal.SIGINT else True
    assert signal.getsignal(signal.SIGINT) is before  # the handlers are restored
    opti.callback()  # without the interrupt the same problem solves
    assert solve(opti, 1000, 1e-10)[1]
