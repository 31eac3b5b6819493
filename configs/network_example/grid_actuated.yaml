# grid.yaml's network with actuated signals: the same netgenerate command with --tls.default-type actuated
# (each green 5–50 s, extended while the detectors SUMO places on the approaches see cars; docs/scenarios.md).
# The platoon drives left → right along the middle row: origin/destination (or `route:` edge ids).
name: grid_actuated
seed: 0
scenario:
  network: grid_actuated.net.xml   # relative to this file
  origin: left1A1
  destination: E1right1
  speed_limit: 13.88
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
  background:                      # seeded Poisson arrivals (veh/h), shortest path by length
    - {origin: left1A1, destination: E1right1, veh_per_hour: 300}
    - {origin: bottom1B0, destination: B2top1, veh_per_hour: 150}
    - {origin: top2C2, destination: C0bottom2, veh_per_hour: 150}
    - {origin: bottom3D0, destination: D2top3, veh_per_hour: 150}
mdp: {reward: episodic, weights: {energy: 6.0, delay: 1.0}, horizon: 600}
ars: {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 25, episodes: 8, seeds_from: 100000}
logging: {mcap: rollouts, every: 10}
checkpoint: {every: 10, keep: 3}
