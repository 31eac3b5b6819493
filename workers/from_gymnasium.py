"""Any registered Gymnasium environment as an ars-dist env: `workers.env: gymnasium:<env id>`.

The environment needs a 1-D Box observation and a 1-D Box action space. Each rollout resets it with the
episode's env seed (`reset(seed=…)`), so a rollout is a pure function of (policy, seed) as on the
platoon env; actions are clipped to the action space's own bounds unless `workers.clip_actions` is false.
`workers.env_kwargs` go to `gymnasium.make` (e.g. `max_episode_steps`, the episode horizon). The
survival-bonus shift of Mania et al. is `ars.reward_shift`, applied by the trainer, not here, so
evaluations report the env's return.
(`gym_env.py` is the other direction: the platoon env as a gymnasium.Env.)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ars_workers.env_protocol import EnvFactoryError


def _gymnasium() -> Any:
    try:
        import gymnasium
    except ImportError:
        raise EnvFactoryError("workers.env: gymnasium:… needs gymnasium: pip install -e '.[gym]'") from None
    return gymnasium


def check_id(env_id: str) -> None:
    """Refuses an env id gymnasium does not know (one line naming it), without building the env."""
    gymnasium = _gymnasium()
    try:
        gymnasium.spec(env_id)
    except gymnasium.error.Error as err:
        raise EnvFactoryError(f"workers.env: gymnasium:{env_id}: {err}") from None


class GymnasiumEnv:
    """The Env protocol over one gymnasium environment; m = the action space's size."""

    def __init__(self, env_id: str, config: Any):
        gymnasium = _gymnasium()
        kwargs = dict(config.workers.env_kwargs) if config is not None else {}
        try:
            self._env = gymnasium.make(env_id, **kwargs)
        except gymnasium.error.Error as err:
            raise EnvFactoryError(f"workers.env: gymnasium:{env_id}: {err}") from None
        except TypeError as err:
            raise EnvFactoryError(f"workers.env_kwargs: gymnasium:{env_id} does not take them ({err})") from None
        obs_space, act_space = self._env.observation_space, self._env.action_space
        for name, space in (("observation", obs_space), ("action", act_space)):
            if not isinstance(space, gymnasium.spaces.Box) or len(space.shape) != 1:
                self._env.close()
                raise EnvFactoryError(f"workers.env: gymnasium:{env_id} has an {name} space {space}; "
                                      "ARS needs a 1-D Box")
        self.env_id = env_id
        self.observation_names = [f"obs{i}" for i in range(obs_space.shape[0])]
        self.action_dim = int(act_space.shape[0])
        self.action_low = np.asarray(act_space.low, dtype=np.float64)
        self.action_high = np.asarray(act_space.high, dtype=np.float64)
        self._dtype = act_space.dtype
        self._clip = config.workers.clip_actions if config is not None else True
        self._steps = 0

    def reset(self, seed: int) -> np.ndarray:
        obs, _info = self._env.reset(seed=int(seed))
        self._steps = 0
        return np.asarray(obs, dtype=np.float64)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, dict[str, Any]]:
        a = np.asarray(action, dtype=np.float64).reshape(self.action_dim)
        if self._clip:
            a = np.clip(a, self.action_low, self.action_high)
        a = np.where(np.isfinite(a), a, 0.0)  # a diverged policy on an unbounded space: no NaN into the physics
        obs, reward, terminated, truncated, _info = self._env.step(a.astype(self._dtype))
        self._steps += 1
        done = bool(terminated or truncated)
        info: dict[str, Any] = {"steps": self._steps, "terminated": bool(terminated)} if done else {}
        return np.asarray(obs, dtype=np.float64), float(reward), done, info

    def close(self) -> None:
        self._env.close()


def factory(env_id: str) -> Callable[[Any], GymnasiumEnv]:
    check_id(env_id)
    return lambda config: GymnasiumEnv(env_id, config)
