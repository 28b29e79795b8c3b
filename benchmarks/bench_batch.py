"""Where 10,000 twitches in one `simulate_batch` spend their time beyond the members' integrations (goal ≤ 0.3 s).

Run: ``python benchmarks/bench_batch.py [--threads 2] [--members 10000]``. Prints, in cpu time (every thread of the
process; less disturbed by other load than the wall clock), the batch's cost per member beside one twitch's
compiled core alone (``benchtools.compiled_core``: the same integration, its outputs allocated per call), the
batch's minor page faults and system time, and the wall time; then the same for a batch written into the arrays
of the previous one (``out=``), the way a loop of batches (a sweep, a sampler) reuses its memory. A fresh batch's
extra cost is the operating system handing out the fresh pages of its outputs (states, MTU lengths, forces:
~240 MB for 10,000 twitches at 1 ms); a batch into an earlier one's arrays touches no fresh page (as a fresh one
does with glibc told to keep freed memory: ``MALLOC_MMAP_THRESHOLD_=4294967296 MALLOC_TRIM_THRESHOLD_=8589934592
MALLOC_TOP_PAD_=536870912 python benchmarks/bench_batch.py``).
"""
import argparse
import os
import resource
import sys
import time

import numpy as np

import cafaxc
from cafaxc.simulation import prepare

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchtools import compiled_core, median_time, print_table  # noqa: E402


def main(argv=None):
    import numba

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2, help="numba threads (default 2, the goal's)")
    parser.add_argument("--members", type=int, default=10_000, help="twitches in the batch (default 10000)")
    parser.add_argument("--repeat", type=int, default=3, help="timed batches (default 3)")
    args = parser.parse_args(argv)
    numba.set_num_threads(min(args.threads, numba.config.NUMBA_NUM_THREADS))
    human = cafaxc.preset("human-quadriceps")
    rng = np.random.default_rng(0)
    m = args.members
    vary = {k: getattr(human, k) * (1 + 0.1 * rng.standard_normal(m)) for k in ("tau_deact", "tau_fac", "tau_def")}

    def batch(out=None):
        return cafaxc.simulate_batch("cafaxc", human, cafaxc.Pulse(), vary=vary, out=out)

    def measure(fn):
        """(cpu s, wall s, minor page faults, system s) of one call, medians over the repeats."""
        fn()
        before = resource.getrusage(resource.RUSAGE_SELF)
        cpu = median_time(fn, repeat=args.repeat, warmup=0, clock=time.process_time)
        after = resource.getrusage(resource.RUSAGE_SELF)
        wall = median_time(fn, repeat=args.repeat, warmup=0)
        return (cpu, wall, (after.ru_minflt - before.ru_minflt) / args.repeat,
                (after.ru_stime - before.ru_stime) / args.repeat)

    fresh = measure(batch)
    previous = batch()
    reused = measure(lambda: batch(out=previous))
    core = median_time(compiled_core(prepare("cafaxc", human, cafaxc.Pulse(), None, 0.3, 0.001, None, None, None)),
                       repeat=300, clock=time.process_time)
    print(f"{m} twitches, {numba.get_num_threads()} numba threads, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.1f}")
    rows = [("one twitch's compiled core alone (cpu)", f"{core * 1e6:.1f} µs", "")]
    for label, (cpu, wall, faults, system) in (("batch", fresh), ("batch into the previous one's arrays (out=)",
                                                                  reused)):
        rows += [(f"{label}: cpu per member", f"{cpu / m * 1e6:.1f} µs",
                  f"{cpu:.3f} s for the batch, {(cpu / m / core - 1) * 100:+.0f} % over the core"),
                 (f"{label}: minor page faults, system time", f"{faults:.0f}, {system:.3f} s", ""),
                 (f"{label}: wall time", f"{wall:.3f} s", f"≤ 0.3 s with 2 threads (cpu / threads: "
                                                          f"{cpu / numba.get_num_threads():.3f} s)")]
    print_table(rows, "goal / note")


if __name__ == "__main__":
    main()
