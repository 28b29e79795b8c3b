"""Joint moments by OpenSim's own inverse dynamics: a motion and an ``ExternalLoads`` file in, the
generalized force at every coordinate out.

`inverse_dynamics` checks the inputs here, before any work (the ``ExternalLoads`` XML, the data file it names and its
columns, the bodies the loads are applied to, the overlap of the motion and the loads in time), then runs OpenSim's
``InverseDynamicsTool`` in a child process (`_inverse_dynamics_child`; the opensim wheel's CasADi clashes with PyPI
casadi in one process) and caches the result beside the moment arms, keyed by the model, the motion, the loads file,
its data file and the filter. The coordinates are low-passed at `DEFAULT_LOWPASS_HZ` by OpenSim's tool, as the
Gait10dof18musc ``walk_Setup_ID.xml`` does; the muscles are excluded from the model's forces (only gravity, inertia,
the external loads and passive non-muscle forces enter), so the result is the net moment the muscles must balance.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..data import DataError
from ..parameters import ParameterError
from .lengths import OpenSimUnavailable, cached_child_result, check_kinematics, child_result, opensim_available
from .motion import _window
from .osim import _local, _parse, parse_xml, read_coordinates
from .storage import Storage, read_storage

ID_CHILD = Path(__file__).with_name("_inverse_dynamics_child.py")
DEFAULT_LOWPASS_HZ = 6.0  # Hz: the cut-off of the example's walk_Setup_ID.xml (OpenSim's own default is no filter)
# the highest cut-off accepted, as a fraction of the Nyquist frequency of the motion's samples (1 / (2 × its shortest
# step)). OpenSim's IIR filter of the coordinates fails near and above it without an error: on the walk's 60 Hz IK the
# right hip's ID RMS is 24.9-28.6 N·m for 6-28.5 Hz (28.9 unfiltered), 55 at 28.8 Hz, 1916 at 29.5, 61 at 30 and 1035
# at 1000 Hz (measured 24 Dec, tests/test_opensim_inverse_dynamics.py)
MAX_LOWPASS_NYQUIST = 0.9


@dataclass(frozen=True)
class ExternalForce:
    """One enabled ``ExternalForce`` of an ``ExternalLoads`` file: the body it acts on and its data columns."""

    name: str
    body: str
    columns: tuple  # the data file's columns it reads (force, point, torque: x, y, z each)


@dataclass(frozen=True)
class ExternalLoads:
    """An OpenSim ``ExternalLoads`` file, checked: its path, its data file (resolved) and its enabled forces."""

    path: Path
    datafile: Path
    forces: tuple
    data: Storage


def _text(element, tag):
    found = next((e for e in element if _local(e.tag) == tag), None)
    return (found.text or "").strip() if found is not None else ""


def read_external_loads(path) -> ExternalLoads:
    """Read and check an OpenSim ``ExternalLoads`` file and the data file it names (no OpenSim needed).

    The ``datafile`` is resolved relative to the folder of ``path``, as OpenSim does. Each error is one `DataError`
    sentence naming the file: missing, not XML, no ``<ExternalLoads>``, no ``datafile``, a data file that does not
    exist or is not a storage file, an enabled force without a body or whose columns the data file lacks.
    """
    path = Path(path)
    root = parse_xml(path, "external loads file")
    loads = root if _local(root.tag) == "ExternalLoads" else next(
        (e for e in root if _local(e.tag) == "ExternalLoads"), None)
    if loads is None:
        raise DataError(f"external loads file '{path}' holds no <ExternalLoads> element (root <{_local(root.tag)}>)")
    name = _text(loads, "datafile")
    if not name:
        raise DataError(f"external loads file '{path}' names no <datafile> with the forces")
    datafile = Path(name) if Path(name).is_absolute() else path.parent / name
    if not datafile.is_file():
        raise DataError(f"external loads file '{path}' names data file '{name}', which does not exist "
                        f"(looked for '{datafile}')")
    data = read_storage(datafile)
    objects = next((e for e in loads if _local(e.tag) == "objects"), None)
    forces = []
    for element in (objects if objects is not None else ()):
        if _local(element.tag) != "ExternalForce" or _text(element, "isDisabled").lower() == "true":
            continue
        label = element.get("name", "?")
        body = _text(element, "applied_to_body")
        if not body:
            raise DataError(f"external loads file '{path}': ExternalForce '{label}' names no applied_to_body")
        columns = []
        for kind in ("force_identifier", "point_identifier", "torque_identifier"):
            stem = _text(element, kind)
            if not stem:
                if kind == "force_identifier":
                    raise DataError(f"external loads file '{path}': ExternalForce '{label}' names no "
                                    "force_identifier")
                continue
            for axis in "xyz":
                if stem + axis not in data.labels:
                    raise DataError(f"external loads file '{path}': ExternalForce '{label}' reads column "
                                    f"'{stem + axis}' ({kind}), which data file '{datafile}' does not have")
                columns.append(stem + axis)
        forces.append(ExternalForce(label, body, tuple(columns)))
    if not forces:
        raise DataError(f"external loads file '{path}' has no enabled ExternalForce")
    return ExternalLoads(path, datafile, tuple(forces), data)


def _bodies(model_element) -> set:
    """Names of the model's bodies (and ``ground``)."""
    return {"ground"} | {e.get("name") for e in model_element.iter() if _local(e.tag) == "Body"}


def _check_cutoff(lowpass_hz, kinematics: Storage):
    """One sentence when the low-pass cut-off (Hz) is not below `MAX_LOWPASS_NYQUIST` of the Nyquist frequency of
    the motion's shortest sample step, where OpenSim's filter gives garbage instead of filtered coordinates."""
    if lowpass_hz is None or kinematics.time.size < 2:
        return
    rate = 1.0 / float(np.min(np.diff(kinematics.time)))
    limit = MAX_LOWPASS_NYQUIST * rate / 2.0
    if lowpass_hz >= limit:
        raise ParameterError(f"the low-pass cut-off of the inverse dynamics, {lowpass_hz:g} Hz, is not below "
                             f"{limit:.3g} Hz ({MAX_LOWPASS_NYQUIST:g} of the Nyquist frequency of kinematics file "
                             f"'{kinematics.path}', sampled at {rate:.4g} Hz), where OpenSim's filter fails without an "
                             "error; choose a lower cut-off (--id-lowpass), or 0 for no filtering")


def inverse_dynamics(model_path, kinematics_path, external_loads, *, lowpass_hz=DEFAULT_LOWPASS_HZ, cache_dir=None,
                     timeout=600) -> Storage:
    """Generalized forces of every coordinate by OpenSim's ``InverseDynamicsTool`` (child process, cached).

    Parameters
    ----------
    model_path, kinematics_path : path-like
        ``.osim`` model and its coordinates file (``.mot``/``.sto``, checked against the model's coordinates).
    external_loads : path-like
        OpenSim ``ExternalLoads`` ``.xml`` (checked by `read_external_loads`; its bodies must be bodies of the model).
    lowpass_hz : float or None
        Cut-off (Hz) of OpenSim's low-pass filter of the coordinates; None: no filtering.
    cache_dir : path-like, optional
        Default ``$CAFAXC_CACHE/opensim``.

    Returns
    -------
    Storage
        ``<coordinate>_moment`` (N·m) and ``<coordinate>_force`` (N) columns over the time the motion and the loads
        share, as OpenSim writes them.
    """
    if lowpass_hz is not None and not (isinstance(lowpass_hz, (int, float)) and np.isfinite(lowpass_hz)
                                       and lowpass_hz > 0):
        raise ParameterError(f"the low-pass cut-off of the inverse dynamics must be a positive frequency in Hz (no "
                             f"filtering: None in Python, 0 on the command line), got {lowpass_hz!r}")
    model_path, kinematics_path = Path(model_path).resolve(), Path(kinematics_path).resolve()
    _, model_element = _parse(model_path)
    kin = read_storage(kinematics_path)
    columns = check_kinematics(kin, read_coordinates(model_element), str(model_path))
    _check_cutoff(lowpass_hz, kin)
    loads = read_external_loads(Path(external_loads).resolve())
    bodies = _bodies(model_element)
    for force in loads.forces:
        if force.body not in bodies:
            raise DataError(f"external loads file '{loads.path}': ExternalForce '{force.name}' is applied to body "
                            f"'{force.body}', which model '{model_path}' does not have")
    lo, hi = _window([(f"kinematics file '{kinematics_path}'", kin.time),
                      (f"external loads data file '{loads.datafile}'", loads.data.time)], None, None)
    digest = hashlib.sha256(loads.path.read_bytes() + b"\0" + loads.datafile.read_bytes()).hexdigest()[:24]
    request = {"external_loads": str(loads.path), "external_loads_digest": digest,
               "lowpass_hz": -1.0 if lowpass_hz is None else float(lowpass_hz), "t0": lo, "t1": hi}
    if not (opensim_available() or cached_child_result("inverse-dynamics", model_path, kinematics_path, [], request,
                                                       cache_dir=cache_dir).is_file()):
        raise OpenSimUnavailable("joint moments from external loads need OpenSim's inverse dynamics (pip install "
                                 "'cafaxc[opensim]') or its cached result; without them pass an inverse-dynamics "
                                 ".sto as the moments")
    target = child_result("inverse-dynamics", model_path, kinematics_path, [], columns, request, cache_dir=cache_dir,
                          timeout=timeout, what="the inverse dynamics", script=ID_CHILD)
    with np.load(target) as data:
        return Storage(data["time"].copy(), tuple(str(c) for c in data["labels"]), data["forces"].copy(),
                       name="Inverse Dynamics Generalized Forces",
                       path=f"OpenSim inverse dynamics of '{kinematics_path.name}' with '{loads.path.name}'")
