"""``cafaxc.opensim.run`` on the walking example: all 18 muscles in one parallel compiled call (issue 8 item 5).

Run: ``python benchmarks/bench_opensim_run.py [--data DIR] [--repeats N]`` — parameters, excitations and lengths
are read once (in memory), then, per model (median of the repeats after a warm-up):

* ``run``: parameters and lengths in memory to forces (every muscle through `cafaxc.simulate_members`,
  one numba ``prange`` call), its wall time and its cpu time (every thread; the machine's load inflates the
  wall time, the cpu time much less);
* the member inputs alone (the window's samples, every muscle's excitation and MTU-path interpolant built in one
  pass: ``Sampled.many``/``LengthTrajectory.many``);
* the compiled call alone (``simulate_members`` on the already-built member inputs; set-up included is only
  `cafaxc.simulation.prepare`, the tabulated inputs and the Results);
* one `cafaxc.simulate` per muscle after another (the previous implementation's serial path).

Models: cafaxc, hill, dm and ``opensim`` (each muscle as its own OpenSim class: Millard2012EquilibriumMuscle, cafaxc's
``millard2012`` model), each run's time also as a ratio to the cafaxc run measured in the same process. OpenSim's own
forward simulation of the same muscles (`cafaxc.opensim.forward.opensim_forward`, child process, cached; its
integration wall time as OpenSim measured it) is printed beside it when the ``opensim`` package is installed.
Prints a Markdown table with the integrator work per muscle. ``bench_opensim.py`` times OpenSim beside it.
"""
import argparse
import os
import sys
import time

import numpy as np

from cafaxc import simulate, simulate_members
from cafaxc.data import resolve_data_dir
from cafaxc.opensim import import_model, lengths_from_storage, read_storage, run
from cafaxc.opensim.excitations import excitations_from
from cafaxc.opensim.motion import member_inputs

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchtools import median_time  # noqa: E402



def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    data = resolve_data_dir(args.data)
    if data is None:
        raise SystemExit("no data directory: pass --data DIR or set CAFAXC_DATA")
    gait = data / "opensim" / "gait10dof18musc"
    model = import_model(gait / "subject01.osim")
    controls = read_storage(gait / "walk_subject_controls.sto")
    lengths = lengths_from_storage(gait / "walk_subject_MuscleAnalysis_Length.sto", list(model.muscles))
    cpus = os.cpu_count() or 1
    print(f"{len(model.muscles)} muscles, {controls.time[0]:.3g}–{controls.time[-1]:.3g} s, "
          f"{controls.time.size} output times, {cpus} CPUs, load average {os.getloadavg()[0]:.1f}")
    print("| model | run (s) | run / cafaxc run | run cpu (s) | member inputs (s) | compiled call + prepare (s) | "
          "one simulate per muscle, serial (s) | steps per muscle | rejected | rhs evaluations |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    baseline = None
    for kind in ("cafaxc", "hill", "dm", "opensim"):
        r = run(model, None, controls, kind, lengths=lengths)  # warm-up: numba compilation / cache load
        t_out = r.results[r.muscles[0]].t
        inputs = member_inputs(model, r.muscles, excitations_from(controls, r.muscles), lengths, r.time[0],
                                r.time[-1])  # the members run() builds
        members = [inputs[m] for m in r.muscles]
        member_kind, start = kind, None
        if kind == "opensim":  # every muscle of this model is a Millard2012EquilibriumMuscle, started as run() does
            member_kind, start = "millard2012", "excitation"
            members = [(model.native[m], e, mtu) for m, (_, e, mtu) in zip(r.muscles, members)]
        t_run = median_time(lambda: run(model, None, controls, kind, lengths=lengths), args.repeats, warmup=0)
        cpu_run = median_time(lambda: run(model, None, controls, kind, lengths=lengths), args.repeats, warmup=0,
                              clock=time.process_time)
        exc = excitations_from(controls, r.muscles)
        t_inputs = median_time(lambda: member_inputs(model, r.muscles, exc, lengths, r.time[0], r.time[-1]),
                               args.repeats, warmup=0)
        t_members = median_time(lambda: simulate_members(member_kind, members, t_out=t_out, initial=start),
                                args.repeats, warmup=0)
        t_serial = median_time(lambda: [simulate(member_kind, *member, t_out=t_out, initial=start) for member in members],
                               max(1, args.repeats // 2), warmup=1)  # warm-up: the simulate entry loads
        stats = {k: np.mean([res.stats[k] for res in r.results.values()]) for k in ("steps", "rejected",
                                                                                      "rhs_evaluations")}
        baseline = t_run if baseline is None else baseline
        print(f"| {kind} | {t_run:.4f} | {t_run / baseline:.2f} | {cpu_run:.4f} | {t_inputs:.4f} | {t_members:.4f} | {t_serial:.3f} | "
              f"{stats['steps']:.0f} | "
              f"{stats['rejected']:.0f} | {stats['rhs_evaluations']:.0f} |")
    from cafaxc.opensim.forward import OpenSimError, opensim_forward

    try:
        fwd = opensim_forward(gait / "subject01.osim", gait / "walk_subject_Kinematics_q.sto",
                              gait / "walk_subject_controls.sto")
        print(f"\nOpenSim {fwd.info['opensim_version']} forward simulation of the same muscles (Manager.integrate, "
              f"accuracy {fwd.info['accuracy']:g}, child process, cached): {fwd.info['integrate_seconds']:.1f} s "
              f"integration wall time, {fwd.info['integrator_steps']} steps")
    except OpenSimError as err:
        print(f"\nOpenSim forward simulation not measured: {err}")


if __name__ == "__main__":
    main()
