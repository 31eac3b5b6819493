# A 3-signal corridor, a green wave: each offset is the 22.65 s a car at V_max needs for the 314.4 m from one stop line to the next (300 m + the junction), so a platoon that gets the first green can keep it.
# Two-phase programs (main road 30 s green + 3 s yellow, cross street 30 + 3: a 66 s cycle); the
# offset is SUMO's tlLogic offset (the main road's green starts `offset` s into the simulation).
# Otherwise the quickstart's platoon, MDP and ARS budget (α etc. tuned on the paper's scenario, not here).
name: corridor_greenwave
seed: 0
scenario:
  speed_limit: 13.88
  demand_veh_per_hour: 300          # through the whole main road
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
  corridor:
    signals:
      - {spacing: 400, green: 30, yellow: 3, offset: 0}
      - {spacing: 300, green: 30, yellow: 3, offset: 23}
      - {spacing: 300, green: 30, yellow: 3, offset: 46}
    exit_length: 300
    cross_length: 200
    cross_demand_veh_per_hour: 150  # straight across each junction, each way
mdp: {reward: episodic, weights: {energy: 6.0, delay: 1.0}, horizon: 600}
ars: {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 25, episodes: 8, seeds_from: 100000}
logging: {mcap: rollouts, every: 10}
checkpoint: {every: 10, keep: 3}
