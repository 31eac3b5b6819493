"""Crash-safe checkpoints: `checkpoints/ckpt-NNNNNN/` with state.npz + meta.json + MANIFEST.json.

A checkpoint is written into a hidden temp directory (each file fsynced), its manifest of sha256s
written last, then the directory is renamed into place; a checkpoint is valid only if its manifest
matches. Loading skips corrupt or truncated checkpoints with a warning and takes the newest valid one.
"""

from __future__ import annotations

import hashlib
import io
import json
import logging
import os
import shutil
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist import __version__
from ars_dist.algo.policy import stored_params_problem
from ars_dist.algo.running_stats import RunningStats
from ars_dist.config import Config, ConfigError, from_dict
from ars_dist.errors import BadInput
from ars_dist.store import provenance
from ars_dist.store.run_files import PolicySnapshot

log = logging.getLogger(__name__)

DIRNAME = "checkpoints"
STATE_FILE = "state.npz"
META_FILE = "meta.json"
MANIFEST_FILE = "MANIFEST.json"


class CheckpointError(BadInput):
    """No usable checkpoint, or one that does not fit the config given."""


class DamagedCheckpoint(CheckpointError):
    def __init__(self, path: Path, problem: str):
        super().__init__(f"checkpoint {path} is damaged: {problem}")
        self.problem = problem


@dataclass(frozen=True)
class Checkpoint:
    """The policy at the end of an iteration (θ, statistics, config, layout) and the best evaluated one."""

    policy: PolicySnapshot
    best_theta: np.ndarray
    best_stats: RunningStats
    best_eval: dict[str, Any] | None
    path: Path | None = None

    @classmethod
    def of(cls, iteration: int, theta: np.ndarray, stats: RunningStats, best_theta: np.ndarray,
           best_stats: RunningStats, best_eval: dict[str, Any] | None, config: Config, observation_names: list[str],
           path: Path | None = None) -> Checkpoint:
        return cls(PolicySnapshot(theta, stats, iteration, config, observation_names), best_theta, best_stats,
                   best_eval, path)

    iteration = property(lambda self: self.policy.iteration)
    theta = property(lambda self: self.policy.theta)
    stats = property(lambda self: self.policy.stats)
    config = property(lambda self: self.policy.config)
    observation_names = property(lambda self: self.policy.observation_names)

    def params(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.policy.params()


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _write_synced(path: Path, data: bytes) -> None:
    with open(path, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def save(run_dir: Path, ckpt: Checkpoint, keep: int) -> Path:
    """Write atomically; keep the newest `keep` checkpoints."""
    root = run_dir / DIRNAME
    root.mkdir(exist_ok=True)
    final = root / f"ckpt-{ckpt.iteration:06d}"
    tmp = root / f".ckpt-{ckpt.iteration:06d}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    buffer = io.BytesIO()
    best = {f"best_{k}": v for k, v in ckpt.best_stats.to_arrays().items()}
    arrays: dict[str, Any] = {"theta": ckpt.theta, "best_theta": ckpt.best_theta, **ckpt.stats.to_arrays(), **best}
    np.savez(buffer, **arrays)
    files = {
        STATE_FILE: buffer.getvalue(),
        META_FILE: json.dumps({
            "iteration": ckpt.iteration,
            "config": ckpt.config.to_dict(),
            "config_sha256": ckpt.config.sha256(),
            "package_version": __version__,
            "best_eval": ckpt.best_eval,
            "observation_names": ckpt.observation_names,
            # the code that trained up to here: a run resumed at a later commit can say what made its start
            "commit": provenance.code_commit()["commit"],
        }, indent=1).encode(),
    }
    for name, data in files.items():
        _write_synced(tmp / name, data)
    manifest = {name: _sha256(data) for name, data in files.items()}
    _write_synced(tmp / MANIFEST_FILE, json.dumps(manifest, indent=1).encode())  # last: it seals the checkpoint
    _fsync_dir(tmp)
    if final.exists():
        shutil.rmtree(final)
    os.rename(tmp, final)
    _fsync_dir(root)
    for old in sorted(p for p in root.glob("ckpt-*") if p.is_dir())[:-keep]:
        shutil.rmtree(old, ignore_errors=True)
    return final


def _verify(path: Path) -> str | None:
    """None if the checkpoint is intact, else what is wrong with it."""
    try:
        manifest = json.loads((path / MANIFEST_FILE).read_text())
    except (OSError, ValueError):
        return "no readable manifest"
    if not isinstance(manifest, dict):
        return "its manifest is not a JSON object"
    for name in (STATE_FILE, META_FILE):
        try:
            digest = _sha256((path / name).read_bytes())
        except OSError:
            return f"{name} missing"
        if manifest.get(name) != digest:
            return f"{name} does not match its sha256"
    return None


def load_dir(path: Path) -> Checkpoint:
    problem = _verify(path)
    if problem:
        raise DamagedCheckpoint(path, problem)
    # The sha256s match, but the content may still be wrong (written by hand, or by other code):
    # every way it can be is a CheckpointError, so `latest` falls back to the previous checkpoint.
    try:
        meta = json.loads((path / META_FILE).read_text())
        with np.load(path / STATE_FILE, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
        names = [str(n) for n in meta["observation_names"]]
        best = {k[len("best_"):]: v for k, v in arrays.items() if k.startswith("best_obs")}
        for label, theta, stats in (("", arrays["theta"], arrays), ("best_", arrays["best_theta"], best)):
            bad = stored_params_problem(theta, stats, len(names))
            if bad:
                raise DamagedCheckpoint(path, f"{label}{bad}")
        iteration = int(meta["iteration"])
        config = from_dict(meta["config"])
        return Checkpoint.of(
            iteration=iteration, theta=arrays["theta"], stats=RunningStats.from_arrays(arrays),
            best_theta=arrays["best_theta"], best_stats=RunningStats.from_arrays(best), best_eval=meta["best_eval"],
            config=config, observation_names=names, path=path,
        )
    except CheckpointError:
        raise
    except ConfigError as err:
        raise DamagedCheckpoint(path, f"its config is invalid ({err})") from None
    except (OSError, ValueError, KeyError, TypeError, AttributeError, zipfile.BadZipFile, EOFError) as err:
        raise DamagedCheckpoint(path, f"{type(err).__name__} {err}".strip()) from None


def written_at(ckpt: Checkpoint) -> str | None:
    """The commit whose code wrote this checkpoint (None for one written before checkpoints recorded it)."""
    if ckpt.path is None:
        return None
    try:
        return json.loads((ckpt.path / META_FILE).read_text()).get("commit")
    except (OSError, ValueError, AttributeError):
        return None


def is_checkpoint(path: Path) -> bool:
    return path.is_dir() and (path / MANIFEST_FILE).exists() or (path.is_dir() and (path / STATE_FILE).exists())


def latest(run_dir: Path) -> Checkpoint:
    """The newest intact checkpoint; damaged ones are skipped with a warning."""
    root = run_dir / DIRNAME
    candidates = sorted((p for p in root.glob("ckpt-*") if p.is_dir()), reverse=True) if root.exists() else []
    for path in candidates:
        try:
            return load_dir(path)
        except DamagedCheckpoint as err:
            log.warning("skipping damaged checkpoint %s: %s", path, err.problem)
    if candidates:
        raise CheckpointError(f"no intact checkpoint left in {root} ({len(candidates)} damaged)")
    raise CheckpointError(f"{run_dir} has no checkpoints to resume from")
