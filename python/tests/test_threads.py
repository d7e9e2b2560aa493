"""test_threads.py -- many threads at once: 8 workers evaluating while another thread flips isa_select, and the GIL released (or kept) as the threshold says."""
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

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


def _progress_during_call(threshold):
    """How often another thread ran while this one was inside one long tmk.eval. With the switch
    interval made huge, that other thread can only run if tmk releases the GIL."""
    n = 3_000_000
    t = np.random.default_rng(0).uniform(0, 1, n)
    k = np.ones((4, n))
    out = np.empty(n)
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
            tmk.eval(tmk.catmull_rom(), t, k, out=out)
            best = max(best, count[0] - c0)
            if best and threshold:  # kept: one sample is enough, it must be zero
                break
        return best
    finally:
        sys.setswitchinterval(old_interval)
        tmk._gil_threshold(old)
        stop.set()
        th.join()


def test_gil_released_above_threshold():
    assert _progress_during_call(0) > 0, "no other thread ran during a 3M-sample call"


def test_gil_kept_below_threshold():
    # the control: the same measurement must be able to see "not released"
    assert _progress_during_call(1 << 40) == 0
