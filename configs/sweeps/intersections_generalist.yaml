# Issue 34 item 3, the generalist: one residual policy (θ = 0 is GLOSA) trained over the 16 training
# intersections of configs/intersections.yaml (each episode draws one), at the quickstart's budget (100
# iterations, K 8, b 4, α 0.05) and ω1/ω2 = 1/1, 3 training seeds; its best validated θ (validation seeds on
# the training intersections) evaluated zero-shot on each held-out intersection 16–19 and over the four,
# next to IDM and GLOSA, 25 test seeds each. The specialists: intersections_specialists.yaml.
name: intersections_generalist
base: ../intersections.yaml
set: {mdp.base_controller: glosa, eval.episodes: 25, eval.every: 20, workers.count: 1}
grid:
  seed: [0, 1, 2]
evaluate_in:
  "16": {scenario.network_names: ["16"]}
  "17": {scenario.network_names: ["17"]}
  "18": {scenario.network_names: ["18"]}
  "19": {scenario.network_names: ["19"]}
  heldout: {scenario.network_names: ["16", "17", "18", "19"]}
controllers: [ars, idm, glosa]
policy: best
parallel: 1
