"""Full Huxley distribution with moving strain bins (docs/model.md §9.4): a fixed-step scheme along characteristics.

Adaptive control collapses when bins cross the rate discontinuities at ξ = 0 and ξ = 1 (docs/design.md §2), so
each step (length h) updates every active bin exactly for frozen rates: the bin's path ξ(t) is linear over the
step, split at its crossings of 0 and 1; on each piece ṅ = S − k n is solved in closed form with the rates at
the piece's midpoint (the exponent ∫k dt is then exact, since k is linear in ξ on each piece). The fibre
length then follows from the force equilibrium F_T − F_P − F_CE = r₀ (r₀ its initial value, which the
reference's derivative form §8 conserves), solved by Newton with the compatibility denominator
k_T + k_P + k_CE; a predictor–corrector pass makes the bin paths consistent with that length (2nd order).
"""
import math

import numpy as np
from ..ops import is_set, register_jitable

from ..equations.activation import excitation_floor, first_order_time_constant
from ..equations.crossbridge import attachment_rate, detachment_rate, rate_scale
from ..equations.energetics import huxley_bin_detachment
from ..equations.elements import pe_stiffness, se_stiffness
from ..models.layout import (
    F1, F_MAX, G1, G2, G3, GAMMA, L_OPT, MAXIMAL, MU, NO_TENDON, PE_MAX, PE_SLACK, Q1_MAX, SE_SHAPE, SE_SLACK,
    SE_STIFFNESS, SE_TOE_FORCE, SE_TOE_STRAIN, TAU_ACT, TAU_DEACT, U_MIN,
)
from ..equations.pennation import pennation_tan2
from ..models.stages import fibre_cosine, overlap, pe_force_newton, se_force_newton
from .kernel_specs import eval_piece
from .kernel_io import MarchEnd
from .kernels import SharedKernel
from .status import GRID_EXHAUSTED, NEWTON_FAILED, NOT_FINITE, OK

ACTIVE_LO, ACTIVE_HI, N_TINY = -1.0, 2.0, 1e-16  # §9.4 active bins


@register_jitable
def _update_bins(n, xi0, lo, hi, s_start, s_end, h, rho, fl, p):
    s = rate_scale(rho, p[MU])
    f1, g1, g2, g3 = s * p[F1], s * p[G1], s * p[G2], s * p[G3]
    move = s_end - s_start
    for i in range(lo, hi + 1):
        xa = xi0[i] + s_start
        c1 = 2.0
        c2 = 2.0
        if move != 0.0:
            tz = -xa / move
            to = (1.0 - xa) / move
            if 0.0 < tz < 1.0:
                c1 = tz
            if 0.0 < to < 1.0:
                if to < c1:
                    c2 = c1
                    c1 = to
                else:
                    c2 = to
        ni = n[i]
        th0 = 0.0
        for piece in range(3):
            th1 = c1 if piece == 0 else (c2 if piece == 1 else 1.0)
            if th1 > 1.0:
                th1 = 1.0
            if th1 > th0:
                xm = xa + move * 0.5 * (th0 + th1)
                fa = attachment_rate(xm, f1)
                k = fa + detachment_rate(xm, g1, g2, g3)
                src = rho * fl * fa
                dts = h * (th1 - th0)
                if k > 0.0:
                    nss = src / k
                    ni = nss + (ni - nss) * math.exp(-k * dts)
                else:
                    ni += src * dts
                th0 = th1
        n[i] = ni


@register_jitable
def _moments(n, xi0, lo, hi, shift, dxi):
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    for i in range(lo, hi + 1):
        xi = xi0[i] + shift
        q0 += n[i]
        q1 += xi * n[i]
        q2 += xi * xi * n[i]
    return q0 * dxi, q1 * dxi, q2 * dxi


@register_jitable
def _detachment_sums(n, xi0, lo, hi, shift, dxi, rho, p):
    """(cycling, forced) ∫ g(ξ) n dξ over the bins, split at ξ = 1, 1/s per bridge (n constant on each bin's cell)."""
    s = rate_scale(rho, p[MU])
    g1, g2, g3 = s * p[G1], s * p[G2], s * p[G3]
    cycling = 0.0
    forced = 0.0
    for i in range(lo, hi + 1):
        c, f = huxley_bin_detachment(xi0[i] + shift, dxi, n[i], g1, g2, g3)
        cycling += c
        forced += f
    return cycling, forced


@register_jitable
def _equilibrium_length(l_guess, q0, q1_guess, l_mt, r0, p):
    """ℓ_M with F_T − F_P − F_max Q1(ℓ)/Q1_max = r0, where Q1(ℓ) = Q1(ℓ_guess) + Q0 (ℓ − ℓ_guess)/(γ ℓ_opt)."""
    l = l_guess
    alpha = 1.0 / (p[GAMMA] * p[L_OPT])
    for _ in range(50):
        q1 = q1_guess + q0 * (l - l_guess) * alpha
        c = fibre_cosine(l, p)
        f_pe = pe_force_newton(l, p)
        f_ce = p[F_MAX] * q1 / p[Q1_MAX]
        g = se_force_newton(l_mt, l, p) - f_pe * c - f_ce * c - r0
        eps = (l_mt - l * c - p[SE_SLACK]) / p[SE_SLACK]
        # Newton needs dF_T/dℓ of se_force itself: 0 for a slack tendon (se_stiffness keeps the toe slope there,
        # §16 B3, which made the iteration crawl by k_CE/k_toe per step when the MTU shortens a resting muscle)
        k_t = 0.0 if eps <= 0.0 else p[F_MAX] * se_stiffness(eps, p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS],
                                                               p[SE_SHAPE]) / p[SE_SLACK]
        k_p = pe_stiffness(l, p[L_OPT], p[F_MAX], p[PE_SLACK], p[PE_MAX])
        # −dg/dℓ: k_T/cos α + (k_P + k_CE) cos α + (F_P + F_CE) cos α tan²α/ℓ (pennation stage; 0 without)
        tan2 = pennation_tan2(c)
        slope = k_t / c + k_p * c + p[F_MAX] * q0 * alpha / p[Q1_MAX] * c
        if tan2 > 0.0:
            slope += (f_pe + f_ce) * c * tan2 / l
        if g == 0.0:  # already in equilibrium; also where every element is slack (slope 0), where g/slope is 0/0
            return l, True
        if not slope > 0.0:  # slack tendon, slack PE, no attached bridges, yet a residual: no equilibrium here
            return l, False
        dl = g / slope
        l += dl
        if abs(dl) < 1e-15 + 1e-13 * abs(l):
            return l, True
    return l, False


@register_jitable
def _active_range(xi0, dxi, shift_a, shift_b, lo, hi, nbin):
    """Bins to update: those in −1 < ξ < 2 during the step plus the attached ones; (−1, −1) if the grid is exhausted."""
    lo_w = int(math.floor((ACTIVE_LO - max(shift_a, shift_b) - xi0[0]) / dxi))
    hi_w = int(math.ceil((ACTIVE_HI - min(shift_a, shift_b) - xi0[0]) / dxi))
    if lo_w < 0 or hi_w > nbin - 1:
        return -1, -1
    lo_w = min(max(lo_w, 0), nbin - 1)
    hi_w = min(max(hi_w, 0), nbin - 1)
    if hi >= lo:
        return min(lo, lo_w), max(hi, hi_w)
    return lo_w, hi_w


@register_jitable
def _nonzero_range(n, lo, hi):
    while lo <= hi and abs(n[lo]) <= N_TINY:
        lo += 1
    while hi >= lo and abs(n[hi]) <= N_TINY:
        hi -= 1
    return lo, hi


def huxley_integrate(a0, n, l_m0, xi0, dxi, t_out, segments, p, inp, h_max, x_out):
    """March the distribution; writes (a, Q0, Q1, Q2, ℓ_M, cycling, forced, v_M) at t_out into x_out; returns a
    `MarchEnd` (status, the time it stopped at, the steps taken).

    The last three columns are the g-pathway detachment fluxes below and beyond ξ = 1 (1/s per bridge,
    docs/energetics.md) and the fibre velocity (m/s) of the step ending at or after each output time.
    """
    nbin = n.size
    alpha = 1.0 / (p[GAMMA] * p[L_OPT])
    a = a0
    l = l_m0
    lo, hi = _nonzero_range(n, 0, nbin - 1)
    l_mt0, _ = eval_piece(inp.mtu_breaks, inp.mtu_coefficients, segments[0], segments[0])
    q0, q1, q2 = _moments(n, xi0, max(lo, 0), hi, 0.0, dxi)
    c0 = fibre_cosine(l, p)
    r0 = se_force_newton(l_mt0, l, p) - pe_force_newton(l, p) * c0 - p[F_MAX] * q1 / p[Q1_MAX] * c0
    # recorded step ends, interpolated to t_out
    j = 0
    n_out = t_out.size
    t_prev = segments[0]
    cyc0, forced0 = _detachment_sums(n, xi0, max(lo, 0), hi, 0.0, dxi, a, p)
    y_prev = np.array([a, q0, q1, q2, l, cyc0, forced0, 0.0])
    y = np.empty(8)
    while j < n_out and t_out[j] <= t_prev:
        x_out[j, :] = y_prev
        j += 1
    v_prev = 0.0
    steps = 0
    n_work = n.copy()
    for seg in range(segments.size - 1):
        t_lo = segments[seg]
        span = segments[seg + 1] - t_lo
        m = max(1, int(math.ceil(span / h_max - 1e-9)))
        h = span / m
        for step in range(m):
            t = t_lo + step * h
            t_mid = t + 0.5 * h
            t_end = t_lo + (step + 1) * h if step < m - 1 else segments[seg + 1]
            u, _ = eval_piece(inp.u_breaks, inp.u_coefficients, t_mid, t_lo)
            ubar = excitation_floor(u, p[U_MIN])
            tau = first_order_time_constant(ubar, a, p[TAU_ACT], p[TAU_DEACT], 0.0)  # exact update of §3.2
            if is_set(p[MAXIMAL]):
                a_half = a
                a_new = a
            else:
                a_half = ubar + (a - ubar) * math.exp(-0.5 * h / tau)
                a_new = ubar + (a - ubar) * math.exp(-h / tau)
            l_mt_end, _ = eval_piece(inp.mtu_breaks, inp.mtu_coefficients, t_end, t_lo)
            l_mt_start, _ = eval_piece(inp.mtu_breaks, inp.mtu_coefficients, t, t_lo)
            shift_a = (l - l_m0) * alpha
            if is_set(p[NO_TENDON]):
                passes = 1
                l_end = l + (l_mt_end - l_mt_start)
            else:
                passes = 2
                l_end = l + h * v_prev
            for it in range(passes):
                shift_b = (l_end - l_m0) * alpha
                lo_p, hi_p = _active_range(xi0, dxi, shift_a, shift_b, lo, hi, nbin)
                if lo_p < 0:
                    return MarchEnd(GRID_EXHAUSTED, t, steps)
                for i in range(lo_p, hi_p + 1):
                    n_work[i] = n[i]
                fl = overlap(0.5 * (l + l_end), p)
                _update_bins(n_work, xi0, lo_p, hi_p, shift_a, shift_b, h, a_half, fl, p)
                q0, q1, q2 = _moments(n_work, xi0, lo_p, hi_p, shift_b, dxi)
                if is_set(p[NO_TENDON]):
                    break
                l_new, ok = _equilibrium_length(l_end, q0, q1, l_mt_end, r0, p)
                if not ok or not math.isfinite(l_new):
                    return MarchEnd(NEWTON_FAILED, t, steps)
                # moments at the solved length: shift the distribution rigidly
                dq = (l_new - l_end) * alpha
                q2 = q2 + 2.0 * dq * q1 + dq * dq * q0
                q1 = q1 + dq * q0
                l_end = l_new
            for i in range(lo_p, hi_p + 1):
                n[i] = n_work[i]
            lo, hi = _nonzero_range(n, lo_p, hi_p)
            v_prev = (l_end - l) / h
            l = l_end
            a = a_new
            steps += 1
            y[0], y[1], y[2], y[3], y[4] = a, q0, q1, q2, l
            y[5], y[6] = _detachment_sums(n, xi0, lo_p, hi_p, (l - l_m0) * alpha, dxi, a, p)
            y[7] = v_prev
            if not (math.isfinite(q1) and math.isfinite(l)):
                return MarchEnd(NOT_FINITE, t_end, steps)
            while j < n_out and t_out[j] <= t_end:
                w = (t_out[j] - t_prev) / (t_end - t_prev)
                for c in range(8):
                    x_out[j, c] = y_prev[c] + w * (y[c] - y_prev[c])
                j += 1
            t_prev = t_end
            y_prev[:] = y
    return MarchEnd(OK, segments[-1], steps)


_compiled_integrate = SharedKernel("huxley_integrate")  # `huxley_integrate` compiled (cafaxc.engines.generated)


def strain_grid(settings):
    """Reference strain grid ξ⁰ (§9.4) of `cafaxc.NumericalSettings` ``settings`` and its spacing."""
    xi0 = np.linspace(-settings.huxley_range, settings.huxley_range, settings.huxley_bins)
    return xi0, xi0[1] - xi0[0]


def run_huxley(setup, h_max, distribution=None):
    """Simulate the full Huxley model for an `EngineInput`; returns a Result."""
    from ..parameters import ParameterError

    if setup.segment:
        raise ParameterError("the full Huxley model runs with a prescribed MTU path (angle, ramp or trajectory), "
                             "not a moving segment")
    if not (isinstance(h_max, (int, float)) and 0 < h_max <= 1e-3):
        raise ParameterError(f"'huxley_step' must be in (0, 0.001] s, got {h_max!r}")
    xi0, dxi = strain_grid(setup.settings)
    n = np.zeros_like(xi0) if distribution is None else np.array(distribution, float)
    if n.shape != xi0.shape:
        raise ParameterError(f"initial distribution must have {xi0.size} bins, got {n.shape}")
    x_out = np.full((setup.t_out.size, 8), np.nan)
    end = _compiled_integrate(float(setup.x0[0]), n, float(setup.x0[-1]), xi0, dxi, setup.t_out, setup.segments,
                              setup.p, setup.inputs, float(h_max), x_out)
    if end.status != OK:
        raise setup.failure(end.status, end.t, x_out[~np.isnan(x_out[:, 0])][-1] if np.any(~np.isnan(x_out[:, 0])) else setup.x0)
    return setup.result(np.ascontiguousarray(x_out[:, :5]), {"steps": int(end.steps), "engine": "huxley-characteristics",
                                                          "step": h_max},
                        extra={"distribution": n, "xi": xi0 + (x_out[-1, 4] - setup.x0[-1]) / (setup.params.gamma * setup.params.l_opt),
                               "detachment_cycling": x_out[:, 5].copy(), "detachment_forced": x_out[:, 6].copy(),
                               "v_ce": x_out[:, 7].copy()})
