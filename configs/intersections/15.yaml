# Intersection 15 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 174.8 m, 2 lane(s), 40 km/h, static signal (green 29 s, layout opposites).
network: 15.net.xml
origin: B1A1
destination: A1B2
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 56.1
- origin: B1A1
  destination: A1B3
  veh_per_hour: 79.1
- origin: B2A1
  destination: A1B1
  veh_per_hour: 191.8
- origin: B2A1
  destination: A1B3
  veh_per_hour: 74.4
- origin: B3A1
  destination: A1B1
  veh_per_hour: 177.8
- origin: B3A1
  destination: A1B2
  veh_per_hour: 173.3
