"""Side by side on one machine: this engine against the ARS a Gymnasium user would otherwise pick (issue 35).

    python -m tools.peers --task swimmer --seeds 0:4 --out results/peers/swimmer \
        [--impl engine,sb3,sb3-async,evotorch] [--iterations N] [--stop-at threshold|RETURN] [--evotorch-lr LR]

Every implementation trains a linear policy on the task of `configs/mujoco/<task>.yaml` with that file's
settings (N directions, b, α, ν, shift, the iteration budget): this engine (`ars-dist train` on 2 Ray
workers); sb3-contrib's ARS, in one process (`sb3`) and with `AsyncEval` on 2 processes (`sb3-async`),
observations normalised by `VecNormalize` (no reward normalisation, rl-zoo's setting); EvoTorch's PGPE on 2
Ray actors (`evotorch`), its closest ARS-like setting: symmetric pairs, population 2N, a fixed ν (stdev
learning rate 0), plain SGD on centred ranks (EvoTorch has no top-b nor σ_R scaling), with its own observation
normalisation, and each actor's env seeded at its first reset from the actor's generator (EvoTorch's own
resets are unseeded: they ignored the training seed; its runs still do not repeat bit for bit, as its actor
pool hands each half of the population to whichever actor is idle). Its centre learning rate is α unless
`--evotorch-lr` says otherwise: α read literally is not ARS's step: PGPE's gradient, Σ (u⁺ − u⁻)/2 · ν δ / N
over rank utilities u in [−0.5, 0.5], is in θ's units and carries the factor ν, which ARS's step α Σ (r⁺ − r⁻)
δ / (b σ_R) does not, so at the same α EvoTorch moves ν times as far or less (ν is 0.03 on HalfCheetah, 0.01
on Swimmer). Each run records the rate it used. Each run is a child process; the parent samples the PSS of its
whole process tree (Ray daemons and actors included) for the peak memory. Every `eval.every` iterations the
current policy runs on the config's validation seeds, and the final one on its test seeds; the training
wall-clock leaves these evaluations out. With `--stop-at`, a run ends at the first evaluation whose return
reaches it (`threshold`: Mania et al.'s for the task), and its test return is that policy's: what is measured
is the way to the threshold, and a run past it only adds wall time. One `IMPL/seed=N.json` per run
(resumable); the table is results_tables' `peers` kind.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

IMPLEMENTATIONS = ("engine", "sb3", "sb3-async", "evotorch")
REPO = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Task:
    """What every implementation is given: the env, ARS's settings and budget, the evaluation seeds."""

    config: str  # the config file every implementation reads its settings from
    env_id: str
    directions: int
    top: int
    step_size: float
    noise: float
    shift: float
    iterations: int
    eval_every: int
    eval_episodes: int
    validation_from: int
    test_from: int
    test_episodes: int = 10
    stop_at: float | None = None  # end a run at the first evaluation with at least this return

    @classmethod
    def from_config(cls, path: Path, iterations: int | None = None) -> Task:
        from ars_dist.config import load

        config = load(path)
        a = config.ars
        env_id = config.workers.env.removeprefix("gymnasium:")
        # named from the repository when inside it, so a run from another clone records the same task
        name = str(path.relative_to(REPO)) if path.is_relative_to(REPO) else str(path)
        return cls(name, env_id, a.directions, a.top_directions, a.step_size, a.noise, a.reward_shift,
                   iterations or a.iterations, config.eval.every, config.eval.episodes, config.eval.seeds_from,
                   config.seeds.test[0])

    def same_budget(self, recorded: dict[str, Any]) -> bool:
        """A recorded run's task is this one: every setting and budget equal, wherever its config file was
        (a clone at another path, or a run recorded with the file's absolute path)."""
        mine = {k: v for k, v in asdict(self).items() if k != "config"}
        return mine == {k: v for k, v in recorded.items() if k != "config"}

    def reached(self, eval_return: float) -> bool:
        return self.stop_at is not None and eval_return >= self.stop_at


class Reached(Exception):
    """Raised inside a library's training loop at the evaluation that reached `Task.stop_at`."""


class TrainClock:
    """Training wall-clock: evaluations run inside `paused()` and are left out."""

    def __init__(self) -> None:
        self.started, self.paused_s = time.perf_counter(), 0.0

    def elapsed(self) -> float:
        return time.perf_counter() - self.started - self.paused_s

    def paused(self, run: Callable[[], float]) -> float:
        t0 = time.perf_counter()
        try:
            return run()
        finally:
            self.paused_s += time.perf_counter() - t0


def mean_return(env_id: str, act: Callable[[np.ndarray], np.ndarray], seeds: list[int]) -> float:
    """The mean return of `act` over episodes reset with `seeds`, actions clipped to the action space (as every
    implementation here does)."""
    import gymnasium

    env = gymnasium.make(env_id)
    low, high = env.action_space.low, env.action_space.high
    totals = []
    for seed in seeds:
        x, _ = env.reset(seed=seed)
        total, done = 0.0, False
        while not done:
            x, r, terminated, truncated, _ = env.step(np.clip(act(np.asarray(x)), low, high).astype(np.float32))
            total += float(r)
            done = terminated or truncated
        totals.append(total)
    env.close()
    return float(np.mean(totals))


def _seeds(first: int, count: int) -> list[int]:
    return list(range(first, first + count))


# ---------------------------------------------------------------------------------------------- engine
def run_engine(task: Task, seed: int) -> dict[str, Any]:
    """`ars-dist train` as its own child process (with `eval.stop_at` for a stop); the curve from its metrics
    (wall − evaluation wall)."""
    from ars_dist.store.run_files import load_policy

    with tempfile.TemporaryDirectory(prefix="peers-engine-") as tmp:
        run = Path(tmp) / "run"
        stop = [] if task.stop_at is None else ["--set", f"eval.stop_at={task.stop_at!r}"]
        # this interpreter's ars_dist, not whatever `ars-dist` is on PATH (none, outside an activated venv)
        cmd = [sys.executable, "-m", "ars_dist.cli", "train", str(REPO / task.config), "--set", f"seed={seed}",
               "--set", f"ars.iterations={task.iterations}", "--set", "logging.mcap=none", *stop, "--out", str(run)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        curve, episodes, steps, wall = [], 0, 0, 0.0
        for line in (run / "metrics.jsonl").read_text().splitlines():
            row = json.loads(line)
            episodes += row["rollouts"]
            steps += row["decision_steps"]
            wall += row["wall_s"] - row.get("eval_wall_s", 0.0)
            if row.get("eval_return") is not None:
                curve.append({"iteration": row["iteration"], "episodes": episodes, "env_steps": steps,
                              "train_wall_s": wall, "eval_return": row["eval_return"]})
        policy = load_policy(run / "policy.npz")
        mean, std = policy.stats.mean_std()
        scaled = np.where(std > 1e-8, policy.theta / np.where(std > 1e-8, std, 1.0), 0.0)
        test = mean_return(task.env_id, lambda x: scaled @ (x - mean), _seeds(task.test_from, task.test_episodes))
    return {"curve": curve, "test_return": test, "env_steps": steps, "episodes": episodes, "train_wall_s": wall}


# ---------------------------------------------------------------------------------------------- sb3-contrib
def run_sb3(task: Task, seed: int, processes: int) -> dict[str, Any]:
    """sb3-contrib's ARS with Mania et al.'s settings (one process, or AsyncEval over `processes`)."""
    import gymnasium
    from sb3_contrib import ARS
    from sb3_contrib.common.vec_env import AsyncEval
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    def make() -> Any:
        return gymnasium.make(task.env_id)

    def make_normalised() -> Any:  # the training env, and each AsyncEval process's own copy (synced by ARS)
        return VecNormalize(DummyVecEnv([make]), norm_obs=True, norm_reward=False)

    env = make_normalised()
    model = ARS("LinearPolicy", env, n_delta=task.directions, n_top=task.top, learning_rate=task.step_size,
                delta_std=task.noise, alive_bonus_offset=-task.shift, zero_policy=True, seed=seed, verbose=0)
    curve: list[dict[str, Any]] = []
    validation = _seeds(task.validation_from, task.eval_episodes)

    def act(x: np.ndarray) -> np.ndarray:
        action, _ = model.predict(env.normalize_obs(x), deterministic=True)
        return np.asarray(action, dtype=np.float64)

    class EvalEvery(BaseCallback):
        def _on_step(self) -> bool:
            return True

        def _on_rollout_start(self) -> None:  # after the previous update: θ_j is the current policy
            done = model._n_updates
            if done and done % task.eval_every == 0 and (not curve or curve[-1]["iteration"] < done):
                curve.append({"iteration": done, "episodes": 2 * task.directions * done,
                              "env_steps": model.num_timesteps, "train_wall_s": clock.elapsed(),
                              "eval_return": clock.paused(lambda: mean_return(task.env_id, act, validation))})
                if task.reached(curve[-1]["eval_return"]):
                    raise Reached

    async_eval = AsyncEval([make_normalised] * processes, model.policy) if processes > 1 else None
    if async_eval is not None:  # ARS(seed=…) seeds only its own env: unseeded, each process resets at random
        async_eval.seed(seed)
    horizon = gymnasium.spec(task.env_id).max_episode_steps or 1000
    clock = TrainClock()  # from here: the processes' start is in process_wall_s, not in the training wall
    try:
        model.learn(total_timesteps=task.iterations * 2 * task.directions * horizon, callback=EvalEvery(),
                    async_eval=async_eval)
    except Reached:  # raised before the next candidates ran: θ, the steps and the counters are the evaluated ones
        if async_eval is not None:
            async_eval.close()
    wall, steps = (curve[-1]["train_wall_s"], curve[-1]["env_steps"]) if curve and task.reached(
        curve[-1]["eval_return"]) else (clock.elapsed(), model.num_timesteps)
    if not curve or curve[-1]["iteration"] < model._n_updates:
        curve.append({"iteration": model._n_updates, "episodes": 2 * task.directions * model._n_updates,
                      "env_steps": steps, "train_wall_s": wall,
                      "eval_return": mean_return(task.env_id, act, validation)})
    test = mean_return(task.env_id, act, _seeds(task.test_from, task.test_episodes))
    return {"curve": curve, "test_return": test, "env_steps": steps, "episodes": 2 * task.directions * model._n_updates,
            "train_wall_s": wall}


# ---------------------------------------------------------------------------------------------- EvoTorch
def _first_reset_seeded(env_id: str) -> Callable[..., Any]:
    """A GymNE env maker whose env seeds its first reset from numpy's global generator. EvoTorch resets its
    envs with no seed, and gymnasium then draws OS entropy, whatever the training seed. EvoTorch seeds each
    actor's numpy from the driver's generators, which run_evotorch seeds."""
    import gymnasium as gym

    class FirstResetSeeded(gym.Wrapper):  # defined here so Ray ships it by value to EvoTorch's actors
        def __init__(self, env: Any) -> None:
            super().__init__(env)
            self._first = True

        def reset(self, *, seed: int | None = None, options: dict | None = None) -> Any:
            if seed is None and self._first:
                seed = int(np.random.randint(2**31 - 1))
            self._first = False
            return self.env.reset(seed=seed, options=options)

    return lambda **kwargs: FirstResetSeeded(gym.make(env_id, **kwargs))


def run_evotorch(task: Task, seed: int, actors: int, center_lr: float) -> dict[str, Any]:
    """EvoTorch's PGPE in its closest ARS-like setting on `actors` Ray actors, its centre moved by SGD at
    `center_lr`."""
    import ray
    import torch
    from evotorch.algorithms import PGPE
    from evotorch.neuroevolution import GymNE

    # the global generators, not problem.manual_seed: with its own generator EvoTorch 0.6.1's actors call
    # problem.seed(), which GymNE does not have (AttributeError); the actors' seeds derive from these
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    if actors > 1:  # a private local Ray (not a cluster named by RAY_ADDRESS), as the engine starts its own
        ray.init(address="local", num_cpus=actors, include_dashboard=False, log_to_driver=False)
    problem = GymNE(env=_first_reset_seeded(task.env_id), network="Linear(obs_length, act_length, bias=False)",
                    observation_normalization=True, num_episodes=1, decrease_rewards_by=task.shift or None,
                    initial_bounds=(0.0, 0.0), num_actors=actors if actors > 1 else None)
    searcher = PGPE(problem, popsize=2 * task.directions, center_learning_rate=center_lr,
                    stdev_learning_rate=0.0, stdev_init=task.noise, optimizer="sgd", ranking_method="centered",
                    symmetric=True, center_init=0.0, stdev_max_change=None)
    clock, curve, steps = TrainClock(), [], 0
    validation = _seeds(task.validation_from, task.eval_episodes)

    def act(x: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            out = policy(torch.as_tensor(x, dtype=torch.float32))
        return out.numpy().astype(np.float64)

    for j in range(1, task.iterations + 1):
        searcher.step()
        steps = int(problem.status.get("total_interaction_count", 0))
        if j % task.eval_every == 0 or j == task.iterations:
            policy = problem.to_policy(searcher.status["center"])
            curve.append({"iteration": j, "episodes": 2 * task.directions * j, "env_steps": steps,
                          "train_wall_s": clock.elapsed(),
                          "eval_return": clock.paused(lambda: mean_return(task.env_id, act, validation))})
            if task.reached(curve[-1]["eval_return"]):
                break
    wall = curve[-1]["train_wall_s"] if curve and task.reached(curve[-1]["eval_return"]) else clock.elapsed()
    episodes = curve[-1]["episodes"] if curve else 2 * task.directions * task.iterations
    policy = problem.to_policy(searcher.status["center"])
    test = mean_return(task.env_id, act, _seeds(task.test_from, task.test_episodes))
    if actors > 1:
        problem.kill_actors()
        ray.shutdown()
    return {"curve": curve, "test_return": test, "env_steps": steps, "episodes": episodes, "train_wall_s": wall,
            "env_resets": "seeded"}  # runs without this key reset their envs from OS entropy


def settings(impl: str, task: Task, evotorch_lr: float | None) -> dict[str, float]:
    """What a run of `impl` was given beyond the task (recorded in its file; a rerun must match it)."""
    if impl != "evotorch":
        return {}
    return {"center_learning_rate": task.step_size if evotorch_lr is None else evotorch_lr}


def chosen_rate(folder: Path | str, threshold: float) -> float:
    """EvoTorch's centre learning rate a tuning chose (`folder/lr=X/evotorch/seed=N.json`, validation returns
    only): of the candidates that reach `threshold`, the one in fewest episodes (then the higher last return);
    if none does, the highest last validation return."""
    paths = sorted(Path(folder).glob("*/evotorch/seed=*.json"))
    runs = [json.loads(p.read_text()) for p in paths]
    if not runs:
        raise ValueError(f"{folder}: no lr=X/evotorch/seed=N.json")
    unnamed = [str(p) for p, r in zip(paths, runs, strict=True) if "center_learning_rate" not in r.get("settings", {})]
    if unnamed:
        raise ValueError(f"{unnamed[0]}: records no center_learning_rate (a run from before --evotorch-lr)")

    def rank(r: dict[str, Any]) -> tuple[float, float]:
        hit = next((p["episodes"] for p in r["curve"] if p["eval_return"] >= threshold), math.inf)
        return hit, -r["curve"][-1]["eval_return"]

    return float(min(runs, key=rank)["settings"]["center_learning_rate"])


def run(impl: str, task: Task, seed: int, given: dict[str, float]) -> dict[str, Any]:
    if impl == "engine":
        return run_engine(task, seed)
    if impl in ("sb3", "sb3-async"):
        return run_sb3(task, seed, 2 if impl == "sb3-async" else 1)
    return run_evotorch(task, seed, 2, given["center_learning_rate"])


# ---------------------------------------------------------------------------------------------- memory
def tree_pss_mb(root: int) -> float:
    """PSS of `root` and every descendant (shared pages counted once across them), in MB."""
    from ars_dist.pool.orphan_reaper import descendants

    total_kb = 0
    for pid in [root, *descendants(root)]:
        try:
            for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
                if line.startswith("Pss:"):
                    total_kb += int(line.split()[1])
                    break
        except (OSError, ValueError):
            continue
    return total_kb / 1024


def supervised(cmd: list[str]) -> tuple[int, float]:
    """Run `cmd`, sampling its process tree's PSS every 0.25 s: (exit code, peak MB)."""
    proc = subprocess.Popen(cmd)
    peak, stop = [0.0], threading.Event()

    def sample() -> None:
        while not stop.wait(0.25):
            peak[0] = max(peak[0], tree_pss_mb(proc.pid))

    watcher = threading.Thread(target=sample, daemon=True)
    watcher.start()
    code = proc.wait()
    stop.set()
    watcher.join()
    return code, peak[0]


def _seed_range(text: str) -> list[int]:
    first, _, last = text.partition(":")
    try:
        seeds = list(range(int(first), int(last or first) + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seeds {text}: expected FIRST:LAST, e.g. 0:4") from None
    if not seeds:
        raise argparse.ArgumentTypeError(f"--seeds {text}: no seed in the range")
    return seeds


def parse(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m tools.peers", description=__doc__.split("\n")[0])
    p.add_argument("--task", required=True, help="swimmer, halfcheetah, … (configs/mujoco/TASK.yaml) or a config file")
    p.add_argument("--seeds", type=_seed_range, required=True, help="training seeds FIRST:LAST")
    p.add_argument("--impl", default=",".join(IMPLEMENTATIONS),
                   help=f"comma-separated, of {', '.join(IMPLEMENTATIONS)}")
    p.add_argument("--iterations", type=int, help="override the config's ARS iterations (a shorter budget)")
    p.add_argument("--stop-at", help="end a run at the first evaluation with at least this return "
                   "('threshold': Mania et al.'s for the task)")
    p.add_argument("--evotorch-lr", type=float, help="EvoTorch's centre learning rate (default: the config's α)")
    p.add_argument("--out", type=Path, required=True, help="folder: IMPL/seed=N.json per run")
    p.add_argument("--one", help=argparse.SUPPRESS)  # IMPL:SEED:FILE, a supervised child's own run
    args = p.parse_args(argv)
    args.impl = [i.strip() for i in args.impl.split(",") if i.strip()]
    unknown = [i for i in args.impl if i not in IMPLEMENTATIONS]
    if unknown:
        p.error(f"--impl {unknown[0]}: not one of {', '.join(IMPLEMENTATIONS)}")
    named = REPO / "configs" / "mujoco" / f"{args.task}.yaml"
    args.config = named if named.is_file() else Path(args.task)
    if not args.config.is_file():
        p.error(f"--task {args.task}: neither configs/mujoco/{args.task}.yaml nor a config file")
    if args.evotorch_lr is not None and not (math.isfinite(args.evotorch_lr) and args.evotorch_lr > 0):
        p.error(f"--evotorch-lr must be a positive number, got {args.evotorch_lr}")
    if args.iterations is not None and args.iterations < 1:
        p.error(f"--iterations must be ≥ 1, got {args.iterations}")
    if args.stop_at is not None and args.stop_at != "threshold":
        try:
            value = float(args.stop_at)
        except ValueError:
            value = float("nan")
        if not math.isfinite(value):  # nan would never be reached
            p.error(f"--stop-at {args.stop_at}: expected 'threshold' or a return, e.g. 325")
        args.stop_at = value
    return args


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parse(argv)
    task = Task.from_config(args.config.resolve(), args.iterations)
    if args.stop_at == "threshold":
        from tools.results_tables import MANIA_TABLE1

        family = task.env_id.split("-")[0]
        if family not in MANIA_TABLE1:
            print(f"--stop-at threshold: {task.env_id} has no threshold in Mania et al.'s Table 1", file=sys.stderr)
            return 2
        args.stop_at = float(MANIA_TABLE1[family][0])
    if args.stop_at is not None:
        task = replace(task, stop_at=args.stop_at)
    if args.one:  # the child: one run, its result to the file the parent named
        impl, seed, path = args.one.split(":", 2)
        Path(path).write_text(json.dumps(run(impl, task, int(seed), settings(impl, task, args.evotorch_lr))))
        return 0
    from ars_dist.store import provenance
    from ars_dist.store.run_files import atomic_write_bytes, json_text

    command = ["python", "-m", "tools.peers", *argv]
    # seed by seed, every implementation in turn: a run cut short leaves the same seeds for each
    for seed in args.seeds:
        for impl in args.impl:
            path = args.out / impl / f"seed={seed}.json"
            given = settings(impl, task, args.evotorch_lr)
            if path.exists():  # resumable: a finished run is kept, if it ran this task on this budget
                recorded = json.loads(path.read_text())
                if not task.same_budget(recorded.get("task") or {}):
                    print(f"{path}: ran another task or budget (its 'task' differs); use another --out",
                          file=sys.stderr)
                    return 2
                # runs from before settings were recorded ran EvoTorch at α
                if recorded.get("settings", settings(impl, task, None)) != given:
                    print(f"{path}: ran with other settings ({recorded.get('settings')}, not {given}); "
                          "use another --out", file=sys.stderr)
                    return 2
                if impl == "evotorch" and recorded.get("env_resets") != "seeded":  # not repeatable, not kept
                    print(f"{path}: ran before EvoTorch's env resets were seeded (no env_resets: seeded); "
                          "use another --out", file=sys.stderr)
                    return 2
                continue
            path.parent.mkdir(parents=True, exist_ok=True)
            with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as tmp:
                child = Path(tmp.name)
            t0 = time.perf_counter()
            code, peak = supervised([sys.executable, "-m", "tools.peers", *argv, "--one", f"{impl}:{seed}:{child}"])
            if code != 0:
                print(f"{impl} seed {seed}: the run failed (exit {code})", file=sys.stderr)
                return 1
            result = json.loads(child.read_text())
            child.unlink()
            wall = time.perf_counter() - t0
            doc = {"implementation": impl, "task": asdict(task), "settings": given, "seed": seed, **result,
                   "peak_pss_mb": round(peak, 1), "process_wall_s": round(wall, 1),
                   "provenance": provenance.collect(command, wall, {})}
            atomic_write_bytes(path, json_text(doc).encode())
            print(f"{impl} seed {seed}: test return {result['test_return']:.1f}, "
                  f"{result['env_steps'] / max(result['train_wall_s'], 1e-9):.0f} env steps/s, peak {peak:.0f} MB",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
