"""An independent ARS V2-t, written from Mania et al. (2018), Algorithm 2, sharing no code with the engine.

One process, numpy and gymnasium only: the check the engine's learning is held against (issue 35). Algorithm 2,
V2-t, as the paper states it:

    θ_0 = 0 (m × p), μ_0 = 0, Σ_0 = I.  Each iteration j:
      draw δ_1 … δ_N with i.i.d. N(0, 1) entries;
      run the 2N policies π_{j,k,±}(x) = (θ_j ± ν δ_k) diag(Σ_j)^(−1/2) (x − μ_j), one episode each;
      keep the b directions with the largest max(r_{j,k,+}, r_{j,k,−});
      θ_{j+1} = θ_j + α / (b σ_R) Σ_{kept} (r_{j,k,+} − r_{j,k,−}) δ_k, σ_R the std of the 2b kept returns;
      μ_{j+1}, Σ_{j+1}: mean and (diagonal) covariance of every state met in training so far.

What the paper leaves open, chosen here (and each different from the engine's way of doing it, so the two
do not share a mistake): directions and env seeds from one `numpy.random.default_rng(seed)` stream; both
rollouts of a pair reset with the same seed; the statistics as running sums Σx, Σx² (not Welford partials);
a feature whose std is below 1e-8 reads 0 (as in Mania et al.'s code); the action goes to the env as
M·x̃, unclipped unless `--clip` (the env bounds it: MuJoCo clamps controls to their range, the control cost
counts the raw action). Every `--eval-every` iterations the current policy runs on the validation seeds
`--eval-seeds-from …` with the statistics frozen; the final policy on the test seeds.

    python -m tools.reference_ars --env Swimmer-v5 --seeds 0:9 --episodes 2000 --out results/reference_ars/swimmer
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

MIN_STD = 1e-8


class StateSums:
    """Count, Σx and Σx² of every training state: the mean and diagonal covariance of Algorithm 2."""

    def __init__(self, dim: int):
        self.n = 0
        self.total = np.zeros(dim)
        self.squares = np.zeros(dim)

    def add(self, states: np.ndarray) -> None:
        self.n += len(states)
        self.total += states.sum(axis=0)
        self.squares += (states * states).sum(axis=0)

    def mean_scale(self) -> tuple[np.ndarray, np.ndarray]:
        """(μ, 1/√diag Σ), the scale 0 where the std is ~0; μ_0 = 0 and Σ_0 = I before any state."""
        dim = len(self.total)
        if self.n == 0:
            return np.zeros(dim), np.ones(dim)
        mean = self.total / self.n
        std = np.sqrt(np.maximum(self.squares / self.n - mean * mean, 0.0))
        return mean, np.where(std > MIN_STD, 1.0 / np.where(std > MIN_STD, std, 1.0), 0.0)


def update(theta: np.ndarray, deltas: np.ndarray, r_plus: np.ndarray, r_minus: np.ndarray, b: int,
           alpha: float) -> np.ndarray:
    """θ + α / (b σ_R) Σ_{top b} (r+ − r−) δ: the b directions of largest max(r+, r−), σ_R over their 2b returns."""
    kept = np.argsort(-np.maximum(r_plus, r_minus), kind="stable")[:b]
    sigma_r = np.concatenate([r_plus[kept], r_minus[kept]]).std()
    step = sum((r_plus[k] - r_minus[k]) * deltas[k] for k in kept)
    return theta + alpha / (b * (sigma_r if sigma_r > 0 else 1.0)) * step


def episode(env: Any, weights: np.ndarray, mean: np.ndarray, scale: np.ndarray, seed: int,
            clip: bool, shift: float = 0.0) -> tuple[float, np.ndarray]:
    """One episode of a = M (x − μ) / σ: (Σ (r − shift), the states the policy acted on)."""
    x, _ = env.reset(seed=seed)
    seen, total, done = [], 0.0, False
    low, high = env.action_space.low, env.action_space.high
    while not done:
        seen.append(x)
        action = weights @ ((np.asarray(x, dtype=np.float64) - mean) * scale)
        if clip:
            action = np.clip(action, low, high)
        x, reward, terminated, truncated, _ = env.step(action.astype(env.action_space.dtype))
        total += float(reward) - shift
        done = terminated or truncated
    return total, np.asarray(seen, dtype=np.float64)


def train(args: argparse.Namespace, seed: int) -> dict[str, Any]:
    """One training seed: the learning curve (validation return every `eval_every` iterations) and the
    final policy's return on the test seeds."""
    import gymnasium

    env = gymnasium.make(args.env)
    act_shape, obs_shape = env.action_space.shape, env.observation_space.shape
    if not act_shape or not obs_shape or len(act_shape) != 1 or len(obs_shape) != 1:
        raise SystemExit(f"--env {args.env}: ARS needs 1-D Box observation and action spaces")
    act_dim, obs_dim = act_shape[0], obs_shape[0]
    rng = np.random.default_rng(seed)
    theta = np.zeros((act_dim, obs_dim))
    sums = StateSums(obs_dim)
    n, b, alpha, nu = args.directions, args.top, args.step_size, args.noise
    validation = [args.eval_seeds_from + i for i in range(args.eval_episodes)]
    curve, episodes, steps, started = [], 0, 0, time.perf_counter()

    def evaluate(seeds: list[int]) -> float:
        mean, scale = sums.mean_scale()
        return float(np.mean([episode(env, theta, mean, scale, s, args.clip)[0] for s in seeds]))

    for j in range(args.episodes // (2 * n)):
        mean, scale = sums.mean_scale()  # Σ_j: frozen for the whole iteration
        deltas = rng.standard_normal((n, act_dim, obs_dim))
        pair_seeds = rng.integers(1_000_000, 2**31 - 1, size=n)
        r_plus, r_minus, states = np.zeros(n), np.zeros(n), []
        for k in range(n):
            r_plus[k], s_plus = episode(env, theta + nu * deltas[k], mean, scale, int(pair_seeds[k]), args.clip,
                                        args.shift)
            r_minus[k], s_minus = episode(env, theta - nu * deltas[k], mean, scale, int(pair_seeds[k]), args.clip,
                                          args.shift)
            states += [s_plus, s_minus]
            steps += len(s_plus) + len(s_minus)
        theta = update(theta, deltas, r_plus, r_minus, b, alpha)
        for s in states:
            sums.add(s)
        episodes += 2 * n
        if (j + 1) % args.eval_every == 0:
            curve.append({"iteration": j + 1, "episodes": episodes, "env_steps": steps,
                          "elapsed_s": time.perf_counter() - started, "eval_return": evaluate(validation)})
    test = [args.test_seeds_from + i for i in range(args.test_episodes)]
    result = {"seed": seed, "learning_curve": curve, "test_seeds": test, "test_return": evaluate(test),
              "episodes": episodes, "env_steps": steps, "wall_s": round(time.perf_counter() - started, 1)}
    env.close()
    return result


def settings(args: argparse.Namespace) -> dict[str, Any]:
    keys = ("env", "episodes", "directions", "top", "step_size", "noise", "shift", "clip", "eval_every",
            "eval_episodes", "eval_seeds_from", "test_episodes", "test_seeds_from")
    return {k: getattr(args, k) for k in keys}


def _seed_range(text: str) -> list[int]:
    first, _, last = text.partition(":")
    try:
        seeds = list(range(int(first), int(last or first) + 1))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seeds {text}: expected FIRST:LAST, e.g. 0:9") from None
    if not seeds:
        raise argparse.ArgumentTypeError(f"--seeds {text}: no seed in the range")
    return seeds


def parse(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m tools.reference_ars", description=__doc__.split("\n")[0])
    p.add_argument("--env", required=True, help="a Gymnasium id with 1-D Box spaces, e.g. Swimmer-v5")
    p.add_argument("--seeds", type=_seed_range, required=True, help="training seeds FIRST:LAST")
    p.add_argument("--episodes", type=int, default=2000, help="training episodes per seed (2N per iteration)")
    p.add_argument("--directions", type=int, default=1, help="N")
    p.add_argument("--top", type=int, default=1, help="b")
    p.add_argument("--step-size", type=float, default=0.02, help="α")
    p.add_argument("--noise", type=float, default=0.01, help="ν")
    p.add_argument("--shift", type=float, default=0.0, help="subtracted from every training reward")
    p.add_argument("--clip", action="store_true", help="clip actions to the action space (the engine does)")
    p.add_argument("--eval-every", type=int, default=20, help="iterations between validation evaluations")
    p.add_argument("--eval-episodes", type=int, default=10)
    p.add_argument("--eval-seeds-from", type=int, default=100_000)
    p.add_argument("--test-episodes", type=int, default=10)
    p.add_argument("--test-seeds-from", type=int, default=200_000)
    p.add_argument("--out", type=Path, required=True, help="folder: one seed=N.json per training seed")
    args = p.parse_args(argv)
    for name in ("episodes", "directions", "top", "eval_every", "eval_episodes", "test_episodes"):
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')} must be ≥ 1, got {getattr(args, name)}")
    if args.top > args.directions:
        p.error(f"--top {args.top} must be ≤ --directions {args.directions}")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse(sys.argv[1:] if argv is None else argv)
    from ars_dist.store import provenance
    from ars_dist.store.run_files import atomic_write_bytes, json_text

    try:
        import gymnasium

        gymnasium.spec(args.env)
    except ImportError:
        print("tools.reference_ars needs gymnasium: pip install -e '.[mujoco]'", file=sys.stderr)
        return 2
    except gymnasium.error.Error as err:
        print(f"--env {args.env}: {err}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    config = settings(args)
    sha = hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()
    command = ["python", "-m", "tools.reference_ars", *(sys.argv[1:] if argv is None else argv)]
    for seed in args.seeds:
        path = args.out / f"seed={seed}.json"
        if path.exists():  # resumable: a finished seed is kept
            continue
        result = train(args, seed)
        doc = {"implementation": "tools.reference_ars (Mania et al. Algorithm 2, V2-t)", "settings": config,
               **result, "provenance": provenance.collect(command, result["wall_s"], {"settings": sha})}
        atomic_write_bytes(path, json_text(doc).encode())
        print(f"seed {seed}: test return {result['test_return']:.1f}, {result['wall_s']:.0f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
