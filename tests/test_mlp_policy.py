"""Policy files of other libraries: the MLP forward pass, its file checks, `ars-dist eval --policy`, and
the PPO example's export (when stable-baselines3 is installed: `pip install -e '.[ppo]'`)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from ars_dist.algo import mlp_policy
from ars_dist.algo.policy import LinearPolicy
from ars_dist.config import Config
from ars_dist.experiments import evaluation
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import mlp_files
from tests.helpers import CONFIGS, run_cli

NAMES = ("x0", "x1")


def _spec(**changes) -> mlp_policy.MLPSpec:
    base = dict(weights=(np.array([[1.0, -2.0], [0.5, 0.0]]), np.array([[2.0, 1.0]])),
                biases=(np.array([0.0, 1.0]), np.array([-1.0])), activation="tanh",
                obs_mean=np.array([1.0, 0.0]), obs_std=np.array([2.0, 0.5]), obs_clip=1.5,
                observation_names=NAMES, label="ppo")
    base.update(changes)
    return mlp_policy.MLPSpec(**base)


def test_forward_pass_by_hand() -> None:
    # x = (5, 1): z = ((5−1)/2, (1−0)/0.5) = (2, 2), clipped to (1.5, 1.5);
    # hidden = tanh((1.5 − 3, 0.75 + 1)) = tanh(−1.5, 1.75); out = 2·tanh(−1.5) + tanh(1.75) − 1.
    expected = 2 * math.tanh(-1.5) + math.tanh(1.75) - 1
    assert mlp_policy.MLPPolicy(_spec())(np.array([5.0, 1.0])) == pytest.approx(expected, rel=1e-15)
    relu = mlp_policy.MLPPolicy(_spec(activation="relu", obs_clip=0.0))(np.array([5.0, 1.0]))
    assert relu == pytest.approx(2 * 0.0 + 1.0 * 2.0 - 1, rel=1e-15)  # hidden = relu(2 − 4, 1 + 1)


def test_file_round_trip_and_checks(tmp_path: Path) -> None:
    path = tmp_path / "p.npz"
    mlp_files.save(path, _spec())
    back = mlp_files.load(path)
    assert back.label == "ppo" and back.observation_names == NAMES and back.obs_clip == 1.5
    assert all(np.array_equal(a, b) for a, b in zip(back.weights, _spec().weights, strict=True))

    bad_shape = _spec(weights=(np.zeros((2, 3)), np.zeros((1, 2))))
    with pytest.raises(mlp_policy.MLPFileError, match=r"layer 0 has W\(2, 3\) and b\(2,\); expected W\(out, 2\)"):
        mlp_files.save(tmp_path / "bad.npz", bad_shape)
    assert not (tmp_path / "bad.npz").exists()
    with pytest.raises(mlp_policy.MLPFileError, match="the last layer has 2 outputs"):
        mlp_files.save(path, _spec(weights=(np.zeros((2, 2)),), biases=(np.zeros(2),)))
    with pytest.raises(mlp_policy.MLPFileError, match="obs_std > 0"):
        mlp_files.save(path, _spec(obs_std=np.array([1.0, 0.0])))
    np.savez(tmp_path / "theta.npz", theta=np.zeros(3))
    with pytest.raises(mlp_policy.MLPFileError, match=r"theta.npz: missing 'format'"):
        mlp_files.load(tmp_path / "theta.npz")


def test_eval_of_an_mlp_equal_to_the_linear_policy(ray_local) -> None:
    """A one-layer MLP holding θ and the ARS statistics drives the real scenario as the ARS policy does."""
    config = Config().replace(**{"scenario.platoon.hdvs": 1, "workers.count": 2})
    pool = WorkerPool(config, 2)
    try:
        names = pool.observation_names
        rng = np.random.default_rng(3)
        # ã = 1 − 0.15 v (the one-hot signal phase acts as a bias): a slow cruise, unlike IDM; θ is
        # stated in normalised units, with a std per dimension, so the MLP's normalisation is exercised.
        std = rng.uniform(0.5, 2.0, len(names))
        mean = np.zeros(len(names))
        theta = np.zeros(len(names))
        theta[names.index("ego_speed")] = -0.15
        theta[[i for i, n in enumerate(names) if n.startswith("signal_phase_")]] = 1.0
        theta = theta * std
        spec = mlp_policy.MLPSpec((theta[None, :],), (np.zeros(1),), "tanh", mean, std, 0.0, tuple(names), "lin")
        x = rng.normal(0, 10, len(names))
        assert mlp_policy.MLPPolicy(spec)(x) == pytest.approx(LinearPolicy(theta, mean, std)(x), rel=1e-12)
        seeds = [100000, 100001]
        results = evaluation.evaluate(pool, ["ars", "lin", "idm"], seeds, (theta, mean, std), external={"lin": spec})
    finally:
        pool.shutdown()
    for key in ("energy_per_vehicle_wh", "delay_per_vehicle_s", "return"):
        assert results["lin"][key] == pytest.approx(results["ars"][key], rel=1e-9)
    assert results["lin"]["energy_per_vehicle_wh"] < 0.6 * results["idm"]["energy_per_vehicle_wh"]  # 0.50 measured
    assert [e["seed"] for e in results["lin"]["episodes"]] == seeds


def test_cli_policy_errors(tmp_path: Path) -> None:
    config = str(CONFIGS / "quickstart.yaml")
    out = run_cli("eval", config, "--policy", "ppo")
    assert out.returncode == 2 and out.stderr.strip().endswith("--policy expects LABEL=FILE, got 'ppo'")
    out = run_cli("eval", config, "--policy", f"idm={tmp_path / 'x.npz'}")
    assert out.returncode == 2 and "label 'idm' must be new" in out.stderr
    out = run_cli("eval", config, "--policy", f"ppo={tmp_path / 'missing.npz'}")
    assert out.returncode == 2 and "cannot read MLP policy file" in out.stderr and "missing.npz" in out.stderr
    small = tmp_path / "small.npz"
    mlp_files.save(small, _spec())
    out = run_cli("eval", str(small))
    assert out.returncode == 2 and out.stderr.strip().endswith(f"evaluate it with --policy LABEL={small}")
    out = run_cli("eval", config, "--controllers", "idm,dqn")
    assert out.returncode == 2 and "unknown controller 'dqn'" in out.stderr
    # A policy for 1+1 (16 state values) against the quickstart's 1+3 (20): refused before any episode.
    names = tuple(f"s{i}" for i in range(16))
    spec = mlp_policy.MLPSpec((np.zeros((1, 16)),), (np.zeros(1),), "tanh", np.zeros(16), np.ones(16), 0.0,
                              names, "ppo")
    mlp_files.save(tmp_path / "p.npz", spec)
    json_out = tmp_path / "eval.json"
    out = run_cli("eval", config, "--policy", f"ppo={tmp_path / 'p.npz'}", "--episodes", "1", "--workers", "1",
                  "--json", str(json_out))
    assert out.returncode == 2, out.stderr[-2000:]
    expected = "--policy ppo: the file's observation layout (16 values) is not this scenario's (20: n = 3 HDVs)"
    assert expected in out.stderr
    assert not json_out.exists()


DDPG_KNOBS = ["--net-arch", "32,32", "--train-freq", "4", "--gradient-steps", "2"]


@pytest.mark.parametrize(("algo", "extra"), [("ppo", []), ("td3", []), ("ddpg", DDPG_KNOBS)])
def test_drl_baseline_exports_what_sb3_trained(tmp_path: Path, algo: str, extra: list[str]) -> None:
    pytest.importorskip("stable_baselines3")
    from ars_workers.examples import drl_baseline

    out = tmp_path / algo
    code = drl_baseline.main([str(CONFIGS / "quickstart.yaml"), "--set", "scenario.platoon.hdvs=1", "--algo", algo,
                              "--timesteps", "600", "--eval-every", "300", "--eval-episodes", "1",
                              "--out", str(out), *extra])
    assert code == 0
    summary = json.loads((out / "training.json").read_text())
    assert summary["timesteps"] == 600 and summary["episodes"] >= 1 and summary["algo"] == algo
    assert summary["export_max_abs_diff"] < 1e-4  # the numpy forward pass is SB3's deterministic action
    curve = [json.loads(line) for line in (out / "curve.jsonl").read_text().splitlines()]
    assert [row["env_steps"] for row in curve][:2] == [300, 600] and curve[0]["validation"]["episodes"] == 1
    spec = mlp_files.load(out / "policy.npz")
    assert spec.label == algo and len(spec.observation_names) == 16 and spec.obs_clip == 10.0
    if algo == "ppo":
        assert spec.activation == "tanh" and spec.output == "linear"
        assert [w.shape for w in spec.weights] == [(64, 16), (64, 64), (1, 64)]
    else:  # DDPG's / TD3's μ: ReLU layers, tanh output rescaled to [a_min, a_max]
        assert spec.activation == "relu" and (spec.output, spec.output_low, spec.output_high) == ("tanh", -4.5, 3.0)
        hidden = (32, 32) if algo == "ddpg" else (400, 300)  # --net-arch, else SB3's default
        assert [w.shape for w in spec.weights] == [(hidden[0], 16), (hidden[1], hidden[0]), (1, hidden[1])]
        assert (summary["net_arch"], summary["train_freq"]) == (([32, 32], 4) if algo == "ddpg" else (None, 1))
