"""``cafaxc opensim import|run|track|solve``: registered from `cafaxc.cli` by `add_parser` and `dispatch`."""
from __future__ import annotations

import argparse
import sys

from ..parameters import ParameterError


def _names(text, option="--muscles", what="muscle", example="soleus_r,vasti_r"):
    """The names of a comma-separated list option (None: the option was left out); one sentence for an empty list
    or an empty name."""
    if text is None:
        return None
    names = [s.strip() for s in text.split(",")]
    if not any(names):
        raise ParameterError(f"{option} {text!r} names no {what}; expected comma-separated {what} names, e.g. "
                             f"{option} {example} (leave the option out for every {what})")
    if not all(names):
        raise ParameterError(f"{option} {text!r} holds an empty name; expected comma-separated {what} names, e.g. "
                             f"{option} {example}")
    return names


UNPHYSICAL_HELP = ("no warning for a muscle whose resting fibre (MTU length minus tendon slack length) leaves "
                   "[0.5, 2] l_opt; such a muscle runs either way, as in OpenSim")


def _check_out(args, *inputs):
    """Refuse ``--out`` before any work: a missing folder, a folder, an existing file without --force, an input."""
    from ..files import check_output_file

    check_output_file(args.out, args.force, inputs=inputs, option="--out")


def _printing_warnings(function, *args, **kwargs):
    """``function(*args, **kwargs)`` with every warning it raises printed as one ``cafaxc: warning:`` line."""
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            return function(*args, **kwargs)
        finally:
            for w in caught:
                print(f"cafaxc: warning: {w.message}", file=sys.stderr)


def _tendons_argument(parser):
    from .osim import TENDONS

    parser.add_argument("--tendons", choices=TENDONS, default="file",
                        help="tendons of the cafaxc, hill and dm muscles: 'file' (default) each muscle's "
                             "ignore_tendon_compliance, 'compliant' or 'rigid' every one (OpenSim's own classes "
                             "keep the file's)")


def add_parser(sub, parser_class):
    """Add the ``opensim`` command with its ``import``, ``run``, ``track`` and ``solve`` subcommands to an argparse
    subparsers object."""
    from .classes import MODEL_KINDS

    osim = sub.add_parser("opensim", help="OpenSim models, motions and excitations: import muscles, run them")
    osim_sub = osim.add_subparsers(dest="opensim_command", required=True, parser_class=parser_class)
    imp = osim_sub.add_parser("import", help="muscle parameters from an .osim model, one TOML table per muscle")
    imp.add_argument("model", metavar="MODEL.osim")
    imp.add_argument("--out", required=True, metavar="FILE.toml", help="parameter file to write")
    imp.add_argument("--base", default="human-quadriceps", help="preset for the fields OpenSim does not define")
    imp.add_argument("--muscles", metavar="LIST", help="comma-separated muscle names (default: all)")
    imp.add_argument("--overrides", metavar="FILE.toml", help="[default] and [muscles.NAME] field overrides")
    _tendons_argument(imp)
    imp.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    run = osim_sub.add_parser("run", help="simulate every muscle of a model over a motion; write forces")
    run.add_argument("--osim", required=True, metavar="MODEL.osim", help="OpenSim model")
    run.add_argument("--kinematics", metavar="Q.sto", help="coordinates (.mot/.sto); lengths through OpenSim "
                     "unless --lengths is given")
    run.add_argument("--excitations", required=True, metavar="CONTROLS.sto", help="OpenSim controls .sto or CSV")
    run.add_argument("--lengths", metavar="LENGTH.sto", help="MuscleAnalysis *_Length.sto (no OpenSim needed)")
    run.add_argument("--model", choices=MODEL_KINDS, default="cafaxc",
                     help="opensim: each muscle's own OpenSim class (e.g. Millard2012EquilibriumMuscle)")
    run.add_argument("--curves", choices=("cafaxc", "own"), default="cafaxc",
                     help="element curves of --model cafaxc/hill: cafaxc's, or the muscle's own OpenSim curves")
    run.add_argument("--muscles", metavar="LIST", help="comma-separated muscle names (default: all)")
    run.add_argument("--start", type=float, metavar="S", help="window start in s")
    run.add_argument("--end", type=float, metavar="S", help="window end in s")
    run.add_argument("--base", default="human-quadriceps", help="preset for the fields OpenSim does not define")
    _tendons_argument(run)
    run.add_argument("--params", metavar="MUSCLES.toml", help="muscle parameters written by 'cafaxc opensim "
                     "import' (default: import --osim with --base)")
    run.add_argument("--all", action="store_true", help="write every quantity (muscle|quantity columns), "
                     "not only the tendon forces")
    run.add_argument("--out", required=True, metavar="FORCES.sto", help="output .sto (or .csv)")
    run.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    run.add_argument("--allow-unphysical", action="store_true", help=UNPHYSICAL_HELP)
    tr = osim_sub.add_parser("track", help="the excitation each muscle needs to produce a target force on its path")
    tr.add_argument("--osim", required=True, metavar="MODEL.osim", help="OpenSim model")
    tr.add_argument("--kinematics", metavar="Q.sto", help="coordinates (.mot/.sto); lengths through OpenSim "
                    "unless --lengths is given")
    tr.add_argument("--forces", required=True, metavar="FORCES.sto", help="target tendon forces (N), one column "
                    "per muscle, e.g. CMC's *_Actuation_force.sto")
    tr.add_argument("--lengths", metavar="LENGTH.sto", help="MuscleAnalysis *_Length.sto (no OpenSim needed)")
    tr.add_argument("--model", choices=("cafaxc", "hill", "dm"), default="cafaxc")
    tr.add_argument("--muscles", metavar="LIST", help="comma-separated muscle names (default: all)")
    tr.add_argument("--start", type=float, metavar="S", help="window start in s")
    tr.add_argument("--end", type=float, metavar="S", help="window end in s")
    tr.add_argument("--dt", type=float, default=0.005, metavar="S", help="node spacing in s (default 0.005)")
    tr.add_argument("--parallel", choices=("process", "serial"), default="process",
                    help="how the per-muscle solves run side by side (default: separate processes)")
    tr.add_argument("--workers", type=int, metavar="N", help="parallel solves (default: the number of CPUs)")
    tr.add_argument("--base", default="human-quadriceps", help="preset for the fields OpenSim does not define")
    tr.add_argument("--out", required=True, metavar="EXCITATIONS.sto", help="output controls .sto (or .csv)")
    tr.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    tr.add_argument("--allow-unphysical", action="store_true", help=UNPHYSICAL_HELP)
    sv = osim_sub.add_parser("solve", help="the excitations every muscle needs for a motion, solved jointly at the "
                             "joints (CaFaXC, Hill, DM, CaFaC, OpenSim's own classes or static optimization)")
    sv.add_argument("--osim", required=True, metavar="MODEL.osim", help="OpenSim model")
    sv.add_argument("--kinematics", required=True, metavar="IK.mot", help="coordinates (.mot/.sto)")
    loads = sv.add_mutually_exclusive_group(required=True)
    loads.add_argument("--moments", metavar="ID.sto", help="inverse-dynamics result (<coordinate>_moment columns)")
    loads.add_argument("--external-loads", metavar="GRF.xml", help="ExternalLoads file: the moments by OpenSim's "
                       "own inverse dynamics of --kinematics (muscles excluded, cached)")
    sv.add_argument("--id-lowpass", type=float, metavar="HZ", help="with --external-loads: low-pass "
                    "cut-off of the coordinates in OpenSim's inverse dynamics (default 6 Hz; 0: no filtering; "
                    "below 0.9 of the motion's Nyquist frequency)")
    sv.add_argument("--model", choices=SOLVE_CHOICES, default="cafaxc", help="muscle model ('cafac': CaFaXC's "
                    "calcium and facilitation on the Hill contraction; 'opensim': each muscle with its own OpenSim "
                    "class), or 'so' for static optimization (default cafaxc)")
    sv.add_argument("--muscles", metavar="LIST", help="comma-separated muscle names (default: all, or those "
                    "spanning --coordinates)")
    sv.add_argument("--coordinates", metavar="LIST", help="comma-separated coordinates to balance (default: every "
                    "coordinate a selected muscle spans)")
    sv.add_argument("--emg", metavar="EMG.sto", help="raw EMG to track (needs --emg-map; with --model so compared "
                    "with the solution, not tracked)")
    sv.add_argument("--emg-map", metavar="FILE", help="lines 'muscle = EMG column'")
    sv.add_argument("--t0", type=float, metavar="S", help="window start in s")
    sv.add_argument("--t1", type=float, metavar="S", help="window end in s")
    sv.add_argument("--dt", type=float, default=0.01, metavar="S", help="node spacing in s (default 0.01)")
    sv.add_argument("--cost", choices=("excitation2", "activation3"), default=None, help="effort term of the "
                    "joint solve: the sum of squared excitations (default) or of cubed activations")
    sv.add_argument("--max-iterations", type=int, default=None, metavar="N",
                    help="IPOPT iteration limit of each attempt of a joint solve (default 1000; a joint solve that "
                    "fails under the adaptive barrier update is tried again under the monotone one)")
    sv.add_argument("--state-floors", action=argparse.BooleanOptionalAction, default=None, help="bound the "
                    "cross-bridge moments Q0, Q2 >= 0 at the nodes (CaFaXC, DM; default: on for cafaxc, off otherwise)")
    sv.add_argument("--closure", action=argparse.BooleanOptionalAction, default=None, help="keep the cross-bridge "
                    "moments where the DM closure is defined: their variance Q2/Q0 - (Q1/Q0)^2 >= 0.02 at the nodes "
                    "and mid-points (CaFaXC, DM; default: on)")
    sv.add_argument("--moment-ratios", action="store_true", help="the lifted form of the DM closure: Q1/Q0 and "
                    "Q2/Q0 the variables of the cross-bridge moments instead of Q1, Q2 (CaFaXC, DM; default off)")
    sv.add_argument("--initial-activation", choices=("free", "steady"), default=None, help="first node: the "
                    "activation states chosen by the solve ('free': the muscles enter the window active) or in steady "
                    "state under the first excitation (default: free for cafaxc, steady otherwise)")
    sv.add_argument("--lead-in", type=float, default=None, metavar="S", help="seconds solved before --t0 and "
                    "discarded, the first node at rest: the muscles enter the window in the states the motion before "
                    "it leaves them (the inputs must reach back that far; default none)")
    sv.add_argument("--switch-width", type=float, default=None, metavar="W", help="width (activation units) over "
                    "which the activation chain's time-constant switch is blended in the collocation (default 0.01); "
                    "narrower is closer to the exact model run forward, and harder for IPOPT")
    sv.add_argument("--formulation", choices=("implicit", "explicit"), default=None, help="contraction collocated "
                    "with the fibre velocity a variable (implicit, the default for cafaxc, dm, hill and OpenSim's "
                    "compliant classes) or given by the right-hand side (explicit; OpenSim's classes with a rigid "
                    "tendon have only this form)")
    sv.add_argument("--slack-rounding", action=argparse.BooleanOptionalAction, default=False, help="round each "
                    "compliant CaFaXC/DM tendon's kink at slack in the implicit form, as the Hill-type models' "
                    "(default: off; the exact kink converged the 18-muscle cycle, the rounding did not)")
    sv.add_argument("--curves", choices=("cafaxc", "own"), default="cafaxc",
                    help="element curves of --model cafaxc/hill: cafaxc's, or the muscle's own OpenSim curves")
    sv.add_argument("--base", default="human-quadriceps", help="preset for the fields OpenSim does not define")
    _tendons_argument(sv)
    sv.add_argument("--out", required=True, metavar="DIR", help="output folder (excitations.sto, reserves.sto, "
                    "activations.sto, tendon_forces.sto, states.sto, summary.json, report.png)")
    sv.add_argument("--force", action="store_true", help="overwrite the outputs in --out")
    sv.add_argument("--allow-unphysical", action="store_true", help=UNPHYSICAL_HELP)
    return osim


SOLVE_CHOICES = ("cafaxc", "hill", "dm", "cafac", "opensim", "so")  # cafaxc.opensim.solve.SOLVE_MODELS (tested equal)


def _solve(args):
    from .solve import check_outputs, solve

    from .inverse_dynamics import DEFAULT_LOWPASS_HZ

    if (args.emg is None) != (args.emg_map is None):
        raise ParameterError("--emg needs --emg-map FILE (lines 'muscle = EMG column') and --emg-map needs --emg "
                             "EMG.sto (the raw EMG); give both or neither")
    if args.id_lowpass is not None and args.moments is not None:
        raise ParameterError("--id-lowpass filters the coordinates of OpenSim's inverse dynamics (--external-loads); "
                             "the moments of --moments are used as they are: leave it out")
    lowpass = DEFAULT_LOWPASS_HZ if args.id_lowpass is None else (args.id_lowpass or None)
    check_outputs(args.out, args.force, (args.osim, args.kinematics, args.moments, args.external_loads, args.emg,
                                         args.emg_map))
    result = _printing_warnings(
        solve, args.osim, args.kinematics, args.moments, external_loads=args.external_loads, model=args.model,
        muscles=_names(args.muscles),
        coordinates=_names(args.coordinates, "--coordinates", "coordinate", "knee_angle_r,ankle_angle_r"),
        emg=args.emg, emg_map=args.emg_map, t0=args.t0, t1=args.t1, dt=args.dt, cost=args.cost or "excitation2",
        base=args.base, tendons=args.tendons, max_iterations=args.max_iterations, state_floors=args.state_floors,
        initial_activation=args.initial_activation, formulation=args.formulation, id_lowpass=lowpass,
        allow_unphysical=args.allow_unphysical, closure=args.closure, slack_rounding=args.slack_rounding,
        lead_in=args.lead_in, moment_ratios=args.moment_ratios, switch_width=args.switch_width,
        curves=args.curves)
    result.write(args.out, overwrite=args.force)
    s = result.solution
    if result.unspanned:
        print(f"cafaxc: coordinates no selected muscle spans, not balanced: {', '.join(result.unspanned)}",
              file=sys.stderr)
    if result.left_out:
        print(f"cafaxc: coordinates left out of the balance: {', '.join(result.left_out)}", file=sys.stderr)
    worst = max(s.reserve_fraction().items(), key=lambda kv: kv[1])
    steps = f"{s.iterations} bounded least squares" if args.model == "so" else f"{s.iterations} iterations"
    print(f"{'converged' if result.converged else 'NOT converged'} ({s.status}, {steps}, "
          f"{s.seconds:.1f} s): {args.model}, {_count(len(s.muscles), 'muscle')}, "
          f"{_count(len(s.coordinates), 'coordinate')}, "
          f"{s.window_label()}; largest reserve {100 * worst[1]:.2f} % of the moment RMS ({worst[0]}); "
          f"wrote {args.out}", file=sys.stderr)
    missed = s.forward_reserve_fraction()
    if missed:
        most = max(missed.items(), key=lambda kv: kv[1])
        print(f"cafaxc: run forward through the exact model, the solved excitations miss up to {100 * most[1]:.2f} % "
              f"of the moment RMS ({most[0]}): the collocation's discretisation error plus the reserve "
              "(summary.json: forward_miss_fraction_of_moment_rms)", file=sys.stderr)
    if not result.converged:
        print(f"cafaxc: the {args.model} solve did not converge ({s.status}): the files in {args.out} hold IPOPT's "
              "last iterate, not a solution", file=sys.stderr)
    return 0 if result.converged else 1


def _count(n, noun):
    return f"{n} {noun}" + ("" if n == 1 else "s")


def _track(args):
    from pathlib import Path

    from ..data import DataError
    from .lengths import lengths_from_opensim, lengths_from_storage
    from .osim import import_model
    from .storage import read_storage
    from .track import REACH_TOLERANCE, track_muscles

    _check_out(args, args.osim, args.kinematics, args.forces, args.lengths)
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers must be a positive integer, got {args.workers}")
    # force tracking collocates the compliant tendon's own force: the file's ignore_tendon_compliance is not a form
    # of it (track_muscles refuses rigid tendons)
    model = _printing_warnings(import_model, args.osim, args.base, _names(args.muscles), tendons="compliant")
    names = list(model.muscles)
    forces = read_storage(args.forces)
    for m in names:
        if m not in forces.labels:
            raise DataError(f"force file '{args.forces}' has no column for muscle '{m}'")
        if (forces.column(m) < 0).any():
            raise DataError(f"force file '{args.forces}', column '{m}': target tendon forces must be >= 0 N")
    if args.lengths:
        paths = lengths_from_storage(args.lengths, names)
    elif args.kinematics:
        paths = lengths_from_opensim(model.path, args.kinematics, names, model.coordinates)
    else:
        raise ParameterError("cafaxc opensim track needs --lengths (a MuscleAnalysis *_Length.sto) or --kinematics "
                             "(lengths through OpenSim)")
    result = _printing_warnings(track_muscles, model.muscles, paths.time, paths.lengths, forces.time,
                                {m: forces.column(m) for m in names}, start=args.start, end=args.end, dt=args.dt,
                                model_kind=args.model, parallel=args.parallel, workers=args.workers,
                                allow_unphysical=args.allow_unphysical)
    result.to_sto(args.out, overwrite=args.force)
    for m, r in result.muscles.items():
        print(f"{m:>16s}  {r.iterations:5d} it  {r.seconds:6.1f} s  forward RMS {100 * r.rms_error:5.2f} % of peak  "
              f"{r.verdict}", file=sys.stderr)
    solved = sum(r.success for r in result.muscles.values())
    reached = sum(r.reached for r in result.muscles.values())
    print(f"wrote {args.model} excitations of {_count(len(names), 'muscle')} ({solved} solves converged, {reached} "
          f"targets reached to {100 * REACH_TOLERANCE:g} % of peak) in {result.seconds:.1f} s to {args.out}", file=sys.stderr)
    return 0 if solved == len(names) else 1


def _run(args):
    from .osim import import_model
    from .motion import run

    _check_out(args, args.osim, args.kinematics, args.excitations, args.lengths, args.params)
    muscles = _names(args.muscles)
    if args.params:
        from ..parameters import load_muscles

        model = _printing_warnings(import_model, args.osim, args.base, muscles, tendons=args.tendons)
        loaded = load_muscles(args.params)
        for m in list(model.muscles):
            if m not in loaded:
                raise ParameterError(f"parameter file '{args.params}' has no muscle '{m}'")
            model.muscles[m] = loaded[m]
    else:
        model = args.osim
    result = _printing_warnings(run, model, args.kinematics, args.excitations, args.model, muscles, args.start,
                                args.end, lengths=args.lengths, base=args.base, curves=args.curves,
                                tendons=args.tendons, allow_unphysical=args.allow_unphysical)
    result.to_sto(args.out, None if args.all else "tendon_force", overwrite=args.force)
    quantity = "outputs" if args.all else "tendon forces"
    print(f"wrote {args.model} {quantity} of {_count(len(result.muscles), 'muscle')}, "
          f"{result.time[0]:.4g}–{result.time[-1]:.4g} s, to {args.out}", file=sys.stderr)
    return 0


def _import(args):
    from .osim import import_model

    _check_out(args, args.model, args.overrides)
    model = _printing_warnings(import_model, args.model, args.base, _names(args.muscles), args.overrides,
                               tendons=args.tendons)
    model.to_toml(args.out, overwrite=args.force)
    print(f"wrote {_count(len(model.muscles), 'muscle')} ({', '.join(model.muscles)}) to {args.out}", file=sys.stderr)
    return 0


def dispatch(args):
    """Run the parsed ``opensim`` subcommand; returns the exit code."""
    from .lengths import OpenSimUnavailable

    try:
        return {"import": _import, "run": _run, "track": _track, "solve": _solve}[args.opensim_command](args)
    except OpenSimUnavailable as exc:
        print(f"cafaxc: error: {exc}", file=sys.stderr)
        return 2
