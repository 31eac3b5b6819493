"""Combustion and mixed fleets on real SUMO: fuel and CO2 from SUMO's emission model, the energy term's
unit, and the tables that show them."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from ars_dist.config import Config
from ars_dist.experiments import evaluation
from ars_workers.platoon import scenario
from ars_workers.platoon.env import PlatoonEnv
from tests.helpers import CONFIGS, run_cli

COMBUSTION = {"scenario.vehicles.powertrain": "combustion"}
MIXED = {"scenario.vehicles.powertrain": {"cav": "electric", "hdv": "combustion", "background": "combustion"}}


def emission_logged_env(config: Config, emission_file: Path) -> PlatoonEnv:
    """The env with SUMO's own per-step emission output switched on for the platoon's cars."""
    env = PlatoonEnv(config)
    env.session.extra_args = ["--emission-output", str(emission_file), "--emission-output.precision", "12",
                              "--device.emissions.explicit", ",".join(env.vehicle_ids)]
    return env


def _episode(env: PlatoonEnv, seed: int, mode: str = "idm") -> tuple[float, dict]:
    env.reset(seed, ego_mode=mode)
    done, total = False, 0.0
    while not done:
        _obs, reward, done, info = env.step(math.inf)
        total += reward
    return total, info


def test_combustion_fuel_and_co2_equal_sumos_emission_output(tmp_path: Path) -> None:
    config = Config().replace(**COMBUSTION)
    emission_file = tmp_path / "emissions.xml"
    env = emission_logged_env(config, emission_file)
    env.share_preload = False
    try:
        _total, info = _episode(env, 7)
    finally:
        env.close()  # SUMO writes the output out on close
    steps: dict[str, list[tuple[float, float, float]]] = {}
    for step in ET.parse(emission_file).getroot():
        for veh in step:
            steps.setdefault(veh.get("id"), []).append(
                (float(step.get("time")), float(veh.get("fuel")), float(veh.get("CO2"))))
    dt = config.scenario.step_length
    assert [v["id"] for v in info["vehicles"]] == ["cav", "hdv1", "hdv2", "hdv3"]
    # the CAV is inserted on time, the human cars behind it a few tenths of a second late (measured)
    assert [round(v["depart_s"] - v["scheduled_depart_s"], 6) for v in info["vehicles"]] == [0.0, 0.2, 0.6, 1.0]
    for v in info["vehicles"]:
        # the trip the ledger meters: from the insertion step to the step that crossed the stop line
        trip = [s for s in steps[v["id"]] if v["depart_s"] - 1e-6 <= s[0] <= v["cross_s"] - dt + 1e-6]
        assert len(trip) > 300
        assert v["powertrain"] == "combustion" and v["battery_wh"] is None
        # plus, before its insertion, SUMO's idle rate for every second it waited upstream
        waited = v["depart_s"] - v["scheduled_depart_s"]
        assert v["queued_fuel_g"] == pytest.approx(IDLE_FUEL_G_PER_S * waited, rel=1e-9, abs=1e-12)
        queued_co2 = IDLE_CO2_G_PER_S * waited
        assert v["fuel_g"] - v["queued_fuel_g"] == pytest.approx(sum(s[1] for s in trip) * dt / 1000, rel=1e-6)
        assert v["co2_g"] - queued_co2 == pytest.approx(sum(s[2] for s in trip) * dt / 1000, rel=1e-6)
        # the energy term: the fuel's heating value (petrol 43.2 MJ/kg = 12 Wh/g)
        assert v["energy_wh"] == pytest.approx(v["fuel_g"] * 12.0, rel=1e-12)
        assert 30 < v["fuel_g"] < 80 and 2.9 < v["co2_g"] / v["fuel_g"] < 3.3  # petrol: ≈ 3.1 g CO2 per g
    assert info["fuel_per_vehicle_g"] == pytest.approx(sum(v["fuel_g"] for v in info["vehicles"]) / 4)


# SUMO 1.28's HBEFA4/PC_petrol_Euro-6ab at rest (emissionsMap at v = 0, a = 0), in g/s
IDLE_FUEL_G_PER_S, IDLE_CO2_G_PER_S = 0.4588, 1.415


def test_the_idle_rate_is_sumos_own_for_a_standing_car() -> None:
    config = Config().replace(**COMBUSTION)
    assert scenario.idle_emission(config.scenario, "hdv") == pytest.approx((IDLE_FUEL_G_PER_S, IDLE_CO2_G_PER_S),
                                                                           rel=1e-12)
    env = PlatoonEnv(config)
    sim, standing = env.simulation, []
    try:
        env.reset(7, ego_mode="idm")
        done = False
        while not done and len(standing) < 3:
            _obs, _reward, done, _info = env.step(math.inf)
            standing += [(sim.vehicle.getFuelConsumption(vid) / 1000, sim.vehicle.getCO2Emission(vid) / 1000)
                         for vid in sim.vehicle.getIDList()
                         if vid in env.vehicle_ids and sim.vehicle.getSpeed(vid) == 0.0
                         and sim.vehicle.getAcceleration(vid) == 0.0]
    finally:
        env.close()
    assert len(standing) >= 3  # the platoon queues at the red light of seed 7
    for fuel, co2 in standing:
        assert (fuel, co2) == pytest.approx((IDLE_FUEL_G_PER_S, IDLE_CO2_G_PER_S), rel=1e-9)


def test_petrol_cars_held_upstream_burn_their_idle_fuel_so_holding_them_back_does_not_pay() -> None:
    """The hole a mixed fleet's ARS found: an electric CAV that never leaves the entrance kept the petrol
    cars out of the network, where they burned nothing. Each now idles upstream from its scheduled departure."""
    env = PlatoonEnv(Config().replace(**MIXED))
    try:
        crossing, _ = _episode(env, 8)
        env.reset(8, ego_mode="policy")
        done = False
        while not done:
            _obs, held, done, info = env.step(-3.0)  # the lead brakes as hard as it may, every decision
    finally:
        env.close()
    assert info["ended_by"] == "horizon"
    cav, *hdvs = info["vehicles"]
    assert cav["queued_fuel_g"] == 0.0  # electric: nothing charged while waiting
    for h in hdvs:
        assert h["depart_s"] is None and not h["crossed"]
        waited = h["cross_s"] - h["scheduled_depart_s"]  # the whole episode since its scheduled departure
        assert waited > 590
        assert h["fuel_g"] == h["queued_fuel_g"] == pytest.approx(IDLE_FUEL_G_PER_S * waited, rel=1e-9)
        assert h["energy_wh"] == pytest.approx(12.0 * h["fuel_g"], rel=1e-12)
    # ER's return: ω1 × each petrol car's idle energy (598 s × 5.5 Wh/s ≈ 3.3 kWh, × 6 ≈ 19.7 k each) and
    # the delay terms — far below the return of crossing (measured: −62.6 k against −11.1 k)
    w = Config().mdp.weights
    assert held == pytest.approx(-sum(w.energy * v["energy_wh"] + w.delay * v["delay_s"] for v in info["vehicles"]))
    assert held < crossing - 45_000


def test_a_mixed_fleet_meters_each_car_by_its_powertrain_and_co2_can_be_the_energy_term() -> None:
    env = PlatoonEnv(Config().replace(**MIXED))
    try:
        ev_return, info = _episode(env, 8)
        cav, *hdvs = info["vehicles"]
        assert cav["powertrain"] == "electric" and cav["fuel_g"] == 0.0 and cav["co2_g"] == 0.0
        assert cav["energy_wh"] == pytest.approx(cav["battery_wh"], rel=1e-6)  # SUMO's battery device
        assert all(h["powertrain"] == "combustion" and h["battery_wh"] is None and h["fuel_g"] > 20 for h in hdvs)
    finally:
        env.close()
    w = Config().mdp.weights
    assert ev_return == pytest.approx(-sum(w.energy * v["energy_wh"] + w.delay * v["delay_s"]
                                           for v in info["vehicles"]))
    # the same trip with grams of CO2 as e_i (and a grid factor for the electric car): only ω1's unit changes
    config = Config().replace(**MIXED, **{"mdp.energy_unit": "co2_g", "scenario.vehicles.grid_co2_g_per_kwh": 400.0})
    env = PlatoonEnv(config)
    try:
        co2_return, again = _episode(env, 8)
    finally:
        env.close()
    assert [v["delay_s"] for v in again["vehicles"]] == [v["delay_s"] for v in info["vehicles"]]
    assert again["vehicles"][0]["co2_g"] == pytest.approx(0.4 * cav["energy_wh"], rel=1e-9)
    assert co2_return == pytest.approx(-sum(w.energy * v["co2_g"] + w.delay * v["delay_s"] for v in again["vehicles"]))
    assert co2_return != pytest.approx(ev_return)


def test_the_eval_table_shows_fuel_and_co2_only_for_a_fleet_that_emits() -> None:
    def result(fuel: float, co2: float) -> dict:
        ep = {"seed": 1, "energy_per_vehicle_wh": 500.0, "delay_per_vehicle_s": 30.0, "energy_total_wh": 2000.0,
              "stops_per_vehicle": 1.0, "return": -3030.0, "ended_by": "crossed", "fuel_per_vehicle_g": fuel,
              "co2_per_vehicle_g": co2}
        return {"idm": evaluation.summarise([ep])}

    assert "fuel per vehicle (g)" not in evaluation.markdown_table(result(0.0, 0.0))
    table = evaluation.markdown_table(result(41.5, 128.25)).splitlines()
    assert table[0].endswith("| fuel per vehicle (g) | CO2 per vehicle (g) |")
    assert table[2].endswith("| 41.50 | 128.25 |")


def test_an_unknown_emission_class_is_refused_before_any_worker_starts(tmp_path: Path) -> None:
    proc = run_cli("train", str(CONFIGS / "quickstart.yaml"), "--set", "scenario.vehicles.powertrain=combustion",
                   "--set", "scenario.vehicles.emission_class=HBEFA4/PC_nope", "--out", str(tmp_path / "run"))
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip() == ("error: scenario.vehicles.emission_class 'HBEFA4/PC_nope' is not one SUMO 1.28.0 "
                                   "knows: Error: emissionClass with name 'HBEFA4/PC_nope' doesn't exist.")
    assert not (tmp_path / "run").exists()
    proc = run_cli("train", str(CONFIGS / "quickstart.yaml"), "--set", "scenario.vehicles.powertrain=diesel",
                   "--out", str(tmp_path / "run"))
    assert proc.returncode == 2
    assert proc.stderr.strip() == ("error: scenario.vehicles.powertrain: must be 'electric', 'combustion' or a "
                                   "mapping of cav/hdv/background to them, got 'diesel'")
