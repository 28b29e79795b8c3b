# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'cafac'.

The equations, the integrator and the stage functions, flattened (`cafaxc.engines.flatten`) at build time;
docs/design.md §8 says how to read them.
"""
import numpy as _np
import numba as _numba
from cafaxc.ops import register_jitable as _register_jitable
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
from cafaxc.ops import tanh
from cafaxc.ops import where
import numba
import numpy as np

SOURCES = {  # SHA-256 (16 hex digits) of each file these kernels were generated from
    'engines/codegen.py': '35f76d23326870ec',
    'engines/dopri.py': 'e0ef296ff108e312',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/kernel_specs.py': 'fe08ce91a1bdd6da',
    'equations/activation.py': '7923c538ddcbc012',
    'equations/elements.py': 'd7f065ff659bb4b2',
    'equations/hill.py': '0362cb9bf0a912f7',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'models/catalog.py': 'caac419be6409e0d',
    'models/stages.py': 'f65d517333d97025',
    'ops.py': 'd2d0613e8d4c8262',
}
BOUND = ()  # names the loader binds (values without a source form)
ACTIVATION_EXPONENT = 0.3
ECCENTRIC_GUARD = 0.001
FIXED_OVERLAP = 26
FIXED_OVERLAP_VALUE = 27
FL_WIDTH = 2
F_MAX = 0
HILL_ASYMPTOTE = 5
HILL_CURVATURE = 4
HILL_GUARD = 30
HILL_SLOPE = 6
L_MT0 = 32
L_OPT = 1
MAXIMAL = 29
MIN_COSINE = 0.1
MOMENT_ARM = 33
NOT_FINITE = 2
OK = 0
PENNATION_H = 34
PE_MAX = 9
PE_SLACK = 8
PE_WIDTH = 35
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
TAU_DEF = 24
TAU_FAC = 23
TOO_MANY_STEPS = 3
U_MIN = 7
V_MAX = 3
_A = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], [0.075, 0.225, 0.0, 0.0, 0.0, 0.0], [0.9777777777777777, -3.7333333333333334, 3.5555555555555554, 0.0, 0.0, 0.0], [2.9525986892242035, -11.595793324188385, 9.822892851699436, -0.2908093278463649, 0.0, 0.0], [2.8462752525252526, -10.757575757575758, 8.906422717743473, 0.2784090909090909, -0.2735313036020583, 0.0], [0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096]], _np.float64)
_B = _np.array([0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096, 0.0], _np.float64)
_C = _np.array([0.0, 0.2, 0.3, 0.8, 0.8888888888888888, 1.0, 1.0], _np.float64)
_CAFAC_C = 0
_CAFAC_L = 2
_CAFAC_R = 1
_E = _np.array([-0.0012326388888888888, 0.0, 0.0042527702905061394, -0.03697916666666667, 0.05086379716981132, -0.0419047619047619, 0.025], _np.float64)
_P = _np.array([[1.0, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835], [0.0, 0.0, 0.0, 0.0], [0.0, 4.023133379230305, -6.249321565289, 2.675424484351598], [0.0, -3.7324019615885042, 10.068970589843675, -5.685526961588504], [0.0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912], [0.0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455], [0.0, 1.3824689317781436, -3.764937863556287, 2.382468931778144]], _np.float64)
index = 0
n_muscle = 3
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
            breaks__2 = inp[0]
            coef__2 = inp[1]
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
                value__6 = p[MAXIMAL] > 0.5
                u_min__7 = p[U_MIN]
                return__7 = fmax(u__1, u_min__7)
                target__5 = where(value__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, p[TAU_ACT], p[TAU_DEACT]))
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
            system_cafac_rhs(t, t_lo, x, p, inp, k[0])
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
            system_cafac_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                return (TOO_MANY_STEPS, t, x_own)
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
                return (STEP_TOO_SMALL, t, x_own)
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
                system_cafac_rhs(ts, t_lo, xs, p, inp, k[s])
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
                        return (NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__23, forces__23 = out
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
        l_m__27 = x__26[_CAFAC_L]
        height__31 = p__25[PENNATION_H]
        s__31 = height__31 / l_m__27
        return__31 = sqrt(fmax(1.0 - s__31 * s__31, MIN_COSINE * MIN_COSINE))
        return__30 = return__31
        return__29 = (l_mt__26 - l_m__27 * return__30 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__28 = return__29
        value__32 = p__25[F_MAX]
        toe_strain__33 = p__25[SE_TOE_STRAIN]
        toe_force__33 = p__25[SE_TOE_FORCE]
        stiffness__33 = p__25[SE_STIFFNESS]
        shape__33 = p__25[SE_SHAPE]
        exp_shape__33 = p__25[SE_EXP_SHAPE]
        toe__33 = toe_force__33 / (exp_shape__33 - 1.0) * (exp(shape__33 * fmin(eps__28, toe_strain__33) / toe_strain__33) - 1.0)
        linear__33 = toe_force__33 + stiffness__33 * (eps__28 - toe_strain__33)
        return__33 = where(eps__28 <= 0.0, 0.0, where(eps__28 < toe_strain__33, toe__33, linear__33))
        return__28 = value__32 * return__33
        l_opt__35 = p__25[L_OPT]
        f_max__35 = p__25[F_MAX]
        slack__35 = p__25[PE_SLACK]
        max_length__35 = p__25[PE_MAX]
        width__35 = p__25[PE_WIDTH]
        return__36 = f_max__35 / ipow((max_length__35 - slack__35) * l_opt__35, 2)
        k0__35 = return__36
        d__35 = l_m__27 - slack__35 * l_opt__35
        if width__35 > 0.0:
            w__35 = width__35 * l_opt__35
            ds__35 = 0.5 * (d__35 + sqrt(d__35 * d__35 + w__35 * w__35))
            return__35 = k0__35 * ds__35 * ds__35
        else:
            return__35 = where(d__35 > 0.0, k0__35 * d__35 * d__35, 0.0)
        return__34 = return__35
        height__41 = p__25[PENNATION_H]
        s__41 = height__41 / l_m__27
        return__41 = sqrt(fmax(1.0 - s__41 * s__41, MIN_COSINE * MIN_COSINE))
        return__40 = return__41
        return__39 = (l_mt__26 - l_m__27 * return__40 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__38 = return__39
        value__42 = p__25[F_MAX]
        toe_strain__43 = p__25[SE_TOE_STRAIN]
        toe_force__43 = p__25[SE_TOE_FORCE]
        stiffness__43 = p__25[SE_STIFFNESS]
        shape__43 = p__25[SE_SHAPE]
        exp_shape__43 = p__25[SE_EXP_SHAPE]
        toe__43 = toe_force__43 / (exp_shape__43 - 1.0) * (exp(shape__43 * fmin(eps__38, toe_strain__43) / toe_strain__43) - 1.0)
        linear__43 = toe_force__43 + stiffness__43 * (eps__38 - toe_strain__43)
        return__43 = where(eps__38 <= 0.0, 0.0, where(eps__38 < toe_strain__43, toe__43, linear__43))
        return__38 = value__42 * return__43
        height__45 = p__25[PENNATION_H]
        s__45 = height__45 / l_m__27
        return__45 = sqrt(fmax(1.0 - s__45 * s__45, MIN_COSINE * MIN_COSINE))
        return__44 = return__45
        value__46 = return__38 / return__44
        l_opt__48 = p__25[L_OPT]
        f_max__48 = p__25[F_MAX]
        slack__48 = p__25[PE_SLACK]
        max_length__48 = p__25[PE_MAX]
        width__48 = p__25[PE_WIDTH]
        return__49 = f_max__48 / ipow((max_length__48 - slack__48) * l_opt__48, 2)
        k0__48 = return__49
        d__48 = l_m__27 - slack__48 * l_opt__48
        if width__48 > 0.0:
            w__48 = width__48 * l_opt__48
            ds__48 = 0.5 * (d__48 + sqrt(d__48 * d__48 + w__48 * w__48))
            return__48 = k0__48 * ds__48 * ds__48
        else:
            return__48 = where(d__48 > 0.0, k0__48 * d__48 * d__48, 0.0)
        return__47 = return__48
        return__37 = fmax(value__46 - return__47, 0.0)
        return__27 = (return__28, return__34, return__37)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return (OK, t, x_own)


@_register_jitable
def system_cafac_rhs(t, t_lo, x, p, inp, out):
    breaks__1 = inp[0]
    coef__1 = inp[1]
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
    breaks__3 = inp[2]
    coef__3 = inp[3]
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
    c__5, r__5, l_m__5 = (x[_CAFAC_C], x[_CAFAC_R], x[_CAFAC_L])
    u_min__7 = p[U_MIN]
    return__7 = fmax(u, u_min__7)
    tau_rise__8 = p[TAU_ACT]
    tau_fall__8 = p[TAU_DEACT]
    switch_width__8 = p[SWITCH_WIDTH]
    value__9 = return__7 - c__5
    diff__10 = return__7 - c__5
    if switch_width__8 > 0.0:
        return__10 = tau_fall__8 + (tau_rise__8 - tau_fall__8) * 0.5 * (1.0 + tanh(diff__10 / switch_width__8))
    else:
        return__10 = where(diff__10 > 0.0, tau_rise__8, tau_fall__8)
    return__8 = value__9 / return__10
    rate__6 = return__8
    return__6 = where(p[MAXIMAL] > 0.5, 0.0, rate__6)
    tau_rise__12 = p[TAU_FAC]
    tau_fall__12 = p[TAU_DEF]
    switch_width__12 = p[SWITCH_WIDTH]
    value__13 = c__5 - r__5
    diff__14 = c__5 - r__5
    if switch_width__12 > 0.0:
        return__14 = tau_fall__12 + (tau_rise__12 - tau_fall__12) * 0.5 * (1.0 + tanh(diff__14 / switch_width__12))
    else:
        return__14 = where(diff__14 > 0.0, tau_rise__12, tau_fall__12)
    return__12 = value__13 / return__14
    return__11 = return__12
    height__20 = p[PENNATION_H]
    s__20 = height__20 / l_m__5
    return__20 = sqrt(fmax(1.0 - s__20 * s__20, MIN_COSINE * MIN_COSINE))
    return__19 = return__20
    return__18 = (l_mt - l_m__5 * return__19 - p[SE_SLACK]) / p[SE_SLACK]
    eps__17 = return__18
    value__21 = p[F_MAX]
    toe_strain__22 = p[SE_TOE_STRAIN]
    toe_force__22 = p[SE_TOE_FORCE]
    stiffness__22 = p[SE_STIFFNESS]
    shape__22 = p[SE_SHAPE]
    exp_shape__22 = p[SE_EXP_SHAPE]
    toe__22 = toe_force__22 / (exp_shape__22 - 1.0) * (exp(shape__22 * fmin(eps__17, toe_strain__22) / toe_strain__22) - 1.0)
    linear__22 = toe_force__22 + stiffness__22 * (eps__17 - toe_strain__22)
    return__22 = where(eps__17 <= 0.0, 0.0, where(eps__17 < toe_strain__22, toe__22, linear__22))
    return__17 = value__21 * return__22
    height__24 = p[PENNATION_H]
    s__24 = height__24 / l_m__5
    return__24 = sqrt(fmax(1.0 - s__24 * s__24, MIN_COSINE * MIN_COSINE))
    return__23 = return__24
    value__25 = return__17 / return__23
    l_opt__27 = p[L_OPT]
    f_max__27 = p[F_MAX]
    slack__27 = p[PE_SLACK]
    max_length__27 = p[PE_MAX]
    width__27 = p[PE_WIDTH]
    return__28 = f_max__27 / ipow((max_length__27 - slack__27) * l_opt__27, 2)
    k0__27 = return__28
    d__27 = l_m__5 - slack__27 * l_opt__27
    if width__27 > 0.0:
        w__27 = width__27 * l_opt__27
        ds__27 = 0.5 * (d__27 + sqrt(d__27 * d__27 + w__27 * w__27))
        return__27 = k0__27 * ds__27 * ds__27
    else:
        return__27 = where(d__27 > 0.0, k0__27 * d__27 * d__27, 0.0)
    return__26 = return__27
    return__16 = fmax(value__25 - return__26, 0.0)
    force__15 = return__16 / p[F_MAX]
    value__30 = p[FIXED_OVERLAP] > 0.5
    value__31 = p[FIXED_OVERLAP_VALUE]
    l_opt__32 = p[L_OPT]
    width__32 = p[FL_WIDTH]
    lam__32 = l_m__5 / l_opt__32
    return__32 = where(fabs(lam__32 - 1.0) <= width__32, 1.0 - ipow(lam__32 - 1.0, 2) / ipow(width__32, 2), 0.0)
    return__29 = where(value__30, value__31, return__32)
    a__33 = r__5
    v_max__33 = p[V_MAX]
    curvature__33 = p[HILL_CURVATURE]
    asymptote__33 = p[HILL_ASYMPTOTE]
    slope_factor__33 = p[HILL_SLOPE]
    guarded__33 = p[HILL_GUARD]
    a__33 = fmax(a__33, 1e-12)
    curv_a__33 = curvature__33 * a__33 ** (-ACTIVATION_EXPONENT)
    y_raw__33 = force__15 / a__33
    y__33 = fmin(y_raw__33, return__29 * asymptote__33 * (1.0 - ECCENTRIC_GUARD)) if guarded__33 != 0.0 else y_raw__33
    vc__33 = v_max__33 * curvature__33 * (y__33 - return__29) / (y__33 + curv_a__33)
    safe_iso__33 = where(return__29 > 0.0, return__29, 1.0)
    ce__33 = v_max__33 * curvature__33 * ipow(safe_iso__33, 2) * ipow(asymptote__33 - 1.0, 2) / (slope_factor__33 * (safe_iso__33 + curv_a__33))
    gap__33 = safe_iso__33 * asymptote__33 - y__33
    ecc__33 = ce__33 * (1.0 / where(gap__33 != 0.0, gap__33, 1e-300) - 1.0 / (safe_iso__33 * (asymptote__33 - 1.0)))
    v__33 = where(vc__33 < 0.0, vc__33, where(y__33 == return__29, 0.0, ecc__33))
    return__33 = where(return__29 > 0.0, v__33, 0.0)
    v__15 = return__33
    return__15 = v__15 * p[L_OPT]
    return__5 = (return__6, return__11, return__15)
    d = return__5
    for i in range(len(d)):
        out[i] = d[i]


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_prescribed(x0s, t_out, segments, smooth, ps, inp, mtu_coefficients, rtol, atol, h_max, max_steps, l_mt, forces):
    m = ps.shape[0]
    x_out = empty((m, t_out.size, x0s.shape[1]))
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        rows = x_out[i]
        for j in range(rows.shape[0]):
            for k in range(rows.shape[1]):
                rows[j, k] = np.nan
        member_inp = (inp[0], inp[1], inp[2], mtu_coefficients[i], inp[4])
        st, t, x = dopri5_finish_cafac_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], (l_mt[i], forces[i]))
        status[i] = st
        t_fail[i] = t
    return (x_out, status, t_fail, stats)


@_register_jitable
def dopri5_finish_cafac_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            breaks__2 = inp[0]
            coef__2 = inp[1]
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
                value__6 = p[MAXIMAL] > 0.5
                u_min__7 = p[U_MIN]
                return__7 = fmax(u__1, u_min__7)
                target__5 = where(value__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, p[TAU_ACT], p[TAU_DEACT]))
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
            system_cafac_rhs(t, t_lo, x, p, inp, k[0])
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
            system_cafac_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                return (TOO_MANY_STEPS, t, x_own)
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
                return (STEP_TOO_SMALL, t, x_own)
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
                system_cafac_rhs(ts, t_lo, xs, p, inp, k[s])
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
                        return (NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__23, forces__23 = out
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
        l_m__27 = x__26[_CAFAC_L]
        height__31 = p__25[PENNATION_H]
        s__31 = height__31 / l_m__27
        return__31 = sqrt(fmax(1.0 - s__31 * s__31, MIN_COSINE * MIN_COSINE))
        return__30 = return__31
        return__29 = (l_mt__26 - l_m__27 * return__30 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__28 = return__29
        value__32 = p__25[F_MAX]
        toe_strain__33 = p__25[SE_TOE_STRAIN]
        toe_force__33 = p__25[SE_TOE_FORCE]
        stiffness__33 = p__25[SE_STIFFNESS]
        shape__33 = p__25[SE_SHAPE]
        exp_shape__33 = p__25[SE_EXP_SHAPE]
        toe__33 = toe_force__33 / (exp_shape__33 - 1.0) * (exp(shape__33 * fmin(eps__28, toe_strain__33) / toe_strain__33) - 1.0)
        linear__33 = toe_force__33 + stiffness__33 * (eps__28 - toe_strain__33)
        return__33 = where(eps__28 <= 0.0, 0.0, where(eps__28 < toe_strain__33, toe__33, linear__33))
        return__28 = value__32 * return__33
        l_opt__35 = p__25[L_OPT]
        f_max__35 = p__25[F_MAX]
        slack__35 = p__25[PE_SLACK]
        max_length__35 = p__25[PE_MAX]
        width__35 = p__25[PE_WIDTH]
        return__36 = f_max__35 / ipow((max_length__35 - slack__35) * l_opt__35, 2)
        k0__35 = return__36
        d__35 = l_m__27 - slack__35 * l_opt__35
        if width__35 > 0.0:
            w__35 = width__35 * l_opt__35
            ds__35 = 0.5 * (d__35 + sqrt(d__35 * d__35 + w__35 * w__35))
            return__35 = k0__35 * ds__35 * ds__35
        else:
            return__35 = where(d__35 > 0.0, k0__35 * d__35 * d__35, 0.0)
        return__34 = return__35
        height__41 = p__25[PENNATION_H]
        s__41 = height__41 / l_m__27
        return__41 = sqrt(fmax(1.0 - s__41 * s__41, MIN_COSINE * MIN_COSINE))
        return__40 = return__41
        return__39 = (l_mt__26 - l_m__27 * return__40 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__38 = return__39
        value__42 = p__25[F_MAX]
        toe_strain__43 = p__25[SE_TOE_STRAIN]
        toe_force__43 = p__25[SE_TOE_FORCE]
        stiffness__43 = p__25[SE_STIFFNESS]
        shape__43 = p__25[SE_SHAPE]
        exp_shape__43 = p__25[SE_EXP_SHAPE]
        toe__43 = toe_force__43 / (exp_shape__43 - 1.0) * (exp(shape__43 * fmin(eps__38, toe_strain__43) / toe_strain__43) - 1.0)
        linear__43 = toe_force__43 + stiffness__43 * (eps__38 - toe_strain__43)
        return__43 = where(eps__38 <= 0.0, 0.0, where(eps__38 < toe_strain__43, toe__43, linear__43))
        return__38 = value__42 * return__43
        height__45 = p__25[PENNATION_H]
        s__45 = height__45 / l_m__27
        return__45 = sqrt(fmax(1.0 - s__45 * s__45, MIN_COSINE * MIN_COSINE))
        return__44 = return__45
        value__46 = return__38 / return__44
        l_opt__48 = p__25[L_OPT]
        f_max__48 = p__25[F_MAX]
        slack__48 = p__25[PE_SLACK]
        max_length__48 = p__25[PE_MAX]
        width__48 = p__25[PE_WIDTH]
        return__49 = f_max__48 / ipow((max_length__48 - slack__48) * l_opt__48, 2)
        k0__48 = return__49
        d__48 = l_m__27 - slack__48 * l_opt__48
        if width__48 > 0.0:
            w__48 = width__48 * l_opt__48
            ds__48 = 0.5 * (d__48 + sqrt(d__48 * d__48 + w__48 * w__48))
            return__48 = k0__48 * ds__48 * ds__48
        else:
            return__48 = where(d__48 > 0.0, k0__48 * d__48 * d__48, 0.0)
        return__47 = return__48
        return__37 = fmax(value__46 - return__47, 0.0)
        return__27 = (return__28, return__34, return__37)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return (OK, t, x_own)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def evaluate_prescribed(t, x, p, inp):
    out = empty(x.size)
    system_cafac_rhs(t, t, x, p, inp, out)
    return out


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_each_prescribed(x0s, t_out, segments, smooth, seg_off, ps, u_breaks, u_coef, u_off, m_breaks, m_coef, m_off, seg_vecs, rtol, atol, h_max, max_steps, l_mt, forces):
    m = ps.shape[0]
    x_out = np.full((m, t_out.size, x0s.shape[1]), np.nan)
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        member_inp = (u_breaks[u_off[i]:u_off[i + 1]], u_coef[u_off[i]:u_off[i + 1]], m_breaks[m_off[i]:m_off[i + 1]], m_coef[m_off[i]:m_off[i + 1]], seg_vecs[i])
        lo, hi = (seg_off[i], seg_off[i + 1])
        st, t, x = dopri5_finish_cafac_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, x_out[i], stats[i], (l_mt[i], forces[i]))
        status[i] = st
        t_fail[i] = t
    return (x_out, status, t_fail, stats)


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
            breaks__2 = inp[0]
            coef__2 = inp[1]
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
                value__6 = p[MAXIMAL] > 0.5
                u_min__7 = p[U_MIN]
                return__7 = fmax(u__1, u_min__7)
                target__5 = where(value__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, p[TAU_ACT], p[TAU_DEACT]))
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
            segment_system_cafac_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_cafac_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                return (TOO_MANY_STEPS, t, x_own)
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
                return (STEP_TOO_SMALL, t, x_own)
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
                segment_system_cafac_rhs(ts, t_lo, xs, p, inp, k[s])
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
                        return (NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__23, forces__23 = out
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
        l_m__27 = x__26[_CAFAC_L]
        height__31 = p__25[PENNATION_H]
        s__31 = height__31 / l_m__27
        return__31 = sqrt(fmax(1.0 - s__31 * s__31, MIN_COSINE * MIN_COSINE))
        return__30 = return__31
        return__29 = (l_mt__26 - l_m__27 * return__30 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__28 = return__29
        value__32 = p__25[F_MAX]
        toe_strain__33 = p__25[SE_TOE_STRAIN]
        toe_force__33 = p__25[SE_TOE_FORCE]
        stiffness__33 = p__25[SE_STIFFNESS]
        shape__33 = p__25[SE_SHAPE]
        exp_shape__33 = p__25[SE_EXP_SHAPE]
        toe__33 = toe_force__33 / (exp_shape__33 - 1.0) * (exp(shape__33 * fmin(eps__28, toe_strain__33) / toe_strain__33) - 1.0)
        linear__33 = toe_force__33 + stiffness__33 * (eps__28 - toe_strain__33)
        return__33 = where(eps__28 <= 0.0, 0.0, where(eps__28 < toe_strain__33, toe__33, linear__33))
        return__28 = value__32 * return__33
        l_opt__35 = p__25[L_OPT]
        f_max__35 = p__25[F_MAX]
        slack__35 = p__25[PE_SLACK]
        max_length__35 = p__25[PE_MAX]
        width__35 = p__25[PE_WIDTH]
        return__36 = f_max__35 / ipow((max_length__35 - slack__35) * l_opt__35, 2)
        k0__35 = return__36
        d__35 = l_m__27 - slack__35 * l_opt__35
        if width__35 > 0.0:
            w__35 = width__35 * l_opt__35
            ds__35 = 0.5 * (d__35 + sqrt(d__35 * d__35 + w__35 * w__35))
            return__35 = k0__35 * ds__35 * ds__35
        else:
            return__35 = where(d__35 > 0.0, k0__35 * d__35 * d__35, 0.0)
        return__34 = return__35
        height__41 = p__25[PENNATION_H]
        s__41 = height__41 / l_m__27
        return__41 = sqrt(fmax(1.0 - s__41 * s__41, MIN_COSINE * MIN_COSINE))
        return__40 = return__41
        return__39 = (l_mt__26 - l_m__27 * return__40 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__38 = return__39
        value__42 = p__25[F_MAX]
        toe_strain__43 = p__25[SE_TOE_STRAIN]
        toe_force__43 = p__25[SE_TOE_FORCE]
        stiffness__43 = p__25[SE_STIFFNESS]
        shape__43 = p__25[SE_SHAPE]
        exp_shape__43 = p__25[SE_EXP_SHAPE]
        toe__43 = toe_force__43 / (exp_shape__43 - 1.0) * (exp(shape__43 * fmin(eps__38, toe_strain__43) / toe_strain__43) - 1.0)
        linear__43 = toe_force__43 + stiffness__43 * (eps__38 - toe_strain__43)
        return__43 = where(eps__38 <= 0.0, 0.0, where(eps__38 < toe_strain__43, toe__43, linear__43))
        return__38 = value__42 * return__43
        height__45 = p__25[PENNATION_H]
        s__45 = height__45 / l_m__27
        return__45 = sqrt(fmax(1.0 - s__45 * s__45, MIN_COSINE * MIN_COSINE))
        return__44 = return__45
        value__46 = return__38 / return__44
        l_opt__48 = p__25[L_OPT]
        f_max__48 = p__25[F_MAX]
        slack__48 = p__25[PE_SLACK]
        max_length__48 = p__25[PE_MAX]
        width__48 = p__25[PE_WIDTH]
        return__49 = f_max__48 / ipow((max_length__48 - slack__48) * l_opt__48, 2)
        k0__48 = return__49
        d__48 = l_m__27 - slack__48 * l_opt__48
        if width__48 > 0.0:
            w__48 = width__48 * l_opt__48
            ds__48 = 0.5 * (d__48 + sqrt(d__48 * d__48 + w__48 * w__48))
            return__48 = k0__48 * ds__48 * ds__48
        else:
            return__48 = where(d__48 > 0.0, k0__48 * d__48 * d__48, 0.0)
        return__47 = return__48
        return__37 = fmax(value__46 - return__47, 0.0)
        return__27 = (return__28, return__34, return__37)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return (OK, t, x_own)


@_register_jitable
def segment_system_cafac_rhs(t, t_lo, x, p, inp, out):
    breaks__1 = inp[0]
    coef__1 = inp[1]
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
    seg = inp[4]
    angle = x[n_muscle]
    omega = x[n_muscle + 1]
    l_mt0__3 = p[L_MT0]
    moment_arm__3 = p[MOMENT_ARM]
    return__3 = l_mt0__3 + moment_arm__3 * angle
    l_mt = return__3
    v_mt = p[MOMENT_ARM] * omega
    c__4, r__4, l_m__4 = (x[_CAFAC_C], x[_CAFAC_R], x[_CAFAC_L])
    u_min__6 = p[U_MIN]
    return__6 = fmax(u, u_min__6)
    tau_rise__7 = p[TAU_ACT]
    tau_fall__7 = p[TAU_DEACT]
    switch_width__7 = p[SWITCH_WIDTH]
    value__8 = return__6 - c__4
    diff__9 = return__6 - c__4
    if switch_width__7 > 0.0:
        return__9 = tau_fall__7 + (tau_rise__7 - tau_fall__7) * 0.5 * (1.0 + tanh(diff__9 / switch_width__7))
    else:
        return__9 = where(diff__9 > 0.0, tau_rise__7, tau_fall__7)
    return__7 = value__8 / return__9
    rate__5 = return__7
    return__5 = where(p[MAXIMAL] > 0.5, 0.0, rate__5)
    tau_rise__11 = p[TAU_FAC]
    tau_fall__11 = p[TAU_DEF]
    switch_width__11 = p[SWITCH_WIDTH]
    value__12 = c__4 - r__4
    diff__13 = c__4 - r__4
    if switch_width__11 > 0.0:
        return__13 = tau_fall__11 + (tau_rise__11 - tau_fall__11) * 0.5 * (1.0 + tanh(diff__13 / switch_width__11))
    else:
        return__13 = where(diff__13 > 0.0, tau_rise__11, tau_fall__11)
    return__11 = value__12 / return__13
    return__10 = return__11
    height__19 = p[PENNATION_H]
    s__19 = height__19 / l_m__4
    return__19 = sqrt(fmax(1.0 - s__19 * s__19, MIN_COSINE * MIN_COSINE))
    return__18 = return__19
    return__17 = (l_mt - l_m__4 * return__18 - p[SE_SLACK]) / p[SE_SLACK]
    eps__16 = return__17
    value__20 = p[F_MAX]
    toe_strain__21 = p[SE_TOE_STRAIN]
    toe_force__21 = p[SE_TOE_FORCE]
    stiffness__21 = p[SE_STIFFNESS]
    shape__21 = p[SE_SHAPE]
    exp_shape__21 = p[SE_EXP_SHAPE]
    toe__21 = toe_force__21 / (exp_shape__21 - 1.0) * (exp(shape__21 * fmin(eps__16, toe_strain__21) / toe_strain__21) - 1.0)
    linear__21 = toe_force__21 + stiffness__21 * (eps__16 - toe_strain__21)
    return__21 = where(eps__16 <= 0.0, 0.0, where(eps__16 < toe_strain__21, toe__21, linear__21))
    return__16 = value__20 * return__21
    height__23 = p[PENNATION_H]
    s__23 = height__23 / l_m__4
    return__23 = sqrt(fmax(1.0 - s__23 * s__23, MIN_COSINE * MIN_COSINE))
    return__22 = return__23
    value__24 = return__16 / return__22
    l_opt__26 = p[L_OPT]
    f_max__26 = p[F_MAX]
    slack__26 = p[PE_SLACK]
    max_length__26 = p[PE_MAX]
    width__26 = p[PE_WIDTH]
    return__27 = f_max__26 / ipow((max_length__26 - slack__26) * l_opt__26, 2)
    k0__26 = return__27
    d__26 = l_m__4 - slack__26 * l_opt__26
    if width__26 > 0.0:
        w__26 = width__26 * l_opt__26
        ds__26 = 0.5 * (d__26 + sqrt(d__26 * d__26 + w__26 * w__26))
        return__26 = k0__26 * ds__26 * ds__26
    else:
        return__26 = where(d__26 > 0.0, k0__26 * d__26 * d__26, 0.0)
    return__25 = return__26
    return__15 = fmax(value__24 - return__25, 0.0)
    force__14 = return__15 / p[F_MAX]
    value__29 = p[FIXED_OVERLAP] > 0.5
    value__30 = p[FIXED_OVERLAP_VALUE]
    l_opt__31 = p[L_OPT]
    width__31 = p[FL_WIDTH]
    lam__31 = l_m__4 / l_opt__31
    return__31 = where(fabs(lam__31 - 1.0) <= width__31, 1.0 - ipow(lam__31 - 1.0, 2) / ipow(width__31, 2), 0.0)
    return__28 = where(value__29, value__30, return__31)
    a__32 = r__4
    v_max__32 = p[V_MAX]
    curvature__32 = p[HILL_CURVATURE]
    asymptote__32 = p[HILL_ASYMPTOTE]
    slope_factor__32 = p[HILL_SLOPE]
    guarded__32 = p[HILL_GUARD]
    a__32 = fmax(a__32, 1e-12)
    curv_a__32 = curvature__32 * a__32 ** (-ACTIVATION_EXPONENT)
    y_raw__32 = force__14 / a__32
    y__32 = fmin(y_raw__32, return__28 * asymptote__32 * (1.0 - ECCENTRIC_GUARD)) if guarded__32 != 0.0 else y_raw__32
    vc__32 = v_max__32 * curvature__32 * (y__32 - return__28) / (y__32 + curv_a__32)
    safe_iso__32 = where(return__28 > 0.0, return__28, 1.0)
    ce__32 = v_max__32 * curvature__32 * ipow(safe_iso__32, 2) * ipow(asymptote__32 - 1.0, 2) / (slope_factor__32 * (safe_iso__32 + curv_a__32))
    gap__32 = safe_iso__32 * asymptote__32 - y__32
    ecc__32 = ce__32 * (1.0 / where(gap__32 != 0.0, gap__32, 1e-300) - 1.0 / (safe_iso__32 * (asymptote__32 - 1.0)))
    v__32 = where(vc__32 < 0.0, vc__32, where(y__32 == return__28, 0.0, ecc__32))
    return__32 = where(return__28 > 0.0, v__32, 0.0)
    v__14 = return__32
    return__14 = v__14 * p[L_OPT]
    return__4 = (return__5, return__10, return__14)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__33 = x[n_muscle - 1]
    height__36 = p[PENNATION_H]
    s__36 = height__36 / l_m__33
    return__36 = sqrt(fmax(1.0 - s__36 * s__36, MIN_COSINE * MIN_COSINE))
    return__35 = return__36
    return__34 = (l_mt - l_m__33 * return__35 - p[SE_SLACK]) / p[SE_SLACK]
    eps__33 = return__34
    value__37 = p[F_MAX]
    toe_strain__38 = p[SE_TOE_STRAIN]
    toe_force__38 = p[SE_TOE_FORCE]
    stiffness__38 = p[SE_STIFFNESS]
    shape__38 = p[SE_SHAPE]
    exp_shape__38 = p[SE_EXP_SHAPE]
    toe__38 = toe_force__38 / (exp_shape__38 - 1.0) * (exp(shape__38 * fmin(eps__33, toe_strain__38) / toe_strain__38) - 1.0)
    linear__38 = toe_force__38 + stiffness__38 * (eps__33 - toe_strain__38)
    return__38 = where(eps__33 <= 0.0, 0.0, where(eps__33 < toe_strain__38, toe__38, linear__38))
    return__33 = value__37 * return__38
    f_se = return__33
    out[n_muscle] = omega
    moment_arm__39 = p[MOMENT_ARM]
    inertia__39 = seg[0]
    gravity_moment__39 = seg[1]
    hang_angle__39 = seg[2]
    return__39 = (-moment_arm__39 * f_se + gravity_moment__39 * sin(hang_angle__39 - angle)) / inertia__39
    out[n_muscle + 1] = return__39


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_segment(x0s, t_out, segments, smooth, ps, inp, mtu_coefficients, rtol, atol, h_max, max_steps, l_mt, forces):
    m = ps.shape[0]
    x_out = empty((m, t_out.size, x0s.shape[1]))
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        rows = x_out[i]
        for j in range(rows.shape[0]):
            for k in range(rows.shape[1]):
                rows[j, k] = np.nan
        member_inp = (inp[0], inp[1], inp[2], mtu_coefficients[i], inp[4])
        st, t, x = dopri5_finish_cafac_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], (l_mt[i], forces[i]))
        status[i] = st
        t_fail[i] = t
    return (x_out, status, t_fail, stats)


@_register_jitable
def dopri5_finish_cafac_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            breaks__2 = inp[0]
            coef__2 = inp[1]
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
                value__6 = p[MAXIMAL] > 0.5
                u_min__7 = p[U_MIN]
                return__7 = fmax(u__1, u_min__7)
                target__5 = where(value__6, a0__5, return__7)
                return__5 = (target__5, where(target__5 > a0__5, p[TAU_ACT], p[TAU_DEACT]))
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
            segment_system_cafac_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_cafac_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                return (TOO_MANY_STEPS, t, x_own)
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
                return (STEP_TOO_SMALL, t, x_own)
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
                segment_system_cafac_rhs(ts, t_lo, xs, p, inp, k[s])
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
                        return (NOT_FINITE, t, x_own)
                    h *= 0.1
                else:
                    h *= max2(0.2, 0.9 * en ** (-0.25))
    l_mt__23, forces__23 = out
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
        l_m__27 = x__26[_CAFAC_L]
        height__31 = p__25[PENNATION_H]
        s__31 = height__31 / l_m__27
        return__31 = sqrt(fmax(1.0 - s__31 * s__31, MIN_COSINE * MIN_COSINE))
        return__30 = return__31
        return__29 = (l_mt__26 - l_m__27 * return__30 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__28 = return__29
        value__32 = p__25[F_MAX]
        toe_strain__33 = p__25[SE_TOE_STRAIN]
        toe_force__33 = p__25[SE_TOE_FORCE]
        stiffness__33 = p__25[SE_STIFFNESS]
        shape__33 = p__25[SE_SHAPE]
        exp_shape__33 = p__25[SE_EXP_SHAPE]
        toe__33 = toe_force__33 / (exp_shape__33 - 1.0) * (exp(shape__33 * fmin(eps__28, toe_strain__33) / toe_strain__33) - 1.0)
        linear__33 = toe_force__33 + stiffness__33 * (eps__28 - toe_strain__33)
        return__33 = where(eps__28 <= 0.0, 0.0, where(eps__28 < toe_strain__33, toe__33, linear__33))
        return__28 = value__32 * return__33
        l_opt__35 = p__25[L_OPT]
        f_max__35 = p__25[F_MAX]
        slack__35 = p__25[PE_SLACK]
        max_length__35 = p__25[PE_MAX]
        width__35 = p__25[PE_WIDTH]
        return__36 = f_max__35 / ipow((max_length__35 - slack__35) * l_opt__35, 2)
        k0__35 = return__36
        d__35 = l_m__27 - slack__35 * l_opt__35
        if width__35 > 0.0:
            w__35 = width__35 * l_opt__35
            ds__35 = 0.5 * (d__35 + sqrt(d__35 * d__35 + w__35 * w__35))
            return__35 = k0__35 * ds__35 * ds__35
        else:
            return__35 = where(d__35 > 0.0, k0__35 * d__35 * d__35, 0.0)
        return__34 = return__35
        height__41 = p__25[PENNATION_H]
        s__41 = height__41 / l_m__27
        return__41 = sqrt(fmax(1.0 - s__41 * s__41, MIN_COSINE * MIN_COSINE))
        return__40 = return__41
        return__39 = (l_mt__26 - l_m__27 * return__40 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__38 = return__39
        value__42 = p__25[F_MAX]
        toe_strain__43 = p__25[SE_TOE_STRAIN]
        toe_force__43 = p__25[SE_TOE_FORCE]
        stiffness__43 = p__25[SE_STIFFNESS]
        shape__43 = p__25[SE_SHAPE]
        exp_shape__43 = p__25[SE_EXP_SHAPE]
        toe__43 = toe_force__43 / (exp_shape__43 - 1.0) * (exp(shape__43 * fmin(eps__38, toe_strain__43) / toe_strain__43) - 1.0)
        linear__43 = toe_force__43 + stiffness__43 * (eps__38 - toe_strain__43)
        return__43 = where(eps__38 <= 0.0, 0.0, where(eps__38 < toe_strain__43, toe__43, linear__43))
        return__38 = value__42 * return__43
        height__45 = p__25[PENNATION_H]
        s__45 = height__45 / l_m__27
        return__45 = sqrt(fmax(1.0 - s__45 * s__45, MIN_COSINE * MIN_COSINE))
        return__44 = return__45
        value__46 = return__38 / return__44
        l_opt__48 = p__25[L_OPT]
        f_max__48 = p__25[F_MAX]
        slack__48 = p__25[PE_SLACK]
        max_length__48 = p__25[PE_MAX]
        width__48 = p__25[PE_WIDTH]
        return__49 = f_max__48 / ipow((max_length__48 - slack__48) * l_opt__48, 2)
        k0__48 = return__49
        d__48 = l_m__27 - slack__48 * l_opt__48
        if width__48 > 0.0:
            w__48 = width__48 * l_opt__48
            ds__48 = 0.5 * (d__48 + sqrt(d__48 * d__48 + w__48 * w__48))
            return__48 = k0__48 * ds__48 * ds__48
        else:
            return__48 = where(d__48 > 0.0, k0__48 * d__48 * d__48, 0.0)
        return__47 = return__48
        return__37 = fmax(value__46 - return__47, 0.0)
        return__27 = (return__28, return__34, return__37)
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return (OK, t, x_own)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def evaluate_segment(t, x, p, inp):
    out = empty(x.size)
    segment_system_cafac_rhs(t, t, x, p, inp, out)
    return out


@_numba.njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def batch_each_segment(x0s, t_out, segments, smooth, seg_off, ps, u_breaks, u_coef, u_off, m_breaks, m_coef, m_off, seg_vecs, rtol, atol, h_max, max_steps, l_mt, forces):
    m = ps.shape[0]
    x_out = np.full((m, t_out.size, x0s.shape[1]), np.nan)
    status = np.zeros(m, np.int64)
    t_fail = np.zeros(m)
    stats = np.zeros((m, 3), np.int64)
    for i in numba.prange(m):
        member_inp = (u_breaks[u_off[i]:u_off[i + 1]], u_coef[u_off[i]:u_off[i + 1]], m_breaks[m_off[i]:m_off[i + 1]], m_coef[m_off[i]:m_off[i + 1]], seg_vecs[i])
        lo, hi = (seg_off[i], seg_off[i + 1])
        st, t, x = dopri5_finish_cafac_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, x_out[i], stats[i], (l_mt[i], forces[i]))
        status[i] = st
        t_fail[i] = t
    return (x_out, status, t_fail, stats)


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def forces_table(x_out, p, l_mt):
    out = empty((x_out.shape[0], 3))
    x_out__1 = x_out
    p__1 = p
    x_out__1, p__1 = (borrowed(x_out__1), borrowed(p__1))
    for i__1 in range(x_out__1.shape[0]):
        x__2 = x_out__1[i__1]
        l_mt__2 = l_mt[i__1]
        l_m__3 = x__2[_CAFAC_L]
        height__7 = p__1[PENNATION_H]
        s__7 = height__7 / l_m__3
        return__7 = sqrt(fmax(1.0 - s__7 * s__7, MIN_COSINE * MIN_COSINE))
        return__6 = return__7
        return__5 = (l_mt__2 - l_m__3 * return__6 - p__1[SE_SLACK]) / p__1[SE_SLACK]
        eps__4 = return__5
        value__8 = p__1[F_MAX]
        toe_strain__9 = p__1[SE_TOE_STRAIN]
        toe_force__9 = p__1[SE_TOE_FORCE]
        stiffness__9 = p__1[SE_STIFFNESS]
        shape__9 = p__1[SE_SHAPE]
        exp_shape__9 = p__1[SE_EXP_SHAPE]
        toe__9 = toe_force__9 / (exp_shape__9 - 1.0) * (exp(shape__9 * fmin(eps__4, toe_strain__9) / toe_strain__9) - 1.0)
        linear__9 = toe_force__9 + stiffness__9 * (eps__4 - toe_strain__9)
        return__9 = where(eps__4 <= 0.0, 0.0, where(eps__4 < toe_strain__9, toe__9, linear__9))
        return__4 = value__8 * return__9
        l_opt__11 = p__1[L_OPT]
        f_max__11 = p__1[F_MAX]
        slack__11 = p__1[PE_SLACK]
        max_length__11 = p__1[PE_MAX]
        width__11 = p__1[PE_WIDTH]
        return__12 = f_max__11 / ipow((max_length__11 - slack__11) * l_opt__11, 2)
        k0__11 = return__12
        d__11 = l_m__3 - slack__11 * l_opt__11
        if width__11 > 0.0:
            w__11 = width__11 * l_opt__11
            ds__11 = 0.5 * (d__11 + sqrt(d__11 * d__11 + w__11 * w__11))
            return__11 = k0__11 * ds__11 * ds__11
        else:
            return__11 = where(d__11 > 0.0, k0__11 * d__11 * d__11, 0.0)
        return__10 = return__11
        height__17 = p__1[PENNATION_H]
        s__17 = height__17 / l_m__3
        return__17 = sqrt(fmax(1.0 - s__17 * s__17, MIN_COSINE * MIN_COSINE))
        return__16 = return__17
        return__15 = (l_mt__2 - l_m__3 * return__16 - p__1[SE_SLACK]) / p__1[SE_SLACK]
        eps__14 = return__15
        value__18 = p__1[F_MAX]
        toe_strain__19 = p__1[SE_TOE_STRAIN]
        toe_force__19 = p__1[SE_TOE_FORCE]
        stiffness__19 = p__1[SE_STIFFNESS]
        shape__19 = p__1[SE_SHAPE]
        exp_shape__19 = p__1[SE_EXP_SHAPE]
        toe__19 = toe_force__19 / (exp_shape__19 - 1.0) * (exp(shape__19 * fmin(eps__14, toe_strain__19) / toe_strain__19) - 1.0)
        linear__19 = toe_force__19 + stiffness__19 * (eps__14 - toe_strain__19)
        return__19 = where(eps__14 <= 0.0, 0.0, where(eps__14 < toe_strain__19, toe__19, linear__19))
        return__14 = value__18 * return__19
        height__21 = p__1[PENNATION_H]
        s__21 = height__21 / l_m__3
        return__21 = sqrt(fmax(1.0 - s__21 * s__21, MIN_COSINE * MIN_COSINE))
        return__20 = return__21
        value__22 = return__14 / return__20
        l_opt__24 = p__1[L_OPT]
        f_max__24 = p__1[F_MAX]
        slack__24 = p__1[PE_SLACK]
        max_length__24 = p__1[PE_MAX]
        width__24 = p__1[PE_WIDTH]
        return__25 = f_max__24 / ipow((max_length__24 - slack__24) * l_opt__24, 2)
        k0__24 = return__25
        d__24 = l_m__3 - slack__24 * l_opt__24
        if width__24 > 0.0:
            w__24 = width__24 * l_opt__24
            ds__24 = 0.5 * (d__24 + sqrt(d__24 * d__24 + w__24 * w__24))
            return__24 = k0__24 * ds__24 * ds__24
        else:
            return__24 = where(d__24 > 0.0, k0__24 * d__24 * d__24, 0.0)
        return__23 = return__24
        return__13 = fmax(value__22 - return__23, 0.0)
        return__3 = (return__4, return__10, return__13)
        return__2 = return__3
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out
