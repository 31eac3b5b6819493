"""The env contract of the worker side, and `workers.env` ("default", "module:callable" or
"gymnasium:<env id>") resolved to a factory config → env."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Env(Protocol):
    """What a rollout needs of an env: the platoon env, the toy env and a user's factory all provide it.
    `step` returns (next observation, reward, done, info); info of the last step is the episode's.
    An env with several actions says so with an `action_dim` attribute (m; absent means 1) and takes a
    length-m array in `step`; see `action_dim`."""

    @property
    def observation_names(self) -> Sequence[str]: ...

    def reset(self, seed: int) -> np.ndarray: ...

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, dict[str, Any]]: ...

    def close(self) -> None: ...


EnvFactory = Callable[[Any], Env]

DEFAULT_ENV = "ars_workers.platoon.env:PlatoonEnv"
# Names from before the package layout (the worker side was installed as `workers`): configs and run
# folders written then still resolve.
RENAMED = {"workers.toy_env:make": "ars_workers.examples.toy_env:make",
           "workers.platoon_env:PlatoonEnv": DEFAULT_ENV}


GYMNASIUM_PREFIX = "gymnasium:"


class EnvFactoryError(ValueError):
    """The env factory named in the config cannot be imported."""


def action_dim(env: Any) -> int:
    """m, the number of actions the env takes per step (1 unless it says otherwise)."""
    return int(getattr(env, "action_dim", 1))


def platoon_env(config: Any) -> Env:
    """The platoon env for the config's scenario: the paper's intersection, or a route through several
    signals (a corridor or the user's network)."""
    if config.scenario.kind == "intersection":
        from ars_workers.platoon.env import PlatoonEnv

        return PlatoonEnv(config)
    from ars_workers.route.env import RouteEnv

    return RouteEnv(config)


def resolve(spec: str) -> EnvFactory:
    if spec.startswith(GYMNASIUM_PREFIX):
        from ars_workers.from_gymnasium import factory as gymnasium_factory

        return gymnasium_factory(spec[len(GYMNASIUM_PREFIX):])
    spec = DEFAULT_ENV if spec == "default" else RENAMED.get(spec, spec)
    if spec == DEFAULT_ENV:
        return platoon_env
    module_name, _, attr = spec.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise EnvFactoryError(f"workers.env: cannot import module '{module_name}' ({err})") from None
    factory = getattr(module, attr, None)
    if not callable(factory):
        raise EnvFactoryError(f"workers.env: '{spec}' is not a callable in module '{module_name}'")
    return factory


def preflight(config: Any) -> None:
    """What can be checked about `workers.env` in the driver before any worker starts: the factory imports,
    and a Gymnasium env is built once and closed, so a discrete or image space and an unknown
    `workers.env_kwargs` key are one EnvFactoryError here, not a worker failing three times."""
    resolve(config.workers.env)
    if config.workers.env.startswith(GYMNASIUM_PREFIX):
        from ars_workers.from_gymnasium import GymnasiumEnv

        GymnasiumEnv(config.workers.env[len(GYMNASIUM_PREFIX):], config).close()
