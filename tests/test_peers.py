"""tools/peers on a real Gymnasium env: the four implementations train on one budget, each run's file holds
its curve, steps and peak memory, a rerun keeps finished runs, and the table reads them."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from tools import peers, results_tables

PENDULUM = """name: pendulum
seed: 0
ars: {iterations: 4, directions: 2, top_directions: 1, step_size: 0.02, noise: 0.03, reward_shift: 0}
workers: {count: 2, env: "gymnasium:Pendulum-v1", env_kwargs: {}}
eval: {every: 2, episodes: 2, seeds_from: 100000}
logging: {mcap: none, every: 10}
checkpoint: {every: 50, keep: 2}
"""


@pytest.mark.slow
def test_every_implementation_trains_on_the_same_budget(tmp_path: Path) -> None:
    pytest.importorskip("sb3_contrib")
    pytest.importorskip("evotorch")
    config = tmp_path / "pendulum.yaml"
    config.write_text(PENDULUM)
    args = ["--task", str(config), "--seeds", "0:0", "--out", str(tmp_path / "out")]
    assert peers.main(args) == 0
    for impl in peers.IMPLEMENTATIONS:
        doc = json.loads((tmp_path / "out" / impl / "seed=0.json").read_text())
        # 4 iterations × 2N = 4 episodes of Pendulum's 200 steps, evaluated after iterations 2 and 4
        assert [(p["iteration"], p["episodes"], p["env_steps"]) for p in doc["curve"]] == [(2, 8, 1600), (4, 16, 3200)]
        assert doc["env_steps"] == 3200 and doc["episodes"] == 16
        assert -2000 < doc["test_return"] < 0  # Pendulum's return: minus the swing-up cost
        assert 50 < doc["peak_pss_mb"] < 8000 and 0 < doc["train_wall_s"] < doc["process_wall_s"]
        assert doc["provenance"]["command"][:3] == ["python", "-m", "tools.peers"]
    before = {p: p.stat().st_mtime_ns for p in (tmp_path / "out").glob("*/seed=0.json")}
    assert peers.main(args) == 0  # resumable: nothing reruns
    assert {p: p.stat().st_mtime_ns for p in before} == before
    rows = results_tables.peers_table(tmp_path / "out").splitlines()
    assert [r.split(" | ")[0] for r in rows[2:]] == [f"| {i}" for i in peers.IMPLEMENTATIONS]
    assert all(" | 1 | " in r and "– (no threshold)" in r for r in rows[2:])
    assert rows[2].split(" | ")[3] == "1.00"  # the engine against itself


@pytest.mark.slow
def test_a_run_stops_at_the_evaluation_that_reaches_stop_at(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("sb3_contrib")
    pytest.importorskip("evotorch")
    # run as `.venv/bin/python -m tools.peers` without an activated venv: no `ars-dist` on PATH
    venv_bin = str(Path(sys.executable).parent)
    monkeypatch.setenv("PATH", os.pathsep.join(p for p in os.environ["PATH"].split(os.pathsep) if p != venv_bin))
    config = tmp_path / "pendulum.yaml"
    config.write_text(PENDULUM)
    # every Pendulum return is above -1e5: each implementation ends at its first evaluation (iteration 2 of 4)
    args = ["--task", str(config), "--seeds", "0:0", "--stop-at=-1e5", "--out", str(tmp_path / "out")]
    assert peers.main(args) == 0
    for impl in peers.IMPLEMENTATIONS:
        doc = json.loads((tmp_path / "out" / impl / "seed=0.json").read_text())
        assert [(p["iteration"], p["episodes"], p["env_steps"]) for p in doc["curve"]] == [(2, 8, 1600)], impl
        assert (doc["env_steps"], doc["episodes"], doc["task"]["stop_at"]) == (1600, 8, -1e5), impl
        assert doc["train_wall_s"] == doc["curve"][0]["train_wall_s"], impl
    evotorch = json.loads((tmp_path / "out" / "evotorch" / "seed=0.json").read_text())
    assert evotorch["settings"] == {"center_learning_rate": 0.02}  # EvoTorch at the config's α, recorded
    capsys.readouterr()
    # the same folder with another stop: refused by name, nothing rerun
    assert peers.main([*args[:4], "--stop-at=-2000", *args[5:]]) == 2
    assert "engine/seed=0.json: ran another task or budget" in capsys.readouterr().err
    # or EvoTorch at another learning rate: its run is refused by name (the engine's is kept)
    assert peers.main([*args, "--evotorch-lr", "0.5"]) == 2
    assert "evotorch/seed=0.json: ran with other settings" in capsys.readouterr().err
    # or a file from before EvoTorch's resets were seeded: refused by name, not kept beside seeded runs
    seeded = (tmp_path / "out" / "evotorch" / "seed=0.json").read_bytes()
    unseeded = {k: v for k, v in evotorch.items() if k != "env_resets"}
    (tmp_path / "out" / "evotorch" / "seed=0.json").write_text(json.dumps(unseeded))
    assert peers.main(args) == 2
    assert "evotorch/seed=0.json: ran before EvoTorch's env resets were seeded" in capsys.readouterr().err
    (tmp_path / "out" / "evotorch" / "seed=0.json").write_bytes(seeded)
    # a run recorded from another clone (its config at another path) is the same task: kept, nothing rerun
    done = tmp_path / "out" / "engine" / "seed=0.json"
    doc = json.loads(done.read_text())
    doc["task"]["config"] = "/elsewhere/clone/configs/pendulum.yaml"
    done.write_text(json.dumps(doc))
    before = {impl: (tmp_path / "out" / impl / "seed=0.json").read_bytes() for impl in peers.IMPLEMENTATIONS}
    assert peers.main(args) == 0
    assert before == {impl: (tmp_path / "out" / impl / "seed=0.json").read_bytes() for impl in peers.IMPLEMENTATIONS}


def test_bad_arguments_are_one_line_and_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    for argv, message in ((["--task", "nosuch", "--seeds", "0:0", "--out", "x"],
                           "--task nosuch: neither configs/mujoco/nosuch.yaml nor a config file"),
                          (["--task", "swimmer", "--seeds", "0:0", "--impl", "rllib", "--out", "x"],
                           "--impl rllib: not one of engine, sb3, sb3-async, evotorch"),
                          (["--task", "swimmer", "--seeds", "5:1", "--out", "x"], "--seeds 5:1: no seed in the range"),
                          (["--task", "swimmer", "--seeds", "0:0", "--stop-at", "high", "--out", "x"],
                           "--stop-at high: expected 'threshold' or a return, e.g. 325"),
                          (["--task", "swimmer", "--seeds", "0:0", "--stop-at", "nan", "--out", "x"],
                           "--stop-at nan: expected 'threshold' or a return, e.g. 325"),
                          (["--task", "swimmer", "--seeds", "0:0", "--evotorch-lr", "0", "--out", "x"],
                           "--evotorch-lr must be a positive number, got 0.0")):
        with pytest.raises(SystemExit) as stop:
            peers.main(argv)
        assert stop.value.code == 2
        assert message in capsys.readouterr().err


@pytest.mark.slow
def test_sb3_async_is_reproducible_from_its_seed(tmp_path: Path) -> None:
    # AsyncEval's processes make their own envs: unseeded, two runs of one training seed learned differently
    pytest.importorskip("sb3_contrib")
    config = tmp_path / "pendulum.yaml"
    config.write_text(PENDULUM)
    task = peers.Task.from_config(config)
    first, second = (peers.run_sb3(task, 0, processes=2) for _ in range(2))
    assert [p["eval_return"] for p in first["curve"]] == [p["eval_return"] for p in second["curve"]]
    assert first["test_return"] == second["test_return"]


def test_evotorch_envs_take_their_first_reset_seed_from_the_actors_generator() -> None:
    # GymNE resets its actors' envs with no seed, so gymnasium drew OS entropy: the resets ignored the
    # training seed. EvoTorch seeds each actor's numpy from the driver's seed; the first reset now draws from it
    pytest.importorskip("gymnasium")
    make = peers._first_reset_seeded("Pendulum-v1")

    def first_observation(seed: int) -> list[float]:
        np.random.seed(seed)
        env = make()
        observation, _ = env.reset()
        env.close()
        return observation.tolist()

    assert first_observation(3) == first_observation(3) != first_observation(4)
    np.random.seed(3)
    env = make()
    assert env.reset(seed=7)[0].tolist() == make().reset(seed=7)[0].tolist()  # a given seed is kept
    env.close()


def test_the_speed_ratio_pairs_each_run_with_the_engines_run_of_its_seed(tmp_path: Path) -> None:
    # seed 0 ran on a machine 3 times faster than seed 1's: each seed's ratio is its own session's
    def write(impl: str, seed: int, steps: int, wall: float) -> None:
        (tmp_path / impl).mkdir(exist_ok=True)
        doc = {"implementation": impl, "seed": seed, "task": {"env_id": "Pendulum-v1"}, "curve": [],
               "test_return": -1000.0, "env_steps": steps, "episodes": 10, "train_wall_s": wall,
               "peak_pss_mb": 100.0, "process_wall_s": wall + 1}
        (tmp_path / impl / f"seed={seed}.json").write_text(json.dumps(doc))

    write("engine", 0, 30000, 1.0)
    write("engine", 1, 10000, 1.0)
    write("sb3", 0, 6000, 1.0)
    write("sb3", 1, 2000, 1.0)
    write("sb3", 2, 2000, 1.0)  # no engine run of seed 2: left out of the ratio, not of the speed
    rows = results_tables.peers_table(tmp_path).splitlines()
    assert [r.split(" | ")[1:4] for r in rows[2:]] == [["2", "20000", "1.00"], ["3", "2000", "0.20"]]


def test_the_tuning_table_lists_each_candidate_by_its_setting(tmp_path: Path) -> None:
    for lr, returns in ((2.0, [1000.0, 3500.0, 3000.0]), (0.5, [-5.0, 10.0, 20.0])):
        folder = tmp_path / f"lr={lr}" / "evotorch"
        folder.mkdir(parents=True)
        curve = [{"iteration": 10 * (i + 1), "episodes": 640 * (i + 1), "eval_return": r}
                 for i, r in enumerate(returns)]
        doc = {"implementation": "evotorch", "seed": 100, "task": {"env_id": "HalfCheetah-v5"},
               "settings": {"center_learning_rate": lr}, "curve": curve, "episodes": 1920}
        (folder / "seed=100.json").write_text(json.dumps(doc))
    rows = results_tables.peers_tuning_table(tmp_path).splitlines()[2:]
    # by rate; HalfCheetah's threshold 3430 first reached at the second evaluation of the faster rate
    assert rows == ["| evotorch | center_learning_rate 0.5 | 100 | 1920 | 20 | 20 | – |",
                    "| evotorch | center_learning_rate 2 | 100 | 1920 | 3000 | 3500 | 1280 |"]


def test_the_tuning_table_reads_an_engine_sweep_one_row_per_cell(tmp_path: Path) -> None:
    cells = []
    for alpha, returns in ((0.04, [30.0, 20.0]), (0.005, [200.0, 330.0])):
        name = f"step_size={alpha}__seed=100"
        (tmp_path / "cells" / name).mkdir(parents=True)
        (tmp_path / "cells" / name / "config.yaml").write_text(
            f"seed: 100\nars: {{step_size: {alpha}}}\nworkers: {{env: 'gymnasium:Swimmer-v5'}}\n")
        curve = [{"iteration": 20 * (i + 1), "episodes": 40 * (i + 1), "eval_return": r} for i, r in enumerate(returns)]
        cells.append({"cell": name, "values": {"ars.step_size": alpha, "seed": 100}, "learning_curve": curve})
    (tmp_path / "results.json").write_text(json.dumps({"cells": cells}))
    rows = results_tables.peers_tuning_table(tmp_path).splitlines()[2:]
    # by α; Swimmer's 325 first reached at the second evaluation (80 episodes) of α = 0.005
    assert rows == ["| engine | step_size 0.005 | 100 | 80 | 330 | 330 | 80 |",
                    "| engine | step_size 0.04 | 100 | 80 | 20 | 30 | – |"]


def test_a_later_sessions_folder_adds_its_implementations_with_its_own_engine_runs(tmp_path: Path) -> None:
    def write(folder: str, impl: str, seed: int, steps: int) -> None:
        (tmp_path / folder / impl).mkdir(parents=True, exist_ok=True)
        doc = {"implementation": impl, "seed": seed, "task": {"env_id": "Pendulum-v1"}, "curve": [],
               "test_return": -1000.0, "env_steps": steps, "episodes": 10, "train_wall_s": 1.0,
               "peak_pss_mb": 100.0, "process_wall_s": 2.0}
        (tmp_path / folder / impl / f"seed={seed}.json").write_text(json.dumps(doc))

    write("first", "engine", 0, 30000)
    write("first", "sb3", 0, 6000)
    write("later", "engine", 0, 10000)  # a machine 3 times slower: EvoTorch's ratio is to this run
    write("later", "evotorch", 0, 4000)
    write("later", "sb3", 0, 1)  # the first folder's sb3 row wins
    rows = results_tables.peers_table(tmp_path / "first", tmp_path / "later").splitlines()
    assert [r.split(" | ")[:4] for r in rows[2:]] == [["| engine", "1", "30000", "1.00"],
                                                      ["| sb3", "1", "6000", "0.20"],
                                                      ["| evotorch", "1", "4000", "0.40"]]


def test_the_halfcheetah_prose_lists_each_seeds_episodes_to_3430_as_the_files_hold_them() -> None:
    import re

    repo = Path(__file__).resolve().parents[1]
    text = " ".join((repo / "docs" / "gymnasium.md").read_text().split())
    listed = re.search(r"Per seed, in episodes to 3430: the engine ([\d, ]+); sb3 ([\d, ]+); "
                       r"sb3-async ([\d, ]+); EvoTorch ([\d, –]+)\.", text)
    assert listed, "docs/gymnasium.md: the HalfCheetah per-seed sentence is gone"
    folders = ("halfcheetah", "halfcheetah", "halfcheetah", "halfcheetah_evotorch")
    for impl, folder, prose in zip(("engine", "sb3", "sb3-async", "evotorch"), folders, listed.groups(), strict=True):
        runs = [json.loads(p.read_text()) for p in (repo / "results/peers" / folder / impl).glob("seed=*.json")]
        firsts = [str(next((p["episodes"] for p in r["curve"] if p["eval_return"] >= 3430), "–"))
                  for r in sorted(runs, key=lambda r: r["seed"])]
        assert prose.strip(", ").split(", ") == firsts, impl


def test_the_tuning_chooses_the_rate_that_reaches_the_threshold_first_else_the_best_last_return(tmp_path: Path) -> None:
    def write(lr: float, returns: list[float]) -> None:
        folder = tmp_path / f"lr={lr}" / "evotorch"
        folder.mkdir(parents=True)
        curve = [{"episodes": 640 * (i + 1), "eval_return": r} for i, r in enumerate(returns)]
        (folder / "seed=100.json").write_text(json.dumps({"settings": {"center_learning_rate": lr}, "curve": curve}))

    write(0.5, [10.0, 20.0, 30.0])
    write(2.0, [100.0, 900.0, 800.0])
    assert peers.chosen_rate(tmp_path, threshold=1000.0) == 2.0  # neither reaches: the higher last return
    write(8.0, [100.0, 1200.0, 300.0])
    write(32.0, [100.0, 200.0, 1500.0])
    assert peers.chosen_rate(tmp_path, threshold=1000.0) == 8.0  # reached at 1280 episodes, before 32's 1920
