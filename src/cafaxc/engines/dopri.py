"""Adaptive Dormand–Prince 5(4) with dense output, restarted at input discontinuities (docs/design.md §2).

Segment boundaries where the right-hand side stays continuous (an excitation kink: only u's slope jumps) end a
step without a restart: the last stage f(t, x) is the next step's first and the step size carries over.

Written as ``register_jitable`` helpers and `dopri5`, which `integrator` binds to a model's
``system(t, t_lo, x, p, inp, out)`` callback so that each model's compiled entry point inlines its own right-hand
side (and numba can cache it).
Arrays are copied element by element, never by slice assignment (``a[:] = b``) or array expressions: numba
compiles a slice assignment's shape check together with its error-message formatting, a large part of a cold
first call (measured: README, speed).
"""
import types

import numpy as np

from ..ops import borrowed, register_jitable
from ..equations.activation import first_order_solution
from ..models.layout import SWITCH_WIDTH
from .kernel_io import RunEnd
from .status import NOT_FINITE, OK, STEP_TOO_SMALL, TOO_MANY_STEPS

_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array([
    [0, 0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])
_E = np.array([-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
# Shampine's 4th-order dense output: y(t + θh) = y + h Σ_j K_j Σ_m P[j, m] θ^(m+1)
_P = np.array([
    [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0, 0, 0, 0],
    [0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423],
])


@register_jitable
def _dense_weight(theta, m):
    """Weight of stage ``m`` in the interpolant at θ (the fraction of the step): θ Σ_c P[m, c] θ^c."""
    return theta * (_P[m, 0] + theta * (_P[m, 1] + theta * (_P[m, 2] + theta * _P[m, 3])))


@register_jitable
def _dense_weights(theta):
    """The 7 stage weights of the interpolant at θ, shared by every state (a tuple: held in registers, where an
    array's elements would be stored and reloaded around every write of the output table, which may alias it)."""
    return (_dense_weight(theta, 0), _dense_weight(theta, 1), _dense_weight(theta, 2), _dense_weight(theta, 3),
            _dense_weight(theta, 4), _dense_weight(theta, 5), _dense_weight(theta, 6))


@register_jitable
def _error_norm(err, x, x_new, rtol, atol):
    s = 0.0
    for i in range(x.size):
        sc = atol + rtol * max(abs(x[i]), abs(x_new[i]))
        s += (err[i] / sc) ** 2
    return np.sqrt(s / x.size)


@register_jitable
def _initial_step(system, t, t_lo, x, f0, p, inp, rtol, atol, h_max, span):
    n = x.size
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        sc = atol + rtol * abs(x[i])
        d0 += (x[i] / sc) ** 2
        d1 += (f0[i] / sc) ** 2
    d0 = np.sqrt(d0 / n)
    d1 = np.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(min(h0, span), h_max)  # two-argument min/max throughout: numba compiles each arity apart (same fold)
    x1 = np.empty(n)
    for i in range(n):
        x1[i] = x[i] + h0 * f0[i]
    f1 = np.empty(n)
    system(t + h0, t_lo, x1, p, inp, f1)
    d2 = 0.0
    for i in range(n):
        sc = atol + rtol * abs(x[i])
        d2 += ((f1[i] - f0[i]) / sc) ** 2
    d2 = np.sqrt(d2 / n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.2
    return min(min(min(100 * h0, h1), span), h_max)


# First-order relaxation states ẏ = (target − y)/τ (activation, calcium, facilitation: bounded by their target).
# For h ≤ τ every stage of the tableau and the dense output stay between y and a constant target (the stage
# polynomials of y' = −(y − y∞)/τ are positive up to h/τ = 1.15 and the dense output up to 2.74; the node values
# alone up to the stability limit 3.31), so the engine caps the step at RELAX_STEP τ_min while the remaining gap
# |ẏ| τ_max exceeds RELAX_GAP, and at RELAX_STABLE τ_min (inside the stability interval, so round-off is not
# amplified) once the state has converged: a relaxation then overshoots its target by less than the gap.
RELAX_STEP = 1.0
RELAX_STABLE = 3.0
RELAX_GAP = 1e-14


@register_jitable
def _relaxation_step(f0, p, relax, blended, exact):
    """Step cap from the relaxation states ``relax`` (rows: state index, τ-rise slot, τ-fall slot in ``p``).

    The τ of the branch the state is on (rising if ẏ > 0) sets the resolving cap; the shorter τ the stable cap
    and, with the smooth τ switch (``blended``), both. State ``exact`` (an index, or −1) is taken from its closed
    form and cannot overshoot, so its resolving cap is never below its stable cap; the stable cap stays, because
    it also keeps the steps of a stiff contraction state inside DP5's stability interval once the activation has
    converged (without it a Hill fibre at rest creeps to its equilibrium with a global error above tolerance).
    """
    h = np.inf
    for r in range(relax.shape[0]):
        rate = f0[relax[r, 0]]
        tau_rise = p[relax[r, 1]]
        tau_fall = p[relax[r, 2]]
        tau_min = min(tau_rise, tau_fall)
        if abs(rate) * max(tau_rise, tau_fall) > RELAX_GAP:
            tau = tau_min if blended else (tau_rise if rate > 0.0 else tau_fall)
            cap = RELAX_STEP * tau
            if relax[r, 0] == exact:
                cap = max(cap, RELAX_STABLE * tau_min)
            h = min(h, cap)
        else:
            h = min(h, RELAX_STABLE * tau_min)
    return h


# A relaxation state whose target is another state (facilitation r → calcium c) switches τ where the two cross: its
# rate passes through zero with a jump of its slope, a kink DP5's error estimate does not see (a twitch's r was off
# by 60 rtol past its peak). Where the driving state is exact, a step across such a crossing is redone ending at
# the crossing (estimated linearly from the gap target − state = rate·τ, which is smooth there), at most
# SWITCH_TRIES times, unless it lies within SWITCH_MARGIN of an end of the step (a kink there costs ~(margin h)³).
SWITCH_TRIES = 3
SWITCH_MARGIN = 0.01


@register_jitable
def _switch_fraction(k, p, relax, exact):
    """Fraction of the step at which the first relaxation state other than ``exact`` crosses its target, or 1.

    The gap target − state is rate × τ of the branch (``relax`` rows: state, τ-rise slot, τ-fall slot); it is
    interpolated linearly between the start (``k[0]``) and the end (``k[6]``) of the step.
    """
    theta = 1.0
    for r in range(relax.shape[0]):
        i = relax[r, 0]
        if i != exact:
            a0 = k[0, i]
            a1 = k[6, i]
            if (a0 > 0.0 and a1 < 0.0) or (a0 < 0.0 and a1 > 0.0):
                g0 = a0 * (p[relax[r, 1]] if a0 > 0.0 else p[relax[r, 2]])
                g1 = a1 * (p[relax[r, 1]] if a1 > 0.0 else p[relax[r, 2]])
                theta = min(theta, g0 / (g0 - g1))
    return theta


# The integrator's model-specific parts, read by `dopri5` as globals and bound per model by `integrator`:
system = relax = driven = finish = None


def integrator(system, relax, driven, finish, name):
    """`dopri5` bound to one model: ``system(t, t_lo, x, p, inp, out)`` (its derivative, a ``register_jitable``
    function), ``relax`` (the relaxation states capped by RELAX_STEP), ``driven`` and ``finish(x_out, p, out)``.

    Returns a plain-Python function named ``name`` on `dopri5`'s code that reads these as globals. numba compiles it
    as an entry point of its own (`cafaxc.engines.compiled` caches the single run's ``simulate`` so: the integrator
    is then not also a separately compiled, optimised and machine-coded function linked into a wrapper, which
    lengthens a cold first call: README, speed) or, once registered, as the callee of the batch loops.
    """
    scope = dict(dopri5.__globals__, system=system, relax=relax, driven=driven, finish=finish)
    bound = types.FunctionType(dopri5.__code__, scope, name)
    bound.__qualname__, bound.__doc__ = name, dopri5.__doc__
    return bound


def dopri5(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
    """Integrate over consecutive ``segments``, writing states at ``t_out`` into ``x_out`` (bound by `integrator`).

    No step crosses a boundary. At a boundary ``segments[i]`` with ``smooth[i]`` false (an input jump) the
    integration restarts (new derivative, new initial step); with ``smooth[i]`` true the right-hand side is
    continuous there, so the last stage's derivative is reused and the step size the controller proposed before
    the step was shortened to end at the boundary carries over. ``smooth[0]`` is ignored (always a start).
    Returns a `RunEnd` (status OK or the failure code, the time and the state where it stopped); on success
    ``finish(x_out, p, out)`` runs first (an entry's own output work, such as the forces table, into ``out``).
    ``stats`` receives [accepted steps, rejected steps, rhs evaluations]; ``relax`` lists the first-order
    relaxation states whose steps are capped (see RELAX_STEP).

    ``driven(t_lo, t_hi, x, p, inp)`` returns (index, target, τ) of a state that relaxes to a constant target over
    the whole segment [t_lo, t_hi] (the excitation-driven activation under a constant excitation), or index −1.
    That state is then exact, never integrated: its stage values, its final value and its dense output are
    `first_order_solution` from its value at t_lo (its stage derivatives come from the system at those values),
    its error estimate is zero and its resolving cap is relaxed (`_relaxation_step`); a step in which another
    relaxation state crosses its target ends at the crossing (`SWITCH_TRIES`).
    """
    n = x0.size
    # One owned buffer: row 0 the state, rows 1–7 the stages, row 8 a stage's state. The state is returned as x_own,
    # a view that holds the buffer, so the buffer lives until dopri5 returns; x, k and xs are borrowed from it (see
    # `cafaxc.ops.borrowed`; p is borrowed from the caller). Never borrow from an array of its own without a later
    # use: numba frees an array right after its last use, and a borrowed view of it then reads freed memory.
    work = np.empty((9, n))
    x_own = work[0]
    x, k, xs, p = borrowed(x_own), borrowed(work[1:8]), borrowed(work[8]), borrowed(p)
    for i in range(n):
        x[i] = x0[i]
    x_new = np.empty(n)
    err = np.empty(n)
    n_out = t_out.size
    j = 0
    while j < n_out and t_out[j] <= segments[0]:
        for i in range(n):
            x_out[j, i] = x[i]
        j += 1
    steps = 0
    h = 0.0
    for seg in range(segments.size - 1):
        t = segments[seg]
        t_lo = t
        t_hi = segments[seg + 1]
        d, d_target, d_tau = driven(t_lo, t_hi, x, p, inp)
        d0 = x[d] if d >= 0 else 0.0  # the exact state's value at t_lo
        d_ts, d_value = -np.inf, d0  # the last time its closed form was evaluated at, and its value there
        if seg == 0 or not smooth[seg]:
            system(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            h = _initial_step(system, t, t_lo, x, k[0], p, inp, rtol, atol, h_max, t_hi - t)
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            h = min(h, _relaxation_step(k[0], p, relax, p[SWITCH_WIDTH] > 0.0, d))
            h_free = h  # the step before it is shortened to end at t_hi
            if t + h >= t_hi or t + 1.01 * h >= t_hi:
                h = t_hi - t
                last = True
            if h < 1e-14 * max(1.0, abs(t)):
                return RunEnd(STEP_TOO_SMALL, t, x_own)
            for s in range(1, 7):
                for i in range(n):
                    acc = x[i]
                    for m in range(s):
                        acc += h * _A[s, m] * k[m, i]
                    xs[i] = acc
                ts = t_hi if (last and _C[s] == 1.0) else t + _C[s] * h
                if d >= 0:
                    if ts != d_ts:  # stages 5 and 6 (and the step's end) share one time
                        d_ts = ts
                        d_value = first_order_solution(d_target, d0, d_tau, ts - t_lo)
                    xs[d] = d_value
                system(ts, t_lo, xs, p, inp, k[s])
            stats[2] += 6
            finite = True
            for i in range(n):
                acc = x[i]
                e = 0.0
                for m in range(7):
                    acc += h * _B[m] * k[m, i]
                    e += h * _E[m] * k[m, i]
                x_new[i] = acc
                err[i] = e
                if not np.isfinite(acc):
                    finite = False
            t_new = t_hi if last else t + h
            if d >= 0:
                x_new[d] = d_value if t_new == d_ts else first_order_solution(d_target, d0, d_tau, t_new - t_lo)
                err[d] = 0.0
            en = _error_norm(err, x, x_new, rtol, atol) if finite else np.inf
            if en <= 1.0 and d >= 0 and tries < SWITCH_TRIES:
                theta = _switch_fraction(k, p, relax, d)
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:  # redo the step ending at the crossing
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    q0, q1, q2, q3, q4, q5, q6 = _dense_weights((t_out[j] - t) / h)
                    for i in range(n):
                        if i != d:  # the exact state is its closed form (below), not the interpolant
                            acc = 0.0
                            acc += k[0, i] * q0
                            acc += k[1, i] * q1
                            acc += k[2, i] * q2
                            acc += k[3, i] * q3
                            acc += k[4, i] * q4
                            acc += k[5, i] * q5
                            acc += k[6, i] * q6
                            x_out[j, i] = x[i] + h * acc
                    if d >= 0:
                        x_out[j, d] = first_order_solution(d_target, d0, d_tau, t_out[j] - t_lo)
                    j += 1
                t = t_new
                for i in range(n):
                    x[i] = x_new[i]
                    k[0, i] = k[6, i]
                steps += 1
                stats[0] += 1
                fac = 5.0 if en == 0.0 else min(5.0, max(0.2, 0.9 * en ** -0.2))
                h = min(h * fac, h_max)
                if last:  # a smooth boundary goes on with the step the controller wanted before the cut
                    h = max(h, h_free)
            else:
                stats[1] += 1
                if not finite:
                    if h < 1e-12:
                        return RunEnd(NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max(0.2, 0.9 * en ** -0.25)
    finish(x_out, p, out)
    return RunEnd(OK, t, x_own)  # the owned array, never a borrowed one, leaves dopri5
