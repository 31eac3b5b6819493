"""ARS with m actions (θ ∈ R^{m×p}) and on Gymnasium environments, on real Ray actors: a two-input LQR
learned close to its Riccati optimum, Pendulum-v1 bit-identical for 1 and 2 workers, an m = 2 policy file
through `inspect` and `eval`, the survival-bonus shift, and the errors a bad gymnasium env gets."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from ars_dist.algo import ars
from ars_dist.algo.policy import LinearPolicy, stored_params_problem, theta_shape
from ars_dist.config import Config
from ars_dist.errors import BadInput
from ars_dist.experiments.trainer import train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store.run_files import RunDir, theta_sha256
from ars_dist.store.snapshots import inspect, load_snapshot
from ars_dist.store.trust import check_trusted
from ars_workers.examples import lqr_env
from ars_workers.rollouts import run_rollout
from tests.helpers import run_cli

LQR = {"workers.env": "ars_workers.examples.lqr_env:make", "ars.iterations": 100, "ars.directions": 8,
       "ars.top_directions": 4, "ars.step_size": 0.02, "ars.noise": 0.02, "eval.every": 0, "eval.episodes": 4,
       "logging.mcap": "none"}
PENDULUM = {"workers.env": "gymnasium:Pendulum-v1", "workers.env_kwargs": {"max_episode_steps": 60},
            "ars.iterations": 3, "ars.directions": 4, "ars.top_directions": 2, "ars.step_size": 0.02,
            "ars.noise": 0.03, "eval.every": 0, "eval.episodes": 2, "logging.mcap": "none"}


def _train(config: Config, workers: int, out: Path):
    pool = WorkerPool(config, workers)
    try:
        return train(config, pool, RunDir.create(out, config)), pool.action_dim_for(config)
    finally:
        pool.shutdown()


def test_matrix_step_is_the_vector_step_reshaped() -> None:
    rng = np.random.default_rng(0)
    theta, deltas = rng.standard_normal((2, 3)), rng.standard_normal((6, 2, 3))
    r_plus, r_minus = rng.standard_normal(6), rng.standard_normal(6)
    matrix = ars.ars_step(theta, deltas, r_plus, r_minus, 3, 0.1)
    vector = ars.ars_step(theta.reshape(-1), deltas.reshape(6, -1), r_plus, r_minus, 3, 0.1)
    assert matrix.theta.shape == (2, 3)
    np.testing.assert_array_equal(matrix.theta.reshape(-1), vector.theta)
    assert matrix.step_norm == vector.step_norm


def test_matrix_policy_acts_per_row_and_files_hold_its_shape() -> None:
    theta = np.array([[1.0, 2.0, 0.0], [0.0, -1.0, 4.0]])
    mean, std = np.array([1.0, 0.0, 0.0]), np.array([2.0, 1.0, 0.0])  # a constant third value: ignored
    np.testing.assert_allclose(LinearPolicy(theta, mean, std)(np.array([3.0, 1.0, 9.0])), [3.0, -1.0])
    assert isinstance(LinearPolicy(theta[0], mean, std)(np.zeros(3)), float)  # m = 1: a float, as always
    assert theta_shape(1, 3) == (3,) and theta_shape(2, 3) == (2, 3)
    stats = {"obs_mean": mean, "obs_m2": std**2, "obs_count": np.array(5)}
    assert stored_params_problem(theta, stats, 3) is None
    assert "theta must be 3 floats or m × 3" in stored_params_problem(theta[:1], stats, 3)
    assert "got shape (2, 4)" in stored_params_problem(np.zeros((2, 4)), stats, 3)


def test_two_input_lqr_is_learned_to_within_3_percent_of_riccati(ray_local, tmp_path: Path) -> None:
    """With the Riccati cost-to-go as terminal cost, u = −Kx is the best of all policies; ARS' 2 × 3 θ
    after 100 iterations costs 1.7 % more on 100 held-out seeds (measured), doing nothing 121 % more."""
    config = Config().replace(**LQR)
    state, actions = _train(config, 2, tmp_path / "lqr")
    assert actions == 2 and state.theta.shape == (2, 3)
    policy = LinearPolicy(state.theta, *state.stats.mean_std())
    _P, K = lqr_env.riccati()
    env, seeds = lqr_env.LQREnv(), range(200_000, 200_100)
    learned = np.mean([-run_rollout(env, s, policy).total_return for s in seeds])
    optimal = np.mean([-run_rollout(env, s, lambda x: -K @ x).total_return for s in seeds])
    idle = np.mean([-run_rollout(env, s, lambda x: np.zeros(2)).total_return for s in seeds])
    assert idle / optimal > 2.0
    assert 1.0 <= learned / optimal < 1.03, (learned, optimal)


def test_pendulum_is_bit_identical_on_1_and_2_workers(ray_local, tmp_path: Path) -> None:
    pytest.importorskip("gymnasium")
    config = Config().replace(**PENDULUM)
    (one, m), (two, _) = _train(config, 1, tmp_path / "w1"), _train(config, 2, tmp_path / "w2")
    assert m == 1 and one.theta.shape == (3,)  # Pendulum has one action: θ is a vector, as for the platoon
    assert theta_sha256(one.theta) == theta_sha256(two.theta) == inspect(tmp_path / "w2")["theta_sha256"]
    assert one.stats.count == two.stats.count == 3 * 2 * 4 * 60  # 3 iterations × 2K rollouts × 60 states
    assert np.any(one.theta != 0)
    curve = RunDir(tmp_path / "w2").learning_curve()  # the final iteration always evaluates
    assert [(c["iteration"], c["episodes"], c["env_steps"]) for c in curve] == [(3, 24, 1440)]
    from tools.results_tables import episodes_to_threshold

    assert episodes_to_threshold(curve, curve[0]["eval_return"]) == 24
    assert episodes_to_threshold(curve, curve[0]["eval_return"] + 1e-9) is None


def test_bench_on_a_gymnasium_env(ray_local) -> None:
    pytest.importorskip("gymnasium")
    from ars_dist.experiments import bench

    config = Config().replace(**(PENDULUM | {"workers.env_kwargs": {}}))  # Pendulum's own 200-step episodes
    out = bench.run_env(config, directions=(4, 230))
    assert out["theta_shape"] == [3]
    for workers in ("workers_1", "workers_2"):
        row = out[workers]
        assert row["rollouts_per_s"] * row["rollout_wall_s"] == pytest.approx(2 * 4)
        assert row["env_steps_per_s"] * row["rollout_wall_s"] == pytest.approx(2 * 4 * 200)
    assert set(out["driver_cost_by_directions"]) == {"this_env", "humanoid_17x376"}
    humanoid = out["driver_cost_by_directions"]["humanoid_17x376"]["230"]
    assert humanoid["total_s"] == pytest.approx(humanoid["directions_s"] + humanoid["update_s"] + humanoid["merge_s"])
    assert 0 < out["driver_overhead"] < 1


def test_reward_shift_subtracts_per_step_in_training_only(ray_local) -> None:
    from ars_dist.protocol import EpisodeTask, PairTask
    from ars_workers.rollout_worker import RolloutWorker

    config = Config().replace(**LQR)
    plain = RolloutWorker(config.to_dict())
    shifted = RolloutWorker(config.replace(**{"ars.reward_shift": 2.5}).to_dict())
    params = (np.zeros((2, 3)), np.zeros(3), np.ones(3))
    task = PairTask(0, 0, 7, np.ones((2, 3)), None)
    a, b = plain.run_pair(params, task).result, shifted.run_pair(params, task).result
    assert a.steps == 60 and b.r_plus == pytest.approx(a.r_plus - 2.5 * 30)
    assert b.r_minus == pytest.approx(a.r_minus - 2.5 * 30)
    episode = EpisodeTask("ars", 7, None)
    evaluated = [w.run_episode(params, episode).result["total_return"] for w in (plain, shifted)]
    assert evaluated[0] == evaluated[1]


def test_m2_policy_file_through_inspect_and_eval(ray_local, tmp_path: Path) -> None:
    config = Config().replace(**(LQR | {"ars.iterations": 2}))
    state, _ = _train(config, 1, tmp_path / "run")
    proc = run_cli("inspect", str(tmp_path / "run" / "policy.npz"))
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["theta_sha256"] == theta_sha256(state.theta)
    assert load_snapshot(tmp_path / "run").theta.shape == (2, 3)
    out = tmp_path / "eval.json"
    proc = run_cli("eval", str(tmp_path / "run"), "--episodes", "3", "--workers", "1", "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(out.read_text())
    assert list(doc["controllers"]) == ["ars"]  # no IDM: it drives the platoon env only
    policy = LinearPolicy(state.theta, *state.stats.mean_std())
    expected = np.mean([run_rollout(lqr_env.LQREnv(), s, policy).total_return for s in doc["seeds"]])
    assert doc["controllers"]["ars"]["return"] == pytest.approx(expected, rel=1e-12)
    assert "| ars | " in proc.stdout and "| return |" in proc.stdout
    proc = run_cli("eval", str(tmp_path / "run"), "--controllers", "ars,idm", "--workers", "1")
    assert proc.returncode == 2
    assert "--controllers idm: a baseline of the platoon env, but workers.env is 'ars_workers.examples.lqr_env:make'" \
        in proc.stderr


def test_gymnasium_env_errors_name_the_problem(tmp_path: Path) -> None:
    pytest.importorskip("gymnasium")
    config = Path(__file__).resolve().parents[1] / "configs" / "quickstart.yaml"
    proc = run_cli("train", str(config), "--set", "workers.env=gymnasium:NoSuchEnv-v0", "--out", str(tmp_path / "a"))
    assert proc.returncode == 2 and "workers.env: gymnasium:NoSuchEnv-v0: Environment `NoSuchEnv` doesn't exist" \
        in proc.stderr
    assert not (tmp_path / "a").exists()
    from ars_workers.env_factory import resolve
    from ars_workers.env_protocol import EnvFactoryError

    discrete = r"gymnasium:CartPole-v1 has an action space Discrete\(2\); ARS needs a 1-D Box"
    with pytest.raises(EnvFactoryError, match=discrete):
        resolve("gymnasium:CartPole-v1")(Config())
    with pytest.raises(EnvFactoryError, match="workers.env_kwargs: gymnasium:Pendulum-v1 does not take them"):
        resolve("gymnasium:Pendulum-v1")(Config().replace(**{"workers.env_kwargs": {"no_such_arg": 1}}))


def test_clip_actions_false_passes_the_raw_action_to_the_env() -> None:
    # MountainCarContinuous clamps the force itself but charges 0.1·a² on the raw action, as MuJoCo's tasks
    # charge their control cost: one step of a = 5 costs 0.1 clipped to the space, 2.5 raw.
    pytest.importorskip("gymnasium")
    from ars_workers.env_factory import resolve

    rewards = {}
    for clip in (True, False):
        config = Config().replace(**{"workers.env": "gymnasium:MountainCarContinuous-v0", "workers.clip_actions": clip})
        env = resolve(config.workers.env)(config)
        env.reset(1)
        rewards[clip] = env.step(np.array([5.0]))[1]
        env.close()
    assert rewards == {True: pytest.approx(-0.1, abs=1e-6), False: pytest.approx(-2.5, abs=1e-6)}
    # the default is the published configs' own: their sha256 does not move
    assert Config().replace(**{"workers.clip_actions": True}).sha256() == Config().sha256()
    assert Config().replace(**{"workers.clip_actions": False}).sha256() != Config().sha256()


def test_a_gymnasium_sweep_tabulates_returns(tmp_path: Path) -> None:
    """`ars-dist sweep` and `report` on a gymnasium task, and Mania et al.'s table from the published folder."""
    pytest.importorskip("gymnasium")
    from tools import publish, results_tables

    spec = tmp_path / "pend.yaml"
    spec.write_text(f"""
name: pend
base: {Path(__file__).resolve().parents[1] / "configs" / "mujoco" / "halfcheetah.yaml"}
set: {{workers.env: "gymnasium:Pendulum-v1", ars.iterations: 2, ars.directions: 2, ars.top_directions: 1,
       eval.every: 1, eval.episodes: 2}}
grid:
  seed: [0, 1]
controllers: [ars]
parallel: 2
""")
    out = tmp_path / "out"
    proc = run_cli("sweep", str(spec), "--out", str(out))
    assert proc.returncode == 0, proc.stderr[-2000:]
    results = json.loads((out / "results.json").read_text())["cells"]
    mean = np.mean([r["controllers"]["ars"]["return"] for r in results])
    assert [len(r["learning_curve"]) for r in results] == [2, 2]
    assert f"| 2 | {mean:.1f} |" in (out / "results.md").read_text()
    proc = run_cli("report", str(out))
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = (out / "report" / "README.md").read_text()  # no vehicles: the table and the curves, no platoon figures
    assert f"| 2 | {mean:.1f} |" in text and "](training.png)" in text and "timespace" not in text
    assert (out / "report" / "training.png").stat().st_size > 1000

    publish.publish(out, tmp_path / "results" / "mania" / "pendulum")
    first = min(r["learning_curve"][0]["eval_return"] for r in results)  # both seeds reach it at their first eval
    row = results_tables.mania_table(tmp_path / "results" / "mania", {"Pendulum": (first, 0)}).splitlines()[2]
    assert row.startswith(f"| Pendulum-v1 | {first} | 0 | 4, 4 | 2/2 (0.34–1.00) | 8 | {mean:.0f} ± ")


def test_a_matrix_run_resumes_bit_for_bit(ray_local, tmp_path: Path) -> None:
    from ars_dist.experiments.trainer import TrainState
    from ars_dist.store import checkpoints

    config = Config().replace(**(LQR | {"ars.iterations": 4, "checkpoint.every": 2}))
    pool = WorkerPool(config, 2)
    try:
        whole = train(config, pool, RunDir.create(tmp_path / "whole", config))
        half = config.replace(**{"ars.iterations": 2})
        train(half, pool, RunDir.create(tmp_path / "half", half))
        ckpt = checkpoints.latest(tmp_path / "half")
        assert ckpt.theta.shape == (2, 3) and ckpt.iteration == 2
        resumed = train(config, pool, RunDir.create(tmp_path / "resumed", config),
                        state=TrainState.from_checkpoint(ckpt))
    finally:
        pool.shutdown()
    assert theta_sha256(resumed.theta) == theta_sha256(whole.theta)


def test_the_platoon_env_names_agree_with_the_factory() -> None:
    from ars_dist.config import PLATOON_ENVS
    from ars_dist.store.trust import BUILTIN_ENVS
    from ars_workers.env_factory import DEFAULT_ENV

    assert set(PLATOON_ENVS) == {"default", DEFAULT_ENV} and set(PLATOON_ENVS) <= set(BUILTIN_ENVS)
    assert Config().workers.runs_platoon and not Config().replace(**LQR).workers.runs_platoon


def test_trust_rule_for_gymnasium_ids() -> None:
    """A registered id runs gymnasium's own code; `gymnasium:pkg:Env-v0` would import pkg first: refused."""
    plain = Config().replace(**{"workers.env": "gymnasium:Pendulum-v1"})
    check_trusted(plain, Path("run"), [], trust=False)  # no error
    foreign = Config().replace(**{"workers.env": "gymnasium:some_pkg:Env-v0"})
    with pytest.raises(BadInput, match="names workers.env 'gymnasium:some_pkg:Env-v0', which is not built"):
        check_trusted(foreign, Path("run"), [], trust=False)
    check_trusted(foreign, Path("run"), [], trust=True)  # --trust lets it through


def test_a_matrix_run_resumes_from_the_command_line(tmp_path: Path) -> None:
    """`ars-dist train --resume` of a run with θ of shape m × p (every MuJoCo task): it used to compare the
    checkpoint's m with the env's p and refuse ("θ of 2 values but this config's env observes 3")."""
    import yaml

    config = tmp_path / "lqr.yaml"
    config.write_text(yaml.safe_dump(Config().replace(**(LQR | {"ars.iterations": 2, "checkpoint.every": 2}))
                                     .to_dict()))
    whole = run_cli("train", str(config), "--set", "ars.iterations=4", "--out", str(tmp_path / "whole"),
                    "--workers", "1")
    half = run_cli("train", str(config), "--out", str(tmp_path / "half"), "--workers", "1")
    assert whole.returncode == 0 and half.returncode == 0, whole.stderr + half.stderr
    resumed = run_cli("train", "--resume", str(tmp_path / "half"), "--set", "ars.iterations=4", "--force",
                      "--workers", "1")
    assert resumed.returncode == 0, resumed.stderr
    assert "resuming" in resumed.stderr and "(iteration 2;" in resumed.stderr
    assert json.loads(resumed.stdout)["theta_sha256"] == json.loads(whole.stdout)["theta_sha256"]
    rows = (tmp_path / "half" / "metrics.jsonl").read_bytes()
    toy = "workers.env=ars_workers.examples.toy_env:make"  # an env observing 4 values
    other = run_cli("train", "--resume", str(tmp_path / "half"), "--set", toy, "--set", "ars.iterations=6", "--force",
                    "--workers", "1")
    assert other.returncode == 2 and ("has θ for 3 observations but this config's env observes 4"
                                      in other.stderr), other.stderr
    assert (tmp_path / "half" / "metrics.jsonl").read_bytes() == rows  # refused before anything is rewritten
