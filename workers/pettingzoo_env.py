"""A PettingZoo ParallelEnv over PlatoonEnv for a platoon with several CAVs (`scenario.platoon.pattern`,
e.g. "C H H C H H"), so multi-agent libraries train on exactly the same MDP as ars-dist.

Every CAV is an agent (ids as in the platoon: `cav`, `cav3`, …). Each observes its own local state
(itself and the human cars behind it up to the next CAV: the same `observation_names`), float64,
unbounded, and sets its own ã in [a_min, a_max]. The reward is the platoon's and every agent gets it
(a cooperative task). All agents end together: terminated when the platoon is across, truncated at
the horizon. Needs the optional extra `pip install -e '.[marl]'`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from ars_dist.config import Config
from ars_workers.platoon.env import PlatoonEnv


class PlatoonParallelEnv(ParallelEnv):
    metadata = {"render_modes": [], "name": "ars_dist_platoon_v0"}

    def __init__(self, config: Config):
        self.config = config
        self.platoon = PlatoonEnv(config)  # on the config's track: intersection, corridor or network
        self.possible_agents = list(self.platoon.cav_ids)
        self.agents: list[str] = []
        mdp, dim = config.mdp, self.platoon.obs_dim
        self._observation = spaces.Box(-np.inf, np.inf, shape=(dim,), dtype=np.float64)
        self._action = spaces.Box(np.array([mdp.a_min]), np.array([mdp.a_max]), dtype=np.float64)
        self._rng = np.random.default_rng()

    def observation_space(self, agent: str) -> spaces.Box:
        return self._observation

    def action_space(self, agent: str) -> spaces.Box:
        return self._action

    def _split(self, obs: np.ndarray) -> dict[str, np.ndarray]:
        rows = obs.reshape(len(self.possible_agents), -1).astype(np.float64)
        return {agent: rows[i] for i, agent in enumerate(self.possible_agents)}

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        # An explicit seed is the episode seed (as in `ars-dist eval --seeds`); otherwise one is drawn
        # from the training range (config seeds.train), so validation and test seeds stay held out.
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        lo, hi = self.config.seeds.train
        episode_seed = int(seed) if seed is not None else int(self._rng.integers(lo, hi + 1))
        obs = self.platoon.reset(episode_seed)
        self.agents = list(self.possible_agents)
        return self._split(obs), {agent: {"env_seed": episode_seed} for agent in self.agents}

    def step(self, actions: dict[str, Any]):
        ordered = [float(np.asarray(actions[agent], dtype=np.float64).reshape(-1)[0]) for agent in self.agents]
        obs, reward, done, info = self.platoon.step(np.array(ordered))
        truncated = done and info.get("ended_by") == "horizon"
        agents = self.agents
        out = (self._split(obs), {a: float(reward) for a in agents}, {a: done and not truncated for a in agents},
               {a: truncated for a in agents}, {a: (info if done else {}) for a in agents})
        if done:
            self.agents = []
        return out

    def close(self) -> None:
        self.platoon.close()
