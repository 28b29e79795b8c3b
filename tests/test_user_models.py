"""User-built models: compiled code keyed on the model's functions, never its name; own activation integrated as written.

Each numba result is checked against the SciPy engine on the same (plain-Python) right-hand side, an independent
integrator (DOP853) that calls the user's function directly.
"""
import dataclasses
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import cafaxc
from cafaxc.models import Model
from cafaxc.models.catalog import _CX_C, _CX_L, _CX_Q0, _CX_Q1, _CX_Q2, _CX_R, _HILL_A, _HILL_L
from cafaxc.models.stages import activation_stage, dm_contraction, facilitation_stage, hill_contraction
from cafaxc.ops import register_jitable

CAFAXC = cafaxc.MODELS["cafaxc"]
TIGHT = dict(rtol=1e-10, atol=1e-12)


@register_jitable
def slow_facilitation_rhs(x, p, u, l_mt, v_mt):
    """CaFaXC with facilitation four times slower (its calcium state still `activation_stage`)."""
    c, r, q0, q1, q2, l_m = x[_CX_C], x[_CX_R], x[_CX_Q0], x[_CX_Q1], x[_CX_Q2], x[_CX_L]
    dq0, dq1, dq2, dl = dm_contraction(r, q0, q1, q2, l_m, l_mt, v_mt, p)
    return (activation_stage(u, c, p), 0.25 * facilitation_stage(c, r, p), dq0, dq1, dq2, dl)


@register_jitable
def slow_calcium_rhs(x, p, u, l_mt, v_mt):
    """CaFaXC whose calcium rises and falls at half the rate of `activation_stage` (not the built-in relaxation)."""
    c, r, q0, q1, q2, l_m = x[_CX_C], x[_CX_R], x[_CX_Q0], x[_CX_Q1], x[_CX_Q2], x[_CX_L]
    dq0, dq1, dq2, dl = dm_contraction(r, q0, q1, q2, l_m, l_mt, v_mt, p)
    return (0.5 * activation_stage(u, c, p), facilitation_stage(c, r, p), dq0, dq1, dq2, dl)


def _both_engines(model, excitation):
    kw = dict(excitation=excitation, duration=0.1)
    numba_run = cafaxc.simulate(model, "human-quadriceps", **kw, **TIGHT)
    scipy_run = cafaxc.simulate(model, "human-quadriceps", engine="scipy", rtol=1e-11, atol=1e-13, **kw)
    return numba_run, scipy_run


def _assert_same_forces(numba_run, scipy_run):
    assert np.max(np.abs(numba_run.F_se - scipy_run.F_se)) <= 1e-6 * np.max(scipy_run.F_se)


@pytest.mark.parametrize("rhs", [slow_facilitation_rhs, slow_calcium_rhs])
def test_a_model_reusing_a_builtin_name_runs_its_own_code(rhs):
    """``dataclasses.replace(MODELS["cafaxc"], rhs=...)`` ran the built-in's compiled code once either had been
    compiled under the name "cafaxc" (1386 N for every such model); now each runs its own right-hand side, and the
    built-in after it is unchanged."""
    builtin_before = cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.1)
    user = dataclasses.replace(CAFAXC, rhs=rhs)
    numba_run, scipy_run = _both_engines(user, cafaxc.Pulse())
    _assert_same_forces(numba_run, scipy_run)
    assert abs(numba_run.F_se.max() - builtin_before.F_se.max()) > 1e-2 * builtin_before.F_se.max()
    builtin_after = cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.1)
    assert np.array_equal(builtin_after.F_se, builtin_before.F_se)


def test_own_activation_dynamics_are_integrated_as_written():
    """The numba engine took any model's first activation state in closed form (the built-in relaxation): a calcium
    at half the rate was ignored (numba 1386 N, SciPy 1361 N). A right-hand side not declared by
    `uses_activation_stage` is integrated as written."""
    user = Model("own calcium", "CaFaXC with half-rate calcium", CAFAXC.state_names, CAFAXC.state_units,
                        slow_calcium_rhs, CAFAXC.forces, CAFAXC.q1_max, activation_states=CAFAXC.activation_states)
    numba_run, scipy_run = _both_engines(user, cafaxc.Step())
    _assert_same_forces(numba_run, scipy_run)
    for state in ("c", "r"):
        assert np.max(np.abs(numba_run[state] - scipy_run[state])) <= 1e-7, state
    assert not user.closed_form_activation


def test_a_new_model_on_the_builtin_functions_is_the_builtin_bitwise():
    """A `Model` built anew from the built-in's functions has the built-in's code key: the same closed form, the same
    compiled entries and the same bits, whatever its name."""
    from cafaxc.engines.compiled import model_key

    copy = Model("my cafaxc", "a copy", CAFAXC.state_names, CAFAXC.state_units, CAFAXC.rhs, CAFAXC.forces,
                        CAFAXC.q1_max, activation_states=CAFAXC.activation_states)
    assert copy.closed_form_activation and model_key(copy) == model_key(CAFAXC)
    assert model_key(dataclasses.replace(CAFAXC, rhs=slow_calcium_rhs)) != model_key(CAFAXC)
    for excitation in (cafaxc.Step(), cafaxc.Pulse()):
        builtin = cafaxc.simulate("cafaxc", "human-quadriceps", excitation, duration=0.1)
        assert np.array_equal(cafaxc.simulate(copy, "human-quadriceps", excitation, duration=0.1).F_se, builtin.F_se)


USER_MODEL = '''
import sys
import numpy as np
import cafaxc
from cafaxc.models import Model
from cafaxc.models.catalog import _HILL_A, _HILL_L
from cafaxc.models.stages import activation_stage, hill_contraction
from cafaxc.ops import register_jitable

SCALE = float(sys.argv[1])  # this process's model: the fibre velocity scaled by SCALE


@register_jitable
def rhs(x, p, u, l_mt, v_mt):
    a, l_m = x[_HILL_A], x[_HILL_L]
    return (activation_stage(u, a, p), SCALE * hill_contraction(a, l_m, l_mt, p))


hill = cafaxc.MODELS["hill"]
model = Model("mine", "a user model", hill.state_names, hill.state_units, rhs, hill.forces, hill.q1_max)
kw = dict(excitation=cafaxc.Pulse(), duration=0.1)
numba_run = cafaxc.simulate(model, "human-quadriceps", rtol=1e-10, atol=1e-12, **kw)
scipy_run = cafaxc.simulate(model, "human-quadriceps", engine="scipy", rtol=1e-11, atol=1e-13, **kw)
np.savez(sys.argv[2], numba=numba_run.F_se, scipy=scipy_run.F_se)
'''


def test_two_same_named_user_models_in_two_processes_sharing_one_cache(tmp_path):
    """Two processes, one numba cache, two different models both called "mine": the second loaded the first's
    compiled code from the cache (entries were named by the model). Each now equals its own SciPy run."""
    script = tmp_path / "user_model.py"
    script.write_text(textwrap.dedent(USER_MODEL))  # a file: the flattening reads the right-hand side's source
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    runs = {}
    for scale in ("1.0", "0.5", "1.0"):  # the third loads the first's entries from the cache
        out = tmp_path / f"run{len(runs)}.npz"
        subprocess.run([sys.executable, str(script), scale, str(out)], env=env, check=True, timeout=900)
        with np.load(out) as data:
            runs[len(runs)] = (data["numba"], data["scipy"])
    for numba_forces, scipy_forces in runs.values():
        assert np.max(np.abs(numba_forces - scipy_forces)) <= 1e-6 * np.max(scipy_forces)
    assert abs(runs[0][0].max() - runs[1][0].max()) > 1e-2 * runs[0][0].max()  # the two models differ
    assert np.array_equal(runs[0][0], runs[2][0])
    assert any((tmp_path / "cache").rglob("*.nbi"))


def plain_hill_rhs(x, p, u, l_mt, v_mt):
    """The Hill model's right-hand side as a plain Python function (not registered for compiled code)."""
    a, l_m = x[_HILL_A], x[_HILL_L]
    return (activation_stage(u, a, p), hill_contraction(a, l_m, l_mt, p))


def test_a_plain_python_right_hand_side_is_refused_by_numba_and_runs_on_scipy():
    """numba failed with a page of typing errors; now one sentence before any compilation. SciPy runs the plain
    function as it is, bit for bit as the built-in's (the same operations in Python)."""
    hill = cafaxc.MODELS["hill"]
    user = dataclasses.replace(hill, rhs=plain_hill_rhs)
    with pytest.raises(cafaxc.ParameterError, match=r"rhs function 'plain_hill_rhs' is not compilable; decorate it "
                                                     r"with cafaxc\.ops\.register_jitable .* engine='scipy'"):
        cafaxc.simulate(user, "human-quadriceps", cafaxc.Pulse(), duration=0.05)
    plain = cafaxc.simulate(user, "human-quadriceps", cafaxc.Pulse(), duration=0.05, engine="scipy")
    builtin = cafaxc.simulate("hill", "human-quadriceps", cafaxc.Pulse(), duration=0.05, engine="scipy")
    assert np.array_equal(plain.F_se, builtin.F_se)


def test_a_right_hand_side_without_readable_source_is_one_sentence():
    """A right-hand side made by ``exec`` (or ``python -c``) has no source to generate its kernel from: a
    `ParameterError` naming the model and the function, not the generator's internal exception."""
    namespace = {}
    exec(textwrap.dedent("""
        from cafaxc.ops import register_jitable
        from cafaxc.models.stages import activation_stage, dm_contraction, facilitation_stage

        @register_jitable
        def rhs(x, p, u, l_mt, v_mt):
            dq0, dq1, dq2, dl = dm_contraction(x[1], x[2], x[3], x[4], x[5], l_mt, v_mt, p)
            return (activation_stage(u, x[0], p), facilitation_stage(x[0], x[1], p), dq0, dq1, dq2, dl)
    """), namespace)
    user = dataclasses.replace(CAFAXC, rhs=namespace["rhs"])
    with pytest.raises(cafaxc.ParameterError, match=r"^model 'cafaxc' cannot be compiled: rhs .*source"):
        cafaxc.simulate(user, "human-quadriceps", cafaxc.Pulse(), duration=0.01)
