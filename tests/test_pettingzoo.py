"""The several-CAV platoon through PettingZoo: its own API test passes, and the agents' actions reach the
CAVs they name (the same episode as PlatoonEnv driven with the actions in platoon order)."""

from __future__ import annotations

import numpy as np
import pytest

from ars_dist.config import Config
from ars_workers.platoon.env import PlatoonEnv

pettingzoo = pytest.importorskip("pettingzoo")  # in the test extra; `pip install -e '.[marl]'` for users

TWO_CAVS = {"scenario.platoon.pattern": "C H C H", "mdp.horizon": 40.0, "scenario.preload": [20.0, 20.0]}


def test_parallel_api_test_passes() -> None:
    from pettingzoo.test import parallel_api_test

    from ars_workers.pettingzoo_env import PlatoonParallelEnv

    env = PlatoonParallelEnv(Config().replace(**TWO_CAVS))
    try:
        assert env.possible_agents == ["cav", "cav2"]
        parallel_api_test(env, num_cycles=200)
    finally:
        env.close()


def test_each_agent_drives_its_own_cav() -> None:
    from ars_workers.pettingzoo_env import PlatoonParallelEnv

    config = Config().replace(**TWO_CAVS)
    marl = PlatoonParallelEnv(config)  # one libsumo simulation per process: the two envs run one after the other
    try:
        obs, _infos = marl.reset(seed=200_000)
        seen, rewards_seen, done = [np.stack([obs["cav"], obs["cav2"]])], [], False
        while marl.agents:
            # the lead brakes, the second CAV speeds up: swapped, the episode would differ
            obs, rewards, terms, truncs, _infos = marl.step({"cav": np.array([-1.0]), "cav2": np.array([2.0])})
            assert rewards["cav"] == rewards["cav2"] and terms["cav"] == terms["cav2"]  # one platoon reward
            seen.append(np.stack([obs["cav"], obs["cav2"]]))
            rewards_seen.append(rewards["cav"])
    finally:
        marl.close()
    plain = PlatoonEnv(config)
    try:
        reference, returns = [plain.reset(200_000)], []
        while not done:
            state, reward, done, _info = plain.step(np.array([-1.0, 2.0]))
            reference.append(state)
            returns.append(reward)
    finally:
        plain.close()
    assert len(seen) == len(reference) > 5 and all(np.array_equal(a, b) for a, b in zip(seen, reference, strict=True))
    assert rewards_seen == returns
