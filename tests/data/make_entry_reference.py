"""Write ``entry_reference.npz``: every entry kind of seven models, run through the flatten-at-run-time path.

Before the kernels were files, each entry was flattened in memory at process start and handed to numba; the
generated modules (``cafaxc/engines/generated``) replaced that path and must give the same bits.
``tests/test_generated_kernels.py`` compares today's generated entries with these arrays (``tobytes`` equality).
This script computes the arrays twice, with the generated modules and with the old path (the kernels flattened in
memory and compiled by numba without a cache), refuses to write unless the two agree bit for bit, and then writes
them. Regenerate only after a deliberate numerical change, from the checkout that makes it:
``PYTHONPATH=src python tests/data/make_entry_reference.py``. Written at commit 25f0daa (main, 24 Dec 2026).
"""
from pathlib import Path

import numba
import numpy as np

import cafaxc
from cafaxc.engines import compiled
from cafaxc.engines.flatten import flatten

HERE = Path(__file__).resolve().parent
REFERENCE = HERE / "entry_reference.npz"
CASES = (("cafaxc", "human-quadriceps"), ("hill", "human-quadriceps"), ("dm", "human-quadriceps"),
         ("cafac", "human-quadriceps"), ("millard2012", None), ("thelen2003", None), ("degroote2016", None))


def parameters(model, preset):
    """The preset, or the muscle class's own default parameter set."""
    return preset if preset is not None else cafaxc.get_model(model).muscle_class.default()


def entry_runs(model, params):
    """Every entry kind of ``model`` through the public API, as named arrays: one run, a moving segment, a batch,
    members, the fibre velocity (the evaluate entry) and a separate forces table (the SciPy engine's)."""
    run = cafaxc.simulate(model, params, cafaxc.Pulse(), duration=0.05)
    out = {"simulate_F_se": run.F_se, "simulate_F_ce": run.F_ce, "simulate_l_ce": run.states["l_ce"],
           "forces_F_se": cafaxc.simulate(model, params, cafaxc.Pulse(), duration=0.02, engine="scipy").F_se}
    if model in ("hill", "dm", "cafaxc", "cafac"):
        seg = cafaxc.simulate(model, params, cafaxc.Pulse(), cafaxc.Segment(), duration=0.05)
        out.update(segment_F_se=seg.F_se, segment_l_mt=seg.l_mt, velocity=run.extra["velocity"]())
        batch = cafaxc.simulate_batch(model, params, cafaxc.Pulse(), vary={"f_max": [3000.0, 4000.0]}, duration=0.05)
        members = cafaxc.simulate_members(model, [(params, cafaxc.Pulse(), None), (params, cafaxc.Step(), None)],
                                          duration=0.05)
        out.update({f"batch_{i}": r.F_se for i, r in enumerate(batch)})
        out.update({f"members_{i}": r.F_se for i, r in enumerate(members)})
    return {name: np.asarray(value) for name, value in out.items()}


class InMemoryKernels:
    """A model's kernels compiled as before they were files: `flatten` in memory, handed to numba (no cache)."""

    def __init__(self, model):
        self.kernels = {k.name: k for k in compiled.model_kernels(model)}
        self.made = {}

    def __getattr__(self, name):
        if name not in self.made:
            k = self.kernels[name]
            self.made[name] = numba.njit(parallel=k.parallel, nogil=True, error_model="numpy")(flatten(k.fn, k.keep))
        return self.made[name]


def flattened_runs(model, params):
    """`entry_runs` with every entry compiled from the in-memory flattening instead of the generated modules."""
    saved = compiled.model_module, dict(compiled._MODULES), dict(compiled._ENTRIES)
    compiled.model_module, compiled._MODULES, compiled._ENTRIES = InMemoryKernels, {}, {}
    try:
        return entry_runs(model, params)
    finally:
        compiled.model_module, compiled._MODULES, compiled._ENTRIES = saved


def main():
    arrays = {}
    for model, preset in CASES:
        params = parameters(model, preset)
        generated, flattened = entry_runs(model, params), flattened_runs(model, params)
        assert generated.keys() == flattened.keys(), model
        for name, value in generated.items():
            if value.tobytes() != flattened[name].tobytes():
                raise SystemExit(f"{model} {name}: the generated entry differs from the flattened one; nothing written")
            arrays[f"{model}__{name}"] = value
    np.savez_compressed(REFERENCE, **arrays)
    print(f"wrote {REFERENCE} ({len(arrays)} arrays)")


if __name__ == "__main__":
    main()
