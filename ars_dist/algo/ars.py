"""ARS V2-t (Mania et al. 2018; paper Algorithm 1): directions, env seeds, exact top-b and the update.

Symbols → config: K = ars.directions, b = ars.top_directions, α = ars.step_size, ν = ars.noise,
θ the policy weights, σ / Σ the observation mean / covariance (see running_stats).
Everything here is a pure function of its arguments: the determinism contract rests on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ars_dist.algo import fixed_order

_DIRECTION_STREAM = 0x5EED_D1
_ENV_STREAM = 0x5EED_E2
# The default training range (config `seeds.train`): disjoint from the validation and test ranges.
TRAIN_SEED_BASE = 1_000_000
TRAIN_SEED_LAST = 2**31 - 1


def direction(seed: int, iteration: int, k: int, dim: int) -> np.ndarray:
    """δ_k of iteration j: i.i.d. N(0, 1), from a counter-based generator keyed by (seed, j, k)."""
    key = np.random.SeedSequence([_DIRECTION_STREAM, seed, iteration, k])
    return np.random.Generator(np.random.Philox(key)).standard_normal(dim)


def directions(seed: int, iteration: int, count: int, dim: int) -> np.ndarray:
    return np.stack([direction(seed, iteration, k, dim) for k in range(count)])


def env_seed(seed: int, iteration: int, k: int, first: int = TRAIN_SEED_BASE, last: int = TRAIN_SEED_LAST) -> int:
    """s_k: the env seed both rollouts of pair k share (common random numbers), in [first, last]."""
    state = np.random.SeedSequence([_ENV_STREAM, seed, iteration, k]).generate_state(1, dtype=np.uint32)[0]
    return first + int(state) % (last - first + 1)


def top_directions(r_plus: np.ndarray, r_minus: np.ndarray, b: int) -> np.ndarray:
    """Indices of exactly b directions with the largest max(r+, r−), ties broken by the smaller k."""
    scores = np.maximum(r_plus, r_minus)
    order = np.lexsort((np.arange(len(scores)), -scores))
    return order[:b]


@dataclass(frozen=True)
class Update:
    theta: np.ndarray
    kept: np.ndarray
    sigma_r: float
    step_norm: float


def ars_step(
    theta: np.ndarray, deltas: np.ndarray, r_plus: np.ndarray, r_minus: np.ndarray, b: int, step_size: float
) -> Update:
    """θ ← θ + α / (b·σ_R) · Σ_{top b} (r+ − r−) δ, σ_R the std of the 2b kept returns.
    θ may be a vector or an m × p matrix; `deltas` is K of θ's shape (the sum runs on the flattened
    values, so a vector θ takes exactly the arithmetic it always did)."""
    r_plus = np.asarray(r_plus, dtype=np.float64)
    r_minus = np.asarray(r_minus, dtype=np.float64)
    kept = top_directions(r_plus, r_minus, b)
    sigma_r = float(np.concatenate([r_plus[kept], r_minus[kept]]).std())
    # Equal returns give σ_R = 0 and r+ − r− = 0: any positive scale leaves θ unchanged, without NaN.
    scale = sigma_r if np.isfinite(sigma_r) and sigma_r > 1e-12 else 1.0
    flat = deltas.reshape(len(deltas), -1)
    summed = fixed_order.weighted_rows(r_plus[kept] - r_minus[kept], flat[kept])  # the same on every CPU
    step = ((step_size / (b * scale)) * summed).reshape(theta.shape)
    return Update(theta + step, kept, sigma_r, fixed_order.norm(step))
