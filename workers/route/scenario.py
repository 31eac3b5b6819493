"""Build a route scenario (a generated corridor or the user's network) once per config, hash-keyed and
atomic like the paper's (`ars_workers.platoon.scenario`): the network, the signal programs, a routes
file with the vehicle types, the platoon's route and the background routes, and the route plan."""

from __future__ import annotations

import hashlib
import json
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from ars_dist.config import Mdp, Scenario, canonical_json, check_cut_delay
from ars_workers.platoon import scenario as paper
from ars_workers.route import corridor
from ars_workers.route.network import RoutePlan, plan_route, read_network, route_edges, shortest_route

BUILDER_VERSION = 1  # bump when the generated files change for the same config
PLATOON_ROUTE = "platoon"


@dataclass(frozen=True)
class Flow:
    route_id: str
    veh_per_hour: float
    entry: str  # its first edge (arrivals there while the platoon enters queue behind it)


@dataclass(frozen=True)
class RouteFiles:
    directory: Path
    net: Path
    routes: Path
    additional: tuple[Path, ...]
    user_routes: tuple[Path, ...]
    plan: RoutePlan
    flows: tuple[Flow, ...]

    def sumo_args(self) -> list[str]:
        args = ["-n", str(self.net), "-r", ",".join(str(p) for p in (self.routes, *self.user_routes))]
        return args + (["-a", ",".join(str(p) for p in self.additional)] if self.additional else [])

    @property
    def replays_exactly(self) -> bool:
        # SUMO reads a route file's cars itself; a state saved after the pre-load and loaded into a freshly
        # loaded simulation lost a car the file departs later (RESCO's ingolstadt1: the ego's leader gone at
        # decision 62 of a training rollout), so each pre-load with a route file is simulated
        return not self.user_routes


def _file_digest(path: str) -> str:
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError as err:
        raise paper.ScenarioError(f"cannot read {path}: {err.strerror}") from None


def scenario_hash(scenario: Scenario) -> str:
    files = [scenario.network or "", *scenario.additional_files, *scenario.route_files]
    payload = {"builder": BUILDER_VERSION, "sumo": paper.SUMO_VERSION,
               "scenario": scenario.model_dump(mode="json", exclude={"begin"}),  # begin: when a run starts on them
               "files": [_file_digest(f) for f in files if f]}  # an edited network is a new scenario
    return hashlib.sha256(canonical_json(payload).encode()).hexdigest()[:16]


def plan(scenario: Scenario, work: Path | None = None) -> tuple[Path, tuple[Path, ...], RoutePlan,
                                                               list[tuple[str, list[str], float]]]:
    """(net, additional files, route plan, background routes (label, edges, veh/h)); a corridor is
    generated into `work`. Raises RouteError naming what is wrong."""
    if scenario.corridor is not None:
        assert work is not None
        net, tls, edges, flows = corridor.generate(scenario, work)
        additional: tuple[Path, ...] = (tls,)
    else:
        assert scenario.network is not None
        net, additional = Path(scenario.network), tuple(Path(p) for p in scenario.additional_files)
        flows = [(f.origin, f.destination, f.veh_per_hour) for f in scenario.background]
    network = read_network(net, [str(p) for p in additional])
    if scenario.corridor is None:
        edges = route_edges(network, scenario.route, scenario.origin, scenario.destination)
    route_plan = plan_route(network, edges)
    background = [(f"{o}->{d}", shortest_route(network, o, d, f"scenario.background[{i}]"), rate)
                  for i, (o, d, rate) in enumerate(flows)]
    return net, additional, route_plan, background


def check(scenario: Scenario, mdp: Mdp | None = None) -> None:
    """The user network's checks, for the driver before anything starts (a corridor is generated, so
    its checks run in the worker): the route and programs (pure XML), then SUMO itself loading the
    network, the additional and the route files; with the MDP, a route file whose vehicles all depart
    after the longest episode (pre-load + horizon) and a cut accounting that would pay on this route."""
    for path in scenario.route_files:
        _file_digest(path)
    if scenario.network is None:
        return
    _net, _additional, route_plan, _background = plan(scenario)
    sumo_loads(scenario)
    if mdp is not None:
        _departs_within(scenario, scenario.begin + scenario.preload[1] + mdp.horizon)
        try:
            check_cut_delay(mdp, scenario, route_plan.free_flow_time(route_plan.length, scenario.speed_limit))
        except ValueError as err:
            raise paper.ScenarioError(str(err)) from None


def sumo_loads(scenario: Scenario) -> None:
    """SUMO's binary loads the user's files as a worker would (every route read at once, 1 s simulated):
    SUMO's own first error, naming the file, as one ScenarioError."""
    import subprocess
    import tempfile

    from ars_workers.platoon.sumo_home import binary

    with tempfile.TemporaryDirectory(prefix="ars-preflight-") as tmp:
        _generate(scenario, Path(tmp))
        routes = ",".join([str(Path(tmp) / "routes.rou.xml"), *scenario.route_files])
        cmd = [str(binary("sumo")), "-n", str(scenario.network), "-r", routes, "--begin", "0", "--end", "1",
               "--route-steps", "0", "--no-step-log", "true", "--no-warnings", "true"]
        if scenario.additional_files:
            cmd += ["-a", ",".join(scenario.additional_files)]
        env = dict(os.environ, SUMO_HOME=str(binary("sumo").parents[1]))
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env, timeout=300)
    if proc.returncode != 0:
        said = paper.first_error(proc.stderr + proc.stdout) or f"exit code {proc.returncode}"
        names = [Path(p).name for p in (scenario.network, *scenario.additional_files, *scenario.route_files) if p]
        raise paper.ScenarioError(f"SUMO {paper.SUMO_VERSION} cannot load the scenario's files ({', '.join(names)}): "
                                  f"{said}")


def _departs_within(scenario: Scenario, until_s: float) -> None:
    """Refuses route files with vehicles or flows none of which departs before `until_s` (a study's file
    at its own clock, e.g. from 25 200 s): every episode would end with no background at all."""
    first: float | None = None
    found = False
    for path in scenario.route_files:
        for _event, element in ET.iterparse(path):
            if element.tag in ("vehicle", "trip", "flow", "person"):
                found = True
                text = element.get("depart" if element.tag != "flow" else "begin", "0")
                try:
                    depart = float(text)
                except ValueError:  # "triggered", "containerTriggered", "now": not a clock time
                    continue
                first = depart if first is None else min(first, depart)
            element.clear()
    if found and (first is None or first >= until_s):
        hint = f"set scenario.begin to the file's clock (e.g. {first:g})" if first is not None else "give departures"
        raise paper.ScenarioError(
            f"scenario.route_files: no vehicle or flow departs before {until_s:g} s, the end of the longest "
            f"episode (scenario.begin + pre-load + mdp.horizon; the first departs at "
            f"{first if first is not None else 'no time'} s); {hint}")


def build(scenario: Scenario, cache_dir: Path | None = None) -> RouteFiles:
    cache_dir = Path(cache_dir) if cache_dir is not None else paper.default_cache_dir()
    final = cache_dir / f"route-{scenario_hash(scenario)}"
    paper.cached_build(final, lambda out: _generate(scenario, out))
    meta = json.loads((final / "meta.json").read_text())
    local = final / "net.net.xml"
    return RouteFiles(
        directory=final, net=local if local.exists() else Path(meta["net"]), routes=final / "routes.rou.xml",
        additional=tuple(final / p if not Path(p).is_absolute() else Path(p) for p in meta["additional"]),
        user_routes=tuple(Path(p) for p in scenario.route_files), plan=RoutePlan.from_dict(meta["plan"]),
        flows=tuple(Flow(**f) for f in meta["flows"]))


def _generate(scenario: Scenario, out: Path) -> None:
    net, additional, route_plan, background = plan(scenario, out)
    root = ET.Element("routes")
    root.append(paper._vtype(scenario, "bg", "0.6,0.6,0.6", controlled=False))
    root.append(paper._vtype(scenario, "hdv", "0,0.4,1", controlled=False))
    root.append(paper._vtype(scenario, "cav", "1,0,0", controlled=True))
    root.append(paper._vtype(scenario, "cav_idm", "1,0.5,0", controlled=False))
    ET.SubElement(root, "route", id=PLATOON_ROUTE, edges=" ".join(route_plan.edges))
    flows = []
    for k, (_label, edges, rate) in enumerate(background):
        route_id = f"bgr{k}"
        ET.SubElement(root, "route", id=route_id, edges=" ".join(edges))
        flows.append({"route_id": route_id, "veh_per_hour": rate, "entry": edges[0]})
    paper._write_xml(root, out / "routes.rou.xml")
    meta = {
        "net": str(net), "additional": [p.name if p.parent == out else str(p) for p in additional],
        "plan": route_plan.to_dict(), "flows": flows, "scenario": scenario.model_dump(mode="json", exclude={"begin"}),
    }
    (out / "meta.json").write_text(json.dumps(meta, indent=2))
