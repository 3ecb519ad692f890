# Static types for the compiled build of traces.py: the store's per-step loops over its index and
# value buffers; the SparseTraces class stays a Python class (its layout is unchanged).
cimport cython

@cython.locals(slot=object, f=object)
cpdef Py_ssize_t _set_slots(dict pos, Py_ssize_t[::1] idx, double[::1] val, Py_ssize_t n,
                            list flats, double stored) except -1

@cython.locals(slot=Py_ssize_t, j=Py_ssize_t)
cpdef void _add_scaled(double[:] w, Py_ssize_t[::1] idx, double[::1] val, Py_ssize_t n,
                       double c) except *

@cython.locals(count=Py_ssize_t, low=double, a=double, slot=Py_ssize_t, last=Py_ssize_t,
               moved=Py_ssize_t)
cpdef tuple _drop_slots(dict pos, Py_ssize_t[::1] idx, double[::1] val, Py_ssize_t n,
                        double threshold, bint signed)
