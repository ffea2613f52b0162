"""Helpers for the tests of `import slung` from build/python (the C++ core)."""
import os
import subprocess

import h5py
import numpy as np
import pytest

import slung

SLUNG = os.environ.get("SLUNG_BINARY", "slung")
# Short Kane runs: each test case takes a second or two.
KANE = {"plant": "kane"}


def cli(*args, check=True):
    """Runs the `slung` binary; returns the CompletedProcess (text)."""
    result = subprocess.run([SLUNG, *args], capture_output=True, text=True, timeout=300)
    if check and result.returncode != 0:
        raise AssertionError(f"slung {' '.join(args)} exited {result.returncode}: {result.stderr}")
    return result


def datasets(path):
    """{path: value} of every dataset of an HDF5 file (paths without '/')."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                value = obj[()]
                out[name] = value.decode() if isinstance(value, bytes) else np.asarray(value)
        f.visititems(visit)
    return out


def assert_bitwise(a, b, skip=("summary/wall_time_s",)):
    """Same dataset names, and every value equal bit for bit (NaN included)."""
    assert sorted(a) == sorted(b)
    for name in a:
        if name in skip:
            continue
        x, y = a[name], b[name]
        if isinstance(x, str) or isinstance(y, str):
            assert x == y, name
        else:
            assert x.dtype == y.dtype and x.shape == y.shape, name
            assert x.tobytes() == y.tobytes(), name


@pytest.fixture(autouse=True)
def _has_core():
    assert hasattr(slung, "run"), f"slung from {slung.__file__} has no C++ core (PYTHONPATH=build/python)"
