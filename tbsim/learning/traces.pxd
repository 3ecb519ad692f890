# Static types for the compiled build of traces.py: TraceBuffers (the store's per-step loops)
# becomes an extension type whose buffers are typed once; SparseTraces stays a Python class.
cimport cython

cdef class TraceBuffers:
    cdef Py_ssize_t[::1] idx
    cdef double[::1] val
    cdef double[:] w
    cdef public object weights

    @cython.locals(slot=object, f=object, idx="Py_ssize_t[::1]", val="double[::1]")
    cpdef Py_ssize_t set_slots(self, dict pos, Py_ssize_t n, list flats, double stored) except -1

    @cython.locals(slot=Py_ssize_t, j=Py_ssize_t, w="double[:]", idx="Py_ssize_t[::1]",
                   val="double[::1]")
    cpdef add_scaled(self, object weights, Py_ssize_t n, double c)

    @cython.locals(count=Py_ssize_t, low=double, a=double, slot=Py_ssize_t, last=Py_ssize_t,
                   moved=Py_ssize_t, idx="Py_ssize_t[::1]", val="double[::1]")
    cpdef tuple drop_slots(self, dict pos, Py_ssize_t n, double threshold, bint signed)
