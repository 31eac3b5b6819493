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
    first edge behind the last one inserted (any lane)."""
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
            first = env.track.plan.edges[0]
            last = sim.vehicle.getLanePosition(on_road[-1])
            behind = [vid for k in range(sim.edge.getLaneNumber(first))
                      for vid in sim.lane.getLastStepVehicleIDs(f"{first}_{k}")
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
    monkeypatch.setattr(lanes.LaneKeeper, "step", lambda self, departed: None)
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
