"""`ars-dist bench`: the performance ratios, each measured side by side in one run on one machine, its two
sides interleaved (A/B/A/B) and repeated; the median at each ratio's name, the range under `ranges`.

env_over_raw          one env rollout (ego on SUMO's IDM) / the same episode in SUMO alone
traci_over_libsumo    the env on TraCI / the env on libsumo (same policy and seeds; results identical)
speedup_vs_traci_loop the iteration's first pairs: single-process TraCI loop / the service on 2 workers
parallel_efficiency   Σ worker busy time / (2 × rollout wall time) of the iteration's 2K rollouts
scaling_1_over_2      the same iteration's rollout wall time with 1 worker / with 2 (one pool, interleaved)
rollout_busy_2_over_1 Σ worker busy time with 2 workers / with 1: how much slower a rollout is beside another
driver_overhead       share of training-iteration wall time outside the rollouts
logging_cost          iteration wall time with MCAP `all` every iteration / with `none`, minus 1
process_cpu_share     each process role's CPU (driver, Ray's daemons, actors) / (2 cores × wall), 2 workers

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
from ars_dist.experiments.bench_ratios import ratio_range, shifted
from ars_dist.experiments.trainer import TrainState, pair_tasks, run_iteration, train
from ars_dist.pool import process_cpu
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


def run(config: Config, episodes: int = 6, iterations: int = 3, growth: bool = False, repeats: int = 3,
        loop_pairs: int = 4) -> dict[str, Any]:
    """All measurements on a local 2-CPU Ray (started by the caller). Each ratio's two sides run interleaved
    (A/B/A/B) `repeats` times; the document gives each ratio's median at its name and its range under
    `ranges`. The TraCI loop runs the iteration's first `loop_pairs` pairs (it is ~50× slower)."""
    import ray

    from ars_workers.benchmarks.sim_bench import SimBench
    from ars_workers.platoon.observation import ObservationLayout

    seeds = list(range(config.eval.seeds_from, config.eval.seeds_from + episodes))
    out: dict[str, Any] = {"machine": _machine(), "config": config.name, "directions": config.ars.directions,
                           "repeats": repeats}
    ranges: dict[str, dict[str, Any]] = {}

    # no CPU reserved: it runs only while the pool waits, and the pool's two actors take the two CPUs
    bench = ray.remote(num_cpus=0)(SimBench).remote(config.to_dict())
    raw = [ray.get(bench.env_vs_raw.remote(seeds)) for _ in range(repeats)]  # interleaved per episode inside
    ranges["env_over_raw"] = ratio_range([r["env_s"] for r in raw], [r["raw_s"] for r in raw])
    out["env_steps_per_s"] = sum(r["env_steps"] for r in raw) / sum(r["env_s"] for r in raw)
    out["raw_steps_per_s"] = sum(r["raw_steps"] for r in raw) / sum(r["raw_s"] for r in raw)
    out["episode_s"] = sum(r["env_s"] for r in raw) / sum(r["episodes"] for r in raw)

    dim = ObservationLayout(config.scenario.platoon.hdvs).dim
    theta = np.random.default_rng(0).normal(size=dim) * 0.3
    backends = [ray.get(bench.backends.remote(theta, seeds[: max(2, episodes // 2)])) for _ in range(repeats)]
    ranges["traci_over_libsumo"] = ratio_range([b["traci_s"] for b in backends], [b["libsumo_s"] for b in backends])
    out["traci_identical_to_libsumo"] = all(b["identical"] for b in backends)

    params = (np.zeros(dim), np.zeros(dim), np.ones(dim))
    tasks = _iteration_tasks(config, dim, 0)
    loop_tasks = tasks[:loop_pairs]
    growth_rows = _growth(bench, config, seeds) if growth else None
    pool = WorkerPool(config, 2)
    one, two, loops, services, same_returns = [], [], [], [], True
    cpu: dict[str, float] = {}
    try:
        pool.map("run_pair", params, tasks[:2])  # warm: both actors have loaded their scenario once
        for _ in range(repeats):
            one.append(pool.map("run_pair", params, tasks, width=1)[1])
            before = process_cpu.snapshot()
            two.append(pool.map("run_pair", params, tasks)[1])
            for role, spent in process_cpu.by_role(before, process_cpu.snapshot()).items():
                cpu[role] = cpu.get(role, 0.0) + spent
            loop = ray.get(bench.traci_loop.remote(params, loop_tasks))
            results, service = pool.map("run_pair", params, loop_tasks)
            loops.append(loop["wall_s"])
            services.append(service.wall_s)
            same_returns = same_returns and loop["returns"] == [x for r in results for x in (r.r_plus, r.r_minus)]
        out["worker_peak_rss_mb"] = max(ray.get([a.peak_rss_mb.remote() for a in pool.actors]))
        out["simbench_peak_rss_mb"] = ray.get(bench.peak_rss_mb.remote())
    finally:
        pool.shutdown()
        ray.kill(bench)
    # scaling and efficiency from the same 2-worker iterations, so they cannot disagree:
    # scaling = 2 × efficiency₂ ÷ efficiency₁ ÷ rollout_busy_2_over_1 (efficiency₁ = 1-worker busy / wall)
    ranges["scaling_1_over_2"] = ratio_range([s.wall_s for s in one], [s.wall_s for s in two])
    ranges["parallel_efficiency"] = ratio_range([s.busy_s for s in two], [2 * s.wall_s for s in two])
    ranges["rollout_busy_2_over_1"] = ratio_range([s.busy_s for s in two], [s.busy_s for s in one])
    ranges["speedup_vs_traci_loop"] = ratio_range(loops, services)
    out["iteration_rollout_wall_s"] = {"1": float(np.median([s.wall_s for s in one])),
                                       "2": float(np.median([s.wall_s for s in two]))}
    out["traci_loop_pairs"] = len(loop_tasks)
    out["traci_loop_s"] = float(np.median(loops))
    out["traci_loop_service_s"] = float(np.median(services))
    out["traci_loop_same_returns"] = same_returns
    wall_two = sum(s.wall_s for s in two)
    # share of the machine's CPU (2 cores × the 2-worker maps' wall) each process role used
    out["process_cpu_share"] = {role: spent / (2 * wall_two) for role, spent in cpu.items()}

    quiet = {"ars.iterations": iterations, "eval.every": 0, "eval.episodes": 1, "checkpoint.every": 1000}
    silent = config.replace(**{**quiet, "logging.mcap": "none"})
    logged = config.replace(**{**quiet, "logging.mcap": "all", "logging.every": 1})
    walls_none, walls_all, overheads = [], [], []
    pool = WorkerPool(config, 2)
    try:
        with tempfile.TemporaryDirectory(prefix="ars-dist-bench-") as tmp:
            for rep in range(repeats):
                none_rows = _train_rows(silent, pool, Path(tmp), f"n{rep}")
                all_rows = _train_rows(logged, pool, Path(tmp), f"a{rep}")
                walls_none.append(float(np.mean([r["wall_s"] for r in none_rows])))
                walls_all.append(float(np.mean([r["wall_s"] for r in all_rows])))
                overheads.append(float(np.mean([1 - r["rollout_wall_s"] / r["wall_s"] for r in none_rows])))
    finally:
        pool.shutdown()
    ranges["driver_overhead"] = ratio_range(overheads, [1.0] * repeats)
    ranges["logging_cost"] = shifted(ratio_range(walls_all, walls_none), -1.0)
    out["iteration_wall_s"] = {"mcap_none": float(np.median(walls_none)), "mcap_all": float(np.median(walls_all))}
    out["driver_peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    for name, summary in ranges.items():
        out[name] = summary["median"]
    out["ranges"] = ranges
    if growth_rows is not None:
        out["growth"] = growth_rows
        out["growth"]["iteration_s_by_directions"] = _directions_growth(config, dim)
    out["goals"] = {
        "env_over_raw<=1.25": out["env_over_raw"] <= 1.25,
        "parallel_efficiency>=0.90": out["parallel_efficiency"] >= 0.90,
        "scaling_1_over_2>=1.85": out["scaling_1_over_2"] >= 1.85,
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


def run_env(config: Config, directions: tuple[int, ...] = (8, 32, 64, 128, 230), repeats: int = 3) -> dict[str, Any]:
    """The bench for any env (`workers.env`, e.g. a gymnasium MuJoCo task): one iteration's 2K rollouts
    (θ = 0) on 1 and 2 workers — rollouts/s, env steps/s, scaling, parallel efficiency — and the driver's
    own work per iteration as K grows, for this env's θ and for Humanoid's (17 × 376, Mania et al.'s
    largest K = 230), next to the rollout time that K costs at the measured rate."""
    out: dict[str, Any] = {"machine": _machine(), "config": config.name, "env": config.workers.env,
                           "directions": config.ars.directions}
    pool = WorkerPool(config, 2)
    one, two, steps = [], [], 0
    try:
        shape = theta_shape(pool.action_dim_for(config), len(pool.observation_names))
        tasks = pair_tasks(config, None, 0, ars.directions(config.seed, 0, config.ars.directions,
                                                           int(np.prod(shape))).reshape(-1, *shape))
        params = (np.zeros(shape), np.zeros(shape[-1]), np.ones(shape[-1]))
        pool.map("run_pair", params, tasks[:2])  # warm: both actors have built their env once
        for _ in range(repeats):  # 1 and 2 workers interleaved on one pool
            one.append(pool.map("run_pair", params, tasks, width=1)[1])
            results, stats = pool.map("run_pair", params, tasks)
            two.append(stats)
            steps = sum(r.steps for r in results)  # the same tasks every repeat
    finally:
        pool.shutdown()
    rollouts = 2 * config.ars.directions
    for workers, maps in ((1, one), (2, two)):
        wall = float(np.median([m.wall_s for m in maps]))
        out[f"workers_{workers}"] = {"rollout_wall_s": wall, "rollouts_per_s": rollouts / wall,
                                     "env_steps_per_s": steps / wall}
    ranges = {"scaling_1_over_2": ratio_range([m.wall_s for m in one], [m.wall_s for m in two]),
              "parallel_efficiency": ratio_range([m.busy_s for m in two], [2 * m.wall_s for m in two])}
    for name, summary in ranges.items():
        out[name] = summary["median"]
    out["ranges"] = ranges
    pair_s = out["workers_2"]["rollout_wall_s"] / config.ars.directions  # wall per direction on 2 workers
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


def measure(config: Config, episodes: int, growth: bool, repeats: int = 3) -> dict[str, Any]:
    """`ars-dist bench`: the platoon env's ratios (`run`) or any env's (`run_env`), on a local Ray of two
    CPUs started here, with the document's provenance."""
    from ars_dist.errors import BadInput
    from ars_dist.pool import ray_session

    platoon = config.workers.runs_platoon
    if platoon and config.scenario.begin:  # the raw-SUMO side runs its episodes from t = 0
        raise BadInput(f"scenario.begin: the bench times episodes from t = 0, got {config.scenario.begin:g}")
    if repeats < 1:
        raise BadInput(f"--repeats: at least 1 interleaved repeat, got {repeats}")
    if growth and not platoon:
        raise BadInput("--growth measures the platoon env (n, demand); workers.env is " + repr(config.workers.env))
    ray_session.start(None, 2)
    print("benchmarking (a few minutes)…", file=sys.stderr, flush=True)
    started = time.perf_counter()
    if platoon:
        result = run(config, episodes=episodes, growth=growth, repeats=repeats)
    else:
        result = run_env(config, repeats=repeats)
    result["provenance"] = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                                              {"config": config.sha256()})
    return result
