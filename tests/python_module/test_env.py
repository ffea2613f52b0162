"""slung.env.SlungEnv: the Gymnasium API on the closed loop, and its agreement with slung.run."""
import numpy as np
import pytest

import slung
import slung.env
from conftest import KANE, assert_bitwise, datasets

SHORT = {**KANE, "t_final_s": 0.5}


def episode(env, policy, seed=None):
    """Runs one episode; returns the observations, rewards and the last step."""
    obs, info = env.reset(seed=seed)
    observations, rewards = [obs], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        observations.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            return np.array(observations), np.array(rewards), (terminated, truncated, info)


def test_spaces_reset_and_step_follow_the_gymnasium_api():
    env = slung.env.SlungEnv("sec5", set=SHORT)
    n = 3
    assert env.action_space.shape == (3 * n,) and env.action_space.dtype == np.float64
    assert env.observation_space.shape == (34 + 4 * n,) and env.observation_space.dtype == np.float64
    # Residual actions are bounded by half the hover share (m_j + m_p/N) g of a quad.
    assert np.all(env.action_space.high > 0) and np.all(env.action_space.low == -env.action_space.high)
    assert env.period_s == 0.01
    obs, info = env.reset()
    assert obs.shape == env.observation_space.shape and obs.dtype == np.float64
    # sec5 starts the payload at rest at [5, 5, -3] m (NED), rolled 10 deg about x.
    np.testing.assert_allclose(obs[:6], [5.0, 5.0, -3.0, 0.0, 0.0, 0.0], atol=1e-12)
    c, s = np.cos(np.radians(10.0)), np.sin(np.radians(10.0))
    np.testing.assert_allclose(obs[6:15], [1, 0, 0, 0, c, -s, 0, s, c], atol=1e-12)
    assert info["status"] == "ok" and info["time_s"] == 0.0 and info["paper_command"].shape == (3 * n,)
    # e_p = x_p - (the path point): the reference position plus e_p is the payload position.
    m = 18 + 4 * n
    np.testing.assert_allclose(obs[m:m + 3] + obs[m + 7:m + 10], obs[:3], atol=1e-12)
    out = env.step(np.zeros(3 * n))
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert isinstance(reward, float) and reward < 0.0 and not terminated and not truncated
    assert info["time_s"] == pytest.approx(0.01, abs=1e-15)
    terms = info["reward_terms"]
    assert sorted(terms) == sorted(slung.env.REWARD_TERMS)
    assert reward == pytest.approx(-(terms["position"] + 0.1 * terms["velocity"] + 0.1 * terms["attitude"]
                                     + terms["slack"]), rel=1e-12)
    np.testing.assert_allclose(terms["position"], np.sum(obs[m + 7:m + 10] ** 2), rtol=1e-12)
    with pytest.raises(ValueError, match="9"):
        env.step(np.zeros(4))


def test_residual_zero_episode_equals_slung_run_bit_for_bit(tmp_path):
    set = {**KANE, "t_final_s": 1.0, "payload.mass_kg": 1.4}
    env = slung.env.SlungEnv("sec5", set=set, out=tmp_path / "env.h5")
    obs, rewards, (terminated, truncated, info) = episode(env, lambda o, i: np.zeros(9))
    assert truncated and not terminated and info["status"] == "ok" and len(rewards) == 100
    assert info["time_s"] == 1.0
    env.close()
    slung.run("sec5", set=set, out=tmp_path / "run.h5")
    mine, theirs = datasets(tmp_path / "env.h5"), datasets(tmp_path / "run.h5")
    # The env's loop also logs the paper's command (here the applied one).
    paper = mine.pop("controller/paper_virtual_force")
    assert paper.tobytes() == theirs["controller/virtual_force"].tobytes()
    assert_bitwise(mine, theirs)
    with slung.load(tmp_path / "env.h5") as run:
        assert run.status == "ok" and run.summary["max_tension_N"] > 0.0
    # The observations are the payload states the run logged at the controller's samples.
    run = slung.run("sec5", set=set)
    x = run["plant/payload_position"][:: int(round(0.01 / run.config["log_period_s"]))]
    np.testing.assert_array_equal(obs[:, :3], x[: len(obs)])


def test_direct_mode_with_the_paper_command_equals_slung_run():
    env = slung.env.SlungEnv("sec5", set=SHORT, mode="direct")
    given = []

    def paper(obs, info):
        # The command applied over the last period is the one given then.
        if given:
            assert info["applied_command"].tobytes() == given[-1].tobytes()
        given.append(info["paper_command"])
        return info["paper_command"]
    obs, _, (_, truncated, info) = episode(env, paper)
    assert truncated and info["status"] == "ok" and len(given) == 50
    run = slung.run("sec5", set=SHORT)
    x = run["plant/payload_position"][:: int(round(0.01 / run.config["log_period_s"]))]
    np.testing.assert_array_equal(obs[:, :3], x[: len(obs)])  # bit for bit (1e-9 m asked)


def test_a_diverged_episode_terminates_with_its_status():
    env = slung.env.SlungEnv("sec5", set={**SHORT, "monitors.max_payload_speed_mps": 0.01})
    obs, rewards, (terminated, truncated, info) = episode(env, lambda o, i: np.zeros(9))
    assert terminated and not truncated
    assert info["status"].startswith("failed: DIVERGED: payload speed"), info["status"]
    assert info["time_s"] < 0.5
    with pytest.raises(RuntimeError, match="ended"):
        env.step(np.zeros(9))
    obs, info = env.reset()
    assert info["status"] == "ok"


def test_seeded_resets_draw_the_vary_entries_with_the_campaign_sampler():
    vary = [{"key": "payload.mass_kg", "uniform": [1.0, 2.0]}]
    env = slung.env.SlungEnv("sec5", set={**KANE, "t_final_s": 0.05}, vary=vary)
    masses = {}
    for seed in (1, 2, 1):
        env.reset(seed=seed)
        config = env.episode_config
        assert 1.0 <= config["payload"]["mass_kg"] <= 2.0
        masses.setdefault(seed, []).append((config["payload"]["mass_kg"], config["seed"]))
    assert masses[1][0] == masses[1][1] and masses[1][0] != masses[2][0]
    # The next unseeded reset draws the sampler's next run.
    env.reset()
    assert env.episode_config["payload"]["mass_kg"] != masses[1][0][0]
    with pytest.raises(slung.ConfigError, match="vary"):
        slung.env.SlungEnv("sec5", set=KANE, vary=[{"key": "payload.mass_kg", "uniform": [2.0, 1.0]}])


def test_bad_options_are_refused_with_the_fix():
    with pytest.raises(ValueError, match="residual"):
        slung.env.SlungEnv("sec5", set=KANE, mode="both")
    with pytest.raises(ValueError, match="closed-loop"):
        slung.env.SlungEnv("hover-perturbed", set=KANE)
    with pytest.raises(ValueError, match="not a reward term"):
        slung.env.SlungEnv("sec5", set=KANE, reward={"speed": 1.0})


def test_an_existing_episode_file_is_kept_without_force(tmp_path):
    out = tmp_path / "e.h5"
    out.write_bytes(b"x")
    env = slung.env.SlungEnv("sec5", set={**KANE, "t_final_s": 0.02}, out=out)
    with pytest.raises(FileExistsError, match="force"):
        env.reset()
    assert out.read_bytes() == b"x"
    env = slung.env.SlungEnv("sec5", set={**KANE, "t_final_s": 0.02}, out=out, force=True)
    for _ in range(2):  # the second episode replaces the env's own file
        episode(env, lambda o, i: np.zeros(9))
        with slung.load(out) as run:
            assert run.status == "ok" and run.time("controller")[-1] == pytest.approx(0.02)
    # An episode left before its end is closed as interrupted.
    env.reset()
    env.step(np.zeros(9))
    env.close()
    with slung.load(out) as run:
        assert run.status == "interrupted"


def test_yaw_actions_set_the_quad_yaw_commands():
    env = slung.env.SlungEnv("sec5", set={**KANE, "t_final_s": 0.05}, yaw=True, mode="direct")
    assert env.action_space.shape == (12,)
    np.testing.assert_allclose(env.action_space.high[9:], np.pi)
    obs, info = env.reset()
    assert info["paper_command"].shape == (12,)
    np.testing.assert_array_equal(info["paper_command"][9:], 0.0)  # quad_yaw = "zero"
    action = info["paper_command"].copy()
    action[9:] = [0.1, 0.2, 0.3]
    obs, reward, terminated, truncated, info = env.step(action)
    assert info["applied_command"].tobytes() == action.tobytes() and not terminated


def test_sec6_with_motion_capture_agrees_with_slung_run(tmp_path):
    set = {**KANE, "t_final_s": 0.4, "mocap.enabled": True, "seed": 3}
    env = slung.env.SlungEnv("sec6-position", set=set, out=tmp_path / "env.h5")
    assert env.period_s == 0.02
    _, rewards, (_, truncated, info) = episode(env, lambda o, i: np.zeros(9))
    assert truncated and len(rewards) == 20
    env.close()
    slung.run("sec6-position", set=set, out=tmp_path / "run.h5")
    mine = datasets(tmp_path / "env.h5")
    mine.pop("controller/paper_virtual_force")
    assert_bitwise(mine, datasets(tmp_path / "run.h5"))
