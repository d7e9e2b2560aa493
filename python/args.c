/* args.c -- argument parsing and array conversion for the Python module: zero-copy when an array already fits, a clear exception naming the argument when it cannot. */
#include "tmkpy.h"

#include <string.h>

int tmkpy_parse(const char *fname, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                const char *const *names, int nreq, PyObject **vals)
{
    int nmax = 0;
    while (names[nmax]) nmax++;
    if (nargs > nmax) {
        PyErr_Format(PyExc_TypeError, "%s() takes at most %d positional arguments (%zd given)",
                     fname, nmax, nargs);
        return -1;
    }
    for (int i = 0; i < nmax; i++) vals[i] = i < nargs ? args[i] : NULL;
    const Py_ssize_t nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
    for (Py_ssize_t k = 0; k < nkw; k++) {
        PyObject *key = PyTuple_GET_ITEM(kwnames, k);
        int i = 0;
        while (i < nmax && PyUnicode_CompareWithASCIIString(key, names[i]) != 0) i++;
        if (i == nmax) {
            PyErr_Format(PyExc_TypeError, "%s() got an unexpected keyword argument '%U'", fname, key);
            return -1;
        }
        if (vals[i]) {
            PyErr_Format(PyExc_TypeError, "%s() got multiple values for argument '%s'", fname, names[i]);
            return -1;
        }
        vals[i] = args[nargs + k];
    }
    for (int i = 0; i < nreq; i++)
        if (!vals[i]) {
            PyErr_Format(PyExc_TypeError, "%s() missing required argument '%s' (pos %d)", fname,
                         names[i], i + 1);
            return -1;
        }
    return 0;
}

int tmkpy_size_arg(PyObject *obj, const char *fname, const char *argname, Py_ssize_t min,
                   Py_ssize_t dflt, Py_ssize_t *out)
{
    if (!obj) {
        *out = dflt;
        return 0;
    }
    if (!PyLong_Check(obj) && !PyIndex_Check(obj)) {
        PyErr_Format(PyExc_TypeError, "%s: %s must be an int, not %s", fname, argname,
                     Py_TYPE(obj)->tp_name);
        return -1;
    }
    PyObject *idx = PyNumber_Index(obj);
    if (!idx) return -1;
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(idx, &overflow);
    Py_DECREF(idx);
    if (v == -1 && PyErr_Occurred()) return -1;
    if (overflow || v < min || v > PY_SSIZE_T_MAX) {
        PyErr_Format(PyExc_ValueError, "%s: %s = %S is out of range (at least %zd)", fname, argname,
                     obj, min);
        return -1;
    }
    *out = (Py_ssize_t)v;
    return 0;
}

static const char *dtype_name(int typenum)
{
    return typenum == NPY_FLOAT ? "float32" : typenum == NPY_DOUBLE ? "float64" : "?";
}

/* "(4, 5)" for messages; -1 reads "n". */
static PyObject *shape_str(int ndim, const npy_intp *shape)
{
    char buf[160];
    size_t len = 0;
    buf[len++] = '(';
    for (int d = 0; d < ndim && len < sizeof buf - 32; d++) {
        if (shape[d] < 0)
            len += (size_t)snprintf(buf + len, sizeof buf - len, "%s*", d ? ", " : "");
        else
            len += (size_t)snprintf(buf + len, sizeof buf - len, "%s%lld", d ? ", " : "",
                                    (long long)shape[d]);
    }
    if (ndim == 1) len += (size_t)snprintf(buf + len, sizeof buf - len, ",");
    snprintf(buf + len, sizeof buf - len, ")");
    return PyUnicode_FromString(buf);
}

/* The last axis holds contiguous elements in native order (a single element is contiguous
 * whatever its stride). */
static int fits(PyArrayObject *a)
{
    const int nd = PyArray_NDIM(a);
    if (!PyArray_ISNOTSWAPPED(a)) return 0;
    if (nd == 0) return 1;
    return PyArray_DIM(a, nd - 1) <= 1 || PyArray_STRIDE(a, nd - 1) == PyArray_ITEMSIZE(a);
}

/* Prefixes the pending exception's message with "fname: argname: ", keeping its type. */
static void prefix_error(const char *fname, const char *argname)
{
    PyObject *type, *value, *tb;
    PyErr_Fetch(&type, &value, &tb);
    PyErr_NormalizeException(&type, &value, &tb);
    PyObject *msg = value ? PyObject_Str(value) : NULL;
    if (msg) {
        PyErr_Format(type, "%s: %s: %U", fname, argname, msg);
        Py_DECREF(msg);
        Py_XDECREF(type);
        Py_XDECREF(value);
        Py_XDECREF(tb);
    } else {
        PyErr_Restore(type, value, tb);
    }
}

static int check_shape(PyArrayObject *a, const tmkpy_call *c, const char *argname, int ndim,
                       const npy_intp *shape)
{
    int ok = PyArray_NDIM(a) == ndim;
    for (int d = 0; ok && d < ndim; d++) ok = shape[d] < 0 || PyArray_DIM(a, d) == shape[d];
    if (ok) return 0;
    PyObject *got = shape_str(PyArray_NDIM(a), PyArray_DIMS(a));
    PyObject *want = shape_str(ndim, shape);
    if (got && want)
        PyErr_Format(PyExc_ValueError, "%s: %s has shape %U, expected %U", c->fname, argname, got, want);
    Py_XDECREF(got);
    Py_XDECREF(want);
    return -1;
}

/* A copy of a with a contiguous last axis, native order, of the call's dtype. */
static PyArrayObject *contiguous(PyArrayObject *a, int typenum)
{
    return (PyArrayObject *)PyArray_FromArray(a, PyArray_DescrFromType(typenum),
                                              NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED);
}

/* obj as an array: a numpy array as it is, anything else converted to the call's dtype (C order);
 * a new reference, or NULL with the exception prefixed by the function and argument names. */
static PyArrayObject *as_array(PyObject *obj, const tmkpy_call *c, const char *argname)
{
    if (PyArray_Check(obj)) {
        Py_INCREF(obj);
        return (PyArrayObject *)obj;
    }
    PyArrayObject *a = (PyArrayObject *)PyArray_FromAny(obj, PyArray_DescrFromType(c->typenum), 0, 0,
                                                        NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED |
                                                            NPY_ARRAY_FORCECAST,
                                                        NULL);
    if (!a) prefix_error(c->fname, argname);
    return a;
}

/* min_ndim <= a's ndim <= max_ndim, else ValueError naming the argument and its shape. */
static int check_ndim(PyArrayObject *a, const char *fname, const char *argname, int min_ndim, int max_ndim)
{
    const int nd = PyArray_NDIM(a);
    if (nd >= min_ndim && nd <= max_ndim) return 0;
    PyObject *got = shape_str(nd, PyArray_DIMS(a));
    if (got) {
        if (min_ndim == max_ndim)
            PyErr_Format(PyExc_ValueError, "%s: %s must be %d-D, got shape %U", fname, argname, min_ndim, got);
        else
            PyErr_Format(PyExc_ValueError, "%s: %s must be %d-D to %d-D, got shape %U", fname, argname, min_ndim,
                         max_ndim, got);
        Py_DECREF(got);
    }
    return -1;
}

int tmkpy_param(PyObject *obj, tmkpy_call *c, const char *argname, int min_ndim, int max_ndim,
                PyArrayObject **arr)
{
    PyArrayObject *a;
    if (PyArray_Check(obj)) {
        a = (PyArrayObject *)obj;
        const int tn = PyArray_TYPE(a);
        if (tn != NPY_FLOAT && tn != NPY_DOUBLE) {
            PyErr_Format(PyExc_TypeError, "%s: %s has dtype %S; expected float32 or float64", c->fname,
                         argname, (PyObject *)PyArray_DESCR(a));
            return -1;
        }
        Py_INCREF(a);
    } else {
        a = (PyArrayObject *)PyArray_FromAny(obj, NULL, 0, 0, 0, NULL);
        if (!a) {
            prefix_error(c->fname, argname);
            return -1;
        }
        const int tn = PyArray_TYPE(a);
        if (tn != NPY_FLOAT && tn != NPY_DOUBLE) {
            PyArrayObject *f = (PyArrayObject *)PyArray_FromArray(a, PyArray_DescrFromType(NPY_DOUBLE),
                                                                  NPY_ARRAY_FORCECAST);
            Py_DECREF(a);
            if (!f) {
                prefix_error(c->fname, argname);
                return -1;
            }
            a = f;
        }
    }
    c->typenum = PyArray_TYPE(a);
    c->dtype_arg = argname;
    if (check_ndim(a, c->fname, argname, min_ndim, max_ndim)) {
        Py_DECREF(a);
        return -1;
    }
    if (!fits(a)) {
        PyArrayObject *f = contiguous(a, c->typenum);
        Py_DECREF(a);
        if (!f) return -1;
        a = f;
    }
    *arr = a;
    return 0;
}

int tmkpy_input(PyObject *obj, const tmkpy_call *c, const char *argname, int ndim,
                const npy_intp *shape, PyArrayObject **arr)
{
    PyArrayObject *a = as_array(obj, c, argname);
    if (!a) return -1;
    if (PyArray_TYPE(a) != c->typenum) {
        PyErr_Format(PyExc_TypeError, "%s: %s has dtype %S; expected %s, the dtype of %s", c->fname,
                     argname, (PyObject *)PyArray_DESCR(a), dtype_name(c->typenum), c->dtype_arg);
        Py_DECREF(a);
        return -1;
    }
    if (check_shape(a, c, argname, ndim, shape)) {
        Py_DECREF(a);
        return -1;
    }
    if (!fits(a)) {
        PyArrayObject *f = contiguous(a, c->typenum);
        Py_DECREF(a);
        if (!f) return -1;
        a = f;
    }
    *arr = a;
    return 0;
}

int tmkpy_input_nd(PyObject *obj, const tmkpy_call *c, const char *argname, int min_ndim,
                   int max_ndim, PyArrayObject **arr)
{
    PyArrayObject *a = as_array(obj, c, argname);
    if (!a) return -1;
    if (check_ndim(a, c->fname, argname, min_ndim, max_ndim)) {
        Py_DECREF(a);
        return -1;
    }
    npy_intp any[NPY_MAXDIMS];
    for (int d = 0; d < PyArray_NDIM(a); d++) any[d] = -1;
    const int r = tmkpy_input((PyObject *)a, c, argname, PyArray_NDIM(a), any, arr);
    Py_DECREF(a);
    return r;
}

int tmkpy_output(PyObject *obj, const tmkpy_call *c, int ndim, const npy_intp *shape,
                 PyArrayObject **arr)
{
    if (!obj || obj == Py_None) {
        *arr = (PyArrayObject *)PyArray_SimpleNew(ndim, (npy_intp *)shape, c->typenum);
        return *arr ? 0 : -1;
    }
    if (!PyArray_Check(obj)) {
        PyErr_Format(PyExc_ValueError, "%s: out must be a numpy array of %s, not %s", c->fname,
                     dtype_name(c->typenum), Py_TYPE(obj)->tp_name);
        return -1;
    }
    PyArrayObject *a = (PyArrayObject *)obj;
    if (PyArray_TYPE(a) != c->typenum || !PyArray_ISNOTSWAPPED(a)) {
        PyErr_Format(PyExc_ValueError, "%s: out has dtype %S; expected %s (native byte order), the dtype of %s",
                     c->fname, (PyObject *)PyArray_DESCR(a), dtype_name(c->typenum), c->dtype_arg);
        return -1;
    }
    if (check_shape(a, c, "out", ndim, shape)) return -1;
    if (!PyArray_ISWRITEABLE(a)) {
        PyErr_Format(PyExc_ValueError, "%s: out is read-only", c->fname);
        return -1;
    }
    if (!fits(a)) {
        PyErr_Format(PyExc_ValueError, "%s: out must be contiguous (along its last axis)", c->fname);
        return -1;
    }
    Py_INCREF(a);
    *arr = a;
    return 0;
}

int tmkpy_knots(PyObject *obj, const tmkpy_call *c, const char *argname, npy_intp n,
                const void *ptr[4], PyArrayObject *keep[4])
{
    for (int j = 0; j < 4; j++) keep[j] = NULL;
    if ((PyList_Check(obj) || PyTuple_Check(obj)) && PySequence_Fast_GET_SIZE(obj) == 4) {
        /* four separate arrays: each used in place when it fits */
        static const char *const names[4] = {"k[0]", "k[1]", "k[2]", "k[3]"};
        for (int j = 0; j < 4; j++) {
            PyObject *item = PySequence_Fast_GET_ITEM(obj, j);
            if (tmkpy_input(item, c, names[j], 1, &n, &keep[j])) {
                tmkpy_release(keep, j);
                return -1;
            }
            ptr[j] = PyArray_DATA(keep[j]);
        }
        return 0;
    }
    const npy_intp shape[2] = {4, n};
    if (tmkpy_input(obj, c, argname, 2, shape, &keep[0])) return -1;
    for (int j = 0; j < 4; j++) ptr[j] = tmkpy_row(keep[0], j);
    return 0;
}

void tmkpy_release(PyArrayObject **arrs, int n)
{
    for (int i = 0; i < n; i++) Py_CLEAR(arrs[i]);
}

void tmkpy_extent(PyArrayObject *a, char **lo, char **hi)
{
    char *l = PyArray_BYTES(a), *h = l;
    const int nd = PyArray_NDIM(a);
    int empty = 0;
    for (int d = 0; d < nd; d++) {
        const npy_intp len = PyArray_DIM(a, d), st = PyArray_STRIDE(a, d);
        if (len == 0) empty = 1;
        else if (st < 0) l += (len - 1) * st;
        else h += (len - 1) * st;
    }
    *lo = l;
    *hi = empty ? l : h + PyArray_ITEMSIZE(a);
}
