"""OpenSim models, motions and excitations in; CaFaXC (and Hill, DM, Huxley) forces out.

Pure Python: importing this package never imports the ``opensim`` module (its bundled CasADi library clashes
with PyPI's ``casadi`` in one process); the optional OpenSim geometry runs in a child process
(`cafaxc.opensim.lengths`). See ``docs/guide/opensim.md`` for the property mapping.
"""
from .excitations import Excitations, excitations_from, excitations_from_emg, process_emg
from .lengths import (MuscleLengths, OpenSimUnavailable, check_kinematics, lengths_from_opensim, lengths_from_storage,
                      opensim_available)
from .osim import SUPPORTED, Coordinate, ImportedModel, import_model
from .motion import MODEL_KINDS, OpenSimRun, member_inputs, run
from .storage import Storage, read_storage, write_storage
from .forward import ForwardResult, OpenSimError, opensim_forward, replace_muscles
from .track import MuscleTrack, TrackResult, track_muscles
from .geometry import MuscleGeometry, geometry_from_opensim, geometry_from_storage, read_moments
from .inverse_dynamics import ExternalLoads, inverse_dynamics, read_external_loads
from .solve import SolveResult, check_ipopt_options, solve

__all__ = ["SUPPORTED", "Coordinate", "ImportedModel", "import_model", "Storage", "read_storage", "write_storage",
           "MuscleLengths", "OpenSimUnavailable", "check_kinematics", "lengths_from_opensim", "lengths_from_storage",
           "opensim_available", "Excitations", "excitations_from", "excitations_from_emg", "process_emg", "MODEL_KINDS", "OpenSimRun", "run",
           "member_inputs",
           "ForwardResult", "OpenSimError", "opensim_forward", "replace_muscles", "MuscleTrack", "TrackResult",
           "track_muscles", "MuscleGeometry", "geometry_from_opensim", "geometry_from_storage", "read_moments",
           "ExternalLoads", "inverse_dynamics", "read_external_loads", "SolveResult", "solve", "check_ipopt_options"]
