"""The messages between the driver and the rollout workers: frozen, typed, one definition for both sides.

A task names its config by a `ConfigHandle` (registered once with the pool, fetched once per worker)
instead of carrying the whole config; every result comes back inside `Done`, the envelope the pool
reads for its accounting, so the pool never looks inside a payload.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Generic, TypeVar

import numpy as np

from ars_dist.algo.running_stats import RunningStats

Params = tuple[np.ndarray, np.ndarray, np.ndarray]  # θ, observation mean, observation std
EpisodeInfo = dict[str, Any]  # what the env reports of an episode (platoon env: energy, delay, vehicles …)
# Per platoon vehicle in EpisodeInfo["vehicles"]: what evaluations and the MCAP episode channel keep.
VEHICLE_KEYS = ("id", "energy_wh", "delay_s", "depart_s", "scheduled_depart_s", "cross_s")
R = TypeVar("R")


@dataclass(frozen=True)
class ConfigHandle:
    """A config the pool has registered: `config_id` is its sha256, `ref` a Ray object holding its dict.
    Nested in a task, the ref is not fetched by Ray per call; a worker fetches it once and keeps the env."""

    config_id: str
    ref: Any


@dataclass(frozen=True)
class PairTask:
    """Direction k of iteration j: the rollouts θ + νδ_k and θ − νδ_k on one env seed."""

    iteration: int
    k: int
    env_seed: int
    delta: np.ndarray
    config: ConfigHandle | None  # None: the worker's own (the pool's) config
    record: bool = False

    def describe(self) -> str:
        return f"rollout pair (iteration {self.iteration}, direction k={self.k}, env seed {self.env_seed})"


@dataclass(frozen=True)
class PairResult:
    k: int
    r_plus: float
    r_minus: float
    steps: int  # decision steps of both rollouts
    sim_steps: int  # simulator steps of both rollouts
    stats: dict[str, np.ndarray]  # Welford partial (RunningStats.to_arrays) of the states visited
    info_plus: EpisodeInfo
    info_minus: EpisodeInfo


@dataclass(frozen=True)
class HalfTask:
    """One rollout of a pair, θ + sign·νδ_k, run on its own: when workers outnumber pairs, a pair's two
    rollouts go to two workers and the driver joins them (`pair_from_halves`) into the same PairResult."""

    pair: PairTask
    sign: int  # +1 or −1

    def describe(self) -> str:
        return f"{'+' if self.sign > 0 else '−'} rollout of the {self.pair.describe()}"


@dataclass(frozen=True)
class HalfResult:
    total_return: float  # after ars.reward_shift, as in PairResult
    steps: int
    sim_steps: int
    observations: np.ndarray  # the states visited, for the pair's statistics partial
    info: EpisodeInfo


def pair_from_halves(k: int, plus: HalfResult, minus: HalfResult) -> PairResult:
    """The pair's result from its two rollouts. The one place a PairResult is built (a worker's run_pair
    calls it too), so a pair split over two workers gives the same floats as one worker running both."""
    stats = RunningStats.from_batch(np.concatenate([plus.observations, minus.observations]))
    return PairResult(k=k, r_plus=plus.total_return, r_minus=minus.total_return, steps=plus.steps + minus.steps,
                      sim_steps=plus.sim_steps + minus.sim_steps, stats=stats.to_arrays(), info_plus=plus.info,
                      info_minus=minus.info)


@dataclass(frozen=True)
class EpisodeTask:
    """One evaluation episode: `controller` drives the ego (a policy file's arrays for another library's)."""

    controller: str
    seed: int
    config: ConfigHandle | None  # None: the worker's own (the pool's) config
    record: bool = False
    policy: dict[str, np.ndarray] | None = None

    def describe(self) -> str:
        return f"evaluation episode ({self.controller}, seed {self.seed})"


@dataclass(frozen=True)
class Done(Generic[R]):
    """A worker's answer: the result and what it cost (for the pool's statistics)."""

    result: R
    busy_s: float
    pid: int
    node_id: str
