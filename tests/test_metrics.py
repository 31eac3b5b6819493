"""Evaluation metrics checked by hand: means, sample std, 95 % CI (Student t), improvement vs IDM."""

from __future__ import annotations

import math

import pytest

from ars_dist.experiments.evaluation import improvement, markdown_table, spread, summarise


def _ep(seed: int, energy: float, delay: float, stops: float, ret: float) -> dict:
    return {"seed": seed, "energy_per_vehicle_wh": energy, "delay_per_vehicle_s": delay,
            "energy_total_wh": 4 * energy, "stops_per_vehicle": stops, "return": ret, "vehicles": []}


def test_spread_by_hand() -> None:
    st = spread([1.0, 2.0, 3.0, 4.0])
    assert st["mean"] == 2.5
    assert st["std"] == pytest.approx(math.sqrt(5 / 3), rel=1e-12)  # Σ(x − 2.5)² = 5, n − 1 = 3
    assert st["ci95"] == pytest.approx(3.182 * math.sqrt(5 / 3) / 2, rel=1e-12)  # t(0.975, 3) = 3.182
    assert spread([7.0]) == {"mean": 7.0, "std": None, "ci95": None}
    assert spread([None, None]) == {"mean": None, "std": None, "ci95": None}


def test_summary_and_improvement_by_hand() -> None:
    results = {
        "idm": summarise([_ep(1, 50.0, 50.0, 1.0, -350.0), _ep(2, 54.0, 58.0, 1.5, -382.0)]),
        "ars": summarise([_ep(1, 20.0, 60.0, 0.0, -180.0), _ep(2, 24.0, 66.0, 0.25, -210.0)]),
    }
    improvement(results)
    ars = results["ars"]
    assert ars["energy_per_vehicle_wh"] == 22.0 and ars["delay_per_vehicle_s"] == 63.0
    assert ars["stops_per_vehicle"] == 0.125 and ars["energy_total_wh"] == 88.0
    assert ars["stats"]["energy_per_vehicle_wh"]["std"] == pytest.approx(math.sqrt(8), rel=1e-12)
    assert ars["stats"]["energy_per_vehicle_wh"]["ci95"] == pytest.approx(12.706 * math.sqrt(8) / math.sqrt(2))
    assert ars["improvement_vs_idm_pct"]["energy_per_vehicle_wh"] == pytest.approx(100 * (52 - 22) / 52)
    assert ars["improvement_vs_idm_pct"]["delay_per_vehicle_s"] == pytest.approx(100 * (54 - 63) / 54)
    assert results["idm"]["improvement_vs_idm_pct"]["energy_per_vehicle_wh"] == 0.0
    table = markdown_table(results)
    assert "| ars | 63.00 ± 38.12 | 22.00 ± 25.41 | 57.7% | 0.12 | 88.0 | -195.0 | 2 | 0 |" in table


def test_cut_episodes_are_out_of_the_energy_means_and_counted() -> None:
    crossed, stuck = _ep(1, 20.0, 60.0, 0.0, -180.0), _ep(2, 4.0, 860.0, 1.0, -3500.0)
    crossed["ended_by"], stuck["ended_by"] = "crossed", "horizon"
    ppo = summarise([crossed, stuck])
    # the stuck platoon's 4 Wh is not a saving: energy is the crossed episode's alone; delay keeps both
    assert ppo["energy_per_vehicle_wh"] == 20.0 and ppo["energy_total_wh"] == 80.0
    assert ppo["delay_per_vehicle_s"] == 460.0 and ppo["cut_episodes"] == 1
    table = markdown_table({"ppo": ppo, "ars": summarise([crossed])})
    assert table.splitlines()[2].startswith("| ppo † | 460.00 ± 5082.40 | 20.00 |")
    assert table.splitlines()[2].endswith("| 2 | 1 horizon |")
    assert table.splitlines()[3].startswith("| ars |") and table.splitlines()[3].endswith("| 1 | 0 |")
    assert table.splitlines()[-1].startswith("† some episodes did not end with the platoon across")
