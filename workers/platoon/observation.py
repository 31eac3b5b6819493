"""The state vector of paper eq. 3–11 for a 1+n platoon, as named positions: the one place that knows
where each quantity sits, for the env that fills it, the decision log that reads it and the benchmark
that sizes it. Pure Python: the driver may import it without SUMO."""

from __future__ import annotations

from dataclasses import dataclass

SIGNAL_PHASES = 8  # the fixed-time program's phases (one-hot, eq. 11)


@dataclass(frozen=True)
class ObservationLayout:
    hdvs: int

    ego_distance = 0  # to the stop line (m), eq. 3
    ego_speed = 1  # eq. 4

    def hdv_position(self, i: int) -> int:
        """Lane position of HDV i (1-based, eq. 5)."""
        return 2 * i

    def hdv_speed(self, i: int) -> int:
        """Speed of HDV i (1-based, eq. 6)."""
        return 2 * i + 1

    @property
    def leader_gap(self) -> int:  # eq. 7–9: the car ahead of the ego (or χ when there is none)
        return 2 + 2 * self.hdvs

    @property
    def leader_speed_diff(self) -> int:
        return self.leader_gap + 1

    @property
    def leader_accel_diff(self) -> int:
        return self.leader_gap + 2

    @property
    def signal_remaining(self) -> int:  # eq. 10: time to the signal's next switch
        return self.leader_gap + 3

    @property
    def signal_phase(self) -> slice:  # eq. 11: one-hot of the current phase
        return slice(self.leader_gap + 4, self.leader_gap + 4 + SIGNAL_PHASES)

    @property
    def dim(self) -> int:
        return self.leader_gap + 4 + SIGNAL_PHASES

    def names(self) -> list[str]:
        names = ["ego_distance_to_stop_line", "ego_speed"]
        for i in range(1, self.hdvs + 1):
            names += [f"hdv{i}_lane_position", f"hdv{i}_speed"]
        names += ["leader_gap", "leader_speed_diff", "leader_accel_diff", "signal_remaining_time"]
        return names + [f"signal_phase_{p}" for p in range(SIGNAL_PHASES)]


def observation_names(hdvs: int) -> list[str]:
    """The state vector's layout (eq. 3–11), in order."""
    return ObservationLayout(hdvs).names()
