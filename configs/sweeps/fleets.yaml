# Beyond the paper (issue 15): the method on combustion fleets. All cars petrol (SUMO's HBEFA4 Euro 6ab
# petrol car), and a mixed fleet (the CAV electric, the human and background cars petrol), against IDM and
# GLOSA. ER reward, ω1/ω2 = 6/1 with e_i in Wh — a combustion car's fuel energy, 12 Wh per gram of petrol —
# so ω means what it means for the electric fleet (results/table2). α = 0.03 as chosen on the validation
# seeds for the electric fleet (results/alpha), not re-tuned; 3 training seeds × 25 test episodes.
name: fleets
base: ../quickstart.yaml
set: {ars.step_size: 0.03, eval.episodes: 25, eval.every: 50, logging.mcap: none}
grid:
  scenario.vehicles.powertrain: [combustion, {cav: electric, hdv: combustion, background: combustion}]
  seed: [0, 1, 2]
controllers: [ars, idm, glosa]
parallel: 2
