# Mania et al. (2018), ARS V2-t on Hopper: their Table 1 (threshold 3120, 1973 episodes) with the
# hyperparameters of their appendix (N = 8, b = 4, α = 0.01, ν = 0.025, the survival bonus 1 shifted
# out of the training reward), on Gymnasium's Hopper-v5 (the paper: Hopper-v1, MuJoCo 1.31).
name: hopper
seed: 0
ars: {iterations: 500, directions: 8, top_directions: 4, step_size: 0.01, noise: 0.025, reward_shift: 1.0}
workers: {count: 2, env: "gymnasium:Hopper-v5", env_kwargs: {}}
eval: {every: 10, episodes: 10, seeds_from: 100000}
logging: {mcap: none, every: 10}
checkpoint: {every: 50, keep: 2}
