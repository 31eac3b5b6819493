"""Background demand drawn per episode seed: rates, turning split, determinism (no SUMO needed)."""

from __future__ import annotations

from collections import Counter

import numpy as np

from ars_dist.config import Config
from ars_workers.platoon import demand


def test_rates_and_split_match_the_config() -> None:
    sc = Config().scenario
    arrivals = demand.background(np.random.default_rng(3), sc, until=36_000.0)  # 10 hours
    per_arm = Counter(a.vid.split("_")[1] for a in arrivals)
    for arm in "WENS":
        assert abs(per_arm[arm] / 10 - 400) < 400 * 0.05  # ≈ 4000 arrivals each: 5% is ~3 standard errors
    west = Counter(a.route for a in arrivals if a.route.startswith("r_W_"))
    total = sum(west.values())
    assert abs(west["r_W_E"] / total - 0.7) < 0.03
    assert abs(west["r_W_N"] / total - 0.15) < 0.02 and abs(west["r_W_S"] / total - 0.15) < 0.02
    departs = [a.depart for a in arrivals]
    assert departs == sorted(departs) and max(departs) <= 36_000.0
    assert len({a.vid for a in arrivals}) == len(arrivals)


def test_same_seed_same_arrivals_and_independent_preload_stream() -> None:
    sc = Config().scenario
    draw = lambda seed: demand.background(demand.episode_rngs(seed)[1], sc, until=800.0)  # noqa: E731
    assert draw(5) == draw(5) and draw(5) != draw(6)
    tp = demand.preload_time(demand.episode_rngs(5)[0], sc)
    assert 180 <= tp <= 220 and abs(tp * 10 - round(tp * 10)) < 1e-9


def test_zero_demand_and_zero_split() -> None:
    rng = np.random.default_rng(0)
    assert demand.background(rng, Config().replace(**{"scenario.demand_veh_per_hour": 0}).scenario, 1000.0) == []
    only_straight = Config().replace(**{"scenario.turning": {"straight": 1.0, "left": 0.0, "right": 0.0}}).scenario
    assert {a.route.split("_")[2] for a in demand.background(rng, only_straight, 1000.0) if "_W_" in a.route} == {"E"}
