"""Shared by the benchmark scripts: the median time of a call, a fresh-process timing, the compiled core of a run,
the Markdown table."""
import os
import statistics
import subprocess
import sys
import time

import numpy as np


def median_time(fn, repeat=50, warmup=3, clock=time.perf_counter):
    """Median time of ``fn()`` in s over ``repeat`` calls after ``warmup`` untimed ones.

    ``clock``: wall time by default; ``time.process_time`` gives the cpu time of every thread of the process.
    """
    for _ in range(warmup):
        fn()
    samples = []
    for _ in range(repeat):
        t = clock()
        fn()
        samples.append(clock() - t)
    return statistics.median(samples)


def compiled_core(setup, rtol=1e-6, atol=1e-9, h_max=np.inf, max_steps=10**6):
    """A zero-argument callable running ``setup``'s compiled `simulate` entry alone (no Python set-up, no Result).

    Like `cafaxc.simulate`, it allocates the entry's outputs (states, statistics, MTU length, forces) per call.
    """
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import RunTables

    run = entries(setup.model, setup.segment).simulate
    n_t, n_x = setup.t_out.size, setup.x0.size

    def core():
        l_mt = np.empty(n_t) if setup.segment else setup.l_mt(None)
        return run(setup.x0, setup.t_out, setup.segments, setup.smooth, setup.p, setup.inputs, rtol, atol, h_max,
                   max_steps, np.full((n_t, n_x), np.nan), np.zeros(3, np.int64), RunTables(l_mt, np.empty((n_t, 3))))

    return core


def fresh_process(code, env=None):
    """Wall time in s of ``python -c code`` in a new interpreter, with ``env`` added to the environment."""
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, env={**os.environ, **(env or {})})
    return time.perf_counter() - t


def print_table(rows, goal_header="goal"):
    """Print (measurement, value, goal) rows as the Markdown table the README quotes."""
    print(f"| measurement | this machine | {goal_header} |")
    print("|---|---|---|")
    for name, value, goal in rows:
        print(f"| {name} | {value} | {goal} |")


def walk_files(data=None):
    """(model .osim, IK .mot, ID .sto) of the Gait10dof18musc walk in the data directory ``data`` (default:
    CAFAXC_DATA, then ../shared/data); SystemExit with one sentence if there is none."""
    from cafaxc.data import resolve_data_dir

    folder = resolve_data_dir(data)
    if folder is None:
        raise SystemExit("no data directory: pass --data DIR or set CAFAXC_DATA")
    gait = folder / "opensim" / "gait10dof18musc"
    return [gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto"]
