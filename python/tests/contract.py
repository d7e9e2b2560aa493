"""contract.py -- tmk.h's accuracy contract, computed independently in long double: the exact value and the bound every result must meet."""
import numpy as np

LD = np.longdouble
# The checks need a long double wider than double (x86's 80-bit format: 64-bit significand).
assert np.finfo(LD).nmant >= 63, "these checks need an extended long double"


def _ld(a):
    return np.asarray(a).astype(LD)


def exact(M, t, k):
    """sum_r sum_j t^(3-r) M_rj k_j for the given float inputs and the double entries of M."""
    tl = _ld(t)
    p = (tl * tl * tl, tl * tl, tl, np.ones_like(tl))
    Ml = _ld(M)
    return sum(p[r] * Ml[r, j] * _ld(k[j]) for r in range(4) for j in range(4))


def bound(M, t, k, dtype, E=None, sample=False):
    """The contract's bound on |out - exact| (tmk.h, "Accuracy contract"):
    direct, batched, reference, splines: 2^-20 sum_j |k_j| sum_r |t|^(3-r) |M_rj| + U;
    table (E given, t in [0,1]): E sum_j |k_j| + 2^-19 sum_j |k_j| sum_r |M_rj| + U;
    uniform sampling (sample): plus 2^-21 sum_j |k_j| sum_r |M_rj|;
    U = 2^-140 (1 + |t|)^3 (1 + sum_j |k_j| (1 + sum_r |M_rj|)); float64: 2^-49, 2^-48, 2^-50, 2^-1060."""
    f32 = np.dtype(dtype) == np.float32
    rel, rel_table, rel_sample, under = ((2.0 ** -20, 2.0 ** -19, 2.0 ** -21, LD(2) ** -140) if f32 else
                                         (2.0 ** -49, 2.0 ** -48, 2.0 ** -50, LD(2) ** -1060))
    at = np.abs(_ld(t))
    A = np.abs(_ld(M))
    ak = [np.abs(_ld(k[j])) for j in range(4)]
    pw = (at ** 3, at ** 2, at, np.ones_like(at))
    col = [A[:, j].sum() for j in range(4)]
    U = under * (1 + at) ** 3 * (1 + sum(ak[j] * (1 + col[j]) for j in range(4)))
    if E is None:
        b = rel * sum(ak[j] * sum(pw[r] * A[r, j] for r in range(4)) for j in range(4))
    else:
        b = LD(E) * sum(ak) + rel_table * sum(ak[j] * col[j] for j in range(4))
    if sample:
        b = b + rel_sample * sum(ak[j] * col[j] for j in range(4))
    return b + U


def violations(out, M, t, k, dtype, **kw):
    """(number of samples outside the bound, worst |err| / bound)."""
    err = np.abs(_ld(out) - exact(M, t, k))
    b = bound(M, t, k, dtype, **kw)
    ratio = err / b
    bad = ~(err <= b)  # NaN counts as a violation
    return int(bad.sum()), float(np.nanmax(ratio)) if ratio.size else 0.0


def assert_contract(out, M, t, k, dtype, **kw):
    bad, worst = violations(out, M, t, k, dtype, **kw)
    assert bad == 0, f"{bad} of {len(out)} samples outside the accuracy contract (worst err/bound {worst:.3g})"
    return worst


def spline_knots(points, u, step, nseg):
    """Segment s and local t of each u (tmk.h: u clamped to [0, nseg], s = min(floor(u), nseg-1),
    t = u - s, exact for float u) and the four knots points[s*step + j]."""
    ul = np.clip(_ld(u), 0, nseg)
    s = np.minimum(np.floor(ul), nseg - 1).astype(np.int64)
    t = ul - s
    k = [np.asarray(points)[..., s * step + j] for j in range(4)]
    return t, k


def assert_same(a, b, what=""):
    """Equal bit for bit (NaNs included), same dtype and shape."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.dtype == b.dtype and a.shape == b.shape, (what, a.dtype, b.dtype, a.shape, b.shape)
    u = np.uint32 if a.dtype == np.float32 else np.uint64
    diff = np.flatnonzero(a.view(u).ravel() != b.view(u).ravel())
    assert diff.size == 0, f"{what}: {diff.size} of {a.size} values differ, first at {diff[0]}: {a.ravel()[diff[0]]!r} vs {b.ravel()[diff[0]]!r}"


# ---- Arc length (tmk.h's arc-length section; tests/contract.h's tc_arclen_*) ----------------------
def arclen_length_bound(length):
    """tmk.Curve.length (tmk_curve_length): relative error <= 1e-11."""
    return 1e-11 * abs(length)


def arclen_at_bound(dtype, length, s):
    """length_at: |s - L(u)| <= 2^-21 length + ulp(s) (float32), 2^-40 length (float64)."""
    if np.dtype(dtype) == np.float32:
        return 2.0 ** -21 * length + np.spacing(np.abs(np.asarray(s, np.float32))).astype(np.float64)
    return np.full(np.shape(s), 2.0 ** -40 * length)


def arclen_u_bound(dtype, length, u, v):
    """u_at_length: |L(u) - s| <= 2^-18 length + ulp(u) v (float32), 2^-38 length + ulp(u) v
    (float64), v the speed |C'| next to u."""
    f32 = np.dtype(dtype) == np.float32
    ulp = np.spacing(np.abs(np.asarray(u, dtype))).astype(np.float64)
    return (2.0 ** -18 if f32 else 2.0 ** -38) * length + ulp * v


def curve_exact(M, points, u, step, nseg):
    """A curve made of basis M's segments on points (N, dim), segment s on points[s*step + j]
    (tmk.h's basis kind; open Catmull-Rom alpha 0, B-spline and Bezier chains are the same in exact
    arithmetic), in long double: (value, d/du, d2/du2) at u (each (n, dim)) and the power-basis
    coefficients a_r (r = 0..3: a_r multiplies tau^r), each (n, dim)."""
    ul = np.clip(_ld(u), 0, nseg)
    s = np.minimum(np.floor(ul), nseg - 1).astype(np.int64)
    tau = (ul - s)[:, None]
    P = _ld(points)
    k = [P[s * step + j] for j in range(4)]
    Ml = _ld(M)
    a = [sum(Ml[3 - r, j] * k[j] for j in range(4)) for r in range(4)]
    val = ((a[3] * tau + a[2]) * tau + a[1]) * tau + a[0]
    d1 = (3 * a[3] * tau + 2 * a[2]) * tau + a[1]
    d2 = 6 * a[3] * tau + 2 * a[2]
    return (val, d1, d2), a, k


def curve_bound(a, dtype, order):
    """tmk.h's curve accuracy for the built-in kinds: 2^-19 (f32) or 2^-44 (f64) times sum_r |a_r|
    (value), sum_r r |a_r| (d/du), sum_r r^2 |a_r| (d2/du2)."""
    rel = 2.0 ** -19 if np.dtype(dtype) == np.float32 else 2.0 ** -44
    return rel * sum(LD(r) ** order * np.abs(a[r]) for r in range(4))


def curve_basis_bound(M, k, dtype, order):
    """tmk.h's curve accuracy for the basis kind: 2^-19 (f32) or 2^-47 (f64) times
    sum_j |k_j| sum_r |M'_rj|, M' the basis differentiated order times (tmk_basis_derivative)."""
    rel = 2.0 ** -19 if np.dtype(dtype) == np.float32 else 2.0 ** -47
    D = _ld(M)
    for _ in range(order):  # d/dt of [t^3 t^2 t 1] D: rows shift down, scaled by 3, 2, 1
        D = np.vstack([np.zeros((1, 4), LD), 3 * D[0:1], 2 * D[1:2], D[2:3]])
    return rel * sum(np.abs(k[j]) * np.abs(D[:, j]).sum() for j in range(4))


def assert_curve(out, exact_vals, bounds, what):
    """Every order's result within its bound of the exact value (NaN fails)."""
    for o, (got, ex, b) in enumerate(zip(out, exact_vals, bounds)):
        err = np.abs(_ld(got) - ex)
        bad = ~(err <= b)
        assert not bad.any(), f"{what}, order {o}: {bad.sum()} of {bad.size} outside the bound (worst {np.nanmax(err / b):.3g})"
