"""Issue 34 item 3: a network set (`scenario.networks`) — members read into the config, each episode on the
member its seed draws, the same θ on 1 and 2 workers — on the shipped random intersections
(configs/intersections, `tools.make_intersections`)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from ars_dist.config import ConfigError, load
from ars_dist.experiments import evaluation
from ars_dist.experiments.trainer import train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store.run_files import RunDir, input_files, theta_sha256
from ars_workers.platoon.contexts import draw_member
from tests.helpers import CONFIGS

SET = CONFIGS / "intersections.yaml"
SMALL = ["03", "13"]  # two 3-arm one-lane members (short episodes)


def _small(**extra: object):
    return load(SET).replace(**{"scenario.network_names": SMALL, "ars.iterations": 2, "ars.directions": 2,
                                "ars.top_directions": 1, "eval.every": 0, "eval.episodes": 4, **extra})


def test_a_folder_is_read_into_the_config_as_its_members() -> None:
    config = load(SET)
    members = config.scenario.networks
    assert [m.name for m in members] == [f"{i:02d}" for i in range(20)]
    assert members[0].network == str((CONFIGS / "intersections" / "00.net.xml").resolve())
    assert (members[0].origin, members[0].destination, members[0].speed_limit) == ("B1A1", "A1B3", 11.11)
    assert [m.name for m in config.scenario.drawn_members()] == [f"{i:02d}" for i in range(16)]
    # the run's inputs are every member's files; the saved config loads back to the same config
    assert len(input_files(config)) == 20
    assert load_dump(config).sha256() == config.sha256()


def load_dump(config):
    from ars_dist.config import dump_yaml, from_dict

    return from_dict(yaml.safe_load(dump_yaml(config)))


def test_a_network_config_is_a_member_and_errors_name_the_problem(tmp_path: Path) -> None:
    grid = CONFIGS / "network_example" / "grid.yaml"
    (tmp_path / "set.yaml").write_text(f"scenario: {{networks: [{grid}]}}\n")
    member = load(tmp_path / "set.yaml").scenario.networks[0]
    assert (member.name, member.origin, len(member.background)) == ("grid", "left1A1", 4)
    assert member.network == str((CONFIGS / "network_example" / "grid.net.xml").resolve())
    cases = {
        "scenario: {networks: empty/}": "scenario.networks: {tmp}/empty is neither a member file nor a folder",
        "scenario: {networks: [" + str(grid) + "], network: x.net.xml}":
            "networks (a network set) and network exclude each other",
        "scenario: {networks: [" + str(grid) + "], network_names: [nope]}":
            "network_names: 'nope' is not a member of scenario.networks (grid)",
        "scenario: {network_names: [grid]}": "network_names needs scenario.networks",
        "scenario: {networks: [{name: a, network: n.net.xml}]}":
            "networks member a: give route (edge ids) or origin and destination",
    }
    for text, message in cases.items():
        (tmp_path / "bad.yaml").write_text(text + "\n")
        with pytest.raises(ConfigError, match=re.escape(message.format(tmp=tmp_path))):
            load(tmp_path / "bad.yaml")


def test_the_member_is_a_function_of_the_episode_seed_alone() -> None:
    from ars_workers.route.network_set import NetworkSetEnv

    seeds = range(100_000, 100_200)
    first, second = NetworkSetEnv(_small()), NetworkSetEnv(_small())
    try:
        drawn = [first.member(s) for s in seeds]
        assert drawn == [second.member(s) for s in reversed(seeds)][::-1]  # order of use does not matter
        assert drawn == [SMALL[draw_member(s, 2)] for s in seeds]
        assert 80 <= drawn.count("03") <= 120  # uniform: 100 ± 20 (≈ 2.8σ of Binomial(200, ½))
        # the episode runs on the drawn member's network: the platoon starts on that member's approach
        for seed in (100_000, 100_003):
            first.reset(seed, ego_mode="idm")
            sim = first._active.simulation
            assert first.member_name == drawn[seed - 100_000]
            assert sim.vehicle.getRoadID("cav") == "B1A1"
            assert first._active.config.scenario.network.endswith(f"/{drawn[seed - 100_000]}.net.xml")
            assert sim.edge.getLaneNumber("B1A1") == 1 and len(sim.trafficlight.getIDList()) == 1
    finally:
        first.close()
        second.close()


@pytest.mark.slow
def test_theta_is_bit_identical_on_1_and_2_workers_over_a_network_set(ray_local, tmp_path: Path) -> None:
    config = _small()
    shas = {}
    for workers in (1, 2):
        pool = WorkerPool(config, workers)
        try:
            state = train(config, pool, RunDir.create(tmp_path / f"w{workers}", config))
            if workers == 2:
                seeds = evaluation.split_seeds(config, "test", 4)
                mean, std = state.stats.mean_std()
                found = evaluation.evaluate(pool, ["ars", "idm"], seeds, (state.theta, mean, std), config)
        finally:
            pool.shutdown()
        shas[workers] = theta_sha256(state.theta)
    assert shas[1] == shas[2]
    assert np.any(state.theta != 0)
    # evaluation names each episode's member, the one its seed draws
    assert [e["network"] for e in found["idm"]["episodes"]] == [SMALL[draw_member(s, 2)] for s in seeds]
    assert [e["network"] for e in found["ars"]["episodes"]] == [e["network"] for e in found["idm"]["episodes"]]
    members = evaluation.by_network(found)  # eval's per-member tables: each member's own episodes
    drawn = [SMALL[draw_member(s, 2)] for s in seeds]
    assert {name: len(per["idm"]["episodes"]) for name, per in members.items()} == \
        {name: drawn.count(name) for name in dict.fromkeys(drawn)}
    for name, per in members.items():
        own = [e["return"] for e in found["ars"]["episodes"] if e["network"] == name]
        assert per["ars"]["return"] == pytest.approx(sum(own) / len(own), rel=1e-12)


def test_the_shipped_intersections_are_what_the_generator_makes(tmp_path: Path) -> None:
    """configs/intersections is `python -m tools.make_intersections --count 20 --seed 0` on this SUMO, to the
    byte but netgenerate's "generated on <date>" line."""
    from tools.make_intersections import generate

    generate(20, 0, tmp_path)
    shipped = CONFIGS / "intersections"

    def text(path: Path) -> str:
        return re.sub(r"<!-- generated on \S+ by", "<!-- generated by", path.read_text())

    names = sorted(p.name for p in shipped.iterdir())
    assert names == sorted(p.name for p in tmp_path.iterdir()) and len(names) == 40
    for name in names:
        assert text(tmp_path / name) == text(shipped / name), name
