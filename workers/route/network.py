"""Read a SUMO network (and its additional files) with the standard library, and turn the platoon's route
into a `RoutePlan`: its edges, where each signal's stop line lies along it, and the free-flow time.

Pure Python, no SUMO: the driver runs the same checks before anything starts, so a route that does not
connect or a signal without a program is a one-line error naming the edge or the signal (exit 2).
"""

from __future__ import annotations

import heapq
import xml.etree.ElementTree as ET
from bisect import bisect_right
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from ars_workers.platoon.scenario import ScenarioError
from ars_workers.route.signal_plan import SUPPORTED_KINDS

VEHICLE_CLASS = "passenger"  # every car of the scenario is a passenger car


class RouteError(ScenarioError):
    """The network, the route or a signal on it is unusable; the message names the key, edge or signal."""


@dataclass(frozen=True)
class Connection:
    to: str
    from_lane: int
    via: str  # the internal lane crossing the junction ("" if none)
    tls: str  # the signal controlling it ("" if unsignalled)
    link_index: int


@dataclass(frozen=True)
class Program:
    tls: str
    program_id: str
    kind: str  # SUMO's tlLogic type: static (fixed-time), actuated, delay_based, …
    source: str  # the file it came from


@dataclass
class Network:
    """The parts of a .net.xml the route needs: normal edges, internal lane lengths, connections, programs."""

    path: Path
    edges: dict[str, tuple[float, float, bool]]  # id → (length, speed limit, passenger cars allowed)
    lane_lengths: dict[str, float]  # every lane id (internal ones too) → length
    connections: dict[str, list[Connection]]  # from edge (or internal edge) → its connections
    programs: dict[str, Program]  # the program SUMO will run per signal: the last one loaded

    def successors(self, edge: str) -> list[str]:
        seen: list[str] = []
        for c in self.connections.get(edge, []):
            if c.to in self.edges and c.to not in seen:
                seen.append(c.to)
        return seen


def _parse(path: Path, what: str) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except OSError as err:
        raise RouteError(f"{what}: cannot read {path}: {err.strerror or err}") from None
    except ET.ParseError as err:
        raise RouteError(f"{what}: {path} is not valid XML ({err})") from None


def _allows_cars(lane: ET.Element) -> bool:
    allow, disallow = lane.get("allow"), lane.get("disallow")
    if allow is not None:
        return VEHICLE_CLASS in allow.split() or "all" in allow.split()
    return disallow is None or VEHICLE_CLASS not in disallow.split() and "all" not in disallow.split()


def read_network(net: str | Path, additional_files: list[str] | tuple[str, ...] = ()) -> Network:
    path = Path(net)
    root = _parse(path, "scenario.network")
    if root.tag != "net":
        raise RouteError(f"scenario.network: {path} is not a SUMO network (its root element is <{root.tag}>)")
    edges: dict[str, tuple[float, float, bool]] = {}
    lane_lengths: dict[str, float] = {}
    for edge in root.iter("edge"):
        lanes = edge.findall("lane")
        for lane in lanes:
            lane_lengths[lane.get("id", "")] = float(lane.get("length", "0"))
        if edge.get("function", "normal") != "internal" and lanes:
            first = lanes[0]
            edges[edge.get("id", "")] = (float(first.get("length", "0")), float(first.get("speed", "0")),
                                         any(_allows_cars(lane) for lane in lanes))
    connections: dict[str, list[Connection]] = {}
    for c in root.iter("connection"):
        connections.setdefault(c.get("from", ""), []).append(Connection(
            to=c.get("to", ""), from_lane=int(c.get("fromLane", "0")), via=c.get("via", ""), tls=c.get("tl", ""),
            link_index=int(c.get("linkIndex", "-1"))))
    programs: dict[str, Program] = {}
    sources = [(root, str(path))]
    for extra in additional_files:
        sources.append((_parse(Path(extra), "scenario.additional_files"), str(extra)))
    for element, source in sources:
        for logic in element.iter("tlLogic"):
            programs[logic.get("id", "")] = Program(logic.get("id", ""), logic.get("programID", ""),
                                                    logic.get("type", "static"), source)
    return Network(path, edges, lane_lengths, connections, programs)


@dataclass(frozen=True)
class RouteSignal:
    tls: str
    edge_index: int  # the route edge whose end is this signal's stop line
    line_pos: float  # the stop line's distance from the route's start (m)


@dataclass(frozen=True)
class RoutePlan:
    """The platoon's route: edge ids, where each starts along the route (m, junctions included), their
    speed limits, and the signals on it in driving order."""

    edges: tuple[str, ...]
    offsets: tuple[float, ...]
    lengths: tuple[float, ...]
    speeds: tuple[float, ...]
    signals: tuple[RouteSignal, ...]

    @property
    def length(self) -> float:
        """Route distance of the last signal's stop line: where the platoon's trip is accounted to."""
        return self.signals[-1].line_pos

    def free_flow_time(self, pos: float, vmax: float) -> float:
        """Seconds to drive from the route's start to `pos` at min(vmax, the edge's limit), junctions at
        the speed of the edge before them."""
        i = max(0, bisect_right(self.offsets, pos) - 1)
        total = 0.0
        for k in range(i):
            total += (self.offsets[k + 1] - self.offsets[k]) / min(vmax, self.speeds[k])
        return total + (pos - self.offsets[i]) / min(vmax, self.speeds[i])

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> RoutePlan:
        return cls(tuple(data["edges"]), tuple(data["offsets"]), tuple(data["lengths"]), tuple(data["speeds"]),
                   tuple(RouteSignal(**s) for s in data["signals"]))


def _junction_length(net: Network, edge: str, nxt: str) -> float:
    """Length of the internal lanes a car drives from `edge` onto `nxt` (0 if the junction has none)."""
    conns = sorted((c for c in net.connections.get(edge, []) if c.to == nxt), key=lambda c: c.from_lane)
    total, via, hops = 0.0, conns[0].via if conns else "", 0
    while via and hops < 10:  # internal lanes can chain (a junction with an internal stop)
        total += net.lane_lengths.get(via, 0.0)
        internal_edge, _, lane = via.rpartition("_")
        onward = [c for c in net.connections.get(internal_edge, []) if c.from_lane == int(lane or 0)]
        via, hops = (onward[0].via if onward else ""), hops + 1
    return total


def shortest_route(net: Network, origin: str, destination: str, key: str) -> list[str]:
    """The shortest edge path by length (Dijkstra over cars' edges, deterministic). `key` names the
    config section in errors: "scenario" or "scenario.background[i]"."""
    for name, edge in (("origin", origin), ("destination", destination)):
        if edge not in net.edges:
            raise RouteError(f"{key}.{name}: edge '{edge}' is not in {net.path}")
    best = {origin: 0.0}
    previous: dict[str, str] = {}
    queue = [(0.0, origin)]
    while queue:
        cost, edge = heapq.heappop(queue)
        if edge == destination:
            break
        if cost > best.get(edge, float("inf")):
            continue
        for nxt in net.successors(edge):
            if not net.edges[nxt][2]:
                continue
            new = cost + net.edges[nxt][0]
            if new < best.get(nxt, float("inf")):
                best[nxt], previous[nxt] = new, edge
                heapq.heappush(queue, (new, nxt))
    if destination not in best:
        raise RouteError(f"{key}.destination: no route from '{origin}' to '{destination}' in {net.path}")
    path = [destination]
    while path[-1] != origin:
        path.append(previous[path[-1]])
    return path[::-1]


def check_route(net: Network, edges: list[str], what: str = "scenario.route") -> None:
    """Every edge exists and takes cars, and each leads to the next."""
    for edge in edges:
        if edge not in net.edges:
            raise RouteError(f"{what}: edge '{edge}' is not in {net.path}")
        if not net.edges[edge][2]:
            raise RouteError(f"{what}: edge '{edge}' does not allow passenger cars in {net.path}")
    for a, b in zip(edges, edges[1:], strict=False):
        if b not in net.successors(a):
            leads = ", ".join(f"'{e}'" for e in net.successors(a)) or "nowhere"
            raise RouteError(f"{what}: edge '{a}' does not connect to '{b}' in {net.path} (it leads to {leads})")


def plan_route(net: Network, edges: list[str]) -> RoutePlan:
    """The route's geometry and its signals, each with a fixed-time, actuated or delay-based program (else a
    RouteError)."""
    check_route(net, edges)
    offsets, lengths, speeds, signals = [], [], [], []
    pos = 0.0
    for i, edge in enumerate(edges):
        length, speed, _cars = net.edges[edge]
        offsets.append(pos)
        lengths.append(length)
        speeds.append(speed)
        pos += length
        if i + 1 < len(edges):
            tls = [c.tls for c in net.connections.get(edge, []) if c.to == edges[i + 1] and c.tls]
            if tls:
                name = tls[0]
                program = net.programs.get(name)
                if program is None:
                    raise RouteError(f"signal '{name}' on the route (edge '{edge}' → '{edges[i + 1]}') has no program "
                                     f"in {net.path} or scenario.additional_files")
                if program.kind not in SUPPORTED_KINDS:
                    raise RouteError(f"signal '{name}' on the route runs a '{program.kind}' program "
                                     f"({program.source}); supported: {', '.join(SUPPORTED_KINDS)}")
                signals.append(RouteSignal(name, i, pos))
            pos += _junction_length(net, edge, edges[i + 1])
    if not signals:
        raise RouteError(f"scenario.route: no signalized junction on the route '{edges[0]}' → '{edges[-1]}' in "
                         f"{net.path}")
    return RoutePlan(tuple(edges), tuple(offsets), tuple(lengths), tuple(speeds), tuple(signals))


def route_edges(net: Network, route: list[str] | None, origin: str | None, destination: str | None) -> list[str]:
    if route is not None:
        return list(route)
    assert origin is not None and destination is not None  # the config guarantees one of the two
    return shortest_route(net, origin, destination, "scenario")
