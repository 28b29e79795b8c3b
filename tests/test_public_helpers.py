"""What the benchmarks used to import as private helpers (issue 17, trust8 item 4), now public API: the cafaxc
command's number type (`cafaxc.cli.number_argument`) and IPOPT's own check of solver options
(`cafaxc.opensim.check_ipopt_options`); `cafaxc.opensim.member_inputs` is tested in tests/test_opensim_run.py. And no
script in benchmarks/ imports a private name of the package."""
import argparse
import re
from pathlib import Path

import pytest

from cafaxc.cli import number_argument
from cafaxc.opensim import check_ipopt_options
from cafaxc.parameters import ParameterError

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("args, text, value", [
    (("--dt", float, 0.0), "0.01", 0.01),
    (("--dt", float, 0.0), "1e-3", 1e-3),
    (("--lead-in", float, 0.0, False), "0", 0.0),
    (("--repeats", int, 1, False), "3", 3),
    (("--t0", float), "-2.5", -2.5),
])
def test_number_argument_reads_numbers_in_range(args, text, value):
    assert number_argument(*args)(text) == value


@pytest.mark.parametrize("args, text, message", [
    (("--dt", float, 0.0), "0", "--dt must be a positive finite number, got '0'"),
    (("--dt", float, 0.0), "nan", "--dt must be a positive finite number, got 'nan'"),
    (("--t0", float), "inf", "--t0 must be a finite number, got 'inf'"),
    (("--t0", float), "one", "--t0 must be a finite number, got 'one'"),
    (("--lead-in", float, 0.0, False), "-0.1", "--lead-in must be a finite number >= 0.0, got '-0.1'"),
    (("--repeats", int, 1, False), "0", "--repeats must be a positive integer, got '0'"),
    (("--repeats", int, 1, False), "2.5", "--repeats must be a positive integer, got '2.5'"),
])
def test_number_argument_refuses_in_one_sentence(args, text, message):
    with pytest.raises(argparse.ArgumentTypeError) as caught:
        number_argument(*args)(text)
    assert str(caught.value) == message


def test_check_ipopt_options_is_ipopts_own_verdict():
    assert check_ipopt_options({"max_cpu_time": 60.0, "mu_strategy": "monotone", "max_iter": 5}) is None
    with pytest.raises(ParameterError, match="IPOPT refuses option 'max_cpu_tim' = 60 .no such option"):
        check_ipopt_options({"max_cpu_time": 60.0, "max_cpu_tim": 60})
    with pytest.raises(ParameterError, match="IPOPT refuses option 'mu_strategy' = 'fast'"):
        check_ipopt_options({"mu_strategy": "fast"})
    with pytest.raises(ParameterError, match="must be a dict of IPOPT option names to values"):
        check_ipopt_options([("max_iter", 5)])


def test_no_benchmark_imports_a_private_name_of_the_package():
    """`from cafaxc... import _name` in a script of benchmarks/ ties it to internals that may change unannounced."""
    private = re.compile(r"^\s*from cafaxc[\w.]* import (?:\(?\s*)?(?:[\w ,]*, *)?_\w+", re.M)
    offenders = [p.name for p in sorted((ROOT / "benchmarks").glob("*.py")) if private.search(p.read_text())]
    assert offenders == []
