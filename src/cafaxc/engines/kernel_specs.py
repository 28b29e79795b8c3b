"""What each compiled entry is: plain functions over a model's stages and the integrator (`model_kernels`).

`cafaxc.engines.generate` writes them, flattened, as the kernel modules of `cafaxc.engines.generated` (and
`cafaxc.engines.compiled.user_module` those of a user model): nothing here is compiled as it stands. The system
callbacks evaluate the piecewise inputs (excitation, MTU path) and call the model's right-hand side;
``simulate_*`` is the model's `integrator` itself, ``batch_*`` call it in parallel loops.
"""
import numba
import numpy as np

from ..ops import borrowed, register_jitable
from ..equations.segment import segment_acceleration, segment_mtu_length
from ..models.layout import L_MT0, MOMENT_ARM, SWITCH_WIDTH
from ..models.stages import activation_segment, se_force_newton
from .code_key import Uncacheable, code_key
from .dopri import integrator
from .kernel_io import BatchOutput, KernelInputs, RunTables
from .kernels import Kernel


@register_jitable
def piece_at(breaks, t, t_lo):
    """Index of the polynomial piece valid at t inside a segment starting at t_lo (right limit at t_lo, left after)."""
    lo = 0
    hi = breaks.size  # invariant: breaks[lo] is at or before t (or lo = 0), breaks[hi] after it
    right = t <= t_lo
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if breaks[mid] < t or (right and breaks[mid] == t):
            lo = mid
        else:
            hi = mid
    return lo


@register_jitable
def eval_piece(breaks, coef, t, t_lo):
    """Value and time derivative of a piecewise cubic at t."""
    k = piece_at(breaks, t, t_lo)
    s = t - breaks[k]
    value = coef[k, 0] + s * (coef[k, 1] + s * (coef[k, 2] + s * coef[k, 3]))
    slope = coef[k, 1] + s * (2.0 * coef[k, 2] + 3.0 * s * coef[k, 3])
    return value, slope


@register_jitable
def constant_on(breaks, coef, t_lo, t_hi):
    """(True, value) if the piecewise cubic is one constant on (t_lo, t_hi) (times in s) by its coefficients.

    Else (False, 0.0); ``value`` is in the unit of the pieces (the excitation: dimensionless). One return, at the
    end, so that `cafaxc.engines.flatten` inlines it.
    """
    first = piece_at(breaks, t_lo, t_lo)
    last = piece_at(breaks, t_hi, t_lo)
    value = coef[first, 0]
    constant = True
    for k in range(first, last + 1):
        if coef[k, 0] != value or coef[k, 1] != 0.0 or coef[k, 2] != 0.0 or coef[k, 3] != 0.0:
            constant = False
            break
    return constant, value if constant else 0.0


@register_jitable
def fill_nan(rows):
    """Every entry of the 2-D table ``rows`` set to NaN (a batch member's state rows before its integration)."""
    for j in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            rows[j, k] = np.nan


def _driven(index):
    """The ``driven`` callback of `dopri5` for a model whose excitation drives the activation state ``index``.

    Over a segment on which the excitation is one constant and the τ switch is sharp (docs/model.md §3.2), it returns
    (index, target, τ) from `activation_segment`; otherwise (−1, 0, 1) and the state is integrated.
    """

    def driven(t_lo, t_hi, x, p, inp):
        if p[SWITCH_WIDTH] == 0.0:
            constant, u = constant_on(inp.u_breaks, inp.u_coefficients, t_lo, t_hi)
            if constant:
                target, tau = activation_segment(u, x[index], p)
                return index, target, tau
        return -1, 0.0, 1.0

    driven.__name__ = driven.__qualname__ = f"driven_{index}"
    return register_jitable(driven)


@register_jitable
def never_driven(t_lo, t_hi, x, p, inp):
    """The ``driven`` callback of a model whose activation has no closed form (every state integrated)."""
    return -1, 0.0, 1.0


def _prescribed_system(rhs, name):
    """System with the MTU length a known function of time (registered as ``system_<name>``)."""

    def system(t, t_lo, x, p, inp, out):
        u, _ = eval_piece(inp.u_breaks, inp.u_coefficients, t, t_lo)
        l_mt, v_mt = eval_piece(inp.mtu_breaks, inp.mtu_coefficients, t, t_lo)
        d = rhs(x, p, u, l_mt, v_mt)
        for i in range(len(d)):
            out[i] = d[i]

    return _unique(system, name)


def _unique(fn, name):
    """Register a generated callback under a name of its own: numba otherwise conflates closures of one qualname."""
    fn.__name__ = fn.__qualname__ = f"{fn.__name__}_{name}"
    return register_jitable(fn)


def _segment_system(rhs, n_muscle, name):
    """System with the joint angle (rad) and angular velocity as the last two states, moved by R F_T (registered
    as ``segment_system_<name>``)."""

    def segment_system(t, t_lo, x, p, inp, out):
        u, _ = eval_piece(inp.u_breaks, inp.u_coefficients, t, t_lo)
        seg = inp.segment
        angle = x[n_muscle]
        omega = x[n_muscle + 1]
        l_mt = segment_mtu_length(angle, p[L_MT0], p[MOMENT_ARM])
        v_mt = p[MOMENT_ARM] * omega
        d = rhs(x, p, u, l_mt, v_mt)
        for i in range(len(d)):
            out[i] = d[i]
        f_se = se_force_newton(l_mt, x[n_muscle - 1], p)
        out[n_muscle] = omega
        out[n_muscle + 1] = segment_acceleration(angle, f_se, p[MOMENT_ARM], seg[0], seg[1], seg[2])

    return _unique(segment_system, name)


def system_for(model, segment):
    """The (uncompiled, plain-Python) system callback of ``model``; numba compiles the same function."""
    name = f"{model.rhs.__name__}_{model_key(model)[0]}"
    return _segment_system(model.rhs, model.n_states, name) if segment else _prescribed_system(model.rhs, name)


_CALLBACKS = {}  # callbacks by (model_key, ...): one function per model, whatever the entries that call it
_MODEL_KEYS = {}  # id(model) -> (model, its key): the model is kept, so its id is never another object's


def model_key(model):
    """(key, cacheable) of the code ``model``'s compiled entries run: `cafaxc.engines.code_key.code_key` of its
    right-hand side, forces, kept functions, its class's compiled functions and the structure `_build` compiles in
    (states, relaxation rows, closed-form activation), never its name.

    ``cacheable`` is False for a model whose functions reach a value without stable content: its key is then
    unique to this process and its entries are never written to numba's disk cache.
    """
    known = _MODEL_KEYS.get(id(model))
    if known is not None and known[0] is model:
        return known[1]
    own = model.muscle_class
    compiled_by_class = (model.velocity_forces,) if own is None else (own.velocity_forces, own.compiled_rest)
    try:
        key = (code_key(model.rhs, model.forces, model.kept, compiled_by_class, model.state_names,
                        model.activation_states, model.relaxations, model.closed_form_activation, model.distribution),
               True)
    except Uncacheable:
        key = (f"process{len(_MODEL_KEYS)}", False)
    _MODEL_KEYS[id(model)] = (model, key)
    return key


def model_kernels(model):
    """Every compiled entry of ``model`` as `Kernel` specs (what `cafaxc.engines.generate` writes into its module):
    the four `Entries` on a prescribed path and on a moving segment, the forces table, and for a muscle class
    the velocity forces table and the compiled rest state when it has them (the forces table only for a model
    without a right-hand side, the Huxley distribution)."""
    if model.rhs is None:  # the Huxley distribution: its own integrator (the shared kernels), its forces here
        return [_forces_kernel(model)]
    kernels = [*_segment_kernels(model, False), *_segment_kernels(model, True), _forces_kernel(model)]
    own = model.muscle_class
    if model.forces_with_velocity is not None:
        kernels.append(_velocity_forces_kernel(model))
    if own is not None and own.compiled_rest is not None:
        kernels.append(_rest_kernel(model))
    return kernels


def _segment_kernels(model, segment):
    """The four entry kinds of ``model`` on one MTU kind, as `Kernel` specs: simulate, batch, evaluate, batch_each."""
    system = system_for(model, segment)
    relax = model.relaxations  # a compile-time constant of the entries
    driven = (_driven(model.state_names.index(model.activation_states[0])) if model.closed_form_activation
              else never_driven)
    tag = f"{model.name}_{'segment' if segment else 'prescribed'}_{model_key(model)[0]}"
    finish = _finish(model, segment)

    # The single run's entry is the integrator itself, not a wrapper calling it (numba would otherwise also compile,
    # optimise and machine-code the integrator with the whole right-hand side as a function of its own). Its caller
    # allocates the outputs: x_out (NaN), stats (zero) and out = RunTables(l_mt, forces), filled by `_finish`.
    simulate = integrator(system, relax, driven, finish, "simulate")
    integrate_finish = register_jitable(integrator(system, relax, driven, finish, f"dopri5_finish_{tag}"))

    def batch(x0s, t_out, segments, smooth, ps, inp, mtu_coefficients, rtol, atol, h_max, max_steps, x_out, l_mt,
              forces):
        # member i runs on its own MTU path: inp with the MTU coefficients replaced by mtu_coefficients[i]; a member
        # that succeeds fills its rows of the states table x_out (m, n_t, n_x), of the MTU lengths (moving segment;
        # given for a prescribed path) and of the forces table (m, n_t, 3) while its states are still in cache. The
        # caller allocates the three tables; each member's state rows start as NaN inside the parallel loop (no
        # serial pass over the whole table before it).
        m = ps.shape[0]
        status = np.zeros(m, np.int64)
        t_fail = np.zeros(m)
        stats = np.zeros((m, 3), np.int64)
        for i in numba.prange(m):
            rows = x_out[i]
            fill_nan(rows)
            member_inp = KernelInputs(inp.u_breaks, inp.u_coefficients, inp.mtu_breaks, mtu_coefficients[i],
                                      inp.segment)
            end = integrate_finish(x0s[i], t_out, segments, smooth, ps[i], member_inp, rtol, atol, h_max, max_steps,
                                   rows, stats[i], RunTables(l_mt[i], forces[i]))
            status[i] = end.status
            t_fail[i] = end.t
        return BatchOutput(status, t_fail, stats)

    def batch_each(x0s, t_out, segments, smooth, seg_off, ps, u_breaks, u_coef, u_off, m_breaks, m_coef, m_off,
                   seg_vecs, rtol, atol, h_max, max_steps, x_out, l_mt, forces):
        # member i runs on its own inputs: rows u_off[i]:u_off[i+1] of the stacked excitation pieces, rows
        # m_off[i]:m_off[i+1] of the stacked MTU-path pieces, segments[seg_off[i]:seg_off[i+1]] as segment
        # boundaries (smooth[seg_off[i]:seg_off[i+1]] their flags); a member that succeeds fills its rows of the
        # states table x_out, of the MTU lengths (moving segment; given for a prescribed path) and of the forces
        # table (m, n_t, 3), the three allocated by the caller; its state rows start as NaN, as in `batch`
        m = ps.shape[0]
        status = np.zeros(m, np.int64)
        t_fail = np.zeros(m)
        stats = np.zeros((m, 3), np.int64)
        for i in numba.prange(m):
            rows = x_out[i]
            fill_nan(rows)
            member_inp = KernelInputs(u_breaks[u_off[i]:u_off[i + 1]], u_coef[u_off[i]:u_off[i + 1]],
                                      m_breaks[m_off[i]:m_off[i + 1]], m_coef[m_off[i]:m_off[i + 1]], seg_vecs[i])
            lo, hi = seg_off[i], seg_off[i + 1]
            end = integrate_finish(x0s[i], t_out, segments[lo:hi], smooth[lo:hi], ps[i], member_inp, rtol, atol,
                                   h_max, max_steps, rows, stats[i], RunTables(l_mt[i], forces[i]))
            status[i] = end.status
            t_fail[i] = end.t
        return BatchOutput(status, t_fail, stats)

    def evaluate(t, x, p, inp):
        out = np.empty(x.size)
        system(t, t, x, p, inp, out)
        return out

    # the right-hand side is called at three places of the integrator: compiled once, as a function of its own
    keep = (system, *model.kept)
    kind = "segment" if segment else "prescribed"
    return [Kernel(f"{fn.__name__}_{kind}", fn, parallel, keep)
            for fn, parallel in ((simulate, False), (batch, True), (evaluate, False), (batch_each, True))]


def _finish(model, segment):
    """After a successful run, with ``out`` a `RunTables`: a moving segment's ℓ_MT (m) at the output times (given
    for a prescribed path), then the forces table (n_t, 3) of F_se, F_pe, F_ce (N)."""
    key = (model_key(model), segment, "finish")
    if key not in _CALLBACKS:
        fill = _forces_fill(model)
        n_muscle = model.n_states

        def finish(x_out, p, out):
            l_mt, forces = out.l_mt, out.forces
            if segment:
                for i in range(x_out.shape[0]):
                    l_mt[i] = segment_mtu_length(x_out[i, n_muscle], p[L_MT0], p[MOMENT_ARM])
            fill(x_out, p, l_mt, forces)

        finish.__name__ = finish.__qualname__ = (f"finish_{model.name}_{'segment' if segment else 'prescribed'}_"
                                                 f"{model_key(model)[0]}")
        _CALLBACKS[key] = register_jitable(finish)
    return _CALLBACKS[key]


def _forces_fill(model):
    """The compiled loop writing (F_se, F_pe, F_ce) of each output row into a table (one per model)."""
    key = (model_key(model), "fill")
    if key not in _CALLBACKS:
        forces = model.forces

        def fill(x_out, p, l_mt, out):
            x_out, p = borrowed(x_out), borrowed(p)  # rows and parameters without reference counting per row
            for i in range(x_out.shape[0]):
                f = forces(x_out[i], p, l_mt[i])
                out[i, 0], out[i, 1], out[i, 2] = f[0], f[1], f[2]

        _CALLBACKS[key] = _unique(fill, f"{forces.__name__}_{model_key(model)[0]}")
    return _CALLBACKS[key]


def _forces_kernel(model):
    fill = _forces_fill(model)

    def forces_table(x_out, p, l_mt):
        out = np.empty((x_out.shape[0], 3))
        fill(x_out, p, l_mt, out)
        return out

    return Kernel("forces_table", forces_table, keep=model.kept)


def _velocity_forces_kernel(model):
    forces = model.forces_with_velocity

    def velocity_forces_table(x_out, p, l_mt, v_mt):
        out = np.empty((x_out.shape[0], 3))
        for i in range(x_out.shape[0]):
            f = forces(x_out[i], p, l_mt[i], v_mt[i])
            out[i, 0], out[i, 1], out[i, 2] = f[0], f[1], f[2]
        return out

    return Kernel("velocity_forces_table", velocity_forces_table, keep=model.kept)


def _rest_kernel(model):
    rest = model.muscle_class.compiled_rest
    n = model.n_states

    def rest_state(p, l_mt, v_mt, u):
        out = np.empty(n)
        rest(p, l_mt, v_mt, u, out)
        return out

    return Kernel("rest_state", rest_state, keep=model.kept)


def tabulate_each(breaks, coef, off, t, out):
    """Values of stacked piecewise cubics at shared times (one pass per member over its breaks).

    Member i's pieces are rows off[i]:off[i+1] of ``breaks`` (s) and ``coef`` (n, 4); ``out[i, j]`` is its value
    at t[j] by the rule of `cafaxc.inputs.Piecewise` (the piece with the last break at or before t,
    c0 + s (c1 + s (c2 + s c3)), s = t − break: the same operations, hence the same bits, as NumPy's evaluation).
    """
    for i in range(off.size - 1):
        b = breaks[off[i]:off[i + 1]]
        c = coef[off[i]:off[i + 1]]
        k = 0
        for j in range(t.size):
            if t[j] < b[k]:  # t went back (never for output times): search from the first piece
                k = 0
            while k + 1 < b.size and b[k + 1] <= t[j]:
                k += 1
            s = t[j] - b[k]
            out[i, j] = c[k, 0] + s * (c[k, 1] + s * (c[k, 2] + s * c[k, 3]))
