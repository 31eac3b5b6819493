"""A tiny sweep on one shared pool (2 cells, 1 iteration each), its re-run skipping both, and the
report's figures for a run and for the sweep."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from ars_dist.config import ConfigError
from ars_dist.experiments import report, sweep_grid, sweep_run, sweep_tables
from ars_dist.experiments.sweep_dir import SweepDir
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import provenance
from ars_dist.store.run_files import RunDir
from tests.helpers import run_cli

SWEEP = """
name: tiny
base: {base}
set: {{ars.iterations: 1, ars.directions: 2, ars.top_directions: 1, eval.every: 0, eval.episodes: 1,
       scenario.platoon.hdvs: 1, logging.mcap: none}}
grid:
  seed: [0, 1]
controllers: [ars, idm]
parallel: 2
"""


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


@pytest.fixture(scope="module")
def tiny_sweep(ray_local, tmp_path_factory) -> tuple[sweep_grid.Sweep, Path, WorkerPool]:
    root = tmp_path_factory.mktemp("sweep")
    spec = root / "tiny.yaml"
    spec.write_text(SWEEP.format(base=Path(__file__).resolve().parents[1] / "configs" / "quickstart.yaml"))
    sw = sweep_grid.load_sweep(spec)
    pool = WorkerPool(sw.base, 2)
    yield sw, root / "out", pool
    pool.shutdown()


def test_tiny_sweep_runs_then_skips(tiny_sweep) -> None:
    sw, out, pool = tiny_sweep
    assert [c.cell_id for c in sw.cells] == ["seed=0", "seed=1"]
    results = sweep_run.run(sw, pool, out)
    assert [r["values"] for r in results] == [{"seed": 0}, {"seed": 1}]
    # each cell keeps its learning curve: the final iteration's evaluation, after 2 × 2 rollouts
    assert [(p["iteration"], p["episodes"]) for p in results[0]["learning_curve"]] == [(1, 4)]
    doc = json.loads((out / "results.json").read_text())
    (row,) = doc["rows"]
    assert row["training_seeds"] == 2 and row["ars_energy_wh"] > 0 and row["idm_energy_wh"] > 0
    assert row["ars_energy_saved_pct"] == pytest.approx(100 * (1 - row["ars_energy_wh"] / row["idm_energy_wh"]))
    assert (out / "results.csv").read_text().startswith("training_seeds,")
    assert "| 2 |" in (out / "results.md").read_text()
    stamps = {p: p.stat().st_mtime_ns for p in out.glob("cells/*/run/metrics.jsonl")}
    again = sweep_run.run(sw, pool, out)  # every cell finished: nothing is trained again
    assert again == results
    assert {p: p.stat().st_mtime_ns for p in out.glob("cells/*/run/metrics.jsonl")} == stamps
    # each cell keeps what made it, so a sweep resumed at a later commit still says which cell ran where
    head = provenance.git_commit()["commit"]
    cells = sweep_run.cell_provenance(again)
    assert set(cells) == {"seed=0", "seed=1"} and {c["commit"] for c in cells.values()} == {head}
    assert all(c["wall_s"] > 0 for c in cells.values())
    summary = sweep_run.cells_summary(again)  # a resumed sweep's total is the cells' sum, not the last invocation's
    assert summary == {"cells_wall_s": round(sum(c["wall_s"] for c in cells.values()), 1), "cells_with_wall": 2,
                       "cell_commits": [head]}
    assert results[0]["provenance"]["config_sha256"] == {"seed=0": sw.cells[0].config.sha256()}


def test_report_for_the_sweep_and_a_run(tiny_sweep) -> None:
    sw, out, pool = tiny_sweep
    if not (out / "results.json").exists():
        sweep_run.run(sw, pool, out)

    page = report.report_sweep(out, pool) / "README.md"
    text = page.read_text()
    for name in ("training.png", "grid.png", "distributions.png", "timespace.png"):
        assert f"]({name})" in text
        width, height = _png_size(page.parent / name)
        assert width >= 600 and height >= 300
    run_dir = out / "cells" / "seed=0" / "run"
    drl = out.parent / "ppo"  # a deep-RL run's learning curve, in ars_workers.examples.drl_baseline's format
    drl.mkdir()
    (drl / "curve.jsonl").write_text("".join(json.dumps(
        {"env_steps": 100 * i, "train_wall_s": 1.5 * i, "episodes": i, "train_return_last10": -3000.0,
         "validation": {"return": -3000.0 + 10 * i, "crossed": 0, "episodes": 1}}) + "\n" for i in (1, 2, 3)))
    proc = run_cli("report", str(run_dir), "--episodes", "1", "--workers", "1", "--compare", f"ppo={drl}",
                   timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert _png_size(run_dir / "report" / "timespace.png") == (1200, 450)  # 12 × 4.5 in at 100 dpi
    assert _png_size(run_dir / "report" / "learning_curves.png") == (1100, 400)
    text = (run_dir / "report" / "README.md").read_text()
    assert "| ars |" in text and "](learning_curves.png)" in text
    proc = run_cli("report", str(run_dir), "--compare", f"ppo={out}", timeout=60)
    assert proc.returncode == 2 and "--compare expects LABEL=DIR with DIR/curve.jsonl" in proc.stderr
    proc = run_cli("report", str(out), "--compare", f"ppo={drl}", timeout=60)  # beside a sweep: eval.json files
    assert proc.returncode == 2 and "expects LABEL=DIR with DIR/*/eval.json evaluating controller LABEL" in proc.stderr
    evals = _evals_at_weights(out.parent / "evals", [(6.0, 1.0)])
    proc = run_cli("report", str(out), "--compare", f"ppo={evals}", timeout=60)
    assert proc.returncode == 2 and f"{out} is not a sweep over mdp.weights" in proc.stderr


def test_report_on_a_published_sweep_redraws_what_its_files_hold(tiny_sweep, tmp_path: Path) -> None:
    """results/NAME keeps each cell's policy but no run directory: the report draws the figures again from
    the published files, the same bytes as from the sweep's own folder, and keeps its training curves."""
    from tools import publish

    sw, out, pool = tiny_sweep
    if not (out / "results.json").exists():
        sweep_run.run(sw, pool, out)
    report.report_sweep(out, pool)
    if not (out / "provenance.json").exists():
        (out / "provenance.json").write_text("{}")  # the CLI's; not what is checked here
    published = tmp_path / "results" / "tiny"
    publish.publish(out, published)
    assert not (published / "cells" / "seed=0" / "run").exists()
    training = (published / "report" / "training.png").read_bytes()
    page = report.report_sweep(published, pool) / "README.md"
    assert (published / "report" / "training.png").read_bytes() == training  # not redrawn: no metrics
    for name in ("grid.png", "distributions.png", "timespace.png"):
        assert (published / "report" / name).read_bytes() == (out / "report" / name).read_bytes(), name
    assert "](training.png)" in page.read_text()
    (published / "report" / "training.png").unlink()  # a published sweep without them: no such section
    assert "](training.png)" not in report.report_sweep(published, pool).joinpath("README.md").read_text()


def _evals_at_weights(folder: Path, weights: list[tuple[float, float]]) -> Path:
    """results/drl_test/eval.json's PPO row as if evaluated at each ω (only the config's weights changed)."""
    doc = json.loads((Path(__file__).resolve().parents[1] / "results" / "drl_test" / "eval.json").read_text())
    doc["controllers"] = {"ppo": doc["controllers"]["ppo"]}
    for energy, delay in weights:
        doc["config"]["mdp"]["weights"] = {"energy": energy, "delay": delay}
        (folder / f"w{energy:g}-{delay:g}").mkdir(parents=True)
        (folder / f"w{energy:g}-{delay:g}" / "eval.json").write_text(json.dumps(doc))
    return folder


def test_a_baseline_evaluated_at_each_weight_is_a_series_against_the_weights(tmp_path: Path) -> None:
    folder = _evals_at_weights(tmp_path, [(6.0, 1.0), (1.0, 2.0)])
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "eval.json").write_text("{}")  # not an evaluation of 'ppo': left out
    cells = report.evaluated_at_weights(folder, "ppo")
    assert [c["values"]["mdp.weights"] for c in cells] == [{"energy": 1.0, "delay": 2.0}, {"energy": 6.0, "delay": 1.0}]
    series = report.weight_series(cells, "ppo", "delay_per_vehicle_s")
    stats = cells[0]["controllers"]["ppo"]["stats"]["delay_per_vehicle_s"]
    assert [r for r, _ in series] == [0.5, 6.0]
    assert series[0][1]["mean"] == pytest.approx(stats["mean"], rel=1e-12)  # 71.98694524495677 s, its 25 episodes
    assert series[1][1]["ci95"] == pytest.approx(stats["ci95"], rel=1e-12)
    assert report.evaluated_at_weights(folder, "ddpg") == []
    report.weight_curves(cells, ["ppo"], tmp_path / "weights.png")  # the baseline's own line, Fig. 10's size
    mean, ci = report.weight_line(cells, "ppo", "delay_per_vehicle_s", [0.5, 1.0, 6.0])  # not run at 1/1: a gap
    assert mean[0] == series[0][1]["mean"] and np.isnan(mean[1]) and np.isnan(ci[1]) and ci[2] == series[1][1]["ci95"]
    assert _png_size(tmp_path / "weights.png") == (1100, 420)


def test_smoothing_is_the_papers() -> None:
    assert report.smooth([10.0, 0.0, 0.0]) == [10.0, 8.0, 6.4]


def test_grid_override_and_a_result_of_another_config(tmp_path: Path) -> None:
    spec = tmp_path / "tiny.yaml"
    spec.write_text(SWEEP.format(base=Path(__file__).resolve().parents[1] / "configs" / "quickstart.yaml"))
    sw = sweep_grid.load_sweep(spec, grid=["seed=[3]", "scenario.platoon.hdvs=[1, 2]"])
    assert [c.cell_id for c in sw.cells] == ["seed=3__hdvs=1", "seed=3__hdvs=2"]
    assert sw.cells[1].config.scenario.platoon.hdvs == 2 and sw.cells[1].config.seed == 3
    with pytest.raises(ConfigError, match=r"--grid expects KEY=\[VALUE, …\] with a non-empty list, got 'seed=3'"):
        sweep_grid.load_sweep(spec, grid=["seed=3"])
    # A finished cell made with another config (here: 1 iteration more) is refused, not silently reused.
    out = tmp_path / "out"
    cell = sw.cells[0]
    (out / "cells" / cell.cell_id).mkdir(parents=True)
    other = cell.config.replace(**{"ars.iterations": 2})
    (out / "cells" / cell.cell_id / "result.json").write_text(json.dumps({"config_sha256": other.sha256()}))
    with pytest.raises(ConfigError, match=r"result.json was made with another config than this sweep's cell"):
        SweepDir(out).finished_cells(sw)
    (out / "cells" / cell.cell_id / "result.json").write_text(json.dumps({"config_sha256": cell.config.sha256()}))
    assert SweepDir(out).finished_cells(sw) == 1
    # With the cell's run/config.yaml present, that file (read by this version) decides.
    RunDir.create(out / "cells" / cell.cell_id / "run", other)
    with pytest.raises(ConfigError, match=r"made with another config"):
        SweepDir(out).finished_cells(sw)
    (out / "cells" / cell.cell_id / "run" / "config.yaml").write_text("ars: {iterations: -1}\n")
    with pytest.raises(ConfigError, match=r"^finished cell seed=3__hdvs=1: .*ars\.iterations"):
        SweepDir(out).finished_cells(sw)


def test_a_cell_prefilled_from_a_gone_clone_counts_as_finished_by_its_pinned_digests(tmp_path: Path) -> None:
    """A cell published from a clone since deleted (its config.yaml names files there) and prefilled into a
    sweep run from another checkout is finished: the files it pinned (inputs.json) are the same bytes as this
    checkout's. Without its inputs.json the gone paths cannot be named by content, and it is refused."""
    import shutil

    for root in ("clone", "repo"):
        shutil.copytree(Path(__file__).resolve().parents[1] / "configs" / "network_example",
                        tmp_path / root / "configs" / "network_example")
        base = tmp_path / root / "configs" / "network_example" / "grid.yaml"
        (tmp_path / root / "tiny.yaml").write_text(SWEEP.format(base=base))
    trained = sweep_grid.load_sweep(tmp_path / "clone" / "tiny.yaml").cells[0]
    out = tmp_path / "out"
    RunDir.create(out / "cells" / trained.cell_id / "run", trained.config)
    (out / "cells" / trained.cell_id / "result.json").write_text(json.dumps({"config_sha256": trained.config.sha256()}))
    shutil.rmtree(tmp_path / "clone")
    here = sweep_grid.load_sweep(tmp_path / "repo" / "tiny.yaml")
    assert here.cells[0].config.sha256() == json.loads((out / "cells" / trained.cell_id / "result.json").read_text())[
        "config_sha256"]
    assert SweepDir(out).finished_cells(here) == 1
    pinned = (out / "cells" / trained.cell_id / "run" / "inputs.json").read_text()
    (out / "cells" / trained.cell_id / "run" / "inputs.json").write_text(pinned[:-5])
    with pytest.raises(ConfigError, match=r"run/inputs.json is damaged \(not JSON\)"):
        SweepDir(out).finished_cells(here)
    (out / "cells" / trained.cell_id / "run" / "inputs.json").unlink()
    with pytest.raises(ConfigError, match=r"made with another config"):
        SweepDir(out).finished_cells(here)


def test_table_rows_group_mapping_valued_grid_points(tmp_path: Path) -> None:
    """mdp.weights is a mapping: cells of one weight setting average into one row (table3)."""
    spec = tmp_path / "tiny.yaml"
    spec.write_text(SWEEP.format(base=Path(__file__).resolve().parents[1] / "configs" / "quickstart.yaml"))
    weights = '[{"energy": 1.0, "delay": 6.0}, {"energy": 6.0, "delay": 1.0}]'
    sw = sweep_grid.load_sweep(spec, grid=[f"mdp.weights={weights}"])

    def result(weights: dict, seed: int, ars_wh: float) -> dict:
        metrics = {"stops_per_vehicle": 0.0, "return": -1.0}
        return {"values": {"seed": seed, "mdp.weights": weights}, "controllers": {
            "ars": {"energy_per_vehicle_wh": ars_wh, "delay_per_vehicle_s": 50.0, **metrics},
            "idm": {"energy_per_vehicle_wh": 50.0, "delay_per_vehicle_s": 46.0, **metrics}}}

    w16, w61 = {"energy": 1.0, "delay": 6.0}, {"energy": 6.0, "delay": 1.0}
    cut = result(w16, 1, 46.0)
    cut["controllers"]["ars"]["cut_episodes"] = 2  # its energy mean is over the others (evaluation.summarise)
    rows = sweep_tables.table_rows(sw, [result(w16, 0, 48.0), result(w61, 0, 20.0), cut, result(w61, 1, 24.0)])
    assert [r["mdp.weights"] for r in rows] == [w16, w61]
    assert [r["ars_energy_wh"] for r in rows] == [47.0, 22.0] and rows[1]["ars_energy_saved_pct"] == 56.0
    assert [r["ars_cut_episodes"] for r in rows] == [2, 0]
    table = sweep_tables.markdown(sw, rows)
    assert "| 6.0/1.0 | 2 | 22.00 | 50.00 | 0.00 | 0 | 56.0% | -8.7% | 50.00 | 46.00 | 0.00 | 0 |" in table
    assert "| 1.0/6.0 | 2 | 47.00 † | 50.00 | 0.00 | 2 |" in table


def test_a_grid_key_named_like_a_controller_is_a_table_column() -> None:
    # ars.step_size starts with "ars", and a grid may set a whole section (ars: {...}): both are columns
    sw = SimpleNamespace(name="t", controllers=["ars", "idm"], split="validation")
    res = {"energy_per_vehicle_wh": 1.0, "delay_per_vehicle_s": 2.0, "stops_per_vehicle": 0.0, "return": -3.0}
    cells = [{"values": {"ars.step_size": a, "seed": 0}, "controllers": {"ars": res, "idm": res}} for a in (0.02, 0.1)]
    text = sweep_tables.markdown(sw, sweep_tables.table_rows(sw, cells))
    assert "| ars.step_size | seeds | ars energy/veh (Wh) |" in text and "| 0.02 | 1 | 1.00 |" in text
    cells = [{"values": {"ars": {"directions": k}, "seed": 0}, "controllers": {"ars": res, "idm": res}}
             for k in (8, 32)]
    assert "| ars | seeds |" in sweep_tables.markdown(sw, sweep_tables.table_rows(sw, cells))


def test_paired_differences_vs_glosa_by_hand() -> None:
    def ep(seed: int, ret: float, wh: float, s: float, ended: str = "crossed") -> dict:
        return {"seed": seed, "return": ret, "energy_per_vehicle_wh": wh, "delay_per_vehicle_s": s, "ended_by": ended}

    cell = {"controllers": {
        "ars": {"episodes": [ep(1, -10.0, 20.0, 50.0), ep(2, -14.0, 22.0, 52.0), ep(3, -30.0, 5.0, 900.0, "horizon")]},
        "glosa": {"episodes": [ep(1, -12.0, 30.0, 49.0), ep(2, -15.0, 31.0, 52.0), ep(3, -20.0, 33.0, 60.0)]}}}
    out = sweep_tables.paired_one_policy(cell, "ars", "glosa")
    assert out["ars_minus_glosa_return"] == pytest.approx((2.0 + 1.0 - 10.0) / 3)
    assert out["ars_minus_glosa_energy_wh"] == pytest.approx(-9.5)  # the cut episode has no energy to compare
    assert out["ars_minus_glosa_energy_wh_ci95"] == pytest.approx(12.706 * np.sqrt(0.5) / np.sqrt(2))  # std √½
    assert out["ars_minus_glosa_delay_s"] == pytest.approx((1.0 + 0.0 + 840.0) / 3)


def test_weight_curves_from_the_committed_table3(tmp_path) -> None:
    """Fig. 10 from results/table3: the series are the table's numbers (ARS over its 3 training seeds),
    sorted by ω1/ω2."""
    doc = json.loads((Path(__file__).resolve().parents[1] / "results/table3/results.json").read_text())
    ars = report.weight_series(doc["cells"], "ars", "energy_per_vehicle_wh")
    assert [r for r, _ in ars] == sorted(r for r, _ in ars) and len(ars) == 11
    assert ars[0][0] == pytest.approx(1 / 6) and ars[-1][0] == 6.0
    assert ars[-1][1]["mean"] == pytest.approx(39.96, abs=0.005)  # the table's ω 6/1 row
    assert ars[-1][1]["ci95"] == pytest.approx(1.71, abs=0.005)  # over the 3 training seeds
    delay = dict(report.weight_series(doc["cells"], "glosa", "delay_per_vehicle_s"))
    assert delay[1.0]["mean"] == pytest.approx(61.41, abs=0.005)
    report.weight_curves(doc["cells"], ["ars", "idm", "glosa"], tmp_path / "weights.png")
    assert _png_size(tmp_path / "weights.png") == (1100, 420)
    assert report._ratio_label(0.25) == "1/4" and report._ratio_label(3.0) == "3/1"
