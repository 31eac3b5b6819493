"""RouteTrack: a route through k signals, fixed-time or adaptive (a corridor or the user's network). Where a
car is along its trip (route index and lane position, accounted up to the last signal's stop line), the
state ("the next signal on my route", `route.observation`) and GLOSA on any program (`route.signal_plan`).

Distances for the accounting are free-flow-equivalent metres, V_max × (free-flow time to there), so that
with one speed limit they are metres and with several the delay is still against free flow."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.config import Config, Scenario
from ars_workers.platoon import demand
from ars_workers.platoon.accounting import VehicleLedger
from ars_workers.route import scenario as route_scenario
from ars_workers.route import signal_plan
from ars_workers.route.lanes import LaneKeeper
from ars_workers.route.observation import RouteObservationLayout


class RouteTrack:
    def __init__(self, config: Config, sim: Any, group_size: int, cache_dir: Path | None):
        self.config = config
        self._sim = sim
        self.vmax = config.scenario.speed_limit
        self.dt = config.scenario.step_length
        self.files = route_scenario.build(config.scenario, cache_dir)
        self.plan = self.files.plan
        self.trip_length = self.vmax * self.plan.free_flow_time(self.plan.length, self.vmax)
        self.layout = RouteObservationLayout(group_size)
        self.platoon_route = route_scenario.PLATOON_ROUTE
        self._passed: dict[str, list[float]] = {}  # vehicle → the times it crossed each signal so far
        self._programs: dict[str, tuple[list[signal_plan.Phase], str]] = {}
        self.lanes = LaneKeeper(sim, self.plan, self.route_pos)
        self._entry_window: tuple[float, float] | None = None  # while the platoon enters (`hold_back`)
        self._requeued = 0

    def start_episode(self, scenario: Scenario, context: dict[str, Any]) -> None:
        self._passed = {}
        self.lanes.start_episode()

    # ------------------------------------------------------------------ lanes (`route.lanes`)
    def platoon_depart_lane(self) -> str:
        return self.lanes.depart_lane()

    def keep_lanes(self, departed: list[str], entering: bool = False) -> None:
        self.lanes.step(departed, entering)

    # ------------------------------------------------------------------ demand
    def background(self, rng: np.random.Generator, until: float, prefix: str) -> list[demand.Arrival]:
        streams = [(f.route_id, f.route_id, f.veh_per_hour) for f in self.files.flows]
        return demand.poisson_arrivals(rng, streams, until, prefix)

    def hold_back(self, arrivals: list[demand.Arrival], start: float, end: float) -> list[demand.Arrival]:
        self._entry_window = (start, end)
        self._requeued = 0
        entering = frozenset(f.route_id for f in self.files.flows if f.entry == self.plan.edges[0])
        return demand.hold_back(arrivals, "", start, end, self.dt, routes=entering)

    def add_background(self, a: demand.Arrival) -> None:
        self._sim.vehicle.add(a.vid, a.route, typeID="bg", depart=repr(a.depart), departLane="best",
                              departPos="base", departSpeed="max")

    def requeue_entrants(self, inserted: Sequence[str], platoon: Sequence[str], entering: bool) -> None:
        """A car SUMO inserted on the platoon's first edge (any lane) while the platoon enters — from its
        scheduled start until its last car is on the road, which can be later than scheduled when the
        approach is queued back to its start — is taken off and queued behind the platoon as `hold_back`
        queues the generated arrivals: the same id, type, route and lane, from the window's end (or the next
        step), one step apart. These are a route file's cars, which SUMO inserts itself, and cars whose
        insertion SUMO delayed into the window. SUMO inserts an edge's waiting cars in departure order, so a
        requeued car waits behind a platoon car still waiting. It was on the road for one step; a platoon car
        it blocked in that step is inserted one step later."""
        if not inserted or self._entry_window is None:
            return
        sim, (start, end) = self._sim, self._entry_window
        now = sim.simulation.getTime()
        if not (start <= now < end or (start <= now and entering)):
            return
        for vid in inserted:
            if vid in platoon or sim.vehicle.getRoadID(vid) != self.plan.edges[0]:
                continue
            route, vtype, lane = sim.vehicle.getRoute(vid), sim.vehicle.getTypeID(vid), sim.vehicle.getLaneIndex(vid)
            route_id = f"requeued:{vid}"
            if route_id not in sim.route.getIDList():
                sim.route.add(route_id, list(route))
            sim.vehicle.remove(vid)
            depart = max(end, now + self.dt) + self._requeued * self.dt
            sim.vehicle.add(vid, route_id, typeID=vtype, depart=repr(depart),
                            departLane=str(lane), departPos="base", departSpeed="max")
            self._requeued += 1

    # ------------------------------------------------------------------ where a car is on the route
    def route_pos(self, vid: str) -> float:
        """Metres from the route's start (junctions included) of a platoon car, from its route index."""
        sim, plan = self._sim, self.plan
        i = max(0, sim.vehicle.getRouteIndex(vid))
        pos = sim.vehicle.getLanePosition(vid)
        if sim.vehicle.getRoadID(vid).startswith(":"):  # inside the junction after route edge i
            return float(plan.offsets[i] + plan.lengths[i] + pos)
        return float(plan.offsets[i] + pos)

    def across(self, vid: str) -> int:
        """How many of the route's signals `vid` has crossed (its stop line behind it)."""
        return len(self._passed.get(vid, ()))

    def start_distance(self, vid: str) -> float:
        self._passed[vid] = []
        return self.vmax * self.plan.free_flow_time(self.route_pos(vid), self.vmax)

    def advance(self, veh: VehicleLedger, now: float) -> bool:
        sim, plan = self._sim, self.plan
        i = sim.vehicle.getRouteIndex(veh.vid)
        inside = sim.vehicle.getRoadID(veh.vid).startswith(":")
        passed = self._passed.setdefault(veh.vid, [])
        while len(passed) < len(plan.signals):
            sig = plan.signals[len(passed)]
            if not (sig.edge_index < i or sig.edge_index == i and inside):
                break
            passed.append(now)
        if len(passed) == len(plan.signals):
            veh.step_distance += self.trip_length - veh.last_pos
            veh.last_pos = self.trip_length
            return True
        pos = self.vmax * plan.free_flow_time(self.route_pos(veh.vid), self.vmax)
        veh.step_distance += pos - veh.last_pos
        veh.last_pos = pos
        return False

    # ------------------------------------------------------------------ the next signal
    def next_signal(self, veh: VehicleLedger) -> tuple[str, int, float, str] | None:
        """(signal, CAV `veh`'s link index there, distance to its stop line, link state), None before it is
        in the network and once it has crossed the route's last signal (and so before it arrives)."""
        if veh.depart is None or veh.cross is not None:
            return None
        sig = self.plan.signals[self.across(veh.vid)]
        for tls, link, distance, state in self._sim.vehicle.getNextTLS(veh.vid):
            if tls == sig.tls:
                return tls, int(link), float(distance), state
        # between leaving the approach and our crossing bookkeeping (the same step): at the line
        return sig.tls, -1, 0.0, "G"

    def link_state(self, veh: VehicleLedger) -> str:
        nxt = self.next_signal(veh)
        return nxt[3] if nxt is not None else "G"

    def to_line(self, veh: VehicleLedger) -> float | None:
        nxt = self.next_signal(veh)
        return None if nxt is None else nxt[2]

    def free_speed(self, vid: str) -> float:
        return float(min(self.vmax, self._sim.vehicle.getAllowedSpeed(vid)))

    def _program(self, tls: str) -> tuple[list[signal_plan.Phase], str]:
        """The phases SUMO runs at `tls` and how their lengths are predicted (`signal_plan.PREDICTED_LENGTH` of
        the program's kind); read once per track: the phases do not change, only how long an adaptive
        program runs them."""
        if tls not in self._programs:
            tl = self._sim.trafficlight
            running = tl.getProgram(tls)
            logic = next(lg for lg in tl.getAllProgramLogics(tls) if lg.programID == running)
            phases = [(float(ph.duration), float(ph.minDur), float(ph.maxDur), ph.state) for ph in logic.phases]
            self._programs[tls] = (phases, signal_plan.prediction_length(logic.type))
        return self._programs[tls]

    def _link_schedule(self, tls: str, link: int, horizon: float) -> list[tuple[str, float, float]]:
        """The link's classes ahead as predicted (`signal_plan.predicted_schedule`)."""
        tl = self._sim.trafficlight
        phases, length = self._program(tls)
        until = tl.getNextSwitch(tls) - self._sim.simulation.getTime()
        return signal_plan.predicted_schedule(phases, length, tl.getPhase(tls), until, 0.0, link, horizon)

    def glosa_speed(self, veh: VehicleLedger) -> float | None:
        nxt = self.next_signal(veh)
        if nxt is None or nxt[1] < 0:
            return None
        tls, link, distance, _state = nxt
        vmin = self.config.baselines.glosa_min_speed
        cycle = sum(d for d, _s in signal_plan.phase_lengths(*self._program(tls)))
        schedule = self._link_schedule(tls, link, distance / vmin + cycle)
        return signal_plan.advisory_speed(distance, signal_plan.green_windows(schedule), self.free_speed(veh.vid),
                                          vmin)

    # ------------------------------------------------------------------ the state
    def hdv_slots(self, cav: VehicleLedger, group: Sequence[VehicleLedger | None]) -> list[tuple[float, float]]:
        """Distances to the stop line the group is measured to (the CAV's next, the last once it is across):
        an empty slot or a car across reads (0, V_max), a car not inserted yet (at the start, standing)."""
        target = self.plan.signals[min(self.across(cav.vid), len(self.plan.signals) - 1)].line_pos
        out = []
        for veh in group:
            if veh is None or veh.cross is not None:
                out.append((0.0, self.vmax))
            elif veh.active:
                out.append((max(0.0, target - self.route_pos(veh.vid)), self._sim.vehicle.getSpeed(veh.vid)))
            else:
                out.append((target, 0.0))
        return out

    def fill_signal(self, obs: np.ndarray, cav: VehicleLedger) -> None:
        """The CAV's link at its next signal: time left in its class, the class one-hot, the time to green."""
        at = self.layout
        nxt = self.next_signal(cav) if cav.active else None
        if nxt is not None and nxt[1] >= 0:
            schedule = self._link_schedule(nxt[0], nxt[1], 0.0)
            remaining, to_green = signal_plan.remaining_and_next_green(schedule)
            cls = schedule[0][0]
        else:  # across the last signal (or at its line this step): nothing left to wait for
            remaining, to_green, cls = 0.0, 0.0, signal_plan.GREEN
        obs[at.signal_remaining] = remaining
        obs[at.signal_phase.start + signal_plan.LINK_CLASSES.index(cls)] = 1.0
        obs[at.time_to_green] = to_green

    def decorate_record(self, record: dict[str, Any], obs: np.ndarray, vehicles: list[VehicleLedger],
                        arrived: set[str]) -> None:
        """The report's time-space figure draws the ego's next stop line and its link's state there, and
        every car in metres along the route (not the paper's lane positions)."""
        at, ego = self.layout, vehicles[0]
        obs = obs if obs.ndim == 1 else obs[0]
        record["signal_class"] = signal_plan.LINK_CLASSES[int(np.argmax(obs[at.signal_phase]))]
        record["stop_line"] = self.route_pos(ego.vid) + obs[at.ego_distance] if ego.active and \
            ego.vid not in arrived else self.plan.length
        by_id = {v.vid: v for v in vehicles}
        for row in record["vehicles"]:
            vid = row["id"]
            row["position"] = self.route_pos(vid) if by_id[vid].active and vid not in arrived else float("nan")

    def add_episode_info(self, info: dict[str, Any], vehicles: list[VehicleLedger]) -> None:
        """Each car's crossing time at every signal and its delay per signal against free flow."""
        plan = self.plan
        lines = [0.0] + [s.line_pos for s in plan.signals]
        free = [plan.free_flow_time(x, self.vmax) for x in lines]
        for row, veh in zip(info["vehicles"], vehicles, strict=True):
            times = [veh.scheduled_depart] + list(self._passed.get(veh.vid, []))
            row["signal_crossings_s"] = times[1:]
            # per-signal delay: time from the previous line (or the scheduled start) against free flow
            row["signal_delays_s"] = [times[j + 1] - times[j] - (free[j + 1] - free[j]) for j in range(len(times) - 1)]
        info["signals"] = [s.tls for s in plan.signals]
