# Static types for the compiled build of rows.py: WeightRows (an agent's weight-row reads and its
# fused learning step) becomes an extension type holding a typed view of the flat weights, taken
# once, and calling the compiled trace store's methods as C functions.
cimport cython
from tbsim.learning.traces cimport SparseTraces

cdef class WeightRows:
    cdef double[:] wf
    cdef public object array
    cdef public Py_ssize_t n_actions
    cdef double[::1] q
    cdef Py_ssize_t[::1] feat
    cdef public double delta, value_a, q_new
    cdef object uniform, raw

    @cython.locals(wf="double[:]", A=Py_ssize_t, a=Py_ssize_t, f=Py_ssize_t, total=double,
                   out=list)
    cpdef list column_sums(self, list x)

    @cython.locals(A=Py_ssize_t, f=Py_ssize_t)
    cpdef list flat_indices(self, list x, Py_ssize_t action)

    @cython.locals(wf="double[:]", total=double, f=Py_ssize_t)
    cpdef double sum_at(self, list flats) except? -1.0

    @cython.locals(A=Py_ssize_t, m=Py_ssize_t, i=Py_ssize_t, a=Py_ssize_t, imax=Py_ssize_t,
                   count=Py_ssize_t, k=Py_ssize_t, f=Py_ssize_t, total=double, qmax=double,
                   value_a=double, delta=double, wf="double[:]", q="double[::1]",
                   feat="Py_ssize_t[::1]", flats=list)
    cpdef Py_ssize_t td_step(self, SparseTraces tr, list xs, double reward, double g, double gl,
                             double zmin, double alpha, double eps, object uniform,
                             double q_last, int mode, bint accumulate) except -1

    @cython.locals(r="unsigned long long")
    cdef double _draw(self) except? -1.0
