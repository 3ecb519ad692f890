/*
 * tbsim.jmath._cfdlibm: Java StrictMath's sin, cos, tan, atan, atan2, acos and log in C.
 *
 * The same algorithms as the pure-Python port beside this file (tbsim/jmath/_trig.py, _inverse.py,
 * _log.py, _rem_pio2_large.py), compiled by `pip install` (setup.py) to make the exact math mode
 * cheap. Bit-exactness needs IEEE binary64 arithmetic with every operation rounded on its
 * own: no fused multiply-add contraction, no extended-precision intermediates, no fast-math
 * reassociation. The build passes -ffp-contract=off -fno-fast-math; the checks below refuse to
 * compile where those guarantees are missing, and the loader self-tests the result before use.
 *
 * One translation unit: this file holds the word helpers and the Python bindings and includes
 * _cfdlibm_trig.c (sin, cos, tan and their argument reduction) and _cfdlibm_inverse.c (atan,
 * atan2, acos, log), so the compiler sees every routine and a single command builds the module.
 *
 * Algorithms and coefficients: Sun fdlibm 5.3, Copyright (C) 1993 by Sun Microsystems, Inc.
 * "Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify, and
 * distribute this software is freely granted, provided that this notice is preserved."
 */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define TBSIM_JM_PROVIDER
#include "_jm_api.h"

#if defined(__FAST_MATH__)
#error "fdlibm needs IEEE semantics: compile without -ffast-math"
#endif
#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#error "fdlibm needs double expressions evaluated in double precision (FLT_EVAL_METHOD == 0)"
#endif

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

/* ---- IEEE-754 words (fdlibm's __HI / __LO), without aliasing tricks ---- */

static inline uint64_t bits_of(double x) { uint64_t u; memcpy(&u, &x, sizeof u); return u; }
static inline double from_bits(uint64_t u) { double x; memcpy(&x, &u, sizeof x); return x; }
static inline int32_t high_word(double x) { return (int32_t)(uint32_t)(bits_of(x) >> 32); }
static inline uint32_t low_word(double x) { return (uint32_t)bits_of(x); }
static inline double from_words(uint32_t hi, uint32_t lo) { return from_bits(((uint64_t)hi << 32) | lo); }
static inline double with_high_word(double x, uint32_t hi) { return from_words(hi, low_word(x)); }
static inline double low_word_cleared(double x) { return from_bits(bits_of(x) & 0xFFFFFFFF00000000ULL); }

static const double one = 1.0, half = 0.5, two24 = 0x1p24, twon24 = 0x1p-24;

#define TBSIM_CFDLIBM_UNIT 1
#include "_cfdlibm_trig.c"
#include "_cfdlibm_inverse.c"

/* ---- Python bindings: float in, float out ---- */

static inline int as_double(PyObject *o, double *out)
{
    if (PyFloat_CheckExact(o)) {
        *out = PyFloat_AS_DOUBLE(o);
        return 0;
    }
    *out = PyFloat_AsDouble(o);
    return (*out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

#define UNARY(NAME, FUNC, DOC)                                                                        \
    static PyObject *py_##NAME(PyObject *module, PyObject *arg)                                       \
    {                                                                                                 \
        double x;                                                                                     \
        (void)module;                                                                                 \
        if (as_double(arg, &x) < 0)                                                                   \
            return NULL;                                                                              \
        return PyFloat_FromDouble(FUNC(x));                                                           \
    }                                                                                                 \
    PyDoc_STRVAR(doc_##NAME, DOC);

UNARY(sin, fd_sin, "sin($module, x, /)\n--\n\nJava StrictMath.sin (fdlibm s_sin.c).")
UNARY(cos, fd_cos, "cos($module, x, /)\n--\n\nJava StrictMath.cos (fdlibm s_cos.c).")
UNARY(tan, fd_tan, "tan($module, x, /)\n--\n\nJava StrictMath.tan (fdlibm s_tan.c).")
UNARY(atan, fd_atan, "atan($module, x, /)\n--\n\nJava StrictMath.atan (fdlibm s_atan.c).")
UNARY(acos, fd_acos, "acos($module, x, /)\n--\n\nJava StrictMath.acos (fdlibm e_acos.c).")
UNARY(log, fd_log, "log($module, x, /)\n--\n\nJava StrictMath.log (fdlibm e_log.c).")

PyDoc_STRVAR(doc_atan2, "atan2($module, y, x, /)\n--\n\nJava StrictMath.atan2 (fdlibm e_atan2.c).");
static PyObject *py_atan2(PyObject *module, PyObject *const *args, Py_ssize_t nargs)
{
    double y, x;
    (void)module;
    if (nargs != 2) {
        PyErr_Format(PyExc_TypeError, "atan2 expected 2 arguments, got %zd", nargs);
        return NULL;
    }
    if (as_double(args[0], &y) < 0 || as_double(args[1], &x) < 0)
        return NULL;
    return PyFloat_FromDouble(fd_atan2(y, x));
}

/* The table compiled modules call through (_jm_api.h); jmath.use sets `exact`. */
static tbsim_jm_api jm_api = {0, fd_sin, fd_cos, fd_atan2, fd_acos};

static PyObject *py_set_exact(PyObject *module, PyObject *arg)
{
    int on = PyObject_IsTrue(arg);
    (void)module;
    if (on < 0)
        return NULL;
    jm_api.exact = on;
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"_set_exact", py_set_exact, METH_O,
     "_set_exact($module, on, /)\n--\n\nCompiled modules' trig calls run this C fdlibm (on) or call tbsim.jmath (off)."},
    {"sin", py_sin, METH_O, doc_sin},
    {"cos", py_cos, METH_O, doc_cos},
    {"tan", py_tan, METH_O, doc_tan},
    {"atan", py_atan, METH_O, doc_atan},
    {"atan2", (PyCFunction)(void (*)(void))py_atan2, METH_FASTCALL, doc_atan2},
    {"acos", py_acos, METH_O, doc_acos},
    {"log", py_log, METH_O, doc_log},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT, "_cfdlibm",
    "Java StrictMath (fdlibm 5.3) sin, cos, tan, atan, atan2, acos, log, compiled at install time.",
    -1, methods, NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__cfdlibm(void)
{
    PyObject *m = PyModule_Create(&module_def), *capsule;
    if (m == NULL)
        return NULL;
    capsule = PyCapsule_New(&jm_api, TBSIM_JM_CAPSULE, NULL);
    if (capsule == NULL || PyModule_AddObject(m, "_C_API", capsule) < 0) {
        Py_XDECREF(capsule);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
