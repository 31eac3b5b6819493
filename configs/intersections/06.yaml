# Intersection 06 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 259.5 m, 1 lane(s), 30 km/h, static signal (green 25 s, layout opposites).
network: 06.net.xml
origin: B1A1
destination: A1B2
speed_limit: 8.33
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 155.4
- origin: B1A1
  destination: A1B3
  veh_per_hour: 191.6
- origin: B2A1
  destination: A1B1
  veh_per_hour: 69.0
- origin: B2A1
  destination: A1B3
  veh_per_hour: 179.7
- origin: B3A1
  destination: A1B1
  veh_per_hour: 58.9
- origin: B3A1
  destination: A1B2
  veh_per_hour: 107.1
