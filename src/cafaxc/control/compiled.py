"""CasADi functions compiled to machine code: CasADi's C code generator, gcc, and an on-disk cache that heals.

`compiled` turns a `casadi.Function` into the same function loaded from a shared library (``casadi.external``). The
generated C performs the operations of CasADi's virtual machine in the same order, with the same C library
functions, and is compiled without ``-ffast-math`` or fused multiply–add contraction, so the compiled function's
outputs are the interpreted one's bit for bit (checked on every load, at a point the caller gives); only the time
per evaluation changes (the joint solve's Lagrangian Hessian, ~3.4× faster per evaluation: docs/guide/opensim.md).

The cache lives beside the project's compiled kernels (`cache_folder`: ``casadi`` next to
`cafaxc.engines.kernels.kernel_folder`), one library per generated source, named by the SHA-256 of the source and
the compiler command, with the SHA-256 of the library's bytes beside it. A library whose bytes do not match is never
loaded; one that cannot be loaded, or whose outputs differ from the interpreted function's, is removed and the
interpreted function is used (one warning); a missing compiler, or a compilation that fails, also leaves the
interpreted function in use (one warning): a cold, warm or damaged cache changes the time, never the values.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import warnings
from pathlib import Path

import casadi as ca
import numpy as np

from ..engines.disk_cache import CompileCacheWarning
from ..engines.kernels import kernel_folder
from ..files import atomic_path, atomic_write

# -O1: the joint solve's Hessian (9 MB of C) compiles in about a minute and evaluates 3.4× faster than CasADi's
# virtual machine; -ffp-contract=off keeps gcc from fusing a*b+c into one rounding (on targets with FMA), so the
# values stay those of the interpreted function
COMPILER_FLAGS = ("-O1", "-ffp-contract=off", "-fno-fast-math", "-fPIC", "-shared")
COMPILE_TIMEOUT = 900.0  # s of wall time for one gcc run before the interpreted function is used instead


def cache_folder():
    """Where compiled CasADi functions are kept: ``casadi`` beside the kernel folder (`kernel_folder`)."""
    return kernel_folder().parent / "casadi"


def _compiler():
    """(path of gcc, its version line), or None when there is no gcc on PATH."""
    gcc = shutil.which("gcc")
    if gcc is None:
        return None
    try:
        version = subprocess.run([gcc, "-dumpfullversion"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return gcc, version.strip()


def _digest(data):
    return hashlib.sha256(data).hexdigest()


def _same_outputs(a, b, inputs):
    """True when ``a`` and ``b`` return the same values (bit for bit, NaN where NaN) at ``inputs``."""
    first, second = a.call(list(inputs)), b.call(list(inputs))
    for x, y in zip(first, second):
        if x.sparsity() != y.sparsity():
            return False
        if not np.array_equal(np.array(x.nonzeros()), np.array(y.nonzeros()), equal_nan=True):
            return False
    return True


def _remove(*paths):
    for path in paths:
        try:
            os.unlink(path)
        except OSError:
            pass


def compiled(function, inputs, folder=None):
    """``function`` compiled by gcc and loaded from the cache, or ``function`` itself when that is not possible.

    Parameters
    ----------
    function : casadi.Function
        Its name must be a C identifier.
    inputs : sequence
        One value per input of ``function`` (e.g. the initial point of an NLP): the compiled function must return
        the same values there, bit for bit, or it is not used.
    folder : path-like, optional
        The cache folder (default `cache_folder`).

    Returns
    -------
    casadi.Function
        The compiled function, or ``function`` (after a `CompileCacheWarning`) without a compiler, when compiling
        fails or when the compiled outputs differ.
    """
    name = function.name()
    compiler = _compiler()
    if compiler is None:
        warnings.warn(f"no gcc on PATH: CasADi function '{name}' is evaluated uncompiled (slower, same values)",
                      CompileCacheWarning, stacklevel=2)
        return function
    folder = Path(folder if folder is not None else cache_folder())
    with tempfile.TemporaryDirectory(prefix="cafaxc-casadi-") as work:
        generator = ca.CodeGenerator(f"{name}.c", {"with_header": False})
        generator.add(function)
        generator.generate(work + os.sep)
        source = Path(work) / f"{name}.c"
        text = source.read_bytes()
        command = (compiler[0], *COMPILER_FLAGS)
        key = _digest(text + "\0".join((*command[1:], compiler[1], ca.__version__)).encode())[:32]
        library, checksum = folder / f"{name}-{key}.so", folder / f"{name}-{key}.so.sha256"
        if not _intact(library, checksum):
            _remove(library, checksum)
            try:
                folder.mkdir(parents=True, exist_ok=True)
                with atomic_path(library) as tmp:
                    subprocess.run([*command, "-o", str(tmp), str(source), "-lm"], check=True, capture_output=True,
                                   timeout=COMPILE_TIMEOUT)
                atomic_write(checksum, _digest(library.read_bytes()) + "\n")
            except (OSError, subprocess.SubprocessError) as exc:
                warnings.warn(f"CasADi function '{name}' could not be compiled ({type(exc).__name__}); it is "
                              "evaluated uncompiled (slower, same values)", CompileCacheWarning, stacklevel=2)
                return function
    try:
        loaded = ca.external(name, str(library))
        same = _same_outputs(function, loaded, inputs)
    except RuntimeError:
        loaded, same = None, False
    if not same:
        _remove(library, checksum)
        warnings.warn(f"compiled CasADi function {library} could not be loaded or differs from the uncompiled one; "
                      "removed, the uncompiled function is used", CompileCacheWarning, stacklevel=2)
        return function
    return loaded


def _intact(library, checksum):
    """True when the library exists and its bytes have the SHA-256 recorded beside it."""
    try:
        recorded = checksum.read_text().strip()
        return _digest(library.read_bytes()) == recorded
    except OSError:
        return False
