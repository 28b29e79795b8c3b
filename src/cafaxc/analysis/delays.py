"""The delay from an excitation to the force it makes (or between two signals), on a short window of a motion.

Two measures, each NaN with the reason when the window cannot tell it (`Delay`):

* the **cross-correlation lag**: the shift k (force later: positive) that maximises the Pearson correlation of the
  excitation u[i] and the force f[i + k] over their overlap, each segment detrended by its least-squares line (so
  that a ramp over the window, a motion's slow drift or the shrinking overlap does not pull the peak), refined
  between nodes by the parabola through the three best correlations. It is searched over
  [``min_lag``, ``max_lag``] widened by two nodes (default 0–300 ms, force after excitation), and never further than
  a third of the window (the overlap at least twice the lag); it is reported only when the peak lies strictly
  inside the lags searched (not at their edge, where the correlation still rises), inside [``min_lag``,
  ``max_lag``], and correlates by at least `MIN_CORRELATION`;
* the **onset-to-onset delay**: from the excitation's first upward crossing of ``onset_fraction`` of its range to
  the force's first upward crossing of its own after it, reported when the force is below its level at the
  excitation's onset (not already on) and the delay lies within ``max_lag``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..parameters import ParameterError
from .timing import parabola_peak_shift

MAX_LAG = 0.3  # s: the longest excitation-to-force delay searched (physiological: force after excitation, 0–300 ms)
MIN_CORRELATION = 0.5  # a weaker peak of the detrended cross-correlation is not a delay
ONSET_FRACTION = 0.5  # onset: the first upward crossing of half the way from a signal's minimum to its maximum
MIN_NODES = 8  # a window with fewer nodes has no delay to tell


@dataclass(frozen=True)
class Delay:
    """An excitation-to-force delay: both measures in s (NaN when undefined, the reason in the ``*_reason``
    sentence, empty when defined) and the correlation at the lag.

    Attributes
    ----------
    lag : float
        Cross-correlation lag, s (force later: positive).
    onset : float
        Onset-to-onset delay, s.
    correlation : float
        Pearson correlation of the detrended signals at the lag (NaN when there is none).
    lag_reason, onset_reason : str
        Why ``lag`` or ``onset`` is NaN ("" when it is not).
    """

    lag: float
    onset: float
    correlation: float = math.nan
    lag_reason: str = ""
    onset_reason: str = ""


def _detrended(x):
    """``x`` minus its least-squares line over the sample index."""
    i = np.arange(x.size, dtype=float)
    i -= i.mean()
    centred = x - x.mean()
    return centred - i * (np.dot(i, centred) / np.dot(i, i))


def _correlation(a, b):
    """Pearson correlation of the detrended ``a`` and ``b`` (NaN when either is a straight line)."""
    sizes = [max(float(np.ptp(x)), 1e-300) * np.sqrt(x.size) for x in (a, b)]
    a, b = _detrended(a), _detrended(b)
    na, nb = np.sqrt(np.dot(a, a)), np.sqrt(np.dot(b, b))
    if na <= 1e-9 * sizes[0] or nb <= 1e-9 * sizes[1]:
        return math.nan
    return float(np.dot(a, b) / (na * nb))


def varies(signal) -> bool:
    """Whether a signal changes over the window beyond rounding (1e-9 of its size): a lag or a correlation of one
    that does not (an excitation resting at its lower bound) is undefined."""
    x = np.asarray(signal, float)
    return bool(np.ptp(x) > 1e-9 * max(float(np.abs(x).max()), 1e-300))


def onset(t, signal, fraction=ONSET_FRACTION, after=-math.inf):
    """First time (s, linear between samples) at or after ``after`` where ``signal`` rises through ``fraction`` of
    its range; NaN if never."""
    t, y = np.asarray(t, float), np.asarray(signal, float)
    level = y.min() + fraction * (y.max() - y.min())
    up = np.flatnonzero((y[:-1] < level) & (y[1:] >= level))
    if y.max() <= y.min() or up.size == 0:
        return math.nan
    times = t[up] + (level - y[up]) / (y[up + 1] - y[up]) * (t[up + 1] - t[up])
    later = times[times >= after]
    return float(later[0]) if later.size else math.nan


def _uniform_step(t):
    t = np.asarray(t, float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)):
        raise ParameterError("'t' must be a 1-D array of at least two finite times, s")
    steps = np.diff(t)
    dt = float(np.mean(steps))
    if not (dt > 0 and np.all(np.abs(steps - dt) <= 1e-6 * dt)):
        raise ParameterError("'t' must be uniformly spaced and increasing (the lag is searched node by node)")
    return dt


def _lag(t, dt, u, f, min_lag, max_lag, min_correlation, what):
    """(lag s, correlation, reason) of the detrended cross-correlation; see the module docstring. A reason says
    when the window limited the lags searched."""
    lag, peak, reason = _searched_lag(t, dt, u, f, min_lag, max_lag, min_correlation, what)
    third = int(np.floor((u.size - 1) / 3))
    if reason and third * dt < max_lag:
        reason += (f" (lags searched up to {1e3 * third * dt:.0f} ms, a third of the {t[-1] - t[0]:.3g} s window, "
                   f"not {1e3 * max_lag:.0f} ms)")
    return lag, peak, reason


def _searched_lag(t, dt, u, f, min_lag, max_lag, min_correlation, what):
    n = u.size
    window = float(t[-1] - t[0])
    third = int(np.floor((n - 1) / 3))  # the overlap at least twice the lag: a longer lag is not measured
    top = min(int(np.ceil(max_lag / dt - 1e-9)) + 2, third)
    bottom = max(int(np.floor(min_lag / dt + 1e-9)) - 2, -third)
    if top - bottom < 3 or top < 1:
        return math.nan, math.nan, (f"the window ({window:.3g} s, {n} nodes) is too short for a lag search up to "
                                    f"{1e3 * max_lag:.0f} ms")
    lags = np.arange(bottom, top + 1)
    r = np.array([_correlation(u[max(0, -k):n - max(0, k)], f[max(0, k):n - max(0, -k)]) for k in lags])
    if not np.any(np.isfinite(r)):
        return math.nan, math.nan, f"the {what} are straight lines over the window: nothing to align"
    best = int(np.nanargmax(r))
    peak = float(r[best])
    if peak < min_correlation:
        return math.nan, peak, (f"weak correlation peak (r = {peak:.2f} < {min_correlation:g} at "
                                f"{1e3 * lags[best] * dt:.0f} ms)")
    if best in (0, lags.size - 1) or not (np.isfinite(r[best - 1]) and np.isfinite(r[best + 1])):
        edge = lags[best] * dt
        if edge < min_lag:
            return math.nan, peak, (f"the correlation rises towards lags below {1e3 * min_lag:.0f} ms (still at "
                                    f"{1e3 * edge:.0f} ms)" + (": the force leads the excitation" if min_lag >= 0
                                                                else ""))
        return math.nan, peak, f"no correlation peak within the lags searched: it still rises at {1e3 * edge:.0f} ms"
    lag = float((lags[best] + parabola_peak_shift(r[best - 1], peak, r[best + 1])) * dt)
    if lag < min_lag - 0.5 * dt or lag > max_lag + 0.5 * dt:
        return math.nan, peak, (f"the correlation peaks at {1e3 * lag:.0f} ms, outside the "
                                f"{1e3 * min_lag:.0f}–{1e3 * max_lag:.0f} ms searched"
                                + (" (the force before the excitation)" if lag < 0 <= min_lag else ""))
    return float(np.clip(lag, min_lag, max_lag)), peak, ""


def excitation_force_delay(t, excitation, force, onset_fraction=ONSET_FRACTION, max_lag=MAX_LAG, *, min_lag=0.0,
                           min_correlation=MIN_CORRELATION) -> Delay:
    """The delay from ``excitation`` to ``force`` (any two signals on the uniform times ``t``, s): the
    cross-correlation lag and the onset-to-onset delay of the module docstring, each NaN with its reason when the
    window cannot tell it.

    Parameters
    ----------
    t : array_like (N,)
        Uniform times, s.
    excitation, force : array_like (N,)
        The leading and the following signal (any units).
    onset_fraction : float
        Onset level, fraction of each signal's range.
    max_lag, min_lag : float
        The lags searched, s (default 0–0.3 s: the force after the excitation; a negative ``min_lag`` lets the
        second signal lead, e.g. an EMG envelope against a solved excitation).
    min_correlation : float
        Weakest correlation peak reported.

    Returns
    -------
    Delay
    """
    dt = _uniform_step(t)
    t = np.asarray(t, float)
    u, f = np.asarray(excitation, float), np.asarray(force, float)
    if u.shape != t.shape or f.shape != t.shape:
        raise ParameterError("'excitation' and 'force' must have one value per time")
    if not (max_lag > 0 and min_lag < max_lag):
        raise ParameterError(f"the lags searched must satisfy min_lag < max_lag and max_lag > 0, got "
                             f"{min_lag!r}, {max_lag!r}")
    still = [name for name, x in (("excitation", u), ("force", f)) if not varies(x)]
    if still:
        reason = f"the {still[0]} does not change over the window"
        return Delay(math.nan, math.nan, math.nan, reason, reason)
    if t.size < MIN_NODES:
        reason = f"the window has {t.size} nodes, fewer than {MIN_NODES}"
        return Delay(math.nan, math.nan, math.nan, reason, reason)
    lag, correlation, lag_reason = _lag(t, dt, u, f, min_lag, max_lag, min_correlation, "excitation and force")
    start = onset(t, u, onset_fraction)
    if not math.isfinite(start):
        return Delay(lag, math.nan, correlation, lag_reason, "the excitation never rises through "
                     f"{100 * onset_fraction:g} % of its range")
    level = f.min() + onset_fraction * np.ptp(f)
    if np.interp(start, t, f) >= level:
        return Delay(lag, math.nan, correlation, lag_reason, f"the force is already above {100 * onset_fraction:g} % "
                     f"of its range when the excitation rises through its own (at {start:.4g} s)")
    end = onset(t, f, onset_fraction, after=start)
    if not math.isfinite(end) or end - start > max_lag:
        return Delay(lag, math.nan, correlation, lag_reason, f"the force does not rise through "
                     f"{100 * onset_fraction:g} % of its range within {1e3 * max_lag:.0f} ms of the excitation's onset")
    return Delay(lag, end - start, correlation, lag_reason, "")
