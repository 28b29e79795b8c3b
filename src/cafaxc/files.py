"""Writing files safely: every output goes through `atomic_write` / `atomic_open` / `atomic_path`.

The content is written to a temporary file in the destination's folder and moved over the destination with
``os.replace`` only once it is complete, so an interrupted run leaves the old file (or none), never a truncated one.
Destinations that are not plain files are never replaced (`output_target`): ``-`` is standard output, a character
device (``/dev/null``) or a FIFO is written directly, a symbolic link is followed to the file it names (the link
stays), and a folder, block device or socket is refused in one sentence. `check_output_file` applies the overwrite
rules before any work starts. Inputs are read with `read_text`, which accepts a UTF-8 byte-order mark.
A temporary file left by a writer that was killed (SIGKILL) is removed by the next write of the same output, and a
full disk is an ``OSError`` naming the file (`_replaced`).
"""
from __future__ import annotations

import contextlib
import errno
import io
import os
import re
import shutil
import stat
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

try:
    import fcntl
except ImportError:  # Windows
    fcntl = None

STDOUT = "-"
"""The output name that means standard output."""
_data_stdout = None  # the stream '-' writes to while `messages_to_stderr` is active (else sys.stdout)


class OutputError(ValueError):
    """An output path cannot be used (missing folder, existing file without permission, same as an input)."""


@dataclass(frozen=True)
class OutputTarget:
    """Where an output named ``name`` really goes: ``kind`` is ``"file"`` (a regular file, existing or not, replaced
    atomically at ``path``, the end of any symbolic links), ``"stream"`` (a character device or FIFO at ``path``,
    written directly) or ``"stdout"`` (``path`` is None)."""

    name: str
    kind: str
    path: Path | None


def output_target(path, option="output file") -> OutputTarget:
    """Classify the output ``path`` (see `OutputTarget`); an empty name, a folder, block device, socket or looping
    symbolic link raises `OutputError` naming ``option`` and the path."""
    name = str(path)
    if name == STDOUT:
        return OutputTarget(name, "stdout", None)
    if not name:
        raise OutputError(f"{option} is empty; expected a file name (or '-' for standard output)")
    path = Path(path)
    linked = path.is_symlink()
    target = Path(os.path.realpath(path)) if linked else path
    link = f" (a symbolic link to '{target}')" if linked else ""
    try:
        mode = os.stat(path).st_mode  # through any links, also /proc/self/fd/N, whose target has no file name
    except FileNotFoundError:
        return OutputTarget(name, "file", target)
    except OSError as exc:
        raise OutputError(f"{option} '{name}'{link} cannot be used: {exc.strerror}") from None
    if stat.S_ISREG(mode):
        return OutputTarget(name, "file", target)
    if stat.S_ISCHR(mode) or stat.S_ISFIFO(mode):
        return OutputTarget(name, "stream", path)  # opened by its own name: the kernel follows the links
    if stat.S_ISDIR(mode):
        raise OutputError(f"{option} '{name}'{link} is a folder; expected a file name")
    kind = "block device" if stat.S_ISBLK(mode) else "socket" if stat.S_ISSOCK(mode) else "special file"
    raise OutputError(f"{option} '{name}'{link} is a {kind}; expected a regular file, a character device, a FIFO "
                      f"or '-' for standard output")


@contextlib.contextmanager
def atomic_open(path, mode="w", encoding="utf-8", newline=None):
    """Open a temporary file beside ``path`` for writing; on success it replaces ``path`` atomically.

    ``mode`` is ``"w"`` (text) or ``"wb"`` (bytes). On any exception the temporary file is removed and ``path`` is
    left untouched. ``-`` (standard output), a character device or a FIFO is written directly, a symbolic link is
    followed to the file it names (`output_target`).
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open mode must be 'w' or 'wb', got {mode!r}")
    text = {} if mode == "wb" else {"encoding": encoding, "newline": newline}
    target = output_target(path)
    if target.kind == "stdout":
        with _standard_output(mode, encoding, newline) as fh:
            yield fh
    elif target.kind == "stream":
        with open(target.path, mode, **text) as fh:
            yield fh
    else:
        with _replaced(target.path) as tmp, open(tmp, mode, **text) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())


@contextlib.contextmanager
def messages_to_stderr():
    """While a command's output is ``-``: whatever else it prints goes to standard error, so standard output holds
    only the data (``cafaxc opensim import model.osim --out - > muscles.toml``)."""
    global _data_stdout
    previous, _data_stdout = _data_stdout, sys.stdout
    try:
        with contextlib.redirect_stdout(sys.stderr):
            yield
    finally:
        _data_stdout = previous


@contextlib.contextmanager
def _standard_output(mode, encoding, newline):
    """Standard output as a stream of the requested kind: the same bytes a file written with ``open(path, mode,
    encoding=encoding, newline=newline)`` would hold."""
    stdout = _data_stdout or sys.stdout
    stdout.flush()
    buffer = getattr(stdout, "buffer", None)
    if buffer is None:  # a text-only replacement of sys.stdout (e.g. io.StringIO)
        if mode == "wb":
            raise OutputError("standard output accepts only text here; name a file instead of '-'")
        yield stdout
        return
    if mode == "wb":
        yield buffer
        buffer.flush()
        return
    wrapper = io.TextIOWrapper(buffer, encoding=encoding, newline=newline, write_through=True)
    try:
        yield wrapper
        wrapper.flush()
    finally:
        wrapper.detach()  # leave sys.stdout's buffer open


@contextlib.contextmanager
def atomic_path(path):
    """A temporary file name for writers that need a name, not a stream (e.g. pyarrow): beside ``path`` (the end of
    its symbolic links), replacing it on success and removed on failure. For ``-``, a character device or a FIFO the
    temporary file is in the system's temporary folder and its bytes are copied to the destination on success."""
    target = output_target(path)
    if target.kind == "file":
        with _replaced(target.path) as tmp:
            yield tmp
        return
    with tempfile.TemporaryDirectory(prefix="cafaxc-out-") as folder:
        tmp = Path(folder) / (Path(target.name).name if target.kind == "stream" else "stdout")
        yield tmp
        with open(tmp, "rb") as source, atomic_open(target.name, "wb") as sink:
            shutil.copyfileobj(source, sink)


@contextlib.contextmanager
def _replaced(path):
    """A temporary file beside the regular file ``path`` that replaces it on success (removed on failure).

    The temporary file is locked (``flock``) while it is written, so the next write of ``path`` can tell the temporary
    files of writers that were killed (SIGKILL, power loss) from live ones and removes them (`_clear_stale`). A full
    disk is an ``OSError`` naming ``path`` (`_named`).
    """
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    _clear_stale(folder, path.name)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    try:
        if fcntl is not None:
            with contextlib.suppress(OSError):  # a file system without locks: its temporary files are never cleared
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        yield Path(tmp)
        _keep_mode(path, tmp)
        os.replace(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError) and exc.errno in _FULL:
            raise _named(exc, path) from None
        raise
    finally:
        os.close(fd)


_FULL = {errno.ENOSPC, getattr(errno, "EDQUOT", errno.ENOSPC)}
_TEMP_PART = re.compile(r"[a-z0-9_]{8}")  # the random part of a `tempfile.mkstemp` name


def _named(exc, path):
    """A full disk (or quota) while writing ``path``: the same errno, in a sentence that names the file."""
    return OSError(exc.errno, f"{exc.strerror or 'No space left on device'} while writing '{path}' (the file was not "
                              "changed); free some space and run again")


def _clear_stale(folder, name, suffix=".tmp"):
    """Remove the temporary files ``.NAME.<random>.tmp`` (or, with another ``suffix``, the temporary folders of
    `partial_folder`) in ``folder`` that no writer holds (their writer was killed: each live writer locks its own, see
    `_replaced`); errors are ignored (the write goes on)."""
    prefix = f".{name}."
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    for entry in entries:
        middle = entry.name[len(prefix):-len(suffix)]
        if not (entry.name.startswith(prefix) and entry.name.endswith(suffix) and _TEMP_PART.fullmatch(middle)):
            continue
        with contextlib.suppress(OSError):
            folder_kind = suffix != ".tmp"
            if not (entry.is_dir(follow_symlinks=False) if folder_kind else entry.is_file(follow_symlinks=False)):
                continue
            if fcntl is None:  # Windows: a file still open for writing cannot be removed; folders are left
                if not folder_kind:
                    os.unlink(entry.path)
                continue
            fd = os.open(entry.path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # OSError (EWOULDBLOCK): a live writer holds it
                if folder_kind:
                    shutil.rmtree(entry.path)
                else:
                    os.unlink(entry.path)
            finally:
                os.close(fd)


def _keep_mode(path, tmp):
    """Give the new file the permissions an ordinary ``open(path, 'w')`` would (mkstemp creates it 0600)."""
    try:
        mode = os.stat(path).st_mode & 0o777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(tmp, mode)


def atomic_write(path, data, encoding="utf-8"):
    """Write ``data`` (str or bytes) to ``path`` atomically; returns the path."""
    with atomic_open(path, "wb" if isinstance(data, (bytes, bytearray)) else "w", encoding=encoding) as fh:
        fh.write(data)
    return Path(path)


def read_text(path) -> str:
    """Text of a UTF-8 file, with a leading byte-order mark (as written by some spreadsheet programs) removed."""
    return Path(path).read_text(encoding="utf-8-sig")


def check_output_file(path, overwrite=False, inputs=(), option="output file"):
    """Check before any work that ``path`` may be written: ``-`` (standard output) always may; otherwise it is a
    regular file, character device or FIFO (`output_target`; symbolic links followed), its folder exists and is
    writable, it exists only if ``overwrite``, and it is none of ``inputs``. Raises `OutputError` or
    `FileExistsError`; returns ``path`` (a `Path`, or the string ``-``)."""
    target = output_target(path, option)
    if target.kind == "stdout":
        return STDOUT
    path, real = Path(path), target.path
    folder = real.parent if str(real.parent) else Path(".")
    link = f" (a symbolic link to '{real}')" if path.is_symlink() and target.kind == "file" else ""
    if target.kind == "file" and not folder.is_dir():
        raise OutputError(f"{option} '{path}'{link}: the folder '{folder}' does not exist")
    for source in inputs:
        if source is not None and same_path(path, source):
            raise OutputError(f"{option} '{path}' is also an input file; choose another name")
    if real.exists() and not overwrite:
        raise FileExistsError(f"output file '{path}' already exists; choose another name or allow overwriting")
    if target.kind == "stream" and not os.access(real, os.W_OK):
        raise OutputError(f"{option} '{path}'{link} is not writable")
    if target.kind == "file" and not os.access(folder, os.W_OK):
        raise OutputError(f"{option} '{path}'{link}: the folder '{folder}' is not writable")
    return path


def same_path(a, b) -> bool:
    """True if ``a`` and ``b`` name the same file or folder (also through links or relative paths)."""
    a, b = Path(a), Path(b)
    try:
        if a.exists() and b.exists():
            return os.path.samefile(a, b)
    except OSError:
        pass
    return a.resolve() == b.resolve()


@contextlib.contextmanager
def atomic_folder(path, legacy=None):
    """A new empty folder beside the folder ``path`` to fill; on success it takes the place of ``path`` (an existing
    folder there is moved aside, then removed), on failure it is removed and ``path`` is left untouched. The folder
    is locked while it is filled, so the folders of writers that were killed (SIGKILL) are removed by the next
    `atomic_folder` of the same ``path`` (`partial_folder`, which also takes ``legacy``)."""
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    with partial_folder(parent, path.name, legacy=legacy) as tmp:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)  # mkdtemp creates it 0700
        if path.exists():
            with partial_folder(parent, path.name, ".old") as old:  # a writer killed between the moves: cleared
                os.replace(path, old / path.name)
                try:
                    os.replace(tmp, path)
                except BaseException:
                    os.replace(old / path.name, path)  # the previous folder back where it was
                    raise
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, path)


LEGACY_AGE_S = 24 * 3600.0
"""Age (s since last modified) after which `partial_folder` removes a leftover named by its ``legacy`` pattern: the
unlocked temporary files and folders of cafaxc versions before the locks, which cannot tell a killed writer's from a
live one's. A day is longer than any of those writers ran (an OpenSim child stops after its timeout, 1 h by default
at most)."""
_held_locks = {}  # partial folder (Path) -> the descriptor holding its lock, while it is in use (`held_lock`)


@contextlib.contextmanager
def partial_folder(parent, name, suffix=".partial", legacy=None):
    """A new hidden folder ``.NAME.<random>.partial`` in the folder ``parent``, for a writer to fill and then move
    where it belongs; removed if it is still there on failure (left to the caller on success).

    It is locked (``flock``) while it is in use, so that the next `partial_folder` of the same ``name`` in
    ``parent`` removes those of writers that were killed (SIGKILL, power loss) and never one a live writer holds
    (`_clear_stale`); a child process given `held_lock` keeps it locked as long as it runs. Used by `atomic_folder`
    (beside the folder it makes), by writers that put several files into an existing folder
    (`cafaxc.opensim.solve.SolveResult.write`, inside it) and by the OpenSim child processes (in their cache folder).

    ``legacy`` (a compiled regular expression, optional) names the unlocked leftovers that earlier versions of the
    same writer left in ``parent``: files or folders whose whole name matches are removed once they are older than
    `LEGACY_AGE_S` (younger ones may still be written, and are kept).
    """
    parent = Path(parent)
    _clear_stale(parent, name, suffix)
    if legacy is not None:
        clear_legacy(parent, legacy)
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", suffix=suffix, dir=parent))
    fd = os.open(tmp, os.O_RDONLY)
    _held_locks[tmp] = fd
    try:
        if fcntl is not None:
            with contextlib.suppress(OSError):  # held while it is filled: a killed writer's folder is cleared later
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        del _held_locks[tmp]
        os.close(fd)


def held_lock(folder) -> tuple:
    """``pass_fds`` for a child process that writes in the `partial_folder` ``folder`` while it is in use
    (``subprocess.run(..., pass_fds=held_lock(folder))``): the descriptor that holds the folder's lock, so that the
    folder stays locked as long as the child runs, also if this process is killed; none where there are no locks
    (Windows, which has no ``pass_fds`` either). `KeyError` if ``folder`` is no partial folder in use."""
    fd = _held_locks[Path(folder)]
    return () if fcntl is None else (fd,)


def clear_legacy(folder, pattern, age=None, now=None):
    """Remove the files and folders in ``folder`` whose whole name matches ``pattern`` (a compiled regular
    expression) and that were last modified more than ``age`` seconds ago (default `LEGACY_AGE_S`); returns their
    names. Symbolic links are never followed; errors are ignored (the caller's write goes on)."""
    import time

    age = LEGACY_AGE_S if age is None else age
    now = time.time() if now is None else now
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        if not pattern.fullmatch(entry.name):
            continue
        with contextlib.suppress(OSError):
            if now - entry.stat(follow_symlinks=False).st_mtime <= age:
                continue
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(entry.path)
            else:
                os.unlink(entry.path)
            removed.append(entry.name)
    return removed
