"""RouteEnv: the platoon MDP on a route through k fixed-time signals (a generated corridor or the user's
network). The paper's env with four things generalised: the scenario (`route.scenario`), where a car is
along its trip (route index and lane position, accounted up to the last signal's stop line), the state
("the next signal on my route", `route.observation`) and GLOSA on any program (`route.signal_plan`).
Energy, delay, the rewards, the pre-load and the faults are the paper env's own code.

Distances for the accounting are free-flow-equivalent metres, V_max × (free-flow time to there), so that
with one speed limit they are metres and with several the delay is still against free flow."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.config import Config
from ars_workers.platoon import demand
from ars_workers.platoon.accounting import VehicleLedger
from ars_workers.platoon.env import EGO_ID, PlatoonEnv
from ars_workers.platoon.idm import idm_acceleration
from ars_workers.route import scenario as route_scenario
from ars_workers.route import signal_plan
from ars_workers.route.observation import RouteObservationLayout


class RouteEnv(PlatoonEnv):
    """One libsumo simulation of the platoon on a route with several signals."""

    def __init__(self, config: Config, *, cache_dir: Path | None = None, record_steps: bool = False):
        self._programs: dict[str, list[tuple[float, str]]] = {}
        super().__init__(config, cache_dir=cache_dir, record_steps=record_steps)

    def _setup_scenario(self, cache_dir: Path | None) -> None:
        self.files = route_scenario.build(self.config.scenario, cache_dir)  # type: ignore[assignment]
        self.plan = self.files.plan  # type: ignore[attr-defined]
        self.lane_length = self.vmax * self.plan.free_flow_time(self.plan.length, self.vmax)
        self.layout = RouteObservationLayout(self.group_size)
        self._passed: dict[str, list[float]] = {}  # vehicle → the times it crossed each signal so far

    # ------------------------------------------------------------------ where a car is on the route
    def _route_pos(self, vid: str) -> float:
        """Metres from the route's start (junctions included) of a platoon car, from its route index."""
        sim, plan = self._sim, self.plan
        i = max(0, sim.vehicle.getRouteIndex(vid))
        pos = sim.vehicle.getLanePosition(vid)
        if sim.vehicle.getRoadID(vid).startswith(":"):  # inside the junction after route edge i
            return plan.offsets[i] + plan.lengths[i] + pos
        return plan.offsets[i] + pos

    def _across(self, vid: str) -> int:
        """How many of the route's signals `vid` has crossed (its stop line behind it)."""
        return len(self._passed.get(vid, ()))

    def _start_distance(self, vid: str) -> float:
        self._passed[vid] = []
        return self.vmax * self.plan.free_flow_time(self._route_pos(vid), self.vmax)

    def _advance(self, veh: VehicleLedger, now: float) -> bool:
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
            veh.step_distance += self.lane_length - veh.last_pos
            veh.last_pos = self.lane_length
            return True
        pos = self.vmax * plan.free_flow_time(self._route_pos(veh.vid), self.vmax)
        veh.step_distance += pos - veh.last_pos
        veh.last_pos = pos
        return False

    # ------------------------------------------------------------------ demand
    def _background(self, rng: np.random.Generator, until: float, prefix: str = "bg") -> list[demand.Arrival]:
        streams = [(f.route_id, f.route_id, f.veh_per_hour) for f in self.files.flows]  # type: ignore[attr-defined]
        return demand.poisson_arrivals(rng, streams, until, prefix)

    def _hold_back(self, arrivals: list[demand.Arrival], start: float, end: float) -> list[demand.Arrival]:
        entering = frozenset(f.route_id for f in self.files.flows  # type: ignore[attr-defined]
                             if f.entry == self.plan.edges[0])
        return demand.hold_back(arrivals, "", start, end, self.dt, routes=entering)

    def _platoon_route(self) -> str:
        return route_scenario.PLATOON_ROUTE

    def add_background(self, a: demand.Arrival) -> None:
        self._sim.vehicle.add(a.vid, a.route, typeID="bg", depart=repr(a.depart), departLane="best",
                              departPos="base", departSpeed="max")

    def reset(self, seed: int, ego_mode: str = "policy") -> np.ndarray:
        self._passed = {}
        return super().reset(seed, ego_mode)

    # ------------------------------------------------------------------ the ego's next signal
    def _next_signal(self, vid: str = EGO_ID) -> tuple[str, int, float, str] | None:
        """(signal, CAV `vid`'s link index there, distance to its stop line, link state), None once it
        has crossed the route's last signal (or before it is in the network)."""
        if self._vehicle(vid).depart is None or vid in self._arrived or self._across(vid) >= len(self.plan.signals):
            return None
        sig = self.plan.signals[self._across(vid)]
        for tls, link, distance, state in self._sim.vehicle.getNextTLS(vid):
            if tls == sig.tls:
                return tls, int(link), float(distance), state
        # between leaving the approach and our crossing bookkeeping (the same step): at the line
        return sig.tls, -1, 0.0, "G"

    def _link_state(self, vid: str) -> str:
        nxt = self._next_signal(vid)
        return nxt[3] if nxt is not None else "G"

    def _to_line(self, vid: str) -> float | None:
        nxt = self._next_signal(vid)
        return None if nxt is None else nxt[2]

    def _free_speed(self, vid: str) -> float:
        return min(self.vmax, self._sim.vehicle.getAllowedSpeed(vid))

    def _program(self, tls: str) -> list[tuple[float, str]]:
        """The (duration, state) phases SUMO runs at `tls` (fixed-time: read once per env)."""
        if tls not in self._programs:
            tl = self._sim.trafficlight
            running = tl.getProgram(tls)
            logic = next(lg for lg in tl.getAllProgramLogics(tls) if lg.programID == running)
            self._programs[tls] = [(float(ph.duration), ph.state) for ph in logic.phases]
        return self._programs[tls]

    def _link_schedule(self, tls: str, link: int, horizon: float) -> list[tuple[str, float, float]]:
        tl = self._sim.trafficlight
        until = tl.getNextSwitch(tls) - self._sim.simulation.getTime()
        return signal_plan.link_schedule(self._program(tls), tl.getPhase(tls), until, link, horizon)

    def _glosa_action(self, vid: str = EGO_ID) -> float:
        nxt = self._next_signal(vid)
        if nxt is None or nxt[1] < 0:
            return math.inf
        tls, link, distance, _state = nxt
        vmin = self.config.baselines.glosa_min_speed
        cycle = sum(d for d, _s in self._program(tls))
        schedule = self._link_schedule(tls, link, distance / vmin + cycle)
        vmax = self._free_speed(vid)
        v_adv = signal_plan.advisory_speed(distance, signal_plan.green_windows(schedule), vmax, vmin)
        return idm_acceleration(self._sim.vehicle.getSpeed(vid), v_adv, None, 0.0, **self._idm)

    # ------------------------------------------------------------------ observation and info
    def _observe_cav(self, index: int, group: list[int]) -> np.ndarray:
        sim, plan, at = self._sim, self.plan, self.layout
        ep = self._current()
        obs = np.zeros(at.dim)
        cav = ep.vehicles[index]
        ego_on = cav.active
        nxt = self._next_signal(cav.vid) if ego_on else None
        # the stop line its group is measured to: the CAV's next, the last one once it is across
        target = plan.signals[min(self._across(cav.vid), len(plan.signals) - 1)].line_pos
        if ego_on:
            obs[at.ego_distance] = nxt[2] if nxt is not None else 0.0
            obs[at.ego_speed] = sim.vehicle.getSpeed(cav.vid)
        elif cav.cross is not None:
            obs[at.ego_distance], obs[at.ego_speed] = 0.0, self.vmax
        for i in range(1, self.group_size + 1):
            veh = ep.vehicles[group[i - 1]] if i <= len(group) else None
            if veh is None or veh.cross is not None:  # an empty slot reads as a car already across
                obs[at.hdv_position(i)], obs[at.hdv_speed(i)] = 0.0, self.vmax
            elif veh.active:
                obs[at.hdv_position(i)] = max(0.0, target - self._route_pos(veh.vid))
                obs[at.hdv_speed(i)] = sim.vehicle.getSpeed(veh.vid)
            else:  # not inserted yet: at the route's start, standing
                obs[at.hdv_position(i)] = target
        self._fill_leader(obs, cav.vid, ego_on)
        if nxt is not None and nxt[1] >= 0:
            tls, link = nxt[0], nxt[1]
            schedule = self._link_schedule(tls, link, 0.0)
            remaining, to_green = signal_plan.remaining_and_next_green(schedule)
            cls = schedule[0][0]
        else:  # across the last signal (or at its line this step): nothing left to wait for
            remaining, to_green, cls = 0.0, 0.0, signal_plan.GREEN
        obs[at.signal_remaining] = remaining
        obs[at.signal_phase.start + signal_plan.LINK_CLASSES.index(cls)] = 1.0
        obs[at.time_to_green] = to_green  # type: ignore[attr-defined]
        return obs

    def _decision_record(self, obs: np.ndarray, a_tilde: float, reward: float) -> dict[str, Any]:
        record = super()._decision_record(obs, a_tilde, reward)
        at, ego = self.layout, self._current().vehicles[0]
        obs = obs if obs.ndim == 1 else obs[0]
        # the report's time-space figure draws the ego's next stop line and its link's state there
        record["signal_class"] = signal_plan.LINK_CLASSES[int(np.argmax(obs[at.signal_phase]))]
        record["stop_line"] = self._route_pos(EGO_ID) + obs[at.ego_distance] if ego.active and \
            not self._ego_arrived else self.plan.length
        for row in record["vehicles"]:  # metres along the route, not the paper's lane positions
            vid = row["id"]
            active = self._vehicle(vid).active
            row["position"] = self._route_pos(vid) if active and vid not in self._arrived else float("nan")
        return record

    def _episode_info(self) -> tuple[float, dict[str, Any]]:
        reward, info = super()._episode_info()
        plan = self.plan
        lines = [0.0] + [s.line_pos for s in plan.signals]
        free = [self.plan.free_flow_time(x, self.vmax) for x in lines]
        for row, veh in zip(info["vehicles"], self._current().vehicles, strict=True):
            times = [veh.scheduled_depart] + list(self._passed.get(veh.vid, []))
            row["signal_crossings_s"] = times[1:]
            # per-signal delay: time from the previous line (or the scheduled start) against free flow
            row["signal_delays_s"] = [times[j + 1] - times[j] - (free[j + 1] - free[j]) for j in range(len(times) - 1)]
        info["signals"] = [s.tls for s in plan.signals]
        return reward, info
