# Issue 34 item 5 on RESCO's cologne1 (configs/resco/cologne1.yaml; python -m tools.fetch_resco first): the residual
# policy (θ = 0 is GLOSA) at the quickstart's budget (100 iterations, K 8, b 4, α 0.05, not tuned here), at
# ω1/ω2 = 1/1 and 1/6 over 3 training seeds; each cell evaluates its best validated θ (policy: best; 25
# validation episodes every 20 iterations) next to IDM and GLOSA on 25 test seeds.
name: resco_cologne1
base: ../resco/cologne1.yaml
set: {mdp.base_controller: glosa, eval.episodes: 25, eval.every: 20, logging.mcap: none, workers.count: 1}
grid:
  mdp.weights: [{energy: 1.0, delay: 1.0}, {energy: 1.0, delay: 6.0}]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
policy: best
parallel: 1
