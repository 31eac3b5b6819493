"""The env contract of the worker side, and `workers.env` ("default", "module:callable" or
"gymnasium:<env id>") resolved to a factory config → env."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from typing import Any, Protocol, runtime_checkable

import numpy as np

from ars_dist.errors import BadInput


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


@runtime_checkable
class DrivesBaselines(Env, Protocol):
    """A capability beyond `Env`: an env whose own controllers can drive the ego (the rule-based baselines
    IDM and GLOSA, and SUMO's IDM), named in `ego_modes` and chosen at `reset`, and which can record each
    decision step for the rollout logs when `record_decisions` is set. The platoon env has it; a
    Gymnasium env or a user's factory need not."""

    ego_modes: Sequence[str]
    record_decisions: bool

    def reset(self, seed: int, ego_mode: str = "policy") -> np.ndarray: ...


EnvFactory = Callable[[Any], Env]

DEFAULT_ENV = "ars_workers.platoon.env:PlatoonEnv"


GYMNASIUM_PREFIX = "gymnasium:"


class EnvFactoryError(BadInput):
    """The env factory named in the config cannot be imported."""


def action_dim(env: Any) -> int:
    """m, the number of actions the env takes per step (1 unless it says otherwise)."""
    return int(getattr(env, "action_dim", 1))


def platoon_env(config: Any) -> Env:
    """The platoon env on the config's track: the paper's intersection, or a route through several signals
    (a corridor or the user's network)."""
    from ars_workers.platoon.env import PlatoonEnv

    return PlatoonEnv(config)


def resolve(spec: str) -> EnvFactory:
    if spec.startswith(GYMNASIUM_PREFIX):
        from ars_workers.from_gymnasium import factory as gymnasium_factory

        return gymnasium_factory(spec[len(GYMNASIUM_PREFIX):])
    spec = DEFAULT_ENV if spec == "default" else spec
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
    a Gymnasium env is built once and closed (so a discrete or image space and an unknown
    `workers.env_kwargs` key are one EnvFactoryError here, not a worker failing three times), and the
    platoon scenario's files are read."""
    resolve(config.workers.env)
    if config.workers.env.startswith(GYMNASIUM_PREFIX):
        from ars_workers.from_gymnasium import GymnasiumEnv

        GymnasiumEnv(config.workers.env[len(GYMNASIUM_PREFIX):], config).close()
    if config.workers.runs_platoon:
        _check_scenario(config)


def _check_scenario(config: Any) -> None:
    """The platoon env's inputs, read as XML without SUMO: a combustion fleet's emission classes, and a user's
    network, route and signals (so a bad one is one line before any worker starts)."""
    from ars_workers.platoon.scenario import ScenarioError, check_emission_class
    from ars_workers.route.scenario import check

    try:
        if config.scenario.vehicles.has_combustion:
            check_emission_class(config.scenario)
        if config.scenario.kind == "network":
            check(config.scenario, config.mdp)
    except ScenarioError as err:
        raise EnvFactoryError(str(err)) from None
