# Mania et al. (2018), ARS V2-t on Walker2d: their Table 1 (threshold 4390, 24000 episodes) with the
# hyperparameters of their appendix (N = 40, b = 30, α = 0.03, ν = 0.025, the survival bonus 1 shifted
# out of the training reward), on Gymnasium's Walker2d-v5 (the paper: Walker2d-v1, MuJoCo 1.31).
name: walker2d
seed: 0
ars: {iterations: 600, directions: 40, top_directions: 30, step_size: 0.03, noise: 0.025, reward_shift: 1.0}
workers: {count: 2, env: "gymnasium:Walker2d-v5", env_kwargs: {}}
eval: {every: 10, episodes: 10, seeds_from: 100000}
logging: {mcap: none, every: 10}
checkpoint: {every: 10, keep: 2}
