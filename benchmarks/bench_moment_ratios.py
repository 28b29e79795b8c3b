"""The 18 CaFaXC muscles of Gait10dof18musc solved in the default form and in the DM closure's lifted form.

Run: ``OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 python benchmarks/bench_moment_ratios.py [--data DIR]
[--forms default,lifted] [--t0 0.62] [--t1 1.0] [--dt 0.02] [--lead-in S] [--max-seconds 300] [--timing]``.

Each form (``cafaxc.opensim.solve`` with its defaults for CaFaXC; ``lifted``: ``moment_ratios=True``, Q1/Q0 and
Q2/Q0 the variables, `cafaxc.control.redundancy.solve_joints`) is solved once, one after the other, each IPOPT call
capped at ``--max-seconds`` of CPU time; per form one line: converged, IPOPT status, iterations (of every barrier
update tried), CPU seconds of the process (the solve and its set-up), the objective recomputed from the solution
(Σ u² and 1000 Σ (τ/RMS)² integrated over the window's nodes by the trapezoidal rule and divided by its duration,
plus 10 × the mean Σ (u_{i+1} − u_i)²: the solve's own cost), the largest moment-balance residual (units of each
coordinate's ID RMS) and each reserve as a % of its coordinate's ID RMS. ``--timing``: IPOPT's own timing
statistics (``print_timing_statistics``) printed by IPOPT after each call, with the Lagrangian Hessian's and the
constraint Jacobian's evaluation times: the cost per iteration of each form. Compare CPU seconds and iterations,
not wall time, while the machine is shared.

Measured (24 Dec, evening): docs/guide/opensim.md, "Where the curvature is".
"""
import json
import time

import numpy as np

from benchtools import Parser, check_lead_in, check_spacing, data_folder, names, number, one_line_errors
from cafaxc.opensim import solve

FORMS = {"default": False, "lifted": True}  # form -> moment_ratios


def objective(solution, reserve_weight=1000.0, smoothing=10.0):
    """The joint solve's cost (excitation2) of a `JointSolution` over its nodes."""
    t = solution.t
    weights = np.zeros(t.size)
    weights[:-1] += np.diff(t) / 2
    weights[1:] += np.diff(t) / 2
    weights /= t[-1] - t[0]
    rms = np.maximum(np.sqrt(np.mean(solution.moments ** 2, axis=0)), 1e-9)
    effort = np.sum((solution.excitation ** 2).sum(axis=1) * weights)
    reserves = reserve_weight * np.sum(((solution.reserves / rms) ** 2).sum(axis=1) * weights)
    return float(effort + reserves + smoothing * np.sum(np.diff(solution.excitation, axis=0) ** 2) / (t.size - 1))


@one_line_errors
def main():
    ap = Parser(prog="bench_moment_ratios.py", description=__doc__.splitlines()[0])
    ap.add_argument("--data", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    ap.add_argument("--forms", type=names("--forms", FORMS, "form"), default=list(FORMS),
                    help="comma-separated forms: default, lifted (default both)")
    ap.add_argument("--t0", type=number("--t0"), default=0.62, help="window start, s")
    ap.add_argument("--t1", type=number("--t1"), default=1.0, help="window end, s (1.85: the whole right gait cycle)")
    ap.add_argument("--dt", type=number("--dt", positive=True), default=0.02, help="node spacing, s")
    ap.add_argument("--lead-in", type=number("--lead-in", minimum=0), default=None, metavar="S",
                    help="seconds solved from rest before --t0, discarded")
    ap.add_argument("--max-seconds", type=number("--max-seconds", positive=True), default=300.0,
                    help="CPU-time cap of each IPOPT call, s")
    ap.add_argument("--timing", action="store_true", help="IPOPT's timing statistics after each call")
    args = ap.parse_args()
    if not args.t1 > args.t0:
        ap.error(f"--t1 {args.t1:g} s must be after --t0 {args.t0:g} s")
    check_spacing(ap, args.dt, args.t0, args.t1)
    forms = args.forms
    gait = data_folder(ap, args.data) / "opensim" / "gait10dof18musc"
    files = [gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto"]
    check_lead_in(ap, args.lead_in, args.t0, files[1:])  # before the static optimization fills the caches
    ipopt = {"max_cpu_time": args.max_seconds}
    if args.timing:
        ipopt.update({"print_timing_statistics": "yes", "print_level": 3})
    extra = {} if args.lead_in is None else {"lead_in": args.lead_in}
    solve(*files, model="so", t0=args.t0, t1=args.t1)  # fills the moment-arm cache (untimed)
    for form in forms:
        cpu = time.process_time()
        result = solve(*files, model="cafaxc", t0=args.t0, t1=args.t1, dt=args.dt, ipopt_options=ipopt,
                       moment_ratios=FORMS[form], **extra)
        cpu = time.process_time() - cpu
        s = result.solution
        rms = np.maximum(np.sqrt(np.mean(s.moments ** 2, axis=0)), 1e-9)
        print(f"{form}: {args.t0}–{args.t1} s, dt {args.dt} s" + (f", lead-in {args.lead_in} s" if extra else "")
              + f": converged {result.converged} ({s.status}), {s.iterations} iterations, {cpu:.1f} s CPU, "
              f"objective {objective(s):.5f}, balance {np.max(np.abs(s.balance_residual()) / rms):.2g}, reserves % "
              + json.dumps({c: round(100 * v, 2) for c, v in s.reserve_fraction().items()}), flush=True)


if __name__ == "__main__":
    main()
