# generated from the files in SOURCES below by python -m cafaxc.engines.generate -- do not edit
"""Compiled entries of the model 'huxley'.

The equations, the integrator and the stage functions, flattened (`cafaxc.engines.flatten`) at build time;
docs/design.md §8 says how to read them.
"""
import numpy as _np
import numba as _numba
from cafaxc.ops import register_jitable as _register_jitable
from cafaxc.ops import borrowed
from cafaxc.ops import empty
from cafaxc.ops import exp
from cafaxc.ops import fmax
from cafaxc.ops import fmin
from cafaxc.ops import ipow
from cafaxc.ops import sqrt
from cafaxc.ops import where

SOURCES = {  # SHA-256 (16 hex digits) of each file these kernels were generated from
    'engines/codegen.py': '28de142e31a9ed08',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/kernel_specs.py': 'b925187518475d1f',
    'equations/elements.py': '280df46dd6b4e2cc',
    'equations/pennation.py': '31fead14f3417535',
    'models/catalog.py': '09ccf7487811cef6',
    'models/stages.py': '554aba5630530bd4',
    'ops.py': 'b253f28d884025ba',
}
BOUND = ()  # names the loader binds (values without a source form)
F_MAX = 0
L_OPT = 1
MIN_COSINE = 0.1
PENNATION_H = 34
PE_MAX = 9
PE_SLACK = 8
PE_WIDTH = 35
Q1_MAX = 25
RIGID_TENDON = 37
SE_EXP_SHAPE = 36
SE_SHAPE = 14
SE_SLACK = 10
SE_STIFFNESS = 13
SE_TOE_FORCE = 12
SE_TOE_STRAIN = 11
_DM_L = 4
_DM_Q1 = 2


@_numba.njit(cache=True, parallel=False, nogil=True, error_model='numpy')
def forces_table(x_out, p, l_mt):
    out = empty((x_out.shape[0], 3))
    x_out__1 = x_out
    p__1 = p
    x_out__1, p__1 = (borrowed(x_out__1), borrowed(p__1))
    for i__1 in range(x_out__1.shape[0]):
        x__2 = x_out__1[i__1]
        l_mt__2 = l_mt[i__1]
        l_state__3 = x__2[_DM_L]
        q1__3 = x__2[_DM_Q1]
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
