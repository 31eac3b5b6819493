# Issue 34 item 5 on a network: the user-network example (configs/network_example/grid.yaml: ω1/ω2 = 6/1, 100
# iterations, where ARS crawls through all three signals) with energy and delay metered to the last stop line
# (the paper's window) and 100 m past it, 3 training seeds each.
name: meter_grid
base: ../network_example/grid.yaml
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none, workers.count: 1}
grid:
  mdp.meter_after_line: [0.0, 100.0]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 1
