"""Models with parameters of their own (OpenSim's muscle classes): `MuscleClass`, the plug-in a `Model` carries.

A default model runs `cafaxc.MuscleParameters` packed by `cafaxc.models.layout.pack` and starts from the rest state
of docs/model.md §10. A model with ``muscle_class`` set runs its class's own frozen parameter type instead: the
class resolves the caller's parameters, packs them into a vector of its `cafaxc.models.layout.ClassLayout` (the
shared header, then its own slots: properties, precomputed curve coefficients), solves its own rest state and
names the time-constant slots of its first-order activation for the integrator's step cap. Everything else
(`cafaxc.simulate`, `simulate_batch`, `simulate_members`, the CasADi and SciPy engines) is shared; how a class plugs
in is described in docs/design.md §6.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ..parameters import ParameterError
from ..settings import DEFAULT_SETTINGS
from .options import ModelOptions


@dataclass(frozen=True)
class MuscleClass:
    """How a model with its own parameter type is resolved, packed and started.

    Attributes
    ----------
    parameter_type : type
        The frozen dataclass of the class's properties (SI units); it must have ``name``, ``f_max`` (N), ``l_opt``
        and ``se_slack`` (m), read by the shared input checks.
    pack : callable
        ``(params, options, settings) -> numpy.ndarray``, the flat vector of the class's layout.
    rest_state : callable
        ``(params, p, l_mt, v_mt, u, settings) -> list`` of initial state values at MTU length ``l_mt`` (m), MTU
        velocity ``v_mt`` (m/s) and excitation ``u`` (`start_excitation`: the resting one, or the first, where
        OpenSim starts its muscles in equilibrium).
    relaxation_slots : tuple of (str, (int, int))
        Per first-order activation state, the slots of ``p`` holding its shortest rising and falling time
        constants (s): the integrator caps its steps by them (`cafaxc.engines.dopri`).
    default : callable or None
        ``() -> params``: the parameter set used when a run names none (``params`` a string), or None.
    options : tuple of ModelOptions
        The model options the class honours (default: only ``ModelOptions()``); any other is refused.
    velocity_forces : callable or None
        ``register_jitable`` ``(x, p, l_mt, v_mt) -> (F_se, F_pe, F_ce)`` in N, for a class whose forces depend on
        the MTU velocity v_MT (m/s; a rigid tendon's fibre moves with the path): where ``uses_velocity(p)`` holds,
        `cafaxc.engines.problem.EngineInput.result` (and `simulate_batch`) tabulate the forces with it instead of
        the model's ``forces``.
    uses_velocity : callable or None
        ``p -> bool``: whether the packed parameter set needs ``velocity_forces``.
    compiled_rest : callable or None
        ``register_jitable`` ``(p, l_mt, v_mt, u, out)`` writing the initial state into ``out``: when set,
        `cafaxc.simulate` (and the batch entries' set-up) computes the rest state with its compiled form
        (`cafaxc.engines.compiled.rest_entry`) instead of ``rest_state`` in Python.
    closed_form : bool
        True if the class's excitation-driven state is the linear relaxation of the shared header's slots
        (docs/model.md §3.2: `cafaxc.models.stages.activation_segment`), exact over constant excitation.
    keep : tuple of callables
        ``register_jitable`` functions the compiled entries keep as functions of their own instead of inlining
        them at every call site (`cafaxc.engines.flatten`): a curve evaluated several times per right-hand side
        is compiled once.
    resting_excitation : callable or None
        ``(p, settings) -> float``: the excitation at which ``rest_state`` gives the class's rest, its activation
        at its resting value (the class's minimum activation, or u_min) and its fibre in equilibrium there: where
        `cafaxc.simulate` starts a run (``initial`` None or ``"rest"``, as every model starts, docs/model.md §10);
        ``initial="excitation"`` starts it from ``rest_state`` at the first excitation instead, as OpenSim starts
        its muscles (`cafaxc.opensim.run`). None: ``rest_state`` is the rest whatever the excitation, and the
        class has no start from the first excitation.
    contraction_implicit : callable or None
        ``register_jitable`` ``(a, l_state, l_mt, w, p, switch_width) -> (dℓ_M/dt m/s, residual)`` of a class with
        the states (a, ℓ_M): its compliant-tendon contraction with the normalised fibre velocity w = v_M/ℓ_opt (1/s)
        given, the residual (F_max) zero exactly where the right-hand side gives dℓ_M/dt = w ℓ_opt (with
        ``switch_width`` = 0; > 0, a number, rounds a kink of the force–velocity relation): the implicit form of
        the joint solve (`cafaxc.control.redundancy.class_dynamics`; not used for a rigid tendon). Never compiled
        by numba (the engines run the right-hand side).
    smooth_activation : callable or None
        ``(u, a, p, width) -> ȧ`` (1/s): the class's activation rate with its time-constant switch blended over
        ``width`` (units of activation, a number; 0 is the right-hand side's own), which the joint solve's
        collocation uses in both forms (CasADi only); None: the right-hand side's.
    moment_start_forces : callable or None
        For a class whose model has the cross-bridge moments (Q0, Q1, Q2) of the DM contraction on element curves of
        its own (``cafaxc_own``): ``register_jitable`` ``(l_m, l_mt, p) -> (f_L, F_PE N, F_T N, cos α)`` at fibre
        length ``l_m`` and MTU length ``l_mt`` (m), the terms of the joint solve's consistent first node
        (`cafaxc.control.redundancy.dynamics_of`); None: the class has no such joint-solve form.
    moment_contraction_implicit : callable or None
        With ``moment_start_forces``: ``(ρ, Q0, Q1, Q2, l_m, l_mt, v_mt, w, p) -> (dQ0, dQ1, dQ2, dℓ_M, residual)``,
        the DM contraction on the class's curves with the normalised fibre velocity w given
        (`cafaxc.models.stages.dm_contraction_implicit`'s form).
    hill_contraction_rounded : callable or None
        For a class whose model has the Hill-type contraction on element curves of its own (``hill_own``, states
        (a, ℓ_M)): ``(a, l_m, l_mt, w, p, clamp_width) -> (dℓ_M/dt m/s, residual)``, its force equilibrium with the
        normalised fibre velocity w given and the CE force's clamp at 0 rounded over ``clamp_width`` (F_max): the
        joint solve's implicit form and first node (`cafaxc.control.redundancy.dynamics_of`).
    trace_slots : tuple of int
        Slots of the class's vector that select code (not only values) in its equations, e.g. which family of
        curves is evaluated: a CasADi trace holds them as numbers, so one traced function serves the parameter
        sets that agree on them.
    """

    parameter_type: type
    pack: Callable
    rest_state: Callable
    relaxation_slots: tuple
    default: Callable = None
    options: tuple = (ModelOptions(),)
    velocity_forces: Callable = None
    uses_velocity: Callable = None
    compiled_rest: Callable = None
    closed_form: bool = False
    keep: tuple = ()
    resting_excitation: Callable = None
    contraction_implicit: Callable = None
    smooth_activation: Callable = None
    moment_start_forces: Callable = None
    moment_contraction_implicit: Callable = None
    hill_contraction_rounded: Callable = None
    trace_slots: tuple = ()

    def start_excitation(self, p, settings, initial, u_first):
        """The excitation ``u`` of `rest_state` for the start ``initial`` (None or ``"rest"``: the rest,
        ``"excitation"``: the first excitation ``u_first``); one sentence if the class has no such start."""
        if initial == "excitation":
            if self.resting_excitation is None:
                raise ParameterError(f"initial='excitation' is not a start of {self.parameter_type.__name__} models: "
                                     "they start at rest (docs/model.md §10); leave 'initial' None")
            return u_first
        return u_first if self.resting_excitation is None else float(self.resting_excitation(p, settings))

    def needs_velocity(self, p):
        """True if the forces of the packed vector ``p`` depend on the MTU velocity (``velocity_forces``)."""
        return self.velocity_forces is not None and bool(self.uses_velocity(p))

    @property
    def slots(self):
        """``relaxation_slots`` as a dict (state name -> (τ-rise slot, τ-fall slot))."""
        return dict(self.relaxation_slots)

    def resolve(self, params):
        """``params`` if it is of `parameter_type`; the class default for a string naming none; else one sentence."""
        if isinstance(params, self.parameter_type):
            return params
        if isinstance(params, str) and self.default is not None and params in ("", "default"):
            return self.default()
        raise ParameterError(f"this model runs {self.parameter_type.__name__} parameter sets (its own class), got "
                             f"{params!r}; build one with {self.parameter_type.__name__}(...) or import it from an "
                             "OpenSim model (cafaxc.opensim.import_model)")

    def packed(self, params, options, settings=DEFAULT_SETTINGS):
        """The checked flat vector: options outside `options` are refused before any work."""
        if options not in self.options:
            raise ParameterError(f"model options {options!r} are not supported by {self.parameter_type.__name__} "
                                 f"models; supported: {', '.join(map(repr, self.options))}")
        return self.pack(params, options, settings)
