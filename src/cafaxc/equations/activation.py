"""First-order activation, calcium and facilitation dynamics (docs/model.md §3)."""
from ..ops import register_jitable

from ..ops import exp, fmax, tanh, where


@register_jitable
def excitation_floor(u, u_min):
    """Excitation seen by the dynamics, max(u, u_min) (§3.1)."""
    return fmax(u, u_min)


@register_jitable
def first_order_time_constant(target, state, tau_rise, tau_fall, switch_width):
    """τ of §3.2/§3.3: τ_rise if target > state else τ_fall (strict inequality).

    With ``switch_width > 0`` the switch is the smooth blend τ_fall + (τ_rise − τ_fall)(1 + tanh(Δ/width))/2,
    Δ = target − state, for gradient-based optimal control. ``switch_width`` is a number (never a symbol), so
    the choice is an ordinary branch in every backend.
    """
    diff = target - state
    if switch_width > 0.0:
        return tau_fall + (tau_rise - tau_fall) * 0.5 * (1.0 + tanh(diff / switch_width))
    return where(diff > 0.0, tau_rise, tau_fall)


@register_jitable
def first_order_rate(target, state, tau_rise, tau_fall, switch_width):
    """d(state)/dt = (target − state)/τ with τ from `first_order_time_constant` (§3.2, §3.3)."""
    return (target - state) / first_order_time_constant(target, state, tau_rise, tau_fall, switch_width)


@register_jitable
def first_order_solution(target, state0, tau, elapsed):
    """State after ``elapsed`` s of d(state)/dt = (target − state)/τ from ``state0``, target and τ constant (§3.2).

    target + (state0 − target) e^(−elapsed/τ): exact while the target does not change (the state then moves
    monotonically towards it, so the τ branch chosen at the start holds throughout). ``state0`` is returned
    unchanged when it equals the target.
    """
    return target + (state0 - target) * exp(-elapsed / tau)
