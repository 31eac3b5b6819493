"""Sweeps: train and evaluate a grid of configs on one shared pool of Ray actors, and tabulate them.

A sweep file names a base config, overrides for every cell, and a grid of dotted keys; each cell is
a training (several in flight at once on the same actors) followed by an evaluation of ARS and the
baselines on the same held-out seeds. A finished cell leaves `cells/<id>/result.json`, so a re-run
skips it. The table averages over the `seed` axis (the training seeds), as the paper does.
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import logging
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator
from pydantic import Field as PydanticField

from ars_dist.config import NAME_PATTERN, Config, ConfigError, Controller, from_dict, load, read_yaml
from ars_dist.experiments import evaluation, seed_stats
from ars_dist.experiments.trainer import train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import provenance
from ars_dist.store.run_files import CONFIG_FILE, RunDir, atomic_write_bytes, json_text

log = logging.getLogger(__name__)
SPLITS = ("test", "validation")


@dataclass(frozen=True)
class Cell:
    cell_id: str
    values: dict[str, Any]
    config: Config


@dataclass(frozen=True)
class Sweep:
    name: str
    base: Config
    cells: list[Cell]
    controllers: list[str]
    parallel: int
    split: str = "test"  # the seed range the cells are evaluated on: test (results) or validation (tuning)
    # label → dotted overrides: every cell's policy (and the baselines) also evaluated with them, e.g. one
    # policy trained over scenario.contexts evaluated in each fixed context
    evaluate_in: dict[str, dict[str, Any]] | None = None


def _cell_id(values: dict[str, Any]) -> str:
    def text(value: Any) -> str:
        if isinstance(value, dict):
            return "-".join(f"{k}{v}" for k, v in value.items())
        return str(value)

    parts = [f"{key.split('.')[-1]}={text(value)}" for key, value in values.items()]
    return "__".join(parts).replace("/", "-").replace(" ", "") or "base"


def _grid_overrides(items: list[str], grid: dict[str, Any]) -> dict[str, Any]:
    """`KEY=[v1, v2]` (YAML/JSON list) replaces or adds a grid axis, e.g. `seed=[0,1]` for fewer seeds."""
    out = dict(grid)
    for item in items:
        key, sep, text = item.partition("=")
        try:
            values = yaml.safe_load(text) if sep else None
        except yaml.YAMLError:
            values = None
        if not key or not isinstance(values, list) or not values:
            raise ConfigError(f"--grid expects KEY=[VALUE, …] with a non-empty list, got '{item}'")
        out[key] = values
    return out


class SweepFile(BaseModel):
    """The sweep file's contract (validated like a run config: unknown keys and bad values name the key)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)

    name: str | None = None
    base: str
    set: dict[str, Any] = {}
    grid: dict[str, Annotated[list[Any], PydanticField(min_length=1)]] = {}
    controllers: Annotated[list[Controller], PydanticField(min_length=1)] = [
        "ars", "idm", "glosa"]
    parallel: int = PydanticField(2, ge=1, le=1000)
    split: Literal["test", "validation"] = "test"
    evaluate_in: dict[str, dict[str, Any]] = {}

    @field_validator("name")
    @classmethod
    def _plain_name(cls, value: str | None) -> str | None:
        if value is not None and not NAME_PATTERN.match(value):
            raise ValueError(f"must be a plain name (letters, digits, '_', '.', '+', '-'; no path), got {value!r}")
        return value


def _sweep_error(path: Path, err: ValidationError) -> str:
    first = err.errors()[0]
    key = ".".join(str(p) for p in first["loc"])
    if first["type"] == "extra_forbidden":
        return f"unknown sweep key '{key}' in {path}"
    if first["type"] == "missing":
        return f"{path}: sweep key '{key}' is missing"
    msg = first["msg"].removeprefix("Value error, ")
    return f"{path}: sweep key '{key}': {msg}"


def _check_cells(path: Path, axes: dict[str, list[Any]], cells: list[Cell], controllers: list[str]) -> None:
    """The whole sweep before its first cell: two cells never share a folder (a value repeated on a grid
    axis, or two values that name alike), and every controller can drive every cell's env (IDM and GLOSA
    drive the platoon's ego)."""
    for key, values in axes.items():
        names = [_cell_id({key: v}) for v in values]
        repeated = next((n for n in names if names.count(n) > 1), None)
        if repeated is not None:
            raise ConfigError(f"{path}: sweep key 'grid.{key}': two values give the same cell folder ({repeated}); "
                              "each value may appear once")
    ids = [c.cell_id for c in cells]
    clash = next((i for i in ids if ids.count(i) > 1), None)
    if clash is not None:  # two axes whose keys end alike (ars.step_size, x.step_size)
        raise ConfigError(f"{path}: sweep key 'grid': the axes {', '.join(axes)} give two cells the folder "
                          f"cells/{clash}; grid keys must differ in their last part")
    rule_based = [c for c in controllers if c != "ars"]
    for cell in cells:
        if rule_based and not cell.config.workers.runs_platoon:
            raise ConfigError(f"{path}: sweep key 'controllers': {', '.join(rule_based)} need(s) the platoon env, "
                              f"and cell {cell.cell_id} runs workers.env {cell.config.workers.env}; use controllers: "
                              "[ars]")


def load_sweep(path: Path, overrides: list[str] | None = None, grid: list[str] | None = None) -> Sweep:
    data = read_yaml(path, "sweep file")
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: a sweep must be a YAML mapping")
    try:
        spec = SweepFile.model_validate(data)
    except ValidationError as err:
        raise ConfigError(_sweep_error(path, err)) from None
    base_path = (path.parent / spec.base).resolve()
    common = [f"{k}={json.dumps(v)}" for k, v in spec.set.items()] + list(overrides or [])
    base = load(base_path, common)
    axes = _grid_overrides(list(grid or []), dict(spec.grid))
    cells = []
    for combo in itertools.product(*axes.values()):
        values = dict(zip(axes.keys(), combo, strict=True))
        try:
            config = base.replace(**values)
        except ConfigError as err:
            raise ConfigError(f"{path}: grid cell {values}: {err}") from None
        cells.append(Cell(_cell_id(values), values, config))
    _check_cells(path, axes, cells, list(spec.controllers))
    for label, settings in spec.evaluate_in.items():
        if not NAME_PATTERN.match(label):
            raise ConfigError(f"{path}: evaluate_in label {label!r} must be a plain name")
        try:
            base.replace(**settings)
        except ConfigError as err:
            raise ConfigError(f"{path}: evaluate_in {label}: {err}") from None
    return Sweep(spec.name or path.stem, base, cells, list(spec.controllers), spec.parallel, spec.split,
                 dict(spec.evaluate_in) or None)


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
             evaluate_in: dict[str, dict[str, Any]] | None = None) -> dict[str, Any]:
    cell_dir = out / "cells" / cell.cell_id
    result_path = cell_dir / "result.json"
    if result_path.exists():
        return json.loads(result_path.read_text())  # checked against the cell's config by finished_cells
    run_path = cell_dir / "run"
    if run_path.exists():  # an interrupted cell: train it again from scratch (bit-identical anyway)
        import shutil

        shutil.rmtree(run_path)
    cell_dir.mkdir(parents=True, exist_ok=True)

    def check(_row: dict[str, Any]) -> None:
        if stop is not None and stop.is_set():
            raise SweepStopped(cell.cell_id)

    check({})
    started = time.perf_counter()
    run = RunDir.create(run_path, cell.config)
    state = train(cell.config, pool, run, check)
    seeds = evaluation.split_seeds(cell.config, split, cell.config.eval.episodes)
    mean, std = state.stats.mean_std()
    params = (state.theta, mean, std)
    results = _evaluate(pool, cell.config, controllers, seeds, params, baselines, lock)
    extra = {}
    if evaluate_in:  # the same policy and seeds in each named setting (e.g. one fixed context each)
        extra["evaluated_in"] = {
            label: {"overrides": overrides,
                    "controllers": _evaluate(pool, cell.config.replace(**overrides), controllers, seeds, params,
                                             baselines, lock)}
            for label, overrides in evaluate_in.items()}
    result = {"cell": cell.cell_id, "values": cell.values, "config_sha256": cell.config.sha256(),
              "split": split, "seeds": seeds, "controllers": results, **extra,
              "learning_curve": run.learning_curve(),
              # per cell: a sweep resumed at a later commit keeps what made each cell
              "provenance": provenance.collect(provenance.command_line(), time.perf_counter() - started,
                                               {cell.cell_id: cell.config.sha256()})}
    atomic_write_bytes(result_path, json_text(result, indent=1).encode())
    return result


SWEEP_FILES = {"cells", "results.json", "results.csv", "results.md", "provenance.json", "report", ".lock"}


def is_sweep_folder(out: Path) -> bool:
    """A folder a sweep may write: missing, empty, or one a sweep wrote (its cells/ and tables only)."""
    if not out.exists():
        return True
    names = {p.name for p in out.iterdir() if not (p.name.startswith(".") and p.name.endswith(".tmp"))} - {".lock"}
    return not names or ("cells" in names and names <= SWEEP_FILES)


def finished_cells(sweep: Sweep, out: Path) -> int:
    """How many cells a re-run will skip; refuses results made with another config (e.g. another --set)."""
    done = 0
    for cell in sweep.cells:
        path = out / "cells" / cell.cell_id / "result.json"
        if path.exists():
            try:
                sha = json.loads(path.read_text()).get("config_sha256")
                # The run's config.yaml read by this version: a field added since (with its default)
                # does not make an old cell look different.
                saved = path.parent / "run" / CONFIG_FILE
                sha = load(saved).sha256() if saved.exists() else sha
            except ConfigError as err:  # its config.yaml no longer loads: say why, not just "unreadable"
                raise ConfigError(f"finished cell {cell.cell_id}: {err}; remove the cell to train it again") from None
            except (OSError, ValueError):
                raise ConfigError(f"{path} is unreadable; remove it to train that cell again") from None
            if sha != cell.config.sha256():
                raise ConfigError(f"{path} was made with another config than this sweep's cell {cell.cell_id}; "
                                  "use another --out or remove it")
            done += 1
    return done


def run(sweep: Sweep, pool: WorkerPool, out: Path) -> list[dict[str, Any]]:
    """Every cell (finished ones are read back), `sweep.parallel` trainings at a time on `pool`."""
    finished_cells(sweep, out)
    out.mkdir(parents=True, exist_ok=True)
    baselines: dict[str, Any] = {}
    lock = threading.Lock()
    stop = threading.Event()
    executor = ThreadPoolExecutor(max_workers=sweep.parallel)
    futures = [executor.submit(run_cell, pool, cell, out, baselines, lock, sweep.controllers, stop, sweep.split,
                               sweep.evaluate_in) for cell in sweep.cells]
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


def _grid_point(values: dict[str, Any]) -> dict[str, Any]:
    """A cell's values without its training seed: the row of the table it averages into."""
    return {k: v for k, v in values.items() if k != "seed"}


def by_grid_point(results: list[dict[str, Any]]) -> list[tuple[dict[str, Any], list[dict[str, Any]]]]:
    """The cells grouped by grid point (their training seeds together), in the order the points first appear."""
    groups: dict[str, tuple[dict[str, Any], list[dict[str, Any]]]] = {}
    for r in results:  # keyed by JSON: grid values may be mappings (e.g. mdp.weights)
        point = _grid_point(r["values"])
        groups.setdefault(json.dumps(point, sort_keys=True), (point, []))[1].append(r)
    return list(groups.values())


def _cut_episodes(res: dict[str, Any]) -> int:
    """Episodes without the platoon across in one cell's result (a result.json from before the count:
    from its episodes)."""
    if "cut_episodes" in res:
        return int(res["cut_episodes"])
    return sum(1 for e in res.get("episodes", []) if not evaluation.crossed(e))


def table_rows(sweep: Sweep, results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per grid point without its training seed: per controller the mean over seeds of the
    per-cell means, and the spread over training seeds."""
    metrics = [("energy_per_vehicle_wh", "energy_wh"), ("delay_per_vehicle_s", "delay_s"),
               ("stops_per_vehicle", "stops"), ("stopped_per_vehicle_s", "stopped_s"), ("return", "return")]
    if any(res.get(key) for r in results for res in r["controllers"].values() for key in evaluation.EMISSION_METRICS):
        metrics += [("fuel_per_vehicle_g", "fuel_g"), ("co2_per_vehicle_g", "co2_g")]  # a combustion fleet
    rows = []
    for point, members in by_grid_point(results):
        row: dict[str, Any] = dict(point)
        row["training_seeds"] = len(members)
        for controller in sweep.controllers:
            for metric, short in metrics:
                vals = [m["controllers"][controller].get(metric) for m in members if controller in m["controllers"]]
                vals = [v for v in vals if v is not None]
                row[f"{controller}_{short}"] = float(np.mean(vals)) if vals else None
                if controller == "ars" and len(vals) > 1:
                    row[f"ars_{short}_std_over_seeds"] = float(np.std(vals, ddof=1))
            # episodes without the platoon across: out of the energy means (evaluation.summarise), counted here
            row[f"{controller}_cut_episodes"] = sum(
                _cut_episodes(m["controllers"][controller]) for m in members if controller in m["controllers"])
        for controller in sweep.controllers:  # after every controller's means: IDM is the reference
            if controller != "idm" and "idm" in sweep.controllers:
                for short in ("energy", "delay"):
                    unit = "wh" if short == "energy" else "s"
                    row[f"{controller}_{short}_saved_pct"] = evaluation.saved_pct(
                        row.get(f"idm_{short}_{unit}"), row.get(f"{controller}_{short}_{unit}"))
        if "ars" in sweep.controllers and "glosa" in sweep.controllers:
            row.update(versus_over_seeds(members, "ars", "glosa"))
        if "ars" in sweep.controllers and "idm" in sweep.controllers:
            crawl = seed_stats.crawl_fraction(seed_stats.seed_means(members, "ars", "delay_per_vehicle_s"),
                                              row.get("idm_delay_s"))
            row.update({f"ars_crawl_{k}": v for k, v in crawl.items()})
        rows.append(row)
    return rows


def versus_over_seeds(members: list[dict[str, Any]], a: str, b: str) -> dict[str, Any]:
    """a against a fixed controller b at one grid point, the training seed as the unit: the paired
    differences per training seed then over seeds (seed_stats.paired_over_seeds), P(a's run returns more
    than b) with its bootstrap CI, and the verdict on the return."""
    out = seed_stats.paired_over_seeds(members, a, b)
    p = seed_stats.probability_of_improvement(seed_stats.seed_means(members, a, "return"),
                                              seed_stats.seed_means(members[:1], b, "return"))
    out.update({f"p_{a}_over_{b}": p["p"], f"p_{a}_over_{b}_lo": p["lo"], f"p_{a}_over_{b}_hi": p["hi"]})
    out[f"{a}_vs_{b}_verdict"] = seed_stats.verdict(out[f"{a}_minus_{b}_return"], out[f"{a}_minus_{b}_return_ci95"],
                                                    out[f"{a}_minus_{b}_seeds"], a.upper(), b.upper())
    return out


def paired_one_policy(cell: dict[str, Any], a: str, b: str) -> dict[str, float | None]:
    """a − b per evaluation episode on the same seed (common random numbers) within ONE cell (one fixed
    policy): mean and 95 % CI half-width of the return, energy (both across) and delay over its test seeds.
    Across several training seeds use seed_stats.paired_over_seeds: their episodes are not independent."""
    out: dict[str, float | None] = {}
    for key, values in seed_stats.paired_per_seed(cell, a, b).items():
        st = evaluation.spread(values)
        out[f"{a}_minus_{b}_{key}"], out[f"{a}_minus_{b}_{key}_ci95"] = st["mean"], st["ci95"]
    return out


def weights_label(weights: dict[str, float]) -> tuple[float, str]:
    """ω1/ω2 as a number (to sort by) and as the paper's label ("6/1")."""
    return weights["energy"] / weights["delay"], f"{weights['energy']:g}/{weights['delay']:g}"


def measured_mdp(config: dict[str, Any]) -> Any:
    """The MDP a return is measured in: the config's mdp section resolved (defaults filled in, so a config
    written before a key existed compares equal), without the policy's base controller (not the reward's)."""
    return from_dict(config).mdp.model_copy(update={"base_controller": "none"})


def cells_by_weights(results_json: Path) -> dict[str, list[dict[str, Any]]]:
    """A finished weights sweep's cells by ω1/ω2 label, each with its stored config's measured MDP ('mdp')."""
    by_label: dict[str, list[dict[str, Any]]] = {}
    for cell in json.loads(results_json.read_text())["cells"]:
        config = yaml.safe_load((results_json.parent / "cells" / cell["cell"] / CONFIG_FILE).read_text())
        by_label.setdefault(weights_label(cell["values"]["mdp.weights"])[1], []).append(
            {**cell, "mdp": measured_mdp(config)})
    return by_label


def evaluated_weights(path: Path, doc: Any) -> dict[str, float]:
    """The ω an `ars-dist eval --json` document (read from `path`) was evaluated at, as plotted and tabled
    against ω1/ω2: ValueError when it has none or its delay weight is 0 (no ratio)."""
    weights: Any = doc
    for key in ("config", "mdp", "weights"):
        weights = weights.get(key) if isinstance(weights, dict) else None
    numbers = isinstance(weights, dict) and all(
        isinstance(weights.get(k), (int, float)) and not isinstance(weights.get(k), bool) for k in ("energy", "delay"))
    if not numbers:
        raise ValueError(f"{path} has no config.mdp.weights with energy and delay (not an `ars-dist eval --json` "
                         "document)")
    if weights["delay"] <= 0:
        raise ValueError(f"{path} is evaluated at mdp.weights.delay = {weights['delay']}: no ω1/ω2 to place it at")
    return weights


def check_beside_sweep(path: Path, doc: dict[str, Any], by_label: dict[str, list[dict[str, Any]]],
                       sweep: Path) -> None:
    """An `ars-dist eval --json` document (read from `path`) stands beside a weights sweep only if the
    sweep has cells at its ω, evaluated on the same measured MDP and seeds: else ValueError."""
    label = weights_label(evaluated_weights(path, doc))[1]
    if not isinstance(doc.get("seeds"), list):
        raise ValueError(f"{path} has no 'seeds' list (not an `ars-dist eval --json` document)")
    cells = by_label.get(label)
    if not cells:
        raise ValueError(f"{path} is evaluated at ω {label}, where {sweep} has no cell")
    mdp = measured_mdp(doc["config"])
    for cell in cells:
        if cell["mdp"] != mdp or cell["seeds"] != doc["seeds"]:
            raise ValueError(f"{path} is not evaluated on the MDP and seeds of {sweep}'s cell {cell['cell']}")


def write_tables(sweep: Sweep, results: list[dict[str, Any]], out: Path) -> list[dict[str, Any]]:
    rows = table_rows(sweep, results)
    atomic_write_bytes(out / "results.json", json_text({"sweep": sweep.name, "rows": rows, "cells": results},
                                                       indent=1).encode())
    columns = list(dict.fromkeys(k for row in rows for k in row))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns)
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_bytes(out / "results.csv", buffer.getvalue().encode())
    atomic_write_bytes(out / "results.md", markdown(sweep, rows).encode())
    return rows


def markdown(sweep: Sweep, rows: list[dict[str, Any]]) -> str:
    # the grid point's keys come first in a row, then "training_seeds" (table_rows); a key may itself start
    # with a controller's name (ars.step_size) or be a whole section (ars), so no name filter is used
    axes = list(itertools.takewhile(lambda k: k != "training_seeds", rows[0])) if rows else []
    if rows and all(row.get(f"{c}_energy_wh") is None and row.get(f"{c}_delay_s") is None
                    for row in rows for c in sweep.controllers):  # an env without vehicles: returns only
        head = axes + ["seeds"] + [f"{c} return" for c in sweep.controllers]
        lines = [f"# Sweep {sweep.name}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for row in rows:
            values = [row[a] if not isinstance(row[a], dict) else "/".join(map(str, row[a].values())) for a in axes]
            returns = [f"{row[f'{c}_return']:.1f}" if row.get(f"{c}_return") is not None else "–"
                       for c in sweep.controllers]
            lines.append("| " + " | ".join([*map(str, values), str(row["training_seeds"]), *returns]) + " |")
        return "\n".join([*lines, "", f"Mean over training seeds, evaluated on the {sweep.split} seeds."]) + "\n"
    head = axes + ["seeds"]
    emissions = any(f"{c}_fuel_g" in row for row in rows for c in sweep.controllers)
    stops = any(row.get(f"{c}_stops") is not None for row in rows for c in sweep.controllers)
    stopped = any(row.get(f"{c}_stopped_s") is not None for row in rows for c in sweep.controllers)
    for c in sweep.controllers:
        head += [f"{c} energy/veh (Wh)", f"{c} delay/veh (s)"] + ([f"{c} stops/veh"] if stops else []) + (
            [f"{c} stopped/veh (s)"] if stopped else []) + [f"{c} cut"]
        if emissions:
            head += [f"{c} fuel/veh (g)", f"{c} CO2/veh (g)"]
        if c != "idm" and "idm" in sweep.controllers:
            head += [f"{c} energy saved", f"{c} delay saved"]
    paired = "ars" in sweep.controllers and "glosa" in sweep.controllers
    crawl = any(row.get("ars_crawl_k") is not None for row in rows)
    if crawl:
        head += ["ARS crawls (seeds)"]
    if paired:
        head += ["ARS − GLOSA return", "ARS − GLOSA energy (Wh)", "ARS − GLOSA delay (s)", "P(ARS > GLOSA)",
                 "verdict"]
    lines = [f"# Sweep {sweep.name}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]

    def fmt(x: Any, pct: bool = False) -> str:
        if x is None:
            return "–"
        if isinstance(x, dict):
            return "/".join(str(v) for v in x.values())
        return f"{x:.1f}%" if pct else (f"{x:.2f}" if isinstance(x, float) else str(x))

    for row in rows:
        cells = [fmt(row[a]) for a in axes] + [str(row["training_seeds"])]
        for c in sweep.controllers:
            cut = row.get(f"{c}_cut_episodes") or 0
            cells += [fmt(row.get(f"{c}_energy_wh")) + (" †" if cut else ""), fmt(row.get(f"{c}_delay_s"))]
            cells += [fmt(row.get(f"{c}_stops"))] if stops else []
            cells += [fmt(row.get(f"{c}_stopped_s"))] if stopped else []
            cells.append(str(cut))
            if emissions:
                cells += [fmt(row.get(f"{c}_fuel_g")), fmt(row.get(f"{c}_co2_g"))]
            if c != "idm" and "idm" in sweep.controllers:
                cells += [fmt(row.get(f"{c}_{m}_saved_pct"), pct=True) for m in ("energy", "delay")]
        if crawl:
            cells.append(crawl_text(row))
        if paired:
            cells += versus_cells(row, "ars", "glosa")
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", f"Evaluated on the {sweep.split} seeds; each controller's columns: the mean over training seeds "
              "of each run's mean over those episodes. † some episodes did not end with the platoon across "
              "(the cut column): energy is over the others only."]
    if crawl:
        lines.append(CRAWL_NOTE)
    if paired:
        lines.append(VERSUS_NOTE.format(a="ARS", b="GLOSA"))
    return "\n".join(lines) + "\n"


CRAWL_NOTE = (f"ARS crawls: training seeds whose delay per vehicle exceeds IDM's by more than "
              f"{seed_stats.CRAWL_MARGIN_S:.0f} s, out of all, with the 95 % Wilson interval of that fraction.")
VERSUS_NOTE = ("{a} − {b}: per training seed the mean paired difference over the evaluation seeds, then the mean "
               "± 95 % t CI over the training seeds; ¹ one training seed: the CI is over its evaluation seeds, the "
               "variation of one fixed policy, and no claim about the learner. P({a} > {b}): the share of training "
               "seeds whose mean return beats {b}'s (Agarwal et al. 2021), with its 95 % Wilson interval. "
               "Verdict on the return: who is ahead beyond the CI over training seeds, else level; not established "
               "with one training seed. A positive return and negative energy or delay favour {a}.")


def crawl_text(row: dict[str, Any], prefix: str = "ars") -> str:
    """"k/n [lo–hi]": the runs that crawl (seed_stats.crawl_fraction), with the Wilson interval."""
    k, n = row.get(f"{prefix}_crawl_k"), row.get(f"{prefix}_crawl_n")
    if k is None:
        return "–"
    return f"{k}/{n} [{row[f'{prefix}_crawl_lo']:.2f}–{row[f'{prefix}_crawl_hi']:.2f}]"


def versus_cells(row: dict[str, Any], a: str, b: str) -> list[str]:
    """The paired columns of versus_over_seeds: return, energy, delay, P(improvement), verdict."""
    one = row.get(f"{a}_minus_{b}_seeds") == 1
    cells = []
    for key in ("return", "energy_wh", "delay_s"):
        diff = f"{a}_minus_{b}_{key}"
        ci = row.get(f"{diff}_ci95_one_policy") if one else row.get(f"{diff}_ci95")
        cells.append(evaluation.signed(row.get(diff), ci) + (" ¹" if one and row.get(diff) is not None else ""))
    p = row.get(f"p_{a}_over_{b}")
    cells.append("–" if p is None else f"{p:.2f} [{row[f'p_{a}_over_{b}_lo']:.2f}–{row[f'p_{a}_over_{b}_hi']:.2f}]")
    cells.append(row.get(f"{a}_vs_{b}_verdict") or "–")
    return cells
