# RESCO's cologne1 (TAPASCologne; fetch it first: python -m tools.fetch_resco): one real Cologne junction as
# netconvert made it, two-lane approaches, permissive greens ('g'), its own 8-phase fixed-time program and
# its own demand (2015 trips, 7–8 a.m.) run at its own clock with scenario.begin. The platoon takes the
# 351 m approach from the south-west (-32038056#3) straight through to 32038051#0, a route 278 of the
# file's trips take. docs/scenarios.md "Real junctions".
name: cologne1
seed: 0
scenario:
  network: cologne1/cologne1.net.xml
  route_files: [cologne1/cologne1.rou.xml]
  begin: 25200
  origin: "-32038056#3"
  destination: "32038051#0"
  speed_limit: 13.89
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
mdp: {reward: episodic, weights: {energy: 1.0, delay: 1.0}, horizon: 600}
ars: {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 10, episodes: 8, seeds_from: 100000}
logging: {mcap: rollouts, every: 25}
checkpoint: {every: 10, keep: 3}
