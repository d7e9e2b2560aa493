"""test_arclen.py -- tmk.Curve(..., arc_length=True): .length, .length_at, .u_at_length, .sample_by_length bit for bit the C calls (ctypes), and against arc lengths computed here (a straight line exactly; Gauss-Legendre in long double on uniform Catmull-Rom and Bezier curves) within tmk.h's bounds; shapes, NaN, and bad inputs as the C statuses."""
import numpy as np
import pytest

import tmk
from contract import LD, arclen_at_bound, arclen_length_bound, arclen_u_bound, assert_same

# Gauss-Legendre nodes and weights on [0, 1] (40 points; the speed is the root of a quartic)
_X, _W = np.polynomial.legendre.leggauss(40)
GX, GW = (_X.astype(LD) + 1) / 2, _W.astype(LD) / 2


def coeffs(kind, points):
    """Power-basis coefficients a[s, r, d] of tau^r, long double, of uniform Catmull-Rom (alpha 0,
    open ends: segment s on points s .. s+3) or Bezier (segment s on points 3s .. 3s+3), from
    their textbook forms (not from tmk's bases)."""
    P = points.astype(LD)
    if kind == "bezier":
        P0, P1, P2, P3 = P[0:-1:3], P[1::3], P[2::3], P[3::3]
        return np.stack([P0, 3 * (P1 - P0), 3 * (P0 - 2 * P1 + P2), -P0 + 3 * P1 - 3 * P2 + P3], axis=1)
    P0, P1, P2, P3 = P[:-3], P[1:-2], P[2:-1], P[3:]
    return np.stack([P1, (P2 - P0) / 2, P0 - 2.5 * P1 + 2 * P2 - P3 / 2, (-P0 + 3 * P1 - 3 * P2 + P3) / 2], axis=1)


def speed(a, s, tau):
    d = a[s, 1] + 2 * a[s, 2] * tau[..., None] + 3 * a[s, 3] * tau[..., None] ** 2
    return np.sqrt((d * d).sum(-1))


def kinks(a, s):
    """Where the speed of segment s may have a kink: the roots in (0, 1) of each coordinate's
    derivative (it is smooth elsewhere: the root of a positive quartic)."""
    r = []
    for d in range(a.shape[2]):
        c = [3 * a[s, 3, d], 2 * a[s, 2, d], a[s, 1, d]]
        r += [x.real for x in np.roots(np.array(c, np.float64)) if abs(x.imag) < 1e-12 and 0 < x.real < 1]
    return sorted(r)


def seg_length(a, s, tau, pieces=8):
    """Arc length over [0, tau] of segment s (arrays s, tau): between the kinks, pieces x 40-point
    Gauss-Legendre, in long double."""
    s, tau = np.broadcast_arrays(np.asarray(s), np.asarray(tau, LD))
    out = np.zeros(tau.shape, LD)
    for i in np.ndindex(tau.shape):
        cuts = [LD(0)] + [LD(k) for k in kinks(a, s[i]) if k < tau[i]] + [tau[i]]
        for lo, hi in zip(cuts[:-1], cuts[1:]):
            for p in range(pieces):
                x0, x1 = lo + (hi - lo) * p / pieces, lo + (hi - lo) * (p + 1) / pieces
                out[i] += (x1 - x0) * (speed(a, s[i], x0 + (x1 - x0) * GX) * GW).sum()
    return out


def speed_at(a, u, left):
    """|C'| at u (clamped to [0, nseg]); at a joint k, left: segment k - 1's end, else segment k's start."""
    nseg = a.shape[0]
    u = np.clip(np.asarray(u, LD), 0, nseg)
    s = (np.ceil(u) - 1) if left else np.floor(u)
    s = np.clip(s, 0, nseg - 1)
    return speed(a, s.astype(int), u - s)


def length_at(a, u):
    nseg = a.shape[0]
    u = np.clip(np.asarray(u, LD), 0, nseg)
    s = np.minimum(np.floor(u), nseg - 1).astype(int)
    prefix = np.concatenate([[LD(0)], np.cumsum(seg_length(a, np.arange(nseg), np.ones(nseg, LD)))])
    return prefix[s] + seg_length(a, s, u - s), prefix[-1]


def arc_curve(points, **kw):
    return tmk.Curve(points, arc_length=True, **kw)


# (kind, ends, alpha, points, basis form for clib, extra keyword arguments of tmk.Curve): every kind,
# each end rule somewhere; the first is the default of clib.arclen (alpha 0.5)
ARC_CASES = [
    ("catmull_rom", "open", 0.5, 40, {}),
    ("bspline", "through", 0.5, 40, {}),
    ("catmull_rom", "closed", 1.0, 40, {}),
    ("bezier", "open", 0.0, 37, {}),
    ("hermite", "closed", 0.0, 40, {}),
    ("basis", "open", 0.0, 40, {"basis": "cardinal", "step": 1}),
    ("basis", "closed", 0.0, 40, {"basis": "bezier", "step": 2}),
]
ARC_IDS = [f"{k}-{e}-{a}-{x.get('basis', '')}" for k, e, a, _, x in ARC_CASES]


def basis_of(name):
    return tmk.cardinal(0.3) if name == "cardinal" else getattr(tmk, name)()


@pytest.mark.parametrize("kind,ends,alpha,npoints,extra", ARC_CASES, ids=ARC_IDS)
def test_matches_c(on_isa, clib, rng, dtype, kind, ends, alpha, npoints, extra):
    pts = rng.uniform(-1, 1, (npoints, 3)).astype(dtype)
    kw = dict(extra)
    if "basis" in kw:
        kw["basis"] = basis_of(kw["basis"])
    ckw = dict(kind=kind, ends=ends, alpha=alpha, basis=kw["basis"].matrix if "basis" in kw else None,
               step=kw.get("step", 1))
    c = arc_curve(pts, kind=kind, ends=ends, alpha=alpha, **kw)
    nseg = c.segments
    assert c.length == clib.arclen("length", pts, **ckw)
    u = rng.uniform(-1, nseg + 1, 500).astype(dtype)
    u[:4] = [0, nseg, np.nan, nseg / 2]
    assert_same(c.length_at(u), clib.arclen("length_at", pts, u, **ckw), "Curve.length_at vs C")
    s = rng.uniform(-1, c.length + 1, 500).astype(dtype)
    s[:4] = [0, c.length, np.nan, c.length / 2]
    assert_same(c.u_at_length(s), clib.arclen("u_at_length", pts, s, **ckw), "Curve.u_at_length vs C")
    for nd in (0, 1, 2):
        got = c.sample_by_length(300, nderiv=nd)
        ref = clib.arclen("sample_by_length", pts, 300, nderiv=nd, **ckw)
        got = (got,) if nd == 0 else got
        assert isinstance(got, tuple) and len(got) == nd + 1
        for o in range(nd + 1):
            assert got[o].shape == (300, 3) and got[o].dtype == dtype
            assert_same(got[o], ref[o], f"Curve.sample_by_length nderiv {nd} order {o} vs C")


def test_any_shape(clib, rng, dtype):
    # length_at and u_at_length are elementwise: any shape in, that shape out, the same values as
    # one 1-D call (non-contiguous views are copied first; a 0-d input gives a numpy scalar)
    pts = rng.uniform(-1, 1, (40, 3)).astype(dtype)
    c = arc_curve(pts, alpha=0.5)
    u = rng.uniform(-1, 38, (4, 6, 20)).astype(dtype)
    for name, arg in (("length_at", u), ("u_at_length", u * (c.length / 37))):
        f = getattr(c, name)
        flat = f(arg.ravel())
        got = f(arg)
        assert got.shape == arg.shape and got.dtype == dtype
        assert_same(got, clib.arclen(name, pts, arg), f"{name} on {arg.shape} vs C")
        assert_same(got.ravel(), flat, f"{name} on {arg.shape} vs 1-D")
        view = arg[::2, :, ::3]
        assert not view.flags.c_contiguous
        assert_same(f(view), flat.reshape(arg.shape)[::2, :, ::3], f"{name} on a strided view")
        assert_same(f(arg.T), flat.reshape(arg.shape).T, f"{name} on a transposed view")
        one = f(arg[1, 2, 3])
        assert isinstance(one, dtype) and np.array(one).tobytes() == flat.reshape(arg.shape)[1, 2, 3].tobytes()
        assert_same(f(arg.tolist()), got, f"{name} on a nested list")  # converted to the curve's dtype
        assert f(np.zeros((0, 3), dtype)).shape == (0, 3)


def test_nan_in_nan_out(on_isa, rng, dtype):
    c = arc_curve(rng.uniform(-1, 1, (12, 2)).astype(dtype), alpha=0.5)
    x = np.linspace(0, 9, 64).astype(dtype)
    x[[0, 17, 63]] = np.nan
    for f in (c.length_at, c.u_at_length):
        got = f(x)
        assert np.isnan(got[[0, 17, 63]]).all() and not np.isnan(np.delete(got, [0, 17, 63])).any()


def test_straight_line(on_isa, dtype):
    # evenly spaced collinear points: uniform Catmull-Rom is the line at constant speed |step|
    step = np.array([0.75, -0.5, 0.25])
    pts = (np.arange(23)[:, None] * step).astype(dtype)
    nseg, v = 20, float(np.sqrt((step ** 2).sum()))
    c = arc_curve(pts, alpha=0.0)
    length = c.length
    assert isinstance(length, float) and abs(length - nseg * v) <= arclen_length_bound(nseg * v)
    u = np.linspace(0, nseg, 201).astype(dtype)
    s = c.length_at(u)
    assert np.all(np.abs(s.astype(np.float64) - u.astype(np.float64) * v) <= arclen_at_bound(dtype, length, s))
    s = np.linspace(0, length, 201).astype(dtype)
    uu = c.u_at_length(s)
    assert np.all(np.abs(uu.astype(np.float64) * v - s) <= arclen_u_bound(dtype, length, uu, v))
    p = c.sample_by_length(101)
    want = pts[1].astype(np.float64) + np.arange(101)[:, None] / 100 * (pts[-2] - pts[1]).astype(np.float64)
    tol = (2.0 ** -17 if dtype == np.float32 else 2.0 ** -37) * length  # the u bound at speed v, plus eval's
    assert p.shape == (101, 3) and np.all(np.abs(p - want) <= tol)
    assert np.all(np.abs(p[0] - pts[1]) <= tol) and np.all(np.abs(p[-1] - pts[-2]) <= tol)
    # d/du along the line is the constant step; d2/du2 zero
    _, d1, d2 = c.sample_by_length(101, nderiv=2)
    assert np.all(np.abs(d1 - step) <= 64 * tol) and np.all(np.abs(d2) <= 64 * tol)


@pytest.mark.parametrize("kind,npoints", [("catmull_rom", 30), ("bezier", 31)])
def test_against_quadrature(on_isa, rng, dtype, kind, npoints):
    pts = rng.uniform(-1, 1, (npoints, 3))
    a = coeffs(kind, pts.astype(dtype))
    nseg = a.shape[0]
    c = arc_curve(pts.astype(dtype), kind=kind, alpha=0.0)
    assert c.segments == nseg
    _, exact_length = length_at(a, 0)
    length = c.length
    assert abs(LD(length) - exact_length) <= arclen_length_bound(float(exact_length))
    u = rng.uniform(0, nseg, 300).astype(dtype)
    got = c.length_at(u)
    ref, _ = length_at(a, u)
    assert np.all(np.abs(got.astype(LD) - ref) <= arclen_at_bound(dtype, length, got))
    s = rng.uniform(0, length, 300).astype(dtype)
    uu = c.u_at_length(s)
    L, _ = length_at(a, uu)
    ul = np.spacing(np.abs(uu)).astype(LD)
    v = np.maximum.reduce([speed_at(a, uu.astype(LD) + d, left) for d in (-ul, 0, ul) for left in (False, True)])
    bound = arclen_u_bound(dtype, length, uu, v.astype(np.float64))
    assert np.all(np.abs(L - s.astype(LD)).astype(np.float64) <= bound)
    # a negative control: the same check fails on targets moved just past the bound
    assert not np.all(np.abs(L - (s.astype(LD) + LD(1.5) * bound.astype(LD))).astype(np.float64) <= bound)


def test_new_arrays_no_out(rng, dtype):
    # results are new arrays (inputs untouched); like eval, no out= is taken
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 2]], dtype)
    c = arc_curve(pts, alpha=0.5)
    s = np.linspace(0, c.length, 9).astype(dtype)
    before = s.copy()
    got = c.u_at_length(s)
    assert got is not s and got.dtype == dtype and got.shape == (9,) and np.array_equal(s, before)
    for call in (lambda: c.u_at_length(s, out=s), lambda: c.length_at(s, out=np.empty(9, dtype)),
                 lambda: c.sample_by_length(5, out=None)):
        with pytest.raises(TypeError, match="out"):
            call()
    v, d = c.sample_by_length(5, nderiv=1)
    assert v.shape == d.shape == (5, 2) and v.dtype == d.dtype == dtype
    assert c.sample_by_length(0).shape == (0, 2)
    assert [x.shape for x in c.sample_by_length(0, nderiv=2)] == [(0, 2)] * 3
    assert c.sample_by_length(n=3, nderiv=0).shape == (3, 2)
    with pytest.raises(AttributeError):
        c.length = 1.0


def _status_text(clib, status):
    return clib.lib.tmk_status_string(status).decode()


def test_without_arc_length(clib, dtype):
    # the C calls give TMK_ERR_INVALID (and NaN for the length): the methods raise its ValueError,
    # for n = 0 too, and eval still works
    pts = np.random.default_rng(1).uniform(-1, 1, (10, 3)).astype(dtype)
    st, _ = clib.arclen_status("length_at", pts, np.zeros(3, dtype), flags=0)
    st2, _ = clib.arclen_status("sample_by_length", pts, 5, flags=0)
    assert st == st2 != 0
    assert np.isnan(clib.arclen_status("length", pts, flags=0)[1])
    c = tmk.Curve(pts, alpha=0.5)
    for call in (lambda: c.length, lambda: c.length_at([0.5]), lambda: c.u_at_length([0.5]),
                 lambda: c.sample_by_length(5), lambda: c.length_at([]), lambda: c.sample_by_length(0)):
        with pytest.raises(ValueError, match="TMK_ERR_INVALID") as e:
            call()
        assert "arc_length=True" in str(e.value) and _status_text(clib, st) in str(e.value)
    # the flag adds the tables and changes nothing else
    u = np.linspace(0, c.segments, 101).astype(dtype)
    for flagged in (arc_curve(pts, alpha=0.5), tmk.Curve(pts, alpha=0.5, arc_length=False)):
        assert flagged.segments == c.segments and flagged.dim == c.dim and flagged.dtype == c.dtype
        for o in range(3):
            assert_same(flagged.eval(u, nderiv=2)[o], c.eval(u, nderiv=2)[o], "eval with and without arc_length")


def test_bad_arguments(clib):
    pts = np.random.default_rng(1).uniform(-1, 1, (10, 3))
    c = arc_curve(pts, alpha=0.5)
    st, _ = clib.arclen_status("sample_by_length", pts, 1)  # nout == 1: TMK_ERR_SIZE
    with pytest.raises(ValueError, match="TMK_ERR_SIZE") as e:
        c.sample_by_length(1)
    assert "n = 1" in str(e.value) and _status_text(clib, st) in str(e.value)
    for kw, exc, text in [({"n": 5, "nderiv": 3}, ValueError, "nderiv"),
                          ({"n": 5, "nderiv": -1}, ValueError, "nderiv"),
                          ({"n": -1}, ValueError, "n = -1"),
                          ({"n": 2.0}, TypeError, "n must be an int"),
                          ({}, TypeError, "missing required argument 'n'")]:
        with pytest.raises(exc) as e:
            c.sample_by_length(**kw)
        assert text in str(e.value), (kw, str(e.value))
    # the dtype is the curve's: a numpy array of another is a TypeError, other array-likes convert
    c32 = arc_curve(pts.astype(np.float32), alpha=0.5)
    for cv, x in ((c32, np.zeros(4)), (c, np.zeros(4, np.float32)), (c, np.zeros(4, np.int64))):
        for f, name in ((cv.length_at, "u"), (cv.u_at_length, "s")):
            with pytest.raises(TypeError, match=f"{name} has dtype"):
                f(x)
    assert c32.length_at([0.5, 1]).dtype == np.float32
    with pytest.raises(ValueError, match="length_at: u"):
        c.length_at(["x"])
    with pytest.raises(TypeError):
        c.length_at()
    # the curve itself, with the flag
    for kw, args, exc, text in [({"kind": "nurbs"}, (pts,), ValueError, "kind"),
                                ({"ends": "loop"}, (pts,), ValueError, "ends"),
                                ({"alpha": 0.5}, (np.repeat(pts, 2, axis=0),), ValueError, "points"),  # coincident
                                ({}, (np.zeros((10, 17)),), ValueError, "points"),  # dim above 16
                                ({}, (pts[:3],), ValueError, "TMK_ERR_SIZE")]:  # too few points
        with pytest.raises(exc) as e:
            arc_curve(*args, **kw)
        assert text in str(e.value), (kw, str(e.value))
    with pytest.raises(TypeError):
        tmk.Curve(pts, "catmull_rom", "open", 0.5, None, None, True)  # arc_length is keyword-only
