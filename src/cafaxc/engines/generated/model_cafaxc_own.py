# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'cafaxc_own'.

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
    'equations/bezier.py': '14ebdd2e79caa5e5',
    'equations/compatibility.py': '42ac115ccb4c64e7',
    'equations/crossbridge.py': '6115e80faab17eb3',
    'equations/degroote.py': '12a41e18673773f2',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'equations/thelen.py': 'c015f66f789e0266',
    'models/own_curves.py': '1fdd5f478c9c740e',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
ACTIVE_SHAPE = 39
AFL = 43
B11 = 0.8150671134243542
B12 = 0.433004984392647
B13 = 0.1
B21 = 1.055033428970575
B22 = 0.71677541339776
B23 = 1.0
B31 = 0.162384573599574
B32 = -0.029947116970696
B33 = 0.353553390593274
B41 = 0.063303448465465
B42 = 0.200356847296188
B43 = 0.0
BEZIER = 0.0
BISECTIONS = 3
F1 = 17
FAMILY = 38
FPE = 109
F_MAX = 0
G1 = 18
G2 = 19
G3 = 20
GAMMA = 15
HALLEY_STEPS = 2
L_MT0 = 32
L_OPT = 1
MAXIMAL = 29
MIN_COSINE = 0.1
MIN_NORM_FIBRE_LENGTH = 0.2
MOMENT_ARM = 33
MU = 16
NOT_FINITE = 2
NO_TENDON = 28
OK = 0
PASSIVE_SHAPE = 41
PASSIVE_SHAPE_g1 = 4.0
PASSIVE_STRAIN = 40
PENNATION_H = 34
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
TENDON_C1 = 0.2
TENDON_C2 = 1.0
TENDON_C3 = 0.2
TENDON_SHAPE = 42
TENDON_TOE_FORCE = 0.33
TENDON_TOE_SHAPE = 3.0
TFL = 139
THELEN = 1.0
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
            system_own_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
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
            system_own_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                system_own_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_CX_L]
        height__29 = p__25[PENNATION_H]
        s__29 = height__29 / l_m__27
        return__29 = sqrt(fmax(1.0 - s__29 * s__29, MIN_COSINE * MIN_COSINE))
        return__28 = return__29
        cos_a__27 = return__28
        lam__27 = l_m__27 / p__25[L_OPT]
        norm_tendon__27 = (l_mt__26 - l_m__27 * cos_a__27) / p__25[SE_SLACK]
        if p__25[FAMILY] == BEZIER:
            f_l__27, ___27 = curve_value(p__25, AFL, 5, lam__27)
            f_pe__27, k_pe__27 = curve_value(p__25, FPE, 2, lam__27)
            f_t__27, k_t__27 = curve_value(p__25, TFL, 2, norm_tendon__27)
        elif p__25[FAMILY] == THELEN:
            k_shape_active__30 = p__25[ACTIVE_SHAPE]
            return__30 = exp(-(lam__27 - 1.0) * (lam__27 - 1.0) / k_shape_active__30)
            f_l__27 = return__30
            max_muscle_strain__31 = p__25[PASSIVE_STRAIN]
            k_shape_passive__31 = p__25[PASSIVE_SHAPE]
            value__31 = (exp(k_shape_passive__31 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__31) - 1.0) / (exp(k_shape_passive__31) - 1.0)
            return__31 = where(lam__27 > 1.0, value__31, 0.0)
            f_pe__27 = return__31
            max_muscle_strain__32 = p__25[PASSIVE_STRAIN]
            k_shape_passive__32 = p__25[PASSIVE_SHAPE]
            value__32 = k_shape_passive__32 * exp(k_shape_passive__32 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__32) / (max_muscle_strain__32 * (exp(k_shape_passive__32) - 1.0))
            return__32 = where(lam__27 > 1.0, value__32, 0.0)
            k_pe__27 = return__32
            strain__33 = norm_tendon__27 - 1.0
            max_tendon_strain__33 = p__25[TENDON_SHAPE]
            e3__34 = exp(TENDON_TOE_SHAPE)
            return__34 = 99.0 * max_tendon_strain__33 * e3__34 / (166.0 * e3__34 - 67.0)
            toe_strain__33 = return__34
            toe__33 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__33, toe_strain__33) / toe_strain__33) - 1.0)
            linear__33 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__33 - toe_strain__33) * (strain__33 - toe_strain__33)
            return__33 = where(strain__33 > toe_strain__33, linear__33, where(strain__33 > 0.0, toe__33, 0.0))
            f_t__27 = return__33
            strain__35 = norm_tendon__27 - 1.0
            max_tendon_strain__35 = p__25[TENDON_SHAPE]
            e3__36 = exp(TENDON_TOE_SHAPE)
            return__36 = 99.0 * max_tendon_strain__35 * e3__36 / (166.0 * e3__36 - 67.0)
            toe_strain__35 = return__36
            toe__35 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__35 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__35, toe_strain__35) / toe_strain__35)
            linear__35 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__35 - toe_strain__35)
            return__35 = where(strain__35 > toe_strain__35, linear__35, where(strain__35 > 0.0, toe__35, 0.0))
            k_t__27 = return__35
        else:
            width_scale__37 = p__25[ACTIVE_SHAPE]
            x__37 = (lam__27 - 1.0) / width_scale__37 + 1.0
            return__38 = B11 * exp(-0.5 * (x__37 - B21) * (x__37 - B21) / ((B31 + B41 * x__37) * (B31 + B41 * x__37)))
            return__39 = B12 * exp(-0.5 * (x__37 - B22) * (x__37 - B22) / ((B32 + B42 * x__37) * (B32 + B42 * x__37)))
            value__40 = return__38 + return__39
            return__41 = B13 * exp(-0.5 * (x__37 - B23) * (x__37 - B23) / ((B33 + B43 * x__37) * (B33 + B43 * x__37)))
            return__37 = value__40 + return__41
            f_l__27 = return__37
            value__42 = p__25[PASSIVE_SHAPE]
            strain_at_one__43 = p__25[PASSIVE_STRAIN]
            offset__43 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__43)
            return__43 = (exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__43) - offset__43) / (exp(PASSIVE_SHAPE_g1) - offset__43)
            f_pe__27 = value__42 * return__43
            value__44 = p__25[PASSIVE_SHAPE]
            strain_at_one__45 = p__25[PASSIVE_STRAIN]
            offset__45 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__45)
            return__45 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__45) / (strain_at_one__45 * (exp(PASSIVE_SHAPE_g1) - offset__45))
            k_pe__27 = value__44 * return__45
            k_t__46 = p__25[TENDON_SHAPE]
            return__46 = TENDON_C1 * exp(k_t__46 * (norm_tendon__27 - TENDON_C2)) - TENDON_C3
            f_t__27 = return__46
            k_t__47 = p__25[TENDON_SHAPE]
            return__47 = TENDON_C1 * k_t__47 * exp(k_t__47 * (norm_tendon__27 - TENDON_C2))
            k_t__27 = return__47
        return__27 = (f_l__27, f_pe__27, k_pe__27, f_t__27, k_t__27, cos_a__27)
        f_l__26, f_pe__26, k_pe__26, f_t__26, k_t__26, cos_a__26 = return__27
        value__48 = p__25[F_MAX] * f_t__26
        value__49 = p__25[F_MAX] * f_pe__26
        q1__50 = x__26[_CX_Q1]
        return__50 = p__25[F_MAX] * q1__50 / p__25[Q1_MAX]
        return__26 = (value__48, value__49, return__50)
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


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
def system_own_cafaxc_rhs(t, t_lo, x, p, inp, out):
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
    height__8 = p[PENNATION_H]
    s__8 = height__8 / l_m__5
    return__8 = sqrt(fmax(1.0 - s__8 * s__8, MIN_COSINE * MIN_COSINE))
    return__7 = return__8
    cos_a__6 = return__7
    lam__6 = l_m__5 / p[L_OPT]
    norm_tendon__6 = (l_mt - l_m__5 * cos_a__6) / p[SE_SLACK]
    if p[FAMILY] == BEZIER:
        f_l__6, ___6 = curve_value(p, AFL, 5, lam__6)
        f_pe__6, k_pe__6 = curve_value(p, FPE, 2, lam__6)
        f_t__6, k_t__6 = curve_value(p, TFL, 2, norm_tendon__6)
    elif p[FAMILY] == THELEN:
        k_shape_active__9 = p[ACTIVE_SHAPE]
        return__9 = exp(-(lam__6 - 1.0) * (lam__6 - 1.0) / k_shape_active__9)
        f_l__6 = return__9
        max_muscle_strain__10 = p[PASSIVE_STRAIN]
        k_shape_passive__10 = p[PASSIVE_SHAPE]
        value__10 = (exp(k_shape_passive__10 * (fmax(lam__6, 1.0) - 1.0) / max_muscle_strain__10) - 1.0) / (exp(k_shape_passive__10) - 1.0)
        return__10 = where(lam__6 > 1.0, value__10, 0.0)
        f_pe__6 = return__10
        max_muscle_strain__11 = p[PASSIVE_STRAIN]
        k_shape_passive__11 = p[PASSIVE_SHAPE]
        value__11 = k_shape_passive__11 * exp(k_shape_passive__11 * (fmax(lam__6, 1.0) - 1.0) / max_muscle_strain__11) / (max_muscle_strain__11 * (exp(k_shape_passive__11) - 1.0))
        return__11 = where(lam__6 > 1.0, value__11, 0.0)
        k_pe__6 = return__11
        strain__12 = norm_tendon__6 - 1.0
        max_tendon_strain__12 = p[TENDON_SHAPE]
        e3__13 = exp(TENDON_TOE_SHAPE)
        return__13 = 99.0 * max_tendon_strain__12 * e3__13 / (166.0 * e3__13 - 67.0)
        toe_strain__12 = return__13
        toe__12 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__12, toe_strain__12) / toe_strain__12) - 1.0)
        linear__12 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__12 - toe_strain__12) * (strain__12 - toe_strain__12)
        return__12 = where(strain__12 > toe_strain__12, linear__12, where(strain__12 > 0.0, toe__12, 0.0))
        f_t__6 = return__12
        strain__14 = norm_tendon__6 - 1.0
        max_tendon_strain__14 = p[TENDON_SHAPE]
        e3__15 = exp(TENDON_TOE_SHAPE)
        return__15 = 99.0 * max_tendon_strain__14 * e3__15 / (166.0 * e3__15 - 67.0)
        toe_strain__14 = return__15
        toe__14 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__14 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__14, toe_strain__14) / toe_strain__14)
        linear__14 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__14 - toe_strain__14)
        return__14 = where(strain__14 > toe_strain__14, linear__14, where(strain__14 > 0.0, toe__14, 0.0))
        k_t__6 = return__14
    else:
        width_scale__16 = p[ACTIVE_SHAPE]
        x__16 = (lam__6 - 1.0) / width_scale__16 + 1.0
        return__17 = B11 * exp(-0.5 * (x__16 - B21) * (x__16 - B21) / ((B31 + B41 * x__16) * (B31 + B41 * x__16)))
        return__18 = B12 * exp(-0.5 * (x__16 - B22) * (x__16 - B22) / ((B32 + B42 * x__16) * (B32 + B42 * x__16)))
        value__19 = return__17 + return__18
        return__20 = B13 * exp(-0.5 * (x__16 - B23) * (x__16 - B23) / ((B33 + B43 * x__16) * (B33 + B43 * x__16)))
        return__16 = value__19 + return__20
        f_l__6 = return__16
        value__21 = p[PASSIVE_SHAPE]
        strain_at_one__22 = p[PASSIVE_STRAIN]
        offset__22 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__22)
        return__22 = (exp(PASSIVE_SHAPE_g1 * (lam__6 - 1.0) / strain_at_one__22) - offset__22) / (exp(PASSIVE_SHAPE_g1) - offset__22)
        f_pe__6 = value__21 * return__22
        value__23 = p[PASSIVE_SHAPE]
        strain_at_one__24 = p[PASSIVE_STRAIN]
        offset__24 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__24)
        return__24 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__6 - 1.0) / strain_at_one__24) / (strain_at_one__24 * (exp(PASSIVE_SHAPE_g1) - offset__24))
        k_pe__6 = value__23 * return__24
        k_t__25 = p[TENDON_SHAPE]
        return__25 = TENDON_C1 * exp(k_t__25 * (norm_tendon__6 - TENDON_C2)) - TENDON_C3
        f_t__6 = return__25
        k_t__26 = p[TENDON_SHAPE]
        return__26 = TENDON_C1 * k_t__26 * exp(k_t__26 * (norm_tendon__6 - TENDON_C2))
        k_t__6 = return__26
    return__6 = (f_l__6, f_pe__6, k_pe__6, f_t__6, k_t__6, cos_a__6)
    f_l__5, f_pe__5, k_pe__5, f_t__5, k_t__5, cos_a__5 = return__6
    k_se__5 = k_t__5 * p[L_OPT] / p[SE_SLACK]
    l_opt__27, gamma__27, no_tendon__27 = (p[L_OPT], p[GAMMA], p[NO_TENDON])
    mu__28, f1__28, g1__28, g2__28, g3__28 = (p[MU], p[F1], p[G1], p[G2], p[G3])
    l_opt__28, q1_max__28, gamma__28 = (p[L_OPT], p[Q1_MAX], p[GAMMA])
    return__29 = mu__28 + r__5 * (1.0 - mu__28)
    s__28 = return__29
    available__30 = r__5 * f_l__5
    f1__30 = s__28 * f1__28
    g1__30 = s__28 * g1__28
    g2__30 = s__28 * g2__28
    g3__30 = s__28 * g3__28
    q0c__31 = fmax(q0__5, Q0_FLOOR)
    p__31 = q1__5 / q0c__31
    q__31 = sqrt(fmax(q2__5 / q0c__31 - p__31 * p__31, VARIANCE_FLOOR))
    tau__32 = -p__31 / q__31
    cdf__32 = 0.5 * (1.0 + erf(tau__32 / math.sqrt(2.0)))
    pdf__32 = exp(-0.5 * tau__32 * tau__32) * _INV_SQRT_2PI
    j0__32 = cdf__32
    j1__32 = p__31 * cdf__32 - q__31 * pdf__32
    j2__32 = p__31 * p__31 * cdf__32 - 2.0 * p__31 * q__31 * pdf__32 + q__31 * q__31 * (cdf__32 - tau__32 * pdf__32)
    j3__32 = ipow(p__31, 3) * cdf__32 - 3.0 * p__31 * p__31 * q__31 * pdf__32 + 3.0 * p__31 * q__31 * q__31 * (cdf__32 - tau__32 * pdf__32) - ipow(q__31, 3) * (2.0 + tau__32 * tau__32) * pdf__32
    return__32 = (j0__32, j1__32, j2__32, j3__32)
    a0__31, a1__31, a2__31, a3__31 = return__32
    tau__33 = (1.0 - p__31) / q__31
    cdf__33 = 0.5 * (1.0 + erf(tau__33 / math.sqrt(2.0)))
    pdf__33 = exp(-0.5 * tau__33 * tau__33) * _INV_SQRT_2PI
    j0__33 = cdf__33
    j1__33 = p__31 * cdf__33 - q__31 * pdf__33
    j2__33 = p__31 * p__31 * cdf__33 - 2.0 * p__31 * q__31 * pdf__33 + q__31 * q__31 * (cdf__33 - tau__33 * pdf__33)
    j3__33 = ipow(p__31, 3) * cdf__33 - 3.0 * p__31 * p__31 * q__31 * pdf__33 + 3.0 * p__31 * q__31 * q__31 * (cdf__33 - tau__33 * pdf__33) - ipow(q__31, 3) * (2.0 + tau__33 * tau__33) * pdf__33
    return__33 = (j0__33, j1__33, j2__33, j3__33)
    b0__31, b1__31, b2__31, b3__31 = return__33
    m1__31 = p__31
    m2__31 = p__31 * p__31 + q__31 * q__31
    m3__31 = ipow(p__31, 3) + 3.0 * p__31 * q__31 * q__31
    fg__31 = f1__30 + g1__30
    phi0__31 = q0__5 * (g2__30 * a0__31 + fg__31 * (b1__31 - a1__31) + g1__30 * (m1__31 - b1__31) + g3__30 * (m1__31 - b1__31 - 1.0 + b0__31))
    phi1__31 = q0__5 * (g2__30 * a1__31 + fg__31 * (b2__31 - a2__31) + g1__30 * (m2__31 - b2__31) + g3__30 * (m2__31 - b2__31 - m1__31 + b1__31))
    phi2__31 = q0__5 * (g2__30 * a2__31 + fg__31 * (b3__31 - a3__31) + g1__30 * (m3__31 - b3__31) + g3__30 * (m3__31 - b3__31 - m2__31 + b2__31))
    return__31 = (phi0__31, phi1__31, phi2__31)
    phi0__30, phi1__30, phi2__30 = return__31
    return__30 = (available__30 * f1__30 / 2.0 - phi0__30, available__30 * f1__30 / 3.0 - phi1__30, available__30 * f1__30 / 4.0 - phi2__30)
    psi0__28, psi1__28, psi2__28 = return__30
    v_mt_n__28 = v_mt / l_opt__28
    fibre_force__28 = q1__5 / q1_max__28 + f_pe__5
    return__34 = (1.0 - cos_a__5 * cos_a__5) / (cos_a__5 * cos_a__5)
    k_geom__28 = fibre_force__28 * return__34 * l_opt__28 / l_m__5
    k_ce__35 = q0__5 / (q1_max__28 * gamma__28)
    return__35 = (k_se__5 * v_mt_n__28 / cos_a__5 - psi1__28 / q1_max__28, k_se__5 / (cos_a__5 * cos_a__5) + k_pe__5 + k_ce__35 + k_geom__28)
    numerator__28, stiffness__28 = return__35
    return__28 = (psi0__28, psi1__28, psi2__28, numerator__28, stiffness__28)
    psi0__27, psi1__27, psi2__27, numerator__27, stiffness__27 = return__28
    flag__36 = p[RIGID_TENDON]
    return__36 = flag__36 > 0.5
    v_n__27 = where(return__36, v_mt * cos_a__5 / l_opt__27, numerator__27 / stiffness__27)
    return__37 = no_tendon__27 > 0.5
    v_n__27 = where(return__37, v_mt / l_opt__27, v_n__27)
    w__38 = v_n__27 / gamma__27
    return__38 = (psi0__27, psi1__27 + w__38 * q0__5, psi2__27 + 2.0 * w__38 * q1__5)
    dq0__27, dq1__27, dq2__27 = return__38
    return__27 = (dq0__27, dq1__27, dq2__27, v_n__27 * l_opt__27)
    dq0__5, dq1__5, dq2__5, dl__5 = return__27
    u_min__39, tau_act__39, tau_deact__39, width__39, maximal__39 = (p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL])
    return__40 = fmax(u, u_min__39)
    value__42 = return__40 - c__5
    diff__43 = return__40 - c__5
    if width__39 > 0.0:
        return__43 = tau_deact__39 + (tau_act__39 - tau_deact__39) * 0.5 * (1.0 + tanh(diff__43 / width__39))
    else:
        return__43 = where(diff__43 > 0.0, tau_act__39, tau_deact__39)
    return__41 = value__42 / return__43
    rate__39 = return__41
    return__44 = maximal__39 > 0.5
    return__39 = where(return__44, 0.0, rate__39)
    tau_rise__46 = p[TAU_FAC]
    tau_fall__46 = p[TAU_DEF]
    switch_width__46 = p[SWITCH_WIDTH]
    value__47 = c__5 - r__5
    diff__48 = c__5 - r__5
    if switch_width__46 > 0.0:
        return__48 = tau_fall__46 + (tau_rise__46 - tau_fall__46) * 0.5 * (1.0 + tanh(diff__48 / switch_width__46))
    else:
        return__48 = where(diff__48 > 0.0, tau_rise__46, tau_fall__46)
    return__46 = value__47 / return__48
    return__45 = return__46
    return__5 = (return__39, return__45, dq0__5, dq1__5, dq2__5, dl__5)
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
        end = dopri5_finish_cafaxc_own_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_cafaxc_own_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            system_own_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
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
            system_own_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                system_own_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_CX_L]
        height__29 = p__25[PENNATION_H]
        s__29 = height__29 / l_m__27
        return__29 = sqrt(fmax(1.0 - s__29 * s__29, MIN_COSINE * MIN_COSINE))
        return__28 = return__29
        cos_a__27 = return__28
        lam__27 = l_m__27 / p__25[L_OPT]
        norm_tendon__27 = (l_mt__26 - l_m__27 * cos_a__27) / p__25[SE_SLACK]
        if p__25[FAMILY] == BEZIER:
            f_l__27, ___27 = curve_value(p__25, AFL, 5, lam__27)
            f_pe__27, k_pe__27 = curve_value(p__25, FPE, 2, lam__27)
            f_t__27, k_t__27 = curve_value(p__25, TFL, 2, norm_tendon__27)
        elif p__25[FAMILY] == THELEN:
            k_shape_active__30 = p__25[ACTIVE_SHAPE]
            return__30 = exp(-(lam__27 - 1.0) * (lam__27 - 1.0) / k_shape_active__30)
            f_l__27 = return__30
            max_muscle_strain__31 = p__25[PASSIVE_STRAIN]
            k_shape_passive__31 = p__25[PASSIVE_SHAPE]
            value__31 = (exp(k_shape_passive__31 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__31) - 1.0) / (exp(k_shape_passive__31) - 1.0)
            return__31 = where(lam__27 > 1.0, value__31, 0.0)
            f_pe__27 = return__31
            max_muscle_strain__32 = p__25[PASSIVE_STRAIN]
            k_shape_passive__32 = p__25[PASSIVE_SHAPE]
            value__32 = k_shape_passive__32 * exp(k_shape_passive__32 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__32) / (max_muscle_strain__32 * (exp(k_shape_passive__32) - 1.0))
            return__32 = where(lam__27 > 1.0, value__32, 0.0)
            k_pe__27 = return__32
            strain__33 = norm_tendon__27 - 1.0
            max_tendon_strain__33 = p__25[TENDON_SHAPE]
            e3__34 = exp(TENDON_TOE_SHAPE)
            return__34 = 99.0 * max_tendon_strain__33 * e3__34 / (166.0 * e3__34 - 67.0)
            toe_strain__33 = return__34
            toe__33 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__33, toe_strain__33) / toe_strain__33) - 1.0)
            linear__33 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__33 - toe_strain__33) * (strain__33 - toe_strain__33)
            return__33 = where(strain__33 > toe_strain__33, linear__33, where(strain__33 > 0.0, toe__33, 0.0))
            f_t__27 = return__33
            strain__35 = norm_tendon__27 - 1.0
            max_tendon_strain__35 = p__25[TENDON_SHAPE]
            e3__36 = exp(TENDON_TOE_SHAPE)
            return__36 = 99.0 * max_tendon_strain__35 * e3__36 / (166.0 * e3__36 - 67.0)
            toe_strain__35 = return__36
            toe__35 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__35 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__35, toe_strain__35) / toe_strain__35)
            linear__35 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__35 - toe_strain__35)
            return__35 = where(strain__35 > toe_strain__35, linear__35, where(strain__35 > 0.0, toe__35, 0.0))
            k_t__27 = return__35
        else:
            width_scale__37 = p__25[ACTIVE_SHAPE]
            x__37 = (lam__27 - 1.0) / width_scale__37 + 1.0
            return__38 = B11 * exp(-0.5 * (x__37 - B21) * (x__37 - B21) / ((B31 + B41 * x__37) * (B31 + B41 * x__37)))
            return__39 = B12 * exp(-0.5 * (x__37 - B22) * (x__37 - B22) / ((B32 + B42 * x__37) * (B32 + B42 * x__37)))
            value__40 = return__38 + return__39
            return__41 = B13 * exp(-0.5 * (x__37 - B23) * (x__37 - B23) / ((B33 + B43 * x__37) * (B33 + B43 * x__37)))
            return__37 = value__40 + return__41
            f_l__27 = return__37
            value__42 = p__25[PASSIVE_SHAPE]
            strain_at_one__43 = p__25[PASSIVE_STRAIN]
            offset__43 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__43)
            return__43 = (exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__43) - offset__43) / (exp(PASSIVE_SHAPE_g1) - offset__43)
            f_pe__27 = value__42 * return__43
            value__44 = p__25[PASSIVE_SHAPE]
            strain_at_one__45 = p__25[PASSIVE_STRAIN]
            offset__45 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__45)
            return__45 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__45) / (strain_at_one__45 * (exp(PASSIVE_SHAPE_g1) - offset__45))
            k_pe__27 = value__44 * return__45
            k_t__46 = p__25[TENDON_SHAPE]
            return__46 = TENDON_C1 * exp(k_t__46 * (norm_tendon__27 - TENDON_C2)) - TENDON_C3
            f_t__27 = return__46
            k_t__47 = p__25[TENDON_SHAPE]
            return__47 = TENDON_C1 * k_t__47 * exp(k_t__47 * (norm_tendon__27 - TENDON_C2))
            k_t__27 = return__47
        return__27 = (f_l__27, f_pe__27, k_pe__27, f_t__27, k_t__27, cos_a__27)
        f_l__26, f_pe__26, k_pe__26, f_t__26, k_t__26, cos_a__26 = return__27
        value__48 = p__25[F_MAX] * f_t__26
        value__49 = p__25[F_MAX] * f_pe__26
        q1__50 = x__26[_CX_Q1]
        return__50 = p__25[F_MAX] * q1__50 / p__25[Q1_MAX]
        return__26 = (value__48, value__49, return__50)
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
    system_own_cafaxc_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_cafaxc_own_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
            segment_system_own_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_own_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                segment_system_own_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_CX_L]
        height__29 = p__25[PENNATION_H]
        s__29 = height__29 / l_m__27
        return__29 = sqrt(fmax(1.0 - s__29 * s__29, MIN_COSINE * MIN_COSINE))
        return__28 = return__29
        cos_a__27 = return__28
        lam__27 = l_m__27 / p__25[L_OPT]
        norm_tendon__27 = (l_mt__26 - l_m__27 * cos_a__27) / p__25[SE_SLACK]
        if p__25[FAMILY] == BEZIER:
            f_l__27, ___27 = curve_value_1(p__25, AFL, 5, lam__27)
            f_pe__27, k_pe__27 = curve_value_1(p__25, FPE, 2, lam__27)
            f_t__27, k_t__27 = curve_value_1(p__25, TFL, 2, norm_tendon__27)
        elif p__25[FAMILY] == THELEN:
            k_shape_active__30 = p__25[ACTIVE_SHAPE]
            return__30 = exp(-(lam__27 - 1.0) * (lam__27 - 1.0) / k_shape_active__30)
            f_l__27 = return__30
            max_muscle_strain__31 = p__25[PASSIVE_STRAIN]
            k_shape_passive__31 = p__25[PASSIVE_SHAPE]
            value__31 = (exp(k_shape_passive__31 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__31) - 1.0) / (exp(k_shape_passive__31) - 1.0)
            return__31 = where(lam__27 > 1.0, value__31, 0.0)
            f_pe__27 = return__31
            max_muscle_strain__32 = p__25[PASSIVE_STRAIN]
            k_shape_passive__32 = p__25[PASSIVE_SHAPE]
            value__32 = k_shape_passive__32 * exp(k_shape_passive__32 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__32) / (max_muscle_strain__32 * (exp(k_shape_passive__32) - 1.0))
            return__32 = where(lam__27 > 1.0, value__32, 0.0)
            k_pe__27 = return__32
            strain__33 = norm_tendon__27 - 1.0
            max_tendon_strain__33 = p__25[TENDON_SHAPE]
            e3__34 = exp(TENDON_TOE_SHAPE)
            return__34 = 99.0 * max_tendon_strain__33 * e3__34 / (166.0 * e3__34 - 67.0)
            toe_strain__33 = return__34
            toe__33 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__33, toe_strain__33) / toe_strain__33) - 1.0)
            linear__33 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__33 - toe_strain__33) * (strain__33 - toe_strain__33)
            return__33 = where(strain__33 > toe_strain__33, linear__33, where(strain__33 > 0.0, toe__33, 0.0))
            f_t__27 = return__33
            strain__35 = norm_tendon__27 - 1.0
            max_tendon_strain__35 = p__25[TENDON_SHAPE]
            e3__36 = exp(TENDON_TOE_SHAPE)
            return__36 = 99.0 * max_tendon_strain__35 * e3__36 / (166.0 * e3__36 - 67.0)
            toe_strain__35 = return__36
            toe__35 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__35 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__35, toe_strain__35) / toe_strain__35)
            linear__35 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__35 - toe_strain__35)
            return__35 = where(strain__35 > toe_strain__35, linear__35, where(strain__35 > 0.0, toe__35, 0.0))
            k_t__27 = return__35
        else:
            width_scale__37 = p__25[ACTIVE_SHAPE]
            x__37 = (lam__27 - 1.0) / width_scale__37 + 1.0
            return__38 = B11 * exp(-0.5 * (x__37 - B21) * (x__37 - B21) / ((B31 + B41 * x__37) * (B31 + B41 * x__37)))
            return__39 = B12 * exp(-0.5 * (x__37 - B22) * (x__37 - B22) / ((B32 + B42 * x__37) * (B32 + B42 * x__37)))
            value__40 = return__38 + return__39
            return__41 = B13 * exp(-0.5 * (x__37 - B23) * (x__37 - B23) / ((B33 + B43 * x__37) * (B33 + B43 * x__37)))
            return__37 = value__40 + return__41
            f_l__27 = return__37
            value__42 = p__25[PASSIVE_SHAPE]
            strain_at_one__43 = p__25[PASSIVE_STRAIN]
            offset__43 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__43)
            return__43 = (exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__43) - offset__43) / (exp(PASSIVE_SHAPE_g1) - offset__43)
            f_pe__27 = value__42 * return__43
            value__44 = p__25[PASSIVE_SHAPE]
            strain_at_one__45 = p__25[PASSIVE_STRAIN]
            offset__45 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__45)
            return__45 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__45) / (strain_at_one__45 * (exp(PASSIVE_SHAPE_g1) - offset__45))
            k_pe__27 = value__44 * return__45
            k_t__46 = p__25[TENDON_SHAPE]
            return__46 = TENDON_C1 * exp(k_t__46 * (norm_tendon__27 - TENDON_C2)) - TENDON_C3
            f_t__27 = return__46
            k_t__47 = p__25[TENDON_SHAPE]
            return__47 = TENDON_C1 * k_t__47 * exp(k_t__47 * (norm_tendon__27 - TENDON_C2))
            k_t__27 = return__47
        return__27 = (f_l__27, f_pe__27, k_pe__27, f_t__27, k_t__27, cos_a__27)
        f_l__26, f_pe__26, k_pe__26, f_t__26, k_t__26, cos_a__26 = return__27
        value__48 = p__25[F_MAX] * f_t__26
        value__49 = p__25[F_MAX] * f_pe__26
        q1__50 = x__26[_CX_Q1]
        return__50 = p__25[F_MAX] * q1__50 / p__25[Q1_MAX]
        return__26 = (value__48, value__49, return__50)
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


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
def segment_system_own_cafaxc_rhs(t, t_lo, x, p, inp, out):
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
    height__7 = p[PENNATION_H]
    s__7 = height__7 / l_m__4
    return__7 = sqrt(fmax(1.0 - s__7 * s__7, MIN_COSINE * MIN_COSINE))
    return__6 = return__7
    cos_a__5 = return__6
    lam__5 = l_m__4 / p[L_OPT]
    norm_tendon__5 = (l_mt - l_m__4 * cos_a__5) / p[SE_SLACK]
    if p[FAMILY] == BEZIER:
        f_l__5, ___5 = curve_value_1(p, AFL, 5, lam__5)
        f_pe__5, k_pe__5 = curve_value_1(p, FPE, 2, lam__5)
        f_t__5, k_t__5 = curve_value_1(p, TFL, 2, norm_tendon__5)
    elif p[FAMILY] == THELEN:
        k_shape_active__8 = p[ACTIVE_SHAPE]
        return__8 = exp(-(lam__5 - 1.0) * (lam__5 - 1.0) / k_shape_active__8)
        f_l__5 = return__8
        max_muscle_strain__9 = p[PASSIVE_STRAIN]
        k_shape_passive__9 = p[PASSIVE_SHAPE]
        value__9 = (exp(k_shape_passive__9 * (fmax(lam__5, 1.0) - 1.0) / max_muscle_strain__9) - 1.0) / (exp(k_shape_passive__9) - 1.0)
        return__9 = where(lam__5 > 1.0, value__9, 0.0)
        f_pe__5 = return__9
        max_muscle_strain__10 = p[PASSIVE_STRAIN]
        k_shape_passive__10 = p[PASSIVE_SHAPE]
        value__10 = k_shape_passive__10 * exp(k_shape_passive__10 * (fmax(lam__5, 1.0) - 1.0) / max_muscle_strain__10) / (max_muscle_strain__10 * (exp(k_shape_passive__10) - 1.0))
        return__10 = where(lam__5 > 1.0, value__10, 0.0)
        k_pe__5 = return__10
        strain__11 = norm_tendon__5 - 1.0
        max_tendon_strain__11 = p[TENDON_SHAPE]
        e3__12 = exp(TENDON_TOE_SHAPE)
        return__12 = 99.0 * max_tendon_strain__11 * e3__12 / (166.0 * e3__12 - 67.0)
        toe_strain__11 = return__12
        toe__11 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__11, toe_strain__11) / toe_strain__11) - 1.0)
        linear__11 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__11 - toe_strain__11) * (strain__11 - toe_strain__11)
        return__11 = where(strain__11 > toe_strain__11, linear__11, where(strain__11 > 0.0, toe__11, 0.0))
        f_t__5 = return__11
        strain__13 = norm_tendon__5 - 1.0
        max_tendon_strain__13 = p[TENDON_SHAPE]
        e3__14 = exp(TENDON_TOE_SHAPE)
        return__14 = 99.0 * max_tendon_strain__13 * e3__14 / (166.0 * e3__14 - 67.0)
        toe_strain__13 = return__14
        toe__13 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__13 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__13, toe_strain__13) / toe_strain__13)
        linear__13 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__13 - toe_strain__13)
        return__13 = where(strain__13 > toe_strain__13, linear__13, where(strain__13 > 0.0, toe__13, 0.0))
        k_t__5 = return__13
    else:
        width_scale__15 = p[ACTIVE_SHAPE]
        x__15 = (lam__5 - 1.0) / width_scale__15 + 1.0
        return__16 = B11 * exp(-0.5 * (x__15 - B21) * (x__15 - B21) / ((B31 + B41 * x__15) * (B31 + B41 * x__15)))
        return__17 = B12 * exp(-0.5 * (x__15 - B22) * (x__15 - B22) / ((B32 + B42 * x__15) * (B32 + B42 * x__15)))
        value__18 = return__16 + return__17
        return__19 = B13 * exp(-0.5 * (x__15 - B23) * (x__15 - B23) / ((B33 + B43 * x__15) * (B33 + B43 * x__15)))
        return__15 = value__18 + return__19
        f_l__5 = return__15
        value__20 = p[PASSIVE_SHAPE]
        strain_at_one__21 = p[PASSIVE_STRAIN]
        offset__21 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__21)
        return__21 = (exp(PASSIVE_SHAPE_g1 * (lam__5 - 1.0) / strain_at_one__21) - offset__21) / (exp(PASSIVE_SHAPE_g1) - offset__21)
        f_pe__5 = value__20 * return__21
        value__22 = p[PASSIVE_SHAPE]
        strain_at_one__23 = p[PASSIVE_STRAIN]
        offset__23 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__23)
        return__23 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__5 - 1.0) / strain_at_one__23) / (strain_at_one__23 * (exp(PASSIVE_SHAPE_g1) - offset__23))
        k_pe__5 = value__22 * return__23
        k_t__24 = p[TENDON_SHAPE]
        return__24 = TENDON_C1 * exp(k_t__24 * (norm_tendon__5 - TENDON_C2)) - TENDON_C3
        f_t__5 = return__24
        k_t__25 = p[TENDON_SHAPE]
        return__25 = TENDON_C1 * k_t__25 * exp(k_t__25 * (norm_tendon__5 - TENDON_C2))
        k_t__5 = return__25
    return__5 = (f_l__5, f_pe__5, k_pe__5, f_t__5, k_t__5, cos_a__5)
    f_l__4, f_pe__4, k_pe__4, f_t__4, k_t__4, cos_a__4 = return__5
    k_se__4 = k_t__4 * p[L_OPT] / p[SE_SLACK]
    l_opt__26, gamma__26, no_tendon__26 = (p[L_OPT], p[GAMMA], p[NO_TENDON])
    mu__27, f1__27, g1__27, g2__27, g3__27 = (p[MU], p[F1], p[G1], p[G2], p[G3])
    l_opt__27, q1_max__27, gamma__27 = (p[L_OPT], p[Q1_MAX], p[GAMMA])
    return__28 = mu__27 + r__4 * (1.0 - mu__27)
    s__27 = return__28
    available__29 = r__4 * f_l__4
    f1__29 = s__27 * f1__27
    g1__29 = s__27 * g1__27
    g2__29 = s__27 * g2__27
    g3__29 = s__27 * g3__27
    q0c__30 = fmax(q0__4, Q0_FLOOR)
    p__30 = q1__4 / q0c__30
    q__30 = sqrt(fmax(q2__4 / q0c__30 - p__30 * p__30, VARIANCE_FLOOR))
    tau__31 = -p__30 / q__30
    cdf__31 = 0.5 * (1.0 + erf(tau__31 / math.sqrt(2.0)))
    pdf__31 = exp(-0.5 * tau__31 * tau__31) * _INV_SQRT_2PI
    j0__31 = cdf__31
    j1__31 = p__30 * cdf__31 - q__30 * pdf__31
    j2__31 = p__30 * p__30 * cdf__31 - 2.0 * p__30 * q__30 * pdf__31 + q__30 * q__30 * (cdf__31 - tau__31 * pdf__31)
    j3__31 = ipow(p__30, 3) * cdf__31 - 3.0 * p__30 * p__30 * q__30 * pdf__31 + 3.0 * p__30 * q__30 * q__30 * (cdf__31 - tau__31 * pdf__31) - ipow(q__30, 3) * (2.0 + tau__31 * tau__31) * pdf__31
    return__31 = (j0__31, j1__31, j2__31, j3__31)
    a0__30, a1__30, a2__30, a3__30 = return__31
    tau__32 = (1.0 - p__30) / q__30
    cdf__32 = 0.5 * (1.0 + erf(tau__32 / math.sqrt(2.0)))
    pdf__32 = exp(-0.5 * tau__32 * tau__32) * _INV_SQRT_2PI
    j0__32 = cdf__32
    j1__32 = p__30 * cdf__32 - q__30 * pdf__32
    j2__32 = p__30 * p__30 * cdf__32 - 2.0 * p__30 * q__30 * pdf__32 + q__30 * q__30 * (cdf__32 - tau__32 * pdf__32)
    j3__32 = ipow(p__30, 3) * cdf__32 - 3.0 * p__30 * p__30 * q__30 * pdf__32 + 3.0 * p__30 * q__30 * q__30 * (cdf__32 - tau__32 * pdf__32) - ipow(q__30, 3) * (2.0 + tau__32 * tau__32) * pdf__32
    return__32 = (j0__32, j1__32, j2__32, j3__32)
    b0__30, b1__30, b2__30, b3__30 = return__32
    m1__30 = p__30
    m2__30 = p__30 * p__30 + q__30 * q__30
    m3__30 = ipow(p__30, 3) + 3.0 * p__30 * q__30 * q__30
    fg__30 = f1__29 + g1__29
    phi0__30 = q0__4 * (g2__29 * a0__30 + fg__30 * (b1__30 - a1__30) + g1__29 * (m1__30 - b1__30) + g3__29 * (m1__30 - b1__30 - 1.0 + b0__30))
    phi1__30 = q0__4 * (g2__29 * a1__30 + fg__30 * (b2__30 - a2__30) + g1__29 * (m2__30 - b2__30) + g3__29 * (m2__30 - b2__30 - m1__30 + b1__30))
    phi2__30 = q0__4 * (g2__29 * a2__30 + fg__30 * (b3__30 - a3__30) + g1__29 * (m3__30 - b3__30) + g3__29 * (m3__30 - b3__30 - m2__30 + b2__30))
    return__30 = (phi0__30, phi1__30, phi2__30)
    phi0__29, phi1__29, phi2__29 = return__30
    return__29 = (available__29 * f1__29 / 2.0 - phi0__29, available__29 * f1__29 / 3.0 - phi1__29, available__29 * f1__29 / 4.0 - phi2__29)
    psi0__27, psi1__27, psi2__27 = return__29
    v_mt_n__27 = v_mt / l_opt__27
    fibre_force__27 = q1__4 / q1_max__27 + f_pe__4
    return__33 = (1.0 - cos_a__4 * cos_a__4) / (cos_a__4 * cos_a__4)
    k_geom__27 = fibre_force__27 * return__33 * l_opt__27 / l_m__4
    k_ce__34 = q0__4 / (q1_max__27 * gamma__27)
    return__34 = (k_se__4 * v_mt_n__27 / cos_a__4 - psi1__27 / q1_max__27, k_se__4 / (cos_a__4 * cos_a__4) + k_pe__4 + k_ce__34 + k_geom__27)
    numerator__27, stiffness__27 = return__34
    return__27 = (psi0__27, psi1__27, psi2__27, numerator__27, stiffness__27)
    psi0__26, psi1__26, psi2__26, numerator__26, stiffness__26 = return__27
    flag__35 = p[RIGID_TENDON]
    return__35 = flag__35 > 0.5
    v_n__26 = where(return__35, v_mt * cos_a__4 / l_opt__26, numerator__26 / stiffness__26)
    return__36 = no_tendon__26 > 0.5
    v_n__26 = where(return__36, v_mt / l_opt__26, v_n__26)
    w__37 = v_n__26 / gamma__26
    return__37 = (psi0__26, psi1__26 + w__37 * q0__4, psi2__26 + 2.0 * w__37 * q1__4)
    dq0__26, dq1__26, dq2__26 = return__37
    return__26 = (dq0__26, dq1__26, dq2__26, v_n__26 * l_opt__26)
    dq0__4, dq1__4, dq2__4, dl__4 = return__26
    u_min__38, tau_act__38, tau_deact__38, width__38, maximal__38 = (p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL])
    return__39 = fmax(u, u_min__38)
    value__41 = return__39 - c__4
    diff__42 = return__39 - c__4
    if width__38 > 0.0:
        return__42 = tau_deact__38 + (tau_act__38 - tau_deact__38) * 0.5 * (1.0 + tanh(diff__42 / width__38))
    else:
        return__42 = where(diff__42 > 0.0, tau_act__38, tau_deact__38)
    return__40 = value__41 / return__42
    rate__38 = return__40
    return__43 = maximal__38 > 0.5
    return__38 = where(return__43, 0.0, rate__38)
    tau_rise__45 = p[TAU_FAC]
    tau_fall__45 = p[TAU_DEF]
    switch_width__45 = p[SWITCH_WIDTH]
    value__46 = c__4 - r__4
    diff__47 = c__4 - r__4
    if switch_width__45 > 0.0:
        return__47 = tau_fall__45 + (tau_rise__45 - tau_fall__45) * 0.5 * (1.0 + tanh(diff__47 / switch_width__45))
    else:
        return__47 = where(diff__47 > 0.0, tau_rise__45, tau_fall__45)
    return__45 = value__46 / return__47
    return__44 = return__45
    return__4 = (return__38, return__44, dq0__4, dq1__4, dq2__4, dl__4)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__48 = x[n_muscle - 1]
    f_max__48, toe_strain__48, toe_force__48, stiffness__48, shape__48, exp_shape__48 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__51 = p[PENNATION_H]
    s__51 = height__51 / l_m__48
    return__51 = sqrt(fmax(1.0 - s__51 * s__51, MIN_COSINE * MIN_COSINE))
    return__50 = return__51
    return__49 = (l_mt - l_m__48 * return__50 - p[SE_SLACK]) / p[SE_SLACK]
    eps__48 = return__49
    toe__52 = toe_force__48 / (exp_shape__48 - 1.0) * (exp(shape__48 * fmin(eps__48, toe_strain__48) / toe_strain__48) - 1.0)
    linear__52 = toe_force__48 + stiffness__48 * (eps__48 - toe_strain__48)
    return__52 = where(eps__48 <= 0.0, 0.0, where(eps__48 < toe_strain__48, toe__52, linear__52))
    return__48 = f_max__48 * return__52
    f_se = return__48
    out[n_muscle] = omega
    moment_arm__53 = p[MOMENT_ARM]
    inertia__53 = seg[0]
    gravity_moment__53 = seg[1]
    hang_angle__53 = seg[2]
    return__53 = (-moment_arm__53 * f_se + gravity_moment__53 * sin(hang_angle__53 - angle)) / inertia__53
    out[n_muscle + 1] = return__53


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
        end = dopri5_finish_cafaxc_own_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_cafaxc_own_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            segment_system_own_cafaxc_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_own_cafaxc_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                segment_system_own_cafaxc_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_CX_L]
        height__29 = p__25[PENNATION_H]
        s__29 = height__29 / l_m__27
        return__29 = sqrt(fmax(1.0 - s__29 * s__29, MIN_COSINE * MIN_COSINE))
        return__28 = return__29
        cos_a__27 = return__28
        lam__27 = l_m__27 / p__25[L_OPT]
        norm_tendon__27 = (l_mt__26 - l_m__27 * cos_a__27) / p__25[SE_SLACK]
        if p__25[FAMILY] == BEZIER:
            f_l__27, ___27 = curve_value_1(p__25, AFL, 5, lam__27)
            f_pe__27, k_pe__27 = curve_value_1(p__25, FPE, 2, lam__27)
            f_t__27, k_t__27 = curve_value_1(p__25, TFL, 2, norm_tendon__27)
        elif p__25[FAMILY] == THELEN:
            k_shape_active__30 = p__25[ACTIVE_SHAPE]
            return__30 = exp(-(lam__27 - 1.0) * (lam__27 - 1.0) / k_shape_active__30)
            f_l__27 = return__30
            max_muscle_strain__31 = p__25[PASSIVE_STRAIN]
            k_shape_passive__31 = p__25[PASSIVE_SHAPE]
            value__31 = (exp(k_shape_passive__31 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__31) - 1.0) / (exp(k_shape_passive__31) - 1.0)
            return__31 = where(lam__27 > 1.0, value__31, 0.0)
            f_pe__27 = return__31
            max_muscle_strain__32 = p__25[PASSIVE_STRAIN]
            k_shape_passive__32 = p__25[PASSIVE_SHAPE]
            value__32 = k_shape_passive__32 * exp(k_shape_passive__32 * (fmax(lam__27, 1.0) - 1.0) / max_muscle_strain__32) / (max_muscle_strain__32 * (exp(k_shape_passive__32) - 1.0))
            return__32 = where(lam__27 > 1.0, value__32, 0.0)
            k_pe__27 = return__32
            strain__33 = norm_tendon__27 - 1.0
            max_tendon_strain__33 = p__25[TENDON_SHAPE]
            e3__34 = exp(TENDON_TOE_SHAPE)
            return__34 = 99.0 * max_tendon_strain__33 * e3__34 / (166.0 * e3__34 - 67.0)
            toe_strain__33 = return__34
            toe__33 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__33, toe_strain__33) / toe_strain__33) - 1.0)
            linear__33 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__33 - toe_strain__33) * (strain__33 - toe_strain__33)
            return__33 = where(strain__33 > toe_strain__33, linear__33, where(strain__33 > 0.0, toe__33, 0.0))
            f_t__27 = return__33
            strain__35 = norm_tendon__27 - 1.0
            max_tendon_strain__35 = p__25[TENDON_SHAPE]
            e3__36 = exp(TENDON_TOE_SHAPE)
            return__36 = 99.0 * max_tendon_strain__35 * e3__36 / (166.0 * e3__36 - 67.0)
            toe_strain__35 = return__36
            toe__35 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__35 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__35, toe_strain__35) / toe_strain__35)
            linear__35 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__35 - toe_strain__35)
            return__35 = where(strain__35 > toe_strain__35, linear__35, where(strain__35 > 0.0, toe__35, 0.0))
            k_t__27 = return__35
        else:
            width_scale__37 = p__25[ACTIVE_SHAPE]
            x__37 = (lam__27 - 1.0) / width_scale__37 + 1.0
            return__38 = B11 * exp(-0.5 * (x__37 - B21) * (x__37 - B21) / ((B31 + B41 * x__37) * (B31 + B41 * x__37)))
            return__39 = B12 * exp(-0.5 * (x__37 - B22) * (x__37 - B22) / ((B32 + B42 * x__37) * (B32 + B42 * x__37)))
            value__40 = return__38 + return__39
            return__41 = B13 * exp(-0.5 * (x__37 - B23) * (x__37 - B23) / ((B33 + B43 * x__37) * (B33 + B43 * x__37)))
            return__37 = value__40 + return__41
            f_l__27 = return__37
            value__42 = p__25[PASSIVE_SHAPE]
            strain_at_one__43 = p__25[PASSIVE_STRAIN]
            offset__43 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__43)
            return__43 = (exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__43) - offset__43) / (exp(PASSIVE_SHAPE_g1) - offset__43)
            f_pe__27 = value__42 * return__43
            value__44 = p__25[PASSIVE_SHAPE]
            strain_at_one__45 = p__25[PASSIVE_STRAIN]
            offset__45 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__45)
            return__45 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__27 - 1.0) / strain_at_one__45) / (strain_at_one__45 * (exp(PASSIVE_SHAPE_g1) - offset__45))
            k_pe__27 = value__44 * return__45
            k_t__46 = p__25[TENDON_SHAPE]
            return__46 = TENDON_C1 * exp(k_t__46 * (norm_tendon__27 - TENDON_C2)) - TENDON_C3
            f_t__27 = return__46
            k_t__47 = p__25[TENDON_SHAPE]
            return__47 = TENDON_C1 * k_t__47 * exp(k_t__47 * (norm_tendon__27 - TENDON_C2))
            k_t__27 = return__47
        return__27 = (f_l__27, f_pe__27, k_pe__27, f_t__27, k_t__27, cos_a__27)
        f_l__26, f_pe__26, k_pe__26, f_t__26, k_t__26, cos_a__26 = return__27
        value__48 = p__25[F_MAX] * f_t__26
        value__49 = p__25[F_MAX] * f_pe__26
        q1__50 = x__26[_CX_Q1]
        return__50 = p__25[F_MAX] * q1__50 / p__25[Q1_MAX]
        return__26 = (value__48, value__49, return__50)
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
    segment_system_own_cafaxc_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_cafaxc_own_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        l_m__3 = x__2[_CX_L]
        height__5 = p__1[PENNATION_H]
        s__5 = height__5 / l_m__3
        return__5 = sqrt(fmax(1.0 - s__5 * s__5, MIN_COSINE * MIN_COSINE))
        return__4 = return__5
        cos_a__3 = return__4
        lam__3 = l_m__3 / p__1[L_OPT]
        norm_tendon__3 = (l_mt__2 - l_m__3 * cos_a__3) / p__1[SE_SLACK]
        if p__1[FAMILY] == BEZIER:
            f_l__3, ___3 = curve_value_2(p__1, AFL, 5, lam__3)
            f_pe__3, k_pe__3 = curve_value_2(p__1, FPE, 2, lam__3)
            f_t__3, k_t__3 = curve_value_2(p__1, TFL, 2, norm_tendon__3)
        elif p__1[FAMILY] == THELEN:
            k_shape_active__6 = p__1[ACTIVE_SHAPE]
            return__6 = exp(-(lam__3 - 1.0) * (lam__3 - 1.0) / k_shape_active__6)
            f_l__3 = return__6
            max_muscle_strain__7 = p__1[PASSIVE_STRAIN]
            k_shape_passive__7 = p__1[PASSIVE_SHAPE]
            value__7 = (exp(k_shape_passive__7 * (fmax(lam__3, 1.0) - 1.0) / max_muscle_strain__7) - 1.0) / (exp(k_shape_passive__7) - 1.0)
            return__7 = where(lam__3 > 1.0, value__7, 0.0)
            f_pe__3 = return__7
            max_muscle_strain__8 = p__1[PASSIVE_STRAIN]
            k_shape_passive__8 = p__1[PASSIVE_SHAPE]
            value__8 = k_shape_passive__8 * exp(k_shape_passive__8 * (fmax(lam__3, 1.0) - 1.0) / max_muscle_strain__8) / (max_muscle_strain__8 * (exp(k_shape_passive__8) - 1.0))
            return__8 = where(lam__3 > 1.0, value__8, 0.0)
            k_pe__3 = return__8
            strain__9 = norm_tendon__3 - 1.0
            max_tendon_strain__9 = p__1[TENDON_SHAPE]
            e3__10 = exp(TENDON_TOE_SHAPE)
            return__10 = 99.0 * max_tendon_strain__9 * e3__10 / (166.0 * e3__10 - 67.0)
            toe_strain__9 = return__10
            toe__9 = TENDON_TOE_FORCE / (exp(TENDON_TOE_SHAPE) - 1.0) * (exp(TENDON_TOE_SHAPE * fmin(strain__9, toe_strain__9) / toe_strain__9) - 1.0)
            linear__9 = TENDON_TOE_FORCE + (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__9 - toe_strain__9) * (strain__9 - toe_strain__9)
            return__9 = where(strain__9 > toe_strain__9, linear__9, where(strain__9 > 0.0, toe__9, 0.0))
            f_t__3 = return__9
            strain__11 = norm_tendon__3 - 1.0
            max_tendon_strain__11 = p__1[TENDON_SHAPE]
            e3__12 = exp(TENDON_TOE_SHAPE)
            return__12 = 99.0 * max_tendon_strain__11 * e3__12 / (166.0 * e3__12 - 67.0)
            toe_strain__11 = return__12
            toe__11 = TENDON_TOE_FORCE * TENDON_TOE_SHAPE / (toe_strain__11 * (exp(TENDON_TOE_SHAPE) - 1.0)) * exp(TENDON_TOE_SHAPE * fmin(strain__11, toe_strain__11) / toe_strain__11)
            linear__11 = (1.0 - TENDON_TOE_FORCE) / (max_tendon_strain__11 - toe_strain__11)
            return__11 = where(strain__11 > toe_strain__11, linear__11, where(strain__11 > 0.0, toe__11, 0.0))
            k_t__3 = return__11
        else:
            width_scale__13 = p__1[ACTIVE_SHAPE]
            x__13 = (lam__3 - 1.0) / width_scale__13 + 1.0
            return__14 = B11 * exp(-0.5 * (x__13 - B21) * (x__13 - B21) / ((B31 + B41 * x__13) * (B31 + B41 * x__13)))
            return__15 = B12 * exp(-0.5 * (x__13 - B22) * (x__13 - B22) / ((B32 + B42 * x__13) * (B32 + B42 * x__13)))
            value__16 = return__14 + return__15
            return__17 = B13 * exp(-0.5 * (x__13 - B23) * (x__13 - B23) / ((B33 + B43 * x__13) * (B33 + B43 * x__13)))
            return__13 = value__16 + return__17
            f_l__3 = return__13
            value__18 = p__1[PASSIVE_SHAPE]
            strain_at_one__19 = p__1[PASSIVE_STRAIN]
            offset__19 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__19)
            return__19 = (exp(PASSIVE_SHAPE_g1 * (lam__3 - 1.0) / strain_at_one__19) - offset__19) / (exp(PASSIVE_SHAPE_g1) - offset__19)
            f_pe__3 = value__18 * return__19
            value__20 = p__1[PASSIVE_SHAPE]
            strain_at_one__21 = p__1[PASSIVE_STRAIN]
            offset__21 = exp(PASSIVE_SHAPE_g1 * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__21)
            return__21 = PASSIVE_SHAPE_g1 * exp(PASSIVE_SHAPE_g1 * (lam__3 - 1.0) / strain_at_one__21) / (strain_at_one__21 * (exp(PASSIVE_SHAPE_g1) - offset__21))
            k_pe__3 = value__20 * return__21
            k_t__22 = p__1[TENDON_SHAPE]
            return__22 = TENDON_C1 * exp(k_t__22 * (norm_tendon__3 - TENDON_C2)) - TENDON_C3
            f_t__3 = return__22
            k_t__23 = p__1[TENDON_SHAPE]
            return__23 = TENDON_C1 * k_t__23 * exp(k_t__23 * (norm_tendon__3 - TENDON_C2))
            k_t__3 = return__23
        return__3 = (f_l__3, f_pe__3, k_pe__3, f_t__3, k_t__3, cos_a__3)
        f_l__2, f_pe__2, k_pe__2, f_t__2, k_t__2, cos_a__2 = return__3
        value__24 = p__1[F_MAX] * f_t__2
        value__25 = p__1[F_MAX] * f_pe__2
        q1__26 = x__2[_CX_Q1]
        return__26 = p__1[F_MAX] * q1__26 / p__1[Q1_MAX]
        return__2 = (value__24, value__25, return__26)
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out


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
