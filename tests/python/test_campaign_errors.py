"""slung.load_campaign and summary.slung on crafted campaign directories, and
the plot scripts on bad input: NotASlungFile, KeyError or FileNotFoundError
naming the path and the reason, never a raw pandas error or a traceback."""
import os
import subprocess
import sys

import h5py
import numpy as np
import pytest

import slung
from conftest import object_address, overwrite, write_run

HEADER = "run,status,message,seed,max_tension_N,wall_time_s\n"
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def campaign(tmp_path, csv=HEADER + "0,ok,,11,3.5,0.1\n1,missing,,12,,\n2,ok,,13,3.6,0.1\n"):
    directory = tmp_path / "campaign"
    (directory / "runs").mkdir(parents=True)
    (directory / "summary.csv").write_text(csv)
    (directory / "spec.toml").write_text('experiment = "sec6-position"\nruns = 3\n')
    write_run(directory / "runs" / "00000.h5")
    write_run(directory / "runs" / "00002.h5")
    return directory


def refused(directory, pattern):
    with pytest.raises(slung.NotASlungFile, match=pattern) as e:
        slung.load_campaign(directory)
    assert str(directory) in str(e.value)


def test_crafted_campaign_reads(tmp_path):
    df = slung.load_campaign(campaign(tmp_path))
    assert list(df["run"]) == [0, 1, 2] and str(df["run"].dtype) == "int64"
    with df.slung.run(2) as run:
        assert run.summary["max_path_error_arc_m"] == 0.25
    assert df.slung.path(0).endswith(os.path.join("runs", "00000.h5"))


@pytest.mark.parametrize("csv, pattern", [
    ("", r"summary.csv' is not a campaign summary: it has no header line"),
    ("status,seed\nok,1\n", r"it has no 'run' column; its columns: status, seed"),
    ("run,seed\n0,1\n", r"it has no 'status' column"),
    (HEADER + "0,ok,,11,3.5,0.1\nabc,ok,,12,3.5,0.1\n", r"line 3 has run 'abc'; a run is a whole"),
    (HEADER + "0,ok,,11,3.5,0.1\n1.5,ok,,12,3.5,0.1\n", r"line 3 has run 1.5"),
    (HEADER + "-1,ok,,11,3.5,0.1\n", r"line 2 has run -1"),
    (HEADER + ",ok,,11,3.5,0.1\n", r"line 2 has run nan"),
    (HEADER + "1e300,ok,,11,3.5,0.1\n", r"line 2 has run 1e\+300"),
    (HEADER + "0,ok,,11,3.5,0.1\n0,ok,,12,3.5,0.1\n", r"run 0 appears twice \(line 3"),
    (HEADER + "0,ok,,11,3.5,0.1,7\n", r"line 2 has 7 fields; its header has 6"),
    (HEADER + "0,ok,,11,3.5,0.1\n1,ok,,11\n", r"line 3 has 4 fields; its header has 6"),
    (HEADER + '0,ok,"two\nlines",11,3.5,0.1\n1,ok\n', r"line 4 has 2 fields"),
])
def test_malformed_summary(tmp_path, csv, pattern):
    refused(campaign(tmp_path, csv), pattern)


def test_summary_not_text(tmp_path):
    directory = campaign(tmp_path)
    (directory / "summary.csv").write_bytes(b"run,status\n0,\xff\xfe\n")
    refused(directory, r"cannot be read as CSV \(UnicodeDecodeError")
    (directory / "summary.csv").write_bytes(b"\xff\xfe" + "run,status\n".encode("utf-16-le"))
    refused(directory, r"cannot be read as CSV \(UnicodeDecodeError")


def test_summary_special_files_and_missing(tmp_path):
    directory = campaign(tmp_path)
    (directory / "summary.csv").unlink()
    with pytest.raises(FileNotFoundError, match=r"is not a campaign directory: .*summary.csv' "
                                                r"does not exist"):
        slung.load_campaign(directory)
    os.mkfifo(directory / "summary.csv")  # opening it would block: refused before that
    refused(directory, r"summary.csv' is not a campaign summary: it is a FIFO")
    (directory / "summary.csv").unlink()
    (directory / "summary.csv").mkdir()
    refused(directory, r"it is a directory, not a regular file")
    with pytest.raises(FileNotFoundError, match=r"nowhere' does not exist"):
        slung.load_campaign(tmp_path / "nowhere")
    refused(directory / "spec.toml", r"spec.toml' is not a campaign directory: it is a regular file")


def test_spec_not_text_or_special(tmp_path):
    directory = campaign(tmp_path)
    (directory / "spec.toml").write_bytes(b"experiment = '\xff'\n")
    refused(directory, r"spec.toml' is not a campaign spec: it cannot be read as text")
    (directory / "spec.toml").unlink()
    os.mkfifo(directory / "spec.toml")
    refused(directory, r"spec.toml' is not a campaign spec: it is a FIFO")


@pytest.mark.parametrize("number", [99, -1, "0", 0.5, None, float("nan")])
def test_run_that_is_not_a_row(tmp_path, number):
    df = slung.load_campaign(campaign(tmp_path))
    with pytest.raises(KeyError, match=r"has no run .* in this summary \(its runs: 0 to 2, 3 rows"):
        df.slung.run(number)
    with pytest.raises(KeyError, match=r"has no run"):
        df.slung.path(number)


def test_filtered_frame_has_only_its_rows(tmp_path):
    df = slung.load_campaign(campaign(tmp_path))
    ok = df[df["status"] == "ok"]
    ok.slung.run(2).close()
    with pytest.raises(KeyError, match=r"has no run 1"):
        ok.slung.run(1)


def test_row_without_a_file_or_with_a_bad_one(tmp_path):
    directory = campaign(tmp_path)
    df = slung.load_campaign(directory)
    with pytest.raises(FileNotFoundError, match=r"run 1 of campaign .* has no file: .*00001.h5' "
                                                r"does not exist \(status in summary.csv: missing\)"):
        df.slung.run(1)
    with pytest.raises(FileNotFoundError, match=r"run 1 of campaign"):
        list(df.slung.runs())
    os.mkfifo(directory / "runs" / "00001.h5")
    with pytest.raises(slung.NotASlungFile, match=r"00001.h5' is not a Slung run file: it is a FIFO"):
        df.slung.run(1)
    path = str(directory / "runs" / "00002.h5")
    overwrite(path, object_address(path, "summary/max_path_error_arc_m"), b"\xff" * 32)
    with df.slung.run(2) as run:
        with pytest.raises(slung.NotASlungFile, match=r"00002.h5' is damaged.*/summary/max_path"):
            run.summary


def script(name, *args):
    return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", name), *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def assert_clean_refusal(result, *fragments):
    assert result.returncode not in (0, 1), result.stderr  # 1: an uncaught exception
    assert "Traceback" not in result.stderr, result.stderr
    for fragment in fragments:
        assert str(fragment) in result.stderr, result.stderr


@pytest.mark.parametrize("name", ["plot_sec5.py", "plot_sec6.py"])
def test_plot_scripts_refuse_bad_runs(tmp_path, name):
    bad = tmp_path / "bad.h5"
    bad.write_text("not hdf5\n")
    args = (bad, tmp_path / "out") if name == "plot_sec5.py" else (tmp_path / "out", bad)
    assert_clean_refusal(script(name, *args), bad, "cannot be opened as HDF5")
    other = write_run(tmp_path / "other.h5", attrs={"experiment": "hover"})
    args = (other, tmp_path / "out") if name == "plot_sec5.py" else (tmp_path / "out", other)
    assert_clean_refusal(script(name, *args), other, "is a 'hover' run")


def test_plot_ablation_refuses_bad_runs(tmp_path):
    (tmp_path / "variants.txt").write_text("ideal|none\n")
    write_run(tmp_path / "ideal.sec6-attitude.h5")
    (tmp_path / "ideal.sec6-position.h5").write_text("not hdf5\n")
    assert_clean_refusal(script("plot_ablation.py", tmp_path, tmp_path / "f.png"),
                         "ideal.sec6-position.h5", "cannot be opened as HDF5")


def test_plot_campaign_refuses_bad_summary(tmp_path):
    directory = campaign(tmp_path)
    assert_clean_refusal(script("plot_campaign.py", directory), "summary.h5' does not exist")
    (directory / "summary.h5").write_text("not hdf5\n")
    assert_clean_refusal(script("plot_campaign.py", directory), "summary.h5", "HDF5")


def test_plot_campaign_without_metrics(tmp_path):
    # A hover campaign's summary.h5 has no metric columns: nothing to draw, no crash.
    directory = campaign(tmp_path)
    with h5py.File(directory / "summary.h5", "w") as f:
        f.attrs["runs"] = np.int64(2)
        f["status"], f["message"], f["seed"] = "ok\nok\n", "\n\n", np.array([1.0, 2.0])
    result = script("plot_campaign.py", directory, "--out", tmp_path / "figures")
    assert result.returncode == 0, result.stderr
    assert "no metrics: histograms.png not drawn" in result.stdout
    (directory / "summary.h5").unlink()
    with h5py.File(directory / "summary.h5", "w") as f:
        f.attrs["runs"] = np.int64(3)
        f["status"], f["message"] = "ok\nok\n", "\n\n"
    assert_clean_refusal(script("plot_campaign.py", directory), "no text columns 'status'")
