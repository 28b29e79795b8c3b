"""Command line: ``cafaxc simulate`` (one run to CSV), ``reproduce`` (the paper), ``fit`` (rates, time constants) and
``data fetch`` (the paper's digitised data). Errors in user input are one sentence and exit code 2."""
from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
import threading

from .fitting.cli import PoorFitError, time_constants_command as _fit_time_constants
from .parameters import ParameterError

STIMULI = ("twitch", "tetanus", "train", "constant")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"cafaxc: error: {message}\n")


def number_argument(name, kind=float, minimum=None, strict=True):
    """An argparse ``type=``: the text of option ``name`` as a finite ``kind`` (float or int) number, above
    (``strict``) or at least ``minimum`` when given; else one sentence naming ``name`` and what was expected
    (``--dt must be a positive finite number, got '0'``). The cafaxc command's numbers, and those of the scripts in
    ``benchmarks/`` (`benchtools.number`), are all read with it."""
    noun = "integer" if kind is int else "finite number"
    positive = minimum is not None and ((minimum == 0 and strict) or (kind is int and minimum == 1 and not strict))
    expected = f"a {'positive ' if positive else ''}{noun}" if minimum is None or positive else \
        f"{'an' if noun[0] in 'aeiou' else 'a'} {noun} >= {minimum}"

    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be {expected}, got {text!r}") from None
        bad = value != value or abs(value) == float("inf")
        if minimum is not None:
            bad = bad or (value <= minimum if strict else value < minimum)
        if bad:
            raise argparse.ArgumentTypeError(f"{name} must be {expected}, got {text!r}")
        return value

    return parse


def _positive(name):
    return number_argument(name, float, 0.0)


def _finite(name):
    return number_argument(name, float)


def build_parser():
    from .models import MODELS
    from .presets import PRESETS

    parser = _Parser(prog="cafaxc", description="Simulate muscle force development (CaFaXC and comparison models).")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    sim = sub.add_parser("simulate", help="simulate one run and write a CSV")
    sim.add_argument("--model", choices=[m for m, v in MODELS.items() if v.muscle_class is None], default="cafaxc")
    sim.add_argument("--preset", default="human-quadriceps", help=f"one of: {', '.join(PRESETS)}")
    sim.add_argument("--params", metavar="FILE.toml", help="parameter file (overrides --preset)")
    sim.add_argument("--stimulus", choices=STIMULI, default="tetanus")
    sim.add_argument("--rate", type=_positive("--rate"), help="pulse rate in Hz (train)")
    sim.add_argument("--level", type=_finite("--level"), help="excitation level (constant)")
    sim.add_argument("--duration", type=_positive("--duration"), default=0.3, help="seconds (default 0.3)")
    sim.add_argument("--angle", type=_finite("--angle"), help="joint angle in degrees (default: the preset's, "
                     "cafaxc.presets.default_angle)")
    sim.add_argument("--tau-act", type=_positive("--tau-act"), help="activation time constant in s")
    sim.add_argument("--dt", type=_positive("--dt"), default=0.001, help="output spacing in s (default 0.001)")
    sim.add_argument("--energetics", nargs="?", const="mechanistic", choices=("mechanistic", "umberger2003",
                     "bhargava2004", "lichtwark2005"), help="add energy-rate columns E_<component>_W (default method: mechanistic)")
    sim.add_argument("--out", metavar="FILE.csv", help="CSV file to write; '-' or none: standard output. A device or "
                     "FIFO is written directly, a symbolic link is followed to its file")
    sim.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    sim.add_argument("--allow-unphysical", action="store_true",
                     help="run excitation levels outside [0, 1], joint angles outside the preset's range and "
                          "initial states that are not physical instead of refusing them")
    rep = sub.add_parser("reproduce", help="run every experiment of the paper; write figures and a report")
    rep.add_argument("--data", metavar="DIR", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    rep.add_argument("--out", metavar="DIR", default="cafaxc-report", help="output directory (default ./cafaxc-report)")
    rep.add_argument("--only", metavar="LIST", help="comma-separated experiments, e.g. fig4,fig7")
    rep.add_argument("--jobs", type=_positive_int("--jobs"), default=1, help="parallel worker threads")
    fit = sub.add_parser("fit", help="identify parameters from data")
    fit_sub = fit.add_subparsers(dest="fit_command", metavar="{rates,time-constants}", required=True,
                                 parser_class=_Parser)
    rates = fit_sub.add_parser("rates", help="cross-bridge rates f1 = g1, g2, g3 from a Hill force-velocity curve")
    rates.add_argument("--vmax", type=_positive("--vmax"), required=True, help="maximal shortening velocity (l_opt/s)")
    rates.add_argument("--curvature", type=_positive("--curvature"), required=True, help="Hill curvature A")
    rates.add_argument("--asymptote", type=_positive("--asymptote"), default=1.5, help="eccentric asymptote (F_i)")
    rates.add_argument("--procedure", choices=("P1", "P2"), default="P1", help="force grid (P1) or velocity grid (P2)")
    rates.add_argument("--preset", default="human-quadriceps", help="parameter set giving the gear ratio gamma")
    tc = fit_sub.add_parser("time-constants", help="activation and facilitation time constants from twitch + tetanus")
    tc.add_argument("--twitch", required=True, metavar="FILE", help="CSV: time, force")
    tc.add_argument("--tetanus", required=True, metavar="FILE", help="CSV: time, force (same force unit)")
    tc.add_argument("--preset", default="human-quadriceps")
    tc.add_argument("--params", metavar="FILE.toml", help="start from this parameter file instead of --preset")
    tc.add_argument("--model", choices=("cafaxc", "hill", "dm", "cafac"), default="cafaxc")
    tc.add_argument("--free", default="tau_deact,tau_fac,tau_def", help="comma-separated time constants to fit")
    tc.add_argument("--time-unit", choices=("s", "ms"), default="s")
    tc.add_argument("--out", required=True, metavar="FILE.toml", help="fitted parameter file to write")
    tc.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    tc.add_argument("--accept-poor-fit", action="store_true",
                    help="write --out even when an R² is below 0.9 or a value sits at a bound (else exit status 3)")
    data = sub.add_parser("data", help="the paper's digitised data (third-party, never part of the package)")
    data_sub = data.add_subparsers(dest="data_command", metavar="{fetch}", required=True, parser_class=_Parser)
    fetch = data_sub.add_parser("fetch", help="download the digitised data from the authors' repository at a pinned "
                                "commit, verify every file's SHA-256 and install them where cafaxc finds them")
    fetch.add_argument("--to", metavar="DIR", help="destination folder (default: the user data folder, "
                       "$XDG_DATA_HOME/cafaxc/data or ~/.local/share/cafaxc/data)")
    fetch.add_argument("--from", dest="source", metavar="URL_OR_DIR",
                       help="another source with the same human/ and mouse/ files: a base URL (https://, http://, "
                       "file://) or a local folder (default: the authors' repository)")
    fetch.add_argument("--force", action="store_true", help="replace --to if it holds other files")
    from .opensim.cli import add_parser as add_opensim_parser

    add_opensim_parser(sub, _Parser)
    from .scale.cli import register, register_fit_options

    register(sub)
    register_fit_options(tc)
    return parser


def _positive_int(name):
    return number_argument(name, int, 1, strict=False)


def _fit_rates(args):
    from .fitting.rates import HillCurve, fit_rates
    from .parameters import preset

    fit = fit_rates(HillCurve(args.vmax, args.curvature, args.asymptote), preset(args.preset).gamma, args.procedure)
    print(f"procedure {fit.procedure} ({'converged' if fit.converged else 'NOT converged'}, {fit.iterations} iterations)")
    print(f"f1 = g1 = {fit.f1:.4f} 1/s\ng2 = {fit.g2:.3f} 1/s\ng3 = {fit.g3:.4f} 1/s")
    print(f"cost {fit.cost:.6g}, RMS force residual {fit.rms_residual:.4g} F0")
    return 0


def _fit(args):
    return {"rates": _fit_rates, "time-constants": _fit_time_constants}[args.fit_command](args)


def _data(args):
    from .data_fetch import MANIFEST, TIMEOUT_S, fetch_data

    def starting(base):
        print(f"fetching {len(MANIFEST)} data files from {base} (timeout {TIMEOUT_S:g} s each)", file=sys.stderr)

    folder = fetch_data(args.to, args.source, overwrite=args.force, manifest=MANIFEST, on_start=starting).resolve()
    print(f"{len(MANIFEST)} data files verified (SHA-256) in {folder}; cafaxc reproduce finds them there"
          + ("" if args.to is None else f" with --data {folder} or CAFAXC_DATA={folder}"), file=sys.stderr)
    return 0


def _opensim(args):
    from .opensim.cli import dispatch

    return dispatch(args)


def _reproduce(args):
    from .experiments.reproduce import reproduce

    only = [s.strip() for s in args.only.split(",") if s.strip()] if args.only is not None else None
    experiments, out = reproduce(args.out, args.data, only, args.jobs)
    metrics = [m for e in experiments.values() for m in e.metrics]
    passed = sum(m.passed is True for m in metrics)
    failed = sum(m.passed is False for m in metrics)
    print(f"{passed} within tolerance, {failed} outside; report: {out / 'report.html'}", file=sys.stderr)
    return 0


def _excitation(args):
    from .inputs import Constant, Pulse, PulseTrain, Step

    if args.stimulus == "train":
        if args.rate is None:
            raise ParameterError("--stimulus train needs --rate HZ")
        return PulseTrain(args.rate)
    if args.rate is not None:
        raise ParameterError("--rate applies only to --stimulus train")
    if args.stimulus == "constant":
        if args.level is None:
            raise ParameterError("--stimulus constant needs --level X")
        return Constant(args.level)
    if args.level is not None:
        raise ParameterError("--level applies only to --stimulus constant")
    return Pulse() if args.stimulus == "twitch" else Step()


def _simulate(args):
    from .files import check_output_file
    from .parameters import load_parameters, load_settings, preset
    from .settings import DEFAULT_SETTINGS
    from .simulation import simulate

    if args.out is not None:
        check_output_file(args.out, args.force, inputs=(args.params,), option="--out")
    params = load_parameters(args.params) if args.params else preset(args.preset)
    settings = load_settings(args.params) if args.params else DEFAULT_SETTINGS
    if args.tau_act is not None:
        params = params.replace(tau_act=args.tau_act)
    if args.dt > args.duration:
        raise ParameterError(f"--dt ({args.dt} s) must not exceed --duration ({args.duration} s)")
    if args.energetics == "mechanistic":
        from .models import get_model

        if "Q1" not in get_model(args.model).state_names:
            raise ParameterError(f"--energetics mechanistic needs a cross-bridge model (dm, cafaxc, huxley); model "
                                 f"'{args.model}' has no cross-bridge ATP: use --energetics umberger2003, bhargava2004 "
                                 "or lichtwark2005")
    result = simulate(args.model, params, _excitation(args), args.angle, duration=args.duration, dt=args.dt,
                      allow_unphysical=args.allow_unphysical, settings=settings)
    if args.energetics:
        names, arrays = result.energetics(args.energetics).columns()
        result.extra["columns"] = dict(zip(names, arrays))
    if args.out is not None:  # '-' is standard output through the same writer
        result.to_csv(args.out, overwrite=args.force)
        if args.out != "-":
            print(f"wrote {len(result.t)} rows to {args.out}", file=sys.stderr)
    else:
        result.write_csv(sys.stdout)
        sys.stdout.flush()
    return 0


def _closed_pipe():
    """Standard output was closed by the reader (``cafaxc simulate | head -1``): stop quietly, status 141 like
    other tools killed by SIGPIPE; stdout is pointed at /dev/null so the final flush at exit cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    return 141


class Stopped(KeyboardInterrupt):
    """SIGTERM or SIGHUP (``timeout``, CI, batch schedulers, a closed terminal) raised as Ctrl-C's interrupt is."""

    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


@contextlib.contextmanager
def _stop_signals():
    """While a command runs, SIGTERM and SIGHUP stop it as Ctrl-C does (the atomic writers then remove their
    temporary files); set only on the main thread and where the signal still has its default action, restored after."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum, frame):
        raise Stopped(signum)

    previous = {}
    for name in ("SIGTERM", "SIGHUP"):
        number = getattr(signal, name, None)
        if number is not None and signal.getsignal(number) == signal.SIG_DFL:
            previous[number] = signal.signal(number, stop)
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _interrupted(signum, program):
    """One line for an interrupted command; exit status 128 + the signal's number. As the program (``program``),
    threads still running (queued experiments of ``reproduce`` that cannot be stopped) do not delay the exit."""
    name = "Ctrl-C" if signum == signal.SIGINT else signal.Signals(signum).name
    line = f"\ncafaxc: interrupted ({name}); a file being written was left as it was"
    code = 128 + int(signum)
    if program and any(t.is_alive() and not t.daemon for t in threading.enumerate()
                       if t is not threading.main_thread()):
        _stop_worker_processes()  # first: whatever the stopped processes print comes before the line
        print(line, file=sys.stderr)
        sys.stderr.flush()
        with contextlib.suppress(Exception):
            sys.stdout.flush()
        os._exit(code)
    print(line, file=sys.stderr)
    return code


def _stop_worker_processes(grace=2.0):
    """Terminate the worker processes this process started through `multiprocessing` (e.g. the process pool of
    ``opensim track`` inside ``reproduce``): exiting without them would leave them running, holding the terminal's
    output, until their queued work is done. Each gets SIGTERM, then SIGKILL after ``grace`` seconds (s)."""
    import multiprocessing

    import multiprocessing.util

    children = multiprocessing.active_children()
    for child in children:
        with contextlib.suppress(Exception):
            child.terminate()
    for child in children:
        with contextlib.suppress(Exception):
            child.join(grace)
            if child.is_alive():
                child.kill()
    # what multiprocessing does at a normal exit (os._exit skips it): run the finalizers, which release the pools'
    # semaphores (else its resource tracker prints a "leaked semaphore" warning after the interrupt's line)
    with contextlib.suppress(Exception):
        multiprocessing.util._exit_function()
    # and stop multiprocessing's resource tracker now, waiting for it: it warns on this process's standard error
    # about what a terminated worker left registered, which must not come after the interrupt's line
    with contextlib.suppress(Exception):
        from multiprocessing import resource_tracker

        resource_tracker._resource_tracker._stop()


def main(argv=None):
    """Run the command line; returns the exit status (0 success, 2 bad input, 3 a fit too poor to write)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    from .data import DataError
    from .engines.status import IntegrationError
    from .files import OutputError
    from .scale.extra import ExtraMissing
    from .scale.sweep import SweepError

    from .files import STDOUT, messages_to_stderr

    try:
        handler = getattr(args, "handler", None)  # sub-commands registered by other modules (cafaxc.scale.cli)
        if handler is None:
            handler = {"simulate": _simulate, "reproduce": _reproduce, "fit": _fit, "opensim": _opensim,
                       "data": _data}[args.command]
        with _stop_signals():
            if getattr(args, "out", None) == STDOUT:  # the data alone on standard output, messages on standard error
                with messages_to_stderr():
                    return handler(args)
            return handler(args)
    except KeyboardInterrupt as exc:  # Ctrl-C, SIGTERM or SIGHUP
        return _interrupted(getattr(exc, "signum", signal.SIGINT), program=argv is None)
    except BrokenPipeError:
        return _closed_pipe()
    except PoorFitError as exc:
        print(f"cafaxc: error: {exc}", file=sys.stderr)
        return 3
    except FileExistsError as exc:
        print(f"cafaxc: error: {exc} (pass --force to overwrite)", file=sys.stderr)
        return 2
    except (ParameterError, IntegrationError, OSError, DataError, OutputError, SweepError,
            ExtraMissing) as exc:
        print(f"cafaxc: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
