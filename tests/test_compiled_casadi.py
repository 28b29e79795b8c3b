"""CasADi functions compiled by gcc (`cafaxc.control.compiled`): bit for bit the interpreted function, a cache that is
correct cold, warm and damaged, and the joint solve's "compiled" construction on the path of the "mapped" one."""
import shutil

import casadi as ca
import numpy as np
import pytest

from cafaxc.control import compiled as compiled_module
from cafaxc.control.collocation import lagrangian_hessian
from cafaxc.control.compiled import compiled
from cafaxc.engines.disk_cache import CompileCacheWarning

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")


def _function(power=2):
    z = ca.SX.sym("z", 3)
    out = ca.vertcat(ca.exp(z[0]) * ca.tanh(z[1]) ** power, ca.log1p(z[2] ** 2) / (1 + z[0] ** 2), ca.erf(z[1] * z[2]))
    return ca.Function("cafaxc_test_f", [z], [out])


POINT = (np.array([0.3, -1.2, 0.7]),)


def _damage(library, change):
    """The library's file replaced by ``change`` of its bytes (a new file: this process may have the old one mapped,
    and writing into a loaded library in place would change its running code)."""
    data = change(library.read_bytes())
    library.unlink()
    library.write_bytes(data)


def _entries(folder):
    return sorted(p.name for p in folder.iterdir())


def test_a_compiled_function_returns_the_interpreted_values_bit_for_bit(tmp_path):
    f = _function()
    g = compiled(f, POINT, tmp_path)
    assert g.class_name() == "External" and f.class_name() == "SXFunction"
    for x in np.random.default_rng(5).normal(size=(20, 3)):
        assert np.array_equal(np.array(g(x)), np.array(f(x)))
    assert _entries(tmp_path) == [n for n in _entries(tmp_path) if n.startswith("cafaxc_test_f-")]
    assert len(_entries(tmp_path)) == 2  # the library and its checksum


def test_the_lagrangian_hessian_is_the_second_derivative_and_compiles_to_the_same_bits(tmp_path):
    opti = ca.Opti()
    x = opti.variable(4)
    z = ca.SX.sym("z", 2)
    node = ca.Function("node", [z], [ca.vertcat(ca.exp(z[0]) * z[1], ca.sin(z[1]) - z[0] ** 3)])
    opti.minimize(ca.sumsqr(x) + ca.exp(x[0] * x[3]))
    opti.subject_to(ca.vec(node.map(2)(ca.reshape(x, 2, 2))) == 0)
    hessian = lagrangian_hessian(opti)
    rng = np.random.default_rng(2)
    point, lam = rng.normal(size=4), rng.normal(size=4)
    lagrangian = ca.Function("L", [opti.x], [0.7 * opti.f + ca.dot(ca.DM(lam), opti.g)])
    gradient = ca.Function("dL", [opti.x], [ca.gradient(lagrangian(opti.x), opti.x)])
    step = 1e-6  # central differences of the exact gradient: an independent second derivative
    fd = np.column_stack([(np.array(gradient(point + step * e)) - np.array(gradient(point - step * e))).ravel()
                          / (2 * step) for e in np.eye(4)])
    exact = np.array(ca.densify(hessian(point, [], 0.7, lam)))
    np.testing.assert_allclose(exact, np.triu(fd), atol=1e-7)
    fast = compiled(hessian, (point, np.zeros(0), 0.7, lam), tmp_path)
    assert fast.class_name() == "External"
    assert np.array_equal(np.array(ca.densify(fast(point, [], 0.7, lam))), exact)


def test_a_warm_cache_loads_without_compiling_and_a_damaged_one_compiles_again(tmp_path, monkeypatch):
    f = _function()
    compiled(f, POINT, tmp_path)  # cold
    library = next(p for p in tmp_path.iterdir() if p.suffix == ".so")
    calls = []
    real = compiled_module.subprocess.run

    def counted(command, *args, **kwargs):
        calls.append(command)
        return real(command, *args, **kwargs)

    monkeypatch.setattr(compiled_module.subprocess, "run", counted)
    warm = compiled(f, POINT, tmp_path)
    assert [c for c in calls if "-o" in c] == []  # loaded, not compiled
    assert np.array_equal(np.array(warm(POINT[0])), np.array(f(POINT[0])))
    for damage in (lambda b: b[: len(b) // 2], lambda b: b[:100] + bytes([b[100] ^ 0xFF]) + b[101:], lambda b: b""):
        _damage(library, damage)
        calls.clear()
        healed = compiled(f, POINT, tmp_path)
        assert len([c for c in calls if "-o" in c]) == 1  # compiled again, never loaded damaged
        assert np.array_equal(np.array(healed(POINT[0])), np.array(f(POINT[0])))
    library.unlink()  # a checksum without its library
    assert compiled(f, POINT, tmp_path).class_name() == "External"


def test_a_foreign_library_with_a_matching_checksum_is_removed_and_the_interpreted_function_used(tmp_path):
    other, entry = tmp_path / "other", tmp_path / "entry"
    compiled(_function(power=3), POINT, other)  # the same name, other code
    compiled(_function(), POINT, entry)
    foreign = next(p for p in other.iterdir() if p.suffix == ".so")
    target = next(p for p in entry.iterdir() if p.suffix == ".so")
    fresh = tmp_path / "fresh"  # a folder whose library this process has not loaded yet
    fresh.mkdir()
    shutil.copy(foreign, fresh / target.name)
    (fresh / (target.name + ".sha256")).write_text(compiled_module._digest(foreign.read_bytes()) + "\n")
    f = _function()
    with pytest.warns(CompileCacheWarning, match="differs from the uncompiled one"):
        used = compiled(f, POINT, fresh)
    assert used is f
    assert _entries(fresh) == []


def test_without_gcc_or_with_a_failing_compiler_the_interpreted_function_is_used(tmp_path, monkeypatch):
    f = _function()
    monkeypatch.setattr(compiled_module.shutil, "which", lambda name: None)
    with pytest.warns(CompileCacheWarning, match="no gcc on PATH"):
        assert compiled(f, POINT, tmp_path) is f
    monkeypatch.undo()
    monkeypatch.setattr(compiled_module, "COMPILER_FLAGS", ("-fPIC", "-shared", "--no-such-option"))
    with pytest.warns(CompileCacheWarning, match="could not be compiled"):
        assert compiled(f, POINT, tmp_path) is f
    assert [p for p in tmp_path.iterdir() if p.suffix == ".so"] == []


def test_the_compiled_construction_follows_the_mapped_path_cold_warm_and_damaged(tmp_path, monkeypatch):
    # the compiled Hessian is the mapped construction's bit for bit, so IPOPT takes the same steps: the same iterates,
    # iteration count and optimum, whether the library is compiled now, loaded from the cache or rebuilt after damage
    from cafaxc.control.redundancy import solve_joints
    from test_redundancy import _two_joint_problem

    monkeypatch.setattr(compiled_module, "cache_folder", lambda: tmp_path)
    problem, _ = _two_joint_problem("cafaxc")
    mapped = solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, construction="mapped")
    assert mapped.converged, mapped.status
    runs = [solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, construction="compiled")]  # cold
    assert [p.suffix for p in sorted(tmp_path.iterdir())] == [".so", ".sha256"]
    runs.append(solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, construction="compiled"))  # warm
    library = next(p for p in tmp_path.iterdir() if p.suffix == ".so")
    _damage(library, lambda b: b[:-4096])
    runs.append(solve_joints(problem, "cafaxc", dt=0.02, reserve_weight=1e4, construction="compiled"))  # damaged
    for run in runs:
        assert run.converged and run.iterations == mapped.iterations, (run.status, run.iterations)
        assert np.array_equal(run.excitation, mapped.excitation)
        assert np.array_equal(run.states, mapped.states)
        assert np.array_equal(run.reserves, mapped.reserves)


def test_a_solver_that_cannot_be_built_raises_its_own_error_not_a_failed_solve():
    # derivatives that do not fit the problem (here a Jacobian of another size; CasADi's detect_simple_bounds with a
    # given Jacobian is another case) stop the set-up before IPOPT runs: that error, not "not solved yet" from Opti
    from cafaxc.control.collocation import solve

    opti = ca.Opti()
    x = opti.variable(2)
    opti.minimize(ca.sumsqr(x))
    opti.subject_to(x[0] + x[1] == 1)
    z = ca.SX.sym("z", 3)
    wrong = ca.Function("nlp_jac_g", [z, ca.SX.sym("p", 0)], [z[0], ca.jacobian(z[0], z)], ["x", "p"],
                        ["g", "jac_g_x"])
    with pytest.raises(RuntimeError) as caught:
        solve(opti, expand=False, jacobian=wrong)
    assert "not solved" not in str(caught.value)
    sol, success, status, iterations, _ = solve(opti, expand=False)  # the same problem, built: solved
    assert success and status == "Solve_Succeeded" and np.allclose(sol.value(x), [0.5, 0.5])
