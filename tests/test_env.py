"""PlatoonEnv on the real scenario and real libsumo: MDP, accounting, termination, signal."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ars_dist.config import Config, ConfigError
from ars_workers.platoon import scenario as scenario_mod
from ars_workers.platoon.env import PlatoonEnv
from ars_workers.platoon.observation import ObservationLayout, observation_names


@pytest.fixture
def make_env():
    envs: list[PlatoonEnv] = []

    def make(config: Config | None = None, **kwargs) -> PlatoonEnv:
        env = PlatoonEnv(config or Config(), **kwargs)
        envs.append(env)
        return env

    yield make
    for env in envs:
        env.close()


def episode(env: PlatoonEnv, seed: int, action: float = math.inf, ego_mode: str = "policy") -> tuple[list, dict]:
    obs = [env.reset(seed, ego_mode=ego_mode)]
    done = False
    while not done:
        o, _reward, done, info = env.step(action)
        obs.append(o)
    return obs, info


def test_same_seed_same_episode_bit_for_bit(make_env) -> None:
    env = make_env()
    obs_a, a = episode(env, 11)
    _, other = episode(env, 12)
    obs_b, b = episode(env, 11)
    assert a == b
    assert np.asarray(obs_a).tobytes() == np.asarray(obs_b).tobytes()
    assert other["vehicles"] != a["vehicles"]
    assert other["preload_s"] != a["preload_s"]


def test_energy_equals_battery_device(make_env) -> None:
    env = make_env()
    for seed, mode, action in ((3, "policy", math.inf), (4, "idm", 0.0), (5, "policy", -1.0)):
        _, info = episode(env, seed, action, mode)
        for v in info["vehicles"]:
            if v["crossed"]:
                assert v["energy_wh"] == pytest.approx(v["battery_wh"], rel=1e-6, abs=1e-9)


def test_energy_integration_converges_with_step_length(make_env) -> None:
    # A lone platoon on an empty network under a green wave: departs at t = 0, crosses in W's long green.
    base = Config().replace(**{
        "scenario.demand_veh_per_hour": 0, "scenario.preload": [0, 0], "scenario.signal.green": 80,
        "scenario.platoon.hdvs": 1,
    })
    energies = []
    for dt in (0.1, 0.05):
        env = make_env(base.replace(**{"scenario.step_length": dt}))
        _, info = episode(env, 1, math.inf)
        ego = info["vehicles"][0]
        assert ego["crossed"] and ego["cross_signal"] == "G"
        energies.append(ego["energy_wh"])
        env.close()
    assert energies[0] > 5.0
    assert abs(energies[1] - energies[0]) / energies[0] < 0.02


def test_unbounded_policy_is_kept_safe_by_a_idm(make_env) -> None:
    env = make_env(record_steps=True)
    for seed in (21, 22, 23):
        _, info = episode(env, seed, math.inf)
        records = info["records"]
        assert records, "the ego was never commanded"
        assert max(r["v_applied"] for r in records) <= 13.88 + 1e-9
        assert all(r["a_cmd"] <= r["a_idm"] + 1e-12 or r["a_cmd"] == -4.5 for r in records)
        assert info["vehicles"][0]["crossed"]
        assert info["vehicles"][0]["cross_signal"] in ("G", "g", "y")


def test_full_braking_policy_stops_and_hits_the_horizon_cap(make_env) -> None:
    config = Config().replace(**{"mdp.horizon": 60})
    env = make_env(config, record_steps=True)
    _, info = episode(env, 5, config.mdp.a_min)
    assert info["ended_by"] == "horizon"
    assert info["records"][-1]["v_applied"] == 0.0
    free_flow = 500.0 / 13.88
    end = info["preload_s"] + 60.0
    expected = 0.0
    for v in info["vehicles"]:
        assert not v["crossed"]
        assert v["delay_s"] == pytest.approx(end - v["scheduled_depart_s"] - free_flow + 300.0, abs=1e-9)
        expected -= 6.0 * v["energy_wh"] + v["delay_s"]
    assert info["return"] == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("hdvs", [1, 3, 7])
def test_episode_ends_when_the_last_hdv_crosses(make_env, hdvs: int) -> None:
    env = make_env(Config().replace(**{"scenario.platoon.hdvs": hdvs}))
    obs, info = episode(env, 31, math.inf)
    assert len(obs[0]) == len(observation_names(hdvs)) == 14 + 2 * hdvs
    assert info["ended_by"] == "crossed"
    rows = info["vehicles"]
    assert [r["id"] for r in rows] == ["cav"] + [f"hdv{i}" for i in range(1, hdvs + 1)]
    assert all(r["crossed"] for r in rows)
    last = max(r["cross_s"] for r in rows)
    assert rows[-1]["cross_s"] == last
    assert env._sim.simulation.getTime() == pytest.approx(last, abs=1e-9)
    for r in rows:
        assert r["cross_s"] > r["depart_s"] and r["energy_wh"] != 0.0
        assert r["delay_s"] == pytest.approx(r["cross_s"] - r["scheduled_depart_s"] - 500.0 / 13.88, abs=1e-9)


def test_signal_program_one_hot_and_remaining_time(make_env) -> None:
    env = make_env()
    env.reset(7)
    tls = env._sim.trafficlight
    assert tls.getProgram(scenario_mod.TLS_ID) == scenario_mod.PROGRAM_ID
    logic = [p for p in tls.getAllProgramLogics(scenario_mod.TLS_ID) if p.programID == scenario_mod.PROGRAM_ID][0]
    assert [p.duration for p in logic.phases] == [30.0, 3.0] * 4
    ego_links = env.files.ego_link_indices
    assert {logic.phases[0].state[i] for i in ego_links} == {"G"}
    assert {logic.phases[1].state[i] for i in ego_links} == {"y"}
    for p in logic.phases[2:]:
        assert {p.state[i] for i in ego_links} == {"r"}
    k = 2 + 2 * 3
    previous = None
    for _ in range(60):
        obs, _r, done, _info = env.step(0.0)
        one_hot = obs[k + 4:]
        assert one_hot.sum() == 1.0 and int(np.argmax(one_hot)) == tls.getPhase(scenario_mod.TLS_ID)
        rt = obs[k + 3]
        assert rt == pytest.approx(tls.getNextSwitch(scenario_mod.TLS_ID) - env._sim.simulation.getTime())
        if previous is not None and rt < previous[1]:
            assert rt == pytest.approx(previous[1] - 1.0, abs=1e-9)  # counts down by the decision interval
        previous = (obs, rt)
        if done:
            break


def test_shared_preload_replays_a_fresh_preload_bit_for_bit(make_env) -> None:
    from ars_dist.algo.policy import LinearPolicy
    from ars_workers.rollouts import run_rollout

    env = make_env()
    rng = np.random.default_rng(0)
    for seed in (100000, 100001, 100004):
        policy = LinearPolicy(rng.normal(size=20) * 0.3, np.zeros(20), np.ones(20))
        env.share_preload = False
        fresh = run_rollout(env, seed, policy)
        env.share_preload = True
        first = run_rollout(env, seed, policy)  # simulates the pre-load and saves it
        replayed = run_rollout(env, seed, policy)  # restores the saved state
        assert env.session.saved_preload is not None and env.session.saved_preload[0] == seed
        for other in (first, replayed):
            assert other.info == fresh.info
            assert other.observations.tobytes() == fresh.observations.tobytes()


def test_prewarmed_states_share_the_preload_not_the_episode(make_env) -> None:
    from ars_dist.algo.policy import LinearPolicy
    from ars_workers.rollouts import run_rollout

    env = make_env(Config().replace(**{"workers.prewarmed_states": 2}))
    policy = LinearPolicy(np.full(20, 0.05), np.zeros(20), np.ones(20))
    env.share_preload = False
    fresh = run_rollout(env, 1_000_002, policy)  # training seed, slot 0 simulated from scratch
    env.share_preload = True
    first = run_rollout(env, 1_000_004, policy)  # slot 0 again: simulated once, then saved
    cached = run_rollout(env, 1_000_002, policy)  # slot 0 restored from the saved state
    assert cached.info == fresh.info and cached.observations.tobytes() == fresh.observations.tobytes()
    assert first.info["preload_s"] == fresh.info["preload_s"]  # the same pre-load …
    assert first.info["vehicles"] != fresh.info["vehicles"]  # … but each seed's own later traffic
    other = run_rollout(env, 1_000_003, policy)  # slot 1
    assert other.info["preload_s"] != fresh.info["preload_s"]
    # Evaluation seeds never start from a warm (training) pre-load: each simulates its own.
    cold = make_env()
    for seed in (100_002, 200_004):
        assert run_rollout(env, seed, policy).info == run_rollout(cold, seed, policy).info


def test_the_layout_names_every_position() -> None:
    at = ObservationLayout(3)
    names = at.names()
    assert len(names) == at.dim == 20 == len(observation_names(3))
    assert names[at.ego_distance] == "ego_distance_to_stop_line" and names[at.ego_speed] == "ego_speed"
    assert names[at.hdv_position(1)] == "hdv1_lane_position" and names[at.hdv_speed(3)] == "hdv3_speed"
    assert [names[i] for i in (at.leader_gap, at.leader_speed_diff, at.leader_accel_diff, at.signal_remaining)] == [
        "leader_gap", "leader_speed_diff", "leader_accel_diff", "signal_remaining_time"]
    assert names[at.signal_phase] == [f"signal_phase_{p}" for p in range(8)]


def test_the_envs_satisfy_the_env_protocol() -> None:
    from ars_workers.env_factory import resolve
    from ars_workers.env_protocol import Env
    from ars_workers.examples.toy_env import ToyLinearEnv

    platoon = resolve("default")(Config())
    try:
        assert isinstance(platoon, Env) and isinstance(platoon, PlatoonEnv)
        assert isinstance(ToyLinearEnv(), Env) and isinstance(resolve("ars_workers.examples.toy_env:make")(None), Env)
        assert not isinstance(object(), Env)
        # a name from before the package layout (worker side installed as `workers`) is refused naming today's
        with pytest.raises(ConfigError, match=r"^workers\.env: 'workers\.toy_env:make' is the name from before the "
                           r"package layout: use 'ars_workers\.examples\.toy_env:make'$"):
            Config().replace(**{"workers.env": "workers.toy_env:make"})
    finally:
        platoon.close()


def test_an_episode_reloaded_by_another_env_is_refused(make_env) -> None:
    """Two envs in one process share libsumo's one simulation: stepping an episode after the other env's
    reset would run on the other's state, so it raises instead."""
    first, second = make_env(), make_env()
    first.reset(100000)
    second.reset(100001)
    with pytest.raises(RuntimeError, match="reloaded the libsumo simulation"):
        first.step(0.0)
    second.step(0.0)  # the env that holds the simulation goes on
    first.reset(100002)  # a new episode takes the simulation back
    first.step(0.0)
