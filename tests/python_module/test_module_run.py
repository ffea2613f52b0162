"""slung.run: the same runs as `slung run`, in memory or into the same file."""
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import slung
from conftest import KANE, assert_bitwise, cli, datasets


def test_sec5_kane_runs_ok_in_memory():
    run = slung.run("sec5", set=KANE, t_final=5)
    assert run.status == "ok" and run.path is None
    assert run.config["plant"] == "kane" and run.config["t_final_s"] == 5.0
    x = run["plant/payload_position"]
    t = run.time("plant")
    assert x.shape == (len(t), 3) and t[0] == 0.0 and t[-1] == pytest.approx(5.0)
    # sec5 starts the payload at [5, 5, -3] m (NED) and climbs toward the path at z = -10 m.
    np.testing.assert_allclose(x[0], [5.0, 5.0, -3.0], atol=1e-9)
    assert x[-1, 2] < -6.0
    df = run.frame("plant")
    assert df["payload_position_z"].to_numpy().tobytes() == x[:, 2].tobytes()
    assert df.attrs["units"]["payload_position_x"] == "m"
    s = run.summary
    assert s.units["max_tension_N"] == "N" and s["max_tension_N"] > 0.0
    assert sorted(run["summary"]) == sorted(s) and "plant/t" in run and "plant/none" not in run


def test_out_writes_the_file_of_slung_run_bit_for_bit(tmp_path):
    cli("run", "sec5", "--set", "plant=kane", "--set", "payload.mass_kg=1.4", "--t-final", "4",
        "--out", str(tmp_path / "cli.h5"))
    run = slung.run("sec5", set={"plant": "kane", "payload.mass_kg": 1.4}, t_final=4,
                    out=tmp_path / "py.h5")
    assert isinstance(run, slung.Run) and run.status == "ok"
    assert run.path == str(tmp_path / "py.h5")
    assert_bitwise(datasets(tmp_path / "cli.h5"), datasets(tmp_path / "py.h5"))


def test_memory_run_equals_the_cli_file_bit_for_bit(tmp_path):
    cli("run", "sec6-position", "--set", "plant=kane", "--t-final", "3", "--seed", "5",
        "--out", str(tmp_path / "cli.h5"))
    run = slung.run("sec6-position", set=KANE, t_final=3, seed=5)
    expected = datasets(tmp_path / "cli.h5")
    got = {name: run[name] for name in expected}
    assert_bitwise(expected, got)
    assert run.attrs["experiment"] == "sec6-position" and run.attrs["seed"] == 5
    assert run.attrs["plant_formulation"] == "kane"
    with slung.load(tmp_path / "cli.h5") as filed:
        assert run.groups == filed.groups and run.datasets("plant") == filed.datasets("plant")
        assert run.summary.units == filed.summary.units
        for group in ("plant", "controller"):
            mine, theirs = run.frame(group), filed.frame(group)
            assert list(mine.columns) == list(theirs.columns)
            assert mine.to_numpy().tobytes() == theirs.to_numpy().tobytes()
            assert mine.attrs["units"] == theirs.attrs["units"]


def test_hover_and_demo_run_in_memory():
    hover = slung.run("hover-perturbed", set=KANE, t_final=1)
    assert hover.status == "ok" and "plant" in hover.groups
    demo = slung.run("demo", t_final=1)
    assert demo.status == "ok" and demo.groups


def test_bad_config_raises_config_error_with_every_problem():
    with pytest.raises(slung.ConfigError) as e:
        slung.run("sec5", set={"payload.mass_kg": -1.0, "payload.no_such": 2})
    assert len(e.value.problems) >= 1 and "payload.no_such" in str(e.value)


def test_existing_output_and_io_errors(tmp_path):
    out = tmp_path / "r.h5"
    out.write_bytes(b"x")
    with pytest.raises(FileExistsError, match="--force"):
        slung.run("sec5", set=KANE, t_final=1, out=out)
    assert out.read_bytes() == b"x"
    assert slung.run("sec5", set=KANE, t_final=1, out=out, force=True).status == "ok"
    with pytest.raises(OSError, match="does not exist"):
        slung.run("sec5", set=KANE, t_final=1, out=tmp_path / "no" / "dir" / "r.h5")


def test_numerical_failure_returns_a_failed_run(tmp_path):
    run = slung.run("sec5", set={**KANE, "monitors.max_payload_speed_mps": 0.01}, t_final=5)
    assert run.status.startswith("failed: DIVERGED: payload speed"), run.status
    assert run.time("plant")[-1] < 5.0
    filed = slung.run("sec5", set={**KANE, "monitors.max_payload_speed_mps": 0.01}, t_final=5,
                      out=tmp_path / "f.h5")
    assert filed.status == run.status


def test_the_gil_is_released_during_a_run():
    done = []
    worker = threading.Thread(target=lambda: done.append(slung.run("sec5", set=KANE, t_final=5)))
    counted = 0
    worker.start()
    while worker.is_alive():
        counted += 1  # runs only while the run has released the GIL
    worker.join()
    assert done[0].status == "ok"
    assert counted > 10000, counted


CHILD = """
import os, sys, slung
try:
    slung.run("sec5", set={"plant": "kane"}, t_final=30, out=sys.argv[1])
except KeyboardInterrupt:
    print("KeyboardInterrupt", slung.load(sys.argv[1]).status, flush=True)
    os.environ["SLUNG_TEST_HOLD"] = "1:" + sys.argv[2]  # a hold of its own for the second run
    try:
        slung.run("sec5", set={"plant": "kane"}, t_final=30)
    except KeyboardInterrupt:
        print("KeyboardInterrupt in memory", flush=True)
"""


def _hold_then_interrupt(child, hold):
    deadline = time.monotonic() + 120
    while not os.path.exists(hold):
        assert child.poll() is None and time.monotonic() < deadline, child.communicate()
        time.sleep(0.01)
    child.send_signal(signal.SIGINT)
    line = child.stderr.readline()
    while "test hold: stop requested" not in line:
        assert line, "the child ended before it saw the stop"
        line = child.stderr.readline()
    os.remove(hold)


def test_ctrl_c_raises_keyboard_interrupt_and_leaves_interrupted(tmp_path):
    hold = tmp_path / "hold"
    env = {**os.environ, "SLUNG_TEST_HOLD": f"1:{hold}"}
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(tmp_path / "r.h5"), str(hold) + "2"], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _hold_then_interrupt(child, hold)
    _hold_then_interrupt(child, str(hold) + "2")  # the second run, in memory
    out, err = child.communicate(timeout=120)
    assert "KeyboardInterrupt interrupted" in out, (out, err)
    assert "KeyboardInterrupt in memory" in out, (out, err)
    assert child.returncode == 0
