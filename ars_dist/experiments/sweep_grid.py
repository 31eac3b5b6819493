"""A sweep file and its grid: a base config, overrides for every cell, and axes of dotted keys → cells.

Each cell is one config (a training, then an evaluation of ARS and the baselines on the same held-out seeds);
the file is validated like a run config, and the whole grid is checked before its first cell runs.
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator
from pydantic import Field as PydanticField

from ars_dist.config import NAME_PATTERN, Config, ConfigError, Controller, load, read_yaml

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
    # the θ each cell evaluates: final (policy.npz) or best (policy_best.npz, the best validation return of
    # the training's eval.every evaluations; the final θ where none ran)
    policy: str = "final"

    def summary(self, out: Path, finished: int) -> dict[str, Any]:
        """What a dry run prints."""
        return {"command": "sweep", "out": str(out), "cells": len(self.cells), "finished": finished,
                "config_sha256": {c.cell_id: c.config.sha256() for c in self.cells}}


def _cell_id(values: dict[str, Any]) -> str:
    def text(value: Any) -> str:
        if isinstance(value, dict):
            return "-".join(f"{k}{v}" for k, v in value.items())
        if isinstance(value, list):  # e.g. scenario.network_names: [16] → network_names=16
            return "+".join(text(v) for v in value)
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
    policy: Literal["final", "best"] = "final"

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
                 dict(spec.evaluate_in) or None, spec.policy)
