/* basis.c -- tmk.Basis, an immutable 4x4 float64 matrix M, and the built-in bases of tmk.h. */
#include "tmkpy.h"

#include <string.h>

/* A real 4x4 matrix from an array-like; ValueError/TypeError naming the argument. */
static int basis_from_obj(PyObject *obj, const char *fname, const char *argname, tmk_basis *out)
{
    if (PyObject_TypeCheck(obj, &tmkpy_basis_type)) {
        *out = ((tmkpy_basis *)obj)->b;
        return 0;
    }
    if (PyArray_Check(obj)) {
        const int kind = PyArray_DESCR((PyArrayObject *)obj)->kind;
        if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
            PyErr_Format(PyExc_TypeError, "%s: %s has dtype %S; expected a real 4x4 array", fname,
                         argname, (PyObject *)PyArray_DESCR((PyArrayObject *)obj));
            return -1;
        }
    }
    PyArrayObject *a = (PyArrayObject *)PyArray_FromAny(
        obj, PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
        NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED | NPY_ARRAY_FORCECAST, NULL);
    if (!a) {
        PyObject *type, *value, *tb;
        PyErr_Fetch(&type, &value, &tb);
        PyErr_Format(PyExc_TypeError, "%s: %s must be a tmk.Basis or a real 4x4 array (%S)", fname,
                     argname, value ? value : Py_None);
        Py_XDECREF(type);
        Py_XDECREF(value);
        Py_XDECREF(tb);
        return -1;
    }
    if (PyArray_NDIM(a) != 2 || PyArray_DIM(a, 0) != 4 || PyArray_DIM(a, 1) != 4) {
        PyObject *shape = PyObject_GetAttrString((PyObject *)a, "shape");
        PyErr_Format(PyExc_ValueError, "%s: %s has shape %S, expected (4, 4)", fname, argname, shape);
        Py_XDECREF(shape);
        Py_DECREF(a);
        return -1;
    }
    memcpy(out->m, PyArray_DATA(a), sizeof out->m);
    Py_DECREF(a);
    return 0;
}

int tmkpy_basis_arg(PyObject *obj, const char *fname, const char *argname, tmk_basis *out)
{
    return basis_from_obj(obj, fname, argname, out);
}

PyObject *tmkpy_basis_new(const tmk_basis *b)
{
    tmkpy_basis *self = PyObject_New(tmkpy_basis, &tmkpy_basis_type);
    if (self) self->b = *b;
    return (PyObject *)self;
}

static PyObject *basis_tp_new(PyTypeObject *type, PyObject *args, PyObject *kwds)
{
    static char *names[] = {"matrix", NULL};
    PyObject *obj;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "O:Basis", names, &obj)) return NULL;
    tmk_basis b;
    if (basis_from_obj(obj, "tmk.Basis", "matrix", &b)) return NULL;
    tmkpy_basis *self = (tmkpy_basis *)type->tp_alloc(type, 0);
    if (self) self->b = b;
    return (PyObject *)self;
}

/* A fresh (writable, owned) copy: a view would let callers change an immutable, hashable value. */
static PyObject *matrix_copy(const tmk_basis *b)
{
    npy_intp dims[2] = {4, 4};
    PyObject *a = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
    if (a) memcpy(PyArray_DATA((PyArrayObject *)a), b->m, sizeof b->m);
    return a;
}

static PyObject *basis_matrix(PyObject *self, void *unused)
{
    (void)unused;
    return matrix_copy(&((tmkpy_basis *)self)->b);
}

static PyObject *basis_kind(PyObject *self, void *unused)
{
    (void)unused;
    return PyUnicode_FromString(tmk_kind_name(tmk_basis_kind(&((tmkpy_basis *)self)->b)));
}

static PyObject *basis_array(PyObject *self, PyObject *args, PyObject *kwds)
{
    static char *names[] = {"dtype", "copy", NULL};
    PyObject *dtype = NULL, *copy = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "|OO:__array__", names, &dtype, &copy)) return NULL;
    PyObject *a = matrix_copy(&((tmkpy_basis *)self)->b);
    if (!a || !dtype || dtype == Py_None) return a;
    PyObject *r = PyObject_CallMethod(a, "astype", "O", dtype);
    Py_DECREF(a);
    return r;
}

static PyObject *basis_derivative_m(PyObject *self, PyObject *unused)
{
    (void)unused;
    const tmk_basis d = tmk_basis_derivative(&((tmkpy_basis *)self)->b);
    return tmkpy_basis_new(&d);
}

static PyObject *basis_reduce(PyObject *self, PyObject *unused)
{
    (void)unused;
    PyObject *m = matrix_copy(&((tmkpy_basis *)self)->b);
    if (!m) return NULL;
    PyObject *list = PyObject_CallMethod(m, "tolist", NULL);
    Py_DECREF(m);
    if (!list) return NULL;
    return Py_BuildValue("O(N)", (PyObject *)Py_TYPE(self), list);
}

static PyObject *basis_repr(PyObject *self)
{
    const tmk_basis *b = &((tmkpy_basis *)self)->b;
    PyObject *parts = PyList_New(0);
    if (!parts) return NULL;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            char *s = PyOS_double_to_string(b->m[r][c], 'r', 0, Py_DTSF_ADD_DOT_0, NULL);
            if (!s) {
                Py_DECREF(parts);
                return NULL;
            }
            PyObject *u = PyUnicode_FromFormat("%s%s%s%s", c == 0 ? "[" : "", s, c == 3 ? "]" : "",
                                               c < 3 || r < 3 ? ", " : "");
            PyMem_Free(s);
            if (!u || PyList_Append(parts, u)) {
                Py_XDECREF(u);
                Py_DECREF(parts);
                return NULL;
            }
            Py_DECREF(u);
        }
    PyObject *empty = PyUnicode_FromString("");
    PyObject *body = empty ? PyUnicode_Join(empty, parts) : NULL;
    Py_XDECREF(empty);
    Py_DECREF(parts);
    if (!body) return NULL;
    PyObject *r = PyUnicode_FromFormat("tmk.Basis([%U])", body);
    Py_DECREF(body);
    return r;
}

/* Equal when every entry compares equal (so -0.0 == 0.0, and a NaN entry is never equal). */
static PyObject *basis_richcompare(PyObject *a, PyObject *b, int op)
{
    if ((op != Py_EQ && op != Py_NE) || !PyObject_TypeCheck(b, &tmkpy_basis_type))
        Py_RETURN_NOTIMPLEMENTED;
    const tmk_basis *x = &((tmkpy_basis *)a)->b, *y = &((tmkpy_basis *)b)->b;
    int eq = 1;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) eq &= x->m[r][c] == y->m[r][c];
    return PyBool_FromLong(op == Py_EQ ? eq : !eq);
}

static Py_hash_t basis_hash(PyObject *self)
{
    const tmk_basis *b = &((tmkpy_basis *)self)->b;
    PyObject *t = PyTuple_New(16);
    if (!t) return -1;
    for (int i = 0; i < 16; i++) {
        PyObject *f = PyFloat_FromDouble(b->m[i / 4][i % 4]);
        if (!f) {
            Py_DECREF(t);
            return -1;
        }
        PyTuple_SET_ITEM(t, i, f);
    }
    const Py_hash_t h = PyObject_Hash(t);
    Py_DECREF(t);
    return h;
}

static PyGetSetDef basis_getset[] = {
    {"matrix", basis_matrix, NULL, "M as a new 4x4 float64 array (row r multiplies t^(3-r), column j knot j).", NULL},
    {"kind", basis_kind, NULL,
     "The kernel kind tmk recognises for M: 'general', 'quadratic', 'linear', 'cardinal',\n"
     "'cardinal_derivative', 'bspline', 'bezier' or 'hermite' (calls below SPECIALIZE_MIN_N samples\n"
     "take the general kernel whatever the kind).", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef basis_methods[] = {
    {"__array__", (PyCFunction)(void (*)(void))basis_array, METH_VARARGS | METH_KEYWORDS, "The matrix as an array."},
    {"derivative", basis_derivative_m, METH_NOARGS, "The basis of d/dt of this basis's curve (tmk.derivative(self))."},
    {"__reduce__", basis_reduce, METH_NOARGS, NULL},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tmkpy_basis_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tmk.Basis",
    .tp_basicsize = sizeof(tmkpy_basis),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Basis(matrix)\n\nA cubic's 4x4 matrix M (float64, immutable): value(t) = [t^3 t^2 t 1] M [k0 k1 k2 k3]^T.\n"
              "matrix is anything numpy turns into a real 4x4 array. The built-in bases come from\n"
              "tmk.bezier(), catmull_rom(), cardinal(c), bspline(), hermite() and derivative(b).",
    .tp_new = basis_tp_new,
    .tp_repr = basis_repr,
    .tp_richcompare = basis_richcompare,
    .tp_hash = basis_hash,
    .tp_getset = basis_getset,
    .tp_methods = basis_methods,
};

/* ---- Module functions ------------------------------------------------------------------------ */

static PyObject *py_bezier(PyObject *s, PyObject *u)
{
    (void)s, (void)u;
    const tmk_basis b = tmk_basis_bezier();
    return tmkpy_basis_new(&b);
}
static PyObject *py_catmull_rom(PyObject *s, PyObject *u)
{
    (void)s, (void)u;
    const tmk_basis b = tmk_basis_catmull_rom();
    return tmkpy_basis_new(&b);
}
static PyObject *py_bspline(PyObject *s, PyObject *u)
{
    (void)s, (void)u;
    const tmk_basis b = tmk_basis_bspline();
    return tmkpy_basis_new(&b);
}
static PyObject *py_hermite(PyObject *s, PyObject *u)
{
    (void)s, (void)u;
    const tmk_basis b = tmk_basis_hermite();
    return tmkpy_basis_new(&b);
}
static PyObject *py_cardinal(PyObject *s, PyObject *c)
{
    (void)s;
    const double v = PyFloat_AsDouble(c);
    if (v == -1.0 && PyErr_Occurred()) return NULL;
    const tmk_basis b = tmk_basis_cardinal(v);
    return tmkpy_basis_new(&b);
}
static PyObject *py_derivative(PyObject *s, PyObject *obj)
{
    (void)s;
    tmk_basis b;
    if (basis_from_obj(obj, "tmk.derivative", "basis", &b)) return NULL;
    const tmk_basis d = tmk_basis_derivative(&b);
    return tmkpy_basis_new(&d);
}
static PyObject *py_basis_kind(PyObject *s, PyObject *obj)
{
    (void)s;
    tmk_basis b;
    if (basis_from_obj(obj, "tmk.basis_kind", "basis", &b)) return NULL;
    return PyUnicode_FromString(tmk_kind_name(tmk_basis_kind(&b)));
}

PyMethodDef tmkpy_basis_functions[] = {
    {"bezier", py_bezier, METH_NOARGS, "bezier() -> Basis\n\nCubic Bezier: the knots are the control points; the curve runs from k0 (t=0) to k3 (t=1)."},
    {"catmull_rom", py_catmull_rom, METH_NOARGS, "catmull_rom() -> Basis\n\nCatmull-Rom: the curve runs from k1 to k2; equal to cardinal(0.5)."},
    {"cardinal", py_cardinal, METH_O, "cardinal(c) -> Basis\n\nCardinal spline with tension c (Tom Duff's convention: 0 straight lines, 0.5 Catmull-Rom)."},
    {"bspline", py_bspline, METH_NOARGS, "bspline() -> Basis\n\nUniform cubic B-spline."},
    {"hermite", py_hermite, METH_NOARGS, "hermite() -> Basis\n\nCubic Hermite, knots (p0, p1, m0, m1)."},
    {"derivative", py_derivative, METH_O, "derivative(basis) -> Basis\n\nThe basis of d/dt of basis's curve (a quadratic); twice gives the second derivative."},
    {"basis_kind", py_basis_kind, METH_O, "basis_kind(basis) -> str\n\nThe kernel kind tmk uses for basis (see Basis.kind)."},
    {NULL, NULL, 0, NULL},
};
