# Issue 11's ablation, on the VALIDATION seeds (every tuning choice is made here, never on the test
# seeds): the paper's linear policy vs the residual policy on GLOSA (mdp.base_controller), at the
# delay-heavy, balanced and energy-heavy ends of Table III, on the quickstart budget.
name: ablation
base: ../quickstart.yaml
split: validation
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  mdp.weights:
    - {energy: 1.0, delay: 6.0}
    - {energy: 1.0, delay: 1.0}
    - {energy: 6.0, delay: 1.0}
  mdp.base_controller: [none, glosa]
  seed: [0]
controllers: [ars, idm, glosa]
parallel: 2
