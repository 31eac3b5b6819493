"""The rollout loop, shared by training and evaluation: any env with reset(seed) / step(action)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ars_workers.env_protocol import DrivesBaselines, Env


@dataclass
class Rollout:
    """One episode's return, length and visited observations (for the observation statistics)."""

    total_return: float
    steps: int
    observations: np.ndarray
    info: dict[str, Any]


def run_rollout(env: Env, seed: int, act: Callable[[np.ndarray], float | np.ndarray],
                ego_mode: str | None = None) -> Rollout:
    """One episode of `act` on `env`; `ego_mode` (an env that DrivesBaselines) lets the env drive the ego."""
    if ego_mode is None:
        obs = env.reset(seed)
    elif isinstance(env, DrivesBaselines) and ego_mode in env.ego_modes:
        obs = env.reset(seed, ego_mode=ego_mode)
    else:
        raise ValueError(f"controller '{ego_mode}' needs an env that drives the ego itself (the platoon env)")
    visited = [obs]
    total = 0.0
    done = False
    info: dict[str, Any] = {}
    while not done:
        obs, reward, done, info = env.step(act(obs))
        total += float(reward)
        if not done:
            visited.append(obs)
    states = np.asarray(visited, dtype=np.float64)
    # an env with several agents sharing θ returns one state per agent: each is a sample of the statistics
    return Rollout(total, len(visited), states.reshape(-1, states.shape[-1]) if states.ndim == 3 else states, info)
