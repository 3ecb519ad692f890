# Static types for the compiled build of rows.py: WeightRows (an agent's weight-row reads) becomes
# an extension type holding a typed view of the flat weights, taken once.
cimport cython

cdef class WeightRows:
    cdef double[:] wf
    cdef public Py_ssize_t n_actions

    @cython.locals(wf="double[:]", A=Py_ssize_t, a=Py_ssize_t, f=Py_ssize_t, total=double,
                   out=list)
    cpdef list column_sums(self, list x)

    @cython.locals(A=Py_ssize_t, f=Py_ssize_t)
    cpdef list flat_indices(self, list x, Py_ssize_t action)

    @cython.locals(wf="double[:]", total=double, f=Py_ssize_t)
    cpdef double sum_at(self, list flats) except? -1.0
