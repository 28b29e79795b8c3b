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
    'models/catalog.py': '0948b0fcfaf05e82',
    'models/stages.py': 'f8eb504d9652fb88',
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
        rigid__6 = value__11 * return__12
        flag__14 = p__1[RIGID_TENDON]
        return__14 = flag__14 > 0.5
        f_max__15, toe_strain__15, toe_force__15, stiffness__15, shape__15, exp_shape__15 = (p__1[F_MAX], p__1[SE_TOE_STRAIN], p__1[SE_TOE_FORCE], p__1[SE_STIFFNESS], p__1[SE_SHAPE], p__1[SE_EXP_SHAPE])
        height__18 = p__1[PENNATION_H]
        s__18 = height__18 / l_m__3
        return__18 = sqrt(fmax(1.0 - s__18 * s__18, MIN_COSINE * MIN_COSINE))
        return__17 = return__18
        return__16 = (l_mt__2 - l_m__3 * return__17 - p__1[SE_SLACK]) / p__1[SE_SLACK]
        eps__15 = return__16
        toe__19 = toe_force__15 / (exp_shape__15 - 1.0) * (exp(shape__15 * fmin(eps__15, toe_strain__15) / toe_strain__15) - 1.0)
        linear__19 = toe_force__15 + stiffness__15 * (eps__15 - toe_strain__15)
        return__19 = where(eps__15 <= 0.0, 0.0, where(eps__15 < toe_strain__15, toe__19, linear__19))
        return__15 = f_max__15 * return__19
        return__6 = where(return__14, rigid__6, return__15)
        l_opt__21 = p__1[L_OPT]
        f_max__21 = p__1[F_MAX]
        slack__21 = p__1[PE_SLACK]
        max_length__21 = p__1[PE_MAX]
        width__21 = p__1[PE_WIDTH]
        return__22 = f_max__21 / ipow((max_length__21 - slack__21) * l_opt__21, 2)
        k0__21 = return__22
        d__21 = l_m__3 - slack__21 * l_opt__21
        if width__21 > 0.0:
            w__21 = width__21 * l_opt__21
            ds__21 = 0.5 * (d__21 + sqrt(d__21 * d__21 + w__21 * w__21))
            return__21 = k0__21 * ds__21 * ds__21
        else:
            return__21 = where(d__21 > 0.0, k0__21 * d__21 * d__21, 0.0)
        return__20 = return__21
        return__23 = p__1[F_MAX] * q1__3 / p__1[Q1_MAX]
        return__3 = (return__6, return__20, return__23)
        return__2 = return__3
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out
