"""Thelen2003Muscle read from its ``.osim`` element into `cafaxc.models.thelen.ThelenParameters`.

Registers the class with `cafaxc.opensim.classes` (model ``thelen2003``). Absent properties take OpenSim 4.6's
defaults (the dataclass defaults, checked against the ``opensim`` package by tests/test_opensim_classes.py).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..equations.thelen import thelen_fibre_velocity
from ..models.thelen import ThelenParameters
from ..parameters import ParameterError
from .classes import COMMON_PROPERTIES, OpenSimClass, checked_parameters, own_curves_with, register_class
from .osim import _flag
from .osim import _number

# XML property -> ThelenParameters field
PROPERTIES = {
    **COMMON_PROPERTIES,
    "minimum_activation": "min_activation", "FmaxTendonStrain": "max_tendon_strain",
    "FmaxMuscleStrain": "max_muscle_strain", "KshapeActive": "k_shape_active", "KshapePassive": "k_shape_passive",
    "Af": "af", "Flen": "flen", "fv_linear_extrap_threshold": "fv_extrapolation_threshold",
    "maximum_pennation_angle": "max_pennation",
}
UNSUPPORTED_FLAGS = ("ignore_tendon_compliance", "ignore_activation_dynamics")  # OpenSim 4.6's initSystem refuses them
DEFAULTS = ThelenParameters()


def read_thelen(element, path, muscle):
    """The `ThelenParameters` of one Thelen2003Muscle element (OpenSim's defaults where absent)."""
    for flag in UNSUPPORTED_FLAGS:
        if _flag(element, flag, path, muscle, False):
            raise ParameterError(f"muscle '{muscle}' in '{path}': {flag} is not implemented by Thelen2003Muscle (OpenSim "
                                 "refuses it too); expected false")
    fields = {"name": muscle}
    for prop, name in PROPERTIES.items():
        fields[name] = _number(element, prop, path, muscle, getattr(DEFAULTS, name))
    return checked_parameters(ThelenParameters, fields, path, muscle)


@dataclass(frozen=True)
class ThelenForceVelocity:
    """Thelen2003Muscle's force–velocity curve at full activation and overlap as
    `cafaxc.fitting.rates.fit_rates` reads a Hill curve: ``v_max`` (ℓ_opt/s), ``asymptote`` (``Flen``, F_max units)
    and ``velocity(forces)`` (ℓ_opt/s, − shortening: `cafaxc.equations.thelen.thelen_fibre_velocity`, with its
    linear extrapolation beyond ``fv_linear_extrap_threshold`` ``Flen``)."""

    v_max: float
    af: float
    flen: float
    threshold: float

    @property
    def asymptote(self):
        return self.flen

    def velocity(self, force):
        return np.array([thelen_fibre_velocity(1.0, 1.0, float(f), self.af, self.flen, self.threshold) * self.v_max
                         for f in np.atleast_1d(force)])


def thelen_force_velocity(native):
    """The `ThelenForceVelocity` of a `ThelenParameters` set."""
    return ThelenForceVelocity(native.v_max, native.af, native.flen, native.fv_extrapolation_threshold)


THELEN = register_class(OpenSimClass("Thelen2003Muscle", "thelen2003", read_thelen,
                                     own_curves_with(thelen_force_velocity)))
