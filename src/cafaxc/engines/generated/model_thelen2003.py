# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'thelen2003'.

The equations, the integrator and the stage functions, flattened (`cafaxc.engines.flatten`) at build time;
docs/design.md §8 says how to read them.
"""
import numpy as _np
import numba as _numba
from cafaxc.ops import register_jitable as _register_jitable
from cafaxc.engines.kernel_io import BatchOutput
from cafaxc.engines.kernel_io import KernelInputs
from cafaxc.engines.kernel_io import RunEnd
from cafaxc.engines.kernel_io import RunTables
from cafaxc.ops import borrowed
from cafaxc.ops import empty
from cafaxc.ops import exp
from cafaxc.ops import fmax
from cafaxc.ops import fmin
from cafaxc.ops import ipow
from cafaxc.ops import max2
from cafaxc.ops import min2
from cafaxc.ops import sin
from cafaxc.ops import sqrt
from cafaxc.ops import where
import numba
import numpy as np

SOURCES = {  # SHA-256 (16 hex digits) of each file these kernels were generated from
    'engines/codegen.py': '28de142e31a9ed08',
    'engines/dopri.py': 'db61a4d4bedbf45d',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/kernel_io.py': '62f226ac8d0d3090',
    'engines/kernel_specs.py': 'b925187518475d1f',
    'equations/activation.py': '7923c538ddcbc012',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'equations/thelen.py': 'c015f66f789e0266',
    'models/class_parameters.py': '9a74caa5ce180903',
    'models/stages.py': '554aba5630530bd4',
    'models/thelen.py': '7d480950ca15a993',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
AF = 43
A_MIN = 38
FLEN = 44
FV_THRESHOLD = 45
F_MAX = 0
K_ACTIVE = 41
K_PASSIVE = 42
L_MIN = 46
L_MT0 = 32
L_OPT = 1
MAXIMAL = 29
MAX_MUSCLE_STRAIN = 40
MAX_TENDON_STRAIN = 39
MIN_COSINE = 0.1
MOMENT_ARM = 33
NOT_FINITE = 2
OK = 0
PENNATION_H = 34
RELAX_GAP = 1e-14
RELAX_STABLE = 3.0
RELAX_STEP = 1.0
SE_EXP_SHAPE = 36
SE_SHAPE = 14
SE_SLACK = 10
SE_STIFFNESS = 13
SE_TOE_FORCE = 12
SE_TOE_STRAIN = 11
STEP_TOO_SMALL = 1
SWITCH_MARGIN = 0.01
SWITCH_TRIES = 3
SWITCH_WIDTH = 31
TAU_ACT = 21
TAU_DEACT = 22
TENDON_TOE_FORCE = 0.33
TENDON_TOE_SHAPE = 3.0
TOO_MANY_STEPS = 3
V_MAX = 3
_A = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], [0.075, 0.225, 0.0, 0.0, 0.0, 0.0], [0.9777777777777777, -3.7333333333333334, 3.5555555555555554, 0.0, 0.0, 0.0], [2.9525986892242035, -11.595793324188385, 9.822892851699436, -0.2908093278463649, 0.0, 0.0], [2.8462752525252526, -10.757575757575758, 8.906422717743473, 0.2784090909090909, -0.2735313036020583, 0.0], [0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096]], _np.float64)
_B = _np.array([0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096, 0.0], _np.float64)
_C = _np.array([0.0, 0.2, 0.3, 0.8, 0.8888888888888888, 1.0, 1.0], _np.float64)
_E = _np.array([-0.0012326388888888888, 0.0, 0.0042527702905061394, -0.03697916666666667, 0.05086379716981132, -0.0419047619047619, 0.025], _np.float64)
_P = _np.array([[1.0, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835], [0.0, 0.0, 0.0, 0.0], [0.0, 4.023133379230305, -6.249321565289, 2.675424484351598], [0.0, -3.7324019615885042, 10.068970589843675, -5.685526961588504], [0.0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912], [0.0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455], [0.0, 1.3824689317781436, -3.764937863556287, 2.382468931778144]], _np.float64)
n = 2
n_muscle = 2
relax = _np.array([[0, 47, 48]], _np.int64)
segment = False
segment_1 = True
steps = 128
whole_range_first = True


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def simulate_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
    n = x0.size
    work = empty((9, n))
    x_own = work[0]
    x, k, xs, p = (borrowed(x_own), borrowed(work[1:8]), borrowed(work[8]), borrowed(p))
    for i in range(n):
        x[i] = x0[i]
    x_new = empty(n)
    err = empty(n)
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
        return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            system_thelen_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__2 = k[0]
            span__2 = t_hi - t
            n__2 = x.size
            d0__2 = 0.0
            d1__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d0__2 += ipow(x[i__2] / sc__2, 2)
                d1__2 += ipow(f0__2[i__2] / sc__2, 2)
            d0__2 = np.sqrt(d0__2 / n__2)
            d1__2 = np.sqrt(d1__2 / n__2)
            h0__2 = 1e-06 if d0__2 < 1e-05 or d1__2 < 1e-05 else 0.01 * d0__2 / d1__2
            h0__2 = min2(min2(h0__2, span__2), h_max)
            x1__2 = empty(n__2)
            for i__2 in range(n__2):
                x1__2[i__2] = x[i__2] + h0__2 * f0__2[i__2]
            f1__2 = empty(n__2)
            system_thelen_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
            d2__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d2__2 += ipow((f1__2[i__2] - f0__2[i__2]) / sc__2, 2)
            d2__2 = np.sqrt(d2__2 / n__2) / h0__2
            if d1__2 <= 1e-15 and d2__2 <= 1e-15:
                h1__2 = max2(1e-06, h0__2 * 0.001)
            else:
                h1__2 = (0.01 / max2(d1__2, d2__2)) ** 0.2
            return__2 = min2(min2(min2(100 * h0__2, h1__2), span__2), h_max)
            h = return__2
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__3 = k[0]
            blended__3 = p[SWITCH_WIDTH] > 0.0
            h__3 = np.inf
            for r__3 in range(relax.shape[0]):
                rate__3 = f0__3[relax[r__3, 0]]
                tau_rise__3 = p[relax[r__3, 1]]
                tau_fall__3 = p[relax[r__3, 2]]
                tau_min__3 = min2(tau_rise__3, tau_fall__3)
                if abs(rate__3) * max2(tau_rise__3, tau_fall__3) > RELAX_GAP:
                    tau__3 = tau_min__3 if blended__3 else tau_rise__3 if rate__3 > 0.0 else tau_fall__3
                    cap__3 = RELAX_STEP * tau__3
                    if relax[r__3, 0] == d:
                        cap__3 = max2(cap__3, RELAX_STABLE * tau_min__3)
                    h__3 = min2(h__3, cap__3)
                else:
                    h__3 = min2(h__3, RELAX_STABLE * tau_min__3)
            h = min2(h, h__3)
            h_free = h
            if t + h >= t_hi or t + 1.01 * h >= t_hi:
                h = t_hi - t
                last = True
            if h < 1e-14 * max2(1.0, abs(t)):
                return RunEnd(STEP_TOO_SMALL, t, x_own)
            for s in range(1, 7):
                for i in range(n):
                    acc = x[i]
                    for m in range(s):
                        acc += h * _A[s, m] * k[m, i]
                    xs[i] = acc
                ts = t_hi if last and _C[s] == 1.0 else t + _C[s] * h
                if d >= 0:
                    if ts != d_ts:
                        d_ts = ts
                        elapsed__4 = ts - t_lo
                        return__4 = d_target + (d0 - d_target) * exp(-elapsed__4 / d_tau)
                        d_value = return__4
                    xs[d] = d_value
                system_thelen_rhs(ts, t_lo, xs, p, inp, k[s])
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
                if t_new == d_ts:
                    x_new[d] = d_value
                else:
                    elapsed__5 = t_new - t_lo
                    return__5 = d_target + (d0 - d_target) * exp(-elapsed__5 / d_tau)
                    x_new[d] = return__5
                err[d] = 0.0
            if finite:
                s__6 = 0.0
                for i__6 in range(x.size):
                    sc__6 = atol + rtol * max2(abs(x[i__6]), abs(x_new[i__6]))
                    s__6 += ipow(err[i__6] / sc__6, 2)
                return__6 = np.sqrt(s__6 / x.size)
                en = return__6
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__7 = 1.0
                for r__7 in range(relax.shape[0]):
                    i__7 = relax[r__7, 0]
                    if i__7 != d:
                        a0__7 = k[0, i__7]
                        a1__7 = k[6, i__7]
                        if a0__7 > 0.0 and a1__7 < 0.0 or (a0__7 < 0.0 and a1__7 > 0.0):
                            g0__7 = a0__7 * (p[relax[r__7, 1]] if a0__7 > 0.0 else p[relax[r__7, 2]])
                            g1__7 = a1__7 * (p[relax[r__7, 1]] if a1__7 > 0.0 else p[relax[r__7, 2]])
                            theta__7 = min2(theta__7, g0__7 / (g0__7 - g1__7))
                theta = theta__7
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__8 = (t_out[j] - t) / h
                    return__9 = theta__8 * (_P[0, 0] + theta__8 * (_P[0, 1] + theta__8 * (_P[0, 2] + theta__8 * _P[0, 3])))
                    return__10 = theta__8 * (_P[1, 0] + theta__8 * (_P[1, 1] + theta__8 * (_P[1, 2] + theta__8 * _P[1, 3])))
                    return__11 = theta__8 * (_P[2, 0] + theta__8 * (_P[2, 1] + theta__8 * (_P[2, 2] + theta__8 * _P[2, 3])))
                    return__12 = theta__8 * (_P[3, 0] + theta__8 * (_P[3, 1] + theta__8 * (_P[3, 2] + theta__8 * _P[3, 3])))
                    return__13 = theta__8 * (_P[4, 0] + theta__8 * (_P[4, 1] + theta__8 * (_P[4, 2] + theta__8 * _P[4, 3])))
                    return__14 = theta__8 * (_P[5, 0] + theta__8 * (_P[5, 1] + theta__8 * (_P[5, 2] + theta__8 * _P[5, 3])))
                    return__15 = theta__8 * (_P[6, 0] + theta__8 * (_P[6, 1] + theta__8 * (_P[6, 2] + theta__8 * _P[6, 3])))
                    return__8 = (return__9, return__10, return__11, return__12, return__13, return__14, return__15)
                    q0, q1, q2, q3, q4, q5, q6 = return__8
                    for i in range(n):
                        if i != d:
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
                        elapsed__16 = t_out[j] - t_lo
                        return__16 = d_target + (d0 - d_target) * exp(-elapsed__16 / d_tau)
                        x_out[j, d] = return__16
                    j += 1
                t = t_new
                for i in range(n):
                    x[i] = x_new[i]
                    k[0, i] = k[6, i]
                steps += 1
                stats[0] += 1
                fac = 5.0 if en == 0.0 else min2(5.0, max2(0.2, 0.9 * en ** (-0.2)))
                h = min2(h * fac, h_max)
                if last:
                    h = max2(h, h_free)
            else:
                stats[1] += 1
                if not finite:
                    if h < 1e-12:
                        return RunEnd(NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__17, forces__17 = (out.l_mt, out.forces)
    if segment:
        for i__17 in range(x_out.shape[0]):
            angle__18 = x_out[i__17, n_muscle]
            l_mt0__18 = p[L_MT0]
            moment_arm__18 = p[MOMENT_ARM]
            return__18 = l_mt0__18 + moment_arm__18 * angle__18
            l_mt__17[i__17] = return__18
    x_out__19 = x_out
    p__19 = p
    x_out__19, p__19 = (borrowed(x_out__19), borrowed(p__19))
    for i__19 in range(x_out__19.shape[0]):
        x__20 = x_out__19[i__19]
        l_mt__20 = l_mt__17[i__19]
        l_state__21 = x__20[1]
        l_m__21 = fmax(l_state__21, p__19[L_MIN])
        s__21 = p__19[PENNATION_H] / l_m__21
        cos_a__21 = sqrt(1.0 - s__21 * s__21)
        return__21 = (l_m__21, cos_a__21, (l_mt__20 - l_m__21 * cos_a__21 - p__19[SE_SLACK]) / p__19[SE_SLACK])
        l_m__20, cos_a__20, strain__20 = return__21
        max_tendon_strain__22 = p__19[MAX_TENDON_STRAIN]
        e3__23 = exp(TENDON_TOE_SHAPE)
        return__23 = 99.0 * max_tendon_strain__22 * e3__23 / (166.0 * e3__23 - 67.0)
        toe_strain__22 = return__23
        toe__22 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__20, toe_strain__22) / toe_strain__22) - 1.0)
        linear__22 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__22 - toe_strain__22) * (strain__20 - toe_strain__22)
        return__22 = where(strain__20 > toe_strain__22, linear__22, where(strain__20 > 0.0, toe__22, 0.0))
        f_t__20 = return__22
        lam__24 = l_m__20 / p__19[L_OPT]
        max_muscle_strain__24 = p__19[MAX_MUSCLE_STRAIN]
        k_shape_passive__24 = p__19[K_PASSIVE]
        value__24 = (exp(k_shape_passive__24 * (fmax(lam__24, 1.0) - 1.0) / max_muscle_strain__24) - 1.0) / (exp(k_shape_passive__24) - 1.0)
        return__24 = where(lam__24 > 1.0, value__24, 0.0)
        f_pe__20 = return__24
        return__20 = (p__19[F_MAX] * f_t__20, p__19[F_MAX] * f_pe__20, p__19[F_MAX] * (f_t__20 / cos_a__20 - f_pe__20))
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def system_thelen_rhs(t, t_lo, x, p, inp, out):
    breaks__1 = inp.u_breaks
    coef__1 = inp.u_coefficients
    lo__2 = 0
    hi__2 = breaks__1.size
    right__2 = t <= t_lo
    while hi__2 - lo__2 > 1:
        mid__2 = (lo__2 + hi__2) // 2
        if breaks__1[mid__2] < t or (right__2 and breaks__1[mid__2] == t):
            lo__2 = mid__2
        else:
            hi__2 = mid__2
    k__1 = lo__2
    s__1 = t - breaks__1[k__1]
    value__1 = coef__1[k__1, 0] + s__1 * (coef__1[k__1, 1] + s__1 * (coef__1[k__1, 2] + s__1 * coef__1[k__1, 3]))
    slope__1 = coef__1[k__1, 1] + s__1 * (2.0 * coef__1[k__1, 2] + 3.0 * s__1 * coef__1[k__1, 3])
    return__1 = (value__1, slope__1)
    u, _ = return__1
    breaks__3 = inp.mtu_breaks
    coef__3 = inp.mtu_coefficients
    lo__4 = 0
    hi__4 = breaks__3.size
    right__4 = t <= t_lo
    while hi__4 - lo__4 > 1:
        mid__4 = (lo__4 + hi__4) // 2
        if breaks__3[mid__4] < t or (right__4 and breaks__3[mid__4] == t):
            lo__4 = mid__4
        else:
            hi__4 = mid__4
    k__3 = lo__4
    s__3 = t - breaks__3[k__3]
    value__3 = coef__3[k__3, 0] + s__3 * (coef__3[k__3, 1] + s__3 * (coef__3[k__3, 2] + s__3 * coef__3[k__3, 3]))
    slope__3 = coef__3[k__3, 1] + s__3 * (2.0 * coef__3[k__3, 2] + 3.0 * s__3 * coef__3[k__3, 3])
    return__3 = (value__3, slope__3)
    l_mt, v_mt = return__3
    a__5, l_m__5 = (x[0], x[1])
    tau_act__6 = p[TAU_ACT]
    tau_deact__6 = p[TAU_DEACT]
    a_min__6 = p[A_MIN]
    a_c__6 = fmin(fmax(a__5, a_min__6), 1.0)
    factor__6 = 0.5 + 1.5 * a_c__6
    tau__6 = where(u > a_c__6, tau_act__6 * factor__6, tau_deact__6 / factor__6)
    return__6 = (u - a_c__6) / tau__6
    rate__5 = return__6
    flag__7 = p[MAXIMAL]
    return__7 = flag__7 > 0.5
    value__8 = where(return__7, 0.0, rate__5)
    l_m__10 = fmax(l_m__5, p[L_MIN])
    s__10 = p[PENNATION_H] / l_m__10
    cos_a__10 = sqrt(1.0 - s__10 * s__10)
    return__10 = (l_m__10, cos_a__10, (l_mt - l_m__10 * cos_a__10 - p[SE_SLACK]) / p[SE_SLACK])
    l_m__9, cos_a__9, strain__9 = return__10
    lam__9 = l_m__9 / p[L_OPT]
    max_tendon_strain__11 = p[MAX_TENDON_STRAIN]
    e3__12 = exp(TENDON_TOE_SHAPE)
    return__12 = 99.0 * max_tendon_strain__11 * e3__12 / (166.0 * e3__12 - 67.0)
    toe_strain__11 = return__12
    toe__11 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__9, toe_strain__11) / toe_strain__11) - 1.0)
    linear__11 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__11 - toe_strain__11) * (strain__9 - toe_strain__11)
    return__11 = where(strain__9 > toe_strain__11, linear__11, where(strain__9 > 0.0, toe__11, 0.0))
    value__13 = return__11 / cos_a__9
    max_muscle_strain__14 = p[MAX_MUSCLE_STRAIN]
    k_shape_passive__14 = p[K_PASSIVE]
    value__14 = (exp(k_shape_passive__14 * (fmax(lam__9, 1.0) - 1.0) / max_muscle_strain__14) - 1.0) / (exp(k_shape_passive__14) - 1.0)
    return__14 = where(lam__9 > 1.0, value__14, 0.0)
    force__9 = value__13 - return__14
    a_c__9 = fmin(fmax(a__5, p[A_MIN]), 1.0)
    k_shape_active__15 = p[K_ACTIVE]
    return__15 = exp(-(lam__9 - 1.0) * (lam__9 - 1.0) / k_shape_active__15)
    af__16 = p[AF]
    flen__16 = p[FLEN]
    threshold__16 = p[FV_THRESHOLD]
    afl__16 = a_c__9 * return__15
    eccentric_end__16 = threshold__16 * flen__16 * afl__16
    fm0__16 = where(force__9 <= 0.0, 0.0, fmin(force__9, eccentric_end__16))
    shortening__16 = fm0__16 <= afl__16
    b__16 = where(shortening__16, afl__16 + fm0__16 / af__16, (2.0 + 2.0 / af__16) * (afl__16 * flen__16 - fm0__16) / (flen__16 - 1.0))
    db__16 = where(shortening__16, 1.0 / af__16, -(2.0 + 2.0 / af__16) / (flen__16 - 1.0))
    scale__16 = 0.25 + 0.75 * a_c__9
    v0__16 = scale__16 * (fm0__16 - afl__16) / b__16
    slope__16 = scale__16 / b__16 - scale__16 * (fm0__16 - afl__16) * db__16 / (b__16 * b__16)
    return__16 = v0__16 + slope__16 * (force__9 - fm0__16)
    v_n__9 = return__16
    v__9 = v_n__9 * p[V_MAX] * p[L_OPT]
    return__9 = where(l_m__5 <= p[L_MIN], fmax(v__9, 0.0), v__9)
    return__5 = (value__8, return__9)
    d = return__5
    for i in range(len(d)):
        out[i] = d[i]


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_prescribed(x0s, t_out, segments, smooth, ps, inp, mtu_coefficients, rtol, atol, h_max, max_steps, x_out, l_mt, forces):
    m = ps.shape[0]
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        rows = x_out[i]
        fill_nan(rows)
        member_inp = KernelInputs(inp.u_breaks, inp.u_coefficients, inp.mtu_breaks, mtu_coefficients[i], inp.segment)
        end = dopri5_finish_thelen2003_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_thelen2003_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
    n = x0.size
    work = empty((9, n))
    x_own = work[0]
    x, k, xs, p = (borrowed(x_own), borrowed(work[1:8]), borrowed(work[8]), borrowed(p))
    for i in range(n):
        x[i] = x0[i]
    x_new = empty(n)
    err = empty(n)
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
        return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            system_thelen_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__2 = k[0]
            span__2 = t_hi - t
            n__2 = x.size
            d0__2 = 0.0
            d1__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d0__2 += ipow(x[i__2] / sc__2, 2)
                d1__2 += ipow(f0__2[i__2] / sc__2, 2)
            d0__2 = np.sqrt(d0__2 / n__2)
            d1__2 = np.sqrt(d1__2 / n__2)
            h0__2 = 1e-06 if d0__2 < 1e-05 or d1__2 < 1e-05 else 0.01 * d0__2 / d1__2
            h0__2 = min2(min2(h0__2, span__2), h_max)
            x1__2 = empty(n__2)
            for i__2 in range(n__2):
                x1__2[i__2] = x[i__2] + h0__2 * f0__2[i__2]
            f1__2 = empty(n__2)
            system_thelen_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
            d2__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d2__2 += ipow((f1__2[i__2] - f0__2[i__2]) / sc__2, 2)
            d2__2 = np.sqrt(d2__2 / n__2) / h0__2
            if d1__2 <= 1e-15 and d2__2 <= 1e-15:
                h1__2 = max2(1e-06, h0__2 * 0.001)
            else:
                h1__2 = (0.01 / max2(d1__2, d2__2)) ** 0.2
            return__2 = min2(min2(min2(100 * h0__2, h1__2), span__2), h_max)
            h = return__2
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__3 = k[0]
            blended__3 = p[SWITCH_WIDTH] > 0.0
            h__3 = np.inf
            for r__3 in range(relax.shape[0]):
                rate__3 = f0__3[relax[r__3, 0]]
                tau_rise__3 = p[relax[r__3, 1]]
                tau_fall__3 = p[relax[r__3, 2]]
                tau_min__3 = min2(tau_rise__3, tau_fall__3)
                if abs(rate__3) * max2(tau_rise__3, tau_fall__3) > RELAX_GAP:
                    tau__3 = tau_min__3 if blended__3 else tau_rise__3 if rate__3 > 0.0 else tau_fall__3
                    cap__3 = RELAX_STEP * tau__3
                    if relax[r__3, 0] == d:
                        cap__3 = max2(cap__3, RELAX_STABLE * tau_min__3)
                    h__3 = min2(h__3, cap__3)
                else:
                    h__3 = min2(h__3, RELAX_STABLE * tau_min__3)
            h = min2(h, h__3)
            h_free = h
            if t + h >= t_hi or t + 1.01 * h >= t_hi:
                h = t_hi - t
                last = True
            if h < 1e-14 * max2(1.0, abs(t)):
                return RunEnd(STEP_TOO_SMALL, t, x_own)
            for s in range(1, 7):
                for i in range(n):
                    acc = x[i]
                    for m in range(s):
                        acc += h * _A[s, m] * k[m, i]
                    xs[i] = acc
                ts = t_hi if last and _C[s] == 1.0 else t + _C[s] * h
                if d >= 0:
                    if ts != d_ts:
                        d_ts = ts
                        elapsed__4 = ts - t_lo
                        return__4 = d_target + (d0 - d_target) * exp(-elapsed__4 / d_tau)
                        d_value = return__4
                    xs[d] = d_value
                system_thelen_rhs(ts, t_lo, xs, p, inp, k[s])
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
                if t_new == d_ts:
                    x_new[d] = d_value
                else:
                    elapsed__5 = t_new - t_lo
                    return__5 = d_target + (d0 - d_target) * exp(-elapsed__5 / d_tau)
                    x_new[d] = return__5
                err[d] = 0.0
            if finite:
                s__6 = 0.0
                for i__6 in range(x.size):
                    sc__6 = atol + rtol * max2(abs(x[i__6]), abs(x_new[i__6]))
                    s__6 += ipow(err[i__6] / sc__6, 2)
                return__6 = np.sqrt(s__6 / x.size)
                en = return__6
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__7 = 1.0
                for r__7 in range(relax.shape[0]):
                    i__7 = relax[r__7, 0]
                    if i__7 != d:
                        a0__7 = k[0, i__7]
                        a1__7 = k[6, i__7]
                        if a0__7 > 0.0 and a1__7 < 0.0 or (a0__7 < 0.0 and a1__7 > 0.0):
                            g0__7 = a0__7 * (p[relax[r__7, 1]] if a0__7 > 0.0 else p[relax[r__7, 2]])
                            g1__7 = a1__7 * (p[relax[r__7, 1]] if a1__7 > 0.0 else p[relax[r__7, 2]])
                            theta__7 = min2(theta__7, g0__7 / (g0__7 - g1__7))
                theta = theta__7
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__8 = (t_out[j] - t) / h
                    return__9 = theta__8 * (_P[0, 0] + theta__8 * (_P[0, 1] + theta__8 * (_P[0, 2] + theta__8 * _P[0, 3])))
                    return__10 = theta__8 * (_P[1, 0] + theta__8 * (_P[1, 1] + theta__8 * (_P[1, 2] + theta__8 * _P[1, 3])))
                    return__11 = theta__8 * (_P[2, 0] + theta__8 * (_P[2, 1] + theta__8 * (_P[2, 2] + theta__8 * _P[2, 3])))
                    return__12 = theta__8 * (_P[3, 0] + theta__8 * (_P[3, 1] + theta__8 * (_P[3, 2] + theta__8 * _P[3, 3])))
                    return__13 = theta__8 * (_P[4, 0] + theta__8 * (_P[4, 1] + theta__8 * (_P[4, 2] + theta__8 * _P[4, 3])))
                    return__14 = theta__8 * (_P[5, 0] + theta__8 * (_P[5, 1] + theta__8 * (_P[5, 2] + theta__8 * _P[5, 3])))
                    return__15 = theta__8 * (_P[6, 0] + theta__8 * (_P[6, 1] + theta__8 * (_P[6, 2] + theta__8 * _P[6, 3])))
                    return__8 = (return__9, return__10, return__11, return__12, return__13, return__14, return__15)
                    q0, q1, q2, q3, q4, q5, q6 = return__8
                    for i in range(n):
                        if i != d:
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
                        elapsed__16 = t_out[j] - t_lo
                        return__16 = d_target + (d0 - d_target) * exp(-elapsed__16 / d_tau)
                        x_out[j, d] = return__16
                    j += 1
                t = t_new
                for i in range(n):
                    x[i] = x_new[i]
                    k[0, i] = k[6, i]
                steps += 1
                stats[0] += 1
                fac = 5.0 if en == 0.0 else min2(5.0, max2(0.2, 0.9 * en ** (-0.2)))
                h = min2(h * fac, h_max)
                if last:
                    h = max2(h, h_free)
            else:
                stats[1] += 1
                if not finite:
                    if h < 1e-12:
                        return RunEnd(NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__17, forces__17 = (out.l_mt, out.forces)
    if segment:
        for i__17 in range(x_out.shape[0]):
            angle__18 = x_out[i__17, n_muscle]
            l_mt0__18 = p[L_MT0]
            moment_arm__18 = p[MOMENT_ARM]
            return__18 = l_mt0__18 + moment_arm__18 * angle__18
            l_mt__17[i__17] = return__18
    x_out__19 = x_out
    p__19 = p
    x_out__19, p__19 = (borrowed(x_out__19), borrowed(p__19))
    for i__19 in range(x_out__19.shape[0]):
        x__20 = x_out__19[i__19]
        l_mt__20 = l_mt__17[i__19]
        l_state__21 = x__20[1]
        l_m__21 = fmax(l_state__21, p__19[L_MIN])
        s__21 = p__19[PENNATION_H] / l_m__21
        cos_a__21 = sqrt(1.0 - s__21 * s__21)
        return__21 = (l_m__21, cos_a__21, (l_mt__20 - l_m__21 * cos_a__21 - p__19[SE_SLACK]) / p__19[SE_SLACK])
        l_m__20, cos_a__20, strain__20 = return__21
        max_tendon_strain__22 = p__19[MAX_TENDON_STRAIN]
        e3__23 = exp(TENDON_TOE_SHAPE)
        return__23 = 99.0 * max_tendon_strain__22 * e3__23 / (166.0 * e3__23 - 67.0)
        toe_strain__22 = return__23
        toe__22 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__20, toe_strain__22) / toe_strain__22) - 1.0)
        linear__22 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__22 - toe_strain__22) * (strain__20 - toe_strain__22)
        return__22 = where(strain__20 > toe_strain__22, linear__22, where(strain__20 > 0.0, toe__22, 0.0))
        f_t__20 = return__22
        lam__24 = l_m__20 / p__19[L_OPT]
        max_muscle_strain__24 = p__19[MAX_MUSCLE_STRAIN]
        k_shape_passive__24 = p__19[K_PASSIVE]
        value__24 = (exp(k_shape_passive__24 * (fmax(lam__24, 1.0) - 1.0) / max_muscle_strain__24) - 1.0) / (exp(k_shape_passive__24) - 1.0)
        return__24 = where(lam__24 > 1.0, value__24, 0.0)
        f_pe__20 = return__24
        return__20 = (p__19[F_MAX] * f_t__20, p__19[F_MAX] * f_pe__20, p__19[F_MAX] * (f_t__20 / cos_a__20 - f_pe__20))
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def fill_nan(rows):
    for j in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            rows[j, k] = np.nan


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def evaluate_prescribed(t, x, p, inp):
    out = empty(x.size)
    system_thelen_rhs(t, t, x, p, inp, out)
    return out


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_each_prescribed(x0s, t_out, segments, smooth, seg_off, ps, u_breaks, u_coef, u_off, m_breaks, m_coef, m_off, seg_vecs, rtol, atol, h_max, max_steps, x_out, l_mt, forces):
    m = ps.shape[0]
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        rows = x_out[i]
        fill_nan(rows)
        member_inp = KernelInputs(u_breaks[u_off[i]:u_off[i + 1]], u_coef[u_off[i]:u_off[i + 1]], m_breaks[m_off[i]:m_off[i + 1]], m_coef[m_off[i]:m_off[i + 1]], seg_vecs[i])
        lo, hi = (seg_off[i], seg_off[i + 1])
        end = dopri5_finish_thelen2003_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def simulate_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
    n = x0.size
    work = empty((9, n))
    x_own = work[0]
    x, k, xs, p = (borrowed(x_own), borrowed(work[1:8]), borrowed(work[8]), borrowed(p))
    for i in range(n):
        x[i] = x0[i]
    x_new = empty(n)
    err = empty(n)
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
        return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            segment_system_thelen_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__2 = k[0]
            span__2 = t_hi - t
            n__2 = x.size
            d0__2 = 0.0
            d1__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d0__2 += ipow(x[i__2] / sc__2, 2)
                d1__2 += ipow(f0__2[i__2] / sc__2, 2)
            d0__2 = np.sqrt(d0__2 / n__2)
            d1__2 = np.sqrt(d1__2 / n__2)
            h0__2 = 1e-06 if d0__2 < 1e-05 or d1__2 < 1e-05 else 0.01 * d0__2 / d1__2
            h0__2 = min2(min2(h0__2, span__2), h_max)
            x1__2 = empty(n__2)
            for i__2 in range(n__2):
                x1__2[i__2] = x[i__2] + h0__2 * f0__2[i__2]
            f1__2 = empty(n__2)
            segment_system_thelen_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
            d2__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d2__2 += ipow((f1__2[i__2] - f0__2[i__2]) / sc__2, 2)
            d2__2 = np.sqrt(d2__2 / n__2) / h0__2
            if d1__2 <= 1e-15 and d2__2 <= 1e-15:
                h1__2 = max2(1e-06, h0__2 * 0.001)
            else:
                h1__2 = (0.01 / max2(d1__2, d2__2)) ** 0.2
            return__2 = min2(min2(min2(100 * h0__2, h1__2), span__2), h_max)
            h = return__2
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__3 = k[0]
            blended__3 = p[SWITCH_WIDTH] > 0.0
            h__3 = np.inf
            for r__3 in range(relax.shape[0]):
                rate__3 = f0__3[relax[r__3, 0]]
                tau_rise__3 = p[relax[r__3, 1]]
                tau_fall__3 = p[relax[r__3, 2]]
                tau_min__3 = min2(tau_rise__3, tau_fall__3)
                if abs(rate__3) * max2(tau_rise__3, tau_fall__3) > RELAX_GAP:
                    tau__3 = tau_min__3 if blended__3 else tau_rise__3 if rate__3 > 0.0 else tau_fall__3
                    cap__3 = RELAX_STEP * tau__3
                    if relax[r__3, 0] == d:
                        cap__3 = max2(cap__3, RELAX_STABLE * tau_min__3)
                    h__3 = min2(h__3, cap__3)
                else:
                    h__3 = min2(h__3, RELAX_STABLE * tau_min__3)
            h = min2(h, h__3)
            h_free = h
            if t + h >= t_hi or t + 1.01 * h >= t_hi:
                h = t_hi - t
                last = True
            if h < 1e-14 * max2(1.0, abs(t)):
                return RunEnd(STEP_TOO_SMALL, t, x_own)
            for s in range(1, 7):
                for i in range(n):
                    acc = x[i]
                    for m in range(s):
                        acc += h * _A[s, m] * k[m, i]
                    xs[i] = acc
                ts = t_hi if last and _C[s] == 1.0 else t + _C[s] * h
                if d >= 0:
                    if ts != d_ts:
                        d_ts = ts
                        elapsed__4 = ts - t_lo
                        return__4 = d_target + (d0 - d_target) * exp(-elapsed__4 / d_tau)
                        d_value = return__4
                    xs[d] = d_value
                segment_system_thelen_rhs(ts, t_lo, xs, p, inp, k[s])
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
                if t_new == d_ts:
                    x_new[d] = d_value
                else:
                    elapsed__5 = t_new - t_lo
                    return__5 = d_target + (d0 - d_target) * exp(-elapsed__5 / d_tau)
                    x_new[d] = return__5
                err[d] = 0.0
            if finite:
                s__6 = 0.0
                for i__6 in range(x.size):
                    sc__6 = atol + rtol * max2(abs(x[i__6]), abs(x_new[i__6]))
                    s__6 += ipow(err[i__6] / sc__6, 2)
                return__6 = np.sqrt(s__6 / x.size)
                en = return__6
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__7 = 1.0
                for r__7 in range(relax.shape[0]):
                    i__7 = relax[r__7, 0]
                    if i__7 != d:
                        a0__7 = k[0, i__7]
                        a1__7 = k[6, i__7]
                        if a0__7 > 0.0 and a1__7 < 0.0 or (a0__7 < 0.0 and a1__7 > 0.0):
                            g0__7 = a0__7 * (p[relax[r__7, 1]] if a0__7 > 0.0 else p[relax[r__7, 2]])
                            g1__7 = a1__7 * (p[relax[r__7, 1]] if a1__7 > 0.0 else p[relax[r__7, 2]])
                            theta__7 = min2(theta__7, g0__7 / (g0__7 - g1__7))
                theta = theta__7
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__8 = (t_out[j] - t) / h
                    return__9 = theta__8 * (_P[0, 0] + theta__8 * (_P[0, 1] + theta__8 * (_P[0, 2] + theta__8 * _P[0, 3])))
                    return__10 = theta__8 * (_P[1, 0] + theta__8 * (_P[1, 1] + theta__8 * (_P[1, 2] + theta__8 * _P[1, 3])))
                    return__11 = theta__8 * (_P[2, 0] + theta__8 * (_P[2, 1] + theta__8 * (_P[2, 2] + theta__8 * _P[2, 3])))
                    return__12 = theta__8 * (_P[3, 0] + theta__8 * (_P[3, 1] + theta__8 * (_P[3, 2] + theta__8 * _P[3, 3])))
                    return__13 = theta__8 * (_P[4, 0] + theta__8 * (_P[4, 1] + theta__8 * (_P[4, 2] + theta__8 * _P[4, 3])))
                    return__14 = theta__8 * (_P[5, 0] + theta__8 * (_P[5, 1] + theta__8 * (_P[5, 2] + theta__8 * _P[5, 3])))
                    return__15 = theta__8 * (_P[6, 0] + theta__8 * (_P[6, 1] + theta__8 * (_P[6, 2] + theta__8 * _P[6, 3])))
                    return__8 = (return__9, return__10, return__11, return__12, return__13, return__14, return__15)
                    q0, q1, q2, q3, q4, q5, q6 = return__8
                    for i in range(n):
                        if i != d:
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
                        elapsed__16 = t_out[j] - t_lo
                        return__16 = d_target + (d0 - d_target) * exp(-elapsed__16 / d_tau)
                        x_out[j, d] = return__16
                    j += 1
                t = t_new
                for i in range(n):
                    x[i] = x_new[i]
                    k[0, i] = k[6, i]
                steps += 1
                stats[0] += 1
                fac = 5.0 if en == 0.0 else min2(5.0, max2(0.2, 0.9 * en ** (-0.2)))
                h = min2(h * fac, h_max)
                if last:
                    h = max2(h, h_free)
            else:
                stats[1] += 1
                if not finite:
                    if h < 1e-12:
                        return RunEnd(NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__17, forces__17 = (out.l_mt, out.forces)
    if segment_1:
        for i__17 in range(x_out.shape[0]):
            angle__18 = x_out[i__17, n_muscle]
            l_mt0__18 = p[L_MT0]
            moment_arm__18 = p[MOMENT_ARM]
            return__18 = l_mt0__18 + moment_arm__18 * angle__18
            l_mt__17[i__17] = return__18
    x_out__19 = x_out
    p__19 = p
    x_out__19, p__19 = (borrowed(x_out__19), borrowed(p__19))
    for i__19 in range(x_out__19.shape[0]):
        x__20 = x_out__19[i__19]
        l_mt__20 = l_mt__17[i__19]
        l_state__21 = x__20[1]
        l_m__21 = fmax(l_state__21, p__19[L_MIN])
        s__21 = p__19[PENNATION_H] / l_m__21
        cos_a__21 = sqrt(1.0 - s__21 * s__21)
        return__21 = (l_m__21, cos_a__21, (l_mt__20 - l_m__21 * cos_a__21 - p__19[SE_SLACK]) / p__19[SE_SLACK])
        l_m__20, cos_a__20, strain__20 = return__21
        max_tendon_strain__22 = p__19[MAX_TENDON_STRAIN]
        e3__23 = exp(TENDON_TOE_SHAPE)
        return__23 = 99.0 * max_tendon_strain__22 * e3__23 / (166.0 * e3__23 - 67.0)
        toe_strain__22 = return__23
        toe__22 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__20, toe_strain__22) / toe_strain__22) - 1.0)
        linear__22 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__22 - toe_strain__22) * (strain__20 - toe_strain__22)
        return__22 = where(strain__20 > toe_strain__22, linear__22, where(strain__20 > 0.0, toe__22, 0.0))
        f_t__20 = return__22
        lam__24 = l_m__20 / p__19[L_OPT]
        max_muscle_strain__24 = p__19[MAX_MUSCLE_STRAIN]
        k_shape_passive__24 = p__19[K_PASSIVE]
        value__24 = (exp(k_shape_passive__24 * (fmax(lam__24, 1.0) - 1.0) / max_muscle_strain__24) - 1.0) / (exp(k_shape_passive__24) - 1.0)
        return__24 = where(lam__24 > 1.0, value__24, 0.0)
        f_pe__20 = return__24
        return__20 = (p__19[F_MAX] * f_t__20, p__19[F_MAX] * f_pe__20, p__19[F_MAX] * (f_t__20 / cos_a__20 - f_pe__20))
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def segment_system_thelen_rhs(t, t_lo, x, p, inp, out):
    breaks__1 = inp.u_breaks
    coef__1 = inp.u_coefficients
    lo__2 = 0
    hi__2 = breaks__1.size
    right__2 = t <= t_lo
    while hi__2 - lo__2 > 1:
        mid__2 = (lo__2 + hi__2) // 2
        if breaks__1[mid__2] < t or (right__2 and breaks__1[mid__2] == t):
            lo__2 = mid__2
        else:
            hi__2 = mid__2
    k__1 = lo__2
    s__1 = t - breaks__1[k__1]
    value__1 = coef__1[k__1, 0] + s__1 * (coef__1[k__1, 1] + s__1 * (coef__1[k__1, 2] + s__1 * coef__1[k__1, 3]))
    slope__1 = coef__1[k__1, 1] + s__1 * (2.0 * coef__1[k__1, 2] + 3.0 * s__1 * coef__1[k__1, 3])
    return__1 = (value__1, slope__1)
    u, _ = return__1
    seg = inp.segment
    angle = x[n_muscle]
    omega = x[n_muscle + 1]
    l_mt0__3 = p[L_MT0]
    moment_arm__3 = p[MOMENT_ARM]
    return__3 = l_mt0__3 + moment_arm__3 * angle
    l_mt = return__3
    v_mt = p[MOMENT_ARM] * omega
    a__4, l_m__4 = (x[0], x[1])
    tau_act__5 = p[TAU_ACT]
    tau_deact__5 = p[TAU_DEACT]
    a_min__5 = p[A_MIN]
    a_c__5 = fmin(fmax(a__4, a_min__5), 1.0)
    factor__5 = 0.5 + 1.5 * a_c__5
    tau__5 = where(u > a_c__5, tau_act__5 * factor__5, tau_deact__5 / factor__5)
    return__5 = (u - a_c__5) / tau__5
    rate__4 = return__5
    flag__6 = p[MAXIMAL]
    return__6 = flag__6 > 0.5
    value__7 = where(return__6, 0.0, rate__4)
    l_m__9 = fmax(l_m__4, p[L_MIN])
    s__9 = p[PENNATION_H] / l_m__9
    cos_a__9 = sqrt(1.0 - s__9 * s__9)
    return__9 = (l_m__9, cos_a__9, (l_mt - l_m__9 * cos_a__9 - p[SE_SLACK]) / p[SE_SLACK])
    l_m__8, cos_a__8, strain__8 = return__9
    lam__8 = l_m__8 / p[L_OPT]
    max_tendon_strain__10 = p[MAX_TENDON_STRAIN]
    e3__11 = exp(TENDON_TOE_SHAPE)
    return__11 = 99.0 * max_tendon_strain__10 * e3__11 / (166.0 * e3__11 - 67.0)
    toe_strain__10 = return__11
    toe__10 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__8, toe_strain__10) / toe_strain__10) - 1.0)
    linear__10 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__10 - toe_strain__10) * (strain__8 - toe_strain__10)
    return__10 = where(strain__8 > toe_strain__10, linear__10, where(strain__8 > 0.0, toe__10, 0.0))
    value__12 = return__10 / cos_a__8
    max_muscle_strain__13 = p[MAX_MUSCLE_STRAIN]
    k_shape_passive__13 = p[K_PASSIVE]
    value__13 = (exp(k_shape_passive__13 * (fmax(lam__8, 1.0) - 1.0) / max_muscle_strain__13) - 1.0) / (exp(k_shape_passive__13) - 1.0)
    return__13 = where(lam__8 > 1.0, value__13, 0.0)
    force__8 = value__12 - return__13
    a_c__8 = fmin(fmax(a__4, p[A_MIN]), 1.0)
    k_shape_active__14 = p[K_ACTIVE]
    return__14 = exp(-(lam__8 - 1.0) * (lam__8 - 1.0) / k_shape_active__14)
    af__15 = p[AF]
    flen__15 = p[FLEN]
    threshold__15 = p[FV_THRESHOLD]
    afl__15 = a_c__8 * return__14
    eccentric_end__15 = threshold__15 * flen__15 * afl__15
    fm0__15 = where(force__8 <= 0.0, 0.0, fmin(force__8, eccentric_end__15))
    shortening__15 = fm0__15 <= afl__15
    b__15 = where(shortening__15, afl__15 + fm0__15 / af__15, (2.0 + 2.0 / af__15) * (afl__15 * flen__15 - fm0__15) / (flen__15 - 1.0))
    db__15 = where(shortening__15, 1.0 / af__15, -(2.0 + 2.0 / af__15) / (flen__15 - 1.0))
    scale__15 = 0.25 + 0.75 * a_c__8
    v0__15 = scale__15 * (fm0__15 - afl__15) / b__15
    slope__15 = scale__15 / b__15 - scale__15 * (fm0__15 - afl__15) * db__15 / (b__15 * b__15)
    return__15 = v0__15 + slope__15 * (force__8 - fm0__15)
    v_n__8 = return__15
    v__8 = v_n__8 * p[V_MAX] * p[L_OPT]
    return__8 = where(l_m__4 <= p[L_MIN], fmax(v__8, 0.0), v__8)
    return__4 = (value__7, return__8)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__16 = x[n_muscle - 1]
    f_max__16, toe_strain__16, toe_force__16, stiffness__16, shape__16, exp_shape__16 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__19 = p[PENNATION_H]
    s__19 = height__19 / l_m__16
    return__19 = sqrt(fmax(1.0 - s__19 * s__19, MIN_COSINE * MIN_COSINE))
    return__18 = return__19
    return__17 = (l_mt - l_m__16 * return__18 - p[SE_SLACK]) / p[SE_SLACK]
    eps__16 = return__17
    toe__20 = toe_force__16 / (exp_shape__16 - 1.0) * (exp(shape__16 * fmin(eps__16, toe_strain__16) / toe_strain__16) - 1.0)
    linear__20 = toe_force__16 + stiffness__16 * (eps__16 - toe_strain__16)
    return__20 = where(eps__16 <= 0.0, 0.0, where(eps__16 < toe_strain__16, toe__20, linear__20))
    return__16 = f_max__16 * return__20
    f_se = return__16
    out[n_muscle] = omega
    moment_arm__21 = p[MOMENT_ARM]
    inertia__21 = seg[0]
    gravity_moment__21 = seg[1]
    hang_angle__21 = seg[2]
    return__21 = (-moment_arm__21 * f_se + gravity_moment__21 * sin(hang_angle__21 - angle)) / inertia__21
    out[n_muscle + 1] = return__21


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_segment(x0s, t_out, segments, smooth, ps, inp, mtu_coefficients, rtol, atol, h_max, max_steps, x_out, l_mt, forces):
    m = ps.shape[0]
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        rows = x_out[i]
        fill_nan_1(rows)
        member_inp = KernelInputs(inp.u_breaks, inp.u_coefficients, inp.mtu_breaks, mtu_coefficients[i], inp.segment)
        end = dopri5_finish_thelen2003_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_thelen2003_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
    n = x0.size
    work = empty((9, n))
    x_own = work[0]
    x, k, xs, p = (borrowed(x_own), borrowed(work[1:8]), borrowed(work[8]), borrowed(p))
    for i in range(n):
        x[i] = x0[i]
    x_new = empty(n)
    err = empty(n)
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
        return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            segment_system_thelen_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__2 = k[0]
            span__2 = t_hi - t
            n__2 = x.size
            d0__2 = 0.0
            d1__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d0__2 += ipow(x[i__2] / sc__2, 2)
                d1__2 += ipow(f0__2[i__2] / sc__2, 2)
            d0__2 = np.sqrt(d0__2 / n__2)
            d1__2 = np.sqrt(d1__2 / n__2)
            h0__2 = 1e-06 if d0__2 < 1e-05 or d1__2 < 1e-05 else 0.01 * d0__2 / d1__2
            h0__2 = min2(min2(h0__2, span__2), h_max)
            x1__2 = empty(n__2)
            for i__2 in range(n__2):
                x1__2[i__2] = x[i__2] + h0__2 * f0__2[i__2]
            f1__2 = empty(n__2)
            segment_system_thelen_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
            d2__2 = 0.0
            for i__2 in range(n__2):
                sc__2 = atol + rtol * abs(x[i__2])
                d2__2 += ipow((f1__2[i__2] - f0__2[i__2]) / sc__2, 2)
            d2__2 = np.sqrt(d2__2 / n__2) / h0__2
            if d1__2 <= 1e-15 and d2__2 <= 1e-15:
                h1__2 = max2(1e-06, h0__2 * 0.001)
            else:
                h1__2 = (0.01 / max2(d1__2, d2__2)) ** 0.2
            return__2 = min2(min2(min2(100 * h0__2, h1__2), span__2), h_max)
            h = return__2
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__3 = k[0]
            blended__3 = p[SWITCH_WIDTH] > 0.0
            h__3 = np.inf
            for r__3 in range(relax.shape[0]):
                rate__3 = f0__3[relax[r__3, 0]]
                tau_rise__3 = p[relax[r__3, 1]]
                tau_fall__3 = p[relax[r__3, 2]]
                tau_min__3 = min2(tau_rise__3, tau_fall__3)
                if abs(rate__3) * max2(tau_rise__3, tau_fall__3) > RELAX_GAP:
                    tau__3 = tau_min__3 if blended__3 else tau_rise__3 if rate__3 > 0.0 else tau_fall__3
                    cap__3 = RELAX_STEP * tau__3
                    if relax[r__3, 0] == d:
                        cap__3 = max2(cap__3, RELAX_STABLE * tau_min__3)
                    h__3 = min2(h__3, cap__3)
                else:
                    h__3 = min2(h__3, RELAX_STABLE * tau_min__3)
            h = min2(h, h__3)
            h_free = h
            if t + h >= t_hi or t + 1.01 * h >= t_hi:
                h = t_hi - t
                last = True
            if h < 1e-14 * max2(1.0, abs(t)):
                return RunEnd(STEP_TOO_SMALL, t, x_own)
            for s in range(1, 7):
                for i in range(n):
                    acc = x[i]
                    for m in range(s):
                        acc += h * _A[s, m] * k[m, i]
                    xs[i] = acc
                ts = t_hi if last and _C[s] == 1.0 else t + _C[s] * h
                if d >= 0:
                    if ts != d_ts:
                        d_ts = ts
                        elapsed__4 = ts - t_lo
                        return__4 = d_target + (d0 - d_target) * exp(-elapsed__4 / d_tau)
                        d_value = return__4
                    xs[d] = d_value
                segment_system_thelen_rhs(ts, t_lo, xs, p, inp, k[s])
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
                if t_new == d_ts:
                    x_new[d] = d_value
                else:
                    elapsed__5 = t_new - t_lo
                    return__5 = d_target + (d0 - d_target) * exp(-elapsed__5 / d_tau)
                    x_new[d] = return__5
                err[d] = 0.0
            if finite:
                s__6 = 0.0
                for i__6 in range(x.size):
                    sc__6 = atol + rtol * max2(abs(x[i__6]), abs(x_new[i__6]))
                    s__6 += ipow(err[i__6] / sc__6, 2)
                return__6 = np.sqrt(s__6 / x.size)
                en = return__6
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__7 = 1.0
                for r__7 in range(relax.shape[0]):
                    i__7 = relax[r__7, 0]
                    if i__7 != d:
                        a0__7 = k[0, i__7]
                        a1__7 = k[6, i__7]
                        if a0__7 > 0.0 and a1__7 < 0.0 or (a0__7 < 0.0 and a1__7 > 0.0):
                            g0__7 = a0__7 * (p[relax[r__7, 1]] if a0__7 > 0.0 else p[relax[r__7, 2]])
                            g1__7 = a1__7 * (p[relax[r__7, 1]] if a1__7 > 0.0 else p[relax[r__7, 2]])
                            theta__7 = min2(theta__7, g0__7 / (g0__7 - g1__7))
                theta = theta__7
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__8 = (t_out[j] - t) / h
                    return__9 = theta__8 * (_P[0, 0] + theta__8 * (_P[0, 1] + theta__8 * (_P[0, 2] + theta__8 * _P[0, 3])))
                    return__10 = theta__8 * (_P[1, 0] + theta__8 * (_P[1, 1] + theta__8 * (_P[1, 2] + theta__8 * _P[1, 3])))
                    return__11 = theta__8 * (_P[2, 0] + theta__8 * (_P[2, 1] + theta__8 * (_P[2, 2] + theta__8 * _P[2, 3])))
                    return__12 = theta__8 * (_P[3, 0] + theta__8 * (_P[3, 1] + theta__8 * (_P[3, 2] + theta__8 * _P[3, 3])))
                    return__13 = theta__8 * (_P[4, 0] + theta__8 * (_P[4, 1] + theta__8 * (_P[4, 2] + theta__8 * _P[4, 3])))
                    return__14 = theta__8 * (_P[5, 0] + theta__8 * (_P[5, 1] + theta__8 * (_P[5, 2] + theta__8 * _P[5, 3])))
                    return__15 = theta__8 * (_P[6, 0] + theta__8 * (_P[6, 1] + theta__8 * (_P[6, 2] + theta__8 * _P[6, 3])))
                    return__8 = (return__9, return__10, return__11, return__12, return__13, return__14, return__15)
                    q0, q1, q2, q3, q4, q5, q6 = return__8
                    for i in range(n):
                        if i != d:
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
                        elapsed__16 = t_out[j] - t_lo
                        return__16 = d_target + (d0 - d_target) * exp(-elapsed__16 / d_tau)
                        x_out[j, d] = return__16
                    j += 1
                t = t_new
                for i in range(n):
                    x[i] = x_new[i]
                    k[0, i] = k[6, i]
                steps += 1
                stats[0] += 1
                fac = 5.0 if en == 0.0 else min2(5.0, max2(0.2, 0.9 * en ** (-0.2)))
                h = min2(h * fac, h_max)
                if last:
                    h = max2(h, h_free)
            else:
                stats[1] += 1
                if not finite:
                    if h < 1e-12:
                        return RunEnd(NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__17, forces__17 = (out.l_mt, out.forces)
    if segment_1:
        for i__17 in range(x_out.shape[0]):
            angle__18 = x_out[i__17, n_muscle]
            l_mt0__18 = p[L_MT0]
            moment_arm__18 = p[MOMENT_ARM]
            return__18 = l_mt0__18 + moment_arm__18 * angle__18
            l_mt__17[i__17] = return__18
    x_out__19 = x_out
    p__19 = p
    x_out__19, p__19 = (borrowed(x_out__19), borrowed(p__19))
    for i__19 in range(x_out__19.shape[0]):
        x__20 = x_out__19[i__19]
        l_mt__20 = l_mt__17[i__19]
        l_state__21 = x__20[1]
        l_m__21 = fmax(l_state__21, p__19[L_MIN])
        s__21 = p__19[PENNATION_H] / l_m__21
        cos_a__21 = sqrt(1.0 - s__21 * s__21)
        return__21 = (l_m__21, cos_a__21, (l_mt__20 - l_m__21 * cos_a__21 - p__19[SE_SLACK]) / p__19[SE_SLACK])
        l_m__20, cos_a__20, strain__20 = return__21
        max_tendon_strain__22 = p__19[MAX_TENDON_STRAIN]
        e3__23 = exp(TENDON_TOE_SHAPE)
        return__23 = 99.0 * max_tendon_strain__22 * e3__23 / (166.0 * e3__23 - 67.0)
        toe_strain__22 = return__23
        toe__22 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__20, toe_strain__22) / toe_strain__22) - 1.0)
        linear__22 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__22 - toe_strain__22) * (strain__20 - toe_strain__22)
        return__22 = where(strain__20 > toe_strain__22, linear__22, where(strain__20 > 0.0, toe__22, 0.0))
        f_t__20 = return__22
        lam__24 = l_m__20 / p__19[L_OPT]
        max_muscle_strain__24 = p__19[MAX_MUSCLE_STRAIN]
        k_shape_passive__24 = p__19[K_PASSIVE]
        value__24 = (exp(k_shape_passive__24 * (fmax(lam__24, 1.0) - 1.0) / max_muscle_strain__24) - 1.0) / (exp(k_shape_passive__24) - 1.0)
        return__24 = where(lam__24 > 1.0, value__24, 0.0)
        f_pe__20 = return__24
        return__20 = (p__19[F_MAX] * f_t__20, p__19[F_MAX] * f_pe__20, p__19[F_MAX] * (f_t__20 / cos_a__20 - f_pe__20))
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def fill_nan_1(rows):
    for j in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            rows[j, k] = np.nan


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def evaluate_segment(t, x, p, inp):
    out = empty(x.size)
    segment_system_thelen_rhs(t, t, x, p, inp, out)
    return out


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_each_segment(x0s, t_out, segments, smooth, seg_off, ps, u_breaks, u_coef, u_off, m_breaks, m_coef, m_off, seg_vecs, rtol, atol, h_max, max_steps, x_out, l_mt, forces):
    m = ps.shape[0]
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        rows = x_out[i]
        fill_nan_1(rows)
        member_inp = KernelInputs(u_breaks[u_off[i]:u_off[i + 1]], u_coef[u_off[i]:u_off[i + 1]], m_breaks[m_off[i]:m_off[i + 1]], m_coef[m_off[i]:m_off[i + 1]], seg_vecs[i])
        lo, hi = (seg_off[i], seg_off[i + 1])
        end = dopri5_finish_thelen2003_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def forces_table(x_out, p, l_mt):
    out = empty((x_out.shape[0], 3))
    x_out__1 = x_out
    p__1 = p
    x_out__1, p__1 = (borrowed(x_out__1), borrowed(p__1))
    for i__1 in range(x_out__1.shape[0]):
        x__2 = x_out__1[i__1]
        l_mt__2 = l_mt[i__1]
        l_state__3 = x__2[1]
        l_m__3 = fmax(l_state__3, p__1[L_MIN])
        s__3 = p__1[PENNATION_H] / l_m__3
        cos_a__3 = sqrt(1.0 - s__3 * s__3)
        return__3 = (l_m__3, cos_a__3, (l_mt__2 - l_m__3 * cos_a__3 - p__1[SE_SLACK]) / p__1[SE_SLACK])
        l_m__2, cos_a__2, strain__2 = return__3
        max_tendon_strain__4 = p__1[MAX_TENDON_STRAIN]
        e3__5 = exp(TENDON_TOE_SHAPE)
        return__5 = 99.0 * max_tendon_strain__4 * e3__5 / (166.0 * e3__5 - 67.0)
        toe_strain__4 = return__5
        toe__4 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__2, toe_strain__4) / toe_strain__4) - 1.0)
        linear__4 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__4 - toe_strain__4) * (strain__2 - toe_strain__4)
        return__4 = where(strain__2 > toe_strain__4, linear__4, where(strain__2 > 0.0, toe__4, 0.0))
        f_t__2 = return__4
        lam__6 = l_m__2 / p__1[L_OPT]
        max_muscle_strain__6 = p__1[MAX_MUSCLE_STRAIN]
        k_shape_passive__6 = p__1[K_PASSIVE]
        value__6 = (exp(k_shape_passive__6 * (fmax(lam__6, 1.0) - 1.0) / max_muscle_strain__6) - 1.0) / (exp(k_shape_passive__6) - 1.0)
        return__6 = where(lam__6 > 1.0, value__6, 0.0)
        f_pe__2 = return__6
        return__2 = (p__1[F_MAX] * f_t__2, p__1[F_MAX] * f_pe__2, p__1[F_MAX] * (f_t__2 / cos_a__2 - f_pe__2))
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def rest_state(p, l_mt, v_mt, u):
    out = empty(n)
    l_min__1 = fmax(p[L_MIN], 1e-06 * p[L_OPT])
    along__1 = l_mt - p[SE_SLACK]
    h__1 = p[PENNATION_H]
    slack__1 = where(along__1 > 0.0, fmax(sqrt(h__1 * h__1 + along__1 * along__1), l_min__1), l_min__1)
    out[0] = u
    l_m__2 = slack__1
    l_m__5 = fmax(slack__1, p[L_MIN])
    s__5 = p[PENNATION_H] / l_m__5
    cos_a__5 = sqrt(1.0 - s__5 * s__5)
    return__5 = (l_m__5, cos_a__5, (l_mt - l_m__5 * cos_a__5 - p[SE_SLACK]) / p[SE_SLACK])
    l_used__4, cos_a__4, strain__4 = return__5
    lam__4 = l_used__4 / p[L_OPT]
    a_c__4 = fmin(fmax(u, p[A_MIN]), 1.0)
    value__6 = p[F_MAX]
    k_shape_active__7 = p[K_ACTIVE]
    value__8 = -2.0 * (lam__4 - 1.0) / k_shape_active__7
    return__9 = exp(-(lam__4 - 1.0) * (lam__4 - 1.0) / k_shape_active__7)
    return__7 = value__8 * return__9
    value__10 = a_c__4 * return__7
    max_muscle_strain__11 = p[MAX_MUSCLE_STRAIN]
    k_shape_passive__11 = p[K_PASSIVE]
    value__11 = k_shape_passive__11 * exp(k_shape_passive__11 * (fmax(lam__4, 1.0) - 1.0) / max_muscle_strain__11) / (max_muscle_strain__11 * (exp(k_shape_passive__11) - 1.0))
    return__11 = where(lam__4 > 1.0, value__11, 0.0)
    k_m__4 = value__6 * (value__10 + return__11) / p[L_OPT] * cos_a__4 * cos_a__4
    value__12 = p[F_MAX]
    max_tendon_strain__13 = p[MAX_TENDON_STRAIN]
    e3__14 = exp(TENDON_TOE_SHAPE)
    return__14 = 99.0 * max_tendon_strain__13 * e3__14 / (166.0 * e3__14 - 67.0)
    toe_strain__13 = return__14
    toe__13 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__13 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__4, toe_strain__13) / toe_strain__13)
    linear__13 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__13 - toe_strain__13)
    return__13 = where(strain__4 > toe_strain__13, linear__13, where(strain__4 > 0.0, toe__13, 0.0))
    k_t__4 = value__12 * return__13 / p[SE_SLACK]
    series__4 = k_m__4 + k_t__4
    share__4 = where(k_t__4 > 0.0, where(series__4 > 0.0, k_t__4 / where(series__4 > 0.0, series__4, 1.0), 1.0), 1.0)
    l_m__16 = fmax(slack__1, p[L_MIN])
    s__16 = p[PENNATION_H] / l_m__16
    cos_a__16 = sqrt(1.0 - s__16 * s__16)
    return__16 = (l_m__16, cos_a__16, (l_mt - l_m__16 * cos_a__16 - p[SE_SLACK]) / p[SE_SLACK])
    l_m__15, cos_a__15, strain__15 = return__16
    lam__15 = l_m__15 / p[L_OPT]
    max_tendon_strain__17 = p[MAX_TENDON_STRAIN]
    e3__18 = exp(TENDON_TOE_SHAPE)
    return__18 = 99.0 * max_tendon_strain__17 * e3__18 / (166.0 * e3__18 - 67.0)
    toe_strain__17 = return__18
    toe__17 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__15, toe_strain__17) / toe_strain__17) - 1.0)
    linear__17 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__17 - toe_strain__17) * (strain__15 - toe_strain__17)
    return__17 = where(strain__15 > toe_strain__17, linear__17, where(strain__15 > 0.0, toe__17, 0.0))
    value__19 = return__17 / cos_a__15
    max_muscle_strain__20 = p[MAX_MUSCLE_STRAIN]
    k_shape_passive__20 = p[K_PASSIVE]
    value__20 = (exp(k_shape_passive__20 * (fmax(lam__15, 1.0) - 1.0) / max_muscle_strain__20) - 1.0) / (exp(k_shape_passive__20) - 1.0)
    return__20 = where(lam__15 > 1.0, value__20, 0.0)
    force__15 = value__19 - return__20
    a_c__15 = fmin(fmax(u, p[A_MIN]), 1.0)
    k_shape_active__21 = p[K_ACTIVE]
    return__21 = exp(-(lam__15 - 1.0) * (lam__15 - 1.0) / k_shape_active__21)
    af__22 = p[AF]
    flen__22 = p[FLEN]
    threshold__22 = p[FV_THRESHOLD]
    afl__22 = a_c__15 * return__21
    eccentric_end__22 = threshold__22 * flen__22 * afl__22
    fm0__22 = where(force__15 <= 0.0, 0.0, fmin(force__15, eccentric_end__22))
    shortening__22 = fm0__22 <= afl__22
    b__22 = where(shortening__22, afl__22 + fm0__22 / af__22, (2.0 + 2.0 / af__22) * (afl__22 * flen__22 - fm0__22) / (flen__22 - 1.0))
    db__22 = where(shortening__22, 1.0 / af__22, -(2.0 + 2.0 / af__22) / (flen__22 - 1.0))
    scale__22 = 0.25 + 0.75 * a_c__15
    v0__22 = scale__22 * (fm0__22 - afl__22) / b__22
    slope__22 = scale__22 / b__22 - scale__22 * (fm0__22 - afl__22) * db__22 / (b__22 * b__22)
    return__22 = v0__22 + slope__22 * (force__15 - fm0__22)
    v_n__15 = return__22
    v__15 = v_n__15 * p[V_MAX] * p[L_OPT]
    return__15 = where(slack__1 <= p[L_MIN], fmax(v__15, 0.0), v__15)
    return__4 = return__15 - cos_a__4 * share__4 * v_mt
    return__3 = -return__4
    if return__3 > 0.0:
        l_m__2 = l_min__1
        lo__2 = l_min__1
        hi__2 = slack__1
        found__2 = False
        if whole_range_first:
            l_m__25 = fmax(l_min__1, p[L_MIN])
            s__25 = p[PENNATION_H] / l_m__25
            cos_a__25 = sqrt(1.0 - s__25 * s__25)
            return__25 = (l_m__25, cos_a__25, (l_mt - l_m__25 * cos_a__25 - p[SE_SLACK]) / p[SE_SLACK])
            l_used__24, cos_a__24, strain__24 = return__25
            lam__24 = l_used__24 / p[L_OPT]
            a_c__24 = fmin(fmax(u, p[A_MIN]), 1.0)
            value__26 = p[F_MAX]
            k_shape_active__27 = p[K_ACTIVE]
            value__28 = -2.0 * (lam__24 - 1.0) / k_shape_active__27
            return__29 = exp(-(lam__24 - 1.0) * (lam__24 - 1.0) / k_shape_active__27)
            return__27 = value__28 * return__29
            value__30 = a_c__24 * return__27
            max_muscle_strain__31 = p[MAX_MUSCLE_STRAIN]
            k_shape_passive__31 = p[K_PASSIVE]
            value__31 = k_shape_passive__31 * exp(k_shape_passive__31 * (fmax(lam__24, 1.0) - 1.0) / max_muscle_strain__31) / (max_muscle_strain__31 * (exp(k_shape_passive__31) - 1.0))
            return__31 = where(lam__24 > 1.0, value__31, 0.0)
            k_m__24 = value__26 * (value__30 + return__31) / p[L_OPT] * cos_a__24 * cos_a__24
            value__32 = p[F_MAX]
            max_tendon_strain__33 = p[MAX_TENDON_STRAIN]
            e3__34 = exp(TENDON_TOE_SHAPE)
            return__34 = 99.0 * max_tendon_strain__33 * e3__34 / (166.0 * e3__34 - 67.0)
            toe_strain__33 = return__34
            toe__33 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__33 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__24, toe_strain__33) / toe_strain__33)
            linear__33 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__33 - toe_strain__33)
            return__33 = where(strain__24 > toe_strain__33, linear__33, where(strain__24 > 0.0, toe__33, 0.0))
            k_t__24 = value__32 * return__33 / p[SE_SLACK]
            series__24 = k_m__24 + k_t__24
            share__24 = where(k_t__24 > 0.0, where(series__24 > 0.0, k_t__24 / where(series__24 > 0.0, series__24, 1.0), 1.0), 1.0)
            l_m__36 = fmax(l_min__1, p[L_MIN])
            s__36 = p[PENNATION_H] / l_m__36
            cos_a__36 = sqrt(1.0 - s__36 * s__36)
            return__36 = (l_m__36, cos_a__36, (l_mt - l_m__36 * cos_a__36 - p[SE_SLACK]) / p[SE_SLACK])
            l_m__35, cos_a__35, strain__35 = return__36
            lam__35 = l_m__35 / p[L_OPT]
            max_tendon_strain__37 = p[MAX_TENDON_STRAIN]
            e3__38 = exp(TENDON_TOE_SHAPE)
            return__38 = 99.0 * max_tendon_strain__37 * e3__38 / (166.0 * e3__38 - 67.0)
            toe_strain__37 = return__38
            toe__37 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__35, toe_strain__37) / toe_strain__37) - 1.0)
            linear__37 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__37 - toe_strain__37) * (strain__35 - toe_strain__37)
            return__37 = where(strain__35 > toe_strain__37, linear__37, where(strain__35 > 0.0, toe__37, 0.0))
            value__39 = return__37 / cos_a__35
            max_muscle_strain__40 = p[MAX_MUSCLE_STRAIN]
            k_shape_passive__40 = p[K_PASSIVE]
            value__40 = (exp(k_shape_passive__40 * (fmax(lam__35, 1.0) - 1.0) / max_muscle_strain__40) - 1.0) / (exp(k_shape_passive__40) - 1.0)
            return__40 = where(lam__35 > 1.0, value__40, 0.0)
            force__35 = value__39 - return__40
            a_c__35 = fmin(fmax(u, p[A_MIN]), 1.0)
            k_shape_active__41 = p[K_ACTIVE]
            return__41 = exp(-(lam__35 - 1.0) * (lam__35 - 1.0) / k_shape_active__41)
            af__42 = p[AF]
            flen__42 = p[FLEN]
            threshold__42 = p[FV_THRESHOLD]
            afl__42 = a_c__35 * return__41
            eccentric_end__42 = threshold__42 * flen__42 * afl__42
            fm0__42 = where(force__35 <= 0.0, 0.0, fmin(force__35, eccentric_end__42))
            shortening__42 = fm0__42 <= afl__42
            b__42 = where(shortening__42, afl__42 + fm0__42 / af__42, (2.0 + 2.0 / af__42) * (afl__42 * flen__42 - fm0__42) / (flen__42 - 1.0))
            db__42 = where(shortening__42, 1.0 / af__42, -(2.0 + 2.0 / af__42) / (flen__42 - 1.0))
            scale__42 = 0.25 + 0.75 * a_c__35
            v0__42 = scale__42 * (fm0__42 - afl__42) / b__42
            slope__42 = scale__42 / b__42 - scale__42 * (fm0__42 - afl__42) * db__42 / (b__42 * b__42)
            return__42 = v0__42 + slope__42 * (force__35 - fm0__42)
            v_n__35 = return__42
            v__35 = v_n__35 * p[V_MAX] * p[L_OPT]
            return__35 = where(l_min__1 <= p[L_MIN], fmax(v__35, 0.0), v__35)
            return__24 = return__35 - cos_a__24 * share__24 * v_mt
            return__23 = -return__24
            found__2 = return__23 <= 0.0
        if not found__2:
            step__2 = (slack__1 - l_min__1) / steps
            for k__2 in range(steps):
                lo__2 = slack__1 - (k__2 + 1) * step__2
                l_m__45 = fmax(lo__2, p[L_MIN])
                s__45 = p[PENNATION_H] / l_m__45
                cos_a__45 = sqrt(1.0 - s__45 * s__45)
                return__45 = (l_m__45, cos_a__45, (l_mt - l_m__45 * cos_a__45 - p[SE_SLACK]) / p[SE_SLACK])
                l_used__44, cos_a__44, strain__44 = return__45
                lam__44 = l_used__44 / p[L_OPT]
                a_c__44 = fmin(fmax(u, p[A_MIN]), 1.0)
                value__46 = p[F_MAX]
                k_shape_active__47 = p[K_ACTIVE]
                value__48 = -2.0 * (lam__44 - 1.0) / k_shape_active__47
                return__49 = exp(-(lam__44 - 1.0) * (lam__44 - 1.0) / k_shape_active__47)
                return__47 = value__48 * return__49
                value__50 = a_c__44 * return__47
                max_muscle_strain__51 = p[MAX_MUSCLE_STRAIN]
                k_shape_passive__51 = p[K_PASSIVE]
                value__51 = k_shape_passive__51 * exp(k_shape_passive__51 * (fmax(lam__44, 1.0) - 1.0) / max_muscle_strain__51) / (max_muscle_strain__51 * (exp(k_shape_passive__51) - 1.0))
                return__51 = where(lam__44 > 1.0, value__51, 0.0)
                k_m__44 = value__46 * (value__50 + return__51) / p[L_OPT] * cos_a__44 * cos_a__44
                value__52 = p[F_MAX]
                max_tendon_strain__53 = p[MAX_TENDON_STRAIN]
                e3__54 = exp(TENDON_TOE_SHAPE)
                return__54 = 99.0 * max_tendon_strain__53 * e3__54 / (166.0 * e3__54 - 67.0)
                toe_strain__53 = return__54
                toe__53 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__53 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__44, toe_strain__53) / toe_strain__53)
                linear__53 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__53 - toe_strain__53)
                return__53 = where(strain__44 > toe_strain__53, linear__53, where(strain__44 > 0.0, toe__53, 0.0))
                k_t__44 = value__52 * return__53 / p[SE_SLACK]
                series__44 = k_m__44 + k_t__44
                share__44 = where(k_t__44 > 0.0, where(series__44 > 0.0, k_t__44 / where(series__44 > 0.0, series__44, 1.0), 1.0), 1.0)
                l_m__56 = fmax(lo__2, p[L_MIN])
                s__56 = p[PENNATION_H] / l_m__56
                cos_a__56 = sqrt(1.0 - s__56 * s__56)
                return__56 = (l_m__56, cos_a__56, (l_mt - l_m__56 * cos_a__56 - p[SE_SLACK]) / p[SE_SLACK])
                l_m__55, cos_a__55, strain__55 = return__56
                lam__55 = l_m__55 / p[L_OPT]
                max_tendon_strain__57 = p[MAX_TENDON_STRAIN]
                e3__58 = exp(TENDON_TOE_SHAPE)
                return__58 = 99.0 * max_tendon_strain__57 * e3__58 / (166.0 * e3__58 - 67.0)
                toe_strain__57 = return__58
                toe__57 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__55, toe_strain__57) / toe_strain__57) - 1.0)
                linear__57 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__57 - toe_strain__57) * (strain__55 - toe_strain__57)
                return__57 = where(strain__55 > toe_strain__57, linear__57, where(strain__55 > 0.0, toe__57, 0.0))
                value__59 = return__57 / cos_a__55
                max_muscle_strain__60 = p[MAX_MUSCLE_STRAIN]
                k_shape_passive__60 = p[K_PASSIVE]
                value__60 = (exp(k_shape_passive__60 * (fmax(lam__55, 1.0) - 1.0) / max_muscle_strain__60) - 1.0) / (exp(k_shape_passive__60) - 1.0)
                return__60 = where(lam__55 > 1.0, value__60, 0.0)
                force__55 = value__59 - return__60
                a_c__55 = fmin(fmax(u, p[A_MIN]), 1.0)
                k_shape_active__61 = p[K_ACTIVE]
                return__61 = exp(-(lam__55 - 1.0) * (lam__55 - 1.0) / k_shape_active__61)
                af__62 = p[AF]
                flen__62 = p[FLEN]
                threshold__62 = p[FV_THRESHOLD]
                afl__62 = a_c__55 * return__61
                eccentric_end__62 = threshold__62 * flen__62 * afl__62
                fm0__62 = where(force__55 <= 0.0, 0.0, fmin(force__55, eccentric_end__62))
                shortening__62 = fm0__62 <= afl__62
                b__62 = where(shortening__62, afl__62 + fm0__62 / af__62, (2.0 + 2.0 / af__62) * (afl__62 * flen__62 - fm0__62) / (flen__62 - 1.0))
                db__62 = where(shortening__62, 1.0 / af__62, -(2.0 + 2.0 / af__62) / (flen__62 - 1.0))
                scale__62 = 0.25 + 0.75 * a_c__55
                v0__62 = scale__62 * (fm0__62 - afl__62) / b__62
                slope__62 = scale__62 / b__62 - scale__62 * (fm0__62 - afl__62) * db__62 / (b__62 * b__62)
                return__62 = v0__62 + slope__62 * (force__55 - fm0__62)
                v_n__55 = return__62
                v__55 = v_n__55 * p[V_MAX] * p[L_OPT]
                return__55 = where(lo__2 <= p[L_MIN], fmax(v__55, 0.0), v__55)
                return__44 = return__55 - cos_a__44 * share__44 * v_mt
                return__43 = -return__44
                if return__43 <= 0.0:
                    found__2 = True
                    break
                hi__2 = lo__2
        if found__2:
            for ___2 in range(200):
                mid__2 = 0.5 * (lo__2 + hi__2)
                if mid__2 <= lo__2 or mid__2 >= hi__2 or hi__2 - lo__2 <= 1e-15 * hi__2:
                    break
                l_m__65 = fmax(mid__2, p[L_MIN])
                s__65 = p[PENNATION_H] / l_m__65
                cos_a__65 = sqrt(1.0 - s__65 * s__65)
                return__65 = (l_m__65, cos_a__65, (l_mt - l_m__65 * cos_a__65 - p[SE_SLACK]) / p[SE_SLACK])
                l_used__64, cos_a__64, strain__64 = return__65
                lam__64 = l_used__64 / p[L_OPT]
                a_c__64 = fmin(fmax(u, p[A_MIN]), 1.0)
                value__66 = p[F_MAX]
                k_shape_active__67 = p[K_ACTIVE]
                value__68 = -2.0 * (lam__64 - 1.0) / k_shape_active__67
                return__69 = exp(-(lam__64 - 1.0) * (lam__64 - 1.0) / k_shape_active__67)
                return__67 = value__68 * return__69
                value__70 = a_c__64 * return__67
                max_muscle_strain__71 = p[MAX_MUSCLE_STRAIN]
                k_shape_passive__71 = p[K_PASSIVE]
                value__71 = k_shape_passive__71 * exp(k_shape_passive__71 * (fmax(lam__64, 1.0) - 1.0) / max_muscle_strain__71) / (max_muscle_strain__71 * (exp(k_shape_passive__71) - 1.0))
                return__71 = where(lam__64 > 1.0, value__71, 0.0)
                k_m__64 = value__66 * (value__70 + return__71) / p[L_OPT] * cos_a__64 * cos_a__64
                value__72 = p[F_MAX]
                max_tendon_strain__73 = p[MAX_TENDON_STRAIN]
                e3__74 = exp(TENDON_TOE_SHAPE)
                return__74 = 99.0 * max_tendon_strain__73 * e3__74 / (166.0 * e3__74 - 67.0)
                toe_strain__73 = return__74
                toe__73 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__73 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__64, toe_strain__73) / toe_strain__73)
                linear__73 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__73 - toe_strain__73)
                return__73 = where(strain__64 > toe_strain__73, linear__73, where(strain__64 > 0.0, toe__73, 0.0))
                k_t__64 = value__72 * return__73 / p[SE_SLACK]
                series__64 = k_m__64 + k_t__64
                share__64 = where(k_t__64 > 0.0, where(series__64 > 0.0, k_t__64 / where(series__64 > 0.0, series__64, 1.0), 1.0), 1.0)
                l_m__76 = fmax(mid__2, p[L_MIN])
                s__76 = p[PENNATION_H] / l_m__76
                cos_a__76 = sqrt(1.0 - s__76 * s__76)
                return__76 = (l_m__76, cos_a__76, (l_mt - l_m__76 * cos_a__76 - p[SE_SLACK]) / p[SE_SLACK])
                l_m__75, cos_a__75, strain__75 = return__76
                lam__75 = l_m__75 / p[L_OPT]
                max_tendon_strain__77 = p[MAX_TENDON_STRAIN]
                e3__78 = exp(TENDON_TOE_SHAPE)
                return__78 = 99.0 * max_tendon_strain__77 * e3__78 / (166.0 * e3__78 - 67.0)
                toe_strain__77 = return__78
                toe__77 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__75, toe_strain__77) / toe_strain__77) - 1.0)
                linear__77 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__77 - toe_strain__77) * (strain__75 - toe_strain__77)
                return__77 = where(strain__75 > toe_strain__77, linear__77, where(strain__75 > 0.0, toe__77, 0.0))
                value__79 = return__77 / cos_a__75
                max_muscle_strain__80 = p[MAX_MUSCLE_STRAIN]
                k_shape_passive__80 = p[K_PASSIVE]
                value__80 = (exp(k_shape_passive__80 * (fmax(lam__75, 1.0) - 1.0) / max_muscle_strain__80) - 1.0) / (exp(k_shape_passive__80) - 1.0)
                return__80 = where(lam__75 > 1.0, value__80, 0.0)
                force__75 = value__79 - return__80
                a_c__75 = fmin(fmax(u, p[A_MIN]), 1.0)
                k_shape_active__81 = p[K_ACTIVE]
                return__81 = exp(-(lam__75 - 1.0) * (lam__75 - 1.0) / k_shape_active__81)
                af__82 = p[AF]
                flen__82 = p[FLEN]
                threshold__82 = p[FV_THRESHOLD]
                afl__82 = a_c__75 * return__81
                eccentric_end__82 = threshold__82 * flen__82 * afl__82
                fm0__82 = where(force__75 <= 0.0, 0.0, fmin(force__75, eccentric_end__82))
                shortening__82 = fm0__82 <= afl__82
                b__82 = where(shortening__82, afl__82 + fm0__82 / af__82, (2.0 + 2.0 / af__82) * (afl__82 * flen__82 - fm0__82) / (flen__82 - 1.0))
                db__82 = where(shortening__82, 1.0 / af__82, -(2.0 + 2.0 / af__82) / (flen__82 - 1.0))
                scale__82 = 0.25 + 0.75 * a_c__75
                v0__82 = scale__82 * (fm0__82 - afl__82) / b__82
                slope__82 = scale__82 / b__82 - scale__82 * (fm0__82 - afl__82) * db__82 / (b__82 * b__82)
                return__82 = v0__82 + slope__82 * (force__75 - fm0__82)
                v_n__75 = return__82
                v__75 = v_n__75 * p[V_MAX] * p[L_OPT]
                return__75 = where(mid__2 <= p[L_MIN], fmax(v__75, 0.0), v__75)
                return__64 = return__75 - cos_a__64 * share__64 * v_mt
                return__63 = -return__64
                if return__63 > 0.0:
                    hi__2 = mid__2
                else:
                    lo__2 = mid__2
            l_m__2 = 0.5 * (lo__2 + hi__2)
    out[1] = l_m__2
    return out
