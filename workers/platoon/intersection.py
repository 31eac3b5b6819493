"""The paper's track: one fixed-time four-leg intersection, every platoon car driving W → E over one
approach of length L (the distance its trip is accounted over), the state of eq. 3–11 in lane positions."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.config import Config, Scenario
from ars_workers.platoon import contexts, demand, glosa
from ars_workers.platoon import scenario as scenario_mod
from ars_workers.platoon.accounting import VehicleLedger
from ars_workers.platoon.observation import ObservationLayout


class IntersectionTrack:
    def __init__(self, config: Config, sim: Any, group_size: int, cache_dir: Path | None):
        self.config = config
        self._sim = sim
        self._cache_dir = cache_dir
        self._files_by_green: dict[float, scenario_mod.ScenarioFiles] = {}
        self.files = scenario_mod.build(contexts.apply(config.scenario, {}), cache_dir)
        self.trip_length = self.files.approach_length
        self.layout = ObservationLayout(group_size)
        self.platoon_route = f"r_{scenario_mod.EGO_APPROACH}_{scenario_mod.EGO_EXIT}"
        self._ego_link = self.files.ego_link_indices[0]
        self._scenario = config.scenario  # the episode's: the config's, or its drawn context
        self.vmax = config.scenario.speed_limit
        self.dt = config.scenario.step_length

    def start_episode(self, scenario: Scenario, context: dict[str, Any]) -> None:
        """A context's green time is another signal program on the same net: built and checked once."""
        self._scenario = scenario
        green = context.get("green")
        if green is None:
            return
        files = self._files_by_green.get(green)
        if files is None:
            files = scenario_mod.build(contexts.apply(self.config.scenario, {"green": green}), self._cache_dir)
            scenario_mod.preflight(files, files.sumo_args())
            self._files_by_green[green] = files
        self.files = files

    # ------------------------------------------------------------------ demand
    def background(self, rng: np.random.Generator, until: float, prefix: str) -> list[demand.Arrival]:
        return demand.background(rng, self._scenario, until=until, prefix=prefix)

    def hold_back(self, arrivals: list[demand.Arrival], start: float, end: float) -> list[demand.Arrival]:
        return demand.hold_back(arrivals, scenario_mod.EGO_APPROACH, start, end, self.dt)

    def add_background(self, a: demand.Arrival) -> None:
        self._sim.vehicle.add(a.vid, a.route, typeID="bg", depart=repr(a.depart), departLane="first",
                              departPos="base", departSpeed="max")

    def platoon_depart_lane(self) -> str:
        return "first"

    def keep_lanes(self, departed: list[str], entering: bool = False) -> None:
        """One lane per approach: nothing to keep."""

    def requeue_entrants(self, inserted: Sequence[str], platoon: Sequence[str], entering: bool) -> None:
        """Every background car is generated and held back already (`hold_back`)."""

    # ------------------------------------------------------------------ where a car is
    def start_distance(self, vid: str) -> float:
        """It is inserted `length` in: its front's lane position."""
        return float(self._sim.vehicle.getLanePosition(vid))

    def advance(self, veh: VehicleLedger, now: float) -> bool:
        sim = self._sim
        if sim.vehicle.getRoadID(veh.vid) == self.files.approach_edge:
            pos = sim.vehicle.getLanePosition(veh.vid)
            veh.step_distance += pos - veh.last_pos
            veh.last_pos = pos
            return False
        veh.step_distance += self.trip_length - veh.last_pos
        veh.last_pos = self.trip_length
        return True

    def link_state(self, veh: VehicleLedger) -> str:
        """Every platoon car drives W → E: the ego approach's link."""
        return str(self._sim.trafficlight.getRedYellowGreenState(scenario_mod.TLS_ID)[self._ego_link])

    def to_line(self, veh: VehicleLedger) -> float | None:
        return None if veh.cross is not None else self.trip_length - self._sim.vehicle.getLanePosition(veh.vid)

    def free_speed(self, vid: str) -> float:
        return self.vmax

    def glosa_speed(self, veh: VehicleLedger) -> float | None:
        if not veh.active:
            return None
        sim, sig = self._sim, self._scenario.signal
        d = self.trip_length - sim.vehicle.getLanePosition(veh.vid)
        until = sim.trafficlight.getNextSwitch(scenario_mod.TLS_ID) - sim.simulation.getTime()
        return glosa.advisory_speed(d, sim.trafficlight.getPhase(scenario_mod.TLS_ID), until,
                                    [sig.green, sig.yellow] * 4, 0, self.vmax, self.config.baselines.glosa_min_speed)

    # ------------------------------------------------------------------ the state (eq. 3–11)
    def hdv_slots(self, cav: VehicleLedger, group: Sequence[VehicleLedger | None]) -> list[tuple[float, float]]:
        """Lane positions: before a car departs (0, 0); across the line, or an empty slot, (L, V_max)."""
        out = []
        for veh in group:
            if veh is None or veh.cross is not None:
                out.append((self.trip_length, self.vmax))
            elif veh.active:
                out.append((self._sim.vehicle.getLanePosition(veh.vid), self._sim.vehicle.getSpeed(veh.vid)))
            else:
                out.append((0.0, 0.0))
        return out

    def fill_signal(self, obs: np.ndarray, cav: VehicleLedger) -> None:
        """The time to the next switch and the one-hot phase of the intersection's program."""
        sim, at = self._sim, self.layout
        obs[at.signal_remaining] = sim.trafficlight.getNextSwitch(scenario_mod.TLS_ID) - sim.simulation.getTime()
        obs[at.signal_phase.start + sim.trafficlight.getPhase(scenario_mod.TLS_ID)] = 1.0

    def decorate_record(self, record: dict[str, Any], obs: np.ndarray, vehicles: list[VehicleLedger],
                        arrived: set[str]) -> None:
        """The paper's record is the env's own (lane positions)."""

    def add_episode_info(self, info: dict[str, Any], vehicles: list[VehicleLedger]) -> None:
        """One signal: nothing per signal to add."""
