"""slung.load on crafted and damaged run files: NotASlungFile naming the path
and the reason, KeyError only for what does not exist, never a raw h5py, tomllib
or numpy error and never a hang (pytest; see conftest.py for the files)."""
import os
import random
import re
import subprocess

import h5py
import numpy as np
import pytest

import slung
from conftest import ROWS, chunk_offset, object_address, overwrite, write_run


def refused(path, pattern):
    with pytest.raises(slung.NotASlungFile) as e:
        slung.load(path)
    assert str(path) in str(e.value)
    assert re.search(pattern, str(e.value)), str(e.value)
    return str(e.value)


def test_crafted_file_reads_like_a_run(run_file):
    # The crafted layout is one the loader accepts: every refusal below is the damage.
    with slung.load(run_file) as run:
        assert run.status == "ok" and run.config["payload"]["mass_kg"] == 0.3
        assert run["plant/payload_position"].shape == (ROWS, 3)
        assert len(run.frame("plant")) == ROWS
        assert run.summary["max_path_error_arc_m"] == 0.25
        assert run.summary.units["max_path_error_arc_m"] == "m"
        assert run["summary"] == run.metrics("summary")
        assert "plant/t" in run and "plant/nothing" not in run


@pytest.mark.parametrize("content", [b"", b"not hdf5 at all\n", b"\x89HDF\r\n\x1a\n" + b"\0" * 8])
def test_not_hdf5(tmp_path, content):
    path = tmp_path / "x.h5"
    path.write_bytes(content)
    refused(path, r"is not a Slung run file: it cannot be opened as HDF5")


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.9])
def test_truncated_file(run_file, fraction):
    size = os.path.getsize(run_file)
    os.truncate(run_file, int(size * fraction))
    refused(run_file, r"cannot be opened as HDF5 \(.*truncated")


def test_damaged_dataset_header_is_named(run_file):
    overwrite(run_file, object_address(run_file, "plant/payload_position"), b"\xff" * 32)
    with slung.load(run_file) as run:
        with pytest.raises(slung.NotASlungFile, match=r"damaged.*/plant/payload_position cannot "
                                                      r"be read \(KeyError: .*object header"):
            run["plant/payload_position"]
        with pytest.raises(slung.NotASlungFile, match=r"/plant/payload_position"):
            "plant/payload_position" in run
        with pytest.raises(slung.NotASlungFile, match=r"run.h5' is damaged"):
            run.frame("plant")
        with pytest.raises(slung.NotASlungFile, match=r"/plant/payload_position cannot be read"):
            run.groups
        with pytest.raises(slung.NotASlungFile, match=r"/plant/payload_position"):
            run["plant/cable_tension"]  # its group's complete rows cannot be counted
        assert run["controller/position_error"].shape == (ROWS, 3)  # other groups still read
        with pytest.raises(KeyError, match=r"has no dataset /plant/nothing"):
            run["plant/nothing"]
        with pytest.raises(KeyError, match=r"has no dataset /nothing/at/all"):
            run["nothing/at/all"]


def test_damaged_data_chunk_is_named(run_file):
    overwrite(run_file, chunk_offset(run_file, "controller/position_error"), b"\x00\xff" * 64)
    with slung.load(run_file) as run:
        with pytest.raises(slung.NotASlungFile, match=r"dataset /controller/position_error "
                                                      r"cannot be read \(OSError"):
            run["controller/position_error"]
        assert run.time("controller").shape == (ROWS,)


def test_damaged_metric_is_named(run_file):
    overwrite(run_file, object_address(run_file, "summary/switch_time_arc_s"), b"\xff" * 32)
    with slung.load(run_file) as run:
        with pytest.raises(slung.NotASlungFile, match=r"/summary/switch_time_arc_s cannot be read"):
            run.summary


def test_damaged_root_is_refused_at_load(run_file):
    overwrite(run_file, object_address(run_file, "/"), b"\xff" * 32)
    refused(run_file, r"cannot be opened as HDF5|cannot be read")


def exercise(run):
    """Every public reader of a Run."""
    run.status, run.attrs, run.config, run.config_text
    for group in run.groups:
        run.time(group)
        run.frame(group)
        for name in run.datasets(group):
            run[f"{group}/{name}"]
            run.units(f"{group}/{name}")
    run.summary, run["summary"]


@pytest.mark.parametrize("seed", range(4))
def test_bytes_overwritten_in_the_middle(tmp_path, seed):
    # Every damage of a block anywhere in the file either leaves it readable or
    # is reported as NotASlungFile (or a missing object as KeyError).
    clean = str(write_run(tmp_path / "clean.h5"))
    data = open(clean, "rb").read()
    rng = random.Random(seed)
    outcomes = set()
    for trial in range(40):
        damaged = bytearray(data)
        offset = rng.randrange(len(data) // 8, len(data) - 64)
        damaged[offset:offset + 48] = bytes(rng.randrange(256) for _ in range(48))
        path = tmp_path / f"damaged{trial}.h5"
        path.write_bytes(bytes(damaged))
        try:
            with slung.load(path) as run:
                exercise(run)
            outcomes.add("read")
        except slung.NotASlungFile as e:
            assert str(path) in str(e)
            outcomes.add("refused")
        except KeyError as e:
            assert str(path) in str(e)
            outcomes.add("missing")
    assert "refused" in outcomes


def test_real_run_damaged_in_the_middle(tmp_path):
    binary = os.environ.get("SLUNG_BINARY")
    if not binary:
        pytest.skip("SLUNG_BINARY is not set (ctest sets it)")
    path = tmp_path / "run.h5"
    subprocess.run([binary, "run", "sec6-position", "--set", "plant=kane", "--t-final", "2",
                    "--out", str(path)], check=True, capture_output=True)
    with slung.load(path) as run:
        exercise(run)
        assert run.status == "ok"
    overwrite(path, object_address(path, "plant/payload_position"), b"\xff" * 32)
    with slung.load(path) as run:
        with pytest.raises(slung.NotASlungFile, match=r"/plant/payload_position cannot be read"):
            run["plant/payload_position"]


@pytest.mark.parametrize("config, reason", [
    (np.float64(3.0), r"/config is 3.0, not TOML text"),
    (np.arange(4), r"/config is array\(\[0, 1, 2, 3\]\), not TOML text"),
    (np.void(b"\xff\xfe\x00"), r"/config is .*, not TOML text"),
    ("plant = \n", r"/config is not valid TOML \(Invalid value"),
    ("[a]\n[a]\n", r"/config is not valid TOML"),
])
def test_config_not_toml_text(tmp_path, config, reason):
    refused(write_run(tmp_path / "run.h5", config=config), reason)


def test_config_not_utf8(tmp_path):
    path = write_run(tmp_path / "run.h5", config=None)
    with h5py.File(path, "a") as f:
        f["config"] = np.bytes_(b"a = '\xff'\n")
    refused(path, r"dataset /config cannot be read \(UnicodeDecodeError")


def test_config_group_or_absent(tmp_path):
    path = write_run(tmp_path / "run.h5", config=None)
    refused(path, r"no /config dataset")
    with h5py.File(path, "a") as f:
        f.create_group("config")
    refused(path, r"no /config dataset")


@pytest.mark.parametrize("name, value", [
    ("slung_version", np.int64(3)), ("slung_version", np.arange(3.0)),
    ("status", np.float64(1.0)), ("experiment", np.array([b"a", b"b"])),
])
def test_text_attribute_of_the_wrong_type(tmp_path, name, value):
    refused(write_run(tmp_path / "run.h5", attrs={name: value}),
            rf"its {name} attribute is .*, not text")


def test_attribute_not_utf8(tmp_path):
    refused(write_run(tmp_path / "run.h5", attrs={"experiment": np.bytes_(b"\xff\xfe")}),
            r"the root attributes cannot be read \(UnicodeDecodeError")


def test_directory_fifo_and_missing_path(tmp_path):
    refused(tmp_path, r"it is a directory, not a regular file")
    fifo = tmp_path / "run.h5"
    os.mkfifo(fifo)  # opening it would block until a writer came: refused before that
    refused(fifo, r"it is a FIFO, not a regular file")
    link = tmp_path / "link.h5"
    link.symlink_to(fifo)
    refused(link, r"it is a FIFO")
    with pytest.raises(FileNotFoundError, match=r"nothing.h5' does not exist"):
        slung.load(tmp_path / "nothing.h5")


def test_summary_and_metrics_of_crafted_groups(tmp_path):
    path = write_run(tmp_path / "run.h5", summary=False)
    with slung.load(path) as run:
        with pytest.raises(KeyError, match=r"has no /summary \(written when"):
            run.summary
        with pytest.raises(KeyError, match=r"has no group /nothing"):
            run.metrics("nothing")
    with h5py.File(path, "a") as f:
        f["summary"] = 1.0
        f["extra/pair"] = np.void(b"\x01\x02")
    with slung.load(path) as run:
        with pytest.raises(slung.NotASlungFile, match=r"/summary is not a group"):
            run.summary
        with pytest.raises(slung.NotASlungFile, match=r"dataset /extra/pair cannot be read"):
            run["extra"]


def test_crafted_time_axes_and_units(tmp_path):
    path = write_run(tmp_path / "run.h5")
    with h5py.File(path, "a") as f:
        f["wide/t"] = np.ones((5, 2))
        f["text/t"] = "not a time axis"
        f["plant/cable_tension"].attrs["units"] = np.bytes_(b"\xff")
    with slung.load(path) as run:
        with pytest.raises(slung.NotASlungFile, match=r"/wide/t is float64 \(5, 2\); a time axis"):
            run.frame("wide")
        with pytest.raises(slung.NotASlungFile, match=r"/text/t is text; a time axis"):
            run.time("text")
        with pytest.raises(slung.NotASlungFile, match=r"the units of /plant/cable_tension"):
            run.units("plant/cable_tension")
        with pytest.raises(slung.NotASlungFile, match=r"attributes of /plant/cable_tension"):
            run.frame("plant")
        with pytest.raises(KeyError, match=r"has no dataset /plant/nothing"):
            run.units("plant/nothing")


def test_declared_size_beyond_the_stored_bytes(tmp_path):
    # 400 GB declared in a file of a few KiB: refused before numpy allocates it.
    path = write_run(tmp_path / "run.h5")
    with h5py.File(path, "a") as f:
        f.create_dataset("plant/huge", shape=(2**34, 3), chunks=(1024, 3), dtype="f8")
        f.create_dataset("estimator/t", shape=(2**36,), dtype="f8")  # contiguous, unallocated
    assert os.path.getsize(path) < 1 << 20
    config = write_run(tmp_path / "config.h5", config=None)
    with h5py.File(config, "a") as f:
        f.create_dataset("config", shape=(2**36,), dtype="u1")
    refused(config, r"dataset /config declares \(68719476736,\) uint8")
    with slung.load(path) as run:
        with pytest.raises(slung.NotASlungFile, match=r"dataset /plant/huge declares "
                                                      r"\(17179869184, 3\) float64 .* but stores 0 bytes"):
            run["plant/huge"]
        with pytest.raises(slung.NotASlungFile, match=r"dataset /estimator/t declares"):
            run.time("estimator")
        assert run["plant/payload_position"].shape == (ROWS, 3)  # rows() reads only shapes


def test_soft_and_external_links_are_refused(tmp_path):
    # An external link could open any file, a FIFO included (which would block).
    path = write_run(tmp_path / "run.h5")
    os.mkfifo(tmp_path / "fifo")
    with h5py.File(path, "a") as f:
        f["plant/alias"] = h5py.SoftLink("/plant/t")
        f["elsewhere"] = h5py.ExternalLink(str(tmp_path / "fifo"), "/")
    with slung.load(path) as run:
        with pytest.raises(slung.NotASlungFile, match=r"/plant/alias is a soft or external link"):
            run.frame("plant")
        with pytest.raises(slung.NotASlungFile, match=r"/elsewhere is a soft or external link"):
            run["elsewhere/t"]
        with pytest.raises(slung.NotASlungFile, match=r"is a soft or external link"):
            run.groups
        assert run["controller/position_error"].shape == (ROWS, 3)


@pytest.mark.parametrize("size", [2**40, 0])
def test_damaged_global_heap_is_refused_before_hdf5_reads_it(run_file, size):
    # libhdf5 1.10 copies a heap object of any size it reads (a segmentation
    # fault), and loops forever on an empty free-space object: refused first.
    data = open(run_file, "rb").read()
    heap = data.find(b"GCOL\x01\0\0\0")
    assert heap > 0
    first = heap + 16  # the first object's header: index, references, reserved, size
    overwrite(run_file, first, (b"\x01\0" if size else b"\0\0") + b"\x01\0\0\0\0\0"
              + size.to_bytes(8, "little"))
    refused(run_file, rf"is damaged: the global heap collection at byte {heap} has an object "
                      rf"\(index {1 if size else 0}\) of {size} bytes that does not fit in it")


def test_global_heap_larger_than_the_file(run_file):
    heap = open(run_file, "rb").read().find(b"GCOL\x01\0\0\0")
    overwrite(run_file, heap + 8, (2**40).to_bytes(8, "little"))  # the collection's size
    refused(run_file, rf"the global heap collection at byte {heap} extends past the end")


def test_group_with_no_rows_gives_an_empty_frame(tmp_path):
    # As Slung's /diag/* event groups are in a run where nothing happened.
    path = write_run(tmp_path / "run.h5")
    with h5py.File(path, "a") as f:
        f.create_dataset("diag/negative_tension/t", shape=(0,), maxshape=(None,), dtype="f8")
        f.create_dataset("diag/negative_tension/value", shape=(0, 3), maxshape=(None, 3), dtype="f8")
    with slung.load(path) as run:
        df = run.frame("diag/negative_tension")
        assert df.shape == (0, 3) and list(df.columns) == ["value_x", "value_y", "value_z"]


def test_group_linked_into_itself_is_walked_once(tmp_path):
    path = write_run(tmp_path / "run.h5")
    with h5py.File(path, "a") as f:
        f["plant/again"] = f["plant"]  # a second hard link: a cycle
    with slung.load(path) as run:
        assert run.groups == ["controller", "plant"]
