"""The committed kernel modules (cafaxc/engines/generated): what the generator writes, equal bit for bit to the
flatten-at-run-time entries they replace, stale ones refused with one sentence, user models generated into the
user's kernel folder."""
import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numba
import numpy as np
import pytest

import cafaxc
from cafaxc.engines import compiled
from cafaxc.engines.generate import GENERATED, generate

ROOT = Path(cafaxc.__file__).resolve().parent
DATA = Path(__file__).resolve().parent / "data"


def test_committed_kernels_are_what_the_generator_writes(tmp_path):
    """Regenerated into a temporary folder, every module equals the committed one (else: run the generator)."""
    written = generate(tmp_path)
    assert {p.name for p in written} == {p.name for p in GENERATED.glob("*.py")}
    for path in written:
        committed = (GENERATED / path.name).read_text(encoding="utf-8")
        assert path.read_text(encoding="utf-8") == committed, (
            f"{path.name} differs from the committed module: run `python -m cafaxc.engines.generate`")


def _entry_reference():
    """tests/data/make_entry_reference.py, importable without tests/ being a package."""
    spec = importlib.util.spec_from_file_location("make_entry_reference", DATA / "make_entry_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("model, params", _entry_reference().CASES)
def test_generated_entries_equal_the_flattened_entries_bitwise(model, params):
    """Every entry kind equals, bit for bit, the flatten-at-run-time path's output stored by
    tests/data/make_entry_reference.py (which writes only when that path and the generated modules agree)."""
    maker = _entry_reference()
    reference = np.load(maker.REFERENCE)
    runs = maker.entry_runs(model, maker.parameters(model, params))
    stored = {name.split("__", 1)[1] for name in reference.files if name.startswith(f"{model}__")}
    assert set(runs) == stored, f"{model}: the entry kinds differ from the stored reference"
    for name, value in runs.items():
        assert value.tobytes() == reference[f"{model}__{name}"].tobytes(), (
            f"{model} {name}: the generated entry differs from the flattened one")


STALE = """
import sys
import cafaxc
try:
    cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Pulse(), duration=0.01)
except cafaxc.ParameterError as error:
    print(error)
    sys.exit(3)
"""


def test_an_edited_equation_without_regenerated_kernels_is_one_sentence(tmp_path):
    """A copy of the package with one equation file edited: the first simulation names the file and the command."""
    copy = tmp_path / "cafaxc"
    shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns("__pycache__"))
    source = copy / "equations" / "crossbridge.py"
    source.write_text(source.read_text(encoding="utf-8") + "\n# an edit\n", encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(tmp_path), NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    done = subprocess.run([sys.executable, "-c", STALE], env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 3, done.stderr
    assert done.stdout.strip() == ("the compiled kernels model_cafaxc.py are stale: "
                                   "src/cafaxc/equations/crossbridge.py "
                                   "changed since they were generated; run `python -m cafaxc.engines.generate`")


def test_a_user_model_runs_a_generated_file_in_the_kernel_folder(tmp_path, monkeypatch):
    """A user model's kernels are a file one can read, named by its code key, in the user's kernel folder."""
    import dataclasses

    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    user = dataclasses.replace(cafaxc.MODELS["hill"], name="mine")
    run = cafaxc.simulate(user, "human-quadriceps", cafaxc.Pulse(), duration=0.05)
    builtin = cafaxc.simulate("hill", "human-quadriceps", cafaxc.Pulse(), duration=0.05)
    assert run.F_se.tobytes() == builtin.F_se.tobytes()
    key = compiled.model_key(user)[0]
    path = tmp_path / "kernels" / f"user_{key}.py"
    assert compiled.user_module(user).__file__ == str(path)
    assert path.read_text(encoding="utf-8").startswith("# generated from the files in SOURCES below")


def test_an_unwritable_kernel_folder_compiles_the_user_model_for_the_process(tmp_path, monkeypatch):
    """A kernel folder that cannot be written (a read-only cache): one warning naming the file, and the model runs,
    bit for bit the built-in it copies, from its text in memory."""
    import dataclasses

    blocked = tmp_path / "blocked"
    blocked.write_text("a file where the cache folder should be")
    monkeypatch.setattr(numba.config, "CACHE_DIR", str(blocked))
    user = dataclasses.replace(cafaxc.MODELS["dm"], name="mine, unwritable")
    with pytest.warns(RuntimeWarning, match=r"cannot write the kernel module '.*blocked/kernels/user_\w+\.py'"):
        run = cafaxc.simulate(user, "human-quadriceps", cafaxc.Pulse(), duration=0.05)
    builtin = cafaxc.simulate("dm", "human-quadriceps", cafaxc.Pulse(), duration=0.05)
    assert run.F_se.tobytes() == builtin.F_se.tobytes()
