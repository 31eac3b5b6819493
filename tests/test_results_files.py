"""The README's numbers and the files under results/: every results table in the README is what its
file generates, and every result file names a commit of this repository and the config it ran."""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from ars_dist import file_digests
from ars_dist.config import canonical_json, from_dict
from ars_dist.experiments import sweep_tables
from ars_dist.store import provenance
from tools import publish, results_tables

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
PAGES = [README, *sorted((REPO / "docs").glob("*.md"))]  # the README and the documentation site's pages
BLOCKS = [(k, p, t, page.relative_to(REPO).as_posix()) for page in PAGES for k, p, t in results_tables.blocks(page)]
DRL_MODULES = ("ars_workers.examples.drl_baseline", "workers.drl_baseline")
ANALYSIS_MODULES = ("ars_dist.experiments.cluster_model", "ars_dist.experiments.time_to_policy", "tools.reference_ars",
                    "tools.peers", "ars_workers.route.signal_prediction")


def _provenances(sweeps: bool = True) -> list[Path]:
    """provenance.json files beside a sweep's results.json (or, with sweeps=False, the others)."""
    return sorted(p for p in REPO.glob("results/**/provenance.json") if (p.parent / "results.json").exists() == sweeps)


def _eval_docs() -> list[Path]:
    """Result documents that carry their own provenance block (eval --json, bench --json)."""
    return sorted(p for p in REPO.glob("results/**/*.json")
                  if p.name not in ("provenance.json", "results.json", "result.json", "ppo_training.json",
                                     "inputs.json",  # a run's file digests, no provenance of its own
                                     "summary.json"))  # a CPU record's, its provenance.json beside it


def test_the_readme_and_the_docs_have_results_blocks() -> None:
    assert {kind for kind, _path, _text, _page in BLOCKS} >= {"eval", "idm_calibration", "versus", "headline"}
    assert any(page == "README.md" and kind == "headline" for kind, _p, _t, page in BLOCKS)


@pytest.mark.parametrize(("kind", "path", "text", "page"), BLOCKS, ids=[f"{pg}:{k}:{p}" for k, p, _t, pg in BLOCKS])
def test_readme_table_matches_its_results_file(kind: str, path: str, text: str, page: str) -> None:
    assert text.strip() == results_tables.render(kind, path, REPO).strip(), (
        f"{page} block {kind} {path} is stale: run `python -m tools.results_tables README.md docs/*.md --write`")


def test_a_changed_number_fails_the_check(tmp_path: Path) -> None:
    kind, path, text, _page = next(b for b in BLOCKS if b[0] == "eval")
    doc = json.loads((REPO / path).read_text())
    res = next(iter(doc["controllers"].values()))
    res["stats"]["delay_per_vehicle_s"]["mean"] += 0.01
    (tmp_path / "doc.json").write_text(json.dumps(doc))
    assert results_tables.render(kind, "doc.json", tmp_path).strip() != text.strip()


def _shas(config: dict, inputs: Path | None = None) -> set[str]:
    """The hashes a run may have recorded, of the config as written (not re-resolved: a key added since,
    with its default, must not make an old result look like another config): its scenario files named by
    their content (since ars_dist.file_digests; the files found in this checkout under the same
    configs/… path, so the network published is the one that ran), or by their path (results before)."""
    def here(path: str) -> str:
        return str(REPO / path[path.index("/configs/") + 1:]) if "/configs/" in path else path

    recorded = json.loads(inputs.read_text()) if inputs is not None and inputs.exists() else None
    return {hashlib.sha256(canonical_json(form).encode()).hexdigest()
            for form in (config, file_digests.by_content(config, locate=here, recorded=recorded))}


def _commit_exists(commit: str) -> bool:
    proc = subprocess.run(["git", "-C", str(REPO), "cat-file", "-e", f"{commit}^{{commit}}"], capture_output=True)
    return proc.returncode == 0


@pytest.mark.parametrize("path", _eval_docs(), ids=lambda p: str(p.relative_to(REPO)))
def test_result_documents_name_their_commit_and_config(path: Path) -> None:
    doc = json.loads(path.read_text())
    prov = doc["provenance"]
    assert prov["commit"] and _commit_exists(prov["commit"])
    # a deep-RL baseline's training.json (the module's name before the package layout was workers.drl_baseline)
    if prov["command"][:2] == ["python", "-m"] and prov["command"][2] in DRL_MODULES:
        from_dict(doc["config"])
        assert doc["config_sha256"] in _shas(doc["config"]) and doc["config_sha256"] == prov["config_sha256"]["config"]
        return
    if prov["command"][:3] in (["python", "-m", m] for m in ANALYSIS_MODULES):  # a document computed from a run
        return
    assert prov["command"][0] == "ars-dist"
    if "controllers" not in doc:  # a bench document: its config is the one named on its command line
        return
    if prov.get("written_by") == "hand":  # the code of that commit wrote no provenance; its config format differs
        assert doc["config_sha256"] == prov["config_sha256"]["config"]
        return
    from_dict(doc["config"])  # still a valid config for today's code
    assert doc["config_sha256"] in _shas(doc["config"]) and doc["config_sha256"] == prov["config_sha256"]["config"]


@pytest.mark.parametrize("path", _provenances(), ids=lambda p: str(p.relative_to(REPO)))
def test_sweep_results_name_their_commit_and_configs(path: Path) -> None:
    prov = json.loads(path.read_text())
    assert prov["commit"] and _commit_exists(prov["commit"]) and prov["command"][:2] == ["ars-dist", "sweep"]
    results = json.loads((path.parent / "results.json").read_text())
    assert {c["cell"] for c in results["cells"]} == set(prov["config_sha256"])
    for cell in results["cells"]:
        config = yaml.safe_load((path.parent / "cells" / cell["cell"] / "config.yaml").read_text())
        resolved = from_dict(config)  # still a valid config for today's code
        # files not shipped here (RESCO's, fetched) are named by the digests the run recorded (inputs.json)
        assert cell["config_sha256"] in _shas(config, path.parent / "cells" / cell["cell"] / "inputs.json")
        # the sweep's own list: the config as stored, or as the code that resumed the sweep resolved it
        # (a cell finished before a config key was added keeps its file; the resumed sweep adds the default)
        assert prov["config_sha256"][cell["cell"]] in (cell["config_sha256"], resolved.sha256())
    for cell_id, made in prov.get("cells", {}).items():  # sweeps since cells kept their own provenance
        assert made["commit"] is None or _commit_exists(made["commit"]), cell_id


TABLE_FILES = ("results.json", "results.csv", "results.md")


@pytest.mark.parametrize("path", _provenances(), ids=lambda p: str(p.relative_to(REPO)))
def test_published_sweep_tables_are_the_current_statistics_of_their_cells(path: Path, tmp_path: Path) -> None:
    """A sweep run at an older commit carries that commit's tables (before issue 32: CIs pooled over the
    training × test seed pairs); publish rebuilds them, and this fails on a folder copied without it."""
    for name in TABLE_FILES:
        shutil.copy2(path.parent / name, tmp_path / name)
    folder = path.parent.relative_to(REPO)
    assert not sweep_tables.rebuild_tables(tmp_path), f"{folder}: stale; python -m tools.publish --retable {folder}"


def test_retable_rewrites_a_pooled_table_with_the_training_seed_statistics(tmp_path: Path) -> None:
    folder = tmp_path / "table3"
    folder.mkdir()
    for name in TABLE_FILES:
        shutil.copy2(REPO / "results/table3" / name, folder / name)
    doc = json.loads((folder / "results.json").read_text())
    row = next(r for r in doc["rows"] if r["mdp.weights"] == {"energy": 2.0, "delay": 1.0})
    row["ars_minus_glosa_return_ci95"] = 10.884213566634793  # the pooled CI this folder once published
    (folder / "results.json").write_text(json.dumps(doc))
    (folder / "results.md").write_text("| 2.0/1.0 | +45.15 ± 10.88 |\n")
    assert publish.main(["--retable", str(folder)]) == 0
    rebuilt = next(r for r in json.loads((folder / "results.json").read_text())["rows"]
                   if r["mdp.weights"] == {"energy": 2.0, "delay": 1.0})
    assert rebuilt["ars_minus_glosa_seeds"] == 3
    assert rebuilt["ars_minus_glosa_return_ci95"] == pytest.approx(68.4, abs=0.05)  # t over 3 training seeds
    assert "| 2.0/1.0 | 3 |" in (folder / "results.md").read_text()
    assert "+45.15 ± 68.4" in (folder / "results.md").read_text()
    assert publish.main(["--retable", str(tmp_path / "nowhere")]) == 2


@pytest.mark.parametrize("path", _provenances(sweeps=False), ids=lambda p: str(p.relative_to(REPO)))
def test_other_results_name_an_existing_commit_and_their_command(path: Path) -> None:
    prov = json.loads(path.read_text())
    assert prov["commit"] and _commit_exists(prov["commit"]) and prov["command"] and prov["wall_s"] > 0


def test_publish_copies_the_small_files_of_every_cell(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sweep = tmp_path / "runs" / "s"
    run = sweep / "cells" / "seed=0" / "run"
    (run / "checkpoints").mkdir(parents=True)
    for name in ("results.csv", "results.md"):
        (sweep / name).write_text(name)
    made = {"commit": "abc", "wall_s": 12.5}
    cell = {"cell": "seed=0", "values": {"seed": 0}, "split": "test", "seeds": [200000],
            "controllers": {"ars": {"return": -7.0}}, "provenance": made}
    (sweep / "results.json").write_text(json.dumps({"sweep": "s", "rows": [], "cells": [cell]}))
    (sweep / "provenance.json").write_text(json.dumps({"wall_s": 1.0}))  # a resumed sweep's last invocation
    (run / "config.yaml").write_text("name: s\n")
    (run / "policy.npz").write_bytes(b"PK")
    (run / "checkpoints" / "big.bin").write_bytes(b"x" * 100)
    (sweep / "cells" / "seed=0" / "result.json").write_text("{}")
    publish.publish(sweep, tmp_path / "results" / "s")
    got = sorted(str(p.relative_to(tmp_path / "results" / "s")) for p in (tmp_path / "results" / "s").rglob("*")
                 if p.is_file())
    assert got == ["cells/seed=0/config.yaml", "cells/seed=0/policy.npz", "cells/seed=0/result.json",
                   "provenance.json", "results.csv", "results.json", "results.md"]
    # a sweep written before sweeps summed their cells' walls gets the sum when it is published
    assert json.loads((tmp_path / "results" / "s" / "provenance.json").read_text()) == {
        "wall_s": 1.0, "cells_wall_s": 12.5, "cells_with_wall": 1, "cell_commits": ["abc"]}
    # a republish that fails half-way (a cell's result unreadable) leaves the published folder as it was
    dest = tmp_path / "results" / "s"
    before = {str(p.relative_to(dest)): p.read_bytes() for p in dest.rglob("*") if p.is_file()}
    cell["controllers"]["ars"]["return"] = -5.0
    (sweep / "results.json").write_text(json.dumps({"sweep": "s", "rows": [], "cells": [cell]}))
    (sweep / "cells" / "seed=0" / "result.json").unlink()
    (sweep / "cells" / "seed=0" / "result.json").mkdir()  # copy2 of a directory: IsADirectoryError
    with pytest.raises(IsADirectoryError):
        publish.publish(sweep, dest)
    assert {str(p.relative_to(dest)): p.read_bytes() for p in dest.rglob("*") if p.is_file()} == before
    assert sorted(p.name for p in dest.parent.iterdir()) == ["s"]  # no staging folder left beside it
    # a republish that succeeds swaps the folders in one step: no moment without results/s, nothing left
    (sweep / "cells" / "seed=0" / "result.json").rmdir()
    (sweep / "cells" / "seed=0" / "result.json").write_text("{}")
    publish.publish(sweep, dest)
    # its tables rebuilt from the cells with the current statistics, whatever the sweep's commit wrote
    assert json.loads((dest / "results.json").read_text())["rows"][0]["ars_return"] == -5.0
    assert "| 1 | -5.0 |" in (dest / "results.md").read_text()
    assert sorted(p.name for p in dest.parent.iterdir()) == ["s"]
    # a folder that is no finished sweep: a one-line error naming what is missing, exit 2, nothing written
    assert publish.main([str(tmp_path / "nothing"), str(tmp_path / "results" / "t")]) == 2
    assert not (tmp_path / "results" / "t").exists()
    assert capsys.readouterr().err == (f"error: {tmp_path / 'nothing'} is not a finished sweep: no results.json, "
                                       "results.csv, results.md, provenance.json\n")


def test_provenance_keeps_the_commit_the_process_started_at_when_the_checkout_moves(tmp_path: Path) -> None:
    """A long sweep's clone pulled mid-run: its cells still name the code that ran, and say where HEAD went."""
    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(tmp_path), *args], capture_output=True, text=True,
                              check=True).stdout.strip()

    git("init", "-q")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "--allow-empty", "-m", "first")
    first = git("rev-parse", "HEAD")
    assert provenance.code_commit(tmp_path) == {"commit": first, "dirty": False}
    assert "checkout_moved_to" not in provenance.collect(["x"], 1.0, {}, where=tmp_path)
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "--allow-empty", "-m", "second")
    doc = provenance.collect(["x"], 1.0, {}, where=tmp_path)
    assert doc["commit"] == first and doc["checkout_moved_to"] == git("rev-parse", "HEAD") != first


def test_paper_table_puts_the_papers_row_beside_the_mean_over_training_seeds(tmp_path: Path) -> None:
    cells = json.loads((REPO / "results/table2/results.json").read_text())["cells"]
    er = [c for c in cells if c["values"]["mdp.reward"] == "episodic"][:2]
    for cell, delay, energy in zip(er, (70.0, 80.0), (40.0, 42.0), strict=True):
        cell["controllers"]["ars"].update(delay_per_vehicle_s=delay, energy_per_vehicle_wh=energy)
    (tmp_path / "doc.json").write_text(json.dumps({"cells": er}))
    idm = er[0]["controllers"]["idm"]["stats"]
    saved = 100 * (idm["energy_per_vehicle_wh"]["mean"] - 41.0) / idm["energy_per_vehicle_wh"]["mean"]
    row = results_tables.render("paper", "doc.json", tmp_path).splitlines()[2].split(" | ")
    # mean ± t(0.975, 1) · std / √2 over the two seeds: 75 ± 12.706 · 7.071 / 1.414 = 75 ± 63.53
    assert row[:5] == ["| episodic", "165.22", "75.00 ± 63.53", "26.20", "41.00 ± 12.71"]
    assert row[5] == "0" and row[8] == "82.9%" and row[9] == f"{saved:.1f}%" and row[-1] == "2 |"


def test_paper_table_maps_each_weight_ratio_to_the_papers_table3_row_and_refuses_other_grids(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cells = json.loads((REPO / "results/table3/results.json").read_text())["cells"]
    one_sixth = [c for c in cells if c["values"]["mdp.weights"] == {"energy": 1.0, "delay": 6.0}]
    (tmp_path / "doc.json").write_text(json.dumps({"cells": one_sixth}))
    row = results_tables.render("paper", "doc.json", tmp_path).splitlines()[2].split(" | ")
    assert row[:2] == ["| 1/6", "55.11"] and row[3] == "70.98" and row[8] == "53.6%"  # the paper's tab:sen
    platoon = [{**c, "values": {"scenario.platoon.hdvs": 3, "seed": c["values"]["seed"]}} for c in one_sixth]
    (tmp_path / "doc.json").write_text(json.dumps({"cells": platoon}))
    (tmp_path / "README.md").write_text("<!-- results: paper doc.json -->\n<!-- /results -->\n")
    assert results_tables.main([str(tmp_path / "README.md"), "--write"]) == 2
    assert capsys.readouterr().err.strip() == (
        "error: paper table: grid point {'scenario.platoon.hdvs': 3} is neither Table II's mdp.reward nor "
        "Table III's mdp.weights")
    assert (tmp_path / "README.md").read_text() == "<!-- results: paper doc.json -->\n<!-- /results -->\n"


def test_versus_table_names_the_training_seed_only_when_a_sweep_has_several(tmp_path: Path) -> None:
    cells = json.loads((REPO / "results/table3/results.json").read_text())["cells"]
    one_sixth = [c for c in cells if c["values"]["mdp.weights"] == {"energy": 1.0, "delay": 6.0}]
    (tmp_path / "doc.json").write_text(json.dumps({"cells": one_sixth}))
    labels = [row.split(" | ")[0] for row in results_tables.render("versus", "doc.json", tmp_path).splitlines()[2:5]]
    assert labels == ["| weights 1/6, seed 0", "| weights 1/6, seed 1", "| weights 1/6, seed 2"]
    (tmp_path / "doc.json").write_text(json.dumps({"cells": one_sixth[:1]}))
    assert results_tables.render("versus", "doc.json", tmp_path).splitlines()[2].startswith("| weights 1/6 | ")


def test_meter_table_compares_the_two_trainings_under_each_window(tmp_path: Path) -> None:
    """The meter table (a sweep over mdp.meter_after_line with evaluate_in per window): per window, ARS over
    the training seeds for each training, ARS − GLOSA, and past − line paired by training seed."""
    from ars_dist.experiments.evaluation import summarise

    def controllers(ars_energy: float, ars_delay: float) -> dict:
        def run(energy: float, delay: float) -> dict:
            episodes = [{"seed": 200000 + i, "energy_per_vehicle_wh": energy + i, "delay_per_vehicle_s": delay,
                         "return": -6 * (energy + i) - delay, "ended_by": "crossed"} for i in range(3)]
            return summarise(episodes) | {"episodes": episodes}
        return {"ars": run(ars_energy, ars_delay), "glosa": run(50.0, 60.0), "idm": run(70.0, 58.0)}

    cells = []
    for m in (0.0, 100.0):
        for seed in (0, 1):
            # trained at the line: 40 Wh there, 60 Wh once 100 m past are metered; trained past: 55 Wh in both
            line, past = ((40.0 + seed, 60.0 + seed) if m == 0 else (55.0 + seed, 55.0 + seed))
            cells.append({"cell": f"m{m}s{seed}", "values": {"mdp.meter_after_line": m, "seed": seed},
                          "seeds": [200000, 200001, 200002], "controllers": controllers(line, 70.0),
                          "evaluated_in": {"line": {"controllers": controllers(line, 70.0)},
                                           "past100": {"controllers": controllers(past, 70.0)}}})
    (tmp_path / "results.json").write_text(json.dumps({"cells": cells}))
    rows = results_tables.meter_table(tmp_path / "results.json").splitlines()
    at_line = next(r for r in rows if r.startswith("| at the line (0 m) | the line (0 m)"))
    # seeds' means 41 and 42 (episodes +0, +1, +2): 41.5 ± t(1) · 0.707 / √2;
    # ARS − GLOSA +47 = −6 · (41.5 − 51) − (70 − 60)
    assert "| 41.50 ± 6.35 | 70.00 ± 0.00 | -319.0 ± 38.1 | +47.0 ± 38.1 | ARS ahead |" in at_line
    past_rows = [r for r in rows if r.startswith("| **100 m past the line** |")]
    assert len(past_rows) == 1 and "| -5.00 ± 0.00 | +0.00 ± 0.00 | +30.0 ± 0.0 |" in past_rows[0]
    assert "trained 100 m ahead" in past_rows[0]


def test_bank_keeps_an_unfinished_sweeps_finished_cells_and_prefill_puts_them_back(tmp_path: Path) -> None:
    """A session's machine does not outlive it: `publish --bank` copies each finished cell (whole) of a sweep
    still running, and the queue's `prefill` (cluster/background/queue_steps.sh) puts them back in a fresh
    runs folder as finished, with their policies and inputs; an unfinished cell without a checkpoint is neither
    banked nor put back; one with checkpoints is banked cut (its newest checkpoint) and put back as its run
    folder, until it finishes and is banked whole."""
    from ars_dist.algo.running_stats import RunningStats
    from ars_dist.config import Config
    from ars_dist.store import checkpoints

    sweep = tmp_path / "runs" / "s"
    for cell, finished in (("seed=0", True), ("seed=1", False), ("seed=2", False)):
        run = sweep / "cells" / cell / "run"
        (run / "checkpoints").mkdir(parents=True)
        for name in ("config.yaml", "policy.npz", "policy_best.npz", "inputs.json"):
            (run / name).write_text(f"{cell} {name}")
        if finished:
            (sweep / "cells" / cell / "result.json").write_text(f'{{"cell": "{cell}"}}')
    cut_run = sweep / "cells" / "seed=2" / "run"
    for iteration in (10, 20):  # seed=2 cut at iteration 25: checkpoints 10 and 20
        checkpoints.save(cut_run, checkpoints.Checkpoint.of(
            iteration, np.full(3, iteration / 10), RunningStats.empty(3), np.zeros(3), RunningStats.empty(3), None,
            Config(), ["a", "b", "c"]), keep=3)
    clone = tmp_path / "clone"
    (clone / "cluster" / "background").mkdir(parents=True)
    shutil.copy2(REPO / "cluster/background/queue_steps.sh", clone / "cluster/background/")
    assert publish.main(["--bank", str(sweep), str(clone / "cluster/background/banked/s")]) == 0
    banked = clone / "cluster/background/banked/s/cells"
    assert sorted(str(p.relative_to(banked)) for p in banked.rglob("*")) == [
        "seed=0", "seed=0/config.yaml", "seed=0/inputs.json", "seed=0/policy.npz", "seed=0/policy_best.npz",
        "seed=0/result.json"]
    cut = clone / "cluster/background/banked/s/cut"
    assert sorted(p.name for p in cut.iterdir()) == ["seed=2"]
    assert sorted(p.name for p in (cut / "seed=2/checkpoints").iterdir()) == ["ckpt-000020"]
    assert publish.bank(sweep, clone / "cluster/background/banked/s") == ["seed=2 at ckpt-000020"]  # cells once
    fresh = tmp_path / "fresh"
    group = Path("/proc/self/autogroup").read_text() if Path("/proc/self/autogroup").exists() else None
    subprocess.run(["bash", "-c", f'runs={fresh} log={tmp_path}; . cluster/background/queue_steps.sh; prefill s'],
                   cwd=clone, check=True)
    if group is not None:  # sourced outside a queue's own session, it leaves the caller's priority (was: nice 19)
        assert Path("/proc/self/autogroup").read_text() == group
    assert sorted(str(p.relative_to(fresh)) for p in fresh.rglob("*") if p.is_file() and "ckpt-" not in str(p)) == [
        "s/cells/seed=0/result.json", "s/cells/seed=0/run/config.yaml", "s/cells/seed=0/run/inputs.json",
        "s/cells/seed=0/run/policy.npz", "s/cells/seed=0/run/policy_best.npz",
        "s/cells/seed=2/run/config.yaml", "s/cells/seed=2/run/inputs.json", "s/cells/seed=2/run/policy.npz",
        "s/cells/seed=2/run/policy_best.npz"]
    assert (fresh / "s/cells/seed=0/run/policy.npz").read_text() == "seed=0 policy.npz"
    assert checkpoints.latest(fresh / "s/cells/seed=2/run").theta.tolist() == [2.0, 2.0, 2.0]  # what it resumes
    (sweep / "cells/seed=2/result.json").write_text('{"cell": "seed=2"}')  # seed=2 finished: banked whole
    (cut_run / "policy.npz").write_text("seed=2 final")
    assert publish.bank(sweep, clone / "cluster/background/banked/s") == ["seed=2"]
    assert not (cut / "seed=2").exists() and (banked / "seed=2/policy.npz").read_text() == "seed=2 final"


def test_windows_table_shows_the_lead_at_the_line_and_past_it_over_training_seeds(tmp_path: Path) -> None:
    """The windows table (policies trained at the line, evaluated again with evaluate_in past100): per grid
    point a row per window, ARS over the training seeds and ARS − GLOSA paired per training seed; a cut
    ARS episode is counted and marked †."""
    from ars_dist.experiments.evaluation import summarise

    def controllers(ars_energy: float, cut: bool = False) -> dict:
        def run(energy: float, delay: float, ended: str = "crossed") -> dict:
            episodes = [{"seed": 200000 + i, "energy_per_vehicle_wh": energy + i, "delay_per_vehicle_s": delay,
                         "return": -(energy + i) - delay, "ended_by": ended if i == 0 else "crossed"}
                        for i in range(3)]
            return summarise(episodes) | {"episodes": episodes}
        return {"ars": run(ars_energy, 20.0, "horizon" if cut else "crossed"), "glosa": run(50.0, 10.0),
                "idm": run(70.0, 10.0)}

    cells = [{"cell": f"s{seed}", "values": {"mdp.weights": {"energy": 1.0, "delay": 1.0}, "seed": seed},
              "seeds": [200000, 200001, 200002], "controllers": controllers(30.0 + seed),
              # past the line the crawl's re-acceleration is charged: 45 Wh more
              "evaluated_in": {"past100": {"controllers": controllers(75.0 + seed, cut=seed == 1)}}}
             for seed in (0, 1)]
    (tmp_path / "results.json").write_text(json.dumps({"cells": cells}))
    rows = results_tables.windows_table(tmp_path / "results.json").splitlines()
    assert len(rows) == 2 + 2 + 2
    line, past = rows[2], rows[3]
    # seeds' means 31 and 32: 31.5 ± t(1) · 0.707 / √2 = ± 6.35; ARS − GLOSA = −(31.5 − 51) − (20 − 10) = +9.5
    # no published config beside it: the window it was trained under is not guessed
    assert line.startswith("| weights 1/1 | as trained | 31.50 ± 6.35 | 20.00 ± 0.00 |")
    assert "| **+9.50 ± 6.35** |" in line and "| **ARS ahead** | 0/0 | 2 |" in line
    # energy over the episodes that crossed: seed 1's cut first episode leaves 77 and 78 (mean 77.5), seed 0's 76
    assert past.startswith("| weights 1/1 | 100 m past the line | 76.75 ± 9.53 † |")
    assert "| **-35.50 ± 6.35** |" in past and "| **GLOSA ahead** | 1/0 | 2 |" in past


def test_meter_quickstarts_0m_cells_retrain_seeds5_linears_theta() -> None:
    """docs/mdp.md: the 0 m cells of results/meter_quickstart at seeds 3 and 4 (one worker) retrain
    results/seeds5_linear's 6/1 θ (two workers) bit for bit; seeds 0–2 there predate 2213997 and differ."""
    from ars_dist.store.run_files import load_policy, theta_sha256

    def theta(folder: str, cell: str) -> str:
        return theta_sha256(load_policy(REPO / "results" / folder / "cells" / cell / "policy.npz").theta)

    for seed in (3, 4):
        assert theta("meter_quickstart", f"meter_after_line=0.0__seed={seed}") == theta(
            "seeds5_linear", f"weights=energy6.0-delay1.0__seed={seed}")
    assert theta("meter_quickstart", "meter_after_line=0.0__seed=0") != theta(
        "seeds5_linear", "weights=energy6.0-delay1.0__seed=0")


def test_the_route_file_replay_fix_leaves_the_resco_baselines_episodes_as_published() -> None:
    """docs/scenarios.md: the fix (every pre-load with a route file simulated) changed training, not
    evaluation: the re-run's IDM and GLOSA test episodes equal the table trained before it, to the last digit."""
    before = json.loads((REPO / "results/resco_ingolstadt1/results.json").read_text())["cells"][0]["controllers"]
    after = json.loads((REPO / "results/resco_ingolstadt1_at_start/results.json").read_text())["cells"][0]
    for controller in ("idm", "glosa"):
        episodes = [[(e["seed"], e["return"]) for e in doc[controller]["episodes"]]
                    for doc in (before, after["controllers"])]
        assert len(episodes[0]) == 25 and episodes[0] == episodes[1]


def test_table3_at_6_to_1_is_table2s_episodic_training_retrained_bit_for_bit() -> None:
    """Same config and seed → same θ: trained at 8dcbcfa (Table II) and at ab3b9c3 (Table III), the README says so."""
    for seed in (0, 1, 2):
        a = np.load(REPO / f"results/table2/cells/reward=episodic__seed={seed}/policy.npz")
        b = np.load(REPO / f"results/table3/cells/weights=energy6.0-delay1.0__seed={seed}/policy.npz")
        c = np.load(REPO / f"results/platoon/cells/hdvs=3__seed={seed}/policy.npz")  # Fig. 8's n = 3, too
        for key in ("theta", "obs_mean", "obs_m2", "obs_count"):
            assert np.array_equal(a[key], b[key]) and np.array_equal(a[key], c[key]), (seed, key)


def test_k_ablations_baselines_are_the_same_episodes_at_both_commits_its_cells_ran_at() -> None:
    """results/directions_linear mixes cells of 1537cf8 and ab3b9c3; the README says IDM and GLOSA agree bit for bit
    (the newer cells add the time standing, per vehicle and per episode)."""
    added = {"stopped_per_vehicle_s", "stopped_s"}

    def without_added(o: object) -> object:
        if isinstance(o, dict):
            return {k: without_added(v) for k, v in o.items() if k not in added}
        return [without_added(v) for v in o] if isinstance(o, list) else o

    cells = json.loads((REPO / "results/directions_linear/results.json").read_text())["cells"]
    assert {c["provenance"]["commit"][:7] for c in cells} == {"1537cf8", "ab3b9c3"}
    for controller in ("idm", "glosa"):
        episodes = [without_added(c["controllers"][controller]["episodes"]) for c in cells]
        assert all(e == episodes[0] for e in episodes), controller


def test_drl_columns_refuse_an_evaluation_of_another_mdp_than_the_sweeps(tmp_path: Path) -> None:
    """Table III's DRL columns stand beside ARS only when both were evaluated on the same reward, ω and seeds."""
    doc = json.loads((REPO / "results" / "table3_drl" / "ppo-w6-1" / "eval.json").read_text())
    (tmp_path / "w6-1").mkdir()
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    table = results_tables.drl_weights_table(tmp_path, REPO / "results" / "table3" / "results.json")
    row = next(line for line in table.splitlines() if line.startswith("| 6/1 |"))
    assert row.split(" | ")[6] == "74.17 ± 9.54"  # ARS's 6/1 delay over its 3 training seeds, beside PPO's
    # one PPO training seed: no verdict on the learners, whatever the difference
    assert row.split(" | ")[-2] == "not established (1 PPO-DR training seed)"
    doc["config"]["mdp"]["reward"] = "distributed"  # the return of another reward is no paired comparison
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    with pytest.raises(ValueError, match=r"w6-1/eval.json is not evaluated on the MDP and seeds of .*table3/results"):
        results_tables.drl_weights_table(tmp_path, REPO / "results" / "table3" / "results.json")


def test_drl_beside_a_sweep_of_three_ratios_keeps_only_those(tmp_path: Path) -> None:
    """The deep-RL runs beside the 5-seed sweep (ω 1/6, 1/1, 6/1): an evaluation at 1/2 is left out, not an
    error as in Table III's columns, and ARS's 6/1 mean is over the sweep's 5 training seeds."""
    for name in ("ppo-w6-1", "ppo-w1-2"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "eval.json").write_text((REPO / "results" / "table3_drl" / name / "eval.json").read_text())
    sweep = REPO / "results" / "seeds5_linear" / "results.json"
    with pytest.raises(ValueError, match=r"ppo-w1-2/eval.json is evaluated at ω 1/2, where .* has no cell"):
        results_tables.drl_weights_table(tmp_path, sweep)
    rows = [line for line in results_tables.drl_beside_table(tmp_path, sweep).splitlines() if line.startswith("| ")]
    assert [r.split(" | ")[0] for r in rows[1:]] == ["| 6/1"]  # the header, then the one row
    assert rows[1].split(" | ")[6] == "78.31 ± 7.97"  # ARS's 6/1 delay over its 5 training seeds


def test_fig10_lines_beside_the_sweep_are_the_sweeps_episodes(tmp_path: Path) -> None:
    """Fig. 10 draws a baseline beside ARS only when each ω's evaluation has the sweep's MDP and test seeds."""
    from ars_dist.experiments import report

    sweep = REPO / "results" / "table3"
    cells = report.evaluated_at_weights(REPO / "results" / "table3_drl", "ppo-dr", sweep)
    # every committed PPO-DR evaluation is drawn (one per ω and training seed: 17 when three seeds at 1/6, 1/1, 6/1)
    assert len(cells) == len(list((REPO / "results" / "table3_drl").glob("ppo-*/eval.json"))) >= 17
    doc = json.loads((REPO / "results" / "table3_drl" / "ppo-w6-1" / "eval.json").read_text())
    doc["seeds"] = doc["seeds"][1:] + [doc["seeds"][0] + 1000]  # other test seeds: not the same episodes
    (tmp_path / "w6-1").mkdir()
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    assert len(report.evaluated_at_weights(tmp_path, "ppo-dr")) == 1  # on its own, it is a line
    with pytest.raises(ValueError, match=r"w6-1/eval.json is not evaluated on the MDP and seeds of .*table3"):
        report.evaluated_at_weights(tmp_path, "ppo-dr", sweep)
    doc["config"]["mdp"]["weights"] = {"energy": 7.0, "delay": 1.0}
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    with pytest.raises(ValueError, match=r"is evaluated at ω 7/1, where .*table3/results.json has no cell"):
        report.evaluated_at_weights(tmp_path, "ppo-dr", sweep)
    del doc["seeds"]  # not an `ars-dist eval --json` document: named, not a traceback
    doc["config"]["mdp"]["weights"] = {"energy": 6.0, "delay": 1.0}
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    with pytest.raises(ValueError, match=r"w6-1/eval.json has no 'seeds' list"):
        report.evaluated_at_weights(tmp_path, "ppo-dr", sweep)
    doc["config"]["mdp"]["weights"] = {"energy": 6.0, "delay": 0.0}  # a valid config, but no ratio to draw at
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    with pytest.raises(ValueError, match=r"w6-1/eval.json is evaluated at mdp.weights.delay = 0.0: no ω1/ω2"):
        report.evaluated_at_weights(tmp_path, "ppo-dr")
    del doc["config"]["mdp"]["weights"]
    (tmp_path / "w6-1" / "eval.json").write_text(json.dumps(doc))
    proc = subprocess.run([sys.executable, "-m", "ars_dist.cli", "report", str(sweep), "--compare",
                           f"ppo-dr={tmp_path}"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1, proc.stderr
    assert "w6-1/eval.json has no config.mdp.weights with energy and delay" in proc.stderr


def test_exchange_swaps_two_folders_in_one_step(tmp_path: Path) -> None:
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "x").write_text("old")
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "y").write_text("new")
    assert publish.exchange(tmp_path / "b", tmp_path / "a")  # Linux, a filesystem that offers it
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["y"]
    assert [p.name for p in (tmp_path / "b").iterdir()] == ["x"]
    with pytest.raises(OSError, match=r"cannot put .*/nothing in place of .*/a: No such file or directory"):
        publish.exchange(tmp_path / "nothing", tmp_path / "a")


def test_the_results_index_names_every_folder_and_only_files_that_exist() -> None:
    """results/README.md maps the paper's tables and figures to folders: a folder added without a row, a row
    naming a file that is gone, or a README section renamed fails here."""
    index = (REPO / "results" / "README.md").read_text()
    named = set(re.findall(r"`(results/[^`]+)`", index))
    missing = sorted(p for p in named if not (REPO / p).exists())
    assert not missing, f"results/README.md names what does not exist: {missing}"
    folders = {f"results/{p.name}" for p in (REPO / "results").iterdir() if p.is_dir()}
    assert not folders - named, f"results/README.md has no row for {sorted(folders - named)}"
    headings = [line.lstrip("#").strip() for page in PAGES for line in page.read_text().splitlines()
                if re.match(r"#{1,3} ", line)]
    for row in index.splitlines():
        if row.startswith("| ") and not row.startswith("| paper |") and not row.startswith("| what |"):
            section = row.rstrip(" |").rsplit(" | ", 1)[1]
            assert any(h.startswith(section) for h in headings), f"no section '{section}' in the README or docs/"


FIXED_CONTROLLERS = {"idm", "glosa", "sumo_idm"}


def missing_policies(root: Path) -> dict[str, list[str]]:
    """Per results folder, the evaluated policies it names but does not hold: a sweep cell that evaluated ARS
    without its `policy.npz`; an `eval.json` whose command names a run, policy or `--policy LABEL=FILE` that
    is not in the repository (a run folder is published as the eval.json's own folder)."""
    missing: dict[str, list[str]] = {}
    for results in sorted(root.glob("results/**/results.json")):
        for cell in json.loads(results.read_text())["cells"]:
            policy = "policy_best.npz" if cell.get("policy") == "best" else "policy.npz"  # the θ it evaluated
            if "ars" in cell["controllers"] and not (results.parent / "cells" / cell["cell"] / policy).is_file():
                missing.setdefault(str(results.parent.relative_to(root)), []).append(cell["cell"])
    for doc_path in sorted(root.glob("results/**/*.json")):  # every `ars-dist eval --json` document
        doc = json.loads(doc_path.read_text())
        command = doc.get("provenance", {}).get("command", []) if isinstance(doc, dict) else []
        if command[:2] != ["ars-dist", "eval"] or "controllers" not in doc:
            continue
        files = [value.split("=", 1)[1] for flag, value in zip(command, command[1:], strict=False)
                 if flag == "--policy"]
        # a policy file the run named outside the repository is published beside the eval.json
        files = [f if not Path(f).is_absolute() else str((doc_path.parent / Path(f).name).relative_to(root))
                 for f in files]
        learned = set(doc["controllers"]) - FIXED_CONTROLLERS
        if "ars" in learned:  # the positional RUN_DIR|POLICY: published beside the eval.json, or named in place,
            target = command[command.index("eval") + 1]  # or a sweep cell's run, published with its sweep
            cell = re.search(r"([^/]+)/cells/([^/]+)/run/?$", target)
            if target.startswith("results/"):
                files.append(target)
            elif cell is not None:
                files.append(f"results/{cell[1]}/cells/{cell[2]}/policy.npz")
            else:
                files.append(str((doc_path.parent / "policy.npz").relative_to(root)))
        if len(files) < len(learned):
            missing.setdefault(str(doc_path.parent.relative_to(root)), []).append("a controller without a policy file")
        absent = [f for f in files if not (root / f).exists()]
        if absent:
            missing.setdefault(str(doc_path.parent.relative_to(root)), []).extend(absent)
    return missing


def test_every_results_folder_holds_the_policies_it_evaluated() -> None:
    # every folder, no exception: the last ones published without their policies were retrained (issue 32)
    assert missing_policies(REPO) == {}


def _network_cells() -> list[Path]:
    """Published cells whose config names SUMO files: a network, or a network set (scenario.networks)."""
    def scenario(config: Path) -> dict:
        return yaml.safe_load(config.read_text()).get("scenario") or {}
    return sorted(c.parent for c in REPO.glob("results/**/cells/*/config.yaml")
                  if scenario(c).get("network") or scenario(c).get("networks"))


@pytest.mark.parametrize("cell", _network_cells(), ids=lambda p: str(p.relative_to(REPO)))
def test_a_published_network_cell_evaluates_from_its_folder(cell: Path) -> None:
    """`ars-dist eval results/NAME/cells/ID` on a clean clone: the files the cell's policy names are in the
    clone that trained it; inputs.json pins their bytes and eval finds them in this repository's configs/
    (run_files.relocated). RESCO's networks are fetched, not shipped (python -m tools.fetch_resco)."""
    from ars_dist.store.run_files import load_policy, relocated

    pinned = json.loads((cell / "inputs.json").read_text())
    config = relocated(cell, load_policy(cell / "policy.npz").config)
    paths = file_digests.stored_paths(config.to_dict())
    assert sorted(p[p.index("/configs/"):] for p in pinned) == sorted(p[p.index("/configs/"):] for p in paths)
    if any("/configs/resco/" in p for p in paths) and not (REPO / "configs/resco/cologne1").is_dir():
        pytest.skip("RESCO's networks are not fetched here (python -m tools.fetch_resco)")
    # each file found (in this repository's configs/, or still in its clone) with the bytes the run pinned
    assert sorted(file_digests.file_digest(p) or "" for p in paths) == sorted(pinned.values()), paths


def test_a_results_folder_without_its_policy_fails_the_check(tmp_path: Path) -> None:
    cell = tmp_path / "results/s/cells/seed=0"
    cell.mkdir(parents=True)
    (tmp_path / "results/s/results.json").write_text(json.dumps(
        {"cells": [{"cell": "seed=0", "controllers": {"ars": {}, "idm": {}}}]}))
    assert missing_policies(tmp_path) == {"results/s": ["seed=0"]}
    (cell / "policy.npz").write_bytes(b"x")
    assert missing_policies(tmp_path) == {}
    run = tmp_path / "results/e"
    run.mkdir()
    (run / "eval.json").write_text(json.dumps({"controllers": {"ppo": {}, "glosa": {}}, "provenance": {"command": [
        "ars-dist", "eval", "configs/quickstart.yaml", "--policy", "ppo=results/e/ppo.npz", "--controllers", "ppo"]}}))
    assert missing_policies(tmp_path) == {"results/e": ["results/e/ppo.npz"]}


def test_a_mean_that_rounds_to_zero_is_printed_without_a_sign() -> None:
    """EvoTorch's one HalfCheetah run at the shared α ends at −0.4: "0" in the table, not "-0"."""
    assert results_tables._pm({"mean": -0.4}, 0) == "0"
    assert results_tables._pm({"mean": -0.004, "ci95": 1.0}) == "0.00 ± 1.00"
    assert results_tables._pm({"mean": -0.6}, 0) == "-1" and results_tables._pm({"mean": -12.5}, 1) == "-12.5"


def test_the_tuned_alpha_swimmer_prose_says_what_its_files_hold() -> None:
    """README and docs/gymnasium.md quote the Swimmer sweep at the tuned α against the one at the paper's α:
    seeds reaching 325, the median episodes to it, the final returns and their Welch difference."""
    from ars_dist.experiments import evaluation, seed_stats

    def sweep(name: str) -> tuple[list[int | None], list[float]]:
        cells = json.loads((REPO / "results" / name / "swimmer" / "results.json").read_text())["cells"]
        return ([results_tables.episodes_to_threshold(c["learning_curve"], 325) for c in cells],
                [c["controllers"]["ars"]["return"] for c in cells])

    (tuned, tuned_final), (paper, paper_final) = sweep("mania_tuned_alpha"), sweep("mania")
    k, k0 = sum(e is not None for e in tuned), sum(e is not None for e in paper)
    median = f"{float(np.median([e for e in tuned if e is not None])):.0f}"
    readme = " ".join((REPO / "README.md").read_text().split())
    assert (f"the engine reaches 325 on {k} of {len(tuned)} training seeds, at a median of {median} episodes "
            f"(paper: 427 on average), against {k0} of {len(paper)} at 0.02") in readme
    docs = " ".join((REPO / "docs" / "gymnasium.md").read_text().split())
    mine, theirs = evaluation.spread(tuned_final), evaluation.spread(paper_final)
    diff = seed_stats.welch(paper_final, tuned_final)
    assert (f"it reaches 325 on {k} of {len(tuned)} seeds (Wilson "
            f"{seed_stats.wilson(k, len(tuned))[0]:.2f}–{seed_stats.wilson(k, len(tuned))[1]:.2f}), at a median of "
            f"{median} episodes") in docs
    assert (f"ends at {mine['mean']:.0f} ± {mine['ci95']:.0f} against {theirs['mean']:.0f} ± {theirs['ci95']:.0f} "
            f"at α = 0.02 (a difference of −{-diff['mean']:.0f} ± {diff['ci95']:.0f}, Welch") in docs
    assert f"the same ten seeds reach it {k} times in {len(tuned)}" in docs


def test_the_humanoid_prose_quotes_its_cpu_record() -> None:
    """docs/gymnasium.md's Humanoid section quotes results/humanoid_cpu's record: how far seed 0 got, its CPU
    time, wall × CPUs, and the projection's bracket at Mania et al.'s episodes."""
    doc = json.loads((REPO / "results" / "humanoid_cpu" / "seed=0" / "summary.json").read_text())
    proj, returns = doc["projection"], [p["eval_return"] for p in doc["curve"]]
    docs = " ".join((REPO / "docs" / "gymnasium.md").read_text().split())
    assert doc["target_iteration"] is None, "seed 0 reached 6000: the section's 'has not reached' is stale"
    episodes = f"{proj['episodes_done']:,}".replace(",", " ")
    assert (f"after {doc['iterations']} iterations ({episodes} episodes, "
            f"{proj['env_steps_done'] / 1e6:.2f} million env steps, in {doc['segments']} segments") in docs
    assert f"from {returns[0]:.0f} to {returns[-1]:.0f}, in {doc['cpu_s'] / 60:.0f} CPU-minutes" in docs
    assert f"({doc['cpu_s']:.0f} CPU-seconds; the {doc['cpu_s_not_counted']:.0f} spent" in docs
    assert f"that is {doc['wall_s'] * 2 / 60:.0f} minutes here" in docs
    assert f"({doc['cpu_s'] / doc['wall_s']:.2f} CPU-seconds per wall second)" in docs
    assert (f"at the measured {proj['cpu_ms_per_env_step']} CPU-ms per env step, between episodes as short as now "
            f"({proj['episode_steps_now']} steps)") in docs
    assert f"**{proj['cpu_minutes_low']} to {proj['cpu_minutes_high']} CPU-minutes**" in docs
    six = [p["eval_return"] for p in doc["curve"][-6:]]
    assert (f"Its last six evaluations (iterations {doc['curve'][-6]['iteration']}–{doc['curve'][-1]['iteration']}) "
            f"lie between {min(six):.0f} and {max(six):.0f}: at "
            f"{100 * proj['episodes_done'] / proj['episodes']:.0f} % of Mania et al.'s 142 600 episodes it is at "
            f"{100 * returns[-1] / 6000:.0f} % of 6000") in docs
    assert f"needs {proj['wall_hours_low']:.0f} to {proj['wall_hours_high']:.0f} hours of this machine" in docs
    readme = " ".join((REPO / "README.md").read_text().split())
    assert (f"{doc['iterations']} iterations ({episodes} episodes, "
            f"{100 * proj['episodes_done'] / proj['episodes']:.0f} % of their average) in {doc['cpu_s'] / 60:.0f} "
            f"CPU-minutes, validation return {returns[-1]:.0f}. Had it reached 6000 at their 142 600 episodes, its "
            f"measured CPU per env step would make that {proj['cpu_minutes_low']} to {proj['cpu_minutes_high']} "
            "CPU-minutes against their 1008; at its curve it needs more episodes, so that is a floor") in readme
    assert proj["episodes"] == 142600


def test_the_ant_prose_says_what_its_sweep_holds() -> None:
    """docs/gymnasium.md's Ant-v5 paragraph: the seeds reaching 3580, the range and median of episodes to it,
    each seed's test return and their mean ± CI, as results/mania/ant holds them."""
    from ars_dist.experiments import evaluation

    cells = json.loads((REPO / "results" / "mania" / "ant" / "results.json").read_text())["cells"]
    reach = [results_tables.episodes_to_threshold(c["learning_curve"], 3580) for c in cells]
    finals = [c["controllers"]["ars"]["return"] for c in cells]
    assert None not in reach, "a seed missed 3580: the paragraph's 'on all 5 seeds' is stale"
    spread = evaluation.spread(finals)

    def n(x: float) -> str:
        return f"{x:,.0f}".replace(",", " ")
    docs = " ".join((REPO / "docs" / "gymnasium.md").read_text().split())
    assert (f"Ant-v5 reaches 3580 on all {len(cells)} seeds, at {n(min(reach))}–{n(max(reach))} episodes (median "
            f"{n(float(np.median(reach)))}; paper: 20 800 on Ant-v1)") in docs
    returns = ", ".join(f"{r:.0f}" for r in finals[:-1]) + f" and {finals[-1]:.0f}"
    assert (f"on the test seeds they return {returns}, {spread['mean']:.0f} ± {spread['ci95']:.0f} over the "
            "five") in docs
