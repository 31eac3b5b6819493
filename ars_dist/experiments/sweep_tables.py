"""A sweep's tables: one row per grid point, averaged over its training seeds (the unit of a claim about
the learner, seed_stats), written as results.json, .csv and .md; and the checks for an evaluation drawn
beside a sweep over mdp.weights."""

from __future__ import annotations

import csv
import io
import itertools
import json
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import yaml

from ars_dist.config import from_dict
from ars_dist.experiments import evaluation, seed_stats
from ars_dist.experiments.sweep_grid import Sweep
from ars_dist.store.run_files import CONFIG_FILE, atomic_write_bytes, json_text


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


def rebuild_tables(folder: Path) -> bool:
    """Rewrite a finished (or published) sweep's results.json rows, .csv and .md from the cells in its
    results.json with the current statistics, the cells untouched: a sweep run at an older commit carries
    the tables of that commit (before issue 32, CIs pooled over every training × test seed pair). True when
    anything changed."""
    doc = json.loads((folder / "results.json").read_text())
    cells = doc["cells"]
    spec: Any = SimpleNamespace(name=doc["sweep"], controllers=list(cells[0]["controllers"]) if cells else [],
                                split=cells[0].get("split", "test") if cells else "test")
    before = {name: (folder / name).read_bytes() for name in ("results.json", "results.csv", "results.md")
              if (folder / name).is_file()}
    write_tables(spec, cells, folder)
    return any((folder / name).read_bytes() != data for name, data in before.items())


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
