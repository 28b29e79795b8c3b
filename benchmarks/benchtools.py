"""Shared by the benchmark scripts: the median time of a call, a fresh-process timing, the compiled core of a run,
the Markdown table; for the scripts a user runs with flags (the joint solve's), a command line whose every refusal
is one line before any work."""
import argparse
import functools
import math
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np


def median_time(fn, repeat=50, warmup=3, clock=time.perf_counter):
    """Median time of ``fn()`` in s over ``repeat`` calls after ``warmup`` untimed ones.

    ``clock``: wall time by default; ``time.process_time`` gives the cpu time of every thread of the process.
    """
    for _ in range(warmup):
        fn()
    samples = []
    for _ in range(repeat):
        t = clock()
        fn()
        samples.append(clock() - t)
    return statistics.median(samples)


def compiled_core(setup, rtol=1e-6, atol=1e-9, h_max=np.inf, max_steps=10**6):
    """A zero-argument callable running ``setup``'s compiled `simulate` entry alone (no Python set-up, no Result).

    Like `cafaxc.simulate`, it allocates the entry's outputs (states, statistics, MTU length, forces) per call.
    """
    from cafaxc.engines.compiled import entries
    from cafaxc.engines.kernel_io import RunTables

    run = entries(setup.model, setup.segment).simulate
    n_t, n_x = setup.t_out.size, setup.x0.size

    def core():
        l_mt = np.empty(n_t) if setup.segment else setup.l_mt(None)
        return run(setup.x0, setup.t_out, setup.segments, setup.smooth, setup.p, setup.inputs, rtol, atol, h_max,
                   max_steps, np.full((n_t, n_x), np.nan), np.zeros(3, np.int64), RunTables(l_mt, np.empty((n_t, 3))))

    return core


def fresh_process(code, env=None):
    """Wall time in s of ``python -c code`` in a new interpreter, with ``env`` added to the environment."""
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, env={**os.environ, **(env or {})})
    return time.perf_counter() - t


def print_table(rows, goal_header="goal"):
    """Print (measurement, value, goal) rows as the Markdown table the README quotes."""
    print(f"| measurement | this machine | {goal_header} |")
    print("|---|---|---|")
    for name, value, goal in rows:
        print(f"| {name} | {value} | {goal} |")


# ---- command lines of the scripts a user runs with flags ----------------------------------------------------------

class Parser(argparse.ArgumentParser):
    """argparse whose every error is one line, ``<script>: error: <sentence>`` (exit 2), as the cafaxc command's."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def number(option, kind=float, minimum=None, positive=False):
    """argparse type: a finite ``kind`` number, ``positive`` or at least ``minimum``; one sentence naming ``option``
    (cafaxc's own command-line numbers, `cafaxc.cli`)."""
    from cafaxc.cli import number_argument

    if positive and kind is int:
        return number_argument(option, kind, 1, strict=False)
    if positive:
        return number_argument(option, kind, 0.0)
    return number_argument(option, kind, minimum, strict=False)


def names(option, choices=None, what="name"):
    """argparse type: comma-separated names, none empty and none twice, each one of ``choices`` when given."""

    def parse(text):
        listed = [n.strip() for n in text.split(",")]
        if not any(listed):
            raise argparse.ArgumentTypeError(f"{option} {text!r} names no {what}")
        if not all(listed):
            raise argparse.ArgumentTypeError(f"{option} {text!r} holds an empty name")
        twice = [n for k, n in enumerate(listed) if n in listed[:k]]
        if twice:
            raise argparse.ArgumentTypeError(f"{option} names {twice[0]!r} twice")
        unknown = [n for n in listed if choices is not None and n not in choices]
        if unknown:
            raise argparse.ArgumentTypeError(f"{option}: unknown name {unknown[0]!r}; choose from {', '.join(choices)}")
        return listed

    return parse


def window(option):
    """argparse type: ``T0,T1``, two finite times in s with T1 after T0."""

    def parse(text):
        try:
            t0, t1 = (float(v) for v in text.split(","))
        except ValueError:
            raise argparse.ArgumentTypeError(f"{option} must be two times in s, T0,T1, got {text!r}") from None
        if not (math.isfinite(t0) and math.isfinite(t1)):
            raise argparse.ArgumentTypeError(f"{option} must be two finite times in s, got {text!r}")
        if not t1 > t0:
            raise argparse.ArgumentTypeError(f"{option} must end after it starts, got {text!r}")
        return t0, t1

    return parse


def check_spacing(parser, dt, t0, t1, what="the window"):
    """One line (``parser.error``) when the node spacing ``dt`` (s) is longer than the window ``t0``–``t1``."""
    if dt > t1 - t0:
        parser.error(f"--dt {dt:g} s is longer than {what} {t0:g}–{t1:g} s; choose a smaller node spacing")


def check_lead_in(parser, lead_in, t0, inputs):
    """One line (``parser.error``) before any work when ``lead_in`` s before the window start ``t0`` (s) reach back
    before the first time of one of the ``inputs`` (OpenSim storage files: the motion, the moments). The solve
    refuses it as well, but only when its row comes, after the rows and runs before it."""
    from cafaxc.opensim import read_storage

    if not lead_in:
        return
    firsts = {Path(f).name: float(read_storage(f).time[0]) for f in inputs}
    first = max(firsts.values())
    if t0 - lead_in < first - 1e-9:
        starts = ", ".join(f"{name} starts at {value:.6g} s" for name, value in firsts.items())
        parser.error(f"--lead-in {lead_in:g} s starts the solve at {t0 - lead_in:.6g} s, before the data ({starts}); "
                     f"at most {max(t0 - first, 0.0):.6g} s before the window's start {t0:g} s")


def data_folder(parser, data):
    """The data directory of ``--data`` (else CAFAXC_DATA, then ../shared/data); one line when there is none."""
    from cafaxc.data import DataError, resolve_data_dir

    try:
        found = resolve_data_dir(data)
    except DataError as exc:
        parser.error(str(exc))
    if found is None:
        parser.error("no data directory: pass --data DIR or set CAFAXC_DATA")
    return found


def one_line_errors(main):
    """``main`` with the project's refusals (a bad value found while it runs: ParameterError, DataError, OutputError,
    FileExistsError) printed as one line ``<script>: error: <sentence>`` with exit 2, not a traceback."""
    from cafaxc.data import DataError
    from cafaxc.files import OutputError
    from cafaxc.validation import ParameterError

    @functools.wraps(main)
    def run(*args, **kwargs):
        try:
            return main(*args, **kwargs)
        except (ParameterError, DataError, OutputError, FileExistsError) as exc:
            overwrite = " (pass --force to overwrite)" if isinstance(exc, FileExistsError) else ""
            print(f"{Path(sys.argv[0]).name}: error: {exc}{overwrite}", file=sys.stderr)
            raise SystemExit(2) from None

    return run
