"""Crafted Slung-like run files for the loader's error tests (pytest)."""
import os
import sys

import h5py
import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))

CONFIG = 'experiment = "sec6-position"\nplant = "kane"\nt_final_s = 2.0\n[payload]\nmass_kg = 0.3\n'
ROWS = 400


def write_run(path, *, config=CONFIG, attrs=None, summary=True):
    """A file laid out as `slung run` writes one: root attributes, /config, time
    series groups (chunked, shuffle + deflate) and a /summary of scalars."""
    t = np.linspace(0.0, 2.0, ROWS)
    with h5py.File(path, "w") as f:
        base = {"slung_version": "0.9.0", "git_sha": "abc123", "git_dirty": np.int64(0),
                "experiment": "sec6-position", "status": "ok"}
        for key, value in {**base, **(attrs or {})}.items():
            f.attrs[key] = value
        if config is not None:
            f["config"] = config
        for group, names in (("plant", ("payload_position", "cable_tension")),
                             ("controller", ("position_error",))):
            g = f.create_group(group)
            g.create_dataset("t", data=t, chunks=(100,), shuffle=True, compression="gzip")
            for k, name in enumerate(names):
                data = np.stack([np.sin(t * (k + j + 1)) for j in range(3)], 1)
                d = g.create_dataset(name, data=data, chunks=(100, 3), shuffle=True,
                                     compression="gzip")
                d.attrs["units"] = "N" if "tension" in name else "m"
                d.attrs["frame"] = "F_I"
        if summary:
            s = f.create_group("summary")
            s["max_path_error_arc_m"] = 0.25
            s["max_path_error_arc_m"].attrs["units"] = "m"
            s["switch_time_arc_s"] = 12.5
    return path


@pytest.fixture
def run_file(tmp_path):
    return str(write_run(tmp_path / "run.h5"))


def object_address(path, name):
    """File offset of the object header of /name."""
    with h5py.File(path, "r") as f:
        return h5py.h5o.get_info(f[name].id).addr


def chunk_offset(path, name):
    """File offset of the first chunk of the dataset /name."""
    with h5py.File(path, "r") as f:
        return f[name].id.get_chunk_info(0).byte_offset


def overwrite(path, offset, data):
    with open(path, "r+b") as f:
        f.seek(offset)
        f.write(data)
