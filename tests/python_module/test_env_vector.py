"""slung.env.VectorSlungEnv: stacked steps in C++ threads, next-step autoreset, determinism."""
import numpy as np
import pytest

import slung
import slung.env
from conftest import KANE

VARY = [{"key": "payload.mass_kg", "uniform": [1.2, 1.6]}]


def trajectory(threads, steps=30):
    venv = slung.env.VectorSlungEnv(4, threads=threads, set={**KANE, "t_final_s": 0.3}, vary=VARY)
    rng = np.random.default_rng(7)
    obs, _ = venv.reset(seed=[11, 12, 13, 14])
    out = [obs]
    for _ in range(steps):
        obs, reward, terminated, truncated, info = venv.step(rng.uniform(-1.0, 1.0, (4, 9)))
        out += [obs, reward]
    return out


def test_spaces_are_stacked_and_autoreset_is_next_step():
    venv = slung.env.VectorSlungEnv(3, threads=2, set={**KANE, "t_final_s": 0.03})
    assert venv.single_action_space.shape == (9,) and venv.single_observation_space.shape == (46,)
    assert venv.action_space.shape == (3, 9) and venv.observation_space.shape == (3, 46)
    obs, info = venv.reset(seed=0)
    assert obs.shape == (3, 46) and info["time_s"].shape == (3,) and info["status"] == ["ok"] * 3
    for k in range(3):
        obs, reward, terminated, truncated, info = venv.step(np.zeros((3, 9)))
        assert reward.shape == (3,) and terminated.dtype == bool and not terminated.any()
        assert list(truncated) == [k == 2] * 3
    np.testing.assert_allclose(info["time_s"], 0.03)
    # The step after the end resets: initial observation, reward 0, neither flag.
    obs, reward, terminated, truncated, info = venv.step(np.full((3, 9), 1e3))
    np.testing.assert_allclose(obs[:, :3], [[5.0, 5.0, -3.0]] * 3, atol=1e-12)
    assert not reward.any() and not terminated.any() and not truncated.any()
    np.testing.assert_array_equal(info["time_s"], 0.0)


def test_same_seeds_give_bit_identical_trajectories_for_any_thread_count():
    one, two = trajectory(1), trajectory(2)
    for a, b in zip(one, two):
        assert a.tobytes() == b.tobytes()
    # Env i with seed s equals a SlungEnv reset with seed s (the same actions).
    env = slung.env.SlungEnv("sec5", set={**KANE, "t_final_s": 0.3}, vary=VARY)
    rng = np.random.default_rng(7)
    obs, _ = env.reset(seed=12)
    assert obs.tobytes() == one[0][1].tobytes()
    for k in range(30):
        obs, reward, terminated, truncated, _ = env.step(rng.uniform(-1.0, 1.0, (4, 9))[1])
        if terminated or truncated:
            break
        assert obs.tobytes() == one[1 + 2 * k][1].tobytes()


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="num_envs"):
        slung.env.VectorSlungEnv(0, set=KANE)
    with pytest.raises(ValueError, match="threads"):
        slung.env.VectorSlungEnv(2, threads=0, set=KANE)
    venv = slung.env.VectorSlungEnv(2, threads=1, set={**KANE, "t_final_s": 0.05})
    with pytest.raises(RuntimeError, match="reset"):
        venv.step(np.zeros((2, 9)))
    with pytest.raises(ValueError, match="seeds"):
        venv.reset(seed=[1, 2, 3])


def test_unseeded_envs_draw_different_episodes():
    venv = slung.env.VectorSlungEnv(2, threads=1, set={**KANE, "t_final_s": 0.05}, vary=VARY)
    obs, info = venv.reset()
    env = slung.env.SlungEnv("sec5", set={**KANE, "t_final_s": 0.05}, vary=VARY)
    one, _ = env.reset(seed=2)
    obs, *_ = venv.step(np.zeros((2, 9)))
    mine, *_ = env.step(np.zeros(9))
    assert obs[1].tobytes() == mine.tobytes() and obs[0].tobytes() != obs[1].tobytes()
