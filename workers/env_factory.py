"""`workers.env` ("default", "module:callable" or "gymnasium:<env id>") resolved to a factory config → env,
and the driver's pre-flight of it. The contract an env meets is `env_protocol`."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from ars_workers.env_protocol import EnvFactory, EnvFactoryError

if TYPE_CHECKING:
    from ars_workers.platoon.env import PlatoonEnv
    from ars_workers.route.network_set import NetworkSetEnv


DEFAULT_ENV = "ars_workers.platoon.env:PlatoonEnv"


GYMNASIUM_PREFIX = "gymnasium:"


def platoon_env(config: Any) -> PlatoonEnv | NetworkSetEnv:
    """The platoon env on the config's track: the paper's intersection, or a route through several signals
    (a corridor or the user's network); on a network set, one such env per member."""
    if config.scenario.networks is not None:
        from ars_workers.route.network_set import NetworkSetEnv

        return NetworkSetEnv(config)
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
        if config.scenario.networks is not None:
            from ars_workers.route.network_set import member_config

            for member in config.scenario.networks:
                try:
                    check(member_config(config, member.name).scenario, config.mdp)
                except ScenarioError as err:
                    raise ScenarioError(f"scenario.networks member {member.name}: {err}") from None
        elif config.scenario.kind == "network":
            check(config.scenario, config.mdp)
    except ScenarioError as err:
        raise EnvFactoryError(str(err)) from None
