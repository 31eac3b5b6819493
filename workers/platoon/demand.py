"""Background demand: seeded Poisson arrivals per movement, drawn with numpy from the episode seed.

Drawing the departures ourselves (instead of SUMO flows) keeps all randomness in one seeded stream,
identical across libsumo and TraCI, and lets a saved pre-load state replay bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ars_dist.config import Scenario
from ars_workers.platoon.scenario import APPROACHES, TURNS


@dataclass(frozen=True)
class Arrival:
    depart: float
    vid: str
    route: str


def episode_rngs(seed: int) -> tuple[np.random.Generator, np.random.Generator]:
    """Independent streams for the pre-load time and the background arrivals of one episode."""
    preload_seq, demand_seq = np.random.SeedSequence(seed).spawn(2)
    return np.random.default_rng(preload_seq), np.random.default_rng(demand_seq)


def preload_time(rng: np.random.Generator, scenario: Scenario) -> float:
    lo, hi = scenario.preload
    return round(float(rng.uniform(lo, hi)) / scenario.step_length) * scenario.step_length


def background(rng: np.random.Generator, scenario: Scenario, until: float, prefix: str = "bg") -> list[Arrival]:
    """Arrivals of every movement of the paper's intersection up to `until`, in departure order (ties:
    approach, then turn order)."""
    split = scenario.turning.model_dump()
    streams = [(f"{arm}_{target}", f"r_{arm}_{target}", scenario.demand_veh_per_hour * split[turn])
               for arm in APPROACHES for turn, target in TURNS[arm].items()]
    return poisson_arrivals(rng, streams, until, prefix)


def poisson_arrivals(rng: np.random.Generator, streams: list[tuple[str, str, float]], until: float,
                     prefix: str = "bg") -> list[Arrival]:
    """Poisson arrivals of each (label, route id, veh/h) stream up to `until`, drawn stream after stream
    from `rng`, in departure order (ties: stream order). Vehicle ids: <prefix>_<label>.<i>."""
    out: list[tuple[float, int, Arrival]] = []
    for order, (label, route, veh_per_hour) in enumerate(streams):
        rate = veh_per_hour / 3600.0
        t, i = 0.0, 0
        while rate > 0:
            t += float(rng.exponential(1.0 / rate))
            if t > until:
                break
            out.append((t, order, Arrival(t, f"{prefix}_{label}.{i}", route)))
            i += 1
    out.sort(key=lambda x: (x[0], x[1]))
    return [a for _t, _o, a in out]


def hold_back(arrivals: list[Arrival], approach: str, start: float, end: float, spacing: float,
              routes: frozenset[str] | None = None) -> list[Arrival]:
    """Keep the platoon whole: arrivals on `approach` due in [start, end] (while the platoon enters)
    queue behind it and enter from `end`, one `spacing` apart in their original order, as cars
    reaching the entrance behind a platoon would. Nothing is dropped or added, and every other
    arrival keeps its time, so the Poisson counts per approach are unchanged; a held car is late by
    at most the platoon's insertion window. `routes`: the routes that enter on the platoon's edge, when
    they are not the paper's r_<approach>_*."""
    prefix = f"r_{approach}_"
    out: list[Arrival] = []
    held = 0
    for a in arrivals:
        on_approach = a.route in routes if routes is not None else a.route.startswith(prefix)
        if on_approach and start <= a.depart <= end:
            out.append(Arrival(end + held * spacing, a.vid, a.route))
            held += 1
        else:
            out.append(a)
    # departure order (ties keep the original order): SUMO inserts an edge's vehicles in this order
    return sorted(out, key=lambda a: a.depart)
