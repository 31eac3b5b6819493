# Intersection 03 of `python -m tools.make_intersections --count 20 --seed 0`: 3 arms of 336.1 m, 1 lane(s), 40 km/h, static signal (green 29 s, layout incoming).
network: 03.net.xml
origin: B1A1
destination: A1B2
speed_limit: 11.11
background:
- origin: B1A1
  destination: A1B2
  veh_per_hour: 163.7
- origin: B1A1
  destination: A1B3
  veh_per_hour: 124.6
- origin: B2A1
  destination: A1B1
  veh_per_hour: 129.4
- origin: B2A1
  destination: A1B3
  veh_per_hour: 167.9
- origin: B3A1
  destination: A1B1
  veh_per_hour: 112.2
- origin: B3A1
  destination: A1B2
  veh_per_hour: 160.2
