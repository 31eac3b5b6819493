"""The linear ARS policy ã = θ · diag(Σ)^(−1/2) (x − σ) (paper Algorithm 1), pure numpy."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ars_dist.algo import fixed_order
from ars_dist.algo.running_stats import MIN_STD


def normalise(x: np.ndarray, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
    """(x − mean) / std, with dimensions of ~zero std mapped to 0."""
    safe = np.where(std > MIN_STD, std, 1.0)
    return np.where(std > MIN_STD, (x - mean) / safe, 0.0)


class LinearPolicy:
    """θ applied to the normalised state. θ ∈ R^p (the paper's one action, m = 1) returns a float;
    θ ∈ R^{m×p} returns m actions (Mania et al.'s M ∈ R^{m×p})."""

    def __init__(self, theta: np.ndarray, mean: np.ndarray, std: np.ndarray):
        theta = np.asarray(theta, dtype=np.float64)
        self.theta = theta if theta.ndim == 2 else theta.reshape(-1)
        self.mean = np.asarray(mean, dtype=np.float64)
        self.std = np.asarray(std, dtype=np.float64)
        # Folding the normalisation into θ' = θ / std keeps the per-step cost to one product.
        self._scaled = np.where(self.std > MIN_STD, self.theta / np.where(self.std > MIN_STD, self.std, 1.0), 0.0)

    def __call__(self, x: np.ndarray) -> Any:
        if self._scaled.ndim == 1:
            if np.ndim(x) == 2:  # one state per agent sharing θ (several CAVs in a platoon): one action each
                shared = fixed_order.dot(np.asarray(x, dtype=np.float64) - self.mean, self._scaled)
                return np.where(np.isfinite(shared), shared, -np.inf)
            a = float(fixed_order.dot(self._scaled, np.asarray(x, dtype=np.float64) - self.mean))
            return a if math.isfinite(a) else -math.inf
        actions = fixed_order.dot(self._scaled, np.asarray(x, dtype=np.float64) - self.mean)
        return np.where(np.isfinite(actions), actions, -np.inf)


def theta_shape(actions: int, dim: int) -> tuple[int, ...]:
    """θ's shape for an env with `actions` outputs and `dim` observations: a p-vector for one action
    (the platoon env; its files and hashes stay what they were), else m × p."""
    return (dim,) if actions == 1 else (actions, dim)


def stored_params_problem(theta: np.ndarray, stats_arrays: dict[str, np.ndarray], dim: int) -> str | None:
    """What is wrong with a θ and its statistics read from a file for a `dim`-value observation, or None.

    A file can hold arrays of any shape or dtype; checked here so a bad one is refused when read, not
    after a worker has failed on it three times."""
    arrays: dict[str, Any] = {"theta": theta, "obs_mean": stats_arrays.get("obs_mean"),
                              "obs_m2": stats_arrays.get("obs_m2")}
    for name, array in arrays.items():
        # θ: one row of weights per action (a plain p-vector for one action); the statistics: one per value
        fits = isinstance(array, np.ndarray) and array.dtype.kind == "f" and (
            array.shape == (dim,) or (name == "theta" and array.ndim == 2 and array.shape[1] == dim
                                      and array.shape[0] >= 2))
        if not fits:
            shape, dtype = getattr(array, "shape", None), getattr(array, "dtype", type(array).__name__)
            what = f"{dim} floats or m × {dim} (one column per observation)" if name == "theta" else \
                f"{dim} floats (one per observation)"
            return f"{name} must be {what}, got shape {shape} of {dtype}"
        if not np.all(np.isfinite(array)):
            return f"{name} holds non-finite values"
    count = stats_arrays.get("obs_count")
    if not isinstance(count, np.ndarray) or count.shape != () or count.dtype.kind not in "iu" or int(count) < 0:
        return "obs_count must be one non-negative integer"
    if np.any(arrays["obs_m2"] < 0):
        return "obs_m2 must be ≥ 0"
    return None
