# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'cafaxc'.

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
from cafaxc.ops import erf
from cafaxc.ops import exp
from cafaxc.ops import fabs
from cafaxc.ops import fmax
from cafaxc.ops import fmin
from cafaxc.ops import ipow
from cafaxc.ops import max2
from cafaxc.ops import min2
from cafaxc.ops import sin
from cafaxc.ops import sqrt
from cafaxc.ops import tanh
from cafaxc.ops import where
import math
import numba
import numpy as np

SOURCES = {  # SHA-256 (16 hex digits) of each file these kernels were generated from
    'engines/codegen.py': '28de142e31a9ed08',
    'engines/dopri.py': 'db61a4d4bedbf45d',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/kernel_io.py': '62f226ac8d0d3090',
    'engines/kernel_specs.py': 'b925187518475d1f',
    'equations/activation.py': '7923c538ddcbc012',
    'equations/compatibility.py': '42ac115ccb4c64e7',
    'equations/crossbridge.py': '6115e80faab17eb3',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'models/catalog.py': '09ccf7487811cef6',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
F1 = 17
FIXED_OVERLAP = 26
FIXED_OVERLAP_VALUE = 27
FL_WIDTH = 2
F_MAX = 0
G1 = 18
G2 = 19
G3 = 20
GAMMA = 15
L_MT0 = 32
L_OPT = 1
MAXIMAL = 29
MIN_COSINE = 0.1
MOMENT_ARM = 33
MU = 16
NOT_FINITE = 2
NO_TENDON = 28
OK = 0
PENNATION_H = 34
PE_MAX = 9
PE_SLACK = 8
PE_WIDTH = 35
Q0_FLOOR = 1e-06
Q1_MAX = 25
RELAX_GAP = 1e-14
RELAX_STABLE = 3.0
RELAX_STEP = 1.0
RIGID_TENDON = 37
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
TAU_DEF = 24
TAU_FAC = 23
TOO_MANY_STEPS = 3
U_MIN = 7
VARIANCE_FLOOR = 1e-06
_A = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], [0.075, 0.225, 0.0, 0.0, 0.0, 0.0], [0.9777777777777777, -3.7333333333333334, 3.5555555555555554, 0.0, 0.0, 0.0], [2.9525986892242035, -11.595793324188385, 9.822892851699436, -0.2908093278463649, 0.0, 0.0], [2.8462752525252526, -10.757575757575758, 8.906422717743473, 0.2784090909090909, -0.2735313036020583, 0.0], [0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096]], _np.float64)
_B = _np.array([0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096, 0.0], _np.float64)
_C = _np.array([0.0, 0.2, 0.3, 0.8, 0.8888888888888888, 1.0, 1.0], _np.float64)
_CX_C = 0
_CX_L = 5
_CX_Q0 = 2
_CX_Q1 = 3
_CX_Q2 = 4
_CX_R = 1
_E = _np.array([-0.0012326388888888888, 0.0, 0.0042527702905061394, -0.03697916666666667, 0.05086379716981132, -0.0419047619047619, 0.025], _np.float64)
_INV_SQRT_2PI = 0.3989422804014327
_P = _np.array([[1.0, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835], [0.0, 0.0, 0.0, 0.0], [0.0, 4.023133379230305, -6.249321565289, 2.675424484351598], [0.0, -3.7324019615885042, 10.068970589843675, -5.685526961588504], [0.0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912], [0.0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455], [0.0, 1.3824689317781436, -3.764937863556287, 2.382468931778144]], _np.float64)
index = 0
n_muscle = 6
relax = _np.array([[0, 21, 22], [1, 23, 24]], _np.int64)
segment = False
segment_1 = True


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
        if p[SWITCH_WIDTH] == 0.0:
            breaks__2 = inp.u_breaks
            coef__2 = inp.u_coefficients
            lo__3 = 0
            hi__3 = breaks__2.size
            right__3 = t_lo <= t_lo
            while hi__3 - lo__3 > 1:
                mid__3 = (lo__3 + hi__3) // 2
                if breaks__2[mid__3] < t_lo or (right__3 and breaks__2[mid__3] == t_lo):
                    lo__3 = mid__3
                else:
                    hi__3 = mid__3
            first__2 = lo__3
            lo__4 = 0
            hi__4 = breaks__2.size
            right__4 = t_hi <= t_lo
            while hi__4 - lo__4 > 1:
                mid__4 = (lo__4 + hi__4) // 2
                if breaks__2[mid__4] < t_hi or (right__4 and breaks__2[mid__4] == t_hi):
                    lo__4 = mid__4
                else:
                    hi__4 = mid__4
            last__2 = lo__4
            value__2 = coef__2[first__2, 0]
            constant__2 = True
            for k__2 in range(first__2, last__2 + 1):
                if coef__2[k__2, 0] != value__2 or coef__2[k__2, 1] != 0.0 or coef__2[k__2, 2] != 0.0 or (coef__2[k__2, 3] != 0.0):
                    constant__2 = False
                    break
            return__2 = (constant__2, value__2 if constant__2 else 0.0)
            constant__1, u__1 = return__2
            if constant__1:
                a0__5 = x[index]
                maximal__5, u_min__5, tau_act__5, tau_deact__5 = (p[MAXIMAL], p[U_MIN], p[TAU_ACT], p[TAU_DEACT])
                return__6 = maximal__5 > 0.5
                return__7 = fmax(u__1, u_min__5)
                target__5 = where(return__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, tau_act__5, tau_deact__5))
                target__1, tau__1 = return__5
                return__1 = (index, target__1, tau__1)
            else:
                return__1 = (-1, 0.0, 1.0)
        else:
            return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            system_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__8 = k[0]
            span__8 = t_hi - t
            n__8 = x.size
            d0__8 = 0.0
            d1__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d0__8 += ipow(x[i__8] / sc__8, 2)
                d1__8 += ipow(f0__8[i__8] / sc__8, 2)
            d0__8 = np.sqrt(d0__8 / n__8)
            d1__8 = np.sqrt(d1__8 / n__8)
            h0__8 = 1e-06 if d0__8 < 1e-05 or d1__8 < 1e-05 else 0.01 * d0__8 / d1__8
            h0__8 = min2(min2(h0__8, span__8), h_max)
            x1__8 = empty(n__8)
            for i__8 in range(n__8):
                x1__8[i__8] = x[i__8] + h0__8 * f0__8[i__8]
            f1__8 = empty(n__8)
            system_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
            d2__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d2__8 += ipow((f1__8[i__8] - f0__8[i__8]) / sc__8, 2)
            d2__8 = np.sqrt(d2__8 / n__8) / h0__8
            if d1__8 <= 1e-15 and d2__8 <= 1e-15:
                h1__8 = max2(1e-06, h0__8 * 0.001)
            else:
                h1__8 = (0.01 / max2(d1__8, d2__8)) ** 0.2
            return__8 = min2(min2(min2(100 * h0__8, h1__8), span__8), h_max)
            h = return__8
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__9 = k[0]
            blended__9 = p[SWITCH_WIDTH] > 0.0
            h__9 = np.inf
            for r__9 in range(relax.shape[0]):
                rate__9 = f0__9[relax[r__9, 0]]
                tau_rise__9 = p[relax[r__9, 1]]
                tau_fall__9 = p[relax[r__9, 2]]
                tau_min__9 = min2(tau_rise__9, tau_fall__9)
                if abs(rate__9) * max2(tau_rise__9, tau_fall__9) > RELAX_GAP:
                    tau__9 = tau_min__9 if blended__9 else tau_rise__9 if rate__9 > 0.0 else tau_fall__9
                    cap__9 = RELAX_STEP * tau__9
                    if relax[r__9, 0] == d:
                        cap__9 = max2(cap__9, RELAX_STABLE * tau_min__9)
                    h__9 = min2(h__9, cap__9)
                else:
                    h__9 = min2(h__9, RELAX_STABLE * tau_min__9)
            h = min2(h, h__9)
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
                        elapsed__10 = ts - t_lo
                        return__10 = d_target + (d0 - d_target) * exp(-elapsed__10 / d_tau)
                        d_value = return__10
                    xs[d] = d_value
                system_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
                    elapsed__11 = t_new - t_lo
                    return__11 = d_target + (d0 - d_target) * exp(-elapsed__11 / d_tau)
                    x_new[d] = return__11
                err[d] = 0.0
            if finite:
                s__12 = 0.0
                for i__12 in range(x.size):
                    sc__12 = atol + rtol * max2(abs(x[i__12]), abs(x_new[i__12]))
                    s__12 += ipow(err[i__12] / sc__12, 2)
                return__12 = np.sqrt(s__12 / x.size)
                en = return__12
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__13 = 1.0
                for r__13 in range(relax.shape[0]):
                    i__13 = relax[r__13, 0]
                    if i__13 != d:
                        a0__13 = k[0, i__13]
                        a1__13 = k[6, i__13]
                        if a0__13 > 0.0 and a1__13 < 0.0 or (a0__13 < 0.0 and a1__13 > 0.0):
                            g0__13 = a0__13 * (p[relax[r__13, 1]] if a0__13 > 0.0 else p[relax[r__13, 2]])
                            g1__13 = a1__13 * (p[relax[r__13, 1]] if a1__13 > 0.0 else p[relax[r__13, 2]])
                            theta__13 = min2(theta__13, g0__13 / (g0__13 - g1__13))
                theta = theta__13
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__14 = (t_out[j] - t) / h
                    return__15 = theta__14 * (_P[0, 0] + theta__14 * (_P[0, 1] + theta__14 * (_P[0, 2] + theta__14 * _P[0, 3])))
                    return__16 = theta__14 * (_P[1, 0] + theta__14 * (_P[1, 1] + theta__14 * (_P[1, 2] + theta__14 * _P[1, 3])))
                    return__17 = theta__14 * (_P[2, 0] + theta__14 * (_P[2, 1] + theta__14 * (_P[2, 2] + theta__14 * _P[2, 3])))
                    return__18 = theta__14 * (_P[3, 0] + theta__14 * (_P[3, 1] + theta__14 * (_P[3, 2] + theta__14 * _P[3, 3])))
                    return__19 = theta__14 * (_P[4, 0] + theta__14 * (_P[4, 1] + theta__14 * (_P[4, 2] + theta__14 * _P[4, 3])))
                    return__20 = theta__14 * (_P[5, 0] + theta__14 * (_P[5, 1] + theta__14 * (_P[5, 2] + theta__14 * _P[5, 3])))
                    return__21 = theta__14 * (_P[6, 0] + theta__14 * (_P[6, 1] + theta__14 * (_P[6, 2] + theta__14 * _P[6, 3])))
                    return__14 = (return__15, return__16, return__17, return__18, return__19, return__20, return__21)
                    q0, q1, q2, q3, q4, q5, q6 = return__14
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
                        elapsed__22 = t_out[j] - t_lo
                        return__22 = d_target + (d0 - d_target) * exp(-elapsed__22 / d_tau)
                        x_out[j, d] = return__22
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
    l_mt__23, forces__23 = (out.l_mt, out.forces)
    if segment:
        for i__23 in range(x_out.shape[0]):
            angle__24 = x_out[i__23, n_muscle]
            l_mt0__24 = p[L_MT0]
            moment_arm__24 = p[MOMENT_ARM]
            return__24 = l_mt0__24 + moment_arm__24 * angle__24
            l_mt__23[i__23] = return__24
    x_out__25 = x_out
    p__25 = p
    x_out__25, p__25 = (borrowed(x_out__25), borrowed(p__25))
    for i__25 in range(x_out__25.shape[0]):
        x__26 = x_out__25[i__25]
        l_mt__26 = l_mt__23[i__25]
        l_state__27 = x__26[_CX_L]
        q1__27 = x__26[_CX_Q1]
        along__28, h__28 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__29 = p__25[RIGID_TENDON]
        return__29 = flag__29 > 0.5
        return__28 = where(return__29, sqrt(along__28 * along__28 + h__28 * h__28), l_state__27)
        l_m__27 = return__28
        return__31 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        l_opt__33 = p__25[L_OPT]
        f_max__33 = p__25[F_MAX]
        slack__33 = p__25[PE_SLACK]
        max_length__33 = p__25[PE_MAX]
        width__33 = p__25[PE_WIDTH]
        return__34 = f_max__33 / ipow((max_length__33 - slack__33) * l_opt__33, 2)
        k0__33 = return__34
        d__33 = l_m__27 - slack__33 * l_opt__33
        if width__33 > 0.0:
            w__33 = width__33 * l_opt__33
            ds__33 = 0.5 * (d__33 + sqrt(d__33 * d__33 + w__33 * w__33))
            return__33 = k0__33 * ds__33 * ds__33
        else:
            return__33 = where(d__33 > 0.0, k0__33 * d__33 * d__33, 0.0)
        return__32 = return__33
        value__35 = return__31 + return__32
        height__37 = p__25[PENNATION_H]
        s__37 = height__37 / l_m__27
        return__37 = sqrt(fmax(1.0 - s__37 * s__37, MIN_COSINE * MIN_COSINE))
        return__36 = return__37
        fibre__30 = value__35 * return__36
        value__38 = p__25[F_MAX]
        x__39 = fibre__30 / p__25[F_MAX]
        if 0.0 > 0.0:
            return__39 = 0.5 * (x__39 + sqrt(x__39 * x__39 + 0.0 * 0.0))
        else:
            return__39 = fmax(x__39, 0.0)
        rigid__30 = value__38 * return__39
        flag__40 = p__25[RIGID_TENDON]
        return__40 = flag__40 > 0.5
        f_max__41, toe_strain__41, toe_force__41, stiffness__41, shape__41, exp_shape__41 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__44 = p__25[PENNATION_H]
        s__44 = height__44 / l_m__27
        return__44 = sqrt(fmax(1.0 - s__44 * s__44, MIN_COSINE * MIN_COSINE))
        return__43 = return__44
        return__42 = (l_mt__26 - l_m__27 * return__43 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__41 = return__42
        toe__45 = toe_force__41 / (exp_shape__41 - 1.0) * (exp(shape__41 * fmin(eps__41, toe_strain__41) / toe_strain__41) - 1.0)
        linear__45 = toe_force__41 + stiffness__41 * (eps__41 - toe_strain__41)
        return__45 = where(eps__41 <= 0.0, 0.0, where(eps__41 < toe_strain__41, toe__45, linear__45))
        return__41 = f_max__41 * return__45
        return__30 = where(return__40, rigid__30, return__41)
        l_opt__47 = p__25[L_OPT]
        f_max__47 = p__25[F_MAX]
        slack__47 = p__25[PE_SLACK]
        max_length__47 = p__25[PE_MAX]
        width__47 = p__25[PE_WIDTH]
        return__48 = f_max__47 / ipow((max_length__47 - slack__47) * l_opt__47, 2)
        k0__47 = return__48
        d__47 = l_m__27 - slack__47 * l_opt__47
        if width__47 > 0.0:
            w__47 = width__47 * l_opt__47
            ds__47 = 0.5 * (d__47 + sqrt(d__47 * d__47 + w__47 * w__47))
            return__47 = k0__47 * ds__47 * ds__47
        else:
            return__47 = where(d__47 > 0.0, k0__47 * d__47 * d__47, 0.0)
        return__46 = return__47
        return__49 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        return__27 = (return__30, return__46, return__49)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def system_cafaxc_rhs(t, t_lo, x, p, inp, out):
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
    c__5, r__5, q0__5, q1__5, q2__5, l_m__5 = (x[_CX_C], x[_CX_R], x[_CX_Q0], x[_CX_Q1], x[_CX_Q2], x[_CX_L])
    l_m__6 = l_m__5
    along__7, h__7 = (l_mt - p[SE_SLACK], p[PENNATION_H])
    flag__8 = p[RIGID_TENDON]
    return__8 = flag__8 > 0.5
    return__7 = where(return__8, sqrt(along__7 * along__7 + h__7 * h__7), l_m__6)
    l_m__6 = return__7
    f_max__9, l_opt__9, se_slack__9 = (p[F_MAX], p[L_OPT], p[SE_SLACK])
    toe_strain__9, toe_force__9, stiffness__9, shape__9, exp_shape__9 = (p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    pe_slack__9, pe_max__9, pe_width__9 = (p[PE_SLACK], p[PE_MAX], p[PE_WIDTH])
    flag__11 = p[FIXED_OVERLAP]
    return__11 = flag__11 > 0.5
    value__12 = p[FIXED_OVERLAP_VALUE]
    l_opt__13 = p[L_OPT]
    width__13 = p[FL_WIDTH]
    lam__13 = l_m__6 / l_opt__13
    return__13 = where(fabs(lam__13 - 1.0) <= width__13, 1.0 - ipow(lam__13 - 1.0, 2) / ipow(width__13, 2), 0.0)
    return__10 = where(return__11, value__12, return__13)
    f_l__9 = return__10
    height__16 = p[PENNATION_H]
    s__16 = height__16 / l_m__6
    return__16 = sqrt(fmax(1.0 - s__16 * s__16, MIN_COSINE * MIN_COSINE))
    return__15 = return__16
    return__14 = (l_mt - l_m__6 * return__15 - p[SE_SLACK]) / p[SE_SLACK]
    toe__17 = shape__9 / toe_strain__9 * toe_force__9 / (exp_shape__9 - 1.0) * exp(shape__9 * fmin(return__14, toe_strain__9) / toe_strain__9)
    return__17 = where(return__14 < toe_strain__9, toe__17, stiffness__9)
    k_se__9 = return__17 * l_opt__9 / se_slack__9
    return__19 = f_max__9 / ipow((pe_max__9 - pe_slack__9) * l_opt__9, 2)
    k0__18 = return__19
    d__18 = l_m__6 - pe_slack__9 * l_opt__9
    if pe_width__9 > 0.0:
        w__18 = pe_width__9 * l_opt__9
        r__18 = sqrt(d__18 * d__18 + w__18 * w__18)
        return__18 = k0__18 * (d__18 + r__18) * 0.5 * (1.0 + d__18 / r__18)
    else:
        return__18 = where(d__18 > 0.0, 2.0 * k0__18 * d__18, 0.0)
    k_pe__9 = return__18 * l_opt__9 / f_max__9
    l_opt__21 = p[L_OPT]
    f_max__21 = p[F_MAX]
    slack__21 = p[PE_SLACK]
    max_length__21 = p[PE_MAX]
    width__21 = p[PE_WIDTH]
    return__22 = f_max__21 / ipow((max_length__21 - slack__21) * l_opt__21, 2)
    k0__21 = return__22
    d__21 = l_m__6 - slack__21 * l_opt__21
    if width__21 > 0.0:
        w__21 = width__21 * l_opt__21
        ds__21 = 0.5 * (d__21 + sqrt(d__21 * d__21 + w__21 * w__21))
        return__21 = k0__21 * ds__21 * ds__21
    else:
        return__21 = where(d__21 > 0.0, k0__21 * d__21 * d__21, 0.0)
    return__20 = return__21
    f_pe__9 = return__20 / f_max__9
    height__24 = p[PENNATION_H]
    s__24 = height__24 / l_m__6
    return__24 = sqrt(fmax(1.0 - s__24 * s__24, MIN_COSINE * MIN_COSINE))
    return__23 = return__24
    return__9 = (f_l__9, k_se__9, k_pe__9, f_pe__9, return__23)
    f_l__6, k_se__6, k_pe__6, f_pe__6, cos_a__6 = return__9
    l_opt__25, gamma__25, no_tendon__25 = (p[L_OPT], p[GAMMA], p[NO_TENDON])
    mu__26, f1__26, g1__26, g2__26, g3__26 = (p[MU], p[F1], p[G1], p[G2], p[G3])
    l_opt__26, q1_max__26, gamma__26 = (p[L_OPT], p[Q1_MAX], p[GAMMA])
    return__27 = mu__26 + r__5 * (1.0 - mu__26)
    s__26 = return__27
    available__28 = r__5 * f_l__6
    f1__28 = s__26 * f1__26
    g1__28 = s__26 * g1__26
    g2__28 = s__26 * g2__26
    g3__28 = s__26 * g3__26
    q0c__29 = fmax(q0__5, Q0_FLOOR)
    p__29 = q1__5 / q0c__29
    q__29 = sqrt(fmax(q2__5 / q0c__29 - p__29 * p__29, VARIANCE_FLOOR))
    tau__30 = -p__29 / q__29
    cdf__30 = 0.5 * (1.0 + erf(tau__30 / math.sqrt(2.0)))
    pdf__30 = exp(-0.5 * tau__30 * tau__30) * _INV_SQRT_2PI
    j0__30 = cdf__30
    j1__30 = p__29 * cdf__30 - q__29 * pdf__30
    j2__30 = p__29 * p__29 * cdf__30 - 2.0 * p__29 * q__29 * pdf__30 + q__29 * q__29 * (cdf__30 - tau__30 * pdf__30)
    j3__30 = ipow(p__29, 3) * cdf__30 - 3.0 * p__29 * p__29 * q__29 * pdf__30 + 3.0 * p__29 * q__29 * q__29 * (cdf__30 - tau__30 * pdf__30) - ipow(q__29, 3) * (2.0 + tau__30 * tau__30) * pdf__30
    return__30 = (j0__30, j1__30, j2__30, j3__30)
    a0__29, a1__29, a2__29, a3__29 = return__30
    tau__31 = (1.0 - p__29) / q__29
    cdf__31 = 0.5 * (1.0 + erf(tau__31 / math.sqrt(2.0)))
    pdf__31 = exp(-0.5 * tau__31 * tau__31) * _INV_SQRT_2PI
    j0__31 = cdf__31
    j1__31 = p__29 * cdf__31 - q__29 * pdf__31
    j2__31 = p__29 * p__29 * cdf__31 - 2.0 * p__29 * q__29 * pdf__31 + q__29 * q__29 * (cdf__31 - tau__31 * pdf__31)
    j3__31 = ipow(p__29, 3) * cdf__31 - 3.0 * p__29 * p__29 * q__29 * pdf__31 + 3.0 * p__29 * q__29 * q__29 * (cdf__31 - tau__31 * pdf__31) - ipow(q__29, 3) * (2.0 + tau__31 * tau__31) * pdf__31
    return__31 = (j0__31, j1__31, j2__31, j3__31)
    b0__29, b1__29, b2__29, b3__29 = return__31
    m1__29 = p__29
    m2__29 = p__29 * p__29 + q__29 * q__29
    m3__29 = ipow(p__29, 3) + 3.0 * p__29 * q__29 * q__29
    fg__29 = f1__28 + g1__28
    phi0__29 = q0__5 * (g2__28 * a0__29 + fg__29 * (b1__29 - a1__29) + g1__28 * (m1__29 - b1__29) + g3__28 * (m1__29 - b1__29 - 1.0 + b0__29))
    phi1__29 = q0__5 * (g2__28 * a1__29 + fg__29 * (b2__29 - a2__29) + g1__28 * (m2__29 - b2__29) + g3__28 * (m2__29 - b2__29 - m1__29 + b1__29))
    phi2__29 = q0__5 * (g2__28 * a2__29 + fg__29 * (b3__29 - a3__29) + g1__28 * (m3__29 - b3__29) + g3__28 * (m3__29 - b3__29 - m2__29 + b2__29))
    return__29 = (phi0__29, phi1__29, phi2__29)
    phi0__28, phi1__28, phi2__28 = return__29
    return__28 = (available__28 * f1__28 / 2.0 - phi0__28, available__28 * f1__28 / 3.0 - phi1__28, available__28 * f1__28 / 4.0 - phi2__28)
    psi0__26, psi1__26, psi2__26 = return__28
    v_mt_n__26 = v_mt / l_opt__26
    fibre_force__26 = q1__5 / q1_max__26 + f_pe__6
    return__32 = (1.0 - cos_a__6 * cos_a__6) / (cos_a__6 * cos_a__6)
    k_geom__26 = fibre_force__26 * return__32 * l_opt__26 / l_m__6
    k_ce__33 = q0__5 / (q1_max__26 * gamma__26)
    return__33 = (k_se__6 * v_mt_n__26 / cos_a__6 - psi1__26 / q1_max__26, k_se__6 / (cos_a__6 * cos_a__6) + k_pe__6 + k_ce__33 + k_geom__26)
    numerator__26, stiffness__26 = return__33
    return__26 = (psi0__26, psi1__26, psi2__26, numerator__26, stiffness__26)
    psi0__25, psi1__25, psi2__25, numerator__25, stiffness__25 = return__26
    flag__34 = p[RIGID_TENDON]
    return__34 = flag__34 > 0.5
    v_n__25 = where(return__34, v_mt * cos_a__6 / l_opt__25, numerator__25 / stiffness__25)
    return__35 = no_tendon__25 > 0.5
    v_n__25 = where(return__35, v_mt / l_opt__25, v_n__25)
    w__36 = v_n__25 / gamma__25
    return__36 = (psi0__25, psi1__25 + w__36 * q0__5, psi2__25 + 2.0 * w__36 * q1__5)
    dq0__25, dq1__25, dq2__25 = return__36
    return__25 = (dq0__25, dq1__25, dq2__25, v_n__25 * l_opt__25)
    return__6 = return__25
    dq0__5, dq1__5, dq2__5, dl__5 = return__6
    u_min__37, tau_act__37, tau_deact__37, width__37, maximal__37 = (p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL])
    return__38 = fmax(u, u_min__37)
    value__40 = return__38 - c__5
    diff__41 = return__38 - c__5
    if width__37 > 0.0:
        return__41 = tau_deact__37 + (tau_act__37 - tau_deact__37) * 0.5 * (1.0 + tanh(diff__41 / width__37))
    else:
        return__41 = where(diff__41 > 0.0, tau_act__37, tau_deact__37)
    return__39 = value__40 / return__41
    rate__37 = return__39
    return__42 = maximal__37 > 0.5
    return__37 = where(return__42, 0.0, rate__37)
    tau_rise__44 = p[TAU_FAC]
    tau_fall__44 = p[TAU_DEF]
    switch_width__44 = p[SWITCH_WIDTH]
    value__45 = c__5 - r__5
    diff__46 = c__5 - r__5
    if switch_width__44 > 0.0:
        return__46 = tau_fall__44 + (tau_rise__44 - tau_fall__44) * 0.5 * (1.0 + tanh(diff__46 / switch_width__44))
    else:
        return__46 = where(diff__46 > 0.0, tau_rise__44, tau_fall__44)
    return__44 = value__45 / return__46
    return__43 = return__44
    return__5 = (return__37, return__43, dq0__5, dq1__5, dq2__5, dl__5)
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
        end = dopri5_finish_cafaxc_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_cafaxc_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
        if p[SWITCH_WIDTH] == 0.0:
            breaks__2 = inp.u_breaks
            coef__2 = inp.u_coefficients
            lo__3 = 0
            hi__3 = breaks__2.size
            right__3 = t_lo <= t_lo
            while hi__3 - lo__3 > 1:
                mid__3 = (lo__3 + hi__3) // 2
                if breaks__2[mid__3] < t_lo or (right__3 and breaks__2[mid__3] == t_lo):
                    lo__3 = mid__3
                else:
                    hi__3 = mid__3
            first__2 = lo__3
            lo__4 = 0
            hi__4 = breaks__2.size
            right__4 = t_hi <= t_lo
            while hi__4 - lo__4 > 1:
                mid__4 = (lo__4 + hi__4) // 2
                if breaks__2[mid__4] < t_hi or (right__4 and breaks__2[mid__4] == t_hi):
                    lo__4 = mid__4
                else:
                    hi__4 = mid__4
            last__2 = lo__4
            value__2 = coef__2[first__2, 0]
            constant__2 = True
            for k__2 in range(first__2, last__2 + 1):
                if coef__2[k__2, 0] != value__2 or coef__2[k__2, 1] != 0.0 or coef__2[k__2, 2] != 0.0 or (coef__2[k__2, 3] != 0.0):
                    constant__2 = False
                    break
            return__2 = (constant__2, value__2 if constant__2 else 0.0)
            constant__1, u__1 = return__2
            if constant__1:
                a0__5 = x[index]
                maximal__5, u_min__5, tau_act__5, tau_deact__5 = (p[MAXIMAL], p[U_MIN], p[TAU_ACT], p[TAU_DEACT])
                return__6 = maximal__5 > 0.5
                return__7 = fmax(u__1, u_min__5)
                target__5 = where(return__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, tau_act__5, tau_deact__5))
                target__1, tau__1 = return__5
                return__1 = (index, target__1, tau__1)
            else:
                return__1 = (-1, 0.0, 1.0)
        else:
            return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            system_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__8 = k[0]
            span__8 = t_hi - t
            n__8 = x.size
            d0__8 = 0.0
            d1__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d0__8 += ipow(x[i__8] / sc__8, 2)
                d1__8 += ipow(f0__8[i__8] / sc__8, 2)
            d0__8 = np.sqrt(d0__8 / n__8)
            d1__8 = np.sqrt(d1__8 / n__8)
            h0__8 = 1e-06 if d0__8 < 1e-05 or d1__8 < 1e-05 else 0.01 * d0__8 / d1__8
            h0__8 = min2(min2(h0__8, span__8), h_max)
            x1__8 = empty(n__8)
            for i__8 in range(n__8):
                x1__8[i__8] = x[i__8] + h0__8 * f0__8[i__8]
            f1__8 = empty(n__8)
            system_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
            d2__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d2__8 += ipow((f1__8[i__8] - f0__8[i__8]) / sc__8, 2)
            d2__8 = np.sqrt(d2__8 / n__8) / h0__8
            if d1__8 <= 1e-15 and d2__8 <= 1e-15:
                h1__8 = max2(1e-06, h0__8 * 0.001)
            else:
                h1__8 = (0.01 / max2(d1__8, d2__8)) ** 0.2
            return__8 = min2(min2(min2(100 * h0__8, h1__8), span__8), h_max)
            h = return__8
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__9 = k[0]
            blended__9 = p[SWITCH_WIDTH] > 0.0
            h__9 = np.inf
            for r__9 in range(relax.shape[0]):
                rate__9 = f0__9[relax[r__9, 0]]
                tau_rise__9 = p[relax[r__9, 1]]
                tau_fall__9 = p[relax[r__9, 2]]
                tau_min__9 = min2(tau_rise__9, tau_fall__9)
                if abs(rate__9) * max2(tau_rise__9, tau_fall__9) > RELAX_GAP:
                    tau__9 = tau_min__9 if blended__9 else tau_rise__9 if rate__9 > 0.0 else tau_fall__9
                    cap__9 = RELAX_STEP * tau__9
                    if relax[r__9, 0] == d:
                        cap__9 = max2(cap__9, RELAX_STABLE * tau_min__9)
                    h__9 = min2(h__9, cap__9)
                else:
                    h__9 = min2(h__9, RELAX_STABLE * tau_min__9)
            h = min2(h, h__9)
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
                        elapsed__10 = ts - t_lo
                        return__10 = d_target + (d0 - d_target) * exp(-elapsed__10 / d_tau)
                        d_value = return__10
                    xs[d] = d_value
                system_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
                    elapsed__11 = t_new - t_lo
                    return__11 = d_target + (d0 - d_target) * exp(-elapsed__11 / d_tau)
                    x_new[d] = return__11
                err[d] = 0.0
            if finite:
                s__12 = 0.0
                for i__12 in range(x.size):
                    sc__12 = atol + rtol * max2(abs(x[i__12]), abs(x_new[i__12]))
                    s__12 += ipow(err[i__12] / sc__12, 2)
                return__12 = np.sqrt(s__12 / x.size)
                en = return__12
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__13 = 1.0
                for r__13 in range(relax.shape[0]):
                    i__13 = relax[r__13, 0]
                    if i__13 != d:
                        a0__13 = k[0, i__13]
                        a1__13 = k[6, i__13]
                        if a0__13 > 0.0 and a1__13 < 0.0 or (a0__13 < 0.0 and a1__13 > 0.0):
                            g0__13 = a0__13 * (p[relax[r__13, 1]] if a0__13 > 0.0 else p[relax[r__13, 2]])
                            g1__13 = a1__13 * (p[relax[r__13, 1]] if a1__13 > 0.0 else p[relax[r__13, 2]])
                            theta__13 = min2(theta__13, g0__13 / (g0__13 - g1__13))
                theta = theta__13
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__14 = (t_out[j] - t) / h
                    return__15 = theta__14 * (_P[0, 0] + theta__14 * (_P[0, 1] + theta__14 * (_P[0, 2] + theta__14 * _P[0, 3])))
                    return__16 = theta__14 * (_P[1, 0] + theta__14 * (_P[1, 1] + theta__14 * (_P[1, 2] + theta__14 * _P[1, 3])))
                    return__17 = theta__14 * (_P[2, 0] + theta__14 * (_P[2, 1] + theta__14 * (_P[2, 2] + theta__14 * _P[2, 3])))
                    return__18 = theta__14 * (_P[3, 0] + theta__14 * (_P[3, 1] + theta__14 * (_P[3, 2] + theta__14 * _P[3, 3])))
                    return__19 = theta__14 * (_P[4, 0] + theta__14 * (_P[4, 1] + theta__14 * (_P[4, 2] + theta__14 * _P[4, 3])))
                    return__20 = theta__14 * (_P[5, 0] + theta__14 * (_P[5, 1] + theta__14 * (_P[5, 2] + theta__14 * _P[5, 3])))
                    return__21 = theta__14 * (_P[6, 0] + theta__14 * (_P[6, 1] + theta__14 * (_P[6, 2] + theta__14 * _P[6, 3])))
                    return__14 = (return__15, return__16, return__17, return__18, return__19, return__20, return__21)
                    q0, q1, q2, q3, q4, q5, q6 = return__14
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
                        elapsed__22 = t_out[j] - t_lo
                        return__22 = d_target + (d0 - d_target) * exp(-elapsed__22 / d_tau)
                        x_out[j, d] = return__22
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
    l_mt__23, forces__23 = (out.l_mt, out.forces)
    if segment:
        for i__23 in range(x_out.shape[0]):
            angle__24 = x_out[i__23, n_muscle]
            l_mt0__24 = p[L_MT0]
            moment_arm__24 = p[MOMENT_ARM]
            return__24 = l_mt0__24 + moment_arm__24 * angle__24
            l_mt__23[i__23] = return__24
    x_out__25 = x_out
    p__25 = p
    x_out__25, p__25 = (borrowed(x_out__25), borrowed(p__25))
    for i__25 in range(x_out__25.shape[0]):
        x__26 = x_out__25[i__25]
        l_mt__26 = l_mt__23[i__25]
        l_state__27 = x__26[_CX_L]
        q1__27 = x__26[_CX_Q1]
        along__28, h__28 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__29 = p__25[RIGID_TENDON]
        return__29 = flag__29 > 0.5
        return__28 = where(return__29, sqrt(along__28 * along__28 + h__28 * h__28), l_state__27)
        l_m__27 = return__28
        return__31 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        l_opt__33 = p__25[L_OPT]
        f_max__33 = p__25[F_MAX]
        slack__33 = p__25[PE_SLACK]
        max_length__33 = p__25[PE_MAX]
        width__33 = p__25[PE_WIDTH]
        return__34 = f_max__33 / ipow((max_length__33 - slack__33) * l_opt__33, 2)
        k0__33 = return__34
        d__33 = l_m__27 - slack__33 * l_opt__33
        if width__33 > 0.0:
            w__33 = width__33 * l_opt__33
            ds__33 = 0.5 * (d__33 + sqrt(d__33 * d__33 + w__33 * w__33))
            return__33 = k0__33 * ds__33 * ds__33
        else:
            return__33 = where(d__33 > 0.0, k0__33 * d__33 * d__33, 0.0)
        return__32 = return__33
        value__35 = return__31 + return__32
        height__37 = p__25[PENNATION_H]
        s__37 = height__37 / l_m__27
        return__37 = sqrt(fmax(1.0 - s__37 * s__37, MIN_COSINE * MIN_COSINE))
        return__36 = return__37
        fibre__30 = value__35 * return__36
        value__38 = p__25[F_MAX]
        x__39 = fibre__30 / p__25[F_MAX]
        if 0.0 > 0.0:
            return__39 = 0.5 * (x__39 + sqrt(x__39 * x__39 + 0.0 * 0.0))
        else:
            return__39 = fmax(x__39, 0.0)
        rigid__30 = value__38 * return__39
        flag__40 = p__25[RIGID_TENDON]
        return__40 = flag__40 > 0.5
        f_max__41, toe_strain__41, toe_force__41, stiffness__41, shape__41, exp_shape__41 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__44 = p__25[PENNATION_H]
        s__44 = height__44 / l_m__27
        return__44 = sqrt(fmax(1.0 - s__44 * s__44, MIN_COSINE * MIN_COSINE))
        return__43 = return__44
        return__42 = (l_mt__26 - l_m__27 * return__43 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__41 = return__42
        toe__45 = toe_force__41 / (exp_shape__41 - 1.0) * (exp(shape__41 * fmin(eps__41, toe_strain__41) / toe_strain__41) - 1.0)
        linear__45 = toe_force__41 + stiffness__41 * (eps__41 - toe_strain__41)
        return__45 = where(eps__41 <= 0.0, 0.0, where(eps__41 < toe_strain__41, toe__45, linear__45))
        return__41 = f_max__41 * return__45
        return__30 = where(return__40, rigid__30, return__41)
        l_opt__47 = p__25[L_OPT]
        f_max__47 = p__25[F_MAX]
        slack__47 = p__25[PE_SLACK]
        max_length__47 = p__25[PE_MAX]
        width__47 = p__25[PE_WIDTH]
        return__48 = f_max__47 / ipow((max_length__47 - slack__47) * l_opt__47, 2)
        k0__47 = return__48
        d__47 = l_m__27 - slack__47 * l_opt__47
        if width__47 > 0.0:
            w__47 = width__47 * l_opt__47
            ds__47 = 0.5 * (d__47 + sqrt(d__47 * d__47 + w__47 * w__47))
            return__47 = k0__47 * ds__47 * ds__47
        else:
            return__47 = where(d__47 > 0.0, k0__47 * d__47 * d__47, 0.0)
        return__46 = return__47
        return__49 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        return__27 = (return__30, return__46, return__49)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def fill_nan(rows):
    for j in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            rows[j, k] = np.nan


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def evaluate_prescribed(t, x, p, inp):
    out = empty(x.size)
    system_cafaxc_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_cafaxc_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        if p[SWITCH_WIDTH] == 0.0:
            breaks__2 = inp.u_breaks
            coef__2 = inp.u_coefficients
            lo__3 = 0
            hi__3 = breaks__2.size
            right__3 = t_lo <= t_lo
            while hi__3 - lo__3 > 1:
                mid__3 = (lo__3 + hi__3) // 2
                if breaks__2[mid__3] < t_lo or (right__3 and breaks__2[mid__3] == t_lo):
                    lo__3 = mid__3
                else:
                    hi__3 = mid__3
            first__2 = lo__3
            lo__4 = 0
            hi__4 = breaks__2.size
            right__4 = t_hi <= t_lo
            while hi__4 - lo__4 > 1:
                mid__4 = (lo__4 + hi__4) // 2
                if breaks__2[mid__4] < t_hi or (right__4 and breaks__2[mid__4] == t_hi):
                    lo__4 = mid__4
                else:
                    hi__4 = mid__4
            last__2 = lo__4
            value__2 = coef__2[first__2, 0]
            constant__2 = True
            for k__2 in range(first__2, last__2 + 1):
                if coef__2[k__2, 0] != value__2 or coef__2[k__2, 1] != 0.0 or coef__2[k__2, 2] != 0.0 or (coef__2[k__2, 3] != 0.0):
                    constant__2 = False
                    break
            return__2 = (constant__2, value__2 if constant__2 else 0.0)
            constant__1, u__1 = return__2
            if constant__1:
                a0__5 = x[index]
                maximal__5, u_min__5, tau_act__5, tau_deact__5 = (p[MAXIMAL], p[U_MIN], p[TAU_ACT], p[TAU_DEACT])
                return__6 = maximal__5 > 0.5
                return__7 = fmax(u__1, u_min__5)
                target__5 = where(return__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, tau_act__5, tau_deact__5))
                target__1, tau__1 = return__5
                return__1 = (index, target__1, tau__1)
            else:
                return__1 = (-1, 0.0, 1.0)
        else:
            return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            segment_system_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__8 = k[0]
            span__8 = t_hi - t
            n__8 = x.size
            d0__8 = 0.0
            d1__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d0__8 += ipow(x[i__8] / sc__8, 2)
                d1__8 += ipow(f0__8[i__8] / sc__8, 2)
            d0__8 = np.sqrt(d0__8 / n__8)
            d1__8 = np.sqrt(d1__8 / n__8)
            h0__8 = 1e-06 if d0__8 < 1e-05 or d1__8 < 1e-05 else 0.01 * d0__8 / d1__8
            h0__8 = min2(min2(h0__8, span__8), h_max)
            x1__8 = empty(n__8)
            for i__8 in range(n__8):
                x1__8[i__8] = x[i__8] + h0__8 * f0__8[i__8]
            f1__8 = empty(n__8)
            segment_system_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
            d2__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d2__8 += ipow((f1__8[i__8] - f0__8[i__8]) / sc__8, 2)
            d2__8 = np.sqrt(d2__8 / n__8) / h0__8
            if d1__8 <= 1e-15 and d2__8 <= 1e-15:
                h1__8 = max2(1e-06, h0__8 * 0.001)
            else:
                h1__8 = (0.01 / max2(d1__8, d2__8)) ** 0.2
            return__8 = min2(min2(min2(100 * h0__8, h1__8), span__8), h_max)
            h = return__8
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__9 = k[0]
            blended__9 = p[SWITCH_WIDTH] > 0.0
            h__9 = np.inf
            for r__9 in range(relax.shape[0]):
                rate__9 = f0__9[relax[r__9, 0]]
                tau_rise__9 = p[relax[r__9, 1]]
                tau_fall__9 = p[relax[r__9, 2]]
                tau_min__9 = min2(tau_rise__9, tau_fall__9)
                if abs(rate__9) * max2(tau_rise__9, tau_fall__9) > RELAX_GAP:
                    tau__9 = tau_min__9 if blended__9 else tau_rise__9 if rate__9 > 0.0 else tau_fall__9
                    cap__9 = RELAX_STEP * tau__9
                    if relax[r__9, 0] == d:
                        cap__9 = max2(cap__9, RELAX_STABLE * tau_min__9)
                    h__9 = min2(h__9, cap__9)
                else:
                    h__9 = min2(h__9, RELAX_STABLE * tau_min__9)
            h = min2(h, h__9)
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
                        elapsed__10 = ts - t_lo
                        return__10 = d_target + (d0 - d_target) * exp(-elapsed__10 / d_tau)
                        d_value = return__10
                    xs[d] = d_value
                segment_system_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
                    elapsed__11 = t_new - t_lo
                    return__11 = d_target + (d0 - d_target) * exp(-elapsed__11 / d_tau)
                    x_new[d] = return__11
                err[d] = 0.0
            if finite:
                s__12 = 0.0
                for i__12 in range(x.size):
                    sc__12 = atol + rtol * max2(abs(x[i__12]), abs(x_new[i__12]))
                    s__12 += ipow(err[i__12] / sc__12, 2)
                return__12 = np.sqrt(s__12 / x.size)
                en = return__12
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__13 = 1.0
                for r__13 in range(relax.shape[0]):
                    i__13 = relax[r__13, 0]
                    if i__13 != d:
                        a0__13 = k[0, i__13]
                        a1__13 = k[6, i__13]
                        if a0__13 > 0.0 and a1__13 < 0.0 or (a0__13 < 0.0 and a1__13 > 0.0):
                            g0__13 = a0__13 * (p[relax[r__13, 1]] if a0__13 > 0.0 else p[relax[r__13, 2]])
                            g1__13 = a1__13 * (p[relax[r__13, 1]] if a1__13 > 0.0 else p[relax[r__13, 2]])
                            theta__13 = min2(theta__13, g0__13 / (g0__13 - g1__13))
                theta = theta__13
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__14 = (t_out[j] - t) / h
                    return__15 = theta__14 * (_P[0, 0] + theta__14 * (_P[0, 1] + theta__14 * (_P[0, 2] + theta__14 * _P[0, 3])))
                    return__16 = theta__14 * (_P[1, 0] + theta__14 * (_P[1, 1] + theta__14 * (_P[1, 2] + theta__14 * _P[1, 3])))
                    return__17 = theta__14 * (_P[2, 0] + theta__14 * (_P[2, 1] + theta__14 * (_P[2, 2] + theta__14 * _P[2, 3])))
                    return__18 = theta__14 * (_P[3, 0] + theta__14 * (_P[3, 1] + theta__14 * (_P[3, 2] + theta__14 * _P[3, 3])))
                    return__19 = theta__14 * (_P[4, 0] + theta__14 * (_P[4, 1] + theta__14 * (_P[4, 2] + theta__14 * _P[4, 3])))
                    return__20 = theta__14 * (_P[5, 0] + theta__14 * (_P[5, 1] + theta__14 * (_P[5, 2] + theta__14 * _P[5, 3])))
                    return__21 = theta__14 * (_P[6, 0] + theta__14 * (_P[6, 1] + theta__14 * (_P[6, 2] + theta__14 * _P[6, 3])))
                    return__14 = (return__15, return__16, return__17, return__18, return__19, return__20, return__21)
                    q0, q1, q2, q3, q4, q5, q6 = return__14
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
                        elapsed__22 = t_out[j] - t_lo
                        return__22 = d_target + (d0 - d_target) * exp(-elapsed__22 / d_tau)
                        x_out[j, d] = return__22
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
    l_mt__23, forces__23 = (out.l_mt, out.forces)
    if segment_1:
        for i__23 in range(x_out.shape[0]):
            angle__24 = x_out[i__23, n_muscle]
            l_mt0__24 = p[L_MT0]
            moment_arm__24 = p[MOMENT_ARM]
            return__24 = l_mt0__24 + moment_arm__24 * angle__24
            l_mt__23[i__23] = return__24
    x_out__25 = x_out
    p__25 = p
    x_out__25, p__25 = (borrowed(x_out__25), borrowed(p__25))
    for i__25 in range(x_out__25.shape[0]):
        x__26 = x_out__25[i__25]
        l_mt__26 = l_mt__23[i__25]
        l_state__27 = x__26[_CX_L]
        q1__27 = x__26[_CX_Q1]
        along__28, h__28 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__29 = p__25[RIGID_TENDON]
        return__29 = flag__29 > 0.5
        return__28 = where(return__29, sqrt(along__28 * along__28 + h__28 * h__28), l_state__27)
        l_m__27 = return__28
        return__31 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        l_opt__33 = p__25[L_OPT]
        f_max__33 = p__25[F_MAX]
        slack__33 = p__25[PE_SLACK]
        max_length__33 = p__25[PE_MAX]
        width__33 = p__25[PE_WIDTH]
        return__34 = f_max__33 / ipow((max_length__33 - slack__33) * l_opt__33, 2)
        k0__33 = return__34
        d__33 = l_m__27 - slack__33 * l_opt__33
        if width__33 > 0.0:
            w__33 = width__33 * l_opt__33
            ds__33 = 0.5 * (d__33 + sqrt(d__33 * d__33 + w__33 * w__33))
            return__33 = k0__33 * ds__33 * ds__33
        else:
            return__33 = where(d__33 > 0.0, k0__33 * d__33 * d__33, 0.0)
        return__32 = return__33
        value__35 = return__31 + return__32
        height__37 = p__25[PENNATION_H]
        s__37 = height__37 / l_m__27
        return__37 = sqrt(fmax(1.0 - s__37 * s__37, MIN_COSINE * MIN_COSINE))
        return__36 = return__37
        fibre__30 = value__35 * return__36
        value__38 = p__25[F_MAX]
        x__39 = fibre__30 / p__25[F_MAX]
        if 0.0 > 0.0:
            return__39 = 0.5 * (x__39 + sqrt(x__39 * x__39 + 0.0 * 0.0))
        else:
            return__39 = fmax(x__39, 0.0)
        rigid__30 = value__38 * return__39
        flag__40 = p__25[RIGID_TENDON]
        return__40 = flag__40 > 0.5
        f_max__41, toe_strain__41, toe_force__41, stiffness__41, shape__41, exp_shape__41 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__44 = p__25[PENNATION_H]
        s__44 = height__44 / l_m__27
        return__44 = sqrt(fmax(1.0 - s__44 * s__44, MIN_COSINE * MIN_COSINE))
        return__43 = return__44
        return__42 = (l_mt__26 - l_m__27 * return__43 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__41 = return__42
        toe__45 = toe_force__41 / (exp_shape__41 - 1.0) * (exp(shape__41 * fmin(eps__41, toe_strain__41) / toe_strain__41) - 1.0)
        linear__45 = toe_force__41 + stiffness__41 * (eps__41 - toe_strain__41)
        return__45 = where(eps__41 <= 0.0, 0.0, where(eps__41 < toe_strain__41, toe__45, linear__45))
        return__41 = f_max__41 * return__45
        return__30 = where(return__40, rigid__30, return__41)
        l_opt__47 = p__25[L_OPT]
        f_max__47 = p__25[F_MAX]
        slack__47 = p__25[PE_SLACK]
        max_length__47 = p__25[PE_MAX]
        width__47 = p__25[PE_WIDTH]
        return__48 = f_max__47 / ipow((max_length__47 - slack__47) * l_opt__47, 2)
        k0__47 = return__48
        d__47 = l_m__27 - slack__47 * l_opt__47
        if width__47 > 0.0:
            w__47 = width__47 * l_opt__47
            ds__47 = 0.5 * (d__47 + sqrt(d__47 * d__47 + w__47 * w__47))
            return__47 = k0__47 * ds__47 * ds__47
        else:
            return__47 = where(d__47 > 0.0, k0__47 * d__47 * d__47, 0.0)
        return__46 = return__47
        return__49 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        return__27 = (return__30, return__46, return__49)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def segment_system_cafaxc_rhs(t, t_lo, x, p, inp, out):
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
    c__4, r__4, q0__4, q1__4, q2__4, l_m__4 = (x[_CX_C], x[_CX_R], x[_CX_Q0], x[_CX_Q1], x[_CX_Q2], x[_CX_L])
    l_m__5 = l_m__4
    along__6, h__6 = (l_mt - p[SE_SLACK], p[PENNATION_H])
    flag__7 = p[RIGID_TENDON]
    return__7 = flag__7 > 0.5
    return__6 = where(return__7, sqrt(along__6 * along__6 + h__6 * h__6), l_m__5)
    l_m__5 = return__6
    f_max__8, l_opt__8, se_slack__8 = (p[F_MAX], p[L_OPT], p[SE_SLACK])
    toe_strain__8, toe_force__8, stiffness__8, shape__8, exp_shape__8 = (p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    pe_slack__8, pe_max__8, pe_width__8 = (p[PE_SLACK], p[PE_MAX], p[PE_WIDTH])
    flag__10 = p[FIXED_OVERLAP]
    return__10 = flag__10 > 0.5
    value__11 = p[FIXED_OVERLAP_VALUE]
    l_opt__12 = p[L_OPT]
    width__12 = p[FL_WIDTH]
    lam__12 = l_m__5 / l_opt__12
    return__12 = where(fabs(lam__12 - 1.0) <= width__12, 1.0 - ipow(lam__12 - 1.0, 2) / ipow(width__12, 2), 0.0)
    return__9 = where(return__10, value__11, return__12)
    f_l__8 = return__9
    height__15 = p[PENNATION_H]
    s__15 = height__15 / l_m__5
    return__15 = sqrt(fmax(1.0 - s__15 * s__15, MIN_COSINE * MIN_COSINE))
    return__14 = return__15
    return__13 = (l_mt - l_m__5 * return__14 - p[SE_SLACK]) / p[SE_SLACK]
    toe__16 = shape__8 / toe_strain__8 * toe_force__8 / (exp_shape__8 - 1.0) * exp(shape__8 * fmin(return__13, toe_strain__8) / toe_strain__8)
    return__16 = where(return__13 < toe_strain__8, toe__16, stiffness__8)
    k_se__8 = return__16 * l_opt__8 / se_slack__8
    return__18 = f_max__8 / ipow((pe_max__8 - pe_slack__8) * l_opt__8, 2)
    k0__17 = return__18
    d__17 = l_m__5 - pe_slack__8 * l_opt__8
    if pe_width__8 > 0.0:
        w__17 = pe_width__8 * l_opt__8
        r__17 = sqrt(d__17 * d__17 + w__17 * w__17)
        return__17 = k0__17 * (d__17 + r__17) * 0.5 * (1.0 + d__17 / r__17)
    else:
        return__17 = where(d__17 > 0.0, 2.0 * k0__17 * d__17, 0.0)
    k_pe__8 = return__17 * l_opt__8 / f_max__8
    l_opt__20 = p[L_OPT]
    f_max__20 = p[F_MAX]
    slack__20 = p[PE_SLACK]
    max_length__20 = p[PE_MAX]
    width__20 = p[PE_WIDTH]
    return__21 = f_max__20 / ipow((max_length__20 - slack__20) * l_opt__20, 2)
    k0__20 = return__21
    d__20 = l_m__5 - slack__20 * l_opt__20
    if width__20 > 0.0:
        w__20 = width__20 * l_opt__20
        ds__20 = 0.5 * (d__20 + sqrt(d__20 * d__20 + w__20 * w__20))
        return__20 = k0__20 * ds__20 * ds__20
    else:
        return__20 = where(d__20 > 0.0, k0__20 * d__20 * d__20, 0.0)
    return__19 = return__20
    f_pe__8 = return__19 / f_max__8
    height__23 = p[PENNATION_H]
    s__23 = height__23 / l_m__5
    return__23 = sqrt(fmax(1.0 - s__23 * s__23, MIN_COSINE * MIN_COSINE))
    return__22 = return__23
    return__8 = (f_l__8, k_se__8, k_pe__8, f_pe__8, return__22)
    f_l__5, k_se__5, k_pe__5, f_pe__5, cos_a__5 = return__8
    l_opt__24, gamma__24, no_tendon__24 = (p[L_OPT], p[GAMMA], p[NO_TENDON])
    mu__25, f1__25, g1__25, g2__25, g3__25 = (p[MU], p[F1], p[G1], p[G2], p[G3])
    l_opt__25, q1_max__25, gamma__25 = (p[L_OPT], p[Q1_MAX], p[GAMMA])
    return__26 = mu__25 + r__4 * (1.0 - mu__25)
    s__25 = return__26
    available__27 = r__4 * f_l__5
    f1__27 = s__25 * f1__25
    g1__27 = s__25 * g1__25
    g2__27 = s__25 * g2__25
    g3__27 = s__25 * g3__25
    q0c__28 = fmax(q0__4, Q0_FLOOR)
    p__28 = q1__4 / q0c__28
    q__28 = sqrt(fmax(q2__4 / q0c__28 - p__28 * p__28, VARIANCE_FLOOR))
    tau__29 = -p__28 / q__28
    cdf__29 = 0.5 * (1.0 + erf(tau__29 / math.sqrt(2.0)))
    pdf__29 = exp(-0.5 * tau__29 * tau__29) * _INV_SQRT_2PI
    j0__29 = cdf__29
    j1__29 = p__28 * cdf__29 - q__28 * pdf__29
    j2__29 = p__28 * p__28 * cdf__29 - 2.0 * p__28 * q__28 * pdf__29 + q__28 * q__28 * (cdf__29 - tau__29 * pdf__29)
    j3__29 = ipow(p__28, 3) * cdf__29 - 3.0 * p__28 * p__28 * q__28 * pdf__29 + 3.0 * p__28 * q__28 * q__28 * (cdf__29 - tau__29 * pdf__29) - ipow(q__28, 3) * (2.0 + tau__29 * tau__29) * pdf__29
    return__29 = (j0__29, j1__29, j2__29, j3__29)
    a0__28, a1__28, a2__28, a3__28 = return__29
    tau__30 = (1.0 - p__28) / q__28
    cdf__30 = 0.5 * (1.0 + erf(tau__30 / math.sqrt(2.0)))
    pdf__30 = exp(-0.5 * tau__30 * tau__30) * _INV_SQRT_2PI
    j0__30 = cdf__30
    j1__30 = p__28 * cdf__30 - q__28 * pdf__30
    j2__30 = p__28 * p__28 * cdf__30 - 2.0 * p__28 * q__28 * pdf__30 + q__28 * q__28 * (cdf__30 - tau__30 * pdf__30)
    j3__30 = ipow(p__28, 3) * cdf__30 - 3.0 * p__28 * p__28 * q__28 * pdf__30 + 3.0 * p__28 * q__28 * q__28 * (cdf__30 - tau__30 * pdf__30) - ipow(q__28, 3) * (2.0 + tau__30 * tau__30) * pdf__30
    return__30 = (j0__30, j1__30, j2__30, j3__30)
    b0__28, b1__28, b2__28, b3__28 = return__30
    m1__28 = p__28
    m2__28 = p__28 * p__28 + q__28 * q__28
    m3__28 = ipow(p__28, 3) + 3.0 * p__28 * q__28 * q__28
    fg__28 = f1__27 + g1__27
    phi0__28 = q0__4 * (g2__27 * a0__28 + fg__28 * (b1__28 - a1__28) + g1__27 * (m1__28 - b1__28) + g3__27 * (m1__28 - b1__28 - 1.0 + b0__28))
    phi1__28 = q0__4 * (g2__27 * a1__28 + fg__28 * (b2__28 - a2__28) + g1__27 * (m2__28 - b2__28) + g3__27 * (m2__28 - b2__28 - m1__28 + b1__28))
    phi2__28 = q0__4 * (g2__27 * a2__28 + fg__28 * (b3__28 - a3__28) + g1__27 * (m3__28 - b3__28) + g3__27 * (m3__28 - b3__28 - m2__28 + b2__28))
    return__28 = (phi0__28, phi1__28, phi2__28)
    phi0__27, phi1__27, phi2__27 = return__28
    return__27 = (available__27 * f1__27 / 2.0 - phi0__27, available__27 * f1__27 / 3.0 - phi1__27, available__27 * f1__27 / 4.0 - phi2__27)
    psi0__25, psi1__25, psi2__25 = return__27
    v_mt_n__25 = v_mt / l_opt__25
    fibre_force__25 = q1__4 / q1_max__25 + f_pe__5
    return__31 = (1.0 - cos_a__5 * cos_a__5) / (cos_a__5 * cos_a__5)
    k_geom__25 = fibre_force__25 * return__31 * l_opt__25 / l_m__5
    k_ce__32 = q0__4 / (q1_max__25 * gamma__25)
    return__32 = (k_se__5 * v_mt_n__25 / cos_a__5 - psi1__25 / q1_max__25, k_se__5 / (cos_a__5 * cos_a__5) + k_pe__5 + k_ce__32 + k_geom__25)
    numerator__25, stiffness__25 = return__32
    return__25 = (psi0__25, psi1__25, psi2__25, numerator__25, stiffness__25)
    psi0__24, psi1__24, psi2__24, numerator__24, stiffness__24 = return__25
    flag__33 = p[RIGID_TENDON]
    return__33 = flag__33 > 0.5
    v_n__24 = where(return__33, v_mt * cos_a__5 / l_opt__24, numerator__24 / stiffness__24)
    return__34 = no_tendon__24 > 0.5
    v_n__24 = where(return__34, v_mt / l_opt__24, v_n__24)
    w__35 = v_n__24 / gamma__24
    return__35 = (psi0__24, psi1__24 + w__35 * q0__4, psi2__24 + 2.0 * w__35 * q1__4)
    dq0__24, dq1__24, dq2__24 = return__35
    return__24 = (dq0__24, dq1__24, dq2__24, v_n__24 * l_opt__24)
    return__5 = return__24
    dq0__4, dq1__4, dq2__4, dl__4 = return__5
    u_min__36, tau_act__36, tau_deact__36, width__36, maximal__36 = (p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL])
    return__37 = fmax(u, u_min__36)
    value__39 = return__37 - c__4
    diff__40 = return__37 - c__4
    if width__36 > 0.0:
        return__40 = tau_deact__36 + (tau_act__36 - tau_deact__36) * 0.5 * (1.0 + tanh(diff__40 / width__36))
    else:
        return__40 = where(diff__40 > 0.0, tau_act__36, tau_deact__36)
    return__38 = value__39 / return__40
    rate__36 = return__38
    return__41 = maximal__36 > 0.5
    return__36 = where(return__41, 0.0, rate__36)
    tau_rise__43 = p[TAU_FAC]
    tau_fall__43 = p[TAU_DEF]
    switch_width__43 = p[SWITCH_WIDTH]
    value__44 = c__4 - r__4
    diff__45 = c__4 - r__4
    if switch_width__43 > 0.0:
        return__45 = tau_fall__43 + (tau_rise__43 - tau_fall__43) * 0.5 * (1.0 + tanh(diff__45 / switch_width__43))
    else:
        return__45 = where(diff__45 > 0.0, tau_rise__43, tau_fall__43)
    return__43 = value__44 / return__45
    return__42 = return__43
    return__4 = (return__36, return__42, dq0__4, dq1__4, dq2__4, dl__4)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__46 = x[n_muscle - 1]
    f_max__46, toe_strain__46, toe_force__46, stiffness__46, shape__46, exp_shape__46 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__49 = p[PENNATION_H]
    s__49 = height__49 / l_m__46
    return__49 = sqrt(fmax(1.0 - s__49 * s__49, MIN_COSINE * MIN_COSINE))
    return__48 = return__49
    return__47 = (l_mt - l_m__46 * return__48 - p[SE_SLACK]) / p[SE_SLACK]
    eps__46 = return__47
    toe__50 = toe_force__46 / (exp_shape__46 - 1.0) * (exp(shape__46 * fmin(eps__46, toe_strain__46) / toe_strain__46) - 1.0)
    linear__50 = toe_force__46 + stiffness__46 * (eps__46 - toe_strain__46)
    return__50 = where(eps__46 <= 0.0, 0.0, where(eps__46 < toe_strain__46, toe__50, linear__50))
    return__46 = f_max__46 * return__50
    f_se = return__46
    out[n_muscle] = omega
    moment_arm__51 = p[MOMENT_ARM]
    inertia__51 = seg[0]
    gravity_moment__51 = seg[1]
    hang_angle__51 = seg[2]
    return__51 = (-moment_arm__51 * f_se + gravity_moment__51 * sin(hang_angle__51 - angle)) / inertia__51
    out[n_muscle + 1] = return__51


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
        end = dopri5_finish_cafaxc_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_cafaxc_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
        if p[SWITCH_WIDTH] == 0.0:
            breaks__2 = inp.u_breaks
            coef__2 = inp.u_coefficients
            lo__3 = 0
            hi__3 = breaks__2.size
            right__3 = t_lo <= t_lo
            while hi__3 - lo__3 > 1:
                mid__3 = (lo__3 + hi__3) // 2
                if breaks__2[mid__3] < t_lo or (right__3 and breaks__2[mid__3] == t_lo):
                    lo__3 = mid__3
                else:
                    hi__3 = mid__3
            first__2 = lo__3
            lo__4 = 0
            hi__4 = breaks__2.size
            right__4 = t_hi <= t_lo
            while hi__4 - lo__4 > 1:
                mid__4 = (lo__4 + hi__4) // 2
                if breaks__2[mid__4] < t_hi or (right__4 and breaks__2[mid__4] == t_hi):
                    lo__4 = mid__4
                else:
                    hi__4 = mid__4
            last__2 = lo__4
            value__2 = coef__2[first__2, 0]
            constant__2 = True
            for k__2 in range(first__2, last__2 + 1):
                if coef__2[k__2, 0] != value__2 or coef__2[k__2, 1] != 0.0 or coef__2[k__2, 2] != 0.0 or (coef__2[k__2, 3] != 0.0):
                    constant__2 = False
                    break
            return__2 = (constant__2, value__2 if constant__2 else 0.0)
            constant__1, u__1 = return__2
            if constant__1:
                a0__5 = x[index]
                maximal__5, u_min__5, tau_act__5, tau_deact__5 = (p[MAXIMAL], p[U_MIN], p[TAU_ACT], p[TAU_DEACT])
                return__6 = maximal__5 > 0.5
                return__7 = fmax(u__1, u_min__5)
                target__5 = where(return__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, tau_act__5, tau_deact__5))
                target__1, tau__1 = return__5
                return__1 = (index, target__1, tau__1)
            else:
                return__1 = (-1, 0.0, 1.0)
        else:
            return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            segment_system_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
            stats[2] += 1
            f0__8 = k[0]
            span__8 = t_hi - t
            n__8 = x.size
            d0__8 = 0.0
            d1__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d0__8 += ipow(x[i__8] / sc__8, 2)
                d1__8 += ipow(f0__8[i__8] / sc__8, 2)
            d0__8 = np.sqrt(d0__8 / n__8)
            d1__8 = np.sqrt(d1__8 / n__8)
            h0__8 = 1e-06 if d0__8 < 1e-05 or d1__8 < 1e-05 else 0.01 * d0__8 / d1__8
            h0__8 = min2(min2(h0__8, span__8), h_max)
            x1__8 = empty(n__8)
            for i__8 in range(n__8):
                x1__8[i__8] = x[i__8] + h0__8 * f0__8[i__8]
            f1__8 = empty(n__8)
            segment_system_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
            d2__8 = 0.0
            for i__8 in range(n__8):
                sc__8 = atol + rtol * abs(x[i__8])
                d2__8 += ipow((f1__8[i__8] - f0__8[i__8]) / sc__8, 2)
            d2__8 = np.sqrt(d2__8 / n__8) / h0__8
            if d1__8 <= 1e-15 and d2__8 <= 1e-15:
                h1__8 = max2(1e-06, h0__8 * 0.001)
            else:
                h1__8 = (0.01 / max2(d1__8, d2__8)) ** 0.2
            return__8 = min2(min2(min2(100 * h0__8, h1__8), span__8), h_max)
            h = return__8
            stats[2] += 1
        tries = 0
        while t < t_hi:
            if steps >= max_steps:
                return RunEnd(TOO_MANY_STEPS, t, x_own)
            last = False
            f0__9 = k[0]
            blended__9 = p[SWITCH_WIDTH] > 0.0
            h__9 = np.inf
            for r__9 in range(relax.shape[0]):
                rate__9 = f0__9[relax[r__9, 0]]
                tau_rise__9 = p[relax[r__9, 1]]
                tau_fall__9 = p[relax[r__9, 2]]
                tau_min__9 = min2(tau_rise__9, tau_fall__9)
                if abs(rate__9) * max2(tau_rise__9, tau_fall__9) > RELAX_GAP:
                    tau__9 = tau_min__9 if blended__9 else tau_rise__9 if rate__9 > 0.0 else tau_fall__9
                    cap__9 = RELAX_STEP * tau__9
                    if relax[r__9, 0] == d:
                        cap__9 = max2(cap__9, RELAX_STABLE * tau_min__9)
                    h__9 = min2(h__9, cap__9)
                else:
                    h__9 = min2(h__9, RELAX_STABLE * tau_min__9)
            h = min2(h, h__9)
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
                        elapsed__10 = ts - t_lo
                        return__10 = d_target + (d0 - d_target) * exp(-elapsed__10 / d_tau)
                        d_value = return__10
                    xs[d] = d_value
                segment_system_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
                    elapsed__11 = t_new - t_lo
                    return__11 = d_target + (d0 - d_target) * exp(-elapsed__11 / d_tau)
                    x_new[d] = return__11
                err[d] = 0.0
            if finite:
                s__12 = 0.0
                for i__12 in range(x.size):
                    sc__12 = atol + rtol * max2(abs(x[i__12]), abs(x_new[i__12]))
                    s__12 += ipow(err[i__12] / sc__12, 2)
                return__12 = np.sqrt(s__12 / x.size)
                en = return__12
            else:
                en = np.inf
            if en <= 1.0 and d >= 0 and (tries < SWITCH_TRIES):
                theta__13 = 1.0
                for r__13 in range(relax.shape[0]):
                    i__13 = relax[r__13, 0]
                    if i__13 != d:
                        a0__13 = k[0, i__13]
                        a1__13 = k[6, i__13]
                        if a0__13 > 0.0 and a1__13 < 0.0 or (a0__13 < 0.0 and a1__13 > 0.0):
                            g0__13 = a0__13 * (p[relax[r__13, 1]] if a0__13 > 0.0 else p[relax[r__13, 2]])
                            g1__13 = a1__13 * (p[relax[r__13, 1]] if a1__13 > 0.0 else p[relax[r__13, 2]])
                            theta__13 = min2(theta__13, g0__13 / (g0__13 - g1__13))
                theta = theta__13
                if SWITCH_MARGIN < theta < 1.0 - SWITCH_MARGIN:
                    tries += 1
                    stats[1] += 1
                    h *= theta
                    continue
            if en <= 1.0:
                tries = 0
                while j < n_out and t_out[j] <= t_new:
                    theta__14 = (t_out[j] - t) / h
                    return__15 = theta__14 * (_P[0, 0] + theta__14 * (_P[0, 1] + theta__14 * (_P[0, 2] + theta__14 * _P[0, 3])))
                    return__16 = theta__14 * (_P[1, 0] + theta__14 * (_P[1, 1] + theta__14 * (_P[1, 2] + theta__14 * _P[1, 3])))
                    return__17 = theta__14 * (_P[2, 0] + theta__14 * (_P[2, 1] + theta__14 * (_P[2, 2] + theta__14 * _P[2, 3])))
                    return__18 = theta__14 * (_P[3, 0] + theta__14 * (_P[3, 1] + theta__14 * (_P[3, 2] + theta__14 * _P[3, 3])))
                    return__19 = theta__14 * (_P[4, 0] + theta__14 * (_P[4, 1] + theta__14 * (_P[4, 2] + theta__14 * _P[4, 3])))
                    return__20 = theta__14 * (_P[5, 0] + theta__14 * (_P[5, 1] + theta__14 * (_P[5, 2] + theta__14 * _P[5, 3])))
                    return__21 = theta__14 * (_P[6, 0] + theta__14 * (_P[6, 1] + theta__14 * (_P[6, 2] + theta__14 * _P[6, 3])))
                    return__14 = (return__15, return__16, return__17, return__18, return__19, return__20, return__21)
                    q0, q1, q2, q3, q4, q5, q6 = return__14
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
                        elapsed__22 = t_out[j] - t_lo
                        return__22 = d_target + (d0 - d_target) * exp(-elapsed__22 / d_tau)
                        x_out[j, d] = return__22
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
    l_mt__23, forces__23 = (out.l_mt, out.forces)
    if segment_1:
        for i__23 in range(x_out.shape[0]):
            angle__24 = x_out[i__23, n_muscle]
            l_mt0__24 = p[L_MT0]
            moment_arm__24 = p[MOMENT_ARM]
            return__24 = l_mt0__24 + moment_arm__24 * angle__24
            l_mt__23[i__23] = return__24
    x_out__25 = x_out
    p__25 = p
    x_out__25, p__25 = (borrowed(x_out__25), borrowed(p__25))
    for i__25 in range(x_out__25.shape[0]):
        x__26 = x_out__25[i__25]
        l_mt__26 = l_mt__23[i__25]
        l_state__27 = x__26[_CX_L]
        q1__27 = x__26[_CX_Q1]
        along__28, h__28 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__29 = p__25[RIGID_TENDON]
        return__29 = flag__29 > 0.5
        return__28 = where(return__29, sqrt(along__28 * along__28 + h__28 * h__28), l_state__27)
        l_m__27 = return__28
        return__31 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        l_opt__33 = p__25[L_OPT]
        f_max__33 = p__25[F_MAX]
        slack__33 = p__25[PE_SLACK]
        max_length__33 = p__25[PE_MAX]
        width__33 = p__25[PE_WIDTH]
        return__34 = f_max__33 / ipow((max_length__33 - slack__33) * l_opt__33, 2)
        k0__33 = return__34
        d__33 = l_m__27 - slack__33 * l_opt__33
        if width__33 > 0.0:
            w__33 = width__33 * l_opt__33
            ds__33 = 0.5 * (d__33 + sqrt(d__33 * d__33 + w__33 * w__33))
            return__33 = k0__33 * ds__33 * ds__33
        else:
            return__33 = where(d__33 > 0.0, k0__33 * d__33 * d__33, 0.0)
        return__32 = return__33
        value__35 = return__31 + return__32
        height__37 = p__25[PENNATION_H]
        s__37 = height__37 / l_m__27
        return__37 = sqrt(fmax(1.0 - s__37 * s__37, MIN_COSINE * MIN_COSINE))
        return__36 = return__37
        fibre__30 = value__35 * return__36
        value__38 = p__25[F_MAX]
        x__39 = fibre__30 / p__25[F_MAX]
        if 0.0 > 0.0:
            return__39 = 0.5 * (x__39 + sqrt(x__39 * x__39 + 0.0 * 0.0))
        else:
            return__39 = fmax(x__39, 0.0)
        rigid__30 = value__38 * return__39
        flag__40 = p__25[RIGID_TENDON]
        return__40 = flag__40 > 0.5
        f_max__41, toe_strain__41, toe_force__41, stiffness__41, shape__41, exp_shape__41 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__44 = p__25[PENNATION_H]
        s__44 = height__44 / l_m__27
        return__44 = sqrt(fmax(1.0 - s__44 * s__44, MIN_COSINE * MIN_COSINE))
        return__43 = return__44
        return__42 = (l_mt__26 - l_m__27 * return__43 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__41 = return__42
        toe__45 = toe_force__41 / (exp_shape__41 - 1.0) * (exp(shape__41 * fmin(eps__41, toe_strain__41) / toe_strain__41) - 1.0)
        linear__45 = toe_force__41 + stiffness__41 * (eps__41 - toe_strain__41)
        return__45 = where(eps__41 <= 0.0, 0.0, where(eps__41 < toe_strain__41, toe__45, linear__45))
        return__41 = f_max__41 * return__45
        return__30 = where(return__40, rigid__30, return__41)
        l_opt__47 = p__25[L_OPT]
        f_max__47 = p__25[F_MAX]
        slack__47 = p__25[PE_SLACK]
        max_length__47 = p__25[PE_MAX]
        width__47 = p__25[PE_WIDTH]
        return__48 = f_max__47 / ipow((max_length__47 - slack__47) * l_opt__47, 2)
        k0__47 = return__48
        d__47 = l_m__27 - slack__47 * l_opt__47
        if width__47 > 0.0:
            w__47 = width__47 * l_opt__47
            ds__47 = 0.5 * (d__47 + sqrt(d__47 * d__47 + w__47 * w__47))
            return__47 = k0__47 * ds__47 * ds__47
        else:
            return__47 = where(d__47 > 0.0, k0__47 * d__47 * d__47, 0.0)
        return__46 = return__47
        return__49 = p__25[F_MAX] * q1__27 / p__25[Q1_MAX]
        return__27 = (return__30, return__46, return__49)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def fill_nan_1(rows):
    for j in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            rows[j, k] = np.nan


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def evaluate_segment(t, x, p, inp):
    out = empty(x.size)
    segment_system_cafaxc_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_cafaxc_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        l_state__3 = x__2[_CX_L]
        q1__3 = x__2[_CX_Q1]
        along__4, h__4 = (l_mt__2 - p__1[SE_SLACK], p__1[PENNATION_H])
        flag__5 = p__1[RIGID_TENDON]
        return__5 = flag__5 > 0.5
        return__4 = where(return__5, sqrt(along__4 * along__4 + h__4 * h__4), l_state__3)
        l_m__3 = return__4
        return__7 = p__1[F_MAX] * q1__3 / p__1[Q1_MAX]
        l_opt__9 = p__1[L_OPT]
        f_max__9 = p__1[F_MAX]
        slack__9 = p__1[PE_SLACK]
        max_length__9 = p__1[PE_MAX]
        width__9 = p__1[PE_WIDTH]
        return__10 = f_max__9 / ipow((max_length__9 - slack__9) * l_opt__9, 2)
        k0__9 = return__10
        d__9 = l_m__3 - slack__9 * l_opt__9
        if width__9 > 0.0:
            w__9 = width__9 * l_opt__9
            ds__9 = 0.5 * (d__9 + sqrt(d__9 * d__9 + w__9 * w__9))
            return__9 = k0__9 * ds__9 * ds__9
        else:
            return__9 = where(d__9 > 0.0, k0__9 * d__9 * d__9, 0.0)
        return__8 = return__9
        value__11 = return__7 + return__8
        height__13 = p__1[PENNATION_H]
        s__13 = height__13 / l_m__3
        return__13 = sqrt(fmax(1.0 - s__13 * s__13, MIN_COSINE * MIN_COSINE))
        return__12 = return__13
        fibre__6 = value__11 * return__12
        value__14 = p__1[F_MAX]
        x__15 = fibre__6 / p__1[F_MAX]
        if 0.0 > 0.0:
            return__15 = 0.5 * (x__15 + sqrt(x__15 * x__15 + 0.0 * 0.0))
        else:
            return__15 = fmax(x__15, 0.0)
        rigid__6 = value__14 * return__15
        flag__16 = p__1[RIGID_TENDON]
        return__16 = flag__16 > 0.5
        f_max__17, toe_strain__17, toe_force__17, stiffness__17, shape__17, exp_shape__17 = (p__1[F_MAX], p__1[SE_TOE_STRAIN], p__1[SE_TOE_FORCE], p__1[SE_STIFFNESS], p__1[SE_SHAPE], p__1[SE_EXP_SHAPE])
        height__20 = p__1[PENNATION_H]
        s__20 = height__20 / l_m__3
        return__20 = sqrt(fmax(1.0 - s__20 * s__20, MIN_COSINE * MIN_COSINE))
        return__19 = return__20
        return__18 = (l_mt__2 - l_m__3 * return__19 - p__1[SE_SLACK]) / p__1[SE_SLACK]
        eps__17 = return__18
        toe__21 = toe_force__17 / (exp_shape__17 - 1.0) * (exp(shape__17 * fmin(eps__17, toe_strain__17) / toe_strain__17) - 1.0)
        linear__21 = toe_force__17 + stiffness__17 * (eps__17 - toe_strain__17)
        return__21 = where(eps__17 <= 0.0, 0.0, where(eps__17 < toe_strain__17, toe__21, linear__21))
        return__17 = f_max__17 * return__21
        return__6 = where(return__16, rigid__6, return__17)
        l_opt__23 = p__1[L_OPT]
        f_max__23 = p__1[F_MAX]
        slack__23 = p__1[PE_SLACK]
        max_length__23 = p__1[PE_MAX]
        width__23 = p__1[PE_WIDTH]
        return__24 = f_max__23 / ipow((max_length__23 - slack__23) * l_opt__23, 2)
        k0__23 = return__24
        d__23 = l_m__3 - slack__23 * l_opt__23
        if width__23 > 0.0:
            w__23 = width__23 * l_opt__23
            ds__23 = 0.5 * (d__23 + sqrt(d__23 * d__23 + w__23 * w__23))
            return__23 = k0__23 * ds__23 * ds__23
        else:
            return__23 = where(d__23 > 0.0, k0__23 * d__23 * d__23, 0.0)
        return__22 = return__23
        return__25 = p__1[F_MAX] * q1__3 / p__1[Q1_MAX]
        return__3 = (return__6, return__22, return__25)
        return__2 = return__3
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out
