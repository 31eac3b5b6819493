# Issue 34 item 5 on a network: the user-network example (configs/network_example/grid.yaml: ω1/ω2 = 6/1, 100
# iterations, where ARS crawls through all three signals) with energy and delay metered to the last stop line
# (the paper's window) and 100 m past it, 3 training seeds each; every policy evaluated under both windows on
# the same 25 test seeds (evaluate_in).
name: meter_grid
base: ../network_example/grid.yaml
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none, workers.count: 1}
grid:
  mdp.meter_after_line: [0.0, 100.0]
  seed: [0, 1, 2]
evaluate_in:
  line: {mdp.meter_after_line: 0.0}
  past100: {mdp.meter_after_line: 100.0}
controllers: [ars, idm, glosa]
parallel: 1
