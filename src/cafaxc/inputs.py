"""Model inputs as piecewise cubic polynomials: excitation u(t) and the MTU path (docs/model.md §11.1).

Every input reduces to ``Piecewise(breaks, coefficients, discontinuities, kinks, joins)``: on [b_k, b_{k+1}) the
value is c0 + c1 s + c2 s² + c3 s³ with s = t − b_k, the last piece extends to +∞; the engine restarts exactly at
each discontinuity (pulse edges, ramp corners) and at each kink of an MTU path (v_MT jumps), and ends a step
(without restarting) at each kink of an excitation (value continuous, slope not) and at each join of either input
(value and slope continuous, a spline's knot). An input through samples declares every break where a piece is not
the continuation of the one before as a kink or a join, so that no step crosses it (a pulse between two samples
cannot be stepped over); consecutive pieces on one straight line (a rest held at one value) are merged.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .presets import default_angle
from .validation import LEVEL_TOLERANCE, MAX_INPUT_PIECES, ParameterError, is_number, number, to_float


@dataclass(frozen=True)
class Piecewise:
    breaks: np.ndarray  # (n,) piece start times, increasing, breaks[0] = 0
    coefficients: np.ndarray  # (n, 4)
    discontinuities: tuple = ()  # times (s) where the value jumps (or, for an MTU path, its slope: v_MT jumps)
    kinks: tuple = ()  # times (s, a tuple or an increasing array) where the value is continuous, its slope jumps
    joins: tuple = ()  # times (s, likewise) where the pieces change but value and slope are continuous (spline knots)

    def __call__(self, t):
        """Value at t (right-continuous at breaks)."""
        t = np.asarray(t, dtype=float)
        if self.breaks.size == 1:
            c = self.coefficients[0]
            s = t - self.breaks[0]
            if not (c[1] or c[2] or c[3]):
                return np.full(t.shape, c[0]) if t.ndim else float(c[0])
            return c[0] + s * (c[1] + s * (c[2] + s * c[3]))
        k = np.searchsorted(self.breaks, t, side="right") - 1
        k = np.maximum(k, 0)
        s = t - self.breaks[k]
        c = self.coefficients[k]
        return c[..., 0] + s * (c[..., 1] + s * (c[..., 2] + s * c[..., 3]))


def _piece_slope(pieces, t):
    """Time derivative of a `Piecewise` at t (right limit at breaks), in the unit of the pieces per s."""
    t = np.asarray(t, dtype=float)
    k = np.maximum(np.searchsorted(pieces.breaks, t, side="right") - 1, 0)
    s = t - pieces.breaks[k]
    c = pieces.coefficients[k]
    return c[..., 1] + s * (2.0 * c[..., 2] + 3.0 * s * c[..., 3])


Piecewise.slope = _piece_slope


def consecutive_rows(arrays):
    """The (m, …) array whose rows are ``arrays`` when they are consecutive rows of one C-contiguous array (a view,
    no copy), else None."""
    first = arrays[0]
    base = first.base
    if (not isinstance(base, np.ndarray) or not base.flags.c_contiguous or base.dtype != first.dtype
            or base.shape[1:] != first.shape or base.shape[0] != len(arrays)):
        return None  # no base, or one that is no array (a memory map's, a buffer's): not rows of one array
    step = first.nbytes
    start = base.__array_interface__["data"][0]
    for i, a in enumerate(arrays):
        if (a.base is not base or a.shape != first.shape or a.__array_interface__["data"][0] != start + i * step
                or not a.flags.c_contiguous):
            return None  # a shorter row (a slice of one) would shift every later member's offset
    return base


def _constant_pieces(times, levels):
    """Piecewise-constant input: ``levels[k]`` from ``times[k]`` on (times[0] = 0)."""
    times = np.asarray(times, float)
    coef = np.zeros((len(times), 4))
    coef[:, 0] = levels
    jumps = tuple(float(t) for t, a, b in zip(times[1:], levels[:-1], levels[1:]) if a != b)
    return Piecewise(times, coef, jumps)


def _check_number(name, value, lo=None, hi=None, positive=False, allow_inf=False):
    what = "number (inf allowed)" if allow_inf else "finite number"
    return number(f"excitation '{name}'", value, positive=positive, minimum=lo, maximum=hi, allow_inf=allow_inf,
                  what=what)


def _store_floats(obj, *names):
    """Store checked number fields of a frozen input as Python floats (NumPy scalars included, see to_float)."""
    for name in names:
        value = getattr(obj, name)
        if value is not None:
            object.__setattr__(obj, name, to_float(value))


def _check_pieces(count, name):
    if count > MAX_INPUT_PIECES:
        raise ParameterError(f"excitation '{name}' gives {count:,} input pieces in the simulated window; the limit is "
                             f"{MAX_INPUT_PIECES:,} (cafaxc.validation.MAX_INPUT_PIECES)")


def check_levels(piecewise, t_end, name="excitation"):
    """Refuse an excitation whose value at any break in [0, t_end] lies outside [0, 1] (to ±1e-6).

    For a spline through samples the breaks are the sample values; its overshoot between samples is not checked.
    Excitation is a fraction of maximal neural drive (§3), so values outside [0, 1] are not physical: a level of 5
    gives about 4.5 F_max, a negative level is silently the rest state.
    """
    breaks = np.asarray(piecewise.breaks, float)
    values = np.asarray(piecewise.coefficients, float)[:, 0]
    inside = breaks <= t_end
    inside[0] = True
    values = values[inside]
    bad = np.flatnonzero((values < -LEVEL_TOLERANCE) | (values > 1.0 + LEVEL_TOLERANCE))
    if bad.size:
        k = int(bad[0])
        raise ParameterError(f"{name} level {values[k]:g} (from t = {breaks[inside][k]:g} s) lies outside [0, 1], the "
                             "range of neural excitation; pass allow_unphysical=True (--allow-unphysical) to run it anyway")


# ---- excitation ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class Constant:
    """Constant excitation, u(t) = level.

    Parameters
    ----------
    level : float, default 1.0
        Excitation, a fraction of maximal excitation in [0, 1] (dimensionless).
    """

    level: float = 1.0

    def __post_init__(self):
        _check_number("level", self.level)
        _store_floats(self, "level")

    def piecewise(self, t_end):
        return _constant_pieces([0.0], [self.level])


@dataclass(frozen=True)
class Step:
    """A step of excitation: u = level on [start, stop), 0 elsewhere (a tetanus: unit step from t = 0).

    See docs/model.md §11.1.

    Parameters
    ----------
    level : float, default 1.0
        Excitation during the step, in [0, 1] (dimensionless).
    start : float, default 0.0
        Start of the step, s (≥ 0).
    stop : float, default inf
        End of the step, s (later than ``start``; inf: to the end of the run).
    """

    level: float = 1.0
    start: float = 0.0
    stop: float = math.inf

    def __post_init__(self):
        _check_number("level", self.level)
        _check_number("start", self.start, lo=0.0)
        _check_number("stop", self.stop, allow_inf=True)
        if not (self.stop > self.start):
            raise ParameterError(f"excitation 'stop' must be later than 'start' ({self.start!r} s), got {self.stop!r}")
        _store_floats(self, "level", "start", "stop")

    def piecewise(self, t_end):
        times, levels = [0.0], [0.0]
        level = float(self.level)
        if self.start == 0.0:
            levels[0] = level
        else:
            times.append(float(self.start)), levels.append(level)
        if math.isfinite(self.stop):
            times.append(float(self.stop)), levels.append(0.0)
        return _constant_pieces(times, levels)


@dataclass(frozen=True)
class Pulse:
    """A single pulse: u = level on [start, start + width), 0 elsewhere (a twitch: a 5 ms unit pulse at t = 0).

    See docs/model.md §11.1.

    Parameters
    ----------
    start : float, default 0.0
        Onset of the pulse, s (≥ 0).
    width : float, default 0.005
        Duration of the pulse, s (> 0).
    level : float, default 1.0
        Excitation during the pulse, in [0, 1] (dimensionless).
    """

    start: float = 0.0
    width: float = 0.005
    level: float = 1.0

    def __post_init__(self):
        _check_number("start", self.start, lo=0.0)
        _check_number("width", self.width, positive=True)
        _check_number("level", self.level)
        _store_floats(self, "start", "width", "level")

    def piecewise(self, t_end):
        return Step(self.level, self.start, float(self.start) + float(self.width)).piecewise(t_end)


@dataclass(frozen=True)
class PulseTrain:
    """A train of pulses at a fixed rate: pulse k starts at start + k/rate and lasts min(width, 1/rate).

    At rates of 1/width and above the pulses merge into a constant excitation (docs/model.md §11.1, §16 B18).

    Parameters
    ----------
    rate : float
        Stimulation rate, Hz (> 0).
    width : float, default 0.005
        Duration of each pulse, s (> 0).
    level : float, default 1.0
        Excitation during each pulse, in [0, 1] (dimensionless).
    start : float, default 0.0
        Onset of the first pulse, s (≥ 0).
    stop : float, default inf
        No pulse starts at or after this time, and a pulse running at it is cut there, s.
    """

    rate: float
    width: float = 0.005
    level: float = 1.0
    start: float = 0.0
    stop: float = math.inf

    def __post_init__(self):
        _check_number("rate", self.rate, positive=True)
        _check_number("width", self.width, positive=True)
        _check_number("level", self.level)
        _check_number("start", self.start, lo=0.0)
        _check_number("stop", self.stop, allow_inf=True)
        if not (self.stop > self.start):
            raise ParameterError(f"excitation 'stop' must be later than 'start' ({self.start!r} s), got {self.stop!r}")
        _store_floats(self, "rate", "width", "level", "start", "stop")

    def piecewise(self, t_end):
        rate, start, stop, level = float(self.rate), float(self.start), float(self.stop), float(self.level)
        period = 1.0 / rate
        width = min(float(self.width), period)
        end = min(stop, float(t_end))
        if width >= period:  # pulses merge into a constant (rates >= 1/width)
            return Step(level, start, stop).piecewise(t_end)
        count = math.ceil((end - start) * rate) + 1 if end > start else 0  # filtered to on < end below
        _check_pieces(2 * count, "rate")
        on = start + np.arange(count) * period
        on = on[on < end]
        off = np.minimum(on + width, stop)
        times = np.concatenate([[0.0], np.column_stack([on, off]).ravel()])
        levels = np.concatenate([[0.0], np.tile([level, 0.0], on.size)])
        if times.size > 1 and times[1] == 0.0:
            times, levels = times[1:], levels[1:]
        return _constant_pieces(times, levels)


@dataclass(frozen=True, eq=False)
class Sampled:
    """Excitation through samples: a not-a-knot cubic spline (docs/model.md §11.1) or linear interpolation.

    The value is held constant before the first and after the last sample. No integrator step crosses a break
    where the pieces differ (`sample_boundaries`: a pulse between two samples is never stepped over; a rest held at
    one value costs nothing). Samples given as arrays are kept as read-only copies (no conversion to tuples); equal samples compare and hash equal however they were given.
    `Sampled.many` builds one input per column of a table with every interpolant in one pass.

    Parameters
    ----------
    times : sequence of float
        Sample times, s, strictly increasing, starting at or after 0 (at least 2).
    values : sequence of float
        Excitation at the samples, in [0, 1] (dimensionless).
    kind : {"cubic", "linear"}, default "cubic"
        Interpolation between samples.
    """

    times: tuple
    values: tuple
    kind: str = "cubic"

    def __post_init__(self):
        try:
            t = np.array(self.times, float)
            v = np.array(self.values, float)
        except (TypeError, ValueError):
            raise ParameterError("excitation 'times' and 'values' must be sequences of numbers") from None
        _check_pieces(t.size, "times")
        if t.ndim != 1 or t.shape != v.shape or len(t) < 2:
            raise ParameterError("excitation 'times' and 'values' must be 1-D of the same length (at least 2)")
        if not np.all(np.isfinite(t)) or not np.all(np.isfinite(v)):
            bad = int(np.flatnonzero(~(np.isfinite(t) & np.isfinite(v)))[0])
            raise ParameterError(f"excitation sample {bad} is not a finite number (time {t[bad]:.6g}, value "
                                 f"{v[bad]:.6g})")
        if np.any(np.diff(t) <= 0):
            raise ParameterError("excitation 'times' must be strictly increasing")
        if t[0] < 0:
            raise ParameterError("excitation 'times' must start at or after 0")
        if self.kind not in ("cubic", "linear"):
            raise ParameterError(f"excitation 'kind' must be 'cubic' or 'linear', got {self.kind!r}")
        t.flags.writeable = v.flags.writeable = False
        _keep_arrays(self, ("times", t), ("values", v))
        object.__setattr__(self, "_arrays", (t, v))  # the checked samples as arrays (not a field: no eq/hash)

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        return self.kind == other.kind and all(np.array_equal(a, b) for a, b in zip(self._arrays, other._arrays))

    def __hash__(self):
        return hash((self.kind, *(_hash_bytes(a) for a in self._arrays)))

    @property
    def arrays(self):
        """(times in s, values) as read-only float arrays."""
        return self._arrays

    def piecewise(self, t_end):
        """The interpolant as `Piecewise` (the same for every ``t_end``): built once, then kept on the object."""
        pp = self.__dict__.get("_piecewise")
        if pp is None:
            t, v = self._arrays
            breaks, coef = _sample_pieces(t, v[:, None], self.kind)
            pp = self._with_pieces(breaks, coef[0])
            object.__setattr__(self, "_piecewise", pp)
        return pp

    def _with_pieces(self, breaks, coefficients):
        """The `Piecewise` of these samples from its breaks and coefficients, every break where the pieces differ
        declared a kink or a join (`sample_boundaries`)."""
        kinks, joins = sample_boundaries(breaks, coefficients, self.kind == "linear" or self._arrays[0].size == 2,
                                         breaks.size > self._arrays[0].size)
        return Piecewise(breaks, coefficients, (), kinks, joins)

    @classmethod
    def many(cls, times, values, **fields):
        """One input per column of ``values`` (n, m) sampled at the shared ``times`` (s), with every interpolant
        built in one pass (each bitwise equal to the one a single input builds). ``fields``: the other fields
        (``kind``)."""
        values = _table(values, times, "values")
        inputs = [cls(times, values[:, i], **fields) for i in range(values.shape[1])]
        _share_pieces(inputs, values)
        return inputs


def _keep_arrays(obj, *named):
    """Store the checked read-only copies in the fields given as NumPy arrays (tuples and lists stay as given)."""
    for name, checked in named:
        if isinstance(getattr(obj, name), np.ndarray):
            object.__setattr__(obj, name, checked)


def _hash_bytes(a):
    return (a + 0.0).tobytes()  # + 0.0: -0.0 becomes 0.0, which compares equal


def _table(values, times, name):
    """``values`` as an (n, m) float array with one row per time of ``times``."""
    try:
        one_dimensional = np.ndim(times) == 1
    except ValueError:  # a ragged nesting of sequences
        one_dimensional = False
    if not one_dimensional:
        raise ParameterError(f"'times' must be a 1-D sequence of times in s, got {times!r}")
    try:
        values = np.asarray(values, float)
    except (TypeError, ValueError):
        raise ParameterError(f"'{name}' must be a 2-D array of numbers (one row per time)") from None
    if values.ndim != 2 or values.shape[0] != len(times) or values.shape[1] == 0:
        raise ParameterError(f"'{name}' must be a 2-D array with one row per time ({len(times)}) and at least one "
                             f"column, got shape {values.shape}")
    return values


def _share_pieces(samples, values):
    """Give every `Sampled` of ``samples`` (column i of ``values`` at shared times) its interpolant, all computed
    in one pass: one breaks array, the coefficients consecutive rows of one (m, n, 4) array."""
    breaks, coef = _sample_pieces(samples[0].arrays[0], values, samples[0].kind)
    for s, c in zip(samples, coef):
        object.__setattr__(s, "_piecewise", s._with_pieces(breaks, c))


def sample_boundaries(breaks, coefficients, linear, lead):
    """(kinks, joins): the breaks (s, read-only increasing arrays) of an interpolant through samples at which a
    step must end because the piece starting there is not the continuation of the one before.

    Two consecutive pieces are one when they lie on one straight line (equal slope, no curvature: a rest held at
    one value, a constant ramp); every other break is kept. A break of piecewise-linear pieces (``linear``) is a
    kink (the slope jumps); of a cubic spline it is a join (value, slope and curvature continuous), except where the
    spline meets the constant held before its first sample (``lead``: breaks[1]) or after its last (breaks[-1]),
    where the slope jumps: a kink.
    """
    c = coefficients
    same = (c[1:, 1] == c[:-1, 1]) & (c[1:, 2] == 0.0) & (c[:-1, 2] == 0.0) & (c[1:, 3] == 0.0) & (c[:-1, 3] == 0.0)
    differ = ~same
    if linear:
        kinks, joins = breaks[1:][differ], np.empty(0)
    else:
        end = np.zeros(differ.size, np.bool_)
        end[-1] = True
        end[0] |= lead
        kinks, joins = breaks[1:][differ & end], breaks[1:][differ & ~end]
    kinks.flags.writeable = joins.flags.writeable = False
    return kinks, joins


def _sample_pieces(t, values, kind):
    """Breaks (s) and coefficients (m, n_pieces, 4) of the interpolants through the columns of ``values`` (n, m)
    at times ``t``: held at the first value from 0 (when t[0] > 0) and at the last after t[-1]."""
    from scipy.interpolate import CubicSpline

    n, m = values.shape
    lead = 0 if t[0] == 0.0 else 1
    coef = np.zeros((m, n + lead, 4))
    inner = coef[:, lead:lead + n - 1]
    if kind == "linear" or n == 2:
        inner[..., 0] = values[:-1].T
        inner[..., 1] = (np.diff(values, axis=0) / np.diff(t)[:, None]).T
    elif n == 3:  # SciPy solves this case densely, where several columns at once may round differently
        for i in range(m):
            inner[i] = CubicSpline(t, values[:, i], bc_type="not-a-knot").c[::-1].T
    else:  # one tridiagonal solve (LAPACK gtsv) for every column: per column the operations of a single column
        inner[...] = CubicSpline(t, values, bc_type="not-a-knot", axis=0).c[::-1].transpose(2, 1, 0)
    coef[:, -1, 0] = values[-1]
    if lead:
        coef[:, 0, 0] = values[0]
    breaks = np.concatenate([[0.0], t]) if lead else t.copy()
    return breaks, coef


def excitation_from(spec):
    """An excitation from an excitation object, a number (constant) or (times, values) samples."""
    if hasattr(spec, "piecewise"):
        return spec
    if is_number(spec):
        return Constant(to_float(spec))
    if isinstance(spec, tuple) and len(spec) == 2:
        return Sampled(tuple(np.asarray(spec[0], float)), tuple(np.asarray(spec[1], float)))
    if callable(spec):
        raise ParameterError(
            "a Python callable excitation runs on the SciPy engine: pass engine='scipy' to simulate()"
        )
    raise ParameterError(f"excitation must be an excitation object, a number or (times, values), got {spec!r}")


@dataclass(frozen=True)
class FunctionOfTime:
    """Any Python callable u(t) as excitation (runs only on ``engine="scipy"``).

    Parameters
    ----------
    function : callable
        ``function(t)`` with t in s, returning the excitation in [0, 1] (dimensionless).
    discontinuities : tuple of float, default ()
        Times (s) at which ``function`` jumps; the integrator restarts exactly there.
    """

    function: object
    discontinuities: tuple = ()  # times (s) where u jumps: the SciPy engine restarts the integration there

    def __post_init__(self):
        if not callable(self.function):
            raise ParameterError(f"FunctionOfTime needs a callable u(t), got {self.function!r}")
        try:
            times = np.atleast_1d(np.asarray(self.discontinuities, dtype=float)).ravel()
        except (TypeError, ValueError):
            times = np.array([np.nan])
        if not (np.all(np.isfinite(times)) and np.all(times >= 0)):
            raise ParameterError("FunctionOfTime 'discontinuities' must be finite times >= 0 (s), "
                                 f"got {self.discontinuities!r}")
        object.__setattr__(self, "discontinuities", tuple(float(t) for t in times))

    def __call__(self, t):
        value = float(self.function(t))
        if not math.isfinite(value):
            raise ParameterError(f"excitation function returned {value} at t = {t:.6g} s; expected a finite number")
        return value


# ---- MTU path -----------------------------------------------------------------------------------

REST_FIBRE_RANGE = (0.5, 2.0)
"""Physical starting positions: the slack-tendon fibre length ℓ_MT − ℓ_T0 at t = 0 in units of ℓ_opt (§10 step 1).

Outside it the resting fibre is either shorter than half its optimum or stretched past twice it, where the PE
force alone exceeds several F_max (``--angle 720`` on the human set rests at 28.6 F_max). For the paper's sets
(human and mouse, whose lengths scale together) this is the joint-angle range [−16.4°, 167.8°]; see
`angle_range`.
"""


def angle_range(params):
    """Joint angles (deg) whose MTU length puts the slack-tendon fibre length in `REST_FIBRE_RANGE` ℓ_opt.

    From §2.4: ℓ_MT(φ) − ℓ_T0 = ℓ_M0 + R φ π/180, so φ = (λ ℓ_opt − ℓ_M0)/R · 180/π at the range ends λ.
    """
    return tuple(math.degrees((lam * params.l_opt - params.l_m0) / params.moment_arm) for lam in REST_FIBRE_RANGE)


def check_start_length(params, l_mt, angle=None):
    """Refuse a start MTU length ``l_mt`` (m; from joint ``angle`` in deg if given) outside the physical range.

    Raises ParameterError unless ℓ_MT − ℓ_T0 lies in `REST_FIBRE_RANGE` ℓ_opt; the message names the angle
    and the parameter set's `angle_range`.
    """
    fibre = (l_mt - params.se_slack) / params.l_opt
    lo, hi = REST_FIBRE_RANGE
    if lo <= fibre <= hi:
        return
    advice = "pass allow_unphysical=True (--allow-unphysical) to run it anyway"
    if angle is not None:
        a_lo, a_hi = angle_range(params)
        raise ParameterError(f"joint angle {angle:g} deg lies outside [{a_lo:.1f}, {a_hi:.1f}] deg, the range of "
                             f"parameter set '{params.name}' where the resting fibre (MTU length minus 'se_slack') is "
                             f"{lo:g} to {hi:g} l_opt; {advice}")
    raise ParameterError(f"MTU length {l_mt:.6g} m at t = 0 puts the resting fibre (MTU length minus 'se_slack') at "
                         f"{fibre:.3g} l_opt, outside [{lo:g}, {hi:g}] l_opt; {advice}")



@dataclass(frozen=True)
class FixedAngle:
    """An isometric muscle–tendon unit held at a joint angle.

    Parameters
    ----------
    angle : float, optional
        Joint angle, deg (0 = full extension, increasing with flexion); None: the preset's default
        (`cafaxc.presets.default_angle`).
    """

    angle: float | None = None

    def __post_init__(self):
        if self.angle is not None:
            number("MTU 'angle'", self.angle, what="finite number of degrees (or None)")
        _store_floats(self, "angle")

    def start_angle(self, params):
        return default_angle(params) if self.angle is None else to_float(self.angle)

    def piecewise(self, params, t_end):
        from .models.initial import mtu_length_at

        return _constant_pieces([0.0], [mtu_length_at(params, self.start_angle(params))])


@dataclass(frozen=True)
class Ramp:
    """An isometric hold, then a constant-velocity change of the muscle–tendon length (isokinetic ramp).

    See docs/model.md §11.6.

    Parameters
    ----------
    velocity : float
        MTU velocity during the ramp, m/s (positive = lengthening).
    hold : float, default 0.0
        Duration of the isometric hold before the ramp, s (≥ 0).
    duration : float, default inf
        Duration of the ramp, s (> 0); the length is held constant afterwards.
    angle : float, optional
        Joint angle at the start, deg; None: the preset's default (`cafaxc.presets.default_angle`).
    """

    velocity: float
    hold: float = 0.0
    duration: float = math.inf
    angle: float | None = None

    def __post_init__(self):
        number("ramp 'velocity'", self.velocity)
        number("ramp 'hold'", self.hold, minimum=0.0)
        number("ramp 'duration'", self.duration, positive=True, allow_inf=True, what="positive number (inf allowed)")
        if self.angle is not None:
            number("ramp 'angle'", self.angle, what="finite number of degrees (or None)")
        _store_floats(self, "velocity", "hold", "duration", "angle")

    def start_angle(self, params):
        return default_angle(params) if self.angle is None else to_float(self.angle)

    def piecewise(self, params, t_end):
        from .models.initial import mtu_length_at

        l0 = mtu_length_at(params, self.start_angle(params))
        times, coef = [0.0], [[l0, 0.0, 0.0, 0.0]]
        if self.hold > 0:
            times.append(self.hold), coef.append([l0, self.velocity, 0.0, 0.0])
        else:
            coef[0][1] = self.velocity
        if math.isfinite(self.duration):
            times.append(self.hold + self.duration)
            coef.append([l0 + self.velocity * self.duration, 0.0, 0.0, 0.0])
        disc = tuple(times[1:])
        return Piecewise(np.array(times), np.array(coef, float), disc)


@dataclass(frozen=True, eq=False)
class LengthTrajectory:
    """A prescribed muscle–tendon length through samples (cubic spline); the velocity is its derivative.

    No integrator step crosses a knot where the pieces differ (a join: value and velocity continuous, no restart);
    where the spline meets the length held before the first or after the last sample the velocity jumps, a restart.

    Samples given as arrays are kept as read-only copies; `LengthTrajectory.many` builds one path per column of a
    table with every spline in one pass.

    Parameters
    ----------
    times : sequence of float
        Sample times, s, strictly increasing, starting at or after 0.
    lengths : sequence of float
        MTU length at the samples, m (> 0).
    """

    times: tuple
    lengths: tuple

    def __post_init__(self):
        samples = Sampled(self.times, self.lengths)  # same checks
        if samples.arrays[1].min() <= 0:
            raise ParameterError("MTU 'lengths' must be positive (metres)")
        _keep_arrays(self, ("times", samples.arrays[0]), ("lengths", samples.arrays[1]))
        object.__setattr__(self, "_samples", samples)  # not a field: no eq/hash

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        return self._samples == other._samples

    def __hash__(self):
        return hash(self._samples)

    @classmethod
    def many(cls, times, lengths):
        """One path per column of ``lengths`` (n, m; in m) sampled at the shared ``times`` (s), every spline
        computed in one pass (each bitwise equal to the one a single path builds)."""
        lengths = _table(lengths, times, "lengths")
        paths = [cls(times, lengths[:, i]) for i in range(lengths.shape[1])]
        _share_pieces([p._samples for p in paths], lengths)
        return paths

    def start_angle(self, params):
        return None

    def piecewise(self, params, t_end):
        return self._samples.piecewise(t_end)


@dataclass(frozen=True)
class Segment:
    """A single joint segment moved by the muscle: I φ̈ = −R F_T + m g d sin(φ_hang − φ), I = m d².

    The MTU length follows the joint, ℓ_MT = ℓ_MT0 + R φ, and (φ, dφ/dt) join the model's state as ``phi``
    (rad) and ``omega`` (rad/s) (docs/model.md §17).

    Parameters
    ----------
    angle : float, optional
        Joint angle at t = 0, deg; None: the preset's default (`cafaxc.presets.default_angle`).
    mass : float, default 5.0
        Point mass of the segment, kg.
    radius : float, default 0.2
        Distance d of the mass from the joint (radius of gyration), m.
    hang_angle : float, default 90.0
        Joint angle at which the segment hangs vertically, deg.
    angular_velocity : float, default 0.0
        Joint angular velocity at t = 0, deg/s.
    gravity : float, default 9.81
        Gravitational acceleration, m/s².
    """

    angle: float | None = None
    mass: float = 5.0
    radius: float = 0.2
    hang_angle: float = 90.0
    angular_velocity: float = 0.0  # deg/s at t = 0
    gravity: float = 9.81

    def __post_init__(self):
        for name in ("mass", "radius"):
            number(f"segment '{name}'", getattr(self, name), positive=True)
        for name in ("hang_angle", "angular_velocity", "gravity"):
            number(f"segment '{name}'", getattr(self, name))
        if self.angle is not None:
            number("segment 'angle'", self.angle, what="finite number of degrees (or None)")
        _store_floats(self, "angle", "mass", "radius", "hang_angle", "angular_velocity", "gravity")

    def start_angle(self, params):
        return default_angle(params) if self.angle is None else to_float(self.angle)

    def vector(self):
        """(moment of inertia I in kg m², gravity moment m g d in N m, hanging angle in rad) for
        `cafaxc.equations.segment.segment_acceleration`."""
        inertia = self.mass * self.radius**2
        return np.array([inertia, self.mass * self.gravity * self.radius, math.radians(self.hang_angle)])


def mtu_from(spec):
    if spec is None:
        return FixedAngle()
    if is_number(spec):
        return FixedAngle(to_float(spec))
    if isinstance(spec, (FixedAngle, Ramp, LengthTrajectory, Segment)):
        return spec
    raise ParameterError(f"mtu must be an angle in degrees or a FixedAngle/Ramp/LengthTrajectory/Segment, got {spec!r}")
