"""Example: train PPO (stable-baselines3) on the platoon MDP through the gymnasium adapter, then export
its actor as an ars-dist MLP policy file, so `ars-dist eval` compares it with ARS, IDM and GLOSA on the
same held-out seeds.

    pip install -e '.[ppo]'
    python -m workers.ppo_example configs/quickstart.yaml --timesteps 50000 --out runs/ppo
    ars-dist eval runs/quickstart --policy ppo=runs/ppo/ppo_policy.npz --controllers ars,idm,glosa --episodes 25

One process, one simulation, no Ray: this is what another library sees of our MDP. The export is checked
against the trained model before it is written (the numpy forward pass must give SB3's deterministic
action to 1e-4 on the states of one episode).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from ars_dist import mlp_policy
from ars_dist.config import ConfigError, load
from ars_dist.run_files import atomic_write_bytes


def export_actor(model, vec_normalize, observation_names: list[str], label: str = "ppo") -> mlp_policy.MLPSpec:
    """SB3's deterministic actor (obs → VecNormalize → policy_net → action_net) as an MLPSpec."""
    import torch

    policy = model.policy
    layers = [m for m in policy.mlp_extractor.policy_net if isinstance(m, torch.nn.Linear)] + [policy.action_net]
    kinds = {type(m).__name__ for m in policy.mlp_extractor.policy_net if not isinstance(m, torch.nn.Linear)}
    activation = {"Tanh": "tanh", "ReLU": "relu"}.get(kinds.pop() if len(kinds) == 1 else "", None)
    if activation is None:
        raise ValueError(f"cannot export an actor with activations {kinds or 'none'}")
    weights = tuple(m.weight.detach().double().numpy().copy() for m in layers)
    biases = tuple(m.bias.detach().double().numpy().copy() for m in layers)
    rms = vec_normalize.obs_rms
    return mlp_policy.MLPSpec(
        weights, biases, activation, np.asarray(rms.mean, dtype=np.float64),
        np.sqrt(np.asarray(rms.var, dtype=np.float64) + vec_normalize.epsilon), float(vec_normalize.clip_obs),
        tuple(observation_names), label)


def check_export(spec: mlp_policy.MLPSpec, model, vec_normalize, env, seed: int) -> float:
    """Largest |numpy action − SB3 action| over one episode's states (before the env's clipping)."""
    import torch

    exported = mlp_policy.MLPPolicy(spec)
    obs, _ = env.reset(seed=seed)
    worst, done = 0.0, False
    while not done:
        normalised = vec_normalize.normalize_obs(obs[None, :])
        with torch.no_grad():
            tensor = torch.as_tensor(normalised, dtype=torch.float32)
            theirs = float(model.policy.get_distribution(tensor).mode().numpy().reshape(-1)[0])
        ours = exported(obs)
        worst = max(worst, abs(ours - theirs))
        obs, _r, terminated, truncated, _info = env.step(np.array([ours]))
        done = terminated or truncated
    return worst


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m workers.ppo_example", description=__doc__.split("\n\n")[0])
    p.add_argument("config", type=Path)
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--timesteps", type=int, default=50000, help="PPO decision steps (default 50000)")
    p.add_argument("--out", type=Path, default=Path("runs/ppo"))
    args = p.parse_args(argv)
    try:
        config = load(args.config, args.overrides)
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.timesteps < 1:
        print("error: --timesteps must be ≥ 1", file=sys.stderr)
        return 2
    try:
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.monitor import Monitor
        from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
    except ImportError as err:
        print(f"error: {err.name} is missing: pip install -e '.[ppo]'", file=sys.stderr)
        return 2
    from workers.gym_env import PlatoonGymEnv

    torch.set_num_threads(1)  # a small MLP: threads only fight the simulation for the cores
    args.out.mkdir(parents=True, exist_ok=True)
    train_env = PlatoonGymEnv(config)
    vec = VecNormalize(DummyVecEnv([lambda: Monitor(train_env)]), norm_obs=True, norm_reward=True, clip_obs=10.0)
    vec.seed(config.seed)
    model = PPO("MlpPolicy", vec, seed=config.seed, device="cpu", n_steps=1024, batch_size=64, verbose=0)
    start = time.perf_counter()
    model.learn(total_timesteps=args.timesteps)
    wall = time.perf_counter() - start
    vec.training = False
    spec = export_actor(model, vec, list(train_env.platoon.observation_names))
    worst = check_export(spec, model, vec, train_env, seed=config.seeds.validation[0])
    if worst > 1e-4:
        print(f"error: the exported actor differs from SB3's by {worst:.2e}; nothing written", file=sys.stderr)
        return 1
    policy_path = args.out / "ppo_policy.npz"
    mlp_policy.save(policy_path, spec)
    returns = vec.venv.envs[0].get_episode_rewards()  # the Monitor's: raw, not normalised, returns
    summary = {"timesteps": args.timesteps, "episodes": len(returns), "wall_s": round(wall, 1),
               "last_10_returns_mean": float(np.mean(returns[-10:])) if returns else None,
               "export_max_abs_diff": worst, "policy": str(policy_path), "config_sha256": config.sha256()}
    atomic_write_bytes(args.out / "ppo_training.json", json.dumps(summary, indent=1).encode())
    train_env.close()
    print(json.dumps(summary))
    sets = "".join(f" --set {o}" for o in args.overrides)
    print(f"next: ars-dist eval {args.config}{sets} --policy ppo={policy_path} --controllers idm,glosa --episodes 25")
    return 0


if __name__ == "__main__":
    sys.exit(main())
