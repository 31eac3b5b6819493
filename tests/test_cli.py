"""End to end through the console entry point: train → metrics/policy, eval JSON, inspect, bad input."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest

from ars_dist.store.run_files import load_policy, theta_sha256
from tests.helpers import CONFIGS, run_cli

SMALL = ["--set", "ars.iterations=2", "--set", "ars.directions=2", "--set", "ars.top_directions=1",
         "--set", "eval.every=1", "--set", "eval.episodes=1", "--set", "scenario.platoon.hdvs=1"]


@pytest.mark.slow
def test_train_then_eval_then_inspect(tmp_path: Path) -> None:
    run = tmp_path / "run"
    proc = run_cli("train", str(CONFIGS / "quickstart.yaml"), *SMALL, "--workers", "2", "--out", str(run))
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert summary["iteration"] == 2 and summary["run_dir"] == str(run)
    assert "iter 2/2" in proc.stderr and "rollouts/s" in proc.stderr and "ETA" in proc.stderr

    rows = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [1, 2]
    for key in ("wall_s", "rollouts_per_s", "env_steps_per_s", "reward_mean", "reward_max", "reward_min",
                "reward_std", "sigma_r", "delta_theta_norm", "eval_return", "eval_energy_per_vehicle_wh",
                "eval_delay_per_vehicle_s"):
        assert all(r[key] is not None for r in rows), key
    assert rows[0]["rollouts"] == 4
    snap = load_policy(run / "policy.npz")
    assert snap.iteration == 2 and snap.theta.shape == (16,)
    assert theta_sha256(snap.theta) == summary["theta_sha256"]
    assert (run / "config.yaml").read_text().startswith("name: quickstart")

    out = tmp_path / "eval.json"
    proc = run_cli("eval", str(run), "--seeds", "100000:100001", "--workers", "2", "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(out.read_text())
    assert doc["seeds"] == [100000, 100001]
    assert set(doc["controllers"]) == {"ars", "idm"}
    for res in doc["controllers"].values():
        assert [e["seed"] for e in res["episodes"]] == [100000, 100001]
        assert res["energy_per_vehicle_wh"] == pytest.approx(
            np.mean([e["energy_per_vehicle_wh"] for e in res["episodes"]]), rel=1e-12)
        assert [v["id"] for v in res["episodes"][0]["vehicles"]] == ["cav", "hdv1"]
    assert "| ars |" in proc.stdout and "| idm |" in proc.stdout

    # Without --seeds: the first --episodes seeds of the test range (or of --split validation).
    for split, first in (("test", 200000), ("validation", 100000)):
        proc = run_cli("eval", str(run), "--episodes", "2", "--split", split, "--controllers", "idm",
                       "--json", str(out))
        assert proc.returncode == 0, proc.stderr
        assert json.loads(out.read_text())["seeds"] == [first, first + 1]

    proc = run_cli("inspect", str(run), "--json")
    assert proc.returncode == 0, proc.stderr
    info = json.loads(proc.stdout)
    assert info["iteration"] == 2 and info["theta_sha256"] == summary["theta_sha256"]
    assert info["obs_count"] == snap.stats.count > 0
    assert info["config_sha256"] == snap.config.sha256()


def test_eval_config_runs_idm_on_ray_and_matches_the_env(tmp_path: Path) -> None:
    out = tmp_path / "idm.json"
    proc = run_cli("eval", str(CONFIGS / "quickstart.yaml"), "--controllers", "idm", "--seeds", "100003:100004",
                   "--workers", "2", "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(out.read_text())
    assert list(doc["controllers"]) == ["idm"]
    episodes = doc["controllers"]["idm"]["episodes"]
    # Reproduce one episode in this process: the actor's result must be the same to the bit.
    from ars_dist.config import load
    from ars_workers.platoon.env import PlatoonEnv
    from ars_workers.rollouts import run_rollout

    env = PlatoonEnv(load(CONFIGS / "quickstart.yaml"))
    try:
        local = run_rollout(env, 100004, lambda _o: 0.0, ego_mode="idm")
    finally:
        env.close()
    assert episodes[1]["return"] == local.total_return
    assert episodes[1]["energy_per_vehicle_wh"] == local.info["energy_per_vehicle_wh"]
    assert 10 < episodes[1]["energy_per_vehicle_wh"] < 200 and 0 < episodes[1]["delay_per_vehicle_s"] < 400


def test_eval_rejects_ars_for_a_config(tmp_path: Path) -> None:
    proc = run_cli("eval", str(CONFIGS / "quickstart.yaml"), "--controllers", "ars,idm", timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.strip() == "error: --controllers ars needs a run directory or policy file, not a config"


def test_address_pointing_at_nothing_fails_fast(tmp_path: Path) -> None:
    start = time.monotonic()
    proc = run_cli("train", str(CONFIGS / "quickstart.yaml"), "--address", "127.0.0.1:1",
                   "--out", str(tmp_path / "run"), timeout=60)
    assert time.monotonic() - start < 30
    assert proc.returncode == 2
    assert proc.stderr.strip().startswith("error: --address 127.0.0.1:1: no Ray cluster reachable")
    assert not (tmp_path / "run").exists()
