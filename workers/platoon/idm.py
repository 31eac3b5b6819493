"""The Intelligent Driver Model, paper eq. 1–2, as a pure function (used for a_IDM in eq. 12)."""

from __future__ import annotations

import math


def idm_acceleration(
    v: float,
    v0: float,
    gap: float | None,
    approach_rate: float,
    *,
    accel: float,
    decel: float,
    tau: float,
    min_gap: float,
    delta: float,
) -> float:
    """a = a0·(1 − (v/v0)^δ − (s*/s)²), s* = s0 + max(0, v·T + v·Δv / (2·√(a0·b))).

    `gap` is the bumper-to-bumper distance s to the obstacle (None: free road); `approach_rate` is
    Δv = v − v_leader. The max(0, ·) is Treiber's guard against a negative desired gap when the
    leader pulls away; it is inactive whenever v·T + v·Δv/(2√(a0 b)) ≥ 0.
    """
    free = 1.0 - (max(v, 0.0) / v0) ** delta
    if gap is None:
        return accel * free
    s_star = min_gap + max(0.0, v * tau + v * approach_rate / (2.0 * math.sqrt(accel * decel)))
    s = max(gap, 1e-3)
    return accel * (free - (s_star / s) ** 2)
