"""test_dask.py -- examples/dask_curves.py: map_blocks over 10^7 samples on dask's threaded scheduler and on a LocalCluster of worker processes equals one tmk.eval call bit for bit."""
import importlib.util
import os

import pytest

import tmk

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "examples", "dask_curves.py")


def load_example():
    spec = importlib.util.spec_from_file_location("dask_curves", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_dask_threads_and_local_cluster(monkeypatch):
    ex = load_example()
    monkeypatch.setenv("TMK_ISA", tmk.isa_active())  # the example sets it for its workers: undone after
    lines = []
    res = ex.run(n=10_000_000, chunk=1_000_000, workers=2, log=lines.append)
    print("\n".join(lines))
    assert set(res) == {"single call", "threads", "LocalCluster (2 processes)"}
    for name, (secs, same) in res.items():
        assert same, f"{name}: not bit for bit the single call"


def test_small_chunks_refused():
    ex = load_example()
    t, k = ex.inputs(1000, tmk.SPECIALIZE_MIN_N - 1)
    with pytest.raises(ValueError, match="SPECIALIZE_MIN_N"):
        ex.curves(t, k, tmk.bezier())
