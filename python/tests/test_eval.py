"""test_eval.py -- eval, eval_reference, eval_batched and Lut on every ISA: bit for bit the C call, and within tmk.h's accuracy contract of a long-double value."""
import numpy as np
import pytest

import tmk
from contract import assert_contract, assert_same

BASES = {
    "catmull_rom": lambda: tmk.catmull_rom(),
    "bezier": lambda: tmk.bezier(),
    "bspline": lambda: tmk.bspline(),
    "hermite": lambda: tmk.hermite(),
    "cardinal0.3": lambda: tmk.cardinal(0.3),
    "catmull_rom_deriv": lambda: tmk.derivative(tmk.catmull_rom()),
    "second_deriv": lambda: tmk.derivative(tmk.derivative(tmk.bspline())),
    "general": lambda: tmk.Basis(np.random.default_rng(7).uniform(-3, 3, (4, 4))),
}
# 1 and 127 take the general kernel (below SPECIALIZE_MIN_N), 128 and up the basis's kind; odd
# sizes leave vector tails
SIZES = [1, 7, 127, 128, 1031]


def data(rng, n, dtype, lo=-0.25, hi=1.25):
    t = rng.uniform(lo, hi, n).astype(dtype)
    t[: min(n, 3)] = [0.0, 1.0, 0.5][: min(n, 3)]
    scale = 10.0 ** rng.uniform(-3, 3, (4, 1))
    k = (rng.uniform(-1, 1, (4, n)) * scale).astype(dtype)
    return t, k


@pytest.mark.parametrize("name", BASES)
@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("strategy", ["direct", "batched", "reference"])
def test_eval(on_isa, clib, rng, dtype, name, n, strategy):
    b = BASES[name]()
    t, k = data(rng, n, dtype)
    out = tmk.eval(b, t, k, strategy=strategy)
    assert out.dtype == dtype and out.shape == (n,)
    assert_same(out, clib.eval(b.matrix, t, k, strategy), f"{strategy} vs the C call")
    assert_contract(out, b.matrix, t, k, dtype)
    if strategy == "reference":
        assert_same(out, tmk.eval_reference(b, t, k), "eval_reference")
    if strategy == "batched":  # one channel takes the basis's kind, as direct does
        assert_same(out, tmk.eval(b, t, k), "batched 1 channel vs direct")


def test_eval_extrapolates(on_isa, clib, rng, dtype):
    b = tmk.catmull_rom()
    t, k = data(rng, 1000, dtype, lo=-3, hi=4)
    out = tmk.eval(b, t, k)
    assert_same(out, clib.eval(b.matrix, t, k))
    assert_contract(out, b.matrix, t, k, dtype)


def test_isa_groups_agree(clib, rng, dtype):
    """tmk.h: scalar and sse2 agree bit for bit, and so do avx2, avx512 and neon."""
    t, k = data(rng, 1031, dtype)
    b = tmk.bezier()
    res = {}
    for isa in [i for i in tmk.ISAS if tmk.isa_available(i)]:
        tmk.isa_select(isa)
        res[isa] = tmk.eval(b, t, k)
    for group in (("scalar", "sse2"), ("avx2", "avx512", "neon")):
        got = [res[i] for i in group if i in res]
        for other in got[1:]:
            assert_same(got[0], other, f"{group}")


@pytest.mark.parametrize("channels", [1, 3, 20])
@pytest.mark.parametrize("n", [5, 200, 1031])
def test_eval_batched(on_isa, clib, rng, dtype, channels, n):
    b = tmk.catmull_rom()
    t = rng.uniform(0, 1, n).astype(dtype)
    knots = rng.uniform(-5, 5, (channels, 4, n)).astype(dtype)
    out = tmk.eval_batched(b, t, knots)
    assert out.shape == (channels, n) and out.dtype == dtype
    assert_same(out, clib.eval_batched(b.matrix, t, knots), "eval_batched vs the C call")
    for c in range(channels):
        assert_contract(out[c], b.matrix, t, knots[c], dtype)


def test_eval_batched_no_channels(dtype):
    t = np.linspace(0, 1, 9, dtype=dtype)
    out = tmk.eval_batched(tmk.bezier(), t, np.zeros((0, 4, 9), dtype))
    assert out.shape == (0, 9)


@pytest.mark.parametrize("entries", [2, 16, 1000, 65536])
def test_lut(on_isa, clib, rng, dtype, entries):
    b = tmk.catmull_rom()
    lut = tmk.Lut(b, entries)
    assert lut.entries == entries and lut.basis == b
    t, k = data(rng, 1031, dtype, lo=0, hi=1)
    out = lut.eval(t, k)
    want, E = clib.lut_eval(b.matrix, entries, t, k)
    assert lut.weight_error == E
    assert_same(out, want, "Lut.eval vs the C call")
    assert_contract(out, b.matrix, t, k, dtype, E=E)


def test_lut_clamps(dtype):
    lut = tmk.Lut(tmk.bezier(), 64)
    t = np.array([-5, 0, 1, 7, np.inf, -np.inf, np.nan], dtype)
    k = np.tile(np.array([[1], [2], [3], [4]], dtype), (1, len(t)))
    out = lut.eval(t, k)
    assert out[0] == out[1] == out[5] == 1 and out[2] == out[3] == out[4] == 4
    assert np.isnan(out[6])


def test_lut_errors():
    with pytest.raises(ValueError, match="entries"):
        tmk.Lut(tmk.bezier(), 1)
    with pytest.raises(ValueError, match="entries"):
        tmk.Lut(tmk.bezier(), tmk.LUT_MAX_ENTRIES + 1)
    m = tmk.bezier().matrix
    m[1, 2] = np.nan
    with pytest.raises(ValueError, match="TMK_ERR_DOMAIN"):
        tmk.Lut(m, 16)
    with pytest.raises(TypeError, match="entries"):
        tmk.Lut(tmk.bezier(), 16.0)


def test_nan_propagates(dtype):
    t = np.array([0.5, np.nan, 0.25], dtype)
    k = np.ones((4, 3), dtype)
    k[2, 2] = np.nan
    for strategy in ("direct", "batched", "reference"):
        out = tmk.eval(tmk.catmull_rom(), t, k, strategy=strategy)
        assert np.isfinite(out[0]) and np.isnan(out[1]) and np.isnan(out[2])


def test_specialize_off_still_bitwise_c(clib, rng, dtype):
    """specialize(False) in both: the general kernel, still the C call bit for bit."""
    b = tmk.bspline()
    t, k = data(rng, 1031, dtype)
    assert tmk.specialize(False) is True and tmk.specialize() is False
    clib.specialize(0)
    try:
        assert_same(tmk.eval(b, t, k), clib.eval(b.matrix, t, k))
    finally:
        clib.specialize(1)
