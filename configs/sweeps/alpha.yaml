# Choosing α (ars.step_size) on the VALIDATION seeds, on the current scenario: the quickstart's
# α = 0.05 against the alternatives, same K = 8, b = 4, ν = 0.2 and budget (100 iterations), 3 training seeds.
name: alpha
base: ../quickstart.yaml
split: validation
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  ars.step_size: [0.02, 0.03, 0.05, 0.1]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
