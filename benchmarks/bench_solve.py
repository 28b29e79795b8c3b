"""The Gait10dof18musc gait cycle solved jointly at the joints, beside MocoInverse in one run.

Run: ``python benchmarks/bench_solve.py [--data DIR]
[--rows degroote_rigid,degroote_compliant,so,cafaxc,hill,millard,thelen] [--dt 0.02] [--max-seconds 300]
[--moco MOCO.json | --skip-moco] [--moco-tendons rigid,compliant] [--save-moco MOCO.json [--force]] [--per-muscle]
[--lead-in S] [--formulations] [--moment-ratios]``.

MocoInverse runs first and again last (the table takes the mean of the two wall times), in a child process
(`_moco_inverse_child.py`: the opensim wheel's CasADi clashes with PyPI casadi), on the same model, motion, window
(one right gait cycle, 0.62–1.85 s) and mesh spacing (``--dt``) as our rows, with its model processor's muscles:
the 18 Millard muscles replaced by DeGroote–Fregly muscles, passive fibre forces ignored, active force–length
width × 1.5, reserves on every coordinate (ours: on the six coordinates the muscles span; the pelvis and lumbar
coordinates no muscle spans are reported, not balanced). It runs twice over (``--moco-tendons``): with rigid
tendons, the MocoInverse example's setting and the goals' anchor, and with every tendon compliant (DeGroote's
implicit tendon dynamics), the like-with-like anchor of the compliant rows. Then our solver
(`cafaxc.opensim.solve`, moment arms from the OpenSim geometry cache filled by a first, untimed call) runs each row
on the same 18 muscles and the ID moments:

* ``degroote_rigid``, ``degroote_compliant``: like with like, every muscle as MocoInverse's processor makes it
  (`moco_muscles`), solved with ``model="opensim"`` (DeGroote's own equations; the rigid tendon, or the compliant
  one in its implicit form);
* ``so``: static optimization (ideal force generators at their force–length–velocity, rigid tendon, no dynamics);
* ``cafaxc``, ``hill``: the paper's models with their compliant tendons (``solve``'s defaults: for CaFaXC a free
  first node and Q0, Q2 ≥ 0, `cafaxc.opensim.solve.MOTION_DEFAULTS`), each IPOPT call capped at ``--max-seconds``
  of CPU time (converged or not, the table says which); ``dm`` on request. ``cafaxc_lead_in``: CaFaXC solved from
  rest ``--lead-in`` s (default `LEAD_IN`) before the cycle (``solve(..., lead_in=LEAD_IN)``: the late swing solved and discarded, the
  nodes, reserves and times of the table the cycle's). The Hill row, measured on 24 Dec
  (``--rows so,hill --skip-moco``, the machine shared with five other solves): converged in 296 iterations (adaptive
  barrier; 296 with one BLAS thread too), 86 s wall, 33.5 s CPU, largest reserve 0.28 % of the ID RMS; before its
  kinks at zero force were rounded in the collocation (`cafaxc.control.redundancy.HILL_ROUNDING`) 2 × 1000
  iterations, not converged. The CaFaXC row (24 Dec, late morning, machine shared; its solve alone, with IPOPT's
  ``print_timing_statistics``): converged in 284 iterations, 102 s wall
  (105 s CPU): about 31 s before IPOPT's first iteration (CasADi's expanded derivatives 14–17 s CPU of it), then per
  iteration the Lagrangian Hessian 54 ms and the linear solves 125 ms of CPU. The Hessian compiled by gcc
  (``solve_joints(..., construction="compiled")``, `benchmarks/bench_construction.py`) costs 14 ms, but its path
  (the mapped construction's: the same derivatives to rounding) does not converge on this cycle (docs/guide/opensim.md).
  The CaFaXC row with the closure's variance bound (the default; ``--no-closure`` without it), 24 Dec late
  morning, machine shared (``--rows cafaxc --skip-moco --max-seconds 150``): converged in 322 iterations (106.7 s
  CPU; reserves ≤ 2.15 %) and in 336 with ``OPENBLAS_NUM_THREADS=1`` (79.5 s; ≤ 2.15 %); without it 284 (81.0 s;
  ≤ 2.18 %) and 323 (75.5 s; ≤ 2.21 %).
* ``millard``, ``thelen``: OpenSim's own compliant classes with ``model="opensim"`` (the implicit form,
  `cafaxc.control.redundancy.class_dynamics`): the file's own Millard2012EquilibriumMuscle muscles (damped), and
  the same muscles as Thelen2003Muscle, made by OpenSim (`cafaxc.opensim.forward.replace_muscles`, cached).

The table: per row the wall time (set-up, warm start and IPOPT) and, in brackets, the CPU time of every thread of
the process (MocoInverse's: of its ``solve``), which a busy machine inflates far less than the wall time;
convergence, IPOPT iterations, the largest reserve as a fraction of its coordinate's ID RMS (muscle-spanned
coordinates), the largest forward miss (the solved excitations run forward through the exact model: what the
muscles then miss of a moment, `JointSolution.forward_reserve_fraction`; its run is inside our seconds); for each MocoInverse run its seconds, iterations and the ratio (MocoInverse seconds / ours); and the
per-muscle correlation of our excitations with those of the MocoInverse run of the same tendon (rigid rows and
static optimization: rigid; the others: compliant) on our nodes (median, range, the lowest muscle). Goals, as the
issue set them against MocoInverse with rigid tendons: CaFaXC ≥ 4× faster, Hill ≥ 10×, static optimization ≤ 1 s,
CaFaXC converged with reserves ≤ 2 % in ≤ 30 s; the ratios to the compliant run are printed beside them. Note that
MocoInverse stops at its own tolerance of 1e-3 with a limited-memory Hessian, ours at IPOPT's 1e-6 with the exact
Hessian.
"""
import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from benchtools import Parser, check_lead_in, check_spacing, data_folder, names, number, one_line_errors
from cafaxc.analysis.timing import correlations
from cafaxc.models.degroote import DeGrooteParameters
from cafaxc.opensim import import_model, solve
from cafaxc.opensim.forward import replace_muscles

HERE = Path(__file__).resolve().parent
T0, T1 = 0.62, 1.85  # right heel strike to right heel strike (the first force plate's vertical force > 20 N)
LEAD_IN = 0.2  # s solved from rest before T0 and discarded (the late swing), row "cafaxc_lead_in" (--lead-in)
ROWS = {  # row -> (what the table calls it, the solve's model, its tendon)
    "degroote_rigid": ("DeGroote, MocoInverse's muscles", "opensim", "rigid (as MocoInverse)"),
    "degroote_compliant": ("DeGroote, MocoInverse's muscles", "opensim", "compliant (as MocoInverse compliant)"),
    "so": ("static optimization", "so", "rigid, no dynamics"),
    "cafaxc": ("CaFaXC", "cafaxc", "compliant"),
    "cafaxc_lead_in": ("CaFaXC, lead-in from rest", "cafaxc", "compliant"),
    "hill": ("Hill (paper)", "hill", "compliant"),
    "dm": ("DM", "dm", "compliant"),  # not a default row
    "millard": ("Millard2012, the file's own", "opensim", "compliant, damped"),
    "thelen": ("Thelen2003 (OpenSim's replacement)", "opensim", "compliant"),
}
DEFAULT_ROWS = ("degroote_rigid", "degroote_compliant", "so", "cafaxc", "cafaxc_lead_in", "hill", "millard",
                "thelen")
MOCO_TENDONS = ("rigid", "compliant")


def moco_muscles(imported, rigid=True):
    """muscle -> DeGrooteParameters as MocoInverse's model processor makes them from the imported muscles (F_max,
    ℓ_opt, ℓ_T0, α_opt, v_max and activation time constants of the file; rigid tendon, or with ``rigid=False`` a
    compliant one of DeGroote's default stiffness; no passive force, width 1.5)."""
    return {m: DeGrooteParameters(name=m, f_max=p.f_max, l_opt=p.l_opt, se_slack=p.se_slack, pennation=p.pennation,
                                  v_max=p.v_max, tau_act=p.tau_act, tau_deact=p.tau_deact, ignore_passive=True,
                                  width_scale=1.5, rigid_tendon=rigid)
            for m, p in imported.native.items()}


def run_moco(files, grf, mesh, cwd, tendon="rigid"):
    """MocoInverse's JSON (`_moco_inverse_child.py`) on the window with ``tendon`` "rigid" or "compliant" tendons,
    or None with the child's last message."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "moco.json"
        proc = subprocess.run([sys.executable, str(HERE / "_moco_inverse_child.py"), str(files[0]), str(files[1]),
                               str(grf), str(T0), str(T1), str(mesh), str(out), tendon],
                              capture_output=True, text=True, cwd=str(cwd))
        if out.is_file():
            return json.loads(out.read_text())
        print("MocoInverse failed: " + (proc.stderr.strip().splitlines() or ["no message"])[-1], file=sys.stderr)
        return None


def correlation_summary(solution, moco):
    """(median, lowest, highest, lowest muscle) of the per-muscle correlations with MocoInverse's excitations."""
    ours = {m: solution.excitation[:, k] for k, m in enumerate(solution.muscles)}
    r = correlations(solution.t, ours, np.asarray(moco["time"]), moco["controls"])
    finite = {m: v for m, v in r.items() if np.isfinite(v)}
    low = min(finite, key=finite.get)
    return float(np.median(list(finite.values()))), finite[low], max(finite.values()), low, r


def _ratio(value):
    return f"{value:.0f}" if value >= 10 else f"{value:.2g}"


def anchor_of(row):
    """The MocoInverse run a row is compared like with like: "rigid" for the rigid-tendon rows (and static
    optimization, which has no tendon dynamics), "compliant" for the compliant ones."""
    return "rigid" if row in ("degroote_rigid", "so") else "compliant"


def load_moco(path):
    """tendon -> MocoInverse JSON from ``path`` (written by ``--save-moco``; a single run's JSON is the rigid one);
    one `DataError` naming the file when it is missing or not such runs."""
    from cafaxc.data import DataError, check_input_file

    path = check_input_file(path, "--moco")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        runs = data if "seconds" not in data else {data.get("tendon", "rigid"): data}
        if not runs or any(t not in MOCO_TENDONS or not {"seconds", "iterations", "time", "controls"} <= set(run)
                           for t, run in runs.items()):
            raise ValueError
    except (ValueError, TypeError, AttributeError, UnicodeDecodeError):
        raise DataError(f"--moco '{path}' is not MocoInverse's runs as --save-moco writes them (JSON: tendon -> "
                        "seconds, iterations, time, controls)") from None
    return runs


def save_moco(path, runs):
    """Write MocoInverse's runs (tendon -> JSON) to ``path`` atomically, for ``--moco``."""
    from cafaxc.files import atomic_write

    atomic_write(path, json.dumps(runs))


@one_line_errors
def main():
    ap = Parser(prog="bench_solve.py")
    ap.add_argument("--data", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    ap.add_argument("--rows", type=names("--rows", ROWS, "row"), default=list(DEFAULT_ROWS),
                    help=f"comma-separated rows from {', '.join(ROWS)} (default {','.join(DEFAULT_ROWS)})")
    ap.add_argument("--dt", type=number("--dt", positive=True), default=0.02,
                    help="node spacing of our solve and MocoInverse's mesh, s")
    ap.add_argument("--max-seconds", type=number("--max-seconds", positive=True), default=300.0,
                    help="CPU-time cap of each IPOPT call, s")
    ap.add_argument("--moco", help="MocoInverse's runs as written by --save-moco (instead of running them)")
    ap.add_argument("--save-moco", metavar="MOCO.json", help="write MocoInverse's runs there (for --moco)")
    ap.add_argument("--force", action="store_true", help="overwrite --save-moco if it exists")
    ap.add_argument("--moco-tendons", type=names("--moco-tendons", MOCO_TENDONS, "tendon"), default=list(MOCO_TENDONS),
                    help="MocoInverse runs to make: rigid, compliant or both (default rigid,compliant)")
    ap.add_argument("--skip-moco", action="store_true", help="no MocoInverse run (its columns empty)")
    ap.add_argument("--per-muscle", action="store_true", help="also print each row's per-muscle correlations")
    ap.add_argument("--formulations", action="store_true",
                    help="also solve CaFaXC in the explicit and the implicit form under each IPOPT barrier update "
                         "(slow: six solves of the cycle)")
    ap.add_argument("--lead-in", type=number("--lead-in", minimum=0), default=LEAD_IN, metavar="S",
                    help=f"row cafaxc_lead_in: S seconds before the cycle solved from rest (default {LEAD_IN:g})")
    ap.add_argument("--closure", action=argparse.BooleanOptionalAction, default=None,
                    help="cafaxc/dm: the cross-bridge moments kept where the DM closure is defined (default: on)")
    ap.add_argument("--moment-ratios", action="store_true",
                    help="cafaxc/dm: the DM closure's lifted form, Q1/Q0 and Q2/Q0 the variables (default: off; "
                         "benchmarks/bench_moment_ratios.py compares the two forms)")
    args = ap.parse_args()
    rows, tendons = args.rows, args.moco_tendons
    check_spacing(ap, args.dt, T0, T1, "the cycle")
    if args.moco and args.skip_moco:
        ap.error("--moco and --skip-moco exclude each other: --moco reads MocoInverse's runs, --skip-moco leaves "
                 "them out")
    if args.save_moco and (args.skip_moco or args.moco):
        ap.error("--save-moco writes MocoInverse's runs, which " + ("--skip-moco leaves out" if args.skip_moco else
                                                                    "--moco reads from a file") + ": leave it out")
    if args.lead_in != LEAD_IN and "cafaxc_lead_in" not in rows:
        ap.error("--lead-in sets the lead-in of the row cafaxc_lead_in, which --rows leaves out")
    if args.lead_in == 0 and "cafaxc_lead_in" in rows:
        ap.error("--lead-in 0 would make the row cafaxc_lead_in the row cafaxc (no lead-in, its first node free, not "
                 "at rest): give a positive lead-in, or choose --rows cafaxc")
    if args.closure is not None and not {"cafaxc", "dm"} & {ROWS[r][1] for r in rows}:
        ap.error("--closure bounds the cross-bridge moments of the cafaxc and dm rows; --rows has neither")
    if args.moment_ratios and not {"cafaxc", "dm"} & {ROWS[r][1] for r in rows}:
        ap.error("--moment-ratios lifts the cross-bridge moments of the cafaxc and dm rows; --rows has neither")
    data = data_folder(ap, args.data)
    if args.save_moco:  # before any work: its folder, an existing file (--force), an input
        from cafaxc.files import check_output_file

        check_output_file(args.save_moco, args.force, option="--save-moco")
    gait = data / "opensim" / "gait10dof18musc"
    files = [gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto"]
    if "cafaxc_lead_in" in rows:  # before MocoInverse's and the other rows' minutes
        check_lead_in(ap, args.lead_in, T0, files[1:])
    grf = gait / "subject01_walk_grf.xml"
    moco = {}
    if args.moco:
        moco = load_moco(args.moco)
    elif not args.skip_moco:
        for tendon in tendons:
            run = run_moco(files, grf, args.dt, gait, tendon)
            if run:
                moco[tendon] = run
                print(f"MocoInverse, {tendon} tendons: {run['seconds']:.1f} s, {run['status']}, {run['iterations']} "
                      "iterations", file=sys.stderr, flush=True)
    ran_moco = bool(moco) and not args.moco
    solve(*files, model="so", t0=T0, t1=T1)  # fills the moment-arm cache (untimed), compiles the forward guess
    imported = import_model(files[0])
    natives = {"degroote_rigid": moco_muscles(imported), "degroote_compliant": moco_muscles(imported, rigid=False)}
    if "thelen" in rows:  # made by OpenSim before any timing (cached)
        natives["thelen"] = import_model(replace_muscles(files[0], "Thelen2003Muscle")).native
    results = {}
    for row in rows:
        _, model, _ = ROWS[row]
        clock, cpu = time.perf_counter(), time.process_time()
        extra = {"closure": args.closure, "moment_ratios": args.moment_ratios} if model in ("cafaxc", "dm") else {}
        if row == "cafaxc_lead_in":
            extra["lead_in"] = args.lead_in
        result = solve(*files, model=model, t0=T0, t1=T1, dt=args.dt, native=natives.get(row),
                       ipopt_options=None if model == "so" else {"max_cpu_time": args.max_seconds},
                       **extra)
        seconds, cpu = time.perf_counter() - clock, time.process_time() - cpu
        s = result.solution
        anchor = moco.get(anchor_of(row))
        results[row] = (seconds, s, correlation_summary(s, anchor) if anchor else None, cpu)
        print(f"{row}: {seconds:.2f} s ({cpu:.2f} s CPU), converged {result.converged} ({s.status}), {s.iterations} "
              f"iterations, largest reserve {100 * max(s.reserve_fraction().values()):.2f} % of ID RMS ("
              + ", ".join(f"{c} {100 * v:.2f}" for c, v in s.reserve_fraction().items()) + ")", file=sys.stderr,
              flush=True)
    if args.formulations:
        formulation_rows(files, args.dt)
    if ran_moco:  # again after our rows: the anchor is the mean of the two (the machine's load drifts)
        for tendon, before in moco.items():
            after = run_moco(files, grf, args.dt, gait, tendon)
            if after:
                print(f"MocoInverse, {tendon} tendons, again: {after['seconds']:.1f} s", file=sys.stderr)
                before["seconds_runs"] = [before["seconds"], after["seconds"]]
                before["seconds"] = 0.5 * (before["seconds"] + after["seconds"])
                before["cpu_seconds"] = 0.5 * (before["cpu_seconds"] + after["cpu_seconds"])
    if moco and args.save_moco:
        save_moco(args.save_moco, moco)
    anchors = "; ".join(f"MocoInverse with {t} tendons " + " and ".join(f"{v:.1f}" for v in m.get("seconds_runs",
                        [m["seconds"]])) + " s" for t, m in moco.items())
    print(f"Gait10dof18musc, 18 muscles, one gait cycle {T0}–{T1} s, nodes / mesh every {args.dt} s; "
          f"each IPOPT call capped at {args.max_seconds:g} s CPU (the barrier fallback may make two a row)"
          + (f"; {anchors} (before and after our rows, their mean in the table)" if moco else "") + "\n")
    columns = "".join(f" MocoInverse {t}: s (CPU s) | its | × faster (in CPU) |" for t in MOCO_TENDONS)
    print(f"| workload | tendon | ours: s (CPU s) | iterations | converged | max reserve / ID RMS | max forward miss "
          f"/ ID RMS |{columns} "
          "excitation r vs MocoInverse of the same tendon: median [min–max] (lowest) |")
    print("|---|---|---|---|---|---|---|" + "---|---|---|" * len(MOCO_TENDONS) + "---|")
    for row, (seconds, s, corr, cpu) in results.items():
        label, _, tendon = ROWS[row]
        label += f" ({args.lead_in:g} s)" if row == "cafaxc_lead_in" else ""
        worst = 100 * max(s.reserve_fraction().values())
        missed = s.forward_reserve_fraction()  # the solved excitations run forward through the exact model
        miss = f"{100 * max(missed.values()):.2f} %" if missed else "–"
        m_cols = ""
        for t in MOCO_TENDONS:
            m = moco.get(t)
            if m is None:
                m_cols += " – | – | – |"
                continue
            m_cpu = m.get("cpu_seconds")
            m_cols += (f" {m['seconds']:.1f}" + (f" ({m_cpu:.1f})" if m_cpu else "") + f" | {m['iterations']} | "
                       f"{_ratio(m['seconds'] / seconds)}" + (f" ({_ratio(m_cpu / cpu)})" if m_cpu else "") + " |")
        c_col = "–" if corr is None else (f"{corr[0]:.2f} [{corr[1]:.2f}–{corr[2]:.2f}] ({corr[3]})"
                                         + ("" if s.converged else ", IPOPT's last iterate"))
        its = f"{s.iterations} bounded least squares" if s.model == "so" else str(s.iterations)
        print(f"| {label} | {tendon} | {seconds:.2f} ({cpu:.2f}) | {its} | {'yes' if s.converged else 'no: ' + s.status}"
              f" | {worst:.2f} % | {miss} |{m_cols} {c_col} |")
    goals = {"cafaxc": ("≥ 4× faster than MocoInverse", 4.0), "cafaxc_lead_in": ("≥ 4× faster than MocoInverse", 4.0),
             "hill": ("≥ 10× faster than MocoInverse", 10.0)}
    for row, (goal, factor) in goals.items():  # the anchor: MocoInverse with rigid tendons
        if row in results and "rigid" in moco:
            seconds, s, _, _ = results[row]
            ratio = moco["rigid"]["seconds"] / seconds
            met = "met" if s.converged and ratio >= factor else "missed"
            also = (f"; {_ratio(moco['compliant']['seconds'] / seconds)}× MocoInverse's with compliant tendons"
                    if "compliant" in moco else "")
            print(f"\n{ROWS[row][0]}: {_ratio(ratio)}× MocoInverse's speed with rigid tendons ("
                  f"{'converged' if s.converged else 'NOT converged'}), goal {goal}: {met}{also}")
    if "so" in results:
        print(f"\nstatic optimization: {results['so'][0]:.2f} s, goal ≤ 1 s: "
              f"{'met' if results['so'][0] <= 1.0 else 'missed'}")
    if moco and args.per_muscle:
        for row, (_, s, corr, _) in results.items():
            anchor = moco.get(anchor_of(row))
            if anchor is None:
                continue
            print(f"\n{ROWS[row][0]}: per-muscle correlation with MocoInverse's excitations ({anchor_of(row)} "
                  "tendons), mean u ours / theirs")
            for k, m in enumerate(s.muscles):
                theirs = np.interp(s.t, anchor["time"], anchor["controls"][m])
                print(f"  {m:14s} r {corr[4][m]:6.3f}  mean u {s.excitation[:, k].mean():.3f} / {theirs.mean():.3f}")


def formulation_rows(files, dt):
    """The 18-muscle CaFaXC cycle in each form of the contraction (explicit: the compatible fibre velocity of the
    right-hand side; implicit: the velocity a variable, the compatibility a residual) from rest under each of IPOPT's
    barrier updates alone, and the implicit form with the activation states free at the first node and the floors on
    Q0, Q2 (the default):
    a Markdown table (wall s, IPOPT status, iterations, reserve % of ID RMS per coordinate)."""
    cases = [(f"{form}, first node at rest, mu {mu}", {"formulation": form, "initial_activation": "steady",
                                                       "state_floors": False, "ipopt_options": {"mu_strategy": mu}})
             for form in ("explicit", "implicit") for mu in ("monotone", "adaptive")]
    cases += [(f"implicit, free first node, Q floors, mu {mu}",
               {"initial_activation": "free", "state_floors": True, "ipopt_options": {"mu_strategy": mu}})
              for mu in ("monotone", "adaptive")]
    rows = []
    for label, options in cases:
        clock = time.perf_counter()
        s = solve(*files, model="cafaxc", t0=T0, t1=T1, dt=dt, **options).solution
        reserves = ", ".join(f"{c} {100 * v:.1f}" for c, v in s.reserve_fraction().items())
        rows.append(f"| {label} (dt {dt} s) | {time.perf_counter() - clock:.1f} | {s.status} | {s.iterations} | "
                    f"{reserves} |")
        print(rows[-1], file=sys.stderr, flush=True)
    print("| CaFaXC form, barrier update | wall s | IPOPT status | iterations | reserve % of ID RMS |")
    print("|---|---|---|---|---|")
    print("\n".join(rows))

if __name__ == "__main__":
    main()
