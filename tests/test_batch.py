"""simulate_batch equals serial simulate for every parameter that may vary; BatchResult has Result's fields."""
import numpy as np
import pytest

import cafaxc
from cafaxc.parameters import parameter_names
from cafaxc.inputs import Piecewise

# A valid changed value for every field (geometry, elements, cross-bridges, time constants).
CHANGED = {
    "f_max": 5000.0, "l_opt": 0.095, "fl_width": 0.6, "v_max": 7.0, "hill_curvature": 0.25, "hill_asymptote": 1.6,
    "hill_slope_factor": 2.5, "pe_slack": 1.05, "pe_max_length": 1.5, "se_slack": 0.21,
    "se_toe_strain": 0.09, "se_toe_force": 0.45, "se_stiffness": 35.0, "moment_arm": 0.045, "l_m0": 0.06,
    "reach": 11e-9, "sarcomere": 2.5e-6, "mu": 0.5, "f1": 150.0, "g1": 130.0, "g2": 1300.0,
    "g3": 90.0, "tau_act": 0.003, "tau_deact": 0.04, "tau_fac": 0.05, "tau_def": 0.025, "pennation": 0.2,
    "rigid_tendon": True,
}
HILL_FIELDS = {"v_max", "hill_curvature", "hill_asymptote", "hill_slope_factor"}


def test_every_field_has_a_changed_value():
    assert set(CHANGED) == set(parameter_names()) - {"name"}


def _assert_member_equals(batch, i, single):
    for name in single.states:
        assert np.array_equal(batch.states[name][i], single.states[name]), name
    for name in ("F_se", "F_pe", "F_ce", "l_mt", "residual"):
        assert np.array_equal(getattr(batch, name)[i], getattr(single, name)), name
    assert np.array_equal(batch.u, single.u) and np.array_equal(batch.t, single.t)


@pytest.mark.parametrize("field", sorted(CHANGED))
def test_batch_equals_serial_for_every_field(human, field):
    model = "cafac" if field in HILL_FIELDS else "cafaxc"
    changed = human.replace(**{field: CHANGED[field]})
    batch = cafaxc.simulate_batch(model, human, cafaxc.Pulse(), vary={field: [getattr(human, field), CHANGED[field]]},
                                  duration=0.1)
    _assert_member_equals(batch, 0, cafaxc.simulate(model, human, cafaxc.Pulse(), duration=0.1))
    _assert_member_equals(batch, 1, cafaxc.simulate(model, changed, cafaxc.Pulse(), duration=0.1))
    assert batch.params[1] == changed


def test_batch_angle_member_has_its_own_mtu_length(human):
    """Issue 7 §1.1: the angle-60 member starts at ≈ 33 N (serial), not at the 90° base's 8,382 N. The angle is
    part of the experiment (issue 7 §6): members at different angles are `simulate_members` members."""
    batch = cafaxc.simulate_members("cafaxc", [("human-quadriceps", None, 90.0), ("human-quadriceps", None, 60.0)])
    serial = cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Step(), 60)
    assert serial.F_se[0] == pytest.approx(33.4, abs=0.1)
    assert batch[1].F_se[0] == serial.F_se[0]
    assert np.array_equal(batch[1].F_se, serial.F_se)
    assert batch[1].l_mt[0] == pytest.approx(human.l_mt0 + human.moment_arm * np.radians(60), rel=1e-15)
    with pytest.raises(cafaxc.ParameterError, match="'angle' is no longer a MuscleParameters field; it moved to the "
                                                    "experiment"):
        cafaxc.simulate_batch("cafaxc", human, vary={"angle": [90, 60]})


def test_batch_geometry_on_a_ramp_and_a_moving_segment(human):
    ramp = cafaxc.Ramp(velocity=-0.1, hold=0.05, duration=0.05)
    sets = [human, human.replace(se_slack=0.2, l_m0=0.06), human.replace(moment_arm=0.04)]
    batch = cafaxc.simulate_batch("dm", mtu=ramp, param_sets=sets, duration=0.15)
    for i, p in enumerate(sets):
        _assert_member_equals(batch, i, cafaxc.simulate("dm", p, cafaxc.Step(), ramp, duration=0.15))
    seg = cafaxc.Segment()
    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), seg, vary={"moment_arm": [0.042, 0.05]},
                                  duration=0.1)
    single = cafaxc.simulate("cafaxc", human.replace(moment_arm=0.05), cafaxc.Pulse(), seg, duration=0.1)
    _assert_member_equals(batch, 1, single)


def test_batch_member_is_the_serial_result(human):
    """Issue 7 §7: batch[i] is that member as a Result, equal to simulate() for it."""
    taus = [0.04, 0.06]
    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": taus, "l_m0": [0.05, 0.06]},
                                  duration=0.05)
    assert len(batch) == 2
    for i, member in enumerate(batch):
        single = cafaxc.simulate("cafaxc", human.replace(tau_fac=taus[i], l_m0=[0.05, 0.06][i]), cafaxc.Pulse(),
                                 duration=0.05)
        assert isinstance(member, cafaxc.Result)
        assert member.columns() == single.columns() and member.units == single.units
        for name in single.columns():
            assert np.array_equal(member[name], single[name]), name
        assert np.array_equal(member.l_mt, single.l_mt) and np.array_equal(member.residual, single.residual)
        assert member.params == single.params
        assert {k: member.stats[k] for k in single.stats} == single.stats  # (+ the batch's failure status)
    assert np.array_equal(batch[-1].F_se, batch[1].F_se)
    assert np.array_equal(batch["Q1"], batch.states["Q1"]) and batch["F_ce"] is batch.F_ce
    with pytest.raises(IndexError):
        batch[2]
    with pytest.raises(KeyError):
        batch["nope"]


def test_batch_direct_fields_carry_member_parameters(human):
    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_act": [0.002, 0.004]}, duration=0.05)
    assert batch.params[1] == human.replace(tau_act=0.004)
    assert np.array_equal(batch[1].F_se, cafaxc.simulate("cafaxc", human.replace(tau_act=0.004), cafaxc.Pulse(),
                                                         duration=0.05).F_se)


def test_batch_to_dataframe_is_long_format(human):
    batch = cafaxc.simulate_batch("dm", human, cafaxc.Pulse(), vary={"l_m0": [0.05, 0.057, 0.065]}, duration=0.01)
    df = batch.to_dataframe()
    assert list(df.columns) == ["member", *batch[0].columns()]
    assert len(df) == 3 * batch.t.size
    for i in range(3):
        part = df[df["member"] == i].drop(columns="member").reset_index(drop=True)
        expected = batch[i].to_dataframe()
        assert part.equals(expected)


def _assert_same_run(member, single):
    for name in single.states:
        assert np.array_equal(member.states[name], single.states[name]), name
    for name in ("t", "u", "F_se", "F_pe", "F_ce", "l_mt", "residual"):
        assert np.array_equal(getattr(member, name), getattr(single, name)), name
    assert member.stats == single.stats and member.params == single.params


def test_members_with_their_own_inputs_equal_serial_simulate(human):
    """simulate_members: each member its own parameters, excitation (jumps at different times) and MTU path."""
    members = [("human-quadriceps", cafaxc.Pulse(), None),
               ("mouse-edl", cafaxc.Step(0.5, 0.01, 0.05), None),
               (human, cafaxc.PulseTrain(40.0), cafaxc.Ramp(-0.1, hold=0.02, duration=0.03, angle=60.0)),
               (human, cafaxc.Sampled((0.0, 0.03, 0.06, 0.1), (0.0, 0.8, 0.3, 0.6)),
                cafaxc.LengthTrajectory((0.0, 0.05, 0.1), (human.l_mt0 + 0.06, human.l_mt0 + 0.05, human.l_mt0 + 0.07)))]
    for model in ("cafaxc", "hill"):
        runs = cafaxc.simulate_members(model, members, duration=0.1)
        assert len(runs) == len(members)
        for (p, e, m), member in zip(members, runs):
            _assert_same_run(member, cafaxc.simulate(model, p, e, m, duration=0.1))
    seg = [(human, cafaxc.Pulse(), cafaxc.Segment()), (human.replace(moment_arm=0.05), cafaxc.Step(), cafaxc.Segment(mass=3.0))]
    for (p, e, m), member in zip(seg, cafaxc.simulate_members("dm", seg, duration=0.1)):
        _assert_same_run(member, cafaxc.simulate("dm", p, e, m, duration=0.1))


def test_members_bad_input(human):
    with pytest.raises(cafaxc.ParameterError, match="'members' is empty"):
        cafaxc.simulate_members("cafaxc", [])
    with pytest.raises(cafaxc.ParameterError, match=r"member 1 must be a \(params, excitation, mtu\) tuple"):
        cafaxc.simulate_members("cafaxc", [(human, None, None), human])
    with pytest.raises(cafaxc.ParameterError, match=r"muscle 'b': excitation level 3 .* lies outside \[0, 1\]"):
        cafaxc.simulate_members("cafaxc", [(human, None, None), (human, 3.0, None)], labels=["muscle 'a'", "muscle 'b'"])
    with pytest.raises(cafaxc.ParameterError, match="loop simulate"):
        cafaxc.simulate_members("huxley", [(human, None, None)])
    with pytest.raises(cafaxc.ParameterError, match="not a mix"):
        cafaxc.simulate_members("cafaxc", [(human, None, None), (human, None, cafaxc.Segment())])


def test_members_on_table_inputs_equal_serial_simulate(human):
    """Members whose excitations and paths come from `Sampled.many` / `LengthTrajectory.many` (one breaks array, the
    coefficients rows of one table: the inputs are stacked without copies, u and l_MT tabulated together, the forces
    in one parallel call) equal `simulate` on inputs built one by one from tuples (each its own spline), bitwise."""
    rng = np.random.default_rng(7)
    t = np.concatenate([[0.0], np.sort(rng.uniform(0.0, 0.1, 40)), [0.1]])
    u = rng.uniform(0.0, 1.0, (t.size, 3))
    lengths = human.l_mt0 + 0.06 + 0.01 * np.sin(np.outer(t * 40.0, [1.0, 2.0, 3.0]))
    for kind in ("linear", "cubic"):
        excitations = cafaxc.Sampled.many(t, u, kind=kind)
        paths = cafaxc.LengthTrajectory.many(t, lengths)
        members = [(human, e, m) for e, m in zip(excitations, paths)]
        runs = cafaxc.simulate_members("cafaxc", members, t_out=t)
        for i, member in enumerate(runs):
            single = cafaxc.simulate("cafaxc", human, cafaxc.Sampled(tuple(t), tuple(u[:, i]), kind=kind),
                                     cafaxc.LengthTrajectory(tuple(t), tuple(lengths[:, i])), t_out=t)
            _assert_same_run(member, single)


@pytest.mark.parametrize("mtu", [None, "segment"])
def test_members_record_a_failed_member(human, mtu):
    """A step budget exactly what the 2 ms member needs: the member with a 1 µs activation transient runs out of
    steps. Its states and forces (filled by the integration entry only for members that succeed) are NaN, as is a
    moving segment's l_MT; a prescribed path's l_MT and the excitation stay tabulated; the other member is its
    `simulate`."""
    path = cafaxc.Segment() if mtu else None
    need = cafaxc.simulate("cafaxc", human, cafaxc.Step(), path).stats["steps"]
    members = [(human, cafaxc.Step(), path), (human.replace(tau_act=1e-6), cafaxc.Step(), path)]
    good, bad = cafaxc.simulate_members("cafaxc", members, max_steps=need, failures="record")
    _assert_same_run(good, cafaxc.simulate("cafaxc", human, cafaxc.Step(), path, max_steps=need))
    assert bad.stats["status"] == 3 and "too many steps" in bad.stats["failure"]
    for values in (bad.F_se, bad.F_pe, bad.F_ce, *bad.states.values()):
        assert np.all(np.isnan(values))
    assert np.all(np.isnan(bad.l_mt)) if mtu else np.array_equal(bad.l_mt, good.l_mt)
    assert np.array_equal(bad.u, good.u)
    with pytest.raises(cafaxc.IntegrationError, match="member 1 of model 'cafaxc' failed"):
        cafaxc.simulate_members("cafaxc", members, max_steps=need)


@pytest.mark.parametrize("mtu", [None, "segment"])
def test_batch_records_a_failed_member(human, mtu):
    """simulate_batch fills forces (and a moving segment's l_MT) in the integration entry, for members that succeed:
    a member that runs out of steps has NaN states and forces (F_pe too, which from NaN states was 0) and, on a
    moving segment, NaN l_MT; a prescribed path's l_MT stays tabulated; the other member is its `simulate`."""
    path = cafaxc.Segment() if mtu else None
    need = cafaxc.simulate("cafaxc", human, cafaxc.Step(), path).stats["steps"]
    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.Step(), path, vary={"tau_act": [human.tau_act, 1e-6]},
                                  max_steps=need, failures="record")
    _assert_same_run(batch[0], cafaxc.simulate("cafaxc", human, cafaxc.Step(), path, max_steps=need))
    assert list(batch.stats["status"]) == [0, 3]
    bad = batch[1]
    for values in (bad.F_se, bad.F_pe, bad.F_ce, *bad.states.values()):
        assert np.all(np.isnan(values))
    assert np.all(np.isnan(bad.l_mt)) if mtu else np.array_equal(bad.l_mt, batch[0].l_mt)


class _TablePieces:
    """An excitation object whose pieces are (a slice of) one row of a shared coefficient table."""

    def __init__(self, breaks, coefficients):
        self.breaks, self.coefficients = breaks, coefficients

    def piecewise(self, t_end):
        return Piecewise(self.breaks, self.coefficients, tuple(float(b) for b in self.breaks[1:]))


def test_members_whose_pieces_are_rows_of_one_table_but_not_all_whole_rows(human):
    # member 1's pieces are the first two of row 1: the rows are consecutive in memory but not of one length, so
    # they must be stacked by copy (taken as the table itself, member 2 ran on the tail of row 1: F_se off by kN)
    table = np.zeros((3, 4, 4))
    table[:, :, 0] = [(0.2, 0.6, 0.3, 0.8), (0.5, 0.9, 0.1, 0.4), (1.0, 0.3, 0.7, 0.2)]
    breaks = np.array([0.0, 0.05, 0.1, 0.15])
    members = [(human, _TablePieces(breaks, table[0]), None), (human, _TablePieces(breaks[:2], table[1][:2]), None),
               (human, _TablePieces(breaks, table[2]), None)]
    runs = cafaxc.simulate_members("cafaxc", members, duration=0.2)
    for (params, excitation, mtu), run in zip(members, runs):
        serial = cafaxc.simulate("cafaxc", params, excitation, mtu, duration=0.2)
        assert np.array_equal(run.u, serial.u) and np.array_equal(run.F_se, serial.F_se)


def test_members_on_pieces_read_from_a_buffer(human):
    # an array over a bytes buffer has the bytes as its base, not an array (was an AttributeError on .flags)
    coefficients = np.frombuffer(np.array([[0.4, 0.0, 0.0, 0.0]]).tobytes()).reshape(1, 4)
    breaks = np.frombuffer(np.zeros(1).tobytes())
    run, = cafaxc.simulate_members("cafaxc", [(human, _TablePieces(breaks, coefficients), None)], duration=0.1)
    serial = cafaxc.simulate("cafaxc", human, cafaxc.Constant(0.4), duration=0.1)
    assert np.array_equal(run.F_se, serial.F_se)


@pytest.mark.parametrize("mtu", [None, "segment"])
def test_batch_into_an_earlier_batch_is_the_fresh_batch(human, mtu):
    """``out=``: a batch written into an earlier batch's arrays (a different one, with a failed member whose NaN
    rows must be overwritten) equals a fresh batch bitwise, in the earlier batch's memory; a member that fails in
    the second call leaves NaN rows there too."""
    path = cafaxc.Segment() if mtu else None
    need = 200  # steps: ~100 for a twitch, ~1750 with a 1 µs activation time constant
    first = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), path, vary={"tau_act": [1e-6, 0.004, 0.02]},
                                  max_steps=need, failures="record")
    assert list(first.stats["status"]) == [3, 0, 0]
    vary = {"tau_act": [0.02, human.tau_act, 1e-6], "tau_deact": [0.03, human.tau_deact, 0.1]}
    fresh = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), path, vary=vary, max_steps=need, failures="record")
    assert list(fresh.stats["status"]) == [0, 0, 3]
    into = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), path, vary=vary, max_steps=need, failures="record",
                                 out=first)
    for name in (*fresh.states, "F_se", "F_pe", "F_ce"):
        assert np.array_equal(into[name], fresh[name], equal_nan=True), name
        assert np.shares_memory(into[name], first[name]), name
    assert np.array_equal(into.l_mt, fresh.l_mt, equal_nan=True) and np.shares_memory(into.l_mt, first.l_mt)
    assert np.all(np.isnan(into.states["Q1"][2])) and not np.any(np.isnan(into.states["Q1"][0]))


def test_batch_into_a_batch_of_another_shape_is_refused(human):
    first = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06]}, duration=0.1)
    with pytest.raises(cafaxc.ParameterError, match=r"'out' holds 2 members of model 'cafaxc' at 101 output times; "
                                                    r"expected 3 members of model 'cafaxc' at the 101 output times"):
        cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06, 0.1]}, duration=0.1,
                              out=first)
    with pytest.raises(cafaxc.ParameterError, match="expected 2 members of model 'hill'"):
        cafaxc.simulate_batch("hill", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06]}, duration=0.1, out=first)
    with pytest.raises(cafaxc.ParameterError, match="expected 2 members of model 'cafaxc' at the 201 output times"):
        cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06]}, duration=0.2, out=first)
    with pytest.raises(cafaxc.ParameterError, match="'out' must be a BatchResult returned by simulate_batch, got "
                                                    "Result"):
        cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06]}, duration=0.1,
                              out=first[0])


def test_a_pickled_batch_keeps_its_values_but_not_its_tables(human):
    """A batch pickled and loaded again (a Dask worker's result) has every value; it is not an ``out=`` target."""
    import pickle

    batch = cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06]}, duration=0.1)
    loaded = pickle.loads(pickle.dumps(batch))
    for name in (*batch.states, "F_se", "F_pe", "F_ce", "l_mt"):
        assert np.array_equal(loaded[name] if name != "l_mt" else loaded.l_mt,
                              batch[name] if name != "l_mt" else batch.l_mt), name
    assert loaded.tables is None and batch.tables is not None
    with pytest.raises(cafaxc.ParameterError, match=r"'out' is a BatchResult without the tables of its run \(a "
                                                    r"pickled copy, or built by hand\)"):
        cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary={"tau_fac": [0.03, 0.06]}, duration=0.1,
                              out=loaded)
