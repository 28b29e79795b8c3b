"""Where the first call of a fresh installation goes (issue 9 §6: ≤ 3 s with an empty compile cache).

Run: ``python benchmarks/bench_first_call.py`` (runs itself in fresh interpreters: one with an empty numba cache,
one with the cache that run filled). Prints the wall and cpu time of ``import cafaxc`` and of the first
``simulate('cafaxc', 'human-quadriceps', Step())``, then for the empty-cache run the cpu time of every function
numba compiled (its own time: nested compiles subtracted), the split into numba passes (type inference,
lowering to LLVM IR) and LLVM (optimising and JIT-compiling each library: the entry's and every callee's), and the
time outside numba (the kernels are generated files, `cafaxc.engines.generated`: nothing is flattened at run
time; last, the cpu of ``import scipy.optimize``, whose root finders the preset's derived values need in both first calls).
CPU times are less distorted by other load than wall times; compare runs on a quiet machine.
"""
import os
import subprocess
import sys
import tempfile
import time
from collections import defaultdict

CALL = "cafaxc.simulate('cafaxc', 'human-quadriceps', cafaxc.Step())"


def _child(report):
    w0, c0 = time.perf_counter(), time.process_time()
    import cafaxc

    w1, c1 = time.perf_counter(), time.process_time()
    from numba.core import codegen, event

    stack = []  # frames [kind, name, cpu at start, cpu of nested frames]
    own_fn, own_pass, llvm = defaultdict(float), defaultdict(float), defaultdict(float)

    class Listener(event.Listener):
        def on_start(self, ev):
            name = ev.data["dispatcher"].py_func.__qualname__ if ev.kind == "numba:compile" else \
                ev.data["name"].split(" [")[0]
            stack.append([ev.kind, name, time.process_time(), 0.0])

        def on_end(self, ev):
            kind, name, start, nested = stack.pop()
            spent = time.process_time() - start
            if stack:
                stack[-1][3] += spent
            own = spent - nested
            if kind == "numba:run_pass":
                own_pass[name] += own
                function = next((f[1] for f in reversed(stack) if f[0] == "numba:compile"), "?")
                own_fn[function] += own
            else:
                own_fn[name] += own

    listener = Listener()
    event.register("numba:compile", listener)
    event.register("numba:run_pass", listener)
    libraries = defaultdict(int)
    for method in ("finalize", "add_ir_module"):  # LLVM work: parse + optimise each module; optimise + JIT each library
        original = getattr(codegen.CPUCodeLibrary, method)

        def timed(self, *args, _original=original, _method=method, **kwargs):
            start = time.process_time()
            try:
                return _original(self, *args, **kwargs)
            finally:
                key = _method
                if _method == "finalize":  # an entry point's library, or a callee's (linked into its caller)
                    key = "finalize entry" if "simulate_" in self.name else "finalize callee"
                    libraries[key] += 1
                llvm[key] += time.process_time() - start

        setattr(codegen.CPUCodeLibrary, method, timed)

    w_call, c_call = time.perf_counter(), time.process_time()
    exec(CALL, {"cafaxc": cafaxc})
    w2, c2 = time.perf_counter(), time.process_time()
    print(f"import cafaxc: {w1 - w0:.2f} s wall, {c1 - c0:.2f} s cpu")
    print(f"first call: {w2 - w_call:.2f} s wall, {c2 - c_call:.2f} s cpu" + ("   (goal ≤ 3 s, empty cache)" if report
                                                                            else ""))
    print(f"import cafaxc → first result: {w2 - w0:.2f} s wall, {c2 - c0:.2f} s cpu"
          + ("" if report else "   (goal ≤ 0.8 s, filled cache)"))
    if not report:
        return
    compiled_cpu = sum(own_fn.values())
    print(f"  inside numba compilation: {compiled_cpu:.2f} s cpu; outside (set-up, cache look-up, run): "
          f"{c2 - c_call - compiled_cpu:.2f} s cpu")
    print(f"  LLVM (parse + optimise modules, optimise + JIT libraries): {sum(llvm.values()):.2f} s cpu; "
          f"numba passes: " + ", ".join(f"{n} {c:.2f}" for n, c in sorted(own_pass.items(), key=lambda x: -x[1])[:4]))
    print(f"  LLVM split: modules parsed + function passes {llvm['add_ir_module']:.2f}; finalised (callees linked in, "
          f"optimised, machine code): entries {llvm['finalize entry']:.2f} ({libraries['finalize entry']} libraries), "
          f"callees {llvm['finalize callee']:.2f} ({libraries['finalize callee']} libraries; numba finalises every "
          f"callee's library too, before linking it into its caller, where it is optimised again: the flattened "
          f"right-hand side and numba's allocator)")
    print(f"  functions compiled: {len(own_fn)}; the largest (own cpu, s):")
    for name, cpu in sorted(own_fn.items(), key=lambda x: -x[1])[:15]:
        print(f"    {cpu:6.3f}  {name}")


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        _child(sys.argv[2] == "report")
        return
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    with tempfile.TemporaryDirectory() as cache:
        for label, report in (("empty numba cache", "report"), ("cache filled by that run", "quiet")):
            print(f"## {label}")
            subprocess.run([sys.executable, __file__, "--child", report], env={**env, "NUMBA_CACHE_DIR": cache},
                           check=True)
    # part of both first calls' set-up: SciPy's root finders for the preset's derived values (q_hat, sigma, l_M0)
    probe = ("import time, cafaxc; c = time.process_time(); import scipy.optimize; "
             "print(f'## of the set-up: import scipy.optimize {time.process_time() - c:.2f} s cpu')")
    subprocess.run([sys.executable, "-c", probe], env=env, check=True)


if __name__ == "__main__":
    main()
