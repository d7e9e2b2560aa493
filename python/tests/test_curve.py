"""test_curve.py -- tmk.Curve: bit for bit the C calls (tmk_curve_create/eval through ctypes), within tmk.h's curve accuracy of long-double references, closed-form invariants, strided points, shapes, dtypes and errors."""
import numpy as np
import pytest

import tmk
from contract import LD, assert_curve, assert_same, curve_basis_bound, curve_bound, curve_exact

# (kind, ends, points for 10 segments, extra keyword arguments): every kind and end rule of tmk.h
CASES = [
    ("catmull_rom", "open", 13, {}),
    ("catmull_rom", "through", 11, {}),
    ("catmull_rom", "closed", 10, {}),
    ("catmull_rom", "open", 13, {"alpha": 0.5}),
    ("catmull_rom", "closed", 10, {"alpha": 1.0}),
    ("bspline", "open", 13, {}),
    ("bspline", "through", 13, {}),
    ("bspline", "closed", 10, {}),
    ("bezier", "open", 31, {}),
    ("bezier", "closed", 30, {}),
    ("hermite", "open", 22, {}),
    ("hermite", "closed", 20, {}),
    ("basis", "open", 13, {"basis": "cardinal", "step": 1}),
    ("basis", "open", 22, {"basis": "hermite", "step": 2}),
    ("basis", "closed", 20, {"basis": "bezier", "step": 2}),
]
CASE_IDS = [f"{k}-{e}-{x.get('alpha', x.get('step', ''))}" for k, e, _, x in CASES]


def basis_of(name):
    return tmk.cardinal(0.3) if name == "cardinal" else getattr(tmk, name)()


def u_values(rng, nseg, n, dtype):
    u = rng.uniform(0, nseg, n)
    u[:8] = [0, nseg, nseg * 0.5, -1, nseg + 2, np.floor(nseg / 2), 1, np.nan]  # ends, clamps, a boundary, NaN
    return u.astype(dtype)


@pytest.mark.parametrize("kind,ends,npoints,extra", CASES, ids=CASE_IDS)
@pytest.mark.parametrize("dim", [1, 3])
def test_curve_matches_c(on_isa, clib, rng, dtype, kind, ends, npoints, extra, dim):
    points = rng.uniform(-10, 10, (npoints, dim)).astype(dtype)
    kw = dict(extra)
    if "basis" in kw:
        kw["basis"] = basis_of(kw["basis"])
    c = tmk.Curve(points, kind=kind, ends=ends, **kw)
    assert c.segments == 10 and c.dim == dim and c.dtype == dtype
    u = u_values(rng, c.segments, 1001, dtype)
    ckw = dict(extra)
    if "basis" in ckw:
        ckw["basis"] = kw["basis"].matrix
    for nderiv in (0, 1, 2):
        got = c.eval(u, nderiv=nderiv)
        want = clib.curve_eval(points, u, nderiv, kind=kind, ends=ends, **ckw)
        got = (got,) if nderiv == 0 else got
        assert isinstance(got, tuple) and len(got) == nderiv + 1
        for o in range(nderiv + 1):
            assert got[o].shape == (len(u), dim) and got[o].dtype == dtype
            assert_same(got[o], want[o], f"Curve.eval order {o} vs tmk_curve_eval")
        assert np.isnan(got[0][7]).all()  # NaN u: NaN in every coordinate


# Kinds with a basis form (tmk.h: open Catmull-Rom alpha 0 is tmk_basis_catmull_rom on P0..P3, the
# open uniform B-spline and Bezier chains their bases), held to long double through that form.
@pytest.mark.parametrize("kind,basis,step,npoints", [("catmull_rom", "catmull_rom", 1, 23), ("bspline", "bspline", 1, 23),
                                                     ("bezier", "bezier", 3, 61), ("basis", "bezier", 3, 61),
                                                     ("basis", "cardinal", 1, 23), ("basis", "bspline", 2, 42)])
def test_curve_accuracy(on_isa, rng, dtype, kind, basis, step, npoints):
    points = rng.uniform(-10, 10, (npoints, 2)).astype(dtype)
    b = basis_of(basis)
    c = tmk.Curve(points, kind=kind, basis=b, step=step) if kind == "basis" else tmk.Curve(points, kind=kind)
    nseg = c.segments
    assert nseg == (npoints - 4) // step + 1
    u = u_values(rng, nseg, 2001, dtype)
    u = u[~np.isnan(u)]
    out = c.eval(u, nderiv=2)
    ex, a, k = curve_exact(b.matrix, points, u, step, nseg)
    if kind == "basis":
        bounds = [curve_basis_bound(b.matrix, k, dtype, o) for o in range(3)]
    else:
        bounds = [curve_bound(a, dtype, o) for o in range(3)]
    assert_curve(out, ex, bounds, f"{kind} curve vs long double")
    # a negative control: the check fails on results moved just past the bound
    with pytest.raises(AssertionError):
        assert_curve([out[0] + (3 * bounds[0]).astype(dtype)], ex, bounds, "control")


def test_catmull_rom_through_points(rng, dtype):
    # alpha 0 or not, an interpolating curve passes through its points at integer u
    points = rng.uniform(-10, 10, (12, 3)).astype(dtype)
    for ends, first in (("open", 1), ("through", 0), ("closed", 0)):
        for alpha in (0.0, 0.5):
            c = tmk.Curve(points, ends=ends, alpha=alpha)
            u = np.arange(c.segments + 1, dtype=dtype)
            idx = (first + np.arange(c.segments + 1)) % len(points)
            tol = (2.0 ** -19 if dtype == np.float32 else 2.0 ** -44) * 64 * np.abs(points).max()
            assert np.all(np.abs(c.eval(u).astype(np.float64) - points[idx]) <= tol), (ends, alpha)


def test_bezier_collinear(rng, dtype):
    # Bezier points on the line y = 2x + 1, z = -x: every value lies on it and every tangent is
    # parallel to (1, 2, -1); the ends of each segment are its first and fourth points
    x = np.sort(rng.uniform(-4, 4, 13))
    points = np.stack([x, 2 * x + 1, -x], axis=1).astype(dtype)
    c = tmk.Curve(points, kind="bezier")
    assert c.segments == 4
    u = np.linspace(0, 4, 401).astype(dtype)
    v, d = (np.asarray(a, np.float64) for a in c.eval(u, nderiv=1))
    tol = (2.0 ** -19 if dtype == np.float32 else 2.0 ** -44) * 64 * 10
    assert np.all(np.abs(v[:, 1] - (2 * v[:, 0] + 1)) <= tol * 3)
    assert np.all(np.abs(v[:, 2] + v[:, 0]) <= tol)
    assert np.all(np.abs(d[:, 1] - 2 * d[:, 0]) <= tol * 60)
    ends = c.eval(np.arange(5, dtype=dtype)).astype(np.float64)
    assert np.all(np.abs(ends - points[::3].astype(np.float64)) <= tol)


def test_strided_points(clib, rng, dtype):
    base = rng.uniform(-10, 10, (26, 8)).astype(dtype)
    ref_points = np.ascontiguousarray(base[::2, 1:4])
    u = u_values(rng, 10, 501, dtype)
    want = tmk.Curve(ref_points).eval(u, nderiv=2)
    rev = ref_points[::-1].copy()
    views = {
        "every other row of 8, columns 1:4 (used in place: stride 16)": base[::2, 1:4],
        "Fortran order (copied)": np.asfortranarray(ref_points),
        "negative row stride (copied)": rev[::-1],
        "byte-swapped (copied)": ref_points.astype(ref_points.dtype.newbyteorder()),
        "a nested list": ref_points.tolist() if dtype == np.float64 else ref_points,
    }
    assert views["every other row of 8, columns 1:4 (used in place: stride 16)"].strides[0] == 16 * base.itemsize
    assert views["negative row stride (copied)"].strides[0] < 0
    for what, pts in views.items():
        got = tmk.Curve(pts).eval(u, nderiv=2)
        for o in range(3):
            assert_same(got[o], want[o], what)
    assert_same(want[0], clib.curve_eval(ref_points, u)[0], "vs the C call")


def test_unaligned_points(rng, dtype):
    pts = rng.uniform(-10, 10, (13, 3)).astype(dtype)
    buf = np.zeros(pts.nbytes + 1, np.uint8)
    un = buf[1:].view(dtype).reshape(pts.shape)
    un[...] = pts
    assert not un.flags.aligned
    u = u_values(rng, 10, 101, dtype)
    assert_same(tmk.Curve(un).eval(u), tmk.Curve(pts).eval(u), "unaligned points")


def test_shapes_and_dtypes(rng):
    pts = rng.uniform(-1, 1, (7, 2))
    c = tmk.Curve(pts)
    assert c.eval(np.zeros(0)).shape == (0, 2)
    assert c.eval([0.5, 1.5]).dtype == np.float64  # a list becomes the curve's dtype
    c32 = tmk.Curve(pts.astype(np.float32))
    assert c32.eval([0.5]).dtype == np.float32
    v, d1, d2 = c32.eval(np.array([0.5], np.float32), nderiv=2)
    assert v.shape == d1.shape == d2.shape == (1, 2)
    assert tmk.Curve(pts.tolist()).dtype == np.float64
    # the points may be freed after create: the curve holds a copy
    p = pts.copy()
    cp = tmk.Curve(p)
    before = cp.eval([1.25])
    p[:] = 99
    assert_same(cp.eval([1.25]), before, "after the points changed")


@pytest.mark.parametrize("args,kw,exc,text", [
    ((np.zeros(5),), {}, ValueError, "2-D"),
    ((np.zeros((5, 2), np.int32),), {}, TypeError, "int32"),
    ((np.zeros((5, 17)),), {}, ValueError, "TMK_ERR_INVALID"),
    ((np.zeros((5, 0)),), {}, ValueError, "TMK_ERR_INVALID"),
    ((np.zeros((3, 2)),), {}, ValueError, "TMK_ERR_SIZE"),
    ((np.zeros((5, 2)),), {"kind": "bezier"}, ValueError, "TMK_ERR_SIZE"),
    ((np.zeros((5, 2)),), {"kind": "spline"}, ValueError, "catmull_rom"),
    ((np.zeros((5, 2)),), {"kind": 1}, TypeError, "kind"),
    ((np.zeros((5, 2)),), {"ends": "periodic"}, ValueError, "closed"),
    ((np.zeros((7, 2)),), {"kind": "bezier", "ends": "through"}, ValueError, "TMK_ERR_INVALID"),
    ((np.arange(10.0).reshape(5, 2),), {"alpha": 1.5}, ValueError, "TMK_ERR_INVALID"),
    ((np.arange(10.0).reshape(5, 2),), {"alpha": float("nan")}, ValueError, "TMK_ERR_INVALID"),
    ((np.arange(10.0).reshape(5, 2),), {"alpha": "x"}, TypeError, ""),
    ((np.zeros((5, 2)),), {"alpha": 0.5}, ValueError, "TMK_ERR_INVALID"),  # coincident points
    ((np.array([[0, 0], [1, np.nan], [2, 0], [3, 0], [4, 0]]),), {}, ValueError, "TMK_ERR_DOMAIN"),
    ((np.zeros((5, 2)),), {"kind": "basis"}, TypeError, "basis="),
    ((np.zeros((5, 2)),), {"kind": "basis", "basis": np.zeros((3, 3))}, ValueError, "(4, 4)"),
    ((np.zeros((5, 2)),), {"kind": "basis", "basis": np.full((4, 4), np.inf)}, ValueError, "TMK_ERR_DOMAIN"),
    ((np.zeros((6, 2)),), {"kind": "basis", "basis": tmk.bezier(), "step": 0}, ValueError, "step"),
    ((np.zeros((6, 2)),), {"kind": "basis", "basis": tmk.bezier(), "step": 3}, ValueError, "TMK_ERR_SIZE"),
    ((np.zeros((5, 2)),), {"basis": tmk.bezier()}, ValueError, "kind='basis'"),
    ((np.zeros((5, 2)),), {"step": 2}, ValueError, "kind='basis'"),
])
def test_bad_create(args, kw, exc, text):
    with pytest.raises(exc) as e:
        tmk.Curve(*args, **kw)
    assert text in str(e.value), str(e.value)


def test_bad_eval():
    c = tmk.Curve(np.arange(10.0).reshape(5, 2))
    for kw, exc, text in [({"u": np.zeros(3, np.float32)}, TypeError, "float64"),
                          ({"u": np.zeros((3, 1))}, ValueError, "shape"),
                          ({"u": [0.5], "nderiv": 3}, ValueError, "nderiv"),
                          ({"u": [0.5], "nderiv": -1}, ValueError, "nderiv"),
                          ({"u": [0.5], "nderiv": 1.0}, TypeError, "nderiv"),
                          ({"u": [0.5], "out": None}, TypeError, "out")]:
        with pytest.raises(exc) as e:
            c.eval(**kw)
        assert text in str(e.value), (kw, str(e.value))
    with pytest.raises(TypeError):
        c.eval()
    assert LD(c.eval([1.0])[0, 0]) == 4.0  # u = 1 is p_2 = (4, 5): open Catmull-Rom starts at p_1
