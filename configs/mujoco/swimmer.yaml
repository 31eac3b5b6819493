# Mania et al. (2018), ARS V2-t on Swimmer: their Table 1 (threshold 325, 427 episodes) with the
# hyperparameters of their appendix (N = 1 direction, b = 1, α = 0.02, ν = 0.01, no shift), on
# Gymnasium's Swimmer-v5 (MuJoCo 3; the paper ran Swimmer-v1 on MuJoCo 1.31). pip install -e '.[mujoco]'
name: swimmer
seed: 0
ars: {iterations: 1000, directions: 1, top_directions: 1, step_size: 0.02, noise: 0.01, reward_shift: 0}
workers: {count: 2, env: "gymnasium:Swimmer-v5", env_kwargs: {}}
eval: {every: 20, episodes: 10, seeds_from: 100000}
logging: {mcap: none, every: 10}
checkpoint: {every: 50, keep: 2}
