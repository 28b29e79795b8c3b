"""When IPOPT's acceptable level counts as converged: only with every constraint held to ``constr_viol_tol``.

IPOPT stops with ``Solved_To_Acceptable_Level`` after ``acceptable_iter`` (15) iterates within its acceptable
tolerances, whose bound on the constraint violation is ``acceptable_constr_viol_tol`` = 0.01, a hundred times the
``constr_viol_tol`` = 1e-4 that ``Solve_Succeeded`` needs; CasADi counts either as a success. Every caller of
`cafaxc.control.collocation.solve` whose solution is read as converged (the joint solve, the force tracking, the
cyclic stages) applies `acceptable_checked` to IPOPT's answer.
"""
from __future__ import annotations

import numpy as np

ACCEPTABLE_STATUS = "Solved_To_Acceptable_Level"
CONSTRAINT_TOLERANCE = 1e-4  # IPOPT's default constr_viol_tol: a converged solve's constraints hold to it


def largest_violation(sol, opti) -> float:
    """The largest violation max(lower − g, g − upper, 0) of any constraint row of an Opti problem at the point
    ``sol`` (a solution or ``opti.debug``), in the constraints' own units."""
    g, lower, upper = (np.asarray(sol.value(v), float).ravel() for v in (opti.g, opti.lbg, opti.ubg))
    return float(np.max(np.maximum(np.maximum(lower - g, g - upper), 0.0), initial=0.0))


def acceptable_checked(sol, opti, success, status, ipopt_options=None):
    """(success, status) of an IPOPT solve with its acceptable level counted as converged only when every
    constraint holds to ``constr_viol_tol`` (from ``ipopt_options``, default `CONSTRAINT_TOLERANCE`); otherwise
    not converged, the status saying why (``"Solved_To_Acceptable_Level with constraints violated by more than
    0.0001"``). Any other answer is returned as it is."""
    if not (success and status == ACCEPTABLE_STATUS):
        return success, status
    limit = (ipopt_options or {}).get("constr_viol_tol", CONSTRAINT_TOLERANCE)
    if largest_violation(sol, opti) <= limit:
        return True, status
    return False, f"{status} with constraints violated by more than {limit:g}"
