"""A gymnasium.Env over PlatoonEnv, so other RL libraries train on exactly the same MDP.

Observation: the state of eq. 3–11 (`observation_names`), float64, unbounded; action: ã in
[a_min, a_max]. `terminated` when the last HDV crosses; `truncated` at the horizon cap. Needs the
optional extra `pip install -e '.[gym]'`.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from ars_dist.config import Config
from ars_workers.platoon.env import PlatoonEnv


class PlatoonGymEnv(gym.Env):
    metadata = {"render_modes": []}

    def __init__(self, config: Config | None = None, ego_mode: str = "policy"):
        self.config = config or Config()
        if self.config.scenario.platoon.pattern is not None and self.config.scenario.platoon.members().count("C") > 1:
            raise ValueError("scenario.platoon.pattern: the Gymnasium adapter drives one CAV; a platoon with "
                             f"several ('{self.config.scenario.platoon.pattern}') is a PettingZoo ParallelEnv: "
                             "ars_workers.pettingzoo_env.PlatoonParallelEnv")
        self.platoon = PlatoonEnv(self.config)  # on the config's track: intersection, corridor or network
        self.ego_mode = ego_mode
        dim = self.platoon.obs_dim
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(dim,), dtype=np.float64)
        mdp = self.config.mdp
        self.action_space = gym.spaces.Box(np.array([mdp.a_min]), np.array([mdp.a_max]), dtype=np.float64)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        # An explicit seed is the episode seed (as in `ars-dist eval --seeds`); otherwise one is drawn
        # from the training range (config seeds.train), so validation and test seeds stay held out.
        lo, hi = self.config.seeds.train
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(lo, hi + 1))
        obs = self.platoon.reset(episode_seed, ego_mode=self.ego_mode)
        return obs.astype(np.float64), {"env_seed": episode_seed}

    def step(self, action):
        a = float(np.asarray(action, dtype=np.float64).reshape(-1)[0])
        obs, reward, done, info = self.platoon.step(a)
        truncated = done and info.get("ended_by") == "horizon"
        return obs.astype(np.float64), float(reward), done and not truncated, truncated, info

    def close(self) -> None:
        self.platoon.close()
