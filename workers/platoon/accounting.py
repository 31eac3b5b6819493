"""Episode accounting of the platoon and the reward (paper eq. 14–16): each vehicle's ledger (energy,
delay, the per-decision increments) and every reward the MDP pays, read top to bottom in one place.
Pure Python: the env fills the ledgers from SUMO each step; nothing here calls SUMO.

e_i is in `mdp.energy_unit`: Wh (an electric car's battery energy, a combustion car's fuel energy) or g of CO2.

- `episodic` (ER, the paper's): 0 every decision, R = Σ_i −ω1·e_i − ω2·d_i at the end.
- `distributed` (DR): the same sum paid as it accrues — per decision Σ_i −ω1·Δe_i − ω2·(Δt_i − Δx_i/V_max);
  at a cut the free-flow time of the distance still to go is credited, so Σ DR = ER exactly.
- `distributed_distance`: the literal reading of the paper's distance term, Σ_i −ω1·Δe_i + ω2·Δx_i/V_max.
Every reward charges ω2 · `mdp.incomplete_delay_penalty` per vehicle not across at a cut.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ars_dist.config import Mdp

STOP_SPEED = 0.1  # m/s: below it after having moved, a vehicle has stopped
MOVING_SPEED = 1.0  # m/s: "having moved" — so creeping up to a red light is one stop, not several


@dataclass
class VehicleLedger:
    """Episode accounting of one platoon vehicle."""

    vid: str
    scheduled_depart: float  # t_0 of eq. 15: the platoon's start + i·headway, so insertion waits are delay
    powertrain: str = "electric"  # or combustion: energy_wh is then the fuel's heating value
    depart: float | None = None  # when SUMO actually inserted it
    cross: float | None = None
    energy_wh: float = 0.0
    fuel_g: float = 0.0
    co2_g: float = 0.0
    # a combustion car idles while it waits upstream to be inserted: SUMO's idle rate (g/s), and what it burned
    idle_fuel_g_per_s: float = 0.0
    idle_co2_g_per_s: float = 0.0
    queued_fuel_g: float = 0.0
    battery_wh: float | None = None
    cross_signal: str = ""
    stops: int = 0
    stopped_s: float = 0.0  # time standing (below STOP_SPEED) on the road before its stop line
    moving: bool = False
    window_closed: bool = False  # past the energy window (mdp.energy_after_line beyond the stop line)
    odometer_at_cross: float = 0.0
    after_line_s: float = 0.0  # with mdp.meter_after_line: seconds and metres metered past the last stop line
    after_line_m: float = 0.0
    # per decision step, for the distributed rewards
    step_energy_wh: float = 0.0
    step_co2_g: float = 0.0
    last_pos: float = 0.0
    step_distance: float = 0.0
    step_time: float = 0.0  # time since its scheduled departure spent before the stop line

    @property
    def active(self) -> bool:
        return self.depart is not None and self.cross is None

    @property
    def metered(self) -> bool:
        """Inside its energy window: departed, not yet past the window's end."""
        return self.depart is not None and not self.window_closed

    def meter(self, energy_wh: float, fuel_g: float, co2_g: float) -> None:
        """Add one SUMO step's energy, fuel and CO2 (to the episode and to this decision step)."""
        self.energy_wh += energy_wh
        self.step_energy_wh += energy_wh
        self.fuel_g += fuel_g
        self.co2_g += co2_g
        self.step_co2_g += co2_g

    def meter_queue(self, seconds: float, fuel_wh_per_g: float) -> None:
        """Add `seconds` of idling before its insertion (a car SUMO has not inserted yet burns no fuel there)."""
        fuel = self.idle_fuel_g_per_s * seconds
        self.meter(fuel * fuel_wh_per_g, fuel, self.idle_co2_g_per_s * seconds)
        self.queued_fuel_g += fuel

    def energy_term(self, unit: str) -> float:
        """e_i of eq. 14 in `mdp.energy_unit`: Wh or grams of CO2."""
        return self.co2_g if unit == "co2_g" else self.energy_wh

    def step_energy_term(self, unit: str) -> float:
        return self.step_co2_g if unit == "co2_g" else self.step_energy_wh

    def count_stop(self, speed: float, dt: float) -> None:
        """One SUMO step of `dt` s at `speed`: a new stop after having moved, and the time standing."""
        if speed < STOP_SPEED:
            self.stopped_s += dt
            if self.moving:
                self.stops += 1
                self.moving = False
        elif speed >= MOVING_SPEED:
            self.moving = True


def decision_reward(mdp: Mdp, vehicles: Sequence[VehicleLedger], vmax: float) -> float:
    """What a decision step pays before any end-of-episode term (0 for ER); then starts the next step's
    increments (zeroed after use, not before: what accrued in reset(), the ego's insertion, counts in step one)."""
    w, unit = mdp.weights, mdp.energy_unit
    if mdp.reward == "distributed":
        # Σ over the episode: −ω1·e_i − ω2·(t_f − t_0 − L/V_max), the episodic return, paid as it accrues
        reward = sum(-w.energy * v.step_energy_term(unit) - w.delay * (v.step_time - v.step_distance / vmax)
                     for v in vehicles)
    elif mdp.reward == "distributed_distance":
        reward = sum(-w.energy * v.step_energy_term(unit) + w.delay * v.step_distance / vmax for v in vehicles)
    else:
        reward = 0.0
    for veh in vehicles:
        veh.step_energy_wh = 0.0
        veh.step_co2_g = 0.0
        veh.step_distance = 0.0
        veh.step_time = 0.0
    return reward


def final_reward(mdp: Mdp, vehicles: Sequence[VehicleLedger], paid: float, episodic: float, lane_length: float,
                 vmax: float) -> float:
    """The last decision's reward: ER's whole return, or the distributed rewards' `paid` plus their cut terms."""
    if mdp.reward == "episodic":
        return episodic
    w = mdp.weights
    uncrossed = [v for v in vehicles if v.cross is None]
    paid -= w.delay * mdp.incomplete_delay_penalty * len(uncrossed)
    if mdp.reward == "distributed" and mdp.cut_delay == "paper":
        # eq. 15 at a cut subtracts the whole free-flow time L/V_max from the time spent; the steps
        # credited only the distance covered, so the rest is credited here (`remaining`: the steps'
        # charge — time less the free-flow time of the distance covered — is already the delay)
        paid += w.delay * sum(lane_length - v.last_pos for v in uncrossed) / vmax
    return paid


def episode_rows(mdp: Mdp, vehicles: Sequence[VehicleLedger], end: float, lane_length: float,
                 vmax: float) -> tuple[float, list[dict[str, Any]]]:
    """Per-vehicle e_i and d_i (eq. 14–15) and the episodic return R = Σ_i −ω1·e_i − ω2·d_i (eq. 16)."""
    free_flow = lane_length / vmax
    rows: list[dict[str, Any]] = []
    reward = 0.0
    for veh in vehicles:
        crossed = veh.cross is not None
        cross = veh.cross if veh.cross is not None else end
        if crossed or mdp.cut_delay == "paper":
            # eq. 15 from the scheduled departure (a car that waits to be inserted is delayed by that wait); at a
            # cut with `paper`, the time so far less the whole route's free-flow time (config-checked not to pay)
            delay = cross - veh.scheduled_depart - free_flow + (0.0 if crossed else mdp.incomplete_delay_penalty)
            # with mdp.meter_after_line, the time past the line against V_max over the metres it covered there
            delay += veh.after_line_s - veh.after_line_m / vmax
        else:
            # `remaining`: as if it drove the rest at free flow from the cut on, so it is charged its time so far
            # less the free-flow time of only the distance it covered (`last_pos`, free-flow metres) — never
            # negative, never a pay for not crossing
            delay = max(0.0, end - veh.scheduled_depart - veh.last_pos / vmax) + mdp.incomplete_delay_penalty
        reward += -mdp.weights.energy * veh.energy_term(mdp.energy_unit) - mdp.weights.delay * delay
        rows.append({
            "id": veh.vid, "energy_wh": veh.energy_wh, "delay_s": delay, "depart_s": veh.depart,
            "powertrain": veh.powertrain, "fuel_g": veh.fuel_g, "co2_g": veh.co2_g,
            "queued_fuel_g": veh.queued_fuel_g,
            "scheduled_depart_s": veh.scheduled_depart,
            "cross_s": cross, "crossed": crossed, "battery_wh": veh.battery_wh,
            "cross_signal": veh.cross_signal, "stops": veh.stops, "stopped_s": veh.stopped_s,
        })
    return reward, rows
