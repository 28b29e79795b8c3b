"""The excitation-to-force delay (`cafaxc.analysis.delays`) on signals whose delay is known: a pure delay, a
first-order lag of known time constant, the same on a non-stationary ramp over a short window; NaN with the reason
where the window cannot tell it. (The solved CaFaXC against Hill: tests/test_redundancy.py,
tests/test_opensim_solve.py.)"""
import math

import numpy as np
import pytest
from scipy.stats import exponnorm

from cafaxc.analysis.delays import MAX_LAG, excitation_force_delay
from cafaxc.analysis.timing import first_order  # x' = (u − x)/τ, exact for piecewise-linear u
from cafaxc.parameters import ParameterError

STANCE = np.arange(0.62, 1.0 + 1e-9, 0.02)  # the page's window: 0.38 s, nodes every 20 ms


def _pulse(t, centre, width):
    return np.exp(-0.5 * ((t - centre) / width) ** 2)


def _ramp_and_pulse(t):
    """Non-stationary over the stance window: a ramp of 0.8 per s under a pulse."""
    return 0.1 + 0.8 * (t - 0.62) + 0.4 * _pulse(t, 0.8, 0.05)


@pytest.mark.parametrize("delay", [0.02, 0.06, 0.1])
def test_a_pure_delay_on_a_ramp_over_a_short_window(delay):
    # the former lag (mean-removed dot products over the shrinking overlap, ±300 ms) gave 40 ms for 60 ms here
    d = excitation_force_delay(STANCE, _ramp_and_pulse(STANCE), _ramp_and_pulse(STANCE - delay))
    assert d.lag == pytest.approx(delay, abs=1e-3) and d.correlation > 0.999 and d.lag_reason == ""


@pytest.mark.parametrize("tau", [0.02, 0.05, 0.08])
def test_a_first_order_lag_of_a_sine_lags_by_its_phase(tau):
    # steady state of x' = (u − x)/τ under u = sin ωt: x lags by atan(ωτ)/ω (the former lag: the node grid, ±5 ms;
    # its onset delay −455 ms at τ = 50 ms)
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    w = 2 * np.pi * 2.0
    phase = math.atan(w * tau)
    d = excitation_force_delay(t, 0.5 + 0.4 * np.sin(w * t), 0.5 + 0.4 * math.cos(phase) * np.sin(w * t - phase))
    assert d.lag == pytest.approx(phase / w, abs=5e-4)
    assert d.onset == pytest.approx(phase / w, abs=5e-4)


def test_a_first_order_lag_of_a_pulse_peaks_where_the_analytic_cross_correlation_does():
    # a Gaussian pulse (σ) through a first-order lag (τ): the cross-correlation is a Gaussian of width √2 σ
    # convolved with the exponential, an exponentially modified Gaussian whose mode is the lag; on a ramp over the
    # window the detrended search finds the same lag
    sigma, tau = 0.06, 0.05
    grid = np.linspace(0.0, 0.2, 200001)
    mode = grid[np.argmax(exponnorm.pdf(grid, tau / (math.sqrt(2) * sigma), scale=math.sqrt(2) * sigma))]
    t = np.arange(0.0, 1.2 + 1e-9, 0.01)
    u = 0.02 + 0.5 * _pulse(t, 0.5, sigma)
    d = excitation_force_delay(t, u, first_order(t, u, tau))
    assert d.lag == pytest.approx(mode, abs=1e-3)  # mode 0.0390 s
    ramp = 0.4 * t
    d_ramp = excitation_force_delay(t, u + ramp, first_order(t, u + ramp, tau))
    assert d_ramp.lag == pytest.approx(mode, abs=2e-3)


def test_the_force_leading_is_not_a_delay():
    d = excitation_force_delay(STANCE, _ramp_and_pulse(STANCE), _ramp_and_pulse(STANCE + 0.06))
    assert math.isnan(d.lag) and "the force leads the excitation" in d.lag_reason
    # an EMG envelope may lead or follow: with a negative min_lag it is measured
    both = excitation_force_delay(STANCE, _ramp_and_pulse(STANCE), _ramp_and_pulse(STANCE + 0.06), min_lag=-MAX_LAG)
    assert both.lag == pytest.approx(-0.06, abs=1e-3)


def test_what_the_window_cannot_tell_is_nan_with_the_reason():
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    noise = excitation_force_delay(t, rng.normal(size=t.size), rng.normal(size=t.size))
    assert math.isnan(noise.lag) and noise.lag_reason.startswith("weak correlation peak (r = ")
    # 200 ms of delay in a 0.38 s window: the overlap would be shorter than the lag
    early = 0.1 + 0.8 * (STANCE - 0.62) + 0.4 * _pulse(STANCE, 0.72, 0.04)
    long = excitation_force_delay(STANCE, early, np.interp(STANCE - 0.2, STANCE, early, left=early[0]))
    assert math.isnan(long.lag) and long.lag_reason.endswith("(lags searched up to 120 ms, a third of the 0.38 s "
                                                              "window, not 300 ms)")
    short = excitation_force_delay(STANCE[:5], STANCE[:5] ** 2, STANCE[:5] ** 3)
    assert math.isnan(short.lag) and short.lag_reason == "the window has 5 nodes, fewer than 8"
    still = excitation_force_delay(STANCE, np.full(STANCE.size, 0.001), _ramp_and_pulse(STANCE))
    assert still.lag_reason == still.onset_reason == "the excitation does not change over the window"
    lines = excitation_force_delay(STANCE, STANCE, 2 * STANCE - 0.1)
    assert math.isnan(lines.lag) and "straight lines" in lines.lag_reason
    # the force already on when the excitation rises: no onset-to-onset delay (a later rise is another event)
    on = excitation_force_delay(STANCE, _pulse(STANCE, 0.85, 0.04), 1.0 - 0.9 * _pulse(STANCE, 0.7, 0.04) +
                                0.5 * _pulse(STANCE, 0.95, 0.02))
    assert math.isnan(on.onset) and "already above 50 %" in on.onset_reason


def test_bad_times_are_one_sentence():
    with pytest.raises(ParameterError, match="uniformly spaced"):
        excitation_force_delay(np.array([0.0, 0.1, 0.3, 0.4]), np.zeros(4), np.zeros(4))
    with pytest.raises(ParameterError, match="one value per time"):
        excitation_force_delay(STANCE, STANCE[:-1], STANCE)
