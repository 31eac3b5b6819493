# A network set (issue 34 item 3): 20 random signalized intersections made by
# `python -m tools.make_intersections --count 20 --seed 0 --out configs/intersections` (3–5 arms, 150–450 m
# approaches, 1–2 lanes, 30–60 km/h, fixed-time or actuated signals; docs/scenarios.md "Many intersections").
# Each episode draws one member from its seed. Training draws from 00–15; 16–19 are held out, chosen by
# index before any run, for the zero-shot comparison (evaluate on one with --set scenario.network_names=[16]).
name: intersections
seed: 0
scenario:
  networks: intersections/
  network_names: ["00", "01", "02", "03", "04", "05", "06", "07", "08", "09", "10", "11", "12", "13", "14", "15"]
  preload: [180, 220]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
mdp: {reward: episodic, weights: {energy: 1.0, delay: 1.0}, horizon: 600}
ars: {iterations: 100, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 20, episodes: 25, seeds_from: 100000}
logging: {mcap: none}
checkpoint: {every: 10, keep: 3}
