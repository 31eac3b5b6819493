"""How the ego is driven each SUMO step (paper eq. 12–13): the policy's ã capped by IDM — behind a
leader, and in front of a red or yellow light it can still stop for — and clipped to [a_min, a_max].
Pure math on the quantities the env reads from SUMO; the env applies the result as a speed command."""

from __future__ import annotations

from typing import Any

from ars_dist.config import Mdp
from ars_workers.platoon.idm import idm_acceleration

STOPPING_STATES = "ryu"  # SUMO link states the ego must stop for (red, yellow, red-yellow)


def ego_acceleration(a_tilde: float, v: float, vmax: float, gap: float | None, dv: float, to_line: float | None,
                     link_state: str, mdp: Mdp, idm: dict[str, Any]) -> tuple[float, float]:
    """(a_IDM, a): IDM's acceleration (free road or behind the leader `gap` m ahead closing at `dv`) and
    the one applied, a = min(ã, a_IDM). `to_line` is the distance to the stop line, None once across:
    past the line the policy no longer acts and the ego drives IDM."""
    a_idm = idm_acceleration(v, vmax, gap, dv, **idm)
    if to_line is not None:
        can_stop = v * v <= 2.0 * abs(mdp.a_min) * max(to_line, 1e-9)
        if link_state in STOPPING_STATES and can_stop:
            a_idm = min(a_idm, idm_acceleration(v, vmax, to_line, v, **idm))  # the line as a standing leader
        a = min(a_tilde, a_idm)
    else:
        a = a_idm
    return a_idm, min(max(a, mdp.a_min), mdp.a_max)
