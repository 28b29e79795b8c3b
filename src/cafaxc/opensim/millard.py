"""Millard2012EquilibriumMuscle read from its ``.osim`` element into `cafaxc.models.millard.MillardParameters`.

Registers the class with `cafaxc.opensim.classes` (model ``millard2012``). Absent properties take OpenSim 4.6's
defaults (the dataclass defaults, checked against the ``opensim`` package by tests/test_millard.py).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..data import DataError
from ..models.millard import MillardParameters, force_velocity_curve
from ..parameters import ParameterError
from .classes import COMMON_PROPERTIES, OpenSimClass, own_curves_with, register_class
from .osim import _flag, _number

# XML property (under the muscle element, or under its curve element) -> MillardParameters field
MUSCLE_PROPERTIES = {
    **COMMON_PROPERTIES,
    "minimum_activation": "min_activation", "fiber_damping": "fiber_damping",
}
CURVE_PROPERTIES = {
    "ActiveForceLengthCurve": ("afl_", ("min_norm_active_fiber_length", "transition_norm_fiber_length",
                                        "max_norm_active_fiber_length", "shallow_ascending_slope", "minimum_value")),
    "ForceVelocityCurve": ("fv_", ("concentric_slope_at_vmax", "concentric_slope_near_vmax", "isometric_slope",
                                   "eccentric_slope_at_vmax", "eccentric_slope_near_vmax",
                                   "max_eccentric_velocity_force_multiplier", "concentric_curviness",
                                   "eccentric_curviness")),
    "FiberForceLengthCurve": ("fpe_", ("strain_at_zero_force", "strain_at_one_norm_force", "stiffness_at_low_force",
                                       "stiffness_at_one_norm_force", "curviness")),
    "TendonForceLengthCurve": ("tfl_", ("strain_at_one_norm_force", "stiffness_at_one_norm_force",
                                        "norm_force_at_toe_end", "curviness")),
}
DEFAULTS = MillardParameters()


def read_millard(element, path, muscle):
    """The `MillardParameters` of one Millard2012EquilibriumMuscle element (OpenSim's defaults where absent)."""
    fields = {"name": muscle}
    for prop, name in MUSCLE_PROPERTIES.items():
        fields[name] = _number(element, prop, path, muscle, getattr(DEFAULTS, name))
    fields["rigid_tendon"] = _flag(element, "ignore_tendon_compliance", path, muscle, False)
    for curve, (prefix, props) in CURVE_PROPERTIES.items():
        node = element.find(curve)
        for prop in props:
            name = prefix + prop
            default = getattr(DEFAULTS, name)
            fields[name] = default if node is None else _number(node, prop, path, muscle, default)
    try:
        params = MillardParameters(**fields)
        params.curves()
    except ParameterError as exc:
        raise ParameterError(f"muscle '{muscle}' in '{path}': {exc}") from None
    return params


@dataclass(frozen=True)
class MillardForceVelocity:
    """The muscle's own force–velocity curve as `cafaxc.fitting.rates.fit_rates` reads a Hill curve: ``v_max``
    (ℓ_opt/s), ``asymptote`` (the largest force, F_max units) and ``velocity(forces)`` (ℓ_opt/s, − shortening),
    the exact inverse of the Bézier curve (`cafaxc.equations.bezier.curve_point`)."""

    curves: MillardParameters

    @property
    def v_max(self):
        return self.curves.v_max

    @property
    def asymptote(self):
        return self.curves.fv_max_eccentric_velocity_force_multiplier

    def velocity(self, force):
        from ..equations.bezier import curve_point

        c = self.curves
        curve = force_velocity_curve(c.fv_concentric_slope_at_vmax, c.fv_concentric_slope_near_vmax,
                                     c.fv_isometric_slope, c.fv_eccentric_slope_at_vmax, c.fv_eccentric_slope_near_vmax,
                                     c.fv_max_eccentric_velocity_force_multiplier, c.fv_concentric_curviness,
                                     c.fv_eccentric_curviness)
        p = curve.packed()
        return np.array([curve_point(p, 0, len(curve.segments), 1.0, 0.0, f)[0] * c.v_max for f in np.atleast_1d(force)])


def millard_force_velocity(native):
    """The `MillardForceVelocity` of a muscle, keyed on its force–velocity properties and v_max only."""
    return MillardForceVelocity(native.replace(name="", f_max=1.0, l_opt=1.0, se_slack=1.0, pennation=0.0))


MILLARD = register_class(OpenSimClass("Millard2012EquilibriumMuscle", "millard2012", read_millard,
                                      own_curves_with(millard_force_velocity)))
