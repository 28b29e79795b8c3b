"""Backend-neutral scalar math used by every equation (docs/design.md §2: equations written once).

Each function works on Python floats, inside numba-compiled code (through ``overload``) and on
CasADi symbols (``SX``/``MX``/``DM``), so one definition of an equation serves the simulation engine
and the optimal-control engine.
"""
import math
import operator
import weakref

import numpy as np
from numba import types
from numba.extending import lower_builtin, overload, type_callable
from numba.extending import register_jitable as _numba_register_jitable

# numba's own array allocation and array struct (no public API lowers an array in place): `empty` and `borrowed`
# below use these four internals of numba.np.arrayobj and numba.core.imputils, so pyproject.toml bounds numba
# above by the newest release the suite was run against (tests/test_ops.py checks it).
from numba.core.imputils import impl_ret_new_ref
from numba.np.arrayobj import _empty_nd_impl, _parse_shape, populate_array

try:  # CasADi is a declared dependency; keep the float path usable without it.
    import casadi as _ca

    _SYMBOLIC = (_ca.SX, _ca.MX, _ca.DM)
except ImportError:  # pragma: no cover
    _ca = None
    _SYMBOLIC = ()

# Compiled functions are only ever called from other compiled code, never through a C function pointer: numba
# would otherwise build (and optimise, and JIT) a C wrapper for each one (a cold first call's cost:
# benchmarks/bench_first_call.py).
_JIT_OPTIONS = {"no_cfunc_wrapper": True}


_REGISTERED = weakref.WeakSet()


def register_jitable(fn):
    """``fn`` made callable from numba-compiled code (inlined by the caller) and returned unchanged for Python.

    numba's ``register_jitable`` without the C-callable wrapper; every compiled function of the package is
    registered through this one (`is_registered` tells; `cafaxc.engines.flatten` inlines such functions).
    """
    _REGISTERED.add(fn)
    return _numba_register_jitable(**_JIT_OPTIONS)(fn)


def register_implementation(fn, implementation):
    """Register ``fn`` for compiled code with its code given by ``implementation(*argument types)`` (a function of
    ``fn``'s signature), asked for when numba first types a call to ``fn``; ``fn`` is returned unchanged."""
    _REGISTERED.add(fn)
    overload(fn, jit_options=_JIT_OPTIONS, strict=False)(implementation)
    return fn


def is_registered(fn):
    """True if ``fn`` was registered by `register_jitable`."""
    try:
        return fn in _REGISTERED
    except TypeError:  # not weak-referenceable (an int, a tuple ...)
        return False


_ERFCX_SWITCH = 20.0  # above this erfcx uses its asymptotic series (exp(z^2) would overflow at ~26.6)


def _symbolic(*xs):
    return any(isinstance(x, _SYMBOLIC) for x in xs)


def exp(x):
    return _ca.exp(x) if _symbolic(x) else math.exp(x)


def log(x):
    return _ca.log(x) if _symbolic(x) else math.log(x)


def sqrt(x):
    return _ca.sqrt(x) if _symbolic(x) else math.sqrt(x)


def sin(x):
    return _ca.sin(x) if _symbolic(x) else math.sin(x)


def cos(x):
    return _ca.cos(x) if _symbolic(x) else math.cos(x)


def tanh(x):
    return _ca.tanh(x) if _symbolic(x) else math.tanh(x)


def erf(x):
    return _ca.erf(x) if _symbolic(x) else math.erf(x)


def fabs(x):
    return _ca.fabs(x) if _symbolic(x) else abs(x)


def fmax(a, b):
    return _ca.fmax(a, b) if _symbolic(a, b) else (a if a > b else b)


def fmin(a, b):
    return _ca.fmin(a, b) if _symbolic(a, b) else (a if a < b else b)


def where(cond, a, b):
    """``a`` where ``cond`` holds, else ``b`` (CasADi ``if_else`` on symbols)."""
    if _symbolic(cond, a, b):
        return _ca.if_else(cond, a, b)
    return a if cond else b


@register_jitable
def is_set(flag):
    """Whether the option flag ``flag`` (a slot of the parameter vector: 1.0 set, 0.0 not) is set: ``flag > 0.5``.

    The one reading of every option switch (`cafaxc.models.layout`, docs/design.md §8): a bool in Python and in
    compiled code, a 0/1 expression on a CasADi symbol (for `where`), so one compiled kernel serves every option.
    """
    return flag > 0.5


@register_jitable
def _erfcx_asymptotic(z):
    z2 = 2.0 * z * z
    return (1.0 - 1.0 / z2 + 3.0 / z2**2 - 15.0 / z2**3 + 105.0 / z2**4 - 945.0 / z2**5) / (
        z * 1.7724538509055159
    )


def erfcx(z):
    """Scaled complementary error function exp(z^2) erfc(z) for z >= 0, overflow-free."""
    if _symbolic(z):
        zs = _ca.fmin(z, _ERFCX_SWITCH)
        za = _ca.fmax(z, _ERFCX_SWITCH)
        return _ca.if_else(z < _ERFCX_SWITCH, _ca.exp(zs * zs) * (1 - _ca.erf(zs)), _erfcx_asymptotic(za))
    if z < _ERFCX_SWITCH:
        return math.exp(z * z) * math.erfc(z)
    return _erfcx_asymptotic(z)


# ---- numba implementations -------------------------------------------------------------------

# exp … fabs, fmax, fmin and where are typed and lowered as numba builtins (numba's own implementation of the math
# function, a compare-and-select), not as ``overload`` functions: an overload is a compiled function of its own for
# every argument type, which a cold first call compiles (benchmarks/bench_first_call.py).

_CALL_TYPES = {}  # (typing context, fn, argument types) -> (fn's numba type, the call's signature)


def _call_type(typing, fn, argtys):
    """numba's type of ``fn`` and its signature for a call with argument types ``argtys`` in the typing context
    ``typing``, asked of numba once per argument types: numba's typing of a call tries every template registered for
    ``fn``, which typing and lowering the same ``exp``, ``max2`` or ``where`` at every use of it in a kernel would
    otherwise repeat (a cold first call's cost: benchmarks/bench_first_call.py)."""
    key = (typing, fn, tuple(argtys))
    known = _CALL_TYPES.get(key)
    if known is None:
        fnty = typing.resolve_value_type(fn)
        known = _CALL_TYPES[key] = (fnty, typing.resolve_function_type(fnty, tuple(argtys), {}))
    return known


def _lower_call(context, builder, fn, argtys, args):
    """numba's lowering of the call ``fn(*args)`` for argument types ``argtys``: (value, its type)."""
    fnty, sig = _call_type(context.typing_context, fn, argtys)
    args = [context.cast(builder, v, t, s) for v, t, s in zip(args, argtys, sig.args)]
    return context.get_function(fnty, sig)(builder, args), sig.return_type


def _builtin(fn, typer, lower, *argkinds):
    type_callable(fn)(lambda context: typer(context))
    lower_builtin(fn, *argkinds)(lower)


def _unary(fn, base):
    """``fn(x)`` in compiled code is ``base(x)`` (``math.exp``, ``abs``, …) for a scalar ``x``."""

    def typer(context):
        def typing(x):
            if isinstance(x, (types.Number, types.Boolean)):
                return _call_type(context, base, (x,))[1].return_type
            return None

        return typing

    def lower(context, builder, sig, args):
        value, ty = _lower_call(context, builder, base, sig.args, args)
        return context.cast(builder, value, ty, sig.return_type)

    _builtin(fn, typer, lower, types.Any)


def _scalar_pair_typer(context):
    """Typing of a builtin of two scalars (numbers or booleans): their unified type; anything else is not typed."""
    def typing(a, b):
        if all(isinstance(x, (types.Number, types.Boolean)) for x in (a, b)):
            return context.unify_pairs(a, b)
        return None

    return typing


def _select(fn, compare):
    """``fn(a, b)`` in compiled code is ``a if compare(a, b) else b`` for scalars ``a``, ``b``."""

    def lower(context, builder, sig, args):
        pick, ty = _lower_call(context, builder, compare, sig.args, args)
        pick = context.cast(builder, pick, ty, types.boolean)
        a, b = (context.cast(builder, v, t, sig.return_type) for v, t in zip(args, sig.args))
        return builder.select(pick, a, b)

    _builtin(fn, _scalar_pair_typer, lower, types.Any, types.Any)


for _fn, _base in ((exp, math.exp), (log, math.log), (sqrt, math.sqrt), (sin, math.sin), (cos, math.cos),
                   (tanh, math.tanh), (erf, math.erf), (fabs, abs)):
    _unary(_fn, _base)
_select(fmax, operator.gt)
_select(fmin, operator.lt)


def _where_typer(context):
    def typing(cond, a, b):
        if all(isinstance(x, (types.Number, types.Boolean)) for x in (cond, a, b)):
            return context.unify_pairs(a, b)
        return None

    return typing


def _where_lower(context, builder, sig, args):
    """``a if cond else b`` (the truth of a number as numba's ``bool``)."""
    cond_type, cond = sig.args[0], args[0]
    if cond_type != types.boolean:
        cond, cond_type = _lower_call(context, builder, bool, (cond_type,), (cond,))
    a, b = (context.cast(builder, v, t, sig.return_type) for v, t in zip(args[1:], sig.args[1:]))
    return builder.select(cond, a, b)


_builtin(where, _where_typer, _where_lower, types.Any, types.Any, types.Any)


@overload(erfcx, jit_options=_JIT_OPTIONS)
def _erfcx_nb(z):
    def impl(z):
        if z < _ERFCX_SWITCH:
            return math.exp(z * z) * math.erfc(z)
        return _erfcx_asymptotic(z)

    return impl


# ---- arrays without reference counting --------------------------------------------------------------------

def borrowed(a):
    """``a`` itself in Python; in compiled code the same array without its reference-count handle (meminfo).

    numba increments and decrements (atomically) the count of every array argument that stays alive across a call
    it cannot see through (any call may raise): a large part of a CaFaXC run went to the counts of the state and
    parameter arrays passed to the right-hand sides (benchmarks/bench_core.py). A borrowed array skips both; it must
    not outlive ``a``, and numba frees an array right after its last use: borrow only from an argument of the
    function (its caller holds it) or from an array still used later (the integrator borrows from a buffer whose
    row it returns), and never return a borrowed one.
    """
    return a


def _borrowed_typer(context):
    def typing(a):
        return a if isinstance(a, types.Array) else None

    return typing


def _borrowed_lower(context, builder, sig, args):
    """The array struct of ``a`` with its meminfo left out (a builtin: no function of its own to compile)."""
    source = context.make_array(sig.args[0])(context, builder, args[0])
    view = context.make_array(sig.return_type)(context, builder)
    populate_array(view, data=source.data, shape=source.shape, strides=source.strides, itemsize=source.itemsize,
                   meminfo=None)
    return view._getvalue()


_builtin(borrowed, _borrowed_typer, _borrowed_lower, types.Any)


# ---- builtins for numba's overloads of min, max, np.empty and x ** n --------------------------------------------------
# numba compiles its overloads of min/max and np.empty as functions of their own (one per signature, each compiled by
# a cold first call: benchmarks/bench_first_call.py), and x ** n (a float to an int) as a compiled loop; `cafaxc.engines.flatten` compiles min(a, b),
# max(a, b), np.empty(shape) and x ** <int constant> as these builtins, the same operations lowered in place.

def ipow(x, n):
    """``x ** n``; compiled, a float to an int constant is numba's unrolled product (its ``x ** n`` loop's operations)."""
    return x ** n


def _unrolled(x, n):
    return isinstance(x, types.Float) and isinstance(n, types.IntegerLiteral) and 0 <= n.literal_value <= 0x10000


def _ipow_typer(context):
    def typing(x, n):
        if isinstance(x, types.Float) and not isinstance(n, types.Literal):
            return None  # numba retries with the literal exponent
        if _unrolled(x, n):
            return x  # numba's float ** int is of the float's type
        return _call_type(context, operator.pow, (x, n))[1].return_type

    return typing


def _ipow_lower(context, builder, sig, args):
    """numba's float ** int (``int_power``: r = 1; per bit of n from the lowest: r *= x if set, x *= x) unrolled for
    the constant n; any other ``**`` as numba lowers it."""
    if not _unrolled(*sig.args):
        value, ty = _lower_call(context, builder, operator.pow, sig.args, args)
        return context.cast(builder, value, ty, sig.return_type)
    x = context.cast(builder, args[0], sig.args[0], sig.return_type)
    result = context.get_constant(sig.return_type, 1.0)
    n = sig.args[1].literal_value
    while n:
        if n & 1:
            result = builder.fmul(result, x)
        n >>= 1
        if n:
            x = builder.fmul(x, x)
    return result


_builtin(ipow, _ipow_typer, _ipow_lower, types.Any, types.Any)


def empty(shape):
    """``np.empty(shape)``: an uninitialised float64 array in C order of ``shape`` (an int or a tuple of ints)."""
    return np.empty(shape)


def _shape_ndim(shape):
    """Dimensions of an array of shape type ``shape`` (an integer or a tuple of integers), else None."""
    if isinstance(shape, types.Integer):
        return 1
    if isinstance(shape, (types.Tuple, types.UniTuple)) and all(isinstance(s, (types.Integer, types.IntEnumMember))
                                                               for s in shape):
        return len(shape)
    return None


def _empty_typer(context):
    def typing(shape):
        ndim = _shape_ndim(shape)
        return None if ndim is None else types.Array(types.float64, ndim, "C")

    return typing


def _empty_lower(context, builder, sig, args):
    """numba's own allocation of ``np.empty`` (shape checks, NRT allocation, C strides)."""
    shapes = _parse_shape(context, builder, sig.args[0], args[0])
    array = _empty_nd_impl(context, builder, sig.return_type, shapes)
    return impl_ret_new_ref(context, builder, sig.return_type, array._getvalue())


_builtin(empty, _empty_typer, _empty_lower, types.Any)


def min2(a, b):
    """``min(a, b)`` of two numbers (the first unless the second is smaller)."""
    return min(a, b)


def max2(a, b):
    """``max(a, b)`` of two numbers (the first unless the second is larger)."""
    return max(a, b)


def _minmax(compare):
    def lower(context, builder, sig, args):
        """``b if compare(b, a) else a`` in the unified type, as numba lowers ``min``/``max`` of two values (Python's
        rule: the first of equal or unordered values), inline instead of numba's overload as a function of its own."""
        ty = context.typing_context.unify_types(*sig.args)
        a, b = (context.cast(builder, v, t, ty) for v, t in zip(args, sig.args))
        pick, pick_ty = _lower_call(context, builder, compare, (ty, ty), (b, a))
        value = builder.select(context.cast(builder, pick, pick_ty, types.boolean), b, a)
        return context.cast(builder, value, ty, sig.return_type)

    return lower


_builtin(min2, _scalar_pair_typer, _minmax(operator.lt), types.Any, types.Any)
_builtin(max2, _scalar_pair_typer, _minmax(operator.gt), types.Any, types.Any)
