"""Sampled inputs built from arrays and from tables (`Sampled.many`, `LengthTrajectory.many`), `tabulate`.

The table constructors compute every column's interpolant in one pass; each must equal, bitwise, the interpolant
the single input computes (SciPy's spline on one column), so a run on them is the run on the single inputs.
"""
import numpy as np
import pytest
from scipy.interpolate import CubicSpline

import cafaxc
from cafaxc.engines.compiled import tabulate_entry
from cafaxc.inputs import LengthTrajectory, Piecewise, Sampled
from cafaxc.simulation import _stack


def _same_pieces(a, b):
    return (np.array_equal(a.breaks, b.breaks) and np.array_equal(a.coefficients, b.coefficients)
            and a.discontinuities == b.discontinuities and np.array_equal(a.kinks, b.kinks))


@pytest.mark.parametrize("kind", ["cubic", "linear"])
@pytest.mark.parametrize("start", [0.0, 0.25])
@pytest.mark.parametrize("n", [2, 3, 4, 57])
def test_table_pieces_equal_the_single_inputs(kind, start, n):
    rng = np.random.default_rng(n)
    t = start + np.cumsum(rng.uniform(0.001, 0.05, n)) - (0.0 if start else rng.uniform(0.0, 0.001))
    t[0] = start
    values = rng.uniform(0.0, 1.0, (n, 4))
    table = Sampled.many(t, values, kind=kind)
    paths = LengthTrajectory.many(t, 0.2 + values)
    for i in range(values.shape[1]):
        single = Sampled(tuple(t), tuple(values[:, i]), kind=kind)
        assert _same_pieces(table[i].piecewise(1.0), single.piecewise(1.0))
        if kind == "cubic" and n > 2:  # the pieces are SciPy's not-a-knot spline through the one column
            inner = table[i].piecewise(1.0).coefficients[(1 if start else 0):-1]
            assert np.array_equal(inner, CubicSpline(t, values[:, i], bc_type="not-a-knot").c[::-1].T)
        assert table[i] == single and hash(table[i]) == hash(single)
        path = LengthTrajectory(tuple(t), tuple(0.2 + values[:, i]))
        assert _same_pieces(paths[i].piecewise(None, 1.0), path.piecewise(None, 1.0))
        assert paths[i] == path and hash(paths[i]) == hash(path)
    # the table inputs share one breaks array; their coefficients are consecutive rows of one array
    assert all(s.piecewise(1.0).breaks is table[0].piecewise(1.0).breaks for s in table)
    stacked, offsets = _stack([s.piecewise(1.0).coefficients for s in table])
    assert np.shares_memory(stacked, table[0].piecewise(1.0).coefficients)
    assert np.array_equal(stacked, np.concatenate([s.piecewise(1.0).coefficients for s in table]))
    assert list(offsets) == [k * table[0].piecewise(1.0).breaks.size for k in range(5)]


def test_array_samples_are_checked_copies_and_compare_by_value():
    t, v = np.array([0.0, 0.1, 0.2]), np.array([0.0, 1.0, 0.5])
    s = Sampled(t, v)
    t[1] = 0.15  # the caller's array may change afterwards; the input does not
    assert s.times[1] == 0.1 and not s.times.flags.writeable
    assert s == Sampled((0.0, 0.1, 0.2), [0, 1, 0.5]) and hash(s) == hash(Sampled((0.0, 0.1, 0.2), (0.0, 1.0, 0.5)))
    assert s != Sampled((0.0, 0.1, 0.2), (0.0, 1.0, 0.5), kind="linear")
    assert Sampled((0.0, 1.0), (-0.0, 1.0)) == Sampled((0.0, 1.0), (0.0, 1.0))
    assert hash(Sampled((0.0, 1.0), (-0.0, 1.0))) == hash(Sampled((0.0, 1.0), (0.0, 1.0)))
    assert s.piecewise(0.3) is s.piecewise(1.0)  # built once per object
    path = LengthTrajectory(np.array([0.0, 0.1]), np.array([0.3, 0.31]))
    assert path == LengthTrajectory((0.0, 0.1), (0.3, 0.31)) and path != Sampled((0.0, 0.1), (0.3, 0.31))


def test_table_bad_input():
    with pytest.raises(cafaxc.ParameterError, match=r"'values' must be a 2-D array with one row per time \(3\)"):
        Sampled.many([0.0, 0.1, 0.2], [0.1, 0.2, 0.3])
    with pytest.raises(cafaxc.ParameterError, match=r"'lengths' must be a 2-D array with one row per time \(2\)"):
        LengthTrajectory.many([0.0, 0.1], np.ones((3, 2)))
    with pytest.raises(cafaxc.ParameterError, match="'values' must be a 2-D array of numbers"):
        Sampled.many([0.0, 0.1], [["a", "b"], ["c", "d"]])
    with pytest.raises(cafaxc.ParameterError, match="'times' must be a 1-D sequence of times in s, got 5"):
        Sampled.many(5, np.ones((3, 2)))
    with pytest.raises(cafaxc.ParameterError, match="'times' must be a 1-D sequence of times in s"):
        LengthTrajectory.many([[0.0, 0.1], [0.2]], np.ones((3, 2)))  # ragged: was NumPy's ValueError
    with pytest.raises(cafaxc.ParameterError, match="excitation 'times' must be strictly increasing"):
        Sampled.many([0.0, 0.2, 0.1], np.ones((3, 2)))
    with pytest.raises(cafaxc.ParameterError, match="MTU 'lengths' must be positive"):
        LengthTrajectory.many([0.0, 0.1], np.array([[0.3, 0.3], [0.3, -0.1]]))


def test_compiled_tabulation_equals_each_piecewise():
    """`simulate_members` tabulates u and l_MT of every member in compiled code: each row equals the `Piecewise`
    evaluation `simulate` uses (NumPy), bitwise, for table inputs, jumps, constants and single pieces, at and between
    the breaks and after the last one."""
    rng = np.random.default_rng(3)
    t = np.sort(np.concatenate([[0.0], rng.uniform(0.0, 1.0, 30)]))
    table = [s.piecewise(1.0) for s in Sampled.many(t, rng.uniform(0, 1, (t.size, 3)))]
    others = [cafaxc.Step(0.5, 0.2, 0.6).piecewise(1.0), cafaxc.Constant(0.3).piecewise(1.0),
              cafaxc.Sampled((0.1, 0.4, 0.9), (0.2, 0.9, 0.1)).piecewise(1.0),
              Piecewise(np.array([0.0]), np.array([[0.1, 0.2, 0.3, 0.4]]))]
    pieces = others[:2] + table + others[2:]
    times = np.sort(np.concatenate([t, rng.uniform(0.0, 1.3, 200)]))
    breaks, offsets = _stack([pp.breaks for pp in pieces])
    coef, _ = _stack([pp.coefficients for pp in pieces])
    got = np.full((len(pieces), times.size), np.nan)
    tabulate_entry()(breaks, coef, offsets, times, got)
    for row, pp in zip(got, pieces):
        k = np.maximum(np.searchsorted(pp.breaks, times, side="right") - 1, 0)  # the documented piece rule
        s, c = times - pp.breaks[k], pp.coefficients[k]
        expected = c[:, 0] + s * (c[:, 1] + s * (c[:, 2] + s * c[:, 3]))
        assert np.array_equal(row, pp(times)) and np.array_equal(row, expected)
