# The residual policy (mdp.base_controller: glosa; θ = 0 is GLOSA) on the cells of grid_fixed_1to1.yaml, α as
# there (0.05, not tuned on this grid): at this budget the linear policy ends below IDM on the fixed-time grid.
name: grid_fixed_1to1_residual
base: ../network_example/grid.yaml
set: {mdp.weights: {energy: 1.0, delay: 1.0}, mdp.base_controller: glosa, ars.iterations: 50,
      eval.episodes: 25, eval.every: 50, logging.mcap: none, workers.count: 1}
grid:
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
