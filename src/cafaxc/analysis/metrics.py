"""Metrics (MODEL.md §13): resampling, rise time τ90, twitch peak, coefficient of determination."""
import numpy as np

FIGURE_GRID = np.linspace(0.0, 0.3, 400)  # §11.2: every run resampled to 400 points on [0, 0.3] s


def resample(t, y, grid=FIGURE_GRID):
    """Linear resampling of a trace onto the figure grid (§11.2)."""
    return np.interp(grid, t, y)


def rise_time(t, y, level=0.9):
    """First time at which y strictly exceeds ``level`` (§13.2); NaN if it never does."""
    above = np.flatnonzero(np.asarray(y) > level)
    return float(t[above[0]]) if above.size else float("nan")


def peak(t, y, t_max=None):
    """(peak value, time of peak) of y, searching t < t_max if given (§13.3)."""
    t = np.asarray(t)
    y = np.asarray(y)
    mask = np.ones_like(t, bool) if t_max is None else t < t_max
    i = int(np.argmax(np.where(mask, y, -np.inf)))
    return float(y[i]), float(t[i])


def r_squared(x_data, y_data, x_model, y_model):
    """R² of data against the model interpolated at the data abscissae (§13.4; NaN terms omitted)."""
    x_data = np.asarray(x_data, float)
    y_data = np.asarray(y_data, float)
    order = np.argsort(x_model)
    xm = np.asarray(x_model, float)[order]
    ym = np.asarray(y_model, float)[order]
    y_hat = np.interp(x_data, xm, ym, left=np.nan, right=np.nan)
    ok = np.isfinite(y_hat) & np.isfinite(y_data)
    resid = np.sum((y_data[ok] - y_hat[ok]) ** 2)
    total = np.sum((y_data[ok] - np.mean(y_data[ok])) ** 2)
    return float(1.0 - resid / total)
