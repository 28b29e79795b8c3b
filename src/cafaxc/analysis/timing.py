"""How one force trace differs in time from another: lag by cross-correlation, first-order smoothing, peaks, R².

Used to compare a CaFaXC muscle with OpenSim's muscle driven by the same excitation (how much later and how much
smoother CaFaXC develops force), and a CMC excitation with the excitation CaFaXC needs (how much earlier it must
come). Pure NumPy/SciPy; both traces are first resampled onto one uniform grid.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..parameters import ParameterError


def _uniform(t_ref, reference, t_sig, signal, window, dt):
    t_ref, reference = np.asarray(t_ref, float), np.asarray(reference, float)
    t_sig, signal = np.asarray(t_sig, float), np.asarray(signal, float)
    for name, t, y in (("reference", t_ref, reference), ("signal", t_sig, signal)):
        if t.ndim != 1 or t.shape != y.shape or t.size < 3:
            raise ParameterError(f"the {name} trace must be 1-D times and values of the same length (at least 3)")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(y))) or np.any(np.diff(t) <= 0):
            raise ParameterError(f"the {name} trace must have finite values at strictly increasing times")
    lo, hi = max(t_ref[0], t_sig[0]), min(t_ref[-1], t_sig[-1])
    if window is not None:
        lo, hi = max(lo, float(window[0])), min(hi, float(window[1]))
    if not hi - lo > 10 * dt:
        raise ParameterError("the two traces (and the window) overlap for less than 10 samples of 'dt'")
    grid = np.arange(lo, hi + 0.5 * dt, dt)
    grid = grid[grid <= hi]
    return grid, np.interp(grid, t_ref, reference), np.interp(grid, t_sig, signal)


def cross_correlation_lag(t, reference, signal, max_lag=0.2):
    """Lag (s) at which ``signal`` best matches ``reference``: positive when the signal comes later.

    The lag maximises the normalised cross-correlation of the mean-removed traces over |lag| ≤ ``max_lag``
    (both traces on the same uniform grid ``t``), refined between samples by a parabola through the peak; NaN
    when the best match lies on the edge of that range (no correlation peak inside it).
    """
    t = np.asarray(t, float)
    dt = float(t[1] - t[0])
    a = np.asarray(reference, float) - np.mean(reference)
    b = np.asarray(signal, float) - np.mean(signal)
    if not (np.any(a) and np.any(b)):
        return float("nan")
    k_max = int(min(round(max_lag / dt), t.size - 2))
    lags = np.arange(-k_max, k_max + 1)
    corr = np.empty(lags.size)
    for i, k in enumerate(lags):  # signal(t) ≈ reference(t − k dt)
        x, y = (a[:a.size - k], b[k:]) if k >= 0 else (a[-k:], b[:b.size + k])
        corr[i] = np.dot(x, y) / math.sqrt(np.dot(x, x) * np.dot(y, y) + 1e-300)
    i = int(np.argmax(corr))
    if not 0 < i < lags.size - 1:  # no correlation peak inside ±max_lag: no lag to report
        return float("nan")
    return float((lags[i] + parabola_peak_shift(corr[i - 1], corr[i], corr[i + 1])) * dt)


def parabola_peak_shift(before, at, after) -> float:
    """Where the parabola through three equally spaced values peaks, in samples from the middle one (in
    [−0.5, 0.5] when the middle one is the largest; 0 when they do not curve down)."""
    curvature = before - 2 * at + after
    return float(0.5 * (before - after) / curvature) if curvature < 0 else 0.0


def first_order(t, y, tau):
    """``y`` through the first-order low-pass τ ẋ = y − x (x(t0) = y(t0)), exact for piecewise-linear y."""
    y = np.asarray(y, float)
    if tau <= 0:
        return y.copy()
    dt = float(t[1] - t[0])
    e = math.exp(-dt / tau)
    g = tau / dt * (1 - e)  # exact update for y linear over the step
    out = np.empty_like(y)
    out[0] = y[0]
    for k in range(1, y.size):
        out[k] = e * out[k - 1] + (1 - g) * y[k] + (g - e) * y[k - 1]
    return out


def smoothing_time_constant(t, reference, signal, tau_max=0.5):
    """τ (s) of the first-order low-pass that, with the best gain, maps ``reference`` onto ``signal``.

    Minimises Σ (signal − g · lowpass_τ(reference))² over τ in [0, ``tau_max``] with g by least squares; a
    delay and a smoothing in one number (a first-order filter delays slow components by about τ).
    """
    from scipy.optimize import minimize_scalar

    reference = np.asarray(reference, float)
    signal = np.asarray(signal, float)

    def cost(tau):
        z = first_order(t, reference, tau)
        g = np.dot(z, signal) / max(np.dot(z, z), 1e-300)
        return float(np.sum((signal - g * z) ** 2))

    grid = np.linspace(0.0, tau_max, 51)
    costs = [cost(x) for x in grid]
    i = int(np.argmin(costs))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    if hi <= lo:
        return float(grid[i])
    best = minimize_scalar(cost, bounds=(lo, hi), method="bounded", options={"xatol": 1e-5})
    return float(best.x)


@dataclass(frozen=True)
class TraceComparison:
    """``signal`` against ``reference`` on their common window (forces in the traces' unit, times in s)."""

    r2: float  # R² of the reference against the signal (docs/model.md §13.4)
    peak_reference: float
    peak_signal: float
    peak_difference: float  # signal − reference
    peak_time_reference: float
    peak_time_signal: float
    peak_time_difference: float  # signal − reference, s
    lag: float  # cross-correlation lag, s (positive: the signal comes later)
    tau: float  # first-order smoothing time constant, s
    rms_difference: float  # RMS of signal − reference

    def as_dict(self):
        return dict(self.__dict__)


def compare_traces(t_ref, reference, t_sig, signal, *, window=None, dt=1e-3, max_lag=0.2, tau_max=0.5):
    """Compare two traces on their common time window (optionally narrowed to ``window`` = (start, end), s).

    Both are resampled linearly onto a uniform grid of step ``dt``; returns a `TraceComparison` with R²,
    peak values and times, the cross-correlation lag (|lag| ≤ ``max_lag``) and the first-order smoothing
    time constant (≤ ``tau_max``).
    """
    grid, a, b = _uniform(t_ref, reference, t_sig, signal, window, dt)
    total = float(np.sum((a - a.mean()) ** 2))
    r2 = 1.0 - float(np.sum((a - b) ** 2)) / total if total > 0 else float("nan")
    ia, ib = int(np.argmax(a)), int(np.argmax(b))
    return TraceComparison(r2, float(a[ia]), float(b[ib]), float(b[ib] - a[ia]), float(grid[ia]), float(grid[ib]),
                           float(grid[ib] - grid[ia]), cross_correlation_lag(grid, a, b, max_lag),
                           smoothing_time_constant(grid, a, b, tau_max), float(np.sqrt(np.mean((b - a) ** 2))))


def correlations(t, signals, t_ref, references, window=None) -> dict:
    """name -> Pearson correlation of ``signals[name]`` (at times ``t``, s) with ``references[name]`` (at ``t_ref``).

    Every name of ``signals`` that ``references`` also has; each reference is interpolated linearly onto ``t``, and
    only the times of ``t`` inside the reference's range (and ``window``, s) count. NaN when either trace is
    constant there, to round-off (no correlation to report).
    """
    t, t_ref = np.asarray(t, float), np.asarray(t_ref, float)
    keep = (t >= t_ref[0]) & (t <= t_ref[-1])
    if window is not None:
        keep &= (t >= float(window[0])) & (t <= float(window[1]))
    if keep.sum() < 3:
        raise ParameterError("the signals and the references (and the window) share fewer than 3 times")
    out = {}
    for name, values in signals.items():
        if name not in references:
            continue
        x = np.asarray(values, float)[keep]
        y = np.interp(t[keep], t_ref, np.asarray(references[name], float))
        if any(np.ptp(v) <= 1e-9 * max(float(np.abs(v).max()), 1e-300) for v in (x, y)):
            out[name] = float("nan")  # constant (to round-off, e.g. a bound held throughout)
            continue
        x, y = x - x.mean(), y - y.mean()
        out[name] = float(np.dot(x, y) / math.sqrt(np.dot(x, x) * np.dot(y, y)))
    return out
