# Issue 34 item 5 on RESCO's cologne1, the starting policy a candidate too: resco_cologne1.yaml with eval.at_start,
# so θ = 0 (GLOSA itself) is evaluated on the validation seeds before the first update and competes for the
# best validated θ. Training is the same run bit for bit; only the choice of policy_best.npz can differ.
# Added after resco_ingolstadt1's ω 1/6 cells ended a little below GLOSA on the test seeds (each had
# validated better than its later θ, none was compared with where it started).
name: resco_cologne1_at_start
base: ../resco/cologne1.yaml
set: {mdp.base_controller: glosa, eval.at_start: true, eval.episodes: 25, eval.every: 20, logging.mcap: none,
      workers.count: 1}
grid:
  mdp.weights: [{energy: 1.0, delay: 1.0}, {energy: 1.0, delay: 6.0}]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
policy: best
parallel: 1
