"""dask_curves.py -- tmk past one core and one machine: dask.array.map_blocks over 10^7 Catmull-Rom samples, on dask's threaded scheduler and on a distributed cluster, checked bit for bit against one tmk.eval call.

    python dask_curves.py                    # threads, then a LocalCluster of 2 worker processes
    python dask_curves.py --scheduler tcp://host:8786   # an existing cluster (dask-scheduler / dask-worker)

tmk releases the GIL inside large calls, so the threaded scheduler runs chunks on every core; a
distributed cluster runs them in worker processes, on this machine or many. Every chunk must hold
at least tmk.SPECIALIZE_MIN_N samples (so every chunk takes the same kernel kind as the one big
call), and every worker must run the same instruction set as the client (set TMK_ISA the same
everywhere: results of separate- and fused-multiply-add ISAs differ in the last bits) -- then the
chunked result equals the single call bit for bit.
"""
import argparse
import os
import time

import dask
import dask.array as da
import numpy as np

import tmk


def eval_block(t, k0, k1, k2, k3, basis):
    # one chunk: five 1-D blocks of the same length, no copy (dask hands over numpy arrays)
    return tmk.eval(basis, t, (k0, k1, k2, k3))


def inputs(n, chunk, seed=1, dtype=np.float32):
    """t in [0, 1) and four knot rows as dask arrays; dask's RandomState makes the same numbers
    wherever the chunks are computed, so workers need no data from the client."""
    rs = da.random.RandomState(seed)
    t = rs.random_sample(n, chunks=chunk).astype(dtype)
    k = [rs.standard_normal(n, chunks=chunk).astype(dtype) for _ in range(4)]
    return t, k


def curves(t, k, basis):
    if min(t.chunks[0]) < tmk.SPECIALIZE_MIN_N:
        raise ValueError(f"chunks of at least tmk.SPECIALIZE_MIN_N = {tmk.SPECIALIZE_MIN_N} samples")
    return da.map_blocks(eval_block, t, *k, basis=basis, dtype=t.dtype)


def same_bits(a, b):
    return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a.view(np.uint8), b.view(np.uint8))


def run(n=10_000_000, chunk=1_000_000, workers=2, scheduler=None, cluster=True, log=print):
    """Returns {name: (seconds, bit-for-bit equal to the single call)}."""
    basis = tmk.catmull_rom()
    t, k = inputs(n, chunk)
    # the single call on the same numbers
    tn, kn = dask.compute(t, k, scheduler="threads")
    t0 = time.perf_counter()
    want = tmk.eval(basis, tn, tuple(kn))
    results = {"single call": (time.perf_counter() - t0, True)}
    log(f"tmk {tmk.__version__} on {tmk.isa_active()}: {n} samples in chunks of {chunk}")
    log(f"  single call                 {results['single call'][0] * 1e3:8.1f} ms")

    # threaded scheduler: the chunks' inputs are computed too, so time the map alone on
    # persisted inputs
    tp, *kp = dask.persist(t, *k, scheduler="threads")
    t0 = time.perf_counter()
    got = curves(tp, kp, basis).compute(scheduler="threads", num_workers=workers)
    results["threads"] = (time.perf_counter() - t0, same_bits(got, want))
    log(f"  dask threads ({workers} workers)     {results['threads'][0] * 1e3:8.1f} ms   bit for bit: {results['threads'][1]}")

    if cluster or scheduler:
        from distributed import Client, LocalCluster, wait
        # workers are new processes: they pick their ISA from TMK_ISA, so hand them the client's
        os.environ["TMK_ISA"] = tmk.isa_active()
        lc = None
        if scheduler:
            client = Client(scheduler)
        else:
            lc = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                              dashboard_address=None)
            client = Client(lc)
        try:
            isas = set(client.run(tmk.isa_active).values())
            if isas != {tmk.isa_active()}:
                raise RuntimeError(f"workers run {isas}, the client {tmk.isa_active()}: set TMK_ISA alike")
            dp = client.persist([t] + k)
            wait(dp)
            t0 = time.perf_counter()
            got = curves(dp[0], dp[1:], basis).compute()
            name = "distributed" if scheduler else f"LocalCluster ({workers} processes)"
            results[name] = (time.perf_counter() - t0, same_bits(got, want))
            log(f"  {name:<27} {results[name][0] * 1e3:8.1f} ms   bit for bit: {results[name][1]}"
                "  (includes sending the result back)")
        finally:
            client.close()
            if lc is not None:
                lc.close()
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=10_000_000)
    ap.add_argument("--chunk", type=int, default=1_000_000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", help="address of a running dask scheduler (else a LocalCluster)")
    ap.add_argument("--no-cluster", action="store_true", help="the threaded scheduler only")
    a = ap.parse_args()
    res = run(a.n, a.chunk, a.workers, a.scheduler, cluster=not a.no_cluster)
    raise SystemExit(0 if all(ok for _, ok in res.values()) else 1)


if __name__ == "__main__":
    main()
