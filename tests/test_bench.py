"""`ars-dist bench` on a small config: every measurement runs, and its built-in equality checks hold
(the TraCI env gives libsumo's episodes; the paper-style TraCI loop gives the pool's returns). Ratios
are reported, never asserted: timings belong to the benchmark, not to tests; the interleaving helper is
checked on hand-made timings."""

from __future__ import annotations

import pytest

from ars_dist.config import Config
from ars_dist.experiments import bench, bench_ratios


@pytest.mark.slow
def test_bench_runs_and_its_equality_checks_hold(ray_local) -> None:
    config = Config().replace(**{"ars.directions": 2, "ars.top_directions": 2, "scenario.platoon.hdvs": 1,
                                 "logging.mcap": "none"})
    out = bench.run(config, episodes=1, iterations=2, repeats=2, loop_pairs=1)  # the last iteration evaluates
    assert out["traci_identical_to_libsumo"] is True
    assert out["traci_loop_same_returns"] is True and out["traci_loop_pairs"] == 1
    assert set(out["iteration_rollout_wall_s"]) == {"1", "2"} and out["directions"] == 2
    assert set(out["goals"]) >= {"env_over_raw<=1.25", "driver_overhead<=0.03", "scaling_1_over_2>=1.85"}
    # every ratio: 2 interleaved repeats, its median at its name, inside its range
    for name in ("env_over_raw", "traci_over_libsumo", "speedup_vs_traci_loop", "parallel_efficiency",
                 "scaling_1_over_2", "rollout_busy_2_over_1", "driver_overhead", "logging_cost"):
        summary = out["ranges"][name]
        assert summary["repeats"] == 2 and len(summary["values"]) == 2
        assert summary["min"] <= out[name] == summary["median"] <= summary["max"]
    # per process role: the rollout workers used the most CPU; the driver and Ray's raylet are listed too
    share = out["process_cpu_share"]
    assert max(share, key=share.get) == "rollout workers" and {"driver", "raylet"} <= set(share)


def test_interleaved_ratios_give_the_median_and_range_of_the_per_repeat_ratios() -> None:
    # A/B/A/B/A/B: A took 10, 12, 9 s and B 5, 4, 6 s → ratios 2, 3, 1.5
    summary = bench_ratios.ratio_range([10.0, 12.0, 9.0], [5.0, 4.0, 6.0])
    assert summary == {"median": 2.0, "min": 1.5, "max": 3.0, "repeats": 3, "values": [2.0, 3.0, 1.5]}
    # a cost (ratio − 1), e.g. logging: 1.05, 1.10, 1.00 → median 0.05, range 0 … 0.10
    cost = bench_ratios.shifted(bench_ratios.ratio_range([2.1, 2.2, 2.0], [2.0, 2.0, 2.0]), -1.0)
    assert cost["median"] == pytest.approx(0.05) and cost["min"] == pytest.approx(0.0)
    assert cost["max"] == pytest.approx(0.10)
    with pytest.raises(ValueError, match="as many numerators as denominators"):
        bench_ratios.ratio_range([1.0], [1.0, 2.0])


def test_the_bench_refuses_no_repeats() -> None:
    from ars_dist.errors import BadInput

    with pytest.raises(BadInput, match=r"^--repeats: at least 1 interleaved repeat, got 0$"):
        bench.measure(Config(), episodes=1, growth=False, repeats=0)


def test_bench_refuses_a_begin_it_cannot_time() -> None:
    """The raw-SUMO side of the bench runs from t = 0: a config with scenario.begin is one line, before Ray."""
    from ars_dist.config import Config
    from ars_dist.errors import BadInput

    with pytest.raises(BadInput, match=r"^scenario.begin: the bench times episodes from t = 0, got 25200$"):
        bench.measure(Config().replace(**{"scenario.begin": 25200.0}), episodes=1, growth=False)
