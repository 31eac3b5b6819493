"""a_IDM of eq. 1–2 against numbers computed by hand."""

from __future__ import annotations

import math

import pytest

from ars_workers.platoon.idm import idm_acceleration

PARAMS = dict(accel=3.0, decel=2.8, tau=1.0, min_gap=2.0, delta=4.0)


def test_free_road() -> None:
    # 3 · (1 − (10 / 13.88)^4)
    assert idm_acceleration(10.0, 13.88, None, 0.0, **PARAMS) == pytest.approx(3 * (1 - (10 / 13.88) ** 4), rel=1e-14)


def test_following_a_slower_leader() -> None:
    v, gap, dv = 12.0, 30.0, 2.0
    s_star = 2.0 + v * 1.0 + v * dv / (2 * math.sqrt(3.0 * 2.8))  # = 14 + 24 / 5.79655 = 18.1404
    expected = 3.0 * (1 - (v / 13.88) ** 4 - (s_star / gap) ** 2)
    assert idm_acceleration(v, 13.88, gap, dv, **PARAMS) == pytest.approx(expected, rel=1e-14)
    assert expected == pytest.approx(0.22703, abs=1e-4)  # 3 · (1 − 0.55870 − 0.36564)


def test_standing_obstacle_brakes_hard() -> None:
    # stop line 20 m ahead at 13 m/s: s* = 2 + 13 + 169 / 5.79655 = 44.155, a = 3(1 − 0.7685 − 4.874) ≈ −13.93
    a = idm_acceleration(13.0, 13.88, 20.0, 13.0, **PARAMS)
    assert a == pytest.approx(3 * (1 - (13 / 13.88) ** 4 - ((15 + 169 / (2 * math.sqrt(8.4))) / 20) ** 2), rel=1e-14)
    assert a < -13


def test_ego_acceleration_caps_the_policy_by_idm_and_the_light() -> None:
    from ars_dist.config import Config
    from ars_workers.platoon.ego_control import ego_acceleration

    mdp, sc = Config().mdp, Config().scenario
    idm = {"accel": sc.idm.accel, "decel": sc.idm.decel, "tau": sc.idm.tau, "min_gap": sc.idm.min_gap,
           "delta": sc.idm.delta}
    free = idm_acceleration(10.0, 13.88, None, 0.0, **idm)
    # green, free road: the policy's ã when below a_IDM, a_IDM when above
    assert ego_acceleration(-1.0, 10.0, 13.88, None, 0.0, 100.0, "G", mdp, idm) == (free, -1.0)
    assert ego_acceleration(3.0, 10.0, 13.88, None, 0.0, 100.0, "G", mdp, idm) == (free, free)
    # red 30 m ahead, stoppable: the line is a standing leader, so the ego brakes whatever ã says
    a_idm, a = ego_acceleration(3.0, 10.0, 13.88, None, 0.0, 30.0, "r", mdp, idm)
    assert a_idm == a == max(idm_acceleration(10.0, 13.88, 30.0, 10.0, **idm), mdp.a_min) < 0
    # too close to stop for a yellow: it goes on (no cap by the light)
    assert ego_acceleration(3.0, 13.0, 13.88, None, 0.0, 1.0, "y", mdp, idm)[0] == idm_acceleration(
        13.0, 13.88, None, 0.0, **idm)
    # across the line: IDM alone, ã ignored
    assert ego_acceleration(-4.0, 10.0, 13.88, None, 0.0, None, "r", mdp, idm) == (free, free)
