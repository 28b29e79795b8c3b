"""Times in messages and reports read as the decimals they stand for (0.62, not 0.6200000000000001); the data
files keep every digit."""
import json
import math
import re

import numpy as np
import pytest

from cafaxc.data import default_data_dir
from cafaxc.inputs import FunctionOfTime
from cafaxc.opensim import opensim_available, read_storage, solve
from cafaxc.parameters import ParameterError
from cafaxc.validation import reported_time

DATA = default_data_dir()
GAIT = DATA / "opensim" / "gait10dof18musc" if DATA else None
ARTEFACT = re.compile(r"\d\.\d*(0000000\d|9999999\d)")  # binary round-off printed in full


@pytest.mark.parametrize("value, shown", [(0.1 + 0.2, 0.3), ((0.83 - 0.62) / 7, 0.03), (0.62 + 0.03 * 2, 0.68),
                                          (1 / 3, 0.333333333333), (1.85, 1.85), (1e-4 * 3, 0.0003), (0.0, 0.0)])
def test_a_reported_time_is_the_decimal_it_stands_for(value, shown):
    assert reported_time(value) == shown and isinstance(reported_time(np.float64(value)), float)
    assert math.isnan(reported_time(math.nan))


def test_a_function_excitation_names_the_time_as_a_decimal():
    u = FunctionOfTime(lambda t: math.nan)
    with pytest.raises(ParameterError, match=r"at t = 0\.3 s;"):
        u(0.1 + 0.2)


@pytest.mark.skipif(GAIT is None or not GAIT.is_dir() or not opensim_available(),
                    reason="the OpenSim example data or the opensim package is not available")
def test_the_summary_reports_node_times_as_decimals_and_the_files_keep_every_digit(tmp_path, monkeypatch):
    monkeypatch.setenv("CAFAXC_CACHE", str(tmp_path / "cache"))
    r = solve(GAIT / "subject01.osim", GAIT / "subject01_walk_IK.mot", GAIT / "subject01_walk_ID.sto", model="so",
              coordinates=["ankle_angle_r"], t0=0.62, t1=0.83, dt=0.03)
    assert r.solution.t[2] != 0.68 and (r.solution.t[-1] - r.solution.t[0]) / 7 != 0.03  # round-off is there
    out = r.write(tmp_path / "out")
    text = (out / "summary.json").read_text()
    summary = json.loads(text)
    assert (summary["t0"], summary["t1"], summary["node_spacing_s"], summary["nodes"]) == (0.62, 0.83, 0.03, 8)
    assert not ARTEFACT.search(text), ARTEFACT.search(text)
    assert np.array_equal(read_storage(out / "excitations.sto").time, r.solution.t)  # every digit in the data
