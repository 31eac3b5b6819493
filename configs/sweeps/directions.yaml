# The paper's K (issue 12): K = 8 (the quickstart), 16 and 32 (the paper) directions at EQUAL rollouts
# (100 × 8 = 50 × 16 = 25 × 32 pairs), b = K/2, α and ν the quickstart's, for the paper's linear and
# the residual policy, ω 6/1; on the VALIDATION seeds.
name: directions
base: ../quickstart.yaml
split: validation
set: {eval.episodes: 25, eval.every: 25, logging.mcap: none}
grid:
  ars:
    - {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
    - {iterations: 50, directions: 16, top_directions: 8, step_size: 0.05, noise: 0.2}
    - {iterations: 25, directions: 32, top_directions: 16, step_size: 0.05, noise: 0.2}
  mdp.base_controller: [none, glosa]
  seed: [0]
controllers: [ars, idm, glosa]
parallel: 2
