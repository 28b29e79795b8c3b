"""The kernel writer: compiled entries as the source of a plain module (used by `cafaxc.engines.generate`).

Each entry (a `cafaxc.engines.kernels.Kernel`: the integrator bound to a model's system, a batch loop, a forces
table, ...) is the function `cafaxc.engines.flatten` makes of it, written out as source: its globals become
imports (functions of `cafaxc.ops`, modules) and literals (numbers, tuples, arrays), the callees it keeps as calls
become functions of the same file (``register_jitable``), and the entries themselves are decorated with numba's
``njit`` with its disk cache on: numba compiles exactly what is in the file, and its own per-file cache is
correct. The module records the hash of every source file it was made from (``SOURCES``).
"""
from __future__ import annotations

import ast
import builtins
import copy
import importlib
import inspect
import re
import types
from pathlib import Path

import numpy as np

from ..ops import is_registered
from . import flatten as flatten_module
from .flatten import flatten
from .kernels import Kernel, file_hash  # noqa: F401 (Kernel: the spec it writes)

PACKAGE = Path(__file__).resolve().parents[1]  # src/cafaxc
COMMAND = "python -m cafaxc.engines.generate"
_HEX_SUFFIX = re.compile(r"_[0-9a-f]{16}$")  # the model key some callback names carry (one module per model)
_RESERVED = {"_np", "_numba", "_register_jitable", "SOURCES", "BOUND"}


class NotGeneratable(Exception):
    """A value an entry reaches that has no form as source (the generated module cannot hold it)."""


class _ModuleText:
    """The module being written: its imports, literals and functions, under names unique in the module."""

    def __init__(self, bind_unknown):
        self.bind_unknown = bind_unknown  # True: a value without source form is bound by the loader (user models)
        self.imports = {}  # name -> import statement
        self.literals = {}  # name -> literal text
        self.functions = []  # source text of each function, in the order made
        self.bound = {}  # name -> value the loader binds
        self.by_value = {}  # value key -> module name
        self.alive = []  # values whose ids key `by_value`
        self.taken = set(_RESERVED)
        self.files = set()  # source files the entries were made from

    # ---- names -------------------------------------------------------------------------------------------------

    def fresh(self, preferred, avoid=()):
        """A module name from ``preferred`` that no other value has and that is not in ``avoid``."""
        base = re.sub(r"\W", "_", _HEX_SUFFIX.sub("", preferred)) or "value"  # a model's name may hold any character
        if base[0].isdigit():
            base = "_" + base
        for k in range(10000):
            candidate = base if k == 0 else f"{base}_{k}"
            if candidate not in self.taken and candidate not in avoid and not hasattr(builtins, candidate):
                self.taken.add(candidate)
                return candidate
        raise NotGeneratable(f"no free name for {preferred!r}")

    def bind(self, value, preferred, avoid):
        """The module name holding ``value`` (made on first use): a literal, an import, a function or a bound value."""
        key = _value_key(value, preferred)
        name = self.by_value.get(key)
        if name is not None and name not in avoid:
            return name
        text = _literal(value)
        if text is not None:
            name = self.fresh(preferred, avoid)
            self.literals[name] = text
        elif isinstance(value, types.ModuleType):
            name = self.fresh(preferred, avoid)
            self.imports[name] = (f"import {value.__name__}" if name == value.__name__
                                  else f"import {value.__name__} as {name}")
        elif isinstance(value, types.FunctionType) and is_registered(value):
            fn, keep = _copied(value)
            name = self.fresh(fn.__name__, avoid)
            self.by_value[key] = name
            self.alive.append(value)
            self.function(fn, keep, name, "@_register_jitable")
            return name
        else:
            where = _import_path(value)
            name = self.fresh(preferred, avoid)
            if where is not None:
                module, qualname = where
                self.imports[name] = (f"from {module} import {qualname}" if qualname == name
                                      else f"from {module} import {qualname} as {name}")
                if isinstance(value, (types.FunctionType, type)):  # a function or a class (a named tuple)
                    self._note_file(value)
            elif self.bind_unknown:
                self.bound[name] = value
            else:
                raise NotGeneratable(f"{type(value).__qualname__} {value!r} has no form as source")
        self.by_value[key] = name
        self.alive.append(value)
        return name

    def _note_file(self, value):
        """Record the package file that defines ``value`` (a function, or a class the entries construct)."""
        filename = value.__code__.co_filename if isinstance(value, types.FunctionType) else inspect.getfile(value)
        path = Path(filename).resolve()
        if path.is_relative_to(PACKAGE):
            self.files.add(path)

    # ---- functions ---------------------------------------------------------------------------------------------

    def function(self, fn, keep, name, decorator):
        """Append `flatten` (fn, keep) under ``name``, its globals bound in the module."""
        flat = flatten(fn, keep)
        if getattr(flat, "__flat_module__", None) is None:
            raise NotGeneratable(f"{fn.__qualname__} (file {fn.__code__.co_filename}) cannot be flattened: its source "
                                 "is not available or it uses a construct the transform does not support")
        slot = len(self.functions)
        self.functions.append(None)  # its place, before the callees it makes
        node = copy.deepcopy(flat.__flat_module__.body[0])
        namespace = flat.__globals__
        for value in namespace.values():  # every function whose source was flattened into it (inlined or not)
            if isinstance(value, types.FunctionType) and is_registered(value):
                self._note_file(value)
        self._note_file(fn)
        local = _local_names(node)
        renames = {}
        for used in sorted({n.id for n in ast.walk(node) if isinstance(n, ast.Name)} - local):
            if used not in namespace:
                if not hasattr(builtins, used):
                    raise NotGeneratable(f"name {used!r} of {fn.__qualname__} is not defined")
                continue
            value = namespace[used]
            if hasattr(builtins, used) and getattr(builtins, used) is value:
                continue
            renames[used] = self.bind(value, used, local)
        for sub in ast.walk(node):
            if isinstance(sub, ast.Name) and sub.id in renames:
                sub.id = renames[sub.id]
        node.name = name
        node.decorator_list = [ast.parse(decorator.lstrip("@"), mode="eval").body]
        node.args.defaults = [ast.parse(_literal(v) or _fail(fn, v), mode="eval").body for v in fn.__defaults__ or ()]
        self.functions[slot] = ast.unparse(ast.fix_missing_locations(node))
        return name

    def text(self, title):
        """The module's source: header, imports, literals, functions."""
        lines = [f"# generated from the files in SOURCES below by {COMMAND} -- do not edit",
                 f'"""Compiled entries of {title}.\n\nThe equations, the integrator and the stage functions, '
                 "flattened (`cafaxc.engines.flatten`) at build time;\ndocs/design.md §8 says how to read them.\n"
                 '"""',
                 "import numpy as _np", "import numba as _numba", "from cafaxc.ops import register_jitable as "
                 "_register_jitable"]
        lines += sorted(self.imports.values())
        lines.append("")
        sources = {p.relative_to(PACKAGE).as_posix(): file_hash(p) for p in sorted(self.files)}
        lines.append("SOURCES = {  # SHA-256 (16 hex digits) of each file these kernels were generated from")
        lines += [f"    {path!r}: {digest!r}," for path, digest in sources.items()]
        lines.append("}")
        lines.append(f"BOUND = {tuple(sorted(self.bound))!r}  # names the loader binds (values without a source form)")
        lines += [f"{name} = {text}" for name, text in sorted(self.literals.items())]
        for function in self.functions:
            lines += ["", "", function]
        return "\n".join(lines) + "\n"


def _copied(value):
    """(function, keep) of a `cafaxc.engines.flatten.flat_copy` stand-in; (value, ()) for any other function."""
    for key, stand_in in flatten_module._COPIES.items():
        if stand_in is value:
            return key
    return value, ()


def _fail(fn, value):
    raise NotGeneratable(f"default {value!r} of {fn.__qualname__} has no form as source")


def _local_names(node):
    names = {a.arg for a in node.args.posonlyargs + node.args.args + node.args.kwonlyargs}
    names |= {a.arg for a in (node.args.vararg, node.args.kwarg) if a is not None}
    names |= {n.id for n in ast.walk(node) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)}
    return names


def _value_key(value, preferred):
    """Equal literals under one name share it (arrays by content; ``F_MAX`` and ``_HILL_A`` stay two names of 0);
    anything else is itself."""
    if isinstance(value, np.ndarray):
        return ("array", preferred, value.dtype.str, value.shape, value.tobytes())
    if _literal(value) is not None:
        return ("literal", preferred, type(value).__name__, _literal(value))
    return ("object", id(value))


def _float_text(v):
    if v != v:
        return "float('nan')"
    if v in (float("inf"), float("-inf")):
        return "float('inf')" if v > 0 else "-float('inf')"
    return repr(v)


def _literal(value):
    """Source text that evaluates to ``value`` bit for bit (numbers, tuples of them, NumPy arrays), or None."""
    if value is None or isinstance(value, (bool, int, str)):
        return repr(value)
    if isinstance(value, float):
        return _float_text(value)
    if isinstance(value, np.generic) and value.dtype.kind in "biuf":
        item = value.item()
        return f"_np.{value.dtype.name}({_float_text(item) if isinstance(item, float) else repr(item)})"
    if isinstance(value, tuple):
        items = [_literal(v) for v in value]
        if any(t is None for t in items):
            return None
        return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"
    if isinstance(value, np.ndarray) and value.dtype.kind in "biuf":
        def nested(a):
            if a.ndim == 0:
                item = a.item()
                return _float_text(item) if isinstance(item, float) else repr(item)
            return "[" + ", ".join(nested(row) for row in a) + "]"

        text = f"_np.array({nested(value)}, _np.{value.dtype.name})"
        return text if value.size else f"_np.empty({value.shape!r}, _np.{value.dtype.name})"
    return None


def _import_path(value):
    """(module, qualified name) under which ``value`` is importable as itself, or None."""
    module, qualname = getattr(value, "__module__", None), getattr(value, "__qualname__", None)
    if not module or not qualname or "<" in qualname or "." in qualname:
        return None
    try:
        found = getattr(importlib.import_module(module), qualname)
    except (ImportError, AttributeError):
        return None
    return (module, qualname) if found is value else None


def module_text(title, kernels, bind_unknown=False, cache=True):
    """(source text, bound values) of the module holding ``kernels`` (a sequence of `Kernel`).

    ``bind_unknown`` False (the committed modules): a value without a source form is a `NotGeneratable` error;
    True (user models): it is left to the loader, which binds it in the module before executing it. ``cache``:
    the entries' numba ``cache`` flag (False for a model whose code has no stable key).
    """
    module = _ModuleText(bind_unknown)
    module.files.update({PACKAGE / "engines" / "flatten.py", PACKAGE / "engines" / "codegen.py"})
    for kernel in kernels:
        decorator = f"@_numba.njit(cache={cache}, parallel={kernel.parallel}, nogil=True, error_model='numpy')"
        module.function(kernel.fn, kernel.keep, module.fresh(kernel.name), decorator)
    return module.text(title), dict(module.bound)
