"""test_splines.py -- spline_eval and spline_sample: bit for bit the C calls, within the contract of a long-double value, and against scipy's BSpline, BPoly and CubicHermiteSpline."""
import numpy as np
import pytest
from scipy.interpolate import BPoly, BSpline, CubicHermiteSpline

import tmk
from contract import LD, assert_contract, assert_same, spline_knots

EPS64 = np.finfo(np.float64).eps


def u_values(rng, nseg, n, dtype):
    u = rng.uniform(0, nseg, n)
    u[:6] = [0, nseg, nseg * 0.5, -1, nseg + 2, np.floor(nseg / 2)]  # ends, clamps, a segment boundary
    return u.astype(dtype)


@pytest.mark.parametrize("name,step", [("catmull_rom", 1), ("bspline", 1), ("bezier", 3), ("hermite", 4)])
@pytest.mark.parametrize("channels", [None, 3])
def test_spline_eval(on_isa, clib, rng, dtype, name, step, channels):
    b = getattr(tmk, name)()
    nseg = 50
    npoints = 4 + step * (nseg - 1)
    shape = (npoints,) if channels is None else (channels, npoints)
    points = rng.uniform(-10, 10, shape).astype(dtype)
    u = u_values(rng, nseg, 2001, dtype)
    out = tmk.spline_eval(b, points, u, step=step)
    assert out.shape == (shape[:-1] + (len(u),)) and out.dtype == dtype
    assert_same(out, clib.spline_eval(b.matrix, points, u, step), "spline_eval vs the C call")
    t, k = spline_knots(points, u, step, nseg)
    assert_contract(out.ravel(), b.matrix, np.broadcast_to(t, out.shape).ravel(),
                    [np.ravel(kj) for kj in k], dtype)


def scipy_tolerance(points, dtype):
    # scipy's own rounding (a few float64 operations on the four coefficients) on top of the
    # contract, which is stated against the exact value
    return 64 * EPS64 * 4 * np.max(np.abs(points.astype(np.float64)))


def test_bspline_vs_scipy(on_isa, rng, dtype):
    nseg = 997  # 1000 coefficients
    c = rng.uniform(-1, 1, nseg + 3).astype(dtype)
    u = u_values(rng, nseg, 10000, dtype)
    out = tmk.spline_eval(tmk.bspline(), c, u)
    # uniform knots -3 .. N: B_i lives on [i-3, i+1], so tmk's segment s is scipy's [s, s+1]
    ref = BSpline(np.arange(-3.0, nseg + 4), c.astype(np.float64), 3)(np.clip(u.astype(np.float64), 0, nseg))
    t, k = spline_knots(c, u, 1, nseg)
    from contract import bound
    tol = bound(tmk.bspline().matrix, t, k, dtype) + scipy_tolerance(c, dtype)
    assert np.all(np.abs(out.astype(LD) - ref.astype(LD)) <= tol)


def test_bezier_chain_vs_scipy(on_isa, rng, dtype):
    nseg = 40
    p = rng.uniform(-1, 1, 3 * nseg + 1).astype(dtype)
    u = u_values(rng, nseg, 5000, dtype)
    out = tmk.spline_eval(tmk.bezier(), p, u, step=3)
    coeffs = np.stack([p[3 * np.arange(nseg) + j] for j in range(4)]).astype(np.float64)
    ref = BPoly(coeffs, np.arange(nseg + 1.0))(np.clip(u.astype(np.float64), 0, nseg))
    t, k = spline_knots(p, u, 3, nseg)
    from contract import bound
    tol = bound(tmk.bezier().matrix, t, k, dtype) + scipy_tolerance(p, dtype)
    assert np.all(np.abs(out.astype(LD) - ref.astype(LD)) <= tol)


def test_hermite_chain_vs_scipy(on_isa, rng, dtype):
    nseg = 40
    y = rng.uniform(-1, 1, nseg + 1).astype(dtype)
    m = rng.uniform(-3, 3, nseg + 1).astype(dtype)
    # segment s: (p_s, p_s+1, m_s, m_s+1), hence step 4
    pts = np.stack([y[:-1], y[1:], m[:-1], m[1:]], axis=1).ravel()
    u = u_values(rng, nseg, 5000, dtype)
    out = tmk.spline_eval(tmk.hermite(), pts, u, step=4)
    ref = CubicHermiteSpline(np.arange(nseg + 1.0), y.astype(np.float64), m.astype(np.float64))(
        np.clip(u.astype(np.float64), 0, nseg))
    t, k = spline_knots(pts, u, 4, nseg)
    from contract import bound
    tol = bound(tmk.hermite().matrix, t, k, dtype) + scipy_tolerance(pts, dtype)
    assert np.all(np.abs(out.astype(LD) - ref.astype(LD)) <= tol)


@pytest.mark.parametrize("name,step", [("catmull_rom", 1), ("bezier", 3)])
@pytest.mark.parametrize("per_segment", [1, 7, 256])
@pytest.mark.parametrize("channels", [None, 2])
def test_spline_sample(on_isa, clib, rng, dtype, name, step, per_segment, channels):
    b = getattr(tmk, name)()
    nseg = 13
    npoints = 4 + step * (nseg - 1)
    shape = (npoints,) if channels is None else (channels, npoints)
    points = rng.uniform(-10, 10, shape).astype(dtype)
    out = tmk.spline_sample(b, points, per_segment, step=step)
    nout = nseg * per_segment + 1
    assert out.shape == shape[:-1] + (nout,) and out.dtype == dtype
    assert_same(out, clib.spline_sample(b.matrix, points, per_segment, step), "spline_sample vs the C call")
    # sample s*per + j is segment s at the real t = j/per; the last is segment nseg-1 at t = 1
    i = np.arange(nout)
    s = np.minimum(i // per_segment, nseg - 1)
    t = (i - s * per_segment).astype(LD) / per_segment
    k = [points[..., s * step + j] for j in range(4)]
    assert_contract(out.ravel(), b.matrix, np.broadcast_to(t, out.shape).ravel(), [np.ravel(kj) for kj in k],
                    dtype, sample=True)


def test_spline_in_place(dtype, rng):
    points = rng.uniform(-1, 1, 30).astype(dtype)
    u = u_values(rng, 27, 500, dtype)
    want = tmk.spline_eval(tmk.catmull_rom(), points, u)
    got = tmk.spline_eval(tmk.catmull_rom(), points, u, out=u)
    assert got is u
    assert_same(u, want)


def test_spline_errors(dtype):
    b = tmk.catmull_rom()
    u = np.zeros(3, dtype)
    for pts, step in ((np.zeros(3, dtype), 1), (np.zeros(8, dtype), 3), (np.zeros((2, 3), dtype), 1)):
        with pytest.raises(ValueError, match="points"):
            tmk.spline_eval(b, pts, u, step=step)
        with pytest.raises(ValueError, match="points"):
            tmk.spline_eval(b, pts, u[:0], step=step)  # refused even with nothing to evaluate
        with pytest.raises(ValueError, match="points"):
            tmk.spline_sample(b, pts, 4, step=step)
    with pytest.raises(ValueError, match="step"):
        tmk.spline_eval(b, np.zeros(10, dtype), u, step=0)
    with pytest.raises(ValueError, match="per_segment"):
        tmk.spline_sample(b, np.zeros(10, dtype), 0)
    with pytest.raises(ValueError, match="per_segment"):
        tmk.spline_sample(b, np.zeros(10, dtype), (1 << 24) + 1 if dtype == np.float32 else (1 << 53) + 1)
    with pytest.raises(TypeError, match="points"):
        tmk.spline_eval(b, np.zeros(10, np.float32 if dtype == np.float64 else np.float64), u)
    pts = np.zeros(10, dtype)
    with pytest.raises(ValueError, match="overlap"):  # out may not overlap points
        tmk.spline_eval(b, pts, u, out=pts[2:5])
    big = np.zeros((2, 40), dtype)
    with pytest.raises(ValueError, match="overlap"):  # channel 0's row of out over channel 1's points
        tmk.spline_sample(b, big[:, :10], 2, out=big[::-1, :15])
    assert not big.any()
    big[:, :10] = np.arange(20).reshape(2, 10)
    want = tmk.spline_sample(b, big[:, :10].copy(), 2)
    got = tmk.spline_sample(b, big[:, :10], 2, out=big[:, 10:25])  # interleaved, apart: fine
    assert_same(got, want)
