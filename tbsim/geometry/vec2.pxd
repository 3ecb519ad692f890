# Static types for the compiled build of vec2.py (Cython augmenting declarations): Vec2 becomes an
# extension type whose four fields are C doubles, readable and writable from Python as before.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math  # math.sqrt as C's sqrt (correctly rounded, as Python's)

cdef class Vec2:
    cdef public double x, y, t, r
    @cython.locals(v=Vec2)
    cpdef Vec2 clone(self)
    cpdef setx(self, double x)
    cpdef sety(self, double y)
    cpdef add(self, Vec2 other)
    cpdef sub(self, Vec2 other)
    cpdef sett(self, double t)
    cpdef setr(self, double r)
    cpdef rotate(self, double a)

@cython.locals(v=Vec2)
cpdef Vec2 vector(double x, double y)
