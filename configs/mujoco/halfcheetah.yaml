# Mania et al. (2018), ARS V2-t on HalfCheetah: their Table 1 (threshold 3430, 1707 episodes) with the
# hyperparameters of their appendix (N = 32, b = 4, α = 0.02, ν = 0.03, no shift), on Gymnasium's
# HalfCheetah-v5 (the paper: HalfCheetah-v1, MuJoCo 1.31).
name: halfcheetah
seed: 0
ars: {iterations: 150, directions: 32, top_directions: 4, step_size: 0.02, noise: 0.03, reward_shift: 0}
workers: {count: 2, env: "gymnasium:HalfCheetah-v5", env_kwargs: {}}
eval: {every: 10, episodes: 10, seeds_from: 100000}
logging: {mcap: none, every: 10}
checkpoint: {every: 10, keep: 2}
