# Static types for the compiled build of units.py (Cython augmenting declarations): the angle loops
# the robots and Clay run every step, on C doubles. Only the hot helpers are typed; the others stay
# generic so that they return what the interpreted build returns for any argument type.
cimport cython

cpdef double reduce_loop(double a, double period, double bound) except? -1.0
@cython.locals(pi2=double, bound=double)
cpdef double clip_rad(double a) except? -1.0
cpdef double clip_heading(double a) except? -1.0
@cython.locals(pi=double, pi2=double, bound=double)
cpdef double best_turn_rad(double start, double finish) except? -1.0
