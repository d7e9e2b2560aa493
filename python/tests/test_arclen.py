"""test_arclen.py -- curve_length, curve_length_at, curve_u_at_length, curve_sample_by_length: bit for bit the C calls, and against arc lengths computed here (a straight line exactly, Gauss-Legendre in long double on uniform Catmull-Rom)."""
import numpy as np
import pytest

import tmk
from contract import LD, arclen_at_bound, arclen_length_bound, arclen_u_bound, assert_same

# Gauss-Legendre nodes and weights on [0, 1] (40 points; the speed is the root of a quartic)
_X, _W = np.polynomial.legendre.leggauss(40)
GX, GW = (_X.astype(LD) + 1) / 2, _W.astype(LD) / 2


def cr_coeffs(points):
    """Uniform Catmull-Rom (alpha 0, open ends) power-basis coefficients a[s, r, d] of tau^r, long double."""
    P = points.astype(LD)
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


def test_matches_c(on_isa, clib, rng, dtype):
    pts = rng.uniform(-1, 1, (40, 3)).astype(dtype)
    nseg = 37
    assert tmk.curve_length(pts) == clib.arclen("length", pts)
    u = rng.uniform(-1, nseg + 1, 500).astype(dtype)
    assert_same(tmk.curve_length_at(pts, u), clib.arclen("length_at", pts, u), "curve_length_at vs C")
    s = rng.uniform(-1, tmk.curve_length(pts) + 1, 500).astype(dtype)
    assert_same(tmk.curve_u_at_length(pts, s), clib.arclen("u_at_length", pts, s), "curve_u_at_length vs C")
    for nd in (0, 1, 2):
        got = tmk.curve_sample_by_length(pts, 300, nderiv=nd)
        ref = clib.arclen("sample_by_length", pts, 300, nderiv=nd)
        assert_same(got, ref[0] if nd == 0 else ref, f"curve_sample_by_length nderiv {nd} vs C")
    for kind, ends, alpha in (("bspline", "through", 0.5), ("catmull_rom", "closed", 1.0), ("bezier", "open", 0.0)):
        q = pts[:37] if kind == "bezier" else pts
        assert tmk.curve_length(q, kind=kind, ends=ends, alpha=alpha) == clib.arclen("length", q, kind=kind, ends=ends,
                                                                                      alpha=alpha)


def test_straight_line(on_isa, dtype):
    # evenly spaced collinear points: uniform Catmull-Rom is the line at constant speed |step|
    step = np.array([0.75, -0.5, 0.25])
    pts = (np.arange(23)[:, None] * step).astype(dtype)
    nseg, v = 20, float(np.sqrt((step ** 2).sum()))
    length = tmk.curve_length(pts, alpha=0.0)
    assert abs(length - nseg * v) <= arclen_length_bound(nseg * v)
    u = np.linspace(0, nseg, 201).astype(dtype)
    s = tmk.curve_length_at(pts, u, alpha=0.0)
    assert np.all(np.abs(s.astype(np.float64) - u.astype(np.float64) * v) <= arclen_at_bound(dtype, length, s))
    s = np.linspace(0, length, 201).astype(dtype)
    uu = tmk.curve_u_at_length(pts, s, alpha=0.0)
    assert np.all(np.abs(uu.astype(np.float64) * v - s) <= arclen_u_bound(dtype, length, uu, v))
    p = tmk.curve_sample_by_length(pts, 101, alpha=0.0)
    want = pts[1].astype(np.float64) + np.arange(101)[:, None] / 100 * (pts[-2] - pts[1]).astype(np.float64)
    tol = (2.0 ** -17 if dtype == np.float32 else 2.0 ** -37) * length  # the u bound at speed v, plus eval's
    assert p.shape == (101, 3) and np.all(np.abs(p - want) <= tol)
    assert np.all(np.abs(p[0] - pts[1]) <= tol) and np.all(np.abs(p[-1] - pts[-2]) <= tol)


def test_against_quadrature(on_isa, rng, dtype):
    pts = rng.uniform(-1, 1, (30, 3))
    a = cr_coeffs(pts.astype(dtype))
    nseg = a.shape[0]
    _, exact_length = length_at(a, 0)
    length = tmk.curve_length(pts.astype(dtype), alpha=0.0)
    assert abs(LD(length) - exact_length) <= arclen_length_bound(float(exact_length))
    u = rng.uniform(0, nseg, 300).astype(dtype)
    got = tmk.curve_length_at(pts.astype(dtype), u, alpha=0.0)
    ref, _ = length_at(a, u)
    assert np.all(np.abs(got.astype(LD) - ref) <= arclen_at_bound(dtype, length, got))
    s = rng.uniform(0, length, 300).astype(dtype)
    uu = tmk.curve_u_at_length(pts.astype(dtype), s, alpha=0.0)
    L, _ = length_at(a, uu)
    ul = np.spacing(np.abs(uu)).astype(LD)
    v = np.maximum.reduce([speed_at(a, uu.astype(LD) + d, left) for d in (-ul, 0, ul) for left in (False, True)])
    assert np.all(np.abs(L - s.astype(LD)).astype(np.float64) <= arclen_u_bound(dtype, length, uu, v.astype(np.float64)))


def test_in_place_and_out(dtype):
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 2]], dtype)
    s = np.linspace(0, tmk.curve_length(pts), 9).astype(dtype)
    want = tmk.curve_u_at_length(pts, s)
    assert tmk.curve_u_at_length(pts, s, out=s) is s and np.array_equal(s, want)
    out = np.empty((2, 5, 2), dtype)
    assert tmk.curve_sample_by_length(pts, 5, nderiv=1, out=out) is out
    assert tmk.curve_sample_by_length(pts, 0).shape == (0, 2)


def test_bad_arguments():
    pts = np.random.default_rng(1).uniform(-1, 1, (10, 3))
    with pytest.raises(ValueError, match="nout = 1"):
        tmk.curve_sample_by_length(pts, 1)
    with pytest.raises(ValueError, match="nderiv"):
        tmk.curve_sample_by_length(pts, 5, nderiv=3)
    with pytest.raises(ValueError, match="kind"):
        tmk.curve_length(pts, kind="nurbs")
    with pytest.raises(ValueError, match="ends"):
        tmk.curve_length(pts, ends="loop")
    with pytest.raises(ValueError, match="points"):
        tmk.curve_length(np.repeat(pts, 2, axis=0), alpha=0.5)  # coincident consecutive points
    with pytest.raises(ValueError, match="points"):
        tmk.curve_length(np.zeros((10, 17)))  # dim above 16
    with pytest.raises(ValueError):
        tmk.curve_length(pts[:3])  # too few points
    with pytest.raises(TypeError):
        tmk.curve_u_at_length(pts.astype(np.float32), np.zeros(4))  # dtype of s, not of points
    with pytest.raises(ValueError):
        tmk.curve_length_at(pts, np.zeros(4), out=np.zeros(3))
