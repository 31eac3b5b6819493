"""Distributed ARS on real Ray actors: determinism across worker counts, the toy optimum."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ars_dist.config import Config
from ars_dist.experiments import evaluation
from ars_dist.experiments.trainer import TrainState, train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import provenance
from ars_dist.store.run_files import RunDir, theta_sha256
from ars_dist.store.snapshots import inspect
from ars_workers.examples import toy_env

# Small but real: the paper's scenario with a 1+1 platoon, 2 directions, 3 iterations.
SMALL = {
    "scenario.platoon.hdvs": 1, "ars.iterations": 3, "ars.directions": 2, "ars.top_directions": 1,
    "eval.every": 0, "eval.episodes": 1,
}


def _train(config: Config, workers: int, out: Path) -> str:
    pool = WorkerPool(config, workers)
    try:
        state = train(config, pool, RunDir.create(out, config))
    finally:
        pool.shutdown()
    return theta_sha256(state.theta)


@pytest.mark.slow
def test_theta_is_bit_identical_whatever_the_worker_count(ray_local, tmp_path: Path) -> None:
    config = Config().replace(**SMALL)
    one = _train(config, 1, tmp_path / "w1")
    two = _train(config, 2, tmp_path / "w2")
    again = _train(config, 2, tmp_path / "w2-again")
    other = _train(config.replace(seed=1), 2, tmp_path / "seed1")
    assert one == two == again
    assert other != one
    assert inspect(tmp_path / "w2") == {
        "iteration": 3, "theta_sha256": two, "obs_count": inspect(tmp_path / "w1")["obs_count"],
        "config_sha256": config.sha256(),
    }
    assert inspect(tmp_path / "w2")["obs_count"] > 100
    print(f"theta_sha256 workers=1 {one} workers=2 {two} seed=1 {other}")


def test_toy_env_reaches_its_known_optimum(ray_local, tmp_path: Path) -> None:
    config = Config().replace(**{
        "workers.env": "ars_workers.examples.toy_env:make", "ars.iterations": 200, "ars.directions": 8,
        "ars.top_directions": 8, "ars.step_size": 0.05, "ars.noise": 0.02, "eval.every": 0, "eval.episodes": 4,
    })
    pool = WorkerPool(config, 2)
    try:
        assert pool.observation_names == toy_env.ToyLinearEnv.observation_names
        seeds = evaluation.eval_seeds(config)
        start = evaluation.evaluate(pool, ["ars"], seeds, (np.zeros(4), np.zeros(4), np.ones(4)))["ars"]["return"]
        state = train(config, pool, RunDir.create(tmp_path / "toy", config))
        mean, std = state.stats.mean_std()
        final = evaluation.evaluate(pool, ["ars"], seeds, (state.theta, mean, std))["ars"]["return"]
    finally:
        pool.shutdown()
    # θ* in normalised coordinates is w·std, so θ / std must recover w (to 0.15: ARS' σ_R-scaled step
    # does not shrink near the optimum), and the return (optimum 0) must close 99.5% of the gap from θ = 0.
    effective = state.theta / std
    np.testing.assert_allclose(effective, toy_env.WEIGHTS, atol=0.15)
    assert start < -50
    assert final > 5e-3 * start


# The toy env with α too large: the validation return peaks early, then falls (the best-θ tests below).
PEAKING = {"workers.env": "ars_workers.examples.toy_env:make", "ars.iterations": 12, "ars.directions": 4,
           "ars.top_directions": 2, "ars.step_size": 1.0, "ars.noise": 0.05, "eval.every": 1, "eval.episodes": 2,
           "logging.mcap": "none"}


def test_policy_best_keeps_the_peak_of_the_validation_return(ray_local, tmp_path: Path) -> None:
    """A run whose validation return falls after an early peak (α too large for the toy env) keeps the peak's
    θ in policy_best.npz: the θ a shorter run that stops at the peak ends with, bit for bit."""
    import json

    from ars_dist.store.run_files import load_policy

    config = Config().replace(**PEAKING)
    pool = WorkerPool(config, 2)
    try:
        train(config, pool, RunDir.create(tmp_path / "long", config))
        returns = [json.loads(line)["eval_return"] for line in (tmp_path / "long" / "metrics.jsonl").open()]
        peak = 1 + int(np.argmax(returns))
        short = config.replace(**{"ars.iterations": peak})
        stopped = train(short, pool, RunDir.create(tmp_path / "short", short))
    finally:
        pool.shutdown()
    best, final = load_policy(tmp_path / "long" / "policy_best.npz"), load_policy(tmp_path / "long" / "policy.npz")
    assert peak < 12 and returns[peak - 1] > returns[-1] + 10  # it did fall after the peak
    assert best.iteration == peak and final.iteration == 12
    assert theta_sha256(best.theta) == theta_sha256(stopped.theta) != theta_sha256(final.theta)
    assert best.stats.count == stopped.stats.count


def test_eval_at_start_keeps_the_starting_policy_when_training_never_beats_it(ray_local, tmp_path: Path) -> None:
    """eval.at_start: θ = 0 competes for policy_best.npz. With α far too large every update lands far off
    (the toy env's θ = 0 earns about −60), so the best is iteration 0's θ = 0; the training itself is the same
    run bit for bit (the extra evaluation moves neither θ nor the statistics)."""
    import json

    from ars_dist.store.run_files import load_policy

    config = Config().replace(**(PEAKING | {"ars.iterations": 3, "ars.step_size": 100.0}))
    pool = WorkerPool(config, 2)
    try:
        runs = {at: train(c, pool, RunDir.create(tmp_path / str(at), c))
                for at, c in ((False, config), (True, config.replace(**{"eval.at_start": True})))}
    finally:
        pool.shutdown()
    returns = [json.loads(line)["eval_return"] for line in (tmp_path / "True" / "metrics.jsonl").open()]
    best = load_policy(tmp_path / "True" / "policy_best.npz")
    assert runs[True].best_eval["iteration"] == 0 and best.iteration == 0 and not best.theta.any()
    assert -80 < runs[True].best_eval["return"] < -40 and max(returns) < runs[True].best_eval["return"]
    assert runs[False].best_eval["iteration"] >= 1 and load_policy(tmp_path / "False" / "policy_best.npz").theta.any()
    assert theta_sha256(runs[True].theta) == theta_sha256(runs[False].theta)
    # the learning curve (result.json's) starts at iteration 0 with that evaluation; without at_start it does not
    curve = RunDir(tmp_path / "True").learning_curve()
    assert curve[0] == {"iteration": 0, "episodes": 0, "env_steps": 0, "elapsed_s": 0.0,
                        "eval_return": runs[True].best_eval["return"]}
    assert [p["iteration"] for p in curve[1:]] == [1, 2, 3]
    assert RunDir(tmp_path / "False").learning_curve()[0]["iteration"] == 1


def test_eval_stop_at_ends_training_at_the_first_evaluation_reaching_it(ray_local, tmp_path: Path) -> None:
    """eval.stop_at: the run ends at the first evaluation whose return reaches it, with a checkpoint there, its
    θ bit for bit a run of that many iterations; resumed, it trains no further. A target never reached trains
    all ars.iterations."""
    import json

    from ars_dist.config import ConfigError
    from ars_dist.store import checkpoints
    from ars_dist.store.run_files import load_policy

    config = Config().replace(**PEAKING)
    pool = WorkerPool(config, 2)
    try:
        full = train(config, pool, RunDir.create(tmp_path / "full", config))
        returns = [json.loads(line)["eval_return"] for line in (tmp_path / "full" / "metrics.jsonl").open()]
        first = next(i for i, r in enumerate(returns) if r > returns[0])  # the first evaluation above the first
        target = returns[first]
        stopping = config.replace(**{"eval.stop_at": target})
        stopped = train(stopping, pool, RunDir.create(tmp_path / "stop", stopping))
        short = config.replace(**{"ars.iterations": first + 1})
        same = train(short, pool, RunDir.create(tmp_path / "short", short))
        resumed = train(stopping, pool, RunDir.open(tmp_path / "stop"),
                        state=TrainState.from_checkpoint(checkpoints.latest(tmp_path / "stop")))
        never = config.replace(**{"eval.stop_at": max(returns) + 1.0})
        unreached = train(never, pool, RunDir.create(tmp_path / "never", never))
    finally:
        pool.shutdown()
    assert 1 <= first < 11 and stopped.iteration == first + 1
    assert stopped.best_eval["return"] == target and stopped.best_eval["iteration"] == first + 1
    assert theta_sha256(stopped.theta) == theta_sha256(same.theta) != theta_sha256(full.theta)
    assert len((tmp_path / "stop" / "metrics.jsonl").read_text().splitlines()) == first + 1
    assert checkpoints.latest(tmp_path / "stop").iteration == first + 1
    assert load_policy(tmp_path / "stop" / "policy.npz").iteration == first + 1
    assert resumed.iteration == first + 1 and theta_sha256(resumed.theta) == theta_sha256(stopped.theta)
    assert len((tmp_path / "stop" / "metrics.jsonl").read_text().splitlines()) == first + 1
    assert unreached.iteration == 12 and theta_sha256(unreached.theta) == theta_sha256(full.theta)
    # the key leaves the config hash of a run without it as it was; with eval.every 0 it is refused by name
    assert Config().replace(**{"eval.stop_at": None}).sha256() == Config().sha256()
    with pytest.raises(ConfigError, match=r"eval: stop_at 325 needs evaluations during training: set eval.every > 0"):
        Config().replace(**{"eval.stop_at": 325, "eval.every": 0})


def test_a_sweep_with_policy_best_evaluates_the_peak(ray_local, tmp_path: Path) -> None:
    """Sweep key `policy: best`: the cell evaluates policy_best.npz (the peak of the validation return), says
    so in result.json, and its return is that θ's on the same seeds; `policy: final` evaluates policy.npz."""
    import json
    import threading

    from ars_dist.experiments import evaluation
    from ars_dist.experiments.sweep_grid import Cell
    from ars_dist.experiments.sweep_run import run_cell
    from ars_dist.store.run_files import RunFileError, load_policy

    config = Config().replace(**PEAKING)
    pool = WorkerPool(config, 2)
    try:
        found = {policy: run_cell(pool, Cell("seed=0", {"seed": 0}, config), tmp_path / policy, {},
                                  threading.Lock(), ["ars"], policy=policy) for policy in ("best", "final")}
        run = tmp_path / "best" / "cells" / "seed=0" / "run"
        best = load_policy(run / "policy_best.npz")
        mean, std = best.stats.mean_std()
        by_hand = evaluation.evaluate(pool, ["ars"], found["best"]["seeds"], (best.theta, mean, std))["ars"]
        # an evaluate_in setting added after the cell finished: its policy evaluated there, nothing retrained
        # (a setting the toy env ignores: the same returns as the cell's own evaluation of the peak)
        rows = (run / "metrics.jsonl").read_text()
        later = run_cell(pool, Cell("seed=0", {"seed": 0}, config), tmp_path / "best", {}, threading.Lock(), ["ars"],
                         evaluate_in={"again": {"mdp.horizon": 30}}, policy="best")
        again = later["evaluated_in"]["again"]
        assert again["overrides"] == {"mdp.horizon": 30} and again["provenance"]["commit"]
        assert again["controllers"]["ars"]["return"] == by_hand["return"]
        assert (run / "metrics.jsonl").read_text() == rows
        assert json.loads((run.parent / "result.json").read_text()) == json.loads(json.dumps(later))
        (run / "policy_best.npz").write_bytes((run / "policy.npz").read_bytes())  # not the θ the result names
        with pytest.raises(RunFileError, match="is iteration 12, but seed=0's result.json evaluated iteration"):
            run_cell(pool, Cell("seed=0", {"seed": 0}, config), tmp_path / "best", {}, threading.Lock(), ["ars"],
                     evaluate_in={"more": {"mdp.horizon": 40}}, policy="best")
    finally:
        pool.shutdown()
    returns = [json.loads(line)["eval_return"] for line in (run / "metrics.jsonl").open()]
    assert found["best"]["policy"] == "best" and found["best"]["policy_iteration"] == 1 + int(np.argmax(returns))
    assert found["best"]["policy_iteration"] < 12
    assert found["best"]["controllers"]["ars"]["return"] == by_hand["return"]
    assert found["final"]["policy"] == "final" and found["final"]["policy_iteration"] == 12
    assert found["final"]["controllers"]["ars"]["return"] < found["best"]["controllers"]["ars"]["return"]


def _ars_by_hand(config: Config) -> np.ndarray:
    """Algorithm 1 / V1 by hand, in this process, from the paper's text: iteration j acts with θ_j ± νδ on
    the state normalised by the mean and std of every state met in iterations < j (σ_0 = 0, Σ_0 = I; V1:
    always the raw state), then adds this iteration's states: each state a policy acted on, in 2N rollouts."""
    from ars_dist.algo import ars
    from ars_dist.algo.policy import LinearPolicy

    cfg, theta, seen = config.ars, np.zeros(4), []
    for j in range(cfg.iterations):
        rows = np.concatenate(seen) if seen and cfg.normalize else np.zeros((0, 4))
        mean, std = (rows.mean(axis=0), rows.std(axis=0)) if len(rows) else (np.zeros(4), np.ones(4))
        deltas = ars.directions(config.seed, j, cfg.directions, 4)
        r = np.zeros((2, cfg.directions))
        for k in range(cfg.directions):
            seed = ars.env_seed(config.seed, j, k, *config.seeds.train)
            for i, sign in enumerate((+1, -1)):
                act = LinearPolicy(theta + sign * cfg.noise * deltas[k], mean, std)
                env, states, done = toy_env.ToyLinearEnv(), [], False
                x = env.reset(seed)
                while not done:
                    states.append(x)
                    x, reward, done, _ = env.step(act(x))
                    r[i, k] += reward
                seen.append(np.array(states))
        theta = ars.ars_step(theta, deltas, r[0], r[1], cfg.top_directions, cfg.step_size).theta
    return theta


def test_v1_and_v2_are_the_papers_algorithm_computed_by_hand(ray_local, tmp_path: Path) -> None:
    config = Config().replace(**{
        "workers.env": "ars_workers.examples.toy_env:make", "ars.iterations": 3, "ars.directions": 2,
        "ars.top_directions": 1, "ars.step_size": 0.05, "ars.noise": 0.1, "eval.every": 0, "eval.episodes": 1,
    })
    v1 = config.replace(**{"ars.normalize": False})
    # the default leaves the hash (and every published config) as it was
    assert "normalize" not in config.to_dict()["ars"] and config.replace(**{"ars.normalize": True}) == config
    assert v1.sha256() != config.sha256()
    pool = WorkerPool(v1, 2)
    try:
        state = train(v1, pool, RunDir.create(tmp_path / "v1", v1))
        v2_state = train(config, pool, RunDir.create(tmp_path / "v2", config))
    finally:
        pool.shutdown()
    assert state.stats.count == 0 and inspect(tmp_path / "v1")["obs_count"] == 0
    by_hand = _ars_by_hand(v1)
    np.testing.assert_allclose(state.theta, by_hand, rtol=1e-12)
    # V2, the same by hand: the statistics' order (frozen within an iteration, this iteration's states added
    # after its update) and contents (every state acted on, 12 rollouts of 20 steps) as the paper states them
    assert v2_state.stats.count == 3 * 2 * 2 * 20
    np.testing.assert_allclose(v2_state.theta, _ars_by_hand(config), rtol=1e-9)
    assert not np.allclose(v2_state.theta, by_hand, rtol=1e-3)  # normalised states give another θ


def test_an_interrupted_sweep_cell_resumes_from_its_checkpoint_to_the_uninterrupted_theta(ray_local,
                                                                                           tmp_path: Path) -> None:
    """A sweep cell cut after iteration 2 of 3 (its run folder banked with checkpoint 2) continues from that
    checkpoint, not from scratch: the same θ, bit for bit, as the cell run whole, with the same learning curve
    and one metrics row per iteration; a checkpoint made with another config is not resumed."""
    import json
    import threading

    from ars_dist.experiments.sweep_grid import Cell
    from ars_dist.experiments.sweep_run import run_cell
    from ars_dist.store.run_files import load_policy

    config = Config().replace(**SMALL, **{"checkpoint.every": 1, "logging.mcap": "none"})
    cell = Cell("seed=0", {"seed": 0}, config)

    class Cut(Exception):
        pass

    def cut_after_two(row: dict) -> None:
        if row["iteration"] == 2:
            raise Cut

    pool = WorkerPool(config, 2)
    try:
        whole = run_cell(pool, cell, tmp_path / "whole", {}, threading.Lock(), ["ars"])
        run = tmp_path / "cut" / "cells" / "seed=0" / "run"
        with pytest.raises(Cut):
            train(config, pool, RunDir.create(run, config), cut_after_two)
        assert sorted(p.name for p in (run / "checkpoints").iterdir()) == ["ckpt-000001", "ckpt-000002"]
        resumed = run_cell(pool, cell, tmp_path / "cut", {}, threading.Lock(), ["ars"])
        other = tmp_path / "other" / "cells" / "seed=0" / "run"  # seed 1's checkpoints in seed 0's cell
        with pytest.raises(Cut):
            train(config.replace(seed=1), pool, RunDir.create(other, config.replace(seed=1)), cut_after_two)
        fresh = run_cell(pool, cell, tmp_path / "other", {}, threading.Lock(), ["ars"])
    finally:
        pool.shutdown()
    theta = theta_sha256(load_policy(tmp_path / "whole" / "cells" / "seed=0" / "run" / "policy.npz").theta)
    assert theta_sha256(load_policy(run / "policy.npz").theta) == theta
    assert resumed["resumed_from_iteration"] == 2 and "resumed_from_iteration" not in whole
    # the commit that trained up to the checkpoint (this checkout's: the cut ran in this process)
    assert resumed["resumed_from_commit"] == provenance.code_commit()["commit"] is not None
    assert resumed["controllers"] == whole["controllers"] and resumed["policy_iteration"] == 3
    assert [json.loads(line)["iteration"] for line in (run / "metrics.jsonl").open()] == [1, 2, 3]
    assert ([(p["iteration"], p["episodes"]) for p in resumed["learning_curve"]]
            == [(p["iteration"], p["episodes"]) for p in whole["learning_curve"]])
    assert "resumed_from_iteration" not in fresh and fresh["controllers"] == whole["controllers"]
    rows = [json.loads(line) for line in (run / "metrics.jsonl").open()]  # both sessions' iterations
    assert resumed["learning_curve"][-1]["train_wall_s"] == pytest.approx(sum(r["wall_s"] for r in rows), abs=1e-3)
    assert resumed["learning_curve"][-1]["elapsed_s"] < resumed["learning_curve"][-1]["train_wall_s"]
    assert resumed["provenance"]["wall_s"] > sum(r["wall_s"] for r in rows)  # all three iterations, and the test
