"""Simulator-side measurements for `ars-dist bench`, run inside one Ray actor (libsumo stays there).

Each measurement interleaves the things it compares episode by episode on the same seeds, so a
change in machine load hits both sides alike.
"""

from __future__ import annotations

import os
import resource
import time
from typing import Any

import numpy as np

from ars_dist.algo.policy import LinearPolicy
from ars_dist.config import Config, from_dict
from ars_dist.protocol import PairTask, Params
from ars_workers.platoon import demand
from ars_workers.platoon.env import EGO_ID, PlatoonEnv, depart_speed_arg, hdv_id
from ars_workers.rollouts import run_rollout


def _raw_idm_episode(env: PlatoonEnv, seed: int) -> tuple[float, int]:
    """The same IDM episode with SUMO alone: load, pre-load, insert; per step only the query that ends it."""
    sim = env.simulation
    sc = env.config.scenario
    start = time.perf_counter()
    preload_rng, demand_rng = demand.episode_rngs(seed)
    preload = demand.preload_time(preload_rng, sc)
    arrivals = demand.background(demand_rng, sc, until=preload + env.config.mdp.horizon)
    env.load_simulation(seed)
    for a in arrivals:
        if a.depart <= preload:
            env.add_background(a)
    sim.simulationStep(preload)
    t0 = preload  # the platoon's start, as in PlatoonEnv.reset
    arrivals = demand.hold_back(arrivals, "W", t0, t0 + (env.n + 1) * sc.platoon.headway, env.dt)
    for a in arrivals:
        if a.depart > preload:
            env.add_background(a)
    ids = [EGO_ID] + [hdv_id(i) for i in range(1, env.n + 1)]
    for i, vid in enumerate(ids):
        sim.vehicle.add(vid, "r_W_E", typeID="cav_idm" if i == 0 else "hdv",
                        depart=repr(t0 + i * sc.platoon.headway), departLane="first", departPos="base",
                        departSpeed=depart_speed_arg(sc.platoon.depart_speed))
    last, steps, cap = ids[-1], 0, preload + env.config.mdp.horizon
    departed = False
    while True:
        sim.simulationStep()
        steps += 1
        if not departed:
            departed = last in sim.simulation.getDepartedIDList()
        elif sim.vehicle.getRoadID(last) != env.files.approach_edge:
            break
        if sim.simulation.getTime() >= cap:
            break
    return time.perf_counter() - start, steps


class SimBench:
    """Ray actor body: one libsumo env (and a TraCI one when asked)."""

    def __init__(self, config: dict[str, Any]):
        self.config = from_dict(config)
        self.env = PlatoonEnv(self.config)
        self._traci: PlatoonEnv | None = None

    def traci_env(self) -> PlatoonEnv:
        if self._traci is None:
            self._traci = PlatoonEnv(self.config.replace(**{"workers.backend": "traci"}))
            self._traci.share_preload = False
        return self._traci

    def env_vs_raw(self, seeds: list[int]) -> dict[str, Any]:
        env_s = raw_s = 0.0
        env_steps = raw_steps = 0
        for seed in seeds:
            self.env.share_preload = False  # the raw side pre-loads every episode too
            t = time.perf_counter()
            rollout = run_rollout(self.env, seed, lambda _o: 0.0, ego_mode="sumo_idm")
            env_s += time.perf_counter() - t
            env_steps += rollout.info["sumo_steps"]
            t_raw, n = _raw_idm_episode(self.env, seed)
            raw_s += t_raw
            raw_steps += n
        self.env.share_preload = True
        return {"env_s": env_s, "raw_s": raw_s, "env_steps": env_steps, "raw_steps": raw_steps,
                "episodes": len(seeds)}

    def backends(self, theta: np.ndarray, seeds: list[int]) -> dict[str, Any]:
        """The env on libsumo vs on TraCI, same policy and seeds; results must agree exactly."""
        policy = LinearPolicy(theta, np.zeros_like(theta), np.ones_like(theta))
        lib_s = tra_s = 0.0
        same = True
        for seed in seeds:
            t = time.perf_counter()
            a = run_rollout(self.env, seed, policy)
            lib_s += time.perf_counter() - t
            t = time.perf_counter()
            b = run_rollout(self.traci_env(), seed, policy)
            tra_s += time.perf_counter() - t
            same = same and a.info == b.info and a.observations.tobytes() == b.observations.tobytes()
        return {"libsumo_s": lib_s, "traci_s": tra_s, "identical": same, "episodes": len(seeds)}

    def traci_loop(self, params: Params, tasks: list[PairTask]) -> dict:
        """The paper's way: every rollout of the iteration one after another over TraCI, each pre-loaded."""
        theta, mean, std = params
        nu = self.config.ars.noise
        env = self.traci_env()
        start = time.perf_counter()
        returns = []
        for task in tasks:
            for sign in (1.0, -1.0):
                policy = LinearPolicy(theta + sign * nu * np.asarray(task.delta), mean, std)
                returns.append(run_rollout(env, task.env_seed, policy).total_return)
        return {"wall_s": time.perf_counter() - start, "returns": returns}

    def growth(self, overrides: dict[str, Any], seeds: list[int]) -> dict[str, float]:
        """Rollout cost of a config variant: the ego on SUMO's IDM, so episode lengths follow the
        traffic and not a policy's whims. Returns seconds per rollout and µs per SUMO step."""
        config: Config = self.config.replace(**overrides)
        env = PlatoonEnv(config)  # shares this process's one libsumo simulation; the next reset reloads it
        env.share_preload = False
        start = time.perf_counter()
        steps = 0
        for seed in seeds:
            steps += run_rollout(env, seed, lambda _o: 0.0, ego_mode="sumo_idm").info["sumo_steps"]
        wall = time.perf_counter() - start
        return {"rollout_s": wall / len(seeds), "us_per_controlled_step": 1e6 * wall / steps}

    def peak_rss_mb(self) -> float:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

    def pid(self) -> int:
        return os.getpid()
