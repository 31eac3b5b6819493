"""The README's tables, generated from the result files under `results/` (and checked against them).

A README table sits between `<!-- results: KIND PATH -->` and `<!-- /results -->`; `render(KIND, PATH)`
rebuilds it from the file, so a test can fail when the README and the results drift apart.
`python -m tools.results_tables README.md docs/*.md [--write]` prints every block as the files say it
should be (or rewrites them in place). Copying a sweep into results/ is `tools.publish`.
"""

from __future__ import annotations

import functools
import json
import re
import sys
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import yaml

from ars_dist.experiments import evaluation, seed_stats, sweep_tables
from tools.paper_numbers import PAPER_ARS_TABLE2, PAPER_ARS_TABLE3, PAPER_DRL_TABLE3, PAPER_IDM

BLOCK = re.compile(r"<!-- results: (\S+) (\S+) -->\n(.*?)<!-- /results -->", re.S)


def _pm(st: dict[str, Any] | None, digits: int = 2) -> str:
    if not st or st.get("mean") is None:
        return "–"
    ci = st.get("ci95")
    mean = f"{st['mean']:.{digits}f}"
    mean = mean.lstrip("-") if float(mean) == 0 else mean  # −0.4 rounds to 0: "0", not "-0"
    return mean + ("" if ci is None else f" ± {ci:.{digits}f}")


def _load(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text())


def eval_table(path: Path) -> str:
    """An `eval --json` document as the CLI prints it, and what its CIs are: over the test episodes of each
    controller's one fixed policy — no statement about a learner's other training seeds."""
    doc = _load(path)
    return (evaluation.markdown_table(doc["controllers"]) + "\n\n"
            f"Mean ± 95 % CI over the {len(doc['seeds'])} evaluation episodes of one fixed policy per controller "
            "(the variation over traffic, not over training seeds).")


def idm_calibration(folder: Path) -> str:
    """The IDM row (and SUMO's own IDM ego) for each insertion speed × energy window tried."""
    lines = ["| insertion speed | energy window past the line | IDM delay/veh (s) | IDM energy/veh (Wh) "
             "| SUMO-IDM ego delay/veh (s) | SUMO-IDM ego energy/veh (Wh) | seeds |",
             "|---|---:|---:|---:|---:|---:|---|"]
    for path in sorted(folder.glob("*.json")):
        doc = _load(path)
        cfg, res = doc["config"], doc["controllers"]
        seeds = doc["seeds"]
        cells = [str(cfg["scenario"]["platoon"]["depart_speed"]), f"{cfg['mdp']['energy_after_line']:g} m"]
        for c in ("idm", "sumo_idm"):
            cells += [_pm(res[c]["stats"]["delay_per_vehicle_s"]), _pm(res[c]["stats"]["energy_per_vehicle_wh"])]
        lines.append("| " + " | ".join(cells) + f" | {seeds[0]}–{seeds[-1]} |")
    lines.append(f"| paper (Table II, IDM) | – | {PAPER_IDM['delay_per_vehicle_s']:.2f} | "
                 f"{PAPER_IDM['energy_per_vehicle_wh']:.2f} | – | – | – |")
    return "\n".join(lines)


def _point(values: dict[str, Any]) -> str:
    parts = []
    for key, value in values.items():
        if key == "seed":
            continue
        text = ("/".join(f"{v:g}" if isinstance(v, (int, float)) else str(v) for v in value.values())
                if isinstance(value, dict) else str(value))
        parts.append(f"{key.split('.')[-1]} {text}")
    return ", ".join(parts)


def versus(path: Path, a: str = "ars", b: str = "glosa") -> str:
    """Per cell of a sweep (one trained policy each): a and b's return, energy and delay (mean ± 95 % CI over
    the evaluation seeds: the variation of that one fixed policy) and the paired differences, with the verdict
    of issue 11's criterion for that policy. Where a grid point has several training seeds, a row over them
    follows its cells: the training seed as the unit (sweep_tables.versus_over_seeds), which is what a claim about
    the learner rests on."""
    doc = _load(path)
    several_seeds = len({c["values"].get("seed") for c in doc["cells"]}) > 1
    lines = [f"| grid point | {a} return | {b} return | {a} − {b} return | {a} energy/veh (Wh) | {b} energy/veh (Wh) "
             f"| {a} delay/veh (s) | {b} delay/veh (s) | {a} − {b} energy | {a} − {b} delay | {a} stops/veh "
             f"| {b} stops/veh | cut ({a}/{b}) | verdict |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|"]
    for _point_values, members in sweep_tables.by_grid_point(doc["cells"]):
        for cell in members:
            lines.append(_versus_cell_row(cell, a, b, several_seeds))
        if len(members) > 1:
            lines.append(_versus_seeds_row(members, a, b))
    seeds = doc["cells"][0]["seeds"] if doc["cells"] else []
    split = doc["cells"][0].get("split", "test") if doc["cells"] else "test"
    lines.append("")
    lines.append(f"{len(seeds)} {split} seeds ({seeds[0]}–{seeds[-1]}). A row per trained policy: mean ± 95 % CI "
                 "over those seeds and paired differences per seed — the variation of that one fixed policy; its "
                 f"verdict: {a} ≥ {b} on the return (yes / within CI / no). **Bold** rows: over the training seeds "
                 "(each the mean of its episodes; paired per training seed first, then mean ± 95 % t CI over the "
                 f"seeds), with P({a} > {b}) (its 95 % Wilson interval) and the verdict a claim about the "
                 "learner rests on. † some episodes did not end with the platoon across."
                 if seeds else "no cells")
    return "\n".join(lines)


def _cut_mark(*results: dict[str, Any]) -> str:
    return " †" if any(r.get("cut_episodes") for r in results) else ""


def _versus_cell_row(cell: dict[str, Any], a: str, b: str, several_seeds: bool) -> str:
    ra, rb = cell["controllers"][a], cell["controllers"][b]
    d = sweep_tables.paired_one_policy(cell, a, b)  # one fixed policy: its test seeds are the pairs
    diff = {key: evaluation.signed(d[f"{a}_minus_{b}_{key}"], d[f"{a}_minus_{b}_{key}_ci95"])
            for key in ("return", "energy_wh", "delay_s")}
    ret, ret_ci = d[f"{a}_minus_{b}_return"], d[f"{a}_minus_{b}_return_ci95"] or 0.0
    e_mean, e_ci = d[f"{a}_minus_{b}_energy_wh"], d[f"{a}_minus_{b}_energy_wh_ci95"] or 0.0
    s_mean, s_ci = d[f"{a}_minus_{b}_delay_s"], d[f"{a}_minus_{b}_delay_s_ci95"] or 0.0
    # b dominates a when it is better on both energy and delay beyond the paired 95 % CI
    dominated = e_mean is not None and s_mean is not None and e_mean - e_ci > 0 and s_mean - s_ci > 0
    verdict = ("yes" if ret is not None and ret >= 0 else
               ("within CI" if ret is not None and ret + ret_ci >= 0 else "no")) + (
        f", dominated by {b}" if dominated else "")
    cut = f"{ra.get('cut_episodes', 0)}/{rb.get('cut_episodes', 0)}"
    cell_seed = cell["values"].get("seed")
    return (f"| {_point(cell['values'])}{f', seed {cell_seed}' if several_seeds else ''} | "
            f"{_pm(ra['stats']['return'], 1)} | {_pm(rb['stats']['return'], 1)} | "
            f"{diff['return']} | {_pm(ra['stats']['energy_per_vehicle_wh'])}{_cut_mark(ra)} | "
            f"{_pm(rb['stats']['energy_per_vehicle_wh'])}{_cut_mark(rb)} | {_pm(ra['stats']['delay_per_vehicle_s'])} | "
            f"{_pm(rb['stats']['delay_per_vehicle_s'])} | {diff['energy_wh']} | {diff['delay_s']} | "
            f"{_num(ra.get('stops_per_vehicle'))} | {_num(rb.get('stops_per_vehicle'))} | {cut} | {verdict} |")


def _versus_seeds_row(members: list[dict[str, Any]], a: str, b: str) -> str:
    """A grid point over its training seeds: a's mean ± CI over seeds, b's (a fixed controller) over its
    episodes, the paired differences per training seed then over seeds, P(a > b) and the verdict."""
    ctl = [m["controllers"] for m in members]
    stats = sweep_tables.versus_over_seeds(members, a, b)
    paired = sweep_tables.versus_cells(stats, a, b)
    cut_a = sum(c[a].get("cut_episodes", 0) for c in ctl)
    cut_b = ctl[0][b].get("cut_episodes", 0)
    mark_a = " †" if cut_a else ""
    return (f"| **{_point(members[0]['values'])}, over {len(members)} training seeds** | "
            f"{_pm(_over_seeds(ctl, a, 'return'), 1)} | {_pm(_stats(ctl[0][b], 'return'), 1)} | **{paired[0]}** | "
            f"{_pm(_over_seeds(ctl, a, 'energy_per_vehicle_wh'))}{mark_a} | "
            f"{_pm(_stats(ctl[0][b], 'energy_per_vehicle_wh'))}{_cut_mark(ctl[0][b])} | "
            f"{_pm(_over_seeds(ctl, a, 'delay_per_vehicle_s'))} | {_pm(_stats(ctl[0][b], 'delay_per_vehicle_s'))} | "
            f"{paired[1]} | {paired[2]} | {_pm(_over_seeds(ctl, a, 'stops_per_vehicle'))} | "
            f"{_num(ctl[0][b].get('stops_per_vehicle'))} | {cut_a}/{cut_b} | "
            f"**{paired[4]}**, P({a} > {b}) {paired[3]} |")


def _num(x: float | None, digits: int = 2) -> str:
    return "–" if x is None else f"{x:.{digits}f}"


def pooling_table(*paths: Path) -> str:
    """Why the training seed is the unit: per grid point of each sweep, ARS − GLOSA's return with the pairs
    of every training seed pooled as if independent (the pooled t CI earlier versions printed) beside the
    per-seed means' CI over training seeds, and the verdict each gives."""
    lines = ["| sweep | grid point | training seeds × test seeds | pooled: ARS − GLOSA return | pooled verdict "
             "| over training seeds: ARS − GLOSA return | verdict |", "|---|---|---|---:|---|---:|---|"]
    for path in paths:
        for _grid, members in sweep_tables.by_grid_point(_load(path)["cells"]):
            pooled = [d for m in members for d in seed_stats.paired_per_seed(m, "ars", "glosa")["return"]]
            flat = seed_stats.mean_ci(pooled)
            over = seed_stats.paired_over_seeds(members, "ars", "glosa")
            mean, ci = over["ars_minus_glosa_return"], over["ars_minus_glosa_return_ci95"]
            lines.append(f"| {path.parent.name} | {_point(members[0]['values']) or '–'} | {len(members)} × "
                         f"{len(pooled) // max(1, len(members))} | {evaluation.signed(flat['mean'], flat['ci95'])} | "
                         f"{seed_stats.verdict(flat['mean'], flat['ci95'], 2, 'ARS', 'GLOSA')} | "
                         f"{evaluation.signed(mean, ci)} | "
                         f"{seed_stats.verdict(mean, ci, over['ars_minus_glosa_seeds'], 'ARS', 'GLOSA')} |")
    lines += ["", "Pooled: every (training seed, test seed) pair as one sample, t CI over all of them — what this "
              "README printed before; over training seeds: each seed's mean paired difference, t CI over the seeds."]
    return "\n".join(lines)


def headline_table(folder: Path) -> str:
    """The headline on a fresh test set: every `ars-dist eval --json` file in `folder` (all on the same seeds
    and scenario), a learner's training seeds as files NAME-sN.json. Per (NAME, controller): its runs, delay,
    energy, stops and time standing per vehicle, the return, the cut episodes, and against GLOSA the paired
    difference per training seed then over seeds, P(> GLOSA) and the verdict. A row of one run (and IDM,
    GLOSA) shows the CI over the test episodes of that one fixed policy (¹)."""
    docs = {p.stem: _load(p) for p in sorted(folder.glob("*.json"))}
    if not docs:
        raise ValueError(f"headline table: no eval --json files in {folder}")
    first = next(iter(docs.values()))
    for name, doc in docs.items():
        same = (doc["seeds"] == first["seeds"] and doc["config"]["scenario"] == first["config"]["scenario"]
                and sweep_tables.measured_mdp(doc["config"]) == sweep_tables.measured_mdp(first["config"]))
        if not same:
            raise ValueError(f"headline table: {folder / name}.json is not on the seeds, scenario and MDP of the "
                             "others")
    runs: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for name, doc in docs.items():
        group = re.sub(r"-s\d+$", "", name)
        for controller, res in doc["controllers"].items():
            runs.setdefault((group, controller), []).append(res)
    glosa = next((r[0] for (_g, c), r in runs.items() if c == "glosa"), None)
    standing = any(r.get("stopped_per_vehicle_s") is not None for rs in runs.values() for r in rs)  # newer files
    lines = ["| policy | controller | training seeds | delay/veh (s) | energy/veh (Wh) | stops/veh "
             + ("| standing/veh (s) " if standing else "") + "| return | cut | − GLOSA return | P(> GLOSA) | verdict |",
             "|---|---|---:|---:|---:|---:|" + ("---:|" if standing else "") + "---:|---:|---:|---:|---|"]
    for (group, controller), results in runs.items():
        members = [{"controllers": {controller: r, **({"glosa": glosa} if glosa else {})}} for r in results]
        col = functools.partial(_runs_column, results)
        cut = sum(r.get("cut_episodes", 0) for r in results)
        versus = ["–", "–", "–"]
        if glosa is not None and controller not in seed_stats.FIXED_CONTROLLERS:
            cells = sweep_tables.versus_cells(sweep_tables.versus_over_seeds(members, controller, "glosa"), controller,
                                           "glosa")
            versus = [cells[0], cells[3], cells[4]]  # the return, P(> GLOSA), the verdict
        fixed = controller in seed_stats.FIXED_CONTROLLERS
        lines.append(f"| {group} | {controller} | {'–' if fixed else len(results)} | "
                     f"{col('delay_per_vehicle_s')} | {col('energy_per_vehicle_wh')}{' †' if cut else ''} | "
                     f"{col('stops_per_vehicle')} | " + (f"{col('stopped_per_vehicle_s', 1)} | " if standing else "")
                     + f"{col('return', 1)} | {cut} | "
                     + " | ".join(versus) + " |")
    seeds = first["seeds"]
    lines += ["", f"{len(seeds)} test seeds ({seeds[0]}–{seeds[-1]}), used by no other table. A learner with several "
              "training seeds: mean ± 95 % CI over its runs (each the mean of its episodes) and, against GLOSA, "
              "the paired difference per training seed then over seeds; ¹ one run (or a fixed controller): the "
              "CI over its test episodes, the variation of that one policy. † episodes without the platoon "
              "across (energy over the others only)."]
    return "\n".join(lines)


def _runs_column(results: list[dict[str, Any]], key: str, digits: int = 2) -> str:
    """One metric of a controller's runs: over its test episodes for one run (marked ¹), else over the runs."""
    if len(results) == 1:
        st = _stats(results[0], key)
        return _pm(st, digits) + (" ¹" if st and st.get("ci95") is not None else "")
    return _pm(evaluation.spread([r.get(key) for r in results]), digits)


def sweep_table(path: Path) -> str:
    """A sweep's results table (`results.md`), rebuilt from the cells in its `results.json`."""
    doc = _load(path)
    cells = doc["cells"]
    controllers = [c for c in ("ars", "idm", "glosa") if cells and c in cells[0]["controllers"]]
    spec: Any = SimpleNamespace(name=doc["sweep"], controllers=controllers,
                           split=cells[0].get("split", "test") if cells else "test")
    text = sweep_tables.markdown(spec, sweep_tables.table_rows(spec, cells))
    return text.split("\n", 2)[-1]  # without the "# Sweep NAME" heading


def per_seed_table(path: Path) -> str:
    """A sweep over training seeds, one row per seed (each the mean over the evaluation episodes),
    then the mean ± 95 % CI over the seeds: how much the result depends on the training seed."""
    doc = _load(path)
    cells = doc["cells"]
    controllers = [c for c in ("ars", "idm", "glosa") if cells and c in cells[0]["controllers"]]
    keys = (("return", 1), ("energy_per_vehicle_wh", 2), ("delay_per_vehicle_s", 2))
    head = ["training seed"] + [f"{c} {k}" for c in controllers for k in ("return", "energy/veh (Wh)",
                                                                           "delay/veh (s)", "cut")]
    lines = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    for cell in cells:
        row = [str(cell["values"].get("seed", cell["cell"]))]
        for c in controllers:
            res = cell["controllers"][c]
            row += [f"{res[k]:.{d}f}" if res.get(k) is not None else "–" for k, d in keys]
            if res.get("cut_episodes"):
                row[-2] += " †"  # the energy: over the episodes that got across only
            row.append(str(res.get("cut_episodes", 0)))
        lines.append("| " + " | ".join(row) + " |")
    row = [f"mean over {len(cells)} seeds"]
    for c in controllers:
        row += [_pm(evaluation.spread([cell["controllers"][c].get(k) for cell in cells]), d) for k, d in keys]
        row.append(str(sum(cell["controllers"][c].get("cut_episodes", 0) for cell in cells)))
    lines.append("| " + " | ".join(row) + " |")
    seeds = cells[0]["seeds"] if cells else []
    split = cells[0].get("split", "test") if cells else "test"
    lines += ["", f"Each row: {len(seeds)} {split} episodes ({seeds[0]}–{seeds[-1]}); the last row: mean ± 95 % CI "
                  "over the training seeds. † some episodes did not end with the platoon across: energy is over the "
                  "others only." if seeds else "no cells"]
    if cells and "ars" in controllers and "idm" in controllers:
        crawl = seed_stats.crawl_fraction(seed_stats.seed_means(cells, "ars", "delay_per_vehicle_s"),
                                          cells[0]["controllers"]["idm"].get("delay_per_vehicle_s"))
        lines.append(f"ARS crawls (delay per vehicle more than {seed_stats.CRAWL_MARGIN_S:.0f} s above IDM's) at "
                     f"{crawl['k']} of {crawl['n']} training seeds (95 % Wilson interval of the fraction "
                     f"{crawl['lo']:.2f}–{crawl['hi']:.2f}).")
    return "\n".join(lines)


def _with_range(doc: dict[str, Any], name: str, fmt: str, scale: float = 1.0, unit: str = "") -> str:
    """A bench ratio as its median and, when the bench repeated it, its range: `1.12 (1.10–1.15)`."""
    text = f"{scale * doc[name]:{fmt}}{unit}"
    summary = doc.get("ranges", {}).get(name)
    if summary and summary["repeats"] > 1:
        text += f" ({scale * summary['min']:{fmt}}–{scale * summary['max']:{fmt}}{unit})"
    return text


def bench_table(path: Path) -> str:
    """`ars-dist bench --json` as the ratio table (measured side by side in one run): each ratio's median
    over the interleaved repeats and its range."""
    doc = _load(path)
    loop_what = (f"the iteration's first {doc['traci_loop_pairs']} pairs: a single-process TraCI loop "
                 f"({doc['traci_loop_s']:.0f} s) / the service on 2 workers ({doc['traci_loop_service_s']:.1f} s)"
                 if "traci_loop_pairs" in doc else
                 f"one iteration's rollouts: a single-process TraCI loop ({doc['traci_loop_s']:.0f} s) / the service "
                 f"on 2 workers ({doc['iteration_rollout_wall_s']['2']:.1f} s)")
    scaling_goal = "≥ 1.85" if "scaling_1_over_2>=1.85" in doc["goals"] else "–"
    rows = [
        ("env_over_raw", _with_range(doc, "env_over_raw", ".2f"), "≤ 1.25",
         f"one env rollout (ego on SUMO's IDM) / the same episode in SUMO alone ({doc['env_steps_per_s']:.0f} vs "
         f"{doc['raw_steps_per_s']:.0f} controlled steps/s)"),
        ("traci_over_libsumo", _with_range(doc, "traci_over_libsumo", ".1f"), "–",
         "the env on TraCI / on libsumo, same policy and seeds (results identical: "
         f"{doc['traci_identical_to_libsumo']})"),
        ("speedup_vs_traci_loop", _with_range(doc, "speedup_vs_traci_loop", ".1f"), "≥ 20",
         f"{loop_what}; same returns: {doc['traci_loop_same_returns']}"),
        ("parallel_efficiency", _with_range(doc, "parallel_efficiency", ".2f"), "≥ 0.90",
         "Σ worker busy time / (2 × rollout wall time), the same iterations as the scaling"),
        ("scaling_1_over_2", _with_range(doc, "scaling_1_over_2", ".2f"), scaling_goal,
         f"rollout wall time of an iteration, 1 worker / 2 workers ({doc['iteration_rollout_wall_s']['1']:.2f} s vs "
         f"{doc['iteration_rollout_wall_s']['2']:.2f} s)"),
    ]
    if "rollout_busy_2_over_1" in doc:
        rows.append(("rollout_busy_2_over_1", _with_range(doc, "rollout_busy_2_over_1", ".3f"), "–",
                     "Σ worker busy time with 2 workers / with 1: a rollout's slowdown beside another"))
    rows += [
        ("driver_overhead", _with_range(doc, "driver_overhead", ".2f", 100, " %"), "≤ 3 %",
         "share of training-iteration wall time outside the rollouts"),
        ("logging_cost", _with_range(doc, "logging_cost", ".1f", 100, " %"), "≤ 10 %",
         "iteration wall time with MCAP `all` every iteration vs `none`"),
        ("worker peak RSS", f"{doc['worker_peak_rss_mb']:.0f} MB", "≤ 250 MB",
         "one rollout worker (Ray worker + libsumo)"),
        ("driver peak RSS", f"{doc['driver_peak_rss_mb']:.0f} MB", "–", ""),
    ]
    repeats = doc.get("repeats", 1)
    lines = [f"| ratio | measured{' (median, range over ' + str(repeats) + ' repeats)' if repeats > 1 else ''} "
             "| goal | what |", "|---|---:|---:|---|"]
    lines += [f"| `{name}` | {value} | {goal} | {what} |" for name, value, goal, what in rows]
    if "process_cpu_share" in doc:
        lines += ["", "| process (during the 2-worker iterations) | share of the 2 cores |", "|---|---:|"]
        lines += [f"| {role} | {100 * share:.2f} % |" for role, share in doc["process_cpu_share"].items()]
    return "\n".join(lines)


def bench_growth_table(path: Path) -> str:
    """`ars-dist bench --growth --json` as three tables: rollout cost vs n and demand, iteration time vs K."""
    growth = _load(path)["growth"]

    def table(title: str, by: dict[str, Any], rows: list[tuple[str, str, str]]) -> list[str]:
        keys = list(by)
        out = [f"| {title} | " + " | ".join(keys) + " |", "|---|" + "---:|" * len(keys)]
        for label, field, fmt in rows:
            out.append(f"| {label} | " + " | ".join(format(by[k][field] if field else by[k], fmt) for k in keys) + " |")
        return out + [""]

    per_rollout = [("s per rollout", "rollout_s", ".2f"), ("µs per SUMO step", "us_per_controlled_step", ".0f")]
    lines = table("platoon 1+n", growth["rollout_s_by_hdvs"], per_rollout)
    lines += table("demand (veh/h per approach)", growth["rollout_s_by_demand"], per_rollout)
    lines += table("directions K", growth["iteration_s_by_directions"], [("s per iteration", "", ".2f")])
    return "\n".join(lines).rstrip()


def drl_tuning_table(folder: Path) -> str:
    """The deep-RL baselines' tuning runs (one `drl_baseline` folder each under `folder`): their settings,
    budget, wall time and validation score — the best along the curve and the final one."""
    lines = ["| run | algo | reward | γ | GAE λ | net (updates) | env steps | train wall (s) "
             "| best validation return (across) | final validation return (across) |",
             "|---|---|---|---:|---:|---|---:|---:|---:|---:|"]
    for run in sorted(p for p in folder.iterdir() if (p / "training.json").is_file()):
        doc = _load(run / "training.json")
        curve = [json.loads(line) for line in (run / "curve.jsonl").read_text().splitlines() if line.strip()]
        best = max(curve, key=lambda r: r["validation"]["return"])["validation"] if curve else None
        final = doc["final_validation"]
        lam = doc.get("gae_lambda", 0.95 if doc["algo"] == "ppo" else None)

        def score(v: dict[str, Any] | None) -> str:
            return "–" if v is None else f"{v['return']:.1f} ({v['crossed']}/{v['episodes']})"

        default_net = "64-64" if doc["algo"] == "ppo" else "400-300"  # SB3's MlpPolicy defaults
        net = "-".join(map(str, doc["net_arch"])) if doc.get("net_arch") else default_net
        if doc["algo"] != "ppo":  # env steps between updates / gradient steps per update
            net += f" ({doc.get('train_freq') or 1}/{doc.get('gradient_steps') or 1})"
        lines.append(f"| {run.name} | {doc['algo']} | {doc['config']['mdp']['reward']} | {doc['gamma']:g} | "
                     f"{'–' if lam is None else f'{lam:g}'} | {net} | {doc['timesteps']} | "
                     f"{curve[-1]['train_wall_s'] if curve else float('nan'):.0f} | {score(best)} | {score(final)} |")
    return "\n".join(lines)


def drl_weights_table(folder: Path, sweep: Path | None = None, sweep_ratios_only: bool = False) -> str:
    """Table III's DRL columns: a deep-RL baseline trained and evaluated at each ω (folder/*/eval.json, one
    `ars-dist eval --json` per training seed), next to the paper's PPO-with-DR and DDPG columns; with `sweep`
    (an ARS weights sweep's results.json, same MDP and test seeds), ARS beside it and ARS − baseline with the
    training seed as the unit: each run's mean return over the test seeds, the difference of the two
    learners' means over their runs with the Welch CI, P(ARS > baseline) and the verdict — "not established"
    while either learner has one training seed."""
    lines = ["| ω1/ω2 | controller | runs | paper PPO-DR delay/veh (s) | paper DDPG delay/veh (s) | delay/veh (s) "
             + ("| ARS delay/veh (s) " if sweep else "")
             + "| paper PPO-DR energy/veh (Wh) | paper DDPG energy/veh (Wh) | energy/veh (Wh) "
             + ("| ARS energy/veh (Wh) " if sweep else "") + "| stops/veh | cut | return "
             + ("| ARS − controller return | P(ARS > controller) | verdict " if sweep else "") + "| train wall (s) |",
             "|---|---|" + "---:|" * (16 if sweep else 11)]
    ars = sweep_tables.cells_by_weights(sweep) if sweep else {}
    groups: dict[tuple[float, str, str], list[tuple[dict[str, Any], float | None]]] = {}
    for path in sorted(folder.glob("*/eval.json")):
        doc = _load(path)
        ratio, label = sweep_tables.weights_label(sweep_tables.evaluated_weights(path, doc))
        if sweep_ratios_only and label not in ars:
            continue
        training = path.parent / "training.json"
        wall = _load(training)["provenance"]["wall_s"] if training.is_file() else None
        if sweep:
            sweep_tables.check_beside_sweep(path, doc, ars, sweep)
        for name, res in doc["controllers"].items():
            groups.setdefault((ratio, name, label), []).append((res, wall))
    counts = set()
    for (_ratio, name, label), runs in sorted(groups.items(), key=lambda g: (g[0][0], g[0][1])):
        counts.add(len(runs))
        lines.append(_drl_weights_row(name, label, runs, [c["controllers"] for c in ars.get(label, [])], sweep))
    lines += ["", "runs: the controller's training seeds at that ω. With one run its columns are mean ± 95 % CI over "
              f"the {'/'.join(map(str, sorted({len(_load(p)['seeds']) for p in folder.glob('*/eval.json')})))} test "
              "episodes (the variation of one fixed policy); with several, mean ± 95 % CI over the runs (each the "
              "mean of its episodes). Return on the evaluated config's own reward and ω"
              + ("; ARS: mean ± 95 % CI over its training seeds (each the mean of its test episodes); ARS − "
                 "controller: the difference of the two learners' means over their runs (each run the mean of its "
                 "test episodes, both on the same test seeds) with the 95 % Welch t CI, which needs two runs of "
                 "each; P(ARS > controller): over all pairs of runs, with its 95 % CI (Wilson against one run, "
                 "stratified bootstrap otherwise: [1.00–1.00] or [0.00–0.00] when every pair of runs agrees, as "
                 "resampling the runs cannot show a spread they do not hold); verdict: who is ahead beyond the CI, "
                 "else level, and not established with one run of either learner" if sweep else "")
              + "; train wall: the training's one process (its validation episodes included), summed over runs, – "
              "where the training files live elsewhere (see the eval's provenance command). † some episodes did "
              "not end with the platoon across."]
    return "\n".join(lines)


def _drl_weights_row(name: str, label: str, runs: list[tuple[dict[str, Any], float | None]],
                     ars_cells: list[dict[str, Any]], sweep: Path | None) -> str:
    ppo, ddpg = (PAPER_DRL_TABLE3[k].get(label) for k in ("ppo-dr", "ddpg"))

    def paper(v: tuple[float, float] | None, i: int) -> str:
        return "–" if v is None else f"{v[i]:.2f}"

    results = [res for res, _wall in runs]

    def own(key: str) -> str:  # one run: over its episodes; several: over the runs
        st = _stats(results[0], key) if len(results) == 1 else evaluation.spread([r.get(key) for r in results])
        return _pm(st)

    beside = {k: f" {_pm(_over_seeds(ars_cells, 'ars', k))} |" if sweep else ""
              for k in ("delay_per_vehicle_s", "energy_per_vehicle_wh")}
    paired = ""
    if sweep:
        mine = [c["ars"]["return"] for c in ars_cells]
        theirs = [r["return"] for r in results]
        diff = seed_stats.welch(mine, theirs)
        p = seed_stats.probability_of_improvement(mine, theirs)
        word = seed_stats.verdict(diff["mean"], diff["ci95"], min(len(mine), len(theirs)), "ARS", name.upper())
        word = word.replace("1 training seed", f"1 {name.upper()} training seed" if len(theirs) == 1 else
                            "1 ARS training seed")
        share = "–" if p["p"] is None else f"{p['p']:.2f} [{p['lo']:.2f}–{p['hi']:.2f}]"
        paired = f" {evaluation.signed(diff['mean'], diff['ci95'])} | {share} | {word} |"
    cut = sum(r.get("cut_episodes", 0) for r in results)
    walls = [w for _res, w in runs if w is not None]
    stops = [float(r["stops_per_vehicle"]) for r in results if r.get("stops_per_vehicle") is not None]
    mean_stops = float(np.mean(stops)) if stops and len(stops) == len(results) else None
    ret = evaluation.spread([r["return"] for r in results])
    ret_text = _pm(ret, 1) if len(results) > 1 else f"{ret['mean']:.1f}"
    wall = _num(sum(walls), 0) if len(walls) == len(runs) else "–"
    return (f"| {label} | {name} | {len(runs)} | {paper(ppo, 0)} | {paper(ddpg, 0)} | {own('delay_per_vehicle_s')} |"
            f"{beside['delay_per_vehicle_s']} {paper(ppo, 1)} | {paper(ddpg, 1)} | "
            f"{own('energy_per_vehicle_wh')}{' †' if cut else ''} |{beside['energy_per_vehicle_wh']} "
            f"{_num(mean_stops)} | {cut} | {ret_text} |{paired} {wall} |")


def drl_beside_table(folder: Path, sweep: Path) -> str:
    """The deep-RL baselines beside an ARS sweep of a few ω (the 5-seed sweeps at 1/6, 1/1, 6/1): Table
    III's DRL columns at the sweep's ω only."""
    return drl_weights_table(folder, sweep, sweep_ratios_only=True)


def bench_env_table(path: Path) -> str:
    """`ars-dist bench` on a non-platoon env: throughput on 1 and 2 workers, then the driver's own work
    per iteration as K grows (this env's θ and Humanoid's 17 × 376)."""
    doc = _load(path)
    w1, w2 = doc["workers_1"], doc["workers_2"]
    lines = [f"| {doc['env']} (θ {' × '.join(map(str, doc['theta_shape']))}, K = {doc['directions']}) | 1 worker "
             "| 2 workers |", "|---|---:|---:|",
             f"| rollouts/s | {w1['rollouts_per_s']:.1f} | {w2['rollouts_per_s']:.1f} |",
             f"| env steps/s | {w1['env_steps_per_s']:.0f} | {w2['env_steps_per_s']:.0f} |",
             f"| scaling (1-worker / 2-worker wall) | – | {doc['scaling_1_over_2']:.2f} |",
             f"| parallel efficiency | – | {doc['parallel_efficiency']:.2f} |",
             f"| driver overhead in a training iteration | – | {100 * doc['driver_overhead']:.2f} % |", "",
             "| K | driver work per iteration, this θ (ms) | share of the iteration | "
             "driver work, Humanoid's θ (ms) | share at this env's rollout rate |", "|---:|---:|---:|---:|---:|"]
    mine, humanoid = doc["driver_cost_by_directions"]["this_env"], doc["driver_cost_by_directions"]["humanoid_17x376"]
    for k in mine:
        a, b = mine[k], humanoid[k]
        lines.append(f"| {k} | {1000 * a['total_s']:.2f} | {100 * a['share_of_iteration_at_this_env_rate']:.3f} % | "
                     f"{1000 * b['total_s']:.2f} | {100 * b['share_of_iteration_at_this_env_rate']:.3f} % |")
    return "\n".join(lines)


# Mania et al. (2018), Table 1: the reward threshold and ARS V2-t's average episodes to reach it (3 seeds),
# on the MuJoCo 1.31 "-v1" tasks.
MANIA_TABLE1: dict[str, tuple[float, int]] = {
    "Swimmer": (325, 427), "Hopper": (3120, 1973), "HalfCheetah": (3430, 1707), "Walker2d": (4390, 24000),
    "Ant": (3580, 20800), "Humanoid": (6000, 142600)}


def episodes_to_threshold(curve: list[dict[str, Any]], threshold: float) -> int | None:
    """Training episodes (rollouts) when the validation return first reached `threshold`, or None."""
    return next((p["episodes"] for p in curve if p["eval_return"] >= threshold), None)


def mania_table(folder: Path, paper: dict[str, tuple[float, int]] = MANIA_TABLE1) -> str:
    """Mania et al.'s Table 1 rows from one sweep folder per task under `folder` (seeds on the grid):
    episodes to the threshold per training seed, the fraction reaching it (Wilson CI), the final policy's
    return on the test seeds, wall time."""
    lines = ["| task | threshold | paper: episodes (V2-t) | episodes to threshold, per seed | seeds reaching it "
             "(95 % Wilson CI) | episodes trained | final return (test seeds, mean over seeds ± 95 % CI) "
             "| train wall per seed (s) |",
             "|---|---:|---:|---|---:|---:|---:|---:|"]
    for sweep_dir in sorted(d for d in folder.iterdir() if (d / "results.json").is_file()):
        cells = _load(sweep_dir / "results.json")["cells"]
        config = yaml.safe_load((sweep_dir / "cells" / cells[0]["cell"] / "config.yaml").read_text())
        env_id = config["workers"]["env"].removeprefix("gymnasium:")
        threshold, episodes = paper[env_id.split("-")[0]]
        if (config.get("eval") or {}).get("stop_at") is not None:  # the final return is the stopped policy's
            env_id += f" (each seed stops at {config['eval']['stop_at']:g})"
        reached = [episodes_to_threshold(c["learning_curve"], threshold) for c in cells]
        finals = evaluation.spread([c["controllers"]["ars"]["return"] for c in cells])
        # a cell resumed from its checkpoint: its iterations' walls over every session (elapsed_s is the last
        # session's); cells from before the curve kept that sum ran in one session, where elapsed_s is the same
        # sum plus the session's few seconds of start-up
        walls = [c["learning_curve"][-1].get("train_wall_s", c["learning_curve"][-1]["elapsed_s"])
                 for c in cells if c["learning_curve"]]
        trained = max(c["learning_curve"][-1]["episodes"] for c in cells if c["learning_curve"])
        per_seed = ", ".join("–" if r is None else str(r) for r in reached)
        k = sum(r is not None for r in reached)
        lo, hi = seed_stats.wilson(k, len(cells))
        lines.append(f"| {env_id} | {threshold} | {episodes} | {per_seed} | {k}/{len(cells)} ({lo:.2f}–{hi:.2f}) "
                     f"| {trained} | {_pm(finals, 0)} | {sum(walls) / len(walls):.0f} |")
    return "\n".join(lines)


# CPU-minutes to Humanoid-v1 6000: Mania et al. (2018) a median 21 minutes on 48 CPUs, OpenAI's ES 10 minutes
# on 1440 CPUs (wall × CPUs, as they count them)
CPU_MINUTES_TO_6000 = {"ARS, Mania et al.": 21 * 48, "ES, Salimans et al.": 10 * 1440}


def cpu_record_table(folder: Path) -> str:
    """tools/cpu_record records (`folder/seed=N/summary.json`): per training seed, how far it got, its measured
    CPU, and, for a seed short of the target, the CPU-minutes if it reached it after the projection's episodes."""
    docs = sorted(((int(d.name[5:]), _load(d / "summary.json")) for d in folder.glob("seed=*")
                   if (d / "summary.json").is_file()), key=lambda pair: pair[0])
    if not docs:
        raise ValueError(f"{folder}: no seed=N/summary.json")
    theirs = ", ".join(f"{name} {minutes}" for name, minutes in CPU_MINUTES_TO_6000.items())
    lines = ["| training seed | iterations (episodes) | validation return: first → last (best) | reached target "
             "| CPU-minutes (wall h, segments) | CPU-ms per env step | steps per episode now "
             f"| CPU-minutes had it reached the target at the paper's episodes (projection; {theirs}) |",
             "|---:|---:|---|---:|---:|---:|---:|---:|"]
    for seed, doc in docs:
        returns = [p["eval_return"] for p in doc["curve"]]
        proj = doc.get("projection") or {}
        reached = "–" if doc["target_iteration"] is None else f"it. {doc['target_iteration']}"
        measured = doc.get("cpu_minutes_to_target", round(doc["cpu_s"] / 60, 1))
        if doc["target_iteration"] is not None:
            ahead = "measured"
        elif proj:
            ahead = f"{proj['cpu_minutes_low']}–{proj['cpu_minutes_high']} at {proj['episodes']} episodes"
        else:
            ahead = "–"
        lines.append(f"| {seed} | {doc['iterations']} ({proj.get('episodes_done', '–')}) | {returns[0]:.0f} → "
                     f"{returns[-1]:.0f} ({max(returns):.0f}) | {reached} | {measured:.0f} "
                     f"({doc['wall_s'] / 3600:.1f}, {doc['segments']}) | {proj.get('cpu_ms_per_env_step', '–')} | "
                     f"{proj.get('episode_steps_now', '–')} | {ahead} |")
    return "\n".join(lines)


def implementations_table(engine_dir: Path, *others: Path) -> str:
    """This engine's V2-t (a sweep over training seeds) against other runs of the same task and budget: more
    engine sweeps (e.g. with `workers.clip_actions: false`) and tools/reference_ars folders (one `seed=N.json`
    per training seed, e.g. with `--clip`). Per run: how many seeds reach Mania et al.'s threshold (Wilson 95 %
    CI), episodes to it per seed, the final policy's test return over seeds (t CI); then against the first,
    Fisher's exact test of equal reach rates, the difference of the final returns (Welch) and P(first > other)."""
    def engine_config(folder: Path) -> dict[str, Any]:
        cell = _load(folder / "results.json")["cells"][0]["cell"]
        return yaml.safe_load((folder / "cells" / cell / "config.yaml").read_text())

    first_alpha = (engine_config(engine_dir).get("ars") or {}).get("step_size")

    def engine(folder: Path) -> tuple[str, str, list[int | None], list[float]]:
        cells = _load(folder / "results.json")["cells"]
        config = engine_config(folder)
        raw = not (config.get("workers") or {}).get("clip_actions", True)
        v1 = not (config.get("ars") or {}).get("normalize", True)
        env_id = config["workers"]["env"].removeprefix("gymnasium:")
        threshold = MANIA_TABLE1[env_id.split("-")[0]][0]
        name = ("this engine, V1-t (`ars.normalize: false`)" if v1 else
                "this engine, raw actions (`workers.clip_actions: false`)" if raw else "this engine (`ars-dist sweep`)")
        alpha = (config.get("ars") or {}).get("step_size")
        if alpha != first_alpha:  # e.g. an α tuned on the validation seeds, beside the paper's
            name = name.replace("this engine", f"this engine at α = {alpha:g}", 1)
        return name, env_id, [episodes_to_threshold(c["learning_curve"], threshold) for c in cells], \
            [c["controllers"]["ars"]["return"] for c in cells]

    def reference(folder: Path) -> tuple[str, str, list[int | None], list[float]]:
        refs = [_load(path) for path in sorted(folder.glob("seed=*.json"), key=lambda q: int(q.stem[5:]))]
        if not refs:
            raise ValueError(f"{folder}: no seed=N.json")
        env_id = refs[0]["settings"]["env"]
        threshold = MANIA_TABLE1[env_id.split("-")[0]][0]
        name = ("independent V2-t, actions clipped (`tools.reference_ars --clip`)" if refs[0]["settings"].get("clip")
                else "independent V2-t (`tools.reference_ars`)")
        return name, env_id, [episodes_to_threshold(r["learning_curve"], threshold) for r in refs], \
            [r["test_return"] for r in refs]

    runs = [engine(engine_dir)] + [engine(f) if (f / "results.json").is_file() else reference(f) for f in others]
    env_id = runs[0][1]
    threshold = MANIA_TABLE1[env_id.split("-")[0]][0]
    lines = [f"| {env_id}, threshold {threshold} | training seeds | seeds reaching it (95 % CI) | episodes to it, "
             "per seed | median of those reaching it | final return (test seeds), mean ± 95 % CI over seeds |",
             "|---|---:|---:|---|---:|---:|"]
    for name, _env, reached, finals in runs:
        k = sum(r is not None for r in reached)
        lo, hi = seed_stats.wilson(k, len(reached))
        hit = sorted(r for r in reached if r is not None)
        median = "–" if not hit else f"{float(np.median(hit)):.0f}"
        lines.append(f"| {name} | {len(reached)} | {k}/{len(reached)} ({lo:.2f}–{hi:.2f}) | "
                     f"{', '.join('–' if r is None else str(r) for r in reached)} | {median} | "
                     f"{_pm(evaluation.spread(finals), 0)} |")
    _first, _env, mine, my_final = runs[0]
    lines.append("")
    for name, _env, theirs, their_final in runs[1:]:
        p = seed_stats.fisher_exact(sum(r is not None for r in mine), len(mine), sum(r is not None for r in theirs),
                                    len(theirs))
        diff = seed_stats.welch(my_final, their_final)
        better = seed_stats.probability_of_improvement(my_final, their_final)
        short = name.split(" (")[0]
        lines.append(f"Against {short if short.startswith('this') else 'the ' + short}: equal reach rates, "
                     f"Fisher's exact p = {p:.2f}; final "
                     f"return, engine − it: {evaluation.signed(diff['mean'], diff['ci95'], 0)} (Welch); "
                     f"P(engine seed > its seed) = {better['p']:.2f} ({better['lo']:.2f}–{better['hi']:.2f}, "
                     "stratified bootstrap).")
    return "\n".join(lines)


def peers_table(*folders: Path) -> str:
    """tools/peers on one task: per implementation (a folder of seed=N.json), the training env steps per
    second, how many seeds reach Mania et al.'s threshold and the episodes and training wall-clock to it
    (medians over the seeds reaching it), the final test return over seeds, the peak memory of the whole
    process tree and the process's whole wall time (start-up and evaluations included). The speed is also given
    as a ratio to the engine's run of the same training seed (median over seeds): tools/peers runs a seed's
    implementations one after another, so each ratio is measured in one session on one machine, even when the
    seeds of a table ran in sessions whose machines differ in speed. Several folders (one per session, each
    with its own engine runs): an implementation's row comes from the first folder that holds it, its ratio
    from that folder's engine, and the engine's row from the first folder."""
    from tools.peers import IMPLEMENTATIONS

    impls = [next(f / i for f in folders if any((f / i).glob("seed=*.json"))) for i in IMPLEMENTATIONS
             if any(any((f / i).glob("seed=*.json")) for f in folders)]
    if not impls:
        raise ValueError(f"{', '.join(map(str, folders))}: no IMPL/seed=N.json")

    def speed(run: dict[str, Any]) -> float:
        return float(run["env_steps"] / run["train_wall_s"])

    engines = {f: {r["seed"]: speed(r) for r in map(_load, sorted((f / "engine").glob("seed=*.json")))}
               for f in folders}
    lines = ["| implementation | seeds | env steps/s (training) | ÷ the engine's, same seed (median) | seeds reaching "
             "the threshold (95 % CI) | episodes to it (median) | training wall to it (s, median) | final return "
             "(test seeds), mean ± 95 % CI | peak memory (MB, PSS) | whole run (s) |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for impl in impls:
        runs = [_load(path) for path in sorted(impl.glob("seed=*.json"))]
        engine = engines[impl.parent]
        ratios = [speed(r) / engine[r["seed"]] for r in runs if r["seed"] in engine]
        threshold = MANIA_TABLE1.get(runs[0]["task"]["env_id"].split("-")[0], (None, None))[0]
        hits = [next((p for p in r["curve"] if p["eval_return"] >= threshold), None) if threshold else None
                for r in runs]
        reached = [h for h in hits if h is not None]
        lo, hi = seed_stats.wilson(len(reached), len(runs))
        share = f"{len(reached)}/{len(runs)} ({lo:.2f}–{hi:.2f})" if threshold else "– (no threshold)"

        def median(values: list[float], digits: int = 0) -> str:
            return "–" if not values else f"{float(np.median(values)):.{digits}f}"

        lines.append(
            f"| {impl.name} | {len(runs)} | {median([speed(r) for r in runs])} | {median(ratios, 2)} | "
            f"{share} | {median([h['episodes'] for h in reached])} | "
            f"{median([h['train_wall_s'] for h in reached])} | "
            f"{_pm(evaluation.spread([r['test_return'] for r in runs]), 0)} | "
            f"{median([r['peak_pss_mb'] for r in runs])} | {median([r['process_wall_s'] for r in runs])} |")
    return "\n".join(lines)


def _sweep_tuning_runs(folder: Path) -> list[dict[str, Any]]:
    """A sweep's cells as tools/peers tuning runs: the engine, its grid values (the seed apart) as settings."""
    runs = []
    for cell in _load(folder / "results.json")["cells"]:
        config = yaml.safe_load((folder / "cells" / cell["cell"] / "config.yaml").read_text())
        curve = cell["learning_curve"]
        runs.append({"implementation": "engine", "seed": config["seed"], "curve": curve,
                     "episodes": curve[-1]["episodes"] if curve else 0,
                     "task": {"env_id": config["workers"]["env"].removeprefix("gymnasium:")},
                     "settings": {k.split(".")[-1]: v for k, v in cell["values"].items() if k != "seed"}})
    return sorted(runs, key=lambda r: sorted(r["settings"].items()))


def peers_tuning_table(folder: Path) -> str:
    """A tuning of one peer on the validation seeds: `folder/SETTING/IMPL/seed=N.json` per candidate (tools/peers
    runs), each with the settings it was given, its budget, and its validation returns (the last evaluation, the
    best, and the episodes to the first reaching Mania et al.'s threshold). A sweep folder (`results.json`, e.g.
    the engine's α on a grid) gives the same rows, one per cell, its grid values but the seed as settings."""
    if (folder / "results.json").is_file():
        runs = _sweep_tuning_runs(folder)
    else:
        runs = sorted((_load(path) for path in folder.glob("*/*/seed=*.json")),
                      key=lambda r: sorted(r.get("settings", {}).items()))
    if not runs:
        raise ValueError(f"{folder}: no SETTING/IMPL/seed=N.json")
    lines = ["| implementation | settings | training seed | episodes | validation return, last | validation return, "
             "best | episodes to the threshold |", "|---|---|---:|---:|---:|---:|---:|"]
    for r in runs:
        threshold = MANIA_TABLE1.get(r["task"]["env_id"].split("-")[0], (None, None))[0]
        returns = [p["eval_return"] for p in r["curve"]]
        hit = next((p["episodes"] for p in r["curve"] if threshold and p["eval_return"] >= threshold), None)
        given = ", ".join(f"{k} {v:g}" for k, v in sorted(r.get("settings", {}).items())) or "–"
        lines.append(f"| {r['implementation']} | {given} | {r['seed']} | {r['episodes']} | {returns[-1]:.0f} | "
                     f"{max(returns):.0f} | {'–' if hit is None else hit} |")
    return "\n".join(lines)


def signal_prediction_table(*docs: Path) -> str:
    """ars_workers.route.signal_prediction documents (one per demand): per signal, how far the predicted time to
    the next green was from when it came, over every not-green step of every link, and how often the green
    fell inside the band."""
    lines = ["| signal | demand | cycles | samples | bias (s) | mean abs error (s) | 95th pct (s) | max (s) | "
             "green inside the band | mean band width (s) |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for path in docs:
        doc = _load(path)
        command = doc["provenance"]["command"]
        demand = Path(command[command.index("--routes") + 1]).name if "--routes" in command else "none"
        for tls, s in doc["signals"].items():
            lines.append(f"| {tls} | {demand} | {s['cycles']} | {s['samples']} | {s['mean_error_s']:+.2f} | "
                         f"{s['mean_abs_error_s']:.2f} | {s['p95_abs_error_s']:.1f} | {s['max_abs_error_s']:.1f} | "
                         f"{100 * s['within_band']:.1f} % | {s['mean_band_width_s']:.1f} |")
    return "\n".join(lines)


def actuation_table(*paths: Path) -> str:
    """What actuated signals cost each controller against the same network run fixed-time: sweeps' results.json
    in (fixed-time, actuated) pairs, one pair per policy class, the same training and test seeds in both. Per
    controller the mean over training seeds on each network and its gain over IDM there; the cost is how much
    of that gain actuation takes, (c − IDM) actuated − (c − IDM) fixed, paired per test seed within a training
    seed, then the mean ± 95 % t CI over the training seeds (for IDM's and GLOSA's fixed rules, over the test
    seeds: the variation of one fixed controller)."""
    if len(paths) % 2:
        raise ValueError("actuation: give results.json files in (fixed-time, actuated) pairs")
    lines = ["| controller | training seeds | return, fixed-time | return, actuated | energy/veh (Wh), fixed → "
             "actuated | delay/veh (s), fixed → actuated | return − IDM's, fixed-time | return − IDM's, actuated "
             "| lost to actuation (return) | cut (fixed/actuated) |", "|---|---:|---:|---:|---|---|---:|---:|---:|---|"]

    def by_seed(path: Path) -> dict[Any, dict[str, Any]]:
        return {c["values"].get("seed"): c for c in _load(path)["cells"]}

    def gain(cell: dict[str, Any], controller: str) -> dict[int, float]:  # test seed → return − IDM's
        idm = {e["seed"]: e["return"] for e in cell["controllers"]["idm"]["episodes"]}
        return {e["seed"]: e["return"] - idm[e["seed"]] for e in cell["controllers"][controller]["episodes"]}

    rows: list[tuple[str, list[dict[str, Any]], list[dict[str, Any]], str]] = []
    baselines: list[tuple[str, list[dict[str, Any]], list[dict[str, Any]], str]] = []
    for k in range(0, len(paths), 2):
        fixed, actuated = by_seed(paths[k]), by_seed(paths[k + 1])
        seeds = sorted(set(fixed) & set(actuated), key=str)
        pairs = ([fixed[s] for s in seeds], [actuated[s] for s in seeds])
        cell_dir = paths[k].parent / "cells" / pairs[0][0]["cell"]
        config = next(p for p in (cell_dir / "config.yaml", cell_dir / "run" / "config.yaml") if p.is_file())
        linear = (yaml.safe_load(config.read_text()).get("mdp") or {}).get("base_controller", "none") == "none"
        rows.append(("ARS, linear" if linear else "ARS, residual on GLOSA", *pairs, "ars"))
        if k == 0:  # the fixed rules after the learners
            baselines = [("GLOSA", pairs[0][:1], pairs[1][:1], "glosa"), ("IDM", pairs[0][:1], pairs[1][:1], "idm")]
    rows += baselines
    def mean(cells: list[dict[str, Any]], controller: str, key: str) -> float:
        return float(np.mean([c["controllers"][controller][key] for c in cells]))

    for label, fixed_cells, actuated_cells, controller in rows:
        costs = []  # per training seed: (c − IDM) actuated − (c − IDM) fixed on each test seed
        for f, a in zip(fixed_cells, actuated_cells, strict=True):
            gf, ga = gain(f, controller), gain(a, controller)
            costs.append([ga[s] - gf[s] for s in gf if s in ga])
        over_seeds = controller == "ars" and len(costs) > 1
        cost = seed_stats.mean_ci([float(np.mean(c)) for c in costs] if over_seeds else costs[0])
        mark = "" if over_seeds else " ¹"
        gains = [float(np.mean([np.mean(list(gain(c, controller).values())) for c in cells]))
                 for cells in (fixed_cells, actuated_cells)]
        returns = [f"{mean(cells, controller, 'return'):.1f}" for cells in (fixed_cells, actuated_cells)]
        cuts = [sum(c["controllers"][controller].get("cut_episodes", 0) for c in cells)
                for cells in (fixed_cells, actuated_cells)]
        cut = f"{cuts[0]}/{cuts[1]}" + (" †" if any(cuts) else "")
        cols = [f"{mean(fixed_cells, controller, k):.2f} → {mean(actuated_cells, controller, k):.2f}"
                for k in ("energy_per_vehicle_wh", "delay_per_vehicle_s")]
        lines.append(f"| {label} | {len(fixed_cells) if controller == 'ars' else '–'} | {returns[0]} | {returns[1]} "
                     f"| {cols[0]} | {cols[1]} | {gains[0]:+.1f} | {gains[1]:+.1f} | "
                     f"{evaluation.signed(0.0 - cost['mean'], cost['ci95'], 1)}{mark} | {cut} |")
    lines += ["", "Lost to actuation: how much of the controller's gain over IDM (the ARS ego's null action) "
              "actuated signals take, (c − IDM)_fixed − (c − IDM)_actuated, positive = a loss; paired per test "
              "seed, then the mean ± 95 % t CI over the training seeds. ¹ a fixed rule (or one training seed): the "
              "CI is over the test seeds, the variation of one fixed controller, not of a learner. † some episodes "
              "did not end with the platoon across (cut): energy is over the others only, the return counts them."]
    return "\n".join(lines)


def _over_seeds(cells: list[dict[str, Any]], controller: str, key: str) -> dict[str, Any]:
    """Mean ± 95 % CI over training seeds of each cell's mean (a trained controller)."""
    return evaluation.spread([c[controller].get(key) for c in cells if controller in c])


def _stats(res: dict[str, Any] | None, key: str) -> dict[str, Any] | None:
    """Mean ± 95 % CI over evaluation episodes (a baseline: the same for every training seed)."""
    return None if res is None else res.get("stats", {}).get(key)


def _against_glosa(mine: list[tuple[int, dict[str, Any]]]) -> list[str]:
    """GLOSA's return and the one policy − GLOSA on the return, paired per training seed over the test
    seeds, with the verdict (columns of the contexts table)."""
    pairs = [{"controllers": {"one": c["ars"], "glosa": c["glosa"]}} for _seed, c in mine if "glosa" in c]
    if not pairs:
        return ["–", "–", "–"]
    diff = seed_stats.paired_over_seeds(pairs, "one", "glosa")
    one = diff.get("one_minus_glosa_seeds") == 1
    return [_pm(_stats(mine[0][1]["glosa"], "return"), 1),
            evaluation.signed(diff.get("one_minus_glosa_return"),
                              diff.get("one_minus_glosa_return_ci95" + ("_one_policy" if one else "")), 1)
            + (" ¹" if one else ""),
            seed_stats.verdict(diff.get("one_minus_glosa_return"), diff.get("one_minus_glosa_return_ci95"),
                               diff.get("one_minus_glosa_seeds", 0), "one policy", "GLOSA")]


def contexts_table(folder: Path) -> str:
    """One policy trained over drawn contexts (`generalist/`, a sweep with evaluate_in) against a policy
    trained in each context alone (`specialists/`, a sweep over the same fixed values), IDM and GLOSA:
    per context energy and delay per vehicle and the return, and the one policy's loss against the
    per-context one paired by training seed and test seed."""
    general = _load(folder / "generalist" / "results.json")["cells"]
    # the specialists may land later than the generalist: until then their columns are "–"
    special = (_load(folder / "specialists" / "results.json")["cells"]
               if (folder / "specialists" / "results.json").is_file() else [])
    labels = list(general[0].get("evaluated_in", {})) if general else []
    # a network set (scenario.network_names in the evaluate_in overrides): the contexts are intersections
    networks = any("scenario.network_names" in general[0]["evaluated_in"][label]["overrides"] for label in labels)
    noun = "intersection" if networks else "context"
    lines = [f"| {noun} | one policy: energy/veh (Wh) | delay/veh (s) | return | per-{noun} policy: energy/veh (Wh) "
             f"| delay/veh (s) | return | one − per-{noun}: return | energy (Wh) | delay (s) | verdict "
             "| IDM energy/veh (Wh) | IDM delay/veh (s) | IDM return | GLOSA energy/veh (Wh) | GLOSA delay/veh (s) "
             f"| GLOSA return | one − GLOSA: return | verdict against GLOSA | cut (one / per-{noun}) "
             "| training seeds |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---|---|"]

    def row(label: str, mine: list[tuple[int, dict[str, Any]]], theirs: list[tuple[int, dict[str, Any]]]) -> str:
        base = mine[0][1] if mine else {}
        cells = [label]
        for group in (mine, theirs):
            cells += [_pm(_over_seeds([c for _seed, c in group], "ars", k), d) if group else "–"
                      for k, d in (("energy_per_vehicle_wh", 2), ("delay_per_vehicle_s", 2), ("return", 1))]
        own = dict(theirs)  # the same training seed in both sweeps, evaluated on the same test seeds
        pairs = [{"controllers": {"one": c["ars"], "own": own[seed]["ars"]}} for seed, c in mine if seed in own]
        diff = seed_stats.paired_over_seeds(pairs, "one", "own") if pairs else {}
        one = diff.get("one_minus_own_seeds") == 1  # one training seed: its test seeds' CI, marked ¹
        cells += [evaluation.signed(diff.get(f"one_minus_own_{k}"),
                                    diff.get(f"one_minus_own_{k}_ci95" + ("_one_policy" if one else "")), d)
                  + (" ¹" if one else "") for k, d in (("return", 1), ("energy_wh", 2), ("delay_s", 2))]
        cells.append(seed_stats.verdict(diff.get("one_minus_own_return"), diff.get("one_minus_own_return_ci95"),
                                        diff.get("one_minus_own_seeds", 0), "one policy", f"per-{noun}")
                     if pairs else "–")
        cells += [_pm(_stats(base.get("idm"), k), d) for k, d in
                  (("energy_per_vehicle_wh", 2), ("delay_per_vehicle_s", 2), ("return", 1))]
        cells += [_pm(_stats(base.get("glosa"), k)) for k in ("energy_per_vehicle_wh", "delay_per_vehicle_s")]
        cells += _against_glosa(mine)
        cuts = [sum(c["ars"].get("cut_episodes", 0) for _seed, c in group) for group in (mine, theirs)]
        cells.append(f"{cuts[0]} / {cuts[1] if theirs else '–'}")
        cells.append(f"{len(mine)} / {len(theirs) if theirs else '–'}")
        for i, group in enumerate((mine, theirs)):  # † on the energy of a policy with cut episodes
            if group and cuts[i]:
                cells[1 + 3 * i] += " †"
        return "| " + " | ".join(cells) + " |"

    for label in labels:
        overrides = general[0]["evaluated_in"][label]["overrides"]
        mine = [(c["values"]["seed"], c["evaluated_in"][label]["controllers"]) for c in general]
        theirs = [(c["values"]["seed"], c["controllers"]) for c in special
                  if all(overrides.get(k) == v for k, v in c["values"].items() if k != "seed")]
        names = overrides.get("scenario.network_names") or []
        shown = label if not networks else (f"{names[0]} (held out)" if len(names) == 1 else
                                            f"{', '.join(names)} (drawn per test seed)")
        lines.append(row(shown, mine, theirs))
    drawn = ("the training intersections (drawn per test seed)" if networks else
             "drawn (each test seed its own context)")
    lines.append(row(drawn, [(c["values"]["seed"], c["controllers"]) for c in general], []))
    walls = [c["provenance"]["wall_s"] for c in general]
    special_walls = [c["provenance"]["wall_s"] for c in special]
    lines += ["", "ARS: mean ± 95 % CI over the training seeds (each the mean of its test episodes); "
              f"one − per-{noun}: per training seed the mean paired difference over the test seeds (the same "
              "seed's two policies), then mean ± 95 % t CI over the training seeds (a positive return, negative "
              "energy or delay favour the one policy; ¹ one training seed: the CI over its test seeds, of one "
              "fixed pair of policies); verdict: who is ahead beyond that CI, else level; IDM, "
              "GLOSA: mean ± 95 % CI over the test episodes; cut: test episodes (summed over the training seeds) "
              "that did not end with the platoon across, marked † on the energy, which is over the others only.",
              f"Wall time per cell (its training and all its evaluations; the sweep file's `parallel` cells at a "
              f"time on the pool): the "
              f"one policy {sum(walls) / len(walls):.0f} s on average over {len(walls)} training seeds "
              f"(its evaluations in every {noun} included); "
              + (f"the per-{noun} policies {sum(special_walls):.0f} s for all {len(special_walls)} cells "
                 f"({sum(special_walls) / len(special_walls):.0f} s each)." if special_walls else
                 f"the per-{noun} policies are not published yet.")]
    return "\n".join(lines)


WINDOW_LABELS = {"line": "at the line (0 m)", "past100": "100 m past the line"}


def meter_table(path: Path) -> str:
    """A sweep over mdp.meter_after_line × training seed whose every policy was also evaluated under each
    window (evaluate_in): per window measured, the policies trained under each window (ARS over the training
    seeds, ARS − GLOSA paired per training seed), then trained-past − trained-at-the-line paired by training
    seed (the same seed's two policies on the same test seeds), with IDM and GLOSA under that window."""
    cells = _load(path)["cells"]
    trained = sorted({c["values"]["mdp.meter_after_line"] for c in cells})
    labels = list(cells[0].get("evaluated_in", {})) if cells else []
    lines = ["| energy and delay metered | ARS trained with | ARS energy/veh (Wh) | ARS delay/veh (s) | ARS return "
             "| ARS − GLOSA return | verdict | GLOSA energy/veh (Wh) | GLOSA delay/veh (s) | GLOSA return "
             "| IDM energy/veh (Wh) | IDM delay/veh (s) | IDM return | cut (ARS) | training seeds |",
             "|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---|"]
    for label in labels:
        measured = WINDOW_LABELS.get(label, label)
        group = {m: [(c["values"]["seed"], c["evaluated_in"][label]["controllers"]) for c in cells
                     if c["values"]["mdp.meter_after_line"] == m] for m in trained}
        base = group[trained[0]][0][1]
        for m in trained:
            ctl = [res for _seed, res in group[m]]
            diff = seed_stats.paired_over_seeds([{"controllers": res} for res in ctl], "ars", "glosa")
            cut = sum(res["ars"].get("cut_episodes", 0) for res in ctl)
            cells_out = [measured, f"{m:g} m past the line" if m else "the line (0 m)"]
            cells_out += [_pm(_over_seeds(ctl, "ars", k), d) + (" †" if cut and i == 0 else "")
                          for i, (k, d) in enumerate((("energy_per_vehicle_wh", 2), ("delay_per_vehicle_s", 2),
                                                       ("return", 1)))]
            cells_out.append(evaluation.signed(diff.get("ars_minus_glosa_return"),
                                               diff.get("ars_minus_glosa_return_ci95"), 1))
            cells_out.append(seed_stats.verdict(diff.get("ars_minus_glosa_return"),
                                                diff.get("ars_minus_glosa_return_ci95"),
                                                diff.get("ars_minus_glosa_seeds", 0), "ARS", "GLOSA"))
            for controller in ("glosa", "idm"):
                cells_out += [_pm(_stats(base[controller], k), d) for k, d in
                              (("energy_per_vehicle_wh", 2), ("delay_per_vehicle_s", 2), ("return", 1))]
            cells_out += [str(cut), str(len(ctl))]
            lines.append("| " + " | ".join(cells_out) + " |")
        if len(trained) == 2:
            own = dict(group[trained[0]])
            pairs = [{"controllers": {"past": res["ars"], "line": own[seed]["ars"]}}
                     for seed, res in group[trained[1]] if seed in own]
            diff = seed_stats.paired_over_seeds(pairs, "past", "line")
            cells_out = [f"**{measured}**", f"**{trained[1]:g} m − 0 m, paired by training seed**"]
            cells_out += [evaluation.signed(diff.get(f"past_minus_line_{k}"), diff.get(f"past_minus_line_{k}_ci95"), d)
                          for k, d in (("energy_wh", 2), ("delay_s", 2), ("return", 1))] + ["–"]
            cells_out.append(seed_stats.verdict(diff.get("past_minus_line_return"),
                                                diff.get("past_minus_line_return_ci95"),
                                                diff.get("past_minus_line_seeds", 0), f"trained {trained[1]:g} m",
                                                "trained at the line"))
            cells_out += ["–"] * 7 + [str(len(pairs))]
            lines.append("| " + " | ".join(cells_out) + " |")
    seeds = cells[0]["seeds"] if cells else []
    lines += ["", f"Every policy on the same {len(seeds)} test seeds ({seeds[0]}–{seeds[-1]}) under each window. ARS: "
              "mean ± 95 % CI over the training seeds (each the mean of its test episodes); ARS − GLOSA and the "
              "bold rows: per training seed the mean paired difference over the test seeds, then mean ± 95 % t CI "
              "over the training seeds (bold: the same training seed's two policies; the columns there are energy, "
              "delay and return); verdict: who is ahead beyond that CI, else level; GLOSA, IDM: mean ± 95 % CI over "
              "the test episodes; cut: test episodes that did not end with the platoon across († on the energy)."
              if seeds else ""]
    return "\n".join(lines)


def _trained_window(folder: Path, cell: dict[str, Any]) -> str:
    """The energy/delay window the cell was trained and first evaluated under, from its published config
    (`as trained` alone where the folder holds none)."""
    config = folder / "cells" / cell["cell"] / "config.yaml"
    if not config.exists():
        return "as trained"
    metres = float((yaml.safe_load(config.read_text()).get("mdp") or {}).get("meter_after_line") or 0.0)
    return "as trained (the line, 0 m)" if metres == 0 else f"as trained ({metres:g} m past the line)"


def windows_table(path: Path) -> str:
    """Policies trained with one energy/delay window (the cell's own, mdp.meter_after_line) and also evaluated
    under others (evaluate_in, e.g. past100): per grid point and window, ARS over the training seeds, GLOSA
    and IDM, and ARS − GLOSA paired per training seed with P(ARS > GLOSA) and the verdict, so a lead won at
    the line can be seen to survive (or not) the re-acceleration metered past it."""
    doc = _load(path)
    lines = ["| grid point | energy and delay metered | ARS energy/veh (Wh) | ARS delay/veh (s) | ARS return "
             "| GLOSA energy/veh (Wh) | GLOSA delay/veh (s) | GLOSA return | IDM return | ARS − GLOSA return "
             "| P(ARS > GLOSA) | verdict | cut (ARS/GLOSA) | training seeds |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|---|"]
    for _values, members in sweep_tables.by_grid_point(doc["cells"]):
        windows = [(_trained_window(path.parent, members[0]), members)] + [
            (WINDOW_LABELS.get(label, label),
             [m | {"controllers": m["evaluated_in"][label]["controllers"]} for m in members])
            for label in members[0].get("evaluated_in", {})]
        for measured, group in windows:
            ctl = [m["controllers"] for m in group]
            paired = sweep_tables.versus_cells(sweep_tables.versus_over_seeds(group, "ars", "glosa"), "ars", "glosa")
            cut_ars = sum(c["ars"].get("cut_episodes", 0) for c in ctl)
            cut_glosa = ctl[0]["glosa"].get("cut_episodes", 0)
            row = [_point(members[0]["values"]), measured,
                   _pm(_over_seeds(ctl, "ars", "energy_per_vehicle_wh")) + (" †" if cut_ars else ""),
                   _pm(_over_seeds(ctl, "ars", "delay_per_vehicle_s")), _pm(_over_seeds(ctl, "ars", "return"), 1),
                   _pm(_stats(ctl[0]["glosa"], "energy_per_vehicle_wh")) + _cut_mark(ctl[0]["glosa"]),
                   _pm(_stats(ctl[0]["glosa"], "delay_per_vehicle_s")), _pm(_stats(ctl[0]["glosa"], "return"), 1),
                   _pm(_stats(ctl[0].get("idm"), "return"), 1), f"**{paired[0]}**", paired[3], f"**{paired[4]}**",
                   f"{cut_ars}/{cut_glosa}", str(len(group))]
            lines.append("| " + " | ".join(row) + " |")
    seeds = doc["cells"][0]["seeds"] if doc["cells"] else []
    lines += ["", f"Every policy on the same {len(seeds)} test seeds ({seeds[0]}–{seeds[-1]}) under each window. ARS: "
              "mean ± 95 % CI over the training seeds (each the mean of its test episodes); ARS − GLOSA: per "
              "training seed the mean paired difference over the test seeds, then mean ± 95 % t CI over the "
              "training seeds, with P(ARS > GLOSA) (its 95 % interval) and the verdict: who is ahead beyond that "
              "CI, else level; GLOSA, IDM: mean ± 95 % CI over the test episodes; cut: test episodes that did not "
              "end with the platoon across († on the energy)." if seeds else "no cells"]
    return "\n".join(lines)


def _paper_row(point: dict[str, Any]) -> tuple[str, tuple[float, float] | None]:
    """The grid point's label and the paper's ARS (delay, energy) for it: ω1/ω2 (Table III) or the reward
    (Table II); a grid on any other axis has no paper row to stand beside (a ValueError)."""
    if set(point) == {"mdp.weights"}:
        label = sweep_tables.weights_label(point["mdp.weights"])[1]
        return label, PAPER_ARS_TABLE3.get(label)
    if set(point) == {"mdp.reward"}:
        return str(point["mdp.reward"]), PAPER_ARS_TABLE2.get(point["mdp.reward"])
    raise ValueError(f"paper table: grid point {point} is neither Table II's mdp.reward nor Table III's mdp.weights")


def paper_table(path: Path) -> str:
    """A sweep's ARS rows next to the paper's (Table II by reward, Table III by ω1/ω2): delay and energy per
    vehicle, mean ± 95 % CI over the training seeds (each the mean of its test episodes), and the paper's
    "Imp." (% less than IDM), theirs against their IDM and ours against ours."""
    cells = _load(path)["cells"]
    lines = ["| grid point | paper ARS delay/veh (s) | ARS delay/veh (s) | paper ARS energy/veh (Wh) "
             "| ARS energy/veh (Wh) | ARS cut | paper Imp. delay | Imp. delay | paper Imp. energy | Imp. energy "
             "| GLOSA delay/veh (s) | GLOSA energy/veh (Wh) | training seeds |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]

    def pct(x: float | None) -> str:
        return "–" if x is None else f"{x:.1f}%"

    idms = {json.dumps([c["controllers"]["idm"][k] for k in ("delay_per_vehicle_s", "energy_per_vehicle_wh")])
            for c in cells}
    if len(idms) != 1:  # one IDM row: the grid (weights, reward) must not change the scenario IDM drives in
        raise ValueError(f"paper table: {path} has {len(idms)} different IDM results, one expected")
    idm = cells[0]["controllers"]["idm"]
    for point, members in sweep_tables.by_grid_point(cells):
        label, paper = _paper_row(point)
        ctl = [m["controllers"] for m in members]
        delay, energy = (_over_seeds(ctl, "ars", k) for k in ("delay_per_vehicle_s", "energy_per_vehicle_wh"))
        glosa = ctl[0].get("glosa")
        ours = [evaluation.saved_pct(idm.get(k), st["mean"]) for k, st in
                (("delay_per_vehicle_s", delay), ("energy_per_vehicle_wh", energy))]
        theirs = [None, None] if paper is None else [
            evaluation.saved_pct(PAPER_IDM[k], v) for k, v in zip(("delay_per_vehicle_s", "energy_per_vehicle_wh"),
                                                                  paper, strict=True)]
        cut = sum(c["ars"].get("cut_episodes", 0) for c in ctl)
        lines.append(
            f"| {label} | {'–' if paper is None else f'{paper[0]:.2f}'} | {_pm(delay)} | "
            f"{'–' if paper is None else f'{paper[1]:.2f}'} | {_pm(energy)}{' †' if cut else ''} | {cut} | "
            f"{pct(theirs[0])} | {pct(ours[0])} | "
            f"{pct(theirs[1])} | {pct(ours[1])} | {_pm(_stats(glosa, 'delay_per_vehicle_s'))} | "
            f"{_pm(_stats(glosa, 'energy_per_vehicle_wh'))} | {len(members)} |")
    lines.append(f"| IDM | {PAPER_IDM['delay_per_vehicle_s']:.2f} | {_pm(_stats(idm, 'delay_per_vehicle_s'))} | "
                 f"{PAPER_IDM['energy_per_vehicle_wh']:.2f} | {_pm(_stats(idm, 'energy_per_vehicle_wh'))} "
                 f"| {idm.get('cut_episodes', 0)} | – | – | – | – | – | – | – |")
    seeds = cells[0]["seeds"] if cells else []
    lines += ["", f"Paper: its Table II/III ARS rows per vehicle (Table II's platoon totals ÷ 4; its DR row beside "
              f"both readings of DR), Imp. against its own IDM row (Table II: "
              f"{PAPER_IDM['delay_per_vehicle_s']:.2f} s, {PAPER_IDM['energy_per_vehicle_wh']:.2f} Wh). "
              f"Here: mean ± 95 % CI over the training seeds of each "
              f"policy's mean over {len(seeds)} test episodes"
              + (f" ({seeds[0]}–{seeds[-1]})" if seeds else "") + "; IDM and GLOSA: mean ± 95 % CI over the "
              "test episodes; Imp. against this IDM; cut: test episodes without the platoon across (summed over "
              "the training seeds; † energy over the others only)."]
    return "\n".join(lines)


def time_to_policy_table(*paths: Path) -> str:
    """`python -m ars_dist.experiments.time_to_policy RUN --json FILE` documents, one row each: the wall to
    the final θ and to 95 % of the way from the first evaluated validation return to the final one."""
    lines = ["| run | iterations | wall to final θ (s) | evaluations | 95 % of the way at iteration | wall to it (s) "
             "| final validation return | θ sha256 |", "|---|---:|---:|---:|---:|---:|---:|---|"]
    for path in paths:
        d = _load(path)
        lines.append(f"| {d['label']} | {d['iterations']} | {d['wall_to_final_theta_s']:.0f} | {d['evaluations']} | "
                     f"{d['iteration_reaching_target']} | {d['wall_to_target_s']:.0f} | {d['final_eval_return']:.1f} | "
                     f"`{d.get('theta_sha256', '–')[:12]}` |")
    return "\n".join(lines)


def cluster_model_table(path: Path) -> str:
    """The cluster model's table (`python -m ars_dist.experiments.cluster_model RUN_DIR --json FILE`): iteration
    wall, speed-up and utilisation per K and N from one run's measured pair times."""
    from ars_dist.experiments import cluster_model

    doc = _load(path)
    split = (f" Split pairs: {doc['rollouts']} rollouts of a run of the same config whose pairs were split "
             f"(median {doc['rollout_s_median']:.2f} s; most pay their own pre-load), drawn 2K at a time, for every "
             "N > K (where the pool splits)." if "model_split" in doc else "")
    return cluster_model.markdown(doc) + (
        f"\nModel: the pool's dispatch replayed over pairs drawn from the {doc['pairs']} pairs the run measured "
        f"(median {doc['pair_s_median']:.1f} s, p90/p10 {doc['pair_s_p90_over_p10']:.1f}), 200 draws per cell; "
        f"straggler share = 1 − utilisation; the last column is the same draws dispatched as the pool did before "
        f"the hold-back (a second task always queued).{split} The driver and Ray added "
        f"{doc['driver_overhead_s']:.2f} s per iteration at the run's {doc['measured_workers']} workers (measured "
        "wall − modelled makespan, median)."
    )


KINDS: dict[str, Callable[..., str]] = {
    "cluster_model": cluster_model_table, "time_to_policy": time_to_policy_table,
    "paper": paper_table, "pooling": pooling_table, "headline": headline_table,
         "contexts": contexts_table, "bench": bench_table, "drl_tuning": drl_tuning_table,
         "bench_growth": bench_growth_table, "eval": eval_table, "per_seed": per_seed_table,
         "idm_calibration": idm_calibration, "versus": versus, "sweep": sweep_table, "mania": mania_table,
         "bench_env": bench_env_table, "drl_weights": drl_weights_table,
         "drl_beside": drl_beside_table,
         "implementations": implementations_table, "peers": peers_table, "peers_tuning": peers_tuning_table,
         "signal_prediction": signal_prediction_table, "actuation": actuation_table, "meter": meter_table,
         "windows": windows_table, "cpu_record": cpu_record_table}


def render(kind: str, path: str, root: Path) -> str:
    """The table of kind `kind` from `path` (comma-separated for a kind that reads more than one file)."""
    if kind not in KINDS:
        raise ValueError(f"unknown results table kind '{kind}' (choose from {', '.join(KINDS)})")
    return KINDS[kind](*(root / p for p in path.split(",")))


def blocks(readme: Path) -> list[tuple[str, str, str]]:
    """(kind, path, text between the markers) for every results block of a README."""
    return [(m.group(1), m.group(2), m.group(3)) for m in BLOCK.finditer(readme.read_text())]


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(list(argv if argv is not None else sys.argv[1:]))
    except (OSError, ValueError, KeyError) as exc:  # a missing file, a kind or grid the table cannot show
        print(f"error: {exc}", file=sys.stderr)
        return 2


def _main(argv: list[str]) -> int:
    write = "--write" in argv
    pages = [Path(a) for a in argv if a != "--write"] or [Path("README.md")]
    for page in pages:
        root = _repository_root(page)
        if write:  # fill every block in place from its file
            text = BLOCK.sub(lambda m, root=root: f"<!-- results: {m.group(1)} {m.group(2)} -->\n"
                                                  f"{render(m.group(1), m.group(2), root)}\n<!-- /results -->",
                             page.read_text())
            page.write_text(text)
            continue
        for kind, path, _text in blocks(page):
            print(f"<!-- results: {kind} {path} -->\n{render(kind, path, root)}\n<!-- /results -->\n")
    return 0


def _repository_root(page: Path) -> Path:
    """The folder the blocks' paths are relative to: the README's, or docs/'s parent for a page of the site."""
    folder = page.resolve().parent
    return folder.parent if folder.name == "docs" else folder


if __name__ == "__main__":
    sys.exit(main())
