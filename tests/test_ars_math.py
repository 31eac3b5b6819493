"""Pure ARS math: Welford/Chan merges, the V2-t update, exact top-b, directions (no Ray, no SUMO)."""

from __future__ import annotations

import numpy as np
import pytest

from ars_dist.algo import ars
from ars_dist.algo.policy import LinearPolicy, normalise
from ars_dist.algo.running_stats import RunningStats


def _data(seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.normal(loc=[3.0, -100.0, 0.0], scale=[1.0, 20.0, 1e-3], size=(257, 3))


@pytest.mark.parametrize("cuts", [[1], [100], [5, 6, 200], list(range(1, 257, 16))])
def test_merge_in_any_grouping_equals_numpy(cuts: list[int]) -> None:
    data = _data()
    parts = [RunningStats.from_batch(p) for p in np.split(data, cuts)]
    left = parts[0]
    for p in parts[1:]:
        left = left.merge(p)
    right = parts[-1]
    for p in reversed(parts[:-1]):
        right = p.merge(right)
    for merged in (left, right):
        assert merged.count == len(data)
        np.testing.assert_allclose(merged.mean, data.mean(axis=0), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(merged.variance, data.var(axis=0), rtol=1e-12, atol=1e-12)


def test_merging_an_empty_partial_changes_nothing() -> None:
    stats = RunningStats.from_batch(_data())
    for merged in (stats.merge(RunningStats.empty(3)), RunningStats.empty(3).merge(stats)):
        assert merged.count == stats.count
        assert merged.mean.tobytes() == stats.mean.tobytes()
        assert merged.m2.tobytes() == stats.m2.tobytes()


def test_arrays_round_trip_exactly() -> None:
    stats = RunningStats.from_batch(_data())
    back = RunningStats.from_arrays(stats.to_arrays())
    assert back.count == stats.count
    assert back.mean.tobytes() == stats.mean.tobytes() and back.m2.tobytes() == stats.m2.tobytes()


def test_initial_stats_are_identity_normalisation() -> None:
    mean, std = RunningStats.empty(4).mean_std()
    assert mean.tolist() == [0.0] * 4 and std.tolist() == [1.0] * 4


def test_update_equals_hand_computed_example() -> None:
    theta = np.array([1.0, -1.0])
    deltas = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    r_plus = np.array([3.0, 10.0, 1.0])
    r_minus = np.array([1.0, 2.0, 0.0])
    # max(r+, r−) = 3, 10, 1 → top-2 are k = 1, 0. Kept returns 10, 2, 3, 1: mean 4, σ_R = √12.5.
    # θ + 0.5 / (2 √12.5) · ((10 − 2)·[0, 1] + (3 − 1)·[1, 0]) = θ + [2, 8] / (4 √12.5)
    update = ars.ars_step(theta, deltas, r_plus, r_minus, b=2, step_size=0.5)
    sigma = np.sqrt(12.5)
    np.testing.assert_allclose(update.theta, [1.0 + 2 / (4 * sigma), -1.0 + 8 / (4 * sigma)], rtol=1e-15)
    assert update.kept.tolist() == [1, 0]
    assert update.sigma_r == pytest.approx(sigma, rel=1e-15)


def test_ties_keep_exactly_b_chosen_by_k() -> None:
    r_plus = np.array([5.0, 7.0, 7.0, 7.0, 1.0])
    r_minus = np.array([7.0, 0.0, 7.0, 2.0, 9.0])
    kept = ars.top_directions(r_plus, r_minus, 3)
    assert kept.tolist() == [4, 0, 1]  # 9, then the 7s in order k = 0, 1 (2 and 3 left out)


def test_zero_sigma_gives_no_nan() -> None:
    theta = np.array([0.5, 0.25])
    update = ars.ars_step(theta, np.ones((4, 2)), np.full(4, -3.0), np.full(4, -3.0), b=2, step_size=0.1)
    assert update.sigma_r == 0.0
    assert update.theta.tolist() == theta.tolist()


def test_directions_are_keyed_not_sequential() -> None:
    a = ars.direction(seed=7, iteration=3, k=5, dim=20)
    assert a.tobytes() == ars.direction(7, 3, 5, 20).tobytes()
    assert a.tobytes() != ars.direction(7, 3, 6, 20).tobytes()
    assert a.tobytes() != ars.direction(8, 3, 5, 20).tobytes()
    big = ars.directions(0, 0, 2000, 20)
    assert abs(big.mean()) < 0.02 and abs(big.std() - 1.0) < 0.02  # 4 standard errors at n = 40000
    seeds = {ars.env_seed(0, j, k) for j in range(50) for k in range(32)}
    assert len(seeds) == 1600 and min(seeds) >= ars.TRAIN_SEED_BASE and max(seeds) < 2**31


def test_policy_normalises_and_zeroes_constant_dimensions() -> None:
    mean = np.array([1.0, 2.0, 3.0])
    std = np.array([2.0, 0.0, 4.0])
    x = np.array([5.0, 100.0, -1.0])
    np.testing.assert_array_equal(normalise(x, mean, std), [2.0, 0.0, -1.0])
    policy = LinearPolicy(np.array([1.0, 50.0, 3.0]), mean, std)
    assert policy(x) == pytest.approx(2.0 - 3.0, rel=1e-15)


_POLICY_MATH = """
import hashlib, numpy as np
from ars_dist.algo import ars
from ars_dist.algo.mlp_policy import MLPPolicy, MLPSpec
from ars_dist.algo.policy import LinearPolicy
rng = np.random.default_rng(7)
h = hashlib.sha256()
for p in (5, 11, 40):
    theta, mean, std = rng.standard_normal(p), rng.standard_normal(p), rng.random(p) + 0.1
    h.update(np.float64(LinearPolicy(theta, mean, std)(rng.standard_normal(p))).tobytes())
    h.update(LinearPolicy(rng.standard_normal((3, p)), mean, std)(rng.standard_normal(p)).tobytes())
    h.update(LinearPolicy(theta, mean, std)(rng.standard_normal((4, p))).tobytes())
    step = ars.ars_step(theta, rng.standard_normal((32, p)), rng.standard_normal(32), rng.standard_normal(32), 16, 0.02)
    h.update(step.theta.tobytes() + np.float64(step.step_norm).tobytes())
    spec = MLPSpec(weights=(rng.standard_normal((64, p)), rng.standard_normal((1, 64))),
                   biases=(rng.standard_normal(64), rng.standard_normal(1)), activation="tanh",
                   obs_mean=mean, obs_std=std, obs_clip=10.0, observation_names=tuple(map(str, range(p))), label="mlp")
    h.update(np.float64(MLPPolicy(spec)(rng.standard_normal(p))).tobytes())
print(h.hexdigest())
"""


def test_policy_and_update_arithmetic_do_not_depend_on_the_cpus_kernels() -> None:
    """θ bit for bit on any CPU: the actions, the update and the MLP forward pass come out the same when
    OpenBLAS and numpy pick other kernels (as on a CPU with other vector units), which `@` does not."""
    import os
    import subprocess
    import sys

    def run(**env: str) -> str:
        out = subprocess.run([sys.executable, "-c", _POLICY_MATH], env={**os.environ, **env}, check=True,
                             capture_output=True, text=True, timeout=120)
        return out.stdout.strip()

    here = run()
    assert len(here) == 64
    assert run(OPENBLAS_CORETYPE="Sandybridge", NPY_DISABLE_CPU_FEATURES="X86_V3 X86_V4 AVX512_ICL AVX512_SPR") == here
    assert run(OPENBLAS_CORETYPE="Prescott") == here
