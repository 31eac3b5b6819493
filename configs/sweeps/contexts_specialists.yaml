# The per-context policies of contexts_generalist.yaml: one training per fixed context (demand × green,
# the four corners), the same budget, seeds and evaluation.
name: contexts_specialists
base: ../quickstart.yaml
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  scenario.demand_veh_per_hour: [200, 600]
  scenario.signal.green: [20, 40]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
