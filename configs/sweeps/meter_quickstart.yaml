# Issue 34 item 5, does the crawl survive mdp.meter_after_line? The paper's linear policy at ω1/ω2 = 6/1 on the
# paper's intersection (Table III's cell: α 0.03, the quickstart's budget), trained with energy and delay metered
# to the stop line (0: the paper's window) and 100 m past it (a crawl then pays for its re-acceleration), 5
# training seeds each; every policy evaluated under both windows on the same 25 test seeds (evaluate_in), so the
# two trainings are compared under each. The 0 m cells are seeds5_linear.yaml's 6/1 cells trained again on one
# worker: seeds 3 and 4 give their θ bit for bit (trained there on two workers); seeds 0–2 there were trained
# before 2213997 (the policy's products in a fixed order), so their θ differ here.
name: meter_quickstart
base: ../quickstart.yaml
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none,
      mdp.weights: {energy: 6.0, delay: 1.0}, workers.count: 1}
grid:
  mdp.meter_after_line: [0.0, 100.0]
  seed: [0, 1, 2, 3, 4]
evaluate_in:
  line: {mdp.meter_after_line: 0.0}
  past100: {mdp.meter_after_line: 100.0}
controllers: [ars, idm, glosa]
parallel: 1
