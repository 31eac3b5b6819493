"""A linear-quadratic regulator with 3 states and 2 inputs: a matrix-policy task with a known optimum.

x_{t+1} = A x_t + B u_t, x_0 ~ N(0, I) from the episode seed; each step pays −(xᵀQx + uᵀRu) and the last
one also the cost-to-go x_Tᵀ P x_T. A is Dean et al.'s slightly unstable graph Laplacian (2017), so doing
nothing costs. With P the solution of the discrete Riccati equation (`riccati`) as terminal cost, the
best of all policies over any horizon is the stationary gain u = −K x, and its expected cost is
E[x_0ᵀ P x_0] = trace(P): a linear optimum an ARS matrix policy can reach exactly.
`workers.env: ars_workers.examples.lqr_env:make`; `workers.env_kwargs: {horizon: T}` (default 30).
"""

from __future__ import annotations

from typing import Any

import numpy as np

A = np.array([[1.01, 0.01, 0.0], [0.01, 1.01, 0.01], [0.0, 0.01, 1.01]])
B = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]])
Q = np.eye(3)
R = np.eye(2)
HORIZON = 30


def riccati(iterations: int = 100_000) -> tuple[np.ndarray, np.ndarray]:
    """(P, K) of the infinite-horizon discrete LQR, u = −K x, by iterating the Riccati recursion to its
    fixed point (no scipy needed)."""
    P = Q.copy()
    for _ in range(iterations):
        K = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
        nxt = Q + A.T @ P @ (A - B @ K)
        if np.allclose(nxt, P, rtol=0, atol=1e-13):
            P = nxt
            break
        P = nxt
    return P, np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)


P_TERMINAL, _ = riccati()


class LQREnv:
    observation_names = ["x0", "x1", "x2"]
    action_dim = 2

    def __init__(self, horizon: int = HORIZON):
        self.horizon = int(horizon)
        self._x = np.zeros(3)
        self._t = 0

    def reset(self, seed: int) -> np.ndarray:
        self._x = np.random.default_rng(seed).standard_normal(3)
        self._t = 0
        return self._x.copy()

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, dict[str, Any]]:
        u = np.asarray(action, dtype=np.float64).reshape(2)
        cost = float(self._x @ Q @ self._x + u @ R @ u)
        self._x = A @ self._x + B @ u
        self._t += 1
        done = self._t >= self.horizon or not np.isfinite(cost)
        if done:
            cost += float(self._x @ P_TERMINAL @ self._x)
        return self._x.copy(), -cost if np.isfinite(cost) else -1e12, done, {"steps": self._t} if done else {}

    def close(self) -> None:
        pass


def make(config: Any) -> LQREnv:
    kwargs = dict(config.workers.env_kwargs) if config is not None else {}
    return LQREnv(**kwargs)
