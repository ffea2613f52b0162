"""slung.OuterLoop: a Python outer loop flown by slung.run(controller=...)."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import slung
from conftest import KANE

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python"))
from pd_lift import GAINS, PdLift  # noqa: E402


class Hover(slung.OuterLoop):
    """The hover trim at every sample; keeps what it saw."""

    def __init__(self, yaw=None):
        self.seen, self.yaw = [], yaw

    def update(self, t, m):
        self.seen.append((t, m))
        f = self.model.hover_force_I_N
        return f if self.yaw is None else (f, np.full(self.model.num_quads, self.yaw))


def test_measurement_and_path_report_match_the_logs():
    loop = Hover()
    run = slung.run("sec5", set=KANE, t_final=1.0, controller=loop)
    assert run.status == "ok"
    assert run.config["controller"]["type"].startswith("python-")
    t_c = run.time("controller")
    assert [t for t, _ in loop.seen] == pytest.approx(list(t_c), abs=1e-12) and len(t_c) == 101
    # The command written is what update returned (the hover trim, -(m_j + m_p/3) g).
    m = loop.model
    assert m.num_quads == 3 and m.weights == pytest.approx([1 / 3] * 3)
    expected = -(m.quad_mass_kg + m.payload_mass_kg / 3) * m.gravity_mps2
    assert np.allclose(run["controller/virtual_force"][:, :, 2], expected[None, :], rtol=1e-12)
    # The measurement at t_k is the plant's state logged at t_k; the path
    # report logged under /controller is computed from it (L1: from [0, 3, -10] along +x).
    x_p, t_p = run["plant/payload_position"], run.time("plant")
    for k in (0, 50, 100):
        t, meas = loop.seen[k]
        row = int(np.argmin(abs(t_p - t)))
        assert np.allclose(meas.payload_position, x_p[row], atol=1e-12)
        assert meas.segment_index == 0 and meas.psi_d == 0.0
        assert np.allclose(meas.e_p, [0.0, x_p[row, 1] - 3.0, x_p[row, 2] + 10.0], atol=1e-12)
        assert np.allclose(meas.v_d, [3.0, 0.0, 0.0]) and np.allclose(meas.R_d, np.eye(3))
        assert np.allclose(run["controller/position_error"][k], meas.e_p, atol=1e-12)
        assert meas.payload_rotation.shape == (3, 3) and meas.cable_tip.shape == (3, 2)
        assert meas.quad_quaternion.shape == (3, 4) and meas.delta_perp_hat.shape == (3, 3)
    assert run.summary["max_tension_N"] > 0


def quad_yaw(run):
    """(samples, N) yaw of each quadrotor, rad."""
    q = run["plant/quad_quaternion"]
    w, x, y, z = (q[..., i] for i in range(4))
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def test_yaw_commands_turn_the_quadrotors():
    # A 0.3 rad step: the yaw loop closes most of it in 3 s, monotonically;
    # without a yaw command the quadrotors keep yaw 0.
    yaw = quad_yaw(slung.run("sec5", set=KANE, t_final=3.0, controller=Hover(yaw=0.3)))
    assert np.all(np.diff(yaw[::10], axis=0) > 0) and np.all((yaw[-1] > 0.2) & (yaw[-1] < 0.3))
    assert np.abs(quad_yaw(slung.run("sec5", set=KANE, t_final=3.0, controller=Hover()))).max() < 1e-3


def test_pd_lift_holds_the_payload_near_the_path():
    # The C++ example's figures (examples/custom_controller/README.md): on L1
    # and the arc (10-30 s) |e_p| has mean 0.115 m and max 0.128 m, the offset
    # F/(m_p k_p) of Table 4's constant disturbances.
    assert PdLift().gains == GAINS and GAINS["k_d_per_s"] == 1.6
    run = slung.run("sec5", set=KANE, t_final=30.0, controller=PdLift())
    assert run.status == "ok"
    t = run.time("controller")
    e = np.linalg.norm(run["controller/position_error"], axis=1)
    window = (t >= 10) & (t <= 30)
    assert e[0] > 7.0 and e[window].mean() == pytest.approx(0.115, abs=0.002)
    assert e[window].max() == pytest.approx(0.128, abs=0.002)
    assert run.summary["max_path_error_arc_m"] < 0.15
    with pytest.raises(TypeError, match="k_q.*k_p_per_s2"):
        PdLift(k_q=1.0)


def test_period_s_sets_the_controller_period():
    loop = Hover()
    loop.period_s = 0.02
    run = slung.run("sec5", set=KANE, t_final=1.0, controller=loop)
    assert run.config["controller"]["period_s"] == 0.02 and len(loop.seen) == 51
    assert np.diff(run.time("controller")) == pytest.approx([0.02] * 50)
    with pytest.raises(slung.ConfigError, match="controller.period_s = 0.01.*period_s = 0.02"):
        slung.run("sec5", set={**KANE, "controller.period_s": 0.01}, t_final=1.0, controller=loop)
    with pytest.raises(TypeError, match="slung.OuterLoop"):
        slung.run("sec5", set=KANE, t_final=1.0, controller=object())
    with pytest.raises(slung.ConfigError, match="'hover-perturbed' has no outer loop.*sec5, sec6-attitude"):
        slung.run("hover-perturbed", t_final=1.0, controller=Hover())


class Raises(slung.OuterLoop):
    def update(self, t, m):
        if t >= 0.5:
            raise ZeroDivisionError("no lift left")
        return self.model.hover_force_I_N


def test_an_exception_fails_the_run_keeps_the_file_and_reaches_the_caller(tmp_path):
    out = tmp_path / "raised.h5"
    with pytest.raises(ZeroDivisionError, match="no lift left") as e:
        slung.run("sec5", set=KANE, t_final=2.0, out=out, controller=Raises())
    status = "failed: ZeroDivisionError: no lift left (slung.OuterLoop at t = 0.5 s)"
    assert e.value.slung_run.status == status and slung.load(out).status == status
    assert slung.load(out).time("controller")[-1] == pytest.approx(0.49)
    assert any("raised.h5 is kept" in note for note in e.value.__notes__)
    # The per-run type is gone once the run ends.
    name = e.value.slung_run.config["controller"]["type"]
    with pytest.raises(slung.ConfigError, match=f'"{name}" is not an outer-loop type'):
        slung.config("sec5", set={"controller.type": name})


@pytest.mark.parametrize("result, message", [
    (np.zeros((2, 3)), r"forces of shape \(2, 3\); .*\(3, 3\)"),
    ("up", "forces that are not an array of numbers"),
    ((np.zeros((3, 3)), [0.0]), r"yaw command that is not 3 numbers"),
    ((np.zeros((3, 3)), 0.0, 1.0), "tuple of 3 items"),
])
def test_a_bad_command_is_a_value_error(result, message):
    class Bad(slung.OuterLoop):
        def update(self, t, m):
            return result
    with pytest.raises(ValueError, match=message) as e:
        slung.run("sec5", set=KANE, t_final=0.5, controller=Bad())
    assert e.value.slung_run.status.startswith("failed: ValueError: slung.OuterLoop.update returned")


CHILD = """
import numpy as np, slung
class Hover(slung.OuterLoop):
    def update(self, t, m):
        return self.model.hover_force_I_N
try:
    slung.run("sec5", set={"plant": "kane"}, t_final=100, out=OUT, controller=Hover())
except KeyboardInterrupt:
    print("KeyboardInterrupt", slung.load(OUT).status, flush=True)
"""


def test_ctrl_c_interrupts_a_python_loop(tmp_path):
    hold, out = tmp_path / "hold", tmp_path / "int.h5"
    env = {**os.environ, "SLUNG_TEST_HOLD": f"1:{hold}"}
    child = subprocess.Popen([sys.executable, "-c", f"OUT = {str(out)!r}\n" + CHILD], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not hold.exists():
        assert child.poll() is None and time.monotonic() < deadline, child.communicate()
        time.sleep(0.01)
    child.send_signal(signal.SIGINT)
    hold.unlink()
    out_text, err = child.communicate(timeout=120)
    assert "KeyboardInterrupt interrupted" in out_text, (out_text, err)
