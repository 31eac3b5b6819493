# Issue 32: the residual policy on GLOSA (mdp.base_controller: glosa) at 5 training seeds at the
# delay-heavy, balanced and energy-heavy ends of Table III (ω1/ω2 = 1/6, 1/1, 6/1), with policies
# published. α = 0.05 is the residual class's own, chosen on the validation seeds by
# configs/sweeps/alpha_residual.yaml (results/alpha_residual: the better mean validation return over
# 3 training seeds, +127.6 against +98.8 over GLOSA at 0.03). 25 test episodes per controller.
name: seeds5_residual
base: ../quickstart.yaml
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none, mdp.base_controller: glosa, ars.step_size: 0.05}
grid:
  mdp.weights:
    - {energy: 1.0, delay: 6.0}
    - {energy: 1.0, delay: 1.0}
    - {energy: 6.0, delay: 1.0}
  seed: [0, 1, 2, 3, 4]
controllers: [ars, idm, glosa]
parallel: 2
