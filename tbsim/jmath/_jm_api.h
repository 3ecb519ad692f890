/*
 * tbsim.jmath's sin, cos, atan2 and acos called from C: the compiled modules' path to the math mode.
 *
 * Simulation code calls the math through the module (`jm.atan2(y, x)`) so that `jmath.use` (called by
 * each kernel's RunContext.activate) switches the mode. From compiled code that is a module attribute
 * lookup, two boxed floats and a Python call per trig call; the compiled modules instead cimport
 * tbsim/jmath/cjm.pxd, whose functions are these. `_cfdlibm` exports a table (a capsule) holding the C
 * fdlibm routines and one flag that `jmath.use` sets: on when the mode is exact and the self-tested
 * C fdlibm is the one in use (fdlibm.IMPLEMENTATION == "compiled"). With the flag on a call is a C call;
 * otherwise (fast mode, pure-Python fdlibm, no `_cfdlibm`) it calls `tbsim.jmath.<name>` as Python
 * code did, so every mode gives the bits it gave before. The flag mirrors jmath's own mode, which each
 * kernel re-activates on entry: two kernels in different modes still interleave exactly.
 *
 * Errors (a fast-mode math domain error) return -1.0 with the exception set (Cython: except? -1.0).
 */
#ifndef TBSIM_JM_API_H
#define TBSIM_JM_API_H

#include <Python.h>

#define TBSIM_JM_CAPSULE "tbsim.jmath._cfdlibm._C_API"

typedef struct {
    int exact; /* 1: the exact mode is in force and runs the C fdlibm below */
    double (*sin)(double);
    double (*cos)(double);
    double (*atan2)(double, double);
    double (*acos)(double);
} tbsim_jm_api;

#ifndef TBSIM_JM_PROVIDER /* the consumers' side: one copy per compiled module */

static tbsim_jm_api *tbsim_jm_table = NULL;
static PyObject *tbsim_jm_module = NULL;   /* tbsim.jmath, for the Python path */
static PyObject *tbsim_jm_names[4] = {NULL, NULL, NULL, NULL};

static int tbsim_jm_load(void)
{
    static const char *names[4] = {"sin", "cos", "atan2", "acos"};
    int i;
    if (tbsim_jm_module == NULL) {
        tbsim_jm_module = PyImport_ImportModule("tbsim.jmath");
        if (tbsim_jm_module == NULL)
            return -1;
    }
    for (i = 0; i < 4; i++) {
        if (tbsim_jm_names[i] == NULL && (tbsim_jm_names[i] = PyUnicode_InternFromString(names[i])) == NULL)
            return -1;
    }
    if (tbsim_jm_table == NULL) {
        tbsim_jm_table = (tbsim_jm_api *)PyCapsule_Import(TBSIM_JM_CAPSULE, 0);
        if (tbsim_jm_table == NULL)
            PyErr_Clear(); /* no C fdlibm: the Python path serves every call */
    }
    return 0;
}

/* The Python path: tbsim.jmath.<name>(args), looked up per call as `jm.<name>(...)` did. */
static double tbsim_jm_py(int which, double a, double b, int nargs)
{
    PyObject *f, *args[2], *res;
    double out;
    if (tbsim_jm_module == NULL && tbsim_jm_load() < 0)
        return -1.0;
    f = PyObject_GetAttr(tbsim_jm_module, tbsim_jm_names[which]);
    if (f == NULL)
        return -1.0;
    args[0] = PyFloat_FromDouble(a);
    args[1] = nargs == 2 ? PyFloat_FromDouble(b) : NULL;
    if (args[0] == NULL || (nargs == 2 && args[1] == NULL)) {
        Py_XDECREF(args[0]);
        Py_XDECREF(args[1]);
        Py_DECREF(f);
        return -1.0;
    }
    res = PyObject_Vectorcall(f, args, (size_t)nargs, NULL);
    Py_DECREF(args[0]);
    Py_XDECREF(args[1]);
    Py_DECREF(f);
    if (res == NULL)
        return -1.0;
    out = PyFloat_AsDouble(res);
    Py_DECREF(res);
    return out;
}

#define TBSIM_JM_EXACT (tbsim_jm_table != NULL && tbsim_jm_table->exact)

static inline double tbsim_jm_sin(double x) { return TBSIM_JM_EXACT ? tbsim_jm_table->sin(x) : tbsim_jm_py(0, x, 0.0, 1); }
static inline double tbsim_jm_cos(double x) { return TBSIM_JM_EXACT ? tbsim_jm_table->cos(x) : tbsim_jm_py(1, x, 0.0, 1); }
static inline double tbsim_jm_atan2(double y, double x) { return TBSIM_JM_EXACT ? tbsim_jm_table->atan2(y, x) : tbsim_jm_py(2, y, x, 2); }
static inline double tbsim_jm_acos(double x) { return TBSIM_JM_EXACT ? tbsim_jm_table->acos(x) : tbsim_jm_py(3, x, 0.0, 1); }

#endif /* TBSIM_JM_PROVIDER */
#endif /* TBSIM_JM_API_H */
