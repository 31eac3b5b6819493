"""A small deterministic env with a known optimum, for fast tests of the ARS machinery.

Each step shows x ~ N(offset, diag(scale²)) and pays −(a − w·x)²; the best linear policy a = w·x
earns return 0. The offset lies only on a dimension where w is 0, so a policy with no bias term can
reach that optimum exactly.
"""

from __future__ import annotations

from typing import Any

import numpy as np

WEIGHTS = np.array([1.0, -2.0, 0.5, 0.0])
SCALES = np.array([1.0, 0.5, 2.0, 3.0])
OFFSETS = np.array([0.0, 0.0, 0.0, 5.0])
HORIZON = 20


class ToyLinearEnv:
    observation_names = [f"x{i}" for i in range(len(WEIGHTS))]

    def __init__(self, config: Any = None):
        self._rng: np.random.Generator | None = None
        self._x = np.zeros(len(WEIGHTS))
        self._t = 0

    def _draw(self) -> np.ndarray:
        assert self._rng is not None, "reset() draws the first state"
        self._x = OFFSETS + SCALES * self._rng.standard_normal(len(WEIGHTS))
        return self._x.copy()

    def reset(self, seed: int) -> np.ndarray:
        self._rng = np.random.default_rng(seed)
        self._t = 0
        return self._draw()

    def step(self, action: float) -> tuple[np.ndarray, float, bool, dict[str, Any]]:
        reward = -float((action - WEIGHTS @ self._x) ** 2)
        self._t += 1
        done = self._t >= HORIZON
        return self._draw(), reward, done, {"steps": self._t} if done else {}

    def close(self) -> None:
        pass


def make(config: Any) -> ToyLinearEnv:
    return ToyLinearEnv(config)
