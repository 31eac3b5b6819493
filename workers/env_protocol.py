"""The env contract of the worker side: what a rollout needs of an env (`Env`), the capability of an env
that drives the rule-based baselines itself (`DrivesBaselines`), and the error of an env that cannot be
built. A leaf module: the factories and the adapters import it, it imports none of them."""

from __future__ import annotations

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


class EnvFactoryError(BadInput):
    """The env factory named in the config cannot be imported."""


def action_dim(env: Any) -> int:
    """m, the number of actions the env takes per step (1 unless it says otherwise)."""
    return int(getattr(env, "action_dim", 1))
