# RESCO's ingolstadt1 (InTAS; fetch it first: python -m tools.fetch_resco): one real Ingolstadt junction as
# netconvert made it, two- to four-lane approaches, its own 6-phase fixed-time program with a permissive
# green and its own demand (1716 trips, 4–5 p.m.) run at its own clock with scenario.begin. The platoon takes
# the 144 m four-lane approach 201963537#1 through to 104012170, a route 366 of the file's trips take.
# docs/scenarios.md "Real junctions".
name: ingolstadt1
seed: 0
scenario:
  network: ingolstadt1/ingolstadt1.net.xml
  route_files: [ingolstadt1/ingolstadt1.rou.xml]
  begin: 57600
  origin: "201963537#1"
  destination: "104012170"
  speed_limit: 13.89
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
mdp: {reward: episodic, weights: {energy: 1.0, delay: 1.0}, horizon: 600}
ars: {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 10, episodes: 8, seeds_from: 100000}
logging: {mcap: rollouts, every: 25}
checkpoint: {every: 10, keep: 3}
