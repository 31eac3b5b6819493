# Beyond the paper (issue 14): ARS against IDM and GLOSA on the 3-signal greenwave corridor, 3 training
# seeds × 25 test episodes, the quickstart's budget.
name: corridor_greenwave
base: ../corridor_greenwave.yaml
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
