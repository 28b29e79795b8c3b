"""A fresh process with a filled compile cache: ``import cafaxc`` to the first `simulate` result (goal ≤ 0.8 s).

Run: ``python benchmarks/bench_warm_start.py [--processes 7]``. One fresh interpreter fills an empty temporary numba
cache (its first call compiles); then ``--processes`` fresh interpreters on that cache each time

* as a user runs it: ``import cafaxc`` then ``cafaxc.simulate('cafaxc', 'human-quadriceps', cafaxc.Step())``
  (wall time from before the import to the result; medians over the processes), and the whole process as the
  parent sees it (interpreter start and exit included);
* the same work step by step, in the same number of other fresh processes (the order changed so that each piece
  is timed alone): ``import numba``, the rest of ``import cafaxc``, ``import scipy.optimize`` (SciPy's root finders
  of the preset's derived values and of the resting equilibrium), the preset's derived values, then the first
  ``simulate`` (of it, timed alone: looking up the compiled entries, `cafaxc.engines.compiled.entries`, which
  imports the model's generated kernel module and checks the hashes of the files it was generated from; numba then
  loads its code from the cache at the first call), and a second call.

The processes of the two kinds alternate, so both see the same load. Absolute times on a shared machine move 3–5×
between hours: quote the load average printed with them.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

USER = """
import json, time
t0 = time.perf_counter()
import cafaxc
t1 = time.perf_counter()
cafaxc.simulate('cafaxc', 'human-quadriceps', cafaxc.Step())
t2 = time.perf_counter()
print(json.dumps({"import cafaxc": t1 - t0, "first simulate": t2 - t1, "import to result": t2 - t0}))
"""

STEPS = """
import json, time
t = [time.perf_counter()]
import numba
t.append(time.perf_counter())
import cafaxc
t.append(time.perf_counter())
import scipy.optimize
t.append(time.perf_counter())
params = cafaxc.preset('human-quadriceps')
params.q_hat, params.se_shape
t.append(time.perf_counter())
from cafaxc.engines.compiled import entries
entries(cafaxc.get_model('cafaxc'), False).simulate
t.append(time.perf_counter())
cafaxc.simulate('cafaxc', params, cafaxc.Step())
t.append(time.perf_counter())
cafaxc.simulate('cafaxc', params, cafaxc.Step(), duration=0.31)
t.append(time.perf_counter())
names = ["import numba", "import cafaxc (the rest)", "import scipy.optimize", "derived values (q_hat, se_shape)",
         "compiled entry looked up (its generated module imported)", "first simulate (the rest: numba loads the cached code)", "a second simulate"]
print(json.dumps({n: b - a for n, a, b in zip(names, t, t[1:])}))
"""


def _child(code, env):
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    whole = time.perf_counter() - start
    return json.loads(out.stdout.strip().splitlines()[-1]), whole


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--processes", type=int, default=7, help="fresh processes of each kind (default 7)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        _, cold = _child(USER, env)  # fills the cache
        load = os.getloadavg()[0]
        user, steps, wholes = [], [], []
        for _ in range(args.processes):
            timing, whole = _child(USER, env)
            user.append(timing)
            wholes.append(whole)
            steps.append(_child(STEPS, env)[0])
        load = max(load, os.getloadavg()[0])
    print(f"{args.processes} fresh processes of each kind, {os.cpu_count()} CPUs, load average up to {load:.1f}; "
          f"the process that filled the cache: {cold:.2f} s")
    print("| measurement (median over the processes) | this machine | goal |")
    print("|---|---|---|")
    for name in user[0]:
        value = statistics.median(u[name] for u in user)
        print(f"| {name} | {value:.3f} s | {'≤ 0.8 s' if name == 'import to result' else ''} |")
    print(f"| the whole process (interpreter start and exit included) | {statistics.median(wholes):.3f} s | |")
    for name in steps[0]:
        print(f"|   step by step: {name} | {statistics.median(s[name] for s in steps):.3f} s | |")


if __name__ == "__main__":
    main()
