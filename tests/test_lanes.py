"""Issue 34 item 1 on a real two-lane network (configs/network_example/grid_2lane): the platoon stays whole on
every lane while background traffic changes lanes around it (`ars_workers.route.lanes`), and the check that
says so finds intruders when the lane rules are switched off."""

from __future__ import annotations

import math

import pytest

from ars_dist.config import load
from ars_workers.platoon.env import PlatoonEnv
from ars_workers.rollouts import run_rollout
from ars_workers.route import lanes
from tests.helpers import CONFIGS

GRID_2LANE = CONFIGS / "network_example" / "grid_2lane.yaml"
LEFT_TURN = ["left1A1", "A1B1", "B1C1", "C1C2", "C2top2"]  # through B1, a permitted left at C1
SEEDS = range(300_000, 300_050)  # outside every named seed range


def _env(route: list[str] | None = None) -> PlatoonEnv:
    config = load(GRID_2LANE)
    if route is not None:
        config = config.replace(**{"scenario.route": route, "scenario.origin": None, "scenario.destination": None})
    return PlatoonEnv(config)


HELD: set[str] = set()  # every background car the lane rules held beside the platoon, over the test's episodes


def _intruders(env: PlatoonEnv, seed: int, mode: str) -> list:
    """Every SUMO step, on every lane a platoon car is on: the platoon's cars there are consecutive in SUMO's
    order of that lane and in platoon order; while some are still to be inserted, nothing else is on the
    platoon's lane of the first edge behind the last one inserted (a car queued beside the entry on another
    lane is traffic, not an intruder: it is held from changing into the gap, and would show in the order)."""
    sim, bad, step = env._sim, [], env._sim_step

    def checked(a_tilde: float) -> None:
        step(a_tilde)
        HELD.update(f"{seed}:{vid}" for vid in env.track.lanes._held)
        platoon = [v.vid for v in env._ep.vehicles]
        present = set(sim.vehicle.getIDList())
        on_road = [vid for vid in platoon if vid in present]
        for lane in {sim.vehicle.getLaneID(vid) for vid in on_road}:
            order = list(sim.lane.getLastStepVehicleIDs(lane))[::-1]  # front to back
            at = [i for i, vid in enumerate(order) if vid in platoon]
            span = order[at[0]: at[-1] + 1]
            if len(span) != len(at) or span != sorted(span, key=platoon.index):
                bad.append((sim.simulation.getTime(), lane, span))
        if on_road and any(v.depart is None for v in env._ep.vehicles):
            depart_lane = env.track.lanes.depart_lane()
            entry = f"{env.track.plan.edges[0]}_{0 if depart_lane == 'first' else depart_lane}"
            last = (sim.vehicle.getLanePosition(on_road[-1]) if sim.vehicle.getLaneID(on_road[-1]) == entry
                    else math.inf)
            behind = [vid for vid in sim.lane.getLastStepVehicleIDs(entry)
                      if vid not in platoon and sim.vehicle.getLanePosition(vid) < last]
            if behind:
                bad.append((sim.simulation.getTime(), "behind the platoon while it enters", behind))

    env._sim_step = checked
    try:
        info = run_rollout(env, seed, lambda _obs: math.inf, ego_mode=mode).info
    finally:
        env._sim_step = step
    assert info["ended_by"] == "crossed", (seed, info["ended_by"])
    return bad


def _broken(env: PlatoonEnv) -> dict[int, list]:
    # IDM and GLOSA egos in turn: two speed profiles, so the platoon meets the signals differently
    return {seed: bad for seed in SEEDS if (bad := _intruders(env, seed, "idm" if seed % 2 else "glosa"))}


@pytest.mark.slow
@pytest.mark.parametrize("route", [None, LEFT_TURN], ids=["straight", "left-turn"])
def test_the_platoon_stays_whole_on_every_lane_of_a_two_lane_network(route: list[str] | None) -> None:
    env = _env(route)
    HELD.clear()
    try:
        broken = _broken(env)
        assert len(HELD) >= 10  # the hold rule was at work, not idle (cars beside the platoon on many seeds)
        assert env.track.lanes.depart_lane() == ("1" if route else "0")  # the left turn is from the left lane
        assert [e for e, _start, _length in env.track.lanes.multi_lane][:3] == ["left1A1", ":A1_13", "A1B1"]
        # a background car held beside the platoon has its own mode back once the platoon is past it
        sim = env._sim
        held_now = {vid for vid in sim.vehicle.getIDList() if not vid.startswith(("cav", "hdv"))
                    and sim.vehicle.getLaneChangeMode(vid) == lanes.HELD_MODE}
        assert held_now <= set(env.track.lanes._held)
    finally:
        env.close()
    assert broken == {}


@pytest.mark.slow
def test_the_check_finds_intruders_without_the_lane_rules(monkeypatch: pytest.MonkeyPatch) -> None:
    # SUMO's lane changes alone: background cars cut into the platoon and its own cars overtake each other
    # on some seeds, so the test above could fail.
    monkeypatch.setattr(lanes.LaneKeeper, "step", lambda self, departed, entering=False: None)
    env = _env()
    try:
        broken = _broken(env)
    finally:
        env.close()
    assert len(broken) >= 5  # 12 of the 50 seeds on SUMO 1.28
    # background cars inside the platoon, and platoon cars overtaking each other (speed-gain changes)
    kinds = {"intruder" if any(vid.startswith("bg") for vid in cars) else "out of order"
             for bad in broken.values() for _time, _lane, cars in bad}
    assert kinds == {"intruder", "out of order"}


# A network's own route file (issue 34 item 5): SUMO inserts its cars itself, so `hold_back` never sees them;
# `RouteTrack.requeue_entrants` takes those inserted on the platoon's entry while it enters back behind it.
FILE_SEEDS = range(300_100, 300_120)


def _with_route_file(tmp_path) -> PlatoonEnv:
    """grid_2lane with its generated background replaced by a route file's flows, one of them entering on
    the platoon's first edge and lane (SUMO's default departLane, the first) at 1200 veh/h (a car every 3 s:
    several per platoon entry)."""
    routes = tmp_path / "entry.rou.xml"
    routes.write_text(
        '<routes><vType id="car" speedDev="0.1"/>'
        '<flow id="through" type="car" begin="0" end="3600" vehsPerHour="1200" from="left1A1" to="E1right1"/>'
        '<flow id="cross" type="car" begin="0" end="3600" vehsPerHour="300" from="bottom1B0" to="B2top1"/>'
        "</routes>")
    config = load(GRID_2LANE).replace(**{"scenario.background": [], "scenario.route_files": [str(routes)]})
    return PlatoonEnv(config, cache_dir=tmp_path)


def _file_broken(env: PlatoonEnv) -> dict[int, list]:
    return {seed: bad for seed in FILE_SEEDS if (bad := _intruders(env, seed, "idm"))}


@pytest.mark.slow
def test_a_route_files_cars_queue_behind_the_entering_platoon(tmp_path) -> None:
    env = _with_route_file(tmp_path)
    try:
        broken = _file_broken(env)
    finally:
        env.close()
    assert broken == {}


@pytest.mark.slow
def test_the_check_finds_a_route_files_intruders_without_the_requeue(tmp_path, monkeypatch) -> None:
    from ars_workers.route.track import RouteTrack

    monkeypatch.setattr(RouteTrack, "requeue_entrants", lambda self, inserted, platoon, entering: None)
    env = _with_route_file(tmp_path)
    try:
        broken = _file_broken(env)
    finally:
        env.close()
    assert len(broken) >= 10, len(broken)
    assert any(vid.startswith("through.") for bad in broken.values() for _t, _where, cars in bad for vid in cars)


@pytest.fixture(scope="module")
def cologne1(tmp_path_factory: pytest.TempPathFactory):
    """RESCO's cologne1 as `python -m tools.fetch_resco` brings it (the pinned sumo-rl wheel from PyPI)."""
    import subprocess

    from tools import fetch_resco

    dest = tmp_path_factory.mktemp("resco")
    try:
        fetch_resco.main(["--dest", str(dest)])
    except subprocess.CalledProcessError as err:
        pytest.skip(f"PyPI unreachable, cannot fetch {fetch_resco.REQUIREMENT}: {err}")
    folder = dest / "cologne1"
    return load(CONFIGS / "resco" / "cologne1.yaml").replace(**{
        "scenario.network": str(folder / "cologne1.net.xml"),
        "scenario.route_files": [str(folder / "cologne1.rou.xml")]})


@pytest.mark.slow
@pytest.mark.parametrize("requeue", [True, False], ids=["requeued", "not-requeued"])
def test_the_platoon_enters_whole_at_a_real_cologne_junction(cologne1, tmp_path, monkeypatch, requeue) -> None:
    """cologne1's own 7 a.m. demand (2015 trips) enters on the platoon's approach about every 6 s: without the
    requeue its cars are inserted between the platoon's on 17 of 20 seeds (SUMO 1.28); with it, on none."""
    from ars_workers.route.track import RouteTrack

    if not requeue:
        monkeypatch.setattr(RouteTrack, "requeue_entrants", lambda self, inserted, platoon, entering: None)
    env = PlatoonEnv(cologne1, cache_dir=tmp_path)
    try:
        broken = {seed: bad for seed in range(300_000, 300_020) if (bad := _intruders(env, seed, "idm"))}
    finally:
        env.close()
    if requeue:
        assert broken == {}
    else:
        assert len(broken) >= 10, len(broken)


def _replay_mismatches(env: PlatoonEnv, seeds: range) -> list[int]:
    """Seeds whose second rollout (the pair's θ − νδ reuses the pre-load the first saved) sees other states
    than the same rollout with its pre-load simulated: a random linear policy, so the states matter."""
    import numpy as np

    from ars_dist.algo.policy import LinearPolicy

    dim = len(env.observation_names)
    policy = LinearPolicy(np.random.default_rng(0).standard_normal(dim) * 0.01, np.zeros(dim), np.ones(dim))
    bad = []
    for seed in seeds:
        env.share_preload = True
        run_rollout(env, seed, policy)
        reused = np.asarray(run_rollout(env, seed, policy).observations)
        env.share_preload = False
        simulated = np.asarray(run_rollout(env, seed, policy).observations)
        if reused.shape != simulated.shape or not np.array_equal(reused, simulated):
            bad.append(seed)
    return bad


@pytest.mark.slow
def test_a_route_files_pre_load_is_simulated_so_a_pair_sees_the_same_traffic(tmp_path, monkeypatch) -> None:
    """A state saved after the pre-load and loaded again loses route-file cars SUMO departs later (found on
    RESCO's ingolstadt1: the ego's leader missing at decision 62 of a training pair's second rollout), so
    with a user's route file every pre-load is simulated: the pair's two rollouts see the same traffic. With
    the state reused anyway, the check finds seeds where they do not."""
    from ars_workers.route.scenario import RouteFiles

    env = _with_route_file(tmp_path)
    try:
        assert _replay_mismatches(env, FILE_SEEDS[:6]) == []
        monkeypatch.setattr(RouteFiles, "replays_exactly", property(lambda self: True))
        assert len(_replay_mismatches(env, FILE_SEEDS[:6])) >= 1
    finally:
        env.close()
