"""Env wrappers that misbehave once, on purpose, for the fault-handling tests.

The platoon env hangs in reset() the first time a worker sees the arm file of its run (named after
`config.name`); the re-issued task then runs normally, like a transient libsumo hang.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

from ars_workers.examples.toy_env import ToyLinearEnv
from ars_workers.platoon.env import PlatoonEnv


def fault_dir(name: str) -> Path:
    return Path(tempfile.gettempdir()) / "ars-dist-test-faults" / name


class HangOnceEnv(PlatoonEnv):
    def reset(self, seed: int, ego_mode: str = "policy"):
        marks = fault_dir(self.config.name)
        if (marks / "armed").exists():
            try:
                os.close(os.open(marks / "fired", os.O_CREAT | os.O_EXCL))
            except FileExistsError:
                pass
            else:
                time.sleep(3600)  # killed by the pool's task timeout long before this ends
        return super().reset(seed, ego_mode)


def hang_once(config) -> HangOnceEnv:
    return HangOnceEnv(config)


class NanWhenFarEnv(ToyLinearEnv):
    """The toy env, but a reward of NaN once the policy's action leaves [-5, 5] (a blown-up θ)."""

    def step(self, action: float):
        obs, reward, done, info = super().step(action)
        return obs, (float("nan") if abs(action) > 5 else reward), done, info


def nan_when_far(config) -> NanWhenFarEnv:
    return NanWhenFarEnv(config)
