/* module.c -- the Python module tmk: its init, the instruction-set and specialisation switches, the version, statuses as exceptions. */
#define TMKPY_IMPORT_ARRAY
#include "tmkpy.h"

#include <stdlib.h>

/* From bench/python_bench.py's GIL table (AMD EPYC, AVX2, in CPU time): releasing and retaking an
 * uncontended GIL adds 10-15 ns to a call, 5% of a one-sample call, under 1% from 8192 samples
 * (2.5 us for the fastest f32 kernel here). Below that, other threads gain little from the release,
 * and a contended GIL can make retaking it cost a switch interval (5 ms), so small calls keep it. */
Py_ssize_t tmkpy_gil_min_n = 8192;

const char *tmkpy_status_name(tmk_status s)
{
    switch (s) {
    case TMK_OK: return "TMK_OK";
    case TMK_ERR_NULL: return "TMK_ERR_NULL";
    case TMK_ERR_SIZE: return "TMK_ERR_SIZE";
    case TMK_ERR_OVERLAP: return "TMK_ERR_OVERLAP";
    case TMK_ERR_UNSUPPORTED: return "TMK_ERR_UNSUPPORTED";
    case TMK_ERR_NOMEM: return "TMK_ERR_NOMEM";
    case TMK_ERR_DOMAIN: return "TMK_ERR_DOMAIN";
    case TMK_ERR_INVALID: return "TMK_ERR_INVALID";
    }
    return "unknown tmk_status";
}

PyObject *tmkpy_status_error(tmk_status s, const char *fname, const char *what)
{
    const char *text = tmk_status_string(s), *name = tmkpy_status_name(s);
    switch (s) {
    case TMK_ERR_SIZE:
    case TMK_ERR_OVERLAP:
    case TMK_ERR_DOMAIN:
    case TMK_ERR_INVALID:
        PyErr_Format(PyExc_ValueError, "%s: %s: %s (%s)", fname, what, text, name);
        break;
    case TMK_ERR_UNSUPPORTED: {
        const char *env = getenv("TMK_ISA");
        PyErr_Format(PyExc_RuntimeError,
                     "%s: %s (%s): TMK_ISA=%s names no instruction set this machine runs; "
                     "tmk.isa_select() one that tmk.isa_available() accepts",
                     fname, text, name, env ? env : "(unset)");
        break;
    }
    case TMK_ERR_NOMEM:
        PyErr_Format(PyExc_MemoryError, "%s: %s (%s)", fname, text, name);
        break;
    default:
        PyErr_Format(PyExc_SystemError, "%s: %s (%s, status %d): a bug in the binding", fname, text,
                     name, (int)s);
        break;
    }
    return NULL;
}

/* ---- Instruction sets ------------------------------------------------------------------------ */

/* The tmk_isa a name spells, or TMK_ISA_COUNT (after setting TypeError for a non-str). */
static tmk_isa isa_of(PyObject *name, const char *fname, int *err)
{
    *err = 0;
    if (!PyUnicode_Check(name)) {
        PyErr_Format(PyExc_TypeError, "%s: name must be a str, not %s", fname, Py_TYPE(name)->tp_name);
        *err = 1;
        return TMK_ISA_COUNT;
    }
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (PyUnicode_CompareWithASCIIString(name, tmk_isa_name((tmk_isa)i)) == 0) return (tmk_isa)i;
    return TMK_ISA_COUNT;
}

static PyObject *py_isa_active(PyObject *self, PyObject *unused)
{
    (void)self, (void)unused;
    return PyUnicode_FromString(tmk_isa_name(tmk_isa_active()));
}

static PyObject *py_isa_available(PyObject *self, PyObject *name)
{
    (void)self;
    int err;
    const tmk_isa isa = isa_of(name, "tmk.isa_available", &err);
    if (err) return NULL;
    return PyBool_FromLong(isa != TMK_ISA_COUNT && tmk_isa_available(isa));
}

static PyObject *py_isa_select(PyObject *self, PyObject *name)
{
    (void)self;
    int err;
    const tmk_isa isa = isa_of(name, "tmk.isa_select", &err);
    if (err) return NULL;
    if (isa == TMK_ISA_COUNT) {
        PyErr_Format(PyExc_ValueError, "tmk.isa_select: unknown instruction set %R; one of tmk.ISAS", name);
        return NULL;
    }
    const tmk_status s = tmk_isa_select(isa);
    if (s != TMK_OK) {
        PyErr_Format(PyExc_RuntimeError, "tmk.isa_select: %s is not available here: %s (%s)",
                     tmk_isa_name(isa), tmk_status_string(s), tmkpy_status_name(s));
        return NULL;
    }
    Py_RETURN_NONE;
}

static PyObject *py_specialize(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"on", NULL};
    PyObject *v[1];
    if (tmkpy_parse("tmk.specialize", args, nargs, kwnames, names, 0, v)) return NULL;
    int want = 2; /* any value but 0 and 1 only asks */
    if (v[0] && v[0] != Py_None) {
        want = PyObject_IsTrue(v[0]);
        if (want < 0) return NULL;
    }
    return PyBool_FromLong(tmk_specialize(want));
}

static PyObject *py_gil_threshold(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"n", NULL};
    PyObject *v[1];
    if (tmkpy_parse("tmk._gil_threshold", args, nargs, kwnames, names, 0, v)) return NULL;
    const Py_ssize_t old = tmkpy_gil_min_n;
    if (v[0] && v[0] != Py_None &&
        tmkpy_size_arg(v[0], "tmk._gil_threshold", "n", 0, 0, &tmkpy_gil_min_n))
        return NULL;
    return PyLong_FromSsize_t(old);
}

static PyMethodDef module_functions[] = {
    {"isa_active", py_isa_active, METH_NOARGS,
     "isa_active() -> str\n\nThe instruction set dispatched calls use now, spelled as tmk_isa_name prints it\n"
     "('scalar', 'sse2', 'avx2', 'avx512', 'neon'); 'unknown' when the environment variable TMK_ISA\n"
     "named one that cannot run here (every evaluation then raises RuntimeError until isa_select)."},
    {"isa_available", py_isa_available, METH_O,
     "isa_available(name) -> bool\n\nWhether the instruction set is built in and supported by this CPU and OS\n"
     "(False for unknown names)."},
    {"isa_select", py_isa_select, METH_O,
     "isa_select(name)\n\nMakes name the instruction set of every dispatched call in the process (thread-safe;\n"
     "calls already running finish on the one they started with). ValueError for an unknown name,\n"
     "RuntimeError for one this machine cannot run."},
    {"specialize", (PyCFunction)(void (*)(void))py_specialize, METH_FASTCALL | METH_KEYWORDS,
     "specialize(on=None) -> bool\n\nProcess-wide: False makes every call take the general kernel, True (the default)\n"
     "lets calls use the basis-aware kernels; None only asks. Returns the previous setting."},
    {"_gil_threshold", (PyCFunction)(void (*)(void))py_gil_threshold, METH_FASTCALL | METH_KEYWORDS,
     "_gil_threshold(n=None) -> int\n\nFor tests and benchmarks: calls of at least n samples release the GIL. Returns\n"
     "the previous threshold; None only asks."},
    {NULL, NULL, 0, NULL},
};

static int add_functions(PyObject *m, PyMethodDef *defs)
{
    return PyModule_AddFunctions(m, defs);
}

static int add_type(PyObject *m, PyTypeObject *type, const char *name)
{
    if (PyType_Ready(type) < 0) return -1;
    Py_INCREF(type);
    if (PyModule_AddObject(m, name, (PyObject *)type) < 0) {
        Py_DECREF(type);
        return -1;
    }
    return 0;
}

static int add_names(PyObject *m, const char *attr, int count, const char *(*name)(int))
{
    PyObject *t = PyTuple_New(count);
    if (!t) return -1;
    for (int i = 0; i < count; i++) {
        PyObject *s = PyUnicode_FromString(name(i));
        if (!s) {
            Py_DECREF(t);
            return -1;
        }
        PyTuple_SET_ITEM(t, i, s);
    }
    if (PyModule_AddObject(m, attr, t) < 0) {
        Py_DECREF(t);
        return -1;
    }
    return 0;
}
static const char *isa_name_i(int i) { return tmk_isa_name((tmk_isa)i); }
static const char *kind_name_i(int i) { return tmk_kind_name((tmk_kind)i); }

static struct PyModuleDef tmk_module = {
    PyModuleDef_HEAD_INIT,
    .m_name = "tmk",
    .m_doc =
    "tmk -- cubic curves in matrix form, value(t) = [t^3 t^2 t 1] M [k0 k1 k2 k3]^T, over numpy\n"
    "arrays: the C library tmk (linked in) with its scalar/SSE2/AVX2/AVX-512/NEON kernels.\n\n"
    "The dtype of every call follows its parameter array (t, u; the points of spline_sample):\n"
    "float32 or float64. Other numpy arrays must have that dtype (TypeError naming the argument);\n"
    "other array-likes are converted. Arrays whose last axis is contiguous are used without a copy.\n"
    "out= must be a writable array of the dtype and shape, contiguous along its last axis; it may\n"
    "be exactly one of its own inputs (in place), never partly. Failed tmk calls raise ValueError\n"
    "(bad sizes, overlaps, non-finite basis entries), RuntimeError (an instruction set that cannot\n"
    "run) or MemoryError, and write nothing. Large calls release the GIL.",
    .m_size = -1,
};

/* Each file of the module contributes a table of functions or a type (tmkpy.h); a new one adds
 * its line here. */
PyMODINIT_FUNC PyInit_tmk(void)
{
    import_array();
    PyObject *m = PyModule_Create(&tmk_module);
    if (!m) return NULL;
    if (add_functions(m, module_functions) || add_functions(m, tmkpy_basis_functions) ||
        add_functions(m, tmkpy_eval_functions) ||
        add_type(m, &tmkpy_basis_type, "Basis") || add_type(m, &tmkpy_lut_type, "Lut") ||
        add_type(m, &tmkpy_curve_type, "Curve") ||
        add_names(m, "ISAS", TMK_ISA_COUNT, isa_name_i) ||
        add_names(m, "KINDS", TMK_KIND_COUNT, kind_name_i) ||
        PyModule_AddStringConstant(m, "__version__", tmk_version()) ||
        PyModule_AddIntConstant(m, "SPECIALIZE_MIN_N", TMK_SPECIALIZE_MIN_N) ||
        PyModule_AddObject(m, "LUT_MAX_ENTRIES", PyLong_FromSize_t(TMK_LUT_MAX_ENTRIES))) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
