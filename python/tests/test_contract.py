"""test_contract.py -- the accuracy checks themselves can fail: results off by a little more than the bound, or of another basis, are caught."""
import numpy as np

import tmk
from contract import LD, bound, exact, violations


def inputs(dtype, n=4096):
    rng = np.random.default_rng(11)
    return rng.uniform(0, 1, n).astype(dtype), rng.uniform(-1, 1, (4, n)).astype(dtype)


def test_exact_value_rounded_passes(dtype):
    t, k = inputs(dtype)
    m = tmk.catmull_rom().matrix
    best = exact(m, t, k).astype(dtype)  # the correctly rounded result: well inside
    bad, worst = violations(best, m, t, k, dtype)
    assert bad == 0 and worst < 0.6


def test_bound_is_tight_enough_to_fail(dtype):
    """Moving every result by twice its bound (rounded to the dtype) must be caught everywhere."""
    t, k = inputs(dtype)
    m = tmk.catmull_rom().matrix
    out = tmk.eval(m, t, k)
    b = bound(m, t, k, dtype)
    moved = (out.astype(LD) + 2 * b).astype(dtype)
    bad, _ = violations(moved, m, t, k, dtype)
    assert bad > 0.9 * len(t)
    # the bound is a few tens of ulps of a typical value (2^-20 of sum_j |k_j| sum_r |M_rj| t^..):
    # results 64 ulps off must fail somewhere
    ulp = np.spacing(np.abs(out)).astype(LD)
    bad, _ = violations((out.astype(LD) + 64 * ulp).astype(dtype), m, t, k, dtype)
    assert bad > 0


def test_wrong_basis_fails(dtype):
    t, k = inputs(dtype)
    out = tmk.eval(tmk.bspline(), t, k)
    assert violations(out, tmk.catmull_rom().matrix, t, k, dtype)[0] > 0.9 * len(t)


def test_table_bound_uses_E(dtype):
    """A coarse table is within E but not within the direct bound: E is what lets it pass."""
    t, k = inputs(dtype)
    m = tmk.catmull_rom().matrix
    lut = tmk.Lut(m, 16)
    out = lut.eval(t, k)
    assert violations(out, m, t, k, dtype, E=lut.weight_error)[0] == 0
    assert violations(out, m, t, k, dtype)[0] > 0
    assert violations(out, m, t, k, dtype, E=lut.weight_error / 8)[0] > 0


def test_exact_is_not_float64():
    """The long double value is not a double computation in disguise: 1 + 2^-60 survives."""
    m = np.zeros((4, 4))
    m[3, 2] = m[3, 3] = 1  # value = k2 + k3
    v = exact(m, np.zeros(1), [np.zeros(1), np.zeros(1), np.array([2.0 ** -60]), np.ones(1)])
    assert v[0] - 1 == LD(2) ** -60
