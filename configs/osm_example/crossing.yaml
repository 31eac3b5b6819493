# From OpenStreetMap to a trained policy (docs/osm.md): one signalized crossing of two streets, hand-written
# as OSM XML (crossing.osm) and converted with the wheel's netconvert into crossing.net.xml (the command is in
# docs/osm.md). The platoon drives west → east along way 100 (Hauptstrasse) through the signal at node 3.
name: osm_crossing
seed: 0
scenario:
  network: crossing.net.xml        # relative to this file; made by netconvert
  origin: "100#0"                  # netconvert's edge ids: way 100 split at the signal, "-" the other way
  destination: "100#1"
  speed_limit: 13.89
  preload: [60, 90]
  platoon: {hdvs: 3, headway: 2.0, depart_speed: 0}
  background:                      # seeded Poisson arrivals (veh/h) on both streets, both ways
    - {origin: "100#0", destination: "100#1", veh_per_hour: 300}
    - {origin: "-100#1", destination: "-100#0", veh_per_hour: 300}
    - {origin: "200#0", destination: "200#1", veh_per_hour: 200}
    - {origin: "-200#1", destination: "-200#0", veh_per_hour: 200}
mdp: {reward: episodic, weights: {energy: 1.0, delay: 1.0}, horizon: 300}
ars: {iterations: 30, directions: 8, top_directions: 4, step_size: 0.05, noise: 0.2}
workers: {count: 2}
eval: {every: 10, episodes: 4, seeds_from: 100000}
logging: {mcap: none}
checkpoint: {every: 10, keep: 3}
