"""RolloutWorker: the Ray actor body. One process, one private libsumo simulation.

Plain class; the driver wraps it with `ray.remote`. Each result is a pure function of its arguments
(θ, μ, σ, δ_k, env seed, config), whichever worker runs it. A task names its config by a handle the
pool registered (the trainings of a sweep share the actors): the worker fetches each config once and
keeps one env per config, all on its one simulation, each reloading it at reset. Messages: ars_dist.protocol.
"""

from __future__ import annotations

import os
import resource
import time
from typing import Any

import numpy as np

from ars_dist.algo.mlp_policy import MLPPolicy, MLPSpec
from ars_dist.algo.policy import LinearPolicy
from ars_dist.config import BASELINES, CONTROLLERS, Config, from_dict
from ars_dist.protocol import (
    ConfigHandle,
    Done,
    EpisodeInfo,
    EpisodeTask,
    HalfResult,
    HalfTask,
    PairResult,
    PairTask,
    Params,
    pair_from_halves,
)
from ars_workers.env_factory import resolve
from ars_workers.env_protocol import DrivesBaselines, Env, action_dim
from ars_workers.rollouts import run_rollout

MAX_ENVS = 8  # configs kept per worker; more are rebuilt on demand (the scenario files stay cached)


class RolloutWorker:
    def __init__(self, config: dict[str, Any]):
        import ray

        self.config: Config = from_dict(config)
        self.env = resolve(self.config.workers.env)(self.config)
        self._envs: dict[str, tuple[Config, Env]] = {self.config.sha256(): (self.config, self.env)}
        self.node_id = ray.get_runtime_context().get_node_id()

    def _context(self, handle: ConfigHandle | None, record: bool = False) -> tuple[Config, Env]:
        """(config, env) for a task's config (None: the worker's own), built on first use."""
        if handle is None:
            config, env = self.config, self.env
        else:
            if handle.config_id not in self._envs:
                import ray

                if len(self._envs) >= MAX_ENVS:  # drop the oldest other env and its scratch folder
                    oldest = next(k for k in self._envs if self._envs[k][1] is not self.env)
                    self._envs.pop(oldest)[1].close()  # if it owned the simulation, the next reset starts it again
                built = from_dict(ray.get(handle.ref))
                self._envs[handle.config_id] = (built, resolve(built.workers.env)(built))
            config, env = self._envs[handle.config_id]
        if isinstance(env, DrivesBaselines):
            env.record_decisions = record
        return config, env

    def _done(self, result: Any, start: float) -> Done:
        return Done(result, time.perf_counter() - start, os.getpid(), self.node_id)

    def describe(self, handle: ConfigHandle | None = None) -> dict[str, Any]:
        """Observation layout (of the handle's config, if given) and where this worker runs."""
        _config, env = self._context(handle)
        return {"observation_names": list(env.observation_names), "action_dim": action_dim(env),
                "pid": os.getpid(), "node_id": self.node_id}

    def close(self) -> None:
        """Close every env (and its simulation and scratch folder) before the actor is killed."""
        for _config, env in self._envs.values():
            env.close()
        self._envs.clear()

    def peak_rss_mb(self) -> float:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

    def run_pair(self, params: Params, task: PairTask) -> Done[PairResult]:
        """θ+νδ_k and θ−νδ_k on the same env seed; returns both returns and the states' partial."""
        start = time.perf_counter()
        config, env = self._context(task.config, task.record)
        plus = self._rollout(config, env, params, task, +1)
        minus = self._rollout(config, env, params, task, -1)  # reuses the pre-load the + rollout saved
        return self._done(pair_from_halves(task.k, plus, minus), start)

    def run_half(self, params: Params, task: HalfTask) -> Done[HalfResult]:
        """One rollout of a pair (the pool splits pairs when workers outnumber them)."""
        start = time.perf_counter()
        config, env = self._context(task.pair.config, task.pair.record)
        return self._done(self._rollout(config, env, params, task.pair, task.sign), start)

    @staticmethod
    def _rollout(config: Config, env: Env, params: Params, task: PairTask, sign: int) -> HalfResult:
        theta, mean, std = params
        # sign·ν·δ is exactly ±(ν·δ), so θ − νδ comes out as it always did
        rollout = run_rollout(env, task.env_seed, LinearPolicy(theta + sign * config.ars.noise * np.asarray(task.delta),
                                                               mean, std))
        shift = config.ars.reward_shift  # Σ (r_t − shift) = R − shift·T; evaluations keep the env's R
        total = rollout.total_return - shift * rollout.steps if shift else rollout.total_return
        return HalfResult(total, rollout.steps, rollout.info.get("sumo_steps", rollout.steps), rollout.observations,
                          rollout.info)

    def run_episode(self, params: Params | None, task: EpisodeTask) -> Done[EpisodeInfo]:
        """One evaluation episode; never touches the observation statistics."""
        start = time.perf_counter()
        _config, env = self._context(task.config, task.record)
        controller = task.controller
        if task.policy is not None:  # a policy file of another library (see ars_dist.algo.mlp_policy)
            rollout = run_rollout(env, task.seed, MLPPolicy(MLPSpec.from_arrays(task.policy, controller)))
        elif controller == "ars":
            if params is None:
                raise ValueError("controller 'ars' needs a policy")
            rollout = run_rollout(env, task.seed, LinearPolicy(*params))
        elif controller in BASELINES:
            # the env drives every CAV itself; the action it ignores is one per CAV (one state row each)
            rollout = run_rollout(env, task.seed, lambda obs: np.zeros(np.shape(obs)[:-1]), ego_mode=controller)
        else:
            raise ValueError(f"unknown controller '{controller}' (choose from {', '.join(CONTROLLERS)})")
        info = dict(rollout.info)
        info.update(seed=task.seed, controller=controller, total_return=rollout.total_return, steps=rollout.steps)
        return self._done(info, start)
