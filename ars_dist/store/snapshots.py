"""A run folder, a policy file or a checkpoint, read as one policy (the commands that take any of the three).

Apart from run_files and checkpoints because it needs both, and checkpoints already needs run_files."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ars_dist.store import checkpoints
from ars_dist.store.run_files import POLICY_FILE, PolicySnapshot, RunFileError, load_policy, theta_sha256


def load_snapshot(target: Path) -> PolicySnapshot:
    """A run directory, a policy .npz or a checkpoint directory → its policy."""
    if target.is_dir() and (target / checkpoints.MANIFEST_FILE).exists():
        try:
            ckpt = checkpoints.load_dir(target)
        except checkpoints.CheckpointError as err:
            raise RunFileError(str(err)) from None
        return PolicySnapshot(ckpt.theta, ckpt.stats, ckpt.iteration, ckpt.config, ckpt.observation_names)
    if target.is_dir():
        path = target / POLICY_FILE
        if not path.exists():
            raise RunFileError(f"{target} holds no {POLICY_FILE} (is it a run directory or a checkpoint?)")
        return load_policy(path)
    if not target.exists():
        raise RunFileError(f"no such run directory, checkpoint or policy file: {target}")
    return load_policy(target)


def inspect(target: Path) -> dict[str, Any]:
    snap = load_snapshot(target)
    return {
        "iteration": snap.iteration,
        "theta_sha256": theta_sha256(snap.theta),
        "obs_count": snap.stats.count,
        "config_sha256": snap.config.sha256(),
    }
