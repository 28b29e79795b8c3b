"""SciPy's Runge–Kutta solvers (DOP853) on the same (plain-Python) right-hand sides: an independent cross-check.

Also the engine for excitations given as arbitrary Python callables (`FunctionOfTime`).
"""
import numpy as np
from scipy.integrate import DOP853, RK45

from ..models.layout import SWITCH_WIDTH
from .compiled import system_for
from .dopri import _relaxation_step
from .status import IntegrationError

_METHODS = {"DOP853": DOP853, "RK45": RK45}


def run_scipy(setup, method="DOP853", rtol=1e-10, atol=1e-12, max_step=np.inf, function=None):
    """Integrate an `EngineInput` piecewise between input discontinuities with SciPy's ``method``; returns a Result.

    Steps are taken one at a time so that each step is capped like the compiled engine's (the relaxation cap of
    `cafaxc.engines.dopri`): activation, calcium and facilitation do not overshoot their targets.
    """
    if method not in _METHODS:
        raise ValueError(f"SciPy method {method!r} is not one of {', '.join(_METHODS)} (explicit Runge–Kutta pairs).")
    system = system_for(setup.model, setup.segment)
    p, inp = setup.p, setup.inputs
    n = setup.x0.size
    x = setup.x0.copy()
    t_out = setup.t_out
    x_out = np.full((t_out.size, n), np.nan)
    segments = setup.segments
    if function is not None:  # restart at the callable's own discontinuities too
        inside = (float(t) for t in function.discontinuities if segments[0] < t < segments[-1])
        segments = np.array(sorted({*segments, *inside}))
    x_out[t_out <= segments[0]] = x
    evaluations = 0
    for t_lo, t_hi in zip(segments[:-1], segments[1:]):
        t_left = np.nextafter(t_hi, t_lo)  # the callable is read as its left limit at the end of a segment

        def f(t, y, t_lo=t_lo, t_left=t_left):
            out = np.empty(n)
            # a callable excitation replaces the polynomial input by its value at t (a one-piece constant)
            local = inp if function is None else inp._replace(
                u_breaks=np.zeros(1), u_coefficients=np.array([[function(min(t, t_left)), 0.0, 0.0, 0.0]]))
            system(t, t_lo, y, p, local, out)
            return out
        rows = np.flatnonzero((t_out > t_lo) & (t_out <= t_hi))
        x, used = _integrate_segment(_METHODS[method](f, t_lo, x, t_hi, rtol=rtol, atol=atol), setup, max_step,
                                     t_out, rows, x_out, method)
        evaluations += used
    return setup.result(x_out, {"rhs_evaluations": int(evaluations), "engine": f"scipy-{method}"})


def _integrate_segment(solver, setup, max_step, t_out, rows, x_out, method):
    """Step ``solver`` to its end, landing exactly on every output time ``t_out[rows]``; (end state, evaluations).

    No output is interpolated: DOP853's dense output between the long steps it takes on stiff stretches (a Hill
    fibre at rest) was off by up to 40 % of the peak force at default tolerances.
    """
    relax = setup.model.relaxations
    blended = setup.p[SWITCH_WIDTH] > 0.0
    t_end = solver.t_bound
    for row in [*rows, None]:
        stop = t_end if row is None else t_out[row]
        if stop > solver.t:
            solver.t_bound, solver.status = stop, "running"
            while solver.status == "running":
                solver.max_step = min(max_step, _relaxation_step(solver.f, setup.p, relax, blended, -1))
                message = solver.step()
                if solver.status == "failed":
                    raise IntegrationError(f"SciPy {method} failed at t = {solver.t:.6g} s: {message}")
        if row is not None:
            x_out[row] = solver.y
    return solver.y.copy(), solver.nfev
