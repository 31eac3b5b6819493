"""The env contract of the worker side, and `workers.env` ("default" or "module:callable") resolved to a
factory config → env."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Env(Protocol):
    """What a rollout needs of an env: the platoon env, the toy env and a user's factory all provide it.
    `step` returns (next observation, reward, done, info); info of the last step is the episode's."""

    @property
    def observation_names(self) -> Sequence[str]: ...

    def reset(self, seed: int) -> np.ndarray: ...

    def step(self, action: float) -> tuple[np.ndarray, float, bool, dict[str, Any]]: ...

    def close(self) -> None: ...


EnvFactory = Callable[[Any], Env]

DEFAULT_ENV = "ars_workers.platoon.env:PlatoonEnv"
# Names from before the package layout (the worker side was installed as `workers`): configs and run
# folders written then still resolve.
RENAMED = {"workers.toy_env:make": "ars_workers.examples.toy_env:make",
           "workers.platoon_env:PlatoonEnv": DEFAULT_ENV}


class EnvFactoryError(ValueError):
    """The env factory named in the config cannot be imported."""


def resolve(spec: str) -> EnvFactory:
    spec = DEFAULT_ENV if spec == "default" else RENAMED.get(spec, spec)
    module_name, _, attr = spec.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise EnvFactoryError(f"workers.env: cannot import module '{module_name}' ({err})") from None
    factory = getattr(module, attr, None)
    if not callable(factory):
        raise EnvFactoryError(f"workers.env: '{spec}' is not a callable in module '{module_name}'")
    return factory
