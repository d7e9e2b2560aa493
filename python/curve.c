/* curve.c -- tmk.Curve, the curve objects of tmk.h (tmk_curve_create/eval/destroy) on numpy points of shape (N, dim). */
#include "tmkpy.h"

#include <string.h>

typedef struct tmkpy_curve {
    PyObject_HEAD
    tmk_curve *curve;
    int typenum; /* the points' dtype: the dtype eval takes and returns */
} tmkpy_curve;

/* Spelled as tmk.h's enums, lowercase, in their order. */
static const char *const kind_names[] = {"catmull_rom", "bspline", "bezier", "hermite", "basis", NULL};
static const char *const ends_names[] = {"open", "through", "closed", NULL};
_Static_assert(TMK_CURVE_CATMULL_ROM == 0 && TMK_CURVE_BSPLINE == 1 && TMK_CURVE_BEZIER == 2 &&
               TMK_CURVE_HERMITE == 3 && TMK_CURVE_BASIS == 4, "kind_names follows tmk_curve_kind");
_Static_assert(TMK_ENDS_OPEN == 0 && TMK_ENDS_THROUGH == 1 && TMK_ENDS_CLOSED == 2,
               "ends_names follows tmk_curve_ends");

/* The index of obj (a str) in names; TypeError or ValueError naming the choices otherwise. */
static int choice_arg(PyObject *obj, const char *argname, const char *const *names, int dflt, int *out)
{
    if (!obj) {
        *out = dflt;
        return 0;
    }
    if (!PyUnicode_Check(obj)) {
        PyErr_Format(PyExc_TypeError, "tmk.Curve: %s must be a str, not %s", argname, Py_TYPE(obj)->tp_name);
        return -1;
    }
    for (int i = 0; names[i]; i++)
        if (PyUnicode_CompareWithASCIIString(obj, names[i]) == 0) {
            *out = i;
            return 0;
        }
    if (PyErr_Occurred()) return -1;
    char list[96] = "";
    for (int i = 0; names[i]; i++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s'%s'", i ? ", " : "", names[i]);
    PyErr_Format(PyExc_ValueError, "tmk.Curve: unknown %s %R; one of %s", argname, obj, list);
    return -1;
}

/* The points as tmk reads them: rows of dim elements stride elements apart. Used in place when
 * the inner axis is contiguous and aligned and the rows go forward by a whole number of elements
 * at least dim apart; otherwise a C-contiguous copy (create copies the points anyway). */
static int points_arg(PyObject *obj, tmkpy_call *c, PyArrayObject **arr, size_t *stride)
{
    PyArrayObject *a;
    if (tmkpy_param(obj, c, "points", 2, 2, &a)) return -1;
    const npy_intp n = PyArray_DIM(a, 0), dim = PyArray_DIM(a, 1), rs = PyArray_STRIDE(a, 0),
                   es = PyArray_ITEMSIZE(a);
    int fits = PyArray_ISALIGNED(a) && (dim <= 1 || PyArray_STRIDE(a, 1) == es);
    if (n > 1) fits = fits && rs > 0 && rs % es == 0 && rs / es >= dim;
    if (!fits) {
        PyArrayObject *f = (PyArrayObject *)PyArray_FromArray(a, PyArray_DescrFromType(c->typenum),
                                                              NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED |
                                                                  NPY_ARRAY_ENSURECOPY);
        Py_DECREF(a);
        if (!f) return -1;
        a = f;
    }
    *stride = n > 1 ? (size_t)(PyArray_STRIDE(a, 0) / es) : (size_t)dim;
    *arr = a;
    return 0;
}

static PyObject *curve_tp_new(PyTypeObject *type, PyObject *args, PyObject *kwds)
{
    static char *names[] = {"points", "kind", "ends", "alpha", "basis", "step", NULL};
    const char *fname = "tmk.Curve";
    PyObject *po, *ko = NULL, *eo = NULL, *ao = NULL, *bo = NULL, *so = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "O|OOOOO:Curve", names, &po, &ko, &eo, &ao, &bo, &so))
        return NULL;
    if (bo == Py_None) bo = NULL;
    if (so == Py_None) so = NULL;
    int kind, ends;
    if (choice_arg(ko, "kind", kind_names, TMK_CURVE_CATMULL_ROM, &kind) ||
        choice_arg(eo, "ends", ends_names, TMK_ENDS_OPEN, &ends))
        return NULL;
    tmk_curve_spec spec = {.kind = (tmk_curve_kind)kind, .ends = (tmk_curve_ends)ends, .alpha = 0.0};
    if (ao) {
        spec.alpha = PyFloat_AsDouble(ao);
        if (spec.alpha == -1.0 && PyErr_Occurred()) return NULL;
    }
    tmk_basis b;
    Py_ssize_t step = 1;
    if (kind == TMK_CURVE_BASIS) {
        if (!bo) {
            PyErr_Format(PyExc_TypeError, "%s: kind='basis' needs basis= (a tmk.Basis or a 4x4 array)", fname);
            return NULL;
        }
        if (tmkpy_basis_arg(bo, fname, "basis", &b) || tmkpy_size_arg(so, fname, "step", 1, 1, &step))
            return NULL;
        spec.basis = &b;
        spec.step = (size_t)step;
    } else if (bo || so) {
        PyErr_Format(PyExc_ValueError, "%s: basis= and step= are for kind='basis' only (kind='%s')", fname,
                     kind_names[kind]);
        return NULL;
    }
    tmkpy_call c = {fname, "points", 0};
    PyArrayObject *pts;
    size_t stride;
    if (points_arg(po, &c, &pts, &stride)) return NULL;
    const npy_intp npoints = PyArray_DIM(pts, 0);
    spec.dim = (size_t)PyArray_DIM(pts, 1);
    tmk_curve *curve = NULL;
    tmk_status s;
    const void *pp = PyArray_DATA(pts);
    if (c.typenum == NPY_FLOAT)
        TMKPY_NOGIL(npoints, s = tmk_curve_create_f32(&spec, pp, (size_t)npoints, stride, &curve));
    else
        TMKPY_NOGIL(npoints, s = tmk_curve_create_f64(&spec, pp, (size_t)npoints, stride, &curve));
    Py_DECREF(pts);
    if (s != TMK_OK) {
        const char *what =
            s == TMK_ERR_SIZE ? "the number of points does not fit the kind, ends and step (see tmk.h's segment rules)"
            : s == TMK_ERR_DOMAIN ? "a point coordinate or basis entry is not finite"
            : "dim must be 1 .. 16 (points of shape (N, dim)), alpha in [0, 1], ends='through' only for "
              "catmull_rom and bspline, and no coincident consecutive points with alpha > 0";
        return tmkpy_status_error(s, fname, what);
    }
    tmkpy_curve *self = (tmkpy_curve *)type->tp_alloc(type, 0);
    if (!self) {
        tmk_curve_destroy(curve);
        return NULL;
    }
    self->curve = curve;
    self->typenum = c.typenum;
    return (PyObject *)self;
}

static void curve_dealloc(PyObject *self)
{
    tmk_curve_destroy(((tmkpy_curve *)self)->curve);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *curve_eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    static const char *const names[] = {"u", "nderiv", NULL};
    const char *fname = "tmk.Curve.eval";
    PyObject *v[2];
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 1, v)) return NULL;
    Py_ssize_t nderiv;
    if (tmkpy_size_arg(v[1], fname, "nderiv", 0, 0, &nderiv)) return NULL;
    if (nderiv > 2) {
        PyErr_Format(PyExc_ValueError, "%s: nderiv = %zd is out of range (0, 1 or 2)", fname, nderiv);
        return NULL;
    }
    const tmkpy_curve *cv = (const tmkpy_curve *)self;
    const tmkpy_call c = {fname, "the curve's points", cv->typenum};
    const npy_intp any = -1;
    PyArrayObject *u, *outs[3] = {NULL, NULL, NULL};
    if (tmkpy_input(v[0], &c, "u", 1, &any, &u)) return NULL;
    const npy_intp n = PyArray_DIM(u, 0), dim = (npy_intp)tmk_curve_dim(cv->curve);
    const npy_intp shape[2] = {n, dim};
    void *op[3];
    for (int o = 0; o <= nderiv; o++) {
        if (tmkpy_output(NULL, &c, 2, shape, &outs[o])) goto fail;
        op[o] = PyArray_DATA(outs[o]);
    }
    tmk_status s;
    const void *up = PyArray_DATA(u);
    if (cv->typenum == NPY_FLOAT)
        TMKPY_NOGIL(n * dim, s = tmk_curve_eval_f32(cv->curve, up, (size_t)n, (int)nderiv,
                                                    (float *const *)op, (size_t)dim));
    else
        TMKPY_NOGIL(n * dim, s = tmk_curve_eval_f64(cv->curve, up, (size_t)n, (int)nderiv,
                                                    (double *const *)op, (size_t)dim));
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, "u");
        goto fail;
    }
    Py_DECREF(u);
    if (nderiv == 0) return (PyObject *)outs[0];
    PyObject *t = PyTuple_New(nderiv + 1);
    if (!t) goto fail;
    for (int o = 0; o <= nderiv; o++) PyTuple_SET_ITEM(t, o, (PyObject *)outs[o]); /* steals */
    return t;
fail:
    Py_XDECREF(u);
    tmkpy_release(outs, 3);
    return NULL;
}

static PyObject *curve_segments(PyObject *self, void *unused)
{
    (void)unused;
    return PyLong_FromSize_t(tmk_curve_segments(((tmkpy_curve *)self)->curve));
}
static PyObject *curve_dim(PyObject *self, void *unused)
{
    (void)unused;
    return PyLong_FromSize_t(tmk_curve_dim(((tmkpy_curve *)self)->curve));
}
static PyObject *curve_dtype(PyObject *self, void *unused)
{
    (void)unused;
    return (PyObject *)PyArray_DescrFromType(((tmkpy_curve *)self)->typenum);
}

static PyGetSetDef curve_getset[] = {
    {"segments", curve_segments, NULL, "The number of cubic segments: u runs over [0, segments].", NULL},
    {"dim", curve_dim, NULL, "Coordinates a point (the points' second axis).", NULL},
    {"dtype", curve_dtype, NULL, "The points' dtype, which eval takes (u) and returns.", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef curve_methods[] = {
    {"eval", FASTCALL(curve_eval),
     "eval(u, nderiv=0) -> ndarray or tuple\n\n"
     "The curve at parameters u (1-D, the curve's dtype; clamped to [0, segments], NaN gives NaN):\n"
     "an (n, dim) array for nderiv=0, or a tuple of nderiv + 1 of them (value, d/du, d2/du2) for\n"
     "nderiv 1 or 2. Bit for bit tmk_curve_eval_f32/f64."},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tmkpy_curve_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tmk.Curve",
    .tp_basicsize = sizeof(tmkpy_curve),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc =
    "Curve(points, kind='catmull_rom', ends='open', alpha=0.0, basis=None, step=None)\n\n"
    "A whole curve (tmk_curve_create): points of shape (N, dim), float32 or float64 (the curve's\n"
    "dtype; other array-likes become float64), dim 1 .. 16, any row stride (used in place when the\n"
    "rows are contiguous; create copies them). kind: 'catmull_rom' (alpha 0 uniform, 0.5\n"
    "centripetal, 1 chordal), 'bspline', 'bezier', 'hermite' (points alternate value and tangent)\n"
    "or 'basis' (basis= a tmk.Basis, step= the points between segments, default 1). ends: 'open',\n"
    "'through' (catmull_rom, bspline) or 'closed'. Segment counts as tmk.h's rules; a count, dim,\n"
    "alpha or non-finite point that does not fit raises ValueError. Immutable; threads may share it.",
    .tp_new = curve_tp_new,
    .tp_dealloc = curve_dealloc,
    .tp_getset = curve_getset,
    .tp_methods = curve_methods,
};
