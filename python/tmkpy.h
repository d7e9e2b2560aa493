/* tmkpy.h -- what the files of the Python module tmk share: argument parsing, array conversion, statuses as exceptions, the GIL rule. */
#ifndef TMKPY_H
#define TMKPY_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
/* One numpy API table for the whole module: module.c imports it, the other files use it. */
#define PY_ARRAY_UNIQUE_SYMBOL tmkpy_ARRAY_API
#ifndef TMKPY_IMPORT_ARRAY
#define NO_IMPORT_ARRAY
#endif
#include <numpy/arrayobject.h>

#include <tmk.h>

/* ---- Arguments of METH_FASTCALL | METH_KEYWORDS functions ------------------------------------ */
/* names: the parameters in order, NULL-terminated; the first nreq are required. vals[i] receives
 * a borrowed reference or NULL (not given; None counts as given). Hand-written because
 * PyArg_ParseTupleAndKeywords costs more than the rest of a one-sample call. */
int tmkpy_parse(const char *fname, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                const char *const *names, int nreq, PyObject **vals);
/* An int argument >= min (a missing one gives dflt); ValueError naming it otherwise. */
int tmkpy_size_arg(PyObject *obj, const char *fname, const char *argname, Py_ssize_t min,
                   Py_ssize_t dflt, Py_ssize_t *out);

/* A METH_FASTCALL | METH_KEYWORDS entry of a PyMethodDef table. */
#define FASTCALL(f) (PyCFunction)(void (*)(void))(f), METH_FASTCALL | METH_KEYWORDS

/* ---- Arrays ---------------------------------------------------------------------------------- */
/* The element type of one call: taken from the parameter array (t, u, or the points of
 * spline_sample), which every other array of the call must match. */
typedef struct tmkpy_call {
    const char *fname;     /* "tmk.eval", for messages */
    const char *dtype_arg; /* the argument the dtype came from, for messages */
    int typenum;           /* NPY_FLOAT or NPY_DOUBLE */
} tmkpy_call;

/* The parameter array: a numpy array must be float32 or float64 (TypeError otherwise); anything
 * else goes through numpy.asarray and, unless that gives float32 or float64, becomes float64.
 * ndim must be between min_ndim and max_ndim. Sets c->typenum and *arr (a new reference, whose
 * last axis is contiguous and in native byte order: the original when it already is). */
int tmkpy_param(PyObject *obj, tmkpy_call *c, const char *argname, int min_ndim, int max_ndim,
                PyArrayObject **arr);
/* An input of the call's dtype with ndim axes; shape[d] >= 0 must match (-1: any). A numpy array
 * must have the call's dtype (TypeError); other array-likes are converted to it. Wrong ndim or
 * shape: ValueError naming the argument. *arr: new reference, last axis contiguous and native
 * (no copy when the array already is). */
int tmkpy_input(PyObject *obj, const tmkpy_call *c, const char *argname, int ndim,
                const npy_intp *shape, PyArrayObject **arr);
/* The same with any shape of min_ndim to max_ndim axes. */
int tmkpy_input_nd(PyObject *obj, const tmkpy_call *c, const char *argname, int min_ndim,
                   int max_ndim, PyArrayObject **arr);
/* The output: None or NULL allocates a C-contiguous array of shape; otherwise obj must be a
 * writable numpy array of the call's dtype (native order), of exactly that shape, with a
 * contiguous last axis, else ValueError. *arr: new reference. */
int tmkpy_output(PyObject *obj, const tmkpy_call *c, int ndim, const npy_intp *shape,
                 PyArrayObject **arr);
/* The knots of one channel: a (4, n) array, or a sequence of four arrays of n (named k[0] .. k[3]
 * in messages); row pointers into ptr, the arrays that hold them into keep (new references or
 * NULL; release with tmkpy_release). */
int tmkpy_knots(PyObject *obj, const tmkpy_call *c, const char *argname, npy_intp n,
                const void *ptr[4], PyArrayObject *keep[4]);
void tmkpy_release(PyArrayObject **arrs, int n);

/* A pointer to row i of a 2-D array (or the data of a 1-D one for i = 0). */
static inline char *tmkpy_row(PyArrayObject *a, npy_intp i)
{
    return PyArray_BYTES(a) + (PyArray_NDIM(a) > 1 ? i * PyArray_STRIDE(a, 0) : 0);
}
/* The byte range [lo, hi) an array's elements span (any strides). */
void tmkpy_extent(PyArrayObject *a, char **lo, char **hi);

/* ---- Statuses -------------------------------------------------------------------------------- */
/* Sets the exception for a failed tmk call and returns NULL: TMK_ERR_SIZE, _OVERLAP, _DOMAIN and
 * _INVALID raise ValueError (with the status text and what: the argument at fault), _UNSUPPORTED
 * RuntimeError, _NOMEM MemoryError, anything else SystemError (a binding bug). */
PyObject *tmkpy_status_error(tmk_status s, const char *fname, const char *what);
const char *tmkpy_status_name(tmk_status s);

/* ---- The GIL --------------------------------------------------------------------------------- */
/* Calls of at least this many samples (or channel-samples) release the GIL while tmk runs: below
 * it, releasing and retaking costs more than the call. tmk._gil_threshold() reads and sets it. */
extern Py_ssize_t tmkpy_gil_min_n;
#define TMKPY_NOGIL(n, stmt)                                                                     \
    do {                                                                                         \
        if ((Py_ssize_t)(n) >= tmkpy_gil_min_n) {                                                \
            Py_BEGIN_ALLOW_THREADS stmt; Py_END_ALLOW_THREADS                                    \
        } else {                                                                                 \
            stmt;                                                                                \
        }                                                                                        \
    } while (0)

/* ---- Basis ----------------------------------------------------------------------------------- */
typedef struct tmkpy_basis {
    PyObject_HEAD
    tmk_basis b;
} tmkpy_basis;
extern PyTypeObject tmkpy_basis_type;
/* A new tmk.Basis holding b. */
PyObject *tmkpy_basis_new(const tmk_basis *b);
/* A basis argument: a tmk.Basis, or anything numpy turns into a 4x4 real array. */
int tmkpy_basis_arg(PyObject *obj, const char *fname, const char *argname, tmk_basis *out);

/* ---- What each file adds to the module -------------------------------------------------------- */
extern PyMethodDef tmkpy_basis_functions[];
extern PyMethodDef tmkpy_eval_functions[];
extern PyTypeObject tmkpy_lut_type;
extern PyTypeObject tmkpy_curve_type;

#endif /* TMKPY_H */
