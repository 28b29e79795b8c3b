"""Sweeps on Dask: spec validation, Parquet contents, failed rows, resume, a killed worker, Sobol indices."""
import json
import math
import os
import signal
import textwrap
import time

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")
pytest.importorskip("SALib")

from cafaxc import simulate, simulate_batch  # noqa: E402
from cafaxc.experiments.contributions import crossing_time  # noqa: E402
from cafaxc.inputs import Pulse, Step  # noqa: E402
from cafaxc.scale.evaluators import ishigami_indices  # noqa: E402
from cafaxc.scale.sensitivity import sobol_indices  # noqa: E402
from cafaxc.scale.spec import SpecError, load_spec  # noqa: E402
from cafaxc.scale.sweep import SweepError, connect, read_dataset, run_sweep  # noqa: E402

PI = math.pi
ISHIGAMI = f"""
[sweep]
evaluator = "ishigami"
chunk_size = CHUNK
delay_per_run = DELAY
[design]
kind = "saltelli"
n = N
seed = 7
[parameters]
x1 = {{range = [{-PI!r}, {PI!r}]}}
x2 = {{range = [{-PI!r}, {PI!r}]}}
x3 = {{range = [{-PI!r}, {PI!r}]}}
"""


def _write(tmp_path, text, name="spec.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def _ishigami(tmp_path, n=1024, chunk=1000, delay=0.0, name="ish.toml"):
    text = ISHIGAMI.replace("CHUNK", str(chunk)).replace("DELAY", repr(delay)).replace("= N\n", f"= {n}\n")
    return load_spec(_write(tmp_path, text, name))


@pytest.fixture(scope="module")
def client():
    c, cluster = connect(workers=2)
    yield c
    c.close()
    cluster.close()


def test_the_local_cluster_serves_a_dashboard_at_the_printed_address(client):
    """Issue 9 §2: the dashboard address is printed when there is one; bokeh is in the scale extra, so there is."""
    import urllib.request

    from cafaxc.scale.sweep import dashboard_of

    link = dashboard_of(client)
    assert link is not None and link.startswith("http://127.0.0.1:")
    with urllib.request.urlopen(link, timeout=10) as page:
        assert page.status == 200 and b"Dask" in page.read()


MUSCLE = """
[sweep]
model = "cafaxc"
preset = "human-quadriceps"
[design]
kind = "lhs"
n = 6
seed = 2
[parameters]
tau_fac = {range = [0.03, 0.09]}
f_max = {relative = 0.5}
"""


# ---- spec validation: one sentence each, before any work ---------------------------------------------------

BAD = [
    ("tau_foo = {range = [0.01, 0.02]}", "unknown parameter 'tau_foo'"),
    ("tau_fac = {range = [0.09, 0.03]}", "is empty or inverted"),
    ("tau_fac = {range = [0.05, 0.05]}", "is empty or inverted"),
    ("tau_fac = {range = [-0.01, 0.05]}", "leaves its valid domain"),
    ("fl_width = {range = [0.5, 1.2]}", "leaves its valid domain"),
    ("tau_fac = {range = [0.01, 0.05], distribution = \"cauchy\"}", "unknown distribution 'cauchy'"),
    ("tau_fac = {range = [0.01, 0.05], distribution = \"normal\", mean = 0.2}", "lies outside its range"),
    # was "range [0, 0] is empty or inverted": true, but not why
    ("pennation = {relative = 0.5}", r"parameter 'pennation' has the base value 0, so 'relative' gives no range; "
                                     r"give 'range = \[low, high\]'$"),
]


@pytest.mark.parametrize("entry, message", BAD)
def test_bad_parameter_entries(tmp_path, entry, message):
    text = f"[sweep]\nmodel = \"cafaxc\"\n[design]\nkind = \"lhs\"\nn = 4\n[parameters]\n{entry}\n"
    with pytest.raises(SpecError, match=message) as info:
        load_spec(_write(tmp_path, text))
    assert "\n" not in str(info.value) and str(tmp_path) in str(info.value)


@pytest.mark.parametrize("extra, message", [
    ("[protocols.p]\nkind = \"zigzag\"\n", "unknown kind 'zigzag'"),
    ("[protocols.p]\nkind = \"pulse_train\"\n", "needs 'rate'"),
    ("[protocols.p]\nkind = \"pulse_train\"\nrate = -5\n", "protocol 'p'"),
    ("[outputs]\nmetrics = [\"tau99\"]\n", "unknown output 'tau99'"),
    ("[outputs]\nr2 = {tetanus = \"missing.csv\"}\n", "does not exist"),
    # a protocol no run could do is the spec's mistake (every run failed with it, each a row advising an
    # allow_unphysical switch a sweep does not have)
    ("[protocols.p]\nkind = \"constant\"\nlevel = 3\n[outputs]\nmetrics = [\"peak_force\"]\n",
     r"protocol 'p': excitation level 3 \(from t = 0 s\) lies outside \[0, 1\], the range of neural excitation$"),
    ("[protocols.p]\nkind = \"isometric_maximal\"\nangle = 500\n[outputs]\nmetrics = [\"peak_force\"]\n",
     r"protocol 'p': joint angle 500 deg lies outside \[-16.4, 167.8\] deg, the range of parameter set "
     r"'human-quadriceps' where the resting fibre \(MTU length minus 'se_slack'\) is 0.5 to 2 l_opt$"),
    # beyond its end a protocol's force was its last value, held (np.interp): a silent wrong trace
    ("[outputs]\ntraces = {protocols = [\"twitch\"], start = 0.0, stop = 3.0, n = 5}\n",
     r"outputs 'traces' time 3 s lies beyond the end of protocol 'twitch' \(0.3 s\); expected times within "
     r"\[0, 0.3\] s$"),
    ("[protocols.p]\nkind = \"constant\"\nduration = 0.2\n[outputs]\ntraces = {protocols = [\"p\"], times = [0.1, 0.25]}\n",
     r"time 0.25 s lies beyond the end of protocol 'p' \(0.2 s\)"),
])
def test_bad_protocols_and_outputs(tmp_path, extra, message):
    with pytest.raises(SpecError, match=message) as info:
        load_spec(_write(tmp_path, MUSCLE + extra))
    assert "\n" not in str(info.value) and "allow_unphysical" not in str(info.value)


@pytest.mark.parametrize("design, message", [
    ("kind = \"saltelli\"\nn = 16", "too small for Sobol indices"),
    ("kind = \"saltelli\"\nn = 100", "power of 2"),
    ("kind = \"latin\"\nn = 8", "unknown design 'latin'"),
    ("kind = \"grid\"\nlevels = 1", "levels' of at least 2"),
])
def test_bad_designs(tmp_path, design, message):
    text = MUSCLE.replace("kind = \"lhs\"\nn = 6", design)
    with pytest.raises(SpecError, match=message):
        load_spec(_write(tmp_path, text))


def test_a_negative_seed_is_one_sentence(tmp_path):
    """It was numpy's 'ValueError: expected non-negative integer' with a traceback, from the design's generator."""
    for seed in ("-1", "-12345"):
        with pytest.raises(SpecError, match=rf"design 'seed' must be a non-negative integer, got {seed}$"):
            load_spec(_write(tmp_path, MUSCLE.replace("seed = 2", f"seed = {seed}")))


def test_design_sizes_and_distributions(tmp_path):
    text = MUSCLE.replace("kind = \"lhs\"\nn = 6", "kind = \"grid\"\nlevels = 3").replace(
        "f_max = {relative = 0.5}", "f_max = {range = [1000.0, 8000.0], distribution = \"log-uniform\"}")
    spec = load_spec(_write(tmp_path, text))
    x = spec.points()
    assert spec.n_runs == 9 and x.shape == (9, 2)
    assert sorted(set(np.round(x[:, 1], 6))) == pytest.approx([1000.0, math.sqrt(1000.0 * 8000.0), 8000.0])
    assert sorted(set(np.round(x[:, 0], 9))) == pytest.approx([0.03, 0.06, 0.09])
    sal = _ishigami(tmp_path, n=64)
    assert sal.n_runs == 64 * 5 and sal.points().shape == (320, 3)


def test_unreachable_scheduler_and_foreign_folder(tmp_path):
    spec = _ishigami(tmp_path, n=64)
    with pytest.raises(SweepError, match="cannot reach the Dask scheduler at 'tcp://127.0.0.1:9'"):
        run_sweep(spec, tmp_path / "a", scheduler="tcp://127.0.0.1:9")
    assert not (tmp_path / "a").exists()  # refused before any work
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "notes.txt").write_text("x")
    with pytest.raises(SweepError, match="not empty and holds no sweep"):
        run_sweep(spec, tmp_path / "b")
    with pytest.raises(SweepError, match="no sweep to resume"):
        run_sweep(spec, tmp_path / "c", resume=True)


# ---- execution ----------------------------------------------------------------------------------------------

def test_ishigami_sobol_indices_match_the_analytic_values(tmp_path, client):
    """The whole path (spec → Saltelli design → Dask chunks → Parquet → SALib) against the closed form."""
    spec = _ishigami(tmp_path, n=4096, chunk=5000)
    summary = run_sweep(spec, tmp_path / "out", client=client, progress=False)
    assert summary.runs == 4096 * 5 and summary.failed == 0 and summary.chunks == 5
    table, manifest = read_dataset(tmp_path / "out")
    ind = sobol_indices(table, spec, resamples=200)["y"]
    exact = ishigami_indices()
    for key in ("S1", "ST"):
        got, conf = getattr(ind, key), getattr(ind, key + "_conf")
        assert np.all(np.abs(got - exact[key]) < np.maximum(2.5 * conf, 0.02)), (key, got, exact[key])
        assert np.all(np.abs(got - exact[key]) < 0.06)
    # a different spec into the same folder is refused
    other = _ishigami(tmp_path, n=2048, chunk=5000, name="other.toml")
    with pytest.raises(SweepError, match=r"holds another sweep \(its spec differs in design.n: 4096 there, 2048 "
                                         r"here\); choose another --out$"):
        run_sweep(other, tmp_path / "out", client=client)


def test_muscle_sweep_parquet_contents_match_single_runs(tmp_path, client):
    import pyarrow.parquet as pq

    import cafaxc

    path = _write(tmp_path, MUSCLE + "[outputs]\nmetrics = [\"tau90\", \"twitch_peak\", \"twitch_time_to_peak\"]\n")
    spec = load_spec(path)
    summary = run_sweep(spec, tmp_path / "out", client=client, progress=False)
    assert summary.runs == 6 and summary.failed == 0
    table, manifest = read_dataset(tmp_path / "out")
    assert table.column_names == ["run", "tau_fac", "f_max", "tau90", "twitch_peak", "twitch_time_to_peak",
                                  "status", "reason"]
    assert table.column("run").to_pylist() == list(range(6))
    meta = pq.read_schema(tmp_path / "out" / "_common_metadata").metadata
    assert json.loads(meta[b"cafaxc.spec"]) == spec.canonical
    assert meta[b"cafaxc.version"].decode() == cafaxc.__version__ == manifest["version"]
    x = spec.points()
    for i in (0, 5):  # independent path: simulate() one member, normalise, interpolate the 0.9 crossing
        p = cafaxc.preset("human-quadriceps").replace(tau_fac=float(x[i, 0]), f_max=float(x[i, 1]))
        tet = simulate("cafaxc", p, Step(), duration=0.3, dt=2.5e-4)
        tw = simulate("cafaxc", p, Pulse(), duration=0.3, dt=2.5e-4)
        lo, hi = tet.F_se.min(), tet.F_se.max()
        rel = (tet.F_se - tet.F_se[0]) / (hi - lo)
        assert table.column("tau90")[i].as_py() == pytest.approx(crossing_time(tet.t, rel), rel=1e-6)
        tw_rel = (tw.F_se - tw.F_se[0]) / (hi - lo)
        assert table.column("twitch_peak")[i].as_py() == pytest.approx(tw_rel.max(), rel=1e-6)
        assert table.column("twitch_time_to_peak")[i].as_py() == pytest.approx(tw.t[np.argmax(tw_rel)])


def test_failed_runs_are_rows_with_reasons(tmp_path, client):
    """Members whose joint parameters are invalid (PE maximum length not above its slack) fail alone, with reasons."""
    text = MUSCLE.replace("tau_fac = {range = [0.03, 0.09]}", "pe_slack = {range = [0.8, 1.5]}").replace(
        "f_max = {relative = 0.5}", "pe_max_length = {range = [1.2, 2.0]}").replace("n = 6", "n = 12")
    spec = load_spec(_write(tmp_path, text))
    summary = run_sweep(spec, tmp_path / "out", client=client, progress=False)
    table, _ = read_dataset(tmp_path / "out")
    status = np.array(table.column("status").to_pylist())
    slack = np.array(table.column("pe_slack").to_pylist())
    top = np.array(table.column("pe_max_length").to_pylist())
    assert np.array_equal(status == "failed", top <= slack)
    assert 0 < summary.failed == int((status == "failed").sum()) < 12
    reasons = [r for r, s in zip(table.column("reason").to_pylist(), status) if s == "failed"]
    assert all("pe_max_length" in r for r in reasons)
    assert sum(summary.reasons.values()) == summary.failed
    tau = np.array(table.column("tau90").to_numpy(zero_copy_only=False))
    assert np.all(np.isnan(tau[status == "failed"])) and np.all(np.isfinite(tau[status == "ok"]))


def test_batch_reports_integration_failures_per_member():
    """A step budget exactly what the 2 ms member needs: the member with a 1 µs transient runs out of steps."""
    need = int(simulate_batch(vary={"tau_act": [0.002]}).stats["steps"][0])
    r = simulate_batch(vary={"tau_act": [0.002, 1e-6]}, max_steps=need, failures="record")
    assert list(r.stats["status"]) == [0, 3]
    assert r.stats["failure"][0] == "" and "too many steps" in r.stats["failure"][1]
    assert np.all(np.isfinite(r.F_se[0])) and np.all(np.isnan(r.F_se[1]))
    with pytest.raises(cafaxc_integration_error(), match="batch member 1"):
        simulate_batch(vary={"tau_act": [0.002, 1e-6]}, max_steps=need)


def cafaxc_integration_error():
    from cafaxc import IntegrationError

    return IntegrationError


class _Stop(Exception):
    pass


def test_resume_skips_finished_chunks(tmp_path, client):
    spec = _ishigami(tmp_path, n=64, chunk=40, delay=0.002)
    out = tmp_path / "out"
    seen = []

    def interrupt(i):
        seen.append(i)
        if len(seen) == 2:
            raise _Stop

    with pytest.raises(_Stop):
        run_sweep(spec, out, client=client, progress=False, on_chunk=interrupt)
    done = {p.name: p.stat().st_mtime_ns for p in out.glob("part-*.parquet")}
    assert 2 <= len(done) < 8
    with pytest.raises(SweepError, match="incomplete"):
        read_dataset(out)
    summary = run_sweep(spec, out, client=client, progress=False, resume=True)
    assert summary.skipped_chunks >= 2 and summary.runs == 320
    for name, mtime in done.items():
        assert (out / name).stat().st_mtime_ns == mtime  # finished chunks were not rewritten
    table, _ = read_dataset(out)
    assert table.column("run").to_pylist() == list(range(320))


def test_killed_worker_loses_nothing(tmp_path):
    """A worker process killed by its pid mid-sweep: Dask re-runs its chunk; complete, no duplicates."""
    spec = _ishigami(tmp_path, n=64, chunk=20, delay=0.01)  # 16 chunks of ~0.2 s
    client, cluster = connect(workers=2)
    try:
        pids = list(client.run(os.getpid).values())
        killed = []

        def kill(i):
            if not killed:
                os.kill(pids[0], signal.SIGKILL)
                killed.append(pids[0])

        summary = run_sweep(spec, tmp_path / "out", client=client, progress=False, on_chunk=kill)
        assert killed and summary.runs == 320 and summary.failed == 0
        time.sleep(0.5)
        assert pids[0] not in client.run(os.getpid).values()
    finally:
        client.close()
        cluster.close()
    table, _ = read_dataset(tmp_path / "out")
    runs = table.column("run").to_pylist()
    assert runs == list(range(320)) and len(set(runs)) == 320
    x = np.column_stack([table.column(n).to_numpy() for n in ("x1", "x2", "x3")])
    y = np.sin(x[:, 0]) + 7 * np.sin(x[:, 1]) ** 2 + 0.1 * x[:, 2] ** 4 * np.sin(x[:, 0])
    assert np.allclose(table.column("y").to_numpy(), y)
    assert not list((tmp_path / "out").glob(".*.tmp"))


def test_cli_sweep_and_sensitivity(tmp_path, capsys):
    from cafaxc.cli import main

    spec = _ishigami(tmp_path, n=64, chunk=400)
    assert main(["sensitivity", spec.path, "--workers", "1", "--out", str(tmp_path / "s"), "--resamples", "50"]) == 0
    out = capsys.readouterr().out
    assert "320 runs" in out and "y: largest total-order indices" in out
    assert (tmp_path / "s-report" / "sensitivity.html").stat().st_size > 1000
    data = json.loads((tmp_path / "s-report" / "sensitivity.json").read_text())
    import pandas as pd

    assert len(pd.read_parquet(tmp_path / "s")) == 320  # the dataset folder holds only the dataset
    assert set(data["outputs"]["y"]["parameters"]) == {"x1", "x2", "x3"}
    assert main(["sweep", str(tmp_path / "nothere.toml")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_rerun_of_a_finished_sweep_skips_every_chunk_without_a_cluster(tmp_path, client):
    """Issue 9 §2: a rerun of the same spec into the same folder skips finished chunks; with all of them done it
    needs no cluster. The command runs in a process of its own, where no Dask client exists (it raised 'No clients
    found' from Dask's as_completed there)."""
    import subprocess
    import sys
    from pathlib import Path

    spec = _ishigami(tmp_path, n=64, chunk=100)
    first = run_sweep(spec, tmp_path / "out", client=client, progress=False)
    assert first.chunks == 4 and first.skipped_chunks == 0
    before = {p.name: p.stat().st_mtime_ns for p in (tmp_path / "out").glob("part-*.parquet")}
    src = str(Path(__file__).resolve().parents[1] / "src")
    for extra in ([], ["--resume"]):
        proc = subprocess.run([sys.executable, "-m", "cafaxc", "sweep", spec.path, "--out", str(tmp_path / "out"),
                               *extra], capture_output=True, text=True, timeout=120,
                              env={**os.environ, "PYTHONPATH": src})
        assert proc.returncode == 0, proc.stderr
        assert "320 runs in 4 chunks of 100 (4 already done): 320 ok, 0 failed" in proc.stdout
        assert "Dask dashboard" not in proc.stderr  # no cluster was started
    assert {p.name: p.stat().st_mtime_ns for p in (tmp_path / "out").glob("part-*.parquet")} == before


def _silent_and_garbage_servers():
    """Two TCP services on 127.0.0.1 that are no Dask scheduler: one accepts and never answers (a web server waiting
    for a request line), one answers garbage at once. Returns their ports and a function that stops both."""
    import socket
    import threading

    stop = threading.Event()
    conns = []

    def serve(sock, reply):
        sock.settimeout(0.2)
        while not stop.is_set():
            try:
                conn, _ = sock.accept()
            except OSError:
                continue
            conns.append(conn)
            if reply:
                conn.sendall(reply)

    ports, threads = [], []
    for reply in (b"", b"\xff" * 64):
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        sock.listen()
        ports.append(sock.getsockname()[1])
        t = threading.Thread(target=serve, args=(sock, reply), daemon=True)
        t.start()
        threads.append((t, sock))

    def close():
        stop.set()
        for t, sock in threads:
            t.join()
            sock.close()
        for c in conns:
            c.close()

    return ports, close


def test_a_service_that_is_no_dask_scheduler_is_one_sentence_within_seconds():
    """A --scheduler address where something else listens (a web server, the dashboard's port): the client waited
    for Dask's handshake forever, or read a garbage frame length and raised MemoryError with a traceback."""
    (silent, garbage), close = _silent_and_garbage_servers()
    try:
        t0 = time.perf_counter()
        with pytest.raises(SweepError, match=rf"the service at 'tcp://127.0.0.1:{silent}' accepted the connection "
                                             "but sent no Dask handshake within 3 s: it is not a Dask scheduler"):
            connect(f"tcp://127.0.0.1:{silent}", timeout=2.0)
        assert time.perf_counter() - t0 < 8
        with pytest.raises(SweepError, match=rf"the service at 'tcp://127.0.0.1:{garbage}' is not a Dask scheduler"):
            connect(f"tcp://127.0.0.1:{garbage}", timeout=2.0)
        for address in ("nonsense", "tcp://127.0.0.1:abc", "inproc://x", "tcp://:8786", "tcp://host:99999"):
            with pytest.raises(SweepError, match=rf"^--scheduler '{address}' is not a scheduler address; expected "
                                                 "tcp://HOST:PORT$"):
                connect(address, timeout=2.0)
    finally:
        close()


def test_an_existing_scheduler_is_used(tmp_path, client):
    """--scheduler with the address of a running scheduler: the sweep runs there (the probe does not get in the way)."""
    spec = _ishigami(tmp_path, n=64, chunk=160)
    summary = run_sweep(spec, tmp_path / "out", scheduler=client.scheduler.address, progress=False)
    assert (summary.runs, summary.ok, summary.chunks) == (320, 320, 2)


def test_sensitivity_command_refuses_before_the_sweep(tmp_path, capsys):
    """Each a sentence naming the option or the design entry, and no sweep run: --resamples 0 was reported as
    '--workers must be …', a second-order Saltelli design as needing kind = "saltelli", a --report that is a file
    as '[Errno 17] File exists' after the whole sweep had run."""
    from cafaxc.cli import main

    spec = _ishigami(tmp_path, n=64, chunk=400)
    with pytest.raises(SystemExit) as info:
        main(["sensitivity", spec.path, "--resamples", "0"])
    assert info.value.code == 2
    assert capsys.readouterr().err.strip().endswith("--resamples must be a positive integer, got '0'")
    second = _write(tmp_path, ISHIGAMI.replace("CHUNK", "400").replace("DELAY", "0.0").replace("= N\n", "= 64\n")
                    .replace("seed = 7", "seed = 7\nsecond_order = true"), "second.toml")
    assert main(["sensitivity", str(second), "--out", str(tmp_path / "s2")]) == 2
    assert ("sensitivity needs [design] kind = \"saltelli\" without second_order (first and total order indices), "
            "got kind = \"saltelli\" with second_order = true") in capsys.readouterr().err
    (tmp_path / "taken").write_text("x")
    assert main(["sensitivity", spec.path, "--out", str(tmp_path / "s"), "--report", str(tmp_path / "taken")]) == 2
    assert f"--report '{tmp_path / 'taken'}' is a file; expected a folder" in capsys.readouterr().err
    assert not (tmp_path / "s").exists() and not (tmp_path / "s2").exists()


def test_r2_data_the_protocol_cannot_be_compared_with_are_refused(tmp_path):
    """R² leaves out samples beyond the model's end and compares force over the tetanic rise: the shared human
    tetanus as recorded (a.u., to 0.63 s) gave R² = -1.76 for every run, marked ok; in ms it compared one sample."""
    t = np.linspace(0.005, 0.63, 126)
    np.savetxt(tmp_path / "long.csv", np.c_[t, 1 - np.exp(-t / 0.06)], delimiter=",")
    np.savetxt(tmp_path / "ms.csv", np.c_[t[t <= 0.3] * 1e3, 1 - np.exp(-t[t <= 0.3] / 0.06)], delimiter=",")
    np.savetxt(tmp_path / "au.csv", np.c_[t[t <= 0.3], 357.68 * (1 - np.exp(-t[t <= 0.3] / 0.06))], delimiter=",")
    cases = [("{tetanus = \"long.csv\"}", r"data file '.*long.csv' runs to t = 0.63 s, beyond the protocol's end at "
                                          r"0.3 s \(R² would leave those samples out\)"),
             ("{twitch = \"ms.csv\"}", r"data file '.*ms.csv' runs to t = 300 s, beyond the protocol's end at 0.3 s"),
             ("{tetanus = \"au.csv\"}", r"data file '.*au.csv' holds forces up to 355.27; expected force over the "
                                        r"tetanic rise \(0 at rest, 1 at the tetanic plateau\)$")]
    for r2, message in cases:
        with pytest.raises(SpecError, match=message):
            load_spec(_write(tmp_path, MUSCLE + f"[outputs]\nr2 = {r2}\n"))
    # a protocol of one's own as long as the recording takes it
    spec = load_spec(_write(tmp_path, MUSCLE + "[protocols.tet_long]\nkind = \"tetanus\"\nduration = 0.65\n"
                            "[outputs]\nr2 = {tet_long = \"long.csv\"}\n"))
    assert list(spec.config["r2"]) == ["tet_long"]


def test_ctrl_c_in_a_sweep_is_a_sentence_and_leaves_no_worker(tmp_path):
    """Ctrl-C (SIGINT) mid-sweep: Dask's KeyboardInterrupt traceback was printed; now one line saying how many
    chunks are done and that --resume finishes it, exit status 130, the LocalCluster's worker processes gone."""
    import subprocess
    import sys
    from pathlib import Path

    spec = _ishigami(tmp_path, n=64, chunk=10, delay=0.05)  # 32 chunks of 0.5 s on 2 workers: ~8 s
    src = str(Path(__file__).resolve().parents[1] / "src")
    proc = subprocess.Popen([sys.executable, "-m", "cafaxc", "sweep", spec.path, "--workers", "2", "--out",
                             str(tmp_path / "out")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": src},
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.time() + 60
        while not list((tmp_path / "out").glob("part-*.parquet")) and time.time() < deadline:
            time.sleep(0.1)
        children = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True).stdout.split()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    done = len(list((tmp_path / "out").glob("part-*.parquet")))
    assert proc.returncode == 130 and "Traceback" not in err, err
    assert err.strip().splitlines()[-1] == (f"cafaxc: interrupted: {done} of 32 chunks are done in "
                                            f"'{tmp_path / 'out'}'; the same command with --resume finishes it")
    assert 0 < done < 32 and children
    deadline = time.time() + 15
    while [c for c in children if os.path.exists(f"/proc/{c}")] and time.time() < deadline:
        time.sleep(0.2)
    left = [open(f"/proc/{c}/cmdline").read() for c in children if os.path.exists(f"/proc/{c}")]
    assert not left  # no worker process left behind


def test_the_guides_example_spec_is_valid():
    """The annotated spec of docs/guide/scale.md, as printed there, passes validation (every key it shows)."""
    import re
    import tomllib
    from pathlib import Path

    from cafaxc.scale.spec import spec_from_dict

    guide = (Path(__file__).resolve().parents[1] / "docs" / "guide" / "scale.md").read_text(encoding="utf-8")
    block = re.search(r"```toml\n(\[sweep\].*?)```", guide, re.S).group(1)
    spec = spec_from_dict(tomllib.loads(block))
    assert spec.n_runs == 4096 and spec.names == ["tau_fac", "tau_deact", "f_max"]
    cols = [c for c, _ in spec.make_evaluator().columns()]
    assert cols[:5] == ["tau90", "twitch_peak", "twitch_time_to_peak", "half_relaxation", "contribution_calcium"]
    assert "force_frequency_50Hz" in cols and "trace_twitch" in cols and "peak_force_train_20" in cols



def test_the_refusal_of_another_sweeps_folder_names_what_differs(tmp_path):
    """'holds another sweep (a different spec)' left the user to find what changed: a range, a data file."""
    from cafaxc.scale.sweep import check_output

    spec = _ishigami(tmp_path, n=64)
    out = tmp_path / "out"
    out.mkdir()
    (out / "_sweep.json").write_text(json.dumps({"digest": spec.digest, "spec": spec.canonical}))
    assert check_output(spec, out) is not None
    text = ISHIGAMI.replace("CHUNK", "1000").replace("DELAY", "0.0").replace("= N\n", "= 64\n")
    wider = load_spec(_write(tmp_path, text.replace(f"x2 = {{range = [{-PI!r}, {PI!r}]}}",
                                                    f"x2 = {{range = [{-PI!r}, 4.0]}}"), "wider.toml"))
    with pytest.raises(SweepError, match=r"its spec differs in parameters\[x2\].high: 3.14159\d* there, 4.0 here"):
        check_output(wider, out)
    seeded = load_spec(_write(tmp_path, text.replace("seed = 7", "seed = 8"), "seed.toml"))
    with pytest.raises(SweepError, match=r"its spec differs in design.seed: 7 there, 8 here"):
        check_output(seeded, out)


def test_spec_difference_in_lists_of_unnamed_or_mixed_entries():
    """A registered evaluator's config may hold lists of tables without 'name' (KeyError: 'name'), or a table
    where the other spec has a value (AttributeError: 'int' object has no attribute 'get')."""
    from cafaxc.scale.sweep import _difference

    assert _difference({"x": [{"a": 1}]}, {"x": [{"a": 2}]}) == "x[0].a: 1 there, 2 here"
    assert _difference({"x": [{"a": 1}, {"a": 3}]}, {"x": [{"a": 1}, 2]}) == 'x[1]: {"a": 3} there, 2 here'
    assert _difference({"x": [{"name": "p", "low": 1}]}, {"x": [{"name": "p", "low": 2}]}) == "x[p].low: 1 there, 2 here"


def test_sensitivity_names_outputs_without_indices(tmp_path, capsys):
    """Only trace outputs: the sweep ran and an empty report was written, silently; an output that is the same in
    every run (tau90 when only tau_deact varies) vanished from the report and the terminal without a word."""
    from cafaxc.cli import main

    traces = _write(tmp_path, "[sweep]\npreset = \"human-quadriceps\"\n[design]\nkind = \"saltelli\"\nn = 64\n"
                    "[parameters]\ntau_fac = {relative = 0.5}\n[outputs]\nmetrics = []\n"
                    "traces = {protocols = [\"twitch\"], start = 0.0, stop = 0.3, n = 11}\n", "traces.toml")
    assert main(["sensitivity", str(traces), "--out", str(tmp_path / "t")]) == 2
    assert ("sensitivity needs a scalar output in [outputs] (metrics, force_frequency or r2); traces are not "
            "analysed") in capsys.readouterr().err
    assert not (tmp_path / "t").exists()
    deact = _write(tmp_path, "[sweep]\npreset = \"human-quadriceps\"\n[design]\nkind = \"saltelli\"\nn = 64\n"
                   "[parameters]\ntau_deact = {relative = 0.5}\n[outputs]\nmetrics = [\"tau90\", \"twitch_peak\"]\n",
                   "deact.toml")
    assert main(["sensitivity", str(deact), "--workers", "1", "--out", str(tmp_path / "d"), "--resamples", "20"]) == 0
    out = capsys.readouterr().out
    assert "tau90: the same in every run (no variance), no indices" in out
    import re

    assert re.search(r"twitch_peak: largest total-order indices tau_deact (0\.9\d|1\.0\d)±", out)  # alone: ST ≈ 1
    data = json.loads((tmp_path / "d-report" / "sensitivity.json").read_text())
    assert data["constant_outputs"] == ["tau90"] and list(data["outputs"]) == ["twitch_peak"]
    assert "no indices): tau90." in (tmp_path / "d-report" / "sensitivity.html").read_text()
