#!/usr/bin/python3
"""Two policies on slung.env, evaluated over seeds: the paper's controller
alone (zero residual) and a linear residual policy that adds -K e_p (N per m,
F_I) to every quad's force command. Each seed draws the payload mass with the
campaign sampler; the episodes run in a VectorSlungEnv on C++ threads.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/env_policy.py [--seeds N] [--t-final S] [--gain K]
"""
import argparse

import numpy as np

import slung.env


def evaluate(venv, policy, seed):
    """The return of one episode per env (every env ends at t_final_s)."""
    obs, info = venv.reset(seed=seed)
    returns = np.zeros(venv.num_envs)
    done = np.zeros(venv.num_envs, dtype=bool)
    while not done.all():
        obs, reward, terminated, truncated, info = venv.step(policy(obs))
        returns += np.where(done, 0.0, reward)
        done |= terminated | truncated
    return returns, info["status"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=4, help="episodes (one env per seed)")
    parser.add_argument("--t-final", type=float, default=2.0, help="simulated time per episode, s")
    parser.add_argument("--gain", type=float, default=1.0, help="K of the linear policy, N/m")
    args = parser.parse_args()
    venv = slung.env.VectorSlungEnv(args.seeds, threads=2, set={"plant": "kane", "t_final_s": args.t_final},
                                    vary=[{"key": "payload.mass_kg", "uniform": [1.2, 1.6]}])
    n = venv.single_action_space.shape[0] // 3
    m = 18 + 4 * n  # e_p starts 7 values after the measurement (docs/env.md)

    def zero(obs):
        return np.zeros((venv.num_envs, 3 * n))

    def linear(obs):
        e_p = obs[:, m + 7:m + 10]
        return np.tile(-args.gain * e_p, (1, n))

    for name, policy in (("paper (zero residual)", zero), (f"linear, K = {args.gain:g} N/m", linear)):
        returns, statuses = evaluate(venv, policy, seed=1)
        print(f"{name}: returns {np.round(returns, 2).tolist()}, mean {returns.mean():.2f}, "
              f"statuses {sorted(set(statuses))}")


if __name__ == "__main__":
    main()
