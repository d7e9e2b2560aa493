"""conftest.py -- fixtures of the Python tests: the C library through ctypes, every ISA this machine runs, ISA and specialisation restored after each test.

Run by scripts/test.d/45-python.sh against the module pip installed in a fresh venv, with
TMK_LIBTMK naming the libtmk.so of a separate release build of the same tree."""
import os
import sys
import zlib

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))
import tmk  # noqa: E402
from clib import CLib, find_libtmk  # noqa: E402

AVAILABLE = [name for name in tmk.ISAS if tmk.isa_available(name)]


def pytest_report_header(config):
    return [f"tmk {tmk.__version__} from {tmk.__file__}; ISAs here: {', '.join(AVAILABLE)}; "
            f"active at import: {tmk.isa_active()}; libtmk for the C side: {find_libtmk()}"]


def pytest_generate_tests(metafunc):
    # only the ISAs this machine runs: a parameter that could only skip would test nothing
    if "isa" in metafunc.fixturenames:
        metafunc.parametrize("isa", AVAILABLE)
    if "dtype" in metafunc.fixturenames:
        metafunc.parametrize("dtype", [np.float32, np.float64], ids=["f32", "f64"])


@pytest.fixture(scope="session")
def clib():
    path = find_libtmk()
    if not path:
        pytest.fail("set TMK_LIBTMK to the libtmk.so of a build of this tree (scripts/test.d/45-python.sh does)")
    return CLib(path)


_START_ISA = tmk.isa_active()


@pytest.fixture(autouse=True)
def _restore_switches(request):
    yield
    if _START_ISA in AVAILABLE:
        tmk.isa_select(_START_ISA)
    tmk.specialize(True)


@pytest.fixture
def on_isa(isa, clib):
    """Module and C library both on isa."""
    tmk.isa_select(isa)
    clib.isa_select(isa)
    yield isa
    clib.isa_select(_START_ISA) if _START_ISA in AVAILABLE else None


@pytest.fixture
def rng(request):
    # one stream per test, reproducible: seeded from the test's name
    return np.random.default_rng(zlib.crc32(request.node.nodeid.encode()))
