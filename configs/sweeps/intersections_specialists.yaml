# Issue 34 item 3, the specialists: the generalist's settings (intersections_generalist.yaml), one residual
# policy per held-out intersection 16–19 trained on that intersection alone, 3 training seeds each, evaluated
# there on the same 25 test seeds.
name: intersections_specialists
base: ../intersections.yaml
set: {mdp.base_controller: glosa, eval.episodes: 25, eval.every: 20, workers.count: 1}
grid:
  scenario.network_names: [["16"], ["17"], ["18"], ["19"]]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
policy: best
parallel: 1
