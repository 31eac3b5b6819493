# Issue 34 item 2, the fixed-time half: ARS, IDM and GLOSA on the README's grid (fixed-time signals at B1, C1,
# D1) at ω1/ω2 = 1/1 (at 6/1 ARS crawls, and a crawl hardly feels the signal timing), 3 training seeds, half
# the quickstart's budget (50 iterations, K 8), 25 test episodes. Its actuated twin: grid_actuated_1to1.yaml.
name: grid_fixed_1to1
base: ../network_example/grid.yaml
set: {mdp.weights: {energy: 1.0, delay: 1.0}, ars.iterations: 50, eval.episodes: 25, eval.every: 50,
      logging.mcap: none, workers.count: 1}
grid:
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
