"""Muscle parameters: a frozen, validated dataclass in SI units, presets with provenance, TOML I/O (docs/model.md §14)."""
from __future__ import annotations

import dataclasses
import inspect
import math
import warnings
from dataclasses import dataclass, field, fields
from functools import cached_property
from pathlib import Path

from .equations.crossbridge import dm_isometric_maximum, gear_ratio, huxley_isometric_q1
from .equations.elements import (
    SE_SHAPE_BRACKET, mtu_rest_length, pe_coefficient, se_shape, se_shape_exists, se_shape_ratio_limits,
)
from .equations.pennation import pennation_height
from .files import read_text
from .validation import ParameterError, is_number, to_float

MAX_F_MAX = 1e9
"""Largest accepted F_max in N (10⁵ times the human quadriceps): keeps every derived force coefficient finite."""

MOVED_FIELDS = {
    "u_min": "cafaxc.NumericalSettings (pass settings=NumericalSettings(u_min=...))",
    "huxley_bins": "cafaxc.NumericalSettings (pass settings=NumericalSettings(huxley_bins=...))",
    "huxley_range": "cafaxc.NumericalSettings (pass settings=NumericalSettings(huxley_range=...))",
    "angle": "the experiment (pass the joint angle to simulate as mtu=ANGLE, or an MTU path's angle=; a preset's "
             "default angle is cafaxc.presets.default_angle)",
}
"""Former `MuscleParameters` fields that are not physiology, and where each now lives."""


def _p(unit, doc, check):
    return field(metadata={"unit": unit, "doc": doc, "check": check})


@dataclass(frozen=True)
class Check:
    """The admissible values of a field: ``text`` (as error messages and the docs state it) and the predicate
    ``test(value, params)`` on a finite float (``params`` the set being checked, for checks against another field)."""

    text: str
    test: object

    def __str__(self):
        return self.text


_POS = Check("positive", lambda v, p: v > 0)
_FRACTION = Check("in [0, 1]", lambda v, p: 0 <= v <= 1)
_OPEN_UNIT = Check("in (0, 1)", lambda v, p: 0 < v < 1)
_ABOVE_1 = Check("greater than 1", lambda v, p: v > 1)
_ABOVE_PE_SLACK = Check("greater than pe_slack", lambda v, p: v > p.pe_slack)
_PENNATION = Check("in [0, pi/2)", lambda v, p: 0 <= v < math.pi / 2)
_SWITCH = Check("true or false", lambda v, p: True)  # a switch field: a bool, not a number (`SWITCH_FIELDS`)
SWITCH_FIELDS = ("rigid_tendon",)
"""`MuscleParameters` fields that are switches (bool), not numbers: read as `cafaxc.ops.is_set` by the stages."""


@dataclass(frozen=True)
class MuscleParameters:
    """One muscle–tendon unit: a frozen, validated parameter set in SI units (docs/model.md §14).

    Every field is checked when the set is made (a `ParameterError` names the field and what was expected);
    `replace` returns a checked copy. Derived quantities (σ, γ, Q̂, δ, ℓ_MT0, k_P0) are properties computed
    from the fields, never stored. The fields, their units, their checks and the preset values with their
    sources are listed in the API reference (Parameters and presets → Fields); the main groups are the
    contractile element (``f_max`` N, ``l_opt`` m, ``fl_width``, ``v_max`` ℓ_opt/s, Hill curve), the parallel
    and series elastic elements (``pe_*`` in ℓ_opt, ``se_slack`` m, ``se_*``), geometry (``moment_arm`` m,
    ``l_m0`` m, ``pennation`` rad), cross-bridges (``reach`` m, ``sarcomere`` m, ``mu``, rates
    ``f1``…``g3`` 1/s) and the time constants ``tau_*`` (s). Numerical settings (the excitation floor
    ``u_min``, the Huxley strain grid) are `NumericalSettings`, passed to `simulate` as ``settings=``; the joint
    angle belongs to the experiment (``mtu=`` of `simulate`; `cafaxc.presets.default_angle` when not given).
    """

    name: str = field(metadata={"unit": "", "doc": "label", "check": ""})
    # contractile element (§2.1, §4.1)
    f_max: float = _p("N", "maximal isometric CE force F_max", _POS)
    l_opt: float = _p("m", "optimum fibre length ℓ_opt", _POS)
    fl_width: float = _p("ℓ_opt", "force–length width W", _OPEN_UNIT)
    v_max: float = _p("ℓ_opt/s", "maximal shortening velocity", _POS)
    hill_curvature: float = _p("", "Hill curvature A (Arel)", _POS)
    hill_asymptote: float = _p("F_i", "eccentric force asymptote F_asy", _ABOVE_1)
    hill_slope_factor: float = _p("", "eccentric/concentric slope ratio S", _POS)
    # parallel elastic element (§2.2)
    pe_slack: float = _p("ℓ_opt", "PE slack length λ_P0", _POS)
    pe_max_length: float = _p("ℓ_opt", "length where F_P = F_max, λ_P,max", _ABOVE_PE_SLACK)
    # series elastic element (§2.3)
    se_slack: float = _p("m", "tendon slack length ℓ_T0", _POS)
    se_toe_strain: float = _p("", "strain at the end of the toe ε_m", _POS)
    se_toe_force: float = _p("F_max", "force at the end of the toe φ_m", _POS)
    se_stiffness: float = _p("F_max/strain", "linear SE stiffness k_lin", _POS)
    # geometry (§2.4)
    moment_arm: float = _p("m", "moment arm R", _POS)
    l_m0: float = _p("m", "nominal fibre length at φ = 0, ℓ_M0 (ℓ_MT0 = ℓ_T0 + ℓ_M0)", _POS)
    # cross-bridges (§5)
    reach: float = _p("m", "myosin reach h", _POS)
    sarcomere: float = _p("m", "sarcomere length at optimum s", _POS)
    mu: float = _p("", "rate fraction kept at zero activation μ", _FRACTION)
    f1: float = _p("1/s", "attachment rate constant f1", _POS)
    g1: float = _p("1/s", "detachment rate constant g1", _POS)
    g2: float = _p("1/s", "detachment rate constant g2 (ξ < 0)", _POS)
    g3: float = _p("1/s", "detachment rate constant g3 (ξ > 1)", _POS)
    # activation dynamics (§3)
    tau_act: float = _p("s", "activation (calcium) time constant", _POS)
    tau_deact: float = _p("s", "deactivation time constant", _POS)
    tau_fac: float = _p("s", "facilitation time constant", _POS)
    tau_def: float = _p("s", "de-facilitation time constant", _POS)
    # pennation (constant-thickness model of OpenSim's equilibrium muscles; 0: none, the paper's muscles)
    pennation: float = field(default=0.0, metadata={
        "unit": "rad", "doc": "pennation angle at optimal fibre length α_opt", "check": _PENNATION})
    # tendon (docs/model.md §2.3; True: OpenSim's ignore_tendon_compliance, the fibre follows the path's geometry)
    rigid_tendon: bool = field(default=False, metadata={
        "unit": "", "doc": "rigid tendon: ℓ_M from the path (ℓ_MT − ℓ_T0 along it), the tendon force the fibre's",
        "check": _SWITCH})

    def __post_init__(self):
        for f in fields(self):
            if f.name == "name":
                if not isinstance(self.name, str):
                    raise ParameterError(f"parameter 'name' must be a string, got {self.name!r}")
                continue
            value = getattr(self, f.name)
            if f.name in SWITCH_FIELDS:
                if not isinstance(value, bool) and not _is_bool(value):
                    raise ParameterError(f"parameter '{f.name}' must be true or false, got {value!r}")
                object.__setattr__(self, f.name, bool(value))
                continue
            if not is_number(value):
                raise ParameterError(f"parameter '{f.name}' must be a number, got {value!r}")
            value = to_float(value)
            object.__setattr__(self, f.name, value)
            if not _satisfies(self, f.name, value, f.metadata["check"]):
                raise ParameterError(f"parameter '{f.name}' must be {f.metadata['check']}, got {value!r}")
        if self.f_max > MAX_F_MAX:
            raise ParameterError(f"parameter 'f_max' must be at most {MAX_F_MAX:g} N, got {self.f_max!r}")
        self._check_tendon_shape()
        if not math.isfinite(self.pe_coefficient):
            raise ParameterError("parameters 'f_max', 'l_opt', 'pe_slack' and 'pe_max_length' give an infinite "
                                 f"PE coefficient F_max/((λ_P,max − λ_P0) ℓ_opt)² (f_max = {self.f_max!r} N, "
                                 f"l_opt = {self.l_opt!r} m)")

    def _check_tendon_shape(self):
        """A tendon shape σ (§2.3) must exist in the bracket of `se_shape`."""
        if not se_shape_exists(self.se_toe_strain, self.se_toe_force, self.se_stiffness):
            ratio = self.se_stiffness * self.se_toe_strain / self.se_toe_force
            lo, hi = se_shape_ratio_limits()
            raise ParameterError(
                f"no tendon shape σ in [{SE_SHAPE_BRACKET[0]:g}, {SE_SHAPE_BRACKET[1]:g}] exists for "
                f"se_stiffness * se_toe_strain / se_toe_force = {self.se_stiffness!r} * {self.se_toe_strain!r} / "
                f"{self.se_toe_force!r} = {ratio:.6g}; the parameters 'se_stiffness', 'se_toe_strain' and "
                f"'se_toe_force' must make it lie between {lo:.6g} and {hi:.6g}")

    # ---- derived quantities, computed, never typed in -------------------------------------
    @cached_property
    def se_shape(self) -> float:
        """SE shape σ (§2.3)."""
        return se_shape(self.se_toe_strain, self.se_toe_force, self.se_stiffness)

    @property
    def gamma(self) -> float:
        """Gear ratio γ = 2h/s (§5.4)."""
        return gear_ratio(self.reach, self.sarcomere)

    @cached_property
    def q_hat(self) -> tuple:
        """DM isometric maximum Q̂ (§7.5)."""
        return dm_isometric_maximum(self.f1, self.g1, self.g2, self.g3)

    @property
    def delta(self) -> float:
        """Force scaling δ = Q̂1/F_max in 1/N (§5.5), for the DM-based models."""
        return self.q_hat[1] / self.f_max

    @property
    def huxley_q1_max(self) -> float:
        """Isometric first moment of the full Huxley model, f1/(2(f1+g1)) (§5.5)."""
        return huxley_isometric_q1(self.f1, self.g1)

    @property
    def pennation_height(self) -> float:
        """Constant fibre-bundle thickness h = ℓ_opt sin α_opt in m (fixed-width pennation model)."""
        return pennation_height(self.l_opt, self.pennation)

    @property
    def l_mt0(self) -> float:
        """MTU length at φ = 0 (§2.4)."""
        return mtu_rest_length(self.se_slack, self.l_m0)

    @property
    def pe_coefficient(self) -> float:
        """k_P0 = F_max/((λ_P,max − λ_P0) ℓ_opt)² in N/m² (§2.2)."""
        return pe_coefficient(self.f_max, self.l_opt, self.pe_slack, self.pe_max_length)

    def replace(self, **changes) -> "MuscleParameters":
        """A copy with some fields changed, each in its field's unit (validated again).

        Raises
        ------
        ParameterError
            If a name is not a field, or a new value fails its check.
        """
        _refuse_moved(changes)
        unknown = set(changes) - {f.name for f in fields(self)}
        if unknown:
            raise ParameterError(f"unknown parameter '{sorted(unknown)[0]}'; known: {', '.join(parameter_names())}")
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def to_toml(self, path=None, extra: dict | None = None, settings=None) -> str:
        """TOML text of all fields in a ``[parameters]`` table (SI units, as the fields), plus optional extra tables.

        A value equal to its preset's carries that preset's source as a comment (``f_max = 4779.0  # Table S1 …``).

        Parameters
        ----------
        path : str or path-like, optional
            If given, the text is also written to this file.
        extra : dict of str to dict, optional
            Further tables to write after ``[parameters]``.
        settings : NumericalSettings, optional
            Numerical settings to keep with the parameters, as a ``[settings]`` table (`load_settings` reads it).

        Returns
        -------
        str
            The TOML text; `load_parameters` reads it back.
        """
        sources = {name: value_source(self, name) for name in self.to_dict() if name != "name"}
        comments = {"parameters": {k: v for k, v in sources.items() if v}}
        tables = {"parameters": self.to_dict()}
        if settings is not None:
            from .settings import DEFAULT_SETTINGS, SOURCES

            tables["settings"] = settings.to_dict()
            comments["settings"] = {k: SOURCES[k] for k, v in tables["settings"].items()
                                    if v == getattr(DEFAULT_SETTINGS, k)}
        text = _dump_toml({**tables, **(extra or {})}, comments)
        if path is not None:
            from .files import atomic_write

            atomic_write(path, text)
        return text


def _refuse_moved(names):
    """A one-sentence ParameterError if ``names`` holds a former field that moved out of `MuscleParameters`."""
    for name in names:
        if name in MOVED_FIELDS:
            raise ParameterError(f"'{name}' is no longer a MuscleParameters field; it moved to {MOVED_FIELDS[name]}")


_generated_init = MuscleParameters.__init__


def _init(self, *args, **kwargs):
    _refuse_moved(kwargs)
    _generated_init(self, *args, **kwargs)


_init.__doc__, _init.__signature__ = _generated_init.__doc__, inspect.signature(_generated_init)
MuscleParameters.__init__ = _init


def _is_bool(value):
    return type(value).__module__ == "numpy" and type(value).__name__ in ("bool_", "bool")  # a NumPy bool


def _satisfies(params, name, v, check):
    return math.isfinite(v) and bool(check.test(v, params))


def parameter_names():
    return [f.name for f in fields(MuscleParameters)]


def parameter_units():
    return {f.name: f.metadata["unit"] for f in fields(MuscleParameters)}


# ---- TOML ---------------------------------------------------------------------------------------

def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v) if not isinstance(v, float) or math.isfinite(v) else ("nan" if v != v else ("inf" if v > 0 else "-inf"))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {v!r} to TOML")


def _dump_toml(tables: dict, comments: dict | None = None) -> str:
    """TOML text of ``tables`` ({table: {key: value}}); ``comments`` ({table: {key: text}}) follow their values."""
    lines = []
    for table, content in tables.items():
        notes = (comments or {}).get(table, {})
        lines.append(f"[{table}]")
        for k, v in content.items():
            note = " ".join(str(notes[k]).split()) if k in notes else ""
            lines.append(f"{k} = {_toml_value(v)}" + (f"  # {note}" if note else ""))
        lines.append("")
    return "\n".join(lines)


def _read_toml(path):
    try:
        import tomllib
    except ImportError:  # Python 3.10
        import tomli as tomllib
    path = Path(path)
    try:
        return tomllib.loads(read_text(path))
    except FileNotFoundError:
        raise ParameterError(f"parameter file '{path}' does not exist") from None
    except IsADirectoryError:
        raise ParameterError(f"parameter file '{path}' is a folder; expected a TOML file") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError(f"parameter file '{path}' is not valid TOML: {exc}") from None


def load_muscles(path) -> dict:
    """Every muscle of a multi-muscle parameter file (``[muscles.NAME]`` tables, as ``cafaxc opensim import``
    writes): {name: MuscleParameters}, in file order. A sub-table ``[muscles.NAME.opensim]`` (provenance) is skipped."""
    data = _read_toml(path)
    muscles = data.get("muscles")
    if not isinstance(muscles, dict) or not muscles:
        raise ParameterError(f"parameter file '{path}' has no [muscles.NAME] tables")
    return {name: _parameters_from_table(path, {k: v for k, v in table.items() if not isinstance(v, dict)},
                                         f" (muscle '{name}')") for name, table in muscles.items()}


def load_parameters(path, muscle=None) -> MuscleParameters:
    """Read a parameter file (TOML).

    The file holds a ``[parameters]`` table with every field (SI units, as `MuscleParameters`), or
    ``base = "PRESET"`` plus the fields that differ from that preset.

    Parameters
    ----------
    path : str or path-like
        The TOML file.
    muscle : str, optional
        For a multi-muscle file (``[muscles.NAME]`` tables, as ``cafaxc opensim import`` writes): the muscle to
        read; needed unless the file holds exactly one (`load_muscles` reads all of them).

    Returns
    -------
    MuscleParameters

    Raises
    ------
    ParameterError
        If the file is missing or not valid TOML, or a field is unknown, missing or invalid (the message names
        the file and the field).
    """
    data = _read_toml(path)
    if "muscles" in data and "parameters" not in data:
        muscles = load_muscles(path)
        if muscle is None and len(muscles) == 1:
            return next(iter(muscles.values()))
        if muscle not in muscles:
            raise ParameterError(f"parameter file '{path}' holds muscles {', '.join(muscles)}; "
                                 f"pass muscle= one of them, got {muscle!r}")
        return muscles[muscle]
    table = data.get("parameters")
    if not isinstance(table, dict):
        raise ParameterError(f"parameter file '{path}' needs a [parameters] table")
    return _parameters_from_table(path, dict(table))


class MovedFieldWarning(UserWarning):
    """A parameter file holds a former `MuscleParameters` field (``u_min``, ``huxley_bins``, ``huxley_range``,
    ``angle``)."""


def _parameters_from_table(path, table, where=""):
    base = table.pop("base", None)
    moved = [name for name in table if name in MOVED_FIELDS and name != "angle"]
    if moved:
        for name in moved:
            del table[name]
        warnings.warn(f"parameter file '{path}'{where}: {', '.join(repr(n) for n in moved)} are numerical settings, "
                      "not muscle parameters, and are ignored by load_parameters; read them with "
                      "cafaxc.load_settings(path) and pass settings= to simulate", MovedFieldWarning, stacklevel=3)
    if "angle" in table:
        warnings.warn(f"parameter file '{path}'{where}: 'angle' ({table.pop('angle')!r} deg) belongs to the "
                      "experiment, not the muscle, and is ignored; pass the joint angle to simulate (mtu=ANGLE, "
                      "--angle)", MovedFieldWarning, stacklevel=3)
    names = set(parameter_names())
    unknown = sorted(set(table) - names)
    if unknown:
        raise ParameterError(f"parameter file '{path}'{where}: unknown parameter '{unknown[0]}'")
    try:
        if base is not None:
            return preset(base).replace(**table)
        required = {f.name for f in fields(MuscleParameters) if f.default is dataclasses.MISSING}
        missing = sorted(required - set(table))
        if missing:
            raise ParameterError(
                f"parameter file '{path}'{where} lacks '{missing[0]}' (give every parameter, or base = \"PRESET\")"
            )
        return MuscleParameters(**table)
    except ParameterError as exc:
        raise ParameterError(f"parameter file '{path}'{where}: {exc}") from None


def load_settings(path, muscle=None):
    """The `NumericalSettings` of a parameter file (TOML).

    Read from a ``[settings]`` table (``u_min``, ``huxley_bins``, ``huxley_range``) or, in files written before
    these moved out of `MuscleParameters`, from those keys of the ``[parameters]`` table (or the
    ``[muscles.NAME]`` table of ``muscle``); a setting the file does not give takes its default.

    Parameters
    ----------
    path : str or path-like
        The TOML file.
    muscle : str, optional
        For a multi-muscle file: the muscle whose table holds the old keys.

    Returns
    -------
    NumericalSettings

    Raises
    ------
    ParameterError
        If the file is missing or not valid TOML, or a setting is unknown or invalid (the message names the file).
    """
    from .settings import NumericalSettings, setting_names

    data = _read_toml(path)
    table = data.get("settings")
    if table is None:
        old = data.get("parameters")
        if old is None and isinstance(data.get("muscles"), dict):
            tables = data["muscles"]
            old = tables.get(muscle) if muscle is not None else (next(iter(tables.values())) if len(tables) == 1
                                                                  else None)
        table = {k: v for k, v in (old or {}).items() if k in MOVED_FIELDS and k != "angle"}
    if not isinstance(table, dict):
        raise ParameterError(f"parameter file '{path}': [settings] must be a table")
    unknown = sorted(set(table) - set(setting_names()))
    if unknown:
        raise ParameterError(f"parameter file '{path}': unknown setting '{unknown[0]}'; known: "
                             f"{', '.join(setting_names())}")
    try:
        return NumericalSettings(**table)
    except ParameterError as exc:
        raise ParameterError(f"parameter file '{path}': {exc}") from None


def preset(name: str) -> MuscleParameters:
    """A named parameter set.

    Parameters
    ----------
    name : str or MuscleParameters
        ``"human-quadriceps"``, ``"mouse-edl"`` (the paper's sets) or a historical set (the keys of
        `cafaxc.PRESETS`); a `MuscleParameters` is returned as it is.

    Returns
    -------
    MuscleParameters

    Raises
    ------
    ParameterError
        If there is no preset of that name (the message lists the names).
    """
    if isinstance(name, MuscleParameters):
        return name
    try:
        return PRESETS[name]
    except (KeyError, TypeError):
        raise ParameterError(f"unknown preset {name!r}; choose one of: {', '.join(PRESETS)}") from None


# ---- the preset sets with the provenance of each value (docs/model.md §14; public names in cafaxc.presets) ----

MOUSE_LENGTH_SCALE = 0.014 / 0.09  # κ of §14.2: tendon slack, moment arm and ℓ_M0 scaled by ℓ_opt

HUMAN_QUADRICEPS = MuscleParameters(
    name="human-quadriceps",
    f_max=4779.0, l_opt=0.09, fl_width=0.56, v_max=6.0, hill_curvature=0.2, hill_asymptote=1.5,
    hill_slope_factor=2.0,
    pe_slack=1.0, pe_max_length=1.6,
    se_slack=0.205, se_toe_strain=0.10, se_toe_force=0.5, se_stiffness=31.0,
    moment_arm=0.042, l_m0=0.057,
    reach=12e-9, sarcomere=2.64e-6, mu=1.0 / 3.0, f1=140.0, g1=140.0, g2=1388.0, g3=78.0,
    tau_act=0.002, tau_deact=0.050, tau_fac=0.060, tau_def=0.020,
)

MOUSE_EDL = HUMAN_QUADRICEPS.replace(
    name="mouse-edl",
    f_max=0.0017, l_opt=0.014, v_max=10.0, hill_curvature=0.3,
    se_slack=0.205 * MOUSE_LENGTH_SCALE, moment_arm=0.042 * MOUSE_LENGTH_SCALE, l_m0=0.057 * MOUSE_LENGTH_SCALE,
    sarcomere=2.4e-6, mu=1.0, f1=287.0, g1=287.0, g2=2049.0, g3=161.0,
    tau_act=0.002, tau_deact=0.012, tau_fac=0.035, tau_def=0.060,
)

_OLD_SCALE = 0.014 / 0.093  # mouse set scaled from the initial-commit human ℓ_opt

PROVENANCE = {
    "human-quadriceps": {
        "f_max": "Table S1, lumped four heads", "l_opt": "paper (0.093 m in the initial commit)",
        "fl_width": "van Soest & Bobbert 1993", "v_max": "tuned to Westing et al. 1990",
        "hill_curvature": "Hill curvature", "hill_asymptote": "eccentric asymptote", "hill_slope_factor": "eccentric slope",
        "pe_slack": "Thelen 2003",
        "pe_max_length": "PE force = F_max at 1.6 l_opt", "se_slack": "van Soest et al. 1993",
        "se_toe_strain": "paper (0.097 in the initial commit)", "se_toe_force": "paper",
        "se_stiffness": "chosen against ultrasound (van der Zee & Kuo 2021)", "moment_arm": "paper",
        "l_m0": "sets the torque-angle position", "reach": "Newhard 2019; Finer 1994",
        "sarcomere": "Walker & Schrodt 1974", "mu": "mimics activation-dependent v_max of the Hill model",
        "f1": "rounded P1 fit 140.4957", "g1": "= f1 (fit constraint)", "g2": "rounded P1 fit 1387.972",
        "g3": "rounded P1 fit 78.2885", "tau_act": "calcium-based (60 ms force-based, Fig 5)",
        "tau_deact": "paper", "tau_fac": "hand-tuned on twitch and tetanus", "tau_def": "hand-tuned on twitch and tetanus",
        "pennation": "none: the paper's muscles are unpennated",
        "rigid_tendon": "compliant: the paper's series elastic element (§2.3)",
    },
    "mouse-edl": {
        "f_max": "text: ~6 fibres, 43 um, 390 kN/m2 (paper value; see docs/model.md §16 B10)",
        "l_opt": "Hakim et al. 2013", "v_max": "fast twitch (Wakeling et al. 2012)",
        "hill_curvature": "fast twitch (Wakeling et al. 2012)",
        "se_slack": "human value scaled by 0.014/0.09", "moment_arm": "human value scaled by 0.014/0.09",
        "l_m0": "human value scaled by 0.014/0.09",
        "sarcomere": "Goulding et al. 1997", "mu": "no activation-dependent rate scaling",
        "f1": "rounded P1 fit 286.5804", "g1": "= f1", "g2": "rounded P1 fit 2049.401", "g3": "rounded P1 fit 161.3576",
        "tau_act": "CaTrop data (40 ms force-based, Fig 4)", "tau_deact": "CaTrop data",
        "tau_fac": "tuned on force", "tau_def": "tuned on force",
    },
}

PRESETS = {
    "human-quadriceps": HUMAN_QUADRICEPS,
    "mouse-edl": MOUSE_EDL,
    # §14.4: sets embedded in the stored outputs of earlier code versions (regression only)
    "human-quadriceps-7140063": HUMAN_QUADRICEPS.replace(
        name="human-quadriceps-7140063", l_opt=0.093, se_toe_strain=0.097, pe_slack=1.2,
        f1=140.4957, g1=140.4957, g2=1387.972, g3=78.2885,
    ),
    "human-quadriceps-a6d888d": HUMAN_QUADRICEPS.replace(
        name="human-quadriceps-a6d888d", v_max=7.0, f1=170.0, g1=170.0, pe_slack=1.2, tau_deact=0.060,
    ),
    "human-quadriceps-f2f35e3": HUMAN_QUADRICEPS.replace(
        name="human-quadriceps-f2f35e3", v_max=7.0, f1=168.267, g1=168.267, g2=1498.605, g3=107.872,
        pe_slack=1.2, tau_deact=0.060,
    ),
    "mouse-edl-7140063": MOUSE_EDL.replace(
        name="mouse-edl-7140063", se_slack=0.205 * _OLD_SCALE, moment_arm=0.042 * _OLD_SCALE,
        l_m0=0.057 * _OLD_SCALE, se_toe_strain=0.097, f1=286.5804, g1=286.5804, g2=2049.401, g3=161.3576,
    ),
}
for _name in PRESETS:
    if _name not in PROVENANCE:
        PROVENANCE[_name] = {"*": "docs/model.md §14.4: parameters embedded in the stored outputs of that code version"}

_DERIVED_FROM = {"mouse-edl": "human-quadriceps"}  # a set made by replacing some values of another


def value_source(params, field):
    """Where the value of ``field`` in ``params`` comes from, if ``params`` holds that preset's value; else None.

    ``params`` is matched to a preset by its name; a value that differs from the preset's (a fitted or edited
    set) has no recorded source. Values a derived preset shares with its base carry the base's source.
    """
    name = getattr(params, "name", None)
    while name in PRESETS:
        if getattr(PRESETS[name], field) != getattr(params, field):
            return None
        sources = PROVENANCE.get(name, {})
        if field in sources:
            return sources[field]
        if name not in _DERIVED_FROM:
            return sources.get("*")
        name = _DERIVED_FROM[name]
    return None

