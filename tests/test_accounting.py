"""Issue 11 on the real scenario: platoon integrity, delay from the scheduled departure, the energy
window and insertion speed, a distributed reward that still values time, the IDM row as the ARS ego's
null action, the residual policy on GLOSA."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ars_dist.algo.policy import LinearPolicy
from ars_dist.config import Config, ConfigError
from ars_workers.platoon import demand
from ars_workers.platoon.env import PlatoonEnv
from ars_workers.rollouts import run_rollout

FREE_FLOW = 500.0 / 13.88
# A lone platoon on an empty network whose W green outlasts its trip: free driving to the line.
EMPTY_GREEN = {"scenario.demand_veh_per_hour": 0, "scenario.preload": [0, 0], "scenario.signal.green": 80}


@pytest.fixture
def make_env():
    envs: list[PlatoonEnv] = []

    def make(config: Config | None = None, **overrides) -> PlatoonEnv:
        env = PlatoonEnv((config or Config()).replace(**overrides) if overrides else (config or Config()))
        envs.append(env)
        return env

    yield make
    for env in envs:
        env.close()


def _episode(env: PlatoonEnv, seed: int, act=lambda _obs: math.inf, mode: str = "policy") -> tuple[float, dict]:
    rollout = run_rollout(env, seed, act, ego_mode=mode)
    return rollout.total_return, rollout.info


def _lane_order_violations(env: PlatoonEnv, seed: int) -> list:
    """Every SUMO step: the platoon's cars are consecutive in SUMO's own order of the approach lane,
    and while some are still to be inserted nothing else is behind the last one inserted."""
    sim, lane, bad = env._sim, env.files.approach_edge + "_0", []
    step = env._sim_step

    def checked(a_tilde: float) -> None:
        step(a_tilde)
        platoon = [v.vid for v in env._ep.vehicles]
        order = list(sim.lane.getLastStepVehicleIDs(lane))  # back to front
        assert [sim.vehicle.getLanePosition(v) for v in order] == sorted(sim.vehicle.getLanePosition(v) for v in order)
        at = [i for i, vid in enumerate(order) if vid in platoon]
        if at and any(vid not in platoon for vid in order[at[0]: at[-1] + 1]):
            bad.append((sim.simulation.getTime(), order[at[0]: at[-1] + 1]))
        if at and at[0] != 0 and any(v.depart is None for v in env._ep.vehicles):
            bad.append((sim.simulation.getTime(), "queued behind", order[: at[0]]))

    env._sim_step = checked
    try:
        _episode(env, seed, mode="idm")
    finally:
        env._sim_step = step
    return bad


def test_hold_back_keeps_every_arrival_and_only_moves_the_window() -> None:
    sc = Config().scenario
    arrivals = demand.background(demand.episode_rngs(7)[1], sc, until=3600.0)
    held = demand.hold_back(arrivals, "W", 1000.0, 1008.0, 0.1)
    assert sorted(a.vid for a in held) == sorted(a.vid for a in arrivals)
    assert [a.depart for a in held] == sorted(a.depart for a in held)
    before = {a.vid: a for a in arrivals}
    moved = [a for a in held if a.depart != before[a.vid].depart]
    assert moved, "seed 7 has W arrivals inside [1000, 1008]"
    for i, a in enumerate(sorted(moved, key=lambda a: before[a.vid].depart)):
        assert a.route.startswith("r_W_") and 1000.0 <= before[a.vid].depart <= 1008.0
        assert a.depart == pytest.approx(1008.0 + 0.1 * i)
    assert not [a for a in held if a.route.startswith("r_W_") and 1000.0 <= a.depart < 1008.0]


@pytest.mark.slow
@pytest.mark.parametrize("hdvs", [1, 3, 7])
def test_platoon_stays_whole_on_the_approach(make_env, hdvs: int) -> None:
    # 100 seeds outside every named range (the check itself is shown to fail without hold_back below).
    env = make_env(**{"scenario.platoon.hdvs": hdvs})
    broken = {seed: bad for seed in range(300_000, 300_100) if (bad := _lane_order_violations(env, seed))}
    assert broken == {}


def test_the_integrity_check_catches_a_broken_platoon(make_env, monkeypatch: pytest.MonkeyPatch) -> None:
    # The same check with the hold-back rule switched off must find background cars inside the platoon,
    # or the test above could not fail.
    monkeypatch.setattr(demand, "hold_back", lambda arrivals, *_args: arrivals)
    env = make_env()
    assert sum(bool(_lane_order_violations(env, seed)) for seed in range(300_000, 300_020)) >= 5


def test_insertion_wait_counts_as_delay(make_env) -> None:
    # 1+1 on an empty network: the ego stands at the entrance for 4 s, so the HDV due at t0 + 2 s
    # cannot be inserted before the ego has moved off.
    env = make_env(**EMPTY_GREEN, **{"scenario.platoon.hdvs": 1})
    steps = iter(range(10_000))
    _, info = _episode(env, 1, lambda _obs: -4.5 if next(steps) < 4 else math.inf)
    ego, hdv = info["vehicles"]
    assert ego["depart_s"] == ego["scheduled_depart_s"] == 0.0  # inserted on time
    assert hdv["scheduled_depart_s"] == 2.0
    wait = hdv["depart_s"] - hdv["scheduled_depart_s"]
    assert wait >= 2.0
    assert hdv["delay_s"] == pytest.approx(hdv["cross_s"] - hdv["depart_s"] - FREE_FLOW + wait, abs=1e-9)


def test_insertion_speed_and_energy_window_move_energy_and_delay_as_physics_says(make_env) -> None:
    def platoon(**overrides) -> tuple[float, float]:
        env = make_env(**EMPTY_GREEN, **overrides)
        _, info = _episode(env, 1)
        env.close()
        assert info["ended_by"] == "crossed" and all(v["cross_signal"] == "G" for v in info["vehicles"])
        for v in info["vehicles"]:
            assert v["energy_wh"] == pytest.approx(v["battery_wh"], rel=1e-6)  # SUMO's battery at the window's end
        return info["energy_per_vehicle_wh"], info["delay_per_vehicle_s"]

    standing = platoon(**{"scenario.platoon.depart_speed": 0})
    flying = platoon(**{"scenario.platoon.depart_speed": "max"})
    # From standstill each car pays its kinetic energy (½·1040 kg·13.88² ≈ 27.8 Wh before losses) and
    # loses time accelerating: v/(2a) ≈ 2.3 s at the IDM's 3 m/s².
    assert standing[0] - flying[0] > 20.0
    assert 1.5 < standing[1] - flying[1] < 6.0
    longer = platoon(**{"mdp.energy_after_line": 100})
    assert longer[0] > standing[0] + 1.0  # 100 m more of cruising at V_max costs energy …
    assert longer[1] == pytest.approx(standing[1], abs=1e-9)  # … and no delay (still at the stop line)


@pytest.mark.parametrize("seed", [200_001, 200_002])
def test_distributed_reward_sums_to_the_episodic_return_and_values_time(make_env, seed: int) -> None:
    theta = np.zeros(20)
    theta[1], theta[12:] = -1.0, 5.0  # ã = 5 − v (the phase one-hot sums to 1): cruises at 5 m/s
    slow = LinearPolicy(theta, np.zeros(20), np.ones(20))
    returns = {}
    for reward in ("episodic", "distributed", "distributed_distance"):
        env = make_env(**{"mdp.reward": reward})
        returns[reward] = [_episode(env, seed, act) for act in (lambda _o: math.inf, slow)]
        env.close()
    for (er, info), (dr, _), (dd, _) in zip(returns["episodic"], returns["distributed"],
                                           returns["distributed_distance"], strict=True):
        assert info["ended_by"] == "crossed"
        energy = sum(v["energy_wh"] for v in info["vehicles"])
        assert dr == pytest.approx(er, rel=1e-9)  # DR redistributes ER over the steps
        # the literal reading telescopes to −ω1·E + ω2·L/V_max per car, whatever the delay
        assert dd == pytest.approx(-6.0 * energy + 4 * FREE_FLOW, rel=1e-9)
    (fast_dr, fast), (slow_dr, late) = returns["distributed"]
    assert late["delay_per_vehicle_s"] > fast["delay_per_vehicle_s"] + 5.0  # they cross at different times
    for dr, info in ((fast_dr, fast), (slow_dr, late)):  # and DR is not −ω1·E: it charges that delay
        energy = sum(v["energy_wh"] for v in info["vehicles"])
        assert dr == pytest.approx(-6.0 * energy - 4 * info["delay_per_vehicle_s"], rel=1e-9)
        assert abs(dr - (-6.0 * energy)) > 4 * 5.0


def test_distributed_reward_equals_the_episodic_return_when_the_episode_is_cut(make_env) -> None:
    # Full braking from standstill: nobody moves, the horizon cuts the episode with every car short.
    returns = {}
    for reward in ("episodic", "distributed"):
        env = make_env(**{"mdp.reward": reward, "mdp.horizon": 60})
        returns[reward] = _episode(env, 200_003, lambda _o: -4.5)
        env.close()
    (er, info), (dr, _) = returns["episodic"], returns["distributed"]
    assert info["ended_by"] == "horizon" and not any(v["crossed"] for v in info["vehicles"])
    assert dr == pytest.approx(er, rel=1e-9)


def test_idm_row_is_the_null_action_of_the_ars_ego(make_env) -> None:
    env = make_env()
    for seed in (200_003, 200_004, 200_005):
        _, idm = _episode(env, seed, mode="idm")
        _, null = _episode(env, seed, lambda _o: math.inf)
        assert idm["vehicles"] == null["vehicles"] and idm["delay_per_vehicle_s"] == null["delay_per_vehicle_s"]


def test_sumo_idm_ego_is_close_to_the_null_action(make_env) -> None:
    # SUMO's own IDM ego (its junction logic, its integration) against eq. 1–2 + our stop-line rule;
    # over 25 validation seeds: energy +0.19 %, delay −1.09 s per vehicle. Tolerances: 2 %, 2.5 s.
    env = make_env()
    ours, sumo = [], []
    for seed in range(100_000, 100_006):
        ours.append(_episode(env, seed, mode="idm")[1])
        sumo.append(_episode(env, seed, mode="sumo_idm")[1])
    mean = lambda infos, key: float(np.mean([i[key] for i in infos]))  # noqa: E731
    assert mean(ours, "energy_per_vehicle_wh") == pytest.approx(mean(sumo, "energy_per_vehicle_wh"), rel=0.02)
    assert mean(ours, "delay_per_vehicle_s") == pytest.approx(mean(sumo, "delay_per_vehicle_s"), abs=2.5)


def test_residual_policy_at_zero_is_glosa(make_env) -> None:
    env = make_env(**{"mdp.base_controller": "glosa"})
    zero = LinearPolicy(np.zeros(20), np.zeros(20), np.ones(20))
    for seed in (200_006, 200_007):
        r_res, residual = _episode(env, seed, zero)
        r_glosa, glosa = _episode(env, seed, mode="glosa")
        assert residual["vehicles"] == glosa["vehicles"] and r_res == r_glosa
        _, idm = _episode(env, seed, mode="idm")
        assert glosa["energy_per_vehicle_wh"] < idm["energy_per_vehicle_wh"]  # so GLOSA really acted


def test_a_stop_is_counted_once_and_the_time_standing_step_by_step() -> None:
    from ars_workers.platoon.accounting import VehicleLedger

    veh = VehicleLedger(vid="h1", scheduled_depart=0.0)
    # inserted standing (0.2 s), moves off, creeps to a red (0.5 m/s is not moving again), stands 0.3 s, leaves
    for speed in (0.0, 0.0, 5.0, 8.0, 0.5, 0.05, 0.0, 0.0, 0.5, 0.05, 3.0):
        veh.count_stop(speed, 0.1)
    assert veh.stops == 1  # the creep below MOVING_SPEED does not make the second standstill a new stop
    assert veh.stopped_s == pytest.approx(0.6)  # 6 steps below STOP_SPEED: 2 at insertion, 3 at the red, 1 after


def _cut_delays_by_hand(info: dict, covered: dict[str, float], end: float) -> dict[str, float]:
    return {v["id"]: max(0.0, end - v["scheduled_depart_s"] - covered[v["id"]]) for v in info["vehicles"]}


@pytest.mark.parametrize("reward", ["episodic", "distributed"])
def test_a_cut_episode_never_pays_a_car_for_not_crossing(make_env, reward: str) -> None:
    # the paper's intersection with a 20 s horizon and no penalty: every car is cut short of the line
    short = {"mdp.horizon": 20, "mdp.incomplete_delay_penalty": 0, "mdp.reward": reward}
    with pytest.raises(ConfigError, match="cut_delay: paper would pay a car cut short of the line: mdp.horizon 20 s"):
        Config().replace(**short)  # the paper's eq. 15 at the cut: −19 s per car here, so refused
    env = make_env(**short, **{"mdp.cut_delay": "remaining"})
    total, info = _episode(env, 200_003)
    assert info["ended_by"] == "horizon" and not any(v["crossed"] for v in info["vehicles"])
    ep = env._current()
    covered = {v.vid: v.last_pos / env.vmax for v in ep.vehicles}  # free-flow time of the distance driven
    by_hand = _cut_delays_by_hand(info, covered, env._sim.simulation.getTime())
    for v in info["vehicles"]:
        # its time so far less the free-flow time of only what it covered: ≥ 0 (it was −19 s per car when the
        # whole approach's 36 s free-flow time was subtracted from 20 s of driving)
        assert v["delay_s"] == pytest.approx(by_hand[v["id"]], abs=1e-9) and v["delay_s"] >= 0.0
    energy = sum(v["energy_wh"] for v in info["vehicles"])
    assert total == pytest.approx(-6.0 * energy - 1.0 * sum(v["delay_s"] for v in info["vehicles"]), rel=1e-9)
    assert total <= -6.0 * energy  # never above crossing at free flow (delay 0) on the same energy


def test_a_long_corridor_cut_at_the_horizon_charges_delay_for_every_controller(tmp_path) -> None:

    far = {"scenario.corridor": {"signals": [{"spacing": 10000, "offset": 0}, {"spacing": 10000, "offset": 0}]},
           "mdp.horizon": 300}
    with pytest.raises(ConfigError, match="free-flow time 1440.9 s; use mdp.cut_delay: remaining"):
        Config().replace(**far)  # the whole route's free-flow time would pay every car for not crossing
    env = PlatoonEnv(Config().replace(**far, **{"mdp.cut_delay": "remaining"}), cache_dir=tmp_path)
    try:
        for mode in ("idm", "glosa"):
            total, info = _episode(env, 200_001, mode=mode)
            assert info["ended_by"] == "horizon"
            assert min(v["delay_s"] for v in info["vehicles"]) >= 300.0  # the 300 s penalty and a delay ≥ 0
            assert info["delay_per_vehicle_s"] > 0 and total < 0  # was −842.96 s and a return of +1434
    finally:
        env.close()


def test_meter_after_line_charges_the_reacceleration_in_delay_and_energy(make_env) -> None:
    """mdp.meter_after_line: energy and delay metered 100 m past the line. A car that crawls to the line (the
    policy cruises at 5 m/s) pays for getting back to V_max after it; at free flow it costs no delay. DR still
    sums to ER."""
    theta = np.zeros(20)
    theta[1], theta[12:] = -1.0, 5.0  # ã = 5 − v: cruises at 5 m/s to the line (then IDM drives it)
    slow = LinearPolicy(theta, np.zeros(20), np.ones(20))
    out = {}
    for meter in (0.0, 100.0):
        for reward in ("episodic", "distributed"):
            env = make_env(**EMPTY_GREEN, **{"mdp.reward": reward, "mdp.meter_after_line": meter})
            out[meter, reward] = [_episode(env, 200_001, act) for act in (lambda _o: math.inf, slow)]
            env.close()
    for meter in (0.0, 100.0):
        for (er, info), (dr, _) in zip(out[meter, "episodic"], out[meter, "distributed"], strict=True):
            assert info["ended_by"] == "crossed" and dr == pytest.approx(er, rel=1e-9)
    (fast0, slow0), (fast1, slow1) = ([i for _r, i in out[m, "episodic"]] for m in (0.0, 100.0))
    # near V_max past the line: little more delay (the last of the start's acceleration), more energy
    fast_extra = fast1["delay_per_vehicle_s"] - fast0["delay_per_vehicle_s"]
    assert 0.0 <= fast_extra < 0.5 and fast1["energy_per_vehicle_wh"] > fast0["energy_per_vehicle_wh"] + 1.0
    # from 5 m/s: the re-acceleration after the line is delay the plain window never sees
    assert slow1["delay_per_vehicle_s"] - slow0["delay_per_vehicle_s"] > fast_extra + 0.5
    assert slow1["energy_per_vehicle_wh"] > slow0["energy_per_vehicle_wh"] + 1.0
    with pytest.raises(ConfigError, match=r"^mdp: meter_after_line and energy_after_line exclude each other"):
        Config().replace(**{"mdp.meter_after_line": 50, "mdp.energy_after_line": 50})
