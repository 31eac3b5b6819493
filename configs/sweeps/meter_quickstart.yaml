# Issue 34 item 5, does the crawl survive mdp.meter_after_line? The paper's linear policy at ω1/ω2 = 6/1 on the
# paper's intersection, trained and evaluated with energy and delay metered 100 m past the stop line (a crawl
# then pays for its re-acceleration), 5 training seeds. Without it: the same cells of seeds5_linear.yaml (same
# α 0.03, budget and seeds), where seed 0 of 5 crawls.
name: meter_quickstart
base: ../quickstart.yaml
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none, mdp.meter_after_line: 100.0,
      mdp.weights: {energy: 6.0, delay: 1.0}, workers.count: 1}
grid:
  seed: [0, 1, 2, 3, 4]
controllers: [ars, idm, glosa]
parallel: 1
