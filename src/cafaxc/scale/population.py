"""Population fits: time constants of many twitch/tetanus recordings, one Dask task per recording.

Recordings are found in a folder (``twitch.csv`` + ``tetanus.csv`` directly in it or in each sub-folder, or pairs
``NAME_twitch.csv`` + ``NAME_tetanus.csv``) or listed in a CSV table with the header ``name,twitch,tetanus``
(paths relative to the table). Each fit is `fit_time_constants`; the results are one
parameter file per recording, ``summary.csv`` (values, R², relative standard errors, the fit quality and its
problems as `FitResult.problems` states them) and ``distribution.png``.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..parameters import ParameterError


@dataclass(frozen=True)
class Pair:
    """One recording: its name and the twitch and tetanus files (two columns: time, force in one unit)."""

    name: str
    twitch: Path
    tetanus: Path


def find_pairs(source):
    """The recordings of a folder or a table (see the module docstring); one sentence if there are none."""
    source = Path(source)
    if not source.exists():
        raise ParameterError(f"--batch '{source}' does not exist; expected a folder of recordings or a CSV table")
    if source.is_file():
        return _pairs_from_table(source)
    pairs = []
    if (source / "twitch.csv").is_file() and (source / "tetanus.csv").is_file():
        pairs.append(Pair(source.resolve().name, source / "twitch.csv", source / "tetanus.csv"))
    for sub in sorted(p for p in source.iterdir() if p.is_dir()):
        if (sub / "twitch.csv").is_file() and (sub / "tetanus.csv").is_file():
            pairs.append(Pair(sub.name, sub / "twitch.csv", sub / "tetanus.csv"))
    for tw in sorted(source.glob("*_twitch.csv")):
        name = tw.name[: -len("_twitch.csv")]
        tet = source / f"{name}_tetanus.csv"
        if not tet.is_file():
            raise ParameterError(f"recording '{name}' in '{source}' has {tw.name} but no {name}_tetanus.csv")
        pairs.append(Pair(name, tw, tet))
    if not pairs:
        raise ParameterError(f"folder '{source}' holds no recordings (twitch.csv + tetanus.csv, in it or in "
                             "sub-folders, or NAME_twitch.csv + NAME_tetanus.csv)")
    names = [p.name for p in pairs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ParameterError(f"recording name '{dup[0]}' appears twice in '{source}'")
    return pairs


def _pairs_from_table(path):
    text = path.read_text(encoding="utf-8-sig")
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or [c.strip() for c in rows[0]] != ["name", "twitch", "tetanus"]:
        raise ParameterError(f"table '{path}' must start with the header line 'name,twitch,tetanus'")
    pairs = []
    for number, row in enumerate(rows[1:], start=2):
        if not any(c.strip() for c in row):
            continue
        if len(row) != 3:
            raise ParameterError(f"{path}, line {number}: expected name,twitch,tetanus, got {','.join(row)!r}")
        name, tw, tet = (c.strip() for c in row)
        if not name or name.startswith(".") or any(sep in name for sep in ("/", "\\", ":")):
            raise ParameterError(f"{path}, line {number}: recording name {name!r} cannot name its parameter file "
                                 "NAME.toml; expected letters, digits, '-', '_' (no '/', '\\', ':' or leading '.')")
        pairs.append(Pair(name, path.parent / tw, path.parent / tet))
    if not pairs:
        raise ParameterError(f"table '{path}' lists no recordings")
    names = [p.name for p in pairs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ParameterError(f"recording name '{dup[0]}' appears twice in '{path}'")
    return pairs


def normalised(twitch, tetanus, label):
    """Twitch and tetanus over the tetanic rise (first sample to maximum), as the single-pair fit does."""
    (t_tw, f_tw), (t_tet, f_tet) = twitch, tetanus
    base, top = f_tet[0], f_tet.max()
    if top <= base:
        raise ParameterError(f"recording '{label}': the tetanic force never rises above its first sample")
    return (t_tw, (f_tw - base) / (top - base)), (t_tet, (f_tet - base) / (top - base))


def fit_one(name, twitch, tetanus, params, model, free, starts, settings=None):
    """Fit one recording (runs on a worker); returns a plain dict (values, R², relative SEs, fitted parameters).

    ``settings``: the `NumericalSettings` of the simulated runs (default: the defaults)."""
    from ..fitting.traces import fit_time_constants
    from ..settings import DEFAULT_SETTINGS

    fit = fit_time_constants(twitch, tetanus, params, model, tuple(free), starts=starts,
                             settings=DEFAULT_SETTINGS if settings is None else settings)
    return {"name": name, "values": fit.values, "r2": fit.r2, "rse": fit.relative_standard_error,
            "converged": bool(fit.success), "message": fit.message, "cost": fit.cost, "problems": list(fit.problems),
            "params": fit.params.replace(name=f"{name}-fitted").to_dict()}


def fit_population(recordings, params, model="cafaxc", free=("tau_deact", "tau_fac", "tau_def"), starts=3,
                   client=None, progress=None, settings=None):
    """Fit every recording in ``recordings`` ({name: (twitch, tetanus)}, normalised) as one Dask task each.

    ``settings``: the `NumericalSettings` of the simulated runs (default: the defaults). Returns the
    per-recording dicts of `fit_one` in input order.
    """
    from distributed import as_completed

    futures = {client.submit(fit_one, name, tw, tet, params, model, list(free), starts, settings, pure=False): name
               for name, (tw, tet) in recordings.items()}
    results = {}
    for k, future in enumerate(as_completed(futures), start=1):
        results[futures[future]] = future.result()
        if progress:
            progress(k, len(futures), futures[future])
    return [results[name] for name in recordings]


def write_population(results, out, free, settings=None):
    """One TOML per recording (with ``settings``' [settings] table when given), ``summary.csv`` and
    ``distribution.png`` in ``out``; returns the summary path."""
    from ..parameters import MuscleParameters
    from .sweep import _atomic_write

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    for r in results:
        extra = {"fit": {"free": list(free), "r2_twitch": r["r2"]["twitch"], "r2_tetanus": r["r2"]["tetanus"],
                         "cost": r["cost"], "converged": r["converged"], "acceptable": not r["problems"],
                         "problems": list(r["problems"]),
                         **{f"relative_se_{k}": v for k, v in r["rse"].items()}}}
        text = MuscleParameters(**r["params"]).to_toml(extra=extra, settings=settings)
        _atomic_write(lambda tmp, text=text: tmp.write_text(text, encoding="utf-8"), out / f"{r['name']}.toml")
    header = ["name", *free, "r2_twitch", "r2_tetanus", *[f"relative_se_{n}" for n in free], "converged", "quality",
              "problems"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in results:
        w.writerow([r["name"], *[repr(r["values"][n]) for n in free], repr(r["r2"]["twitch"]), repr(r["r2"]["tetanus"]),
                    *[repr(r["rse"][n]) for n in free], r["converged"], "poor" if r["problems"] else "acceptable",
                    "; ".join(r["problems"])])
    _atomic_write(lambda tmp: tmp.write_text(buf.getvalue(), encoding="utf-8"), out / "summary.csv")
    _distribution_figure(results, free, out / "distribution.png")
    return out / "summary.csv"


def _distribution_figure(results, free, path):
    from matplotlib.figure import Figure

    from .sweep import _atomic_write

    fig = Figure(figsize=(2.2 * len(free) + 1, 3.2))
    axes = fig.subplots(1, len(free), squeeze=False)[0]
    rng = np.random.default_rng(0)
    for ax, name in zip(axes, free):
        v = np.array([r["values"][name] for r in results]) * 1e3
        se = np.array([r["rse"][name] for r in results])
        x = rng.uniform(-0.08, 0.08, v.size)
        ax.errorbar(x, v, yerr=np.where(np.isfinite(se), se * v, 0), fmt="o", ms=4, capsize=2)
        if v.size > 1:
            ax.boxplot(v, positions=[0], widths=0.4, showfliers=False)
        ax.set_xticks([])
        ax.set_title(name, fontsize=9)
        ax.set_ylabel("ms")
    fig.suptitle(f"fitted time constants, {len(results)} recordings", fontsize=10)
    fig.tight_layout()
    _atomic_write(lambda tmp: fig.savefig(tmp, format="png", dpi=110), path)


def summary_text(results, free):
    """Mean ± SD of each fitted value and the R² range, for the terminal."""
    lines = []
    for name in free:
        v = np.array([r["values"][name] for r in results]) * 1e3
        if v.size == 1:
            lines.append(f"  {name}: {v[0]:.4g} ms")
            continue
        lines.append(f"  {name}: mean {v.mean():.4g} ms, SD {np.std(v, ddof=1):.3g} ms, "
                     f"range {v.min():.4g}–{v.max():.4g} ms")
    r2 = np.array([[r["r2"]["twitch"], r["r2"]["tetanus"]] for r in results])
    lines.append(f"  R² twitch {r2[:, 0].min():.3f}–{r2[:, 0].max():.3f}, tetanus {r2[:, 1].min():.3f}–{r2[:, 1].max():.3f}")
    poor = [r for r in results if r["problems"]]
    lines.append(f"fit quality: {len(results) - len(poor)} acceptable, {len(poor)} POOR"
                 + (" (the single fit would refuse these; column 'problems' of summary.csv)" if poor else ""))
    lines += [f"  - {r['name']}: {'; '.join(r['problems'])}" for r in poor]
    return "\n".join(lines)
