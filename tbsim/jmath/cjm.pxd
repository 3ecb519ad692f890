# tbsim.jmath's sin, cos, atan2, acos for compiled modules: C calls in the exact mode with the C fdlibm,
# else the module's current functions (see _jm_api.h). A compiled module's .py keeps
# `from tbsim import jmath as jm`; its .pxd says `cimport tbsim.jmath.cjm as jm`, so `jm.atan2(y, x)`
# is this C function when compiled and the module attribute when interpreted. Declarations only:
# no module of this name exists at run time.

cdef extern from "tbsim/jmath/_jm_api.h":
    double sin "tbsim_jm_sin" (double x) except? -1.0
    double cos "tbsim_jm_cos" (double x) except? -1.0
    double atan2 "tbsim_jm_atan2" (double y, double x) except? -1.0
    double acos "tbsim_jm_acos" (double x) except? -1.0
