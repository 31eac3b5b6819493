# grid.yaml's grid with two lanes on every edge (the same netgenerate command with --default.lanenumber 2;
# docs/scenarios.md "Multi-lane roads"): the right lane goes straight or right, the left lane straight or
# left on a permitted green ('g'). Background traffic on the platoon's own road uses both lanes and changes
# lanes as SUMO's lane-change model decides; the platoon keeps its lane and no car changes lane into it
# (ars_workers.route.lanes). The platoon drives left → right along the middle row; for a left turn at C1,
# `route: [left1A1, A1B1, B1C1, C1C2, C2top2]` (it then enters on the left lane).
name: grid_2lane
seed: 0
scenario:
  network: grid_2lane.net.xml      # relative to this file
  origin: left1A1
  destination: E1right1
  speed_limit: 13.88
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
  background:                      # seeded Poisson arrivals (veh/h), shortest path by length
    - {origin: left1A1, destination: E1right1, veh_per_hour: 600}
    - {origin: left1A1, destination: C2top2, veh_per_hour: 150}
    - {origin: left1A1, destination: B0bottom1, veh_per_hour: 100}
    - {origin: bottom1B0, destination: B2top1, veh_per_hour: 150}
    - {origin: top2C2, destination: C0bottom2, veh_per_hour: 150}
    - {origin: bottom3D0, destination: E1right1, veh_per_hour: 150}
mdp: {reward: episodic, weights: {energy: 1.0, delay: 1.0}, horizon: 600}
ars: {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 25, episodes: 8, seeds_from: 100000}
logging: {mcap: rollouts, every: 10}
checkpoint: {every: 10, keep: 3}
