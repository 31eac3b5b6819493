"""A network set (`scenario.networks`): one platoon env per member intersection, each episode on the member
its seed draws (`contexts.draw_member`), so one policy is trained over many intersections.

Every member is the set config with the member's network keys (network, route, signals, demand, begin,
speed limit) in place; the platoon, vehicles and MDP are the set's, so every member has the same state and
the policy applies to all. The members' envs share this process's one simulation (each reloads it at
reset, as the rollout worker's envs of several configs do)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ars_dist.config import Config
from ars_workers.platoon.contexts import draw_member
from ars_workers.platoon.env import EGO_MODES, PlatoonEnv


def member_config(config: Config, name: str) -> Config:
    """The set config as the one-network config of member `name`."""
    member = next(m for m in config.scenario.networks or [] if m.name == name)
    return config.replace(**{"scenario.networks": None, "scenario.network_names": None, **member.scenario_keys()})


class NetworkSetEnv:
    ego_modes = EGO_MODES

    def __init__(self, config: Config):
        self.config = config
        self.names = [m.name for m in config.scenario.drawn_members()]
        self._envs: dict[str, PlatoonEnv] = {}
        self.record_decisions = False
        first = self._env(self.names[0])
        self.observation_names = first.observation_names
        self._active = first

    def _env(self, name: str) -> PlatoonEnv:
        if name not in self._envs:
            env = PlatoonEnv(member_config(self.config, name))
            if self._envs and env.observation_names != next(iter(self._envs.values())).observation_names:
                raise ValueError(f"network set member {name}: its state differs from the other members'")
            self._envs[name] = env
        return self._envs[name]

    def member(self, seed: int) -> str:
        """The member episode `seed` runs on: a function of the seed alone."""
        return self.names[draw_member(seed, len(self.names))]

    def reset(self, seed: int, ego_mode: str = "policy") -> np.ndarray:
        self._active = self._env(self.member(seed))
        self._active.record_decisions = self.record_decisions
        return self._active.reset(seed, ego_mode)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, dict[str, Any]]:
        obs, reward, done, info = self._active.step(action)
        if done:
            info = {**info, "network": self.member_name}
        return obs, reward, done, info

    @property
    def member_name(self) -> str:
        return next(name for name, env in self._envs.items() if env is self._active)

    def close(self) -> None:
        for env in self._envs.values():
            env.close()
        self._envs.clear()
