"""Compiled entry points: the functions of the kernel modules, one module per model.

`entries`, `forces_entry`, `velocity_forces_entry`, `rest_entry` and `tabulate_entry` return numba dispatchers of
the model's kernel module (`model_module`): the committed module of a built-in (`cafaxc.engines.generated`), or a
user model's, generated at its first use (`user_module`) from `cafaxc.engines.kernel_specs`. docs/design.md §8.
"""
import threading
import warnings
from typing import NamedTuple

from ..ops import is_registered
from .kernel_specs import (  # noqa: F401 (re-exported: what the entries are, for the engines and tests)
    _driven, constant_on, eval_piece, model_kernels, model_key, piece_at, system_for, tabulate_each,
)
from .kernels import builtin_module, compiled_function, kernel_folder, load_module

from ..validation import ParameterError

_ENTRIES = {}  # (id(model), segment) -> (model, its Entries)


class Entries(NamedTuple):
    """The compiled entries of one model on one MTU kind (`entries`): numba dispatchers of its kernel module."""

    simulate: object  # (x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out) -> RunEnd
    batch: object  # parameter sets on one excitation, each member its own MTU coefficients
    evaluate: object  # (t, x, p, inp) -> the state derivative
    batch_each: object  # members with their own excitation, MTU path and restart times


def entries(model, segment):
    """`Entries` (simulate, batch, evaluate, batch_each) compiled for ``model``; ``segment`` selects the moving joint.

    The functions ``<kind>_prescribed`` or ``<kind>_segment`` of the model's kernel module (`model_module`: the
    committed module of a built-in, generated for a user model); numba compiles each at its first call.

    ``simulate`` writes into arrays its caller allocates (see `cafaxc.simulation.simulate`; ``inp`` a
    `cafaxc.engines.kernel_io.KernelInputs`, ``out`` a `RunTables`) and returns a `RunEnd`; ``evaluate`` returns
    the state derivative.

    ``batch`` runs parameter sets on one excitation (each member its own MTU coefficients); ``batch_each`` runs
    members with their own excitation, MTU path and restart times (stacked arrays with per-member offsets). Both
    fill each member's states (NaN if it fails) and each successful member's forces (and a moving segment's ℓ_MT)
    into the arrays their caller passes, and return a `BatchOutput`.
    """
    key = (id(model), segment)
    known = _ENTRIES.get(key)
    if known is None or known[0] is not model:
        _check_compilable(model, "rhs", "forces")
        module = _model_module(model)
        kind = "segment" if segment else "prescribed"
        known = _ENTRIES[key] = (model, Entries(*(compiled_function(module, f"{entry}_{kind}")
                                                  for entry in Entries._fields)))
    return known[1]


_MODULES = {}  # id(model) -> (model, its kernel module): the model is kept, so its id is never another object's


def _model_module(model):
    known = _MODULES.get(id(model))
    if known is None or known[0] is not model:
        known = _MODULES[id(model)] = (model, model_module(model))
    return known[1]


def model_module(model):
    """The kernel module of ``model``: the committed one of a built-in (the object registered under its name),
    else the user's (`user_module`)."""
    from ..models.catalog import MODELS
    from .generated import MODELS as COMMITTED

    if model.name in COMMITTED and MODELS.get(model.name) is model:
        return builtin_module(COMMITTED[model.name])
    return user_module(model)


_USER = {}  # model key -> its kernel module
_USER_LOCK = threading.Lock()


def user_module(model):
    """The kernel module of a user model: generated in this process by `cafaxc.engines.codegen.module_text` and
    written to `cafaxc.engines.kernels.kernel_folder` as ``user_<key>.py`` (`model_key`), unless that file
    already holds the same text; a model whose functions have no stable key (or a folder that cannot be written:
    one warning) is compiled from the text in memory and never cached."""
    from .codegen import NotGeneratable, module_text

    key, cacheable = model_key(model)
    with _USER_LOCK:
        if key not in _USER:
            name, title = f"_cafaxc_kernels_user_{key}", f"the user model {model.name!r}"
            try:
                text, bound = module_text(title, model_kernels(model), bind_unknown=True, cache=cacheable)
            except NotGeneratable as error:
                raise ParameterError(f"model {model.name!r} cannot be compiled: {error} (define its functions in a "
                                     "file or a notebook cell, where their source can be read)") from None
            try:
                _USER[key] = load_module(name, text, bound, kernel_folder() / f"user_{key}.py" if cacheable else None)
            except OSError as error:  # a read-only or full cache folder: compiled from the text, this process only
                warnings.warn(f"cannot write the kernel module '{kernel_folder() / f'user_{key}.py'}' "
                              f"({error.strerror or error}); compiling it for this process only", RuntimeWarning,
                              stacklevel=4)
                text, bound = module_text(title, model_kernels(model), bind_unknown=True, cache=False)
                _USER[key] = load_module(name, text, bound)
        return _USER[key]


def import_builtin_models():
    """Import the modules that register the built-in models beyond `cafaxc.models.catalog` (the OpenSim muscle
    classes and the own-curve models), so that `cafaxc.MODELS` lists every model the committed kernels cover."""
    from ..models import degroote, millard, own_curves, thelen  # noqa: F401 (registered on import)


def _check_compilable(model, *fields):
    """One sentence, before any compilation, if a function of ``model`` that compiled code calls is plain Python."""
    for field in fields:
        fn = getattr(model, field)
        if not is_registered(fn):
            raise ParameterError(f"model '{model.name}': its {field} function {getattr(fn, '__name__', fn)!r} is not "
                                 "compilable; decorate it with cafaxc.ops.register_jitable (and every function it "
                                 "calls)" + (", or run it with engine='scipy'" if field == "rhs" else ""))


def forces_entry(model):
    """Compiled (F_se, F_pe, F_ce) in N over an output table (n_t, 3), from its states, parameters and ℓ_MT (m).

    `simulate`'s entry and the batch entries fill their forces themselves; this serves the other engines.
    """
    _check_compilable(model, "forces")
    return compiled_function(_model_module(model), "forces_table")


def velocity_forces_entry(model):
    """Compiled (F_se, F_pe, F_ce) in N over an output table from its states, parameters, ℓ_MT (m) and v_MT (m/s),
    for a muscle class whose forces need the MTU velocity (`cafaxc.models.muscle_class.MuscleClass.velocity_forces`)."""
    return compiled_function(_model_module(model), "velocity_forces_table")


def rest_entry(model):
    """Compiled initial state of a muscle class with ``compiled_rest``: ``(p, l_mt, v_mt, u) -> x0`` (its units)."""
    return compiled_function(_model_module(model), "rest_state")


def tabulate_entry():
    """Compiled `tabulate_each` (``tabulate_each(breaks, coef, off, t, out)``)."""
    return compiled_function(builtin_module("shared"), "tabulate_each")
