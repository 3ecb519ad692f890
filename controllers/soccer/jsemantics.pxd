# Static types for the compiled build of jsemantics.py (Cython augmenting declarations): Java's
# arithmetic rules on C doubles, called by the stock teams every step. java_max/java_min stay generic
# (they return their argument, whatever its type, as the interpreted build does).
cimport tbsim.jmath.cjm as jm  # jm.cos/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython

cpdef double ieee_div(double a, double b) except? -1.0
cpdef double acos(double x) except? -1.0
cpdef double cos(double x) except? -1.0
cdef long _INT_MAX, _INT_MIN  # C longs: java_int compares a double with them every call

cpdef long java_int(double x) except? -1
@cython.locals(pi=double)
cpdef long rad_to_deg_int(double a) except? -1
