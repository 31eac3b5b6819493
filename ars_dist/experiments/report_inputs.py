"""What `ars-dist report` is asked to draw, checked before Ray starts: a run or a sweep folder, the configs
its policies were trained with, and the `--compare` folders drawn beside it."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ars_dist.config import Config
from ars_dist.errors import BadInput
from ars_dist.experiments import report
from ars_dist.experiments.sweep_dir import SweepDir
from ars_dist.store.snapshots import load_snapshot
from ars_dist.store.trust import check_trusted


@dataclass(frozen=True)
class ReportPlan:
    target: Path
    is_sweep: bool
    config: Config  # the first policy's: the pool is built for it
    compare: dict[str, Path]


def plan(target: Path, compare_items: list[str], trust: bool) -> ReportPlan:
    sweep = SweepDir(target)
    is_sweep = sweep.holds_results()
    if is_sweep:
        cells = [c["cell"] for c in sweep.results()["cells"]]
        configs = [load_snapshot(sweep.cell_policy(c)).config for c in cells]
    else:
        configs = [load_snapshot(target).config]  # a clear error for a path that is neither
    for c in configs:
        check_trusted(c, target, [], trust)
    return ReportPlan(target, is_sweep, configs[0], compare_folders(compare_items, target, is_sweep))


def compare_folders(items: list[str], target: Path, is_sweep: bool) -> dict[str, Path]:
    """--compare LABEL=DIR: a drl_baseline run (DIR/curve.jsonl) beside a run; beside a sweep over mdp.weights,
    DIR/*/eval.json documents that evaluate controller LABEL (one per ω)."""
    compare: dict[str, Path] = {}
    for item in items:
        label, sep, folder = item.partition("=")
        if is_sweep:
            ok = bool(sep and label) and any(
                label in _json_or_none(p).get("controllers", {}) for p in Path(folder).glob("*/eval.json"))
            if not ok:
                raise BadInput(f"--compare beside a sweep expects LABEL=DIR with DIR/*/eval.json evaluating "
                               f"controller LABEL, got '{item}'")
        elif not sep or not label or not (Path(folder) / "curve.jsonl").is_file():
            raise BadInput(f"--compare expects LABEL=DIR with DIR/curve.jsonl (a drl_baseline run), got '{item}'")
        compare[label] = Path(folder)
    if compare and is_sweep:
        _check_beside_sweep(compare, target)
    return compare


def _check_beside_sweep(compare: dict[str, Path], target: Path) -> None:
    """A line beside a sweep's must be the same episodes: its MDP and seeds at each ω."""
    cells = SweepDir(target).results()["cells"]
    if not all("mdp.weights" in c.get("values", {}) for c in cells):
        raise BadInput(f"--compare beside a sweep draws against the weights: {target} is not a sweep over "
                       "mdp.weights")
    for label, evals in compare.items():
        try:
            report.evaluated_at_weights(evals, label, target)
        except ValueError as err:
            raise BadInput(f"--compare {label}={evals}: {err}") from None


def _json_or_none(path: Path) -> dict[str, Any]:
    """A JSON document, or {} when the file is not one (a --compare folder may hold other files)."""
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return doc if isinstance(doc, dict) else {}
