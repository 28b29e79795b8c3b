"""numba's on-disk cache for the compiled entries, made to heal: a damaged or foreign entry is compiled again.

numba loads a cached entry by unpickling its index (``*.nbi``) and its data file (``*.nbc``) and never checks
either: a truncated, emptied or random-bytes file (a full disk, a killed process, a shared network home) raised
``EOFError``/``UnpicklingError``/... out of every later run, and another entry's data file copied over an entry's
was loaded and run as if it were this entry's code. `healing_cache` gives a compiled function a cache that

* writes each data file with a header (a magic line and the SHA-256 of the pickled payload) and checks it before
  unpickling, so a truncated, bit-flipped or foreign-format file is never unpickled;
* checks that the entry's compiled function is this one (its module, one per model (`cafaxc.engines.generated`),
  and its qualified name), so another entry's file is never loaded;
* on any failure to read an entry: removes the file, warns once (one line naming it) and lets numba compile again,
  which rewrites the entry.

numba internals relied on (numba 0.68): the dispatcher's ``_cache`` attribute (what ``enable_caching`` sets),
`numba.core.caching.FunctionCache` (subclassed: ``load_overload``/``save_overload``, its ``_cache_file`` and
``_impl``), `numba.core.caching.IndexDataCacheFile` (subclassed: ``_load_index``, ``_load_data``, ``_save_data``,
``_index_path``, ``_data_path``, ``_dump``, ``_open_for_write``), and the layout of the payload
``CompileResult._reduce`` returns (its second item is the function descriptor, whose ``modname`` and ``qualname``
are checked).
"""
from __future__ import annotations

import contextlib
import hashlib
import inspect
import os
import pickle
import sys
import warnings
from pathlib import Path

import numba
from numba.core.caching import FunctionCache, IndexDataCacheFile

BUILTIN_KERNELS = "cafaxc.engines.generated."
"""The package of the committed kernel modules: each holds everything its code depends on."""
MAGIC = b"cafaxc compiled entry 1\n"
"""First bytes of every data file this cache writes; followed by the SHA-256 (32 bytes) of the pickled payload."""


class CompileCacheWarning(RuntimeWarning):
    """A compile-cache entry could not be used (unreadable or another function's); it is compiled again."""


class _UnusableEntry(Exception):
    """A cache file that cannot be used: ``path`` and the reason (one phrase)."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")
        self.path, self.reason = path, reason


def _reason(exc):
    text = str(exc)
    if len(text) > 80:
        text = text[:77] + "..."
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


class _CheckedFiles(IndexDataCacheFile):
    """numba's index and data files, with data files checked (header, checksum, owner) before use."""

    def __init__(self, cache_path, filename_base, source_stamp, qualname):
        super().__init__(cache_path, filename_base, source_stamp)
        self._qualname = qualname

    def _load_index(self):
        try:
            return super()._load_index()
        except Exception as exc:  # numba unpickles the index unchecked: any error means a damaged file
            raise _UnusableEntry(self._index_path, f"unreadable ({_reason(exc)})") from None

    def _load_data(self, name):
        path = self._data_path(name)
        with open(path, "rb") as f:  # OSError (a file removed meanwhile): numba's load counts it a miss
            blob = f.read()
        head = len(MAGIC) + 32
        if not blob.startswith(MAGIC) or len(blob) < head:
            raise _UnusableEntry(path, "not an entry written by cafaxc (empty, truncated or foreign)")
        payload = blob[head:]
        if hashlib.sha256(payload).digest() != blob[len(MAGIC):head]:
            raise _UnusableEntry(path, "damaged (its checksum does not match: truncated or altered)")
        try:
            data = pickle.loads(payload)
            owner = f"{data[1].modname}.{data[1].qualname}"
        except Exception as exc:
            raise _UnusableEntry(path, f"unreadable ({_reason(exc)})") from None
        if owner != self._qualname:
            raise _UnusableEntry(path, f"another function's entry ({owner})")
        return data

    def _save_data(self, name, data):
        payload = self._dump(data)
        with self._open_for_write(self._data_path(name)) as f:
            f.write(MAGIC + hashlib.sha256(payload).digest() + payload)


class _HealingCache(FunctionCache):
    """numba's function cache on `_CheckedFiles`; an unusable entry is removed, reported once and compiled again."""

    def __init__(self, py_func):
        super().__init__(py_func)
        self._cache_path, stamp = _content_keyed(py_func, self._cache_path)
        self._cache_file = _CheckedFiles(self._cache_path, self._impl.filename_base, stamp,
                                         f"{py_func.__module__}.{py_func.__qualname__}")

    def load_overload(self, sig, target_context):
        try:
            return super().load_overload(sig, target_context)
        except _UnusableEntry as bad:
            _discard(bad)
            return None  # numba compiles, then save_overload rewrites the entry

    def save_overload(self, sig, data):
        try:
            super().save_overload(sig, data)
        except _UnusableEntry as bad:  # the index went bad between the load and now (another process): next time
            _discard(bad)


def _content_keyed(py_func, numba_path):
    """The folder and the freshness stamp of ``py_func``'s entries, keyed on its module file's content.

    numba keys an entry on the source file's path (the folder) and its modification time (the stamp), so a fresh
    clone of the same code, or the same file touched, compiled everything again. A generated kernel module holds
    everything its code depends on (its `SOURCES` table names the hash of each file it was generated from, `ops.py`
    included), so its bytes are the key: the stamp is their SHA-256, and with a user-chosen cache folder
    (``NUMBA_CACHE_DIR``) the folder is ``by-content/<module>-<hash>`` under it, shared by every checkout of the same
    code. Without one, and for the modules of user models (their folder is keyed by their code and the values
    the loader binds into them, which the bytes do not hold), numba's own folder is kept. Returns (folder, stamp).
    """
    source = Path(inspect.getfile(py_func))
    digest = hashlib.sha256(source.read_bytes()).hexdigest()
    stamp = ("sha256", digest)
    module = sys.modules.get(py_func.__module__)
    if not numba.config.CACHE_DIR or not py_func.__module__.startswith(BUILTIN_KERNELS) or getattr(module, "BOUND", ()):
        return numba_path, stamp  # a user model's module: its folder is keyed by its code (and the values it binds)
    folder = Path(numba.config.CACHE_DIR) / "by-content" / f"{source.stem}-{digest[:32]}"
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:  # numba's own folder was writable (numba checked it); keep it
        return numba_path, stamp
    return str(folder), stamp


def _discard(bad):
    with contextlib.suppress(OSError):
        os.unlink(bad.path)
    warnings.warn_explicit(f"compile cache entry '{bad.path}' is {bad.reason}; removed, compiling again",
                           CompileCacheWarning, "cafaxc", 0)


def healing_cache(dispatcher):
    """Give ``dispatcher`` (a numba dispatcher with caching on) the healing cache instead of numba's; returns it."""
    dispatcher._cache = _HealingCache(dispatcher.py_func)
    return dispatcher
