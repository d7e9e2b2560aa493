/* eval.c -- the evaluation calls of the Python module: eval, eval_batched, eval_reference, Lut, spline_eval, spline_sample. */
#include "tmkpy.h"

#include <string.h>

/* Pointer arrays of the batched calls: on the stack for the usual few channels. */
#define SMALL_CHANNELS 16

/* ---- eval, eval_reference -------------------------------------------------------------------- */

enum strategy { DIRECT, BATCHED, REFERENCE };

/* One single-channel evaluation: eval, eval_reference and Lut.eval (lut != NULL). */
static PyObject *eval_one(const char *fname, const tmk_basis *b, const tmk_lut *lut,
                          enum strategy st, PyObject *t_obj, PyObject *k_obj, PyObject *out_obj)
{
    tmkpy_call c = {fname, "t", 0};
    PyArrayObject *t = NULL, *out = NULL, *keep[4] = {NULL, NULL, NULL, NULL};
    const void *kp[4];
    if (tmkpy_param(t_obj, &c, "t", 1, 1, &t)) return NULL;
    const npy_intp n = PyArray_DIM(t, 0);
    if (tmkpy_knots(k_obj, &c, "k", n, kp, keep)) goto fail;
    if (tmkpy_output(out_obj, &c, 1, &n, &out)) goto fail;
    tmk_status s;
    const void *tp = PyArray_DATA(t);
    void *op = PyArray_DATA(out);
    if (c.typenum == NPY_FLOAT) {
        const tmk_knots_f32 k = {{kp[0], kp[1], kp[2], kp[3]}};
        float *o[1] = {op};
        if (lut)
            TMKPY_NOGIL(n, s = tmk_eval_lut_f32(lut, tp, k, op, (size_t)n));
        else if (st == DIRECT)
            TMKPY_NOGIL(n, s = tmk_eval_f32(b, tp, k, op, (size_t)n));
        else if (st == BATCHED)
            TMKPY_NOGIL(n, s = tmk_eval_batched_f32(b, tp, &k, o, 1, (size_t)n));
        else
            TMKPY_NOGIL(n, s = tmk_eval_reference_f32(b, tp, k, op, (size_t)n));
    } else {
        const tmk_knots_f64 k = {{kp[0], kp[1], kp[2], kp[3]}};
        double *o[1] = {op};
        if (lut)
            TMKPY_NOGIL(n, s = tmk_eval_lut_f64(lut, tp, k, op, (size_t)n));
        else if (st == DIRECT)
            TMKPY_NOGIL(n, s = tmk_eval_f64(b, tp, k, op, (size_t)n));
        else if (st == BATCHED)
            TMKPY_NOGIL(n, s = tmk_eval_batched_f64(b, tp, &k, o, 1, (size_t)n));
        else
            TMKPY_NOGIL(n, s = tmk_eval_reference_f64(b, tp, k, op, (size_t)n));
    }
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, s == TMK_ERR_OVERLAP ? "out partly overlaps t or k (only exactly one of them, in place, is allowed)" : "t");
        goto fail;
    }
    Py_DECREF(t);
    tmkpy_release(keep, 4);
    return (PyObject *)out;
fail:
    Py_XDECREF(t);
    Py_XDECREF(out);
    tmkpy_release(keep, 4);
    return NULL;
}

static int strategy_arg(PyObject *obj, enum strategy *st)
{
    static const char *const names[] = {"direct", "batched", "reference"};
    *st = DIRECT;
    if (!obj || obj == Py_None) return 0;
    if (PyUnicode_Check(obj))
        for (int i = 0; i < 3; i++)
            if (PyUnicode_CompareWithASCIIString(obj, names[i]) == 0) {
                *st = (enum strategy)i;
                return 0;
            }
    PyErr_Format(PyExc_ValueError, "tmk.eval: strategy must be 'direct', 'batched' or 'reference', not %R", obj);
    return -1;
}

static PyObject *py_eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"basis", "t", "k", "out", "strategy", NULL};
    PyObject *v[5];
    if (tmkpy_parse("tmk.eval", args, nargs, kwnames, names, 3, v)) return NULL;
    enum strategy st;
    tmk_basis b;
    if (strategy_arg(v[4], &st) || tmkpy_basis_arg(v[0], "tmk.eval", "basis", &b)) return NULL;
    return eval_one("tmk.eval", &b, NULL, st, v[1], v[2], v[3]);
}

static PyObject *py_eval_reference(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"basis", "t", "k", "out", NULL};
    PyObject *v[4];
    if (tmkpy_parse("tmk.eval_reference", args, nargs, kwnames, names, 3, v)) return NULL;
    tmk_basis b;
    if (tmkpy_basis_arg(v[0], "tmk.eval_reference", "basis", &b)) return NULL;
    return eval_one("tmk.eval_reference", &b, NULL, REFERENCE, v[1], v[2], v[3]);
}

/* ---- eval_batched ---------------------------------------------------------------------------- */

static PyObject *py_eval_batched(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"basis", "t", "knots", "out", NULL};
    const char *fname = "tmk.eval_batched";
    PyObject *v[4];
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 3, v)) return NULL;
    tmk_basis b;
    if (tmkpy_basis_arg(v[0], fname, "basis", &b)) return NULL;
    tmkpy_call c = {fname, "t", 0};
    PyArrayObject *t = NULL, *kn = NULL, *out = NULL;
    void *small[SMALL_CHANNELS * 5], **ptrs = small;
    if (tmkpy_param(v[1], &c, "t", 1, 1, &t)) return NULL;
    const npy_intp n = PyArray_DIM(t, 0);
    const npy_intp kshape[3] = {-1, 4, n};
    if (tmkpy_input(v[2], &c, "knots", 3, kshape, &kn)) goto fail;
    const npy_intp nch = PyArray_DIM(kn, 0);
    const npy_intp oshape[2] = {nch, n};
    if (tmkpy_output(v[3], &c, 2, oshape, &out)) goto fail;
    /* 4 knot pointers and 1 output pointer a channel: tmk_knots_f32/_f64 are four pointers */
    if (nch > SMALL_CHANNELS) {
        ptrs = PyMem_Malloc((size_t)nch * 5 * sizeof *ptrs);
        if (!ptrs) {
            PyErr_NoMemory();
            goto fail;
        }
    }
    void **outs = ptrs + 4 * nch;
    for (npy_intp ch = 0; ch < nch; ch++) {
        for (int j = 0; j < 4; j++)
            ptrs[4 * ch + j] = PyArray_BYTES(kn) + ch * PyArray_STRIDE(kn, 0) + j * PyArray_STRIDE(kn, 1);
        outs[ch] = tmkpy_row(out, ch);
    }
    tmk_status s;
    const void *tp = PyArray_DATA(t);
    if (c.typenum == NPY_FLOAT) {
        _Static_assert(sizeof(tmk_knots_f32) == 4 * sizeof(void *), "four pointers");
        TMKPY_NOGIL(n * nch, s = tmk_eval_batched_f32(&b, tp, (const tmk_knots_f32 *)ptrs,
                                                      (float *const *)outs, (size_t)nch, (size_t)n));
    } else {
        _Static_assert(sizeof(tmk_knots_f64) == 4 * sizeof(void *), "four pointers");
        TMKPY_NOGIL(n * nch, s = tmk_eval_batched_f64(&b, tp, (const tmk_knots_f64 *)ptrs,
                                                      (double *const *)outs, (size_t)nch, (size_t)n));
    }
    if (ptrs != small) PyMem_Free(ptrs);
    ptrs = small;
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, s == TMK_ERR_OVERLAP
            ? "out overlaps t, another channel's knots, another output row, or its own knots partly (only out[c] == knots[c, j], in place, is allowed)"
            : "knots");
        goto fail;
    }
    Py_DECREF(t);
    Py_DECREF(kn);
    return (PyObject *)out;
fail:
    if (ptrs != small) PyMem_Free(ptrs);
    Py_XDECREF(t);
    Py_XDECREF(kn);
    Py_XDECREF(out);
    return NULL;
}

/* ---- Lut ------------------------------------------------------------------------------------- */

typedef struct tmkpy_lut {
    PyObject_HEAD
    tmk_lut *lut;
    tmk_basis basis;
} tmkpy_lut;

static PyObject *lut_tp_new(PyTypeObject *type, PyObject *args, PyObject *kwds)
{
    static char *names[] = {"basis", "entries", NULL};
    PyObject *bo, *eo;
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "OO:Lut", names, &bo, &eo)) return NULL;
    tmk_basis b;
    Py_ssize_t entries;
    if (tmkpy_basis_arg(bo, "tmk.Lut", "basis", &b) || tmkpy_size_arg(eo, "tmk.Lut", "entries", 2, 0, &entries))
        return NULL;
    tmk_lut *lut = NULL;
    const tmk_status s = tmk_lut_create(&b, (size_t)entries, &lut);
    if (s != TMK_OK)
        return tmkpy_status_error(s, "tmk.Lut", s == TMK_ERR_SIZE ? "entries must be 2 .. tmk.LUT_MAX_ENTRIES" : "basis");
    tmkpy_lut *self = (tmkpy_lut *)type->tp_alloc(type, 0);
    if (!self) {
        tmk_lut_destroy(lut);
        return NULL;
    }
    self->lut = lut;
    self->basis = b;
    return (PyObject *)self;
}

static void lut_dealloc(PyObject *self)
{
    tmk_lut_destroy(((tmkpy_lut *)self)->lut);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *lut_eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    static const char *const names[] = {"t", "k", "out", NULL};
    PyObject *v[3];
    if (tmkpy_parse("tmk.Lut.eval", args, nargs, kwnames, names, 2, v)) return NULL;
    tmkpy_lut *l = (tmkpy_lut *)self;
    return eval_one("tmk.Lut.eval", &l->basis, l->lut, DIRECT, v[0], v[1], v[2]);
}

static PyObject *lut_weight_error(PyObject *self, void *unused)
{
    (void)unused;
    return PyFloat_FromDouble(tmk_lut_weight_error(((tmkpy_lut *)self)->lut));
}
static PyObject *lut_entries(PyObject *self, void *unused)
{
    (void)unused;
    return PyLong_FromSize_t(tmk_lut_entries(((tmkpy_lut *)self)->lut));
}
static PyObject *lut_basis(PyObject *self, void *unused)
{
    (void)unused;
    return tmkpy_basis_new(&((tmkpy_lut *)self)->basis);
}
static PyObject *lut_reduce(PyObject *self, PyObject *unused)
{
    (void)unused;
    tmkpy_lut *l = (tmkpy_lut *)self;
    return Py_BuildValue("O(Nn)", (PyObject *)Py_TYPE(self), tmkpy_basis_new(&l->basis),
                         (Py_ssize_t)tmk_lut_entries(l->lut));
}

static PyGetSetDef lut_getset[] = {
    {"weight_error", lut_weight_error, NULL,
     "E, an upper bound on the interpolation error of the table's weights over t in [0, 1]\n"
     "(tmk_lut_weight_error): |out - exact| <= E sum|k_j| + 2^-19 sum_j |k_j| sum_r |M_rj| + U.", NULL},
    {"entries", lut_entries, NULL, "The number of rows, t_i = i / (entries - 1).", NULL},
    {"basis", lut_basis, NULL, "The basis the table was built for.", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef lut_methods[] = {
    {"eval", FASTCALL(lut_eval),
     "eval(t, k, out=None) -> ndarray\n\nThe table strategy: t clamped to [0, 1] (NaN gives NaN), the two rows around it\n"
     "interpolated, dotted with the knots k (a (4, n) array or four arrays of n). As tmk.eval\n"
     "otherwise; float32 and float64 alike (the table keeps rows of both)."},
    {"__reduce__", lut_reduce, METH_NOARGS, NULL},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tmkpy_lut_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tmk.Lut",
    .tp_basicsize = sizeof(tmkpy_lut),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Lut(basis, entries)\n\nA lookup table of the weights t*M at entries values of t in [0, 1] (2 <= entries <=\n"
              "LUT_MAX_ENTRIES), immutable and safe to share between threads. ValueError for a size out of\n"
              "range or a non-finite basis entry.",
    .tp_new = lut_tp_new,
    .tp_dealloc = lut_dealloc,
    .tp_getset = lut_getset,
    .tp_methods = lut_methods,
};

/* ---- Whole splines --------------------------------------------------------------------------- */

/* nseg for npoints and step, after the shape rules of tmk.h (checked here even for an empty
 * call, which tmk itself accepts without looking: a bad shape is an error whatever the size). */
static int spline_shape(const char *fname, npy_intp npoints, Py_ssize_t step, npy_intp *nseg)
{
    if (npoints < 4 || (npoints - 4) % step != 0 || (npoints - 4) / step + 1 >= ((npy_intp)1 << 31)) {
        PyErr_Format(PyExc_ValueError,
                     "%s: points has %zd values per channel; a spline with step %zd needs 4 + step * (segments - 1) "
                     "of them (segments < 2^31)", fname, (Py_ssize_t)npoints, step);
        return -1;
    }
    *nseg = (npoints - 4) / step + 1;
    return 0;
}

static PyObject *py_spline_eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"basis", "points", "u", "step", "out", NULL};
    const char *fname = "tmk.spline_eval";
    PyObject *v[5];
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 3, v)) return NULL;
    tmk_basis b;
    Py_ssize_t step;
    if (tmkpy_basis_arg(v[0], fname, "basis", &b) || tmkpy_size_arg(v[3], fname, "step", 1, 1, &step))
        return NULL;
    tmkpy_call c = {fname, "u", 0};
    PyArrayObject *u = NULL, *pts = NULL, *out = NULL;
    void *small[SMALL_CHANNELS * 2], **ptrs = small;
    if (tmkpy_param(v[2], &c, "u", 1, 1, &u)) return NULL;
    const npy_intp n = PyArray_DIM(u, 0);
    /* points: (npoints,) or (channels, npoints) */
    if (tmkpy_input_nd(v[1], &c, "points", 1, 2, &pts)) goto fail;
    const int batched = PyArray_NDIM(pts) == 2;
    const npy_intp npoints = PyArray_DIM(pts, batched), nch = batched ? PyArray_DIM(pts, 0) : 1;
    npy_intp nseg;
    if (spline_shape(fname, npoints, step, &nseg)) goto fail;
    const npy_intp oshape[2] = {nch, n};
    if (tmkpy_output(v[4], &c, batched ? 2 : 1, batched ? oshape : &n, &out)) goto fail;
    tmk_status s;
    const void *up = PyArray_DATA(u);
    if (!batched) {
        const void *pp = PyArray_DATA(pts);
        void *op = PyArray_DATA(out);
        if (c.typenum == NPY_FLOAT)
            TMKPY_NOGIL(n, s = tmk_spline_eval_f32(&b, (size_t)step, pp, (size_t)npoints, up, op, (size_t)n));
        else
            TMKPY_NOGIL(n, s = tmk_spline_eval_f64(&b, (size_t)step, pp, (size_t)npoints, up, op, (size_t)n));
    } else {
        if (nch > SMALL_CHANNELS) {
            ptrs = PyMem_Malloc((size_t)nch * 2 * sizeof *ptrs);
            if (!ptrs) {
                PyErr_NoMemory();
                goto fail;
            }
        }
        void **outs = ptrs + nch;
        for (npy_intp ch = 0; ch < nch; ch++) {
            ptrs[ch] = tmkpy_row(pts, ch);
            outs[ch] = tmkpy_row(out, ch);
        }
        if (c.typenum == NPY_FLOAT)
            TMKPY_NOGIL(n * nch, s = tmk_spline_eval_batched_f32(&b, (size_t)step, (const float *const *)ptrs,
                                                                 (size_t)npoints, up, (float *const *)outs,
                                                                 (size_t)nch, (size_t)n));
        else
            TMKPY_NOGIL(n * nch, s = tmk_spline_eval_batched_f64(&b, (size_t)step, (const double *const *)ptrs,
                                                                 (size_t)npoints, up, (double *const *)outs,
                                                                 (size_t)nch, (size_t)n));
        if (ptrs != small) PyMem_Free(ptrs);
        ptrs = small;
    }
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, s == TMK_ERR_OVERLAP
            ? (batched ? "out overlaps u, points or another output row" : "out overlaps points, or u partly (out may be exactly u)")
            : "points");
        goto fail;
    }
    Py_DECREF(u);
    Py_DECREF(pts);
    return (PyObject *)out;
fail:
    if (ptrs != small) PyMem_Free(ptrs);
    Py_XDECREF(u);
    Py_XDECREF(pts);
    Py_XDECREF(out);
    return NULL;
}

static PyObject *py_spline_sample(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    (void)self;
    static const char *const names[] = {"basis", "points", "per_segment", "step", "out", NULL};
    const char *fname = "tmk.spline_sample";
    PyObject *v[5];
    if (tmkpy_parse(fname, args, nargs, kwnames, names, 3, v)) return NULL;
    tmk_basis b;
    Py_ssize_t step, per;
    if (tmkpy_basis_arg(v[0], fname, "basis", &b) || tmkpy_size_arg(v[2], fname, "per_segment", 1, 1, &per) ||
        tmkpy_size_arg(v[3], fname, "step", 1, 1, &step))
        return NULL;
    tmkpy_call c = {fname, "points", 0};
    PyArrayObject *pts = NULL, *out = NULL;
    if (tmkpy_param(v[1], &c, "points", 1, 2, &pts)) return NULL;
    const int batched = PyArray_NDIM(pts) == 2;
    const npy_intp npoints = PyArray_DIM(pts, batched), nch = batched ? PyArray_DIM(pts, 0) : 1;
    npy_intp nseg;
    if (spline_shape(fname, npoints, step, &nseg)) goto fail;
    /* the sample numbers j of j / per_segment must be exact in the element type */
    const long long per_max = c.typenum == NPY_FLOAT ? 1LL << 24 : 1LL << 53;
    const npy_intp esize = c.typenum == NPY_FLOAT ? 4 : 8;
    if ((long long)per > per_max || nseg > (NPY_MAX_INTP / esize - 1) / per) {
        PyErr_Format(PyExc_ValueError, "%s: per_segment = %zd is out of range (at most %lld, and segments * per_segment + 1 "
                     "samples must fit in memory)", fname, per, per_max);
        goto fail;
    }
    const npy_intp nout = nseg * per + 1;
    const npy_intp oshape[2] = {nch, nout};
    if (tmkpy_output(v[4], &c, batched ? 2 : 1, batched ? oshape : &nout, &out)) goto fail;
    if (batched && v[4] && v[4] != Py_None && nch > 0) {
        /* one call a channel: a row of out must not overlap another row, nor any channel's
         * points (tmk checks only the points of the row's own call); rows are contiguous */
        char *olo, *ohi, *plo, *phi;
        tmkpy_extent(out, &olo, &ohi);
        tmkpy_extent(pts, &plo, &phi);
        const npy_intp rs = PyArray_STRIDE(out, 0), obytes = nout * esize, pbytes = npoints * esize;
        int bad = nch > 1 && (rs < 0 ? -rs : rs) < obytes;
        if (olo < phi && plo < ohi)
            for (npy_intp i = 0; i < nch && !bad; i++)
                for (npy_intp j = 0; j < nch && !bad; j++) {
                    const char *o = tmkpy_row(out, i), *p = tmkpy_row(pts, j);
                    bad = o < p + pbytes && p < o + obytes;
                }
        if (bad) {
            PyErr_Format(PyExc_ValueError, "%s: out overlaps points, or its rows overlap each other: %s (%s)",
                         fname, tmk_status_string(TMK_ERR_OVERLAP), tmkpy_status_name(TMK_ERR_OVERLAP));
            goto fail;
        }
    }
    tmk_status s = TMK_OK;
    if (c.typenum == NPY_FLOAT)
        TMKPY_NOGIL(nout * nch, for (npy_intp ch = 0; ch < nch && s == TMK_OK; ch++)
            s = tmk_spline_sample_f32(&b, (size_t)step, (const float *)tmkpy_row(pts, ch), (size_t)npoints,
                                      (size_t)per, (float *)tmkpy_row(out, ch), (size_t)nout));
    else
        TMKPY_NOGIL(nout * nch, for (npy_intp ch = 0; ch < nch && s == TMK_OK; ch++)
            s = tmk_spline_sample_f64(&b, (size_t)step, (const double *)tmkpy_row(pts, ch), (size_t)npoints,
                                      (size_t)per, (double *)tmkpy_row(out, ch), (size_t)nout));
    if (s != TMK_OK) {
        tmkpy_status_error(s, fname, s == TMK_ERR_OVERLAP ? "out overlaps points" : "points");
        goto fail;
    }
    Py_DECREF(pts);
    return (PyObject *)out;
fail:
    Py_XDECREF(pts);
    Py_XDECREF(out);
    return NULL;
}

PyMethodDef tmkpy_eval_functions[] = {
    {"eval", FASTCALL(py_eval),
     "eval(basis, t, k, out=None, strategy='direct') -> ndarray\n\n"
     "out[i] = [t^3 t^2 t 1] M [k0 k1 k2 k3]^T at t[i] with knots k[j][i]. t: 1-D float32 or float64\n"
     "(the call's dtype); k: a (4, n) array or a sequence of four arrays of n; out: an array of n, or\n"
     "None for a new one (it may be exactly t or one of k's rows: in place). strategy: 'direct' (per\n"
     "sample, tmk_eval), 'batched' (the weights t*M first, tmk_eval_batched with one channel) or\n"
     "'reference' (the literal formula, scalar, as tmk.eval_reference). Returns out."},
    {"eval_reference", FASTCALL(py_eval_reference),
     "eval_reference(basis, t, k, out=None) -> ndarray\n\nThe literal formula in plain scalar code, never vectorized nor dispatched: the yardstick."},
    {"eval_batched", FASTCALL(py_eval_batched),
     "eval_batched(basis, t, knots, out=None) -> ndarray\n\n"
     "Channels sharing one t: knots of shape (channels, 4, n), out of shape (channels, n); the weights\n"
     "t*M are computed once per sample. out[c] may be exactly one of knots[c]'s rows (in place)."},
    {"spline_eval", FASTCALL(py_spline_eval),
     "spline_eval(basis, points, u, step=1, out=None) -> ndarray\n\n"
     "A chain of control values at parameters u in [0, segments] (clamped; NaN gives NaN): segment s\n"
     "uses points[s*step + j], j = 0..3, at t = u - s. step 1: Catmull-Rom, cardinal, B-spline chains;\n"
     "step 3: Bezier chains sharing end points. points: (npoints,) with out (n,), or (channels,\n"
     "npoints) with out (channels, n). The dtype follows u. out may be exactly u (single channel)."},
    {"spline_sample", FASTCALL(py_spline_sample),
     "spline_sample(basis, points, per_segment, step=1, out=None) -> ndarray\n\n"
     "The chain sampled uniformly: per_segment samples a segment at t = j/per_segment, then the end\n"
     "point: segments * per_segment + 1 values (a row of them per channel for 2-D points). The dtype\n"
     "follows points."},
    {NULL, NULL, 0, NULL},
};
