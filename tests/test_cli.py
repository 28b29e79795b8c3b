"""The ``cafaxc simulate`` command: CSV layout, options, and one-sentence errors with exit code 2."""
import csv
import subprocess
import sys

import numpy as np
import pytest

import cafaxc
from cafaxc.cli import main


def _read(path):
    rows = list(csv.reader(open(path)))
    return rows[0], np.array(rows[1:], float)


@pytest.mark.parametrize("model,states", [("cafaxc", ["c", "r", "Q0", "Q1", "Q2", "l_ce"]), ("hill", ["a", "l_ce"]),
                                          ("dm", ["a", "Q0", "Q1", "Q2", "l_ce"])])
def test_simulate_writes_the_documented_columns(tmp_path, model, states):
    out = tmp_path / "run.csv"
    assert main(["simulate", "--model", model, "--stimulus", "twitch", "--out", str(out)]) == 0
    header, data = _read(out)
    assert header == ["t", "u", *states, "F_se", "F_pe", "F_ce"]
    assert data.shape == (301, len(header))
    expected = cafaxc.simulate(model, "human-quadriceps", cafaxc.Pulse())
    assert np.allclose(data[:, header.index("F_se")], expected.F_se, rtol=1e-12)


def test_simulate_options(tmp_path):
    out = tmp_path / "a.csv"
    assert main(["simulate", "--model", "cafaxc", "--preset", "mouse-edl", "--stimulus", "train", "--rate", "50",
                 "--duration", "0.2", "--dt", "0.002", "--angle", "110", "--tau-act", "0.004", "--out", str(out)]) == 0
    header, data = _read(out)
    assert data.shape[0] == 101 and data[-1, 0] == pytest.approx(0.2)
    p = cafaxc.preset("mouse-edl").replace(tau_act=0.004)
    ref = cafaxc.simulate("cafaxc", p, cafaxc.PulseTrain(50.0), 110.0, duration=0.2, dt=0.002)
    assert np.allclose(data[:, -3], ref.F_se, rtol=1e-12)
    params = tmp_path / "p.toml"
    params.write_text('[parameters]\nbase = "human-quadriceps"\ntau_fac = 0.08\n')
    out2 = tmp_path / "b.csv"
    assert main(["simulate", "--params", str(params), "--stimulus", "constant", "--level", "0.5", "--out", str(out2)]) == 0


def test_simulate_refuses_to_overwrite(tmp_path, capsys):
    out = tmp_path / "x.csv"
    out.write_text("precious")
    assert main(["simulate", "--out", str(out)]) == 2
    assert out.read_text() == "precious"
    assert "already exists" in capsys.readouterr().err
    assert main(["simulate", "--out", str(out), "--force"]) == 0


@pytest.mark.parametrize("args,message", [
    (["simulate", "--preset", "rat"], "unknown preset 'rat'"),
    (["simulate", "--stimulus", "train"], "needs --rate"),
    (["simulate", "--stimulus", "constant"], "needs --level"),
    (["simulate", "--duration", "-1"], "--duration must be a positive"),
    (["simulate", "--model", "bogus"], "invalid choice"),
    (["simulate", "--params", "/nonexistent.toml"], "does not exist"),
    (["simulate", "--tau-act", "abc"], "--tau-act must be a positive finite number"),
    (["simulate", "--angle", "nan"], "--angle must be a finite number"),
    (["reproduce", "--jobs", "0"], "--jobs must be a positive integer"),
])
def test_bad_options_get_one_sentence_and_exit_2(args, message):
    proc = subprocess.run([sys.executable, "-m", "cafaxc", *args], capture_output=True, text=True)
    assert proc.returncode == 2
    assert message in proc.stderr
    assert "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) <= 2  # argparse adds a usage line for its own errors
