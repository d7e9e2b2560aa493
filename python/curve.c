/* curve.c -- tmk.Curve, the curve objects of tmk.h (tmk_curve_create/eval/destroy, and the arc-length calls on curves made with TMK_CURVE_ARC_LENGTH) on numpy points of shape (N, dim). */
#include "tmkpy.h"

#include <string.h>

typedef struct tmkpy_curve {
    PyObject_HEAD
    tmk_curve *curve;
    int typenum;    /* the points' dtype: the dtype eval takes and returns */
    int arc_length; /* made with TMK_CURVE_ARC_LENGTH: length, length_at, u_at_length, sample_by_length */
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
    static char *names[] = {"points", "kind", "ends", "alpha", "basis", "step", "arc_length", NULL};
    const char *fname = "tmk.Curve";
    PyObject *po, *ko = NULL, *eo = NULL, *ao = NULL, *bo = NULL, *so = NULL;
    int arc_length = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "O|OOOOO$p:Curve", names, &po, &ko, &eo, &ao, &bo, &so,
                                     &arc_length))
        return NULL;
    if (bo == Py_None) bo = NULL;
    if (so == Py_None) so = NULL;
    int kind, ends;
    if (choice_arg(ko, "kind", kind_names, TMK_CURVE_CATMULL_ROM, &kind) ||
        choice_arg(eo, "ends", ends_names, TMK_ENDS_OPEN, &ends))
        return NULL;
    tmk_curve_spec spec = {.kind = (tmk_curve_kind)kind, .ends = (tmk_curve_ends)ends, .alpha = 0.0,
                           .flags = arc_length ? TMK_CURVE_ARC_LENGTH : 0u};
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
    self->arc_length = arc_length;
    return (PyObject *)self;
}

static void curve_dealloc(PyObject *self)
{
    tmk_curve_destroy(((tmkpy_curve *)self)->curve);
    Py_TYPE(self)->tp_free(self);
}

/* nderiv of eval and sample_by_length: 0, 1 or 2. */
static int nderiv_arg(PyObject *obj, const char *fname, Py_ssize_t *nderiv)
{
    if (tmkpy_size_arg(obj, fname, "nderiv", 0, 0, nderiv)) return -1;
    if (*nderiv > 2) {
        PyErr_Format(PyExc_ValueError, "%s: nderiv = %zd is out of range (0, 1 or 2)", fname, *nderiv);
        return -1;
    }
    return 0;
}

/* The outputs of eval and sample_by_length: nderiv + 1 new (n, dim) arrays, their data in op. */
static int new_outputs(const tmkpy_call *c, npy_intp n, npy_intp dim, Py_ssize_t nderiv, PyArrayObject *outs[3],
                       void *op[3])
{
    const npy_intp shape[2] = {n, dim};
    for (int o = 0; o <= nderiv; o++) {
        if (tmkpy_output(NULL, c, 2, shape, &outs[o])) return -1;
        op[o] = PyArray_DATA(outs[o]);
    }
    return 0;
}

/* What eval and sample_by_length return: the value array for nderiv 0, else a tuple of the
 * nderiv + 1 orders. Takes the references of outs (released on failure too). */
static PyObject *return_outputs(PyArrayObject *outs[3], Py_ssize_t nderiv)
{
    if (nderiv == 0) return (PyObject *)outs[0];
    PyObject *t = PyTuple_New(nderiv + 1);
    if (!t) {
        tmkpy_release(outs, 3);
        return NULL;
    }
    for (int o = 0; o <= nderiv; o++) PyTuple_SET_ITEM(t, o, (PyObject *)outs[o]); /* steals */
    return t;
}

static PyObject *curve_eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    static const char *const names[] = {"u", "nderiv", NULL};
    const char *fname = "tmk.Curve.eval";
    PyObject *v[2];
    Py_ssize_t nderiv;
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 1, v) || nderiv_arg(v[1], fname, &nderiv)) return NULL;
    const tmkpy_curve *cv = (const tmkpy_curve *)self;
    const tmkpy_call c = {fname, "the curve's points", cv->typenum};
    const npy_intp any = -1;
    PyArrayObject *u, *outs[3] = {NULL, NULL, NULL};
    if (tmkpy_input(v[0], &c, "u", 1, &any, &u)) return NULL;
    const npy_intp n = PyArray_DIM(u, 0), dim = (npy_intp)tmk_curve_dim(cv->curve);
    void *op[3];
    if (new_outputs(&c, n, dim, nderiv, outs, op)) goto fail;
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
    return return_outputs(outs, nderiv);
fail:
    Py_XDECREF(u);
    tmkpy_release(outs, 3);
    return NULL;
}

/* ---- Arc length ------------------------------------------------------------------------------ */
/* A curve made without arc_length=True: the ValueError of the C calls' TMK_ERR_INVALID, raised
 * before any call so that it does not depend on n (the C calls return TMK_OK for n = 0 first). */
static int need_arc_length(const tmkpy_curve *cv, const char *fname)
{
    if (cv->arc_length) return 0;
    tmkpy_status_error(TMK_ERR_INVALID, fname, "the curve was made without arc_length=True");
    return -1;
}

static PyObject *curve_length(PyObject *self, void *unused)
{
    (void)unused;
    const tmkpy_curve *cv = (const tmkpy_curve *)self;
    if (need_arc_length(cv, "tmk.Curve.length")) return NULL;
    return PyFloat_FromDouble(tmk_curve_length(cv->curve));
}

/* length_at (inverse 0: u in, s out) and u_at_length (inverse 1: s in, u out), elementwise on an
 * array of any shape; a 0-d input gives a numpy scalar, as numpy's ufuncs do. */
static PyObject *arclen_map(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames, int inverse)
{
    static const char *const names_at[] = {"u", NULL}, *const names_inv[] = {"s", NULL};
    const char *const *names = inverse ? names_inv : names_at;
    const char *fname = inverse ? "tmk.Curve.u_at_length" : "tmk.Curve.length_at";
    PyObject *v[1];
    const tmkpy_curve *cv = (const tmkpy_curve *)self;
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 1, v) || need_arc_length(cv, fname)) return NULL;
    const tmkpy_call c = {fname, "the curve's points", cv->typenum};
    PyArrayObject *in, *out;
    if (tmkpy_input_nd(v[0], &c, names[0], 0, NPY_MAXDIMS, &in)) return NULL;
    if (!PyArray_IS_C_CONTIGUOUS(in)) { /* its last axis is: one call needs all of it */
        PyArrayObject *cont = (PyArrayObject *)PyArray_NewCopy(in, NPY_CORDER);
        Py_DECREF(in);
        if (!cont) return NULL;
        in = cont;
    }
    if (tmkpy_output(NULL, &c, PyArray_NDIM(in), PyArray_DIMS(in), &out)) {
        Py_DECREF(in);
        return NULL;
    }
    const npy_intp n = PyArray_SIZE(in);
    const void *ip = PyArray_DATA(in);
    void *op = PyArray_DATA(out);
    tmk_status s;
    if (cv->typenum == NPY_FLOAT)
        TMKPY_NOGIL(n, s = inverse ? tmk_curve_u_at_length_f32(cv->curve, ip, op, (size_t)n)
                                   : tmk_curve_length_at_f32(cv->curve, ip, op, (size_t)n));
    else
        TMKPY_NOGIL(n, s = inverse ? tmk_curve_u_at_length_f64(cv->curve, ip, op, (size_t)n)
                                   : tmk_curve_length_at_f64(cv->curve, ip, op, (size_t)n));
    Py_DECREF(in);
    if (s != TMK_OK) {
        Py_DECREF(out);
        return tmkpy_status_error(s, fname, names[0]);
    }
    return PyArray_Return(out);
}

static PyObject *curve_length_at(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    return arclen_map(self, args, nargs, kwnames, 0);
}

static PyObject *curve_u_at_length(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    return arclen_map(self, args, nargs, kwnames, 1);
}

static PyObject *curve_sample_by_length(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    static const char *const names[] = {"n", "nderiv", NULL};
    const char *fname = "tmk.Curve.sample_by_length";
    PyObject *v[2];
    Py_ssize_t n, nderiv;
    const tmkpy_curve *cv = (const tmkpy_curve *)self;
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 1, v) || tmkpy_size_arg(v[0], fname, "n", 0, 0, &n) ||
        nderiv_arg(v[1], fname, &nderiv) || need_arc_length(cv, fname))
        return NULL;
    const tmkpy_call c = {fname, "the curve's points", cv->typenum};
    const npy_intp dim = (npy_intp)tmk_curve_dim(cv->curve);
    PyArrayObject *outs[3] = {NULL, NULL, NULL};
    void *op[3];
    if (new_outputs(&c, n, dim, nderiv, outs, op)) {
        tmkpy_release(outs, 3);
        return NULL;
    }
    tmk_status s;
    if (cv->typenum == NPY_FLOAT)
        TMKPY_NOGIL(n * dim, s = tmk_curve_sample_by_length_f32(cv->curve, (size_t)n, (int)nderiv,
                                                                (float *const *)op, (size_t)dim));
    else
        TMKPY_NOGIL(n * dim, s = tmk_curve_sample_by_length_f64(cv->curve, (size_t)n, (int)nderiv,
                                                                (double *const *)op, (size_t)dim));
    if (s != TMK_OK) {
        tmkpy_release(outs, 3);
        return tmkpy_status_error(s, fname, s == TMK_ERR_SIZE ? "n = 1 (the first point is at u = 0 and the last at "
                                                                "u = segments: n must be 0 or at least 2)"
                                                              : "n");
    }
    return return_outputs(outs, nderiv);
}

/* ---- The type -------------------------------------------------------------------------------- */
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
    {"length", curve_length, NULL,
     "The arc length over u in [0, segments] (tmk_curve_length: relative error <= 1e-11), a float.\n"
     "ValueError (TMK_ERR_INVALID) for a curve made without arc_length=True.", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

#define ARCLEN_DOC                                                                                    \
    " Bit for bit the C call; a curve made without arc_length=True raises ValueError (TMK_ERR_INVALID)."

static PyMethodDef curve_methods[] = {
    {"eval", FASTCALL(curve_eval),
     "eval(u, nderiv=0) -> ndarray or tuple\n\n"
     "The curve at parameters u (1-D, the curve's dtype; clamped to [0, segments], NaN gives NaN):\n"
     "an (n, dim) array for nderiv=0, or a tuple of nderiv + 1 of them (value, d/du, d2/du2) for\n"
     "nderiv 1 or 2. Bit for bit tmk_curve_eval_f32/f64."},
    {"length_at", FASTCALL(curve_length_at),
     "length_at(u) -> ndarray\n\n"
     "The arc length from u = 0 to each u (any shape, the curve's dtype; clamped to [0, segments],\n"
     "NaN gives NaN), an array of u's shape (a scalar for a 0-d u): tmk_curve_length_at_f32/f64\n"
     "(|s - L(u)| <= 2^-21 length + ulp(s) in f32, 2^-40 length in f64)." ARCLEN_DOC},
    {"u_at_length", FASTCALL(curve_u_at_length),
     "u_at_length(s) -> ndarray\n\n"
     "The inverse of length_at: the u at each arc length s (any shape, the curve's dtype; clamped to\n"
     "[0, length], NaN gives NaN), an array of s's shape (a scalar for a 0-d s):\n"
     "tmk_curve_u_at_length_f32/f64 (bounds in tmk.h)." ARCLEN_DOC},
    {"sample_by_length", FASTCALL(curve_sample_by_length),
     "sample_by_length(n, nderiv=0) -> ndarray or tuple\n\n"
     "n points evenly spaced along the curve, at arc lengths i * length / (n - 1), the first at u = 0\n"
     "and the last at u = segments, returned as eval returns them: an (n, dim) array for nderiv=0,\n"
     "or a tuple of nderiv + 1 (value, d/du, d2/du2). n = 0 gives empty arrays; n = 1 raises\n"
     "ValueError (TMK_ERR_SIZE). tmk_curve_sample_by_length_f32/f64." ARCLEN_DOC},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tmkpy_curve_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tmk.Curve",
    .tp_basicsize = sizeof(tmkpy_curve),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc =
    "Curve(points, kind='catmull_rom', ends='open', alpha=0.0, basis=None, step=None, *, arc_length=False)\n\n"
    "A whole curve (tmk_curve_create): points of shape (N, dim), float32 or float64 (the curve's\n"
    "dtype; other array-likes become float64), dim 1 .. 16, any row stride (used in place when the\n"
    "rows are contiguous; create copies them). kind: 'catmull_rom' (alpha 0 uniform, 0.5\n"
    "centripetal, 1 chordal), 'bspline', 'bezier', 'hermite' (points alternate value and tangent)\n"
    "or 'basis' (basis= a tmk.Basis, step= the points between segments, default 1). ends: 'open',\n"
    "'through' (catmull_rom, bspline) or 'closed'. Segment counts as tmk.h's rules; a count, dim,\n"
    "alpha or non-finite point that does not fit raises ValueError. arc_length=True also builds the\n"
    "arc-length tables (TMK_CURVE_ARC_LENGTH: create costs more), which length, length_at,\n"
    "u_at_length and sample_by_length need. Immutable; threads may share it.",
    .tp_new = curve_tp_new,
    .tp_dealloc = curve_dealloc,
    .tp_getset = curve_getset,
    .tp_methods = curve_methods,
};
