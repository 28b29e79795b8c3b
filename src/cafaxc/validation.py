"""Checks shared by every layer: numbers (Python or NumPy scalars), sizes with documented limits, the error type.

Every check raises `ParameterError` with one sentence naming the argument and what was expected, before any
work is done. Python ``int``/``float`` and NumPy integer and floating scalars (``np.int64``, ``np.float32``, …) are
accepted alike wherever a number is; ``bool``, strings and complex numbers are not.
"""
from __future__ import annotations

import math
import numbers

MAX_OUTPUT_SAMPLES = 1_000_000
"""Largest number of output times of one run (a uniform grid ``duration/dt + 1`` or a ``t_out`` array)."""

MAX_INPUT_PIECES = 1_000_000
"""Largest number of polynomial pieces of one input (e.g. two per pulse of a pulse train)."""

MAX_RTOL = 1e-2
"""Loosest relative tolerance accepted without ``allow_unphysical=True``: above it the adaptive step control no
longer bounds the force error (``rtol=1`` gives forces of 1e11 F_max on the human tetanus)."""

LEVEL_TOLERANCE = 1e-6
"""Excitation levels may exceed [0, 1] by this much (optimisers relax their bounds by ~1e-8)."""


class ParameterError(ValueError):
    """A parameter value, preset name, input or parameter file is invalid."""


def is_number(value) -> bool:
    """True for a real scalar: Python int/float or a NumPy integer/floating scalar (never bool or str)."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and not _is_numpy_bool(value)


def _is_numpy_bool(value):
    return type(value).__name__ == "bool_"


def to_float(value) -> float:
    """A real scalar as a Python float; a NumPy float16/float32 is read as the decimal it prints as
    (``np.float32(0.05)`` → 0.05, not 0.0500000007), which is the number the user typed."""
    if hasattr(value, "dtype") and getattr(value.dtype, "kind", "") == "f" and value.dtype.itemsize < 8:
        return float(str(value))
    return float(value)


REPORTED_DIGITS = 12  # significant digits of a reported time: far finer than any node spacing, coarser than round-off


def reported_time(seconds) -> float:
    """A time (s) as the decimal it stands for, for messages and reports: ``seconds`` rounded to `REPORTED_DIGITS`
    significant digits, which removes the binary round-off of times computed on nodes (0.62 + 0.03·2 is
    0.6799999999999999, (0.83 − 0.62)/7 is 0.029999999999999995; both reported as 0.68 and 0.03). Data files keep
    every digit."""
    return float(f"{float(seconds):.{REPORTED_DIGITS}g}")


def number(name, value, *, positive=False, minimum=None, maximum=None, allow_inf=False, what="", unit="") -> float:
    """``value`` as a float after checking it is a finite real number (inf too with ``allow_inf``) within bounds.

    ``name`` is how the argument is called in the message (e.g. ``"'dt'"`` or ``"excitation 'level'"``); ``what``
    optionally describes the expected value; ``unit`` is appended to the bounds in the message.
    """
    suffix = f" {unit}" if unit else ""
    if not is_number(value):
        raise ParameterError(f"{name} must be a {what or 'finite number'}, got {value!r}")
    v = to_float(value)
    if v != v or (math.isinf(v) and not allow_inf):
        raise ParameterError(f"{name} must be a {what or 'finite number'}, got {value!r}")
    if positive and not v > 0:
        raise ParameterError(f"{name} must be positive, got {value!r}")
    if minimum is not None and v < minimum:
        raise ParameterError(f"{name} must be at least {minimum:g}{suffix}, got {value!r}")
    if maximum is not None and v > maximum:
        raise ParameterError(f"{name} must be at most {maximum:g}{suffix}, got {value!r}")
    return v


def integer(name, value, *, minimum=None, maximum=None) -> int:
    """``value`` as an int after checking it is an integer (Python, NumPy, or an integral float) within bounds."""
    if not is_number(value) or not math.isfinite(float(value)) or int(value) != value:
        raise ParameterError(f"{name} must be an integer, got {value!r}")
    v = int(value)
    if minimum is not None and v < minimum:
        raise ParameterError(f"{name} must be an integer of at least {minimum}, got {value!r}")
    if maximum is not None and v > maximum:
        raise ParameterError(f"{name} must be an integer of at most {maximum:,}, got {value!r}")
    return v
