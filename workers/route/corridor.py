"""Generate a corridor (`scenario.corridor`): a straight one-lane main road through k signalized 4-arm
junctions, each with its own fixed-time two-phase program and offset, written as SUMO files with the
wheel's netconvert. The result is a network like a user's, so the rest of the route code is shared."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

from ars_dist.config import Scenario
from ars_workers.platoon.scenario import PROGRAM_ID, ScenarioError, _fmt, _write_xml, first_error
from ars_workers.platoon.sumo_home import binary


def junction(j: int) -> str:
    return f"J{j}"


def main_edge(j: int) -> str:
    """Main-road edge j: from the start (j = 0) or junction j to junction j + 1 (or the end)."""
    return f"main{j}"


def generate(scenario: Scenario, out: Path) -> tuple[Path, Path, list[str], list[tuple[str, str, float]]]:
    """(net, tls file, the platoon's route, background flows (origin, destination, veh/h))."""
    corridor = scenario.corridor
    assert corridor is not None
    k = len(corridor.signals)
    xs, x = [], 0.0
    for sig in corridor.signals:
        x += sig.spacing
        xs.append(x)
    nodes = ET.Element("nodes")
    ET.SubElement(nodes, "node", id="start", x="0", y="0", type="priority")
    ET.SubElement(nodes, "node", id="end", x=_fmt(xs[-1] + corridor.exit_length), y="0", type="priority")
    edges = ET.Element("edges")
    speed = _fmt(scenario.speed_limit)
    chain = ["start"] + [junction(j) for j in range(1, k + 1)] + ["end"]
    for j, xj in enumerate(xs, start=1):
        ET.SubElement(nodes, "node", id=junction(j), x=_fmt(xj), y="0", type="traffic_light")
        for arm, y in (("n", corridor.cross_length), ("s", -corridor.cross_length)):
            ET.SubElement(nodes, "node", id=f"{arm}{j}", x=_fmt(xj), y=_fmt(y), type="priority")
            ET.SubElement(edges, "edge", id=f"{arm}{j}_in", attrib={"from": f"{arm}{j}", "to": junction(j)},
                          numLanes="1", speed=speed)
            ET.SubElement(edges, "edge", id=f"{arm}{j}_out", attrib={"from": junction(j), "to": f"{arm}{j}"},
                          numLanes="1", speed=speed)
    for j, (a, b) in enumerate(zip(chain, chain[1:], strict=False)):
        # `length` pins each main segment at its configured length whatever the junction footprints
        seg = corridor.signals[j].spacing if j < k else corridor.exit_length
        ET.SubElement(edges, "edge", id=main_edge(j), attrib={"from": a, "to": b}, numLanes="1", speed=speed,
                      length=_fmt(seg))
    _write_xml(nodes, out / "nodes.nod.xml")
    _write_xml(edges, out / "edges.edg.xml")
    net = out / "net.net.xml"
    cmd = [str(binary("netconvert")), "--node-files", str(out / "nodes.nod.xml"), "--edge-files",
           str(out / "edges.edg.xml"), "--no-turnarounds", "true", "--tls.default-type", "static",
           "--output-file", str(net), "--no-warnings", "true"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise ScenarioError(f"netconvert failed on {out / 'edges.edg.xml'}: "
                            f"{first_error(proc.stderr + proc.stdout) or 'exit code ' + str(proc.returncode)}")
    tls = out / "tls.add.xml"
    _write_programs(scenario, net, tls)
    route = [main_edge(j) for j in range(k + 1)]
    flows = [(main_edge(0), main_edge(k), scenario.demand_veh_per_hour)]
    for j in range(1, k + 1):
        if corridor.cross_demand_veh_per_hour > 0:
            flows += [(f"n{j}_in", f"s{j}_out", corridor.cross_demand_veh_per_hour),
                      (f"s{j}_in", f"n{j}_out", corridor.cross_demand_veh_per_hour)]
    return net, tls, route, [f for f in flows if f[2] > 0]


def _write_programs(scenario: Scenario, net: Path, path: Path) -> None:
    """Per junction: main road green, yellow, cross street green, yellow; `offset` shifts its cycle."""
    corridor = scenario.corridor
    assert corridor is not None
    links: dict[str, dict[int, str]] = {}
    for conn in ET.parse(net).getroot().iter("connection"):
        if conn.get("tl"):
            links.setdefault(conn.get("tl", ""), {})[int(conn.get("linkIndex", "-1"))] = conn.get("from", "")
    root = ET.Element("additional")
    for j, sig in enumerate(corridor.signals, start=1):
        own = links.get(junction(j), {})
        n = len(own)
        main = {i for i, src in own.items() if src.startswith("main")}
        logic = ET.SubElement(root, "tlLogic", id=junction(j), type="static", programID=PROGRAM_ID,
                              offset=_fmt(sig.offset))
        cross_green = sig.cross_green if sig.cross_green is not None else sig.green
        for group, green, label in ((main, sig.green, "main"), (set(own) - main, cross_green, "cross")):
            for char, duration, what in (("G", green, "green"), ("y", sig.yellow, "yellow")):
                state = "".join(char if i in group else "r" for i in range(n))
                ET.SubElement(logic, "phase", duration=_fmt(duration), state=state, name=f"{label} {what}")
    _write_xml(root, path)
