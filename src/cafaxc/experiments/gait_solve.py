"""The ``opensim_gait`` page's joint solve: the excitations static optimization, CaFaXC and the paper's
Hill model need for the walk, beside CMC's, with reserves and excitation-to-force delays.

The page solves one problem three ways: the nine right-leg muscles of Gait10dof18musc over the right stance
(`WINDOW`, nodes every `DT`: a window that keeps ``cafaxc reproduce`` within its budget and that CaFaXC solves today),
the ID moments of the example
(``subject01_walk_ID.sto``), the moment arms from OpenSim's ``computeMomentArm`` (child process), read from the
geometry cache when it holds them, so that only the first run needs the opensim package.
"""
from __future__ import annotations

import numpy as np

from ..analysis.records import Metric
from ..analysis.timing import correlations

FILES = {"osim": "subject01.osim", "kinematics": "subject01_walk_IK.mot", "moments": "subject01_walk_ID.sto",
         "controls": "walk_subject_controls.sto"}
MUSCLES = ("hamstrings_r", "bifemsh_r", "glut_max_r", "iliopsoas_r", "rect_fem_r", "vasti_r", "gastroc_r", "soleus_r",
           "tib_ant_r")
WINDOW = (0.62, 1.0)  # s: right heel strike to late stance
DT = 0.02  # s between nodes
MODELS = {"so": "SO", "cafaxc": "CaFaXC", "hill": "Hill"}  # solve model -> label on the page
MAX_ITERATIONS = 300  # IPOPT's limit on the page (CaFaXC converges in 132 with solve's defaults; Hill in 84, 24 Dec)
MAX_SECONDS = 30.0  # IPOPT CPU-time limit of each solve on the page, s


def solve_metrics(solution, controls_time, controls, window=None) -> dict:
    """What the page reports of one solve, from the solution alone: per muscle the correlation of its excitation with
    CMC's (``controls``: muscle -> excitation at ``controls_time``, s) and the excitation-to-force delays (s), per
    coordinate the reserve RMS as a fraction of the ID moment's RMS."""
    s = solution
    r = correlations(s.t, {m: s.excitation[:, k] for k, m in enumerate(s.muscles)}, controls_time, controls,
                     window=window)
    delays = s.delays()
    return {"correlation": r, "lag": {m: d.lag for m, d in delays.items()},
            "onset_delay": {m: d.onset for m, d in delays.items()}, "reserve_fraction": s.reserve_fraction()}


def _median(values):
    values = [v for v in values if np.isfinite(v)]
    return float(np.median(values)) if values else float("nan")


def add_solve_section(exp, folder, *, muscles=MUSCLES, window=WINDOW, dt=DT, models=tuple(MODELS),
                      max_iterations=MAX_ITERATIONS, max_seconds=MAX_SECONDS, state_floors=None):
    """Solve the walk with each of ``models`` and add the metrics, the table, the notes and the traces
    (``exp.traces["solve"]``) to ``exp``; a note instead when the moment arms cannot be had (no opensim package and
    nothing cached)."""
    import time

    from ..data import DataError
    from ..opensim import read_storage, solve
    from ..opensim.lengths import OpenSimUnavailable

    f = {k: folder / v for k, v in FILES.items()}
    solutions, seconds = {}, {}
    for model in models:
        clock = time.perf_counter()
        try:
            result = solve(f["osim"], f["kinematics"], f["moments"], model=model, muscles=list(muscles),
                           t0=window[0], t1=window[1], dt=dt,
                           state_floors=state_floors if model in ("cafaxc", "dm") else None,  # the others have no Q
                           **({} if model == "so" else {"max_iterations": max_iterations,  # no IPOPT in SO
                                                        "ipopt_options": {"max_cpu_time": max_seconds}}))
        except (OpenSimUnavailable, DataError) as err:  # no opensim and nothing cached, or OpenSim's child failed
            exp.notes.append(f"Joint solve skipped: {err}.")
            return
        seconds[model] = time.perf_counter() - clock
        solutions[MODELS.get(model, model)] = result.solution
    controls = read_storage(f["controls"])
    cmc = {m: controls.column(m) for m in muscles}
    metrics = {label: solve_metrics(s, controls.time, cmc) for label, s in solutions.items()}
    exp.traces["solve"] = {"solutions": solutions, "reference": ("CMC", controls.time, cmc), "metrics": metrics}
    labels = list(solutions)
    header = ["muscle"] + [f"r {lb} vs CMC" for lb in labels] + [
        f"u→F lag {lb} (ms)" for lb in labels if lb != "SO"] + [f"onset delay {lb} (ms)" for lb in labels if lb != "SO"]
    rows = []
    for m in muscles:
        rows.append([m] + [metrics[lb]["correlation"][m] for lb in labels]
                    + [1e3 * metrics[lb]["lag"][m] for lb in labels if lb != "SO"]
                    + [1e3 * metrics[lb]["onset_delay"][m] for lb in labels if lb != "SO"])
    status = {lb: ("converged" if s.converged else f"NOT converged: {s.status}")
              + (f", {s.iterations} bounded least squares" if s.model == "so" else f", {s.iterations} iterations")
              for lb, s in solutions.items()}
    exp.tables.append((f"Joint solve of {len(muscles)} right-leg muscles, {window[0]:g}–{window[1]:g} s, nodes every "
                       f"{1e3 * dt:g} ms: correlation of each solved excitation with CMC's, and the delay from "
                       "excitation to tendon force (cross-correlation lag; onset to onset at half range). "
                       + "; ".join(f"{lb}: {st}" for lb, st in status.items()), header, rows))
    coords = list(next(iter(solutions.values())).coordinates)
    exp.tables.append(("Reserves of the joint solve: RMS as % of the coordinate's ID-moment RMS", ["model"] + coords,
                       [[lb] + [100 * metrics[lb]["reserve_fraction"][c] for c in coords] for lb in labels]))
    for model, label in ((m, MODELS.get(m, m)) for m in models):
        s, mt = solutions[label], metrics[label]
        key = f"opensim_gait.solve.{model}"
        state = "" if s.converged else " (NOT converged)"
        exp.metrics += [
            Metric(f"{key}.converged", f"joint solve {label}: converged (1) or not (0)", "–", float(s.converged)),
            Metric(f"{key}.seconds", f"joint solve {label}: wall time on the page{state}", "s", seconds[model]),
            Metric(f"{key}.median_r_vs_cmc", f"joint solve {label}: median correlation of the excitations with "
                   f"CMC's{state}", "–", _median(mt["correlation"].values())),
            Metric(f"{key}.max_reserve_pct", f"joint solve {label}: largest reserve RMS{state}", "% of ID RMS",
                   100 * max(mt["reserve_fraction"].values())),
        ]
        if model != "so":
            exp.metrics.append(Metric(f"{key}.median_lag_ms", f"joint solve {label}: median excitation-to-force "
                                      f"lag (cross-correlation){state}", "ms", 1e3 * _median(mt["lag"].values())))
    undefined = [f"{lb} {m}: {d.lag_reason}" for lb, s in solutions.items() if s.model != "so"
                 for m, d in s.delays().items() if d.lag_reason]
    exp.notes.append("Excitation-to-force lag: the peak of the detrended cross-correlation of excitation and tendon "
                     "force, force after excitation, searched over 0–300 ms and at most a third of the window; NaN where "
                     "the window cannot tell it" + (f" ({'; '.join(undefined)})" if undefined else "") +
                     " (cafaxc.analysis.delays, docs/guide/opensim.md).")
    shown = ", ".join(f"{lb} ({'converged' if s.converged else 'not converged, drawn dashed'})"
                      for lb, s in solutions.items())
    exp.notes.append(
        f"Joint solve (cafaxc opensim solve): the {len(muscles)} right-leg muscles over {window[0]:g}–{window[1]:g} s "
        f"(right stance; nodes every {1e3 * dt:g} ms, IPOPT limited to {max_iterations} iterations and "
        f"{max_seconds:g} s per solve to keep the report within its time budget; the whole cycle and all 18 muscles "
        f"are benchmarks/bench_solve.py), the ID moments of subject01_walk_ID.sto, moment arms from OpenSim "
        f"(cached after the first run): {shown}; {sum(seconds.values()):.1f} s in all. An unconverged solve's "
        "numbers are those of IPOPT's last iterate, not a solution.")
