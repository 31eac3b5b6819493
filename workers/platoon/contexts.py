"""Contexts: the scenario parameters an episode draws from its own seed (`scenario.contexts`), so one
policy is trained over many traffic conditions. Pure: numpy and the config, no SUMO.

The draw uses its own stream of the episode seed (child 2 of its SeedSequence; children 0 and 1 are
the pre-load time and the background arrivals, child 3 a network set's member), so a context is the same
on every worker, after a resume, and for both rollouts of an antithetic pair — and adding contexts changes
no other draw.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ars_dist.config import Scenario

CONTEXT_STREAM = 2
NETWORK_STREAM = 3  # the network-set member (its own stream: a set changes no other draw)


def draw(seed: int, scenario: Scenario) -> dict[str, Any]:
    """The context of episode `seed`: {demand_veh_per_hour, green, hdvs} for the ranges the config gives."""
    ctx = scenario.contexts
    if ctx is None or not ctx.active:
        return {}
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(CONTEXT_STREAM,)))
    u = rng.random(3)  # always three draws in this order: a range added or removed moves no other one
    out: dict[str, Any] = {}
    if ctx.demand_veh_per_hour is not None:
        lo, hi = ctx.demand_veh_per_hour
        out["demand_veh_per_hour"] = float(lo + u[0] * (hi - lo))
    if ctx.green is not None:
        lo, hi = ctx.green
        out["green"] = float(round(lo + u[1] * (hi - lo)))  # whole seconds: one signal file per value
    if ctx.hdvs is not None:
        lo, hi = ctx.hdvs
        out["hdvs"] = min(hi, lo + int(u[2] * (hi - lo + 1)))
    return out


def apply(scenario: Scenario, context: dict[str, Any]) -> Scenario:
    """`scenario` with the context's values in place and no context ranges (the episode's fixed scenario)."""
    data = scenario.model_dump(mode="json")
    data["contexts"] = None
    if "demand_veh_per_hour" in context:
        data["demand_veh_per_hour"] = context["demand_veh_per_hour"]
    if "green" in context:
        data["signal"]["green"] = context["green"]
    if "hdvs" in context:
        data["platoon"]["hdvs"] = context["hdvs"]
    return Scenario.model_validate(data)



def draw_member(seed: int, count: int) -> int:
    """The index of episode `seed`'s member among the `count` a network set draws from (uniform)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(NETWORK_STREAM,)))
    return int(rng.integers(count))
