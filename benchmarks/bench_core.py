"""Speed of the core engines against a SciPy baseline run in the same process (issue: core, 'Speed').

Run: ``python benchmarks/bench_core.py`` (prints a Markdown table; medians over repeated runs after warm-up).
The baseline integrates the same equations with SciPy ``solve_ivp`` (LSODA), through a plain-Python right-hand
side with ``math`` calls (``plain_rhs.py``), checked here against the library's right-hand side to 1e-12; the
same LSODA run through the library's right-hand side (the backend dispatch) is timed beside it for reference.
"""
import os
import statistics
import sys
import tempfile

import numpy as np

import cafaxc
from cafaxc.engines.compiled import system_for
from cafaxc.equations.crossbridge import huxley_force_velocity
from cafaxc.simulation import prepare
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchtools import compiled_core, fresh_process, median_time, print_table  # noqa: E402
from plain_rhs import cafaxc_rhs, constants  # noqa: E402




def check_plain_rhs(setup, k, rtol=1e-12):
    """The plain baseline rhs equals the library's (plain-Python, dispatching) rhs along a tetanus, to ``rtol``."""
    system = system_for(setup.model, setup.segment)
    run = cafaxc.simulate("cafaxc", setup.params, cafaxc.Step())
    x_table = np.column_stack([run[n] for n in setup.model.state_names])
    worst = 0.0
    for t, x in zip(run.t[::10], x_table[::10]):
        library = np.empty(x.size)
        system(t, 0.0, x, setup.p, setup.inputs, library)
        plain = np.array(cafaxc_rhs(t, x, k))
        scale = np.maximum(np.abs(library), 1e-300)
        worst = max(worst, float(np.max(np.abs(plain - library) / scale)))
    if worst > rtol:
        raise SystemExit(f"plain baseline rhs differs from the library's by {worst:.3g} (relative) > {rtol}")
    return worst


def main():
    rows = []
    human = cafaxc.preset("human-quadriceps")
    tetanus = cafaxc.Step()

    scipy_setup = prepare("cafaxc", human, tetanus, None, 0.3, 0.001, None, None, None)
    k = constants(human, float(scipy_setup.l_mt(None)[0]))
    check_plain_rhs(scipy_setup, k)

    def baseline():
        s = scipy_setup
        return solve_ivp(cafaxc_rhs, (0.0, s.t_end), s.x0, method="LSODA", rtol=1e-6, atol=1e-9, t_eval=s.t_out,
                         args=(k,))

    system = system_for(scipy_setup.model, False)

    def dispatching_rhs(t, x):
        out = np.empty(x.size)
        system(t, 0.0, x, scipy_setup.p, scipy_setup.inputs, out)
        return out

    def dispatch():
        s = scipy_setup
        return solve_ivp(dispatching_rhs, (0.0, s.t_end), s.x0, method="LSODA", rtol=1e-6, atol=1e-9, t_eval=s.t_out)

    t_scipy = median_time(baseline, repeat=7, warmup=1)
    t_dispatch = median_time(dispatch, repeat=7, warmup=1)
    t_cafaxc = median_time(lambda: cafaxc.simulate("cafaxc", human, tetanus))
    t_hill = median_time(lambda: cafaxc.simulate("hill", human, tetanus))
    t_dm = median_time(lambda: cafaxc.simulate("dm", human, tetanus))
    rows.append(("CaFaXC human tetanus 0.3 s, simulate()", f"{t_cafaxc * 1e3:.3f} ms", "<= 0.2 ms"))
    rows.append(("SciPy LSODA baseline, same equations in plain Python (`math`)", f"{t_scipy * 1e3:.2f} ms", ""))
    rows.append(("  (SciPy LSODA through the library's dispatching rhs)", f"{t_dispatch * 1e3:.2f} ms", ""))
    rows.append(("speed-up over the baseline", f"{t_scipy / t_cafaxc:.0f}x", ">= 20x"))
    rows.append(("Hill human tetanus, simulate()", f"{t_hill * 1e3:.3f} ms", "<= 0.1 ms"))
    rows.append(("CaFaXC / Hill", f"{t_cafaxc / t_hill:.2f}", "<= 2"))
    rows.append(("DM human tetanus, simulate()", f"{t_dm * 1e3:.3f} ms", ""))

    # compiled core alone (no Python set-up): what a batch member or an inner loop pays
    t_core = median_time(compiled_core(scipy_setup), repeat=200)
    hs = prepare("hill", human, tetanus, None, 0.3, 0.001, None, None, None)
    t_hcore = median_time(compiled_core(hs), repeat=200)
    rows.append(("CaFaXC tetanus, compiled core only", f"{t_core * 1e3:.3f} ms", ""))
    rows.append(("Hill tetanus, compiled core only", f"{t_hcore * 1e3:.3f} ms", ""))

    t_hux = median_time(lambda: cafaxc.simulate("huxley", human, tetanus), repeat=5, warmup=1)
    rows.append(("full Huxley (20,000 bins) tetanus 0.3 s", f"{t_hux:.3f} s", "<= 0.5 s"))

    v = -2.0
    opts = cafaxc.ModelOptions(fixed_overlap=1.0, no_tendon=True, maximal=True)
    ramp = cafaxc.Ramp(velocity=v * human.l_opt)
    duration = 30.0 / (abs(v) / human.gamma)

    def ramp_run(step=5e-5):
        return cafaxc.simulate("huxley", human, cafaxc.Constant(1.0), ramp, duration=duration, options=opts,
                               initial={"a": 1.0}, huxley_step=step)

    t_ramp = median_time(ramp_run, repeat=5, warmup=1)
    exact = huxley_force_velocity(v, human.gamma, human.f1, human.g1, human.g2, human.g3)
    err = abs(ramp_run().F_ce[-1] / human.f_max - exact) / exact
    rows.append((f"full Huxley 2 l_opt/s shortening ramp ({duration * 1e3:.0f} ms)", f"{t_ramp:.3f} s", "<= 2 s"))
    rows.append(("  its steady force error vs analytic §6.1", f"{err * 100:.4f} %", "<= 0.5 %"))
    t_hux_tendon_ramp = median_time(lambda: cafaxc.simulate("huxley", human, cafaxc.Step(),
                                                            cafaxc.Ramp(velocity=-2 * human.l_opt, hold=0.3,
                                                                        duration=0.1), duration=0.4),
                                    repeat=3, warmup=1)
    rows.append(("full Huxley tetanus + 2 l_opt/s MTU ramp with tendon (0.4 s)", f"{t_hux_tendon_ramp:.3f} s", ""))

    rng = np.random.default_rng(0)
    m = 10_000
    vary = {k: val * (1 + 0.1 * rng.standard_normal(m)) for k, val in
            (("tau_deact", human.tau_deact), ("tau_fac", human.tau_fac), ("tau_def", human.tau_def))}
    t_batch = median_time(lambda: cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary=vary), repeat=5,
                          warmup=1)
    rows.append(("10,000 CaFaXC twitches, perturbed time constants", f"{t_batch:.3f} s", "<= 1 s"))

    t_import = statistics.median(fresh_process("import cafaxc") for _ in range(5))
    rows.append(("`import cafaxc` (fresh process)", f"{t_import:.2f} s", "<= 1 s"))
    code = "import cafaxc; cafaxc.simulate('cafaxc', 'human-quadriceps', cafaxc.Step())"
    with tempfile.TemporaryDirectory() as cache:
        t_cold = fresh_process(code, {"NUMBA_CACHE_DIR": cache})
        t_warm = statistics.median(fresh_process(code, {"NUMBA_CACHE_DIR": cache}) for _ in range(3))
    rows.append(("first CaFaXC call, empty compile cache (fresh process)", f"{t_cold:.2f} s", "<= 3 s"))
    rows.append(("first CaFaXC call, cached compilation (fresh process)", f"{t_warm:.2f} s", ""))

    print_table(rows)


if __name__ == "__main__":
    main()
