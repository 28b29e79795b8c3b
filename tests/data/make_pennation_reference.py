"""Write ``pennation_zero_reference.npz``: outputs of the code BEFORE the pennation stage existed (commit eed4029).

The pennation stage must leave every zero-pennation result bit-for-bit unchanged (issue 8 item 2); the test
``tests/test_opensim_pennation.py`` compares today's runs with these arrays using ``np.array_equal``.
Regenerate only if a deliberate numerical change elsewhere moves these runs, from a checkout WITHOUT that
change's pennation dependence, e.g. ``PYTHONPATH=src python tests/data/make_pennation_reference.py``.
Regenerated once: commit eed4029 plus the DP5 relaxation step cap (engines/dopri.py RELAX_*, which moves the
two ramp runs), applied to that pre-pennation checkout. Regenerated again for the exact excitation-driven state
(dopri5 ``driven``, which moves every run but the Huxley one) from the current code: with that treatment switched
off (``driven`` returning −1) the current code still reproduced the previous arrays bit for bit, so the pennation
stage's zero-pennation identity held before the regeneration; the treatment touches only how the activation state
is advanced, never the pennation terms.
"""
from pathlib import Path

import numpy as np

import cafaxc
from cafaxc import Pulse, Ramp, simulate

RUNS = {  # name -> (model, preset, excitation, mtu, duration, extra keywords)
    "hill_twitch": ("hill", "human-quadriceps", Pulse(), 90.0, 0.15, {}),
    "dm_ramp": ("dm", "human-quadriceps", 1.0, Ramp(velocity=-0.05, hold=0.05, duration=0.05), 0.15, {}),
    "cafaxc_twitch": ("cafaxc", "human-quadriceps", Pulse(), 40.0, 0.15, {}),
    "cafaxc_ramp": ("cafaxc", "mouse-edl", 1.0, Ramp(velocity=0.005, hold=0.05, duration=0.05), 0.15, {}),
    "huxley_tetanus": ("huxley", "human-quadriceps", 1.0, 90.0, 0.05, {}),
}


def run_all():
    out = {}
    for name, (model, params, exc, mtu, duration, kw) in RUNS.items():
        r = simulate(model, params, exc, mtu, duration=duration, dt=0.001, **kw)
        out[f"{name}__F_se"] = r.F_se
        for s, v in r.states.items():
            out[f"{name}__{s}"] = v
    return out


if __name__ == "__main__":
    path = Path(__file__).with_name("pennation_zero_reference.npz")
    np.savez(path, **run_all())
    print(f"wrote {path} from {cafaxc.__file__}")
