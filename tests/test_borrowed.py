"""`cafaxc.ops.borrowed`: a compiled view without reference counting, safe only while its owner lives.

numba frees an array right after its last use; a view borrowed from it past that point reads memory that the next
allocation reuses (a copy of the integrator's first pattern, scratch arrays borrowed and never used again, read back
the values of the next allocations).
The integrator (`cafaxc.engines.dopri`) borrows its scratch from one buffer whose first row it returns, so the
buffer lives until the integrator returns: views borrowed so do not alias later allocations.
"""
import numba
import numpy as np

from cafaxc.ops import borrowed


@numba.njit
def _borrow_as_the_integrator(n):
    work = np.empty((3, n))
    kept = work[0]  # a view that holds the buffer, used (returned) at the end
    a, b = borrowed(work[1]), borrowed(work[2])
    for i in range(n):
        a[i] = 1.0
        b[i] = 3.0
    later = np.empty(n)
    other = np.empty(n)
    for i in range(n):
        later[i] = 2.0
        other[i] = 4.0
    aliased = a.ctypes.data in (later.ctypes.data, other.ctypes.data) or b.ctypes.data in (later.ctypes.data,
                                                                                            other.ctypes.data)
    return a[0], b[0], aliased, kept


def test_views_borrowed_from_a_live_buffer_keep_their_memory():
    for n in (1, 6, 8, 1000):
        a, b, aliased, _ = _borrow_as_the_integrator(n)
        assert (a, b, aliased) == (1.0, 3.0, False)


def test_borrowed_is_the_array_itself_in_python():
    x = np.arange(3.0)
    assert borrowed(x) is x
