"""The deep-RL baselines of the paper (PPO, DDPG; TD3 too) trained by stable-baselines3 on the platoon MDP
through the gymnasium adapter, with a learning curve, then exported as an ars-dist MLP policy file so
`ars-dist eval --policy` compares them with ARS, IDM and GLOSA on the same held-out seeds.

    pip install -e '.[ppo]'
    python -m ars_workers.examples.drl_baseline configs/quickstart.yaml --algo td3 --timesteps 375000 --out runs/td3
    ars-dist eval runs/quickstart --policy td3=runs/td3/policy.npz --controllers ars,idm,glosa --episodes 25

Tuning is on the validation seeds only: every `--eval-every` environment steps the deterministic policy
runs `--eval-episodes` validation episodes (from `eval.seeds_from`), and `curve.jsonl` records them next
to the environment steps and the wall-clock — the x axes of the paper's Fig. 5. Training episodes draw
their seeds from the training range. One process, one simulation, no Ray: what another library sees of
our MDP. The export is checked against SB3's own deterministic action on one episode before it is written.

DDPG and TD3 (an hour's training on 2 cores) checkpoint every `--checkpoint-every` environment steps at an
episode boundary (drl_checkpoint.py); `--resume` continues a run its machine cut off from its last checkpoint
and ends with the policy the uninterrupted run ends with, bit for bit. PPO runs in minutes: rerun it.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.algo import mlp_policy
from ars_dist.config import Config, ConfigError, load
from ars_dist.store import mlp_files, provenance
from ars_dist.store.run_files import atomic_write_bytes, json_text
from ars_workers.examples import drl_checkpoint

ALGOS = ("ppo", "ddpg", "td3")
MODULE = "ars_workers.examples.drl_baseline"


def export_actor(model: Any, vec_normalize: Any, observation_names: list[str], label: str) -> mlp_policy.MLPSpec:
    """SB3's deterministic actor as an MLPSpec: PPO's Gaussian mean (policy_net → action_net, linear
    output) or DDPG/TD3's μ network (ReLU layers, tanh output rescaled to the action bounds)."""
    import torch

    policy = model.policy
    if hasattr(policy, "mlp_extractor"):  # PPO
        modules = [*policy.mlp_extractor.policy_net, policy.action_net]
        output, low, high = "linear", 0.0, 0.0
    else:  # DDPG / TD3: actor.mu = Linear, ReLU, …, Linear, Tanh
        modules = list(policy.actor.mu)
        if not isinstance(modules[-1], torch.nn.Tanh):
            raise ValueError("cannot export an off-policy actor without its final tanh")
        modules = modules[:-1]
        output = "tanh"
        low, high = float(model.action_space.low[0]), float(model.action_space.high[0])
    layers = [m for m in modules if isinstance(m, torch.nn.Linear)]
    kinds = {type(m).__name__ for m in modules if not isinstance(m, torch.nn.Linear)}
    activation = {"Tanh": "tanh", "ReLU": "relu"}.get(kinds.pop() if len(kinds) == 1 else "", None)
    if activation is None:
        raise ValueError(f"cannot export an actor with activations {kinds or 'none'}")
    weights = tuple(m.weight.detach().double().numpy().copy() for m in layers)
    biases = tuple(m.bias.detach().double().numpy().copy() for m in layers)
    rms = vec_normalize.obs_rms
    return mlp_policy.MLPSpec(
        weights, biases, activation, np.asarray(rms.mean, dtype=np.float64),
        np.sqrt(np.asarray(rms.var, dtype=np.float64) + vec_normalize.epsilon), float(vec_normalize.clip_obs),
        tuple(observation_names), label, output, low, high)


def sb3_action(model: Any, vec_normalize: Any, obs: np.ndarray) -> float:
    """SB3's own deterministic action for one raw observation (before the env's clipping)."""
    action, _ = model.predict(vec_normalize.normalize_obs(obs[None, :]), deterministic=True)
    return float(np.asarray(action).reshape(-1)[0])


def check_export(spec: mlp_policy.MLPSpec, model: Any, vec_normalize: Any, env: Any, seed: int) -> float:
    """Largest |numpy action − SB3 action| over one episode's states. PPO's `predict` clips to the
    action bounds, so both sides are compared clipped, as the env applies them."""
    exported = mlp_policy.MLPPolicy(spec)
    low, high = float(env.action_space.low[0]), float(env.action_space.high[0])
    obs, _ = env.reset(seed=seed)
    worst, done = 0.0, False
    while not done:
        ours = exported(obs)
        worst = max(worst, abs(float(np.clip(ours, low, high)) - sb3_action(model, vec_normalize, obs)))
        obs, _r, terminated, truncated, _info = env.step(np.array([ours]))
        done = terminated or truncated
    return worst


def evaluate(model: Any, vec_normalize: Any, env: Any, seeds: list[int]) -> dict[str, Any]:
    """The deterministic policy on `seeds`: mean return and how many episodes got the platoon across."""
    returns, crossed = [], 0
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        total, done, info = 0.0, False, {}
        while not done:
            obs, reward, terminated, truncated, info = env.step(np.array([sb3_action(model, vec_normalize, obs)]))
            total += reward
            done = terminated or truncated
        returns.append(total)
        crossed += info.get("ended_by") == "crossed"
    return {"return": float(np.mean(returns)), "crossed": crossed, "episodes": len(seeds)}


def build(algo: str, vec: Any, config: Config, gamma: float, learning_rate: float | None,
          gae_lambda: float = 0.95, net_arch: list[int] | None = None, train_freq: int = 1,
          gradient_steps: int = 1, learning_starts: int = 5_000) -> Any:
    """The SB3 model; `net_arch`, `train_freq` and `gradient_steps` default to SB3's own choices."""
    from stable_baselines3 import DDPG, PPO, TD3
    from stable_baselines3.common.noise import NormalActionNoise

    common: dict[str, Any] = {"seed": config.seed, "device": "cpu", "verbose": 0, "gamma": gamma}
    if learning_rate is not None:
        common["learning_rate"] = learning_rate
    if net_arch is not None:
        common["policy_kwargs"] = {"net_arch": net_arch}
    if algo == "ppo":
        return PPO("MlpPolicy", vec, n_steps=2048, batch_size=64, gae_lambda=gae_lambda, **common)
    span = config.mdp.a_max - config.mdp.a_min
    noise = NormalActionNoise(np.zeros(1), np.array([0.1 * span]))  # 10 % of the action range
    cls = DDPG if algo == "ddpg" else TD3
    # train_freq/gradient_steps: SB3 updates once per env step; on 2 shared cores that is 35 ms a step
    # for TD3's 400-300 nets, so the budget in wall-clock is a tuning choice, recorded in training.json.
    return cls("MlpPolicy", vec, action_noise=noise, buffer_size=300_000, learning_starts=learning_starts,
               train_freq=train_freq, gradient_steps=gradient_steps, **common)


def _net_arch(text: str) -> list[int]:
    try:
        sizes = [int(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected layer sizes like 64,64, got {text!r}") from None
    if not sizes or min(sizes) < 1:
        raise argparse.ArgumentTypeError(f"layer sizes must be ≥ 1, got {text!r}")
    return sizes


def main(argv: list[str] | None = None) -> int:
    provenance.code_commit()  # pinned now: the result records the code this process loaded
    p = argparse.ArgumentParser(prog=f"python -m {MODULE}", description=__doc__.split("\n\n")[0])
    p.add_argument("config", type=Path)
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--algo", choices=ALGOS, default="ppo")
    p.add_argument("--timesteps", type=int, default=50000, help="decision steps to train (default 50000)")
    p.add_argument("--gamma", type=float, default=0.99, help="discount (ARS sums the episode undiscounted)")
    p.add_argument("--learning-rate", type=float, help="default: SB3's for the algorithm")
    p.add_argument("--gae-lambda", type=float, default=0.95,
                   help="PPO's GAE λ (SB3's 0.95; 1 with --gamma 1: Monte-Carlo advantages of the undiscounted return)")
    p.add_argument("--net-arch", type=_net_arch, metavar="N,N",
                   help="hidden layer sizes of actor and critic (default SB3's: 64,64 PPO, 400,300 DDPG/TD3)")
    p.add_argument("--train-freq", type=int, default=1, help="DDPG/TD3: env steps between updates (SB3's 1)")
    p.add_argument("--gradient-steps", type=int, default=1, help="DDPG/TD3: gradient steps per update (SB3's 1)")
    p.add_argument("--learning-starts", type=int, default=5000,
                   help="DDPG/TD3: random-action steps before the first update (default 5000)")
    p.add_argument("--checkpoint-every", type=int,
                   help="DDPG/TD3: env steps between checkpoints, taken at the next episode end "
                        "(default 25000; 0: none)")
    p.add_argument("--resume", action="store_true",
                   help="DDPG/TD3: continue OUT's run from its last checkpoint (from the start if it has none)")
    p.add_argument("--eval-every", type=int, default=25000, help="validation evaluation period (env steps)")
    p.add_argument("--eval-episodes", type=int,
                   help="validation episodes per evaluation (default eval.episodes: the seeds ARS's evaluations use)")
    p.add_argument("--label", help="the policy's name in evaluation tables (default: the algorithm)")
    p.add_argument("--out", type=Path, default=Path("runs/drl"))
    args = p.parse_args(argv)
    try:
        config = load(args.config, args.overrides)
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    label = args.label or args.algo
    args.eval_episodes = args.eval_episodes or config.eval.episodes
    counts = (("timesteps", args.timesteps), ("eval-every", args.eval_every), ("eval-episodes", args.eval_episodes),
              ("train-freq", args.train_freq), ("gradient-steps", args.gradient_steps))
    problems = [f"--{name} must be ≥ 1" for name, v in counts if v < 1]
    off_policy = args.algo != "ppo"
    if args.checkpoint_every is None:
        args.checkpoint_every = 25000 if off_policy else 0
    if args.learning_starts < 0 or args.checkpoint_every < 0:
        problems.append("--learning-starts and --checkpoint-every must be ≥ 0")
    if not off_policy and (args.resume or args.checkpoint_every):
        problems.append("--resume and --checkpoint-every are for DDPG and TD3 (PPO trains in minutes: rerun it)")
    if not 0 < args.gamma <= 1:
        problems.append("--gamma must be in (0, 1]")
    if not 0 <= args.gae_lambda <= 1:
        problems.append("--gae-lambda must be in [0, 1]")
    if not mlp_policy.LABEL_PATTERN.match(label):
        problems.append(f"--label must match {mlp_policy.LABEL_PATTERN.pattern}")
    if problems:
        print(f"error: {problems[0]}", file=sys.stderr)
        return 2
    # what a checkpoint must share with the run that resumes it (--checkpoint-every changes no result)
    settings = {"config_sha256": config.sha256(), "algo": args.algo, "timesteps": args.timesteps,
                "gamma": args.gamma, "learning_rate": args.learning_rate, "net_arch": args.net_arch,
                "train_freq": args.train_freq, "gradient_steps": args.gradient_steps,
                "learning_starts": args.learning_starts, "eval_every": args.eval_every,
                "eval_episodes": args.eval_episodes, "label": label}
    try:
        pointer = drl_checkpoint.latest(args.out)
    except drl_checkpoint.CheckpointError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if pointer is not None and not args.resume:
        print(f"error: {args.out} holds a checkpoint at {pointer['env_steps']} env steps: pass --resume to "
              "continue it, or use a fresh --out", file=sys.stderr)
        return 2
    if pointer is not None:
        made_with = pointer["state"]["extra"]["settings"]
        differs = [k for k in settings if made_with.get(k) != settings[k]]
        if differs:
            k = differs[0]
            print(f"error: {args.out}'s checkpoint was made with {k} {made_with.get(k)!r}, not {settings[k]!r}: "
                  "resume with the run's own arguments, or use a fresh --out", file=sys.stderr)
            return 2
    try:
        import torch
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.monitor import Monitor
        from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
    except ImportError as err:
        print(f"error: {err.name} is missing: pip install -e '.[ppo]'", file=sys.stderr)
        return 2
    from ars_workers.gym_env import PlatoonGymEnv

    torch.set_num_threads(1)  # a small MLP: threads only fight the simulation for the cores
    args.out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    # The evaluation env gets its own SUMO process (TraCI, identical episodes): on the process's one
    # libsumo simulation its episodes would reload the training episode in progress.
    train_env, eval_env = PlatoonGymEnv(config), PlatoonGymEnv(config.replace(**{"workers.backend": "traci"}))
    monitor = Monitor(train_env)
    vec = VecNormalize(DummyVecEnv([lambda: monitor]), norm_obs=True, norm_reward=True, clip_obs=10.0,
                       gamma=args.gamma)
    vec.seed(config.seed)
    model = build(args.algo, vec, config, args.gamma, args.learning_rate, args.gae_lambda, args.net_arch,
                  args.train_freq, args.gradient_steps, args.learning_starts)
    seeds = [config.eval.seeds_from + i for i in range(args.eval_episodes)]
    if seeds[-1] > config.seeds.validation[1]:
        print(f"error: --eval-episodes {args.eval_episodes} from eval.seeds_from runs past the validation range",
              file=sys.stderr)
        return 2
    curve_path = args.out / "curve.jsonl"
    resumed: dict[str, Any] = {"next_eval": args.eval_every, "train_wall_s": 0.0, "elapsed_s": 0.0, "curve": [],
                               "resumed_at": []}
    if pointer is not None:
        try:
            resumed = drl_checkpoint.restore(args.out, model, vec, monitor)
        except drl_checkpoint.CheckpointError as err:
            print(f"error: {err}", file=sys.stderr)
            return 2
        resumed["resumed_at"].append(int(model.num_timesteps))
        print(f"resuming {args.out} at {model.num_timesteps} env steps", file=sys.stderr)
    elif args.resume:
        print(f"no checkpoint in {args.out}: training from the start", file=sys.stderr)
    curve_rows: list[dict[str, Any]] = resumed["curve"]
    atomic_write_bytes(curve_path, "".join(json_text(row) + "\n" for row in curve_rows).encode())
    train_wall = [resumed["train_wall_s"]]
    elapsed_before = resumed["elapsed_s"]  # the time of the processes this run resumed, up to each checkpoint

    class Curve(BaseCallback):
        """Every eval_every steps: the validation score, with steps and training wall-clock (eval and
        checkpoints excluded); every checkpoint_every steps, at the next episode end, a checkpoint."""

        def __init__(self) -> None:
            super().__init__()
            self.last = time.perf_counter()
            self.next = resumed["next_eval"]
            self.next_checkpoint = (model.num_timesteps // args.checkpoint_every + 1) * args.checkpoint_every \
                if args.checkpoint_every else None
            self.episode_ended = False

        def _on_rollout_start(self) -> None:
            # between two steps of learn: the last transition stored and trained on, the env just reset
            if self.next_checkpoint is None or not self.episode_ended or self.num_timesteps < self.next_checkpoint:
                return
            now = time.perf_counter()
            train_wall[0] += now - self.last
            extra = {"settings": settings, "next_eval": self.next, "train_wall_s": train_wall[0],
                     "elapsed_s": elapsed_before + now - started, "curve": curve_rows,
                     "resumed_at": resumed["resumed_at"]}
            drl_checkpoint.save(args.out, model, vec, monitor, extra)
            self.next_checkpoint = (self.num_timesteps // args.checkpoint_every + 1) * args.checkpoint_every
            self.last = time.perf_counter()

        def _on_step(self) -> bool:
            self.episode_ended = bool(self.locals["dones"][0])
            if self.num_timesteps >= self.next:
                self.next += args.eval_every
                train_wall[0] += time.perf_counter() - self.last
                returns = monitor.get_episode_rewards()
                vec.training = False
                row = {"env_steps": self.num_timesteps, "train_wall_s": round(train_wall[0], 2),
                       "episodes": len(returns),
                       "train_return_last10": float(np.mean(returns[-10:])) if returns else None,
                       "validation": evaluate(model, vec, eval_env, seeds)}
                vec.training = True
                curve_rows.append(row)
                with open(curve_path, "a") as fh:
                    fh.write(json_text(row) + "\n")
                self.last = time.perf_counter()
            return True

    model.learn(total_timesteps=args.timesteps - model.num_timesteps, callback=Curve(),
                reset_num_timesteps=pointer is None)
    vec.training = False
    spec = export_actor(model, vec, list(train_env.platoon.observation_names), label)
    worst = check_export(spec, model, vec, eval_env, seed=config.seeds.validation[0])
    if worst > 1e-4:
        print(f"error: the exported actor differs from SB3's by {worst:.2e}; no policy written", file=sys.stderr)
        return 1
    policy_path = args.out / "policy.npz"
    mlp_files.save(policy_path, spec)
    returns = monitor.get_episode_rewards()  # the Monitor's: raw, not normalised, returns
    summary = {"algo": args.algo, "label": label, "timesteps": args.timesteps, "gamma": args.gamma,
               "gae_lambda": args.gae_lambda if args.algo == "ppo" else None,
               "learning_rate": args.learning_rate, "net_arch": args.net_arch,
               "train_freq": args.train_freq if args.algo != "ppo" else None,
               "gradient_steps": args.gradient_steps if args.algo != "ppo" else None,
               "learning_starts": args.learning_starts if args.algo != "ppo" else None,
               "resumed_at_env_steps": resumed["resumed_at"], "episodes": len(returns),
               "last_10_returns_mean": float(np.mean(returns[-10:])) if returns else None,
               "final_validation": evaluate(model, vec, eval_env, seeds),
               "export_max_abs_diff": worst, "policy": str(policy_path), "config_sha256": config.sha256(),
               "config": config.to_dict(),
               "provenance": provenance.collect(["python", "-m", MODULE, *(argv or sys.argv[1:])],
                                                elapsed_before + time.perf_counter() - started,
                                                {"config": config.sha256()})}
    atomic_write_bytes(args.out / "training.json", json_text(summary, indent=1).encode())
    drl_checkpoint.remove(args.out)
    train_env.close()
    eval_env.close()
    print(json.dumps({k: summary[k] for k in ("algo", "timesteps", "episodes", "final_validation")}))
    sets = "".join(f" --set {o}" for o in args.overrides)
    print(f"next: ars-dist eval {args.config}{sets} --policy {label}={policy_path} --controllers idm,glosa "
          "--episodes 25")
    return 0


if __name__ == "__main__":
    sys.exit(main())
