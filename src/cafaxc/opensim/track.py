"""The excitations CaFaXC needs: per muscle, the excitation that makes a muscle on its own MTU path
produce a target force (for example OpenSim's CMC forces), by `cafaxc.control.collocation.track_force`
(Hermite–Simpson + IPOPT, the MTU length trajectory a known input); all muscles solved in parallel.
"""
from __future__ import annotations

import os
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..parameters import ParameterError
from ..settings import DEFAULT_SETTINGS
from .rest_fibre import check_paths

PARALLEL = ("process", "serial")
# The PE slack kink rounded over 1 % of ℓ_opt in the collocation (`ModelOptions.pe_smoothing`): walking fibres
# cross their PE slack length, and IPOPT cycled on the kink of the exact stiffness (soleus_l, rect_fem_l). The
# forward force is simulated with the exact model.
PE_SMOOTHING = 0.01
# A converged solve whose collocated force misses the target by more than this RMS fraction of its peak is reported
# as "target not reachable": ten times the residual of a feasible round trip (a force made by the model itself,
# tracked back: < 0.1 %, tests/test_opensim_compare.py), so it is the target, not the discretisation.
REACH_TOLERANCE = 0.01
# The force of a muscle cannot follow its target's fast changes: the verdict of a miss with no excitation bound
# active names the target's content above this frequency (Hz), RMS, as a fraction of its peak (`fast_content`).
# CMC's forces of the walk hold 0.6-3.6 % of their peak above 10 Hz; tracked after a 10 Hz low-pass, every muscle
# whose force is not below its passive floor is collocated within 0.8 % (docs/guide/opensim.md).
FAST_CUTOFF = 10.0
# Default node spacing (s). The calcium time constant is 2 ms: with 10 ms nodes the Hermite–Simpson solution is not
# what the model does, and a forward simulation of the excitations found missed CMC's walking forces by 0.4–2.9
# points of peak more than the collocated force (no muscle reached); with 5 ms by 0.1–1.8 (5 reached), with 2.5 ms
# by 0.03–0.6 (the same 5, at twice the cost).
NODE_SPACING = 0.005


def fast_content(t, target, cutoff=FAST_CUTOFF):
    """RMS of ``target`` minus its zero-lag low-pass at ``cutoff`` Hz, as a fraction of its peak.

    The low-pass is a second-order Butterworth filter run forwards and backwards (`scipy.signal.sosfiltfilt`) on
    the uniform node times ``t`` (s); NaN if the cutoff is not below the nodes' Nyquist frequency or there are
    too few nodes.
    """
    from scipy.signal import butter, sosfiltfilt

    t, target = np.asarray(t, float), np.asarray(target, float)
    rate = (t.size - 1) / (t[-1] - t[0])
    if not (cutoff < 0.5 * rate and t.size > 12):
        return float("nan")
    smooth = sosfiltfilt(butter(2, cutoff, fs=rate, output="sos"), target)
    return float(np.sqrt(np.mean((target - smooth) ** 2)) / max(target.max(), 1e-12))


@dataclass
class MuscleTrack:
    """One muscle's tracking solve: excitation and forces at the nodes (absolute times, s; forces in N)."""

    name: str
    t: np.ndarray
    excitation: np.ndarray
    target: np.ndarray  # N
    force: np.ndarray  # N, the collocated tendon force
    forward_force: np.ndarray  # N, a forward simulation of the excitation from the same initial state
    status: str  # IPOPT's return status
    success: bool  # IPOPT converged
    iterations: int
    seconds: float  # IPOPT, s
    residual: float = float("nan")  # RMS of the collocated force minus the target, fraction of the target's peak
    floor_nodes: int = 0  # nodes with the force above the target by > REACH_TOLERANCE × peak and u = u_min
    ceiling_nodes: int = 0  # nodes with the force below the target by > REACH_TOLERANCE × peak and u = 1
    fast: float = float("nan")  # `fast_content` of the target: RMS above FAST_CUTOFF Hz, fraction of its peak

    @property
    def reached(self):
        """Converged, with both the collocated force and a forward simulation of the excitation within
        `REACH_TOLERANCE` (RMS, fraction of the target's peak) of the target."""
        return self.success and self.residual <= REACH_TOLERANCE and self.rms_error <= REACH_TOLERANCE

    @property
    def verdict(self):
        """One line: converged / converged on the nodes only (the forward check misses) / converged but the target
        not reachable (residual and why) / not converged."""
        if not self.success:
            return f"not converged ({self.status})"
        if self.reached:
            return "converged"
        if self.residual <= REACH_TOLERANCE:
            return (f"converged on the nodes, but a forward simulation of the excitation misses the target by "
                    f"{100 * self.rms_error:.1f} % of peak (RMS): the node spacing is too coarse for it")
        why = [f"u = u_min with force above target at {self.floor_nodes} nodes"] if self.floor_nodes else []
        why += [f"u = 1 with force below target at {self.ceiling_nodes} nodes"] if self.ceiling_nodes else []
        return (f"converged, target not reachable: least-squares residual {100 * self.residual:.1f} % of peak ("
                + ("; ".join(why) or "excitation within its bounds: the force cannot follow the target's changes, "
                   f"{100 * self.fast:.1f} % of its peak (RMS) above {FAST_CUTOFF:g} Hz")
                + ")")

    @property
    def rms_error(self):
        """RMS of the forward-simulated force minus the target, as a fraction of the target's peak."""
        return float(np.sqrt(np.mean((self.forward_force - self.target) ** 2)) / max(self.target.max(), 1e-12))


@dataclass
class TrackResult:
    """Tracking solves of several muscles, with the wall time of the whole (parallel) run."""

    muscles: dict  # name -> MuscleTrack
    seconds: float
    parallel: str
    workers: int
    statuses: dict = field(default_factory=dict)  # name -> `MuscleTrack.verdict`

    def to_sto(self, path, overwrite=False):
        """Write the excitations (one column per muscle, on the node times) as an OpenSim controls ``.sto``."""
        from .storage import write_storage

        first = next(iter(self.muscles.values()))
        return write_storage(path, first.t, {m: r.excitation for m, r in self.muscles.items()}, name="controls",
                             overwrite=overwrite,
                             comment="excitations from cafaxc opensim track (CaFaXC, Hermite-Simpson + IPOPT)")


MAX_NODES = 100_000
"""Most collocation nodes of one tracked muscle (500 s of motion at the default 0.005 s, `NODE_SPACING`)."""


def node_times(start, end, dt):
    """Uniform node times from ``start`` to ``end`` (s) with step close to ``dt``."""
    if not (isinstance(dt, (int, float)) and 0 < dt <= end - start):
        raise ParameterError(f"'dt' must be a positive step shorter than the window, got {dt!r}")
    steps = (end - start) / dt
    if steps > MAX_NODES:  # refused before any array or solver is built (dt 1e-9 s allocated 1.5 GiB before failing)
        raise ParameterError(f"'dt' {dt:g} s over the {end - start:g} s window gives {steps:,.0f} collocation nodes; "
                             f"the limit is {MAX_NODES:,} (cafaxc.opensim.track.MAX_NODES): choose a larger 'dt' "
                             "(--dt) or a shorter window (--start/--end)")
    n = int(round(steps))
    return np.linspace(start, end, max(n, 2) + 1)


def track_one(name, params, t, target, t_path, path, model_kind="cafaxc", tolerance=1e-6, max_iterations=500,
              settings=DEFAULT_SETTINGS, allow_unphysical=False):
    """Track one muscle's target tendon force (N, at the node times ``t``) on its path (``t_path``, m).

    The state at t[0] is the isometric steady state whose tendon force equals the first target value
    (``initial="target"`` of `track_force`; the quasi-static guess of ``"steady"`` started up to 11 % of the
    target's peak off, iliopsoas_r of the walk); the forward force is a
    `cafaxc.simulate` run of the excitation found, from that state (exact model). The collocation rounds the PE
    kink (`PE_SMOOTHING`) and is not expanded into scalar operations (``expand=False``: on 247 nodes CasADi's
    set-up of the expanded problem took longer than IPOPT). The least-squares residual and the nodes where a
    bound of u keeps the force off the target are kept (`MuscleTrack.verdict`). Both runs use the
    `NumericalSettings` ``settings``. ``allow_unphysical``: the forward run accepts a resting fibre outside
    [0.5, 2] ℓ_opt at the start (`track_muscles` checks the paths first and warns).
    """
    from ..control.collocation import track_force
    from ..inputs import LengthTrajectory, Sampled
    from ..models import get_model
    from ..simulation import simulate

    rel = t - t[0]
    fine = np.arange(t[0], t[-1] + 5e-4, 1e-3)  # the path on a uniform 1 ms grid (the files' grids can be uneven)
    mtu = LengthTrajectory(tuple(fine - t[0]), tuple(np.interp(fine, t_path, path)))
    res = track_force(rel, np.asarray(target) / params.f_max, model_kind, params, mtu=mtu, output="F_se",
                      initial="target", pe_smoothing=PE_SMOOTHING, tolerance=tolerance,
                      max_iterations=max_iterations, expand=False, settings=settings,
                      allow_unphysical=allow_unphysical)
    start = dict(zip(get_model(model_kind).state_names, res.states[0]))
    run = simulate(model_kind, params, Sampled(tuple(rel), tuple(res.u), kind="linear"), mtu, t_out=rel,
                   initial=start, settings=settings, allow_unphysical=allow_unphysical)
    floor, ceiling = res.bound_limited(REACH_TOLERANCE, settings.u_min)
    return MuscleTrack(name, t.copy(), res.u, np.asarray(target, float), res.output * params.f_max, run.F_se,
                       res.status, res.success, res.iterations, res.seconds, res.rms_error, floor, ceiling,
                       fast_content(t, target))


def _job(args):
    return track_one(*args)


def track_muscles(params, t_paths, paths, t_forces, forces, *, muscles=None, start=None, end=None, dt=NODE_SPACING,
                  model_kind="cafaxc", parallel="process", workers=None, tolerance=1e-6, max_iterations=500,
                  settings=DEFAULT_SETTINGS, allow_unphysical=False):
    """Excitations that make each muscle produce its target force on its path, solved in parallel.

    Parameters
    ----------
    params : dict
        muscle -> `MuscleParameters`, each with a compliant tendon (``rigid_tendon`` False: the tracking collocates
        the tendon's own force).
    t_paths, paths : array_like, dict
        Times (s) and muscle -> MTU length (m) at those times.
    t_forces, forces : array_like, dict
        Times (s) and muscle -> target tendon force (N).
    muscles : sequence of str, optional
        Default: every muscle in ``params``.
    start, end : float, optional
        Window, s (default: the common range of paths and forces).
    dt : float, default `NODE_SPACING` (0.005)
        Node spacing, s.
    parallel : {"process", "serial"}, default "process"
        How the solves run side by side: in separate processes (``spawn``; each pays the import and set-up
        again), or one after the other in this process. Threads are not offered: IPOPT's MUMPS linear solver
        is not thread-safe, so solves in one process are serialised (see `cafaxc.control.collocation.solve`).
    tolerance : float, default 1e-6
        IPOPT convergence tolerance.
    max_iterations : int, default 500
        IPOPT iteration limit per muscle (a solve that reaches it is reported with that status, its last iterate
        kept).
    workers : int, optional
        Default: the number of CPUs.
    settings : NumericalSettings, default NumericalSettings()
        Numerical settings of every solve and forward run (`cafaxc.NumericalSettings`).
    allow_unphysical : bool, default False
        A muscle whose resting fibre leaves [0.5, 2] ℓ_opt in the window is tracked either way; False warns
        (`cafaxc.opensim.rest_fibre.check_paths`), True does not. An MTU not longer than its tendon slack length at
        the start is an error.

    Returns
    -------
    TrackResult
    """
    if parallel not in PARALLEL:
        raise ParameterError(f"'parallel' must be one of {', '.join(PARALLEL)}, got {parallel!r}")
    names = list(params) if muscles is None else list(muscles)
    for m in names:
        for label, table in (("parameters", params), ("lengths", paths), ("forces", forces)):
            if m not in table:
                raise ParameterError(f"muscle '{m}' has no {label}")
        if getattr(params[m], "rigid_tendon", False):
            raise ParameterError(f"muscle '{m}' has a rigid tendon; force tracking (cafaxc.control.collocation) "
                                 "collocates a compliant one: import with tendons='compliant'")
    t_paths, t_forces = np.asarray(t_paths, float), np.asarray(t_forces, float)
    lo, hi = max(t_paths[0], t_forces[0]), min(t_paths[-1], t_forces[-1])
    lo = lo if start is None else max(lo, float(start))
    hi = hi if end is None else min(hi, float(end))
    if not hi > lo:
        raise ParameterError(f"the lengths ({t_paths[0]:g}–{t_paths[-1]:g} s) and forces ({t_forces[0]:g}–"
                             f"{t_forces[-1]:g} s) do not overlap the requested window ({start}–{end} s)")
    t = node_times(lo, hi, dt)
    check_paths({m: params[m] for m in names}, t_paths, paths, lo, hi, allow_unphysical=allow_unphysical)
    jobs = [(m, params[m], t, np.interp(t, t_forces, np.asarray(forces[m], float)), t_paths,
             np.asarray(paths[m], float), model_kind, tolerance, max_iterations, settings, True) for m in names]
    workers = max(1, min(workers or os.cpu_count() or 1, len(jobs)))
    clock = time.perf_counter()
    if parallel == "serial" or workers == 1:
        done = [_job(j) for j in jobs]
    else:
        import multiprocessing

        with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            done = list(pool.map(_job, jobs))
    seconds = time.perf_counter() - clock
    out = {r.name: r for r in done}
    return TrackResult(out, seconds, parallel, workers, {m: r.verdict for m, r in out.items()})
