"""GLOSA: the advisory speed by hand, and a seeded case where it crosses on green without the stop IDM makes."""

from __future__ import annotations

import pytest

from ars_dist.config import Config
from ars_workers.platoon.env import PlatoonEnv
from ars_workers.platoon.glosa import advisory_speed, time_to_green
from ars_workers.rollouts import run_rollout

DURATIONS = [30.0, 3.0] * 4  # W green, W yellow, E green, …: the ego's green is phase 0


def test_time_to_green() -> None:
    assert time_to_green(0, 12.0, DURATIONS, 0) == (0.0, 12.0)
    assert time_to_green(1, 2.0, DURATIONS, 0) == (2.0 + 30 + 3 + 30 + 3 + 30 + 3, 30.0)
    assert time_to_green(7, 1.5, DURATIONS, 0) == (1.5, 30.0)


def test_advisory_speed_cases() -> None:
    v_max, v_min = 13.88, 4.0
    # green for 20 s more, 200 m away: 14.4 s at V_max → V_max
    assert advisory_speed(200.0, 0, 20.0, DURATIONS, 0, v_max, v_min) == v_max
    # N yellow ending in 4 s, then S green 30 s and S yellow 3 s: W turns green in 37 s; 300 m away →
    # arrive as it turns green at 8.1 m/s
    assert advisory_speed(300.0, 5, 4.0, DURATIONS, 0, v_max, v_min) == pytest.approx(300.0 / 37.0)
    # red, green in 99 s, 100 m away: 1.01 m/s would do, but never below v_min
    assert advisory_speed(100.0, 1, 3.0, DURATIONS, 0, v_max, v_min) == v_min
    # green ends in 5 s, 480 m away: out of reach, aim at the next green start (5 + 102 s): 4.49 m/s
    assert advisory_speed(480.0, 0, 5.0, DURATIONS, 0, v_max, v_min) == pytest.approx(480.0 / 107.0)


def test_glosa_crosses_on_green_where_idm_stops_at_red() -> None:
    # An empty network (no queue to hide behind): seed 1 brings the ego to a red light under IDM.
    env = PlatoonEnv(Config().replace(**{"scenario.demand_veh_per_hour": 0}))
    try:
        idm = run_rollout(env, 1, lambda _o: 0.0, ego_mode="idm").info
        glosa = run_rollout(env, 1, lambda _o: 0.0, ego_mode="glosa").info
    finally:
        env.close()
    assert idm["vehicles"][0]["stops"] == 1
    assert glosa["vehicles"][0]["stops"] == 0 and glosa["vehicles"][0]["cross_signal"] == "G"
    assert glosa["stops_per_vehicle"] == 0.0
    assert glosa["energy_per_vehicle_wh"] < 0.85 * idm["energy_per_vehicle_wh"]
    assert glosa["delay_per_vehicle_s"] <= idm["delay_per_vehicle_s"] + 1.0
