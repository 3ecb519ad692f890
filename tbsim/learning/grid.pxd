# Static types for the compiled build of grid.py: the tile coder's per-call path (encode) as one
# typed loop over the coder's constant arrays; the GridTileCoder class stays a Python class.
cimport cython
cimport libc.math as math

@cython.locals(n=Py_ssize_t, k=Py_ssize_t, t=Py_ssize_t, i=Py_ssize_t, flat=double, s=double,
               c=double, p=double, m=double, out="Py_ssize_t[::1]")
cpdef object encode(object observation, double[:, ::1] shift, double[::1] widths,
                    double[::1] top, double[::1] period, double[::1] strides, double[::1] base)
