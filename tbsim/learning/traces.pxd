# Static types for the compiled build of traces.py: TraceBuffers (the store's per-step loops) and
# SparseTraces (the store) become extension types, so the agents' fused step (rows.pxd) calls the
# store's per-step methods as C functions and reads its counters as C fields.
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


cdef class SparseTraces:
    cdef public object _idx, _val
    cdef public TraceBuffers _buffers
    cdef public dict _pos
    cdef public Py_ssize_t _n
    cdef public double _scale, _low
    cdef public bint signed

    cpdef clear(self)

    @cython.locals(stored=double, a=double)
    cpdef set_many(self, object flats, double value)

    @cython.locals(stored=double, low=double, new=double, a=double)
    cpdef add_many(self, object flats, double value)

    @cython.locals(n=Py_ssize_t)
    cpdef add_to(self, object flat_weights, double step)

    @cython.locals(scale=double, threshold=double)
    cpdef decay(self, double factor, double zmin)

    cpdef drop_below(self, double zmin)

    @cython.locals(n=Py_ssize_t, dropped=Py_ssize_t, low=double)
    cpdef _drop_stored_below(self, double threshold)
