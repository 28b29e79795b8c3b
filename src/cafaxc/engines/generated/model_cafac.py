# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'cafac'.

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
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/hill.py': '7b8dae89ca682e49',
    'equations/pennation.py': '31fead14f3417535',
    'equations/segment.py': '398a76edbdbe882d',
    'models/catalog.py': '09ccf7487811cef6',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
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
ISO_FLOOR = 1e-09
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
POLE_MARGIN = 0.9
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
        a__28 = x__26[_CAFAC_R]
        l_state__28 = x__26[_CAFAC_L]
        along__29, h__29 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__30 = p__25[RIGID_TENDON]
        return__30 = flag__30 > 0.5
        return__29 = where(return__30, sqrt(along__29 * along__29 + h__29 * h__29), l_state__28)
        l_m__28 = return__29
        height__33 = p__25[PENNATION_H]
        s__33 = height__33 / l_m__28
        return__33 = sqrt(fmax(1.0 - s__33 * s__33, MIN_COSINE * MIN_COSINE))
        return__32 = return__33
        cos_a__31 = return__32
        height__36 = p__25[PENNATION_H]
        s__36 = height__36 / l_m__28
        return__36 = sqrt(fmax(1.0 - s__36 * s__36, MIN_COSINE * MIN_COSINE))
        return__35 = return__36
        return__34 = 0.0 * return__35
        v_n__31 = return__34 / p__25[L_OPT]
        flag__38 = p__25[FIXED_OVERLAP]
        return__38 = flag__38 > 0.5
        value__39 = p__25[FIXED_OVERLAP_VALUE]
        l_opt__40 = p__25[L_OPT]
        width__40 = p__25[FL_WIDTH]
        lam__40 = l_m__28 / l_opt__40
        return__40 = where(fabs(lam__40 - 1.0) <= width__40, 1.0 - ipow(lam__40 - 1.0, 2) / ipow(width__40, 2), 0.0)
        return__37 = where(return__38, value__39, return__40)
        a__41 = a__28
        v_max__41 = p__25[V_MAX]
        curvature__41 = p__25[HILL_CURVATURE]
        asymptote__41 = p__25[HILL_ASYMPTOTE]
        slope_factor__41 = p__25[HILL_SLOPE]
        switch_width__41 = p__25[SWITCH_WIDTH]
        a__41 = fmax(a__41, 1e-12)
        f_i__41 = fmax(return__37, ISO_FLOOR)
        curv_a__41 = curvature__41 * a__41 ** (-ACTIVATION_EXPONENT)
        ce__41 = v_max__41 * curvature__41 * ipow(f_i__41, 2) * ipow(asymptote__41 - 1.0, 2) / (slope_factor__41 * (f_i__41 + curv_a__41))
        if switch_width__41 > 0.0:
            v_c__41 = fmin(v_n__31, POLE_MARGIN * v_max__41 * curvature__41)
            v_e__41 = fmax(v_n__31, -POLE_MARGIN * ce__41 / (f_i__41 * (asymptote__41 - 1.0)))
        else:
            v_c__41 = fmin(v_n__31, 0.0)
            v_e__41 = fmax(v_n__31, 0.0)
        conc__41 = (v_max__41 * curvature__41 * f_i__41 + v_c__41 * curv_a__41) / (v_max__41 * curvature__41 - v_c__41)
        ecc__41 = f_i__41 * asymptote__41 - 1.0 / (v_e__41 / ce__41 + 1.0 / (f_i__41 * (asymptote__41 - 1.0)))
        if switch_width__41 > 0.0:
            return__41 = conc__41 + (ecc__41 - conc__41) * 0.5 * (1.0 + tanh(v_n__31 / (switch_width__41 * curvature__41 * v_max__41)))
        else:
            return__41 = where(v_n__31 < 0.0, conc__41, ecc__41)
        y__31 = return__41
        value__42 = p__25[F_MAX]
        x__43 = fmax(a__28, 1e-12) * y__31
        if 0.0 > 0.0:
            return__43 = 0.5 * (x__43 + sqrt(x__43 * x__43 + 0.0 * 0.0))
        else:
            return__43 = fmax(x__43, 0.0)
        f_ce__31 = value__42 * return__43
        l_opt__45 = p__25[L_OPT]
        f_max__45 = p__25[F_MAX]
        slack__45 = p__25[PE_SLACK]
        max_length__45 = p__25[PE_MAX]
        width__45 = p__25[PE_WIDTH]
        return__46 = f_max__45 / ipow((max_length__45 - slack__45) * l_opt__45, 2)
        k0__45 = return__46
        d__45 = l_m__28 - slack__45 * l_opt__45
        if width__45 > 0.0:
            w__45 = width__45 * l_opt__45
            ds__45 = 0.5 * (d__45 + sqrt(d__45 * d__45 + w__45 * w__45))
            return__45 = k0__45 * ds__45 * ds__45
        else:
            return__45 = where(d__45 > 0.0, k0__45 * d__45 * d__45, 0.0)
        return__44 = return__45
        f_pe__31 = return__44
        return__31 = ((f_ce__31 + f_pe__31) * cos_a__31, f_pe__31, f_ce__31)
        f_t__28, f_pe__28, f_ce__28 = return__31
        flag__47 = p__25[RIGID_TENDON]
        return__47 = flag__47 > 0.5
        rigid__28 = return__47
        f_max__48, toe_strain__48, toe_force__48, stiffness__48, shape__48, exp_shape__48 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__51 = p__25[PENNATION_H]
        s__51 = height__51 / l_state__28
        return__51 = sqrt(fmax(1.0 - s__51 * s__51, MIN_COSINE * MIN_COSINE))
        return__50 = return__51
        return__49 = (l_mt__26 - l_state__28 * return__50 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__48 = return__49
        toe__52 = toe_force__48 / (exp_shape__48 - 1.0) * (exp(shape__48 * fmin(eps__48, toe_strain__48) / toe_strain__48) - 1.0)
        linear__52 = toe_force__48 + stiffness__48 * (eps__48 - toe_strain__48)
        return__52 = where(eps__48 <= 0.0, 0.0, where(eps__48 < toe_strain__48, toe__52, linear__52))
        return__48 = f_max__48 * return__52
        value__53 = where(rigid__28, f_t__28, return__48)
        l_opt__55 = p__25[L_OPT]
        f_max__55 = p__25[F_MAX]
        slack__55 = p__25[PE_SLACK]
        max_length__55 = p__25[PE_MAX]
        width__55 = p__25[PE_WIDTH]
        return__56 = f_max__55 / ipow((max_length__55 - slack__55) * l_opt__55, 2)
        k0__55 = return__56
        d__55 = l_state__28 - slack__55 * l_opt__55
        if width__55 > 0.0:
            w__55 = width__55 * l_opt__55
            ds__55 = 0.5 * (d__55 + sqrt(d__55 * d__55 + w__55 * w__55))
            return__55 = k0__55 * ds__55 * ds__55
        else:
            return__55 = where(d__55 > 0.0, k0__55 * d__55 * d__55, 0.0)
        return__54 = return__55
        value__57 = where(rigid__28, f_pe__28, return__54)
        f_max__59, toe_strain__59, toe_force__59, stiffness__59, shape__59, exp_shape__59 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__62 = p__25[PENNATION_H]
        s__62 = height__62 / l_state__28
        return__62 = sqrt(fmax(1.0 - s__62 * s__62, MIN_COSINE * MIN_COSINE))
        return__61 = return__62
        return__60 = (l_mt__26 - l_state__28 * return__61 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__59 = return__60
        toe__63 = toe_force__59 / (exp_shape__59 - 1.0) * (exp(shape__59 * fmin(eps__59, toe_strain__59) / toe_strain__59) - 1.0)
        linear__63 = toe_force__59 + stiffness__59 * (eps__59 - toe_strain__59)
        return__63 = where(eps__59 <= 0.0, 0.0, where(eps__59 < toe_strain__59, toe__63, linear__63))
        return__59 = f_max__59 * return__63
        height__65 = p__25[PENNATION_H]
        s__65 = height__65 / l_state__28
        return__65 = sqrt(fmax(1.0 - s__65 * s__65, MIN_COSINE * MIN_COSINE))
        return__64 = return__65
        value__66 = return__59 / return__64
        l_opt__68 = p__25[L_OPT]
        f_max__68 = p__25[F_MAX]
        slack__68 = p__25[PE_SLACK]
        max_length__68 = p__25[PE_MAX]
        width__68 = p__25[PE_WIDTH]
        return__69 = f_max__68 / ipow((max_length__68 - slack__68) * l_opt__68, 2)
        k0__68 = return__69
        d__68 = l_state__28 - slack__68 * l_opt__68
        if width__68 > 0.0:
            w__68 = width__68 * l_opt__68
            ds__68 = 0.5 * (d__68 + sqrt(d__68 * d__68 + w__68 * w__68))
            return__68 = k0__68 * ds__68 * ds__68
        else:
            return__68 = where(d__68 > 0.0, k0__68 * d__68 * d__68, 0.0)
        return__67 = return__68
        return__58 = fmax(value__66 - return__67, 0.0)
        return__28 = (value__53, value__57, where(rigid__28, f_ce__28, return__58))
        return__27 = return__28
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def system_cafac_rhs(t, t_lo, x, p, inp, out):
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
    c__5, r__5, l_m__5 = (x[_CAFAC_C], x[_CAFAC_R], x[_CAFAC_L])
    u_min__6, tau_act__6, tau_deact__6, width__6, maximal__6 = (p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL])
    return__7 = fmax(u, u_min__6)
    value__9 = return__7 - c__5
    diff__10 = return__7 - c__5
    if width__6 > 0.0:
        return__10 = tau_deact__6 + (tau_act__6 - tau_deact__6) * 0.5 * (1.0 + tanh(diff__10 / width__6))
    else:
        return__10 = where(diff__10 > 0.0, tau_act__6, tau_deact__6)
    return__8 = value__9 / return__10
    rate__6 = return__8
    return__11 = maximal__6 > 0.5
    return__6 = where(return__11, 0.0, rate__6)
    tau_rise__13 = p[TAU_FAC]
    tau_fall__13 = p[TAU_DEF]
    switch_width__13 = p[SWITCH_WIDTH]
    value__14 = c__5 - r__5
    diff__15 = c__5 - r__5
    if switch_width__13 > 0.0:
        return__15 = tau_fall__13 + (tau_rise__13 - tau_fall__13) * 0.5 * (1.0 + tanh(diff__15 / switch_width__13))
    else:
        return__15 = where(diff__15 > 0.0, tau_rise__13, tau_fall__13)
    return__13 = value__14 / return__15
    return__12 = return__13
    along__17, h__17 = (l_mt - p[SE_SLACK], p[PENNATION_H])
    flag__18 = p[RIGID_TENDON]
    return__18 = flag__18 > 0.5
    return__17 = where(return__18, sqrt(along__17 * along__17 + h__17 * h__17), l_m__5)
    l_m__16 = return__17
    flag__19 = p[RIGID_TENDON]
    return__19 = flag__19 > 0.5
    height__22 = p[PENNATION_H]
    s__22 = height__22 / l_m__16
    return__22 = sqrt(fmax(1.0 - s__22 * s__22, MIN_COSINE * MIN_COSINE))
    return__21 = return__22
    return__20 = v_mt * return__21
    f_max__25, toe_strain__25, toe_force__25, stiffness__25, shape__25, exp_shape__25 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__28 = p[PENNATION_H]
    s__28 = height__28 / l_m__5
    return__28 = sqrt(fmax(1.0 - s__28 * s__28, MIN_COSINE * MIN_COSINE))
    return__27 = return__28
    return__26 = (l_mt - l_m__5 * return__27 - p[SE_SLACK]) / p[SE_SLACK]
    eps__25 = return__26
    toe__29 = toe_force__25 / (exp_shape__25 - 1.0) * (exp(shape__25 * fmin(eps__25, toe_strain__25) / toe_strain__25) - 1.0)
    linear__29 = toe_force__25 + stiffness__25 * (eps__25 - toe_strain__25)
    return__29 = where(eps__25 <= 0.0, 0.0, where(eps__25 < toe_strain__25, toe__29, linear__29))
    return__25 = f_max__25 * return__29
    height__31 = p[PENNATION_H]
    s__31 = height__31 / l_m__5
    return__31 = sqrt(fmax(1.0 - s__31 * s__31, MIN_COSINE * MIN_COSINE))
    return__30 = return__31
    value__32 = return__25 / return__30
    l_opt__34 = p[L_OPT]
    f_max__34 = p[F_MAX]
    slack__34 = p[PE_SLACK]
    max_length__34 = p[PE_MAX]
    width__34 = p[PE_WIDTH]
    return__35 = f_max__34 / ipow((max_length__34 - slack__34) * l_opt__34, 2)
    k0__34 = return__35
    d__34 = l_m__5 - slack__34 * l_opt__34
    if width__34 > 0.0:
        w__34 = width__34 * l_opt__34
        ds__34 = 0.5 * (d__34 + sqrt(d__34 * d__34 + w__34 * w__34))
        return__34 = k0__34 * ds__34 * ds__34
    else:
        return__34 = where(d__34 > 0.0, k0__34 * d__34 * d__34, 0.0)
    return__33 = return__34
    return__24 = fmax(value__32 - return__33, 0.0)
    force__36 = return__24 / p[F_MAX]
    v_max__36, guarded__36 = (p[V_MAX], p[HILL_GUARD])
    curvature__36, asymptote__36, slope__36 = (p[HILL_CURVATURE], p[HILL_ASYMPTOTE], p[HILL_SLOPE])
    flag__38 = p[FIXED_OVERLAP]
    return__38 = flag__38 > 0.5
    value__39 = p[FIXED_OVERLAP_VALUE]
    l_opt__40 = p[L_OPT]
    width__40 = p[FL_WIDTH]
    lam__40 = l_m__5 / l_opt__40
    return__40 = where(fabs(lam__40 - 1.0) <= width__40, 1.0 - ipow(lam__40 - 1.0, 2) / ipow(width__40, 2), 0.0)
    return__37 = where(return__38, value__39, return__40)
    a__41 = r__5
    a__41 = fmax(a__41, 1e-12)
    curv_a__41 = curvature__36 * a__41 ** (-ACTIVATION_EXPONENT)
    y_raw__41 = force__36 / a__41
    return__42 = guarded__36 > 0.5
    if return__42:
        y__41 = fmin(y_raw__41, return__37 * asymptote__36 * (1.0 - ECCENTRIC_GUARD))
    else:
        y__41 = y_raw__41
    vc__41 = v_max__36 * curvature__36 * (y__41 - return__37) / (y__41 + curv_a__41)
    safe_iso__41 = where(return__37 > 0.0, return__37, 1.0)
    ce__41 = v_max__36 * curvature__36 * ipow(safe_iso__41, 2) * ipow(asymptote__36 - 1.0, 2) / (slope__36 * (safe_iso__41 + curv_a__41))
    gap__41 = safe_iso__41 * asymptote__36 - y__41
    ecc__41 = ce__41 * (1.0 / where(gap__41 != 0.0, gap__41, 1e-300) - 1.0 / (safe_iso__41 * (asymptote__36 - 1.0)))
    v__41 = where(vc__41 < 0.0, vc__41, where(y__41 == return__37, 0.0, ecc__41))
    return__41 = where(return__37 > 0.0, v__41, 0.0)
    v__36 = return__41
    return__36 = v__36 * p[L_OPT]
    return__23 = return__36
    return__16 = where(return__19, return__20, return__23)
    return__5 = (return__6, return__12, return__16)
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
        end = dopri5_finish_cafac_prescribed(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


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
        a__28 = x__26[_CAFAC_R]
        l_state__28 = x__26[_CAFAC_L]
        along__29, h__29 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__30 = p__25[RIGID_TENDON]
        return__30 = flag__30 > 0.5
        return__29 = where(return__30, sqrt(along__29 * along__29 + h__29 * h__29), l_state__28)
        l_m__28 = return__29
        height__33 = p__25[PENNATION_H]
        s__33 = height__33 / l_m__28
        return__33 = sqrt(fmax(1.0 - s__33 * s__33, MIN_COSINE * MIN_COSINE))
        return__32 = return__33
        cos_a__31 = return__32
        height__36 = p__25[PENNATION_H]
        s__36 = height__36 / l_m__28
        return__36 = sqrt(fmax(1.0 - s__36 * s__36, MIN_COSINE * MIN_COSINE))
        return__35 = return__36
        return__34 = 0.0 * return__35
        v_n__31 = return__34 / p__25[L_OPT]
        flag__38 = p__25[FIXED_OVERLAP]
        return__38 = flag__38 > 0.5
        value__39 = p__25[FIXED_OVERLAP_VALUE]
        l_opt__40 = p__25[L_OPT]
        width__40 = p__25[FL_WIDTH]
        lam__40 = l_m__28 / l_opt__40
        return__40 = where(fabs(lam__40 - 1.0) <= width__40, 1.0 - ipow(lam__40 - 1.0, 2) / ipow(width__40, 2), 0.0)
        return__37 = where(return__38, value__39, return__40)
        a__41 = a__28
        v_max__41 = p__25[V_MAX]
        curvature__41 = p__25[HILL_CURVATURE]
        asymptote__41 = p__25[HILL_ASYMPTOTE]
        slope_factor__41 = p__25[HILL_SLOPE]
        switch_width__41 = p__25[SWITCH_WIDTH]
        a__41 = fmax(a__41, 1e-12)
        f_i__41 = fmax(return__37, ISO_FLOOR)
        curv_a__41 = curvature__41 * a__41 ** (-ACTIVATION_EXPONENT)
        ce__41 = v_max__41 * curvature__41 * ipow(f_i__41, 2) * ipow(asymptote__41 - 1.0, 2) / (slope_factor__41 * (f_i__41 + curv_a__41))
        if switch_width__41 > 0.0:
            v_c__41 = fmin(v_n__31, POLE_MARGIN * v_max__41 * curvature__41)
            v_e__41 = fmax(v_n__31, -POLE_MARGIN * ce__41 / (f_i__41 * (asymptote__41 - 1.0)))
        else:
            v_c__41 = fmin(v_n__31, 0.0)
            v_e__41 = fmax(v_n__31, 0.0)
        conc__41 = (v_max__41 * curvature__41 * f_i__41 + v_c__41 * curv_a__41) / (v_max__41 * curvature__41 - v_c__41)
        ecc__41 = f_i__41 * asymptote__41 - 1.0 / (v_e__41 / ce__41 + 1.0 / (f_i__41 * (asymptote__41 - 1.0)))
        if switch_width__41 > 0.0:
            return__41 = conc__41 + (ecc__41 - conc__41) * 0.5 * (1.0 + tanh(v_n__31 / (switch_width__41 * curvature__41 * v_max__41)))
        else:
            return__41 = where(v_n__31 < 0.0, conc__41, ecc__41)
        y__31 = return__41
        value__42 = p__25[F_MAX]
        x__43 = fmax(a__28, 1e-12) * y__31
        if 0.0 > 0.0:
            return__43 = 0.5 * (x__43 + sqrt(x__43 * x__43 + 0.0 * 0.0))
        else:
            return__43 = fmax(x__43, 0.0)
        f_ce__31 = value__42 * return__43
        l_opt__45 = p__25[L_OPT]
        f_max__45 = p__25[F_MAX]
        slack__45 = p__25[PE_SLACK]
        max_length__45 = p__25[PE_MAX]
        width__45 = p__25[PE_WIDTH]
        return__46 = f_max__45 / ipow((max_length__45 - slack__45) * l_opt__45, 2)
        k0__45 = return__46
        d__45 = l_m__28 - slack__45 * l_opt__45
        if width__45 > 0.0:
            w__45 = width__45 * l_opt__45
            ds__45 = 0.5 * (d__45 + sqrt(d__45 * d__45 + w__45 * w__45))
            return__45 = k0__45 * ds__45 * ds__45
        else:
            return__45 = where(d__45 > 0.0, k0__45 * d__45 * d__45, 0.0)
        return__44 = return__45
        f_pe__31 = return__44
        return__31 = ((f_ce__31 + f_pe__31) * cos_a__31, f_pe__31, f_ce__31)
        f_t__28, f_pe__28, f_ce__28 = return__31
        flag__47 = p__25[RIGID_TENDON]
        return__47 = flag__47 > 0.5
        rigid__28 = return__47
        f_max__48, toe_strain__48, toe_force__48, stiffness__48, shape__48, exp_shape__48 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__51 = p__25[PENNATION_H]
        s__51 = height__51 / l_state__28
        return__51 = sqrt(fmax(1.0 - s__51 * s__51, MIN_COSINE * MIN_COSINE))
        return__50 = return__51
        return__49 = (l_mt__26 - l_state__28 * return__50 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__48 = return__49
        toe__52 = toe_force__48 / (exp_shape__48 - 1.0) * (exp(shape__48 * fmin(eps__48, toe_strain__48) / toe_strain__48) - 1.0)
        linear__52 = toe_force__48 + stiffness__48 * (eps__48 - toe_strain__48)
        return__52 = where(eps__48 <= 0.0, 0.0, where(eps__48 < toe_strain__48, toe__52, linear__52))
        return__48 = f_max__48 * return__52
        value__53 = where(rigid__28, f_t__28, return__48)
        l_opt__55 = p__25[L_OPT]
        f_max__55 = p__25[F_MAX]
        slack__55 = p__25[PE_SLACK]
        max_length__55 = p__25[PE_MAX]
        width__55 = p__25[PE_WIDTH]
        return__56 = f_max__55 / ipow((max_length__55 - slack__55) * l_opt__55, 2)
        k0__55 = return__56
        d__55 = l_state__28 - slack__55 * l_opt__55
        if width__55 > 0.0:
            w__55 = width__55 * l_opt__55
            ds__55 = 0.5 * (d__55 + sqrt(d__55 * d__55 + w__55 * w__55))
            return__55 = k0__55 * ds__55 * ds__55
        else:
            return__55 = where(d__55 > 0.0, k0__55 * d__55 * d__55, 0.0)
        return__54 = return__55
        value__57 = where(rigid__28, f_pe__28, return__54)
        f_max__59, toe_strain__59, toe_force__59, stiffness__59, shape__59, exp_shape__59 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__62 = p__25[PENNATION_H]
        s__62 = height__62 / l_state__28
        return__62 = sqrt(fmax(1.0 - s__62 * s__62, MIN_COSINE * MIN_COSINE))
        return__61 = return__62
        return__60 = (l_mt__26 - l_state__28 * return__61 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__59 = return__60
        toe__63 = toe_force__59 / (exp_shape__59 - 1.0) * (exp(shape__59 * fmin(eps__59, toe_strain__59) / toe_strain__59) - 1.0)
        linear__63 = toe_force__59 + stiffness__59 * (eps__59 - toe_strain__59)
        return__63 = where(eps__59 <= 0.0, 0.0, where(eps__59 < toe_strain__59, toe__63, linear__63))
        return__59 = f_max__59 * return__63
        height__65 = p__25[PENNATION_H]
        s__65 = height__65 / l_state__28
        return__65 = sqrt(fmax(1.0 - s__65 * s__65, MIN_COSINE * MIN_COSINE))
        return__64 = return__65
        value__66 = return__59 / return__64
        l_opt__68 = p__25[L_OPT]
        f_max__68 = p__25[F_MAX]
        slack__68 = p__25[PE_SLACK]
        max_length__68 = p__25[PE_MAX]
        width__68 = p__25[PE_WIDTH]
        return__69 = f_max__68 / ipow((max_length__68 - slack__68) * l_opt__68, 2)
        k0__68 = return__69
        d__68 = l_state__28 - slack__68 * l_opt__68
        if width__68 > 0.0:
            w__68 = width__68 * l_opt__68
            ds__68 = 0.5 * (d__68 + sqrt(d__68 * d__68 + w__68 * w__68))
            return__68 = k0__68 * ds__68 * ds__68
        else:
            return__68 = where(d__68 > 0.0, k0__68 * d__68 * d__68, 0.0)
        return__67 = return__68
        return__58 = fmax(value__66 - return__67, 0.0)
        return__28 = (value__53, value__57, where(rigid__28, f_ce__28, return__58))
        return__27 = return__28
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
    system_cafac_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_cafac_prescribed(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        a__28 = x__26[_CAFAC_R]
        l_state__28 = x__26[_CAFAC_L]
        along__29, h__29 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__30 = p__25[RIGID_TENDON]
        return__30 = flag__30 > 0.5
        return__29 = where(return__30, sqrt(along__29 * along__29 + h__29 * h__29), l_state__28)
        l_m__28 = return__29
        height__33 = p__25[PENNATION_H]
        s__33 = height__33 / l_m__28
        return__33 = sqrt(fmax(1.0 - s__33 * s__33, MIN_COSINE * MIN_COSINE))
        return__32 = return__33
        cos_a__31 = return__32
        height__36 = p__25[PENNATION_H]
        s__36 = height__36 / l_m__28
        return__36 = sqrt(fmax(1.0 - s__36 * s__36, MIN_COSINE * MIN_COSINE))
        return__35 = return__36
        return__34 = 0.0 * return__35
        v_n__31 = return__34 / p__25[L_OPT]
        flag__38 = p__25[FIXED_OVERLAP]
        return__38 = flag__38 > 0.5
        value__39 = p__25[FIXED_OVERLAP_VALUE]
        l_opt__40 = p__25[L_OPT]
        width__40 = p__25[FL_WIDTH]
        lam__40 = l_m__28 / l_opt__40
        return__40 = where(fabs(lam__40 - 1.0) <= width__40, 1.0 - ipow(lam__40 - 1.0, 2) / ipow(width__40, 2), 0.0)
        return__37 = where(return__38, value__39, return__40)
        a__41 = a__28
        v_max__41 = p__25[V_MAX]
        curvature__41 = p__25[HILL_CURVATURE]
        asymptote__41 = p__25[HILL_ASYMPTOTE]
        slope_factor__41 = p__25[HILL_SLOPE]
        switch_width__41 = p__25[SWITCH_WIDTH]
        a__41 = fmax(a__41, 1e-12)
        f_i__41 = fmax(return__37, ISO_FLOOR)
        curv_a__41 = curvature__41 * a__41 ** (-ACTIVATION_EXPONENT)
        ce__41 = v_max__41 * curvature__41 * ipow(f_i__41, 2) * ipow(asymptote__41 - 1.0, 2) / (slope_factor__41 * (f_i__41 + curv_a__41))
        if switch_width__41 > 0.0:
            v_c__41 = fmin(v_n__31, POLE_MARGIN * v_max__41 * curvature__41)
            v_e__41 = fmax(v_n__31, -POLE_MARGIN * ce__41 / (f_i__41 * (asymptote__41 - 1.0)))
        else:
            v_c__41 = fmin(v_n__31, 0.0)
            v_e__41 = fmax(v_n__31, 0.0)
        conc__41 = (v_max__41 * curvature__41 * f_i__41 + v_c__41 * curv_a__41) / (v_max__41 * curvature__41 - v_c__41)
        ecc__41 = f_i__41 * asymptote__41 - 1.0 / (v_e__41 / ce__41 + 1.0 / (f_i__41 * (asymptote__41 - 1.0)))
        if switch_width__41 > 0.0:
            return__41 = conc__41 + (ecc__41 - conc__41) * 0.5 * (1.0 + tanh(v_n__31 / (switch_width__41 * curvature__41 * v_max__41)))
        else:
            return__41 = where(v_n__31 < 0.0, conc__41, ecc__41)
        y__31 = return__41
        value__42 = p__25[F_MAX]
        x__43 = fmax(a__28, 1e-12) * y__31
        if 0.0 > 0.0:
            return__43 = 0.5 * (x__43 + sqrt(x__43 * x__43 + 0.0 * 0.0))
        else:
            return__43 = fmax(x__43, 0.0)
        f_ce__31 = value__42 * return__43
        l_opt__45 = p__25[L_OPT]
        f_max__45 = p__25[F_MAX]
        slack__45 = p__25[PE_SLACK]
        max_length__45 = p__25[PE_MAX]
        width__45 = p__25[PE_WIDTH]
        return__46 = f_max__45 / ipow((max_length__45 - slack__45) * l_opt__45, 2)
        k0__45 = return__46
        d__45 = l_m__28 - slack__45 * l_opt__45
        if width__45 > 0.0:
            w__45 = width__45 * l_opt__45
            ds__45 = 0.5 * (d__45 + sqrt(d__45 * d__45 + w__45 * w__45))
            return__45 = k0__45 * ds__45 * ds__45
        else:
            return__45 = where(d__45 > 0.0, k0__45 * d__45 * d__45, 0.0)
        return__44 = return__45
        f_pe__31 = return__44
        return__31 = ((f_ce__31 + f_pe__31) * cos_a__31, f_pe__31, f_ce__31)
        f_t__28, f_pe__28, f_ce__28 = return__31
        flag__47 = p__25[RIGID_TENDON]
        return__47 = flag__47 > 0.5
        rigid__28 = return__47
        f_max__48, toe_strain__48, toe_force__48, stiffness__48, shape__48, exp_shape__48 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__51 = p__25[PENNATION_H]
        s__51 = height__51 / l_state__28
        return__51 = sqrt(fmax(1.0 - s__51 * s__51, MIN_COSINE * MIN_COSINE))
        return__50 = return__51
        return__49 = (l_mt__26 - l_state__28 * return__50 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__48 = return__49
        toe__52 = toe_force__48 / (exp_shape__48 - 1.0) * (exp(shape__48 * fmin(eps__48, toe_strain__48) / toe_strain__48) - 1.0)
        linear__52 = toe_force__48 + stiffness__48 * (eps__48 - toe_strain__48)
        return__52 = where(eps__48 <= 0.0, 0.0, where(eps__48 < toe_strain__48, toe__52, linear__52))
        return__48 = f_max__48 * return__52
        value__53 = where(rigid__28, f_t__28, return__48)
        l_opt__55 = p__25[L_OPT]
        f_max__55 = p__25[F_MAX]
        slack__55 = p__25[PE_SLACK]
        max_length__55 = p__25[PE_MAX]
        width__55 = p__25[PE_WIDTH]
        return__56 = f_max__55 / ipow((max_length__55 - slack__55) * l_opt__55, 2)
        k0__55 = return__56
        d__55 = l_state__28 - slack__55 * l_opt__55
        if width__55 > 0.0:
            w__55 = width__55 * l_opt__55
            ds__55 = 0.5 * (d__55 + sqrt(d__55 * d__55 + w__55 * w__55))
            return__55 = k0__55 * ds__55 * ds__55
        else:
            return__55 = where(d__55 > 0.0, k0__55 * d__55 * d__55, 0.0)
        return__54 = return__55
        value__57 = where(rigid__28, f_pe__28, return__54)
        f_max__59, toe_strain__59, toe_force__59, stiffness__59, shape__59, exp_shape__59 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__62 = p__25[PENNATION_H]
        s__62 = height__62 / l_state__28
        return__62 = sqrt(fmax(1.0 - s__62 * s__62, MIN_COSINE * MIN_COSINE))
        return__61 = return__62
        return__60 = (l_mt__26 - l_state__28 * return__61 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__59 = return__60
        toe__63 = toe_force__59 / (exp_shape__59 - 1.0) * (exp(shape__59 * fmin(eps__59, toe_strain__59) / toe_strain__59) - 1.0)
        linear__63 = toe_force__59 + stiffness__59 * (eps__59 - toe_strain__59)
        return__63 = where(eps__59 <= 0.0, 0.0, where(eps__59 < toe_strain__59, toe__63, linear__63))
        return__59 = f_max__59 * return__63
        height__65 = p__25[PENNATION_H]
        s__65 = height__65 / l_state__28
        return__65 = sqrt(fmax(1.0 - s__65 * s__65, MIN_COSINE * MIN_COSINE))
        return__64 = return__65
        value__66 = return__59 / return__64
        l_opt__68 = p__25[L_OPT]
        f_max__68 = p__25[F_MAX]
        slack__68 = p__25[PE_SLACK]
        max_length__68 = p__25[PE_MAX]
        width__68 = p__25[PE_WIDTH]
        return__69 = f_max__68 / ipow((max_length__68 - slack__68) * l_opt__68, 2)
        k0__68 = return__69
        d__68 = l_state__28 - slack__68 * l_opt__68
        if width__68 > 0.0:
            w__68 = width__68 * l_opt__68
            ds__68 = 0.5 * (d__68 + sqrt(d__68 * d__68 + w__68 * w__68))
            return__68 = k0__68 * ds__68 * ds__68
        else:
            return__68 = where(d__68 > 0.0, k0__68 * d__68 * d__68, 0.0)
        return__67 = return__68
        return__58 = fmax(value__66 - return__67, 0.0)
        return__28 = (value__53, value__57, where(rigid__28, f_ce__28, return__58))
        return__27 = return__28
        return__26 = return__27
        f__25 = return__26
        forces__23[i__25, 0], forces__23[i__25, 1], forces__23[i__25, 2] = (f__25[0], f__25[1], f__25[2])
    return RunEnd(OK, t, x_own)


@_register_jitable
def segment_system_cafac_rhs(t, t_lo, x, p, inp, out):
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
    c__4, r__4, l_m__4 = (x[_CAFAC_C], x[_CAFAC_R], x[_CAFAC_L])
    u_min__5, tau_act__5, tau_deact__5, width__5, maximal__5 = (p[U_MIN], p[TAU_ACT], p[TAU_DEACT], p[SWITCH_WIDTH], p[MAXIMAL])
    return__6 = fmax(u, u_min__5)
    value__8 = return__6 - c__4
    diff__9 = return__6 - c__4
    if width__5 > 0.0:
        return__9 = tau_deact__5 + (tau_act__5 - tau_deact__5) * 0.5 * (1.0 + tanh(diff__9 / width__5))
    else:
        return__9 = where(diff__9 > 0.0, tau_act__5, tau_deact__5)
    return__7 = value__8 / return__9
    rate__5 = return__7
    return__10 = maximal__5 > 0.5
    return__5 = where(return__10, 0.0, rate__5)
    tau_rise__12 = p[TAU_FAC]
    tau_fall__12 = p[TAU_DEF]
    switch_width__12 = p[SWITCH_WIDTH]
    value__13 = c__4 - r__4
    diff__14 = c__4 - r__4
    if switch_width__12 > 0.0:
        return__14 = tau_fall__12 + (tau_rise__12 - tau_fall__12) * 0.5 * (1.0 + tanh(diff__14 / switch_width__12))
    else:
        return__14 = where(diff__14 > 0.0, tau_rise__12, tau_fall__12)
    return__12 = value__13 / return__14
    return__11 = return__12
    along__16, h__16 = (l_mt - p[SE_SLACK], p[PENNATION_H])
    flag__17 = p[RIGID_TENDON]
    return__17 = flag__17 > 0.5
    return__16 = where(return__17, sqrt(along__16 * along__16 + h__16 * h__16), l_m__4)
    l_m__15 = return__16
    flag__18 = p[RIGID_TENDON]
    return__18 = flag__18 > 0.5
    height__21 = p[PENNATION_H]
    s__21 = height__21 / l_m__15
    return__21 = sqrt(fmax(1.0 - s__21 * s__21, MIN_COSINE * MIN_COSINE))
    return__20 = return__21
    return__19 = v_mt * return__20
    f_max__24, toe_strain__24, toe_force__24, stiffness__24, shape__24, exp_shape__24 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__27 = p[PENNATION_H]
    s__27 = height__27 / l_m__4
    return__27 = sqrt(fmax(1.0 - s__27 * s__27, MIN_COSINE * MIN_COSINE))
    return__26 = return__27
    return__25 = (l_mt - l_m__4 * return__26 - p[SE_SLACK]) / p[SE_SLACK]
    eps__24 = return__25
    toe__28 = toe_force__24 / (exp_shape__24 - 1.0) * (exp(shape__24 * fmin(eps__24, toe_strain__24) / toe_strain__24) - 1.0)
    linear__28 = toe_force__24 + stiffness__24 * (eps__24 - toe_strain__24)
    return__28 = where(eps__24 <= 0.0, 0.0, where(eps__24 < toe_strain__24, toe__28, linear__28))
    return__24 = f_max__24 * return__28
    height__30 = p[PENNATION_H]
    s__30 = height__30 / l_m__4
    return__30 = sqrt(fmax(1.0 - s__30 * s__30, MIN_COSINE * MIN_COSINE))
    return__29 = return__30
    value__31 = return__24 / return__29
    l_opt__33 = p[L_OPT]
    f_max__33 = p[F_MAX]
    slack__33 = p[PE_SLACK]
    max_length__33 = p[PE_MAX]
    width__33 = p[PE_WIDTH]
    return__34 = f_max__33 / ipow((max_length__33 - slack__33) * l_opt__33, 2)
    k0__33 = return__34
    d__33 = l_m__4 - slack__33 * l_opt__33
    if width__33 > 0.0:
        w__33 = width__33 * l_opt__33
        ds__33 = 0.5 * (d__33 + sqrt(d__33 * d__33 + w__33 * w__33))
        return__33 = k0__33 * ds__33 * ds__33
    else:
        return__33 = where(d__33 > 0.0, k0__33 * d__33 * d__33, 0.0)
    return__32 = return__33
    return__23 = fmax(value__31 - return__32, 0.0)
    force__35 = return__23 / p[F_MAX]
    v_max__35, guarded__35 = (p[V_MAX], p[HILL_GUARD])
    curvature__35, asymptote__35, slope__35 = (p[HILL_CURVATURE], p[HILL_ASYMPTOTE], p[HILL_SLOPE])
    flag__37 = p[FIXED_OVERLAP]
    return__37 = flag__37 > 0.5
    value__38 = p[FIXED_OVERLAP_VALUE]
    l_opt__39 = p[L_OPT]
    width__39 = p[FL_WIDTH]
    lam__39 = l_m__4 / l_opt__39
    return__39 = where(fabs(lam__39 - 1.0) <= width__39, 1.0 - ipow(lam__39 - 1.0, 2) / ipow(width__39, 2), 0.0)
    return__36 = where(return__37, value__38, return__39)
    a__40 = r__4
    a__40 = fmax(a__40, 1e-12)
    curv_a__40 = curvature__35 * a__40 ** (-ACTIVATION_EXPONENT)
    y_raw__40 = force__35 / a__40
    return__41 = guarded__35 > 0.5
    if return__41:
        y__40 = fmin(y_raw__40, return__36 * asymptote__35 * (1.0 - ECCENTRIC_GUARD))
    else:
        y__40 = y_raw__40
    vc__40 = v_max__35 * curvature__35 * (y__40 - return__36) / (y__40 + curv_a__40)
    safe_iso__40 = where(return__36 > 0.0, return__36, 1.0)
    ce__40 = v_max__35 * curvature__35 * ipow(safe_iso__40, 2) * ipow(asymptote__35 - 1.0, 2) / (slope__35 * (safe_iso__40 + curv_a__40))
    gap__40 = safe_iso__40 * asymptote__35 - y__40
    ecc__40 = ce__40 * (1.0 / where(gap__40 != 0.0, gap__40, 1e-300) - 1.0 / (safe_iso__40 * (asymptote__35 - 1.0)))
    v__40 = where(vc__40 < 0.0, vc__40, where(y__40 == return__36, 0.0, ecc__40))
    return__40 = where(return__36 > 0.0, v__40, 0.0)
    v__35 = return__40
    return__35 = v__35 * p[L_OPT]
    return__22 = return__35
    return__15 = where(return__18, return__19, return__22)
    return__4 = (return__5, return__11, return__15)
    d = return__4
    for i in range(len(d)):
        out[i] = d[i]
    l_m__42 = x[n_muscle - 1]
    f_max__42, toe_strain__42, toe_force__42, stiffness__42, shape__42, exp_shape__42 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
    height__45 = p[PENNATION_H]
    s__45 = height__45 / l_m__42
    return__45 = sqrt(fmax(1.0 - s__45 * s__45, MIN_COSINE * MIN_COSINE))
    return__44 = return__45
    return__43 = (l_mt - l_m__42 * return__44 - p[SE_SLACK]) / p[SE_SLACK]
    eps__42 = return__43
    toe__46 = toe_force__42 / (exp_shape__42 - 1.0) * (exp(shape__42 * fmin(eps__42, toe_strain__42) / toe_strain__42) - 1.0)
    linear__46 = toe_force__42 + stiffness__42 * (eps__42 - toe_strain__42)
    return__46 = where(eps__42 <= 0.0, 0.0, where(eps__42 < toe_strain__42, toe__46, linear__46))
    return__42 = f_max__42 * return__46
    f_se = return__42
    out[n_muscle] = omega
    moment_arm__47 = p[MOMENT_ARM]
    inertia__47 = seg[0]
    gravity_moment__47 = seg[1]
    hang_angle__47 = seg[2]
    return__47 = (-moment_arm__47 * f_se + gravity_moment__47 * sin(hang_angle__47 - angle)) / inertia__47
    out[n_muscle + 1] = return__47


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
        end = dopri5_finish_cafac_segment(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
        status[i] = end.status
        t_fail[i] = end.t
    return BatchOutput(status, t_fail, stats)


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
        a__28 = x__26[_CAFAC_R]
        l_state__28 = x__26[_CAFAC_L]
        along__29, h__29 = (l_mt__26 - p__25[SE_SLACK], p__25[PENNATION_H])
        flag__30 = p__25[RIGID_TENDON]
        return__30 = flag__30 > 0.5
        return__29 = where(return__30, sqrt(along__29 * along__29 + h__29 * h__29), l_state__28)
        l_m__28 = return__29
        height__33 = p__25[PENNATION_H]
        s__33 = height__33 / l_m__28
        return__33 = sqrt(fmax(1.0 - s__33 * s__33, MIN_COSINE * MIN_COSINE))
        return__32 = return__33
        cos_a__31 = return__32
        height__36 = p__25[PENNATION_H]
        s__36 = height__36 / l_m__28
        return__36 = sqrt(fmax(1.0 - s__36 * s__36, MIN_COSINE * MIN_COSINE))
        return__35 = return__36
        return__34 = 0.0 * return__35
        v_n__31 = return__34 / p__25[L_OPT]
        flag__38 = p__25[FIXED_OVERLAP]
        return__38 = flag__38 > 0.5
        value__39 = p__25[FIXED_OVERLAP_VALUE]
        l_opt__40 = p__25[L_OPT]
        width__40 = p__25[FL_WIDTH]
        lam__40 = l_m__28 / l_opt__40
        return__40 = where(fabs(lam__40 - 1.0) <= width__40, 1.0 - ipow(lam__40 - 1.0, 2) / ipow(width__40, 2), 0.0)
        return__37 = where(return__38, value__39, return__40)
        a__41 = a__28
        v_max__41 = p__25[V_MAX]
        curvature__41 = p__25[HILL_CURVATURE]
        asymptote__41 = p__25[HILL_ASYMPTOTE]
        slope_factor__41 = p__25[HILL_SLOPE]
        switch_width__41 = p__25[SWITCH_WIDTH]
        a__41 = fmax(a__41, 1e-12)
        f_i__41 = fmax(return__37, ISO_FLOOR)
        curv_a__41 = curvature__41 * a__41 ** (-ACTIVATION_EXPONENT)
        ce__41 = v_max__41 * curvature__41 * ipow(f_i__41, 2) * ipow(asymptote__41 - 1.0, 2) / (slope_factor__41 * (f_i__41 + curv_a__41))
        if switch_width__41 > 0.0:
            v_c__41 = fmin(v_n__31, POLE_MARGIN * v_max__41 * curvature__41)
            v_e__41 = fmax(v_n__31, -POLE_MARGIN * ce__41 / (f_i__41 * (asymptote__41 - 1.0)))
        else:
            v_c__41 = fmin(v_n__31, 0.0)
            v_e__41 = fmax(v_n__31, 0.0)
        conc__41 = (v_max__41 * curvature__41 * f_i__41 + v_c__41 * curv_a__41) / (v_max__41 * curvature__41 - v_c__41)
        ecc__41 = f_i__41 * asymptote__41 - 1.0 / (v_e__41 / ce__41 + 1.0 / (f_i__41 * (asymptote__41 - 1.0)))
        if switch_width__41 > 0.0:
            return__41 = conc__41 + (ecc__41 - conc__41) * 0.5 * (1.0 + tanh(v_n__31 / (switch_width__41 * curvature__41 * v_max__41)))
        else:
            return__41 = where(v_n__31 < 0.0, conc__41, ecc__41)
        y__31 = return__41
        value__42 = p__25[F_MAX]
        x__43 = fmax(a__28, 1e-12) * y__31
        if 0.0 > 0.0:
            return__43 = 0.5 * (x__43 + sqrt(x__43 * x__43 + 0.0 * 0.0))
        else:
            return__43 = fmax(x__43, 0.0)
        f_ce__31 = value__42 * return__43
        l_opt__45 = p__25[L_OPT]
        f_max__45 = p__25[F_MAX]
        slack__45 = p__25[PE_SLACK]
        max_length__45 = p__25[PE_MAX]
        width__45 = p__25[PE_WIDTH]
        return__46 = f_max__45 / ipow((max_length__45 - slack__45) * l_opt__45, 2)
        k0__45 = return__46
        d__45 = l_m__28 - slack__45 * l_opt__45
        if width__45 > 0.0:
            w__45 = width__45 * l_opt__45
            ds__45 = 0.5 * (d__45 + sqrt(d__45 * d__45 + w__45 * w__45))
            return__45 = k0__45 * ds__45 * ds__45
        else:
            return__45 = where(d__45 > 0.0, k0__45 * d__45 * d__45, 0.0)
        return__44 = return__45
        f_pe__31 = return__44
        return__31 = ((f_ce__31 + f_pe__31) * cos_a__31, f_pe__31, f_ce__31)
        f_t__28, f_pe__28, f_ce__28 = return__31
        flag__47 = p__25[RIGID_TENDON]
        return__47 = flag__47 > 0.5
        rigid__28 = return__47
        f_max__48, toe_strain__48, toe_force__48, stiffness__48, shape__48, exp_shape__48 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__51 = p__25[PENNATION_H]
        s__51 = height__51 / l_state__28
        return__51 = sqrt(fmax(1.0 - s__51 * s__51, MIN_COSINE * MIN_COSINE))
        return__50 = return__51
        return__49 = (l_mt__26 - l_state__28 * return__50 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__48 = return__49
        toe__52 = toe_force__48 / (exp_shape__48 - 1.0) * (exp(shape__48 * fmin(eps__48, toe_strain__48) / toe_strain__48) - 1.0)
        linear__52 = toe_force__48 + stiffness__48 * (eps__48 - toe_strain__48)
        return__52 = where(eps__48 <= 0.0, 0.0, where(eps__48 < toe_strain__48, toe__52, linear__52))
        return__48 = f_max__48 * return__52
        value__53 = where(rigid__28, f_t__28, return__48)
        l_opt__55 = p__25[L_OPT]
        f_max__55 = p__25[F_MAX]
        slack__55 = p__25[PE_SLACK]
        max_length__55 = p__25[PE_MAX]
        width__55 = p__25[PE_WIDTH]
        return__56 = f_max__55 / ipow((max_length__55 - slack__55) * l_opt__55, 2)
        k0__55 = return__56
        d__55 = l_state__28 - slack__55 * l_opt__55
        if width__55 > 0.0:
            w__55 = width__55 * l_opt__55
            ds__55 = 0.5 * (d__55 + sqrt(d__55 * d__55 + w__55 * w__55))
            return__55 = k0__55 * ds__55 * ds__55
        else:
            return__55 = where(d__55 > 0.0, k0__55 * d__55 * d__55, 0.0)
        return__54 = return__55
        value__57 = where(rigid__28, f_pe__28, return__54)
        f_max__59, toe_strain__59, toe_force__59, stiffness__59, shape__59, exp_shape__59 = (p__25[F_MAX], p__25[SE_TOE_STRAIN], p__25[SE_TOE_FORCE], p__25[SE_STIFFNESS], p__25[SE_SHAPE], p__25[SE_EXP_SHAPE])
        height__62 = p__25[PENNATION_H]
        s__62 = height__62 / l_state__28
        return__62 = sqrt(fmax(1.0 - s__62 * s__62, MIN_COSINE * MIN_COSINE))
        return__61 = return__62
        return__60 = (l_mt__26 - l_state__28 * return__61 - p__25[SE_SLACK]) / p__25[SE_SLACK]
        eps__59 = return__60
        toe__63 = toe_force__59 / (exp_shape__59 - 1.0) * (exp(shape__59 * fmin(eps__59, toe_strain__59) / toe_strain__59) - 1.0)
        linear__63 = toe_force__59 + stiffness__59 * (eps__59 - toe_strain__59)
        return__63 = where(eps__59 <= 0.0, 0.0, where(eps__59 < toe_strain__59, toe__63, linear__63))
        return__59 = f_max__59 * return__63
        height__65 = p__25[PENNATION_H]
        s__65 = height__65 / l_state__28
        return__65 = sqrt(fmax(1.0 - s__65 * s__65, MIN_COSINE * MIN_COSINE))
        return__64 = return__65
        value__66 = return__59 / return__64
        l_opt__68 = p__25[L_OPT]
        f_max__68 = p__25[F_MAX]
        slack__68 = p__25[PE_SLACK]
        max_length__68 = p__25[PE_MAX]
        width__68 = p__25[PE_WIDTH]
        return__69 = f_max__68 / ipow((max_length__68 - slack__68) * l_opt__68, 2)
        k0__68 = return__69
        d__68 = l_state__28 - slack__68 * l_opt__68
        if width__68 > 0.0:
            w__68 = width__68 * l_opt__68
            ds__68 = 0.5 * (d__68 + sqrt(d__68 * d__68 + w__68 * w__68))
            return__68 = k0__68 * ds__68 * ds__68
        else:
            return__68 = where(d__68 > 0.0, k0__68 * d__68 * d__68, 0.0)
        return__67 = return__68
        return__58 = fmax(value__66 - return__67, 0.0)
        return__28 = (value__53, value__57, where(rigid__28, f_ce__28, return__58))
        return__27 = return__28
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
    segment_system_cafac_rhs(t, t, x, p, inp, out)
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
        end = dopri5_finish_cafac_segment(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol, h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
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
        a__4 = x__2[_CAFAC_R]
        l_state__4 = x__2[_CAFAC_L]
        along__5, h__5 = (l_mt__2 - p__1[SE_SLACK], p__1[PENNATION_H])
        flag__6 = p__1[RIGID_TENDON]
        return__6 = flag__6 > 0.5
        return__5 = where(return__6, sqrt(along__5 * along__5 + h__5 * h__5), l_state__4)
        l_m__4 = return__5
        height__9 = p__1[PENNATION_H]
        s__9 = height__9 / l_m__4
        return__9 = sqrt(fmax(1.0 - s__9 * s__9, MIN_COSINE * MIN_COSINE))
        return__8 = return__9
        cos_a__7 = return__8
        height__12 = p__1[PENNATION_H]
        s__12 = height__12 / l_m__4
        return__12 = sqrt(fmax(1.0 - s__12 * s__12, MIN_COSINE * MIN_COSINE))
        return__11 = return__12
        return__10 = 0.0 * return__11
        v_n__7 = return__10 / p__1[L_OPT]
        flag__14 = p__1[FIXED_OVERLAP]
        return__14 = flag__14 > 0.5
        value__15 = p__1[FIXED_OVERLAP_VALUE]
        l_opt__16 = p__1[L_OPT]
        width__16 = p__1[FL_WIDTH]
        lam__16 = l_m__4 / l_opt__16
        return__16 = where(fabs(lam__16 - 1.0) <= width__16, 1.0 - ipow(lam__16 - 1.0, 2) / ipow(width__16, 2), 0.0)
        return__13 = where(return__14, value__15, return__16)
        a__17 = a__4
        v_max__17 = p__1[V_MAX]
        curvature__17 = p__1[HILL_CURVATURE]
        asymptote__17 = p__1[HILL_ASYMPTOTE]
        slope_factor__17 = p__1[HILL_SLOPE]
        switch_width__17 = p__1[SWITCH_WIDTH]
        a__17 = fmax(a__17, 1e-12)
        f_i__17 = fmax(return__13, ISO_FLOOR)
        curv_a__17 = curvature__17 * a__17 ** (-ACTIVATION_EXPONENT)
        ce__17 = v_max__17 * curvature__17 * ipow(f_i__17, 2) * ipow(asymptote__17 - 1.0, 2) / (slope_factor__17 * (f_i__17 + curv_a__17))
        if switch_width__17 > 0.0:
            v_c__17 = fmin(v_n__7, POLE_MARGIN * v_max__17 * curvature__17)
            v_e__17 = fmax(v_n__7, -POLE_MARGIN * ce__17 / (f_i__17 * (asymptote__17 - 1.0)))
        else:
            v_c__17 = fmin(v_n__7, 0.0)
            v_e__17 = fmax(v_n__7, 0.0)
        conc__17 = (v_max__17 * curvature__17 * f_i__17 + v_c__17 * curv_a__17) / (v_max__17 * curvature__17 - v_c__17)
        ecc__17 = f_i__17 * asymptote__17 - 1.0 / (v_e__17 / ce__17 + 1.0 / (f_i__17 * (asymptote__17 - 1.0)))
        if switch_width__17 > 0.0:
            return__17 = conc__17 + (ecc__17 - conc__17) * 0.5 * (1.0 + tanh(v_n__7 / (switch_width__17 * curvature__17 * v_max__17)))
        else:
            return__17 = where(v_n__7 < 0.0, conc__17, ecc__17)
        y__7 = return__17
        value__18 = p__1[F_MAX]
        x__19 = fmax(a__4, 1e-12) * y__7
        if 0.0 > 0.0:
            return__19 = 0.5 * (x__19 + sqrt(x__19 * x__19 + 0.0 * 0.0))
        else:
            return__19 = fmax(x__19, 0.0)
        f_ce__7 = value__18 * return__19
        l_opt__21 = p__1[L_OPT]
        f_max__21 = p__1[F_MAX]
        slack__21 = p__1[PE_SLACK]
        max_length__21 = p__1[PE_MAX]
        width__21 = p__1[PE_WIDTH]
        return__22 = f_max__21 / ipow((max_length__21 - slack__21) * l_opt__21, 2)
        k0__21 = return__22
        d__21 = l_m__4 - slack__21 * l_opt__21
        if width__21 > 0.0:
            w__21 = width__21 * l_opt__21
            ds__21 = 0.5 * (d__21 + sqrt(d__21 * d__21 + w__21 * w__21))
            return__21 = k0__21 * ds__21 * ds__21
        else:
            return__21 = where(d__21 > 0.0, k0__21 * d__21 * d__21, 0.0)
        return__20 = return__21
        f_pe__7 = return__20
        return__7 = ((f_ce__7 + f_pe__7) * cos_a__7, f_pe__7, f_ce__7)
        f_t__4, f_pe__4, f_ce__4 = return__7
        flag__23 = p__1[RIGID_TENDON]
        return__23 = flag__23 > 0.5
        rigid__4 = return__23
        f_max__24, toe_strain__24, toe_force__24, stiffness__24, shape__24, exp_shape__24 = (p__1[F_MAX], p__1[SE_TOE_STRAIN], p__1[SE_TOE_FORCE], p__1[SE_STIFFNESS], p__1[SE_SHAPE], p__1[SE_EXP_SHAPE])
        height__27 = p__1[PENNATION_H]
        s__27 = height__27 / l_state__4
        return__27 = sqrt(fmax(1.0 - s__27 * s__27, MIN_COSINE * MIN_COSINE))
        return__26 = return__27
        return__25 = (l_mt__2 - l_state__4 * return__26 - p__1[SE_SLACK]) / p__1[SE_SLACK]
        eps__24 = return__25
        toe__28 = toe_force__24 / (exp_shape__24 - 1.0) * (exp(shape__24 * fmin(eps__24, toe_strain__24) / toe_strain__24) - 1.0)
        linear__28 = toe_force__24 + stiffness__24 * (eps__24 - toe_strain__24)
        return__28 = where(eps__24 <= 0.0, 0.0, where(eps__24 < toe_strain__24, toe__28, linear__28))
        return__24 = f_max__24 * return__28
        value__29 = where(rigid__4, f_t__4, return__24)
        l_opt__31 = p__1[L_OPT]
        f_max__31 = p__1[F_MAX]
        slack__31 = p__1[PE_SLACK]
        max_length__31 = p__1[PE_MAX]
        width__31 = p__1[PE_WIDTH]
        return__32 = f_max__31 / ipow((max_length__31 - slack__31) * l_opt__31, 2)
        k0__31 = return__32
        d__31 = l_state__4 - slack__31 * l_opt__31
        if width__31 > 0.0:
            w__31 = width__31 * l_opt__31
            ds__31 = 0.5 * (d__31 + sqrt(d__31 * d__31 + w__31 * w__31))
            return__31 = k0__31 * ds__31 * ds__31
        else:
            return__31 = where(d__31 > 0.0, k0__31 * d__31 * d__31, 0.0)
        return__30 = return__31
        value__33 = where(rigid__4, f_pe__4, return__30)
        f_max__35, toe_strain__35, toe_force__35, stiffness__35, shape__35, exp_shape__35 = (p__1[F_MAX], p__1[SE_TOE_STRAIN], p__1[SE_TOE_FORCE], p__1[SE_STIFFNESS], p__1[SE_SHAPE], p__1[SE_EXP_SHAPE])
        height__38 = p__1[PENNATION_H]
        s__38 = height__38 / l_state__4
        return__38 = sqrt(fmax(1.0 - s__38 * s__38, MIN_COSINE * MIN_COSINE))
        return__37 = return__38
        return__36 = (l_mt__2 - l_state__4 * return__37 - p__1[SE_SLACK]) / p__1[SE_SLACK]
        eps__35 = return__36
        toe__39 = toe_force__35 / (exp_shape__35 - 1.0) * (exp(shape__35 * fmin(eps__35, toe_strain__35) / toe_strain__35) - 1.0)
        linear__39 = toe_force__35 + stiffness__35 * (eps__35 - toe_strain__35)
        return__39 = where(eps__35 <= 0.0, 0.0, where(eps__35 < toe_strain__35, toe__39, linear__39))
        return__35 = f_max__35 * return__39
        height__41 = p__1[PENNATION_H]
        s__41 = height__41 / l_state__4
        return__41 = sqrt(fmax(1.0 - s__41 * s__41, MIN_COSINE * MIN_COSINE))
        return__40 = return__41
        value__42 = return__35 / return__40
        l_opt__44 = p__1[L_OPT]
        f_max__44 = p__1[F_MAX]
        slack__44 = p__1[PE_SLACK]
        max_length__44 = p__1[PE_MAX]
        width__44 = p__1[PE_WIDTH]
        return__45 = f_max__44 / ipow((max_length__44 - slack__44) * l_opt__44, 2)
        k0__44 = return__45
        d__44 = l_state__4 - slack__44 * l_opt__44
        if width__44 > 0.0:
            w__44 = width__44 * l_opt__44
            ds__44 = 0.5 * (d__44 + sqrt(d__44 * d__44 + w__44 * w__44))
            return__44 = k0__44 * ds__44 * ds__44
        else:
            return__44 = where(d__44 > 0.0, k0__44 * d__44 * d__44, 0.0)
        return__43 = return__44
        return__34 = fmax(value__42 - return__43, 0.0)
        return__4 = (value__29, value__33, where(rigid__4, f_ce__4, return__34))
        return__3 = return__4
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
        a__2 = x__1[_CAFAC_R]
        l_state__2 = x__1[_CAFAC_L]
        along__3, h__3 = (l_mt__1 - p[SE_SLACK], p[PENNATION_H])
        flag__4 = p[RIGID_TENDON]
        return__4 = flag__4 > 0.5
        return__3 = where(return__4, sqrt(along__3 * along__3 + h__3 * h__3), l_state__2)
        l_m__2 = return__3
        height__7 = p[PENNATION_H]
        s__7 = height__7 / l_m__2
        return__7 = sqrt(fmax(1.0 - s__7 * s__7, MIN_COSINE * MIN_COSINE))
        return__6 = return__7
        cos_a__5 = return__6
        height__10 = p[PENNATION_H]
        s__10 = height__10 / l_m__2
        return__10 = sqrt(fmax(1.0 - s__10 * s__10, MIN_COSINE * MIN_COSINE))
        return__9 = return__10
        return__8 = v_mt__1 * return__9
        v_n__5 = return__8 / p[L_OPT]
        flag__12 = p[FIXED_OVERLAP]
        return__12 = flag__12 > 0.5
        value__13 = p[FIXED_OVERLAP_VALUE]
        l_opt__14 = p[L_OPT]
        width__14 = p[FL_WIDTH]
        lam__14 = l_m__2 / l_opt__14
        return__14 = where(fabs(lam__14 - 1.0) <= width__14, 1.0 - ipow(lam__14 - 1.0, 2) / ipow(width__14, 2), 0.0)
        return__11 = where(return__12, value__13, return__14)
        a__15 = a__2
        v_max__15 = p[V_MAX]
        curvature__15 = p[HILL_CURVATURE]
        asymptote__15 = p[HILL_ASYMPTOTE]
        slope_factor__15 = p[HILL_SLOPE]
        switch_width__15 = p[SWITCH_WIDTH]
        a__15 = fmax(a__15, 1e-12)
        f_i__15 = fmax(return__11, ISO_FLOOR)
        curv_a__15 = curvature__15 * a__15 ** (-ACTIVATION_EXPONENT)
        ce__15 = v_max__15 * curvature__15 * ipow(f_i__15, 2) * ipow(asymptote__15 - 1.0, 2) / (slope_factor__15 * (f_i__15 + curv_a__15))
        if switch_width__15 > 0.0:
            v_c__15 = fmin(v_n__5, POLE_MARGIN * v_max__15 * curvature__15)
            v_e__15 = fmax(v_n__5, -POLE_MARGIN * ce__15 / (f_i__15 * (asymptote__15 - 1.0)))
        else:
            v_c__15 = fmin(v_n__5, 0.0)
            v_e__15 = fmax(v_n__5, 0.0)
        conc__15 = (v_max__15 * curvature__15 * f_i__15 + v_c__15 * curv_a__15) / (v_max__15 * curvature__15 - v_c__15)
        ecc__15 = f_i__15 * asymptote__15 - 1.0 / (v_e__15 / ce__15 + 1.0 / (f_i__15 * (asymptote__15 - 1.0)))
        if switch_width__15 > 0.0:
            return__15 = conc__15 + (ecc__15 - conc__15) * 0.5 * (1.0 + tanh(v_n__5 / (switch_width__15 * curvature__15 * v_max__15)))
        else:
            return__15 = where(v_n__5 < 0.0, conc__15, ecc__15)
        y__5 = return__15
        value__16 = p[F_MAX]
        x__17 = fmax(a__2, 1e-12) * y__5
        if 0.0 > 0.0:
            return__17 = 0.5 * (x__17 + sqrt(x__17 * x__17 + 0.0 * 0.0))
        else:
            return__17 = fmax(x__17, 0.0)
        f_ce__5 = value__16 * return__17
        l_opt__19 = p[L_OPT]
        f_max__19 = p[F_MAX]
        slack__19 = p[PE_SLACK]
        max_length__19 = p[PE_MAX]
        width__19 = p[PE_WIDTH]
        return__20 = f_max__19 / ipow((max_length__19 - slack__19) * l_opt__19, 2)
        k0__19 = return__20
        d__19 = l_m__2 - slack__19 * l_opt__19
        if width__19 > 0.0:
            w__19 = width__19 * l_opt__19
            ds__19 = 0.5 * (d__19 + sqrt(d__19 * d__19 + w__19 * w__19))
            return__19 = k0__19 * ds__19 * ds__19
        else:
            return__19 = where(d__19 > 0.0, k0__19 * d__19 * d__19, 0.0)
        return__18 = return__19
        f_pe__5 = return__18
        return__5 = ((f_ce__5 + f_pe__5) * cos_a__5, f_pe__5, f_ce__5)
        f_t__2, f_pe__2, f_ce__2 = return__5
        flag__21 = p[RIGID_TENDON]
        return__21 = flag__21 > 0.5
        rigid__2 = return__21
        f_max__22, toe_strain__22, toe_force__22, stiffness__22, shape__22, exp_shape__22 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
        height__25 = p[PENNATION_H]
        s__25 = height__25 / l_state__2
        return__25 = sqrt(fmax(1.0 - s__25 * s__25, MIN_COSINE * MIN_COSINE))
        return__24 = return__25
        return__23 = (l_mt__1 - l_state__2 * return__24 - p[SE_SLACK]) / p[SE_SLACK]
        eps__22 = return__23
        toe__26 = toe_force__22 / (exp_shape__22 - 1.0) * (exp(shape__22 * fmin(eps__22, toe_strain__22) / toe_strain__22) - 1.0)
        linear__26 = toe_force__22 + stiffness__22 * (eps__22 - toe_strain__22)
        return__26 = where(eps__22 <= 0.0, 0.0, where(eps__22 < toe_strain__22, toe__26, linear__26))
        return__22 = f_max__22 * return__26
        value__27 = where(rigid__2, f_t__2, return__22)
        l_opt__29 = p[L_OPT]
        f_max__29 = p[F_MAX]
        slack__29 = p[PE_SLACK]
        max_length__29 = p[PE_MAX]
        width__29 = p[PE_WIDTH]
        return__30 = f_max__29 / ipow((max_length__29 - slack__29) * l_opt__29, 2)
        k0__29 = return__30
        d__29 = l_state__2 - slack__29 * l_opt__29
        if width__29 > 0.0:
            w__29 = width__29 * l_opt__29
            ds__29 = 0.5 * (d__29 + sqrt(d__29 * d__29 + w__29 * w__29))
            return__29 = k0__29 * ds__29 * ds__29
        else:
            return__29 = where(d__29 > 0.0, k0__29 * d__29 * d__29, 0.0)
        return__28 = return__29
        value__31 = where(rigid__2, f_pe__2, return__28)
        f_max__33, toe_strain__33, toe_force__33, stiffness__33, shape__33, exp_shape__33 = (p[F_MAX], p[SE_TOE_STRAIN], p[SE_TOE_FORCE], p[SE_STIFFNESS], p[SE_SHAPE], p[SE_EXP_SHAPE])
        height__36 = p[PENNATION_H]
        s__36 = height__36 / l_state__2
        return__36 = sqrt(fmax(1.0 - s__36 * s__36, MIN_COSINE * MIN_COSINE))
        return__35 = return__36
        return__34 = (l_mt__1 - l_state__2 * return__35 - p[SE_SLACK]) / p[SE_SLACK]
        eps__33 = return__34
        toe__37 = toe_force__33 / (exp_shape__33 - 1.0) * (exp(shape__33 * fmin(eps__33, toe_strain__33) / toe_strain__33) - 1.0)
        linear__37 = toe_force__33 + stiffness__33 * (eps__33 - toe_strain__33)
        return__37 = where(eps__33 <= 0.0, 0.0, where(eps__33 < toe_strain__33, toe__37, linear__37))
        return__33 = f_max__33 * return__37
        height__39 = p[PENNATION_H]
        s__39 = height__39 / l_state__2
        return__39 = sqrt(fmax(1.0 - s__39 * s__39, MIN_COSINE * MIN_COSINE))
        return__38 = return__39
        value__40 = return__33 / return__38
        l_opt__42 = p[L_OPT]
        f_max__42 = p[F_MAX]
        slack__42 = p[PE_SLACK]
        max_length__42 = p[PE_MAX]
        width__42 = p[PE_WIDTH]
        return__43 = f_max__42 / ipow((max_length__42 - slack__42) * l_opt__42, 2)
        k0__42 = return__43
        d__42 = l_state__2 - slack__42 * l_opt__42
        if width__42 > 0.0:
            w__42 = width__42 * l_opt__42
            ds__42 = 0.5 * (d__42 + sqrt(d__42 * d__42 + w__42 * w__42))
            return__42 = k0__42 * ds__42 * ds__42
        else:
            return__42 = where(d__42 > 0.0, k0__42 * d__42 * d__42, 0.0)
        return__41 = return__42
        return__32 = fmax(value__40 - return__41, 0.0)
        return__2 = (value__27, value__31, where(rigid__2, f_ce__2, return__32))
        return__1 = return__2
        f = return__1
        out[i, 0], out[i, 1], out[i, 2] = (f[0], f[1], f[2])
    return out
