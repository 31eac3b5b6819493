"""Observation statistics: Welford partials (n, mean, M2) and their parallel merge (Chan et al.).

Paper symbols: σ (state mean) = `mean`, diag(Σ) (state variance) = `M2 / n`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Dimensions whose std falls below this normalise to 0 (constant features carry no signal).
MIN_STD = 1e-8


@dataclass(frozen=True)
class RunningStats:
    count: int
    mean: np.ndarray
    m2: np.ndarray

    @classmethod
    def empty(cls, dim: int) -> RunningStats:
        return cls(0, np.zeros(dim), np.zeros(dim))

    @classmethod
    def from_batch(cls, rows: np.ndarray) -> RunningStats:
        """The exact partial of a batch (two-pass: numerically as good as Welford, and vectorised)."""
        rows = np.asarray(rows, dtype=np.float64)
        if rows.ndim != 2:
            raise ValueError("rows must be a 2-D array (samples × dims)")
        if len(rows) == 0:
            return cls.empty(rows.shape[1])
        mean = rows.mean(axis=0)
        return cls(len(rows), mean, ((rows - mean) ** 2).sum(axis=0))

    @property
    def dim(self) -> int:
        return int(self.mean.shape[0])

    def merge(self, other: RunningStats) -> RunningStats:
        """Chan et al.'s pairwise combination; merging an empty partial returns self unchanged."""
        if other.count == 0:
            return self
        if self.count == 0:
            return other
        n = self.count + other.count
        delta = other.mean - self.mean
        mean = self.mean + delta * (other.count / n)
        m2 = self.m2 + other.m2 + delta**2 * (self.count * other.count / n)
        return RunningStats(n, mean, m2)

    @property
    def variance(self) -> np.ndarray:
        if self.count == 0:
            return np.ones(self.dim)
        return self.m2 / self.count

    def mean_std(self) -> tuple[np.ndarray, np.ndarray]:
        """(σ, diag(Σ)^½) for the policy; before any data: (0, 1), the paper's σ_0 = 0, Σ_0 = I."""
        if self.count == 0:
            return np.zeros(self.dim), np.ones(self.dim)
        return self.mean.copy(), np.sqrt(self.variance)

    def to_arrays(self) -> dict[str, np.ndarray]:
        return {"obs_count": np.array(self.count, dtype=np.int64), "obs_mean": self.mean, "obs_m2": self.m2}

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> RunningStats:
        return cls(int(arrays["obs_count"]), np.array(arrays["obs_mean"]), np.array(arrays["obs_m2"]))
