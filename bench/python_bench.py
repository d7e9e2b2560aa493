"""python_bench.py -- the Python module against scipy and numpy (issue 15): ns per sample and per-call overhead at n = 1, 16, 1024, 10^6, the GIL's cost, dask, and the issue's targets as PASS/MISS lines computed from this run.

    build/python-venv/bin/python bench/python_bench.py [--libtmk build/bench/libtmk.so] [--long]

scripts/bench.sh runs it when the module is built (build/python-venv). Every contender is timed in
interleaved rounds (each round samples every contender in turn, the order rotated); the table shows
medians of CPU time (this thread's: other jobs on a shared machine do not count, though they still
share its caches and memory). A target's two sides are then timed again alone, alternately, and its
ratio is that of their medians. The load average is printed at the start and the end.
"""
import argparse
import ctypes as C
import os
import platform
import statistics
import sys
import time
import timeit

import numpy as np

import tmk

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def loadavg():
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "?"


# ---- timing ----------------------------------------------------------------------------------

class Contender:
    """One timed statement, in the CPU time of this thread (time.thread_time): on a shared machine
    wall time counts the other jobs' turns, which hit a 1 s scipy call always and a 1 ms tmk call
    now and then, and would skew every ratio. A sample is the mean of `number` back-to-back
    executions, calibrated to min_time (single executions for calls of 0.2 ms and more)."""

    def __init__(self, name, stmt, g, n):
        self.name, self.n, self.stmt, self.g = name, n, stmt, g
        self.timer = timeit.Timer(stmt, globals=g, timer=time.thread_time)
        self.number = 1
        self.samples = []

    def calibrate(self, min_time):
        self.timer.timeit(1)  # warm: first-touch page faults, lazy imports
        while True:
            dt = self.timer.timeit(self.number)
            if dt >= min_time or dt / self.number >= 2e-4:
                return
            self.number = max(self.number * 2, int(self.number * min_time / max(dt, 1e-9) * 1.1))

    def sample(self, reps):
        for _ in range(reps):
            self.samples.append(self.timer.timeit(self.number) / self.number)

    @property
    def sec(self):
        return statistics.median(self.samples)


def contest(a, b, rounds, min_time):
    """a and b again, alone, sampled alternately: the ratio a target reads."""
    x, y = Contender(a.name, a.stmt, a.g, a.n), Contender(b.name, b.stmt, b.g, b.n)
    interleave([x, y], rounds, min_time, reps=1)
    return x.sec / y.sec


def interleave(contenders, rounds, min_time, reps=3):
    for c in contenders:
        c.calibrate(min_time)
    for r in range(rounds):
        k = r % len(contenders)
        for c in contenders[k:] + contenders[:k]:
            c.sample(reps)
    return {c.name: c for c in contenders}


# ---- references ------------------------------------------------------------------------------

def numpy_cr_soa(t, k0, k1, k2, k3):
    """Catmull-Rom as a numpy expression on structure-of-arrays knots (the classic form)."""
    return 0.5 * ((2 * k1) + (k2 - k0) * t + (2 * k0 - 5 * k1 + 4 * k2 - k3) * (t * t)
                  + (3 * k1 - k0 - 3 * k2 + k3) * (t * t * t))


def numpy_cr_spline(p, u):
    """A vectorised numpy Catmull-Rom spline: floor, gather, Horner (float32 stays float32)."""
    nseg = len(p) - 3
    uc = np.clip(u, 0, nseg)
    s = np.minimum(np.floor(uc), nseg - 1).astype(np.intp)
    t = uc - s
    p0, p1, p2, p3 = p[s], p[s + 1], p[s + 2], p[s + 3]
    a = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3
    b = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3
    c = -0.5 * p0 + 0.5 * p2
    return ((a * t + b) * t + c) * t + p1


class CEval:
    """tmk_eval_f32 of libtmk.so through ctypes, arguments prepared once: the C call's own time
    at n = 10^6 (ctypes adds about a microsecond)."""

    def __init__(self, path, m, t, k, out):
        lib = C.CDLL(path)
        P = C.POINTER(C.c_float)

        class Basis(C.Structure):
            _fields_ = [("m", C.c_double * 16)]

        class Knots(C.Structure):
            _fields_ = [("k", P * 4)]

        lib.tmk_eval_f32.argtypes = [C.POINTER(Basis), P, Knots, P, C.c_size_t]
        lib.tmk_isa_select.argtypes = [C.c_int]
        lib.tmk_isa_select(list(tmk.ISAS).index(tmk.isa_active()))
        b = Basis()
        b.m[:] = [float(x) for x in m.ravel()]
        kn = Knots()
        for j in range(4):
            kn.k[j] = k[j].ctypes.data_as(P)
        self.keep = (t, k, out)
        self.fn = lib.tmk_eval_f32
        self.args = (C.byref(b), t.ctypes.data_as(P), kn, out.ctypes.data_as(P), len(t))
        self.b = b

    def __call__(self):
        s = self.fn(*self.args)
        assert s == 0


def find_libtmk(arg):
    for p in ([arg] if arg else []) + [os.path.join(ROOT, "build", d, "libtmk.so") for d in ("bench", "test-python")]:
        if p and os.path.exists(p):
            return p
    return None


# ---- the run ---------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--libtmk", help="libtmk.so for the C call's time (default: build/bench, build/test-python)")
    ap.add_argument("--long", action="store_true", help="more rounds, longer samples")
    ap.add_argument("--rounds", type=int)
    ap.add_argument("--no-dask", action="store_true")
    a = ap.parse_args()
    rounds = a.rounds or (21 if a.long else 7)
    min_time = 0.02 if a.long else 0.01
    t_start = time.time()
    load0 = loadavg()
    import scipy
    from scipy.interpolate import BSpline, CubicHermiteSpline

    print(f"==== tmk {tmk.__version__} Python bench (issue 15): {cpu_name()}, {os.cpu_count()} logical CPUs; "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    print(f"  module {tmk.__file__}")
    print(f"  ISA {tmk.isa_active()}; Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}; "
          f"{rounds} interleaved rounds; the module is built by meson-python 0.12 (-O2)")
    rng = np.random.default_rng(1)
    sizes = [1, 16, 1024, 10 ** 6]
    cr, bs, he = tmk.catmull_rom(), tmk.bspline(), tmk.hermite()
    nco = 1000  # coefficients / control values of the spline cases
    c64 = rng.standard_normal(nco)
    bspl = BSpline(np.arange(-3.0, nco - 3 + 4), c64, 3)  # tmk's segments s = 0 .. nco-4 at [s, s+1]
    nseg_b = nco - 3
    y = rng.standard_normal(nco // 2 + 1)
    dy = rng.standard_normal(nco // 2 + 1)
    nseg_h = len(y) - 1
    herm = CubicHermiteSpline(np.arange(nseg_h + 1.0), y, dy)
    hpts = np.stack([y[:-1], y[1:], dy[:-1], dy[1:]], axis=1).ravel()  # segment s: (p_s, p_s+1, m_s, m_s+1)
    p32 = rng.standard_normal(nco).astype(np.float32)
    nseg_c = nco - 3

    rows = {}
    checks = []
    for n in sizes:
        t = rng.random(n, dtype=np.float32)
        k = rng.standard_normal((4, n), dtype=np.float32)
        k0, k1, k2, k3 = k
        o = np.empty(n, np.float32)
        ub = rng.uniform(0, nseg_b, n)
        uh = rng.uniform(0, nseg_h, n)
        uc = rng.uniform(0, nseg_c, n).astype(np.float32)
        ob, oh, oc = np.empty(n), np.empty(n), np.empty(n, np.float32)
        g = dict(tmk=tmk, np=np, cr=cr, bs=bs, he=he, t=t, k=k, k0=k0, k1=k1, k2=k2, k3=k3, o=o, c64=c64,
                 bspl=bspl, herm=herm, hpts=hpts, p32=p32, ub=ub, uh=uh, uc=uc, ob=ob, oh=oh, oc=oc,
                 numpy_cr_soa=numpy_cr_soa, numpy_cr_spline=numpy_cr_spline, a1=np.ones(1), c1=np.empty(1))
        # the results agree (loosely: an independent formula in float32) before they are timed
        got = tmk.eval(cr, t, k)
        checks.append(np.allclose(got, numpy_cr_soa(t, *k), rtol=1e-4, atol=1e-4))
        checks.append(np.allclose(tmk.spline_eval(bs, c64, ub), bspl(ub), rtol=1e-12, atol=1e-12))
        checks.append(np.allclose(tmk.spline_eval(he, hpts, uh, step=4), herm(uh), rtol=1e-12, atol=1e-12))
        checks.append(np.allclose(tmk.spline_eval(cr, p32, uc), numpy_cr_spline(p32, uc), rtol=1e-4, atol=1e-4))
        cs = [
            Contender("tmk.eval f32, out=", "tmk.eval(cr, t, k, out=o)", g, n),
            Contender("tmk.eval f32, new out", "tmk.eval(cr, t, k)", g, n),
            Contender("numpy Catmull-Rom expression f32", "numpy_cr_soa(t, k0, k1, k2, k3)", g, n),
            Contender("tmk.spline_eval B-spline f64", "tmk.spline_eval(bs, c64, ub, out=ob)", g, n),
            Contender("scipy BSpline f64", "bspl(ub)", g, n),
            Contender("tmk.spline_eval Hermite f64", "tmk.spline_eval(he, hpts, uh, step=4, out=oh)", g, n),
            Contender("scipy CubicHermiteSpline f64", "herm(uh)", g, n),
            Contender("tmk.spline_eval Catmull-Rom f32", "tmk.spline_eval(cr, p32, uc, out=oc)", g, n),
            Contender("numpy Catmull-Rom spline f32", "numpy_cr_spline(p32, uc)", g, n),
        ]
        if n == 1:
            cs.append(Contender("np.add(a, b, out=c), 1 element", "np.add(a1, a1, out=c1)", g, n))
        lib = find_libtmk(a.libtmk)
        if n == 10 ** 6 and lib:
            g["ceval"] = CEval(lib, cr.matrix, t, k, o)
            cs.append(Contender("C tmk_eval_f32 (ctypes)", "ceval()", g, n))
        rows[n] = interleave(cs, rounds if n > 1000 else rounds * 2, min_time)

    names = list(rows[10 ** 6].keys()) + [x for x in rows[1] if x not in rows[10 ** 6]]
    print()
    print("ns per sample (n = 1: microseconds per call), CPU time; medians of the interleaved rounds")
    print(f"  {'':40}{'n=1 us/call':>13}{'n=16':>10}{'n=1024':>10}{'n=10^6':>10}")
    for name in names:
        cells = []
        for n in sizes:
            c = rows[n].get(name)
            if c is None:
                cells.append("-")
            elif n == 1:
                cells.append(f"{c.sec * 1e6:.3f}")
            else:
                cells.append(f"{c.sec / n * 1e9:.3g}")
        print(f"  {name:40}{cells[0]:>13}{cells[1]:>10}{cells[2]:>10}{cells[3]:>10}")
    if not all(checks):
        print("  WARNING: a reference disagreed with tmk beyond its tolerance")

    # ---- the GIL: what releasing it costs one thread, by n
    print()
    gil_old = tmk._gil_threshold()
    gl = []
    for n in (256, 1024, 4096, 16384, 65536):
        t = rng.random(n, dtype=np.float32)
        k = rng.standard_normal((4, n), dtype=np.float32)
        o = np.empty(n, np.float32)
        g = dict(tmk=tmk, cr=cr, t=t, k=k, o=o)
        cs = [Contender("release", "tmk._gil_threshold(0); tmk.eval(cr, t, k, out=o)", g, n),
              Contender("keep", f"tmk._gil_threshold({1 << 40}); tmk.eval(cr, t, k, out=o)", g, n)]
        r = interleave(cs, rounds * 3, min_time)
        gl.append((n, r["release"].sec, r["keep"].sec))
    tmk._gil_threshold(gil_old)
    print(f"GIL: releasing it around a tmk.eval f32 call (one thread, nobody waiting), vs keeping it; tmk releases "
          f"from {gil_old} samples")
    for n, rel, keep in gl:
        print(f"  n={n:<6} keep {keep * 1e9:9.0f} ns  release {rel * 1e9:9.0f} ns  difference {(rel - keep) * 1e9:6.0f} ns"
              f" ({(rel - keep) / keep * 100:5.1f}% of the call)")

    # ---- dask
    dask_line = None
    if not a.no_dask:
        try:
            import importlib.util
            spec = importlib.util.spec_from_file_location("dask_curves", os.path.join(ROOT, "examples", "dask_curves.py"))
            ex = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(ex)
            print()
            res = ex.run(n=10 ** 7, chunk=10 ** 6, workers=2, cluster=False, log=print)
            dask_line = res
        except ImportError as e:
            print(f"\ndask: not measured ({e})")

    # ---- targets
    print()
    print(f"==== Targets (issue 15), computed from this run: each ratio from {3 * rounds} rounds of its two sides alone,"
          " sampled alternately (medians)")
    lines = []

    crounds = 3 * rounds

    def target(text, value, fmt, op, limit, limit_fmt):
        ok = value >= limit if op == ">=" else value <= limit
        lines.append(ok)
        print(f"  [15 ] {text:<92} {fmt.format(value):>8}  {op} {limit_fmt.format(limit):<7} {'PASS' if ok else 'MISS'}")

    big = rows[10 ** 6]
    target("spline_eval B-spline, 1000 coefficients, 10^6 random u, f64: speed-up vs scipy BSpline",
           contest(big["scipy BSpline f64"], big["tmk.spline_eval B-spline f64"], crounds, min_time), "{:.1f}x", ">=", 40, "{:.0f}x")
    target("spline_eval Catmull-Rom, 1000 points, 10^6 random u, f32: speed-up vs the vectorised numpy version",
           contest(big["numpy Catmull-Rom spline f32"], big["tmk.spline_eval Catmull-Rom f32"], crounds, min_time), "{:.1f}x", ">=", 20,
           "{:.0f}x")
    if "C tmk_eval_f32 (ctypes)" in big:
        target("tmk.eval f32 (out=) at n=10^6: time / the C call's (tmk_eval_f32 through ctypes)",
               contest(big["tmk.eval f32, out="], big["C tmk_eval_f32 (ctypes)"], crounds, min_time), "{:.2f}", "<=", 1.3, "{:.2f}")
    else:
        print("  [15 ] tmk.eval at n=10^6 vs the C call: not measured (no libtmk.so: pass --libtmk)")
        lines.append(None)
    one = rows[1]
    target("tmk.eval f32 (out=) at n=1: time per call / np.add(a, b, out=c) on one-element arrays",
           contest(one["tmk.eval f32, out="], one["np.add(a, b, out=c), 1 element"], crounds, min_time), "{:.2f}", "<=", 1.5, "{:.2f}")
    if dask_line:
        thr = dask_line["threads"]
        print(f"  [15 ] dask threaded scheduler, 2 workers, 10^7 samples in chunks of 10^6: {thr[0] * 1e3:.1f} ms "
              f"(one call {dask_line['single call'][0] * 1e3:.1f} ms); bit for bit one call: {thr[1]}"
              f"{'':>4}{'PASS' if thr[1] else 'MISS'} (reported; no loss of results)")
        lines.append(bool(thr[1]))
    npass = sum(1 for x in lines if x is True)
    nmiss = sum(1 for x in lines if x is False)
    print(f"  {npass} PASS, {nmiss} MISS, {sum(1 for x in lines if x is None)} not measured")
    print(f"python bench: {time.time() - t_start:.0f} s; load average {loadavg()} (at the start: {load0})")
    return 0 if all(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
