# Static types for the compiled build of grid.py: GridEncoder (the tile coder's per-call loop)
# becomes an extension type whose buffers are typed once, at construction; GridTileCoder stays a
# Python class.
cimport cython
cimport libc.math as math

cdef class GridEncoder:
    cdef public Py_ssize_t n, k
    cdef double[:, ::1] shift, dims
    cdef double[::1] base, acc
    cdef Py_ssize_t[::1] out
    cdef public object result

    @cython.locals(n=Py_ssize_t, i=Py_ssize_t, t=Py_ssize_t, s=double, width=double, top=double,
                   p=double, stride=double, c=double, m=double, shift="double[:, ::1]",
                   dims="double[:, ::1]", acc="double[::1]", base="double[::1]",
                   out="Py_ssize_t[::1]")
    cpdef object encode(self, object observation)
