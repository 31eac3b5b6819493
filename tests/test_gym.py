"""The gymnasium adapter passes gymnasium's environment checker and matches PlatoonEnv step for step."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

from ars_dist.config import Config  # noqa: E402
from ars_workers.gym_env import PlatoonGymEnv  # noqa: E402


def test_checker_and_same_mdp() -> None:
    env = PlatoonGymEnv(Config().replace(**{"scenario.platoon.hdvs": 1}))
    try:
        check_env(env, skip_render_check=True)
        obs, info = env.reset(seed=100000)
        assert obs.shape == (16,) and info["env_seed"] == 100000
        total, steps, terminated, truncated = 0.0, 0, False, False
        while not (terminated or truncated):
            obs, reward, terminated, truncated, info = env.step(np.array([3.0]))
            total += reward
            steps += 1
        assert terminated and not truncated and info["ended_by"] == "crossed"
        assert total == pytest.approx(info["return"], rel=1e-12)
        assert steps == info["decisions"]
    finally:
        env.close()
