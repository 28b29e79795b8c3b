"""Loading the generated kernels: the committed modules of the built-in models, and user models' modules.

A built-in model (the object registered in `cafaxc.MODELS` under its name) runs the module committed in
`cafaxc.engines.generated` (`builtin_module`); before its first use the hashes in its ``SOURCES`` are compared with
the files as they are, and a difference is one sentence naming the file and the command that regenerates the
kernels. A user model's module is written by the same writer (`cafaxc.engines.codegen.module_text`) into the
user's kernel folder (`kernel_folder`) and loaded from there (`load_module`; `cafaxc.engines.compiled` names it
by the code key of the model's functions), so that numba's per-file cache holds it and tracebacks point at a file
one can read.
"""
from __future__ import annotations

import gc
import hashlib
import importlib
import importlib.util
import linecache
import os
import sys
import types
from dataclasses import dataclass
from pathlib import Path

from numba.core import event
from numba.core.caching import FunctionCache

from ..validation import ParameterError
from .disk_cache import _HealingCache, healing_cache

PACKAGE = Path(__file__).resolve().parents[1]  # src/cafaxc
COMMAND = "python -m cafaxc.engines.generate"
_CHECKED = set()  # committed modules whose sources were checked in this process


@dataclass(frozen=True)
class Kernel:
    """One compiled entry of a module: its name in the module, the plain function flattened into it, whether numba
    compiles it with ``parallel=True``, and the registered callees it keeps as calls (`cafaxc.engines.flatten`)."""

    name: str
    fn: types.FunctionType
    parallel: bool = False
    keep: tuple = ()


class StaleKernels(ParameterError):
    """A committed kernel module older than a source file it was generated from."""


def file_hash(path):
    """16 hex digits of the SHA-256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def check_sources(module, root=PACKAGE):
    """Raise `StaleKernels` (one sentence) if a file ``module`` was generated from differs from its recorded hash
    (the files under ``root``: the package's folder)."""
    for relative, digest in module.SOURCES.items():
        path = Path(root) / relative
        if not path.is_file() or file_hash(path) != digest:
            raise StaleKernels(f"the compiled kernels {Path(module.__file__).name} are stale: src/cafaxc/{relative} "
                               f"changed since they were generated; run `{COMMAND}`")


def builtin_module(name):
    """The committed module ``cafaxc.engines.generated.<name>``, its sources checked (once per process)."""
    module = importlib.import_module(f"{__package__}.generated.{name}")
    if name not in _CHECKED:
        check_sources(module)
        _CHECKED.add(name)
    return module


def compiled_function(module, name):
    """The compiled function ``name`` of a kernel module, its numba cache made to heal (`healing_cache`)."""
    dispatcher = getattr(module, name)
    if isinstance(dispatcher._cache, FunctionCache) and not isinstance(dispatcher._cache, _HealingCache):
        healing_cache(dispatcher)
    return dispatcher


class _CollectorPaused(event.Listener):
    """Python's cyclic garbage collector paused while numba compiles (the outermost ``numba:compile`` event, which
    numba emits holding its compiler lock) and resumed after it, if it ran before: numba builds and drops many
    objects per compiled function, and the collections they set off walk every object of the process (numba's,
    SciPy's, the caller's), a tenth of a cold first call (benchmarks/bench_first_call.py). A compilation's cycles
    are collected after it, as before."""

    def __init__(self):
        self.depth = 0
        self.resume = False

    def on_start(self, ev):
        if self.depth == 0:
            self.resume = gc.isenabled()
            gc.disable()
        self.depth += 1

    def on_end(self, ev):
        self.depth -= 1
        if self.depth == 0 and self.resume:
            gc.enable()


event.register("numba:compile", _CollectorPaused())


class SharedKernel:
    """A function of the committed module ``shared`` (no model owns it), looked up at its first call."""

    def __init__(self, name):
        self.name = name
        self._fn = None

    def __call__(self, *args):
        if self._fn is None:
            self._fn = compiled_function(builtin_module("shared"), self.name)
        return self._fn(*args)


def kernel_folder():
    """Where user models' kernel modules are written: ``kernels`` in numba's cache folder (``NUMBA_CACHE_DIR``) if
    one is set, else in ``CAFAXC_CACHE`` (default ``~/.cache/cafaxc``)."""
    import numba

    root = numba.config.CACHE_DIR or os.environ.get("CAFAXC_CACHE") or Path.home() / ".cache" / "cafaxc"
    return Path(root) / "kernels"


def load_module(name, text, bound, path=None):
    """The module ``name`` executed from ``text`` (a generated kernel module) with the values ``bound`` bound in it
    first: written to ``path`` (unless that file already holds ``text``) and imported from there, so that numba's
    per-file cache holds its entries; in memory (registered with `linecache` for tracebacks) if ``path`` is None.
    Raises OSError if ``path`` cannot be written."""
    module = type(sys)(name)
    module.__dict__.update(bound)
    if path is None:
        filename = f"<generated kernels {name}>"
        linecache.cache[filename] = (len(text), None, text.splitlines(True), filename)
        exec(compile(text, filename, "exec"), module.__dict__)
        return module
    _write_if_changed(path, text)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    module.__dict__.update(bound)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def _write_if_changed(path, text):
    from ..files import atomic_write

    try:
        if path.read_text(encoding="utf-8") == text:
            return
    except OSError:
        pass
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, text)
