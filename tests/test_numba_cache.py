"""Every numba-cached compiled function is invalidated by an edit to any source it uses (issue 7 §1.3).

A copy of the package is run in fresh interpreters with its own numba cache: warm and empty caches must give
bitwise-identical results, and after an edit to an equation (the rate scaling s(ρ) of docs/model.md §5.2) and the
regeneration of the kernels (`python -m cafaxc.engines.generate`) a warm cache must run the edited code for both
the Huxley engine and the CaFaXC entry points; without the regeneration the first simulation is one sentence.
"""
import importlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import TWO_MODELS

import cafaxc

PACKAGE = Path(cafaxc.__file__).resolve().parent
HUXLEY = cafaxc.NumericalSettings(huxley_bins=6000, huxley_range=30.0)

SCRIPT = """
import sys
import numpy as np
import cafaxc
p = cafaxc.preset("human-quadriceps")
hux = cafaxc.simulate("huxley", p, cafaxc.Step(), duration=0.1,
                      settings=cafaxc.NumericalSettings(huxley_bins=6000, huxley_range=30.0))
cfx = cafaxc.simulate("cafaxc", p, cafaxc.Pulse(), duration=0.1)
assert cafaxc.__file__.startswith(sys.argv[2]), cafaxc.__file__
np.savez(sys.argv[1], huxley=hux.F_se, cafaxc=cfx.F_se)
"""
CAFAXC_ONLY = """
import sys
import numpy as np
import cafaxc
cfx = cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.1)
assert cafaxc.__file__.startswith(sys.argv[2]), cafaxc.__file__
np.savez(sys.argv[1], cafaxc=cfx.F_se)
"""
"""`SCRIPT` without its Huxley run (no cold compile of the Huxley entry where only the CaFaXC force is checked)."""


def _env(root, cache):
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(root), NUMBA_CACHE_DIR=str(cache))
    return env


def _run(root, cache, out, script=SCRIPT):
    subprocess.run([sys.executable, "-c", script, str(out), str(root)], env=_env(root, cache), check=True, cwd=root,
                   timeout=900)
    with np.load(out) as data:
        return {k: data[k] for k in data.files}


STALE = "the compiled kernels {} are stale: src/cafaxc/equations/crossbridge.py changed since they were generated"


def _refused(root, cache, out):
    """The one sentence a copy with an edited equation and its old kernels gives (stderr's last line)."""
    done = subprocess.run([sys.executable, "-c", SCRIPT, str(out), str(root)], env=_env(root, cache), cwd=root,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode != 0
    return done.stderr.strip().splitlines()[-1]


def _regenerate(root):
    subprocess.run([sys.executable, "-m", "cafaxc.engines.generate"], env=_env(root, root / "unused"), check=True,
                   cwd=root, timeout=900, capture_output=True)


def test_edit_of_an_equation_invalidates_every_cached_entry(tmp_path):
    root = tmp_path / "pkg"
    shutil.copytree(PACKAGE, root / "cafaxc", ignore=shutil.ignore_patterns("__pycache__"))
    cache = tmp_path / "cache"
    cold = _run(root, cache, tmp_path / "cold.npz")
    warm = _run(root, cache, tmp_path / "warm.npz")
    for name in cold:
        assert np.array_equal(cold[name], warm[name]), name  # warm cache == empty cache, bitwise

    source = root / "cafaxc" / "equations" / "crossbridge.py"
    text = source.read_text()
    edited, count = re.subn(r"return mu \+ rho \* \(1\.0 - mu\)", "return 2.0 * (mu + rho * (1.0 - mu))", text)
    assert count == 1, "the rate scaling s(rho) is no longer written as expected; update this test"
    source.write_text(edited)
    refused = _refused(root, cache, tmp_path / "refused.npz")  # kernels not regenerated: never their old code
    assert STALE.format("shared.py") in refused, refused  # the Huxley engine runs first: its kernels are shared
    _regenerate(root)
    stale = _run(root, cache, tmp_path / "stale.npz")  # the cache still holds the entries of the old source
    fresh = _run(root, tmp_path / "empty", tmp_path / "fresh.npz")
    for name in cold:
        assert not np.allclose(stale[name], cold[name], rtol=1e-3), name  # the edit reached this entry
        assert np.array_equal(stale[name], fresh[name]), name

    # Independent value: doubling s(ρ) equals doubling every rate constant of the unedited model (§5.2).
    p = cafaxc.preset("human-quadriceps")
    doubled = p.replace(f1=2 * p.f1, g1=2 * p.g1, g2=2 * p.g2, g3=2 * p.g3)
    hux = cafaxc.simulate("huxley", doubled, cafaxc.Step(), duration=0.1, settings=HUXLEY)
    cfx = cafaxc.simulate("cafaxc", doubled, cafaxc.Pulse(), duration=0.1)
    assert np.array_equal(fresh["huxley"], hux.F_se)
    assert fresh["cafaxc"] == pytest.approx(cfx.F_se, rel=1e-8, abs=1e-9 * p.f_max)


def test_another_checkout_of_the_same_code_reuses_the_compiled_entries(tmp_path):
    """The entries of the committed kernel modules are keyed on the modules' bytes, not on their path and time: a
    second copy of the package elsewhere (a fresh clone), its files newer, compiles nothing and gives the same bits."""
    cache = tmp_path / "cache"
    roots = [tmp_path / name for name in ("first", "second")]
    for root in roots:
        shutil.copytree(PACKAGE, root / "cafaxc", ignore=shutil.ignore_patterns("__pycache__"))
    first = _run(roots[0], cache, tmp_path / "first.npz", CAFAXC_ONLY)
    entries = sorted(p.relative_to(cache) for p in cache.rglob("*.nbc"))
    assert entries, "the first run cached nothing"
    for path in (roots[1] / "cafaxc" / "engines" / "generated").glob("*.py"):
        os.utime(path)  # a later modification time: numba's own stamp would call every entry stale
    second = _run(roots[1], cache, tmp_path / "second.npz", CAFAXC_ONLY)
    assert sorted(p.relative_to(cache) for p in cache.rglob("*.nbc")) == entries  # nothing compiled again
    assert first["cafaxc"].tobytes() == second["cafaxc"].tobytes()


def test_numba_cache_is_turned_on_in_one_place():
    """Only the generated kernel modules (one file each, numba's per-file cache then correct) enable numba's disk
    cache, through the one decorator the writer puts on their entries."""
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        generated = path.parent == PACKAGE / "engines" / "generated"
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            allowed = ((generated and line.startswith("@_numba.njit(cache=True, parallel="))
                       or (path.name == "codegen.py" and '@_numba.njit(cache={cache}, parallel=' in line))
            numba_cache = re.search(r"cache\s*=\s*True", line) and re.search(r"jit|numba", line)
            if numba_cache and not allowed:
                offenders.append(f"{path.relative_to(PACKAGE)}:{number}")
    assert not offenders, offenders


def test_compiled_functions_are_registered_in_one_place():
    """Every numba-compiled function goes through ``cafaxc.ops.register_jitable`` (no C wrapper: first-call cost)."""
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        if path.name == "ops.py" and path.parent == PACKAGE:
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if re.search(r"from numba\.extending import .*\b(register_jitable|overload)\b", line):
                offenders.append(f"{path.relative_to(PACKAGE)}:{number}")
    assert not offenders, offenders


def test_every_file_a_kernel_module_was_generated_from_is_checked(tmp_path):
    """Each committed module lists the files it was made from (the model's equations and stages, the integrator,
    the transform); an edit to any one of them (a byte appended) makes its check one sentence naming that file."""
    from cafaxc.engines import kernels
    from cafaxc.engines.generate import GENERATED

    modules = {path.stem: importlib.import_module(f"cafaxc.engines.generated.{path.stem}")
               for path in GENERATED.glob("*.py") if path.stem != "__init__"}
    expected = {"engines/dopri.py", "engines/flatten.py", "engines/codegen.py", "equations/crossbridge.py",
                "equations/activation.py", "models/stages.py", "models/catalog.py", "ops.py"}
    assert expected <= set(modules["model_cafaxc"].SOURCES)
    assert {"engines/huxley.py", "engines/energy_tables.py"} <= set(modules["shared"].SOURCES)
    root = tmp_path / "cafaxc"
    shutil.copytree(PACKAGE, root, ignore=shutil.ignore_patterns("__pycache__"))
    for name, module in modules.items():
        kernels.check_sources(module, root)  # the copy as it is: nothing stale
        for relative in module.SOURCES:
            path = root / relative
            text = path.read_bytes()
            path.write_bytes(text + b"#")
            with pytest.raises(kernels.StaleKernels, match=f"{name}.py are stale: src/cafaxc/{relative} changed"):
                kernels.check_sources(module, root)
            path.write_bytes(text)


def test_first_call_compiles_one_cached_entry(cold_start):
    """A first `simulate` with an empty cache compiles (and caches) only its own entry: the forces table is filled by
    that entry, so no second entry (forces_table) is compiled or looked up. (`cold_start`, tests/conftest.py: the
    fresh process these tests share; its ``entries`` are the cached functions of the generated kernel modules.)"""
    assert cold_start["entries"] == ["model_cafaxc.simulate_prescribed"]


EDITED_AFTER_IMPORT = """
import re
import sys
from pathlib import Path
import numpy as np
import cafaxc
source = Path(cafaxc.__file__).parent / "equations" / "crossbridge.py"
edited, count = re.subn(r"return mu \\+ rho \\* \\(1\\.0 - mu\\)", "return 2.0 * (mu + rho * (1.0 - mu))",
                        source.read_text())
assert count == 1, "the rate scaling s(rho) is no longer written as expected; update this test"
source.write_text(edited)  # after the import, before the first simulation (which imports the compiled entries)
np.savez(sys.argv[1], cafaxc=cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.1).F_se)
"""


def test_edit_between_import_and_first_simulation_is_not_cached(tmp_path):
    """A file edited after `import cafaxc` and before the first simulation (an open session, a checkout): the key
    was taken when the compiled module was imported (the edited files) while the equations ran as imported, and
    the entry compiled from them was cached under the edited files' key; every later process with those files
    loaded it (the old rate scaling: 1386 N where the edit gives 1611 N). Now the kernels are files checked
    against the sources they were generated from: the first simulation after the edit (in that session and in
    every later process) is one sentence until the kernels are regenerated, and then runs the edited code."""
    root = tmp_path / "pkg"
    shutil.copytree(PACKAGE, root / "cafaxc", ignore=shutil.ignore_patterns("__pycache__"))
    cache = tmp_path / "cache"
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(root), NUMBA_CACHE_DIR=str(cache))
    session = subprocess.run([sys.executable, "-c", EDITED_AFTER_IMPORT, str(tmp_path / "session.npz")], env=env,
                             cwd=root, timeout=900, capture_output=True, text=True)
    assert session.returncode != 0 and STALE.format("model_cafaxc.py") in session.stderr, session.stderr
    assert STALE.format("shared.py") in _refused(root, cache, tmp_path / "refused.npz")
    _regenerate(root)
    later = _run(root, cache, tmp_path / "later.npz", CAFAXC_ONLY)  # a new process, the edited files, the cache
    p = cafaxc.preset("human-quadriceps")  # doubling s(ρ) = doubling every rate constant (§5.2)
    doubled = cafaxc.simulate("cafaxc", p.replace(f1=2 * p.f1, g1=2 * p.g1, g2=2 * p.g2, g3=2 * p.g3), cafaxc.Pulse(),
                              duration=0.1)
    assert later["cafaxc"] == pytest.approx(doubled.F_se, rel=1e-8, abs=1e-9 * p.f_max)


def _corrupt(path, how, other):
    data = path.read_bytes()
    if how == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif how == "empty":
        path.write_bytes(b"")
    elif how == "random bytes":
        path.write_bytes(np.random.default_rng(19).integers(0, 256, max(64, len(data) // 4), np.uint8).tobytes())
    else:  # "foreign": the other model's entry copied over this one
        shutil.copyfile(other, path)


def test_damaged_or_foreign_cache_entries_are_compiled_again(tmp_path, cold_start):
    """Issue 19 item 1: a truncated, emptied, random-bytes or foreign ``.nbc``/``.nbi`` file made every later run die
    with an unpickling traceback (or, foreign, run the other model's code). Now each gives at most one warning line
    naming the file, the entry is compiled again and rewritten, and the results equal a clean compile bitwise.
    The clean compile is `cold_start`'s (tests/conftest.py: `TWO_MODELS` in a fresh process, empty cache), copied."""
    from cafaxc.engines.disk_cache import MAGIC

    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "PYTHONWARNINGS"))}
    env.update(NUMBA_CACHE_DIR=str(tmp_path / "cache"))

    def run():
        done = subprocess.run([sys.executable, "-c", TWO_MODELS], env=env, capture_output=True, text=True,
                              timeout=900)
        assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
        return done.stdout, [line for line in done.stderr.splitlines() if line.strip()]

    clean, messages = cold_start["stdout"], cold_start["stderr"]
    assert messages == []
    shutil.copytree(cold_start["cache"], tmp_path / "cache")
    def entry(model, suffix):  # each kernel module's entries in a folder of their own (keyed on the module's bytes)
        (path,) = (tmp_path / "cache").rglob(f"model_{model}.simulate_prescribed-*{suffix}")
        return path

    # two damages per round, one on each model's entry: (cafaxc, hill) for the data files, then the indexes
    rounds = [(".nbc", "truncated", "empty"), (".nbc", "random bytes", "foreign"),
              (".nbi", "truncated", "empty"), (".nbi", "random bytes", "foreign")]
    for suffix, first, second in rounds:
        cafaxc_file, hill_file = entry("cafaxc", suffix), entry("hill", suffix)
        _corrupt(hill_file, second, other=cafaxc_file)  # before cafaxc's own damage: a foreign copy is intact
        _corrupt(cafaxc_file, first, other=hill_file)
        out, messages = run()
        assert out == clean, (suffix, first, second)  # never the other model's code, never a stale result
        assert len(messages) <= 2 and all("CompileCacheWarning" in m for m in messages), messages
        named = [path for path in (cafaxc_file, hill_file) if any(f"'{path}'" in m for m in messages)]
        assert len(named) == len(messages), messages  # one line per damaged file, naming it
        if suffix == ".nbc":
            assert len(messages) == 2  # every damaged data file is reported (the foreign one too)
        assert cafaxc_file in named  # truncated or random index/data: always reported
        for model in ("cafaxc", "hill"):  # rewritten: a checked data file again, and the next run is quiet
            assert entry(model, ".nbc").read_bytes().startswith(MAGIC)
        again, messages = run()
        assert again == clean and messages == [], messages
