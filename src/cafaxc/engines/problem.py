"""What an engine integrates: `EngineInput`, resolved and validated by `cafaxc.simulation.prepare`."""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..equations.segment import segment_mtu_length
from ..result import Result
from .kernel_io import KernelInputs
from .status import IntegrationError, describe


@dataclass(frozen=True, eq=False)
class EngineInput:
    """Everything an engine needs for one run, already validated (build it with `cafaxc.simulation.prepare`).

    Attributes
    ----------
    model : cafaxc.models.Model
        The stage composition to integrate.
    params : cafaxc.MuscleParameters
        The parameter set (SI units).
    options : cafaxc.ModelOptions
        The model switches.
    p : numpy.ndarray
        Flat parameter vector of `cafaxc.models.layout` seen by compiled code.
    x0 : numpy.ndarray
        Initial state, in the order of ``state_names``.
    t_out : numpy.ndarray
        Output times (s), non-decreasing, ``t_out[-1]`` the end of the run.
    segments : numpy.ndarray
        Integration segment boundaries (s): 0, every input discontinuity and excitation kink, the end.
    smooth : numpy.ndarray of bool
        Per boundary in ``segments``: True where the right-hand side is continuous across it (an excitation kink),
        so the integrator ends a step there without restarting.
    inputs : cafaxc.engines.kernel_io.KernelInputs
        The excitation's and the MTU path's pieces and the segment vector, as compiled code reads them.
    excitation : callable
        u(t) for tabulating ``Result.u``.
    mtu_length : callable
        ℓ_MT(t) in m of a prescribed path (unused with a moving segment).
    segment : bool
        The MTU is moved by a joint segment (two extra states: angle in rad and angular velocity in rad/s).
    state_names, state_units : tuple
        Names and units of the states (muscle states, then the segment's).
    settings : cafaxc.NumericalSettings
        The numerical settings (excitation floor, Huxley strain grid).
    """

    model: object
    params: object
    options: object
    p: np.ndarray
    x0: np.ndarray
    t_out: np.ndarray
    segments: np.ndarray
    smooth: np.ndarray
    inputs: KernelInputs
    excitation: object
    mtu_length: object
    segment: bool
    state_names: tuple
    state_units: tuple
    settings: object

    @property
    def t_end(self):
        """End of the run (s)."""
        return float(self.t_out[-1])

    def l_mt(self, x_out):
        """MTU length (m) at the output times, given the state table ``x_out`` (n_t × n_states)."""
        if self.segment:
            return segment_mtu_length(x_out[:, self.model.n_states], self.params.l_mt0, self.params.moment_arm)
        return self._tabulated[1].copy()

    @cached_property
    def _tabulated(self):
        """(u, prescribed ℓ_MT in m or None) at the output times, computed once per set-up (read-only)."""
        u = np.asarray(self.excitation(self.t_out), float)
        l_mt = None if self.segment else np.asarray(self.mtu_length(self.t_out), float)
        for a in (u, l_mt):
            if a is not None:
                a.flags.writeable = False
        return u, l_mt

    def failure(self, status, t, x):
        """The `IntegrationError` for status code ``status`` at time ``t`` (s) and state ``x``."""
        state = ", ".join(f"{n}={v:.6g}" for n, v in zip(self.state_names, x))
        return IntegrationError(f"integration of model '{self.model.name}' failed at t = {t:.6g} s "
                                f"({describe(status)}); state: {state}")

    def result(self, x_out, stats, extra=None, *, u=None, l_mt=None, forces=None):
        """A `Result` from the state table ``x_out`` at ``t_out`` and the solver statistics.

        ``u``, ``l_mt`` (at ``t_out``) and ``forces`` ((n_t, 3): F_se, F_pe, F_ce in N), when given, are this run's
        rows computed by the engine (`cafaxc.simulate`'s compiled entry) or with other runs'
        (`cafaxc.simulate_members`); they are the Result's arrays, not copied.
        """
        if l_mt is None:
            l_mt = self.l_mt(x_out)
        if forces is None:
            from .compiled import forces_entry  # only here: no import statement per call

            forces = forces_entry(self.model)(np.ascontiguousarray(x_out), self.p, l_mt)
        forces = self.velocity_forces(x_out, l_mt, forces)
        u = self._tabulated[0].copy() if u is None else u
        columns = x_out.T.copy()  # one copy: every state a contiguous row of it
        states = {n: columns[i] for i, n in enumerate(self.state_names)}
        extra = dict(extra or {})
        if self.model.rhs is not None and "v_ce" not in extra:
            extra["velocity"] = lambda: self.fibre_velocity(x_out)  # evaluated on demand (energetics)
        return Result(self.model.name, self.t_out.copy(), u, states, dict(zip(self.state_names, self.state_units)),
                      forces[:, 0], forces[:, 1], forces[:, 2], l_mt, stats, self.params, self.options, extra,
                      self.settings)

    def velocity_forces(self, x_out, l_mt, forces):
        """``forces``, or for a model whose forces need the MTU velocity (`Model.needs_velocity`: a rigid tendon) the
        table (n_t, 3) in N recomputed with v_MT at the output times (right limits at the path's breaks)."""
        if self.segment or not self.model.needs_velocity(self.p):
            return forces
        from .compiled import velocity_forces_entry

        v_mt = self.mtu_length.slope(self.t_out)
        return velocity_forces_entry(self.model)(np.ascontiguousarray(x_out), self.p, np.ascontiguousarray(l_mt),
                                                 np.ascontiguousarray(v_mt))

    def fibre_velocity(self, x_out):
        """dℓ_M/dt in m/s at the output times, from the model's right-hand side (right limits at input jumps)."""
        from .compiled import entries

        evaluate = entries(self.model, self.segment).evaluate
        k = self.model.n_states - 1
        return np.array([evaluate(float(t), np.ascontiguousarray(x), self.p, self.inputs)[k]
                         for t, x in zip(self.t_out, x_out)])
