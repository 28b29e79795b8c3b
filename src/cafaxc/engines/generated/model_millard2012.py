# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'millard2012'.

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
from cafaxc.ops import fabs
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
    'equations/bezier.py': '14ebdd2e79caa5e5',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'models/class_parameters.py': '9a74caa5ce180903',
    'models/millard.py': 'd4f3ebdab5e8d1bc',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
AFL = 45
A_MIN = 38
BISECTIONS = 3
DAMPED = 40
DAMPING = 39
FPE = 219
FV = 111
FV_INV = 165
F_MAX = 0
HALLEY_STEPS = 2
L_MIN = 42
L_MT0 = 32
L_OPT = 1
MAXIMAL = 29
MIN_COSINE = 0.1
MOMENT_ARM = 33
NOT_FINITE = 2
OK = 0
PENNATION_H = 34
RELAX_GAP = 1e-14
RELAX_STABLE = 3.0
RELAX_STEP = 1.0
RIGID = 41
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
TFL = 249
TOO_MANY_STEPS = 3
V_MAX = 3
_A = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], [0.075, 0.225, 0.0, 0.0, 0.0, 0.0], [0.9777777777777777, -3.7333333333333334, 3.5555555555555554, 0.0, 0.0, 0.0], [2.9525986892242035, -11.595793324188385, 9.822892851699436, -0.2908093278463649, 0.0, 0.0], [2.8462752525252526, -10.757575757575758, 8.906422717743473, 0.2784090909090909, -0.2735313036020583, 0.0], [0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096]], _np.float64)
_B = _np.array([0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096, 0.0], _np.float64)
_C = _np.array([0.0, 0.2, 0.3, 0.8, 0.8888888888888888, 1.0, 1.0], _np.float64)
_E = _np.array([-0.0012326388888888888, 0.0, 0.0042527702905061394, -0.03697916666666667, 0.05086379716981132, -0.0419047619047619, 0.025], _np.float64)
_P = _np.array([[1.0, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835], [0.0, 0.0, 0.0, 0.0], [0.0, 4.023133379230305, -6.249321565289, 2.675424484351598], [0.0, -3.7324019615885042, 10.068970589843675, -5.685526961588504], [0.0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912], [0.0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455], [0.0, 1.3824689317781436, -3.764937863556287, 2.382468931778144]], _np.float64)
n = 2
n_muscle = 2
relax = _np.array([[0, 43, 44]], _np.int64)
segment = False
segment_1 = True
steps = 64
whole_range_first = False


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
            system_millard_rhs(t, t_lo, x, p, inp, k[0])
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
            system_millard_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                system_millard_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_state__22 = x__20[1]
        along__22 = l_mt__20 - p__19[SE_SLACK]
        h__22 = p__19[PENNATION_H]
        rigid__22 = fmax(sqrt(h__22 * h__22 + along__22 * along__22), p__19[L_MIN])
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        return__22 = where(return__23, rigid__22, fmax(l_state__22, p__19[L_MIN]))
        l_m__21 = return__22
        s__25 = p__19[PENNATION_H] / l_m__21
        return__25 = sqrt(1.0 - s__25 * s__25)
        cos_a__24 = return__25
        f_t__24, ___24 = curve_value(p__19, TFL, 2, (l_mt__20 - l_m__21 * cos_a__24) / p__19[SE_SLACK])
        return__24 = (f_t__24, cos_a__24)
        f_t__21, cos_a__21 = return__24
        f_pe__21, ___21 = curve_value(p__19, FPE, 2, l_m__21 / p__19[L_OPT])
        flag__26 = p__19[RIGID]
        return__26 = flag__26 > 0.5
        if return__26:
            f_l__21, ___21 = curve_value(p__19, AFL, 5, l_m__21 / p__19[L_OPT])
            a_c__21 = fmin(fmax(x__20[0], p__19[A_MIN]), 1.0)
            a__27 = x__20[0]
            l_state__27 = x__20[1]
            along__28 = l_mt__20 - p__19[SE_SLACK]
            h__28 = p__19[PENNATION_H]
            rigid__28 = fmax(sqrt(h__28 * h__28 + along__28 * along__28), p__19[L_MIN])
            flag__29 = p__19[RIGID]
            return__29 = flag__29 > 0.5
            return__28 = where(return__29, rigid__28, fmax(l_state__27, p__19[L_MIN]))
            l_m__27 = return__28
            l_n__27 = l_m__27 / p__19[L_OPT]
            a_c__27 = fmin(fmax(a__27, p__19[A_MIN]), 1.0)
            s__31 = p__19[PENNATION_H] / l_m__27
            return__31 = sqrt(1.0 - s__31 * s__31)
            cos_a__30 = return__31
            f_t__30, ___30 = curve_value(p__19, TFL, 2, (l_mt__20 - l_m__27 * cos_a__30) / p__19[SE_SLACK])
            return__30 = (f_t__30, cos_a__30)
            f_t__27, cos_a__27 = return__30
            f_l__27, ___27 = curve_value(p__19, AFL, 5, l_n__27)
            f_pe__27, ___27 = curve_value(p__19, FPE, 2, l_n__27)
            target__27 = f_t__27 / cos_a__27 - f_pe__27
            flag__32 = p__19[DAMPED]
            return__32 = flag__32 > 0.5
            if return__32:
                v_n__27, ___27, ___27 = curve_point(p__19, FV, 4, a_c__27 * f_l__27, p__19[DAMPING], target__27)
            else:
                v_n__27, ___27 = curve_value(p__19, FV_INV, 4, target__27 / (a_c__27 * f_l__27))
            v__27 = v_n__27 * p__19[V_MAX] * p__19[L_OPT]
            shortening_at_minimum__27 = where(l_state__27 <= p__19[L_MIN], where(v__27 <= 0.0, 1.0, 0.0), 0.0)
            v__27 = where(shortening_at_minimum__27 > 0.5, 0.0, v__27)
            slack__27 = l_mt__20 - l_m__27 * cos_a__27 < p__19[SE_SLACK] - 1e-14
            rigid__27 = where(slack__27, 0.0, 0.0 * cos_a__27)
            flag__33 = p__19[RIGID]
            return__33 = flag__33 > 0.5
            return__27 = where(return__33, rigid__27, v__27)
            v_n__21 = return__27 / (p__19[V_MAX] * p__19[L_OPT])
            f_v__21, ___21 = curve_value(p__19, FV, 4, v_n__21)
            f_t__21 = fmax(a_c__21 * f_l__21 * f_v__21 + f_pe__21 + p__19[DAMPING] * v_n__21, 0.0) * cos_a__21
        return__21 = (p__19[F_MAX] * f_t__21, p__19[F_MAX] * f_pe__21, p__19[F_MAX] * (f_t__21 / cos_a__21 - f_pe__21))
        return__20 = return__21
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def curve_point(p, base, n, a, b, c):
    x_lo, x_hi, y_lo, y_hi, d_lo, d_hi = (p[base], p[base + 1], p[base + 2], p[base + 3], p[base + 4], p[base + 5])
    first__1 = base + 6
    x0__1, x1__1, x2__1, x3__1, x4__1, x5__1 = (p[first__1], p[first__1 + 1], p[first__1 + 2], p[first__1 + 3], p[first__1 + 4], p[first__1 + 5])
    y0__1, y1__1, y2__1, y3__1, y4__1, y5__1 = (p[first__1 + 6], p[first__1 + 7], p[first__1 + 8], p[first__1 + 9], p[first__1 + 10], p[first__1 + 11])
    for k__1 in range(1, n):
        at__1 = first__1 + 12 * k__1
        later__1 = a * p[at__1 + 6] + b * p[at__1] <= c
        x0__1, x1__1, x2__1 = (where(later__1, p[at__1], x0__1), where(later__1, p[at__1 + 1], x1__1), where(later__1, p[at__1 + 2], x2__1))
        x3__1, x4__1, x5__1 = (where(later__1, p[at__1 + 3], x3__1), where(later__1, p[at__1 + 4], x4__1), where(later__1, p[at__1 + 5], x5__1))
        y0__1, y1__1, y2__1 = (where(later__1, p[at__1 + 6], y0__1), where(later__1, p[at__1 + 7], y1__1), where(later__1, p[at__1 + 8], y2__1))
        y3__1, y4__1, y5__1 = (where(later__1, p[at__1 + 9], y3__1), where(later__1, p[at__1 + 10], y4__1), where(later__1, p[at__1 + 11], y5__1))
    return__1 = (x0__1, x1__1, x2__1, x3__1, x4__1, x5__1, y0__1, y1__1, y2__1, y3__1, y4__1, y5__1)
    x0, x1, x2, x3, x4, x5, y0, y1, y2, y3, y4, y5 = return__1
    h0__2 = a * y0 + b * x0 - c
    h1__2 = a * y1 + b * x1
    h2__2 = a * y2 + b * x2
    h3__2 = a * y3 + b * x3
    h4__2 = a * y4 + b * x4
    h5__2 = a * y5 + b * x5
    lo__2 = 0.0
    hi__2 = 1.0
    h_lo__2 = h0__2
    h_hi__2 = h0__2 + h1__2 + h2__2 + h3__2 + h4__2 + h5__2
    for ___2 in range(BISECTIONS):
        mid__2 = 0.5 * (lo__2 + hi__2)
        return__3 = h0__2 + mid__2 * (h1__2 + mid__2 * (h2__2 + mid__2 * (h3__2 + mid__2 * (h4__2 + mid__2 * h5__2))))
        h_mid__2 = return__3
        below__2 = h_mid__2 < 0.0
        lo__2 = where(below__2, mid__2, lo__2)
        h_lo__2 = where(below__2, h_mid__2, h_lo__2)
        hi__2 = where(below__2, hi__2, mid__2)
        h_hi__2 = where(below__2, h_hi__2, h_mid__2)
    rise__2 = h_hi__2 - h_lo__2
    u__2 = fmin(fmax(lo__2 - h_lo__2 * (hi__2 - lo__2) / where(rise__2 > 0.0, rise__2, 1.0), lo__2), hi__2)
    for ___2 in range(HALLEY_STEPS):
        return__4 = h0__2 + u__2 * (h1__2 + u__2 * (h2__2 + u__2 * (h3__2 + u__2 * (h4__2 + u__2 * h5__2))))
        f__2 = return__4
        return__5 = h1__2 + u__2 * (2.0 * h2__2 + u__2 * (3.0 * h3__2 + u__2 * (4.0 * h4__2 + u__2 * 5.0 * h5__2)))
        d__2 = return__5
        value__6 = d__2 * d__2
        value__7 = 0.5 * f__2
        return__8 = 2.0 * h2__2 + u__2 * (6.0 * h3__2 + u__2 * (12.0 * h4__2 + u__2 * 20.0 * h5__2))
        den__2 = value__6 - value__7 * return__8
        step__2 = where(den__2 > 0.0, f__2 * d__2 / where(den__2 > 0.0, den__2, 1.0), 0.0)
        u__2 = fmin(fmax(u__2 - step__2, lo__2), hi__2)
    u = u__2
    return__9 = x0 + u * (x1 + u * (x2 + u * (x3 + u * (x4 + u * x5))))
    x = return__9
    return__10 = y0 + u * (y1 + u * (y2 + u * (y3 + u * (y4 + u * y5))))
    y = return__10
    return__11 = y1 + u * (2.0 * y2 + u * (3.0 * y3 + u * (4.0 * y4 + u * 5.0 * y5)))
    return__12 = x1 + u * (2.0 * x2 + u * (3.0 * x3 + u * (4.0 * x4 + u * 5.0 * x5)))
    dydx = return__11 / return__12
    den_lo = a * d_lo + b
    den_hi = a * d_hi + b
    t_lo = (c - a * y_lo - b * x_lo) / where(den_lo > 0.0, den_lo, 1.0)
    t_hi = (c - a * y_hi - b * x_hi) / where(den_hi > 0.0, den_hi, 1.0)
    left = a * y_lo + b * x_lo > c
    right = a * y_hi + b * x_hi < c
    x = where(left, x_lo + t_lo, where(right, x_hi + t_hi, x))
    y = where(left, y_lo + d_lo * t_lo, where(right, y_hi + d_hi * t_hi, y))
    dydx = where(left, d_lo, where(right, d_hi, dydx))
    return (x, y, dydx)


@_register_jitable
def curve_value(p, base, n, x):
    x_lo, x_hi, y_lo, y_hi, d_lo, d_hi = (p[base], p[base + 1], p[base + 2], p[base + 3], p[base + 4], p[base + 5])
    first__1 = base + 6
    x0__1, x1__1, x2__1, x3__1, x4__1, x5__1 = (p[first__1], p[first__1 + 1], p[first__1 + 2], p[first__1 + 3], p[first__1 + 4], p[first__1 + 5])
    y0__1, y1__1, y2__1, y3__1, y4__1, y5__1 = (p[first__1 + 6], p[first__1 + 7], p[first__1 + 8], p[first__1 + 9], p[first__1 + 10], p[first__1 + 11])
    for k__1 in range(1, n):
        at__1 = first__1 + 12 * k__1
        later__1 = 0.0 * p[at__1 + 6] + 1.0 * p[at__1] <= x
        x0__1, x1__1, x2__1 = (where(later__1, p[at__1], x0__1), where(later__1, p[at__1 + 1], x1__1), where(later__1, p[at__1 + 2], x2__1))
        x3__1, x4__1, x5__1 = (where(later__1, p[at__1 + 3], x3__1), where(later__1, p[at__1 + 4], x4__1), where(later__1, p[at__1 + 5], x5__1))
        y0__1, y1__1, y2__1 = (where(later__1, p[at__1 + 6], y0__1), where(later__1, p[at__1 + 7], y1__1), where(later__1, p[at__1 + 8], y2__1))
        y3__1, y4__1, y5__1 = (where(later__1, p[at__1 + 9], y3__1), where(later__1, p[at__1 + 10], y4__1), where(later__1, p[at__1 + 11], y5__1))
    return__1 = (x0__1, x1__1, x2__1, x3__1, x4__1, x5__1, y0__1, y1__1, y2__1, y3__1, y4__1, y5__1)
    x0, x1, x2, x3, x4, x5, y0, y1, y2, y3, y4, y5 = return__1
    h0__2 = x0 - x
    lo__2 = 0.0
    hi__2 = 1.0
    h_lo__2 = h0__2
    h_hi__2 = h0__2 + x1 + x2 + x3 + x4 + x5
    for ___2 in range(BISECTIONS):
        mid__2 = 0.5 * (lo__2 + hi__2)
        return__3 = h0__2 + mid__2 * (x1 + mid__2 * (x2 + mid__2 * (x3 + mid__2 * (x4 + mid__2 * x5))))
        h_mid__2 = return__3
        below__2 = h_mid__2 < 0.0
        lo__2 = where(below__2, mid__2, lo__2)
        h_lo__2 = where(below__2, h_mid__2, h_lo__2)
        hi__2 = where(below__2, hi__2, mid__2)
        h_hi__2 = where(below__2, h_hi__2, h_mid__2)
    rise__2 = h_hi__2 - h_lo__2
    u__2 = fmin(fmax(lo__2 - h_lo__2 * (hi__2 - lo__2) / where(rise__2 > 0.0, rise__2, 1.0), lo__2), hi__2)
    for ___2 in range(HALLEY_STEPS):
        return__4 = h0__2 + u__2 * (x1 + u__2 * (x2 + u__2 * (x3 + u__2 * (x4 + u__2 * x5))))
        f__2 = return__4
        return__5 = x1 + u__2 * (2.0 * x2 + u__2 * (3.0 * x3 + u__2 * (4.0 * x4 + u__2 * 5.0 * x5)))
        d__2 = return__5
        value__6 = d__2 * d__2
        value__7 = 0.5 * f__2
        return__8 = 2.0 * x2 + u__2 * (6.0 * x3 + u__2 * (12.0 * x4 + u__2 * 20.0 * x5))
        den__2 = value__6 - value__7 * return__8
        step__2 = where(den__2 > 0.0, f__2 * d__2 / where(den__2 > 0.0, den__2, 1.0), 0.0)
        u__2 = fmin(fmax(u__2 - step__2, lo__2), hi__2)
    u = u__2
    return__9 = y0 + u * (y1 + u * (y2 + u * (y3 + u * (y4 + u * y5))))
    y = return__9
    return__10 = y1 + u * (2.0 * y2 + u * (3.0 * y3 + u * (4.0 * y4 + u * 5.0 * y5)))
    return__11 = x1 + u * (2.0 * x2 + u * (3.0 * x3 + u * (4.0 * x4 + u * 5.0 * x5)))
    dydx = return__10 / return__11
    left = x_lo > x
    right = x_hi < x
    y = where(left, y_lo + d_lo * (x - x_lo), where(right, y_hi + d_hi * (x - x_hi), y))
    dydx = where(left, d_lo, where(right, d_hi, dydx))
    return (y, dydx)


@_register_jitable
def system_millard_rhs(t, t_lo, x, p, inp, out):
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
    u_c__6 = fmin(fmax(u, p[A_MIN]), 1.0)
    a_c__6 = fmin(fmax(a__5, p[A_MIN]), 1.0)
    tau__6 = where(u_c__6 > a_c__6, p[TAU_ACT] * (0.5 + 1.5 * a_c__6), p[TAU_DEACT] / (0.5 + 1.5 * a_c__6))
    flag__7 = p[MAXIMAL]
    return__7 = flag__7 > 0.5
    return__6 = where(return__7, 0.0, (u_c__6 - a_c__6) / tau__6)
    along__9 = l_mt - p[SE_SLACK]
    h__9 = p[PENNATION_H]
    rigid__9 = fmax(sqrt(h__9 * h__9 + along__9 * along__9), p[L_MIN])
    flag__10 = p[RIGID]
    return__10 = flag__10 > 0.5
    return__9 = where(return__10, rigid__9, fmax(l_m__5, p[L_MIN]))
    l_m__8 = return__9
    l_n__8 = l_m__8 / p[L_OPT]
    a_c__8 = fmin(fmax(a__5, p[A_MIN]), 1.0)
    s__12 = p[PENNATION_H] / l_m__8
    return__12 = sqrt(1.0 - s__12 * s__12)
    cos_a__11 = return__12
    f_t__11, ___11 = curve_value(p, TFL, 2, (l_mt - l_m__8 * cos_a__11) / p[SE_SLACK])
    return__11 = (f_t__11, cos_a__11)
    f_t__8, cos_a__8 = return__11
    f_l__8, ___8 = curve_value(p, AFL, 5, l_n__8)
    f_pe__8, ___8 = curve_value(p, FPE, 2, l_n__8)
    target__8 = f_t__8 / cos_a__8 - f_pe__8
    flag__13 = p[DAMPED]
    return__13 = flag__13 > 0.5
    if return__13:
        v_n__8, ___8, ___8 = curve_point(p, FV, 4, a_c__8 * f_l__8, p[DAMPING], target__8)
    else:
        v_n__8, ___8 = curve_value(p, FV_INV, 4, target__8 / (a_c__8 * f_l__8))
    v__8 = v_n__8 * p[V_MAX] * p[L_OPT]
    shortening_at_minimum__8 = where(l_m__5 <= p[L_MIN], where(v__8 <= 0.0, 1.0, 0.0), 0.0)
    v__8 = where(shortening_at_minimum__8 > 0.5, 0.0, v__8)
    slack__8 = l_mt - l_m__8 * cos_a__8 < p[SE_SLACK] - 1e-14
    rigid__8 = where(slack__8, 0.0, v_mt * cos_a__8)
    flag__14 = p[RIGID]
    return__14 = flag__14 > 0.5
    return__8 = where(return__14, rigid__8, v__8)
    return__5 = (return__6, return__8)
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
        end = dopri5_finish_millard2012_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_millard2012_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            system_millard_rhs(t, t_lo, x, p, inp, k[0])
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
            system_millard_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                system_millard_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_state__22 = x__20[1]
        along__22 = l_mt__20 - p__19[SE_SLACK]
        h__22 = p__19[PENNATION_H]
        rigid__22 = fmax(sqrt(h__22 * h__22 + along__22 * along__22), p__19[L_MIN])
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        return__22 = where(return__23, rigid__22, fmax(l_state__22, p__19[L_MIN]))
        l_m__21 = return__22
        s__25 = p__19[PENNATION_H] / l_m__21
        return__25 = sqrt(1.0 - s__25 * s__25)
        cos_a__24 = return__25
        f_t__24, ___24 = curve_value(p__19, TFL, 2, (l_mt__20 - l_m__21 * cos_a__24) / p__19[SE_SLACK])
        return__24 = (f_t__24, cos_a__24)
        f_t__21, cos_a__21 = return__24
        f_pe__21, ___21 = curve_value(p__19, FPE, 2, l_m__21 / p__19[L_OPT])
        flag__26 = p__19[RIGID]
        return__26 = flag__26 > 0.5
        if return__26:
            f_l__21, ___21 = curve_value(p__19, AFL, 5, l_m__21 / p__19[L_OPT])
            a_c__21 = fmin(fmax(x__20[0], p__19[A_MIN]), 1.0)
            a__27 = x__20[0]
            l_state__27 = x__20[1]
            along__28 = l_mt__20 - p__19[SE_SLACK]
            h__28 = p__19[PENNATION_H]
            rigid__28 = fmax(sqrt(h__28 * h__28 + along__28 * along__28), p__19[L_MIN])
            flag__29 = p__19[RIGID]
            return__29 = flag__29 > 0.5
            return__28 = where(return__29, rigid__28, fmax(l_state__27, p__19[L_MIN]))
            l_m__27 = return__28
            l_n__27 = l_m__27 / p__19[L_OPT]
            a_c__27 = fmin(fmax(a__27, p__19[A_MIN]), 1.0)
            s__31 = p__19[PENNATION_H] / l_m__27
            return__31 = sqrt(1.0 - s__31 * s__31)
            cos_a__30 = return__31
            f_t__30, ___30 = curve_value(p__19, TFL, 2, (l_mt__20 - l_m__27 * cos_a__30) / p__19[SE_SLACK])
            return__30 = (f_t__30, cos_a__30)
            f_t__27, cos_a__27 = return__30
            f_l__27, ___27 = curve_value(p__19, AFL, 5, l_n__27)
            f_pe__27, ___27 = curve_value(p__19, FPE, 2, l_n__27)
            target__27 = f_t__27 / cos_a__27 - f_pe__27
            flag__32 = p__19[DAMPED]
            return__32 = flag__32 > 0.5
            if return__32:
                v_n__27, ___27, ___27 = curve_point(p__19, FV, 4, a_c__27 * f_l__27, p__19[DAMPING], target__27)
            else:
                v_n__27, ___27 = curve_value(p__19, FV_INV, 4, target__27 / (a_c__27 * f_l__27))
            v__27 = v_n__27 * p__19[V_MAX] * p__19[L_OPT]
            shortening_at_minimum__27 = where(l_state__27 <= p__19[L_MIN], where(v__27 <= 0.0, 1.0, 0.0), 0.0)
            v__27 = where(shortening_at_minimum__27 > 0.5, 0.0, v__27)
            slack__27 = l_mt__20 - l_m__27 * cos_a__27 < p__19[SE_SLACK] - 1e-14
            rigid__27 = where(slack__27, 0.0, 0.0 * cos_a__27)
            flag__33 = p__19[RIGID]
            return__33 = flag__33 > 0.5
            return__27 = where(return__33, rigid__27, v__27)
            v_n__21 = return__27 / (p__19[V_MAX] * p__19[L_OPT])
            f_v__21, ___21 = curve_value(p__19, FV, 4, v_n__21)
            f_t__21 = fmax(a_c__21 * f_l__21 * f_v__21 + f_pe__21 + p__19[DAMPING] * v_n__21, 0.0) * cos_a__21
        return__21 = (p__19[F_MAX] * f_t__21, p__19[F_MAX] * f_pe__21, p__19[F_MAX] * (f_t__21 / cos_a__21 - f_pe__21))
        return__20 = return__21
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
    system_millard_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_millard2012_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
            segment_system_millard_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_millard_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                segment_system_millard_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_state__22 = x__20[1]
        along__22 = l_mt__20 - p__19[SE_SLACK]
        h__22 = p__19[PENNATION_H]
        rigid__22 = fmax(sqrt(h__22 * h__22 + along__22 * along__22), p__19[L_MIN])
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        return__22 = where(return__23, rigid__22, fmax(l_state__22, p__19[L_MIN]))
        l_m__21 = return__22
        s__25 = p__19[PENNATION_H] / l_m__21
        return__25 = sqrt(1.0 - s__25 * s__25)
        cos_a__24 = return__25
        f_t__24, ___24 = curve_value_1(p__19, TFL, 2, (l_mt__20 - l_m__21 * cos_a__24) / p__19[SE_SLACK])
        return__24 = (f_t__24, cos_a__24)
        f_t__21, cos_a__21 = return__24
        f_pe__21, ___21 = curve_value_1(p__19, FPE, 2, l_m__21 / p__19[L_OPT])
        flag__26 = p__19[RIGID]
        return__26 = flag__26 > 0.5
        if return__26:
            f_l__21, ___21 = curve_value_1(p__19, AFL, 5, l_m__21 / p__19[L_OPT])
            a_c__21 = fmin(fmax(x__20[0], p__19[A_MIN]), 1.0)
            a__27 = x__20[0]
            l_state__27 = x__20[1]
            along__28 = l_mt__20 - p__19[SE_SLACK]
            h__28 = p__19[PENNATION_H]
            rigid__28 = fmax(sqrt(h__28 * h__28 + along__28 * along__28), p__19[L_MIN])
            flag__29 = p__19[RIGID]
            return__29 = flag__29 > 0.5
            return__28 = where(return__29, rigid__28, fmax(l_state__27, p__19[L_MIN]))
            l_m__27 = return__28
            l_n__27 = l_m__27 / p__19[L_OPT]
            a_c__27 = fmin(fmax(a__27, p__19[A_MIN]), 1.0)
            s__31 = p__19[PENNATION_H] / l_m__27
            return__31 = sqrt(1.0 - s__31 * s__31)
            cos_a__30 = return__31
            f_t__30, ___30 = curve_value_1(p__19, TFL, 2, (l_mt__20 - l_m__27 * cos_a__30) / p__19[SE_SLACK])
            return__30 = (f_t__30, cos_a__30)
            f_t__27, cos_a__27 = return__30
            f_l__27, ___27 = curve_value_1(p__19, AFL, 5, l_n__27)
            f_pe__27, ___27 = curve_value_1(p__19, FPE, 2, l_n__27)
            target__27 = f_t__27 / cos_a__27 - f_pe__27
            flag__32 = p__19[DAMPED]
            return__32 = flag__32 > 0.5
            if return__32:
                v_n__27, ___27, ___27 = curve_point_1(p__19, FV, 4, a_c__27 * f_l__27, p__19[DAMPING], target__27)
            else:
                v_n__27, ___27 = curve_value_1(p__19, FV_INV, 4, target__27 / (a_c__27 * f_l__27))
            v__27 = v_n__27 * p__19[V_MAX] * p__19[L_OPT]
            shortening_at_minimum__27 = where(l_state__27 <= p__19[L_MIN], where(v__27 <= 0.0, 1.0, 0.0), 0.0)
            v__27 = where(shortening_at_minimum__27 > 0.5, 0.0, v__27)
            slack__27 = l_mt__20 - l_m__27 * cos_a__27 < p__19[SE_SLACK] - 1e-14
            rigid__27 = where(slack__27, 0.0, 0.0 * cos_a__27)
            flag__33 = p__19[RIGID]
            return__33 = flag__33 > 0.5
            return__27 = where(return__33, rigid__27, v__27)
            v_n__21 = return__27 / (p__19[V_MAX] * p__19[L_OPT])
            f_v__21, ___21 = curve_value_1(p__19, FV, 4, v_n__21)
            f_t__21 = fmax(a_c__21 * f_l__21 * f_v__21 + f_pe__21 + p__19[DAMPING] * v_n__21, 0.0) * cos_a__21
        return__21 = (p__19[F_MAX] * f_t__21, p__19[F_MAX] * f_pe__21, p__19[F_MAX] * (f_t__21 / cos_a__21 - f_pe__21))
        return__20 = return__21
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def curve_point_1(p, base, n, a, b, c):
    x_lo, x_hi, y_lo, y_hi, d_lo, d_hi = (p[base], p[base + 1], p[base + 2], p[base + 3], p[base + 4], p[base + 5])
    first__1 = base + 6
    x0__1, x1__1, x2__1, x3__1, x4__1, x5__1 = (p[first__1], p[first__1 + 1], p[first__1 + 2], p[first__1 + 3], p[first__1 + 4], p[first__1 + 5])
    y0__1, y1__1, y2__1, y3__1, y4__1, y5__1 = (p[first__1 + 6], p[first__1 + 7], p[first__1 + 8], p[first__1 + 9], p[first__1 + 10], p[first__1 + 11])
    for k__1 in range(1, n):
        at__1 = first__1 + 12 * k__1
        later__1 = a * p[at__1 + 6] + b * p[at__1] <= c
        x0__1, x1__1, x2__1 = (where(later__1, p[at__1], x0__1), where(later__1, p[at__1 + 1], x1__1), where(later__1, p[at__1 + 2], x2__1))
        x3__1, x4__1, x5__1 = (where(later__1, p[at__1 + 3], x3__1), where(later__1, p[at__1 + 4], x4__1), where(later__1, p[at__1 + 5], x5__1))
        y0__1, y1__1, y2__1 = (where(later__1, p[at__1 + 6], y0__1), where(later__1, p[at__1 + 7], y1__1), where(later__1, p[at__1 + 8], y2__1))
        y3__1, y4__1, y5__1 = (where(later__1, p[at__1 + 9], y3__1), where(later__1, p[at__1 + 10], y4__1), where(later__1, p[at__1 + 11], y5__1))
    return__1 = (x0__1, x1__1, x2__1, x3__1, x4__1, x5__1, y0__1, y1__1, y2__1, y3__1, y4__1, y5__1)
    x0, x1, x2, x3, x4, x5, y0, y1, y2, y3, y4, y5 = return__1
    h0__2 = a * y0 + b * x0 - c
    h1__2 = a * y1 + b * x1
    h2__2 = a * y2 + b * x2
    h3__2 = a * y3 + b * x3
    h4__2 = a * y4 + b * x4
    h5__2 = a * y5 + b * x5
    lo__2 = 0.0
    hi__2 = 1.0
    h_lo__2 = h0__2
    h_hi__2 = h0__2 + h1__2 + h2__2 + h3__2 + h4__2 + h5__2
    for ___2 in range(BISECTIONS):
        mid__2 = 0.5 * (lo__2 + hi__2)
        return__3 = h0__2 + mid__2 * (h1__2 + mid__2 * (h2__2 + mid__2 * (h3__2 + mid__2 * (h4__2 + mid__2 * h5__2))))
        h_mid__2 = return__3
        below__2 = h_mid__2 < 0.0
        lo__2 = where(below__2, mid__2, lo__2)
        h_lo__2 = where(below__2, h_mid__2, h_lo__2)
        hi__2 = where(below__2, hi__2, mid__2)
        h_hi__2 = where(below__2, h_hi__2, h_mid__2)
    rise__2 = h_hi__2 - h_lo__2
    u__2 = fmin(fmax(lo__2 - h_lo__2 * (hi__2 - lo__2) / where(rise__2 > 0.0, rise__2, 1.0), lo__2), hi__2)
    for ___2 in range(HALLEY_STEPS):
        return__4 = h0__2 + u__2 * (h1__2 + u__2 * (h2__2 + u__2 * (h3__2 + u__2 * (h4__2 + u__2 * h5__2))))
        f__2 = return__4
        return__5 = h1__2 + u__2 * (2.0 * h2__2 + u__2 * (3.0 * h3__2 + u__2 * (4.0 * h4__2 + u__2 * 5.0 * h5__2)))
        d__2 = return__5
        value__6 = d__2 * d__2
        value__7 = 0.5 * f__2
        return__8 = 2.0 * h2__2 + u__2 * (6.0 * h3__2 + u__2 * (12.0 * h4__2 + u__2 * 20.0 * h5__2))
        den__2 = value__6 - value__7 * return__8
        step__2 = where(den__2 > 0.0, f__2 * d__2 / where(den__2 > 0.0, den__2, 1.0), 0.0)
        u__2 = fmin(fmax(u__2 - step__2, lo__2), hi__2)
    u = u__2
    return__9 = x0 + u * (x1 + u * (x2 + u * (x3 + u * (x4 + u * x5))))
    x = return__9
    return__10 = y0 + u * (y1 + u * (y2 + u * (y3 + u * (y4 + u * y5))))
    y = return__10
    return__11 = y1 + u * (2.0 * y2 + u * (3.0 * y3 + u * (4.0 * y4 + u * 5.0 * y5)))
    return__12 = x1 + u * (2.0 * x2 + u * (3.0 * x3 + u * (4.0 * x4 + u * 5.0 * x5)))
    dydx = return__11 / return__12
    den_lo = a * d_lo + b
    den_hi = a * d_hi + b
    t_lo = (c - a * y_lo - b * x_lo) / where(den_lo > 0.0, den_lo, 1.0)
    t_hi = (c - a * y_hi - b * x_hi) / where(den_hi > 0.0, den_hi, 1.0)
    left = a * y_lo + b * x_lo > c
    right = a * y_hi + b * x_hi < c
    x = where(left, x_lo + t_lo, where(right, x_hi + t_hi, x))
    y = where(left, y_lo + d_lo * t_lo, where(right, y_hi + d_hi * t_hi, y))
    dydx = where(left, d_lo, where(right, d_hi, dydx))
    return (x, y, dydx)


@_register_jitable
def curve_value_1(p, base, n, x):
    x_lo, x_hi, y_lo, y_hi, d_lo, d_hi = (p[base], p[base + 1], p[base + 2], p[base + 3], p[base + 4], p[base + 5])
    first__1 = base + 6
    x0__1, x1__1, x2__1, x3__1, x4__1, x5__1 = (p[first__1], p[first__1 + 1], p[first__1 + 2], p[first__1 + 3], p[first__1 + 4], p[first__1 + 5])
    y0__1, y1__1, y2__1, y3__1, y4__1, y5__1 = (p[first__1 + 6], p[first__1 + 7], p[first__1 + 8], p[first__1 + 9], p[first__1 + 10], p[first__1 + 11])
    for k__1 in range(1, n):
        at__1 = first__1 + 12 * k__1
        later__1 = 0.0 * p[at__1 + 6] + 1.0 * p[at__1] <= x
        x0__1, x1__1, x2__1 = (where(later__1, p[at__1], x0__1), where(later__1, p[at__1 + 1], x1__1), where(later__1, p[at__1 + 2], x2__1))
        x3__1, x4__1, x5__1 = (where(later__1, p[at__1 + 3], x3__1), where(later__1, p[at__1 + 4], x4__1), where(later__1, p[at__1 + 5], x5__1))
        y0__1, y1__1, y2__1 = (where(later__1, p[at__1 + 6], y0__1), where(later__1, p[at__1 + 7], y1__1), where(later__1, p[at__1 + 8], y2__1))
        y3__1, y4__1, y5__1 = (where(later__1, p[at__1 + 9], y3__1), where(later__1, p[at__1 + 10], y4__1), where(later__1, p[at__1 + 11], y5__1))
    return__1 = (x0__1, x1__1, x2__1, x3__1, x4__1, x5__1, y0__1, y1__1, y2__1, y3__1, y4__1, y5__1)
    x0, x1, x2, x3, x4, x5, y0, y1, y2, y3, y4, y5 = return__1
    h0__2 = x0 - x
    lo__2 = 0.0
    hi__2 = 1.0
    h_lo__2 = h0__2
    h_hi__2 = h0__2 + x1 + x2 + x3 + x4 + x5
    for ___2 in range(BISECTIONS):
        mid__2 = 0.5 * (lo__2 + hi__2)
        return__3 = h0__2 + mid__2 * (x1 + mid__2 * (x2 + mid__2 * (x3 + mid__2 * (x4 + mid__2 * x5))))
        h_mid__2 = return__3
        below__2 = h_mid__2 < 0.0
        lo__2 = where(below__2, mid__2, lo__2)
        h_lo__2 = where(below__2, h_mid__2, h_lo__2)
        hi__2 = where(below__2, hi__2, mid__2)
        h_hi__2 = where(below__2, h_hi__2, h_mid__2)
    rise__2 = h_hi__2 - h_lo__2
    u__2 = fmin(fmax(lo__2 - h_lo__2 * (hi__2 - lo__2) / where(rise__2 > 0.0, rise__2, 1.0), lo__2), hi__2)
    for ___2 in range(HALLEY_STEPS):
        return__4 = h0__2 + u__2 * (x1 + u__2 * (x2 + u__2 * (x3 + u__2 * (x4 + u__2 * x5))))
        f__2 = return__4
        return__5 = x1 + u__2 * (2.0 * x2 + u__2 * (3.0 * x3 + u__2 * (4.0 * x4 + u__2 * 5.0 * x5)))
        d__2 = return__5
        value__6 = d__2 * d__2
        value__7 = 0.5 * f__2
        return__8 = 2.0 * x2 + u__2 * (6.0 * x3 + u__2 * (12.0 * x4 + u__2 * 20.0 * x5))
        den__2 = value__6 - value__7 * return__8
        step__2 = where(den__2 > 0.0, f__2 * d__2 / where(den__2 > 0.0, den__2, 1.0), 0.0)
        u__2 = fmin(fmax(u__2 - step__2, lo__2), hi__2)
    u = u__2
    return__9 = y0 + u * (y1 + u * (y2 + u * (y3 + u * (y4 + u * y5))))
    y = return__9
    return__10 = y1 + u * (2.0 * y2 + u * (3.0 * y3 + u * (4.0 * y4 + u * 5.0 * y5)))
    return__11 = x1 + u * (2.0 * x2 + u * (3.0 * x3 + u * (4.0 * x4 + u * 5.0 * x5)))
    dydx = return__10 / return__11
    left = x_lo > x
    right = x_hi < x
    y = where(left, y_lo + d_lo * (x - x_lo), where(right, y_hi + d_hi * (x - x_hi), y))
    dydx = where(left, d_lo, where(right, d_hi, dydx))
    return (y, dydx)


@_register_jitable
def segment_system_millard_rhs(t, t_lo, x, p, inp, out):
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
    u_c__5 = fmin(fmax(u, p[A_MIN]), 1.0)
    a_c__5 = fmin(fmax(a__4, p[A_MIN]), 1.0)
    tau__5 = where(u_c__5 > a_c__5, p[TAU_ACT] * (0.5 + 1.5 * a_c__5), p[TAU_DEACT] / (0.5 + 1.5 * a_c__5))
    flag__6 = p[MAXIMAL]
    return__6 = flag__6 > 0.5
    return__5 = where(return__6, 0.0, (u_c__5 - a_c__5) / tau__5)
    along__8 = l_mt - p[SE_SLACK]
    h__8 = p[PENNATION_H]
    rigid__8 = fmax(sqrt(h__8 * h__8 + along__8 * along__8), p[L_MIN])
    flag__9 = p[RIGID]
    return__9 = flag__9 > 0.5
    return__8 = where(return__9, rigid__8, fmax(l_m__4, p[L_MIN]))
    l_m__7 = return__8
    l_n__7 = l_m__7 / p[L_OPT]
    a_c__7 = fmin(fmax(a__4, p[A_MIN]), 1.0)
    s__11 = p[PENNATION_H] / l_m__7
    return__11 = sqrt(1.0 - s__11 * s__11)
    cos_a__10 = return__11
    f_t__10, ___10 = curve_value_1(p, TFL, 2, (l_mt - l_m__7 * cos_a__10) / p[SE_SLACK])
    return__10 = (f_t__10, cos_a__10)
    f_t__7, cos_a__7 = return__10
    f_l__7, ___7 = curve_value_1(p, AFL, 5, l_n__7)
    f_pe__7, ___7 = curve_value_1(p, FPE, 2, l_n__7)
    target__7 = f_t__7 / cos_a__7 - f_pe__7
    flag__12 = p[DAMPED]
    return__12 = flag__12 > 0.5
    if return__12:
        v_n__7, ___7, ___7 = curve_point_1(p, FV, 4, a_c__7 * f_l__7, p[DAMPING], target__7)
    else:
        v_n__7, ___7 = curve_value_1(p, FV_INV, 4, target__7 / (a_c__7 * f_l__7))
    v__7 = v_n__7 * p[V_MAX] * p[L_OPT]
    shortening_at_minimum__7 = where(l_m__4 <= p[L_MIN], where(v__7 <= 0.0, 1.0, 0.0), 0.0)
    v__7 = where(shortening_at_minimum__7 > 0.5, 0.0, v__7)
    slack__7 = l_mt - l_m__7 * cos_a__7 < p[SE_SLACK] - 1e-14
    rigid__7 = where(slack__7, 0.0, v_mt * cos_a__7)
    flag__13 = p[RIGID]
    return__13 = flag__13 > 0.5
    return__7 = where(return__13, rigid__7, v__7)
    return__4 = (return__5, return__7)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__14 = x[n_muscle - 1]
    f_max__14, toe_strain__14, toe_force__14, stiffness__14, shape__14, exp_shape__14 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__17 = p[PENNATION_H]
    s__17 = height__17 / l_m__14
    return__17 = sqrt(fmax(1.0 - s__17 * s__17, MIN_COSINE * MIN_COSINE))
    return__16 = return__17
    return__15 = (l_mt - l_m__14 * return__16 - p[SE_SLACK]) / p[SE_SLACK]
    eps__14 = return__15
    toe__18 = toe_force__14 / (exp_shape__14 - 1.0) * (exp(shape__14 * fmin(eps__14, toe_strain__14) / toe_strain__14) - 1.0)
    linear__18 = toe_force__14 + stiffness__14 * (eps__14 - toe_strain__14)
    return__18 = where(eps__14 <= 0.0, 0.0, where(eps__14 < toe_strain__14, toe__18, linear__18))
    return__14 = f_max__14 * return__18
    f_se = return__14
    out[n_muscle] = omega
    moment_arm__19 = p[MOMENT_ARM]
    inertia__19 = seg[0]
    gravity_moment__19 = seg[1]
    hang_angle__19 = seg[2]
    return__19 = (-moment_arm__19 * f_se + gravity_moment__19 * sin(hang_angle__19 - angle)) / inertia__19
    out[n_muscle + 1] = return__19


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
        end = dopri5_finish_millard2012_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_millard2012_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            segment_system_millard_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_millard_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                segment_system_millard_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_state__22 = x__20[1]
        along__22 = l_mt__20 - p__19[SE_SLACK]
        h__22 = p__19[PENNATION_H]
        rigid__22 = fmax(sqrt(h__22 * h__22 + along__22 * along__22), p__19[L_MIN])
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        return__22 = where(return__23, rigid__22, fmax(l_state__22, p__19[L_MIN]))
        l_m__21 = return__22
        s__25 = p__19[PENNATION_H] / l_m__21
        return__25 = sqrt(1.0 - s__25 * s__25)
        cos_a__24 = return__25
        f_t__24, ___24 = curve_value_1(p__19, TFL, 2, (l_mt__20 - l_m__21 * cos_a__24) / p__19[SE_SLACK])
        return__24 = (f_t__24, cos_a__24)
        f_t__21, cos_a__21 = return__24
        f_pe__21, ___21 = curve_value_1(p__19, FPE, 2, l_m__21 / p__19[L_OPT])
        flag__26 = p__19[RIGID]
        return__26 = flag__26 > 0.5
        if return__26:
            f_l__21, ___21 = curve_value_1(p__19, AFL, 5, l_m__21 / p__19[L_OPT])
            a_c__21 = fmin(fmax(x__20[0], p__19[A_MIN]), 1.0)
            a__27 = x__20[0]
            l_state__27 = x__20[1]
            along__28 = l_mt__20 - p__19[SE_SLACK]
            h__28 = p__19[PENNATION_H]
            rigid__28 = fmax(sqrt(h__28 * h__28 + along__28 * along__28), p__19[L_MIN])
            flag__29 = p__19[RIGID]
            return__29 = flag__29 > 0.5
            return__28 = where(return__29, rigid__28, fmax(l_state__27, p__19[L_MIN]))
            l_m__27 = return__28
            l_n__27 = l_m__27 / p__19[L_OPT]
            a_c__27 = fmin(fmax(a__27, p__19[A_MIN]), 1.0)
            s__31 = p__19[PENNATION_H] / l_m__27
            return__31 = sqrt(1.0 - s__31 * s__31)
            cos_a__30 = return__31
            f_t__30, ___30 = curve_value_1(p__19, TFL, 2, (l_mt__20 - l_m__27 * cos_a__30) / p__19[SE_SLACK])
            return__30 = (f_t__30, cos_a__30)
            f_t__27, cos_a__27 = return__30
            f_l__27, ___27 = curve_value_1(p__19, AFL, 5, l_n__27)
            f_pe__27, ___27 = curve_value_1(p__19, FPE, 2, l_n__27)
            target__27 = f_t__27 / cos_a__27 - f_pe__27
            flag__32 = p__19[DAMPED]
            return__32 = flag__32 > 0.5
            if return__32:
                v_n__27, ___27, ___27 = curve_point_1(p__19, FV, 4, a_c__27 * f_l__27, p__19[DAMPING], target__27)
            else:
                v_n__27, ___27 = curve_value_1(p__19, FV_INV, 4, target__27 / (a_c__27 * f_l__27))
            v__27 = v_n__27 * p__19[V_MAX] * p__19[L_OPT]
            shortening_at_minimum__27 = where(l_state__27 <= p__19[L_MIN], where(v__27 <= 0.0, 1.0, 0.0), 0.0)
            v__27 = where(shortening_at_minimum__27 > 0.5, 0.0, v__27)
            slack__27 = l_mt__20 - l_m__27 * cos_a__27 < p__19[SE_SLACK] - 1e-14
            rigid__27 = where(slack__27, 0.0, 0.0 * cos_a__27)
            flag__33 = p__19[RIGID]
            return__33 = flag__33 > 0.5
            return__27 = where(return__33, rigid__27, v__27)
            v_n__21 = return__27 / (p__19[V_MAX] * p__19[L_OPT])
            f_v__21, ___21 = curve_value_1(p__19, FV, 4, v_n__21)
            f_t__21 = fmax(a_c__21 * f_l__21 * f_v__21 + f_pe__21 + p__19[DAMPING] * v_n__21, 0.0) * cos_a__21
        return__21 = (p__19[F_MAX] * f_t__21, p__19[F_MAX] * f_pe__21, p__19[F_MAX] * (f_t__21 / cos_a__21 - f_pe__21))
        return__20 = return__21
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
    segment_system_millard_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_millard2012_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        l_state__4 = x__2[1]
        along__4 = l_mt__2 - p__1[SE_SLACK]
        h__4 = p__1[PENNATION_H]
        rigid__4 = fmax(sqrt(h__4 * h__4 + along__4 * along__4), p__1[L_MIN])
        flag__5 = p__1[RIGID]
        return__5 = flag__5 > 0.5
        return__4 = where(return__5, rigid__4, fmax(l_state__4, p__1[L_MIN]))
        l_m__3 = return__4
        s__7 = p__1[PENNATION_H] / l_m__3
        return__7 = sqrt(1.0 - s__7 * s__7)
        cos_a__6 = return__7
        f_t__6, ___6 = curve_value_2(p__1, TFL, 2, (l_mt__2 - l_m__3 * cos_a__6) / p__1[SE_SLACK])
        return__6 = (f_t__6, cos_a__6)
        f_t__3, cos_a__3 = return__6
        f_pe__3, ___3 = curve_value_2(p__1, FPE, 2, l_m__3 / p__1[L_OPT])
        flag__8 = p__1[RIGID]
        return__8 = flag__8 > 0.5
        if return__8:
            f_l__3, ___3 = curve_value_2(p__1, AFL, 5, l_m__3 / p__1[L_OPT])
            a_c__3 = fmin(fmax(x__2[0], p__1[A_MIN]), 1.0)
            a__9 = x__2[0]
            l_state__9 = x__2[1]
            along__10 = l_mt__2 - p__1[SE_SLACK]
            h__10 = p__1[PENNATION_H]
            rigid__10 = fmax(sqrt(h__10 * h__10 + along__10 * along__10), p__1[L_MIN])
            flag__11 = p__1[RIGID]
            return__11 = flag__11 > 0.5
            return__10 = where(return__11, rigid__10, fmax(l_state__9, p__1[L_MIN]))
            l_m__9 = return__10
            l_n__9 = l_m__9 / p__1[L_OPT]
            a_c__9 = fmin(fmax(a__9, p__1[A_MIN]), 1.0)
            s__13 = p__1[PENNATION_H] / l_m__9
            return__13 = sqrt(1.0 - s__13 * s__13)
            cos_a__12 = return__13
            f_t__12, ___12 = curve_value_2(p__1, TFL, 2, (l_mt__2 - l_m__9 * cos_a__12) / p__1[SE_SLACK])
            return__12 = (f_t__12, cos_a__12)
            f_t__9, cos_a__9 = return__12
            f_l__9, ___9 = curve_value_2(p__1, AFL, 5, l_n__9)
            f_pe__9, ___9 = curve_value_2(p__1, FPE, 2, l_n__9)
            target__9 = f_t__9 / cos_a__9 - f_pe__9
            flag__14 = p__1[DAMPED]
            return__14 = flag__14 > 0.5
            if return__14:
                v_n__9, ___9, ___9 = curve_point_2(p__1, FV, 4, a_c__9 * f_l__9, p__1[DAMPING], target__9)
            else:
                v_n__9, ___9 = curve_value_2(p__1, FV_INV, 4, target__9 / (a_c__9 * f_l__9))
            v__9 = v_n__9 * p__1[V_MAX] * p__1[L_OPT]
            shortening_at_minimum__9 = where(l_state__9 <= p__1[L_MIN], where(v__9 <= 0.0, 1.0, 0.0), 0.0)
            v__9 = where(shortening_at_minimum__9 > 0.5, 0.0, v__9)
            slack__9 = l_mt__2 - l_m__9 * cos_a__9 < p__1[SE_SLACK] - 1e-14
            rigid__9 = where(slack__9, 0.0, 0.0 * cos_a__9)
            flag__15 = p__1[RIGID]
            return__15 = flag__15 > 0.5
            return__9 = where(return__15, rigid__9, v__9)
            v_n__3 = return__9 / (p__1[V_MAX] * p__1[L_OPT])
            f_v__3, ___3 = curve_value_2(p__1, FV, 4, v_n__3)
            f_t__3 = fmax(a_c__3 * f_l__3 * f_v__3 + f_pe__3 + p__1[DAMPING] * v_n__3, 0.0) * cos_a__3
        return__3 = (p__1[F_MAX] * f_t__3, p__1[F_MAX] * f_pe__3, p__1[F_MAX] * (f_t__3 / cos_a__3 - f_pe__3))
        return__2 = return__3
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out


@_register_jitable
def curve_point_2(p, base, n, a, b, c):
    x_lo, x_hi, y_lo, y_hi, d_lo, d_hi = (p[base], p[base + 1], p[base + 2], p[base + 3], p[base + 4], p[base + 5])
    first__1 = base + 6
    x0__1, x1__1, x2__1, x3__1, x4__1, x5__1 = (p[first__1], p[first__1 + 1], p[first__1 + 2], p[first__1 + 3], p[first__1 + 4], p[first__1 + 5])
    y0__1, y1__1, y2__1, y3__1, y4__1, y5__1 = (p[first__1 + 6], p[first__1 + 7], p[first__1 + 8], p[first__1 + 9], p[first__1 + 10], p[first__1 + 11])
    for k__1 in range(1, n):
        at__1 = first__1 + 12 * k__1
        later__1 = a * p[at__1 + 6] + b * p[at__1] <= c
        x0__1, x1__1, x2__1 = (where(later__1, p[at__1], x0__1), where(later__1, p[at__1 + 1], x1__1), where(later__1, p[at__1 + 2], x2__1))
        x3__1, x4__1, x5__1 = (where(later__1, p[at__1 + 3], x3__1), where(later__1, p[at__1 + 4], x4__1), where(later__1, p[at__1 + 5], x5__1))
        y0__1, y1__1, y2__1 = (where(later__1, p[at__1 + 6], y0__1), where(later__1, p[at__1 + 7], y1__1), where(later__1, p[at__1 + 8], y2__1))
        y3__1, y4__1, y5__1 = (where(later__1, p[at__1 + 9], y3__1), where(later__1, p[at__1 + 10], y4__1), where(later__1, p[at__1 + 11], y5__1))
    return__1 = (x0__1, x1__1, x2__1, x3__1, x4__1, x5__1, y0__1, y1__1, y2__1, y3__1, y4__1, y5__1)
    x0, x1, x2, x3, x4, x5, y0, y1, y2, y3, y4, y5 = return__1
    h0__2 = a * y0 + b * x0 - c
    h1__2 = a * y1 + b * x1
    h2__2 = a * y2 + b * x2
    h3__2 = a * y3 + b * x3
    h4__2 = a * y4 + b * x4
    h5__2 = a * y5 + b * x5
    lo__2 = 0.0
    hi__2 = 1.0
    h_lo__2 = h0__2
    h_hi__2 = h0__2 + h1__2 + h2__2 + h3__2 + h4__2 + h5__2
    for ___2 in range(BISECTIONS):
        mid__2 = 0.5 * (lo__2 + hi__2)
        return__3 = h0__2 + mid__2 * (h1__2 + mid__2 * (h2__2 + mid__2 * (h3__2 + mid__2 * (h4__2 + mid__2 * h5__2))))
        h_mid__2 = return__3
        below__2 = h_mid__2 < 0.0
        lo__2 = where(below__2, mid__2, lo__2)
        h_lo__2 = where(below__2, h_mid__2, h_lo__2)
        hi__2 = where(below__2, hi__2, mid__2)
        h_hi__2 = where(below__2, h_hi__2, h_mid__2)
    rise__2 = h_hi__2 - h_lo__2
    u__2 = fmin(fmax(lo__2 - h_lo__2 * (hi__2 - lo__2) / where(rise__2 > 0.0, rise__2, 1.0), lo__2), hi__2)
    for ___2 in range(HALLEY_STEPS):
        return__4 = h0__2 + u__2 * (h1__2 + u__2 * (h2__2 + u__2 * (h3__2 + u__2 * (h4__2 + u__2 * h5__2))))
        f__2 = return__4
        return__5 = h1__2 + u__2 * (2.0 * h2__2 + u__2 * (3.0 * h3__2 + u__2 * (4.0 * h4__2 + u__2 * 5.0 * h5__2)))
        d__2 = return__5
        value__6 = d__2 * d__2
        value__7 = 0.5 * f__2
        return__8 = 2.0 * h2__2 + u__2 * (6.0 * h3__2 + u__2 * (12.0 * h4__2 + u__2 * 20.0 * h5__2))
        den__2 = value__6 - value__7 * return__8
        step__2 = where(den__2 > 0.0, f__2 * d__2 / where(den__2 > 0.0, den__2, 1.0), 0.0)
        u__2 = fmin(fmax(u__2 - step__2, lo__2), hi__2)
    u = u__2
    return__9 = x0 + u * (x1 + u * (x2 + u * (x3 + u * (x4 + u * x5))))
    x = return__9
    return__10 = y0 + u * (y1 + u * (y2 + u * (y3 + u * (y4 + u * y5))))
    y = return__10
    return__11 = y1 + u * (2.0 * y2 + u * (3.0 * y3 + u * (4.0 * y4 + u * 5.0 * y5)))
    return__12 = x1 + u * (2.0 * x2 + u * (3.0 * x3 + u * (4.0 * x4 + u * 5.0 * x5)))
    dydx = return__11 / return__12
    den_lo = a * d_lo + b
    den_hi = a * d_hi + b
    t_lo = (c - a * y_lo - b * x_lo) / where(den_lo > 0.0, den_lo, 1.0)
    t_hi = (c - a * y_hi - b * x_hi) / where(den_hi > 0.0, den_hi, 1.0)
    left = a * y_lo + b * x_lo > c
    right = a * y_hi + b * x_hi < c
    x = where(left, x_lo + t_lo, where(right, x_hi + t_hi, x))
    y = where(left, y_lo + d_lo * t_lo, where(right, y_hi + d_hi * t_hi, y))
    dydx = where(left, d_lo, where(right, d_hi, dydx))
    return (x, y, dydx)


@_register_jitable
def curve_value_2(p, base, n, x):
    x_lo, x_hi, y_lo, y_hi, d_lo, d_hi = (p[base], p[base + 1], p[base + 2], p[base + 3], p[base + 4], p[base + 5])
    first__1 = base + 6
    x0__1, x1__1, x2__1, x3__1, x4__1, x5__1 = (p[first__1], p[first__1 + 1], p[first__1 + 2], p[first__1 + 3], p[first__1 + 4], p[first__1 + 5])
    y0__1, y1__1, y2__1, y3__1, y4__1, y5__1 = (p[first__1 + 6], p[first__1 + 7], p[first__1 + 8], p[first__1 + 9], p[first__1 + 10], p[first__1 + 11])
    for k__1 in range(1, n):
        at__1 = first__1 + 12 * k__1
        later__1 = 0.0 * p[at__1 + 6] + 1.0 * p[at__1] <= x
        x0__1, x1__1, x2__1 = (where(later__1, p[at__1], x0__1), where(later__1, p[at__1 + 1], x1__1), where(later__1, p[at__1 + 2], x2__1))
        x3__1, x4__1, x5__1 = (where(later__1, p[at__1 + 3], x3__1), where(later__1, p[at__1 + 4], x4__1), where(later__1, p[at__1 + 5], x5__1))
        y0__1, y1__1, y2__1 = (where(later__1, p[at__1 + 6], y0__1), where(later__1, p[at__1 + 7], y1__1), where(later__1, p[at__1 + 8], y2__1))
        y3__1, y4__1, y5__1 = (where(later__1, p[at__1 + 9], y3__1), where(later__1, p[at__1 + 10], y4__1), where(later__1, p[at__1 + 11], y5__1))
    return__1 = (x0__1, x1__1, x2__1, x3__1, x4__1, x5__1, y0__1, y1__1, y2__1, y3__1, y4__1, y5__1)
    x0, x1, x2, x3, x4, x5, y0, y1, y2, y3, y4, y5 = return__1
    h0__2 = x0 - x
    lo__2 = 0.0
    hi__2 = 1.0
    h_lo__2 = h0__2
    h_hi__2 = h0__2 + x1 + x2 + x3 + x4 + x5
    for ___2 in range(BISECTIONS):
        mid__2 = 0.5 * (lo__2 + hi__2)
        return__3 = h0__2 + mid__2 * (x1 + mid__2 * (x2 + mid__2 * (x3 + mid__2 * (x4 + mid__2 * x5))))
        h_mid__2 = return__3
        below__2 = h_mid__2 < 0.0
        lo__2 = where(below__2, mid__2, lo__2)
        h_lo__2 = where(below__2, h_mid__2, h_lo__2)
        hi__2 = where(below__2, hi__2, mid__2)
        h_hi__2 = where(below__2, h_hi__2, h_mid__2)
    rise__2 = h_hi__2 - h_lo__2
    u__2 = fmin(fmax(lo__2 - h_lo__2 * (hi__2 - lo__2) / where(rise__2 > 0.0, rise__2, 1.0), lo__2), hi__2)
    for ___2 in range(HALLEY_STEPS):
        return__4 = h0__2 + u__2 * (x1 + u__2 * (x2 + u__2 * (x3 + u__2 * (x4 + u__2 * x5))))
        f__2 = return__4
        return__5 = x1 + u__2 * (2.0 * x2 + u__2 * (3.0 * x3 + u__2 * (4.0 * x4 + u__2 * 5.0 * x5)))
        d__2 = return__5
        value__6 = d__2 * d__2
        value__7 = 0.5 * f__2
        return__8 = 2.0 * x2 + u__2 * (6.0 * x3 + u__2 * (12.0 * x4 + u__2 * 20.0 * x5))
        den__2 = value__6 - value__7 * return__8
        step__2 = where(den__2 > 0.0, f__2 * d__2 / where(den__2 > 0.0, den__2, 1.0), 0.0)
        u__2 = fmin(fmax(u__2 - step__2, lo__2), hi__2)
    u = u__2
    return__9 = y0 + u * (y1 + u * (y2 + u * (y3 + u * (y4 + u * y5))))
    y = return__9
    return__10 = y1 + u * (2.0 * y2 + u * (3.0 * y3 + u * (4.0 * y4 + u * 5.0 * y5)))
    return__11 = x1 + u * (2.0 * x2 + u * (3.0 * x3 + u * (4.0 * x4 + u * 5.0 * x5)))
    dydx = return__10 / return__11
    left = x_lo > x
    right = x_hi < x
    y = where(left, y_lo + d_lo * (x - x_lo), where(right, y_hi + d_hi * (x - x_hi), y))
    dydx = where(left, d_lo, where(right, d_hi, dydx))
    return (y, dydx)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def velocity_forces_table(x_out, p, l_mt, v_mt):
    out = empty((x_out.shape[0], 3))
    for i in range(x_out.shape[0]):
        x__1 = x_out[i]
        l_mt__1 = l_mt[i]
        v_mt__1 = v_mt[i]
        l_state__2 = x__1[1]
        along__2 = l_mt__1 - p[SE_SLACK]
        h__2 = p[PENNATION_H]
        rigid__2 = fmax(sqrt(h__2 * h__2 + along__2 * along__2), p[L_MIN])
        flag__3 = p[RIGID]
        return__3 = flag__3 > 0.5
        return__2 = where(return__3, rigid__2, fmax(l_state__2, p[L_MIN]))
        l_m__1 = return__2
        s__5 = p[PENNATION_H] / l_m__1
        return__5 = sqrt(1.0 - s__5 * s__5)
        cos_a__4 = return__5
        f_t__4, ___4 = curve_value_2(p, TFL, 2, (l_mt__1 - l_m__1 * cos_a__4) / p[SE_SLACK])
        return__4 = (f_t__4, cos_a__4)
        f_t__1, cos_a__1 = return__4
        f_pe__1, ___1 = curve_value_2(p, FPE, 2, l_m__1 / p[L_OPT])
        flag__6 = p[RIGID]
        return__6 = flag__6 > 0.5
        if return__6:
            f_l__1, ___1 = curve_value_2(p, AFL, 5, l_m__1 / p[L_OPT])
            a_c__1 = fmin(fmax(x__1[0], p[A_MIN]), 1.0)
            a__7 = x__1[0]
            l_state__7 = x__1[1]
            along__8 = l_mt__1 - p[SE_SLACK]
            h__8 = p[PENNATION_H]
            rigid__8 = fmax(sqrt(h__8 * h__8 + along__8 * along__8), p[L_MIN])
            flag__9 = p[RIGID]
            return__9 = flag__9 > 0.5
            return__8 = where(return__9, rigid__8, fmax(l_state__7, p[L_MIN]))
            l_m__7 = return__8
            l_n__7 = l_m__7 / p[L_OPT]
            a_c__7 = fmin(fmax(a__7, p[A_MIN]), 1.0)
            s__11 = p[PENNATION_H] / l_m__7
            return__11 = sqrt(1.0 - s__11 * s__11)
            cos_a__10 = return__11
            f_t__10, ___10 = curve_value_2(p, TFL, 2, (l_mt__1 - l_m__7 * cos_a__10) / p[SE_SLACK])
            return__10 = (f_t__10, cos_a__10)
            f_t__7, cos_a__7 = return__10
            f_l__7, ___7 = curve_value_2(p, AFL, 5, l_n__7)
            f_pe__7, ___7 = curve_value_2(p, FPE, 2, l_n__7)
            target__7 = f_t__7 / cos_a__7 - f_pe__7
            flag__12 = p[DAMPED]
            return__12 = flag__12 > 0.5
            if return__12:
                v_n__7, ___7, ___7 = curve_point_2(p, FV, 4, a_c__7 * f_l__7, p[DAMPING], target__7)
            else:
                v_n__7, ___7 = curve_value_2(p, FV_INV, 4, target__7 / (a_c__7 * f_l__7))
            v__7 = v_n__7 * p[V_MAX] * p[L_OPT]
            shortening_at_minimum__7 = where(l_state__7 <= p[L_MIN], where(v__7 <= 0.0, 1.0, 0.0), 0.0)
            v__7 = where(shortening_at_minimum__7 > 0.5, 0.0, v__7)
            slack__7 = l_mt__1 - l_m__7 * cos_a__7 < p[SE_SLACK] - 1e-14
            rigid__7 = where(slack__7, 0.0, v_mt__1 * cos_a__7)
            flag__13 = p[RIGID]
            return__13 = flag__13 > 0.5
            return__7 = where(return__13, rigid__7, v__7)
            v_n__1 = return__7 / (p[V_MAX] * p[L_OPT])
            f_v__1, ___1 = curve_value_2(p, FV, 4, v_n__1)
            f_t__1 = fmax(a_c__1 * f_l__1 * f_v__1 + f_pe__1 + p[DAMPING] * v_n__1, 0.0) * cos_a__1
        return__1 = (p[F_MAX] * f_t__1, p[F_MAX] * f_pe__1, p[F_MAX] * (f_t__1 / cos_a__1 - f_pe__1))
        f = return__1
        out[i, 0], out[i, 1], out[i, 2] = (f[0], f[1], f[2])
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def rest_state(p, l_mt, v_mt, u):
    out = empty(n)
    a__1 = fmin(fmax(u, p[A_MIN]), 1.0)
    along__1 = l_mt - p[SE_SLACK]
    h__1 = p[PENNATION_H]
    slack__1 = where(along__1 > 0.0, fmax(sqrt(h__1 * h__1 + along__1 * along__1), p[L_MIN]), p[L_MIN])
    l_m__1 = slack__1
    flag__2 = p[RIGID]
    return__2 = flag__2 > 0.5
    if not return__2:
        bottom__3 = p[L_MIN]
        l_m__3 = slack__1
        if millard_equilibrium_residual(slack__1, a__1, l_mt, v_mt, p) > 0.0:
            l_m__3 = bottom__3
            lo__3 = bottom__3
            hi__3 = slack__1
            found__3 = False
            if whole_range_first:
                found__3 = millard_equilibrium_residual(bottom__3, a__1, l_mt, v_mt, p) <= 0.0
            if not found__3:
                step__3 = (slack__1 - bottom__3) / steps
                for k__3 in range(steps):
                    lo__3 = slack__1 - (k__3 + 1) * step__3
                    if millard_equilibrium_residual(lo__3, a__1, l_mt, v_mt, p) <= 0.0:
                        found__3 = True
                        break
                    hi__3 = lo__3
            if found__3:
                for ___3 in range(200):
                    mid__3 = 0.5 * (lo__3 + hi__3)
                    if mid__3 <= lo__3 or mid__3 >= hi__3 or hi__3 - lo__3 <= 1e-15 * hi__3:
                        break
                    if millard_equilibrium_residual(mid__3, a__1, l_mt, v_mt, p) > 0.0:
                        hi__3 = mid__3
                    else:
                        lo__3 = mid__3
                l_m__3 = 0.5 * (lo__3 + hi__3)
        l_m__1 = l_m__3
    out[0] = a__1
    out[1] = l_m__1
    return out


@_register_jitable
def millard_equilibrium_residual(l_m, a, l_mt, v_mt, p):
    s__1 = p[PENNATION_H] / l_m
    return__1 = sqrt(1.0 - s__1 * s__1)
    cos_a = return__1
    t_n = (l_mt - l_m * cos_a) / p[SE_SLACK]
    f_t, k_t = curve_value_2(p, TFL, 2, t_n)
    f_l, k_l = curve_value_2(p, AFL, 5, l_m / p[L_OPT])
    f_pe, k_pe = curve_value_2(p, FPE, 2, l_m / p[L_OPT])
    k_m = (a * k_l + k_pe) / p[L_OPT] * cos_a * cos_a
    k_tendon = k_t / p[SE_SLACK]
    shared = where(t_n > 1.0, where(fabs(k_m + k_tendon) > 1e-13, 1.0, 0.0), 0.0)
    tendon_speed = where(shared > 0.5, k_m / where(shared > 0.5, k_m + k_tendon, 1.0) * v_mt, v_mt)
    v_n = (v_mt - tendon_speed) * cos_a / (p[V_MAX] * p[L_OPT])
    f_v, _ = curve_value_2(p, FV, 4, v_n)
    return (a * f_l * f_v + f_pe + p[DAMPING] * v_n) * cos_a - f_t
