# Paper Table III: the weights ω1/ω2 (energy/delay) from 1/6 to 6/1, ER reward, 1+3 platoon.
name: table3
base: ../quickstart.yaml
# α = 0.03: chosen on the validation seeds (results/alpha); 25 test episodes per controller.
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  mdp.weights:
    - {energy: 1.0, delay: 1.0}
    - {energy: 1.0, delay: 2.0}
    - {energy: 1.0, delay: 3.0}
    - {energy: 1.0, delay: 4.0}
    - {energy: 1.0, delay: 5.0}
    - {energy: 1.0, delay: 6.0}
    - {energy: 2.0, delay: 1.0}
    - {energy: 3.0, delay: 1.0}
    - {energy: 4.0, delay: 1.0}
    - {energy: 5.0, delay: 1.0}
    - {energy: 6.0, delay: 1.0}
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
