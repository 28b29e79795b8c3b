# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the shared kernels (piecewise tabulation, Huxley integrator, energetics tables).

The equations, the integrator and the stage functions, flattened (`cafaxc.engines.flatten`) at build time;
docs/design.md §8 says how to read them.
"""
import numpy as _np
import numba as _numba
from cafaxc.ops import register_jitable as _register_jitable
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
    'engines/codegen.py': '35f76d23326870ec',
    'engines/energy_tables.py': '453d75bb5efbc4fb',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/huxley.py': 'd0191f49135b70d5',
    'engines/kernel_specs.py': 'fe08ce91a1bdd6da',
    'equations/activation.py': '7923c538ddcbc012',
    'equations/crossbridge.py': '6115e80faab17eb3',
    'equations/elements.py': 'd7f065ff659bb4b2',
    'equations/energetics.py': 'c06448fe62324294',
    'equations/hill.py': '0362cb9bf0a912f7',
    'equations/pennation.py': '31fead14f3417535',
    'models/stages.py': 'f65d517333d97025',
    'ops.py': 'd2d0613e8d4c8262',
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
    breaks__2 = inp[2]
    coef__2 = inp[3]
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
    height__10 = p[PENNATION_H]
    s__10 = height__10 / l
    return__10 = sqrt(fmax(1.0 - s__10 * s__10, MIN_COSINE * MIN_COSINE))
    return__9 = return__10
    return__8 = (l_mt0 - l * return__9 - p[SE_SLACK]) / p[SE_SLACK]
    eps__7 = return__8
    value__11 = p[F_MAX]
    toe_strain__12 = p[SE_TOE_STRAIN]
    toe_force__12 = p[SE_TOE_FORCE]
    stiffness__12 = p[SE_STIFFNESS]
    shape__12 = p[SE_SHAPE]
    exp_shape__12 = p[SE_EXP_SHAPE]
    toe__12 = toe_force__12 / (exp_shape__12 - 1.0) * (exp(shape__12 * fmin(eps__7, toe_strain__12) / toe_strain__12) - 1.0)
    linear__12 = toe_force__12 + stiffness__12 * (eps__7 - toe_strain__12)
    return__12 = where(eps__7 <= 0.0, 0.0, where(eps__7 < toe_strain__12, toe__12, linear__12))
    return__7 = value__11 * return__12
    l_opt__14 = p[L_OPT]
    f_max__14 = p[F_MAX]
    slack__14 = p[PE_SLACK]
    max_length__14 = p[PE_MAX]
    width__14 = p[PE_WIDTH]
    return__15 = f_max__14 / ipow((max_length__14 - slack__14) * l_opt__14, 2)
    k0__14 = return__15
    d__14 = l - slack__14 * l_opt__14
    if width__14 > 0.0:
        w__14 = width__14 * l_opt__14
        ds__14 = 0.5 * (d__14 + sqrt(d__14 * d__14 + w__14 * w__14))
        return__14 = k0__14 * ds__14 * ds__14
    else:
        return__14 = where(d__14 > 0.0, k0__14 * d__14 * d__14, 0.0)
    return__13 = return__14
    r0 = return__7 - return__13 * c0 - p[F_MAX] * q1 / p[Q1_MAX] * c0
    j = 0
    n_out = t_out.size
    t_prev = segments[0]
    lo__16 = max2(lo, 0)
    mu__17 = p[MU]
    return__17 = mu__17 + a * (1.0 - mu__17)
    s__16 = return__17
    g1__16, g2__16, g3__16 = (s__16 * p[G1], s__16 * p[G2], s__16 * p[G3])
    cycling__16 = 0.0
    forced__16 = 0.0
    for i__16 in range(lo__16, hi + 1):
        xi__18 = xi0[i__16] + 0.0
        n__18 = n[i__16]
        lo__18 = xi__18 - 0.5 * dxi
        hi__18 = xi__18 + 0.5 * dxi
        mid__18 = fmax(fmin(1.0, hi__18), lo__18)
        return__19 = where(mid__18 < 0.0, g2__16 * mid__18, where(mid__18 < 1.0, 0.5 * g1__16 * mid__18 * mid__18, 0.5 * g1__16 * mid__18 * mid__18 + 0.5 * g3__16 * (mid__18 - 1.0) * (mid__18 - 1.0)))
        return__20 = where(lo__18 < 0.0, g2__16 * lo__18, where(lo__18 < 1.0, 0.5 * g1__16 * lo__18 * lo__18, 0.5 * g1__16 * lo__18 * lo__18 + 0.5 * g3__16 * (lo__18 - 1.0) * (lo__18 - 1.0)))
        cycling__18 = return__19 - return__20
        return__21 = where(hi__18 < 0.0, g2__16 * hi__18, where(hi__18 < 1.0, 0.5 * g1__16 * hi__18 * hi__18, 0.5 * g1__16 * hi__18 * hi__18 + 0.5 * g3__16 * (hi__18 - 1.0) * (hi__18 - 1.0)))
        return__22 = where(mid__18 < 0.0, g2__16 * mid__18, where(mid__18 < 1.0, 0.5 * g1__16 * mid__18 * mid__18, 0.5 * g1__16 * mid__18 * mid__18 + 0.5 * g3__16 * (mid__18 - 1.0) * (mid__18 - 1.0)))
        forced__18 = return__21 - return__22
        return__18 = (cycling__18 * n__18, forced__18 * n__18)
        c__16, f__16 = return__18
        cycling__16 += c__16
        forced__16 += f__16
    return__16 = (cycling__16, forced__16)
    cyc0, forced0 = return__16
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
            breaks__23 = inp[0]
            coef__23 = inp[1]
            lo__24 = 0
            hi__24 = breaks__23.size
            right__24 = t_mid <= t_lo
            while hi__24 - lo__24 > 1:
                mid__24 = (lo__24 + hi__24) // 2
                if breaks__23[mid__24] < t_mid or (right__24 and breaks__23[mid__24] == t_mid):
                    lo__24 = mid__24
                else:
                    hi__24 = mid__24
            k__23 = lo__24
            s__23 = t_mid - breaks__23[k__23]
            value__23 = coef__23[k__23, 0] + s__23 * (coef__23[k__23, 1] + s__23 * (coef__23[k__23, 2] + s__23 * coef__23[k__23, 3]))
            slope__23 = coef__23[k__23, 1] + s__23 * (2.0 * coef__23[k__23, 2] + 3.0 * s__23 * coef__23[k__23, 3])
            return__23 = (value__23, slope__23)
            u, _ = return__23
            u_min__25 = p[U_MIN]
            return__25 = fmax(u, u_min__25)
            ubar = return__25
            tau_rise__26 = p[TAU_ACT]
            tau_fall__26 = p[TAU_DEACT]
            diff__26 = ubar - a
            if 0.0 > 0.0:
                return__26 = tau_fall__26 + (tau_rise__26 - tau_fall__26) * 0.5 * (1.0 + tanh(diff__26 / 0.0))
            else:
                return__26 = where(diff__26 > 0.0, tau_rise__26, tau_fall__26)
            tau = return__26
            if p[MAXIMAL] > 0.5:
                a_half = a
                a_new = a
            else:
                a_half = ubar + (a - ubar) * math.exp(-0.5 * h / tau)
                a_new = ubar + (a - ubar) * math.exp(-h / tau)
            breaks__27 = inp[2]
            coef__27 = inp[3]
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
            breaks__29 = inp[2]
            coef__29 = inp[3]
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
            if p[NO_TENDON] > 0.5:
                passes = 1
                l_end = l + (l_mt_end - l_mt_start)
            else:
                passes = 2
                l_end = l + h * v_prev
            for it in range(passes):
                shift_b = (l_end - l_m0) * alpha
                lo_w__31 = int(math.floor((ACTIVE_LO - max2(shift_a, shift_b) - xi0[0]) / dxi))
                hi_w__31 = int(math.ceil((ACTIVE_HI - min2(shift_a, shift_b) - xi0[0]) / dxi))
                if lo_w__31 < 0 or hi_w__31 > nbin - 1:
                    return__31 = (-1, -1)
                else:
                    lo_w__31 = min2(max2(lo_w__31, 0), nbin - 1)
                    hi_w__31 = min2(max2(hi_w__31, 0), nbin - 1)
                    if hi >= lo:
                        return__31 = (min2(lo, lo_w__31), max2(hi, hi_w__31))
                    else:
                        return__31 = (lo_w__31, hi_w__31)
                lo_p, hi_p = return__31
                if lo_p < 0:
                    return (GRID_EXHAUSTED, t, steps)
                for i in range(lo_p, hi_p + 1):
                    n_work[i] = n[i]
                l_m__32 = 0.5 * (l + l_end)
                value__33 = p[FIXED_OVERLAP] > 0.5
                value__34 = p[FIXED_OVERLAP_VALUE]
                l_opt__35 = p[L_OPT]
                width__35 = p[FL_WIDTH]
                lam__35 = l_m__32 / l_opt__35
                return__35 = where(fabs(lam__35 - 1.0) <= width__35, 1.0 - ipow(lam__35 - 1.0, 2) / ipow(width__35, 2), 0.0)
                return__32 = where(value__33, value__34, return__35)
                fl = return__32
                mu__37 = p[MU]
                return__37 = mu__37 + a_half * (1.0 - mu__37)
                s__36 = return__37
                f1__36, g1__36, g2__36, g3__36 = (s__36 * p[F1], s__36 * p[G1], s__36 * p[G2], s__36 * p[G3])
                move__36 = shift_b - shift_a
                for i__36 in range(lo_p, hi_p + 1):
                    xa__36 = xi0[i__36] + shift_a
                    c1__36 = 2.0
                    c2__36 = 2.0
                    if move__36 != 0.0:
                        tz__36 = -xa__36 / move__36
                        to__36 = (1.0 - xa__36) / move__36
                        if 0.0 < tz__36 < 1.0:
                            c1__36 = tz__36
                        if 0.0 < to__36 < 1.0:
                            if to__36 < c1__36:
                                c2__36 = c1__36
                                c1__36 = to__36
                            else:
                                c2__36 = to__36
                    ni__36 = n_work[i__36]
                    th0__36 = 0.0
                    for piece__36 in range(3):
                        th1__36 = c1__36 if piece__36 == 0 else c2__36 if piece__36 == 1 else 1.0
                        if th1__36 > 1.0:
                            th1__36 = 1.0
                        if th1__36 > th0__36:
                            xm__36 = xa__36 + move__36 * 0.5 * (th0__36 + th1__36)
                            return__38 = where(xm__36 > 0.0, where(xm__36 <= 1.0, f1__36 * xm__36, 0.0), 0.0)
                            fa__36 = return__38
                            return__39 = where(xm__36 < 0.0, g2__36, where(xm__36 < 1.0, g1__36 * xm__36, g1__36 * xm__36 + g3__36 * (xm__36 - 1.0)))
                            k__36 = fa__36 + return__39
                            src__36 = a_half * fl * fa__36
                            dts__36 = h * (th1__36 - th0__36)
                            if k__36 > 0.0:
                                nss__36 = src__36 / k__36
                                ni__36 = nss__36 + (ni__36 - nss__36) * math.exp(-k__36 * dts__36)
                            else:
                                ni__36 += src__36 * dts__36
                            th0__36 = th1__36
                    n_work[i__36] = ni__36
                q0__40 = 0.0
                q1__40 = 0.0
                q2__40 = 0.0
                for i__40 in range(lo_p, hi_p + 1):
                    xi__40 = xi0[i__40] + shift_b
                    q0__40 += n_work[i__40]
                    q1__40 += xi__40 * n_work[i__40]
                    q2__40 += xi__40 * xi__40 * n_work[i__40]
                return__40 = (q0__40 * dxi, q1__40 * dxi, q2__40 * dxi)
                q0, q1, q2 = return__40
                if p[NO_TENDON] > 0.5:
                    break
                l_new, ok = _equilibrium_length(l_end, q0, q1, l_mt_end, r0, p)
                if not ok or not math.isfinite(l_new):
                    return (NEWTON_FAILED, t, steps)
                dq = (l_new - l_end) * alpha
                q2 = q2 + 2.0 * dq * q1 + dq * dq * q0
                q1 = q1 + dq * q0
                l_end = l_new
            for i in range(lo_p, hi_p + 1):
                n[i] = n_work[i]
            lo__41 = lo_p
            hi__41 = hi_p
            while lo__41 <= hi__41 and abs(n[lo__41]) <= N_TINY:
                lo__41 += 1
            while hi__41 >= lo__41 and abs(n[hi__41]) <= N_TINY:
                hi__41 -= 1
            return__41 = (lo__41, hi__41)
            lo, hi = return__41
            v_prev = (l_end - l) / h
            l = l_end
            a = a_new
            steps += 1
            y[0], y[1], y[2], y[3], y[4] = (a, q0, q1, q2, l)
            shift__42 = (l - l_m0) * alpha
            mu__43 = p[MU]
            return__43 = mu__43 + a * (1.0 - mu__43)
            s__42 = return__43
            g1__42, g2__42, g3__42 = (s__42 * p[G1], s__42 * p[G2], s__42 * p[G3])
            cycling__42 = 0.0
            forced__42 = 0.0
            for i__42 in range(lo_p, hi_p + 1):
                xi__44 = xi0[i__42] + shift__42
                n__44 = n[i__42]
                lo__44 = xi__44 - 0.5 * dxi
                hi__44 = xi__44 + 0.5 * dxi
                mid__44 = fmax(fmin(1.0, hi__44), lo__44)
                return__45 = where(mid__44 < 0.0, g2__42 * mid__44, where(mid__44 < 1.0, 0.5 * g1__42 * mid__44 * mid__44, 0.5 * g1__42 * mid__44 * mid__44 + 0.5 * g3__42 * (mid__44 - 1.0) * (mid__44 - 1.0)))
                return__46 = where(lo__44 < 0.0, g2__42 * lo__44, where(lo__44 < 1.0, 0.5 * g1__42 * lo__44 * lo__44, 0.5 * g1__42 * lo__44 * lo__44 + 0.5 * g3__42 * (lo__44 - 1.0) * (lo__44 - 1.0)))
                cycling__44 = return__45 - return__46
                return__47 = where(hi__44 < 0.0, g2__42 * hi__44, where(hi__44 < 1.0, 0.5 * g1__42 * hi__44 * hi__44, 0.5 * g1__42 * hi__44 * hi__44 + 0.5 * g3__42 * (hi__44 - 1.0) * (hi__44 - 1.0)))
                return__48 = where(mid__44 < 0.0, g2__42 * mid__44, where(mid__44 < 1.0, 0.5 * g1__42 * mid__44 * mid__44, 0.5 * g1__42 * mid__44 * mid__44 + 0.5 * g3__42 * (mid__44 - 1.0) * (mid__44 - 1.0)))
                forced__44 = return__47 - return__48
                return__44 = (cycling__44 * n__44, forced__44 * n__44)
                c__42, f__42 = return__44
                cycling__42 += c__42
                forced__42 += f__42
            return__42 = (cycling__42, forced__42)
            y[5], y[6] = return__42
            y[7] = v_prev
            if not (math.isfinite(q1) and math.isfinite(l)):
                return (NOT_FINITE, t_end, steps)
            while j < n_out and t_out[j] <= t_end:
                w = (t_out[j] - t_prev) / (t_end - t_prev)
                for c in range(8):
                    x_out[j, c] = y_prev[c] + w * (y[c] - y_prev[c])
                j += 1
            t_prev = t_end
            y_prev[:] = y
    return (OK, segments[-1], steps)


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
        height__9 = p[PENNATION_H]
        s__9 = height__9 / l
        return__9 = sqrt(fmax(1.0 - s__9 * s__9, MIN_COSINE * MIN_COSINE))
        return__8 = return__9
        return__7 = (l_mt - l * return__8 - p[SE_SLACK]) / p[SE_SLACK]
        eps__6 = return__7
        value__10 = p[F_MAX]
        toe_strain__11 = p[SE_TOE_STRAIN]
        toe_force__11 = p[SE_TOE_FORCE]
        stiffness__11 = p[SE_STIFFNESS]
        shape__11 = p[SE_SHAPE]
        exp_shape__11 = p[SE_EXP_SHAPE]
        toe__11 = toe_force__11 / (exp_shape__11 - 1.0) * (exp(shape__11 * fmin(eps__6, toe_strain__11) / toe_strain__11) - 1.0)
        linear__11 = toe_force__11 + stiffness__11 * (eps__6 - toe_strain__11)
        return__11 = where(eps__6 <= 0.0, 0.0, where(eps__6 < toe_strain__11, toe__11, linear__11))
        return__6 = value__10 * return__11
        g = return__6 - f_pe * c - f_ce * c - r0
        eps = (l_mt - l * c - p[SE_SLACK]) / p[SE_SLACK]
        if eps <= 0.0:
            k_t = 0.0
        else:
            value__12 = p[F_MAX]
            toe_strain__13 = p[SE_TOE_STRAIN]
            toe_force__13 = p[SE_TOE_FORCE]
            stiffness__13 = p[SE_STIFFNESS]
            shape__13 = p[SE_SHAPE]
            exp_shape__14 = exp(shape__13)
            toe__14 = shape__13 / toe_strain__13 * toe_force__13 / (exp_shape__14 - 1.0) * exp(shape__13 * fmin(eps, toe_strain__13) / toe_strain__13)
            return__14 = where(eps < toe_strain__13, toe__14, stiffness__13)
            return__13 = return__14
            k_t = value__12 * return__13 / p[SE_SLACK]
        l_opt__15 = p[L_OPT]
        f_max__15 = p[F_MAX]
        slack__15 = p[PE_SLACK]
        max_length__15 = p[PE_MAX]
        return__16 = f_max__15 / ipow((max_length__15 - slack__15) * l_opt__15, 2)
        k0__15 = return__16
        d__15 = l - slack__15 * l_opt__15
        if 0.0 > 0.0:
            w__15 = 0.0 * l_opt__15
            r__15 = sqrt(d__15 * d__15 + w__15 * w__15)
            return__15 = k0__15 * (d__15 + r__15) * 0.5 * (1.0 + d__15 / r__15)
        else:
            return__15 = where(d__15 > 0.0, 2.0 * k0__15 * d__15, 0.0)
        k_p = return__15
        return__17 = (1.0 - c * c) / (c * c)
        tan2 = return__17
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
