"""The platoon on multi-lane edges (issue 34 item 1): it keeps one lane, and nothing changes lane into it.

SUMO's lane-change model (LC2013) decides every lane change; this only narrows what it may decide, through
TraCI's lane-change mode, on the route's edges with more than one lane (a one-lane route is left alone):

- the platoon enters on the lowest lane from which its whole route is driven without a lane change, where
  there is one, and its cars make only the strategic changes their route needs (no speed-gain, keep-right
  or cooperative changes), so it stays on that lane;
- a background car beside the platoon — on one of the route's edges, between the platoon's last and first
  car, or back to the route's start while the platoon enters — makes no change of its own until the
  platoon has passed it or it has passed the platoon (then it gets its own mode back), so it cannot cut
  into a gap between two platoon cars. What SUMO itself does for safety (and a car already on the
  platoon's lane) is untouched.

The hold-back of arrivals at the entry holds every lane of the platoon's first edge (`RouteTrack.hold_back`
for the generated ones, `RouteTrack.requeue_entrants` for a route file's, which SUMO inserts itself), the
leader term is SUMO's leader on the CAV's own lane (`getLeader`), and the state's distances and the energy
and delay accounting are along the route, whatever the lane.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from ars_workers.route.network import RoutePlan

# TraCI lane-change modes (bits: strategic 0–1, cooperative 2–3, speed gain 4–5, keep right 6–7, what a
# TraCI request respects 8–9, sublane 10–11). SUMO's default is 0b011001010101.
PLATOON_MODE = 0b011000000001  # strategic changes only, SUMO's safety as by default
HELD_MODE = 0b011000000000  # no change of its own


class LaneKeeper:
    """The lane rules of one route; `step` runs before every SUMO step of an episode."""

    def __init__(self, sim: Any, plan: RoutePlan, route_pos: Callable[[str], float]):
        self._sim = sim
        self._plan = plan
        self._route_pos = route_pos
        self._multi: tuple[tuple[str, float, float], ...] | None = None
        self._depart_lane: str | None = None
        self._moded: set[str] = set()  # platoon cars given PLATOON_MODE
        self._held: dict[str, int] = {}  # background car → its own mode, while it is beside the platoon

    @property
    def multi_lane(self) -> tuple[tuple[str, float, float], ...]:
        """(edge, where it starts along the route, its length) of every multi-lane edge a car on the route
        drives: the route's own, and the junctions' internal edges between them (SUMO changes lanes there
        too), read once from SUMO."""
        if self._multi is None:
            sim, plan, found = self._sim, self._plan, []
            for i, edge in enumerate(plan.edges):
                if sim.edge.getLaneNumber(edge) > 1:
                    found.append((edge, plan.offsets[i], plan.lengths[i]))
                if i + 1 == len(plan.edges):
                    break
                vias = {str(link[4]) for lane in range(sim.edge.getLaneNumber(edge))
                        for link in sim.lane.getLinks(f"{edge}_{lane}")
                        if str(link[0]).rpartition("_")[0] == plan.edges[i + 1] and link[4]}
                for via in sorted({v.rpartition("_")[0] for v in vias}):
                    if sim.edge.getLaneNumber(via) > 1:
                        found.append((via, plan.offsets[i] + plan.lengths[i], sim.lane.getLength(f"{via}_0")))
            self._multi = tuple(found)
        return self._multi

    def start_episode(self) -> None:
        self._moded, self._held = set(), {}

    def depart_lane(self) -> str:
        """SUMO's departLane for the platoon: the lowest lane of the first edge from which the whole route
        is driven without a lane change (each lane's connections lead on to the next edge's), so the
        platoon enters on one lane and needs no change at all; "first" (the rightmost) on a one-lane edge or
        when no lane does (SUMO's strategic changes then take it where the route needs)."""
        if self._depart_lane is None:
            sim, edges = self._sim, self._plan.edges
            reach: set[str] = {f"{edges[-1]}_{lane}" for lane in range(sim.edge.getLaneNumber(edges[-1]))}
            for edge, onward in zip(reversed(edges[:-1]), reversed(edges[1:]), strict=True):
                reach = {f"{edge}_{lane}" for lane in range(sim.edge.getLaneNumber(edge))
                         if any(str(link[0]) in reach and str(link[0]).rpartition("_")[0] == onward
                                for link in sim.lane.getLinks(f"{edge}_{lane}"))}
            lanes = sorted(int(lane.rpartition("_")[2]) for lane in reach)
            self._depart_lane = str(lanes[0]) if lanes and sim.edge.getLaneNumber(edges[0]) > 1 else "first"
        return self._depart_lane

    def step(self, departed: Iterable[str], entering: bool = False) -> None:
        """`departed`: the platoon's cars inserted so far (those that have arrived since are skipped);
        `entering`: some are still to be inserted, so the gap behind the last one, back to the route's start,
        is the platoon's too."""
        if not self.multi_lane:
            return
        sim = self._sim
        present = set(sim.vehicle.getIDList())
        on_road = [vid for vid in departed if vid in present]
        for vid in on_road:
            if vid not in self._moded:
                sim.vehicle.setLaneChangeMode(vid, PLATOON_MODE)
                self._moded.add(vid)
        beside = self._beside(on_road, entering) if len(on_road) > 1 or (on_road and entering) else set()
        # sorted: the calls go to SUMO in one order whatever the process's string hashing
        for vid in sorted(beside - self._held.keys()):
            self._held[vid] = sim.vehicle.getLaneChangeMode(vid)
            sim.vehicle.setLaneChangeMode(vid, HELD_MODE)
        for vid in sorted(self._held.keys() - beside):
            mode = self._held.pop(vid)
            if vid in present:
                sim.vehicle.setLaneChangeMode(vid, mode)

    def _beside(self, platoon: list[str], entering: bool) -> set[str]:
        """Background cars on the route's multi-lane edges (and its junctions') between the platoon's last
        and first car (from the route's start while the platoon enters: a car queued beside its entry could
        otherwise change lane into the gap a platoon car is about to be inserted into)."""
        sim = self._sim
        positions = [self._route_pos(vid) for vid in platoon]
        rear, front = (0.0 if entering else min(positions)), max(positions)
        members = set(platoon)
        out = set()
        for edge, start, length in self.multi_lane:
            if start > front or start + length < rear:
                continue
            for vid in sim.edge.getLastStepVehicleIDs(edge):
                if vid not in members and rear <= start + sim.vehicle.getLanePosition(vid) <= front:
                    out.add(vid)
        return out
