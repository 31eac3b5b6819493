# Beyond the paper (issue 15), IntersectionZoo-style "one policy, many contexts": one linear policy trained
# with each episode's demand ~ U(200, 600) veh/h and green ~ U(20, 40) s (whole seconds) drawn from its seed,
# then evaluated in each of four fixed contexts (the corners of that box) on the test seeds — next to a
# policy trained in each context alone (contexts_specialists.yaml, the same budget per policy: so the one
# policy costs a quarter of the four). ER, ω1/ω2 = 6/1, α = 0.03 (results/alpha), 3 training seeds.
name: contexts_generalist
base: ../quickstart.yaml
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none,
      scenario.contexts: {demand_veh_per_hour: [200, 600], green: [20, 40]}}
grid:
  seed: [0, 1, 2]
evaluate_in:
  demand200-green20: {scenario.contexts: null, scenario.demand_veh_per_hour: 200, scenario.signal.green: 20}
  demand200-green40: {scenario.contexts: null, scenario.demand_veh_per_hour: 200, scenario.signal.green: 40}
  demand600-green20: {scenario.contexts: null, scenario.demand_veh_per_hour: 600, scenario.signal.green: 20}
  demand600-green40: {scenario.contexts: null, scenario.demand_veh_per_hour: 600, scenario.signal.green: 40}
controllers: [ars, idm, glosa]
parallel: 2
