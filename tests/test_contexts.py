"""Contexts (scenario.contexts): drawn from the episode seed, the same on every worker and after a resume,
simulated as drawn (signal program, demand, platoon size), and evaluated per context on the test seeds."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from ars_dist.config import Config, ConfigError
from ars_dist.experiments import evaluation, sweep_grid, sweep_run
from ars_dist.experiments.trainer import TrainState, train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import checkpoints
from ars_dist.store.run_files import RunDir, theta_sha256
from ars_workers.platoon import contexts
from ars_workers.platoon.env import PlatoonEnv
from tools import publish, results_tables

RANGES = {"demand_veh_per_hour": [200, 600], "green": [20, 40], "hdvs": [1, 3]}
CONTEXTS = {"scenario.contexts": RANGES}
SMALL = {"ars.iterations": 2, "ars.directions": 2, "ars.top_directions": 1, "eval.every": 0, "eval.episodes": 1,
         "checkpoint.every": 1}


def test_a_context_is_a_function_of_the_episode_seed_alone() -> None:
    scenario = Config().replace(**CONTEXTS).scenario
    drawn = [contexts.draw(seed, scenario) for seed in range(1000, 1200)]
    assert drawn == [contexts.draw(seed, scenario) for seed in range(1000, 1200)]
    assert len({d["green"] for d in drawn}) == 21 and {d["hdvs"] for d in drawn} == {1, 2, 3}
    assert all(200 <= d["demand_veh_per_hour"] <= 600 and d["green"] == int(d["green"]) for d in drawn)
    # a range added or removed moves no other draw
    only_green = Config().replace(**{"scenario.contexts": {"green": [20, 40]}}).scenario
    assert [contexts.draw(s, only_green) for s in range(1000, 1200)] == [{"green": d["green"]} for d in drawn]
    assert contexts.draw(5, Config().scenario) == {}
    with pytest.raises(ConfigError, match="contexts.hdvs high 5 exceeds platoon.hdvs 3"):
        Config().replace(**{"scenario.contexts": {"hdvs": [1, 5]}})


def test_an_episode_simulates_its_context() -> None:
    config = Config().replace(**CONTEXTS)
    env = PlatoonEnv(config)
    try:
        for seed in (3, 4):
            want = contexts.draw(seed, config.scenario)
            obs = env.reset(seed, ego_mode="idm")
            sim = env._sim
            program = [p for p in sim.trafficlight.getAllProgramLogics("C")
                       if p.programID == sim.trafficlight.getProgram("C")][0]
            assert [p.duration for p in program.phases[:2]] == [want["green"], 3.0]
            assert obs.shape == (14 + 2 * 3,)  # the observation keeps the largest platoon's 3 slots
            done = False
            while not done:
                obs, _r, done, info = env.step(math.inf)
            assert info["context"] == want
            assert [v["id"] for v in info["vehicles"]] == ["cav"] + [f"hdv{i}" for i in range(1, want["hdvs"] + 1)]
    finally:
        env.close()
    # the same episode in the fixed scenario that context stands for
    fixed = PlatoonEnv(Config().replace(**{"scenario.demand_veh_per_hour": want["demand_veh_per_hour"],
                                           "scenario.signal.green": want["green"],
                                           "scenario.platoon.hdvs": want["hdvs"]}))
    try:
        fixed.reset(4, ego_mode="idm")
        done = False
        while not done:
            _obs, _r, done, same = fixed.step(math.inf)
    finally:
        fixed.close()
    assert same["vehicles"] == info["vehicles"]


@pytest.mark.slow
def test_contexts_are_the_same_on_every_worker_and_training_resumes_bit_for_bit(ray_local, tmp_path: Path) -> None:
    config = Config().replace(**CONTEXTS, **SMALL)
    seeds = list(range(300, 306))
    two = WorkerPool(config, 2)
    try:
        infos = evaluation.run_episodes(two, ["idm"], seeds, None)
        assert [i["context"] for i in infos] == [contexts.draw(s, config.scenario) for s in seeds]
        whole = train(config, two, RunDir.create(tmp_path / "whole", config))
        half = config.replace(**{"ars.iterations": 1})
        train(half, two, RunDir.create(tmp_path / "half", half))
        resumed = train(config, two, RunDir.create(tmp_path / "resumed", config),
                        state=TrainState.from_checkpoint(checkpoints.latest(tmp_path / "half")))
    finally:
        two.shutdown()
    one = WorkerPool(config, 1)
    try:
        alone = train(config, one, RunDir.create(tmp_path / "one", config))
    finally:
        one.shutdown()
    assert theta_sha256(resumed.theta) == theta_sha256(whole.theta) == theta_sha256(alone.theta)


GENERALIST = """
name: generalist
base: {base}
set: {{ars.iterations: 1, ars.directions: 2, ars.top_directions: 1, eval.every: 0, eval.episodes: 2,
       scenario.platoon.hdvs: 1, logging.mcap: none, scenario.contexts: {{green: [20, 40]}}}}
grid:
  seed: [0]
controllers: [ars, glosa]
evaluate_in:
  short: {{scenario.contexts: null, scenario.signal.green: 20}}
  long: {{scenario.contexts: null, scenario.signal.green: 40}}
"""
SPECIALISTS = """
name: specialists
base: {base}
set: {{ars.iterations: 1, ars.directions: 2, ars.top_directions: 1, eval.every: 0, eval.episodes: 2,
       scenario.platoon.hdvs: 1, logging.mcap: none}}
grid:
  scenario.signal.green: [20, 40]
  seed: [0]
controllers: [ars, glosa]
"""


@pytest.mark.slow
def test_one_policy_is_evaluated_in_each_context_on_the_test_seeds(ray_local, tmp_path: Path) -> None:
    base = Path(__file__).resolve().parents[1] / "configs" / "quickstart.yaml"
    (tmp_path / "g.yaml").write_text(GENERALIST.format(base=base))
    (tmp_path / "s.yaml").write_text(SPECIALISTS.format(base=base))
    general, special = sweep_grid.load_sweep(tmp_path / "g.yaml"), sweep_grid.load_sweep(tmp_path / "s.yaml")
    pool = WorkerPool(general.base, 2)
    try:
        (cell,) = sweep_run.run(general, pool, tmp_path / "runs" / "generalist")
        sweep_run.run(special, pool, tmp_path / "runs" / "specialists")
        test_seeds = evaluation.split_seeds(general.base, "test", 2)
        for label, green in (("short", 20.0), ("long", 40.0)):
            done = cell["evaluated_in"][label]
            assert done["overrides"] == {"scenario.contexts": None, "scenario.signal.green": green}
            assert [e["seed"] for e in done["controllers"]["ars"]["episodes"]] == test_seeds
            # GLOSA in that context is GLOSA in the fixed scenario, episode for episode
            fixed = general.base.replace(**done["overrides"])
            direct = evaluation.evaluate(pool, ["glosa"], test_seeds, None, fixed)["glosa"]
            assert [e["return"] for e in done["controllers"]["glosa"]["episodes"]] == \
                [e["return"] for e in direct["episodes"]]
        assert cell["evaluated_in"]["short"]["controllers"]["glosa"]["return"] != \
            cell["evaluated_in"]["long"]["controllers"]["glosa"]["return"]
    finally:
        pool.shutdown()
    for name in ("generalist", "specialists"):
        (tmp_path / "runs" / name / "provenance.json").write_text("{}")  # the CLI's; not what is checked here
        publish.publish(tmp_path / "runs" / name, tmp_path / "results" / "contexts" / name)
    table = results_tables.contexts_table(tmp_path / "results" / "contexts").splitlines()
    spec = json.loads((tmp_path / "results" / "contexts" / "specialists" / "results.json").read_text())["cells"]
    short = next(c for c in spec if c["values"]["scenario.signal.green"] == 20)["controllers"]["ars"]
    ours = cell["evaluated_in"]["short"]["controllers"]["ars"]
    assert table[2].startswith(f"| short | {ours['energy_per_vehicle_wh']:.2f} | {ours['delay_per_vehicle_s']:.2f} | "
                               f"{ours['return']:.1f} | {short['energy_per_vehicle_wh']:.2f} | "
                               f"{short['delay_per_vehicle_s']:.2f} | {short['return']:.1f} |")
    # the one policy's loss against the per-context one: paired by test seed (one training seed here: 2 pairs)
    gaps = [a["return"] - b["return"] for a, b in zip(ours["episodes"], short["episodes"], strict=True)]
    spread = evaluation.spread(gaps)
    assert table[2].split(" | ")[7] == evaluation.signed(spread["mean"], spread["ci95"], 1) + " ¹"
    assert table[2].split(" | ")[10] == "not established (1 training seed)"  # no claim from one training seed
    assert table[3].startswith("| long |") and table[4].startswith("| drawn (each test seed its own context) |")
