"""`ars-dist bench` on a small config: every measurement runs, and its built-in equality checks hold
(the TraCI env gives libsumo's episodes; the paper-style TraCI loop gives the pool's returns). Ratios
are reported, never asserted: timings belong to the benchmark, not to tests."""

from __future__ import annotations

import pytest

from ars_dist.config import Config
from ars_dist.experiments import bench


@pytest.mark.slow
def test_bench_runs_and_its_equality_checks_hold(ray_local) -> None:
    config = Config().replace(**{"ars.directions": 2, "ars.top_directions": 2, "scenario.platoon.hdvs": 1,
                                 "logging.mcap": "none"})
    out = bench.run(config, episodes=1, iterations=1)
    assert out["traci_identical_to_libsumo"] is True
    assert out["traci_loop_same_returns"] is True
    assert set(out["iteration_rollout_wall_s"]) == {"1", "2"} and out["directions"] == 2
    assert set(out["goals"]) >= {"env_over_raw<=1.25", "driver_overhead<=0.03"}


def test_bench_refuses_a_begin_it_cannot_time() -> None:
    """The raw-SUMO side of the bench runs from t = 0: a config with scenario.begin is one line, before Ray."""
    from ars_dist.config import Config
    from ars_dist.errors import BadInput

    with pytest.raises(BadInput, match=r"^scenario.begin: the bench times episodes from t = 0, got 25200$"):
        bench.measure(Config().replace(**{"scenario.begin": 25200.0}), episodes=1, growth=False)
