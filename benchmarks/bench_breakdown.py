"""Where the time of one CaFaXC run goes (issue 9, 'Speed'): prints a Markdown table.

Run: ``python benchmarks/bench_breakdown.py`` (about 30 s after compilation).

* the compiled core (`benchtools.compiled_core`) of a tetanus and a twitch, with steps and right-hand-side
  evaluations, and the same run with 2 output times instead of 301 (the steps do not depend on the outputs, so the
  difference is the dense output and the forces table);
* one evaluation of the system callback (excitation and MTU path lookup, right-hand side) timed in a compiled loop
  over the run's own output states, times the run's evaluation count: the share of the core spent in it;
* `simulate` minus the compiled core: Python set-up, argument unboxing and the `Result`;
* which state's error limits the steps: each state's share of the squared error norm over the accepted and
  rejected steps, and the evaluations when that state's error is left out of the norm (what an exact treatment of
  the state could save at most), from dopri5's own code run as plain Python with an instrumented error norm.

Timings are the 10th percentile and the median of many calls, measured round-robin (the machine is shared);
counts are exact.
"""
import os
import sys
import time
import types

import numba
import numpy as np

import cafaxc
from cafaxc.engines import compiled, dopri
from cafaxc.engines.flatten import flatten
from cafaxc.ops import borrowed
from cafaxc.simulation import prepare

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchtools import compiled_core, print_table  # noqa: E402

PROTOCOLS = {"tetanus": cafaxc.Step(), "twitch": cafaxc.Pulse()}


def interleaved(fns, rounds=40, calls=10, warmup=20):
    """{name: (10th percentile, median)} of each callable's wall time in s, measured round-robin (``calls`` calls of
    each per round) so that a change in the machine's load reaches every callable alike."""
    for fn in fns.values():
        for _ in range(warmup):
            fn()
    samples = {name: [] for name in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            for _ in range(calls):
                t = time.perf_counter()
                fn()
                samples[name].append(time.perf_counter() - t)
    return {name: (sorted(v)[len(v) // 10], sorted(v)[len(v) // 2]) for name, v in samples.items()}


def system_loop(system):
    """A compiled loop calling ``system`` on every row of a state table (borrowed, as dopri5 passes its arrays),
    flattened like the entries: the system a call of its own, its callees inlined at source level."""

    def loop(states, times, p, inp, repeat):
        out = np.empty(states.shape[1])
        states, p, out = borrowed(states), borrowed(p), borrowed(out)
        acc = 0.0
        for _ in range(repeat):
            for j in range(states.shape[0]):
                system(times[j], 0.0, states[j], p, inp, out)
                for i in range(out.size):
                    acc += out[i]
        return acc

    return numba.njit(flatten(loop, keep=(system,)))  # as the entries compile it (cafaxc.engines.compiled)


def rhs_call(setup, run, repeat=20):
    """(zero-argument callable, number of system evaluations it makes) over the run's own states."""
    system = compiled.system_for(setup.model, setup.segment)
    loop = system_loop(system)
    states = np.ascontiguousarray(np.column_stack([run[n] for n in setup.model.state_names]))
    return (lambda: loop(states, setup.t_out, setup.p, setup.inputs, repeat)), repeat * states.shape[0]


def error_shares(setup):
    """(share of the squared error norm per state, evaluations with each state's error left out) of one run."""
    model = setup.model
    system = compiled.system_for(model, setup.segment)
    driven = compiled._driven(model.state_names.index(model.activation_states[0]))

    def run(drop):
        rows = []

        def error_norm(err, x, x_new, rtol, atol):
            terms = np.array([(err[i] / (atol + rtol * max(abs(x[i]), abs(x_new[i])))) ** 2 for i in range(x.size)])
            rows.append(terms)
            if drop is not None:
                terms[drop] = 0.0
            return np.sqrt(terms.sum() / x.size)

        scope = dict(dopri.dopri5.__globals__, system=system, relax=model.relaxations, driven=driven,
                     finish=lambda x_out, p, out: None, _error_norm=error_norm)
        integrate = types.FunctionType(dopri.dopri5.__code__, scope, "instrumented")
        stats = np.zeros(3, np.int64)
        status, _, _ = integrate(setup.x0, setup.t_out, setup.segments, setup.smooth, setup.p, setup.inputs, 1e-6,
                                 1e-9, np.inf, 10**6, np.full((setup.t_out.size, setup.x0.size), np.nan), stats, None)
        assert status == 0
        return np.array(rows), int(stats[2])

    rows, _ = run(None)
    share = np.mean(rows / np.maximum(rows.sum(axis=1, keepdims=True), 1e-300), axis=0)
    without = [run(i)[1] for i in range(setup.x0.size)]
    return share, without


def main():
    human = cafaxc.preset("human-quadriceps")
    rows = []
    for name, excitation in PROTOCOLS.items():
        setup = prepare("cafaxc", human, excitation, None, 0.3, 0.001, None, None, None)
        run = cafaxc.simulate("cafaxc", human, excitation)
        evals = run.stats["rhs_evaluations"]
        few = prepare("cafaxc", human, excitation, None, 0.3, 0.001, np.array([0.0, 0.3]), None, None)
        loop, calls = rhs_call(setup, run)
        t = interleaved({"core": compiled_core(setup), "few": compiled_core(few),
                         "sim": lambda: cafaxc.simulate("cafaxc", human, excitation), "rhs": loop})
        core, core_few, sim = t["core"], t["few"], t["sim"]
        rhs = (t["rhs"][0] / calls, t["rhs"][1] / calls)
        us = "{:.1f} / {:.1f} us".format
        rows.append((f"{name}: compiled core, 301 outputs (p10 / median)", us(core[0] * 1e6, core[1] * 1e6),
                     f"{run.stats['steps']} steps, {run.stats['rejected']} rejected, {evals} rhs evaluations"))
        rows.append((f"{name}: compiled core, 2 outputs", us(core_few[0] * 1e6, core_few[1] * 1e6),
                     "difference: dense output + forces table"))
        rows.append((f"{name}: one system evaluation (p10 / median)", "{:.0f} / {:.0f} ns".format(rhs[0] * 1e9,
                                                                                               rhs[1] * 1e9),
                     f"x {evals} = {rhs[0] * evals * 1e6:.1f} us, {rhs[0] * evals / core[0] * 100:.0f} % of the core"))
        rows.append((f"{name}: core outside the evaluations", f"{(core[0] - rhs[0] * evals) * 1e6:.1f} us",
                     f"{(core[0] - rhs[0] * evals) / (run.stats['steps'] + run.stats['rejected']) * 1e9:.0f} ns "
                     "per attempted step (p10s)"))
        rows.append((f"{name}: simulate() minus the core (Python)", f"{(sim[0] - core[0]) * 1e6:.1f} us",
                     f"simulate() {us(sim[0] * 1e6, sim[1] * 1e6)}"))
        share, without = error_shares(setup)
        for i, state in enumerate(setup.state_names):
            rows.append((f"{name}: error-norm share of {state}", f"{share[i] * 100:.1f} %",
                         f"{without[i]} evaluations without its error (now {evals})"))
    print_table(rows, "note")


if __name__ == "__main__":
    main()
