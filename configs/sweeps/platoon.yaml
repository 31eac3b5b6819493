# Paper Fig. 8: platoon sizes 1+1 … 1+7 against IDM and GLOSA (ER reward, ω1/ω2 = 6/1).
name: platoon
base: ../quickstart.yaml
# α = 0.03: chosen on the validation seeds (results/alpha); 25 test episodes per controller.
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  scenario.platoon.hdvs: [1, 2, 3, 4, 5, 6, 7]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
