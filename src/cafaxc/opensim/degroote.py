"""DeGrooteFregly2016Muscle read from its ``.osim`` element into `cafaxc.models.degroote.DeGrooteParameters`.

Registers the class with `cafaxc.opensim.classes` (model ``degroote2016``). Absent properties take OpenSim 4.6's
defaults (the dataclass defaults, checked against the ``opensim`` package by tests/test_opensim_classes.py).
``tendon_compliance_dynamics_mode`` (explicit or implicit) is the same dynamics here; ``ignore_activation_dynamics``
is not supported (refused).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..data import DataError
from ..equations.degroote import degroote_fibre_velocity, degroote_force_velocity
from ..models.degroote import DeGrooteParameters
from ..parameters import ParameterError
from .classes import COMMON_PROPERTIES, OpenSimClass, checked_parameters, own_curves_with, register_class
from .osim import _flag, _number

# XML property -> DeGrooteParameters field
PROPERTIES = {
    **COMMON_PROPERTIES,
    "tendon_strain_at_one_norm_force": "tendon_strain", "passive_fiber_strain_at_one_norm_force": "passive_strain",
    "active_force_width_scale": "width_scale", "fiber_damping": "fiber_damping",
    "activation_dynamics_smoothing": "smoothing",
}
FLAGS = {"ignore_passive_fiber_force": "ignore_passive", "ignore_tendon_compliance": "rigid_tendon"}
MODES = ("explicit", "implicit")
DEFAULTS = DeGrooteParameters()


def read_degroote(element, path, muscle):
    """The `DeGrooteParameters` of one DeGrooteFregly2016Muscle element (OpenSim's defaults where absent)."""
    fields = {"name": muscle}
    for prop, name in PROPERTIES.items():
        fields[name] = _number(element, prop, path, muscle, getattr(DEFAULTS, name))
    for prop, name in FLAGS.items():
        fields[name] = _flag(element, prop, path, muscle, getattr(DEFAULTS, name))
    if _flag(element, "ignore_activation_dynamics", path, muscle, False):
        raise ParameterError(f"muscle '{muscle}' in '{path}': ignore_activation_dynamics is not supported by "
                             "cafaxc's DeGrooteFregly2016Muscle; expected false")
    node = element.find("tendon_compliance_dynamics_mode")
    mode = node.text.strip() if node is not None and node.text and node.text.strip() else "explicit"
    if mode not in MODES:
        raise DataError(f"model file '{path}', muscle '{muscle}': property <tendon_compliance_dynamics_mode> must "
                        f"be explicit or implicit, got {mode!r}")
    return checked_parameters(DeGrooteParameters, fields, path, muscle)


@dataclass(frozen=True)
class DeGrooteForceVelocity:
    """DeGrooteFregly2016Muscle's force–velocity curve as `cafaxc.fitting.rates.fit_rates` reads a Hill curve:
    ``v_max`` (ℓ_opt/s), ``asymptote`` (the curve has none: its force at +v_max, f_V(1) = 1.794) and
    ``velocity(forces)`` (ℓ_opt/s, − shortening: the curve's inverse, `cafaxc.equations.degroote`)."""

    v_max: float

    @property
    def asymptote(self):
        return float(degroote_force_velocity(1.0))

    def velocity(self, force):
        return np.array([degroote_fibre_velocity(float(f)) * self.v_max for f in np.atleast_1d(force)])


def degroote_force_velocity_of(native):
    """The `DeGrooteForceVelocity` of a `DeGrooteParameters` set."""
    return DeGrooteForceVelocity(native.v_max)


DEGROOTE = register_class(OpenSimClass("DeGrooteFregly2016Muscle", "degroote2016", read_degroote,
                                       own_curves_with(degroote_force_velocity_of)))
