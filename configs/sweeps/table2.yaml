# Paper Table II: ARS with the episodic (ER) vs the distributed rewards (DR: redistributed ER; the literal
# distance reading), and the IDM and GLOSA
# baselines, 1+3 platoon, ω1/ω2 = 6/1, 5 training seeds × 25 test episodes.
name: table2
base: ../quickstart.yaml
# α = 0.03: chosen on the validation seeds (results/alpha); 25 test episodes per controller.
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: eval, logging.every: 100}
grid:
  mdp.reward: [episodic, distributed, distributed_distance]
  seed: [0, 1, 2, 3, 4]
controllers: [ars, idm, glosa]
parallel: 2
