"""The cluster model: the pool's dispatch replayed exactly on a hand-made trace, and a real short run's
iteration walls reproduced from its own measured pair times with 1 and 2 workers."""

from __future__ import annotations

from pathlib import Path

import pytest

from ars_dist.config import Config
from ars_dist.experiments import cluster_model
from ars_dist.experiments.trainer import train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store.run_files import RunDir


def test_the_dispatch_of_a_hand_made_trace() -> None:
    # 3 workers, 5 pairs. Each idle worker gets one: w0 ← 0, w1 ← 1, w2 ← 2; 2 wait, fewer than 2 per worker,
    # so none is queued behind a running one. w1 and w2 finish at 1 and take 3 and 4: makespan 4.
    schedule = cluster_model.dispatch([4.0, 1.0, 1.0, 3.0, 2.0], 3)
    assert schedule.wall_s == 4.0 and schedule.busy_s == (4.0, 4.0, 3.0)
    assert schedule.utilisation == pytest.approx(11.0 / 12.0)
    # always queueing a second (the pool before the hold-back): w0 ← 0, 3; w1 ← 1, 4; w2 ← 2. Pair 3 waits
    # behind pair 0 on w0 although w2 is idle from t = 1: makespan 4 + 3 = 7.
    always = cluster_model.dispatch([4.0, 1.0, 1.0, 3.0, 2.0], 3, prefetch_while=0)
    assert always.wall_s == 7.0 and always.busy_s == (7.0, 3.0, 1.0)
    # while enough wait, a second is queued: 2 workers, 8 pairs → w0 ← 0, 2 and w1 ← 1, 3 at t = 0, w1 ← 4 at
    # t = 1; from then on fewer than 4 wait and each pair goes to the worker that frees first: both end at 5.
    assert cluster_model.dispatch([3.0] + [1.0] * 7, 2).busy_s == (5.0, 5.0)
    assert cluster_model.dispatch([2.0, 2.0], 1).wall_s == 4.0  # one worker: the sum


def test_prediction_from_resampled_pairs() -> None:
    one = cluster_model.predict([1.0, 2.0, 3.0], workers=1, directions=8, draws=20)
    many = cluster_model.predict([1.0, 2.0, 3.0], workers=512, directions=8, draws=20)
    assert one["speedup"] == pytest.approx(1.0) and one["utilisation"] == pytest.approx(1.0)
    # more workers than pairs: the wall is the longest pair drawn, most workers idle
    assert many["speedup"] < 8 and many["utilisation"] < 8 / 512 + 1e-12
    # pairs of 2 s whose rollouts take 1.2 s each alone (their own pre-load): on 4 workers and K = 2 the pool
    # splits them, 4 rollouts at once: wall 1.2 s where unsplit it is 2 s; the speed-up is over 1 worker's 4 s
    split = cluster_model.predict([2.0], workers=4, directions=2, draws=3, halves=[1.2])
    unsplit = cluster_model.predict([2.0], workers=4, directions=2, draws=3)
    assert split["split"] and split["wall_s"] == pytest.approx(1.2) and split["speedup"] == pytest.approx(4 / 1.2)
    assert not unsplit["split"] and unsplit["wall_s"] == pytest.approx(2.0)
    assert not cluster_model.predict([2.0], workers=2, directions=2, draws=3, halves=[1.2])["split"]


@pytest.mark.parametrize("workers", [1, 2])
def test_the_model_reproduces_a_real_runs_iteration_walls(ray_local, tmp_path: Path, workers: int) -> None:
    config = Config().replace(**{"scenario.platoon.hdvs": 1, "ars.iterations": 2, "ars.directions": 4,
                                 "ars.top_directions": 2, "eval.every": 0, "eval.episodes": 1, "logging.mcap": "none"})
    pool = WorkerPool(config, workers)
    try:
        train(config, pool, RunDir.create(tmp_path / "run", config))
    finally:
        pool.shutdown()
    pairs, walls = cluster_model.measured_pairs(tmp_path / "run")
    assert [len(p) for p in pairs] == [4, 4]
    for measured, wall in zip(pairs, walls, strict=True):
        assert cluster_model.dispatch(measured, workers).wall_s == pytest.approx(wall, rel=0.15)
    doc = cluster_model.table(tmp_path / "run", workers=(1, 2), directions=(8,))
    assert doc["measured_workers"] == workers and len(doc["model"]) == 2


def test_split_pairs_keep_the_quickstart_theta(ray_local, tmp_path: Path) -> None:
    """A pair's two rollouts on two workers (what a pool does when workers outnumber pairs), forced here on
    2 workers and K = 8: the quickstart's 3-iteration θ is the pinned one (README "Determinism")."""
    from ars_dist.config import load
    from ars_dist.store.run_files import theta_sha256

    config = load(Path(__file__).parent.parent / "configs" / "quickstart.yaml").replace(
        **{"ars.iterations": 3, "logging.mcap": "none"})
    pool = WorkerPool(config, 2)
    try:
        assert pool.splits_pairs(1) and not pool.splits_pairs(2)  # automatic: only when workers outnumber pairs
        pool.split_pairs = True
        rows: list[dict] = []
        state = train(config, pool, RunDir.create(tmp_path / "split", config), rows.append)
    finally:
        pool.shutdown()
    assert theta_sha256(state.theta) == "34698aa0e65e88e43b5cf77b18c475ecc93061ed3101370dd61a2e69a840e6f7"
    assert [r["pairs_split"] for r in rows] == [True] * 3
    assert all(len(r["pair_busy_s"]) == 8 and None not in r["pair_busy_s"] for r in rows)
