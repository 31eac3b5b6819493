"""Running a sweep on one shared pool of Ray actors: `sweep.parallel` cells' trainings in flight at once,
each followed by its evaluation; the baselines are evaluated once per scenario and MDP and shared."""

from __future__ import annotations

import json
import shutil
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.config import Config, differences
from ars_dist.experiments import evaluation
from ars_dist.experiments.sweep_dir import SweepDir
from ars_dist.experiments.sweep_grid import Cell, Sweep
from ars_dist.experiments.sweep_tables import write_tables
from ars_dist.experiments.trainer import TrainState, train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import checkpoints, provenance
from ars_dist.store.run_files import (
    POLICY_BEST_FILE,
    POLICY_FILE,
    RunDir,
    RunFileError,
    atomic_write_bytes,
    changed_inputs,
    json_text,
    load_policy,
)


def _baseline_key(config: Config) -> str:
    """Baselines depend on the scenario and MDP only, not on ARS or the training seed."""
    d = config.to_dict()
    return json.dumps({k: d[k] for k in ("scenario", "mdp", "baselines", "eval")}, sort_keys=True)


class SweepStopped(Exception):
    """Raised inside a cell's training when the sweep is interrupted (Ctrl-C)."""


def _evaluate(pool: WorkerPool, config: Config, controllers: list[str], seeds: list[int],
              params: tuple[np.ndarray, np.ndarray, np.ndarray], baselines: dict[str, Any],
              lock: threading.Lock) -> dict[str, Any]:
    """ARS with `params` and the baselines (shared by every cell of the same scenario and MDP) on `seeds`."""
    results = {}
    if "ars" in controllers:
        results["ars"] = evaluation.evaluate(pool, ["ars"], seeds, params, config)["ars"]
    others = [c for c in controllers if c != "ars"]
    if others:
        key = _baseline_key(config)
        with lock:
            cached = baselines.get(key)
        if cached is None:
            cached = evaluation.evaluate(pool, others, seeds, None, config)
            with lock:
                baselines[key] = cached
        results.update(cached)
    evaluation.improvement(results)
    return results


def run_cell(pool: WorkerPool, cell: Cell, out: Path, baselines: dict[str, Any], lock: threading.Lock,
             controllers: list[str], stop: threading.Event | None = None, split: str = "test",
             evaluate_in: dict[str, dict[str, Any]] | None = None, policy: str = "final") -> dict[str, Any]:
    cell_dir = SweepDir(out).cell(cell.cell_id)
    result_path = cell_dir / "result.json"
    if result_path.exists():  # checked against the cell's config by finished_cells
        result = json.loads(result_path.read_text())
        later = {label: o for label, o in (evaluate_in or {}).items() if label not in result.get("evaluated_in", {})}
        return _evaluate_later(pool, cell, cell_dir, result, later, controllers, baselines, lock) if later else result
    run_path = cell_dir / "run"
    cell_dir.mkdir(parents=True, exist_ok=True)
    run, state, resumed = _resumable(run_path, cell.config)

    def check(_row: dict[str, Any]) -> None:
        if stop is not None and stop.is_set():
            raise SweepStopped(cell.cell_id)

    check({})
    started = time.perf_counter()
    # a resumed cell's wall counts the iterations its earlier sessions ran too (their metrics rows)
    earlier_wall = 0.0 if state is None else sum(float(row.get("wall_s") or 0.0) for row in run.metrics_rows())
    state = train(cell.config, pool, run, check, state)
    seeds = evaluation.split_seeds(cell.config, split, cell.config.eval.episodes)
    chosen = {}
    if policy == "best" and state.best_eval is not None:
        chosen = {"policy": "best", "policy_iteration": state.best_eval["iteration"]}
        theta, stats = state.best_theta, state.best_stats
    else:
        chosen = {"policy": "final", "policy_iteration": state.iteration}
        theta, stats = state.theta, state.stats
    mean, std = stats.mean_std()
    params = (theta, mean, std)
    results = _evaluate(pool, cell.config, controllers, seeds, params, baselines, lock)
    extra = {}
    if evaluate_in:  # the same policy and seeds in each named setting (e.g. one fixed context each)
        extra["evaluated_in"] = {
            label: {"overrides": overrides,
                    "controllers": _evaluate(pool, cell.config.replace(**overrides), controllers, seeds, params,
                                             baselines, lock)}
            for label, overrides in evaluate_in.items()}
    result = {"cell": cell.cell_id, "values": cell.values, "config_sha256": cell.config.sha256(),
              "split": split, "seeds": seeds, **chosen, **resumed, "controllers": results, **extra,
              "learning_curve": run.learning_curve(),
              # per cell: a sweep resumed at a later commit keeps what made each cell
              "provenance": provenance.collect(provenance.command_line(),
                                               earlier_wall + time.perf_counter() - started,
                                               {cell.cell_id: cell.config.sha256()})}
    atomic_write_bytes(result_path, json_text(result, indent=1).encode())
    return result


def _resumable(run_path: Path, config: Config) -> tuple[RunDir, TrainState | None, dict[str, Any]]:
    """An interrupted cell's run folder and the state of its newest intact checkpoint, when that checkpoint
    was made with this cell's config and inputs: the cell continues from there (bit for bit, like
    `train --resume`), so a cell longer than a machine's session can be banked and finished later. Otherwise
    (no checkpoint, another config) the folder is removed and the cell trains from scratch. The third value goes
    into the cell's result: the iteration it resumed from and the commit that trained up to it."""
    if run_path.exists():
        try:
            ckpt = checkpoints.latest(run_path)
            usable = not differences(ckpt.config, config) and not changed_inputs(run_path, config)
        except (checkpoints.CheckpointError, RunFileError):
            usable = False
        if usable:
            run = RunDir.open(run_path)
            run.remove_stale_temp_files()
            run.truncate_metrics(ckpt.iteration)
            commit = checkpoints.written_at(ckpt)
            return run, TrainState.from_checkpoint(ckpt), {"resumed_from_iteration": ckpt.iteration,
                                                          **({"resumed_from_commit": commit} if commit else {})}
        shutil.rmtree(run_path)
    return RunDir.create(run_path, config), None, {}


def _evaluate_later(pool: WorkerPool, cell: Cell, cell_dir: Path, result: dict[str, Any],
                    settings: dict[str, dict[str, Any]], controllers: list[str], baselines: dict[str, Any],
                    lock: threading.Lock) -> dict[str, Any]:
    """An evaluate_in setting added to a sweep after a cell finished: the policy that cell evaluated (its
    policy_best.npz or policy.npz, the iteration its result names), on its seeds, in each new setting, kept
    in its result.json with a provenance of its own; nothing is retrained."""
    started = time.perf_counter()
    name = POLICY_BEST_FILE if result.get("policy") == "best" else POLICY_FILE
    snap = load_policy(cell_dir / "run" / name)
    if snap.iteration != result.get("policy_iteration", snap.iteration):
        raise RunFileError(f"{cell_dir / 'run' / name} is iteration {snap.iteration}, but {cell.cell_id}'s "
                           f"result.json evaluated iteration {result['policy_iteration']}")
    added = {label: {"overrides": overrides,
                     "controllers": _evaluate(pool, cell.config.replace(**overrides), controllers, result["seeds"],
                                              snap.params(), baselines, lock)}
             for label, overrides in settings.items()}
    made = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                              {cell.cell_id: cell.config.sha256()})
    result = result | {"evaluated_in": result.get("evaluated_in", {}) | {
        label: entry | {"provenance": made} for label, entry in added.items()}}
    atomic_write_bytes(cell_dir / "result.json", json_text(result, indent=1).encode())
    return result


def run(sweep: Sweep, pool: WorkerPool, out: Path) -> list[dict[str, Any]]:
    """Every cell (finished ones are read back), `sweep.parallel` trainings at a time on `pool`."""
    SweepDir(out).finished_cells(sweep)
    out.mkdir(parents=True, exist_ok=True)
    baselines: dict[str, Any] = {}
    lock = threading.Lock()
    stop = threading.Event()
    executor = ThreadPoolExecutor(max_workers=sweep.parallel)
    futures = [executor.submit(run_cell, pool, cell, out, baselines, lock, sweep.controllers, stop, sweep.split,
                               sweep.evaluate_in, sweep.policy) for cell in sweep.cells]
    try:
        results = [f.result() for f in futures]
    except BaseException:
        # Ctrl-C or a failed cell: the other trainings stop after their current iteration; the
        # finished cells keep their result.json, so a re-run continues from there.
        stop.set()
        executor.shutdown(wait=True, cancel_futures=True)
        raise
    executor.shutdown()
    write_tables(sweep, results, out)
    return results


def cell_provenance(results: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Each cell's commit, wall time and finish time (None for a cell finished before cells kept theirs)."""
    out = {}
    for res in results:
        prov = res.get("provenance") or {}
        out[res["cell"]] = {k: prov.get(k) for k in ("commit", "dirty", "wall_s", "finished_utc")}
    return out


def cells_summary(results: list[dict[str, Any]]) -> dict[str, Any]:
    """What the cells cost in all (their training and evaluation wall, summed) and the commits they ran at:
    honest for a sweep resumed across invocations, whose own wall_s counts only the last one."""
    cells = cell_provenance(results)
    walls = [c["wall_s"] for c in cells.values() if c["wall_s"] is not None]
    return {"cells_wall_s": round(sum(walls), 1), "cells_with_wall": len(walls),
            "cell_commits": sorted({c["commit"] for c in cells.values() if c["commit"]})}


def write_provenance(sweep: Sweep, results: list[dict[str, Any]], out: Path, wall_s: float) -> None:
    """provenance.json of the sweep folder: this invocation's, plus what every cell cost and ran at."""
    doc = provenance.collect(provenance.command_line(), wall_s,
                             {cell.cell_id: cell.config.sha256() for cell in sweep.cells})
    doc["note"] = ("wall_s is this invocation's: finished cells read back from an earlier run cost nothing; "
                   "cells_wall_s sums every cell's own wall time, cells gives each cell's commit and wall time")
    doc.update(cells_summary(results))
    doc["cells"] = cell_provenance(results)
    atomic_write_bytes(out / provenance.FILE, json_text(doc, indent=1).encode())


def run_and_record(sweep: Sweep, pool: WorkerPool, out: Path) -> list[dict[str, Any]]:
    """`run`, then the sweep folder's provenance.json with this invocation's wall time."""
    started = time.perf_counter()
    results = run(sweep, pool, out)
    write_provenance(sweep, results, out, time.perf_counter() - started)
    return results
