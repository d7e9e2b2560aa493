"""test_threads.py -- many threads at once: 8 workers evaluating while another thread flips isa_select, and the GIL released (or kept) as the threshold says."""
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import tmk
from conftest import AVAILABLE
from contract import assert_same


def test_workers_while_isa_flips(dtype):
    """Each result must be, bit for bit, what one of the ISAs gives alone: a call finishes on the
    ISA it started with, whatever the flipping thread does meanwhile."""
    rng = np.random.default_rng(3)
    n = 20000  # past the GIL threshold: the workers really run at once
    assert n >= tmk._gil_threshold()
    cases = []
    for i in range(8):
        t = rng.uniform(0, 1, n).astype(dtype)
        k = rng.uniform(-1, 1, (4, n)).astype(dtype)
        pts = rng.uniform(-1, 1, 300).astype(dtype)
        u = rng.uniform(0, 297, n).astype(dtype)
        cases.append((t, k, pts, u))
    bases = [tmk.catmull_rom(), tmk.bezier(), tmk.Basis(rng.uniform(-2, 2, (4, 4)))]

    def run(i):
        t, k, pts, u = cases[i % 8]
        b = bases[i % 3]
        return (tmk.eval(b, t, k), tmk.eval_batched(b, t, np.stack([k, k[::-1]])),
                tmk.spline_eval(b, pts, u))

    # what each ISA gives alone
    want = {}
    for isa in AVAILABLE:
        tmk.isa_select(isa)
        want[isa] = [run(i) for i in range(24)]

    stop = threading.Event()
    flips = [0]

    def flipper():
        while not stop.is_set():
            for isa in AVAILABLE:
                tmk.isa_select(isa)
                flips[0] += 1

    f = threading.Thread(target=flipper)
    f.start()
    try:
        with ThreadPoolExecutor(max_workers=8) as ex:
            got = list(ex.map(run, [i % 24 for i in range(192)]))
    finally:
        stop.set()
        f.join()
    assert flips[0] > len(AVAILABLE)
    for j, g in enumerate(got):
        i = j % 24
        for part in range(3):
            match = [isa for isa in AVAILABLE
                     if np.array_equal(g[part].view(np.uint8), want[isa][i][part].view(np.uint8))]
            assert match, f"task {j} part {part}: equals no ISA's result"


def _long_calls():
    """One long call of each kind that releases the GIL: tmk.eval (3M samples), and a curve's
    length_at, u_at_length (3M each) and sample_by_length (1M points of dim 3)."""
    n = 3_000_000
    rng = np.random.default_rng(0)
    t = rng.uniform(0, 1, n)
    k = np.ones((4, n))
    out = np.empty(n)
    curve = tmk.Curve(rng.uniform(-1, 1, (1000, 3)), alpha=0.5, arc_length=True)
    u = np.sort(rng.uniform(0, curve.segments, n))
    s = np.sort(rng.uniform(0, curve.length, n))
    return {"eval": lambda: tmk.eval(tmk.catmull_rom(), t, k, out=out),
            "Curve.length_at": lambda: curve.length_at(u),
            "Curve.u_at_length": lambda: curve.u_at_length(s),
            "Curve.sample_by_length": lambda: curve.sample_by_length(1_000_000)}


LONG_CALLS = ("eval", "Curve.length_at", "Curve.u_at_length", "Curve.sample_by_length")


@pytest.fixture(scope="module")
def long_calls():
    calls = _long_calls()
    assert tuple(calls) == LONG_CALLS
    return calls


def _progress_during_call(threshold, call):
    """How often another thread ran while this one was inside one long call. With the switch
    interval made huge, that other thread can only run if tmk releases the GIL."""
    count = [0]
    stop = threading.Event()
    ready = threading.Event()

    def spin():
        ready.set()
        while not stop.is_set():
            count[0] += 1
            stop.wait(0.0005)  # blocks, releasing the GIL, so the main thread always gets it back

    old_interval = sys.getswitchinterval()
    old = tmk._gil_threshold(threshold)
    th = threading.Thread(target=spin)
    th.start()
    ready.wait()
    sys.setswitchinterval(1000.0)
    try:
        best = 0
        for _ in range(5):
            c0 = count[0]
            call()
            best = max(best, count[0] - c0)
            if best and threshold:  # kept: one sample is enough, it must be zero
                break
        return best
    finally:
        sys.setswitchinterval(old_interval)
        tmk._gil_threshold(old)
        stop.set()
        th.join()


@pytest.mark.parametrize("name", LONG_CALLS)
def test_gil_released_above_threshold(long_calls, name):
    assert _progress_during_call(0, long_calls[name]) > 0, f"no other thread ran during a long {name}"


@pytest.mark.parametrize("name", LONG_CALLS)
def test_gil_kept_below_threshold(long_calls, name):
    # the control: the same measurement must be able to see "not released"
    assert _progress_during_call(1 << 40, long_calls[name]) == 0
