"""The right leg of the Rajagopal 2016 full-body model solved jointly over one gait cycle (issue 17, Goals: converged,
≤ 120 s).

Run: ``python benchmarks/bench_solve_rajagopal.py [--data DIR] [--models so,opensim,cafaxc] [--dt S]
[--work DIR [--force]]``. Prints a
Markdown table: per model the wall time of the solve (set-up included; OpenSim's moment arms and inverse dynamics
read from the cache after a first call, whose time is printed apart), convergence, IPOPT iterations and the largest
reserve as a fraction of its coordinate's ID RMS.

The motion (`write_walk`) is derived from the Gait10dof18musc inverse kinematics where the coordinates correspond:
``pelvis_tilt``, ``pelvis_tx``, ``pelvis_ty``, ``hip_flexion_r/l``, ``ankle_angle_r/l`` and ``lumbar_extension``
copied; ``knee_angle_r/l`` with the sign flipped (Rajagopal's knee flexion is positive) and kept positive by a
smooth floor (`soft_floor`: the walker knee's range starts at full extension, the IK reaches 4.9° of
hyperextension); ``pelvis_tz`` held at `PELVIS_TZ` = 0.035 m, which centres the model over the walk's measured
centres of pressure (the forces below are applied where the subject's feet were: with the pelvis at z = 0 the right
foot's centre of pressure was 5.1 cm lateral of OpenSim's foot over the cycle, the left's 1.8 cm medial, and the right
hip's stance moment an internal adduction of up to +31 N·m where walking has an abduction; now 1.6 cm each, the
generic model's step width 3.2 cm narrower than the subject's; tests/test_opensim_solve_rajagopal.py); every other
coordinate (the hip's adduction and rotation, subtalar, mtp, the pelvis's list and rotation, the lumbar bending and
rotation, the arms) held at 0 (or at the end of its range nearest 0).
The patella's dependent ``knee_angle_*_beta`` columns are 0: OpenSim's moment-arm child assembles the model, so the
coupler sets the patella from the knee there, but OpenSim's inverse dynamics applies no constraint and takes the
file's value; with beta equal to the knee angle (what the coupler gives) the 86 g patella put oscillations of up to
±280 N·m on the right hip in swing (measured; the same motion with a massless patella gives 7 N·m there), with
beta = 0 the patella rides on the femur and the hip moment is within 0.53 N·m of the massless-patella one over the
cycle (knee, ankle, subtalar identical). The joint moments are OpenSim's own inverse
dynamics of that motion with the walk's measured ground reaction forces applied to Rajagopal's ``calcn_r`` /
``calcn_l`` (the Gait10dof18musc ``ExternalLoads`` file, coordinates low-passed at 6 Hz): the generic model is not
the subject, so the loads are where the subject's feet were, 1.6 cm from the model's feet laterally (`PELVIS_TZ`) and
a few centimetres along them; the pelvis residuals absorb the mismatch and are not balanced. Balanced: the six right-leg coordinates of `LEG` (mtp and every
other coordinate left out, reported); the muscles are those spanning them. A muscle whose fibre (tendon at slack,
pennation included) leaves its force-length range in the cycle (`semimem_r`: 0.34 l_opt in swing) is left out of the
cafaxc/dm rows, named with a sentence (``--keep-all`` keeps it): the CaFaXC collocation stalls on it (``--diagnose K``
prints where a solve is stuck: `JointSolution.violations`).

The motion is right for the model (measured, 24 Dec; tests/test_opensim_solve_rajagopal.py): Rajagopal's knee is
flexion-positive (range 0-120 deg; the walk's knee 0.2-69 deg after the sign flip and the floor, a hamstring
shortens as it grows), the patella's ``knee_angle_r_beta`` equals the knee after OpenSim's assembly in the geometry
child, the pelvis frames of the two models agree (gluteus maximus attachments on the pelvis within 3 mm), and
OpenSim's own equilibrium (Millard, activation 0.01) reports semimem_r's fibre at 0.340 l_opt at 1.48 s (knee
65 deg, hip -1 deg); `cafaxc.opensim.rest_fibre.slack_tendon_fibre` gives 0.343 from the cached geometry (the
tendon at slack). Semimem_r's short fibre is the generic model's (l_opt 0.069 m on a 0.348 m tendon, 15 deg
pennate): OpenSim's Millard curve still gives it active force down to 0.25 l_opt, cafaxc's parabola (W = 0.56)
none below 0.44 l_opt. Every other right-leg fibre stays within 0.53-1.40 l_opt over the cycle (OpenSim's
normalised fibre lengths).

Tendons (``--tendons``, the cafaxc/dm/hill rows): by default each muscle's ``ignore_tendon_compliance`` (34 of the
80 are rigid; 16 of the hip's 24 solved muscles). Measured 24 Dec, late morning, busy machine, ``nice -n 10``, the
hip's three coordinates (``--models cafaxc --dt 0.04 --coordinates hip_flexion_r,hip_adduction_r,hip_rotation_r
--diagnose 8 --max-iterations 400 --max-cpu 600 --tendons T``; 400 iterations of each barrier update): compliant
800 iterations, 173 CPU s, not converged (largest violation glmax1_r's contraction 0.30, balance 0.98, reserve
6.35 %); file 800, 151 s, not converged (piri_r 0.29 and glmin3_r 0.13, both compliant, iliacus_r 0.022; reserve
6.87 %, balance 0.31); rigid 800, 133 s, not converged (tfl_r's defects 0.019 at 0.70 s, every other muscle below
7.2e-4, balance 3.8e-8, reserve 1.68 %). docs/guide/opensim.md has the table. Those stalls sat at the compliant
``piri_r`` and ``glmin3_r`` with their tendons at slack in late stance; ``--slack-rounding`` rounds a compliant
DM-type tendon's kink at slack in the implicit form (docs/guide/opensim.md, "Where the hip group stalled").

The own curves (``--curves own``, the cafaxc and hill rows; ``--tendons compliant`` needed: the own-curve models run
compliant tendons only, and ``--slack-rounding``, which rounds cafaxc's tendon curve, is refused): every muscle on its
own Millard curves (`cafaxc.models.own_curves`, solve's ``curves="own"``). Rajagopal's active force-length curves
reach zero only below 0.25 l_opt (``min_norm_active_fiber_length``, ``minimum_value`` 0), so semimem_r (0.34 l_opt in
swing) keeps active force there and is solved (`cafaxc.opensim.rest_fibre.lowest_active_length`): no muscle is left
out. The measured rows are in the README and docs/guide/opensim.md.

The closure's bounds (``--closure``, the default; `cafaxc.control.redundancy.closure_bounds`), measured 24 Dec late
morning on a busy machine (CPU s), every tendon compliant (before ``--tendons``; now ``--tendons compliant``): the ankle group (``--coordinates ankle_angle_r,subtalar_angle_r --dt 0.04
--max-iterations 400 --max-cpu 120``) converges in 370 iterations with the variance bound (36.8 CPU s; reserves
0.89 %, 1.48 %; 177 with the mean bounds too), against 400 + 400 unconverged (88.5 CPU s) with ``--no-closure``;
the hip group (both bounds) (``--coordinates
hip_flexion_r,hip_adduction_r,hip_rotation_r --ipopt mu_strategy=adaptive``) stays unconverged after 400 iterations
(87.5 CPU s, balance 0.27 of the ID RMS at the stop, against 1.7 without the bounds); the fibre length in units of
min(l_opt, l_T0 eps_toe) (an exact change of variables, tried and removed) helped neither (docs/guide/opensim.md, "The closure's domain").
"""
import argparse
import contextlib
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from benchtools import (Parser, check_lead_in, check_spacing, data_folder, names, number, one_line_errors,
                        window)
from cafaxc.opensim import import_model, read_storage, solve, write_storage
from bench_solve import moco_muscles

T0, T1 = 0.62, 1.85  # right heel strike to right heel strike of the walk (as benchmarks/bench_solve.py)
LEG = ("hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r", "ankle_angle_r", "subtalar_angle_r")
COPIED = ("pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r", "hip_flexion_l", "ankle_angle_r", "ankle_angle_l",
          "lumbar_extension")
KNEE_FLOOR_DEG = 2.0  # width of the smooth floor at 0° of knee flexion
PELVIS_TZ = 0.035  # m: the pelvis centred over the walk's measured centres of pressure (`write_walk`)
MOTION = "rajagopal_walk.mot"  # the motion's file name in --work (`walk_in`)


def soft_floor(x, width):
    """A smooth max(x, 0): ½(x + √(x² + width²)), positive, ½·width at 0, x + O(width²/x) for x ≫ width."""
    return 0.5 * (x + np.sqrt(x * x + width * width))


def write_walk(path, data, rows=None, overwrite=True, pelvis_tz=PELVIS_TZ):
    """Write the Rajagopal walk (degrees, every coordinate of the model) derived from the Gait10dof18musc IK.

    ``rows``: a slice or index array of the IK's rows (default: all of 0–2.5 s at 60 Hz); ``pelvis_tz`` (m): the
    pelvis's lateral place (0: the generator before 24 Dec, afternoon). Returns the path.
    """
    ik = read_storage(data / "opensim" / "gait10dof18musc" / "subject01_walk_IK.mot")
    model = import_model(data / "opensim" / "rajagopal2016" / "Rajagopal2016.osim")
    pick = slice(None) if rows is None else rows
    t = ik.time[pick]
    columns = {}
    for name, coordinate in model.coordinates.items():
        if name in COPIED:
            columns[name] = ik.column(name)[pick]
        elif name == "pelvis_tz":
            columns[name] = np.full(t.size, pelvis_tz)
        elif name.endswith("_beta"):  # the patella riding on the femur in the inverse dynamics (see above)
            columns[name] = np.zeros(t.size)
        elif name.startswith("knee_angle_"):
            side = name[len("knee_angle_")]
            columns[name] = soft_floor(-ik.column(f"knee_angle_{side}")[pick], KNEE_FLOOR_DEG)
        else:
            lo, hi = coordinate.range
            scale = 180.0 / np.pi if coordinate.rotational else 1.0
            columns[name] = np.full(t.size, min(max(0.0, lo * scale), hi * scale))
    return write_storage(path, t, columns, name="Coordinates", in_degrees=True, overwrite=overwrite)


def walk_in(folder, data, force=False):
    """The walk (`write_walk`) as ``folder``/`MOTION`; its path. Written (atomically) when absent; a file there that
    holds exactly what `write_walk` writes is reused as it is (a second run on the same ``--work``); any other file
    there (a user's motion, one of another version of this script) is refused, naming it, unless ``force``. A
    missing ``folder`` is made."""
    import tempfile

    from cafaxc.files import OutputError, atomic_write

    target = Path(folder) / MOTION
    with tempfile.TemporaryDirectory(prefix="rajagopal-walk-") as tmp:
        text = write_walk(Path(tmp) / MOTION, data).read_bytes()
    if target.is_file() and target.read_bytes() == text:
        return target
    if target.exists() and not force:
        raise FileExistsError(f"--work: '{target}' exists and is not the motion this script writes (a file of "
                              "yours, or one of another version of the script); choose another --work folder")
    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
        return atomic_write(target, text)
    except OSError as exc:
        raise OutputError(f"--work '{folder}' cannot be made or written: {exc.strerror or exc}; name a folder you "
                          "can write") from None


def short_fibres(osim, motion, muscles, t0=T0, t1=T1, curves="cafaxc"):
    """muscle -> (smallest fibre / l_opt, time s) of the ``muscles`` whose fibre (tendon at slack) leaves the
    force-length range in the cycle (`cafaxc.opensim.rest_fibre.below_overlap`; geometry from the cache): that of
    cafaxc's parabola, or with ``curves="own"`` that of each muscle's own active force-length curve (Rajagopal's
    Millard curves reach zero at 0.25 l_opt, semimem_r's fibre 0.34)."""
    from cafaxc.opensim.geometry import geometry_from_opensim
    from cafaxc.opensim.motion import own_curve_parameters
    from cafaxc.opensim.rest_fibre import below_overlap

    model = import_model(osim, tendons="compliant" if curves == "own" else "file")
    geometry = geometry_from_opensim(model.path, motion, list(model.muscles), model.coordinates)
    params = {m: own_curve_parameters(model, m) if curves == "own" else model.muscles[m] for m in muscles}
    return below_overlap(params, geometry.time,
                         {m: geometry.lengths[:, geometry.muscles.index(m)] for m in muscles}, t0, t1)


def option_value(text):
    """An IPOPT option's value from the command line: an int, else a float, else the text."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def print_violations(solution, count):
    """Print the ``count`` muscles with the largest constraint violation (kind, time) and the worst nodes."""
    v = solution.violations
    print(f"largest constraint violations per muscle ({solution.status}):", file=sys.stderr)
    for m, (value, kind, at) in list(v.per_muscle().items())[:count]:
        print(f"  {m:16s} {value:10.3g}  {kind:15s} t = {at:.3f} s", file=sys.stderr)
    nodes = v.per_node()
    worst = np.argsort(nodes)[::-1][:count]
    print("  worst nodes: " + ", ".join(f"{v.t[i]:.2f} s ({nodes[i]:.2g})" for i in worst), file=sys.stderr)
    print(f"  balance: largest {v.balance.max():.3g} (of a coordinate's ID RMS)", file=sys.stderr, flush=True)


MODELS = ("so", "cafaxc", "dm", "hill", "cafac", "opensim", "degroote")  # the rows --models chooses from
# the options of the cafaxc and dm rows alone: (attribute, flag), refused when --models has neither
MOMENT_ROW_OPTIONS = (("state_floors", "--state-floors"), ("slack_rounding", "--slack-rounding"),
                      ("closure", "--closure"), ("initial_activation", "--initial-activation"),
                      ("keep_all", "--keep-all"), ("moment_ratios", "--moment-ratios"))


def solve_options(model, args, ipopt, degroote):
    """The `cafaxc.opensim.solve` options of the row ``model`` from the parsed flags: each given only to the rows
    whose solve has it (static optimization refuses IPOPT's options and ``verbose``; the tendons and the cross-bridge
    moments' options are the paper's models')."""
    options = dict(model="opensim", native=degroote) if model == "degroote" else dict(model=model)
    options.update(dt=args.dt, reserve_weight=args.reserve_weight)
    if model in ("cafaxc", "dm", "hill"):
        options["tendons"] = args.tendons
    if model in ("cafaxc", "dm"):
        options.update(state_floors=args.state_floors, initial_activation=args.initial_activation,
                       closure=args.closure, slack_rounding=args.slack_rounding, moment_ratios=args.moment_ratios)
    if model in ("cafaxc", "hill"):
        options["curves"] = args.curves
    if model != "so":  # static optimization has no IPOPT and prints nothing (these refused)
        options.update(ipopt_options=ipopt, max_iterations=args.max_iterations, verbose=args.verbose,
                       lead_in=args.lead_in)
    return options


def ipopt_option(text):
    """argparse type: ``KEY=VALUE``, an IPOPT option, as (key, `option_value`)."""
    key, equals, value = text.partition("=")
    if not (equals and key.strip()):
        raise argparse.ArgumentTypeError(f"--ipopt must be KEY=VALUE (an IPOPT option), got {text!r}")
    return key.strip(), option_value(value)


def parse_arguments(argv=None):
    """The flags, checked (one line each, before any work); returns (args, parser)."""
    ap = Parser(prog="bench_solve_rajagopal.py")
    ap.add_argument("--data", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    ap.add_argument("--models", type=names("--models", MODELS, "model"), default=["so", "degroote", "cafaxc"],
                    help="comma-separated: so, cafaxc, dm, hill, cafac, opensim (each muscle's own Millard class), "
                    "degroote (DeGroote, rigid tendon: what MocoInverse solves); default so,degroote,cafaxc")
    ap.add_argument("--state-floors", action=argparse.BooleanOptionalAction, default=None,
                    help="cafaxc/dm: Q0, Q2 >= 0 at the nodes (default: the model's, solve.MOTION_DEFAULTS)")
    ap.add_argument("--slack-rounding", action="store_true",
                    help="cafaxc/dm: each compliant tendon's kink at slack rounded (solve's slack_rounding; default off)")
    ap.add_argument("--moment-ratios", action="store_true",
                    help="cafaxc/dm: the DM closure's lifted form, Q1/Q0 and Q2/Q0 the variables (solve's "
                         "moment_ratios; default off)")
    ap.add_argument("--closure", action=argparse.BooleanOptionalAction, default=None,
                    help="cafaxc/dm: the cross-bridge moments' variance bounded where the DM closure is defined (default: on)")
    ap.add_argument("--initial-activation", choices=("steady", "free"), default=None,
                    help="cafaxc/dm: the first node's activation in steady state, or chosen by the solve "
                         "(default: the model's)")
    ap.add_argument("--max-cpu", type=number("--max-cpu", positive=True), default=900.0,
                    help="IPOPT's max_cpu_time per solve, s")
    ap.add_argument("--dt", type=number("--dt", positive=True), default=0.02, help="node spacing of the joint solve, s")
    ap.add_argument("--work", help=f"folder for the motion, {MOTION}: written if absent, reused if it holds what "
                    "this script writes, else refused without --force (default: a temporary folder, removed after)")
    ap.add_argument("--force", action="store_true", help=f"--work: overwrite a {MOTION} that is not the script's")
    ap.add_argument("--verbose", action="store_true", help="IPOPT's iteration output")
    ap.add_argument("--keep-all", action="store_true",
                    help="cafaxc/dm: keep the muscles whose fibre leaves the force-length range (by default "
                         "they are left out of those rows, each named with a sentence)")
    ap.add_argument("--muscles", type=names("--muscles", what="muscle"),
                    help="comma-separated muscles of every row (default: those spanning --coordinates)")
    ap.add_argument("--coordinates", type=names("--coordinates", what="coordinate"), default=list(LEG),
                    help="comma-separated coordinates balanced (default: the six of the right leg)")
    ap.add_argument("--max-iterations", type=number("--max-iterations", int, positive=True), default=1000,
                    help="IPOPT's iteration limit per solve")
    ap.add_argument("--diagnose", type=number("--diagnose", int, minimum=0), default=0, metavar="K",
                    help="after each joint solve, print the K muscles whose constraints are violated most at the "
                         "returned point (IPOPT's last iterate when not converged), with the kind and time")
    ap.add_argument("--window", type=window("--window"), default=(T0, T1), metavar="T0,T1",
                    help=f"the cycle solved, s (default {T0},{T1}: right heel strike to right heel strike)")
    ap.add_argument("--lead-in", type=number("--lead-in", minimum=0), default=None, metavar="S",
                    help="joint solves: S seconds before the cycle solved from rest and discarded (solve's lead_in)")
    ap.add_argument("--reserve-weight", type=number("--reserve-weight", positive=True), default=None,
                    help="the reserves' weight (default: the solver's)")
    ap.add_argument("--tendons", choices=("file", "compliant", "rigid"), default="file",
                    help="cafaxc/dm/hill rows: each muscle's ignore_tendon_compliance (default; 34 of Rajagopal's "
                         "80 are rigid), or every tendon compliant or rigid (solve's tendons=)")
    ap.add_argument("--curves", choices=("cafaxc", "own"), default="cafaxc",
                    help="cafaxc and hill rows: cafaxc's element curves, or each muscle's own OpenSim (Millard) "
                         "curves (solve's curves=; compliant tendons only: with --tendons compliant)")
    ap.add_argument("--ipopt", type=ipopt_option, action="append", default=[], metavar="KEY=VALUE",
                    help="an extra IPOPT option of the joint solves (repeatable), e.g. mu_strategy=monotone")
    args = ap.parse_args(argv)
    check_spacing(ap, args.dt, *args.window, "the cycle")
    for attribute, flag in MOMENT_ROW_OPTIONS:
        if getattr(args, attribute) not in (None, False) and not {"cafaxc", "dm"} & set(args.models):
            what = "rounds the tendons" if attribute == "slack_rounding" else "applies to the muscles"
            ap.error(f"{flag} {what} of the cafaxc and dm rows; --models has neither")
    if args.curves == "own" and not {"cafaxc", "hill"} & set(args.models):
        ap.error("--curves own applies to the cafaxc and hill rows; --models has neither")
    if args.curves == "own" and args.tendons != "compliant":
        ap.error(f"--curves own runs compliant tendons only, and --tendons {args.tendons} leaves Rajagopal's rigid "
                 "ones (34 of 80) rigid: pass --tendons compliant")
    if args.curves == "own" and args.slack_rounding:
        ap.error("--slack-rounding rounds cafaxc's tendon curve; with --curves own every tendon follows its muscle's "
                 "own curve: leave one of them out")
    if args.lead_in is not None and args.models == ["so"]:
        ap.error("--lead-in applies to the joint solves; static optimization (--models so) has none")
    if args.work is not None and Path(args.work).exists() and not Path(args.work).is_dir():
        ap.error(f"--work '{args.work}' is a file; name a folder")
    return args, ap


@one_line_errors
def main():
    args, ap = parse_arguments()
    ipopt = {"max_cpu_time": args.max_cpu, **dict(args.ipopt)}
    from cafaxc.opensim.solve import check_ipopt_options

    check_ipopt_options(ipopt)  # IPOPT's own verdict on a one-variable problem, before OpenSim's minutes
    data = data_folder(ap, args.data)
    check_lead_in(ap, args.lead_in, args.window[0], [data / "opensim" / "gait10dof18musc" / "subject01_walk_IK.mot"])
    with contextlib.ExitStack() as stack:
        work = args.work or stack.enter_context(tempfile.TemporaryDirectory(prefix="rajagopal-walk-"))
        motion = walk_in(work, data, args.force)  # before OpenSim's minutes: a file of the user's refused
        run_rajagopal_rows(args, data, motion, ipopt)


def run_rajagopal_rows(args, data, motion, ipopt):
    """Solve and print every row of ``args.models`` on the Rajagopal walk ``motion``, IPOPT options ``ipopt``."""
    t0, t1 = args.window
    osim = data / "opensim" / "rajagopal2016" / "Rajagopal2016.osim"
    grf = data / "opensim" / "gait10dof18musc" / "subject01_walk_grf.xml"
    leg = args.coordinates
    common = dict(external_loads=grf, coordinates=leg, t0=t0, t1=t1, muscles=args.muscles)
    clock = time.perf_counter()
    first = solve(osim, motion, model="so", **common)  # fills the moment-arm and inverse-dynamics caches
    print(f"first call (OpenSim's moment arms of {len(import_model(osim).muscles)} muscles about every coordinate "
          f"and its inverse dynamics, child processes, unless cached; then static optimization): "
          f"{time.perf_counter() - clock:.1f} s; {len(first.solution.muscles)} muscles span {', '.join(leg)}; left "
          f"out: {', '.join(first.left_out)}", file=sys.stderr, flush=True)
    rows = {}
    degroote = moco_muscles(import_model(osim))
    dropped = short_fibres(osim, motion, first.solution.muscles, t0 - (args.lead_in or 0.0), t1, args.curves)
    for m, (value, at) in dropped.items():
        print(f"cafaxc/dm rows: {m} left out: its fibre (tendon at slack) reaches {value:.3g} l_opt at {at:.3f} s, "
              "below its force-length range (no active force, the cross-bridge moments vanish; the joint solve stalls on it)"
              + (" -- kept (--keep-all)" if args.keep_all else ""), file=sys.stderr, flush=True)
    for model in args.models:
        options = solve_options(model, args, ipopt, degroote)
        row = dict(common)
        if model in ("cafaxc", "dm") and dropped and not args.keep_all:
            row["muscles"] = [m for m in first.solution.muscles if m not in dropped]
        clock, cpu = time.perf_counter(), time.process_time()
        result = solve(osim, motion, **options, **row)
        seconds, cpu = time.perf_counter() - clock, time.process_time() - cpu
        s = result.solution
        worst = max(s.reserve_fraction().items(), key=lambda kv: kv[1])
        rows[model] = (seconds, cpu, result.converged, s.status, s.iterations, worst, len(s.muscles))
        print(f"{model}: {seconds:.2f} s ({cpu:.2f} s of CPU), converged {result.converged} ({s.status}), "
              f"{s.iterations} iterations, largest reserve {100 * worst[1]:.2f} % of ID RMS ({worst[0]})",
              file=sys.stderr, flush=True)
        if args.diagnose and s.violations is not None:
            print_violations(s, args.diagnose)
    print(f"| workload (Rajagopal 2016 right leg, {len(first.solution.muscles)} muscles, {len(leg)} coordinates, "
          f"cycle {t0}–{t1} s" + (f", {args.lead_in:g} s lead-in from rest" if args.lead_in else "")
          + ") | wall s | CPU s | converged | iterations | max reserve / ID RMS |")
    print("|---|---|---|---|---|---|")
    for model, (seconds, cpu, ok, status, its, worst, count) in rows.items():
        dt = ("" if model == "so" else f", dt {args.dt} s") + ("" if count == len(first.solution.muscles) else
                                                              f", {count} muscles")
        dt += f", tendons {args.tendons}" if model in ("cafaxc", "dm", "hill") else ""
        dt += ", curves own" if model in ("cafaxc", "hill") and args.curves == "own" else ""
        dt = f" ({dt[2:]})" if dt else ""
        print(f"| {model}{dt} | {seconds:.2f} | {cpu:.2f} | {ok} ({status}) | {its} | {100 * worst[1]:.2f} % "
              f"({worst[0]}) |")


if __name__ == "__main__":
    main()
