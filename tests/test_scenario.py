"""Scenario generation: cached by config hash, safe under concurrent builders, clear SUMO errors."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from ars_dist.config import Config
from ars_workers.platoon import scenario as scenario_mod

BUILD = "import sys; from ars_dist.config import Config; from ars_workers.platoon.scenario import build; " \
        "print(build(Config().scenario, sys.argv[1]).directory)"


def test_concurrent_builders_share_one_cache_entry(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    procs = [subprocess.Popen([sys.executable, "-c", BUILD, str(cache)], stdout=subprocess.PIPE, text=True)
             for _ in range(4)]
    outs = [p.communicate(timeout=120)[0].strip() for p in procs]
    assert all(p.returncode == 0 for p in procs)
    assert len(set(outs)) == 1
    assert [p.name for p in cache.iterdir()] == [scenario_mod.scenario_hash(Config().scenario)]
    files = scenario_mod.build(Config().scenario, cache)
    assert files.approach_length == 500.0 and len(files.ego_link_indices) == 3


def test_cache_key_follows_the_scenario() -> None:
    base = Config().scenario
    assert scenario_mod.scenario_hash(base) == scenario_mod.scenario_hash(Config().scenario)
    other = Config().replace(**{"scenario.demand_veh_per_hour": 300}).scenario
    assert scenario_mod.scenario_hash(other) != scenario_mod.scenario_hash(base)


def test_generated_demand_and_vehicle_types(tmp_path: Path) -> None:
    files = scenario_mod.build(Config().scenario, tmp_path)
    text = files.routes.read_text()
    assert text.count("<flow ") == 0  # background vehicles are drawn per episode (workers/platoon/demand.py)
    assert text.count("<route ") == 12
    assert text.count('emissionClass="Energy/unknown"') == 4
    assert '<param key="airDragCoefficient" value="0.6" />' in text


def test_truncated_network_names_the_file_and_what_sumo_said(tmp_path: Path) -> None:
    from ars_workers.platoon.env import PlatoonEnv

    files = scenario_mod.build(Config().scenario, tmp_path)
    files.net.write_text(files.net.read_text()[:5000])
    with pytest.raises(scenario_mod.ScenarioError) as err:
        PlatoonEnv(Config(), cache_dir=tmp_path)
    message = str(err.value)
    assert message.startswith(f"SUMO failed to start on {files.directory}: Error: ")
    assert "net.net.xml" in message


def test_file_that_crashes_sumo_is_caught_before_libsumo(tmp_path: Path) -> None:
    from ars_workers.platoon.env import PlatoonEnv

    files = scenario_mod.build(Config().scenario, tmp_path)
    # a signal state shorter than the junction's 12 links makes SUMO 1.28 segfault while loading
    files.tls.write_text("<additional><tlLogic id='C' programID='x' type='static'><phase duration='5' "
                         "state='Gr'/></tlLogic></additional>")
    with pytest.raises(scenario_mod.ScenarioError) as err:
        PlatoonEnv(Config(), cache_dir=tmp_path)
    assert str(err.value).startswith(f"SUMO failed to start on {files.directory}: ")


@pytest.mark.parametrize("hdvs", [1, 7])
def test_other_platoon_sizes_share_the_network(tmp_path: Path, hdvs: int) -> None:
    cfg = Config().replace(**{"scenario.platoon.hdvs": hdvs}).scenario
    assert scenario_mod.build(cfg, tmp_path).net.exists()
