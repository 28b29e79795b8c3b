# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'hill'.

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
TOO_MANY_STEPS = 3
U_MIN = 7
V_MAX = 3
_A = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0, 0.0, 0.0], [0.075, 0.225, 0.0, 0.0, 0.0, 0.0], [0.9777777777777777, -3.7333333333333334, 3.5555555555555554, 0.0, 0.0, 0.0], [2.9525986892242035, -11.595793324188385, 9.822892851699436, -0.2908093278463649, 0.0, 0.0], [2.8462752525252526, -10.757575757575758, 8.906422717743473, 0.2784090909090909, -0.2735313036020583, 0.0], [0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096]], _np.float64)
_B = _np.array([0.09114583333333333, 0.0, 0.44923629829290207, 0.6510416666666666, -0.322376179245283, 0.13095238095238096, 0.0], _np.float64)
_C = _np.array([0.0, 0.2, 0.3, 0.8, 0.8888888888888888, 1.0, 1.0], _np.float64)
_E = _np.array([-0.0012326388888888888, 0.0, 0.0042527702905061394, -0.03697916666666667, 0.05086379716981132, -0.0419047619047619, 0.025], _np.float64)
_HILL_A = 0
_HILL_L = 1
_P = _np.array([[1.0, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835], [0.0, 0.0, 0.0, 0.0], [0.0, 4.023133379230305, -6.249321565289, 2.675424484351598], [0.0, -3.7324019615885042, 10.068970589843675, -5.685526961588504], [0.0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912], [0.0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455], [0.0, 1.3824689317781436, -3.764937863556287, 2.382468931778144]], _np.float64)
index = 0
n_muscle = 2
relax = _np.array([[0, 21, 22]], _np.int64)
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
            system_hill_rhs(t, t_lo, x, p, inp, k[0])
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
            system_hill_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                system_hill_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_HILL_L]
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
def system_hill_rhs(t, t_lo, x, p, inp, out):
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
    a__5, l_m__5 = (x[_HILL_A], x[_HILL_L])
    u_min__7 = p[U_MIN]
    return__7 = fmax(u, u_min__7)
    tau_rise__8 = p[TAU_ACT]
    tau_fall__8 = p[TAU_DEACT]
    switch_width__8 = p[SWITCH_WIDTH]
    value__9 = return__7 - a__5
    diff__10 = return__7 - a__5
    if switch_width__8 > 0.0:
        return__10 = tau_fall__8 + (tau_rise__8 - tau_fall__8) * 0.5 * (1.0 + tanh(diff__10 / switch_width__8))
    else:
        return__10 = where(diff__10 > 0.0, tau_rise__8, tau_fall__8)
    return__8 = value__9 / return__10
    rate__6 = return__8
    return__6 = where(p[MAXIMAL] > 0.5, 0.0, rate__6)
    height__16 = p[PENNATION_H]
    s__16 = height__16 / l_m__5
    return__16 = sqrt(fmax(1.0 - s__16 * s__16, MIN_COSINE * MIN_COSINE))
    return__15 = return__16
    return__14 = (l_mt - l_m__5 * return__15 - p[SE_SLACK]) / p[SE_SLACK]
    eps__13 = return__14
    value__17 = p[F_MAX]
    toe_strain__18 = p[SE_TOE_STRAIN]
    toe_force__18 = p[SE_TOE_FORCE]
    stiffness__18 = p[SE_STIFFNESS]
    shape__18 = p[SE_SHAPE]
    exp_shape__18 = p[SE_EXP_SHAPE]
    toe__18 = toe_force__18 / (exp_shape__18 - 1.0) * (exp(shape__18 * fmin(eps__13, toe_strain__18) / toe_strain__18) - 1.0)
    linear__18 = toe_force__18 + stiffness__18 * (eps__13 - toe_strain__18)
    return__18 = where(eps__13 <= 0.0, 0.0, where(eps__13 < toe_strain__18, toe__18, linear__18))
    return__13 = value__17 * return__18
    height__20 = p[PENNATION_H]
    s__20 = height__20 / l_m__5
    return__20 = sqrt(fmax(1.0 - s__20 * s__20, MIN_COSINE * MIN_COSINE))
    return__19 = return__20
    value__21 = return__13 / return__19
    l_opt__23 = p[L_OPT]
    f_max__23 = p[F_MAX]
    slack__23 = p[PE_SLACK]
    max_length__23 = p[PE_MAX]
    width__23 = p[PE_WIDTH]
    return__24 = f_max__23 / ipow((max_length__23 - slack__23) * l_opt__23, 2)
    k0__23 = return__24
    d__23 = l_m__5 - slack__23 * l_opt__23
    if width__23 > 0.0:
        w__23 = width__23 * l_opt__23
        ds__23 = 0.5 * (d__23 + sqrt(d__23 * d__23 + w__23 * w__23))
        return__23 = k0__23 * ds__23 * ds__23
    else:
        return__23 = where(d__23 > 0.0, k0__23 * d__23 * d__23, 0.0)
    return__22 = return__23
    return__12 = fmax(value__21 - return__22, 0.0)
    force__11 = return__12 / p[F_MAX]
    value__26 = p[FIXED_OVERLAP] > 0.5
    value__27 = p[FIXED_OVERLAP_VALUE]
    l_opt__28 = p[L_OPT]
    width__28 = p[FL_WIDTH]
    lam__28 = l_m__5 / l_opt__28
    return__28 = where(fabs(lam__28 - 1.0) <= width__28, 1.0 - ipow(lam__28 - 1.0, 2) / ipow(width__28, 2), 0.0)
    return__25 = where(value__26, value__27, return__28)
    a__29 = a__5
    v_max__29 = p[V_MAX]
    curvature__29 = p[HILL_CURVATURE]
    asymptote__29 = p[HILL_ASYMPTOTE]
    slope_factor__29 = p[HILL_SLOPE]
    guarded__29 = p[HILL_GUARD]
    a__29 = fmax(a__29, 1e-12)
    curv_a__29 = curvature__29 * a__29 ** (-ACTIVATION_EXPONENT)
    y_raw__29 = force__11 / a__29
    y__29 = fmin(y_raw__29, return__25 * asymptote__29 * (1.0 - ECCENTRIC_GUARD)) if guarded__29 != 0.0 else y_raw__29
    vc__29 = v_max__29 * curvature__29 * (y__29 - return__25) / (y__29 + curv_a__29)
    safe_iso__29 = where(return__25 > 0.0, return__25, 1.0)
    ce__29 = v_max__29 * curvature__29 * ipow(safe_iso__29, 2) * ipow(asymptote__29 - 1.0, 2) / (slope_factor__29 * (safe_iso__29 + curv_a__29))
    gap__29 = safe_iso__29 * asymptote__29 - y__29
    ecc__29 = ce__29 * (1.0 / where(gap__29 != 0.0, gap__29, 1e-300) - 1.0 / (safe_iso__29 * (asymptote__29 - 1.0)))
    v__29 = where(vc__29 < 0.0, vc__29, where(y__29 == return__25, 0.0, ecc__29))
    return__29 = where(return__25 > 0.0, v__29, 0.0)
    v__11 = return__29
    return__11 = v__11 * p[L_OPT]
    return__5 = (return__6, return__11)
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
        st, t, x = dopri5_finish_hill_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], (l_mt[i], forces[i]))
        status[i] = st
        t_fail[i] = t
    return (x_out, status, t_fail, stats)


@_register_jitable
def dopri5_finish_hill_prescribed(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            system_hill_rhs(t, t_lo, x, p, inp, k[0])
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
            system_hill_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                system_hill_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_HILL_L]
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
    system_hill_rhs(t, t, x, p, inp, out)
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
        st, t, x = dopri5_finish_hill_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, x_out[i], stats[i], (l_mt[i], forces[i]))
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
            segment_system_hill_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_hill_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                segment_system_hill_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_HILL_L]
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
def segment_system_hill_rhs(t, t_lo, x, p, inp, out):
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
    a__4, l_m__4 = (x[_HILL_A], x[_HILL_L])
    u_min__6 = p[U_MIN]
    return__6 = fmax(u, u_min__6)
    tau_rise__7 = p[TAU_ACT]
    tau_fall__7 = p[TAU_DEACT]
    switch_width__7 = p[SWITCH_WIDTH]
    value__8 = return__6 - a__4
    diff__9 = return__6 - a__4
    if switch_width__7 > 0.0:
        return__9 = tau_fall__7 + (tau_rise__7 - tau_fall__7) * 0.5 * (1.0 + tanh(diff__9 / switch_width__7))
    else:
        return__9 = where(diff__9 > 0.0, tau_rise__7, tau_fall__7)
    return__7 = value__8 / return__9
    rate__5 = return__7
    return__5 = where(p[MAXIMAL] > 0.5, 0.0, rate__5)
    height__15 = p[PENNATION_H]
    s__15 = height__15 / l_m__4
    return__15 = sqrt(fmax(1.0 - s__15 * s__15, MIN_COSINE * MIN_COSINE))
    return__14 = return__15
    return__13 = (l_mt - l_m__4 * return__14 - p[SE_SLACK]) / p[SE_SLACK]
    eps__12 = return__13
    value__16 = p[F_MAX]
    toe_strain__17 = p[SE_TOE_STRAIN]
    toe_force__17 = p[SE_TOE_FORCE]
    stiffness__17 = p[SE_STIFFNESS]
    shape__17 = p[SE_SHAPE]
    exp_shape__17 = p[SE_EXP_SHAPE]
    toe__17 = toe_force__17 / (exp_shape__17 - 1.0) * (exp(shape__17 * fmin(eps__12, toe_strain__17) / toe_strain__17) - 1.0)
    linear__17 = toe_force__17 + stiffness__17 * (eps__12 - toe_strain__17)
    return__17 = where(eps__12 <= 0.0, 0.0, where(eps__12 < toe_strain__17, toe__17, linear__17))
    return__12 = value__16 * return__17
    height__19 = p[PENNATION_H]
    s__19 = height__19 / l_m__4
    return__19 = sqrt(fmax(1.0 - s__19 * s__19, MIN_COSINE * MIN_COSINE))
    return__18 = return__19
    value__20 = return__12 / return__18
    l_opt__22 = p[L_OPT]
    f_max__22 = p[F_MAX]
    slack__22 = p[PE_SLACK]
    max_length__22 = p[PE_MAX]
    width__22 = p[PE_WIDTH]
    return__23 = f_max__22 / ipow((max_length__22 - slack__22) * l_opt__22, 2)
    k0__22 = return__23
    d__22 = l_m__4 - slack__22 * l_opt__22
    if width__22 > 0.0:
        w__22 = width__22 * l_opt__22
        ds__22 = 0.5 * (d__22 + sqrt(d__22 * d__22 + w__22 * w__22))
        return__22 = k0__22 * ds__22 * ds__22
    else:
        return__22 = where(d__22 > 0.0, k0__22 * d__22 * d__22, 0.0)
    return__21 = return__22
    return__11 = fmax(value__20 - return__21, 0.0)
    force__10 = return__11 / p[F_MAX]
    value__25 = p[FIXED_OVERLAP] > 0.5
    value__26 = p[FIXED_OVERLAP_VALUE]
    l_opt__27 = p[L_OPT]
    width__27 = p[FL_WIDTH]
    lam__27 = l_m__4 / l_opt__27
    return__27 = where(fabs(lam__27 - 1.0) <= width__27, 1.0 - ipow(lam__27 - 1.0, 2) / ipow(width__27, 2), 0.0)
    return__24 = where(value__25, value__26, return__27)
    a__28 = a__4
    v_max__28 = p[V_MAX]
    curvature__28 = p[HILL_CURVATURE]
    asymptote__28 = p[HILL_ASYMPTOTE]
    slope_factor__28 = p[HILL_SLOPE]
    guarded__28 = p[HILL_GUARD]
    a__28 = fmax(a__28, 1e-12)
    curv_a__28 = curvature__28 * a__28 ** (-ACTIVATION_EXPONENT)
    y_raw__28 = force__10 / a__28
    y__28 = fmin(y_raw__28, return__24 * asymptote__28 * (1.0 - ECCENTRIC_GUARD)) if guarded__28 != 0.0 else y_raw__28
    vc__28 = v_max__28 * curvature__28 * (y__28 - return__24) / (y__28 + curv_a__28)
    safe_iso__28 = where(return__24 > 0.0, return__24, 1.0)
    ce__28 = v_max__28 * curvature__28 * ipow(safe_iso__28, 2) * ipow(asymptote__28 - 1.0, 2) / (slope_factor__28 * (safe_iso__28 + curv_a__28))
    gap__28 = safe_iso__28 * asymptote__28 - y__28
    ecc__28 = ce__28 * (1.0 / where(gap__28 != 0.0, gap__28, 1e-300) - 1.0 / (safe_iso__28 * (asymptote__28 - 1.0)))
    v__28 = where(vc__28 < 0.0, vc__28, where(y__28 == return__24, 0.0, ecc__28))
    return__28 = where(return__24 > 0.0, v__28, 0.0)
    v__10 = return__28
    return__10 = v__10 * p[L_OPT]
    return__4 = (return__5, return__10)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__29 = x[n_muscle - 1]
    height__32 = p[PENNATION_H]
    s__32 = height__32 / l_m__29
    return__32 = sqrt(fmax(1.0 - s__32 * s__32, MIN_COSINE * MIN_COSINE))
    return__31 = return__32
    return__30 = (l_mt - l_m__29 * return__31 - p[SE_SLACK]) / p[SE_SLACK]
    eps__29 = return__30
    value__33 = p[F_MAX]
    toe_strain__34 = p[SE_TOE_STRAIN]
    toe_force__34 = p[SE_TOE_FORCE]
    stiffness__34 = p[SE_STIFFNESS]
    shape__34 = p[SE_SHAPE]
    exp_shape__34 = p[SE_EXP_SHAPE]
    toe__34 = toe_force__34 / (exp_shape__34 - 1.0) * (exp(shape__34 * fmin(eps__29, toe_strain__34) / toe_strain__34) - 1.0)
    linear__34 = toe_force__34 + stiffness__34 * (eps__29 - toe_strain__34)
    return__34 = where(eps__29 <= 0.0, 0.0, where(eps__29 < toe_strain__34, toe__34, linear__34))
    return__29 = value__33 * return__34
    f_se = return__29
    out[n_muscle] = omega
    moment_arm__35 = p[MOMENT_ARM]
    inertia__35 = seg[0]
    gravity_moment__35 = seg[1]
    hang_angle__35 = seg[2]
    return__35 = (-moment_arm__35 * f_se + gravity_moment__35 * sin(hang_angle__35 - angle)) / inertia__35
    out[n_muscle + 1] = return__35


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
        st, t, x = dopri5_finish_hill_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], (l_mt[i], forces[i]))
        status[i] = st
        t_fail[i] = t
    return (x_out, status, t_fail, stats)


@_register_jitable
def dopri5_finish_hill_segment(x0, t_out, segments, smooth, p, inp, rtol, atol, h_max, max_steps, x_out, stats, out):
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
            segment_system_hill_rhs(t, t_lo, x, p, inp, k[0])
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
            segment_system_hill_rhs(t + h0__8, t_lo, x1__8, p, inp, f1__8)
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
                segment_system_hill_rhs(ts, t_lo, xs, p, inp, k[s])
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
        l_m__27 = x__26[_HILL_L]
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
    segment_system_hill_rhs(t, t, x, p, inp, out)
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
        st, t, x = dopri5_finish_hill_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, x_out[i], stats[i], (l_mt[i], forces[i]))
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
        l_m__3 = x__2[_HILL_L]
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
