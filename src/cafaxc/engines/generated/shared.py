# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the shared kernels (piecewise tabulation, Huxley integrator, energetics tables).

The equations, the integrator and the stage functions, flattened (`cafaxc.engines.flatten`) at build time;
docs/design.md §8 says how to read them.
"""
import numpy as _np
import numba as _numba
from cafaxc.ops import register_jitable as _register_jitable
from cafaxc.engines.kernel_io import MarchEnd
from cafaxc.ops import empty
from cafaxc.ops import erf
from cafaxc.ops import exp
from cafaxc.ops import fabs
from cafaxc.ops import fmax
from cafaxc.ops import fmin
from cafaxc.ops import ipow
from cafaxc.ops import max2
from cafaxc.ops import min2
from cafaxc.ops import sqrt
from cafaxc.ops import tanh
from cafaxc.ops import where
import math
import numpy as np

SOURCES = {  # SHA-256 (16 hex digits) of each file these kernels were generated from
    'engines/codegen.py': '28de142e31a9ed08',
    'engines/energy_tables.py': '453d75bb5efbc4fb',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/huxley.py': '1271cc4d84b459d1',
    'engines/kernel_io.py': '62f226ac8d0d3090',
    'engines/kernel_specs.py': 'b925187518475d1f',
    'equations/activation.py': '7923c538ddcbc012',
    'equations/crossbridge.py': '6115e80faab17eb3',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/energetics.py': 'c06448fe62324294',
    'equations/hill.py': '7b8dae89ca682e49',
    'equations/pennation.py': '31fead14f3417535',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
ACTIVATION_EXPONENT = 0.3
ACTIVE_HI = 2.0
ACTIVE_LO = -1.0
F1 = 17
FIXED_OVERLAP = 26
FIXED_OVERLAP_VALUE = 27
FL_WIDTH = 2
F_MAX = 0
G1 = 18
G2 = 19
G3 = 20
GAMMA = 15
GRID_EXHAUSTED = 4
ISO_FLOOR = 1e-09
L_OPT = 1
MAXIMAL = 29
MIN_COSINE = 0.1
MU = 16
NEWTON_FAILED = 5
NOT_FINITE = 2
NO_TENDON = 28
N_TINY = 1e-16
OK = 0
PENNATION_H = 34
PE_MAX = 9
PE_SLACK = 8
PE_WIDTH = 35
POLE_MARGIN = 0.9
Q0_FLOOR = 1e-06
Q1_MAX = 25
SE_EXP_SHAPE = 36
SE_SHAPE = 14
SE_SLACK = 10
SE_STIFFNESS = 13
SE_TOE_FORCE = 12
SE_TOE_STRAIN = 11
TAU_ACT = 21
TAU_DEACT = 22
U_MIN = 7
VARIANCE_FLOOR = 1e-06
_INV_SQRT_2PI = 0.3989422804014327


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def tabulate_each(breaks, coef, off, t, out):
    for i in range(off.size - 1):
        b = breaks[off[i]:off[i + 1]]
        c = coef[off[i]:off[i + 1]]
        k = 0
        for j in range(t.size):
            if t[j] < b[k]:
                k = 0
            while k + 1 < b.size and b[k + 1] <= t[j]:
                k += 1
            s = t[j] - b[k]
            out[i, j] = c[k, 0] + s * (c[k, 1] + s * (c[k, 2] + s * c[k, 3]))


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def huxley_integrate(a0, n, l_m0, xi0, dxi, t_out, segments, p, inp, h_max, x_out):
    nbin = n.size
    alpha = 1.0 / (p[GAMMA] * p[L_OPT])
    a = a0
    l = l_m0
    lo__1 = 0
    hi__1 = nbin - 1
    while lo__1 <= hi__1 and abs(n[lo__1]) <= N_TINY:
        lo__1 += 1
    while hi__1 >= lo__1 and abs(n[hi__1]) <= N_TINY:
        hi__1 -= 1
    return__1 = (lo__1, hi__1)
    lo, hi = return__1
    breaks__2 = inp.mtu_breaks
    coef__2 = inp.mtu_coefficients
    t__2 = segments[0]
    t_lo__2 = segments[0]
    lo__3 = 0
    hi__3 = breaks__2.size
    right__3 = t__2 <= t_lo__2
    while hi__3 - lo__3 > 1:
        mid__3 = (lo__3 + hi__3) // 2
        if breaks__2[mid__3] < t__2 or (right__3 and breaks__2[mid__3] == t__2):
            lo__3 = mid__3
        else:
            hi__3 = mid__3
    k__2 = lo__3
    s__2 = t__2 - breaks__2[k__2]
    value__2 = coef__2[k__2, 0] + s__2 * (coef__2[k__2, 1] + s__2 * (coef__2[k__2, 2] + s__2 * coef__2[k__2, 3]))
    slope__2 = coef__2[k__2, 1] + s__2 * (2.0 * coef__2[k__2, 2] + 3.0 * s__2 * coef__2[k__2, 3])
    return__2 = (value__2, slope__2)
    l_mt0, _ = return__2
    lo__4 = max2(lo, 0)
    q0__4 = 0.0
    q1__4 = 0.0
    q2__4 = 0.0
    for i__4 in range(lo__4, hi + 1):
        xi__4 = xi0[i__4] + 0.0
        q0__4 += n[i__4]
        q1__4 += xi__4 * n[i__4]
        q2__4 += xi__4 * xi__4 * n[i__4]
    return__4 = (q0__4 * dxi, q1__4 * dxi, q2__4 * dxi)
    q0, q1, q2 = return__4
    height__6 = p[PENNATION_H]
    s__6 = height__6 / l
    return__6 = sqrt(fmax(1.0 - s__6 * s__6, MIN_COSINE * MIN_COSINE))
    return__5 = return__6
    c0 = return__5
    f_max__7, toe_strain__7, toe_force__7, stiffness__7, shape__7, exp_shape__7 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__10 = p[PENNATION_H]
    s__10 = height__10 / l
    return__10 = sqrt(fmax(1.0 - s__10 * s__10, MIN_COSINE * MIN_COSINE))
    return__9 = return__10
    return__8 = (l_mt0 - l * return__9 - p[SE_SLACK]) / p[SE_SLACK]
    eps__7 = return__8
    toe__11 = toe_force__7 / (exp_shape__7 - 1.0) * (exp(shape__7 * fmin(eps__7, toe_strain__7) / toe_strain__7) - 1.0)
    linear__11 = toe_force__7 + stiffness__7 * (eps__7 - toe_strain__7)
    return__11 = where(eps__7 <= 0.0, 0.0, where(eps__7 < toe_strain__7, toe__11, linear__11))
    return__7 = f_max__7 * return__11
    l_opt__13 = p[L_OPT]
    f_max__13 = p[F_MAX]
    slack__13 = p[PE_SLACK]
    max_length__13 = p[PE_MAX]
    width__13 = p[PE_WIDTH]
    return__14 = f_max__13 / ipow((max_length__13 - slack__13) * l_opt__13, 2)
    k0__13 = return__14
    d__13 = l - slack__13 * l_opt__13
    if width__13 > 0.0:
        w__13 = width__13 * l_opt__13
        ds__13 = 0.5 * (d__13 + sqrt(d__13 * d__13 + w__13 * w__13))
        return__13 = k0__13 * ds__13 * ds__13
    else:
        return__13 = where(d__13 > 0.0, k0__13 * d__13 * d__13, 0.0)
    return__12 = return__13
    r0 = return__7 - return__12 * c0 - p[F_MAX] * q1 / p[Q1_MAX] * c0
    j = 0
    n_out = t_out.size
    t_prev = segments[0]
    lo__15 = max2(lo, 0)
    mu__16 = p[MU]
    return__16 = mu__16 + a * (1.0 - mu__16)
    s__15 = return__16
    g1__15, g2__15, g3__15 = (s__15 * p[G1], s__15 * p[G2], s__15 * p[G3])
    cycling__15 = 0.0
    forced__15 = 0.0
    for i__15 in range(lo__15, hi + 1):
        xi__17 = xi0[i__15] + 0.0
        n__17 = n[i__15]
        lo__17 = xi__17 - 0.5 * dxi
        hi__17 = xi__17 + 0.5 * dxi
        mid__17 = fmax(fmin(1.0, hi__17), lo__17)
        return__18 = where(mid__17 < 0.0, g2__15 * mid__17, where(mid__17 < 1.0, 0.5 * g1__15 * mid__17 * mid__17, 0.5 * g1__15 * mid__17 * mid__17 + 0.5 * g3__15 * (mid__17 - 1.0) * (mid__17 - 1.0)))
        return__19 = where(lo__17 < 0.0, g2__15 * lo__17, where(lo__17 < 1.0, 0.5 * g1__15 * lo__17 * lo__17, 0.5 * g1__15 * lo__17 * lo__17 + 0.5 * g3__15 * (lo__17 - 1.0) * (lo__17 - 1.0)))
        cycling__17 = return__18 - return__19
        return__20 = where(hi__17 < 0.0, g2__15 * hi__17, where(hi__17 < 1.0, 0.5 * g1__15 * hi__17 * hi__17, 0.5 * g1__15 * hi__17 * hi__17 + 0.5 * g3__15 * (hi__17 - 1.0) * (hi__17 - 1.0)))
        return__21 = where(mid__17 < 0.0, g2__15 * mid__17, where(mid__17 < 1.0, 0.5 * g1__15 * mid__17 * mid__17, 0.5 * g1__15 * mid__17 * mid__17 + 0.5 * g3__15 * (mid__17 - 1.0) * (mid__17 - 1.0)))
        forced__17 = return__20 - return__21
        return__17 = (cycling__17 * n__17, forced__17 * n__17)
        c__15, f__15 = return__17
        cycling__15 += c__15
        forced__15 += f__15
    return__15 = (cycling__15, forced__15)
    cyc0, forced0 = return__15
    y_prev = np.array([a, q0, q1, q2, l, cyc0, forced0, 0.0])
    y = empty(8)
    while j < n_out and t_out[j] <= t_prev:
        x_out[j, :] = y_prev
        j += 1
    v_prev = 0.0
    steps = 0
    n_work = n.copy()
    for seg in range(segments.size - 1):
        t_lo = segments[seg]
        span = segments[seg + 1] - t_lo
        m = max2(1, int(math.ceil(span / h_max - 1e-09)))
        h = span / m
        for step in range(m):
            t = t_lo + step * h
            t_mid = t + 0.5 * h
            t_end = t_lo + (step + 1) * h if step < m - 1 else segments[seg + 1]
            breaks__22 = inp.u_breaks
            coef__22 = inp.u_coefficients
            lo__23 = 0
            hi__23 = breaks__22.size
            right__23 = t_mid <= t_lo
            while hi__23 - lo__23 > 1:
                mid__23 = (lo__23 + hi__23) // 2
                if breaks__22[mid__23] < t_mid or (right__23 and breaks__22[mid__23] == t_mid):
                    lo__23 = mid__23
                else:
                    hi__23 = mid__23
            k__22 = lo__23
            s__22 = t_mid - breaks__22[k__22]
            value__22 = coef__22[k__22, 0] + s__22 * (coef__22[k__22, 1] + s__22 * (coef__22[k__22, 2] + s__22 * coef__22[k__22, 3]))
            slope__22 = coef__22[k__22, 1] + s__22 * (2.0 * coef__22[k__22, 2] + 3.0 * s__22 * coef__22[k__22, 3])
            return__22 = (value__22, slope__22)
            u, _ = return__22
            u_min__24 = p[U_MIN]
            return__24 = fmax(u, u_min__24)
            ubar = return__24
            tau_rise__25 = p[TAU_ACT]
            tau_fall__25 = p[TAU_DEACT]
            diff__25 = ubar - a
            if 0.0 > 0.0:
                return__25 = tau_fall__25 + (tau_rise__25 - tau_fall__25) * 0.5 * (1.0 + tanh(diff__25 / 0.0))
            else:
                return__25 = where(diff__25 > 0.0, tau_rise__25, tau_fall__25)
            tau = return__25
            flag__26 = p[MAXIMAL]
            return__26 = flag__26 > 0.5
            if return__26:
                a_half = a
                a_new = a
            else:
                a_half = ubar + (a - ubar) * math.exp(-0.5 * h / tau)
                a_new = ubar + (a - ubar) * math.exp(-h / tau)
            breaks__27 = inp.mtu_breaks
            coef__27 = inp.mtu_coefficients
            lo__28 = 0
            hi__28 = breaks__27.size
            right__28 = t_end <= t_lo
            while hi__28 - lo__28 > 1:
                mid__28 = (lo__28 + hi__28) // 2
                if breaks__27[mid__28] < t_end or (right__28 and breaks__27[mid__28] == t_end):
                    lo__28 = mid__28
                else:
                    hi__28 = mid__28
            k__27 = lo__28
            s__27 = t_end - breaks__27[k__27]
            value__27 = coef__27[k__27, 0] + s__27 * (coef__27[k__27, 1] + s__27 * (coef__27[k__27, 2] + s__27 * coef__27[k__27, 3]))
            slope__27 = coef__27[k__27, 1] + s__27 * (2.0 * coef__27[k__27, 2] + 3.0 * s__27 * coef__27[k__27, 3])
            return__27 = (value__27, slope__27)
            l_mt_end, _ = return__27
            breaks__29 = inp.mtu_breaks
            coef__29 = inp.mtu_coefficients
            lo__30 = 0
            hi__30 = breaks__29.size
            right__30 = t <= t_lo
            while hi__30 - lo__30 > 1:
                mid__30 = (lo__30 + hi__30) // 2
                if breaks__29[mid__30] < t or (right__30 and breaks__29[mid__30] == t):
                    lo__30 = mid__30
                else:
                    hi__30 = mid__30
            k__29 = lo__30
            s__29 = t - breaks__29[k__29]
            value__29 = coef__29[k__29, 0] + s__29 * (coef__29[k__29, 1] + s__29 * (coef__29[k__29, 2] + s__29 * coef__29[k__29, 3]))
            slope__29 = coef__29[k__29, 1] + s__29 * (2.0 * coef__29[k__29, 2] + 3.0 * s__29 * coef__29[k__29, 3])
            return__29 = (value__29, slope__29)
            l_mt_start, _ = return__29
            shift_a = (l - l_m0) * alpha
            flag__31 = p[NO_TENDON]
            return__31 = flag__31 > 0.5
            if return__31:
                passes = 1
                l_end = l + (l_mt_end - l_mt_start)
            else:
                passes = 2
                l_end = l + h * v_prev
            for it in range(passes):
                shift_b = (l_end - l_m0) * alpha
                lo_w__32 = int(math.floor((ACTIVE_LO - max2(shift_a, shift_b) - xi0[0]) / dxi))
                hi_w__32 = int(math.ceil((ACTIVE_HI - min2(shift_a, shift_b) - xi0[0]) / dxi))
                if lo_w__32 < 0 or hi_w__32 > nbin - 1:
                    return__32 = (-1, -1)
                else:
                    lo_w__32 = min2(max2(lo_w__32, 0), nbin - 1)
                    hi_w__32 = min2(max2(hi_w__32, 0), nbin - 1)
                    if hi >= lo:
                        return__32 = (min2(lo, lo_w__32), max2(hi, hi_w__32))
                    else:
                        return__32 = (lo_w__32, hi_w__32)
                lo_p, hi_p = return__32
                if lo_p < 0:
                    return MarchEnd(GRID_EXHAUSTED, t, steps)
                for i in range(lo_p, hi_p + 1):
                    n_work[i] = n[i]
                l_m__33 = 0.5 * (l + l_end)
                flag__34 = p[FIXED_OVERLAP]
                return__34 = flag__34 > 0.5
                value__35 = p[FIXED_OVERLAP_VALUE]
                l_opt__36 = p[L_OPT]
                width__36 = p[FL_WIDTH]
                lam__36 = l_m__33 / l_opt__36
                return__36 = where(fabs(lam__36 - 1.0) <= width__36, 1.0 - ipow(lam__36 - 1.0, 2) / ipow(width__36, 2), 0.0)
                return__33 = where(return__34, value__35, return__36)
                fl = return__33
                mu__38 = p[MU]
                return__38 = mu__38 + a_half * (1.0 - mu__38)
                s__37 = return__38
                f1__37, g1__37, g2__37, g3__37 = (s__37 * p[F1], s__37 * p[G1], s__37 * p[G2], s__37 * p[G3])
                move__37 = shift_b - shift_a
                for i__37 in range(lo_p, hi_p + 1):
                    xa__37 = xi0[i__37] + shift_a
                    c1__37 = 2.0
                    c2__37 = 2.0
                    if move__37 != 0.0:
                        tz__37 = -xa__37 / move__37
                        to__37 = (1.0 - xa__37) / move__37
                        if 0.0 < tz__37 < 1.0:
                            c1__37 = tz__37
                        if 0.0 < to__37 < 1.0:
                            if to__37 < c1__37:
                                c2__37 = c1__37
                                c1__37 = to__37
                            else:
                                c2__37 = to__37
                    ni__37 = n_work[i__37]
                    th0__37 = 0.0
                    for piece__37 in range(3):
                        th1__37 = c1__37 if piece__37 == 0 else c2__37 if piece__37 == 1 else 1.0
                        if th1__37 > 1.0:
                            th1__37 = 1.0
                        if th1__37 > th0__37:
                            xm__37 = xa__37 + move__37 * 0.5 * (th0__37 + th1__37)
                            return__39 = where(xm__37 > 0.0, where(xm__37 <= 1.0, f1__37 * xm__37, 0.0), 0.0)
                            fa__37 = return__39
                            return__40 = where(xm__37 < 0.0, g2__37, where(xm__37 < 1.0, g1__37 * xm__37, g1__37 * xm__37 + g3__37 * (xm__37 - 1.0)))
                            k__37 = fa__37 + return__40
                            src__37 = a_half * fl * fa__37
                            dts__37 = h * (th1__37 - th0__37)
                            if k__37 > 0.0:
                                nss__37 = src__37 / k__37
                                ni__37 = nss__37 + (ni__37 - nss__37) * math.exp(-k__37 * dts__37)
                            else:
                                ni__37 += src__37 * dts__37
                            th0__37 = th1__37
                    n_work[i__37] = ni__37
                q0__41 = 0.0
                q1__41 = 0.0
                q2__41 = 0.0
                for i__41 in range(lo_p, hi_p + 1):
                    xi__41 = xi0[i__41] + shift_b
                    q0__41 += n_work[i__41]
                    q1__41 += xi__41 * n_work[i__41]
                    q2__41 += xi__41 * xi__41 * n_work[i__41]
                return__41 = (q0__41 * dxi, q1__41 * dxi, q2__41 * dxi)
                q0, q1, q2 = return__41
                flag__42 = p[NO_TENDON]
                return__42 = flag__42 > 0.5
                if return__42:
                    break
                l_new, ok = _equilibrium_length(l_end, q0, q1, l_mt_end, r0, p)
                if not ok or not math.isfinite(l_new):
                    return MarchEnd(NEWTON_FAILED, t, steps)
                dq = (l_new - l_end) * alpha
                q2 = q2 + 2.0 * dq * q1 + dq * dq * q0
                q1 = q1 + dq * q0
                l_end = l_new
            for i in range(lo_p, hi_p + 1):
                n[i] = n_work[i]
            lo__43 = lo_p
            hi__43 = hi_p
            while lo__43 <= hi__43 and abs(n[lo__43]) <= N_TINY:
                lo__43 += 1
            while hi__43 >= lo__43 and abs(n[hi__43]) <= N_TINY:
                hi__43 -= 1
            return__43 = (lo__43, hi__43)
            lo, hi = return__43
            v_prev = (l_end - l) / h
            l = l_end
            a = a_new
            steps += 1
            y[0], y[1], y[2], y[3], y[4] = (a, q0, q1, q2, l)
            shift__44 = (l - l_m0) * alpha
            mu__45 = p[MU]
            return__45 = mu__45 + a * (1.0 - mu__45)
            s__44 = return__45
            g1__44, g2__44, g3__44 = (s__44 * p[G1], s__44 * p[G2], s__44 * p[G3])
            cycling__44 = 0.0
            forced__44 = 0.0
            for i__44 in range(lo_p, hi_p + 1):
                xi__46 = xi0[i__44] + shift__44
                n__46 = n[i__44]
                lo__46 = xi__46 - 0.5 * dxi
                hi__46 = xi__46 + 0.5 * dxi
                mid__46 = fmax(fmin(1.0, hi__46), lo__46)
                return__47 = where(mid__46 < 0.0, g2__44 * mid__46, where(mid__46 < 1.0, 0.5 * g1__44 * mid__46 * mid__46, 0.5 * g1__44 * mid__46 * mid__46 + 0.5 * g3__44 * (mid__46 - 1.0) * (mid__46 - 1.0)))
                return__48 = where(lo__46 < 0.0, g2__44 * lo__46, where(lo__46 < 1.0, 0.5 * g1__44 * lo__46 * lo__46, 0.5 * g1__44 * lo__46 * lo__46 + 0.5 * g3__44 * (lo__46 - 1.0) * (lo__46 - 1.0)))
                cycling__46 = return__47 - return__48
                return__49 = where(hi__46 < 0.0, g2__44 * hi__46, where(hi__46 < 1.0, 0.5 * g1__44 * hi__46 * hi__46, 0.5 * g1__44 * hi__46 * hi__46 + 0.5 * g3__44 * (hi__46 - 1.0) * (hi__46 - 1.0)))
                return__50 = where(mid__46 < 0.0, g2__44 * mid__46, where(mid__46 < 1.0, 0.5 * g1__44 * mid__46 * mid__46, 0.5 * g1__44 * mid__46 * mid__46 + 0.5 * g3__44 * (mid__46 - 1.0) * (mid__46 - 1.0)))
                forced__46 = return__49 - return__50
                return__46 = (cycling__46 * n__46, forced__46 * n__46)
                c__44, f__44 = return__46
                cycling__44 += c__44
                forced__44 += f__44
            return__44 = (cycling__44, forced__44)
            y[5], y[6] = return__44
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


@_register_jitable
def _equilibrium_length(l_guess, q0, q1_guess, l_mt, r0, p):
    l = l_guess
    alpha = 1.0 / (p[GAMMA] * p[L_OPT])
    for _ in range(50):
        q1 = q1_guess + q0 * (l - l_guess) * alpha
        height__2 = p[PENNATION_H]
        s__2 = height__2 / l
        return__2 = sqrt(fmax(1.0 - s__2 * s__2, MIN_COSINE * MIN_COSINE))
        return__1 = return__2
        c = return__1
        l_opt__4 = p[L_OPT]
        f_max__4 = p[F_MAX]
        slack__4 = p[PE_SLACK]
        max_length__4 = p[PE_MAX]
        width__4 = p[PE_WIDTH]
        return__5 = f_max__4 / ipow((max_length__4 - slack__4) * l_opt__4, 2)
        k0__4 = return__5
        d__4 = l - slack__4 * l_opt__4
        if width__4 > 0.0:
            w__4 = width__4 * l_opt__4
            ds__4 = 0.5 * (d__4 + sqrt(d__4 * d__4 + w__4 * w__4))
            return__4 = k0__4 * ds__4 * ds__4
        else:
            return__4 = where(d__4 > 0.0, k0__4 * d__4 * d__4, 0.0)
        return__3 = return__4
        f_pe = return__3
        f_ce = p[F_MAX] * q1 / p[Q1_MAX]
        f_max__6, toe_strain__6, toe_force__6, stiffness__6, shape__6, exp_shape__6 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
        height__9 = p[PENNATION_H]
        s__9 = height__9 / l
        return__9 = sqrt(fmax(1.0 - s__9 * s__9, MIN_COSINE * MIN_COSINE))
        return__8 = return__9
        return__7 = (l_mt - l * return__8 - p[SE_SLACK]) / p[SE_SLACK]
        eps__6 = return__7
        toe__10 = toe_force__6 / (exp_shape__6 - 1.0) * (exp(shape__6 * fmin(eps__6, toe_strain__6) / toe_strain__6) - 1.0)
        linear__10 = toe_force__6 + stiffness__6 * (eps__6 - toe_strain__6)
        return__10 = where(eps__6 <= 0.0, 0.0, where(eps__6 < toe_strain__6, toe__10, linear__10))
        return__6 = f_max__6 * return__10
        g = return__6 - f_pe * c - f_ce * c - r0
        eps = (l_mt - l * c - p[SE_SLACK]) / p[SE_SLACK]
        if eps <= 0.0:
            k_t = 0.0
        else:
            value__11 = p[F_MAX]
            toe_strain__12 = p[SE_TOE_STRAIN]
            toe_force__12 = p[SE_TOE_FORCE]
            stiffness__12 = p[SE_STIFFNESS]
            shape__12 = p[SE_SHAPE]
            exp_shape__13 = exp(shape__12)
            toe__13 = shape__12 / toe_strain__12 * toe_force__12 / (exp_shape__13 - 1.0) * exp(shape__12 * fmin(eps, toe_strain__12) / toe_strain__12)
            return__13 = where(eps < toe_strain__12, toe__13, stiffness__12)
            return__12 = return__13
            k_t = value__11 * return__12 / p[SE_SLACK]
        l_opt__14 = p[L_OPT]
        f_max__14 = p[F_MAX]
        slack__14 = p[PE_SLACK]
        max_length__14 = p[PE_MAX]
        return__15 = f_max__14 / ipow((max_length__14 - slack__14) * l_opt__14, 2)
        k0__14 = return__15
        d__14 = l - slack__14 * l_opt__14
        if 0.0 > 0.0:
            w__14 = 0.0 * l_opt__14
            r__14 = sqrt(d__14 * d__14 + w__14 * w__14)
            return__14 = k0__14 * (d__14 + r__14) * 0.5 * (1.0 + d__14 / r__14)
        else:
            return__14 = where(d__14 > 0.0, 2.0 * k0__14 * d__14, 0.0)
        k_p = return__14
        return__16 = (1.0 - c * c) / (c * c)
        tan2 = return__16
        slope = k_t / c + k_p * c + p[F_MAX] * q0 * alpha / p[Q1_MAX] * c
        if tan2 > 0.0:
            slope += (f_pe + f_ce) * c * tan2 / l
        if g == 0.0:
            return (l, True)
        if not slope > 0.0:
            return (l, False)
        dl = g / slope
        l += dl
        if abs(dl) < 1e-15 + 1e-13 * abs(l):
            return (l, True)
    return (l, False)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def dm_flux_table(rho, q0, q1, q2, mu, g1, g2, g3):
    out = empty((rho.size, 2))
    for i in range(rho.size):
        rho__1 = rho[i]
        return__1 = mu + rho__1 * (1.0 - mu)
        s = return__1
        q0__2 = q0[i]
        q1__2 = q1[i]
        q2__2 = q2[i]
        g1__2 = s * g1
        g2__2 = s * g2
        g3__2 = s * g3
        q0c__2 = fmax(q0__2, Q0_FLOOR)
        p__2 = q1__2 / q0c__2
        q__2 = sqrt(fmax(q2__2 / q0c__2 - p__2 * p__2, VARIANCE_FLOOR))
        tau__3 = -p__2 / q__2
        cdf__3 = 0.5 * (1.0 + erf(tau__3 / math.sqrt(2.0)))
        pdf__3 = exp(-0.5 * tau__3 * tau__3) * _INV_SQRT_2PI
        j0__3 = cdf__3
        j1__3 = p__2 * cdf__3 - q__2 * pdf__3
        j2__3 = p__2 * p__2 * cdf__3 - 2.0 * p__2 * q__2 * pdf__3 + q__2 * q__2 * (cdf__3 - tau__3 * pdf__3)
        j3__3 = ipow(p__2, 3) * cdf__3 - 3.0 * p__2 * p__2 * q__2 * pdf__3 + 3.0 * p__2 * q__2 * q__2 * (cdf__3 - tau__3 * pdf__3) - ipow(q__2, 3) * (2.0 + tau__3 * tau__3) * pdf__3
        return__3 = (j0__3, j1__3, j2__3, j3__3)
        a0__2, a1__2, a2__2, a3__2 = return__3
        tau__4 = (1.0 - p__2) / q__2
        cdf__4 = 0.5 * (1.0 + erf(tau__4 / math.sqrt(2.0)))
        pdf__4 = exp(-0.5 * tau__4 * tau__4) * _INV_SQRT_2PI
        j0__4 = cdf__4
        j1__4 = p__2 * cdf__4 - q__2 * pdf__4
        j2__4 = p__2 * p__2 * cdf__4 - 2.0 * p__2 * q__2 * pdf__4 + q__2 * q__2 * (cdf__4 - tau__4 * pdf__4)
        j3__4 = ipow(p__2, 3) * cdf__4 - 3.0 * p__2 * p__2 * q__2 * pdf__4 + 3.0 * p__2 * q__2 * q__2 * (cdf__4 - tau__4 * pdf__4) - ipow(q__2, 3) * (2.0 + tau__4 * tau__4) * pdf__4
        return__4 = (j0__4, j1__4, j2__4, j3__4)
        b0__2, b1__2, b2__2, b3__2 = return__4
        cycling__2 = q0__2 * (g2__2 * a0__2 + g1__2 * (b1__2 - a1__2))
        forced__2 = q0__2 * (g1__2 * (p__2 - b1__2) + g3__2 * (p__2 - b1__2 - 1.0 + b0__2))
        return__2 = (cycling__2, forced__2)
        out[i, 0], out[i, 1] = return__2
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def release_table(t, u, weighted, pulse_width, depletion, recovery, tau, anchor):
    rest = 1.0 / (1.0 + depletion * recovery * anchor / pulse_width)
    q = 1.0 / (rest / pulse_width * tau)
    out = empty(t.size)
    h = 1.0
    r = 0.0
    out[0] = 0.0
    for i in range(1, t.size):
        dt = t[i] - t[i - 1]
        u__1 = u[i]
        rate__1 = 1.0 / recovery + depletion * u__1 / pulse_width
        rest__1 = 1.0 / recovery / rate__1
        return__1 = rest__1 + (h - rest__1) * exp(-rate__1 * dt)
        h = return__1
        target__2 = q * h * weighted[i] / pulse_width * tau
        return__2 = target__2 + (r - target__2) * exp(-dt / tau)
        r = return__2
        out[i] = r
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def recruited_table(c, slow_fraction, fast_ratio):
    out = empty(c.size)
    for i in range(c.size):
        c__1 = c[i]
        slow__1 = fmin(fmax(c__1, 0.0), slow_fraction)
        fast__1 = fmax(c__1 - slow_fraction, 0.0)
        return__1 = (slow__1 + fast_ratio * fast__1) / (slow_fraction + fast_ratio * (1.0 - slow_fraction))
        out[i] = return__1
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def rfd_recruited_table(c, peak, rise, ballistic, ramp, slow_fraction, fast_ratio):
    out = empty(c.size)
    for i in range(c.size):
        rise_time__1 = rise[i]
        return__1 = fmin(fmax((rise_time__1 - ballistic) / (ramp - ballistic), 0.0), 1.0)
        scale = return__1
        c__2 = c[i]
        c_peak__2 = peak[i]
        rank__2 = where(c__2 >= scale * c_peak__2, c_peak__2, c__2 / fmax(scale, 1e-300))
        slow__3 = fmin(fmax(c__2, 0.0), slow_fraction)
        fast__3 = fmax(c__2 - slow_fraction, 0.0)
        return__3 = (slow__3 + fast_ratio * fast__3) / (slow_fraction + fast_ratio * (1.0 - slow_fraction))
        ramp__2 = return__3
        slow__4 = fmin(fmax(rank__2, 0.0), slow_fraction)
        fast__4 = fmax(rank__2 - slow_fraction, 0.0)
        return__4 = (slow__4 + fast_ratio * fast__4) / (slow_fraction + fast_ratio * (1.0 - slow_fraction))
        spread__2 = c__2 * return__4 / fmax(rank__2, 1e-300)
        return__2 = where(rank__2 <= c__2, ramp__2, spread__2)
        out[i] = return__2
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def lichtwark_table(act, f_l, v_norm, t_stim, labile, v_max, curvature, asymptote, slope_factor, curvature_g, f_max, l_opt):
    out = empty((3, act.size))
    for i in range(act.size):
        v_norm__1 = v_norm[i]
        a__2 = 1.0
        a__2 = fmax(a__2, 1e-12)
        f_i__2 = fmax(1.0, ISO_FLOOR)
        curv_a__2 = curvature * a__2 ** (-ACTIVATION_EXPONENT)
        ce__2 = v_max * curvature * ipow(f_i__2, 2) * ipow(asymptote - 1.0, 2) / (slope_factor * (f_i__2 + curv_a__2))
        if 0.0 > 0.0:
            v_c__2 = fmin(v_norm__1, POLE_MARGIN * v_max * curvature)
            v_e__2 = fmax(v_norm__1, -POLE_MARGIN * ce__2 / (f_i__2 * (asymptote - 1.0)))
        else:
            v_c__2 = fmin(v_norm__1, 0.0)
            v_e__2 = fmax(v_norm__1, 0.0)
        conc__2 = (v_max * curvature * f_i__2 + v_c__2 * curv_a__2) / (v_max * curvature - v_c__2)
        ecc__2 = f_i__2 * asymptote - 1.0 / (v_e__2 / ce__2 + 1.0 / (f_i__2 * (asymptote - 1.0)))
        if 0.0 > 0.0:
            return__2 = conc__2 + (ecc__2 - conc__2) * 0.5 * (1.0 + tanh(v_norm__1 / (0.0 * curvature * v_max)))
        else:
            return__2 = where(v_norm__1 < 0.0, conc__2, ecc__2)
        return__1 = fmax(return__2, 0.0)
        g = return__1
        if labile:
            t_stim__3 = t_stim[i]
            return__3 = 0.8 * exp(-0.72 * t_stim__3) + 0.175 * exp(-0.022 * t_stim__3)
            gamma = return__3
        else:
            gamma = 1.0
        a__4 = act[i]
        f_l__4 = f_l[i]
        v_norm__4 = v_norm[i]
        stable__4 = gamma * v_max / (curvature_g * curvature_g)
        v__4 = -v_norm__4
        hm__4 = where(v__4 > 0.0, stable__4, stable__4 * (0.3 + 0.7 * exp(-7.0 * v_max * (g - 1.0))))
        hs__4 = where(v__4 > 0.0, v__4 / curvature_g, -0.5 * g * v__4)
        scale__4 = f_max * l_opt
        return__4 = (0.3 * a__4 * hm__4 * scale__4, 0.7 * a__4 * f_l__4 * hm__4 * scale__4, a__4 * f_l__4 * hs__4 * scale__4)
        out[0, i], out[1, i], out[2, i] = return__4
    return out
