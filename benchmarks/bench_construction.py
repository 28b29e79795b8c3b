"""The set-up and the per-iteration derivative cost of the joint solve's constructions (issue 17, goal row 1).

Run: ``python benchmarks/bench_construction.py [--data DIR] [--dt 0.02] [--iterations 20]``.

The goal workload of ``bench_solve.py --rows cafaxc`` (one right gait cycle 0.62–1.85 s of Gait10dof18musc, its 18
CaFaXC muscles, ``cafaxc.opensim.solve``'s defaults) built under each `cafaxc.control.redundancy.CONSTRUCTIONS`:
the CPU seconds of the whole solve with no IPOPT iteration (static optimization, the forward guess, the problem,
CasADi's derivative construction, for "compiled" the C code generation and gcc, and IPOPT's initialisation) and of
its IPOPT call alone, then a call of ``--iterations`` iterations with IPOPT's own CPU seconds per evaluation of the
Lagrangian Hessian and of the constraint Jacobian. CPU seconds: ``time.process_time`` plus the CPU of finished child
processes (gcc), not wall time, as the machine may be shared. "compiled" runs twice: with an empty compile cache
(a temporary folder: the set-up compiles) and with the cache that run filled. The full solve (its iterations differ
between "expanded" and the other two: the Hessians agree only to rounding) is ``bench_solve.py``'s.

Measured (24 Dec, 10:30 UTC, the machine shared by four engineers' solves, ``--iterations 10``): see
docs/guide/opensim.md, "The compiled construction".
"""
import argparse
import resource
import tempfile
import time

from cafaxc.control import compiled, redundancy
from cafaxc.data import resolve_data_dir
from cafaxc.opensim import solve

T0, T1 = 0.62, 1.85


def cpu_seconds():
    """CPU seconds of this process and of its finished children (gcc)."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def measured(files, construction, dt, iterations):
    """(CPU s of the whole solve, of its IPOPT call, ms CPU per Hessian evaluation, ms per Jacobian evaluation)."""
    calls = []
    plain = redundancy.solve

    def timed(opti, *args, **kwargs):
        cpu = time.process_time()
        out = plain(opti, *args, **kwargs)
        calls.append((time.process_time() - cpu, out[3], opti.stats()))
        return out

    joints = redundancy.solve_joints
    redundancy.solve, redundancy.solve_joints = timed, lambda *a, **k: joints(*a, construction=construction, **k)
    cpu = cpu_seconds()
    try:
        solve(*files, model="cafaxc", t0=T0, t1=T1, dt=dt, max_iterations=max(iterations, 1),
              ipopt_options={"mu_strategy": "adaptive", "max_cpu_time": 300.0, "max_iter": iterations})
    finally:
        redundancy.solve, redundancy.solve_joints = plain, joints
    whole = cpu_seconds() - cpu
    ipopt, _, stats = calls[0]
    per = {k: 1e3 * stats[f"t_proc_nlp_{k}"] / max(stats[f"n_call_nlp_{k}"], 1) for k in ("hess_l", "jac_g")}
    return whole, ipopt, per["hess_l"], per["jac_g"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    ap.add_argument("--dt", type=float, default=0.02, help="node spacing, s")
    ap.add_argument("--iterations", type=int, default=20, help="IPOPT iterations of the per-evaluation run")
    args = ap.parse_args()
    data = resolve_data_dir(args.data)
    if data is None:
        raise SystemExit("no data directory: pass --data DIR or set CAFAXC_DATA")
    gait = data / "opensim" / "gait10dof18musc"
    files = [gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto"]
    solve(*files, model="so", t0=T0, t1=T1)  # the geometry cache and the forward guess's compilation, untimed
    print(f"Gait10dof18musc, 18 CaFaXC muscles, {T0}–{T1} s, dt {args.dt} s; CPU seconds\n")
    print(f"| construction | set-up: whole solve with 0 iterations, s | of which the IPOPT call, s | "
          f"Hessian, ms / evaluation | Jacobian, ms / evaluation ({args.iterations} iterations) |")
    print("|---|---|---|---|---|")
    for construction in redundancy.CONSTRUCTIONS:
        if construction == "compiled":  # a cold cache first (compiled in the set-up), then the one it filled
            with tempfile.TemporaryDirectory(prefix="cafaxc-bench-cache-") as folder:
                folder_of = compiled.cache_folder
                compiled.cache_folder = lambda: folder
                try:
                    whole, ipopt, _, _ = measured(files, construction, args.dt, 0)
                    print(f"| compiled, cold cache | {whole:.2f} | {ipopt:.2f} | – | – |", flush=True)
                    whole, ipopt, _, _ = measured(files, construction, args.dt, 0)
                    _, _, hess, jac = measured(files, construction, args.dt, args.iterations)
                finally:
                    compiled.cache_folder = folder_of
            print(f"| compiled, warm cache | {whole:.2f} | {ipopt:.2f} | {hess:.1f} | {jac:.1f} |", flush=True)
            continue
        whole, ipopt, _, _ = measured(files, construction, args.dt, 0)
        _, _, hess, jac = measured(files, construction, args.dt, args.iterations)
        print(f"| {construction} | {whole:.2f} | {ipopt:.2f} | {hess:.1f} | {jac:.1f} |", flush=True)


if __name__ == "__main__":
    main()
