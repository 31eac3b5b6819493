"""The route state: the paper's eq. 3–11 generalised to "the next signal on my route" (issue: beyond
one intersection). Distances are to the ego's next stop line; the signal part is the ego's own link at
that signal — time its current state lasts, red/yellow/green one-hot, time to its next green — instead
of the 8-phase one-hot of the paper's single program. Pure Python."""

from __future__ import annotations

from dataclasses import dataclass

from ars_workers.platoon.observation import ObservationLayout
from ars_workers.route.signal_plan import LINK_CLASSES


@dataclass(frozen=True)
class RouteObservationLayout(ObservationLayout):
    """Same positions as the paper's up to the signal part: ego (distance, speed), HDV i (distance to the
    ego's next stop line, speed), the leader terms, the time the ego's link keeps its state."""

    @property
    def signal_phase(self) -> slice:  # red, yellow, green one-hot of the ego's link
        return slice(self.leader_gap + 4, self.leader_gap + 4 + len(LINK_CLASSES))

    @property
    def time_to_green(self) -> int:
        return self.signal_phase.stop

    @property
    def dim(self) -> int:
        return self.time_to_green + 1

    def names(self) -> list[str]:
        names = ["ego_distance_to_next_stop_line", "ego_speed"]
        for i in range(1, self.hdvs + 1):
            names += [f"hdv{i}_distance_to_next_stop_line", f"hdv{i}_speed"]
        names += ["leader_gap", "leader_speed_diff", "leader_accel_diff", "link_state_remaining_time"]
        return names + ["link_red", "link_yellow", "link_green", "time_to_next_green"]
