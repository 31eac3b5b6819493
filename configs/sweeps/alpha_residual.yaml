# Choosing α (ars.step_size) for the RESIDUAL policy class (mdp.base_controller: glosa) on the
# VALIDATION seeds, as configs/sweeps/alpha.yaml did for the linear policy (which chose 0.03): the
# quickstart's α = 0.05 (at which the residual policy was selected, results/ablation) against 0.03,
# same K = 8, b = 4, ν = 0.2 and budget (100 iterations), ω 6/1, 3 training seeds.
name: alpha_residual
base: ../quickstart.yaml
split: validation
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none, mdp.base_controller: glosa}
grid:
  ars.step_size: [0.03, 0.05]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
