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
    'engines/codegen.py': '35f76d23326870ec',
    'engines/flatten.py': 'e7072c2d3adfcbd7',
    'engines/kernel_specs.py': 'fe08ce91a1bdd6da',
    'equations/elements.py': 'd7f065ff659bb4b2',
    'equations/pennation.py': '31fead14f3417535',
    'models/catalog.py': 'caac419be6409e0d',
    'models/stages.py': 'f65d517333d97025',
    'ops.py': 'd2d0613e8d4c8262',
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
        l_m__3 = x__2[_DM_L]
        q1__3 = x__2[_DM_Q1]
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
        return__13 = p__1[F_MAX] * q1__3 / p__1[Q1_MAX]
        return__3 = (return__4, return__10, return__13)
        return__2 = return__3
        f__1 = return__2
        out[i__1, 0], out[i__1, 1], out[i__1, 2] = (f__1[0], f__1[1], f__1[2])
    return out
