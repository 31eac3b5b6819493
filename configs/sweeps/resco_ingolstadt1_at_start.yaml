# Issue 34 item 5 on RESCO's ingolstadt1, the starting policy a candidate too: resco_ingolstadt1.yaml with eval.at_start,
# so θ = 0 (GLOSA itself) is evaluated on the validation seeds before the first update and competes for the
# best validated θ. Run at 05c52af or later: a route file's pre-load is simulated for every rollout (before, a
# pair's second rollout restored a state that had lost cars), so these cells also retrain resco_ingolstadt1.yaml's with
# that fixed; the evaluation at the start moves neither θ nor the statistics.
# Added after resco_ingolstadt1's ω 1/6 cells ended a little below GLOSA on the test seeds (each had
# validated better than its later θ, none was compared with where it started).
name: resco_ingolstadt1_at_start
base: ../resco/ingolstadt1.yaml
set: {mdp.base_controller: glosa, eval.at_start: true, eval.episodes: 25, eval.every: 20, logging.mcap: none,
      workers.count: 1}
grid:
  mdp.weights: [{energy: 1.0, delay: 1.0}, {energy: 1.0, delay: 6.0}]
  seed: [0, 1, 2]
# Every policy (and IDM, GLOSA) also evaluated with energy and delay metered 100 m past the last stop line
# (added after the cells finished: evaluated from their published policies, nothing retrained).
evaluate_in:
  past100: {mdp.meter_after_line: 100.0}
controllers: [ars, idm, glosa]
policy: best
parallel: 1
