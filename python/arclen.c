/* arclen.c -- the arc-length calls of the Python module: curve_length, curve_length_at, curve_u_at_length, curve_sample_by_length, each on a curve made from the points with TMK_CURVE_ARC_LENGTH. */
#include "tmkpy.h"

#include <string.h>

#define FASTCALL(f) (PyCFunction)(void (*)(void))(f), METH_FASTCALL | METH_KEYWORDS

/* The module has no curve object yet: each call makes the curve (tables included) from the points
 * and destroys it, so a caller with many calls on one path pays create each time (about 5 us a
 * point on Zen 3): batch the u or s into one call. */

/* One of names (count of them), as a str; missing: dflt. ValueError naming the choices otherwise. */
static int choice_arg(PyObject *obj, const char *fname, const char *argname, const char *const *names, int count,
                      int dflt, int *out)
{
    *out = dflt;
    if (!obj) return 0;
    if (PyUnicode_Check(obj))
        for (int i = 0; i < count; i++)
            if (PyUnicode_CompareWithASCIIString(obj, names[i]) == 0) {
                *out = i;
                return 0;
            }
    PyErr_Format(PyExc_ValueError, "%s: %s must be one of '%s', '%s', '%s'%s%s%s, not %R", fname, argname, names[0],
                 names[1], names[2], count > 3 ? ", '" : "", count > 3 ? names[3] : "", count > 3 ? "'" : "", obj);
    return -1;
}

/* kind, ends and alpha as tmk_curve_spec's (the basis kind is not offered: tmk.spline_eval takes
 * a basis); dim from the points. */
static int spec_args(const char *fname, PyObject *kind, PyObject *ends, PyObject *alpha, tmk_curve_spec *sp)
{
    static const char *const kinds[] = {"catmull_rom", "bspline", "bezier", "hermite"};
    static const char *const endss[] = {"open", "through", "closed"};
    int k, e;
    if (choice_arg(kind, fname, "kind", kinds, 4, 0, &k) || choice_arg(ends, fname, "ends", endss, 3, 0, &e)) return -1;
    memset(sp, 0, sizeof *sp);
    sp->kind = (tmk_curve_kind)k, sp->ends = (tmk_curve_ends)e, sp->alpha = 0.5, sp->flags = TMK_CURVE_ARC_LENGTH;
    if (alpha) {
        sp->alpha = PyFloat_AsDouble(alpha);
        if (sp->alpha == -1.0 && PyErr_Occurred()) return -1;
    }
    return 0;
}

/* The curve of points, an (npoints, dim) array of the call's dtype (rows at any positive stride
 * that is a whole number of elements; others are copied). NULL with the exception set. */
static tmk_curve *make_curve(const char *fname, const tmkpy_call *c, PyArrayObject *pts, tmk_curve_spec *sp)
{
    const npy_intp esize = c->typenum == NPY_FLOAT ? 4 : 8, npoints = PyArray_DIM(pts, 0);
    sp->dim = (size_t)PyArray_DIM(pts, 1);
    PyArrayObject *held = pts;
    Py_INCREF(held);
    const npy_intp rs = PyArray_STRIDE(pts, 0);
    if (npoints > 1 && (rs <= 0 || rs % esize != 0)) {
        Py_DECREF(held);
        held = (PyArrayObject *)PyArray_NewCopy(pts, NPY_CORDER);
        if (!held) return NULL;
    }
    const size_t stride = npoints > 1 ? (size_t)(PyArray_STRIDE(held, 0) / esize) : sp->dim;
    const void *data = PyArray_DATA(held);
    tmk_curve *curve = NULL;
    tmk_status s;
    if (c->typenum == NPY_FLOAT)
        TMKPY_NOGIL(npoints, s = tmk_curve_create_f32(sp, data, (size_t)npoints, stride, &curve));
    else
        TMKPY_NOGIL(npoints, s = tmk_curve_create_f64(sp, data, (size_t)npoints, stride, &curve));
    Py_DECREF(held);
    if (s == TMK_ERR_INVALID || s == TMK_ERR_NULL) {
        PyErr_Format(PyExc_ValueError,
                     "%s: points: %s (%s): dim must be 1..%d, alpha in [0, 1], no coincident consecutive points "
                     "with alpha > 0, no 'through' ends for bezier or hermite",
                     fname, tmk_status_string(s), tmkpy_status_name(s), TMK_CURVE_MAX_DIM);
        return NULL;
    }
    if (s != TMK_OK) return (tmk_curve *)tmkpy_status_error(s, fname, "points");
    return curve;
}

static PyObject *py_curve_length(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"points", "kind", "ends", "alpha", NULL};
    const char *fname = "tmk.curve_length";
    PyObject *v[4];
    tmk_curve_spec sp;
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 1, v) || spec_args(fname, v[1], v[2], v[3], &sp)) return NULL;
    tmkpy_call c = {fname, "points", 0};
    PyArrayObject *pts = NULL;
    if (tmkpy_param(v[0], &c, "points", 2, 2, &pts)) return NULL;
    tmk_curve *curve = make_curve(fname, &c, pts, &sp);
    Py_DECREF(pts);
    if (!curve) return NULL;
    const double length = tmk_curve_length(curve);
    tmk_curve_destroy(curve);
    return PyFloat_FromDouble(length);
}

/* length_at (inverse 0) and u_at_length (inverse 1): one array of parameters in, one out. */
static PyObject *array_call(const char *fname, const char *param, int inverse, PyObject *const *args, Py_ssize_t nargs,
                            PyObject *kwnames)
{
    static const char *const names_at[] = {"points", "u", "kind", "ends", "alpha", "out", NULL};
    static const char *const names_inv[] = {"points", "s", "kind", "ends", "alpha", "out", NULL};
    PyObject *v[6];
    tmk_curve_spec sp;
    if (tmkpy_parse(fname, args, nargs, kwnames, inverse ? names_inv : names_at, 2, v) ||
        spec_args(fname, v[2], v[3], v[4], &sp))
        return NULL;
    tmkpy_call c = {fname, param, 0};
    PyArrayObject *in = NULL, *pts = NULL, *out = NULL;
    tmk_curve *curve = NULL;
    if (tmkpy_param(v[1], &c, param, 1, 1, &in)) return NULL;
    const npy_intp n = PyArray_DIM(in, 0);
    if (tmkpy_input_nd(v[0], &c, "points", 2, 2, &pts) || tmkpy_output(v[5], &c, 1, &n, &out) ||
        !(curve = make_curve(fname, &c, pts, &sp)))
        goto fail;
    tmk_status s;
    const void *ip = PyArray_DATA(in);
    void *op = PyArray_DATA(out);
    if (c.typenum == NPY_FLOAT)
        TMKPY_NOGIL(n, s = inverse ? tmk_curve_u_at_length_f32(curve, ip, op, (size_t)n)
                                   : tmk_curve_length_at_f32(curve, ip, op, (size_t)n));
    else
        TMKPY_NOGIL(n, s = inverse ? tmk_curve_u_at_length_f64(curve, ip, op, (size_t)n)
                                   : tmk_curve_length_at_f64(curve, ip, op, (size_t)n));
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, s == TMK_ERR_OVERLAP ? "out partly overlaps its input (only exactly it, in place, is allowed)" : param);
        goto fail;
    }
    tmk_curve_destroy(curve);
    Py_DECREF(in);
    Py_DECREF(pts);
    return (PyObject *)out;
fail:
    tmk_curve_destroy(curve);
    Py_XDECREF(in);
    Py_XDECREF(pts);
    Py_XDECREF(out);
    return NULL;
}

static PyObject *py_curve_length_at(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    return array_call("tmk.curve_length_at", "u", 0, args, nargs, kwnames);
}

static PyObject *py_curve_u_at_length(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    return array_call("tmk.curve_u_at_length", "s", 1, args, nargs, kwnames);
}

static PyObject *py_curve_sample_by_length(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"points", "nout", "nderiv", "kind", "ends", "alpha", "out", NULL};
    const char *fname = "tmk.curve_sample_by_length";
    PyObject *v[7];
    tmk_curve_spec sp;
    Py_ssize_t nout, nd;
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 2, v) || spec_args(fname, v[3], v[4], v[5], &sp) ||
        tmkpy_size_arg(v[1], fname, "nout", 0, 0, &nout) || tmkpy_size_arg(v[2], fname, "nderiv", 0, 0, &nd))
        return NULL;
    if (nd > 2) {
        PyErr_Format(PyExc_ValueError, "%s: nderiv = %zd is out of range (0, 1 or 2)", fname, nd);
        return NULL;
    }
    if (nout == 1) {
        PyErr_Format(PyExc_ValueError, "%s: nout = 1: %s (%s): a first point at u = 0 and a last at u = nseg need 2",
                     fname, tmk_status_string(TMK_ERR_SIZE), tmkpy_status_name(TMK_ERR_SIZE));
        return NULL;
    }
    tmkpy_call c = {fname, "points", 0};
    PyArrayObject *pts = NULL, *out = NULL;
    tmk_curve *curve = NULL;
    if (tmkpy_param(v[0], &c, "points", 2, 2, &pts)) return NULL;
    const npy_intp dim = PyArray_DIM(pts, 1);
    const npy_intp shape[3] = {nd + 1, nout, dim};
    /* nderiv 0: (nout, dim); else (nderiv + 1, nout, dim), order o in out[o] */
    if (tmkpy_output(v[6], &c, nd ? 3 : 2, nd ? shape : shape + 1, &out) || !(curve = make_curve(fname, &c, pts, &sp)))
        goto fail;
    if (nd && PyArray_STRIDE(out, 1) != dim * PyArray_ITEMSIZE(out)) {
        PyErr_Format(PyExc_ValueError, "%s: out: each order's points must be contiguous", fname);
        goto fail;
    }
    if (!nd && nout > 1 && PyArray_STRIDE(out, 0) != dim * PyArray_ITEMSIZE(out)) {
        PyErr_Format(PyExc_ValueError, "%s: out: the points must be contiguous", fname);
        goto fail;
    }
    void *o[3];
    for (int k = 0; k <= nd; k++) o[k] = PyArray_BYTES(out) + (nd ? k * PyArray_STRIDE(out, 0) : 0);
    tmk_status s;
    if (c.typenum == NPY_FLOAT)
        TMKPY_NOGIL(nout, s = tmk_curve_sample_by_length_f32(curve, (size_t)nout, (int)nd, (float *const *)o, (size_t)dim));
    else
        TMKPY_NOGIL(nout, s = tmk_curve_sample_by_length_f64(curve, (size_t)nout, (int)nd, (double *const *)o, (size_t)dim));
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, "out");
        goto fail;
    }
    tmk_curve_destroy(curve);
    Py_DECREF(pts);
    return (PyObject *)out;
fail:
    tmk_curve_destroy(curve);
    Py_XDECREF(pts);
    Py_XDECREF(out);
    return NULL;
}

#define SPEC_DOC                                                                                   \
    "points: (npoints, dim) float32 or float64, dim 1..16; kind 'catmull_rom' (default), 'bspline',\n" \
    "'bezier' or 'hermite'; ends 'open' (default), 'through' or 'closed'; alpha (Catmull-Rom) in [0, 1],\n" \
    "default 0.5 (centripetal). The curve (tmk_curve_create with TMK_CURVE_ARC_LENGTH) is made for the\n" \
    "call and freed after it."

PyMethodDef tmkpy_arclen_functions[] = {
    {"curve_length", FASTCALL(py_curve_length),
     "curve_length(points, kind='catmull_rom', ends='open', alpha=0.5) -> float\n\n"
     "The arc length over u in [0, segments] (relative error <= 1e-11). " SPEC_DOC},
    {"curve_length_at", FASTCALL(py_curve_length_at),
     "curve_length_at(points, u, kind='catmull_rom', ends='open', alpha=0.5, out=None) -> ndarray\n\n"
     "s[i] = arc length from u = 0 to u[i] (u clamped to [0, segments]; NaN gives NaN). The dtype follows\n"
     "u; out may be exactly u (in place). " SPEC_DOC},
    {"curve_u_at_length", FASTCALL(py_curve_u_at_length),
     "curve_u_at_length(points, s, kind='catmull_rom', ends='open', alpha=0.5, out=None) -> ndarray\n\n"
     "The inverse: u[i] with length_at(u[i]) = s[i] (s clamped to [0, length]; NaN gives NaN). The dtype\n"
     "follows s; out may be exactly s (in place). " SPEC_DOC},
    {"curve_sample_by_length", FASTCALL(py_curve_sample_by_length),
     "curve_sample_by_length(points, nout, nderiv=0, kind='catmull_rom', ends='open', alpha=0.5, out=None)\n"
     "-> ndarray\n\n"
     "nout points evenly spaced along the curve (at arc lengths i * length / (nout - 1), the first at\n"
     "u = 0, the last at u = segments): shape (nout, dim) for nderiv 0, else (nderiv + 1, nout, dim)\n"
     "with d/du of order o in [o]. nout = 1 is a ValueError. The dtype follows points. " SPEC_DOC},
    {NULL, NULL, 0, NULL},
};
