# Beyond the paper (issue 14): the share of the 1+3 platoon that is automated — 1/4 (the paper's one CAV),
# 1/2, all four — each CAV running the same linear policy on its own local state (one θ), against IDM
# (= penetration 0: every car human) and GLOSA (every CAV on GLOSA). ER reward, ω1/ω2 = 6/1, 3 training
# seeds × 25 test episodes, the quickstart's budget.
name: penetration
base: ../quickstart.yaml
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  scenario.platoon.pattern: ["C H H H", "C H C H", "C C C C"]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
