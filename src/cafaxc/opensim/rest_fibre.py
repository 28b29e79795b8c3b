"""Geometry OpenSim accepts is accepted: resting fibres outside the usual range are warnings.

`cafaxc.simulate` refuses a start whose resting fibre (MTU length minus tendon slack length, the fibre with the
tendon at its slack length, docs/model.md §10 step 1) lies outside `cafaxc.inputs.REST_FIBRE_RANGE` ℓ_opt. An
OpenSim model's geometry is the model's, and OpenSim runs it: a muscle of a standard model whose path puts that
fibre outside the range, at the start or during the motion, is a warning naming the muscle, the time and the
value (``allow_unphysical=True`` / ``--allow-unphysical`` silences it). Only what cannot be simulated is an error:
an MTU not longer than its tendon slack length at the start (no fibre length balances the tendon there). The other
limits that cannot be simulated (pennation at optimal length >= 90°, non-positive lengths) are refused when the
parameters are made (`cafaxc.MuscleParameters`).
"""
from __future__ import annotations

import warnings

import numpy as np

from ..inputs import REST_FIBRE_RANGE
from ..parameters import ParameterError

ADVICE = "pass allow_unphysical=True (--allow-unphysical) to silence this warning"


def rest_fibre(params, l_mt):
    """Resting fibre length (ℓ_MT − ℓ_T0)/ℓ_opt, dimensionless, of MTU lengths ``l_mt`` (m)."""
    return (np.asarray(l_mt, float) - params.se_slack) / params.l_opt


def slack_tendon_fibre(params, l_mt):
    """Fibre length ℓ_M/ℓ_opt, dimensionless, with the tendon at its slack length, of MTU lengths ``l_mt`` (m).

    With constant-thickness pennation (`cafaxc.equations.pennation`) the fibre's length along the tendon is
    ℓ_MT − ℓ_T0 and its thickness h = ℓ_opt sin α_opt, so ℓ_M = √((ℓ_MT − ℓ_T0)² + h²) (ℓ_MT − ℓ_T0 floored at 0: a
    shorter MTU leaves the tendon slack); without pennation it is `rest_fibre`. This is the length the force–length
    curve sees, what OpenSim's ``getNormalizedFiberLength`` reports for a passive fibre whose tendon carries no force.
    """
    along = np.maximum(np.asarray(l_mt, float) - params.se_slack, 0.0)
    return np.sqrt(along * along + params.pennation_height ** 2) / params.l_opt


def check_paths(params, time, lengths, start, end, *, allow_unphysical=False):
    """Check every muscle's path over the window [start, end] s before any work.

    Parameters
    ----------
    params : dict
        muscle -> `MuscleParameters`.
    time : (n,) array
        Sample times of the paths, s.
    lengths : dict
        muscle -> (n,) MTU lengths, m.
    start, end : float
        The simulated window, s (inside ``time``).
    allow_unphysical : bool, default False
        True: no warnings for resting fibres outside `REST_FIBRE_RANGE`.

    Raises
    ------
    ParameterError
        A muscle whose MTU length at ``start`` is not longer than its tendon slack length.

    Warns
    -----
    UserWarning
        Per muscle whose resting fibre leaves `REST_FIBRE_RANGE` ℓ_opt in the window: its extreme value and time,
        and the first time it is outside.
    """
    time = np.asarray(time, float)
    inside = (time > start) & (time < end)
    t = np.concatenate([[start], time[inside], [end]])
    lo, hi = REST_FIBRE_RANGE
    for name, p in params.items():
        path = np.asarray(lengths[name], float)
        l_mt = np.concatenate([[np.interp(start, time, path)], path[inside], [np.interp(end, time, path)]])
        if not l_mt[0] > p.se_slack:
            raise ParameterError(f"muscle '{name}': its MTU length {l_mt[0]:.6g} m at t = {start:.6g} s is not longer "
                                 f"than its tendon slack length {p.se_slack:.6g} m, so no fibre length balances the "
                                 "tendon at the start; start the window later or check the model's "
                                 "tendon_slack_length")
        if allow_unphysical:
            continue
        fibre = rest_fibre(p, l_mt)
        outside = (fibre < lo) | (fibre > hi)
        if not outside.any():
            continue
        first = int(np.argmax(outside))
        worst = int(np.argmax(np.where(fibre < lo, lo - fibre, fibre - hi)))
        where = "short" if fibre[worst] < lo else "long"
        first_note = "" if first == worst else f" (first outside at t = {t[first]:.6g} s: {fibre[first]:.4g} l_opt)"
        warnings.warn(f"muscle '{name}': its resting fibre (MTU length minus tendon slack length) is {where}, "
                      f"{fibre[worst]:.4g} l_opt at t = {t[worst]:.6g} s, outside [{lo:g}, {hi:g}] l_opt{first_note}; "
                      f"OpenSim runs it and so does cafaxc; {ADVICE}", UserWarning, stacklevel=3)


def lowest_active_length(params):
    """The fibre length (ℓ_opt) below which the muscle's active force–length curve is zero: (1 − W) for cafaxc's
    parabola (`MuscleParameters`); on a muscle's own curves (`cafaxc.models.own_curves.OwnCurveParameters`)
    Millard's ``min_norm_active_fiber_length`` when its ``minimum_value`` is 0 (Rajagopal 2016: 0.25), else 0 (the
    curve, Millard's with a positive minimum, Thelen's and DeGroote's Gaussians, never reaches zero)."""
    from ..models.millard import MillardParameters
    from ..models.own_curves import OwnCurveParameters

    if not isinstance(params, OwnCurveParameters):
        return 1.0 - params.fl_width
    curves = params.curves
    if isinstance(curves, MillardParameters) and curves.afl_minimum_value <= 0.0:
        return curves.afl_min_norm_active_fiber_length
    return 0.0


def below_overlap(params, time, lengths, start, end):
    """Muscles whose fibre with the tendon at slack (`slack_tendon_fibre`, pennation included) drops below the
    force–length range, `lowest_active_length` ((1 − W) ℓ_opt on cafaxc's curves), in the window [start, end] s.

    There the muscle makes no active force whatever its activation (the fibre outside the filament overlap, or
    its tendon slack), and the cross-bridge moments of CaFaXC and DM collapse to zero, where their closure is
    singular: a joint solve stalls on such a muscle (Rajagopal 2016's semimem_r in swing: 0.34 ℓ_opt, its MTU
    only 0.23 ℓ_opt longer than its tendon slack length, what OpenSim's own equilibrium reports).

    Parameters are those of `check_paths` (``params`` may also be own-curve parameters). Returns muscle -> (smallest fibre / ℓ_opt, its time s), in the order of
    ``params``.
    """
    time = np.asarray(time, float)
    inside = (time >= start) & (time <= end)
    out = {}
    for name, p in params.items():
        fibre = slack_tendon_fibre(p, np.asarray(lengths[name], float)[inside])
        k = int(np.argmin(fibre))
        if fibre[k] < lowest_active_length(p):
            out[name] = (float(fibre[k]), float(time[inside][k]))
    return out
