"""PlatoonEnv: the paper's MDP (Section III) on one private libsumo simulation and one track.

The ego CAV leads n IDM cars through fixed-time signals: the paper's intersection, a corridor or a user's
network, each a track (`platoon.track`), which says where a car is along its trip, which signal is next,
the demand and what GLOSA aims at. `reset(seed)` pre-loads background traffic for t_p ~ U(preload) s,
then inserts the platoon; `step(ã)` holds the policy's acceleration for one decision interval, applying
a = min(ã, a_IDM) every SUMO step (eq. 12–13). Energy, delay, the rewards and the faults are the env's.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.config import Config
from ars_workers.platoon import accounting, contexts, demand
from ars_workers.platoon import scenario as scenario_mod
from ars_workers.platoon import track as track_mod
from ars_workers.platoon.accounting import VehicleLedger
from ars_workers.platoon.ego_control import ego_acceleration
from ars_workers.platoon.idm import idm_acceleration
from ars_workers.platoon.simulation import Simulation

EGO_ID = "cav"
# Warm slot w of `workers.prewarmed_states` takes its pre-load from this seed + w; only training
# episodes use warm slots, so no evaluation episode ever starts from a training pre-load.
PREWARM_SEED_BASE = 50_000
# idm: the ARS ego's null action (ã = +∞, so a = a_IDM of eq. 1–2 with the stop-line rule): the IDM row.
# sumo_idm: the ego driven by SUMO's own IDM instead (its own junction logic and integration).
EGO_MODES = ("policy", "idm", "glosa", "sumo_idm")
# Observation fill values for a platoon HDV (eq. 5): before it departs it reports (0, 0); after it has
# crossed the stop line it reports (L, V_max), i.e. "at the line, at free speed".


def depart_speed_arg(depart_speed: str | float) -> str:
    """`scenario.platoon.depart_speed` as SUMO's departSpeed attribute."""
    return depart_speed if isinstance(depart_speed, str) else repr(float(depart_speed))


def hdv_id(i: int) -> str:
    return f"hdv{i}"


def platoon_ids(members: tuple[str, ...]) -> list[str]:
    """Vehicle ids front to back: the lead CAV is `cav`, a later CAV at position i `cav<i>`, a human car
    at position i `hdv<i>` (so the paper's 1+n platoon keeps cav, hdv1 … hdvn)."""
    return [EGO_ID if i == 0 else f"cav{i}" if m == "C" else hdv_id(i) for i, m in enumerate(members)]


@dataclass
class _Episode:
    seed: int
    preload_s: float
    ego_mode: str
    vehicles: list[VehicleLedger]
    cap_time: float
    overrides: int = 0
    emergency_brakes: int = 0
    teleports: int = 0
    collisions: int = 0
    sumo_steps: int = 0
    decisions: int = 0
    ended_by: str = ""
    reward_sum: float = 0.0
    last_command: dict[str, float] = field(default_factory=dict)  # per CAV: its last speed command
    last_accel_cmd: float = 0.0
    records: list[dict[str, float]] | None = field(default=None)
    decision_records: list[dict[str, Any]] | None = field(default=None)


class PlatoonEnv:
    """One SUMO simulation of the 1+n platoon on one track; one instance per process (libsumo's limit)."""

    ego_modes = EGO_MODES  # DrivesBaselines: the rule-based controllers drive the ego at reset

    def __init__(self, config: Config, *, cache_dir: Path | None = None, record_steps: bool = False):
        self.session = Simulation(config)
        self._sim = self.session.sim
        self.backend = config.workers.backend
        self.config = config
        sc = config.scenario
        self.dt = sc.step_length
        self.substeps = max(1, round(config.mdp.decision_interval / self.dt))
        self.vmax = sc.speed_limit
        self._set_members(sc.platoon.members())
        # the local state's HDV slots (n for the paper); with contexts.hdvs, the largest platoon's
        self.group_size = max(len(g) for g in self._groups)
        self._scenario = sc  # the episode's scenario: the config's, or its drawn context (contexts.apply)
        self._context: dict[str, Any] = {}
        self.track = track_mod.build(config, self._sim, self.group_size, cache_dir)
        self.layout = self.track.layout
        self.lane_length = self.track.trip_length  # the distance the platoon's trip is accounted over
        self.observation_names = self.layout.names()
        self.obs_dim = self.layout.dim
        self.record_steps = record_steps
        self.record_decisions = False  # one record per decision step, for the MCAP rollout logs
        self._ep: _Episode | None = None
        self._crossed: set[str] = set()  # CAVs past their (last) stop line: the policy no longer drives them
        self._arrived: set[str] = set()  # CAVs SUMO has taken out of the network
        # A broken file can crash libsumo (and with it this process); SUMO's own binary tries it first.
        scenario_mod.preflight(self.files, self.session.args(self.files, 0))
        self._fuel_wh_per_g = sc.vehicles.fuel_wh_per_g()
        self._grid_co2_g_per_wh = sc.vehicles.grid_co2_g_per_kwh / 1000.0
        self._idm = dict(
            accel=sc.idm.accel, decel=sc.idm.decel, tau=sc.idm.tau, min_gap=sc.idm.min_gap, delta=sc.idm.delta
        )

    def _set_members(self, members: tuple[str, ...]) -> None:
        """The platoon, front to back ('C' or 'H'): its vehicle ids, each CAV (its index in the platoon)
        and the human cars it observes (those behind it up to the next CAV)."""
        self.n = len(members) - 1  # cars behind the lead
        self.vehicle_ids = platoon_ids(members)
        self.cav_index = [i for i, m in enumerate(members) if m == "C"]
        self.cav_ids = [self.vehicle_ids[i] for i in self.cav_index]
        self._groups = [list(range(c + 1, (self.cav_index + [len(members)])[j + 1]))
                        for j, c in enumerate(self.cav_index)]

    # ------------------------------------------------------------------ lifecycle
    @property
    def files(self) -> Any:
        """The scenario files SUMO loads this episode (the track's)."""
        return self.track.files

    @property
    def simulation(self) -> Any:
        """The libsumo (or TraCI) module this env drives, for code that reads SUMO directly (benchmarks)."""
        return self._sim

    @property
    def share_preload(self) -> bool:
        """Whether episodes with the same pre-load restore its saved state (see Simulation.preload)."""
        return self.session.share_preload

    @share_preload.setter
    def share_preload(self, value: bool) -> None:
        self.session.share_preload = value

    def load_simulation(self, seed: int) -> None:
        """(Re)load the scenario in this process's simulation, seeded: the first step of every episode."""
        self.session.load(self.track.files, seed)

    def add_background(self, a: demand.Arrival) -> None:
        """Insert one background arrival, as every episode does (also used by the raw-SUMO benchmark)."""
        self.track.add_background(a)

    def close(self) -> None:
        self.session.close()

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int, ego_mode: str = "policy") -> np.ndarray:
        """Start an episode: pre-load, insert the platoon, return the first observation."""
        if ego_mode not in EGO_MODES:
            raise ValueError(f"ego_mode must be one of {EGO_MODES}, got {ego_mode!r}")
        sim, track = self._sim, self.track
        self._enter_context(seed)
        sc = self._scenario
        # warm pre-load slots are for training episodes only: evaluation never reuses a training pre-load
        warm = self.config.workers.prewarmed_states if self.config.seeds.which(seed) == "train" else 0
        preload_seed = seed if not warm else PREWARM_SEED_BASE + seed % warm
        preload_rng, preload_demand_rng = demand.episode_rngs(preload_seed)
        preload = demand.preload_time(preload_rng, sc)
        until = preload + self.config.mdp.horizon
        arrivals = track.background(preload_demand_rng, until, "bg")
        if warm:  # the pre-load is slot (seed mod P)'s; what arrives after t_p is still this seed's own
            later = track.background(demand.episode_rngs(seed)[1], until, "bgx")
            arrivals = [a for a in arrivals if a.depart <= preload] + [a for a in later if a.depart > preload]
        begin = sc.begin  # the episode's clock starts here: the generated demand with it
        arrivals = [dataclasses.replace(a, depart=a.depart + begin) for a in arrivals] if begin else arrivals
        preload_end = begin + preload
        self.session.preload(track.files, seed, (preload_seed, preload, *self._context.values()), preload,
                             [a for a in arrivals if a.depart <= preload_end], track.add_background)
        t0 = sim.simulation.getTime()  # a car added now for this time is inserted by the next step, on time
        # arrivals at the platoon's entry due while it enters queue behind it (platoon integrity)
        arrivals = track.hold_back(arrivals, t0, t0 + (self.n + 1) * sc.platoon.headway)
        for a in arrivals:
            if a.depart > preload_end:
                track.add_background(a)
        vehicles = [self._insert(i, vid, t0 + i * sc.platoon.headway, ego_mode)
                    for i, vid in enumerate(self.vehicle_ids)]
        self._ep = _Episode(
            seed=seed, preload_s=preload, ego_mode=ego_mode, vehicles=vehicles,
            cap_time=t0 + self.config.mdp.horizon, records=[] if self.record_steps else None,
            decision_records=[] if self.record_decisions else None,
        )
        self._crossed, self._arrived = set(), set()
        while self._current().vehicles[0].depart is None and not self._current().ended_by:
            self._sim_step([math.inf] * len(self.cav_ids))
        return self._observe()

    def _insert(self, i: int, vid: str, depart: float, ego_mode: str) -> VehicleLedger:
        """Add platoon car `i` to SUMO for `depart`, and open its ledger."""
        sc = self._scenario
        vtype = ("cav_idm" if ego_mode == "sumo_idm" else "cav") if i in self.cav_index else "hdv"
        self._sim.vehicle.add(
            vid, self.track.platoon_route, typeID=vtype, depart=repr(depart),
            departLane=self.track.platoon_depart_lane(), departPos="base",
            departSpeed=depart_speed_arg(sc.platoon.depart_speed),
        )
        ledger = VehicleLedger(vid, depart, scenario_mod.powertrain(sc, vtype))
        if ledger.powertrain == "combustion":
            ledger.idle_fuel_g_per_s, ledger.idle_co2_g_per_s = scenario_mod.idle_emission(sc, vtype)
        return ledger

    def _enter_context(self, seed: int) -> None:
        """Draw episode `seed`'s context (scenario.contexts): the platoon here, the signal files in the track."""
        base = self.config.scenario
        self._context = contexts.draw(seed, base)
        if self._context:
            self._scenario = contexts.apply(base, self._context)
            self._set_members(self._scenario.platoon.members())
        self.track.start_episode(self._scenario, self._context)

    @property
    def _ego_crossed(self) -> bool:
        return EGO_ID in self._crossed

    @property
    def _ego_arrived(self) -> bool:
        return EGO_ID in self._arrived

    def _current(self) -> _Episode:
        """The episode reset() started (the simulation-side helpers run only inside one)."""
        if self._ep is None:
            raise RuntimeError("no episode: call reset() first")
        return self._ep

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, dict[str, Any]]:
        """Hold ã = `action` (clipped to [a_min, a_max]) for one decision interval: a float, or one per
        CAV (in platoon order) when the platoon has several."""
        ep = self._ep
        if ep is None or ep.ended_by:
            raise RuntimeError("step() called before reset() or after the episode ended")
        if not self.session.holds_this():
            raise RuntimeError("another env in this process reloaded the libsumo simulation during this episode: "
                               "one episode at a time per process (a second env can use workers.backend: traci)")
        a_tildes = self._a_tildes(ep, action)
        for _ in range(self.substeps):
            self._sim_step(a_tildes)
            if ep.ended_by:
                break
        ep.decisions += 1
        done = bool(ep.ended_by)
        mdp = self.config.mdp
        reward = accounting.decision_reward(mdp, ep.vehicles, self.vmax)  # the reward: see accounting
        info: dict[str, Any] = {}
        if done:
            episodic, info = self._episode_info()
            reward = accounting.final_reward(mdp, ep.vehicles, reward, episodic, self.lane_length, self.vmax)
        ep.reward_sum += reward
        obs = self._observe()
        if ep.decision_records is not None:
            ep.decision_records.append(self._decision_record(obs, a_tildes[0], reward))
        if done:
            info["return"] = ep.reward_sum
            if ep.decision_records is not None:
                info["decision_records"] = ep.decision_records
        return obs, reward, done, info

    def _a_tildes(self, ep: _Episode, action: Any) -> list[float]:
        """Each CAV's ã this decision: the policy's (plus GLOSA's for a residual policy), or the baseline's."""
        mdp = self.config.mdp
        actions = [action] if len(self.cav_ids) == 1 and np.ndim(action) == 0 else list(np.ravel(action))
        if len(actions) != len(self.cav_ids):
            raise ValueError(f"step() needs {len(self.cav_ids)} actions (one per CAV), got {len(actions)}")
        a_tildes = []
        for vid, act in zip(self.cav_ids, actions, strict=True):
            if ep.ego_mode == "idm":
                act = math.inf  # the null action: the ego is the Python IDM of eq. 1–2
            elif ep.ego_mode == "glosa":
                act = self._glosa_action(self._vehicle(vid))
            elif ep.ego_mode == "policy" and mdp.base_controller == "glosa":
                act = self._glosa_action(self._vehicle(vid)) + act  # residual policy: θ = 0 is GLOSA
            a_tildes.append(float(np.clip(act, mdp.a_min, mdp.a_max)) if not math.isnan(act) else mdp.a_min)
        return a_tildes

    def _vehicle(self, vid: str) -> VehicleLedger:
        return self._current().vehicles[self.vehicle_ids.index(vid)]

    def _glosa_action(self, veh: VehicleLedger) -> float:
        """IDM acceleration of CAV `veh` towards the track's GLOSA advisory speed (held for the decision
        interval); +∞ (IDM alone) with no signal ahead."""
        v_adv = self.track.glosa_speed(veh)
        if v_adv is None:
            return math.inf
        return idm_acceleration(self._sim.vehicle.getSpeed(veh.vid), v_adv, None, 0.0, **self._idm)

    def _decision_record(self, obs: np.ndarray, a_tilde: float, reward: float) -> dict[str, Any]:
        """What the MCAP step channel carries, taken from the observation just made (the lead's, when
        several CAVs each observe their own part of the platoon); the track adds its part."""
        ep = self._current()
        ego = ep.vehicles[0]
        applied = self._sim.vehicle.getAcceleration(EGO_ID) if ego.active and not self._ego_arrived else 0.0
        at = self.layout
        lead = obs[0] if obs.ndim == 2 else obs
        if obs.ndim == 2:
            # every car as the state reports a human car's slot (the track may redraw positions)
            slots = self.track.hdv_slots(ego, ep.vehicles)
            vehicles = [{"id": veh.vid, "position": pos, "speed": speed, "energy_wh": veh.energy_wh}
                        for veh, (pos, speed) in zip(ep.vehicles, slots, strict=True)]
        else:
            vehicles = [{"id": ego.vid, "position": self.lane_length - lead[at.ego_distance],
                         "speed": lead[at.ego_speed], "energy_wh": ego.energy_wh}]
            for i, veh in enumerate(ep.vehicles[1:], start=1):
                vehicles.append({"id": veh.vid, "position": lead[at.hdv_position(i)],
                                 "speed": lead[at.hdv_speed(i)], "energy_wh": veh.energy_wh})
        record = {
            "sim_time": self._sim.simulation.getTime(), "ego_distance": lead[at.ego_distance],
            "ego_speed": lead[at.ego_speed],
            "ego_accel": applied, "policy_accel": a_tilde, "accel_commanded": ep.last_accel_cmd,
            "accel_applied": applied,
            "vehicles": vehicles, "signal_phase": int(np.argmax(lead[at.signal_phase])),
            "signal_remaining": lead[at.signal_remaining],
            "reward": reward,
        }
        self.track.decorate_record(record, obs, ep.vehicles, self._arrived)
        return record

    # ------------------------------------------------------------------ one SUMO step
    def _command_ego(self, a_tilde: float, link_state: str, vid: str = EGO_ID) -> dict[str, float] | None:
        """Apply a = min(ã, a_IDM) (`ego_control`) to CAV `vid` as a speed command; returns the step record."""
        sim = self._sim
        ep = self._current()
        mdp = self.config.mdp
        v = sim.vehicle.getSpeed(vid)
        last = ep.last_command.get(vid)
        if last is not None and abs(v - last) > 1e-6:
            ep.overrides += 1  # SUMO's safety layer changed what we commanded last step
        leader = sim.vehicle.getLeader(vid, mdp.chi.x)
        gap = None if not leader or not leader[0] else leader[1] + self.config.scenario.idm.min_gap
        dv = v - (sim.vehicle.getSpeed(leader[0]) if leader and leader[0] else 0.0)
        d = self.track.to_line(self._vehicle(vid))
        vmax = self.track.free_speed(vid)
        a_idm, a = ego_acceleration(a_tilde, v, vmax, gap, dv, d, link_state, mdp, self._idm)
        v_cmd = min(max(v + a * self.dt, 0.0), vmax)
        sim.vehicle.setSpeed(vid, v_cmd)
        ep.last_command[vid] = v_cmd
        if vid != EGO_ID:
            return None
        ep.last_accel_cmd = a
        if ep.records is None:
            return None
        return {"d": -1.0 if d is None else d, "v": v, "a_tilde": a_tilde, "a_idm": a_idm, "a_cmd": a}

    def _sim_step(self, a_tildes: list[float]) -> None:
        """One SUMO step with each CAV's ã (platoon order)."""
        sim = self._sim
        ep = self._current()
        link_state = self.track.link_state(ep.vehicles[0])
        record = None
        for index, vid, a_tilde in zip(self.cav_index, self.cav_ids, a_tildes, strict=True):
            cav = ep.vehicles[index]
            if ep.ego_mode != "sumo_idm" and cav.depart is not None and vid not in self._arrived:
                commanded = self._command_ego(a_tilde, link_state if index == 0 else self.track.link_state(cav), vid)
                record = commanded if index == 0 else record
        departed = [v.vid for v in ep.vehicles if v.depart is not None]
        self.track.keep_lanes(departed, entering=len(departed) < len(ep.vehicles))
        sim.simulationStep()
        ep.sumo_steps += 1
        now = sim.simulation.getTime()
        arrived_now = sim.simulation.getArrivedIDList()
        for index, vid in zip(self.cav_index, self.cav_ids, strict=True):
            if ep.vehicles[index].depart is not None and vid in arrived_now:
                self._arrived.add(vid)
        departed_now = sim.simulation.getDepartedIDList()
        entering = any(v.depart is None and v.vid not in departed_now for v in ep.vehicles)
        self.track.requeue_entrants(departed_now, self.vehicle_ids, entering)
        self._account(now, link_state, set(departed_now))
        # Registered after accounting: like SUMO's battery device, energy counts from the step after
        # insertion (the insertion step's value is a nominal one at the depart speed).
        for vid in departed_now:
            for veh in ep.vehicles:
                if veh.vid == vid:
                    veh.depart = sim.vehicle.getDeparture(vid)
                    # distance counts from the lane start (its front is inserted `length` in): Σ Δx = L
                    veh.last_pos = self.track.start_distance(vid)
                    veh.step_distance += veh.last_pos
                    if veh.powertrain != "electric":  # SUMO's emission output counts the insertion step
                        self._meter(veh)
        if record is not None and ep.records is not None and not self._ego_arrived:
            record.update(t=now, v_applied=sim.vehicle.getSpeed(EGO_ID), a_applied=sim.vehicle.getAcceleration(EGO_ID))
            ep.records.append(record)
        self._check_faults()
        if not ep.ended_by:
            if all(v.cross is not None and v.window_closed for v in ep.vehicles):
                ep.ended_by = "crossed"
            elif now >= ep.cap_time - 1e-9:
                ep.ended_by = "horizon"

    def _account(self, now: float, link_state: str, departed_now: set[str]) -> None:
        """Integrate each active platoon vehicle's energy (Wh/s × Δt) and detect stop-line crossings;
        `departed_now`: the cars SUMO inserted in this step (their wait ended with it)."""
        sim = self._sim
        ep = self._current()
        decel_limit = self.config.scenario.idm.decel
        window = self.config.mdp.window_after_line
        meter_delay = self.config.mdp.meter_after_line > 0
        arrived = set(sim.simulation.getArrivedIDList()) if window > 0 else set()
        for veh in ep.vehicles:
            if veh.cross is None and now > veh.scheduled_depart:
                veh.step_time += min(self.dt, now - veh.scheduled_depart)
                if veh.depart is None and veh.vid not in departed_now:  # waiting upstream: a combustion car idles
                    veh.meter_queue(min(self.dt, now - veh.scheduled_depart), self._fuel_wh_per_g)
            if veh.cross is not None and veh.metered:  # past the line, still inside the energy window
                if veh.vid in arrived:
                    veh.window_closed = True
                    continue
                self._meter(veh)
                past = sim.vehicle.getDistance(veh.vid) - veh.odometer_at_cross
                if meter_delay:  # its time and distance past the line, for the delay (and DR's steps)
                    veh.step_time += self.dt
                    veh.step_distance += past - veh.after_line_m
                    veh.after_line_s += self.dt
                    veh.after_line_m = past
                if past >= window:
                    self._close_window(veh)
                continue
            if not veh.active:
                continue
            self._meter(veh)
            if sim.vehicle.getAcceleration(veh.vid) < -decel_limit - 1e-6:
                ep.emergency_brakes += 1
            veh.count_stop(sim.vehicle.getSpeed(veh.vid), self.dt)
            if self.track.advance(veh, now):
                veh.cross = now
                veh.cross_signal = link_state
                veh.odometer_at_cross = sim.vehicle.getDistance(veh.vid)
                if window <= 0:
                    self._close_window(veh)
                if veh.vid in self.cav_ids:
                    self._crossed.add(veh.vid)

    def _meter(self, veh: VehicleLedger) -> None:
        """Add this SUMO step's energy of `veh`: an electric car's from SUMO's energy model (Wh/s), a
        combustion car's fuel and CO2 from its emission model (mg/s), the fuel valued at its heating value."""
        sim, dt = self._sim, self.dt
        if veh.powertrain == "electric":
            energy = sim.vehicle.getElectricityConsumption(veh.vid) * dt
            veh.meter(energy, 0.0, energy * self._grid_co2_g_per_wh)
        else:
            fuel = sim.vehicle.getFuelConsumption(veh.vid) * dt / 1000.0
            veh.meter(fuel * self._fuel_wh_per_g, fuel, sim.vehicle.getCO2Emission(veh.vid) * dt / 1000.0)

    def _close_window(self, veh: VehicleLedger) -> None:
        """End of the energy window: read SUMO's battery device there (the accounting check of an
        electric car)."""
        sim = self._sim
        veh.window_closed = True
        if veh.powertrain != "electric":
            return
        consumed = float(sim.vehicle.getParameter(veh.vid, "device.battery.totalEnergyConsumed"))
        regenerated = float(sim.vehicle.getParameter(veh.vid, "device.battery.totalEnergyRegenerated"))
        veh.battery_wh = consumed - regenerated

    def _check_faults(self) -> None:
        sim = self._sim
        ep = self._current()
        ids = {v.vid for v in ep.vehicles}
        if sim.simulation.getCollidingVehiclesNumber():
            if ids & set(sim.simulation.getCollidingVehiclesIDList()):
                ep.collisions += 1
                ep.ended_by = ep.ended_by or "collision"
        if sim.simulation.getStartingTeleportNumber():
            if ids & set(sim.simulation.getStartingTeleportIDList()):
                ep.teleports += 1
                ep.ended_by = ep.ended_by or "teleport"

    # ------------------------------------------------------------------ observation and info
    def _observe(self) -> np.ndarray:
        """State of eq. 3–11 (see `observation_names`): the lead CAV's, or one row per CAV when the platoon
        has several (each about itself and the human cars behind it up to the next CAV)."""
        rows = [self._observe_cav(index, group) for index, group in zip(self.cav_index, self._groups, strict=True)]
        return rows[0] if len(rows) == 1 else np.stack(rows)

    def _observe_cav(self, index: int, group: list[int]) -> np.ndarray:
        sim, at, ep = self._sim, self.layout, self._current()
        obs = np.zeros(at.dim)
        cav = ep.vehicles[index]
        if cav.active:
            d = self.track.to_line(cav)
            obs[at.ego_distance] = 0.0 if d is None else d
            obs[at.ego_speed] = sim.vehicle.getSpeed(cav.vid)
        elif cav.cross is not None:
            obs[at.ego_distance], obs[at.ego_speed] = 0.0, self.vmax
        slots = [ep.vehicles[g] for g in group] + [None] * (self.group_size - len(group))
        for i, (position, speed) in enumerate(self.track.hdv_slots(cav, slots), start=1):
            obs[at.hdv_position(i)], obs[at.hdv_speed(i)] = position, speed
        self._fill_leader(obs, cav.vid, cav.active)
        self.track.fill_signal(obs, cav)
        return obs

    def _fill_leader(self, obs: np.ndarray, vid: str, on_road: bool) -> None:
        """Eq. 7–9: gap, speed and acceleration differences to the car ahead of `vid` (χ when none)."""
        sim, at, mdp = self._sim, self.layout, self.config.mdp
        leader = sim.vehicle.getLeader(vid, mdp.chi.x) if on_road else None
        if leader and leader[0]:
            obs[at.leader_gap] = leader[1] + self.config.scenario.idm.min_gap
            obs[at.leader_speed_diff] = sim.vehicle.getSpeed(leader[0]) - obs[at.ego_speed]
            obs[at.leader_accel_diff] = sim.vehicle.getAcceleration(leader[0]) - sim.vehicle.getAcceleration(vid)
        else:
            obs[at.leader_gap], obs[at.leader_speed_diff], obs[at.leader_accel_diff] = mdp.chi.x, mdp.chi.v, mdp.chi.a

    def _episode_info(self) -> tuple[float, dict[str, Any]]:
        """Per-vehicle e_i, d_i (eq. 14–15) and the episode totals; returns (ER reward, info)."""
        ep = self._current()
        end = self._sim.simulation.getTime()
        reward, rows = accounting.episode_rows(self.config.mdp, ep.vehicles, end, self.lane_length, self.vmax)
        count = len(rows)
        info = {
            "env_seed": ep.seed,
            "preload_s": ep.preload_s,
            "ego_mode": ep.ego_mode,
            "ended_by": ep.ended_by,
            "vehicles": rows,
            "energy_total_wh": sum(r["energy_wh"] for r in rows),
            "energy_per_vehicle_wh": sum(r["energy_wh"] for r in rows) / count,
            "fuel_per_vehicle_g": sum(r["fuel_g"] for r in rows) / count,
            "co2_per_vehicle_g": sum(r["co2_g"] for r in rows) / count,
            "delay_per_vehicle_s": sum(r["delay_s"] for r in rows) / count,
            "stops_per_vehicle": sum(r["stops"] for r in rows) / count,
            "stopped_per_vehicle_s": sum(r["stopped_s"] for r in rows) / count,
            "sumo_overrides": ep.overrides,
            "emergency_brakes": ep.emergency_brakes,
            "teleports": ep.teleports,
            "collisions": ep.collisions,
            "sumo_steps": ep.sumo_steps,
            "decisions": ep.decisions,
        }
        if len(self.cav_ids) > 1:
            info["cavs"] = list(self.cav_ids)
        if self._context:
            info["context"] = dict(self._context)
        if ep.records is not None:
            info["records"] = ep.records
        self.track.add_episode_info(info, ep.vehicles)
        return reward, info
