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
    # 3 workers, 5 pairs. Round-robin top-up to 2 each: w0 ← 0, 3; w1 ← 1, 4; w2 ← 2. Pair 3 waits behind
    # pair 0 on w0 although w2 is idle from t = 1: makespan 4 + 3 = 7, where a greedy dispatch would end at 4.
    schedule = cluster_model.dispatch([4.0, 1.0, 1.0, 3.0, 2.0], 3)
    assert schedule.wall_s == 7.0 and schedule.busy_s == (7.0, 3.0, 1.0)
    assert schedule.utilisation == pytest.approx(11.0 / 21.0)
    # one in flight per worker is the greedy list schedule
    assert cluster_model.dispatch([4.0, 1.0, 1.0, 3.0, 2.0], 3, depth=1).wall_s == 4.0
    assert cluster_model.dispatch([2.0, 2.0], 1).wall_s == 4.0  # one worker: the sum


def test_prediction_from_resampled_pairs() -> None:
    one = cluster_model.predict([1.0, 2.0, 3.0], workers=1, directions=8, draws=20)
    many = cluster_model.predict([1.0, 2.0, 3.0], workers=512, directions=8, draws=20)
    assert one["speedup"] == pytest.approx(1.0) and one["utilisation"] == pytest.approx(1.0)
    # more workers than pairs: the wall is the longest pair drawn, most workers idle
    assert many["speedup"] < 8 and many["utilisation"] < 8 / 512 + 1e-12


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
