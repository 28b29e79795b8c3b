"""Muscle parameters from an OpenSim model file (``.osim``), by plain XML parsing (no OpenSim needed).

Each supported muscle (Millard2012EquilibriumMuscle, Thelen2003Muscle, DeGrooteFregly2016Muscle) becomes one
`MuscleParameters`: the OpenSim properties map to cafaxc fields as in the table of
``docs/guide/opensim.md``; the muscle's own force–velocity curve becomes a Hill curve and, with the P1 procedure of
`cafaxc.fitting.rates.fit_rates`, cross-bridge rates; everything else comes from a base preset with
optional per-muscle overrides. Property defaults (used when a file leaves a property out) are those of
OpenSim 4.6 (``constructProperties`` of each class; OpenSim API documentation), checked against the
``opensim`` 4.6 Python package.

Section numbers (§) refer to docs/model.md.
"""
from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from ..data import DataError, check_input_file
from ..equations.degroote import (  # noqa: F401 (degroote_force_velocity: the curve as this module's name for it)
    FV_D1, FV_D2, FV_D3, FV_D4, TENDON_C1, TENDON_C2, TENDON_C3, degroote_force_velocity, tendon_shape,
)
from ..parameters import MuscleParameters, ParameterError, _dump_toml, parameter_names, preset
from .classes import registered_classes

SUPPORTED = ("Millard2012EquilibriumMuscle", "Thelen2003Muscle", "DeGrooteFregly2016Muscle")


class UnsupportedMuscles(UserWarning):
    """An import of every muscle left out the muscles whose OpenSim class cafaxc has no model of
    (`ImportedModel.unsupported` lists them with their class)."""


def unsupported_muscle(path, muscle, cls, leave_out="leave it out of the muscles chosen"):
    """The sentence refusing ``muscle`` of model file ``path``, of the OpenSim class ``cls`` cafaxc has no model of."""
    return (f"muscle '{muscle}' of model file '{path}' is a {cls}, which cafaxc has no model of (supported classes: "
            f"{', '.join(SUPPORTED)}): {leave_out}")

# OpenSim 4.6 defaults of the properties read here (Muscle base class, then per class).
MUSCLE_DEFAULTS = {"max_isometric_force": 1000.0, "optimal_fiber_length": 0.1, "tendon_slack_length": 0.2,
                   "pennation_angle_at_optimal": 0.0, "max_contraction_velocity": 10.0}
CLASS_DEFAULTS = {
    # Millard2012EquilibriumMuscle: TendonForceLengthCurve and ForceVelocityCurve defaults.
    "Millard2012EquilibriumMuscle": {"strain_at_one_norm_force": 0.049, "norm_force_at_toe_end": 2.0 / 3.0,
                                     "stiffness_factor": 1.375,  # stiffness_at_one_norm_force = 1.375/ε0
                                     "isometric_slope": 5.0, "max_eccentric_velocity_force_multiplier": 1.4,
                                     "activation_time_constant": 0.01, "deactivation_time_constant": 0.04},
    "Thelen2003Muscle": {"FmaxTendonStrain": 0.04, "Af": 0.25, "Flen": 1.4,
                         "activation_time_constant": 0.015, "deactivation_time_constant": 0.05},
    "DeGrooteFregly2016Muscle": {"tendon_strain_at_one_norm_force": 0.049,
                                 "activation_time_constant": 0.015, "deactivation_time_constant": 0.06},
}
# DeGroote et al. 2016 force–velocity constants f_v(ṽ) = d1 ln(d2ṽ + d3 + sqrt((d2ṽ + d3)² + 1)) + d4 and tendon
# constants f_T = c1 exp(k_T(ℓ̃_T − c2)) − c3, as in OpenSim 4.6's DeGrooteFregly2016Muscle (cafaxc.equations.degroote)
DEGROOTE_D = (FV_D1, FV_D2, FV_D3, FV_D4)
DEGROOTE_C = (TENDON_C1, TENDON_C2, TENDON_C3)
THELEN_TOE_FORCE = 0.33  # Thelen 2003 tendon: toe-end force, linear stiffness 1.712/ε0, toe shape k_toe = 3


@dataclass(frozen=True)
class Coordinate:
    """A generalized coordinate of the model: ``rotational`` (rad) or translational (m), with its range."""

    name: str
    joint: str
    rotational: bool
    range: tuple


@dataclass
class ImportedModel:
    """Muscles of an ``.osim`` file as cafaxc parameter sets.

    Attributes
    ----------
    path : str
        The model file.
    muscles : dict
        muscle name -> `MuscleParameters`, in file order.
    info : dict
        muscle name -> provenance: OpenSim class, the OpenSim values used (tendon strain at F_max, force–velocity
        curve, activation time constants), the Hill curve derived, the rate fit.
    coordinates : dict
        coordinate name -> `Coordinate`.
    native : dict
        muscle name -> the parameter set of the cafaxc model of its own OpenSim class (`cafaxc.opensim.classes`),
        for the muscles whose class has one; run by ``run(..., model_kind="opensim")``.
    dependent : tuple of str
        Coordinates a ``CoordinateCouplerConstraint`` makes dependent (`coupled_coordinates`).
    unsupported : dict
        muscle name -> OpenSim class, for the muscles of the file whose class cafaxc has no model of (not in
        `SUPPORTED`), in file order: left out of ``muscles``.
    """

    path: str
    muscles: dict
    info: dict = field(default_factory=dict)
    coordinates: dict = field(default_factory=dict)
    native: dict = field(default_factory=dict)
    dependent: tuple = ()
    unsupported: dict = field(default_factory=dict)

    def to_toml(self, path, overwrite=False) -> Path:
        """Write one ``[muscles.NAME]`` table per muscle (plus ``[muscles.NAME.opensim]`` provenance), atomically;
        read back with `cafaxc.load_muscles` or ``load_parameters(path, muscle=NAME)``."""
        from ..files import check_output_file
        from .storage import _write_atomic

        path = check_output_file(path, overwrite)
        tables = {}
        for name, params in self.muscles.items():
            key = _toml_key(name)
            tables[f"muscles.{key}"] = params.to_dict()
            tables[f"muscles.{key}.opensim"] = {k: v for k, v in self.info.get(name, {}).items()
                                                 if isinstance(v, (int, float, str))}
        header = f"# cafaxc muscle parameters imported from {self.path}\n"
        _write_atomic(path, header + _dump_toml(tables))
        return path


def _toml_key(name):
    return name if name.replace("_", "").replace("-", "").isalnum() and name.isascii() else \
        '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _local(tag):
    return tag.rsplit("}", 1)[-1]


def parse_xml(path, what="model file"):
    """The root element of an OpenSim XML file; one `DataError` naming ``what`` and the file when it is missing, is
    not XML or declares entities."""
    path = check_input_file(path, what)
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        if "amplification" in str(exc) or b"<!ENTITY" in path.read_bytes():
            # expat's own limit (a 'billion laughs' file), or an entity it will not resolve (external, XXE)
            raise DataError(f"{what} '{path}' is refused: it declares XML entities whose expansion is too large "
                            f"or not allowed (entity expansion: {exc}); OpenSim {what}s declare none") from None
        raise DataError(f"{what} '{path}' is not an XML file ({exc})") from None


def _parse(path):
    path = Path(path)
    root = parse_xml(path)
    if _local(root.tag) != "OpenSimDocument":
        raise DataError(f"model file '{path}' is not an OpenSim model: its root element is <{_local(root.tag)}>, "
                        "expected <OpenSimDocument>")
    model = next((e for e in root if _local(e.tag) == "Model"), None)
    if model is None:
        raise DataError(f"model file '{path}' is an OpenSim document without a <Model>")
    return path, model


# Plausible magnitudes of the properties read (unit): a value outside is imported as written, with a warning naming
# the muscle, the property, the value and the range (e.g. <optimal_fiber_length>109</optimal_fiber_length>,
# millimetres typed for metres). The ranges span human and animal models (a mouse muscle of 0.3 N and 6 mm, the
# 6.2 kN and 0.45 m tendons of Rajagopal 2016) with a margin; OpenSim itself checks only signs.
PLAUSIBLE = {
    "max_isometric_force": (1e-3, 3e4, "N"), "optimal_fiber_length": (1e-3, 1.0, "m"),
    "tendon_slack_length": (1e-4, 1.0, "m"), "pennation_angle_at_optimal": (0.0, math.radians(50.0), "rad"),
    "max_contraction_velocity": (1.0, 30.0, "l_opt/s"), "activation_time_constant": (1e-3, 0.1, "s"),
    "deactivation_time_constant": (1e-3, 0.3, "s"), "strain_at_one_norm_force": (0.005, 0.3, "-"),
    "FmaxTendonStrain": (0.005, 0.3, "-"), "tendon_strain_at_one_norm_force": (0.005, 0.3, "-"),
}


def warn_implausible(path, muscle, values):
    """Warn (UserWarning) for each property in ``values`` (name -> number) outside its `PLAUSIBLE` range."""
    for prop, value in values.items():
        if prop not in PLAUSIBLE or value is None:
            continue
        lo, hi, unit = PLAUSIBLE[prop]
        if not lo <= value <= hi:
            warnings.warn(f"model file '{path}', muscle '{muscle}': <{prop}> {value:g} {unit} is outside the plausible "
                          f"range [{lo:g}, {hi:g}] {unit} (a value in other units?); imported as written",
                          UserWarning, stacklevel=3)


def _number(element, prop, path, muscle, default):
    node = element.find(prop)
    if node is None or node.text is None or not node.text.strip():
        return default
    words = node.text.split()
    if len(words) != 1:
        raise DataError(f"model file '{path}', muscle '{muscle}': property <{prop}> must hold one number, got "
                        f"{len(words)} ({node.text.strip()!r})")
    try:
        value = float(words[0])
    except ValueError:
        raise DataError(f"model file '{path}', muscle '{muscle}': property <{prop}> must be a number, "
                        f"got {node.text.strip()!r}") from None
    if not math.isfinite(value):
        raise DataError(f"model file '{path}', muscle '{muscle}': property <{prop}> must be finite")
    return value


def _flag(element, prop, path, muscle, default):
    node = element.find(prop)
    if node is None or node.text is None or not node.text.strip():
        return default
    text = node.text.strip().lower()
    if text not in ("true", "false"):
        raise DataError(f"model file '{path}', muscle '{muscle}': property <{prop}> must be true or false, got "
                        f"{node.text.strip()!r}")
    return text == "true"


def _sub_number(element, child, prop, path, muscle, default):
    node = element.find(child)
    return default if node is None else _number(node, prop, path, muscle, default)


def muscle_elements(model):
    """(name, class, element) of every muscle (an element of a ForceSet whose class name contains 'Muscle')."""
    out = []
    for force_set in model.iter("ForceSet"):
        for objects in force_set.findall("objects"):
            for e in objects:
                if "Muscle" in _local(e.tag):
                    out.append((e.get("name", ""), _local(e.tag), e))
    return out


def coupled_coordinates(model) -> tuple:
    """The dependent coordinates of the enforced ``CoordinateCouplerConstraint``s of a model element (the Rajagopal
    patella's ``knee_angle_r_beta``), in file order: set by their independent coordinates, never balanced."""
    out = []
    for constraint in model.iter():
        if _local(constraint.tag) != "CoordinateCouplerConstraint":
            continue
        texts = {_local(e.tag): (e.text or "").strip() for e in constraint}
        if texts.get("isEnforced", "").lower() == "false" or texts.get("isDisabled", "").lower() == "true":
            continue
        dependent = texts.get("dependent_coordinate_name", "")
        if dependent and dependent not in out:
            out.append(dependent)
    return tuple(out)


def read_coordinates(model) -> dict:
    """Coordinates of every joint; rotational unless they only drive translation axes (CustomJoint), or the joint
    is a SliderJoint / the translational part of a PlanarJoint or FreeJoint."""
    coords = {}
    for joint in model.iter():
        kind = _local(joint.tag)
        if not kind.endswith("Joint") or kind == "JointSet":
            continue
        names = [c.get("name", "") for c in joint.iter("Coordinate")]
        rotational = dict.fromkeys(names, True)
        if kind == "CustomJoint":
            rot, trans = set(), set()
            for axis in joint.iter("TransformAxis"):
                node = axis.find("coordinates")
                used = set(node.text.split()) if node is not None and node.text else set()
                (rot if axis.get("name", "").startswith("rotation") else trans).update(used)
            rotational = {n: (n in rot) or (n not in trans) for n in names}
        elif kind == "SliderJoint":
            rotational = dict.fromkeys(names, False)
        elif kind in ("PlanarJoint", "FreeJoint"):
            n_rot = 1 if kind == "PlanarJoint" else 3
            rotational = {n: i < n_rot for i, n in enumerate(names)}
        for c in joint.iter("Coordinate"):
            node = c.find("range")
            try:
                lo, hi = (float(v) for v in node.text.split()[:2]) if node is not None and node.text else (-math.inf, math.inf)
            except ValueError:
                lo, hi = -math.inf, math.inf
            name = c.get("name", "")
            coords[name] = Coordinate(name, joint.get("name", ""), rotational.get(name, True), (lo, hi))
    return coords


# ---- force–velocity and tendon mappings -----------------------------------------------------------

def hill_asymptote_through(curvature, slope_factor, force_at_vmax):
    """Eccentric asymptote F_asy of the cafaxc Hill curve (§4.1, a = F_i = 1) that passes through
    F = ``force_at_vmax`` at ṽ = +v_max: solves A(F_asy − 1)(m − 1) = S(1 + A)(F_asy − m)."""
    a, s, m = curvature, slope_factor, force_at_vmax
    den = s * (1.0 + a) - a * (m - 1.0)
    if not (m > 1.0 and den > 0.0):
        raise ParameterError(f"no Hill eccentric branch reaches {m} F_max at v_max with curvature {a}")
    return (s * (1.0 + a) * m - a * (m - 1.0)) / den


def hill_curve_of(cls, values):
    """(curvature A, asymptote F_asy, slope factor S) of the Hill curve standing for the muscle's force–velocity curve.

    Thelen2003Muscle: exact at full activation (A = Af, F_asy = Flen, S = 2). Millard2012EquilibriumMuscle and
    DeGrooteFregly2016Muscle (smooth curves, same slope on both sides of isometric): A from the isometric slope
    dF/d(v/v_max) = 1 + 1/A, S = 1, F_asy such that the curve passes through the eccentric force at v = v_max.
    """
    if cls == "Thelen2003Muscle":
        return values["Af"], values["Flen"], 2.0
    if cls == "Millard2012EquilibriumMuscle":
        slope, m = values["isometric_slope"], values["max_eccentric_velocity_force_multiplier"]
    else:
        d1, d2, d3, _ = DEGROOTE_D
        slope, m = d1 * d2 / math.sqrt(d3 * d3 + 1.0), degroote_force_velocity(1.0)
    if slope <= 1.0:
        raise ParameterError(f"force–velocity isometric slope {slope} must exceed 1 for a Hill curve")
    a = 1.0 / (slope - 1.0)
    return a, hill_asymptote_through(a, 1.0, m), 1.0


def tendon_of(cls, values):
    """(strain at F_max ε0, toe strain ε_m, toe-end force φ_m, linear stiffness k_lin) of the cafaxc tendon (§2.3).

    Millard: φ_m = norm_force_at_toe_end, k_lin = stiffness_at_one_norm_force (1.375/ε0 by default), ε_m from
    F(ε0) = 1. Thelen: its own toe/linear curve, exact (φ_m = 0.33, k_lin = 1.712/ε0, ε_m = 99ε0e³/(166e³ − 67)).
    DeGroote: k_lin = the slope of its exponential curve at F_max, k_T(1 + c3), φ_m = 2/3 as Millard, ε_m from F(ε0) = 1.
    """
    if cls == "Millard2012EquilibriumMuscle":
        e0 = values["strain_at_one_norm_force"]
        toe_force = values["norm_force_at_toe_end"]
        stiffness = values.get("stiffness_at_one_norm_force") or values["stiffness_factor"] / e0
    elif cls == "Thelen2003Muscle":
        e0 = values["FmaxTendonStrain"]
        e3 = math.exp(3.0)
        return e0, 99.0 * e0 * e3 / (166.0 * e3 - 67.0), THELEN_TOE_FORCE, 1.712 / e0
    else:
        e0 = values["tendon_strain_at_one_norm_force"]
        toe_force, stiffness = 2.0 / 3.0, tendon_shape(e0) * (1.0 + TENDON_C3)
    if not e0 > 0:
        raise ParameterError(f"tendon strain at F_max must be positive, got {e0}")
    return e0, e0 - (1.0 - toe_force) / stiffness, toe_force, stiffness


@lru_cache(maxsize=64)
def _rates(v_max, curvature, asymptote, slope_factor, gamma):
    from ..fitting.rates import HillCurve, fit_rates

    return fit_rates(HillCurve(v_max, curvature, asymptote, slope_factor), gamma, "P1")


def _class_values(cls, element, path, name):
    d = CLASS_DEFAULTS[cls]
    v = {}
    if cls == "Millard2012EquilibriumMuscle":
        tfl, fv = "TendonForceLengthCurve", "ForceVelocityCurve"
        for prop in ("strain_at_one_norm_force", "norm_force_at_toe_end"):
            v[prop] = _sub_number(element, tfl, prop, path, name, d[prop])
        v["stiffness_at_one_norm_force"] = _sub_number(element, tfl, "stiffness_at_one_norm_force", path, name, None)
        v["stiffness_factor"] = d["stiffness_factor"]
        for prop in ("isometric_slope", "max_eccentric_velocity_force_multiplier"):
            v[prop] = _sub_number(element, fv, prop, path, name, d[prop])
    else:
        for prop, default in d.items():
            if not prop.endswith("time_constant"):
                v[prop] = _number(element, prop, path, name, default)
    for prop in ("activation_time_constant", "deactivation_time_constant"):
        v[prop] = _number(element, prop, path, name, d[prop])
    return v


def _read_overrides(path, names, model_path, unsupported):
    """The ``[default]`` and ``[muscles.NAME]`` tables of the override file ``path``, checked: every muscle in the
    model ``names`` and of a class cafaxc has a model of (an override of one of ``unsupported`` {muscle: class} could
    apply in no selection of the model), every field a parameter."""
    if path is None:
        return {}, {}
    from ..parameters import _read_toml

    data = _read_toml(path)
    known = set(parameter_names())
    unknown_tables = sorted(set(data) - {"default", "muscles"})
    if unknown_tables:
        raise ParameterError(f"override file '{path}': unknown table [{unknown_tables[0]}]; "
                             "expected [default] and [muscles.NAME]")
    default = dict(data.get("default", {}))
    per = {k: dict(v) for k, v in data.get("muscles", {}).items()}
    for muscle in per:
        if muscle not in names:
            raise ParameterError(f"override file '{path}': muscle '{muscle}' is not in the model")
        if muscle in unsupported:
            leave_out = f"its [muscles.{muscle}] table can never apply; remove it"
            raise ParameterError(f"override file '{path}': "
                                 + unsupported_muscle(model_path, muscle, unsupported[muscle], leave_out))
    for where, table in [("[default]", default)] + [(f"[muscles.{k}]", t) for k, t in per.items()]:
        bad = sorted(set(table) - known)
        if bad:
            raise ParameterError(f"override file '{path}' {where}: unknown parameter '{bad[0]}'")
    return default, per


TENDONS = ("file", "compliant", "rigid")
"""Choices of `import_model`'s ``tendons`` (``--tendons`` of ``cafaxc opensim``): each muscle's own
``ignore_tendon_compliance``, or every tendon compliant, or every tendon rigid."""


def tendon_choice(tendons):
    """``tendons`` checked against `TENDONS`; one sentence naming the choices otherwise."""
    if not isinstance(tendons, str) or tendons not in TENDONS:
        raise ParameterError(f"'tendons' must be one of {', '.join(TENDONS)} (each muscle's "
                             f"ignore_tendon_compliance, all compliant, all rigid), got {tendons!r}")
    return tendons


CLASSES_KEEP_TENDONS = "OpenSim's classes keep each muscle's own ignore_tendon_compliance"


def paper_tendons_only(tendons, why=CLASSES_KEEP_TENDONS):
    """``tendons`` checked (`tendon_choice`); one sentence when it is not ``"file"`` for a model whose tendons it does
    not set, ``why`` saying what that model's tendons are instead."""
    if tendon_choice(tendons) != "file":
        raise ParameterError(f"'tendons' = {tendons!r} (--tendons) sets the tendons of the paper's models (cafaxc, "
                             f"hill, dm, ...); {why}: leave it out")


def import_model(path, base="human-quadriceps", muscles=None, overrides=None, tendons="file") -> ImportedModel:
    """Read an ``.osim`` file into one `MuscleParameters` per muscle.

    Parameters
    ----------
    path : path-like
        OpenSim model file (any OpenSim 4 model; no OpenSim installation needed).
    base : str or MuscleParameters
        Preset giving the fields OpenSim does not define (time constants, PE, facilitation, cross-bridge geometry).
    muscles : sequence of str, optional
        Muscles to import (default: every muscle of a `SUPPORTED` class, in file order; the others are listed in
        ``unsupported``, with a warning).
    overrides : path-like, optional
        TOML file: ``[default]`` fields for every muscle, ``[muscles.NAME]`` fields for one muscle (of the model and
        of a supported class: one of an unsupported class is refused, as it could never apply).
    tendons : {"file", "compliant", "rigid"}
        The paper's models' tendons (`MuscleParameters.rigid_tendon`): ``"file"`` (default) honours each muscle's
        ``ignore_tendon_compliance`` (Rajagopal 2016 marks 34 of its 80 muscles so), ``"compliant"`` or ``"rigid"``
        sets every one; an override file's ``rigid_tendon`` still wins for its muscles. The classes' own sets
        (``native``) always keep the file's flag: they are OpenSim's muscles as written. The file's flag is kept in
        ``info`` (``ignore_tendon_compliance``).

    Raises
    ------
    cafaxc.data.DataError
        Not XML, not an OpenSim model, no muscles, two muscles of one name, a non-numeric property or one holding
        several numbers.
    cafaxc.ParameterError
        A muscle chosen (``muscles``) or overridden (``overrides``) of a class cafaxc has no model of, a model with no
        muscle of a supported class, an unknown muscle name, invalid values.

    Warns
    -----
    UserWarning
        A property outside its plausible range (`PLAUSIBLE`), naming the muscle, the property, the value and the
        range.
    UnsupportedMuscles
        Without ``muscles``: the muscles of classes cafaxc has no model of, left out (`ImportedModel.unsupported`).
    """
    tendon_choice(tendons)
    path, model = _parse(path)
    base_params = preset(base)
    found = muscle_elements(model)
    if not found:
        raise DataError(f"model file '{path}' has no muscles (no *Muscle element in its ForceSet)")
    by_name = {}
    for name, cls, e in found:
        if name in by_name:
            raise DataError(f"model file '{path}' has two muscles named '{name}'; OpenSim requires unique names")
        by_name[name] = (cls, e)
    if muscles is not None:
        muscles = [muscles] if isinstance(muscles, str) else list(muscles)
        if not muscles:
            raise ParameterError("the list of muscles to import is empty")
        if not all(isinstance(m, str) and m.strip() for m in muscles):
            raise ParameterError(f"the list of muscles to import holds an empty name: {muscles!r}")
        for m in muscles:
            if m not in by_name:
                raise ParameterError(f"muscle '{m}' is not in model file '{path}'; it has: {', '.join(by_name)}")
    unsupported = {m: cls for m, (cls, _) in by_name.items() if cls not in SUPPORTED}
    for m in muscles or ():
        if m in unsupported:
            raise ParameterError(unsupported_muscle(path, m, unsupported[m]))
    default, per = _read_overrides(overrides, by_name, path, unsupported)
    selected = muscles if muscles is not None else [m for m in by_name if m not in unsupported]
    if not selected:
        raise ParameterError(f"model file '{path}' has no muscle of a class cafaxc can import: "
                             f"{_listed(unsupported)}; supported classes: {', '.join(SUPPORTED)}")
    if muscles is None and unsupported:
        warnings.warn(f"model file '{path}': {len(unsupported)} muscle{'s' * (len(unsupported) != 1)} of a class "
                      f"cafaxc has no model of left out: {_listed(unsupported)} (supported classes: "
                      f"{', '.join(SUPPORTED)})", UnsupportedMuscles, stacklevel=2)
    out, info, native = {}, {}, {}
    classes = registered_classes()
    for m in selected:
        cls, e = by_name[m]
        props = {k: _number(e, k, path, m, d) for k, d in MUSCLE_DEFAULTS.items()}
        values = _class_values(cls, e, path, m)
        warn_implausible(path, m, {**props, **values})  # before a class's own checks refuse a value
        if cls in classes:
            native[m] = classes[cls].read(e, path, m)
        curvature, asymptote, slope_factor = hill_curve_of(cls, values)
        e0, toe_strain, toe_force, stiffness = tendon_of(cls, values)
        file_rigid = _flag(e, "ignore_tendon_compliance", path, m, False)
        fields_ = dict(
            rigid_tendon={"file": file_rigid, "compliant": False, "rigid": True}[tendons],
            name=m, f_max=props["max_isometric_force"], l_opt=props["optimal_fiber_length"],
            se_slack=props["tendon_slack_length"], pennation=props["pennation_angle_at_optimal"],
            v_max=props["max_contraction_velocity"], hill_curvature=curvature, hill_asymptote=asymptote,
            hill_slope_factor=slope_factor, se_toe_strain=toe_strain, se_toe_force=toe_force, se_stiffness=stiffness,
            l_m0=props["optimal_fiber_length"],
        )
        fields_.update(default)
        fields_.update(per.get(m, {}))
        try:
            params = base_params.replace(**{k: v for k, v in fields_.items() if k not in ("f1", "g1", "g2", "g3")})
            rate_fields = {"f1", "g1", "g2", "g3"} & set(fields_)
            fit = None
            if not rate_fields:
                fit = _rates(params.v_max, params.hill_curvature, params.hill_asymptote, params.hill_slope_factor,
                             params.gamma)
                params = params.replace(f1=fit.f1, g1=fit.g1, g2=fit.g2, g3=fit.g3)
            else:
                params = params.replace(**{k: fields_[k] for k in rate_fields})
        except ParameterError as exc:
            raise ParameterError(f"muscle '{m}' in '{path}': {exc}") from None
        info[m] = {"class": cls, "base": base_params.name, "tendon_strain_at_fmax": e0,
                   "ignore_tendon_compliance": file_rigid, **values,
                   "rate_fit": "P1" if fit else "given", **({"rate_fit_rms": fit.rms_residual,
                                                             "rate_fit_converged": fit.converged} if fit else {})}
        info[m] = {k: v for k, v in info[m].items() if v is not None}
        out[m] = params
    return ImportedModel(str(path), out, info, read_coordinates(model), native, coupled_coordinates(model),
                         unsupported)


def _listed(classes):
    """``name (class), ...`` of a dict muscle -> class."""
    return ", ".join(f"{m} ({cls})" for m, cls in classes.items())
