"""Beyond the paper's one intersection: a generated 3-signal corridor and a user's network built with
netgenerate, on real SUMO (and real Ray for the training): the state switches to the next signal after
each crossing, delay over the route is the sum of the per-signal delays and agrees with SUMO's own time
loss, energy is SUMO's battery device, a route that does not connect is refused naming its edges."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from ars_dist.config import Config, ConfigError, load
from ars_workers.platoon.env import EGO_ID, PlatoonEnv
from ars_workers.platoon.sumo_home import binary
from ars_workers.route import signal_plan
from ars_workers.route.network import RouteError, plan_route, read_network
from tests.helpers import CONFIGS, run_cli

CORRIDOR = {"corridor": {"signals": [{"spacing": 400, "offset": 0}, {"spacing": 300, "offset": 10},
                                     {"spacing": 300, "offset": 20}]}, "demand_veh_per_hour": 300}
GRID_ROUTE = ["left1A1", "A1B1", "B1C1", "C1D1", "D1E1", "E1right1"]


def _grid(folder: Path, programs: bool = True, kind: str = "static") -> Path:
    """A 5 × 3 grid with signals at B1, C1, D1 (netgenerate, as the README's example), their programs of `kind`."""
    net = folder / "grid.net.xml"
    subprocess.run([str(binary("netgenerate")), "--grid", "--grid.x-number", "5", "--grid.y-number", "3",
                    "--grid.length", "250", "--grid.attach-length", "150", "--default.lanenumber", "1",
                    "--default.speed", "13.89", "--tls.set", "B1,C1,D1", "--tls.default-type", kind,
                    "--no-turnarounds", "true", "--output-file", str(net)], check=True, capture_output=True)
    if not programs:
        text = net.read_text()
        start, end = text.index("<tlLogic"), text.rindex("</tlLogic>") + len("</tlLogic>")
        net.write_text(text[:start] + text[end:])
    return net


def test_link_schedule_merges_phases_and_gives_the_next_green() -> None:
    phases = [(30.0, "Gr"), (3.0, "yr"), (30.0, "rG"), (3.0, "ry")]
    # link 0 in the cross street's green, 10 s left of it: red for 10 + 3 s, then green for 30 s
    schedule = signal_plan.link_schedule(phases, 2, 10.0, 0, 100.0)
    assert schedule[:3] == [("r", 0.0, 13.0), ("g", 13.0, 43.0), ("y", 43.0, 46.0)]
    assert signal_plan.remaining_and_next_green(schedule) == (13.0, 13.0)
    # link 1 is green now: its state lasts 10 s, the next green is now
    assert signal_plan.remaining_and_next_green(signal_plan.link_schedule(phases, 2, 10.0, 1, 0.0)) == (10.0, 0.0)
    # link 0 in its yellow, 2 s left: red through the cross street's green and yellow (30 + 3 s), then green;
    # the red interval is whole even at horizon 0 (it once stopped after the first red phase: 32 s)
    yellow = signal_plan.link_schedule(phases, 1, 2.0, 0, 0.0)
    assert yellow == [("y", 0.0, 2.0), ("r", 2.0, 35.0)]
    assert signal_plan.remaining_and_next_green(yellow) == (2.0, 35.0)
    windows = signal_plan.green_windows(schedule)
    assert signal_plan.advisory_speed(130.0, windows, 13.0, 4.0) == 10.0  # arrive as the green starts (13 s)
    assert signal_plan.advisory_speed(300.0, windows, 13.0, 4.0) == 13.0  # 23 s at V_max: inside the green
    assert signal_plan.advisory_speed(600.0, windows, 13.0, 4.0) == pytest.approx(600.0 / 79.0)  # the next one


def test_corridor_episode_state_delay_and_energy(tmp_path: Path) -> None:
    config = Config().replace(**{f"scenario.{k}": v for k, v in CORRIDOR.items()})
    env = PlatoonEnv(config, cache_dir=tmp_path)
    try:
        assert [s.tls for s in env.track.plan.signals] == ["J1", "J2", "J3"]
        at = env.layout
        assert env.obs_dim == 2 + 2 * 3 + 4 + 3 + 1
        sim = env.simulation
        env.reset(200_000, ego_mode="idm")
        done, crossings, time_loss = False, [], 0.0
        while not done:
            before = env.track.across(EGO_ID)
            if env._current().vehicles[0].active:
                time_loss = sim.vehicle.getTimeLoss(EGO_ID)
            obs, _r, done, info = env.step(0.0)
            if env.track.across(EGO_ID) != before:
                crossings.append((env.track.across(EGO_ID), obs.copy()))
        # right after crossing signal j the state is about signal j + 1: its distance is a whole segment
        # (314.4 m with the junction) less what was driven past the line in that decision step
        (one, after_1), (two, after_2), (three, after_3) = crossings
        assert (one, two, three) == (1, 2, 3)
        for obs in (after_1, after_2):
            assert 314.4 - 14.0 < obs[at.ego_distance] < 314.4
            assert obs[at.signal_phase].sum() == 1.0 and obs[at.signal_remaining] > 0
        assert after_3[at.ego_distance] == 0.0 and after_3[at.signal_phase].tolist() == [0.0, 0.0, 1.0]
        assert info["ended_by"] == "crossed" and info["signals"] == ["J1", "J2", "J3"]
        for row in info["vehicles"]:
            assert len(row["signal_delays_s"]) == 3
            assert sum(row["signal_delays_s"]) == pytest.approx(row["delay_s"], abs=1e-9)
            assert row["energy_wh"] == pytest.approx(row["battery_wh"], rel=1e-6, abs=1e-9)
        ego = info["vehicles"][0]
        assert ego["signal_delays_s"][1] > 20  # this seed's IDM ego waits at J2's red
        # SUMO's own time loss, read one decision before the crossing: the same delay within 0.5 s (the
        # insertion's first car length and the last decision's steps)
        assert abs(ego["delay_s"] - time_loss) < 0.5
    finally:
        env.close()


def test_route_plan_of_a_netgenerate_network(tmp_path: Path) -> None:
    net = read_network(_grid(tmp_path))
    plan = plan_route(net, GRID_ROUTE)
    assert [s.tls for s in plan.signals] == ["B1", "C1", "D1"]
    assert [s.edge_index for s in plan.signals] == [1, 2, 3]
    assert plan.signals[1].line_pos - plan.signals[0].line_pos == pytest.approx(250.0)  # one block, junction too
    assert plan.free_flow_time(plan.length, 13.89) == pytest.approx(plan.length / 13.89)
    with pytest.raises(RouteError, match=r"scenario.route: edge 'A1B1' does not connect to 'C1D1' in .*grid.net.xml "
                                         r"\(it leads to 'B1B0', 'B1C1', 'B1B2'\)"):
        plan_route(net, ["left1A1", "A1B1", "C1D1"])
    with pytest.raises(RouteError, match="scenario.route: edge 'nowhere' is not in "):
        plan_route(net, ["left1A1", "nowhere"])
    (tmp_path / "bare").mkdir()
    bare = read_network(_grid(tmp_path / "bare", programs=False))
    with pytest.raises(RouteError, match=r"signal 'B1' on the route \(edge 'A1B1' → 'B1C1'\) has no program in "):
        plan_route(bare, GRID_ROUTE)


def test_actuated_prediction_is_exact_without_traffic_and_in_its_band_with_it(tmp_path: Path) -> None:
    """SUMO's actuated programs: with no car at the detectors every phase ends at its minDur, as predicted, to
    the step; with traffic the greens stretch, the prediction comes early, and the green lies inside the band."""
    from ars_workers.route.signal_prediction import measure

    net = _grid(tmp_path, kind="actuated")
    assert read_network(net).programs["B1"].kind == "actuated"
    plan_route(read_network(net), GRID_ROUTE)  # accepted on the route (it was refused by name)
    flows = tmp_path / "flows.rou.xml"
    flows.write_text('<routes><flow id="we" begin="0" end="9000" probability="0.15" from="left1A1" to="E1right1"/>'
                     '<flow id="sn" begin="0" end="9000" probability="0.08" from="bottom1B0" to="B2top1"/></routes>')
    quiet = measure(net, ["B1", "C1"], cycles=20)
    busy = measure(net, ["B1", "C1"], cycles=20, routes=flows, seed=3)
    for tls in ("B1", "C1"):
        assert quiet[tls]["adaptive"] and quiet[tls]["cycles"] >= 20 and quiet[tls]["samples"] > 500
        assert quiet[tls]["max_abs_error_s"] == pytest.approx(0.0, abs=1e-9)
        assert busy[tls]["within_band"] == 1.0
        assert busy[tls]["mean_error_s"] < -0.1  # the greens came later than their minDur
    (tmp_path / "delay_based").mkdir()
    delay = measure(_grid(tmp_path / "delay_based", kind="delay_based"), ["B1"], cycles=10, routes=flows)
    assert delay["B1"]["predicted_at"] == "min" and delay["B1"]["within_band"] == 1.0
    (tmp_path / "static").mkdir()
    fixed = measure(_grid(tmp_path / "static"), ["B1"], cycles=5, routes=flows)  # fixed-time: known ahead
    assert not fixed["B1"]["adaptive"] and fixed["B1"]["max_abs_error_s"] == pytest.approx(0.0, abs=1e-9)


def test_network_config_paths_and_keys(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    path = tmp_path / "sub" / "net.yaml"
    path.write_text(yaml.safe_dump({"scenario": {"network": "../grid.net.xml", "route": GRID_ROUTE}}))
    assert load(path).scenario.network == str(tmp_path / "grid.net.xml")  # against the config's folder
    with pytest.raises(ConfigError, match="scenario: network needs scenario.route"):
        Config().replace(**{"scenario.network": "x.net.xml"})
    with pytest.raises(ConfigError, match="scenario: route needs scenario.network"):
        Config().replace(**{"scenario.route": ["a"]})
    with pytest.raises(ConfigError, match="scenario: corridor and network exclude each other"):
        Config().replace(**{"scenario.network": "x.net.xml", "scenario.route": ["a"], **{
            f"scenario.{k}": v for k, v in CORRIDOR.items()}})


def test_a_user_network_trains_and_a_broken_route_is_refused(ray_local, tmp_path: Path) -> None:
    _grid(tmp_path)
    base = yaml.safe_load((CONFIGS / "network_example" / "grid.yaml").read_text())
    base["ars"].update(iterations=2, directions=2, top_directions=1)
    base["eval"] = {"every": 0, "episodes": 2, "seeds_from": 100000}
    base["logging"] = {"mcap": "none", "every": 1}
    good = tmp_path / "grid.yaml"
    good.write_text(yaml.safe_dump(base))
    from ars_dist.experiments.trainer import train
    from ars_dist.pool.worker_pool import WorkerPool
    from ars_dist.store.run_files import RunDir

    config = load(good)
    pool = WorkerPool(config, 2)
    try:
        state = train(config, pool, RunDir.create(tmp_path / "run", config))
    finally:
        pool.shutdown()
    assert state.iteration == 2 and state.theta.shape == (2 + 2 * 3 + 4 + 3 + 1,)
    assert np.any(state.theta != 0) and state.stats.count > 0
    rows = [json.loads(line) for line in (tmp_path / "run" / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows if "iteration" in r][-2:] == [1, 2]
    # a route that does not connect: exit 2, one line naming both edges, no run folder
    base["scenario"].pop("origin"), base["scenario"].pop("destination")
    base["scenario"]["route"] = ["left1A1", "A1B1", "C1D1"]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(base))
    out = run_cli("train", str(bad), "--out", str(tmp_path / "bad_run"))
    assert out.returncode == 2
    assert out.stderr.strip().splitlines()[-1] == (
        f"error: scenario.route: edge 'A1B1' does not connect to 'C1D1' in {tmp_path / 'grid.net.xml'} "
        "(it leads to 'B1B0', 'B1C1', 'B1B2')")
    assert not (tmp_path / "bad_run").exists()


def test_several_cavs_each_act_on_their_own_state(tmp_path: Path) -> None:
    from ars_workers.platoon.env import PlatoonEnv

    config = Config().replace(**{"scenario.platoon.pattern": "C H H C H H", "mdp.horizon": 150})
    env = PlatoonEnv(config, cache_dir=tmp_path)
    try:
        assert env.vehicle_ids == ["cav", "hdv1", "hdv2", "cav3", "hdv4", "hdv5"] and env.cav_ids == ["cav", "cav3"]
        assert env.obs_dim == 2 + 2 * 2 + 4 + 8  # each CAV sees itself and its own two human cars

        def crossed(actions: list[float]) -> list[bool]:
            obs, done = env.reset(200_000), False
            assert obs.shape == (2, env.obs_dim)
            while not done:
                obs, _r, done, info = env.step(np.array(actions))
                sim = env.simulation
                for row, vid in zip(obs, env.cav_ids, strict=True):  # row j is CAV j's own state
                    if env._vehicle(vid).active:
                        assert row[0] == pytest.approx(500.0 - sim.vehicle.getLanePosition(vid))
            return [row["crossed"] for row in info["vehicles"]]

        # the second CAV braking holds back only its own group; the lead braking holds back everyone
        assert crossed([3.0, -4.5]) == [True, True, True, False, False, False]
        assert crossed([-4.5, 3.0]) == [False] * 6
        assert crossed([3.0, 3.0]) == [True] * 6
    finally:
        env.close()


def test_the_paper_pattern_keeps_its_theta_and_two_cavs_train(ray_local, tmp_path: Path) -> None:
    from ars_dist.experiments.trainer import train
    from ars_dist.pool.worker_pool import WorkerPool
    from ars_dist.store.run_files import RunDir, theta_sha256

    paper = load(CONFIGS / "quickstart.yaml").replace(**{"ars.iterations": 3, "logging.mcap": "none",
                                                         "scenario.platoon.pattern": "C H H H"})
    two = paper.replace(**{"scenario.platoon.pattern": "C H C H", "ars.iterations": 2})
    pool = WorkerPool(paper, 2)
    try:
        state = train(paper, pool, RunDir.create(tmp_path / "paper", paper))
        # the quickstart's 3-iteration θ without a pattern (README "Determinism"; 1 and 2 workers)
        assert theta_sha256(state.theta) == "34698aa0e65e88e43b5cf77b18c475ecc93061ed3101370dd61a2e69a840e6f7"
        shared = train(two, pool, RunDir.create(tmp_path / "two", two))
        # the two-CAV platoon evaluated as a sweep does: the policy and the baselines driving every CAV
        from ars_dist.experiments import evaluation

        mean, std = shared.stats.mean_std()
        results = evaluation.evaluate(pool, ["ars", "idm", "glosa"], [200_000, 200_001],
                                      (shared.theta, mean, std), two)
    finally:
        pool.shutdown()
    for controller in ("ars", "idm", "glosa"):
        episodes = results[controller]["episodes"]
        assert [e["seed"] for e in episodes] == [200_000, 200_001]
        assert [len(e["vehicles"]) for e in episodes] == [4, 4]
    assert [e["ended_by"] for e in results["idm"]["episodes"] + results["glosa"]["episodes"]] == ["crossed"] * 4
    assert shared.theta.shape == (2 + 2 * 1 + 4 + 8,) and np.any(shared.theta != 0)
    # both CAVs' states feed the statistics: two rows per decision
    def decisions(run: str) -> int:
        rows = [json.loads(line) for line in (tmp_path / run / "metrics.jsonl").read_text().splitlines()]
        return sum(r["decision_steps"] for r in rows if "decision_steps" in r)

    assert state.stats.count == decisions("paper")  # one CAV: one state per decision
    assert shared.stats.count == 2 * decisions("two")


def _idm_episode(env: PlatoonEnv, seed: int) -> tuple[dict, int]:
    env.reset(seed, ego_mode="idm")
    present = env._sim.vehicle.getIDCount()  # the platoon's lead and the route file's cars on the road
    done, info = False, {}
    while not done:
        _obs, _reward, done, info = env.step(0.0)
    return info, present


def test_begin_runs_a_route_file_at_its_own_clock(tmp_path: Path) -> None:
    """A study's demand that starts at 7 a.m. (25 200 s) runs with scenario.begin = 25200: its cars depart, the
    platoon departs at begin + pre-load, and energy and delay are those of the same file shifted by hand to 0."""
    net = _grid(tmp_path)

    def routes(name: str, start: float) -> str:
        (tmp_path / name).write_text(
            f'<routes><route id="r" edges="{" ".join(GRID_ROUTE[:3])}"/>'
            '<route id="x" edges="bottom1B0 B0B1 B1B2 B2top1"/>'
            f'<flow id="f" begin="{start:g}" end="{start + 1200:g}" vehsPerHour="400" route="r" departLane="best"/>'
            f'<flow id="g" begin="{start:g}" end="{start + 1200:g}" vehsPerHour="300" route="x" departLane="best"/>'
            "</routes>")
        return str(tmp_path / name)

    base = Config().replace(**{"scenario.network": str(net), "scenario.route": GRID_ROUTE, "mdp.horizon": 300.0})
    late = base.replace(**{"scenario.route_files": [routes("late.rou.xml", 25200)], "scenario.begin": 25200.0})
    early = base.replace(**{"scenario.route_files": [routes("early.rou.xml", 0)]})
    from ars_workers.env_factory import preflight
    from ars_workers.env_protocol import EnvFactoryError

    with pytest.raises(EnvFactoryError, match=r"no vehicle or flow departs before 520 s.*set scenario.begin to the "
                                              r"file's clock \(e.g. 25200\)"):
        preflight(base.replace(**{"scenario.route_files": [str(tmp_path / "late.rou.xml")]}))
    preflight(late)  # the same file at its own clock passes
    runs = {}
    for name, config in (("late", late), ("early", early)):
        env = PlatoonEnv(config, cache_dir=tmp_path)
        try:
            runs[name] = _idm_episode(env, 200_000)
        finally:
            env.close()
    (late_info, late_present), (early_info, early_present) = runs["late"], runs["early"]
    assert late_present == early_present > 1  # the file's cars are on the road with the platoon
    assert late_info["preload_s"] == early_info["preload_s"]
    for a, b in zip(late_info["vehicles"], early_info["vehicles"], strict=True):
        assert a["scheduled_depart_s"] == pytest.approx(25200.0 + b["scheduled_depart_s"], abs=1e-6)
        assert b["scheduled_depart_s"] >= early_info["preload_s"]
        assert a["energy_wh"] == pytest.approx(b["energy_wh"], rel=1e-9)
        assert a["delay_s"] == pytest.approx(b["delay_s"], abs=1e-6)
    assert late_info["ended_by"] == early_info["ended_by"] == "crossed"
