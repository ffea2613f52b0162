"""slung.rollout: many in-memory runs on C++ threads, each equal to slung.run."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import slung

KEEP = ["plant/t", "plant/payload_position", "plant/cable_tension", "summary/max_tension_N"]
CONFIGS = [{"plant": "kane", "t_final_s": 3.0, "payload.mass_kg": m} for m in (1.2, 1.3, 1.45)]


def test_each_run_equals_slung_run_bit_for_bit():
    r = slung.rollout("sec5", CONFIGS, threads=2, keep=KEEP)
    assert r.status == ["ok"] * 3 and len(r) == 3
    for i, c in enumerate(CONFIGS):
        single = slung.run("sec5", set=c)
        for path in KEEP:
            expected = single[path]
            got = r[path][i]
            assert got.shape == np.shape(expected), path
            assert np.asarray(got).tobytes() == np.asarray(expected, dtype=float).tobytes(), path
        assert r.rows["plant/payload_position"][i] == len(single.time("plant"))
    # Heavier payloads pull harder on the cables.
    assert r["summary/max_tension_N"][0] < r["summary/max_tension_N"][2]
    # Each run logged the kept datasets only (log.keep), besides /config, /diag and /summary.
    assert [d for d in r.logged if d.split("/")[0] not in ("config", "diag", "summary")] == \
        ["plant/cable_tension", "plant/payload_position", "plant/t"]


@pytest.mark.parametrize("keep", [
    ["controller/t", "summary/max_path_error_arc_m"],   # a group's time alone keeps the group
    ["config", "estimator/delta_T_hat"],                # /config kept: every dataset is logged
])
def test_the_log_selection_keeps_each_run_equal_to_slung_run(keep):
    r = slung.rollout("sec5", CONFIGS[:1], threads=1, keep=keep)
    single = slung.run("sec5", set=CONFIGS[0])
    for path in keep:
        got, expected = r[path][0], single[path]
        assert (got == expected if isinstance(got, str) else np.asarray(got).tobytes() ==
                np.asarray(expected, dtype=float).tobytes()), path
    logged_everything = "config" in keep
    assert ("plant/payload_position" in r.logged) == logged_everything
    assert "controller/position_error" in r.logged or logged_everything is False


def test_simbody_runs_in_threads_equal_slung_run():
    # Simbody's plant in two threads at once: no shared state between runs.
    configs = [{"t_final_s": 1.0, "payload.mass_kg": m} for m in (1.2, 1.4)]
    keep = ["plant/payload_position", "plant/cable_tension"]
    r = slung.rollout("sec5", configs, threads=2, keep=keep)
    assert r.status == ["ok", "ok"]
    for i, c in enumerate(configs):
        single = slung.run("sec5", set=c)
        assert single.config["plant"] == "simbody"
        for path in keep:
            assert r[path][i].tobytes() == single[path].tobytes(), path


def test_shorter_and_failed_runs_are_nan_padded():
    configs = [{"plant": "kane", "t_final_s": 2.0},
               {"plant": "kane", "t_final_s": 1.0},
               {"plant": "kane", "t_final_s": 2.0, "monitors.max_payload_speed_mps": 0.01}]
    r = slung.rollout("sec5", configs, threads=2, keep=["plant/t", "plant/payload_position"])
    assert r.status[:2] == ["ok", "ok"] and r.status[2].startswith("failed: DIVERGED: payload speed")
    x = r["plant/payload_position"]
    n = r.rows["plant/payload_position"]
    assert x.shape == (3, n[0], 3) and n[1] < n[0] and n[2] < n[0]
    for i in range(3):
        assert np.all(np.isfinite(x[i, : n[i]])) and np.all(np.isnan(x[i, n[i]:]))
    assert r["plant/t"][1, n[1] - 1] == pytest.approx(1.0)


def test_pool_is_reused_and_thread_counts_agree():
    one = slung.rollout("sec5", CONFIGS[:2], threads=1, keep=KEEP)
    two = slung.rollout("sec5", CONFIGS[:2], threads=2, keep=KEEP)
    again = slung.rollout("sec5", CONFIGS[:2], threads=2, keep=KEEP)
    for path in KEEP:
        assert one[path].tobytes() == two[path].tobytes() == again[path].tobytes()


def test_errors_name_the_run_and_the_dataset():
    with pytest.raises(slung.ConfigError, match="run 1 of the rollout") as e:
        slung.rollout("sec5", [{"plant": "kane"}, {"payload.mass_kg": -1.0}])
    assert e.value.problems
    with pytest.raises(KeyError, match="plant/nothing.*plant/payload_position"):
        slung.rollout("sec5", [{"plant": "kane", "t_final_s": 0.5}], keep=["plant/nothing"])
    with pytest.raises(ValueError, match="threads"):
        slung.rollout("sec5", [{"plant": "kane"}], threads=0)
    assert len(slung.rollout("sec5", [], keep=KEEP)) == 0


ROLLOUT_CHILD = """
import slung
configs = [{"plant": "kane", "t_final_s": 100.0, "payload.mass_kg": m} for m in (1.2, 1.3, 1.4)]
try:
    slung.rollout("sec5", configs, threads=2)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    r = slung.rollout("sec5", [{"plant": "kane", "t_final_s": 0.5}], threads=2)
    print("pool still works:", r.status, flush=True)
"""


def test_ctrl_c_stops_every_run_and_raises_keyboard_interrupt(tmp_path):
    # One run holds at t = 1 s (SLUNG_TEST_HOLD), so the signal arrives while
    # the rollout is under way; the others are 100 s runs, far from their end.
    hold = tmp_path / "hold"
    env = {**os.environ, "SLUNG_TEST_HOLD": f"1:{hold}"}
    child = subprocess.Popen([sys.executable, "-c", ROLLOUT_CHILD], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not hold.exists():
        assert child.poll() is None and time.monotonic() < deadline, child.communicate()
        time.sleep(0.01)
    child.send_signal(signal.SIGINT)
    # Release the hold; a parallel run that reaches t = 1 s before the first
    # hold has written hold.released holds as well, and is released the same way.
    while child.poll() is None:
        assert time.monotonic() < deadline, "the rollout did not stop"
        if hold.exists():
            hold.unlink()
        time.sleep(0.01)
    out, err = child.communicate(timeout=120)
    assert "KeyboardInterrupt" in out and "pool still works: ['ok']" in out, (out, err)
