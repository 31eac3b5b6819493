"""Which `workers.env` a run folder, policy file or checkpoint may name before its code is imported.

A stored config is data, but `workers.env` names code that a command would import and run; it runs only if
it ships with ars-dist, the user names it (`--set workers.env=…`) or passes --trust."""

from __future__ import annotations

from pathlib import Path

from ars_dist.config import Config, parse_overrides
from ars_dist.errors import BadInput

# Env factories that ship with ars-dist: a run folder naming any other is someone's code.
BUILTIN_ENVS = ("default", "ars_workers.platoon.env:PlatoonEnv", "ars_workers.examples.toy_env:make",
                "ars_workers.examples.lqr_env:make")


def check_trusted(config: Config, source: Path, overrides: list[str], trust: bool) -> None:
    """BadInput when `config` (read from `source`) names an env whose code the user has not vouched for."""
    env = config.workers.env
    named = "workers.env" in parse_overrides(overrides)
    # a registered gymnasium id runs gymnasium's code; "gymnasium:pkg:Env-v0" would import pkg first
    registered = env.startswith("gymnasium:") and ":" not in env[len("gymnasium:"):]
    if env in BUILTIN_ENVS or registered or named or trust:
        return
    raise BadInput(f"{source} names workers.env '{env}', which is not built into ars-dist and would run its code; "
                   "pass --trust if you trust that folder (or --set workers.env=…)")
