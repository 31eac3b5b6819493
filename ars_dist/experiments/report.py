"""`ars-dist report RUN_DIR|SWEEP_DIR`: PNG figures (matplotlib) and a markdown page in report/.

Figures: training curves smoothed as in the paper (R_k ← 0.8·R_{k−1} + 0.2·R_k), seeds overlaid;
time–space diagrams of the platoon coloured by speed with the ego's signal drawn along the stop
line (paper Fig. 9), ARS next to IDM; bar charts of delay and energy per controller; sweep tables.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.experiments import evaluation, seed_stats, sweep_tables
from ars_dist.experiments.sweep_dir import SweepDir
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store.run_files import METRICS_FILE, PolicySnapshot, RunDir
from ars_dist.store.snapshots import load_snapshot

SMOOTHING = 0.8  # the paper's R_k ← 0.8 R_{k−1} + 0.2 R_k
FIG_DPI = 100
_SIGNAL_COLOURS = {"G": "#2ca02c", "y": "#ffbf00", "r": "#d62728"}


def smooth(values: list[float]) -> list[float]:
    out: list[float] = []
    for v in values:
        out.append(v if not out else SMOOTHING * out[-1] + (1 - SMOOTHING) * v)
    return out


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _rows(run_dir: Path) -> list[dict[str, Any]]:
    """The metrics rows of a run; a line that is not one (cut by a crash, or garbage) is skipped."""
    path = run_dir / METRICS_FILE
    rows = []
    for line in (path.read_bytes().decode("utf-8", errors="replace").splitlines() if path.exists() else []):
        try:
            row = json.loads(line)
        except ValueError:
            continue
        if isinstance(row, dict) and isinstance(row.get("iteration"), int) and \
                isinstance(row.get("reward_mean"), int | float):
            rows.append(row)
    return rows


def training_curves(runs: dict[str, list[Path]], path: Path) -> None:
    """One panel per group (up to 4 a row); inside it one smoothed curve per training seed."""
    plt = _plt()
    cols = min(4, len(runs))
    rows_n = -(-len(runs) // cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(max(6.0, 5.0 * cols), 3.6 * rows_n), squeeze=False)
    for ax, (title, dirs) in zip(axes.flat, runs.items(), strict=False):
        for run_dir in dirs:
            rows = _rows(run_dir)
            it = [r["iteration"] for r in rows]
            name = run_dir.parent.name if run_dir.name == "run" else run_dir.name
            ax.plot(it, smooth([r["reward_mean"] for r in rows]), lw=1.2, label=name.split("__")[-1])
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("iteration")
        ax.set_ylabel("mean rollout return (smoothed)")
        ax.grid(alpha=0.3)
        if 1 < len(dirs) <= 7:
            ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(runs):]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)


def _trajectories(pool: WorkerPool, snap: PolicySnapshot, seed: int) -> dict[str, dict[str, Any]]:
    """One ARS and one IDM episode on `seed`, with their per-decision records."""
    infos = evaluation.run_episodes(pool, ["ars", "idm"], [seed], snap.params(), record=True, config=snap.config)
    return {info["controller"]: info for info in infos}


def time_space(rows: list[dict[str, dict[str, Any]]], lane_length: float, path: Path) -> None:
    """One row of panels per entry of `rows` (e.g. ARS next to IDM on one seed)."""
    plt = _plt()
    cols = max(len(r) for r in rows)
    fig, axes = plt.subplots(len(rows), cols, figsize=(6 * cols, 4.5 * len(rows)), squeeze=False,
                             sharex="row", sharey=True, layout="constrained")
    scatter = None
    for row_axes, episodes in zip(axes, rows, strict=True):
        for ax, (name, info) in zip(row_axes, episodes.items(), strict=False):
            scatter = _time_space_panel(ax, name, info, lane_length) or scatter
        row_axes[0].set_ylabel("position on the approach, or along the route (m)")
    if scatter is not None:
        fig.colorbar(scatter, ax=axes.ravel().tolist(), label="speed (m/s)")
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)


def _time_space_panel(ax, name: str, info: dict[str, Any], lane_length: float):
    records = info.get("decision_records", [])
    t0 = records[0]["sim_time"] if records else 0.0
    scatter = None
    # a route scenario's records say where the ego's next stop line is and its link's state there
    on_route = bool(records) and "stop_line" in records[0]
    top = max(r["stop_line"] for r in records) if on_route else lane_length
    for vid in [v["id"] for v in records[0]["vehicles"]] if records else []:
        pts = [(r["sim_time"] - t0, v["position"], v["speed"]) for r in records for v in r["vehicles"]
               if v["id"] == vid and 0.0 < v["position"] < top]
        if pts:
            t, x, s = np.array(pts).T
            scatter = ax.scatter(t, x, c=s, cmap="viridis", vmin=0, vmax=14, s=4)
    if on_route:
        letter = {"g": "G", "y": "y", "r": "r"}
        bars = [(r["sim_time"] - t0, letter[r["signal_class"]], r["stop_line"]) for r in records]
    else:
        bars = [(r["sim_time"] - t0, "G" if r["signal_phase"] == 0 else "y" if r["signal_phase"] == 1 else "r",
                 lane_length) for r in records]
    for (ta, state, line), (tb, _s, _l) in zip(bars, bars[1:], strict=False):
        ax.plot([ta, tb], [line, line], color=_SIGNAL_COLOURS[state], lw=5, solid_capstyle="butt")
    standing = ("" if info.get("stops_per_vehicle") is None else f", {info['stops_per_vehicle']:.2f} stops/veh") + (
        "" if info.get("stopped_per_vehicle_s") is None else f", stood {info['stopped_per_vehicle_s']:.1f} s/veh")
    ax.set_title(f"{name}: energy {info['energy_per_vehicle_wh']:.1f} Wh/veh, "
                 f"delay {info['delay_per_vehicle_s']:.1f} s/veh{standing}", fontsize=8)
    ax.set_xlabel("time since the platoon entered (s)")
    ax.grid(alpha=0.3)
    return scatter


def controller_bars(results: dict[str, dict[str, Any]], path: Path, title: str = "") -> None:
    plt = _plt()
    names = list(results)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, label in ((axes[0], "delay_per_vehicle_s", "delay per vehicle (s)"),
                           (axes[1], "energy_per_vehicle_wh", "energy per vehicle (Wh)")):
        means = [results[n][key] or 0.0 for n in names]
        errs = [(results[n].get("stats", {}).get(key, {}) or {}).get("ci95") or 0.0 for n in names]
        colours = ["#7f7f7f" if n == "idm" else "#ff7f0e" if n == "glosa" else "#1f77b4" for n in names]
        ax.bar(names, means, yerr=errs, capsize=4, color=colours)
        ax.tick_params(axis="x", labelsize=8)
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle(title or "controllers on the same held-out seeds (95 % CI)")
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)


def _axis_label(row: dict[str, Any]) -> str:
    """The grid point of a sweep-table row, e.g. "weights=1.0/6.0" or "hdvs=3"."""
    parts = [f"{k.split('.')[-1]}=" + ("/".join(map(str, v.values())) if isinstance(v, dict) else str(v))
             for k, v in row.items() if "." in k and not k.startswith(("ars_", "idm_", "glosa_"))]
    return ", ".join(parts) or "all"


def grid_bars(rows: list[dict[str, Any]], controllers: list[str], path: Path) -> None:
    """Per grid point (a sweep-table row) one bar per controller, each with the baselines of its own
    scenario (paper Fig. 8 for the platoon sweep); ARS's error bar is the std over training seeds."""
    plt = _plt()
    labels = [_axis_label(r) for r in rows]
    x = np.arange(len(rows))
    width = 0.8 / max(1, len(controllers))
    fig, axes = plt.subplots(2, 1, figsize=(max(8, 1.1 * len(rows) + 3), 7), sharex=True)
    for ax, short, label in ((axes[0], "delay_s", "delay per vehicle (s)"),
                             (axes[1], "energy_wh", "energy per vehicle (Wh)")):
        for i, c in enumerate(controllers):
            means = [r.get(f"{c}_{short}") for r in rows]
            errs = [r.get(f"{c}_{short}_std_over_seeds") or 0.0 for r in rows]
            colour = {"idm": "#7f7f7f", "glosa": "#ff7f0e"}.get(c, "#1f77b4")
            ax.bar(x + (i - (len(controllers) - 1) / 2) * width, [m if m is not None else np.nan for m in means],
                   width, yerr=errs if c == "ars" else None, capsize=3, color=colour, label=c)
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[1].set_xticks(x, labels, rotation=30 if len(rows) > 4 else 0, ha="right" if len(rows) > 4 else "center",
                       fontsize=8)
    fig.suptitle("mean over training seeds per grid point (ARS error bar: std over seeds)")
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)


def distributions(groups: dict[str, list[dict[str, Any]]], controllers: list[str], path: Path) -> None:
    """Box plots of per-episode delay and energy per vehicle (paper Fig. 6): for every grid point and
    controller, all evaluation episodes of all its training seeds; energy without the episodes whose
    platoon did not cross (as the tables), delay with them (their penalty is part of the delay)."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(max(9, 1.2 * len(groups) * len(controllers) + 3), 4.6))
    for ax, key, label in ((axes[0], "delay_per_vehicle_s", "delay per vehicle (s)"),
                           (axes[1], "energy_per_vehicle_wh", "energy per vehicle (Wh)")):
        data, labels, colours = [], [], []
        for name, cells in groups.items():
            for c in controllers:
                values = [e[key] for cell in cells for e in cell["controllers"].get(c, {}).get("episodes", [])
                          if e.get(key) is not None and (key != "energy_per_vehicle_wh" or evaluation.crossed(e))]
                data.append(values or [np.nan])
                labels.append(f"{c}\n{name}" if len(groups) > 1 else c)
                colours.append({"idm": "#7f7f7f", "glosa": "#ff7f0e"}.get(c, "#1f77b4"))
        parts = ax.boxplot(data, patch_artist=True, widths=0.6)
        for patch, colour in zip(parts["boxes"], colours, strict=True):
            patch.set_facecolor(colour)
            patch.set_alpha(0.6)
        ax.set_xticks(range(1, len(labels) + 1), labels, fontsize=7, rotation=30 if len(labels) > 6 else 0)
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle("distribution over the evaluation episodes (all training seeds pooled)")
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)




def weight_series(cells: list[dict[str, Any]], controller: str, key: str) -> list[tuple[float, dict[str, Any]]]:
    """(ω1/ω2, spread) per weights grid point, sorted by ω1/ω2. A learner with several training seeds there:
    the mean and 95 % CI over its runs, each the mean of `key` over its evaluation episodes (the training
    seed is the unit). A fixed controller, or a learner with one run there: over that one run's episodes.
    Energy without the cut episodes, as the tables; delay with them."""
    runs: dict[float, list[list[float]]] = {}
    for cell in cells:
        w = cell["values"]["mdp.weights"]
        runs.setdefault(w["energy"] / w["delay"], []).append(
            [e[key] for e in cell["controllers"].get(controller, {}).get("episodes", [])
             if e.get(key) is not None and (key != "energy_per_vehicle_wh" or evaluation.crossed(e))])
    series = []
    for ratio, episodes in sorted(runs.items()):
        episodes = [run for run in episodes if run]
        if not episodes:
            continue
        if controller in seed_stats.FIXED_CONTROLLERS or len(episodes) == 1:
            series.append((ratio, evaluation.spread(episodes[0])))
        else:
            series.append((ratio, evaluation.spread([float(np.mean(run)) for run in episodes])))
    return series


def evaluated_at_weights(folder: Path, label: str, sweep_dir: Path | None = None) -> list[dict[str, Any]]:
    """A baseline trained and evaluated at each ω on its own (`ars-dist eval --json` into folder/*/eval.json,
    its controller named `label`), as sweep-shaped cells for `weight_series`. With `sweep_dir`, each must be
    evaluated on the sweep's MDP and seeds at its ω (ValueError otherwise): a line beside the sweep's compares
    the same episodes."""
    by_label = sweep_tables.cells_by_weights(sweep_dir / "results.json") if sweep_dir else {}
    cells = []
    for path in sorted(folder.glob("*/eval.json")):
        doc = json.loads(path.read_text())
        if label in doc.get("controllers", {}):
            if sweep_dir:
                sweep_tables.check_beside_sweep(path, doc, by_label, sweep_dir / "results.json")
            cells.append({"values": {"mdp.weights": sweep_tables.evaluated_weights(path, doc)},
                          "controllers": {label: doc["controllers"][label]}})
    return cells


def _ratio_label(ratio: float) -> str:
    return f"{ratio:g}/1" if ratio >= 1 else f"1/{1 / ratio:g}"


def weight_line(cells: list[dict[str, Any]], controller: str, key: str,
                ticks: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """`weight_series` on the figure's ω grid: mean and 95 % CI at each tick, NaN where the controller
    was not evaluated (a gap in its line)."""
    at = dict(weight_series(cells, controller, key))
    mean = np.array([at[r]["mean"] if r in at else np.nan for r in ticks], dtype=float)
    ci = np.array([(at[r]["ci95"] or 0.0) if r in at else np.nan for r in ticks], dtype=float)
    return mean, ci


def weight_curves(cells: list[dict[str, Any]], controllers: list[str], path: Path) -> None:
    """Paper Fig. 10: delay and energy per vehicle against ω1/ω2 (log axis), one line per controller
    with its 95 % CI band (weight_series: over training seeds where a learner has several)."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    # every ω any controller was evaluated at; a controller missing some is drawn with gaps there, not
    # with a line across them (a baseline run at a few ratios only)
    ticks = sorted({c["values"]["mdp.weights"]["energy"] / c["values"]["mdp.weights"]["delay"] for c in cells})
    # IDM grey and GLOSA orange as in every figure; the learned controllers take the other tab10 colours,
    # so a fourth line never repeats GLOSA's.
    learned = iter(["#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"])
    colours = {c: {"idm": "#7f7f7f", "glosa": "#ff7f0e"}.get(c) or next(learned) for c in controllers}
    for ax, key, label in ((axes[0], "delay_per_vehicle_s", "delay per vehicle (s)"),
                           (axes[1], "energy_per_vehicle_wh", "energy per vehicle (Wh)")):
        for c in controllers:
            x = np.array(ticks)
            mean, ci = weight_line(cells, c, key, ticks)
            (line,) = ax.plot(x, mean, marker="o", ms=3, lw=1.3, label=c, color=colours[c])
            ax.fill_between(x, mean - ci, mean + ci, alpha=0.2, color=line.get_color())
            # a point with no neighbour has no band to show: its CI as an error bar
            alone = [i for i in range(len(x)) if not np.isnan(mean[i])
                     and all(j < 0 or j >= len(x) or np.isnan(mean[j]) for j in (i - 1, i + 1))]
            if alone:
                ax.errorbar(x[alone], mean[alone], yerr=ci[alone], fmt="none", capsize=3, alpha=0.6,
                            color=line.get_color())
        ax.set_xscale("log")
        ax.set_xticks(ticks, [_ratio_label(t) for t in ticks], fontsize=7)
        ax.minorticks_off()
        ax.set_xlabel("ω1/ω2 (energy/delay)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("against the weights (band: 95 % CI over training seeds; over the test episodes for IDM, GLOSA "
                 "and a learner with one seed)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)


def _ars_curve(run_dir: Path) -> tuple[list[int], list[float], list[float]]:
    """(decision steps so far, training wall-clock so far, validation return) at ARS's evaluations."""
    curve = RunDir(run_dir).learning_curve()
    return ([p["env_steps"] for p in curve], [float(p["elapsed_s"] or 0.0) for p in curve],
            [float(p["eval_return"]) for p in curve])


def _drl_curve(folder: Path) -> tuple[list[int], list[float], list[float]]:
    """The same from a `ars_workers.examples.drl_baseline` run's curve.jsonl."""
    steps, walls, values = [], [], []
    for line in (folder / "curve.jsonl").read_text().splitlines():
        row = json.loads(line)
        steps.append(int(row["env_steps"]))
        walls.append(float(row["train_wall_s"]))
        values.append(float(row["validation"]["return"]))
    return steps, walls, values


def learning_curves(ars_run: Path, others: dict[str, Path], path: Path) -> None:
    """Paper Fig. 5: the validation return against environment (decision) steps and against training
    wall-clock, ARS (on its workers) next to deep-RL baselines (one process each)."""
    plt = _plt()
    curves = {"ars": _ars_curve(ars_run), **{label: _drl_curve(folder) for label, folder in others.items()}}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for label, (steps, walls, values) in curves.items():
        axes[0].plot(steps, values, marker=".", lw=1.2, label=label)
        axes[1].plot(walls, values, marker=".", lw=1.2, label=label)
    axes[0].set_xlabel("environment (decision) steps")
    axes[1].set_xlabel("training wall-clock (s)")
    axes[0].set_ylabel("validation return")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("learning curves on the validation seeds")
    fig.tight_layout()
    fig.savefig(path, dpi=FIG_DPI)
    plt.close(fig)


def report_run(run_dir: Path, pool: WorkerPool, episodes: int = 5, compare: dict[str, Path] | None = None) -> Path:
    """Figures and page for one run; the episodes it needs run on `pool` (the caller owns it).
    `compare`: deep-RL runs (label → ars_workers.examples.drl_baseline folder) for the learning-curve figure."""
    out = run_dir / "report"
    out.mkdir(exist_ok=True)
    snap = load_snapshot(run_dir)
    training_curves({snap.config.name: [run_dir]}, out / "training.png")
    if compare:
        learning_curves(run_dir, compare, out / "learning_curves.png")
    eval_json = run_dir / "eval.json"
    platoon = snap.config.workers.runs_platoon
    if eval_json.exists():
        results = json.loads(eval_json.read_text())["controllers"]
    else:
        seeds = evaluation.split_seeds(snap.config, "test", episodes)
        controllers = ["ars", "idm", "glosa"] if platoon else ["ars"]
        results = evaluation.evaluate(pool, controllers, seeds, snap.params(), snap.config)
    if not platoon:  # another env (e.g. a gymnasium task): no vehicles, so no bars or time–space diagram
        lines = [f"# Report: {snap.config.name} ({run_dir})", "",
                 f"Iteration {snap.iteration}, config sha256 `{snap.config.sha256()[:16]}`, "
                 f"env `{snap.config.workers.env}`.", "", "## Training", "", "![training curve](training.png)", "",
                 *(["## Learning curves against deep RL (validation seeds)", "",
                    "![learning curves](learning_curves.png)", ""] if compare else []),
                 "## Evaluation (test seeds)", "", evaluation.markdown_table(results), ""]
        (out / "README.md").write_text("\n".join(lines))
        return out
    seed = results["ars"]["episodes"][0]["seed"] if "ars" in results else snap.config.seeds.test[0]
    trajectories = _trajectories(pool, snap, seed)
    controller_bars(results, out / "controllers.png")
    named = {name.upper(): info for name, info in trajectories.items()}
    time_space([named], snap.config.scenario.lane_length, out / "timespace.png")
    lines = [
        f"# Report: {snap.config.name} ({run_dir})", "",
        f"Iteration {snap.iteration}, config sha256 `{snap.config.sha256()[:16]}`.", "",
        "## Training", "", "![training curve](training.png)", "",
        *(["## Learning curves against deep RL (validation seeds)", "", "![learning curves](learning_curves.png)", ""]
          if compare else []),
        "## Controllers", "", evaluation.markdown_table(results), "", "![controllers](controllers.png)", "",
        f"## Time–space diagram (seed {seed})", "",
        "Platoon trajectories coloured by speed; the bar at the stop line is the ego's signal.", "",
        "![time-space](timespace.png)", "",
    ]
    (out / "README.md").write_text("\n".join(lines))
    return out


def report_sweep(sweep_dir: Path, pool: WorkerPool, compare: dict[str, Path] | None = None) -> Path:
    """Figures and page for a sweep; the episodes it needs run on `pool` (the caller owns it). `compare`:
    baselines evaluated at the sweep's ω on their own (label → folder of */eval.json), drawn beside the
    sweep's controllers against the weights (paper Fig. 10)."""
    out = sweep_dir / "report"
    out.mkdir(exist_ok=True)
    doc = json.loads((sweep_dir / "results.json").read_text())
    groups: dict[str, list[dict[str, Any]]] = {}
    for cell in doc["cells"]:
        key = ", ".join(f"{k.split('.')[-1]}={_value(v)}" for k, v in cell["values"].items() if k != "seed")
        groups.setdefault(key or doc["sweep"], []).append(cell)
    runs = {k: [sweep_dir / "cells" / c["cell"] / "run" for c in cells] for k, cells in groups.items()}
    if all(run.is_dir() for group in runs.values() for run in group):
        training_curves(runs, out / "training.png")
    # else a published sweep (results/NAME keeps no run directories, so no per-iteration metrics): its
    # training curves are the figure published with it, left as it is
    curves = (["## Training curves (seeds overlaid)", "", "![training curves](training.png)", ""]
              if (out / "training.png").is_file() else [])
    table = (sweep_dir / "results.md").read_text().split("\n", 2)[-1]
    first = load_snapshot(SweepDir(sweep_dir).cell_policy(doc["cells"][0]["cell"]))
    if not first.config.workers.runs_platoon:  # no vehicles: the table and the training curves
        lines = [f"# Sweep report: {doc['sweep']}", "", "## Results (mean over training seeds)", "", table, "",
                 *curves]
        (out / "README.md").write_text("\n".join(lines))
        return out
    controllers = [c for c in ("ars", "idm", "glosa") if any(f"{c}_energy_wh" in r for r in doc["rows"])]
    grid_bars(doc["rows"], controllers, out / "grid.png")
    distributions(groups, controllers, out / "distributions.png")
    by_weights = all("mdp.weights" in c["values"] for c in doc["cells"])
    if by_weights:
        extra = {label: evaluated_at_weights(folder, label, sweep_dir) for label, folder in (compare or {}).items()}
        weight_curves(doc["cells"] + [c for cells in extra.values() for c in cells], controllers + list(extra),
                      out / "weights.png")
    # Time–space: the first training seed of up to three groups (first, middle, last), each next to IDM
    # in its own scenario, on the first evaluation seed.
    names = list(groups)
    picked = [names[i] for i in sorted({0, len(names) // 2, len(names) - 1})]
    rows, seed = [], None
    for name in picked:
        snap = load_snapshot(SweepDir(sweep_dir).cell_policy(groups[name][0]["cell"]))
        seed = snap.config.seeds.test[0]
        episodes = _trajectories(pool, snap, seed)
        rows.append({f"ARS {name}".strip(): episodes["ars"], "IDM": episodes["idm"]})
    time_space(rows, snap.config.scenario.lane_length, out / "timespace.png")
    lines = [
        f"# Sweep report: {doc['sweep']}", "", "## Results (mean over training seeds)", "", table, "", *curves,
        "## Controllers per grid point", "", "![controllers per grid point](grid.png)", "",
        "## Distributions over the evaluation episodes", "", "![distributions](distributions.png)", "",
        *(["## Delay and energy against the weights", "",
           *([f"Beside the sweep: {', '.join(f'{k} ({v})' for k, v in (compare or {}).items())}, one policy "
              "trained at each ω per training seed; band: the 95 % t CI over its training seeds where it has several "
              "there, else over its evaluation episodes (one fixed policy).", ""] if compare else []),
           "![against the weights](weights.png)", ""] if by_weights else []),
        f"## Time–space diagrams (first training seed of {', '.join(picked)}; evaluation seed {seed})", "",
        "Platoon trajectories coloured by speed; the bar at the stop line is the ego's signal.", "",
        "![time-space](timespace.png)", "",
    ]
    (out / "README.md").write_text("\n".join(lines))
    return out


def _value(v: Any) -> str:
    return "/".join(map(str, v.values())) if isinstance(v, dict) else str(v)
