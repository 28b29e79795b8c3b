"""CaFaXC beside OpenSim 4.6's Millard2012EquilibriumMuscle on one isometric tetanus, each protocol stated.

Run: ``python benchmarks/bench_millard.py [--rounds 9] [--repeat 15]``. Prints a Markdown table and the one figure.

The task on both sides: the human-quadriceps muscle (F_max, ℓ_opt, tendon slack length of the preset) held at its
MTU length at 90°, excitation 1 for 0.3 s from rest (OpenSim: activation 0.01, `equilibrateMuscles`; CaFaXC: its
resting equilibrium, docs/model.md §10), error control at 1e-6 (OpenSim ``Manager.setIntegratorAccuracy(1e-6)``, its
default Runge–Kutta–Merson integrator; CaFaXC rtol 1e-6, atol 1e-9). OpenSim runs in a CHILD process (its bundled
CasADi clashes with PyPI casadi in one process) that stays alive for the whole benchmark: the parent alternates
rounds, the child timing OpenSim ``--repeat`` times, then the parent timing CaFaXC ``--repeat`` times, and every ratio
is the median over the rounds of the ratio of the two medians of one round. Both sides run on one thread; each call
is timed by its process's cpu time (``--clock cpu``, the default: what the call costs, little disturbed by other
processes) or by the wall clock (``--clock wall``). Absolute times on a shared machine move 3–5× within minutes; a
ratio of two measurements taken seconds apart moves much less, a ratio of cpu times less still.

What is inside each timer (OpenSim | CaFaXC):

* **integration only**: ``Manager.integrate(0.3)`` on an initialised manager (its output: the states at its own
  44 steps) | the compiled `simulate` entry alone on a prepared run (``benchtools.compiled_core``; output: 301
  samples at 1 ms, dense output);
* **one run of a built model** (THE figure): a fresh state (``initializeState``), activation and
  ``equilibrateMuscles``, a new ``Manager`` initialised, ``integrate(0.3)`` | ``cafaxc.simulate`` with its set-up
  memo cleared before each call (validation, inputs, resting equilibrium, integration, `Result`); the model object
  is built once, outside the timer, on both sides;
* ``cafaxc.simulate`` repeated on the same arguments (its set-up memoised: what `bench_scale.py` timed before);
* model build included (OpenSim: ``Model`` + body, joint, muscle, controller, ``initSystem``);
* OpenSim reporting every 1 ms like CaFaXC's output (``integrate`` called at each of 300 output times: each call
  restarts the integrator), for the record.

The row "outside its integration" is what CaFaXC's per-call Python costs and the ratio a call would reach with none
of it (OpenSim's whole run over CaFaXC's compiled entry alone): the ceiling of removing per-call overhead.

Why wall-clock ratios disagree (71× and 102× were measured that way, against 28× on a quiet machine): on a loaded
machine a ~2 ms OpenSim call is preempted by other processes far more often than a ~0.1 ms CaFaXC call, so its
wall time grows with the load (3.7× its cpu time at load average 10 here) while CaFaXC's stays at its cpu time.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchtools import compiled_core, median_time, print_table  # noqa: E402

OPENSIM_CHILD = textwrap.dedent("""
    import json, sys, time
    import opensim as osim
    a = json.loads(sys.argv[1])

    def build():
        model = osim.Model()
        model.setGravity(osim.Vec3(0, 0, 0))
        body = osim.Body("insertion", 1.0, osim.Vec3(0), osim.Inertia(1e-3))
        model.addBody(body)
        model.addJoint(osim.WeldJoint("weld", model.getGround(), osim.Vec3(0), osim.Vec3(0), body,
                                      osim.Vec3(-a["l_mt"], 0, 0), osim.Vec3(0)))
        muscle = osim.Millard2012EquilibriumMuscle("vasti", a["f_max"], a["l_opt"], a["l_slack"], 0.0)
        muscle.addNewPathPoint("origin", model.getGround(), osim.Vec3(0, 0, 0))
        muscle.addNewPathPoint("insertion", body, osim.Vec3(0, 0, 0))
        model.addForce(muscle)
        control = osim.PrescribedController()
        control.addActuator(muscle)
        control.prescribeControlForActuator("vasti", osim.Constant(1.0))
        model.addController(control)
        model.initSystem()
        return model, muscle

    def start(model, muscle):
        state = model.initializeState()
        muscle.setActivation(state, 0.01)
        model.equilibrateMuscles(state)
        manager = osim.Manager(model)
        manager.setIntegratorAccuracy(1e-6)
        state.setTime(0.0)
        manager.initialize(state)
        return manager

    def integrate(manager, report):
        if report is None:
            return manager.integrate(a["duration"])
        n = int(round(a["duration"] / report))
        for k in range(1, n + 1):
            state = manager.integrate(k * report)
        return state

    def build_and_run():
        built = build()  # the model must outlive its manager
        integrate(start(*built), None)

    def median(fn, repeat, clock):
        samples = []
        for _ in range(repeat):
            t = clock()
            fn()
            samples.append(clock() - t)
        return sorted(samples)[len(samples) // 2]

    model, muscle = build()
    manager = start(model, muscle)
    state = integrate(manager, None)  # warm-up
    steps = manager.getStatesTable().getNumRows() - 1  # one row per integrator step
    model.realizeDynamics(state)
    info = {"steps": steps, "force": muscle.getTendonForce(state), "version": osim.GetVersion()}
    print("JSON " + json.dumps(info), flush=True)
    for line in sys.stdin:
        repeat, clock_name = line.split()
        repeat = int(repeat)
        clock = time.process_time if clock_name == "cpu" else time.perf_counter
        managers = [start(model, muscle) for _ in range(repeat)]
        spans = []
        for m in managers:
            t = clock()
            integrate(m, None)
            spans.append(clock() - t)
        out = {"integrate": sorted(spans)[repeat // 2],
               "run": median(lambda: integrate(start(model, muscle), None), repeat, clock),
               "build_and_run": median(build_and_run, max(3, repeat // 3), clock),
               "run_1ms": median(lambda: integrate(start(model, muscle), 0.001), 3, clock)}
        print("JSON " + json.dumps(out), flush=True)
""")


class OpenSimChild:
    """The OpenSim side: a child process that times the Millard tetanus each time it is asked."""

    def __init__(self, params, duration=0.3):
        from cafaxc.models.initial import mtu_length_at
        from cafaxc.presets import default_angle

        args = {"f_max": params.f_max, "l_opt": params.l_opt, "l_slack": params.se_slack,
                "l_mt": mtu_length_at(params, default_angle(params)), "duration": duration}
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # the child needs only opensim
        self._cwd = tempfile.TemporaryDirectory()  # OpenSim writes opensim.log into its working directory
        self._proc = subprocess.Popen([sys.executable, "-c", OPENSIM_CHILD, json.dumps(args)], stdin=subprocess.PIPE,
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                                      cwd=self._cwd.name)
        self.info = self._answer()

    def _answer(self):
        for line in self._proc.stdout:
            if line.startswith("JSON "):
                return json.loads(line[5:])
        raise RuntimeError(f"the OpenSim child stopped: {self._proc.stderr.read().strip()[-400:]}")

    def times(self, repeat, clock):
        """Median seconds of each OpenSim protocol over ``repeat`` runs; ``clock``: "cpu" (process time) or "wall"."""
        self._proc.stdin.write(f"{repeat} {clock}\n")
        self._proc.stdin.flush()
        return self._answer()

    def close(self):
        self._proc.stdin.close()
        self._proc.wait(timeout=60)
        self._cwd.cleanup()


def cafaxc_times(params, repeat, clock):
    """Median seconds of each CaFaXC protocol over ``repeat`` calls (after one warm-up each); ``clock``: "cpu"
    (process time) or "wall"."""
    import cafaxc
    from cafaxc import simulation

    tetanus = cafaxc.Step()
    setup = simulation.prepare("cafaxc", params, tetanus, None, 0.3, 0.001, None, None, None)

    def uncached():
        simulation._cached.cache_clear()
        return cafaxc.simulate("cafaxc", params, tetanus)

    timer = time.process_time if clock == "cpu" else time.perf_counter
    return {"core": median_time(compiled_core(setup), repeat=repeat, warmup=1, clock=timer),
            "run": median_time(uncached, repeat=repeat, warmup=1, clock=timer),
            "memoised": median_time(lambda: cafaxc.simulate("cafaxc", params, tetanus), repeat=repeat, warmup=1,
                                    clock=timer)}


class SideBySide:
    """Alternating rounds of the OpenSim child and this process: medians per side, ratios as median over rounds."""

    def __init__(self, params, rounds=9, repeat=15, clock="cpu"):
        child = OpenSimChild(params)
        self.rounds = []
        self.clock = clock
        self.load = os.getloadavg()[0]
        try:
            for _ in range(rounds):
                self.rounds.append((child.times(repeat, clock), cafaxc_times(params, repeat, clock)))
        finally:
            child.close()
        self.load = max(self.load, os.getloadavg()[0])
        self.info = child.info

    def opensim(self, key):
        """Median over rounds of OpenSim protocol ``key`` (s)."""
        return statistics.median(r[0][key] for r in self.rounds)

    def cafaxc(self, key):
        """Median over rounds of CaFaXC protocol ``key`` (s)."""
        return statistics.median(r[1][key] for r in self.rounds)

    def ratio(self, os_key, cx_key):
        """Median over rounds of OpenSim time / CaFaXC time, and its range over the rounds as text."""
        values = sorted(r[0][os_key] / r[1][cx_key] for r in self.rounds)
        return statistics.median(values), f"{values[0]:.0f}–{values[-1]:.0f}"

    def figure(self):
        """THE figure: OpenSim's run of a built model over CaFaXC's, both with their per-run set-up."""
        return self.ratio("run", "run")[0]


def main(argv=None):
    import cafaxc

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=9, help="alternating OpenSim/CaFaXC rounds (default 9)")
    parser.add_argument("--repeat", type=int, default=15, help="timed calls per side and round (default 15)")
    parser.add_argument("--clock", choices=("cpu", "wall"), default="cpu",
                        help="cpu: each process's cpu time (default; less disturbed by other load), wall: wall time")
    args = parser.parse_args(argv)
    params = cafaxc.preset("human-quadriceps")
    result = cafaxc.simulate("cafaxc", params, cafaxc.Step())
    sbs = SideBySide(params, args.rounds, args.repeat, args.clock)

    def ratio(os_key, cx_key):
        value, spread = sbs.ratio(os_key, cx_key)
        return f"{value:.0f}× ({spread})"

    info = sbs.info
    print(f"OpenSim {info['version'].split('-')[0]}: {info['steps']} steps, tendon force {info['force']:.1f} N at "
          f"0.3 s; CaFaXC: {result.stats['steps']} steps, {result.stats['rhs_evaluations']} rhs evaluations, "
          f"tendon force {result.F_se[-1]:.1f} N; {args.rounds} rounds × {args.repeat} calls, "
          f"{os.cpu_count()} CPUs, load average up to {sbs.load:.1f}; {args.clock} time")
    ms = 1e3
    rows = [
        ("integration only: OpenSim Manager.integrate(0.3)", f"{sbs.opensim('integrate') * ms:.3f} ms", ""),
        ("  CaFaXC compiled entry alone (prepared run)", f"{sbs.cafaxc('core') * ms:.3f} ms",
         f"ratio {ratio('integrate', 'core')}"),
        ("one run of a built model: OpenSim initializeState + equilibrateMuscles + Manager + integrate",
         f"{sbs.opensim('run') * ms:.3f} ms", ""),
        ("  CaFaXC simulate(), set-up memo cleared (validation, inputs, rest state, run, Result)",
         f"{sbs.cafaxc('run') * ms:.3f} ms", f"**ratio {ratio('run', 'run')}**; goal ≥ 50×"),
        ("  CaFaXC outside its integration (set-up, rest state, Result: run − compiled entry)",
         f"{(sbs.cafaxc('run') - sbs.cafaxc('core')) * ms:.3f} ms",
         f"none of it: ratio {ratio('run', 'core')} (OpenSim's run over CaFaXC's compiled entry alone)"),
        ("  CaFaXC simulate() repeated, set-up memoised", f"{sbs.cafaxc('memoised') * ms:.3f} ms",
         f"ratio {ratio('run', 'memoised')} to the OpenSim run, {ratio('integrate', 'memoised')} to its integrate "
         "alone"),
        ("OpenSim model build included (Model, body, joint, muscle, controller, initSystem) + run",
         f"{sbs.opensim('build_and_run') * ms:.3f} ms", f"ratio {ratio('build_and_run', 'run')} to CaFaXC's run"),
        ("OpenSim run reporting every 1 ms (integrate called at each of 300 output times)",
         f"{sbs.opensim('run_1ms') * ms:.1f} ms", f"ratio {ratio('run_1ms', 'run')} to CaFaXC's run"),
    ]
    print_table(rows, "ratio (median over rounds; range) / goal")
    print(f"\nThe figure: CaFaXC is {sbs.figure():.0f}× faster than OpenSim's Millard muscle on one run of a built "
          "model (protocol: see the docstring).")


if __name__ == "__main__":
    main()
