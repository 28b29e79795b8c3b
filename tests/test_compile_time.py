"""What keeps a cold first call short without changing what is compiled: the ops builtins' call typing asked of
numba once per argument types, and Python's cyclic collector paused while numba compiles."""
import gc
import math

import numba
import pytest
from numba.core import event
from numba.core.typing.context import BaseContext

import cafaxc.engines.kernels  # noqa: F401 (registers the collector pause)
from cafaxc import ops


def test_an_ops_builtin_is_typed_once_per_argument_types(monkeypatch):
    """Three uses of `ops.exp` on float64 in one function: numba's typing of math.exp asked once (typing and lowering
    of all three uses share it; without the memo, nine times), and the value is math.exp's."""
    monkeypatch.setattr(ops, "_CALL_TYPES", {})
    asked = []
    original = BaseContext.resolve_function_type

    def counting(self, fn, args, kws):
        asked.append(getattr(fn, "typing_key", fn))
        return original(self, fn, args, kws)

    monkeypatch.setattr(BaseContext, "resolve_function_type", counting)

    @numba.njit
    def three(x):
        return ops.exp(x) + ops.exp(2.0 * x) + ops.exp(x * x)

    assert three(0.5) == pytest.approx(math.exp(0.5) + math.exp(1.0) + math.exp(0.25), rel=1e-15)
    assert asked.count(math.exp) == 1


def test_the_collector_is_paused_while_numba_compiles():
    """During a compilation the collector is off; after it, it is on again, or still off if it was off before."""
    seen = []

    class Probe(event.Listener):  # registered after cafaxc's listener, so it sees its effect at the start
        def on_start(self, ev):
            seen.append(gc.isenabled())

        def on_end(self, ev):
            pass

    probe = Probe()
    event.register("numba:compile", probe)
    try:
        @numba.njit
        def add_one(x):
            return x + 1.0

        assert gc.isenabled()
        assert add_one(1.0) == 2.0
        assert seen == [False] and gc.isenabled()

        @numba.njit
        def add_two(x):
            return x + 2.0

        gc.disable()
        try:
            assert add_two(1.0) == 3.0
            assert seen == [False, False] and not gc.isenabled()
        finally:
            gc.enable()
    finally:
        event.unregister("numba:compile", probe)
