"""Checkpoints of an off-policy SB3 training (DDPG, TD3) taken at an episode boundary, so a run its machine
cut off resumes from its last checkpoint and ends with the policy an uninterrupted run ends with, bit for bit.

A checkpoint is taken between two steps of `learn` (SB3's `on_rollout_start`) right after an episode ended:
the last transition is stored, its gradient step done, and the environment has just been reset, so all of
its state is the episode seed it drew (SUMO replays an episode from its seed) and its random generator.
Saved: the networks and optimisers (SB3's zip), the replay buffer (SB3's pickle), VecNormalize's running
statistics, the Monitor's episode returns, SB3's counters and last observation, and every random generator
the run draws from (python's, numpy's global, torch's, the action space's, the env's).

    OUT/checkpoint.json          which checkpoint is the latest (written last, atomically)
    OUT/checkpoint-<steps>/      model.zip, replay_buffer.pkl, arrays.npz, state.json
"""

from __future__ import annotations

import json
import random
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.store.run_files import atomic_write_bytes, json_text

POINTER = "checkpoint.json"


class CheckpointError(Exception):
    """A checkpoint that cannot be resumed here (another run's, or one whose episode does not replay)."""


def latest(out: Path) -> dict[str, Any] | None:
    """The pointer to OUT's latest complete checkpoint (with its state.json under "state"), or None when it
    has none; a damaged pointer or state names the file (CheckpointError)."""
    path = out / POINTER
    if not path.exists():
        return None
    try:
        pointer = json.loads(path.read_text())
        state_path = out / pointer["dir"] / "state.json"
    except (OSError, ValueError, KeyError, TypeError):
        raise CheckpointError(f"{path} is unreadable: delete it and the checkpoint-* folders to start again") from None
    try:
        pointer["state"] = json.loads(state_path.read_text())
        pointer["state"]["extra"]["settings"]
    except (OSError, ValueError, KeyError, TypeError):
        raise CheckpointError(f"{state_path} is missing or unreadable: delete {path} to start again") from None
    return pointer


def save(out: Path, model: Any, vec: Any, monitor: Any, extra: dict[str, Any]) -> Path:
    """Write a checkpoint of the run now (an episode has just ended and the env been reset) and make it
    the latest; older ones are removed only after the pointer names the new one."""
    import torch

    steps = int(model.num_timesteps)
    final = out / f"checkpoint-{steps}"
    tmp = out / f"checkpoint-{steps}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    model.save(tmp / "model.zip")
    model.save_replay_buffer(tmp / "replay_buffer.pkl")
    np_state: Any = np.random.get_state()  # legacy form: (name, keys, pos, has_gauss, cached_gaussian)
    np.savez(tmp / "arrays.npz", obs_mean=vec.obs_rms.mean, obs_var=vec.obs_rms.var,
             ret_mean=vec.ret_rms.mean, ret_var=vec.ret_rms.var, returns=vec.returns,
             last_obs=model._last_obs, last_original_obs=model._last_original_obs,
             np_keys=np_state[1], torch_rng=torch.get_rng_state().numpy())
    env = monitor.env
    state = {
        "env_steps": steps, "episode_num": model._episode_num, "n_updates": model._n_updates,
        "obs_count": float(vec.obs_rms.count), "ret_count": float(vec.ret_rms.count),
        "episode_seed": int(vec.venv.reset_infos[0]["env_seed"]),
        "env_rng": env.np_random.bit_generator.state,
        "action_space_rng": model.action_space.np_random.bit_generator.state,
        "python_rng": random.getstate(), "np_rng": [np_state[0], *np_state[2:]],
        "monitor": {"returns": monitor.episode_returns, "lengths": monitor.episode_lengths,
                    "times": monitor.episode_times, "total_steps": monitor.total_steps},
        "ep_info_buffer": list(model.ep_info_buffer or []), "extra": extra,
    }
    (tmp / "state.json").write_text(json_text(state, indent=1))
    shutil.rmtree(final, ignore_errors=True)
    tmp.rename(final)
    atomic_write_bytes(out / POINTER, json_text({"dir": final.name, "env_steps": steps}).encode())
    for old in out.glob("checkpoint-*"):
        if old != final:
            shutil.rmtree(old, ignore_errors=True)
    return final


def restore(out: Path, model: Any, vec: Any, monitor: Any) -> dict[str, Any]:
    """Put the freshly built run (same config and arguments) in the latest checkpoint's state and return
    the caller's `extra`. The env replays the checkpoint's episode start from its seed; an observation
    that differs from the saved one means another scenario or SUMO, and is refused."""
    from collections import deque

    import torch

    pointer = latest(out)
    if pointer is None:
        raise CheckpointError(f"{out} holds no {POINTER}")
    folder = out / pointer["dir"]
    state = pointer["state"]
    arrays = np.load(folder / "arrays.npz")
    model.set_parameters(str(folder / "model.zip"), exact_match=True, device="cpu")
    model.load_replay_buffer(folder / "replay_buffer.pkl")
    vec.obs_rms.mean, vec.obs_rms.var, vec.obs_rms.count = arrays["obs_mean"], arrays["obs_var"], state["obs_count"]
    vec.ret_rms.mean, vec.ret_rms.var, vec.ret_rms.count = arrays["ret_mean"], arrays["ret_var"], state["ret_count"]
    vec.returns = arrays["returns"].copy()
    obs, info = monitor.reset(seed=state["episode_seed"])
    saved = arrays["last_original_obs"]
    if not np.array_equal(np.asarray(obs, dtype=saved.dtype), saved[0]):
        raise CheckpointError(f"{folder}: episode seed {state['episode_seed']} does not start where the "
                              "checkpoint's episode started (another scenario or SUMO version?)")
    vec.venv.reset_infos[0] = info
    vec.venv._reset_seeds()  # the first reset's seed was used by the run that made the checkpoint
    m = state["monitor"]
    monitor.episode_returns, monitor.episode_lengths = list(m["returns"]), list(m["lengths"])
    monitor.episode_times, monitor.total_steps = list(m["times"]), m["total_steps"]
    model._last_obs, model._last_original_obs = arrays["last_obs"].copy(), saved.copy()
    model.num_timesteps, model._episode_num = state["env_steps"], state["episode_num"]
    model._n_updates = state["n_updates"]
    model.ep_info_buffer = deque(state["ep_info_buffer"], maxlen=100)
    model.ep_success_buffer = deque(maxlen=100)
    # the generators last: building the run and replaying the episode start drew from them
    monitor.env.np_random.bit_generator.state = state["env_rng"]
    model.action_space.np_random.bit_generator.state = state["action_space_rng"]
    version, internal, gauss = state["python_rng"]
    random.setstate((version, tuple(internal), gauss))
    name, pos, has_gauss, cached = state["np_rng"]
    np.random.set_state((name, arrays["np_keys"], pos, has_gauss, cached))
    torch.set_rng_state(torch.from_numpy(arrays["torch_rng"].copy()))
    return state["extra"]


def remove(out: Path) -> None:
    """Drop OUT's checkpoints once the run's results are written."""
    (out / POINTER).unlink(missing_ok=True)
    for folder in out.glob("checkpoint-*"):
        shutil.rmtree(folder, ignore_errors=True)
