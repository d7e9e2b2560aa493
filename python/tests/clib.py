"""clib.py -- the C library itself through ctypes (libtmk.so of a separate meson build), to hold the module to "equal to the C call, bit for bit"."""
import ctypes as C
import os

import numpy as np

F32P, F64P = C.POINTER(C.c_float), C.POINTER(C.c_double)
ISAS = ("scalar", "sse2", "avx2", "avx512", "neon")  # tmk_isa order in tmk.h


class Basis(C.Structure):
    _fields_ = [("m", C.c_double * 16)]


class CurveSpec(C.Structure):
    _fields_ = [("kind", C.c_int), ("ends", C.c_int), ("alpha", C.c_double), ("basis", C.POINTER(Basis)),
                ("step", C.c_size_t), ("dim", C.c_size_t), ("flags", C.c_uint)]


CURVE_KINDS = ("catmull_rom", "bspline", "bezier", "hermite", "basis")  # tmk_curve_kind order
CURVE_ENDS = ("open", "through", "closed")  # tmk_curve_ends order


class Knots32(C.Structure):
    _fields_ = [("k", F32P * 4)]


class Knots64(C.Structure):
    _fields_ = [("k", F64P * 4)]


def _ptr(a, dt):
    assert a.dtype == dt and (a.ndim == 0 or a.strides[-1] == a.itemsize), "clib wants contiguous rows"
    return a.ctypes.data_as(F32P if dt == np.float32 else F64P)


class CLib:
    """The entry points of tmk.h the tests compare the module with. Every call asserts TMK_OK."""

    def __init__(self, path):
        self.path = path
        self.lib = L = C.CDLL(path)
        for name in ("bezier", "catmull_rom", "bspline", "hermite"):
            getattr(L, "tmk_basis_" + name).restype = Basis
        L.tmk_basis_cardinal.restype = Basis
        L.tmk_basis_cardinal.argtypes = [C.c_double]
        L.tmk_basis_derivative.restype = Basis
        L.tmk_basis_derivative.argtypes = [C.POINTER(Basis)]
        L.tmk_version.restype = C.c_char_p
        L.tmk_status_string.restype = C.c_char_p
        L.tmk_isa_select.argtypes = [C.c_int]
        L.tmk_isa_active.restype = C.c_int
        L.tmk_isa_available.argtypes = [C.c_int]
        L.tmk_specialize.argtypes = [C.c_int]
        L.tmk_basis_kind.argtypes = [C.POINTER(Basis)]
        L.tmk_kind_name.restype = C.c_char_p
        L.tmk_lut_create.argtypes = [C.POINTER(Basis), C.c_size_t, C.POINTER(C.c_void_p)]
        L.tmk_lut_destroy.argtypes = [C.c_void_p]
        L.tmk_lut_weight_error.argtypes = [C.c_void_p]
        L.tmk_lut_weight_error.restype = C.c_double
        L.tmk_curve_destroy.argtypes = [C.c_void_p]
        for sfx, P, K in (("f32", F32P, Knots32), ("f64", F64P, Knots64)):
            for name in ("eval", "eval_reference"):
                getattr(L, f"tmk_{name}_{sfx}").argtypes = [C.POINTER(Basis), P, K, P, C.c_size_t]
            getattr(L, f"tmk_eval_batched_{sfx}").argtypes = [C.POINTER(Basis), P, C.POINTER(K), C.POINTER(P),
                                                              C.c_size_t, C.c_size_t]
            getattr(L, f"tmk_eval_lut_{sfx}").argtypes = [C.c_void_p, P, K, P, C.c_size_t]
            getattr(L, f"tmk_spline_eval_{sfx}").argtypes = [C.POINTER(Basis), C.c_size_t, P, C.c_size_t, P, P,
                                                             C.c_size_t]
            getattr(L, f"tmk_spline_eval_batched_{sfx}").argtypes = [C.POINTER(Basis), C.c_size_t, C.POINTER(P),
                                                                     C.c_size_t, P, C.POINTER(P), C.c_size_t,
                                                                     C.c_size_t]
            getattr(L, f"tmk_curve_create_{sfx}").argtypes = [C.POINTER(CurveSpec), P, C.c_size_t, C.c_size_t,
                                                              C.POINTER(C.c_void_p)]
            getattr(L, f"tmk_curve_eval_{sfx}").argtypes = [C.c_void_p, P, C.c_size_t, C.c_int, C.POINTER(P),
                                                            C.c_size_t]
            getattr(L, f"tmk_spline_sample_{sfx}").argtypes = [C.POINTER(Basis), C.c_size_t, P, C.c_size_t,
                                                               C.c_size_t, P, C.c_size_t]
            for name in ("length_at", "u_at_length"):
                getattr(L, f"tmk_curve_{name}_{sfx}").argtypes = [C.c_void_p, P, P, C.c_size_t]
            getattr(L, f"tmk_curve_sample_by_length_{sfx}").argtypes = [C.c_void_p, C.c_size_t, C.c_int,
                                                                        C.POINTER(P), C.c_size_t]
        L.tmk_curve_length.argtypes = [C.c_void_p]
        L.tmk_curve_length.restype = C.c_double

    # ---- small things
    def version(self):
        return self.lib.tmk_version().decode()

    def basis(self, name, *args):
        b = getattr(self.lib, "tmk_basis_" + name)(*args)
        return np.array(b.m[:], dtype=np.float64).reshape(4, 4)

    def derivative(self, m):
        return np.array(self.lib.tmk_basis_derivative(C.byref(self._b(m))).m[:]).reshape(4, 4)

    def kind(self, m):
        return self.lib.tmk_kind_name(self.lib.tmk_basis_kind(C.byref(self._b(m)))).decode()

    def isa_select(self, name):
        assert self.lib.tmk_isa_select(ISAS.index(name)) == 0, name

    def isa_available(self, name):
        return bool(self.lib.tmk_isa_available(ISAS.index(name)))

    def specialize(self, on):
        return self.lib.tmk_specialize(int(on))

    @staticmethod
    def _b(m):
        b = Basis()
        b.m[:] = [float(x) for x in np.asarray(m, dtype=np.float64).ravel()]
        return b

    def _ok(self, s):
        assert s == 0, self.lib.tmk_status_string(s).decode()

    # ---- evaluation: plain arrays in, a new array out
    def eval(self, m, t, k, strategy="direct"):
        dt = t.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        K = Knots32 if dt == np.float32 else Knots64
        t = np.ascontiguousarray(t)
        k = [np.ascontiguousarray(k[j]) for j in range(4)]
        out = np.empty(t.shape[0], dt)
        kn = K()
        for j in range(4):
            kn.k[j] = _ptr(k[j], dt)
        b = self._b(m)
        if strategy == "batched":
            P = F32P if dt == np.float32 else F64P
            outs = (P * 1)(_ptr(out, dt))
            self._ok(getattr(self.lib, f"tmk_eval_batched_{sfx}")(C.byref(b), _ptr(t, dt), C.byref(kn), outs, 1, len(t)))
        else:
            fn = {"direct": "eval", "reference": "eval_reference"}[strategy]
            self._ok(getattr(self.lib, f"tmk_{fn}_{sfx}")(C.byref(b), _ptr(t, dt), kn, _ptr(out, dt), len(t)))
        return out

    def eval_batched(self, m, t, knots):
        dt = t.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        K = Knots32 if dt == np.float32 else Knots64
        P = F32P if dt == np.float32 else F64P
        knots = np.ascontiguousarray(knots)
        nch = knots.shape[0]
        out = np.empty((nch, len(t)), dt)
        ch = (K * max(nch, 1))()
        outs = (P * max(nch, 1))()
        for c in range(nch):
            for j in range(4):
                ch[c].k[j] = _ptr(knots[c, j], dt)
            outs[c] = _ptr(out[c], dt)
        self._ok(getattr(self.lib, f"tmk_eval_batched_{sfx}")(C.byref(self._b(m)), _ptr(np.ascontiguousarray(t), dt),
                                                              ch, outs, nch, len(t)))
        return out

    def lut_eval(self, m, entries, t, k):
        dt = t.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        K = Knots32 if dt == np.float32 else Knots64
        lut = C.c_void_p()
        self._ok(self.lib.tmk_lut_create(C.byref(self._b(m)), entries, C.byref(lut)))
        try:
            k = [np.ascontiguousarray(k[j]) for j in range(4)]
            kn = K()
            for j in range(4):
                kn.k[j] = _ptr(k[j], dt)
            t = np.ascontiguousarray(t)
            out = np.empty(len(t), dt)
            self._ok(getattr(self.lib, f"tmk_eval_lut_{sfx}")(lut, _ptr(t, dt), kn, _ptr(out, dt), len(t)))
            return out, self.lib.tmk_lut_weight_error(lut)
        finally:
            self.lib.tmk_lut_destroy(lut)

    def spline_eval(self, m, points, u, step=1):
        dt = u.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        P = F32P if dt == np.float32 else F64P
        points = np.ascontiguousarray(points)
        u = np.ascontiguousarray(u)
        b = self._b(m)
        if points.ndim == 1:
            out = np.empty(len(u), dt)
            self._ok(getattr(self.lib, f"tmk_spline_eval_{sfx}")(C.byref(b), step, _ptr(points, dt), len(points),
                                                                 _ptr(u, dt), _ptr(out, dt), len(u)))
            return out
        nch = points.shape[0]
        out = np.empty((nch, len(u)), dt)
        pts = (P * nch)(*[_ptr(points[c], dt) for c in range(nch)])
        outs = (P * nch)(*[_ptr(out[c], dt) for c in range(nch)])
        self._ok(getattr(self.lib, f"tmk_spline_eval_batched_{sfx}")(C.byref(b), step, pts, points.shape[1],
                                                                     _ptr(u, dt), outs, nch, len(u)))
        return out

    def spline_sample(self, m, points, per_segment, step=1):
        dt = points.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        points = np.ascontiguousarray(points)
        nseg = (points.shape[-1] - 4) // step + 1
        nout = nseg * per_segment + 1
        rows = points.reshape(-1, points.shape[-1])
        out = np.empty((rows.shape[0], nout), dt)
        for c in range(rows.shape[0]):
            self._ok(getattr(self.lib, f"tmk_spline_sample_{sfx}")(C.byref(self._b(m)), step, _ptr(rows[c], dt),
                                                                   rows.shape[1], per_segment, _ptr(out[c], dt), nout))
        return out.reshape(points.shape[:-1] + (nout,))

    # ---- arc length: a curve made from (npoints, dim) points per call, with TMK_CURVE_ARC_LENGTH
    def arclen(self, what, points, arg=None, kind="catmull_rom", ends="open", alpha=0.5, nderiv=0, basis=None,
               step=1):
        """what: "length" (a float), "length_at" / "u_at_length" (arg: the u or s array, any shape:
        the result has it) or "sample_by_length" (arg: nout; the points as (nderiv + 1, nout, dim))."""
        status, result = self.arclen_status(what, points, arg, kind, ends, alpha, nderiv, basis, step)
        self._ok(status)
        return result

    def arclen_status(self, what, points, arg=None, kind="catmull_rom", ends="open", alpha=0.5, nderiv=0,
                      basis=None, step=1, flags=1):
        """arclen's call, returning (the tmk_status of the arc-length call, its result): flags=0
        makes the curve without TMK_CURVE_ARC_LENGTH."""
        dt = points.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        P = F32P if dt == np.float32 else F64P
        points = np.ascontiguousarray(points)
        sp = CurveSpec(CURVE_KINDS.index(kind), CURVE_ENDS.index(ends), alpha, None, step, points.shape[1], flags)
        if basis is not None:
            b = self._b(basis)
            sp.basis = C.pointer(b)
        curve = C.c_void_p()
        self._ok(getattr(self.lib, f"tmk_curve_create_{sfx}")(C.byref(sp), _ptr(points, dt), points.shape[0],
                                                              points.shape[1], C.byref(curve)))
        try:
            if what == "length":
                return 0, self.lib.tmk_curve_length(curve)
            if what == "sample_by_length":
                out = np.empty((nderiv + 1, arg, points.shape[1]), dt)
                outs = (P * 3)(*[_ptr(out[min(o, nderiv)], dt) for o in range(3)])
                return getattr(self.lib, f"tmk_curve_sample_by_length_{sfx}")(curve, arg, nderiv, outs,
                                                                              points.shape[1]), out
            a = np.ascontiguousarray(arg)
            out = np.empty(a.shape, dt)
            return getattr(self.lib, f"tmk_curve_{what}_{sfx}")(curve, _ptr(a, dt), _ptr(out, dt), a.size), out
        finally:
            self.lib.tmk_curve_destroy(curve)

    def curve_eval(self, points, u, nderiv=0, kind="catmull_rom", ends="open", alpha=0.0, basis=None, step=1):
        """tmk_curve_create on C-contiguous points (dtype = points'), then tmk_curve_eval at u (the
        same dtype): the list of nderiv + 1 (n, dim) arrays."""
        dt = points.dtype.type
        sfx = "f32" if dt == np.float32 else "f64"
        P = F32P if dt == np.float32 else F64P
        points = np.ascontiguousarray(points)
        u = np.ascontiguousarray(u, dtype=dt)
        n, dim = points.shape
        spec = CurveSpec(CURVE_KINDS.index(kind), CURVE_ENDS.index(ends), alpha, None, step, dim, 0)
        if basis is not None:
            b = self._b(basis)
            spec.basis = C.pointer(b)
        curve = C.c_void_p()
        self._ok(getattr(self.lib, f"tmk_curve_create_{sfx}")(C.byref(spec), _ptr(points, dt), n, dim, C.byref(curve)))
        try:
            outs = [np.empty((len(u), dim), dt) for _ in range(nderiv + 1)]
            ptrs = (P * 3)(*[_ptr(o, dt) for o in outs])
            self._ok(getattr(self.lib, f"tmk_curve_eval_{sfx}")(curve, _ptr(u, dt), len(u), nderiv, ptrs, dim))
            return outs
        finally:
            self.lib.tmk_curve_destroy(curve)


def find_libtmk():
    """$TMK_LIBTMK (set by scripts/test.d/45-python.sh), else None."""
    p = os.environ.get("TMK_LIBTMK")
    return p if p and os.path.exists(p) else None
