"""The models as compositions of stages (docs/model.md §9): state names, right-hand side, forces, initial state.

Hill = activation + Hill contraction; DM = activation + DM contraction; CaFaXC = calcium + facilitation +
DM contraction; CaFaC = calcium + facilitation + Hill contraction; Huxley = activation + full
distribution (integrated by its own scheme, `cafaxc.engines.huxley`).
Right-hand sides map (x, p, u, ℓ_MT, v_MT) to a tuple of derivatives; the fibre length is always the last
muscle state.
"""
from dataclasses import dataclass
from typing import Callable

import numpy as np
from ..ops import is_set, register_jitable, where

from . import layout
from .layout import RIGID_TENDON, TAU_ACT, TAU_DEACT, TAU_DEF, TAU_FAC

from .stages import (
    activation_stage, dm_ce_force, dm_contraction, dm_tendon_force, facilitation_stage, fibre_length, hill_ce_force,
    hill_contraction_any, hill_rigid_forces, pe_force_newton, se_force_newton,
)


# Each stage's states as (name, unit); a model's state list is the concatenation of its stages' lists, and every
# index the compiled right-hand sides use below is looked up in that list, never typed by hand.
ACTIVATION = (("a", "-"),)
CALCIUM_FACILITATION = (("c", "-"), ("r", "-"))
HILL_CONTRACTION = (("l_ce", "m"),)
DM_CONTRACTION = (("Q0", "-"), ("Q1", "-"), ("Q2", "-"), ("l_ce", "m"))


def compose(*stages):
    """The state list of a model made of ``stages`` (each a tuple of (name, unit)), in order."""
    return tuple(state for stage in stages for state in stage)


def state_index(states, name):
    """Position of state ``name`` in a composed state list."""
    return [n for n, _ in states].index(name)


HILL_STATES = compose(ACTIVATION, HILL_CONTRACTION)
DM_STATES = compose(ACTIVATION, DM_CONTRACTION)
CAFAXC_STATES = compose(CALCIUM_FACILITATION, DM_CONTRACTION)
CAFAC_STATES = compose(CALCIUM_FACILITATION, HILL_CONTRACTION)

_ACTIVATION_STAGE_RHS = set()


def uses_activation_stage(rhs):
    """Declare (a decorator) that the right-hand side ``rhs`` gives its model's first activation state the
    derivative ``activation_stage(u, state, p)`` (docs/model.md §3.2); ``rhs`` is returned unchanged.

    Only then does the numba engine take that state in closed form over stretches of constant excitation
    (`Model.closed_form_activation`); any other right-hand side is integrated as written. The declaration belongs
    to the function, not to a `Model`, so a model copied with another right-hand side
    (``dataclasses.replace(model, rhs=...)``) does not inherit it.
    """
    _ACTIVATION_STAGE_RHS.add(rhs)
    return rhs


_HILL_A, _HILL_L = state_index(HILL_STATES, "a"), state_index(HILL_STATES, "l_ce")
_CAFAC_C, _CAFAC_R, _CAFAC_L = (state_index(CAFAC_STATES, n) for n in ("c", "r", "l_ce"))
_DM_A, _DM_Q0, _DM_Q1, _DM_Q2, _DM_L = (state_index(DM_STATES, n) for n in ("a", "Q0", "Q1", "Q2", "l_ce"))
_CX_C, _CX_R, _CX_Q0, _CX_Q1, _CX_Q2, _CX_L = (state_index(CAFAXC_STATES, n)
                                               for n in ("c", "r", "Q0", "Q1", "Q2", "l_ce"))


@uses_activation_stage
@register_jitable
def hill_rhs(x, p, u, l_mt, v_mt):
    a, l_m = x[_HILL_A], x[_HILL_L]
    return (activation_stage(u, a, p), hill_contraction_any(a, l_m, l_mt, v_mt, p))


@register_jitable
def _hill_type_forces(a, l_state, p, l_mt, v_mt):
    """(F_T, F_P, F_CE) in N of a Hill-type fibre driven by ``a``: of the tendon's strain, or on a rigid tendon the
    fibre's force at the path's velocity ``v_mt`` (`hill_rigid_forces`)."""
    l_m = fibre_length(l_state, l_mt, p)
    f_t, f_pe, f_ce = hill_rigid_forces(a, l_m, v_mt, p, 0.0)
    rigid = is_set(p[RIGID_TENDON])
    return (where(rigid, f_t, se_force_newton(l_mt, l_state, p)), where(rigid, f_pe, pe_force_newton(l_state, p)),
            where(rigid, f_ce, hill_ce_force(l_mt, l_state, p)))


@register_jitable
def hill_velocity_forces(x, p, l_mt, v_mt):
    """(F_T, F_P, F_CE) in N of the Hill-type model at the path's velocity ``v_mt`` (m/s; a rigid tendon's need it)."""
    return _hill_type_forces(x[_HILL_A], x[_HILL_L], p, l_mt, v_mt)


@register_jitable
def hill_forces(x, p, l_mt):
    """`hill_velocity_forces` with the path at rest (a rigid tendon's results are tabulated with its velocity)."""
    return hill_velocity_forces(x, p, l_mt, 0.0)


@uses_activation_stage
@register_jitable
def cafac_rhs(x, p, u, l_mt, v_mt):
    c, r, l_m = x[_CAFAC_C], x[_CAFAC_R], x[_CAFAC_L]
    return (activation_stage(u, c, p), facilitation_stage(c, r, p), hill_contraction_any(r, l_m, l_mt, v_mt, p))


@register_jitable
def cafac_velocity_forces(x, p, l_mt, v_mt):
    """(F_T, F_P, F_CE) in N of CaFaC at the path's velocity ``v_mt`` (m/s), as `hill_velocity_forces`."""
    return _hill_type_forces(x[_CAFAC_R], x[_CAFAC_L], p, l_mt, v_mt)


@register_jitable
def cafac_forces(x, p, l_mt):
    return cafac_velocity_forces(x, p, l_mt, 0.0)


@uses_activation_stage
@register_jitable
def dm_rhs(x, p, u, l_mt, v_mt):
    a, q0, q1, q2, l_m = x[_DM_A], x[_DM_Q0], x[_DM_Q1], x[_DM_Q2], x[_DM_L]
    dq0, dq1, dq2, dl = dm_contraction(a, q0, q1, q2, l_m, l_mt, v_mt, p)
    return (activation_stage(u, a, p), dq0, dq1, dq2, dl)


@register_jitable
def _dm_type_forces(l_state, q1, p, l_mt):
    """(F_T, F_P, F_CE) in N of a DM-type fibre (F_T the fibre's on a rigid tendon, `dm_tendon_force`)."""
    l_m = fibre_length(l_state, l_mt, p)
    return dm_tendon_force(l_mt, l_m, q1, p, 0.0), pe_force_newton(l_m, p), dm_ce_force(q1, p)


@register_jitable
def dm_forces(x, p, l_mt):
    return _dm_type_forces(x[_DM_L], x[_DM_Q1], p, l_mt)


@uses_activation_stage
@register_jitable
def cafaxc_rhs(x, p, u, l_mt, v_mt):
    c, r, q0, q1, q2, l_m = x[_CX_C], x[_CX_R], x[_CX_Q0], x[_CX_Q1], x[_CX_Q2], x[_CX_L]
    dq0, dq1, dq2, dl = dm_contraction(r, q0, q1, q2, l_m, l_mt, v_mt, p)
    return (activation_stage(u, c, p), facilitation_stage(c, r, p), dq0, dq1, dq2, dl)


@register_jitable
def cafaxc_forces(x, p, l_mt):
    return _dm_type_forces(x[_CX_L], x[_CX_Q1], p, l_mt)


def _dm_q1_max(params):
    return params.q_hat[1]


def _huxley_q1_max(params):
    return params.huxley_q1_max


# time-constant slots of each first-order relaxation state: activation/calcium (§3.2), facilitation (§3.3)
RELAXATION_SLOTS = {"a": (TAU_ACT, TAU_DEACT), "c": (TAU_ACT, TAU_DEACT), "r": (TAU_FAC, TAU_DEF)}


@dataclass(frozen=True)
class Model:
    """A muscle model: its states, compiled stage composition and initial state (docs/model.md §9, §10).

    Attributes
    ----------
    name : str
        Short name used by `simulate` (``"cafaxc"``, ...).
    description : str
        One line saying which stages it composes.
    state_names, state_units : tuple of str
        Names of the states in order, and their units (``"m"`` for the fibre length ``l_ce``, ``""`` for the
        dimensionless activation states and cross-bridge moments).
    rhs : callable or None
        Compiled right-hand side ``(x, p, u, l_mt, v_mt) -> derivatives`` (per second); None for the Huxley model.
    forces : callable
        ``(x, p, l_mt) -> (F_se, F_pe, F_ce)`` in N.
    q1_max : callable
        ``params -> Q1`` at the isometric maximum, dimensionless (docs/model.md §5.5).
    activation_states : tuple of str
        States driven by the excitation chain, set to u_min at rest.
    distribution : bool
        True for the full Huxley distribution, integrated bin by bin (docs/model.md §9.4).
    muscle_class : MuscleClass or None
        A model with parameters of its own (an OpenSim muscle class, docs/design.md §6): how its parameter set is
        resolved and packed, its rest state and its relaxation time constants. None: `MuscleParameters`, the
        flat vector of `cafaxc.models.layout` and the rest state of docs/model.md §10.
    velocity_forces : callable or None
        ``(x, p, l_mt, v_mt) -> (F_se, F_pe, F_ce)`` in N, for a model whose forces can depend on the MTU velocity
        (m/s): the Hill-type models on a rigid tendon (``rigid_tendon``), whose fibre force is the force–velocity
        relation's at the path's speed. Results are tabulated with it where `needs_velocity` holds. A muscle
        class's are its own (`MuscleClass.velocity_forces`).
    """

    name: str
    description: str
    state_names: tuple
    state_units: tuple
    rhs: Callable  # (x, p, u, l_mt, v_mt) -> tuple of derivatives; None for the Huxley distribution
    forces: Callable  # (x, p, l_mt) -> (F_se, F_pe, F_ce) in N; the Huxley moments share the DM layout
    q1_max: Callable  # params -> first moment at isometric maximum (§5.5)
    activation_states: tuple = ("a",)  # states driven by the excitation chain, set to u_min at rest
    distribution: bool = False  # integrated bin by bin (§9.4)
    muscle_class: object = None  # MuscleClass of a model with its own parameter type, or None
    velocity_forces: Callable = None  # (x, p, l_mt, v_mt) -> forces, where they depend on v_MT (rigid Hill tendon)

    @property
    def n_states(self):
        return len(self.state_names)

    @property
    def forces_with_velocity(self):
        """``(x, p, l_mt, v_mt) -> (F_se, F_pe, F_ce)`` in N, the forces at the MTU velocity (the class's own for a
        muscle class), or None if the model's forces never depend on it."""
        return self.velocity_forces if self.muscle_class is None else self.muscle_class.velocity_forces

    def needs_velocity(self, p):
        """True if the forces of the packed vector ``p`` depend on the MTU velocity (`forces_with_velocity`): a
        rigid tendon of a Hill-type model (p[RIGID_TENDON]), or the class's own test for a muscle class."""
        if self.muscle_class is not None:
            return self.muscle_class.needs_velocity(p)
        return self.velocity_forces is not None and bool(is_set(p[RIGID_TENDON]))

    @property
    def relaxations(self):
        """Rows (state index, τ-rise slot, τ-fall slot) of the first-order relaxation states (§3.2, §3.3)."""
        slots = RELAXATION_SLOTS if self.muscle_class is None else self.muscle_class.slots
        rows = [(self.state_names.index(n), *slots[n]) for n in self.activation_states]
        return np.array(rows, np.int64).reshape(len(rows), 3)

    @property
    def kept(self):
        """Functions the compiled entries keep as calls (`MuscleClass.keep`; none for the default models)."""
        return () if self.muscle_class is None else tuple(self.muscle_class.keep)

    @property
    def closed_form_activation(self):
        """True if the excitation-driven state is the linear relaxation of §3.2 (exact over constant excitation):
        the right-hand side is declared by `uses_activation_stage` (the built-ins) and, for a model with parameters
        of its own, its class's layout holds that relaxation's slots (`MuscleClass.closed_form`)."""
        return self.rhs in _ACTIVATION_STAGE_RHS and (self.muscle_class is None or self.muscle_class.closed_form)

    def resolve(self, params):
        """The parameter set this model runs: a preset name or `MuscleParameters` (or the class's own type)."""
        if self.muscle_class is None:
            from ..parameters import preset

            return preset(params)
        return self.muscle_class.resolve(params)

    def pack(self, params, options, settings):
        """Flat parameter vector of compiled code for a resolved parameter set (`cafaxc.models.layout`)."""
        if self.muscle_class is None:
            return layout.pack(params, options, self.q1_max(params), settings)
        return self.muscle_class.packed(params, options, settings)

    def rest_state(self, params, p, l_mt, settings, v_mt=0.0, u=0.0):
        """Initial state (list, units of ``state_units``) at MTU length ``l_mt`` (m), from the packed ``p``.

        Default models: at rest, §10 (fibre equilibrium with the passive and u_min active forces, exact cross-bridge
        state). A muscle class may also use the MTU velocity ``v_mt`` (m/s) and the excitation ``u`` at t = 0.
        """
        if self.muscle_class is not None:
            return self.muscle_class.rest_state(params, p, l_mt, v_mt, u, settings)
        from .initial import fibre_equilibrium
        from .stages import overlap

        l_m0 = fibre_equilibrium(params, l_mt, settings.u_min)
        f_l0 = float(overlap(l_m0, p))
        return self.initial_state(params, l_m0, f_l0, settings.u_min)

    def initial_state(self, params, l_m0, f_l0, u_min):
        """Rest state of docs/model.md §10 step 5: activation states at u_min, Q = u_min f_L0 Q̂ (exact, §16 B4), ℓ_M = ℓ_M0 (m)."""
        q_ss = [u_min * f_l0 * q for q in params.q_hat]
        values = {"Q0": q_ss[0], "Q1": q_ss[1], "Q2": q_ss[2], "l_ce": l_m0}
        if self.distribution:
            values.update(Q0=0.0, Q1=0.0, Q2=0.0)
        for name in self.activation_states:
            values[name] = u_min
        return [values[n] for n in self.state_names]


def _names(states):
    return tuple(n for n, _ in states)


def _units(states):
    return tuple(u for _, u in states)


HILL = Model("hill", "Hill-type: activation + Hill force-velocity contraction (§9.1)",
             _names(HILL_STATES), _units(HILL_STATES), hill_rhs, hill_forces, _dm_q1_max,
             velocity_forces=hill_velocity_forces)
DM = Model("dm", "distribution-moment cross-bridge model: activation + DM contraction (§9.2)",
           _names(DM_STATES), _units(DM_STATES), dm_rhs, dm_forces, _dm_q1_max)
CAFAXC = Model("cafaxc", "CaFaXC: calcium + facilitation + DM contraction (§9.3)",
               _names(CAFAXC_STATES), _units(CAFAXC_STATES), cafaxc_rhs, cafaxc_forces, _dm_q1_max,
               activation_states=_names(CALCIUM_FACILITATION))
CAFAC = Model("cafac", "CaFaC: calcium + facilitation + Hill contraction (stages compose)",
              _names(CAFAC_STATES), _units(CAFAC_STATES), cafac_rhs, cafac_forces, _dm_q1_max,
              activation_states=_names(CALCIUM_FACILITATION), velocity_forces=cafac_velocity_forces)
HUXLEY = Model("huxley", "full Huxley distribution with moving strain bins (§9.4); Q are its moments",
               _names(DM_STATES), _units(DM_STATES), None, dm_forces, _huxley_q1_max, distribution=True)

MODELS = {m.name: m for m in (HILL, DM, CAFAXC, CAFAC, HUXLEY)}


def register_model(model):
    """Add ``model`` to `MODELS` under its name (a model with parameters of its own, docs/design.md §6).

    Registering the same object again is a no-op; another model under a taken name is a `ValueError`.
    """
    known = MODELS.get(model.name)
    if known is not None and known is not model:
        raise ValueError(f"a different model is already registered as {model.name!r}")
    MODELS[model.name] = model
    return model


def get_model(name):
    """The model called ``name``.

    Parameters
    ----------
    name : str or Model
        One of ``"hill"``, ``"dm"``, ``"cafaxc"``, ``"cafac"``, ``"huxley"`` (the keys of `cafaxc.MODELS`); a
        `Model` is returned as it is.

    Returns
    -------
    Model

    Raises
    ------
    ParameterError
        If there is no model of that name (the message lists the names).
    """
    from ..parameters import ParameterError

    if isinstance(name, Model):
        return name
    try:
        return MODELS[name]
    except (KeyError, TypeError):
        raise ParameterError(f"unknown model {name!r}; choose one of: {', '.join(MODELS)}") from None
