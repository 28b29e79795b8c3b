"""The named pieces of the compiled entries (`cafaxc.engines.kernel_io`) and the option flags (`cafaxc.ops.is_set`)."""
import casadi as ca
import numba
import numpy as np
import pytest

import cafaxc
from cafaxc.engines.compiled import entries
from cafaxc.engines.kernel_io import KernelInputs, RunEnd, RunTables
from cafaxc.engines.status import OK, TOO_MANY_STEPS
from cafaxc.models import layout
from cafaxc.ops import is_set, where
from cafaxc.simulation import prepare


@numba.njit
def _compiled_is_set(flag):
    return is_set(flag)


@pytest.mark.parametrize("flag, expected", [(1.0, True), (0.0, False)])
def test_is_set_agrees_in_python_numba_and_casadi(flag, expected):
    assert is_set(flag) is expected
    assert _compiled_is_set(flag) is expected
    symbol = ca.SX.sym("flag")
    chosen = ca.Function("chosen", [symbol], [where(is_set(symbol), 2.0, 3.0)])
    assert float(chosen(flag)) == (2.0 if expected else 3.0)


def test_pack_writes_each_option_flag_as_one_or_zero():
    options = cafaxc.ModelOptions(maximal=True, no_tendon=False, fixed_overlap=0.8, hill_guard=False)
    params = cafaxc.preset("human-quadriceps").replace(rigid_tendon=True)
    p = layout.pack(params, options, 1.0, cafaxc.NumericalSettings())
    assert {slot: float(p[slot]) for slot in layout.FLAG_SLOTS} == {
        layout.FIXED_OVERLAP: 1.0, layout.NO_TENDON: 0.0, layout.MAXIMAL: 1.0, layout.HILL_GUARD: 0.0,
        layout.RIGID_TENDON: 1.0}
    assert [bool(is_set(p[slot])) for slot in layout.FLAG_SLOTS] == [True, False, True, False, True]


def test_prepared_inputs_are_the_excitation_and_path_pieces():
    setup = prepare("cafaxc", "human-quadriceps", cafaxc.Pulse(), 90.0, duration=0.1)
    inputs = setup.inputs
    assert isinstance(inputs, KernelInputs)
    assert np.array_equal(inputs.u_breaks, setup.excitation.breaks)
    assert np.array_equal(inputs.u_coefficients, setup.excitation.coefficients)
    assert np.array_equal(inputs.mtu_breaks, setup.mtu_length.breaks)
    assert np.array_equal(inputs.mtu_coefficients, setup.mtu_length.coefficients)
    assert np.array_equal(inputs.segment, np.zeros(3))


def test_constant_inputs_hold_one_piece_each():
    inputs = KernelInputs.constant(0.7, 0.345, -0.05)
    assert np.array_equal(inputs.u_coefficients, [[0.7, 0.0, 0.0, 0.0]])
    assert np.array_equal(inputs.mtu_coefficients, [[0.345, -0.05, 0.0, 0.0]])
    assert inputs.u_breaks.tolist() == inputs.mtu_breaks.tolist() == [0.0]


@pytest.mark.parametrize("max_steps, status", [(100000, OK), (3, TOO_MANY_STEPS)])
def test_simulate_entry_returns_a_run_end(max_steps, status):
    setup = prepare("hill", "human-quadriceps", cafaxc.Step(), 90.0, duration=0.05)
    run = entries(setup.model, False).simulate
    n_t = setup.t_out.size
    x_out = np.full((n_t, setup.x0.size), np.nan)
    stats = np.zeros(3, np.int64)
    tables = RunTables(setup.l_mt(None), np.full((n_t, 3), np.nan))
    end = run(setup.x0, setup.t_out, setup.segments, setup.smooth, setup.p, setup.inputs, 1e-8, 1e-10, np.inf,
              max_steps, x_out, stats, tables)
    assert isinstance(end, RunEnd) and end.status == status
    if status == OK:  # the end of the run, and the forces table filled by the entry itself
        assert end.t == setup.t_end and stats[0] > 3
        reference = cafaxc.simulate("hill", "human-quadriceps", cafaxc.Step(), 90.0, duration=0.05, rtol=1e-8,
                                    atol=1e-10)
        assert np.array_equal(tables.forces[:, 0], reference.F_se)
    else:  # stopped after three accepted steps, forces untouched
        assert 0.0 < end.t < setup.t_end and stats[0] == 3
        assert np.isnan(tables.forces).all()
