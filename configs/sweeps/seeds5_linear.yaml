# Issue 32: the paper's linear policy at 5 training seeds at the delay-heavy, balanced and energy-heavy
# ends of Table III (ω1/ω2 = 1/6, 1/1, 6/1), so that a claim about the learner rests on training seeds.
# The same cells as configs/sweeps/table3.yaml (α = 0.03 chosen on the validation seeds, results/alpha):
# seeds 0–2 are table3's own cells (read back), seeds 3–4 are new. 25 test episodes per controller.
name: seeds5_linear
base: ../quickstart.yaml
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  mdp.weights:
    - {energy: 1.0, delay: 6.0}
    - {energy: 1.0, delay: 1.0}
    - {energy: 6.0, delay: 1.0}
  seed: [0, 1, 2, 3, 4]
controllers: [ars, idm, glosa]
parallel: 2
