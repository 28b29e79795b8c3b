# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'degroote2016'.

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
from cafaxc.ops import log
from cafaxc.ops import max2
from cafaxc.ops import min2
from cafaxc.ops import sin
from cafaxc.ops import sqrt
from cafaxc.ops import tanh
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
    'equations/degroote.py': '12a41e18673773f2',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'models/degroote.py': '73bb5f585f0942c0',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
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
DAMPING = 42
FV_D1 = -0.3211346127989808
FV_D2 = -8.149
FV_D3 = -0.374
FV_D4 = 0.8825327733249912
FV_INVERSE_LIMIT = 20.0
F_MAX = 0
K_T = 38
L_MT0 = 32
L_OPT = 1
MAXIMAL = 29
MIN_COSINE = 0.1
MIN_NORM_FIBRE_LENGTH = 0.2
MOMENT_ARM = 33
NOT_FINITE = 2
OK = 0
PASSIVE_SCALE = 40
PASSIVE_SHAPE = 4.0
PASSIVE_STRAIN = 39
PENNATION_H = 34
RELAX_GAP = 1e-14
RELAX_STABLE = 3.0
RELAX_STEP = 1.0
RIGID = 44
SE_EXP_SHAPE = 36
SE_SHAPE = 14
SE_SLACK = 10
SE_STIFFNESS = 13
SE_TOE_FORCE = 12
SE_TOE_STRAIN = 11
SMOOTHING = 43
STEP_TOO_SMALL = 1
SWITCH_MARGIN = 0.01
SWITCH_TRIES = 3
SWITCH_WIDTH = 31
TAU_ACT = 21
TAU_DEACT = 22
TENDON_C1 = 0.2
TENDON_C2 = 1.0
TENDON_C3 = 0.2
TOO_MANY_STEPS = 3
V_MAX = 3
WIDTH_SCALE = 41
_A = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], [0.075, 0.225, 0.0, 0.0, 0.0, 0.0], [0.9777777777777777, -3.7333333333333334, 3.5555555555555554, 0.0, 0.0, 0.0], [2.9525986892242035, -11.595793324188385, 9.822892851699436, -0.2908093278463649, 0.0, 0.0], [2.8462752525252526, -10.757575757575758, 8.906422717743473, 0.2784090909090909, -0.2735313036020583, 0.0], [0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096]], _np.float64)
_B = _np.array([0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096, 0.0], _np.float64)
_C = _np.array([0.0, 0.2, 0.3, 0.8, 0.8888888888888888, 1.0, 1.0], _np.float64)
_E = _np.array([-0.0012326388888888888, 0.0, 0.0042527702905061394, -0.03697916666666667, 0.05086379716981132, -0.0419047619047619, 0.025], _np.float64)
_P = _np.array([[1.0, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835], [0.0, 0.0, 0.0, 0.0], [0.0, 4.023133379230305, -6.249321565289, 2.675424484351598], [0.0, -3.7324019615885042, 10.068970589843675, -5.685526961588504], [0.0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912], [0.0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455], [0.0, 1.3824689317781436, -3.764937863556287, 2.382468931778144]], _np.float64)
n_muscle = 2
relax = _np.array([[0, 45, 46]], _np.int64)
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
        return__1 = (-1, 0.0, 1.0)
        d, d_target, d_tau = return__1
        d0 = x[d] if d >= 0 else 0.0
        d_ts, d_value = (-np.inf, d0)
        if seg == 0 or not smooth[seg]:
            system_degroote_rhs(t, t_lo, x, p, inp, k[0])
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
            system_degroote_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                system_degroote_rhs(ts, t_lo, xs, p, inp, k[s])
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
        h__22 = p__19[PENNATION_H]
        along_rigid__22 = l_mt__20 - p__19[SE_SLACK]
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        l_m__22 = where(return__23, sqrt(along_rigid__22 * along_rigid__22 + h__22 * h__22), l_state__22)
        along__22 = sqrt(fmax(l_m__22 * l_m__22 - h__22 * h__22, 0.0))
        return__22 = (l_m__22, along__22 / l_m__22, (l_mt__20 - along__22) / p__19[SE_SLACK])
        l_m__21, cos_a__21, l_t__21 = return__22
        lam__21 = l_m__21 / p__19[L_OPT]
        value__25 = p__19[PASSIVE_SCALE]
        strain_at_one__26 = p__19[PASSIVE_STRAIN]
        offset__26 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__26)
        return__26 = (exp(PASSIVE_SHAPE * (lam__21 - 1.0) / strain_at_one__26) - offset__26) / (exp(PASSIVE_SHAPE) - offset__26)
        return__24 = value__25 * return__26
        f_pe__21 = return__24
        v_n__21 = 0.0 * cos_a__21 / (p__19[V_MAX] * p__19[L_OPT])
        value__27 = x__20[0]
        width_scale__28 = p__19[WIDTH_SCALE]
        x__28 = (lam__21 - 1.0) / width_scale__28 + 1.0
        return__29 = B11 * exp(-0.5 * (x__28 - B21) * (x__28 - B21) / ((B31 + B41 * x__28) * (B31 + B41 * x__28)))
        return__30 = B12 * exp(-0.5 * (x__28 - B22) * (x__28 - B22) / ((B32 + B42 * x__28) * (B32 + B42 * x__28)))
        value__31 = return__29 + return__30
        return__32 = B13 * exp(-0.5 * (x__28 - B23) * (x__28 - B23) / ((B33 + B43 * x__28) * (B33 + B43 * x__28)))
        return__28 = value__31 + return__32
        value__33 = value__27 * return__28
        x__34 = FV_D2 * v_n__21 + FV_D3
        return__34 = FV_D1 * log(x__34 + sqrt(x__34 * x__34 + 1.0)) + FV_D4
        rigid__21 = (value__33 * return__34 + f_pe__21 + p__19[DAMPING] * v_n__21) * cos_a__21
        flag__35 = p__19[RIGID]
        return__35 = flag__35 > 0.5
        k_t__36 = p__19[K_T]
        return__36 = TENDON_C1 * exp(k_t__36 * (l_t__21 - TENDON_C2)) - TENDON_C3
        f_t__21 = where(return__35, rigid__21, return__36)
        return__21 = (p__19[F_MAX] * f_t__21, p__19[F_MAX] * f_pe__21, p__19[F_MAX] * (f_t__21 / cos_a__21 - f_pe__21))
        return__20 = return__21
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def system_degroote_rhs(t, t_lo, x, p, inp, out):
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
    smoothing__6 = p[SMOOTHING]
    z__6 = 0.5 + 1.5 * a__5
    f__6 = 0.5 * tanh(smoothing__6 * (u - a__5))
    return__6 = ((f__6 + 0.5) / (tau_act__6 * z__6) + (0.5 - f__6) * z__6 / tau_deact__6) * (u - a__5)
    rate__5 = return__6
    flag__7 = p[MAXIMAL]
    return__7 = flag__7 > 0.5
    value__8 = where(return__7, 0.0, rate__5)
    h__10 = p[PENNATION_H]
    along_rigid__10 = l_mt - p[SE_SLACK]
    flag__11 = p[RIGID]
    return__11 = flag__11 > 0.5
    l_m__10 = where(return__11, sqrt(along_rigid__10 * along_rigid__10 + h__10 * h__10), l_m__5)
    along__10 = sqrt(fmax(l_m__10 * l_m__10 - h__10 * h__10, 0.0))
    return__10 = (l_m__10, along__10 / l_m__10, (l_mt - along__10) / p[SE_SLACK])
    l_m__9, cos_a__9, l_t__9 = return__10
    lam__9 = l_m__9 / p[L_OPT]
    k_t__12 = p[K_T]
    return__12 = TENDON_C1 * exp(k_t__12 * (l_t__9 - TENDON_C2)) - TENDON_C3
    value__13 = return__12 / cos_a__9
    value__15 = p[PASSIVE_SCALE]
    strain_at_one__16 = p[PASSIVE_STRAIN]
    offset__16 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__16)
    return__16 = (exp(PASSIVE_SHAPE * (lam__9 - 1.0) / strain_at_one__16) - offset__16) / (exp(PASSIVE_SHAPE) - offset__16)
    return__14 = value__15 * return__16
    value__17 = value__13 - return__14
    width_scale__18 = p[WIDTH_SCALE]
    x__18 = (lam__9 - 1.0) / width_scale__18 + 1.0
    return__19 = B11 * exp(-0.5 * (x__18 - B21) * (x__18 - B21) / ((B31 + B41 * x__18) * (B31 + B41 * x__18)))
    return__20 = B12 * exp(-0.5 * (x__18 - B22) * (x__18 - B22) / ((B32 + B42 * x__18) * (B32 + B42 * x__18)))
    value__21 = return__19 + return__20
    return__22 = B13 * exp(-0.5 * (x__18 - B23) * (x__18 - B23) / ((B33 + B43 * x__18) * (B33 + B43 * x__18)))
    return__18 = value__21 + return__22
    f_v__9 = value__17 / (a__5 * return__18)
    y__23 = fmin(fmax((f_v__9 - FV_D4) / FV_D1, -FV_INVERSE_LIMIT), FV_INVERSE_LIMIT)
    return__23 = (0.5 * (exp(y__23) - exp(-y__23)) - FV_D3) / FV_D2
    v__9 = return__23 * p[V_MAX] * p[L_OPT]
    flag__24 = p[RIGID]
    return__24 = flag__24 > 0.5
    return__9 = where(return__24, v_mt * cos_a__9, v__9)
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
        end = dopri5_finish_degroote2016_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_degroote2016_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            system_degroote_rhs(t, t_lo, x, p, inp, k[0])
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
            system_degroote_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                system_degroote_rhs(ts, t_lo, xs, p, inp, k[s])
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
        h__22 = p__19[PENNATION_H]
        along_rigid__22 = l_mt__20 - p__19[SE_SLACK]
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        l_m__22 = where(return__23, sqrt(along_rigid__22 * along_rigid__22 + h__22 * h__22), l_state__22)
        along__22 = sqrt(fmax(l_m__22 * l_m__22 - h__22 * h__22, 0.0))
        return__22 = (l_m__22, along__22 / l_m__22, (l_mt__20 - along__22) / p__19[SE_SLACK])
        l_m__21, cos_a__21, l_t__21 = return__22
        lam__21 = l_m__21 / p__19[L_OPT]
        value__25 = p__19[PASSIVE_SCALE]
        strain_at_one__26 = p__19[PASSIVE_STRAIN]
        offset__26 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__26)
        return__26 = (exp(PASSIVE_SHAPE * (lam__21 - 1.0) / strain_at_one__26) - offset__26) / (exp(PASSIVE_SHAPE) - offset__26)
        return__24 = value__25 * return__26
        f_pe__21 = return__24
        v_n__21 = 0.0 * cos_a__21 / (p__19[V_MAX] * p__19[L_OPT])
        value__27 = x__20[0]
        width_scale__28 = p__19[WIDTH_SCALE]
        x__28 = (lam__21 - 1.0) / width_scale__28 + 1.0
        return__29 = B11 * exp(-0.5 * (x__28 - B21) * (x__28 - B21) / ((B31 + B41 * x__28) * (B31 + B41 * x__28)))
        return__30 = B12 * exp(-0.5 * (x__28 - B22) * (x__28 - B22) / ((B32 + B42 * x__28) * (B32 + B42 * x__28)))
        value__31 = return__29 + return__30
        return__32 = B13 * exp(-0.5 * (x__28 - B23) * (x__28 - B23) / ((B33 + B43 * x__28) * (B33 + B43 * x__28)))
        return__28 = value__31 + return__32
        value__33 = value__27 * return__28
        x__34 = FV_D2 * v_n__21 + FV_D3
        return__34 = FV_D1 * log(x__34 + sqrt(x__34 * x__34 + 1.0)) + FV_D4
        rigid__21 = (value__33 * return__34 + f_pe__21 + p__19[DAMPING] * v_n__21) * cos_a__21
        flag__35 = p__19[RIGID]
        return__35 = flag__35 > 0.5
        k_t__36 = p__19[K_T]
        return__36 = TENDON_C1 * exp(k_t__36 * (l_t__21 - TENDON_C2)) - TENDON_C3
        f_t__21 = where(return__35, rigid__21, return__36)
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
    system_degroote_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_degroote2016_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
            segment_system_degroote_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_degroote_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                segment_system_degroote_rhs(ts, t_lo, xs, p, inp, k[s])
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
        h__22 = p__19[PENNATION_H]
        along_rigid__22 = l_mt__20 - p__19[SE_SLACK]
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        l_m__22 = where(return__23, sqrt(along_rigid__22 * along_rigid__22 + h__22 * h__22), l_state__22)
        along__22 = sqrt(fmax(l_m__22 * l_m__22 - h__22 * h__22, 0.0))
        return__22 = (l_m__22, along__22 / l_m__22, (l_mt__20 - along__22) / p__19[SE_SLACK])
        l_m__21, cos_a__21, l_t__21 = return__22
        lam__21 = l_m__21 / p__19[L_OPT]
        value__25 = p__19[PASSIVE_SCALE]
        strain_at_one__26 = p__19[PASSIVE_STRAIN]
        offset__26 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__26)
        return__26 = (exp(PASSIVE_SHAPE * (lam__21 - 1.0) / strain_at_one__26) - offset__26) / (exp(PASSIVE_SHAPE) - offset__26)
        return__24 = value__25 * return__26
        f_pe__21 = return__24
        v_n__21 = 0.0 * cos_a__21 / (p__19[V_MAX] * p__19[L_OPT])
        value__27 = x__20[0]
        width_scale__28 = p__19[WIDTH_SCALE]
        x__28 = (lam__21 - 1.0) / width_scale__28 + 1.0
        return__29 = B11 * exp(-0.5 * (x__28 - B21) * (x__28 - B21) / ((B31 + B41 * x__28) * (B31 + B41 * x__28)))
        return__30 = B12 * exp(-0.5 * (x__28 - B22) * (x__28 - B22) / ((B32 + B42 * x__28) * (B32 + B42 * x__28)))
        value__31 = return__29 + return__30
        return__32 = B13 * exp(-0.5 * (x__28 - B23) * (x__28 - B23) / ((B33 + B43 * x__28) * (B33 + B43 * x__28)))
        return__28 = value__31 + return__32
        value__33 = value__27 * return__28
        x__34 = FV_D2 * v_n__21 + FV_D3
        return__34 = FV_D1 * log(x__34 + sqrt(x__34 * x__34 + 1.0)) + FV_D4
        rigid__21 = (value__33 * return__34 + f_pe__21 + p__19[DAMPING] * v_n__21) * cos_a__21
        flag__35 = p__19[RIGID]
        return__35 = flag__35 > 0.5
        k_t__36 = p__19[K_T]
        return__36 = TENDON_C1 * exp(k_t__36 * (l_t__21 - TENDON_C2)) - TENDON_C3
        f_t__21 = where(return__35, rigid__21, return__36)
        return__21 = (p__19[F_MAX] * f_t__21, p__19[F_MAX] * f_pe__21, p__19[F_MAX] * (f_t__21 / cos_a__21 - f_pe__21))
        return__20 = return__21
        f__19 = return__20
        forces__17[i__19, 0], forces__17[i__19, 1], forces__17[i__19, 2] = (f__19[0], f__19[1], f__19[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def segment_system_degroote_rhs(t, t_lo, x, p, inp, out):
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
    smoothing__5 = p[SMOOTHING]
    z__5 = 0.5 + 1.5 * a__4
    f__5 = 0.5 * tanh(smoothing__5 * (u - a__4))
    return__5 = ((f__5 + 0.5) / (tau_act__5 * z__5) + (0.5 - f__5) * z__5 / tau_deact__5) * (u - a__4)
    rate__4 = return__5
    flag__6 = p[MAXIMAL]
    return__6 = flag__6 > 0.5
    value__7 = where(return__6, 0.0, rate__4)
    h__9 = p[PENNATION_H]
    along_rigid__9 = l_mt - p[SE_SLACK]
    flag__10 = p[RIGID]
    return__10 = flag__10 > 0.5
    l_m__9 = where(return__10, sqrt(along_rigid__9 * along_rigid__9 + h__9 * h__9), l_m__4)
    along__9 = sqrt(fmax(l_m__9 * l_m__9 - h__9 * h__9, 0.0))
    return__9 = (l_m__9, along__9 / l_m__9, (l_mt - along__9) / p[SE_SLACK])
    l_m__8, cos_a__8, l_t__8 = return__9
    lam__8 = l_m__8 / p[L_OPT]
    k_t__11 = p[K_T]
    return__11 = TENDON_C1 * exp(k_t__11 * (l_t__8 - TENDON_C2)) - TENDON_C3
    value__12 = return__11 / cos_a__8
    value__14 = p[PASSIVE_SCALE]
    strain_at_one__15 = p[PASSIVE_STRAIN]
    offset__15 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__15)
    return__15 = (exp(PASSIVE_SHAPE * (lam__8 - 1.0) / strain_at_one__15) - offset__15) / (exp(PASSIVE_SHAPE) - offset__15)
    return__13 = value__14 * return__15
    value__16 = value__12 - return__13
    width_scale__17 = p[WIDTH_SCALE]
    x__17 = (lam__8 - 1.0) / width_scale__17 + 1.0
    return__18 = B11 * exp(-0.5 * (x__17 - B21) * (x__17 - B21) / ((B31 + B41 * x__17) * (B31 + B41 * x__17)))
    return__19 = B12 * exp(-0.5 * (x__17 - B22) * (x__17 - B22) / ((B32 + B42 * x__17) * (B32 + B42 * x__17)))
    value__20 = return__18 + return__19
    return__21 = B13 * exp(-0.5 * (x__17 - B23) * (x__17 - B23) / ((B33 + B43 * x__17) * (B33 + B43 * x__17)))
    return__17 = value__20 + return__21
    f_v__8 = value__16 / (a__4 * return__17)
    y__22 = fmin(fmax((f_v__8 - FV_D4) / FV_D1, -FV_INVERSE_LIMIT), FV_INVERSE_LIMIT)
    return__22 = (0.5 * (exp(y__22) - exp(-y__22)) - FV_D3) / FV_D2
    v__8 = return__22 * p[V_MAX] * p[L_OPT]
    flag__23 = p[RIGID]
    return__23 = flag__23 > 0.5
    return__8 = where(return__23, v_mt * cos_a__8, v__8)
    return__4 = (value__7, return__8)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__24 = x[n_muscle - 1]
    f_max__24, toe_strain__24, toe_force__24, stiffness__24, shape__24, exp_shape__24 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__27 = p[PENNATION_H]
    s__27 = height__27 / l_m__24
    return__27 = sqrt(fmax(1.0 - s__27 * s__27, MIN_COSINE * MIN_COSINE))
    return__26 = return__27
    return__25 = (l_mt - l_m__24 * return__26 - p[SE_SLACK]) / p[SE_SLACK]
    eps__24 = return__25
    toe__28 = toe_force__24 / (exp_shape__24 - 1.0) * (exp(shape__24 * fmin(eps__24, toe_strain__24) / toe_strain__24) - 1.0)
    linear__28 = toe_force__24 + stiffness__24 * (eps__24 - toe_strain__24)
    return__28 = where(eps__24 <= 0.0, 0.0, where(eps__24 < toe_strain__24, toe__28, linear__28))
    return__24 = f_max__24 * return__28
    f_se = return__24
    out[n_muscle] = omega
    moment_arm__29 = p[MOMENT_ARM]
    inertia__29 = seg[0]
    gravity_moment__29 = seg[1]
    hang_angle__29 = seg[2]
    return__29 = (-moment_arm__29 * f_se + gravity_moment__29 * sin(hang_angle__29 - angle)) / inertia__29
    out[n_muscle + 1] = return__29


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
        end = dopri5_finish_degroote2016_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


@_register_jitable
def dopri5_finish_degroote2016_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            segment_system_degroote_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_degroote_rhs(t + h0__2, t_lo, x1__2, p, inp, f1__2)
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
                segment_system_degroote_rhs(ts, t_lo, xs, p, inp, k[s])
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
        h__22 = p__19[PENNATION_H]
        along_rigid__22 = l_mt__20 - p__19[SE_SLACK]
        flag__23 = p__19[RIGID]
        return__23 = flag__23 > 0.5
        l_m__22 = where(return__23, sqrt(along_rigid__22 * along_rigid__22 + h__22 * h__22), l_state__22)
        along__22 = sqrt(fmax(l_m__22 * l_m__22 - h__22 * h__22, 0.0))
        return__22 = (l_m__22, along__22 / l_m__22, (l_mt__20 - along__22) / p__19[SE_SLACK])
        l_m__21, cos_a__21, l_t__21 = return__22
        lam__21 = l_m__21 / p__19[L_OPT]
        value__25 = p__19[PASSIVE_SCALE]
        strain_at_one__26 = p__19[PASSIVE_STRAIN]
        offset__26 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__26)
        return__26 = (exp(PASSIVE_SHAPE * (lam__21 - 1.0) / strain_at_one__26) - offset__26) / (exp(PASSIVE_SHAPE) - offset__26)
        return__24 = value__25 * return__26
        f_pe__21 = return__24
        v_n__21 = 0.0 * cos_a__21 / (p__19[V_MAX] * p__19[L_OPT])
        value__27 = x__20[0]
        width_scale__28 = p__19[WIDTH_SCALE]
        x__28 = (lam__21 - 1.0) / width_scale__28 + 1.0
        return__29 = B11 * exp(-0.5 * (x__28 - B21) * (x__28 - B21) / ((B31 + B41 * x__28) * (B31 + B41 * x__28)))
        return__30 = B12 * exp(-0.5 * (x__28 - B22) * (x__28 - B22) / ((B32 + B42 * x__28) * (B32 + B42 * x__28)))
        value__31 = return__29 + return__30
        return__32 = B13 * exp(-0.5 * (x__28 - B23) * (x__28 - B23) / ((B33 + B43 * x__28) * (B33 + B43 * x__28)))
        return__28 = value__31 + return__32
        value__33 = value__27 * return__28
        x__34 = FV_D2 * v_n__21 + FV_D3
        return__34 = FV_D1 * log(x__34 + sqrt(x__34 * x__34 + 1.0)) + FV_D4
        rigid__21 = (value__33 * return__34 + f_pe__21 + p__19[DAMPING] * v_n__21) * cos_a__21
        flag__35 = p__19[RIGID]
        return__35 = flag__35 > 0.5
        k_t__36 = p__19[K_T]
        return__36 = TENDON_C1 * exp(k_t__36 * (l_t__21 - TENDON_C2)) - TENDON_C3
        f_t__21 = where(return__35, rigid__21, return__36)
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
    segment_system_degroote_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_degroote2016_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        h__4 = p__1[PENNATION_H]
        along_rigid__4 = l_mt__2 - p__1[SE_SLACK]
        flag__5 = p__1[RIGID]
        return__5 = flag__5 > 0.5
        l_m__4 = where(return__5, sqrt(along_rigid__4 * along_rigid__4 + h__4 * h__4), l_state__4)
        along__4 = sqrt(fmax(l_m__4 * l_m__4 - h__4 * h__4, 0.0))
        return__4 = (l_m__4, along__4 / l_m__4, (l_mt__2 - along__4) / p__1[SE_SLACK])
        l_m__3, cos_a__3, l_t__3 = return__4
        lam__3 = l_m__3 / p__1[L_OPT]
        value__7 = p__1[PASSIVE_SCALE]
        strain_at_one__8 = p__1[PASSIVE_STRAIN]
        offset__8 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__8)
        return__8 = (exp(PASSIVE_SHAPE * (lam__3 - 1.0) / strain_at_one__8) - offset__8) / (exp(PASSIVE_SHAPE) - offset__8)
        return__6 = value__7 * return__8
        f_pe__3 = return__6
        v_n__3 = 0.0 * cos_a__3 / (p__1[V_MAX] * p__1[L_OPT])
        value__9 = x__2[0]
        width_scale__10 = p__1[WIDTH_SCALE]
        x__10 = (lam__3 - 1.0) / width_scale__10 + 1.0
        return__11 = B11 * exp(-0.5 * (x__10 - B21) * (x__10 - B21) / ((B31 + B41 * x__10) * (B31 + B41 * x__10)))
        return__12 = B12 * exp(-0.5 * (x__10 - B22) * (x__10 - B22) / ((B32 + B42 * x__10) * (B32 + B42 * x__10)))
        value__13 = return__11 + return__12
        return__14 = B13 * exp(-0.5 * (x__10 - B23) * (x__10 - B23) / ((B33 + B43 * x__10) * (B33 + B43 * x__10)))
        return__10 = value__13 + return__14
        value__15 = value__9 * return__10
        x__16 = FV_D2 * v_n__3 + FV_D3
        return__16 = FV_D1 * log(x__16 + sqrt(x__16 * x__16 + 1.0)) + FV_D4
        rigid__3 = (value__15 * return__16 + f_pe__3 + p__1[DAMPING] * v_n__3) * cos_a__3
        flag__17 = p__1[RIGID]
        return__17 = flag__17 > 0.5
        k_t__18 = p__1[K_T]
        return__18 = TENDON_C1 * exp(k_t__18 * (l_t__3 - TENDON_C2)) - TENDON_C3
        f_t__3 = where(return__17, rigid__3, return__18)
        return__3 = (p__1[F_MAX] * f_t__3, p__1[F_MAX] * f_pe__3, p__1[F_MAX] * (f_t__3 / cos_a__3 - f_pe__3))
        return__2 = return__3
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def velocity_forces_table(x_out, p, l_mt, v_mt):
    out = empty((x_out.shape[0], 3))
    for i in range(x_out.shape[0]):
        x__1 = x_out[i]
        l_mt__1 = l_mt[i]
        v_mt__1 = v_mt[i]
        l_state__2 = x__1[1]
        h__2 = p[PENNATION_H]
        along_rigid__2 = l_mt__1 - p[SE_SLACK]
        flag__3 = p[RIGID]
        return__3 = flag__3 > 0.5
        l_m__2 = where(return__3, sqrt(along_rigid__2 * along_rigid__2 + h__2 * h__2), l_state__2)
        along__2 = sqrt(fmax(l_m__2 * l_m__2 - h__2 * h__2, 0.0))
        return__2 = (l_m__2, along__2 / l_m__2, (l_mt__1 - along__2) / p[SE_SLACK])
        l_m__1, cos_a__1, l_t__1 = return__2
        lam__1 = l_m__1 / p[L_OPT]
        value__5 = p[PASSIVE_SCALE]
        strain_at_one__6 = p[PASSIVE_STRAIN]
        offset__6 = exp(PASSIVE_SHAPE * (MIN_NORM_FIBRE_LENGTH - 1.0) / strain_at_one__6)
        return__6 = (exp(PASSIVE_SHAPE * (lam__1 - 1.0) / strain_at_one__6) - offset__6) / (exp(PASSIVE_SHAPE) - offset__6)
        return__4 = value__5 * return__6
        f_pe__1 = return__4
        v_n__1 = v_mt__1 * cos_a__1 / (p[V_MAX] * p[L_OPT])
        value__7 = x__1[0]
        width_scale__8 = p[WIDTH_SCALE]
        x__8 = (lam__1 - 1.0) / width_scale__8 + 1.0
        return__9 = B11 * exp(-0.5 * (x__8 - B21) * (x__8 - B21) / ((B31 + B41 * x__8) * (B31 + B41 * x__8)))
        return__10 = B12 * exp(-0.5 * (x__8 - B22) * (x__8 - B22) / ((B32 + B42 * x__8) * (B32 + B42 * x__8)))
        value__11 = return__9 + return__10
        return__12 = B13 * exp(-0.5 * (x__8 - B23) * (x__8 - B23) / ((B33 + B43 * x__8) * (B33 + B43 * x__8)))
        return__8 = value__11 + return__12
        value__13 = value__7 * return__8
        x__14 = FV_D2 * v_n__1 + FV_D3
        return__14 = FV_D1 * log(x__14 + sqrt(x__14 * x__14 + 1.0)) + FV_D4
        rigid__1 = (value__13 * return__14 + f_pe__1 + p[DAMPING] * v_n__1) * cos_a__1
        flag__15 = p[RIGID]
        return__15 = flag__15 > 0.5
        k_t__16 = p[K_T]
        return__16 = TENDON_C1 * exp(k_t__16 * (l_t__1 - TENDON_C2)) - TENDON_C3
        f_t__1 = where(return__15, rigid__1, return__16)
        return__1 = (p[F_MAX] * f_t__1, p[F_MAX] * f_pe__1, p[F_MAX] * (f_t__1 / cos_a__1 - f_pe__1))
        f = return__1
        out[i, 0], out[i, 1], out[i, 2] = (f[0], f[1], f[2])
    return out
