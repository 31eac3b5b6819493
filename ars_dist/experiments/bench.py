"""`ars-dist bench`: the performance ratios, each measured side by side in one run on one machine.

env_over_raw          one env rollout (ego on SUMO's IDM) / the same episode in SUMO alone
traci_over_libsumo    the env on TraCI / the env on libsumo (same policy and seeds; results identical)
speedup_vs_traci_loop one iteration's 2K rollouts: single-process TraCI loop / the service on the pool
parallel_efficiency   Σ worker busy time / (workers × rollout wall time), 2 workers
scaling_1_over_2      iteration rollout wall time with 1 worker / with 2
driver_overhead       share of training-iteration wall time outside the rollouts
logging_cost          iteration wall time with MCAP `all` every iteration / with `none`, minus 1

For any other env (`run_env`, e.g. a MuJoCo task): rollouts/s and env steps/s on 1 and 2 workers, and
the driver's own work per iteration (directions, update, statistics merge) as K grows to 230.
"""

from __future__ import annotations

import platform
import resource
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.algo import ars
from ars_dist.algo.policy import theta_shape
from ars_dist.algo.running_stats import RunningStats
from ars_dist.config import Config
from ars_dist.experiments.trainer import TrainState, pair_tasks, run_iteration, train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.protocol import PairTask
from ars_dist.store import provenance
from ars_dist.store.run_files import RunDir


def _machine() -> dict[str, Any]:
    return {**provenance.machine(), "python": platform.python_version(), "sumo": "1.28.0"}


def _iteration_tasks(config: Config, dim: int, j: int) -> list[PairTask]:
    """Iteration j's pairs on the workers' own config (the bench's pools are built from it)."""
    return pair_tasks(config, None, j, ars.directions(config.seed, j, config.ars.directions, dim))


def _train_rows(config: Config, pool: WorkerPool, root: Path, name: str) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    train(config, pool, RunDir.create(root / name, config), rows.append)
    return [r for r in rows if r["eval_return"] is None]  # iterations without an evaluation


def run(config: Config, episodes: int = 6, iterations: int = 3, growth: bool = False) -> dict[str, Any]:
    """All measurements on a local 2-CPU Ray (started by the caller)."""
    import ray

    from ars_workers.benchmarks.sim_bench import SimBench
    from ars_workers.platoon.observation import ObservationLayout

    seeds = list(range(config.eval.seeds_from, config.eval.seeds_from + episodes))
    out: dict[str, Any] = {"machine": _machine(), "config": config.name, "directions": config.ars.directions}

    bench = ray.remote(num_cpus=1)(SimBench).remote(config.to_dict())
    raw = ray.get(bench.env_vs_raw.remote(seeds))
    out["env_over_raw"] = raw["env_s"] / raw["raw_s"]
    out["env_steps_per_s"] = raw["env_steps"] / raw["env_s"]
    out["raw_steps_per_s"] = raw["raw_steps"] / raw["raw_s"]
    out["episode_s"] = raw["env_s"] / raw["episodes"]

    dim = ObservationLayout(config.scenario.platoon.hdvs).dim
    theta = np.random.default_rng(0).normal(size=dim) * 0.3
    backends = ray.get(bench.backends.remote(theta, seeds[: max(2, episodes // 2)]))
    out["traci_over_libsumo"] = backends["traci_s"] / backends["libsumo_s"]
    out["traci_identical_to_libsumo"] = backends["identical"]

    params = (np.zeros(dim), np.zeros(dim), np.ones(dim))
    tasks = _iteration_tasks(config, dim, 0)
    loop = ray.get(bench.traci_loop.remote(params, tasks))
    sim_rss = ray.get(bench.peak_rss_mb.remote())
    growth_rows = _growth(bench, config, seeds) if growth else None
    ray.kill(bench)

    walls = {}
    for workers in (1, 2):
        pool = WorkerPool(config, workers)
        try:
            pool.map("run_pair", params, tasks[:workers])  # warm: every actor has loaded its scenario once
            results, stats = pool.map("run_pair", params, tasks)
            walls[workers] = stats
            if workers == 2:
                service_returns = [x for r in results for x in (r.r_plus, r.r_minus)]
                out["worker_peak_rss_mb"] = max(ray.get([a.peak_rss_mb.remote() for a in pool.actors]))
        finally:
            pool.shutdown()
    out["iteration_rollout_wall_s"] = {str(k): v.wall_s for k, v in walls.items()}
    out["scaling_1_over_2"] = walls[1].wall_s / walls[2].wall_s
    out["parallel_efficiency"] = walls[2].busy_s / (2 * walls[2].wall_s)
    out["traci_loop_s"] = loop["wall_s"]
    out["speedup_vs_traci_loop"] = loop["wall_s"] / walls[2].wall_s
    out["traci_loop_same_returns"] = loop["returns"] == service_returns

    quiet = {"ars.iterations": iterations, "eval.every": 0, "eval.episodes": 1, "checkpoint.every": 1000}
    pool = WorkerPool(config, 2)
    try:
        with tempfile.TemporaryDirectory(prefix="ars-dist-bench-") as tmp:
            none_rows, all_rows = [], []
            for rep in range(2):  # alternate so drifts in machine load hit both alike
                silent = config.replace(**{**quiet, "logging.mcap": "none"})
                logged = config.replace(**{**quiet, "logging.mcap": "all", "logging.every": 1})
                none_rows += _train_rows(silent, pool, Path(tmp), f"n{rep}")
                all_rows += _train_rows(logged, pool, Path(tmp), f"a{rep}")
    finally:
        pool.shutdown()
    wall_none = float(np.mean([r["wall_s"] for r in none_rows]))
    wall_all = float(np.mean([r["wall_s"] for r in all_rows]))
    out["driver_overhead"] = float(np.mean([1 - r["rollout_wall_s"] / r["wall_s"] for r in none_rows]))
    out["logging_cost"] = wall_all / wall_none - 1
    out["iteration_wall_s"] = {"mcap_none": wall_none, "mcap_all": wall_all}
    out["driver_peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    out["simbench_peak_rss_mb"] = sim_rss
    if growth_rows is not None:
        out["growth"] = growth_rows
        out["growth"]["iteration_s_by_directions"] = _directions_growth(config, dim)
    out["goals"] = {
        "env_over_raw<=1.25": out["env_over_raw"] <= 1.25,
        "parallel_efficiency>=0.90": out["parallel_efficiency"] >= 0.90,
        "driver_overhead<=0.03": out["driver_overhead"] <= 0.03,
        "speedup_vs_traci_loop>=20": out["speedup_vs_traci_loop"] >= 20,
        "worker_rss<=250MB": out["worker_peak_rss_mb"] <= 250,
        "logging_cost<=0.10": out["logging_cost"] <= 0.10,
    }
    return out


def _growth(bench: Any, config: Config, seeds: list[int]) -> dict[str, Any]:
    import ray

    by_n = {str(n): ray.get(bench.growth.remote({"scenario.platoon.hdvs": n}, seeds)) for n in range(1, 8)}
    by_demand = {str(d): ray.get(bench.growth.remote({"scenario.demand_veh_per_hour": d}, seeds))
                 for d in (200, 400, 600, 800)}
    return {"rollout_s_by_hdvs": by_n, "rollout_s_by_demand": by_demand}


def _directions_growth(config: Config, dim: int) -> dict[str, float]:
    """Wall time of one training iteration (θ = 0) for K = 4 … 32 on 2 workers."""
    pool = WorkerPool(config, 2)
    out = {}
    try:
        for k in (4, 8, 16, 32):
            cfg = config.replace(**{"ars.directions": k, "ars.top_directions": min(k, config.ars.top_directions)})
            start = time.perf_counter()
            run_iteration(pool, cfg, TrainState.initial(dim))
            out[str(k)] = time.perf_counter() - start
    finally:
        pool.shutdown()
    return out


def driver_cost(theta_size: int, obs_dim: int, directions: int, repeats: int = 5) -> dict[str, float]:
    """Seconds per iteration of the driver's own work at K directions, θ of `theta_size` values and
    `obs_dim` observations, measured in this process without rollouts (returns and statistics partials
    are synthetic but of the real shapes): direction generation, the V2-t update, the Welford merge."""
    rng = np.random.default_rng(0)
    r_plus, r_minus = rng.standard_normal(directions), rng.standard_normal(directions)
    partials = [RunningStats.from_batch(rng.standard_normal((4, obs_dim))).to_arrays() for _ in range(directions)]
    theta = np.zeros(theta_size)
    top = max(1, directions // 2)
    timings: dict[str, list[float]] = {"directions_s": [], "update_s": [], "merge_s": []}
    for j in range(repeats):
        t0 = time.perf_counter()
        deltas = ars.directions(0, j, directions, theta_size)
        t1 = time.perf_counter()
        ars.ars_step(theta, deltas, r_plus, r_minus, top, 0.02)
        t2 = time.perf_counter()
        stats = RunningStats.empty(obs_dim)
        for p in partials:
            stats = stats.merge(RunningStats.from_arrays(p))
        t3 = time.perf_counter()
        for key, dt in zip(timings, (t1 - t0, t2 - t1, t3 - t2), strict=True):
            timings[key].append(dt)
    out = {key: float(np.median(v)) for key, v in timings.items()}
    out["total_s"] = sum(out.values())
    return out


def run_env(config: Config, directions: tuple[int, ...] = (8, 32, 64, 128, 230)) -> dict[str, Any]:
    """The bench for any env (`workers.env`, e.g. a gymnasium MuJoCo task): one iteration's 2K rollouts
    (θ = 0) on 1 and 2 workers — rollouts/s, env steps/s, scaling, parallel efficiency — and the driver's
    own work per iteration as K grows, for this env's θ and for Humanoid's (17 × 376, Mania et al.'s
    largest K = 230), next to the rollout time that K costs at the measured rate."""
    out: dict[str, Any] = {"machine": _machine(), "config": config.name, "env": config.workers.env,
                           "directions": config.ars.directions}
    runs = {}
    for workers in (1, 2):
        pool = WorkerPool(config, workers)
        try:
            shape = theta_shape(pool.action_dim_for(config), len(pool.observation_names))
            tasks = pair_tasks(config, None, 0, ars.directions(config.seed, 0, config.ars.directions,
                                                               int(np.prod(shape))).reshape(-1, *shape))
            params = (np.zeros(shape), np.zeros(shape[-1]), np.ones(shape[-1]))
            pool.map("run_pair", params, tasks[:workers])  # warm: every actor has built its env once
            results, stats = pool.map("run_pair", params, tasks)
            runs[workers] = (stats, sum(r.steps for r in results))
        finally:
            pool.shutdown()
    rollouts = 2 * config.ars.directions
    for workers, (stats, steps) in runs.items():
        out[f"workers_{workers}"] = {"rollout_wall_s": stats.wall_s, "rollouts_per_s": rollouts / stats.wall_s,
                                     "env_steps_per_s": steps / stats.wall_s}
    out["scaling_1_over_2"] = runs[1][0].wall_s / runs[2][0].wall_s
    out["parallel_efficiency"] = runs[2][0].busy_s / (2 * runs[2][0].wall_s)
    pair_s = runs[2][0].wall_s / config.ars.directions  # wall per direction on 2 workers
    out["theta_shape"] = list(shape)
    growth: dict[str, dict[str, dict[str, float]]] = {}
    for label, size, dim in (("this_env", int(np.prod(shape)), shape[-1]), ("humanoid_17x376", 17 * 376, 376)):
        growth[label] = {}
        for k in directions:
            cost = driver_cost(size, dim, k)
            cost["share_of_iteration_at_this_env_rate"] = cost["total_s"] / (cost["total_s"] + k * pair_s)
            growth[label][str(k)] = cost
    out["driver_cost_by_directions"] = growth
    quiet = {"ars.iterations": 2, "eval.every": 0, "eval.episodes": 1, "checkpoint.every": 1000, "logging.mcap": "none"}
    pool = WorkerPool(config, 2)
    try:
        with tempfile.TemporaryDirectory(prefix="ars-dist-bench-") as tmp:
            rows = _train_rows(config.replace(**quiet), pool, Path(tmp), "train")
    finally:
        pool.shutdown()
    # the last iteration evaluates (final), so the first is the plain one
    out["driver_overhead"] = float(np.mean([1 - r["rollout_wall_s"] / r["wall_s"] for r in rows]))
    return out


def measure(config: Config, episodes: int, growth: bool) -> dict[str, Any]:
    """`ars-dist bench`: the platoon env's ratios (`run`) or any env's (`run_env`), on a local Ray of two
    CPUs started here, with the document's provenance."""
    from ars_dist.errors import BadInput
    from ars_dist.pool import ray_session

    platoon = config.workers.runs_platoon
    if platoon and config.scenario.begin:  # the raw-SUMO side runs its episodes from t = 0
        raise BadInput(f"scenario.begin: the bench times episodes from t = 0, got {config.scenario.begin:g}")
    if growth and not platoon:
        raise BadInput("--growth measures the platoon env (n, demand); workers.env is " + repr(config.workers.env))
    ray_session.start(None, 2)
    print("benchmarking (a few minutes)…", file=sys.stderr, flush=True)
    started = time.perf_counter()
    result = run(config, episodes=episodes, growth=growth) if platoon else run_env(config)
    result["provenance"] = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                                              {"config": config.sha256()})
    return result
