"""Command line: ``cafaxc simulate`` (one run to CSV) and ``cafaxc reproduce`` (the paper). Errors in user input are one sentence and exit code 2."""
from __future__ import annotations

import argparse
import sys

from .parameters import ParameterError

STIMULI = ("twitch", "tetanus", "train", "constant")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"cafaxc: error: {message}\n")


def _positive(name):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not value > 0 or value != value or value == float("inf"):
            raise argparse.ArgumentTypeError(f"{name} must be a positive finite number, got {text!r}")
        return value

    return parse


def _finite(name):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if value != value or abs(value) == float("inf"):
            raise argparse.ArgumentTypeError(f"{name} must be a finite number, got {text!r}")
        return value

    return parse


def build_parser():
    from .models import MODELS
    from .presets import PRESETS

    parser = _Parser(prog="cafaxc", description="Simulate muscle force development (CaFaXC and comparison models).")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    sim = sub.add_parser("simulate", help="simulate one run and write a CSV")
    sim.add_argument("--model", choices=list(MODELS), default="cafaxc")
    sim.add_argument("--preset", default="human-quadriceps", help=f"one of: {', '.join(PRESETS)}")
    sim.add_argument("--params", metavar="FILE.toml", help="parameter file (overrides --preset)")
    sim.add_argument("--stimulus", choices=STIMULI, default="tetanus")
    sim.add_argument("--rate", type=_positive("--rate"), help="pulse rate in Hz (train)")
    sim.add_argument("--level", type=_finite("--level"), help="excitation level (constant)")
    sim.add_argument("--duration", type=_positive("--duration"), default=0.3, help="seconds (default 0.3)")
    sim.add_argument("--angle", type=_finite("--angle"), help="joint angle in degrees (default: the preset's)")
    sim.add_argument("--tau-act", type=_positive("--tau-act"), help="activation time constant in s")
    sim.add_argument("--dt", type=_positive("--dt"), default=0.001, help="output spacing in s (default 0.001)")
    sim.add_argument("--out", metavar="FILE.csv", help="CSV file to write (default: standard output)")
    sim.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    rep = sub.add_parser("reproduce", help="run every experiment of the paper; write figures and a report")
    rep.add_argument("--data", metavar="DIR", help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    rep.add_argument("--out", metavar="DIR", default="cafaxc-report", help="output directory (default ./cafaxc-report)")
    rep.add_argument("--only", metavar="LIST", help="comma-separated experiments, e.g. fig4,fig7")
    rep.add_argument("--jobs", type=_positive_int("--jobs"), default=1, help="parallel worker threads")
    return parser


def _positive_int(name):
    def parse(text):
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a positive integer, got {text!r}") from None
        if value < 1:
            raise argparse.ArgumentTypeError(f"{name} must be a positive integer, got {text!r}")
        return value

    return parse


def _reproduce(args):
    from .experiments.reproduce import reproduce

    only = [s.strip() for s in args.only.split(",") if s.strip()] if args.only else None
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
    from .parameters import load_parameters, preset
    from .simulation import simulate

    params = load_parameters(args.params) if args.params else preset(args.preset)
    if args.tau_act is not None:
        params = params.replace(tau_act=args.tau_act)
    if args.dt > args.duration:
        raise ParameterError(f"--dt ({args.dt} s) must not exceed --duration ({args.duration} s)")
    result = simulate(args.model, params, _excitation(args), args.angle, duration=args.duration, dt=args.dt)
    if args.out:
        result.to_csv(args.out, overwrite=args.force)
        print(f"wrote {len(result.t)} rows to {args.out}", file=sys.stderr)
    else:
        import csv

        writer = csv.writer(sys.stdout)
        writer.writerow(result.columns())
        for row in result.table():
            writer.writerow([repr(float(v)) for v in row])
    return 0


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    from .data import DataError
    from .experiments.reproduce import OutputError
    from .simulation import IntegrationError

    try:
        return {"simulate": _simulate, "reproduce": _reproduce}[args.command](args)
    except FileExistsError as exc:
        print(f"cafaxc: error: {exc} (pass --force to overwrite)", file=sys.stderr)
        return 2
    except (ParameterError, IntegrationError, OSError, DataError, OutputError) as exc:
        print(f"cafaxc: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
