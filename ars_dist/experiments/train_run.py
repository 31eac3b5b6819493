"""`ars-dist train`'s decisions: a new run in a fresh folder, or a run continued from its latest intact
checkpoint, every input checked before Ray starts (`plan`), then the training itself (`start`)."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ars_dist import config as config_mod
from ars_dist.errors import BadInput
from ars_dist.experiments.trainer import TrainState, train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import checkpoints, run_files, run_lock
from ars_dist.store.out_paths import writable_folder
from ars_dist.store.trust import check_trusted


@dataclass(frozen=True)
class TrainPlan:
    config: config_mod.Config
    out: Path
    checkpoint: checkpoints.Checkpoint | None = None  # set when resuming
    changes: list[tuple[str, Any, Any]] = field(default_factory=list)  # config keys changed since it (--force)

    def summary(self) -> dict[str, Any]:
        """What a dry run prints."""
        name = self.checkpoint.path.name if self.checkpoint is not None and self.checkpoint.path else None
        return {"command": "train", "out": str(self.out), "config_sha256": self.config.sha256(),
                "resume_from": name}


def plan(config_path: Path | None, overrides: list[str], out: Path | None, resume: Path | None,
         force: bool = False, trust: bool = False, dry_run: bool = False) -> TrainPlan:
    """Every check of a training request. A resumed run's folder is locked here unless `dry_run` (before it
    is read, so a second writer is refused, not interleaved); a new one's by `claim`, once the env passed."""
    if resume is None:
        return _plan_new(config_path, overrides, out)
    if out is not None:
        raise BadInput("--out and --resume exclude each other (a resumed run stays in its directory)")
    run_files.RunDir.open(resume)  # a run directory at all, before anything is created in it
    if not dry_run:
        run_lock.hold(resume, "--resume")
    return _plan_resume(resume, config_path, overrides, force, trust)


def _plan_new(config_path: Path | None, overrides: list[str], out: Path | None) -> TrainPlan:
    if config_path is None:
        raise BadInput("train needs a CONFIG (or --resume RUN_DIR)")
    config = config_mod.load(config_path, overrides)
    out = out or run_files.default_run_dir(config)
    writable_folder(out, "--out")
    _check_empty(out)
    return TrainPlan(config, out)


def claim(plan: TrainPlan) -> None:
    """Become the only writer of a new run's folder (nothing is created in it before this)."""
    if plan.checkpoint is None:
        run_lock.hold(plan.out, "--out")
        _check_empty(plan.out)  # another run got there between the check and the lock


def _check_empty(out: Path) -> None:
    if not run_lock.is_only_lock(out):
        raise BadInput(f"run directory {out} already exists and is not empty (choose another --out)")


def _plan_resume(run_dir: Path, config_path: Path | None, overrides: list[str], force: bool,
                 trust: bool) -> TrainPlan:
    """The config is the run's own config.yaml (hand edits included) or CONFIG; one that differs from the
    checkpoint's is refused naming the first differing key, unless `force`."""
    ckpt = checkpoints.latest(run_dir)
    source = config_path if config_path is not None else run_dir / run_files.CONFIG_FILE
    try:
        config = config_mod.load(source, overrides)
    except config_mod.ConfigError as err:
        raise BadInput(f"{source}: {err}" if str(source) not in str(err) else str(err)) from None
    if config_path is None:
        check_trusted(config, source, overrides, trust)
    changes = config_mod.differences(ckpt.config, config)
    if changes and not force:
        key, old, new = changes[0]
        more = f" and {len(changes) - 1} more" if len(changes) > 1 else ""
        name = ckpt.path.name if ckpt.path is not None else "?"
        raise BadInput(f"{source} differs from checkpoint {name} at {key} ({old!r} → {new!r}){more}; "
                       "pass --force to resume with it (the change is recorded in metrics.jsonl)")
    check_inputs_unchanged(run_dir, config, force, "resume")
    return TrainPlan(config, run_dir, ckpt, changes)


def check_inputs_unchanged(run_dir: Path, config: config_mod.Config, force: bool, what: str) -> None:
    """A run pins the contents of the files its config names (inputs.json): a network, additional or route
    file edited since is refused naming it, unless `force`."""
    changed = run_files.changed_inputs(run_dir, config)
    if changed and not force:
        name, old, new = changed[0]
        now = "is gone" if new is None else f"changed (sha256 {str(old)[:12]}… → {new[:12]}…)"
        raise BadInput(f"{name} {now} since {run_dir} was trained; pass --force to {what} with it as it is now")


def start(plan: TrainPlan, pool: WorkerPool, progress: Callable[[dict[str, Any]], None]) -> TrainState:
    """Train to `config.ars.iterations`: a new run folder, or the resumed one with its later metrics rows
    dropped and its config rewritten."""
    state = None
    if plan.checkpoint is None:
        run = run_files.RunDir.create(plan.out, plan.config)
    else:
        state = TrainState.from_checkpoint(plan.checkpoint)
        dim = len(pool.observation_names_for(plan.config))
        if state.theta.shape[-1] != dim:  # before anything in the run is rewritten; θ is p or m × p
            raise BadInput(f"checkpoint {plan.checkpoint.path} has θ for {state.theta.shape[-1]} observations but "
                           f"this config's env observes {dim}")
        run = run_files.RunDir.open(plan.out)
        run.remove_stale_temp_files()
        dropped = run.truncate_metrics(state.iteration)
        run.write_config(plan.config)
        name = plan.checkpoint.path.name if plan.checkpoint.path else "?"
        print(f"resuming {plan.out} from {name} (iteration {state.iteration}; {dropped} later metrics rows "
              "dropped)", file=sys.stderr, flush=True)
    note = {"config_changed": {k: [old, new] for k, old, new in plan.changes}} if plan.changes else None
    return train(plan.config, pool, run, progress, state, note=note)


def progress_printer(total: int) -> Callable[[dict[str, Any]], None]:
    """One stderr line per iteration: reward, the last evaluation, throughput and time left."""
    last_eval = ["–"]

    def show(row: dict[str, Any]) -> None:
        if row["eval_energy_per_vehicle_wh"] is not None:
            last_eval[0] = f"{row['eval_energy_per_vehicle_wh']:.1f} Wh {row['eval_delay_per_vehicle_s']:.1f} s"
        elif row["eval_return"] is not None:
            last_eval[0] = f"return {row['eval_return']:.3f}"
        left = (total - row["iteration"]) * row["elapsed_s"] / max(row["iterations_this_session"], 1)
        eta = time.strftime("%M:%S", time.gmtime(left)) if left < 3600 else f"{left / 3600:.1f} h"
        print(f"iter {row['iteration']}/{total}  reward {row['reward_mean']:.2f}  eval {last_eval[0]}  "
              f"{row['rollouts_per_s']:.1f} rollouts/s  ETA {eta}", file=sys.stderr, flush=True)
    return show
