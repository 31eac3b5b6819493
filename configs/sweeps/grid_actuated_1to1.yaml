# Issue 34 item 2, the actuated half: the cells of grid_fixed_1to1.yaml on the same grid with actuated
# signals at B1, C1, D1 (configs/network_example/grid_actuated.yaml): ω1/ω2 = 1/1, 3 training seeds, 50
# iterations (K 8), 25 test episodes.
name: grid_actuated_1to1
base: ../network_example/grid_actuated.yaml
set: {mdp.weights: {energy: 1.0, delay: 1.0}, ars.iterations: 50, eval.episodes: 25, eval.every: 50,
      logging.mcap: none, workers.count: 1}
grid:
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
