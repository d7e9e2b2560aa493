"""test_args.py -- the binding's argument rules: dtype from t, TypeError/ValueError naming the argument, out= checks, aliasing, strided inputs, zero copy, nothing written on error."""
import numpy as np
import pytest

import tmk
from contract import assert_same

B = tmk.catmull_rom()


def arrays(dtype, n=300):
    rng = np.random.default_rng(5)
    return rng.uniform(0, 1, n).astype(dtype), rng.uniform(-1, 1, (4, n)).astype(dtype)


def other(dtype):
    return np.float64 if dtype == np.float32 else np.float32


def test_dtype_follows_t(dtype):
    t, k = arrays(dtype)
    assert tmk.eval(B, t, k).dtype == dtype
    assert tmk.eval_batched(B, t, k[None]).dtype == dtype
    assert tmk.spline_eval(B, k[0], t).dtype == dtype
    assert tmk.spline_sample(B, k[0], 3).dtype == dtype


def test_type_errors_name_the_argument(dtype):
    t, k = arrays(dtype)
    with pytest.raises(TypeError, match=r"t has dtype int64"):
        tmk.eval(B, t.astype(np.int64), k)
    with pytest.raises(TypeError, match=r"\bk has dtype"):
        tmk.eval(B, t, k.astype(other(dtype)))
    with pytest.raises(TypeError, match=r"k\[2\] has dtype"):
        tmk.eval(B, t, (k[0], k[1], k[2].astype(other(dtype)), k[3]))
    with pytest.raises(TypeError, match=r"knots has dtype"):
        tmk.eval_batched(B, t, k[None].astype(other(dtype)))
    with pytest.raises(TypeError, match=r"points has dtype"):
        tmk.spline_eval(B, k[0].astype(other(dtype)), t)
    with pytest.raises(TypeError, match=r"basis"):
        tmk.eval("catmull_rom", t, k)
    with pytest.raises(TypeError, match="missing required argument 'k'"):
        tmk.eval(B, t)
    with pytest.raises(TypeError, match="unexpected keyword argument 'x'"):
        tmk.eval(B, t, k, x=1)
    with pytest.raises(TypeError, match="multiple values for argument 't'"):
        tmk.eval(B, t, k, t=t)


def test_value_errors_name_the_argument(dtype):
    t, k = arrays(dtype)
    with pytest.raises(ValueError, match=r"k has shape \(4, 299\), expected \(4, 300\)"):
        tmk.eval(B, t, k[:, :-1])
    with pytest.raises(ValueError, match=r"k has shape \(3, 300\)"):
        tmk.eval(B, t, k[:3])
    with pytest.raises(ValueError, match=r"k\[1\] has shape \(299,\), expected \(300,\)"):
        tmk.eval(B, t, (k[0], k[1][:-1], k[2], k[3]))
    with pytest.raises(ValueError, match=r"t must be 1-D"):
        tmk.eval(B, k, k)
    with pytest.raises(ValueError, match=r"knots has shape \(1, 4, 299\)"):
        tmk.eval_batched(B, t, k[None, :, :-1])
    with pytest.raises(ValueError, match="strategy"):
        tmk.eval(B, t, k, strategy="table")
    with pytest.raises(ValueError, match=r"matrix has shape \(3, 4\)"):
        tmk.Basis(np.zeros((3, 4)))


@pytest.mark.parametrize("bad", ["dtype", "shape", "readonly", "strided", "list", "swapped"])
def test_out_checks(dtype, bad):
    t, k = arrays(dtype)
    out = {
        "dtype": lambda: np.zeros(300, other(dtype)),
        "shape": lambda: np.zeros(301, dtype),
        "readonly": lambda: np.zeros(300, dtype),
        "strided": lambda: np.zeros(600, dtype)[::2],
        "list": lambda: [0.0] * 300,
        "swapped": lambda: np.zeros(300, np.dtype(dtype).newbyteorder()),
    }[bad]()
    if bad == "readonly":
        out.flags.writeable = False
    with pytest.raises(ValueError, match="out"):
        tmk.eval(B, t, k, out=out)
    if isinstance(out, np.ndarray):
        assert not out.any(), "a refused call wrote into out"


def test_out_returned_and_filled(dtype):
    t, k = arrays(dtype)
    out = np.full(300, 7, dtype)
    r = tmk.eval(B, t, k, out=out)
    assert r is out
    assert_same(out, tmk.eval(B, t, k))
    o2 = np.zeros((2, 300), dtype)
    assert tmk.eval_batched(B, t, np.stack([k, k]), out=o2) is o2


def test_in_place(dtype):
    t, k = arrays(dtype)
    want = tmk.eval(B, t, k)
    t2 = t.copy()
    assert_same(tmk.eval(B, t2, k, out=t2), want, "out is t")
    k2 = k.copy()
    assert_same(tmk.eval(B, t, k2, out=k2[2]), want, "out is a row of k")
    knots = np.stack([k, 2 * k])
    want_b = tmk.eval_batched(B, t, knots)
    kb = knots.copy()
    got = tmk.eval_batched(B, t, kb, out=kb[:, 1, :])  # each out[c] exactly its own knots[c, 1]
    assert_same(got, want_b)
    assert_same(kb[:, 1, :], want_b)


def test_partial_overlap_refused_zero_copy(dtype):
    """Partial overlaps reach tmk's check only because the inputs are used in place: a copy
    would hide them. Nothing is written."""
    t, k = arrays(dtype)
    buf = np.concatenate([t, np.zeros(1, dtype)])
    before = buf.copy()
    with pytest.raises(ValueError, match="TMK_ERR_OVERLAP"):
        tmk.eval(B, buf[:300], k, out=buf[1:301])
    assert_same(buf, before)
    kk = k.copy()
    flat = kk.reshape(-1)
    with pytest.raises(ValueError, match="TMK_ERR_OVERLAP"):
        tmk.eval(B, t, kk, out=flat[150:450])  # straddles rows 0 and 1 of a (4, n) k: used in place
    assert_same(kk, k)
    knots = np.stack([k, k])
    with pytest.raises(ValueError, match="TMK_ERR_OVERLAP"):  # out[0] on channel 1's knots
        tmk.eval_batched(B, t, knots, out=knots[::-1, 0, :])


def test_strided_inputs(dtype):
    """Views with a stride, Fortran-ordered knots, reversed rows, byte-swapped and unaligned
    arrays: copied where they must be, same values as contiguous ones."""
    t, k = arrays(dtype)
    want = tmk.eval(B, t, k)
    wide = np.zeros((4, 600), dtype)
    wide[:, ::2] = k
    tw = np.zeros(900, dtype)
    tw[::3] = t
    assert_same(tmk.eval(B, tw[::3], wide[:, ::2]), want, "strided")
    assert_same(tmk.eval(B, t, np.asfortranarray(k)), want, "Fortran order")
    assert_same(tmk.eval(B, t, k[::-1][::-1]), want, "double reversal")
    assert_same(tmk.eval(B, t, k.T.copy().T), want, "transposed copy")
    sw = k.astype(np.dtype(dtype).newbyteorder())
    assert_same(tmk.eval(B, t, sw), want, "byte-swapped")
    raw = np.zeros(k.nbytes + 1, np.uint8)
    un = raw[1:].view(dtype).reshape(4, 300)
    un[...] = k
    assert_same(tmk.eval(B, t, un), want, "unaligned")
    rows = [np.array(k[j]) for j in range(4)]
    assert_same(tmk.eval(B, t, rows), want, "list of four arrays")
    assert_same(tmk.eval(B, t, tuple(r[::-1][::-1] for r in rows)), want, "tuple of views")


def test_array_likes(dtype):
    t, k = arrays(dtype, n=5)
    want = tmk.eval(B, t, k)
    assert_same(tmk.eval(B, t, k.tolist()), want, "nested lists become t's dtype")
    got = tmk.eval(B, t.tolist(), k.astype(np.float64))
    assert got.dtype == np.float64  # a list t becomes float64
    assert tmk.eval(B, [0, 1], [[1, 1], [2, 2], [3, 3], [4, 4]]).dtype == np.float64  # ints: float64
    assert_same(tmk.eval(B.matrix.tolist(), t, k), want, "a basis as nested lists")


def test_empty(dtype):
    t = np.zeros(0, dtype)
    assert tmk.eval(B, t, np.zeros((4, 0), dtype)).shape == (0,)
    assert tmk.Lut(B, 8).eval(t, np.zeros((4, 0), dtype)).shape == (0,)
    assert tmk.spline_eval(B, np.zeros(4, dtype), t).shape == (0,)


def test_basis_api(clib):
    for name in ("bezier", "catmull_rom", "bspline", "hermite"):
        b = getattr(tmk, name)()
        assert isinstance(b, tmk.Basis)
        assert_same(b.matrix, clib.basis(name), name)
    for c in (0.0, 0.3, 0.5, 1.0, -2.0):
        assert_same(tmk.cardinal(c).matrix, clib.basis("cardinal", c), f"cardinal({c})")
    assert tmk.cardinal(0.5) == tmk.catmull_rom()
    d = tmk.derivative(tmk.bspline())
    assert_same(d.matrix, clib.derivative(clib.basis("bspline")))
    assert d == tmk.bspline().derivative()
    assert tmk.basis_kind(tmk.bezier()) == "bezier" == tmk.bezier().kind
    assert tmk.basis_kind(d) == clib.kind(d.matrix) == "quadratic"
    m = tmk.bezier().matrix
    m[0, 0] = np.nextafter(m[0, 0], 0)
    assert tmk.Basis(m).kind == "general"
    b = tmk.Basis(m)
    m[0, 0] = 99  # the Basis holds a copy
    assert b.matrix[0, 0] != 99
    b.matrix[0, 0] = 99  # .matrix is a copy too
    assert b.matrix[0, 0] != 99
    assert np.array_equal(np.asarray(b), b.matrix)
    assert eval(repr(b), {"tmk": tmk}) == b
    assert hash(tmk.bezier()) == hash(tmk.Basis(tmk.bezier().matrix))
    with pytest.raises(TypeError):
        tmk.Basis(np.zeros((4, 4), complex))


def test_pickle():
    import pickle
    b = tmk.cardinal(0.3)
    assert pickle.loads(pickle.dumps(b)) == b
    lut = tmk.Lut(b, 100)
    l2 = pickle.loads(pickle.dumps(lut))
    assert l2.entries == 100 and l2.basis == b and l2.weight_error == lut.weight_error


def test_isa_functions(clib):
    assert tmk.isa_active() in tmk.ISAS
    assert tmk.isa_available("scalar") and not tmk.isa_available("nonsense")
    for name in tmk.ISAS:
        assert tmk.isa_available(name) == clib.isa_available(name), name
    with pytest.raises(ValueError, match="unknown instruction set"):
        tmk.isa_select("avx1024")
    unavailable = [n for n in tmk.ISAS if not tmk.isa_available(n)]
    assert unavailable, "some ISA of another architecture is never available"
    with pytest.raises(RuntimeError, match="not available"):
        tmk.isa_select(unavailable[0])
    with pytest.raises(TypeError):
        tmk.isa_select(3)
    tmk.isa_select("scalar")
    assert tmk.isa_active() == "scalar"


def test_version(clib):
    import os
    venv = os.environ.get("TMK_PYTHON_VENV")
    if venv:  # 45-python: the module under test is the one pip installed, not a build tree's
        assert os.path.realpath(tmk.__file__).startswith(os.path.realpath(venv) + os.sep), tmk.__file__
    assert tmk.__version__ == clib.version()
    assert tmk.SPECIALIZE_MIN_N == 128 and tmk.LUT_MAX_ENTRIES == 1 << 20


def test_unsupported_isa_env(tmp_path):
    """TMK_ISA naming an ISA that cannot run: every call raises RuntimeError until isa_select."""
    import os
    import subprocess
    import sys
    code = (
        "import tmk, numpy as np\n"
        "assert tmk.isa_active() == 'unknown', tmk.isa_active()\n"
        "t = np.zeros(3); k = np.zeros((4, 3))\n"
        "c = tmk.Curve(np.arange(12.0).reshape(6, 2) ** 2, alpha=0.5, arc_length=True)\n"  # create is not dispatched
        "calls = (lambda: tmk.eval(tmk.bezier(), t, k), lambda: c.eval([0.5]), lambda: c.length_at([0.5]),\n"
        "         lambda: c.u_at_length([0.5]), lambda: c.sample_by_length(3))\n"
        "for call in calls:\n"
        "    try:\n        call()\n    except RuntimeError as e:\n        assert 'TMK_ERR_UNSUPPORTED' in str(e), e\n"
        "    else:\n        raise SystemExit('no RuntimeError')\n"
        "tmk.isa_select('scalar')\n"
        "assert tmk.eval(tmk.bezier(), t, k).shape == (3,) and c.sample_by_length(3).shape == (3, 2)\n"
        "print('ok')\n")
    for bad in ("bogus", [n for n in tmk.ISAS if not tmk.isa_available(n)][0]):
        r = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, TMK_ISA=bad),
                           capture_output=True, text=True, cwd=tmp_path)
        assert r.returncode == 0 and r.stdout.strip() == "ok", (bad, r.stdout, r.stderr)
