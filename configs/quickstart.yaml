# Quickstart: the paper's 1+3 platoon at ω1/ω2 = 6/1 with a small ARS budget that trains on 2 cores
# in about 11 minutes (docs/performance.md, Time to a policy). K = 8, b = 4, α = 0.05 chosen from the tuning
# runs in the README (ARS section).
name: quickstart
seed: 0
scenario:
  lane_length: 500
  speed_limit: 13.88
  demand_veh_per_hour: 400
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
  step_length: 0.1
mdp:
  reward: episodic
  weights: {energy: 6.0, delay: 1.0}
  decision_interval: 1.0
  horizon: 600
  energy_after_line: 0
  base_controller: none
ars:
  iterations: 100
  directions: 8
  top_directions: 4
  step_size: 0.05
  noise: 0.2
workers: {count: 2, backend: libsumo, env: default, task_timeout: 300, max_task_attempts: 3}
seeds: {train: [1000000, 2147483647], validation: [100000, 199999], test: [200000, 299999]}
eval: {every: 25, episodes: 8, seeds_from: 100000}
logging: {mcap: rollouts, every: 10}
checkpoint: {every: 10, keep: 3}
