"""The training seed as the unit of a claim (issue 32): per-seed paired differences, the CI over training
seeds, P(improvement), the crawl fraction, and the tables that print them — checked by hand on small tables
whose pooled and per-seed CIs disagree."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

from ars_dist.experiments import report, seed_stats, sweep_tables
from tools import results_tables

GLOSA = [-100.0, -110.0, -90.0, -120.0]  # one fixed controller on test seeds 1…4
ARS = [[-80.0, -95.0, -70.0, -100.0],  # training seed 0: paired differences 20, 15, 20, 20 → 18.75
       [-90.0, -100.0, -85.0, -105.0],  # seed 1: 10, 10, 5, 15 → 10
       [-105.0, -105.0, -95.0, -111.0]]  # seed 2: −5, 5, −5, 9 → 1
ARS_DELAY = [70.0, 119.0, 161.0]  # per training seed; IDM's is 60 s, so only seed 2 crawls (> 120 s)


def _episode(seed: int, ret: float, delay: float = 60.0, ended: str = "crossed", energy: float = 40.0) -> dict:
    return {"seed": seed, "return": ret, "energy_per_vehicle_wh": energy, "delay_per_vehicle_s": delay,
            "stops_per_vehicle": 0.5, "ended_by": ended}


def _result(episodes: list[dict[str, Any]]) -> dict[str, Any]:
    across = [e for e in episodes if e["ended_by"] == "crossed"]
    out: dict[str, Any] = {"episodes": episodes, "cut_episodes": len(episodes) - len(across), "stats": {}}
    for key in ("return", "delay_per_vehicle_s", "stops_per_vehicle", "energy_per_vehicle_wh"):
        members = across if key == "energy_per_vehicle_wh" else episodes
        out[key] = float(np.mean([e[key] for e in members]))
        out["stats"][key] = seed_stats.mean_ci([e[key] for e in members])
    return out


def _cells(cut_seed: int | None = None) -> list[dict[str, Any]]:
    """3 training seeds × 4 test seeds of ARS against GLOSA and IDM (one weights grid point)."""
    glosa = _result([_episode(j + 1, r) for j, r in enumerate(GLOSA)])
    idm = _result([_episode(j + 1, r - 50.0) for j, r in enumerate(GLOSA)])
    cells = []
    for seed, (returns, delay) in enumerate(zip(ARS, ARS_DELAY, strict=True)):
        episodes = [_episode(j + 1, r, delay, "horizon" if seed == cut_seed and j == 0 else "crossed")
                    for j, r in enumerate(returns)]
        cells.append({"cell": f"weights=energy6.0-delay1.0__seed={seed}",
                      "values": {"mdp.weights": {"energy": 6.0, "delay": 1.0}, "seed": seed},
                      "seeds": [1, 2, 3, 4], "split": "test",
                      "controllers": {"ars": _result(episodes), "idm": idm, "glosa": glosa}})
    return cells


SPEC: Any = SimpleNamespace(name="hand", controllers=["ars", "idm", "glosa"], split="test")


def test_the_ci_over_training_seeds_equals_a_hand_computation_and_not_the_pooled_one() -> None:
    row = sweep_tables.table_rows(SPEC, _cells())[0]
    # per-seed means 18.75, 10, 1: mean 29.75 / 3 = 9.9167, sample std 8.8753, t(0.975, 2) = 4.303,
    # CI = 4.303 · 8.8753 / √3 = 22.05: the learner is level with GLOSA
    assert row["ars_minus_glosa_return"] == pytest.approx(9.916667, abs=1e-5)
    assert row["ars_minus_glosa_return_ci95"] == pytest.approx(22.0492, abs=1e-3)
    assert row["ars_minus_glosa_seeds"] == 3 and row["ars_vs_glosa_verdict"] == "level"
    text = sweep_tables.markdown(SPEC, [row])
    assert "| +9.92 ± 22.05 |" in text
    # pooled as if the 12 pairs were independent: std 8.7952, t(0.975, 11) = 2.201 → ± 5.59, "beyond the CI"
    assert "5.59" not in text


def test_probability_of_improvement_and_the_crawl_fraction_by_hand() -> None:
    row = sweep_tables.table_rows(SPEC, _cells())[0]
    # ARS's per-seed mean returns −86.25, −95, −104 are all above GLOSA's −105: P = 3/3, Wilson [0.4385, 1]
    assert (row["p_ars_over_glosa"], row["p_ars_over_glosa_hi"]) == (1.0, 1.0)
    assert row["p_ars_over_glosa_lo"] == pytest.approx(0.438503, abs=1e-6)
    # delays 70, 119, 161 s against IDM's 60 + 60: one crawl in three, Wilson [0.0615, 0.7923]
    assert (row["ars_crawl_k"], row["ars_crawl_n"]) == (1, 3)
    assert (row["ars_crawl_lo"], row["ars_crawl_hi"]) == pytest.approx((0.061492, 0.792340), abs=1e-6)
    assert "| 1/3 [0.06–0.79] |" in sweep_tables.markdown(SPEC, [row])


def test_two_learners_welch_and_the_bootstrap_probability_by_hand() -> None:
    # means 2 and 1.25; s²/n = 1/3 and 1.5625; Welch df = 1.8958² / ((1/3)²/2 + 1.5625²/1) = 1.439 → t(1)
    diff = seed_stats.welch([1.0, 2.0, 3.0], [2.5, 0.0])
    assert diff["mean"] == 0.75 and diff["df"] == pytest.approx(1.43942, abs=1e-4)
    assert diff["ci95"] == pytest.approx(12.706 * np.sqrt(1 / 3 + 1.5625), abs=1e-9)
    # 4 of the 6 pairs have x > y
    p = seed_stats.probability_of_improvement([1.0, 2.0, 3.0], [2.5, 0.0])
    assert p["p"] == pytest.approx(4 / 6) and 0.0 <= p["lo"] <= p["p"] <= p["hi"] <= 1.0
    assert seed_stats.welch([1.0, 2.0], [3.0])["ci95"] is None  # one run of a learner: no CI
    assert seed_stats.verdict(-2.0, None, 1, "ARS", "PPO") == "not established (1 training seed)"


def test_one_training_seed_prints_the_ci_of_one_fixed_policy_marked_and_no_verdict() -> None:
    row = sweep_tables.table_rows(SPEC, _cells()[:1])[0]
    assert row["ars_minus_glosa_return_ci95"] is None
    # seed 0's pairs 20, 15, 20, 20: std 2.5, 3.182 · 2.5 / 2 = 3.98
    assert row["ars_minus_glosa_return_ci95_one_policy"] == pytest.approx(3.182 * 2.5 / 2)
    text = sweep_tables.markdown(SPEC, [row])
    assert "| +18.75 ± 3.98 ¹ |" in text and "not established (1 training seed)" in text


def test_a_cut_episode_shows_in_the_cut_column_and_a_dagger_in_every_table(tmp_path: Path) -> None:
    cells = _cells(cut_seed=1)
    row = sweep_tables.table_rows(SPEC, cells)[0]
    line = sweep_tables.markdown(SPEC, [row]).splitlines()[4]
    assert row["ars_cut_episodes"] == 1 and " †" in line.split(" | ")[2] and line.split(" | ")[5] == "1"
    (tmp_path / "s.json").write_text(json.dumps({"sweep": "hand", "cells": cells}))
    versus = results_tables.render("versus", "s.json", tmp_path).splitlines()
    seed1 = next(r for r in versus if r.startswith("| weights 6/1, seed 1 |"))
    assert seed1.split(" | ")[4].endswith(" †") and seed1.split(" | ")[12] == "1/0"
    per_seed = results_tables.render("per_seed", "s.json", tmp_path).splitlines()
    assert per_seed[3].split(" | ")[2].endswith(" †") and per_seed[3].split(" | ")[4] == "1"
    paper = results_tables.render("paper", "s.json", tmp_path).splitlines()[2].split(" | ")
    assert paper[4].endswith(" †") and paper[5] == "1"
    # the contexts table: one generalist evaluated in one context, against a specialist per seed
    for name in ("generalist", "specialists"):
        (tmp_path / "ctx" / name).mkdir(parents=True)
    general = [{**c, "evaluated_in": {"ctx": {"overrides": {}, "controllers": c["controllers"]}}} for c in cells]
    special = [{**c, "values": {"seed": c["values"]["seed"]}, "controllers": _cells()[i]["controllers"]}
               for i, c in enumerate(cells)]
    for cell in general + special:
        cell["provenance"] = {"wall_s": 1.0}
    (tmp_path / "ctx/generalist/results.json").write_text(json.dumps({"cells": general}))
    (tmp_path / "ctx/specialists/results.json").write_text(json.dumps({"cells": special}))
    ctx = results_tables.render("contexts", "ctx", tmp_path).splitlines()[2].split(" | ")
    assert ctx[1].endswith(" †") and not ctx[4].endswith(" †") and ctx[-2] == "1 / 0"


def test_the_contexts_table_over_a_network_set_names_the_held_out_intersections(tmp_path: Path) -> None:
    # a generalist evaluated zero-shot on member 16 and on 16–17 drawn, a specialist trained on 16 per seed,
    # 5 return units better on every test seed
    cells = _cells()
    held = {"16": ["16"], "heldout": ["16", "17"]}
    general = [{**c, "values": {"seed": c["values"]["seed"]}, "provenance": {"wall_s": 1.0},
                "evaluated_in": {k: {"overrides": {"scenario.network_names": v}, "controllers": c["controllers"]}
                                 for k, v in held.items()}} for c in cells]
    special = json.loads(json.dumps(cells))
    for c in special:
        c["values"] = {"scenario.network_names": ["16"], "seed": c["values"]["seed"]}
        c["provenance"] = {"wall_s": 2.0}
        c["controllers"]["ars"]["episodes"] = [{**e, "return": e["return"] + 5.0}
                                                for e in c["controllers"]["ars"]["episodes"]]
    for name, doc in (("generalist", general), ("specialists", special)):
        (tmp_path / "set" / name).mkdir(parents=True)
        (tmp_path / "set" / name / "results.json").write_text(json.dumps({"cells": doc}))
    table = results_tables.render("contexts", "set", tmp_path).splitlines()
    assert table[0].startswith("| intersection | one policy:") and "per-intersection policy" in table[0]
    one, drawn, training = (line.split(" | ") for line in table[2:5])
    assert one[0] == "| 16 (held out)" and one[7] == "-5.0 ± 0.0" and one[10] == "per-intersection ahead"
    assert drawn[0] == "| 16, 17 (drawn per test seed)" and drawn[4] == "–"  # no specialist for the set
    assert training[0] == "| the training intersections (drawn per test seed)"


def test_the_actuation_table_pairs_per_test_seed_then_over_training_seeds(tmp_path: Path) -> None:
    # actuated: ARS loses 10, 20, 30 per episode on training seeds 0, 1, 2, GLOSA 5, IDM nothing; one cut
    fixed, actuated = _cells(), _cells(cut_seed=1)
    for seed, cell in enumerate(actuated):
        ars = cell["controllers"]["ars"]
        ars["episodes"] = [{**e, "return": e["return"] - 10.0 * (seed + 1)} for e in ars["episodes"]]
        ars["return"] -= 10.0 * (seed + 1)
        glosa = cell["controllers"]["glosa"] = json.loads(json.dumps(cell["controllers"]["glosa"]))
        glosa["episodes"] = [{**e, "return": e["return"] - 5.0} for e in glosa["episodes"]]
        glosa["return"] -= 5.0
    for name, cells in (("fixed", fixed), ("actuated", actuated)):
        for cell in cells:
            (tmp_path / name / "cells" / cell["cell"]).mkdir(parents=True)
            (tmp_path / name / "cells" / cell["cell"] / "config.yaml").write_text("mdp: {base_controller: none}\n")
        (tmp_path / name / "results.json").write_text(json.dumps({"sweep": name, "cells": cells}))
    rows = results_tables.render("actuation", "fixed/results.json,actuated/results.json", tmp_path).splitlines()
    ars, glosa, idm = (r.split(" | ") for r in rows[2:5])
    half = seed_stats.t95(2) * 10.0 / np.sqrt(3)  # the t CI of 10, 20, 30
    assert ars[0] == "| ARS, linear" and ars[1] == "3" and ars[8] == f"+20.0 ± {half:.1f}" and ars[9] == "0/1 † |"
    assert ars[6] == f"{np.mean(ARS) - np.mean(GLOSA) + 50.0:+.1f}"  # its gain over IDM on fixed time
    assert glosa[0] == "| GLOSA" and glosa[8] == "+5.0 ± 0.0 ¹" and idm[8] == "+0.0 ± 0.0 ¹"


def test_fig10_band_is_over_training_seeds_for_a_learner_and_over_episodes_for_a_fixed_controller() -> None:
    cells = _cells()
    (ratio, ars), = report.weight_series(cells, "ars", "return")
    means = [float(np.mean(r)) for r in ARS]
    assert ratio == 6.0 and ars["mean"] == pytest.approx(np.mean(means))
    assert ars["ci95"] == pytest.approx(4.303 * np.std(means, ddof=1) / np.sqrt(3))
    (_, glosa), = report.weight_series(cells, "glosa", "return")
    assert glosa["ci95"] == pytest.approx(3.182 * np.std(GLOSA, ddof=1) / 2)  # its 4 episodes, not 3 copies


def _eval_doc(controllers: dict[str, Any], seeds: list[int]) -> dict[str, Any]:
    config = json.loads((Path(__file__).resolve().parents[1] / "results/quickstart/eval.json").read_text())["config"]
    return {"seeds": seeds, "config": config, "controllers": controllers}


def test_the_headline_table_over_training_seeds_and_its_fixed_controllers(tmp_path: Path) -> None:
    cells = _cells()
    seeds = [1, 2, 3, 4]
    quick = {"ars": cells[0]["controllers"]["ars"], "idm": cells[0]["controllers"]["idm"],
             "glosa": cells[0]["controllers"]["glosa"]}
    (tmp_path / "quickstart.json").write_text(json.dumps(_eval_doc(quick, seeds)))
    for seed, cell in enumerate(cells):
        doc = _eval_doc({"ars": cell["controllers"]["ars"]}, seeds)
        (tmp_path / f"table2-s{seed}.json").write_text(json.dumps(doc))
    lines = results_tables.headline_table(tmp_path).splitlines()[2:6]
    rows = {tuple(r.split(" | ")[:2]): r.split(" | ") for r in lines}
    learner = rows[("| table2", "ars")]
    assert learner[2] == "3" and learner[8] == "+9.92 ± 22.05" and learner[10] == "level |"  # as by hand above
    one = rows[("| quickstart", "ars")]
    assert one[2] == "1" and one[8] == "+18.75 ± 3.98 ¹" and one[10] == "not established (1 training seed) |"
    assert rows[("| quickstart", "glosa")][2] == "–"
    other = _eval_doc({"ars": cells[1]["controllers"]["ars"]}, [1, 2, 3, 5])
    (tmp_path / "table2-s1.json").write_text(json.dumps(other))
    with pytest.raises(ValueError, match="table2-s1.json is not on the seeds, scenario and MDP of the others"):
        results_tables.headline_table(tmp_path)


def test_fisher_exact_gives_the_textbook_p_values() -> None:
    assert seed_stats.fisher_exact(3, 4, 1, 4) == pytest.approx(0.4857142857, abs=1e-9)  # Fisher's tea tasting
    assert seed_stats.fisher_exact(1, 10, 3, 10) == pytest.approx(0.5820433437, abs=1e-9)  # scipy's value
    assert seed_stats.fisher_exact(0, 10, 10, 10) == pytest.approx(2 / 184756)
    assert seed_stats.fisher_exact(5, 10, 5, 10) == 1.0
    with pytest.raises(ValueError, match="fisher_exact needs 0 ≤ k ≤ n, got 4/3 and 0/2"):
        seed_stats.fisher_exact(4, 3, 0, 2)


def test_the_implementations_table_counts_seeds_reaching_the_threshold(tmp_path: Path) -> None:
    def curve(*returns: float) -> list[dict[str, Any]]:
        return [{"episodes": 40 * (i + 1), "eval_return": r} for i, r in enumerate(returns)]

    engine, reference = tmp_path / "engine", tmp_path / "reference"
    engine.mkdir()
    reference.mkdir()
    (engine / "results.json").write_text(json.dumps({"cells": [
        {"cell": "seed=0", "learning_curve": curve(100, 330), "controllers": {"ars": {"return": 340.0}}},
        {"cell": "seed=1", "learning_curve": curve(100, 200), "controllers": {"ars": {"return": 190.0}}}]}))
    (engine / "cells" / "seed=0").mkdir(parents=True)
    (engine / "cells" / "seed=0" / "config.yaml").write_text("workers: {env: 'gymnasium:Swimmer-v5'}\n")
    for seed, (returns, final) in enumerate([((326, 350), 352.0), ((300, 340), 345.0), ((10, 20), 25.0)]):
        (reference / f"seed={seed}.json").write_text(json.dumps({
            "settings": {"env": "Swimmer-v5"}, "learning_curve": curve(*returns), "test_return": final}))
    table = results_tables.implementations_table(engine, reference)
    rows = table.splitlines()
    assert rows[2] == "| this engine (`ars-dist sweep`) | 2 | 1/2 (0.09–0.91) | 80, – | 80 | 265 ± 953 |"
    assert rows[3] == ("| independent V2-t (`tools.reference_ars`) | 3 | 2/3 (0.21–0.94) | 40, 80, – | 60 | "
                       "241 ± 464 |")
    assert "Fisher's exact p = 1.00" in rows[-1] and "engine − it: +24 ± 565 (Welch)" in rows[-1]
    assert "P(engine seed > its seed) = 0.33" in rows[-1]  # 2 of the 6 seed pairs
    # a second reference (the variant with clipped actions): its own row and its own comparison line
    clipped = tmp_path / "clipped"
    clipped.mkdir()
    (clipped / "seed=0.json").write_text(json.dumps({
        "settings": {"env": "Swimmer-v5", "clip": True}, "learning_curve": curve(330, 340), "test_return": 341.0}))
    rows = results_tables.implementations_table(engine, reference, clipped).splitlines()
    assert rows[4].startswith("| independent V2-t, actions clipped (`tools.reference_ars --clip`) | 1 | 1/1 ")
    # another engine sweep (raw actions) is told apart by its cells' config
    raw = tmp_path / "raw"
    (raw / "cells" / "seed=0").mkdir(parents=True)
    (raw / "results.json").write_text((engine / "results.json").read_text())
    raw_config = "workers: {env: 'gymnasium:Swimmer-v5', clip_actions: false}\n"
    (raw / "cells" / "seed=0" / "config.yaml").write_text(raw_config)
    three = results_tables.implementations_table(engine, raw).splitlines()
    assert three[3].startswith("| this engine, raw actions (`workers.clip_actions: false`) | 2 | 1/2 ")
    assert "Fisher's exact p = 1.00; final return, engine − it: +0 ± " in three[-1]
    assert rows[-2].startswith("Against the independent V2-t: ") and \
        rows[-1].startswith("Against the independent V2-t, actions clipped: equal reach rates, Fisher's exact p = 1.00")
    # an engine sweep at another α than the first's (one tuned on the validation seeds) says which
    tuned = tmp_path / "tuned"
    (tuned / "cells" / "seed=0").mkdir(parents=True)
    (tuned / "results.json").write_text((engine / "results.json").read_text())
    (tuned / "cells" / "seed=0" / "config.yaml").write_text(
        "ars: {step_size: 0.005}\nworkers: {env: 'gymnasium:Swimmer-v5'}\n")
    rows = results_tables.implementations_table(engine, tuned).splitlines()
    assert rows[3].startswith("| this engine at α = 0.005 (`ars-dist sweep`) | 2 | 1/2 ")
    assert rows[-1].startswith("Against this engine at α = 0.005: equal reach rates")
