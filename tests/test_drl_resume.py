"""A DDPG training its machine cuts off (SIGKILL after a checkpoint) and resumed with --resume ends with the
policy an uninterrupted run ends with, bit for bit; a checkpoint made with other arguments is refused."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import CONFIGS

MODULE = "ars_workers.examples.drl_baseline"
# 1+1 platoon, ~140 steps an episode: updates start at 500 steps, checkpoints every 700, the run ends at
# 2000, so a kill after the first checkpoint leaves over a thousand steps (and their updates) to redo
ARGS = [str(CONFIGS / "quickstart.yaml"), "--set", "scenario.platoon.hdvs=1", "--algo", "ddpg",
        "--net-arch", "32,32", "--gamma", "1.0", "--timesteps", "2000", "--learning-starts", "500",
        "--checkpoint-every", "700", "--eval-every", "1000", "--eval-episodes", "1"]


def _train(out: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", MODULE, *ARGS, "--out", str(out), *extra],
                          capture_output=True, text=True, timeout=900)


@pytest.mark.slow
def test_killed_ddpg_resumes_to_the_uninterrupted_policy(tmp_path: Path) -> None:
    pytest.importorskip("stable_baselines3")
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    done = _train(whole)
    assert done.returncode == 0, done.stderr[-2000:]
    assert not (whole / "checkpoint.json").exists() and not list(whole.glob("checkpoint-*"))  # removed at the end

    # the same run, killed (SIGKILL, no clean-up) as soon as its first checkpoint is complete
    proc = subprocess.Popen([sys.executable, "-m", MODULE, *ARGS, "--out", str(cut)], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 600
        while not (cut / "checkpoint.json").exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    pointer = json.loads((cut / "checkpoint.json").read_text())
    assert not (cut / "policy.npz").exists()  # cut off before the end, else this test proves nothing
    assert 700 <= pointer["env_steps"] < 1400

    fresh = _train(cut)  # not asked to resume: refused, the checkpoint kept
    assert fresh.returncode == 2
    assert f"holds a checkpoint at {pointer['env_steps']} env steps: pass --resume" in fresh.stderr
    other = _train(cut, "--set", "seed=1", "--resume")
    assert other.returncode == 2 and "checkpoint was made with config_sha256" in other.stderr

    resumed = _train(cut, "--resume")
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert f"resuming {cut} at {pointer['env_steps']} env steps" in resumed.stderr
    a, b = np.load(whole / "policy.npz"), np.load(cut / "policy.npz")
    assert sorted(a.files) == sorted(b.files)
    for name in a.files:
        assert np.array_equal(a[name], b[name]), name  # bit for bit
    ta, tb = (json.loads((d / "training.json").read_text()) for d in (whole, cut))
    assert tb["resumed_at_env_steps"] == [pointer["env_steps"]] and ta["resumed_at_env_steps"] == []
    assert ta["final_validation"] == tb["final_validation"] and ta["episodes"] == tb["episodes"]
    assert ta["last_10_returns_mean"] == tb["last_10_returns_mean"]
    strip = [{k: v for k, v in json.loads(line).items() if k != "train_wall_s"}
             for d in (whole, cut) for line in (d / "curve.jsonl").read_text().splitlines()]
    assert [row["env_steps"] for row in strip] == [1000, 2000, 1000, 2000] and strip[:2] == strip[2:]
    assert not (cut / "checkpoint.json").exists()


def test_resume_is_refused_for_ppo(tmp_path: Path) -> None:
    out = subprocess.run([sys.executable, "-m", MODULE, str(CONFIGS / "quickstart.yaml"), "--algo", "ppo",
                          "--resume", "--out", str(tmp_path / "ppo")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2
    assert out.stderr.strip().splitlines()[-1] == (
        "error: --resume and --checkpoint-every are for DDPG and TD3 (PPO trains in minutes: rerun it)")
    assert not (tmp_path / "ppo").exists()


def test_a_damaged_checkpoint_is_named_and_nothing_is_written(tmp_path: Path) -> None:
    out = tmp_path / "ddpg"
    out.mkdir()
    (out / "checkpoint.json").write_text("{not json")
    run = subprocess.run([sys.executable, "-m", MODULE, *ARGS, "--out", str(out), "--resume"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert run.stderr.strip().splitlines()[-1] == (
        f"error: {out / 'checkpoint.json'} is unreadable: delete it and the checkpoint-* folders to start again")
    (out / "checkpoint.json").write_text('{"dir": "checkpoint-700", "env_steps": 700}')  # its folder gone
    run = subprocess.run([sys.executable, "-m", MODULE, *ARGS, "--out", str(out), "--resume"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "checkpoint-700/state.json is missing or unreadable" in run.stderr
    assert sorted(p.name for p in out.iterdir()) == ["checkpoint.json"]  # no curve, no policy
