"""The OpenSim child processes' temporary folders in the cache (issue 17, trust8 item 1) and the unlocked leftovers of
earlier versions (item 5).

A cafaxc process killed (SIGKILL) while its OpenSim child ran left the child's temporary folder (request, working
folder, partial outputs) in the cache for good. Now each child runs in a locked partial folder
(`cafaxc.files.partial_folder`) that the child holds locked too: the next child run there removes those of killed
runs and never one whose child still runs. The unlocked leftovers of versions before the locks are removed once a day
old (`cafaxc.files.LEGACY_AGE_S`). Real processes are killed with real signals; the OpenSim children are stand-ins
(scripts that write the same outputs), so no OpenSim is needed.
"""
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np

from cafaxc.files import LEGACY_AGE_S, clear_legacy
from cafaxc.opensim.lengths import LEGACY_CHILD_FILES, child_result

SRC = str(Path(__file__).resolve().parents[1] / "src")
ENV = {**os.environ, "PYTHONPATH": SRC}

# a stand-in OpenSim child: writes its pid beside its output, then runs (for 120 s) or writes the output at once
SLOW_CHILD = """\
import json, os, sys, time
from pathlib import Path
req = json.loads(Path(sys.argv[-1]).read_text())
Path(req["out"]).with_name("pid").write_text(str(os.getpid()))
time.sleep(120)
"""
FAST_CHILD = """\
import json, sys
from pathlib import Path
import numpy as np
req = json.loads(Path(sys.argv[-1]).read_text())
np.savez(req["out"], time=np.zeros(2)) if req["out"].endswith(".npz") else Path(req["out"]).write_text("<model/>")
"""


def _script(folder, name, text, interpreter=False):
    """The child script ``name`` in ``folder``; with ``interpreter``, an executable that stands in for ``python`` (it
    ignores the script path it is given)."""
    path = folder / name
    path.write_text((f"#!{sys.executable}\n" if interpreter else "") + text)
    path.chmod(0o755)
    return path


def _inputs(tmp_path):
    model, motion = tmp_path / "model.osim", tmp_path / "walk.mot"
    model.write_text("<OpenSimDocument/>\n")
    motion.write_text("time\tq\n0\t0\n")
    return model, motion


def _pid_of_running_child(cache, proc):
    """The pid the slow child wrote (in its temporary folder somewhere under ``cache``), once it runs."""
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        found = [p for p in cache.rglob("pid") if p.read_text().strip()]
        if found:
            return int(found[0].read_text()), found[0].parent
        assert proc.poll() is None, proc.stderr.read()
        time.sleep(0.05)
    raise AssertionError("the child never started")


def _kill_and_wait(pid, folder):
    """SIGKILL the orphaned child ``pid`` (not this process's child: no wait), then wait until its lock is gone."""
    import fcntl

    os.kill(pid, signal.SIGKILL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        fd = os.open(folder, os.O_RDONLY)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return
        except OSError:
            time.sleep(0.05)
        finally:
            os.close(fd)
    raise AssertionError("the killed child still holds its folder")


def _killed_parent(code, cache):
    """Run ``code`` (which starts the slow child) in a Python process, SIGKILL it once the child runs; the child's pid
    and the folder it writes in."""
    proc = subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE, text=True, env=ENV)
    try:
        pid, folder = _pid_of_running_child(cache, proc)
    finally:
        proc.kill()
        proc.wait(timeout=60)
    return pid, folder


def test_a_killed_path_geometry_run_leaves_nothing_in_the_cache_after_the_next_run(tmp_path):
    """`child_result` (path lengths, geometry, inverse dynamics): its temporary folder stayed in the cache after the
    process was killed. While the orphaned child still runs, the next run keeps its folder; once it is gone, the
    next run removes it."""
    model, motion = _inputs(tmp_path)
    cache = tmp_path / "cache"
    slow, fast = _script(tmp_path, "slow.py", SLOW_CHILD), _script(tmp_path, "fast.py", FAST_CHILD)
    code = textwrap.dedent(f"""
        from pathlib import Path
        from cafaxc.opensim.lengths import child_result
        child_result("lengths", {str(model)!r}, {str(motion)!r}, ["a"], {{}}, cache_dir={str(cache)!r},
                     script=Path({str(slow)!r}))
        """)
    pid, folder = _killed_parent(code, cache)
    try:
        first = child_result("lengths", model, motion, ["b"], {}, cache_dir=cache, script=fast)
        assert folder.is_dir(), "the folder of a child that still runs was removed"
    finally:
        _kill_and_wait(pid, folder)
    second = child_result("lengths", model, motion, ["c"], {}, cache_dir=cache, script=fast)
    assert not folder.exists()
    assert sorted(p.name for p in cache.iterdir()) == sorted([first.name, second.name])
    with np.load(second) as data:
        assert data["time"].shape == (2,)


def test_a_killed_muscle_replacement_leaves_nothing_in_the_cache_after_the_next_run(tmp_path):
    """`replace_muscles` and `opensim_forward` (`forward._run_child`): the request file, the working folder and
    the child's partial output stayed in the cache after the process was killed; the next run removes them, never
    those of a child still running."""
    from cafaxc.opensim.forward import replace_muscles

    model, _ = _inputs(tmp_path)
    cache = tmp_path / "cache"
    slow = _script(tmp_path, "slow-python", SLOW_CHILD, interpreter=True)
    fast = _script(tmp_path, "fast-python", FAST_CHILD, interpreter=True)
    code = textwrap.dedent(f"""
        import os
        os.environ["CAFAXC_CACHE"] = {str(cache)!r}
        from cafaxc.opensim.forward import replace_muscles
        replace_muscles({str(model)!r}, "Thelen2003Muscle", python={str(slow)!r})
        """)
    pid, folder = _killed_parent(code, cache)
    os.environ["CAFAXC_CACHE"] = str(cache)
    try:
        try:
            out = replace_muscles(model, "Thelen2003Muscle", python=str(fast))
            assert folder.is_dir(), "the folder of a child that still runs was removed"
        finally:
            _kill_and_wait(pid, folder)
        out = replace_muscles(model, "Thelen2003Muscle", python=str(fast), cache=False)
    finally:
        del os.environ["CAFAXC_CACHE"]
    assert out.read_text() == "<model/>"
    assert sorted(p.name for p in out.parent.iterdir()) == [out.name]


def _age(path, seconds):
    then = time.time() - seconds
    os.utime(path, (then, then), follow_symlinks=False)


def test_leftovers_of_earlier_versions_in_the_cache_are_removed_once_a_day_old(tmp_path):
    """The unlocked ``tmp*`` folders and request files and the children's ``*.tmp.sto`` / ``*.json.tmp`` /
    ``*.tmp.osim`` of versions before the locks were never removed: a day old, the next child run removes them;
    younger ones (their writer may still run) and other names are kept."""
    model, motion = _inputs(tmp_path)
    cache = tmp_path / "cache"
    cache.mkdir()
    old = [cache / "tmpab_cd123", cache / "tmpzyxwvuts.json", cache / "abc.sto.tmp.sto", cache / "abc.sto.json.tmp",
           cache / "m-Thelen.osim.tmp.osim"]
    old[0].mkdir()
    (old[0] / "opensim.log").write_text("log\n")
    for path in old[1:]:
        path.write_text("partial\n")
    young = cache / "tmpyoung123"
    young.mkdir()
    other = cache / "mine.npz"
    other.write_text("a user's file\n")
    for path in old + [other]:
        _age(path, LEGACY_AGE_S + 60)
    _age(young, LEGACY_AGE_S - 600)
    result = child_result("lengths", model, motion, ["a"], {}, cache_dir=cache,
                          script=_script(tmp_path, "fast.py", FAST_CHILD))
    assert sorted(p.name for p in cache.iterdir()) == sorted([result.name, young.name, other.name])


def test_clear_legacy_follows_no_link_and_names_what_it_removed(tmp_path):
    """A symbolic link of a legacy name is removed itself (a day old), never what it points to."""
    target = tmp_path / "kept"
    target.mkdir()
    (target / "f").write_text("x\n")
    link = tmp_path / "tmplinklink"
    link.symlink_to(target)
    _age(link, LEGACY_AGE_S + 1)
    assert clear_legacy(tmp_path, LEGACY_CHILD_FILES) == ["tmplinklink"]
    assert (target / "f").read_text() == "x\n" and not link.exists()


def test_an_unwritable_cache_is_one_sentence_for_every_opensim_child(tmp_path, monkeypatch):
    """A cache folder that cannot be made: `child_result` said so in one sentence; `replace_muscles` and
    `opensim_forward` raised ``NotADirectoryError`` (or ``PermissionError``) with a traceback."""
    import pytest

    from cafaxc.data import DataError
    from cafaxc.opensim.forward import replace_muscles

    model, motion = _inputs(tmp_path)
    (tmp_path / "a_file").write_text("not a folder\n")
    cache = tmp_path / "a_file" / "cache"
    monkeypatch.setenv("CAFAXC_CACHE", str(cache))
    fast = _script(tmp_path, "fast-python", FAST_CHILD, interpreter=True)
    expected = "the OpenSim cache folder '{}' (CAFAXC_CACHE) cannot be written: Not a directory; set CAFAXC_CACHE"
    with pytest.raises(DataError, match=re.escape(expected.format(cache / "opensim-replaced"))):
        replace_muscles(model, "Thelen2003Muscle", python=str(fast))
    with pytest.raises(DataError, match=re.escape(expected.format(cache / "opensim"))):
        child_result("lengths", model, motion, ["a"], {}, script=_script(tmp_path, "fast.py", FAST_CHILD))
