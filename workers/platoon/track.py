"""The road a platoon env drives: one small protocol, one class per road shape.

The env (`platoon.env`) owns the simulation, the platoon, the MDP, energy and faults; a track owns what
depends on the road: where a car is along its trip, its next signal and the link state there, the demand,
what GLOSA aims at, and the road's part of the state. The paper's intersection is `IntersectionTrack`; a
generated corridor and a user's network are `RouteTrack` (`route.track`). A new road shape is a new track.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from ars_dist.config import Config, Scenario
from ars_workers.platoon import demand
from ars_workers.platoon.accounting import VehicleLedger
from ars_workers.platoon.simulation import SumoFiles


class Track(Protocol):
    @property
    def files(self) -> SumoFiles:
        """What SUMO loads this episode."""

    @property
    def layout(self) -> Any:
        """The observation layout: names() and the index of every feature."""

    @property
    def trip_length(self) -> float:
        """The metres a platoon car's trip is accounted over (to its last stop line)."""

    @property
    def platoon_route(self) -> str:
        """The SUMO route the platoon is inserted on."""

    def start_episode(self, scenario: Scenario, context: dict[str, Any]) -> None:
        """A new episode in `scenario` (the config's, or its drawn context)."""

    def background(self, rng: np.random.Generator, until: float, prefix: str) -> list[demand.Arrival]:
        """The episode's background arrivals up to `until`."""

    def hold_back(self, arrivals: list[demand.Arrival], start: float, end: float) -> list[demand.Arrival]:
        """Arrivals on the platoon's entry while it enters, queued behind it (platoon integrity)."""

    def add_background(self, a: demand.Arrival) -> None: ...

    def requeue_entrants(self, inserted: Sequence[str], platoon: Sequence[str], entering: bool) -> None:
        """After a SUMO step: a car SUMO itself inserted on the platoon's entry while the platoon enters (a
        route file's, which `hold_back` never sees) goes back behind the platoon; `entering`: some platoon
        car is still to be inserted."""

    def platoon_depart_lane(self) -> str:
        """SUMO's departLane for the platoon's cars (all on one lane)."""

    def keep_lanes(self, departed: list[str], entering: bool = False) -> None:
        """Before each SUMO step, the road's lane rules for the platoon's `departed` cars (some may have
        arrived since; `entering`: some are still to be inserted); a one-lane road has none."""

    def start_distance(self, vid: str) -> float:
        """Where a just-inserted car's front is along its trip."""

    def advance(self, veh: VehicleLedger, now: float) -> bool:
        """Credit the distance `veh` drove this step; True when it has just crossed its last stop line."""

    def link_state(self, veh: VehicleLedger) -> str:
        """The state ('G', 'y', 'r' …) of CAV `veh`'s link at its next signal."""

    def to_line(self, veh: VehicleLedger) -> float | None:
        """CAV `veh`'s distance to its next stop line; None once it has crossed the last one."""

    def free_speed(self, vid: str) -> float:
        """A CAV's free speed (its IDM's desired speed and the cap of its speed command)."""

    def glosa_speed(self, veh: VehicleLedger) -> float | None:
        """GLOSA's advisory speed for CAV `veh`; None when it has no signal ahead."""

    def hdv_slots(self, cav: VehicleLedger, group: Sequence[VehicleLedger | None]) -> list[tuple[float, float]]:
        """(position, speed) of each human car CAV `cav` observes; None is an empty slot."""

    def fill_signal(self, obs: np.ndarray, cav: VehicleLedger) -> None:
        """The state's signal features for CAV `cav`."""

    def decorate_record(self, record: dict[str, Any], obs: np.ndarray, vehicles: list[VehicleLedger],
                        arrived: set[str]) -> None:
        """The road's part of a decision record (the rollout logs, the report's time-space figure)."""

    def add_episode_info(self, info: dict[str, Any], vehicles: list[VehicleLedger]) -> None:
        """The road's part of the episode's info (e.g. per-signal crossings)."""


def build(config: Config, sim: Any, group_size: int, cache_dir: Path | None) -> Track:
    """The track of `config.scenario.kind`, reading SUMO through `sim` (the libsumo or TraCI module)."""
    if config.scenario.kind == "intersection":
        from ars_workers.platoon.intersection import IntersectionTrack

        return IntersectionTrack(config, sim, group_size, cache_dir)
    from ars_workers.route.track import RouteTrack

    return RouteTrack(config, sim, group_size, cache_dir)
