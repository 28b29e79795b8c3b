"""Global sensitivity: first- and total-order Sobol indices (SALib, Saltelli/Jansen estimators with bootstrap
confidence intervals) of every output of a Saltelli sweep with respect to every varied parameter, their
convergence with the number of runs, and a self-contained HTML report page.
"""
from __future__ import annotations

import base64
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .spec import SpecError


@dataclass
class Indices:
    """Sobol indices of one output: arrays over the varied parameters (``names``); CIs are half-widths."""

    output: str
    names: list
    S1: np.ndarray
    S1_conf: np.ndarray
    ST: np.ndarray
    ST_conf: np.ndarray
    base_samples: int  # Saltelli base samples used (blocks without a failed run)
    dropped: int  # blocks left out because a run in them failed
    convergence: list  # (base samples, S1, ST) at N/8, N/4, N/2, N

    def as_dict(self):
        return {"output": self.output, "base_samples": self.base_samples, "dropped_blocks": self.dropped,
                "parameters": {n: {"S1": float(a), "S1_conf": float(b), "ST": float(c), "ST_conf": float(d)}
                               for n, a, b, c, d in zip(self.names, self.S1, self.S1_conf, self.ST, self.ST_conf)},
                "convergence": [{"base_samples": int(n), "S1": s1.tolist(), "ST": st.tolist()}
                                for n, s1, st in self.convergence]}


def _analyze(names, Y, resamples, conf, seed):
    from SALib.analyze import sobol

    problem = {"num_vars": len(names), "names": list(names), "bounds": [[0.0, 1.0]] * len(names)}
    r = sobol.analyze(problem, Y, calc_second_order=False, num_resamples=resamples, conf_level=conf,
                      print_to_console=False, seed=seed)
    return r["S1"], r["S1_conf"], r["ST"], r["ST_conf"]


def sobol_indices(table, spec, outputs=None, resamples=1000, conf=0.95, seed=0):
    """Indices of each output column of a Saltelli sweep ``table`` (pyarrow Table sorted by run) for ``spec``.

    Rows are grouped in the Saltelli blocks of k + 2 runs (A, AB_1…AB_k, B); a block holding a failed run is
    left out whole, so the estimators stay consistent; the count is reported.
    """
    if spec.design.kind != "saltelli" or spec.design.second_order:
        raise SpecError(f"sweep spec '{spec.path}': Sobol indices need the design kind = \"saltelli\" "
                        "(without second_order)")
    k = len(spec.varied)
    block = k + 2
    n_rows = table.num_rows
    if n_rows != spec.n_runs:
        raise SpecError(f"the sweep holds {n_rows} runs, expected {spec.n_runs}; is it complete?")
    ok = np.asarray(table.column("status").to_pylist()) == "ok"
    good = ok.reshape(-1, block).all(axis=1)
    skip = {"run", "status", "reason", *spec.names}
    columns = [c for c in table.column_names if c not in skip and not c.startswith("trace_")]
    if outputs is not None:
        unknown = [o for o in outputs if o not in columns]
        if unknown:
            raise SpecError(f"unknown output '{unknown[0]}'; the sweep has {', '.join(columns)}")
        columns = list(outputs)
    n_good = int(good.sum())
    if n_good < 16:
        raise SpecError(f"only {n_good} Saltelli blocks have no failed run; Sobol indices need at least 16")
    results = {}
    for col in columns:
        Y = np.asarray(table.column(col).to_numpy(zero_copy_only=False), float).reshape(-1, block)[good]
        if np.ptp(Y) == 0:
            continue  # a constant output has no variance to apportion
        S1, S1c, ST, STc = _analyze(spec.names, Y.ravel(), resamples, conf, seed)
        conv = []
        for frac in (8, 4, 2, 1):
            m = n_good // frac
            if m >= 16:
                s1, _, st, _ = _analyze(spec.names, Y[:m].ravel(), 10, conf, seed)
                conv.append((m, np.asarray(s1), np.asarray(st)))
        results[col] = Indices(col, spec.names, np.asarray(S1), np.asarray(S1c), np.asarray(ST), np.asarray(STc),
                               n_good, int((~good).sum()), conv)
    return results


def _png(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    return base64.b64encode(buf.getvalue()).decode()


def _figures(ind):
    from matplotlib.figure import Figure

    x = np.arange(len(ind.names))
    fig = Figure(figsize=(max(6, 0.35 * len(ind.names) + 2), 3.4))
    ax = fig.subplots()
    ax.bar(x - 0.2, ind.S1, 0.4, yerr=ind.S1_conf, label="first order S1", capsize=2)
    ax.bar(x + 0.2, ind.ST, 0.4, yerr=ind.ST_conf, label="total ST", capsize=2)
    ax.set_xticks(x, ind.names, rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("Sobol index")
    ax.set_title(ind.output)
    ax.legend(fontsize=8)
    bars = _png(fig)
    fig = Figure(figsize=(6, 3.2))
    ax = fig.subplots()
    top = np.argsort(ind.ST)[::-1][:5]
    ns = [c[0] for c in ind.convergence]
    for j in top:
        line, = ax.plot(ns, [c[2][j] for c in ind.convergence], "o-", label=f"ST {ind.names[j]}")
        ax.plot(ns, [c[1][j] for c in ind.convergence], "s--", color=line.get_color(), alpha=0.6)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("Saltelli base samples N (runs = N(k+2))")
    ax.set_ylabel("index (solid ST, dashed S1)")
    ax.set_title(f"{ind.output}: convergence")
    ax.legend(fontsize=7)
    return bars, _png(fig)


def write_report(results, spec, out, summary_text="", constant=()):
    """``out/sensitivity.html`` (bar charts, convergence) and ``out/sensitivity.json``; returns the HTML path.

    ``constant``: outputs that were the same in every run (so without indices), named on the page."""
    from ..files import atomic_write

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    data = {"spec": spec.canonical, "digest": spec.digest, "outputs": {k: v.as_dict() for k, v in results.items()},
            "constant_outputs": list(constant)}
    atomic_write(out / "sensitivity.json", json.dumps(data, indent=1))
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>Sobol sensitivity</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}</style></head><body>",
             f"<h1>Global sensitivity ({spec.evaluator}, {len(spec.varied)} parameters)</h1>",
             f"<p>Saltelli design, N = {spec.design.n} base samples, {spec.n_runs} runs, seed {spec.design.seed}. "
             f"{summary_text}</p>",
             "<p>Parameters and ranges: " + ", ".join(f"{v.name} [{v.low:.4g}, {v.high:.4g}] ({v.distribution})"
                                                       for v in spec.varied) + "</p>"]
    if constant:
        parts.append("<p>The same in every run (no variance to apportion, no indices): " + ", ".join(constant)
                     + ".</p>")
    for name, ind in results.items():
        bars, conv = _figures(ind)
        order = np.argsort(ind.ST)[::-1]
        rows = "".join(f"<tr><th>{ind.names[j]}</th><td>{ind.S1[j]:.3f} ± {ind.S1_conf[j]:.3f}</td>"
                       f"<td>{ind.ST[j]:.3f} ± {ind.ST_conf[j]:.3f}</td></tr>" for j in order)
        parts += [f"<h2>{name}</h2>", f"<p>{ind.base_samples} base samples used, {ind.dropped} blocks dropped "
                  "(a failed run).</p>", f"<img src='data:image/png;base64,{bars}'>",
                  f"<img src='data:image/png;base64,{conv}'>",
                  f"<table><tr><th>parameter</th><th>S1 (95 % CI)</th><th>ST (95 % CI)</th></tr>{rows}</table>"]
    parts.append("</body></html>")
    html = "\n".join(parts)
    atomic_write(out / "sensitivity.html", html)
    return out / "sensitivity.html"


def ranked(ind, key="ST", top=5):
    """[(parameter, index, CI)] with the largest ``key`` index first."""
    vals, confs = getattr(ind, key), getattr(ind, key + "_conf")
    order = np.argsort(vals)[::-1][:top]
    return [(ind.names[j], float(vals[j]), float(confs[j])) for j in order if math.isfinite(vals[j])]
