"""Where the joint solve's Lagrangian curvature lives: per constraint kind and state (issue 17, goal row 1).

Run: ``python benchmarks/diagnose_curvature.py [--data DIR] [--iterations 40] [--t1 1.0] [--dt 0.02]
[--moment-ratios]``.

The 18 CaFaXC muscles of Gait10dof18musc over 0.62–``--t1`` s (``cafaxc.opensim.solve``'s defaults) are solved for
``--iterations`` IPOPT iterations; at that iterate, with IPOPT's multipliers λ, the Hessian of λ_kᵀ g_k is built for
each kind k of constraint (`cafaxc.control.redundancy.ConstraintViolations` kinds: the dynamics defects, the
contraction residuals, the moment balance, the first node, the closure's bound, ...) and printed with its largest
entry, its extreme eigenvalues (SciPy's Lanczos, ``eigsh``) and the pairs of variables (a state of the nodes ``X``
or of the mid-points ``Xm``, the excitations ``U``, the fibre velocities ``W``/``Wm``, the reserves ``R``) that hold
most of it; then the objective's Hessian for scale. A negative eigenvalue far larger than the objective's curvature
is what IPOPT's inertia correction must add back (the ``lg(rg)`` column of its log). The problem is captured by
wrapping `cafaxc.control.redundancy.solve` (the IPOPT call) and `Opti.variable` (the variables, in the order
`solve_joints` declares them: X, U, R, W, Wm, Xm, and with ``--moment-ratios`` the lifted form's ratios P, Pm at the
nodes and mid-points, rows p̃ of each muscle then s̃).

Measured (24 Dec, afternoon, ``--iterations 40 --t1 1.0``): docs/guide/opensim.md, "Where the curvature is".
"""
import contextlib

import casadi as ca
import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh

from benchtools import Parser, check_spacing, data_folder, number, one_line_errors
from cafaxc.control import redundancy
from cafaxc.opensim import solve

T0 = 0.62
TAGS = ("X", "U", "R", "W", "Wm", "Xm", "P", "Pm")  # solve_joints' variables in their order of declaration (implicit)


@contextlib.contextmanager
def capturing(iterations=None):
    """While open, the yielded dict records every `Opti.variable` declared (``"variables"``, in order), and of the
    last IPOPT call of `cafaxc.control.redundancy.solve_joints` its Opti (``"opti"``), IPOPT's solution object
    (``"sol"``) and the constraint blocks of `_violations` (``"blocks"``); with ``iterations``, each IPOPT call stops
    after that many iterations."""
    captured = {"variables": []}
    plain_variable, plain_solve, plain_violations = ca.Opti.variable, redundancy.solve, redundancy._violations

    def variable(self, *shape):
        v = plain_variable(self, *shape)
        captured["variables"].append(v)
        return v

    def limited_solve(opti, max_iterations, *args, **kwargs):
        out = plain_solve(opti, max_iterations if iterations is None else iterations, *args, **kwargs)
        captured["opti"], captured["sol"] = opti, out[0]
        return out

    def violations(values, lower, upper, blocks, *args):
        captured["blocks"] = blocks
        return plain_violations(values, lower, upper, blocks, *args)

    ca.Opti.variable, redundancy.solve, redundancy._violations = variable, limited_solve, violations
    try:
        yield captured
    finally:
        ca.Opti.variable, redundancy.solve, redundancy._violations = plain_variable, plain_solve, plain_violations


def captured_problem(files, t1, dt, iterations, moment_ratios=False):
    """(Opti, its variables, the constraint blocks, the solution) after ``iterations`` IPOPT iterations."""
    with capturing(iterations) as captured:
        result = solve(*files, model="cafaxc", t0=T0, t1=t1, dt=dt, ipopt_options={"mu_strategy": "adaptive"},
                       moment_ratios=moment_ratios)
    return captured["opti"], captured["variables"], captured["blocks"], result.solution


def labels_of(opti, variables, state_names):
    """A label per NLP variable: the tag of its matrix, with the state name for X and Xm."""
    labels = np.array(["?"] * opti.nx, dtype=object)
    for v, tag in zip(variables, TAGS):
        J = ca.Function("j", [opti.x], [ca.jacobian(ca.vec(v), opti.x)])(ca.DM.zeros(opti.nx))
        rows, cols = sp.csc_matrix(J.sparse()).nonzero()
        cols = cols[np.argsort(rows)]
        for k, col in enumerate(cols):
            if tag in ("X", "Xm"):
                labels[col] = f"{tag}:{state_names[(k % v.shape[0]) % len(state_names)]}"
            elif tag in ("P", "Pm"):  # p̃ of each muscle, then s̃
                labels[col] = f"{tag}:{'p' if k % v.shape[0] < v.shape[0] // 2 else 's'}"
            else:
                labels[col] = tag
    return labels


def report(H, labels, name, largest_multiplier, x=None, names=()):
    """Print the curvature of one Hessian (scipy COO); with ``x`` and the state ``names``, also Q0 / Q̂0 of the
    muscle and node of its five largest entries on cross-bridge moments."""
    if H.nnz == 0:
        print(f"{name:15s} linear")
        return
    low = eigsh(H.tocsc(), k=1, which="SA", return_eigenvectors=False, maxiter=5000)[0]
    high = eigsh(H.tocsc(), k=1, which="LA", return_eigenvectors=False, maxiter=5000)[0]
    print(f"{name:15s} |λ| ≤ {largest_multiplier:9.3g}   max |H| {np.abs(H.data).max():9.3g}   "
          f"eigenvalues [{low:10.3g}, {high:10.3g}]")
    pairs = {}
    for r, c, v in zip(H.row, H.col, H.data):
        key = tuple(sorted((labels[r], labels[c])))
        pairs[key] = pairs.get(key, 0.0) + abs(v)
    total = sum(pairs.values())
    for key, v in sorted(pairs.items(), key=lambda kv: -kv[1])[:3]:
        print(f"{'':17s}{key[0]} × {key[1]}: {100 * v / total:.0f} % of Σ|H|")
    if x is not None:
        q0 = []
        for entry in np.argsort(np.abs(H.data))[::-1]:
            state = labels[H.row[entry]].partition(":")[2]
            if state in ("Q0", "Q1", "Q2"):  # the muscle's Q0 sits (index of state − index of Q0) variables before
                q0.append(x[H.row[entry] - names.index(state) + names.index("Q0")])
            if len(q0) == 5:
                break
        if q0:
            print(f"{'':17s}Q0 / Q̂0 at the five largest entries: {', '.join(f'{v:.2g}' for v in q0)}")


@one_line_errors
def main():
    parser = Parser(prog="diagnose_curvature.py", description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=None, help="data directory (default: CAFAXC_DATA, then ../shared/data)")
    parser.add_argument("--iterations", type=number("--iterations", int, positive=True), default=40,
                        help="IPOPT iterations before the Hessians are built")
    parser.add_argument("--t1", type=number("--t1"), default=1.0, help="end of the window, s (from 0.62 s)")
    parser.add_argument("--dt", type=number("--dt", positive=True), default=0.02, help="node spacing, s")
    parser.add_argument("--moment-ratios", action="store_true", help="the lifted form of the DM closure")
    args = parser.parse_args()
    if not args.t1 > T0:
        parser.error(f"--t1 must be after the window's start, {T0:g} s, got '{args.t1:g}'")
    check_spacing(parser, args.dt, T0, args.t1)
    gait = data_folder(parser, args.data) / "opensim" / "gait10dof18musc"
    files = [gait / "subject01.osim", gait / "subject01_walk_IK.mot", gait / "subject01_walk_ID.sto"]
    opti, variables, blocks, solution = captured_problem(files, args.t1, args.dt, args.iterations,
                                                         args.moment_ratios)
    point = opti.debug
    x = np.array(point.value(opti.x)).ravel()
    multipliers = np.array(point.value(opti.lam_g)).ravel()
    labels = labels_of(opti, variables, solution.state_names)
    symbols = ca.SX.sym("x", opti.nx)
    constraints = ca.Function("g", [opti.x], [opti.g]).expand()(symbols)
    objective = ca.Function("f", [opti.x], [opti.f]).expand()(symbols)
    print(f"0.62–{args.t1} s, dt {args.dt} s, after {args.iterations} IPOPT iterations ({solution.status}); "
          f"{opti.nx} variables, {opti.ng} constraints")
    kinds = {}
    for kind, first, last, _layout, _extra in blocks:
        kinds.setdefault(kind, np.zeros(opti.ng))[first:last] = 1.0
    for kind, mask in kinds.items():
        weighted = ca.dot(ca.DM(multipliers * mask), constraints)
        H = ca.Function("h", [symbols], [ca.hessian(weighted, symbols)[0]])(x)
        report(sp.coo_matrix(H.sparse()), labels, kind, np.abs(multipliers * mask).max(), x,
               solution.state_names)
    q0 = np.array([x[i] for i, label in enumerate(labels) if label in ("X:Q0", "Xm:Q0")])
    print(f"{'':17s}Q0 / Q̂0 over every node and mid-point: median {np.median(q0):.2g}, "
          f"{100 * np.mean(q0 < 0.01):.0f} % below 0.01")
    H = ca.Function("h", [symbols], [ca.hessian(objective, symbols)[0]])(x)
    report(sp.coo_matrix(H.sparse()), labels, "objective", 1.0)


if __name__ == "__main__":
    main()
