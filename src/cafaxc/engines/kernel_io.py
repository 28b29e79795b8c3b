"""What the compiled entries take and give back, as named tuples (numba types them natively: docs/design.md §8).

`KernelInputs` holds the inputs every system callback reads (`cafaxc.simulation.prepare` builds it), `RunTables`
the tables an entry fills after a successful run, `RunEnd` what the integrator returns, `BatchOutput` what the
batch entries return and `MarchEnd` what the Huxley march returns. Each is an ordinary tuple too (unpacking
still works), but the engines read them by field name.
"""
from typing import NamedTuple

import numpy as np


class KernelInputs(NamedTuple):
    """The piecewise inputs of one run, as compiled code reads them (`cafaxc.inputs.Piecewise` pieces)."""

    u_breaks: np.ndarray  # (n_u,) s: start time of each excitation piece
    u_coefficients: np.ndarray  # (n_u, 4): the cubic of each piece, c0 + s (c1 + s (c2 + s c3)), s in s
    mtu_breaks: np.ndarray  # (n_m,) s: start time of each MTU-length piece
    mtu_coefficients: np.ndarray  # (n_m, 4): the cubic of each piece, in m (a moving segment: one unused piece)
    segment: np.ndarray  # (3,): a moving segment's I (kg m²), m g d (N m), hanging angle (rad); zeros otherwise

    @classmethod
    def constant(cls, u, l_mt, v_mt=0.0):
        """Inputs constant in time from t = 0: excitation ``u``, MTU length ``l_mt`` (m) moving at ``v_mt`` (m/s)."""
        return cls(np.zeros(1), np.array([[float(u), 0.0, 0.0, 0.0]]), np.zeros(1),
                   np.array([[float(l_mt), float(v_mt), 0.0, 0.0]]), np.zeros(3))


class RunTables(NamedTuple):
    """The tables a run's entry fills after it succeeds (`cafaxc.engines.kernel_specs`, ``finish``)."""

    l_mt: np.ndarray  # (n_t,) m: the MTU length at the output times (filled for a moving segment, else given)
    forces: np.ndarray  # (n_t, 3) N: F_se, F_pe, F_ce at the output times


class RunEnd(NamedTuple):
    """How the integrator (`cafaxc.engines.dopri.dopri5`) stopped."""

    status: int  # `cafaxc.engines.status` code: OK (0) or the failure
    t: float  # s: the time it stopped at (the end of the run on success)
    x: np.ndarray  # the state there


class BatchOutput(NamedTuple):
    """What the batch entries return for m members (each member's states and forces go into the tables its caller
    passes: NaN rows where it failed)."""

    status: np.ndarray  # (m,) int: each member's `cafaxc.engines.status` code
    t_fail: np.ndarray  # (m,) s: where a failed member stopped
    stats: np.ndarray  # (m, 3) int: accepted steps, rejected steps, right-hand side evaluations


class MarchEnd(NamedTuple):
    """How the Huxley march (`cafaxc.engines.huxley.huxley_integrate`) stopped."""

    status: int  # `cafaxc.engines.status` code: OK (0) or the failure
    t: float  # s: the time it stopped at
    steps: int  # fixed steps taken
