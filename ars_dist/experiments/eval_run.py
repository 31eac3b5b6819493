"""`ars-dist eval`'s decisions: what is evaluated (a run, policy file, checkpoint or a config alone), by which
controllers, on which seeds, every input checked before Ray starts (`plan`); then the episodes (`run`)."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ars_dist import config as config_mod
from ars_dist.algo import mlp_policy
from ars_dist.algo.policy import theta_shape
from ars_dist.errors import BadInput
from ars_dist.experiments import evaluation
from ars_dist.experiments.train_run import check_inputs_unchanged
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import mlp_files, provenance, run_files, snapshots
from ars_dist.store.out_paths import not_a_file_read, writable_file
from ars_dist.store.trust import check_trusted

MAX_EPISODES = 100_000


@dataclass(frozen=True)
class EvalRequest:
    """The eval command's arguments, as the user gave them."""

    target: Path
    overrides: list[str]
    controllers: str | None = None
    policies: tuple[str, ...] = ()  # LABEL=FILE
    seeds: str | None = None  # FIRST:LAST
    split: str = "test"
    episodes: int | None = None
    allow_train_seeds: bool = False
    force: bool = False
    trust: bool = False
    json_out: Path | None = None


@dataclass(frozen=True)
class EvalPlan:
    config: config_mod.Config
    snapshot: run_files.PolicySnapshot | None  # None: a config alone, baselines only
    controllers: list[str]
    external: dict[str, mlp_policy.MLPSpec]
    seeds: list[int]

    def summary(self) -> dict[str, Any]:
        return {"command": "eval", "controllers": self.controllers, "seeds": [self.seeds[0], self.seeds[-1]],
                "config_sha256": self.config.sha256()}


def plan(req: EvalRequest) -> EvalPlan:
    config, snapshot = _target(req)
    external = load_external(req.policies)
    try:
        controllers = evaluation.choose_controllers(config, req.controllers, list(external), snapshot is not None)
    except ValueError as err:
        raise BadInput(str(err)) from None
    seeds = eval_seeds(req, config)
    if req.json_out is not None:
        writable_file(req.json_out, "--json")
        not_a_file_read(req.json_out, [req.target] + [Path(p.split("=", 1)[1]) for p in req.policies])
    return EvalPlan(config, snapshot, controllers, external, seeds)


def _target(req: EvalRequest) -> tuple[config_mod.Config, run_files.PolicySnapshot | None]:
    """A config file alone, or the policy of a run, policy file or checkpoint (with --set applied)."""
    if req.target.suffix in (".yaml", ".yml") and not req.target.is_dir():
        return config_mod.load(req.target, req.overrides), None
    snapshot = snapshots.load_snapshot(req.target)
    run_dir = next((p for p in (req.target, req.target.parent, req.target.parent.parent)
                    if (p / run_files.INPUTS_FILE).is_file()), None)  # a run, its policy or a checkpoint
    config = snapshot.config if run_dir is None else run_files.relocated(run_dir, snapshot.config)
    if req.overrides:
        config = config.replace(**config_mod.parse_overrides(req.overrides))
    check_trusted(config, req.target, req.overrides, req.trust)
    if run_dir is not None:
        check_inputs_unchanged(run_dir, config, req.force, "evaluate")
    return config, snapshot


def parse_seeds(text: str) -> list[int]:
    first, sep, last = text.partition(":")
    try:
        a, b = int(first), int(last)
    except ValueError:
        raise BadInput(f"--seeds expects FIRST:LAST (integers), got '{text}'") from None
    if not sep or b < a or a < 0:
        raise BadInput(f"--seeds expects FIRST:LAST with 0 ≤ FIRST ≤ LAST, got '{text}'")
    if b - a >= MAX_EPISODES:
        raise BadInput(f"--seeds {text}: at most {MAX_EPISODES} episodes per evaluation")
    return list(range(a, b + 1))


def eval_seeds(req: EvalRequest, config: config_mod.Config) -> list[int]:
    """`--seeds`, else the first `--episodes` seeds of the `--split` range; training seeds refused."""
    if not req.seeds:
        try:
            return evaluation.split_seeds(config, req.split, req.episodes or config.eval.episodes)
        except ValueError as err:
            raise BadInput(f"--episodes: {err}") from None
    seeds = parse_seeds(req.seeds)
    lo, hi = config.seeds.train
    if seeds[0] <= hi and lo <= seeds[-1] and not req.allow_train_seeds:
        v, t = config.seeds.validation, config.seeds.test
        raise BadInput(f"--seeds {req.seeds} overlaps the training range {lo}–{hi} (validation {v[0]}–{v[1]}, "
                       f"test {t[0]}–{t[1]}); pass --allow-train-seeds to evaluate on training seeds anyway")
    return seeds


def load_external(policies: tuple[str, ...]) -> dict[str, mlp_policy.MLPSpec]:
    """`--policy LABEL=FILE` → {label: MLPSpec}, each file read and checked before any Ray start."""
    external: dict[str, mlp_policy.MLPSpec] = {}
    for item in policies:
        label, sep, file = item.partition("=")
        if not sep or not file:
            raise BadInput(f"--policy expects LABEL=FILE, got '{item}'")
        known = config_mod.CONTROLLERS
        if not mlp_policy.LABEL_PATTERN.match(label) or label in known or label in external:
            raise BadInput(f"--policy: label '{label}' must be new (not {', '.join(known)}) and match "
                           f"{mlp_policy.LABEL_PATTERN.pattern}")
        try:
            external[label] = mlp_files.load(Path(file))
        except mlp_policy.MLPFileError as err:
            raise BadInput(str(err)) from None
    return external


def check_shapes(plan: EvalPlan, pool: WorkerPool, target: Path) -> None:
    """θ and every policy file fit the env the config builds (asked of a worker, which builds it)."""
    config = plan.config
    expected = pool.observation_names_for(config)
    shape = theta_shape(pool.action_dim_for(config), len(expected))
    if plan.snapshot is not None and plan.snapshot.theta.shape != shape:
        scenario = f" (n = {config.scenario.platoon.hdvs} HDVs)" if config.workers.runs_platoon else ""
        raise BadInput(f"{target}: θ has shape {plan.snapshot.theta.shape} but this config's env needs {shape}: "
                       f"{len(expected)} observations{scenario}, {pool.action_dim_for(config)} action(s)")
    for label, spec in plan.external.items():
        if list(spec.observation_names) != expected:
            raise BadInput(f"--policy {label}: the file's observation layout ({len(spec.observation_names)} values) "
                           f"is not this scenario's ({len(expected)}: n = {config.scenario.platoon.hdvs} HDVs)")


def run(plan: EvalPlan, pool: WorkerPool, target: Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """(results per controller, the `eval --json` document with its provenance)."""
    check_shapes(plan, pool, target)
    params = plan.snapshot.params() if plan.snapshot is not None else None
    started = time.perf_counter()
    results = evaluation.evaluate(pool, plan.controllers, plan.seeds, params, external=plan.external)
    doc = evaluation.report(plan.config, plan.seeds, results)
    doc["provenance"] = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                                           {"config": plan.config.sha256()})
    return results, doc
