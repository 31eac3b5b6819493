"""The run directory on disk: config.yaml, metrics.jsonl, policy.npz; atomic writes, no pickle."""

from __future__ import annotations

import hashlib
import json
import math
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.algo.policy import stored_params_problem
from ars_dist.algo.running_stats import RunningStats
from ars_dist.config import Config, ConfigError, dump_yaml, from_dict
from ars_dist.errors import BadInput
from ars_dist.file_digests import PATH_KEYS, file_digest, file_holders, stored_paths
from ars_dist.store.run_lock import is_only_lock

CONFIG_FILE = "config.yaml"
METRICS_FILE = "metrics.jsonl"
POLICY_FILE = "policy.npz"
START_EVAL_FILE = "eval_start.json"  # eval.at_start: the starting θ's validation return (iteration 0)
POLICY_BEST_FILE = "policy_best.npz"  # the θ with the best validation return so far (eval.every)
INPUTS_FILE = "inputs.json"  # sha256 of every file the config names (network, additional, route files)


class RunFileError(BadInput):
    """A run directory or policy file is missing or unreadable."""


def theta_sha256(theta: np.ndarray) -> str:
    """sha256 of θ as little-endian float64 bytes in C order (DESIGN §6)."""
    return hashlib.sha256(np.ascontiguousarray(theta, dtype="<f8").tobytes()).hexdigest()


def _finite(obj: Any) -> Any:
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite(v) for v in obj]
    return obj


def json_text(obj: Any, indent: int | None = None) -> str:
    """Strict JSON (RFC 8259): a non-finite number becomes null instead of a NaN/Infinity token that
    other readers reject."""
    return json.dumps(_finite(obj), indent=indent, allow_nan=False)


def atomic_write_bytes(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:  # a full disk or an interrupt: no half-written temp file left behind
        tmp.unlink(missing_ok=True)
        raise


@dataclass(frozen=True)
class PolicySnapshot:
    """θ and the observation statistics at the end of an iteration, with the config that made them."""

    theta: np.ndarray
    stats: RunningStats
    iteration: int
    config: Config
    observation_names: list[str]

    def params(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        mean, std = self.stats.mean_std()
        return self.theta, mean, std


def save_policy(path: Path, snap: PolicySnapshot) -> None:
    import io

    mean, std = snap.stats.mean_std()
    buffer = io.BytesIO()
    arrays: dict[str, Any] = {
        "theta": snap.theta, "obs_std": std, "obs_mean_used": mean, "iteration": np.array(snap.iteration),
        "config_json": np.array(json.dumps(snap.config.to_dict())),
        "observation_names": np.array(snap.observation_names), **snap.stats.to_arrays(),
    }
    np.savez(buffer, **arrays)
    atomic_write_bytes(path, buffer.getvalue())


def read_npz(path: Path) -> dict[str, np.ndarray]:
    """Every array of an .npz file, never unpickling; any bad file is a RunFileError naming it."""
    if path.is_file() and not zipfile.is_zipfile(path):
        raise RunFileError(f"{path} is not an .npz file (no zip archive)")
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except ValueError as err:
        if "allow_pickle" in str(err):
            raise RunFileError(f"{path} contains pickled (object) data, which is never loaded") from None
        raise RunFileError(f"cannot read {path}: {err}") from None
    except (OSError, zipfile.BadZipFile, EOFError, KeyError) as err:
        raise RunFileError(f"cannot read {path}: {type(err).__name__} {err}".strip()) from None


def load_policy(path: Path) -> PolicySnapshot:
    arrays = read_npz(path)
    try:
        names = [str(x) for x in arrays["observation_names"]]
        bad = stored_params_problem(arrays["theta"], arrays, len(names))
        if bad:
            raise RunFileError(f"policy file {path} is damaged: {bad}")
        return PolicySnapshot(
            theta=arrays["theta"], stats=RunningStats.from_arrays(arrays), iteration=int(arrays["iteration"]),
            config=from_dict(json.loads(str(arrays["config_json"]))), observation_names=names,
        )
    except KeyError as err:
        if "format" in arrays:  # an MLP policy file of another library (ars_dist.algo.mlp_policy)
            raise RunFileError(f"{path} is an MLP policy file: evaluate it with --policy LABEL={path}") from None
        raise RunFileError(f"{path} is not an ars-dist policy file (missing {err})") from None
    except ConfigError as err:
        raise RunFileError(f"policy file {path}: its config is invalid ({err})") from None
    except RunFileError:
        raise  # already names the file and the damage
    except (ValueError, TypeError) as err:
        raise RunFileError(f"policy file {path} is damaged: {err}") from None


def input_files(config: Config) -> list[str]:
    """The files a config names, whose contents a run depends on (and its sha256 names: file_digests)."""
    sc = config.scenario
    members = [(m.network, *m.additional_files, *m.route_files) for m in sc.networks or []]
    return [p for p in (sc.network, *sc.additional_files, *sc.route_files, *(f for m in members for f in m)) if p]


def input_digests(config: Config) -> dict[str, str | None]:
    """sha256 of each file the config names (None for one that cannot be read)."""
    return {name: file_digest(name) for name in input_files(config)}


def changed_inputs(run_dir: Path, config: Config) -> list[tuple[str, str | None, str | None]]:
    """(file, sha256 recorded by the run, sha256 now) for each file the run pinned whose contents the config no
    longer names: a file found elsewhere with the same bytes (the run's folder published, its config pointing
    into this checkout's configs/) is the same input; one at its old path with other bytes has changed."""
    path = run_dir / INPUTS_FILE
    if not path.is_file():
        return []
    try:
        pinned = json.loads(path.read_text())
    except (OSError, ValueError):
        raise RunFileError(f"{path} is damaged (not JSON)") from None
    now = input_digests(config)
    named_now = set(now.values())
    return [(name, old, now.get(name)) for name, old in pinned.items()
            if (old not in named_now if old is not None else now.get(name) is not None)]


def relocated(run_dir: Path, config: Config) -> Config:
    """`config` (a run's) with each scenario file gone from where the run read it found again: under the same
    `configs/…` path in a folder above the run, with the bytes the run pinned (inputs.json). A cell published
    in a repository's `results/` names the clone that trained it; this finds the repository's own copy."""
    pinned_path = run_dir / INPUTS_FILE
    try:
        pinned = json.loads(pinned_path.read_text()) if pinned_path.is_file() else {}
    except (OSError, ValueError):  # not this function's to report: check_inputs_unchanged names it
        return config
    found = {}
    for path in stored_paths(config.to_dict()):
        if os.path.exists(path) or "/configs/" not in path or not pinned.get(path):
            continue
        tail = path[path.index("/configs/") + 1:]
        above = (str(folder / tail) for folder in run_dir.resolve().parents)
        here = next((candidate for candidate in above if file_digest(candidate) == pinned[path]), None)
        if here is not None:
            found[path] = here
    if not found:
        return config
    data = config.to_dict()
    for holder in file_holders(data):
        for key in PATH_KEYS:
            value = holder.get(key)
            if isinstance(value, list):
                holder[key] = [found.get(v, v) for v in value]
            elif isinstance(value, str):
                holder[key] = found.get(value, value)
    return from_dict(data)


class RunDir:
    def __init__(self, path: Path):
        self.path = path

    @classmethod
    def create(cls, path: Path, config: Config) -> RunDir:
        if not is_only_lock(path):
            raise RunFileError(f"run directory {path} already exists and is not empty (choose another --out)")
        path.mkdir(parents=True, exist_ok=True)
        run = cls(path)
        atomic_write_bytes(path / CONFIG_FILE, dump_yaml(config).encode())
        digests = input_digests(config)
        if digests:  # a config that names no file keeps the run folder as it was
            atomic_write_bytes(path / INPUTS_FILE, json_text(digests, indent=1).encode())
        return run

    @classmethod
    def open(cls, path: Path) -> RunDir:
        if not (path / CONFIG_FILE).exists():
            raise RunFileError(f"{path} is not a run directory (no {CONFIG_FILE})")
        return cls(path)

    def remove_stale_temp_files(self) -> int:
        """Temp files a killed writer left (`.NAME.tmp`); only called while holding the folder's lock."""
        stale = [p for p in self.path.glob(".*.tmp") if p.is_file()]
        for p in stale:
            p.unlink(missing_ok=True)
        return len(stale)

    def write_config(self, config: Config) -> None:
        atomic_write_bytes(self.path / CONFIG_FILE, dump_yaml(config).encode())

    def truncate_metrics(self, iteration: int) -> int:
        """Keep the rows of iterations ≤ `iteration` (those a checkpoint covers); returns rows dropped."""
        path = self.path / METRICS_FILE
        if not path.exists():
            return 0
        kept, dropped = [], 0
        for line in path.read_bytes().decode("utf-8", errors="replace").splitlines():
            try:
                row = json.loads(line)
            except ValueError:  # a line cut by a crash, or garbage
                dropped += 1
                continue
            number = row.get("iteration") if isinstance(row, dict) else None
            if isinstance(number, int) and not isinstance(number, bool) and number <= iteration:
                kept.append(line)
            else:
                dropped += 1
        atomic_write_bytes(path, "".join(k + "\n" for k in kept).encode())
        return dropped

    def metrics_rows(self) -> list[dict[str, Any]]:
        """metrics.jsonl's rows (a line cut by a crash skipped)."""
        path = self.path / METRICS_FILE
        rows = []
        for line in path.read_text(errors="replace").splitlines() if path.exists() else []:
            try:
                row = json.loads(line)
            except ValueError:
                continue
            if isinstance(row, dict):
                rows.append(row)
        return rows

    def learning_curve(self) -> list[dict[str, Any]]:
        """The evaluations during training: per evaluated iteration the training rollouts and decision
        steps so far, the wall-clock so far and the validation return (what Fig. 4/5 and Mania et al.'s
        "episodes to reach a threshold" read); with eval.at_start, iteration 0's evaluation first.
        `elapsed_s` is the session's (it restarts when a run is resumed); `train_wall_s` sums every
        iteration's wall, across the sessions of a resumed run."""
        start = self.path / START_EVAL_FILE
        curve: list[dict[str, Any]] = [json.loads(start.read_text())] if start.exists() else []
        rollouts, steps, wall = 0, 0, 0.0
        for row in self.metrics_rows():
            rollouts += int(row.get("rollouts") or 0)
            steps += int(row.get("decision_steps") or 0)
            wall += float(row.get("wall_s") or 0.0)
            if row.get("eval_return") is not None:
                curve.append({"iteration": row["iteration"], "episodes": rollouts, "env_steps": steps,
                              "elapsed_s": row.get("elapsed_s"), "train_wall_s": round(wall, 3),
                              "eval_return": row["eval_return"]})
        return curve

    def save_start_evaluation(self, eval_return: float) -> None:
        """eval.at_start's evaluation of the starting θ, before any rollout: the learning curve's first point
        (a file of its own, not a metrics row: every row there is a training iteration)."""
        point = {"iteration": 0, "episodes": 0, "env_steps": 0, "elapsed_s": 0.0, "eval_return": eval_return}
        atomic_write_bytes(self.path / START_EVAL_FILE, json_text(point).encode())

    def append_metrics(self, row: dict[str, Any]) -> None:
        with open(self.path / METRICS_FILE, "a") as fh:
            fh.write(json_text(row) + "\n")
            fh.flush()
            os.fsync(fh.fileno())

    def save_policy(self, snap: PolicySnapshot, best: bool = False) -> None:
        """policy.npz (the latest θ), or with `best` policy_best.npz (the best validated so far)."""
        save_policy(self.path / (POLICY_BEST_FILE if best else POLICY_FILE), snap)


def default_run_dir(config: Config, root: Path = Path("runs")) -> Path:
    """runs/<name>, or runs/<name>-2, -3 … when taken."""
    candidate = root / config.name
    n = 2
    while not is_only_lock(candidate):
        candidate = root / f"{config.name}-{n}"
        n += 1
    return candidate
